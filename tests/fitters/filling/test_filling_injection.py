"""The fill start of one injection: the compression of (21) with q_no = 0, the melt
contact, and the mold's fill start from its logs."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
from scipy.integrate import solve_ivp

from tests.helpers.filling_traces import CONSTANTS
from imm_ident.fitters.filling import FillStart, compression_offset, fill_start, pressure_rise
from imm_ident.fitters.melt import ProcessConstants
from imm_ident.models.antechamber import melt_compliance, polymer_bulk_modulus


def test_compression_offset_without_screw_stiffness_is_the_closed_form():
    """beta constant and r_s = 0: dx/dp = -(x_s0 + x) / beta, so
    x_s,f0 + x_s0 = (x_s + x_s0) exp(p / beta)."""
    c = ProcessConstants(A_ac=1e-3, A_no=1e-5, x_s0=0.008, p0=1e5, beta=(1.5e9, 0.0, 0.0), r_s=0.0)
    p = np.array([1e6, 1e7, 5e7])
    x = np.array([0.05, 0.04, 0.03])
    expected = (x + c.x_s0) * np.expm1(p / 1.5e9)
    assert np.allclose(compression_offset(p, x, c), expected, rtol=1e-6, atol=0)


def test_compression_offset_inverts_the_compression_of_21():
    """x_s(p) from x_s,f0 by (21) with q_no = 0 (solve_ivp in p): the offset leads back."""
    c = CONSTANTS
    x_f0 = 0.055

    def dxdp(p, x):
        return -melt_compliance(x, p + c.p0, polymer_bulk_modulus(p + c.p0, *c.beta), c.x_s0, c.r_s)

    p = np.array([2e5, 2e6, 1e7, 3e7])
    sol = solve_ivp(dxdp, (0.0, p[-1]), [x_f0], t_eval=p, rtol=1e-12, atol=1e-15)
    x = sol.y[0]
    assert np.all(x < x_f0) and x_f0 - x[-1] > 5e-4  # 30 MPa compress the melt by more than 0.5 mm
    # 24 midpoint steps in p: to 1e-5 of the 1.8 mm, far below an encoder count
    assert np.allclose(x + compression_offset(p, x, c), x_f0, rtol=0, atol=1e-7)


def test_pressure_rise_is_the_persistent_rise_not_a_spike():
    dt = 1e-3
    rng = np.random.default_rng(3)
    p = rng.normal(2e5, 1e4, 600)  # 2 bar of sensor offset, 0.1 bar noise
    p[150:153] += 3e5  # the stroke's acceleration in the force balance: three samples
    contact = 300
    p[contact:] += np.linspace(0.0, 3e7, 600 - contact)  # the melt contact: a steady rise
    i = pressure_rise(p, 100, 1e4, dt)
    # the first sample whose forward mean over 10 ms is clearly up: within 10 ms before the contact
    assert contact - 10 <= i <= contact, i
    assert pressure_rise(rng.normal(2e5, 1e4, 600), 100, 1e4, dt) == -1  # no rise at all


def test_fill_start_of_the_mold_from_its_logs():
    a, b = SimpleNamespace(x_f0=0.0550, x_f0_sd=3e-6), SimpleNamespace(x_f0=0.0552, x_f0_sd=3e-6)
    s = fill_start([a, b])
    assert isinstance(s, FillStart) and math.isclose(s.x, 0.0551)
    assert math.isclose(s.stderr, 1e-4)  # the logs' scatter 1.4e-4 over sqrt(2)
    assert math.isclose(s.spread, 2e-4) and s.warning is None
    b.x_f0 = 0.0570
    assert "fill start differs by 2.00 mm" in fill_start([a, b]).warning
    one = fill_start([a])
    assert one.x == 0.0550 and one.spread == 0.0 and one.stderr == 3e-6  # its own early-rise samples
