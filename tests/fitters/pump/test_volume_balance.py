"""The volume balance of pump, supply line and cylinder, eqs. (7), (12), (14) of the paper
(imm_ident/fitters/pump/volume_balance.py), on small synthetic blocks.

The synthetic machine is integrated here from the mass balances themselves (the oil the
pump moves, at its upstream density, fills the screw's volume and compresses the
cylinder chamber and the supply line), not from `flow_model`, so that a wrong density
ratio, a wrong sign or a lost compliance term in the fitter shows as a wrong eta_vol.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from imm_ident.fitters.pump.flow_samples import FlowSamples
from imm_ident.fitters.pump.volume_balance import block_sums, fit_volume_balance, flow_model
from imm_ident.models.oil import AMBIENT_PRESSURE as P0, bulk_modulus, compressibility_integral
from imm_ident.models.pump import volumetric_efficiency

V_TH = 4.0e-5  # pump displacement [m^3/rev]
A_CI = 3.0e-3  # cylinder area [m^2]
V_CI0 = 1.0e-3  # cylinder volume at x_s = 0 [m^3]
V_P = 2.0e-3  # supply line volume [m^3]
BETA_CI = (1.2e9, 5.0, 0.0)
BETA_P = (7.0e8, 3.0, 0.0)
P_VOLN = P0 + 2.0e7
ETA = (0.95, 0.85)  # not the fit's start (0.97, 0.92): recovering them is not for free
DT = 1e-3

PROFILE = {"constants": {"supply_line_volume": {"value": V_P, "unit": "m^3"}, "pump_displacement": {"value": V_TH, "unit": "m^3/rev"}}}


def rho(p, beta):
    """Oil density over its density at p0, eq. (6) integrated [1]."""
    return np.exp(compressibility_integral(p, *beta, P0))


def phase(t0, t1, n, x0, v, p_start):
    """One stretch with the pump at speed n [rev/s] and the screw moving at v [m/s] from
    x0, the supply line at the cylinder's pressure: the pressure from the mass balance,
    sampled every DT. Returns t, n, p, x at the samples."""
    eta_vol = lambda p: volumetric_efficiency(p, P0, *ETA, P_VOLN)  # noqa: E731  eq. (8)

    def dpdt(t, y):
        p = y[0]
        x = x0 + v * (t - t0)
        # mass flows divided by the tank density: the pump's at its upstream density (7)
        m_pump = V_TH * n * eta_vol(p) * (1.0 if n >= 0 else rho(p, BETA_P))
        m_screw = rho(p, BETA_CI) * (-2.0 * A_CI * v)  # the screw's volume, filled at the cylinder's density
        # d(rho V)/dt of the chambers at constant volume: rho V / beta dp/dt, (12) and (14)
        c = rho(p, BETA_CI) * 2.0 * (V_CI0 - A_CI * x) / bulk_modulus(p, *BETA_CI) + rho(p, BETA_P) * V_P / bulk_modulus(p, *BETA_P)
        return [(m_pump - m_screw) / c]

    t = t0 + DT * np.arange(int(round((t1 - t0) / DT)) + 1)
    sol = solve_ivp(dpdt, (t0, t[-1]), [p_start], t_eval=t, rtol=1e-11, atol=1e-3, method="DOP853")
    return t, np.full(t.size, float(n)), sol.y[0], x0 + v * (t - t0)


def samples(phases, t_block=0.1):
    """`FlowSamples` as `flow_samples` makes them: on the intervals between samples, the
    pressure and position differences exact, the rest at the middle; blocks of t_block."""
    cols = {k: [] for k in ("t", "n", "p", "dp", "x", "v", "block")}
    nb = int(round(t_block / DT))
    k = 0
    for t, n, p, x in phases:
        mid = lambda y: 0.5 * (y[:-1] + y[1:])  # noqa: E731
        m = t.size - 1
        nblk = m // nb
        for key, val in (("t", mid(t)), ("n", mid(n)), ("p", mid(p)), ("dp", np.diff(p) / DT), ("x", mid(x)), ("v", np.diff(x) / DT)):
            cols[key].append(val[: nblk * nb])
        cols["block"].append(k + np.arange(nblk * nb) // nb)
        k += nblk
    c = {key: np.concatenate(v) for key, v in cols.items()}
    size = c["t"].size
    return FlowSamples(
        "synthetic", c["t"], c["n"], c["p"], c["p"].copy(), c["dp"], c["dp"].copy(), -2.0 * A_CI * c["v"], 2.0 * (V_CI0 - A_CI * c["x"]),
        c["block"], DT, (1e4, 1e4), "dry_run", {}, "pump_pressure", None, np.zeros(size, bool), None,
    )


@lru_cache(maxsize=1)
def machine():
    """The synthetic dry run and cushion (integrated once per session) and its peak pressure."""
    stroke = phase(0.0, 1.0, 3.0, 0.1, -0.018, P0 + 5e5)  # low pressure: the screw moves
    squeeze = phase(2.0, 3.0, 2.0, 0.0, 0.0, P0 + 5e5)  # against the end stop: the oil compresses
    p_hi = float(squeeze[2][-1])
    back = phase(4.0, 4.6, -1.0, 0.0, 0.0, p_hi)  # the pump takes oil back from the high pressure
    # the screw moving at high pressure (a melt cushion's compression): the screw's volume
    # does not depend on the oil's compliance, so eta_voln and the supply line separate
    cushion = phase(5.0, 6.0, 1.5, 0.05, -0.01, float(back[2][-1]))
    return samples([stroke, squeeze, back, cushion]), p_hi


def test_the_synthetic_machine_reaches_high_pressure():
    fs, p_hi = machine()
    assert p_hi - P0 > 1.2e7  # eq. (8)'s pressure term is excited (over 120 bar of 200)
    assert np.any(fs.n < 0) and np.any(fs.q_screw > 0)


def test_volume_balance_recovers_eta_vol():
    fs, _ = machine()
    vb = fit_volume_balance([fs], PROFILE, vary_eta=True, vary_oil=False, p_voln=P_VOLN, eta=None,
                            oil={"cylinder": BETA_CI, "supply_line": BETA_P}, needed_by="pump")
    got = vb.result.params
    assert got["eta_vol0"].value == pytest.approx(ETA[0], abs=2e-5)
    assert got["eta_voln"].value == pytest.approx(ETA[1], abs=2e-5)
    assert vb.keep.all()  # no block of a noise-free machine is an outlier
    # pumped and consumed volume per block agree to a part in 1e5
    pump, cons = vb.model(got.valuesdict(), fs)
    rel = (block_sums(fs, pump) - block_sums(fs, cons)) / block_sums(fs, pump)
    assert np.max(np.abs(rel)) < 1e-5


def test_volume_balance_sees_a_wrong_supply_line_modulus():
    # the supply line taken twice as stiff as it is: its compression is half missing and
    # the fit has to call the missing volume leakage at high pressure
    fs, _ = machine()
    stiff = (2.0 * BETA_P[0], BETA_P[1], 0.0)
    vb = fit_volume_balance([fs], PROFILE, vary_eta=True, vary_oil=False, p_voln=P_VOLN, eta=None,
                            oil={"cylinder": BETA_CI, "supply_line": stiff}, needed_by="pump")
    assert vb.result.params["eta_voln"].value < ETA[1] - 0.02
    # and with the modulus fitted alongside the balance finds it again
    vb = fit_volume_balance([fs], PROFILE, vary_eta=True, vary_oil=True, p_voln=P_VOLN, eta=None,
                            oil={"cylinder": BETA_CI, "supply_line": stiff}, needed_by="pump", vary=("supply_line",))
    got = vb.result.params
    assert got["eta_voln"].value == pytest.approx(ETA[1], abs=2e-3)
    assert got["supply_line_beta0"].value == pytest.approx(BETA_P[0], rel=0.05)


def test_flow_model_by_hand():
    # constant moduli: bulk modulus beta0, density ratio exp((p - p0) / beta0)
    b_ci, b_p = (1.0e9, 0.0, 0.0), (5.0e8, 0.0, 0.0)
    p = np.array([P0, P0 + 1e7, P0 + 1e7])
    n = np.array([2.0, 2.0, -2.0])
    fs = FlowSamples("hand", np.arange(3.0), n, p, p, np.array([0.0, 1e6, -1e6]), np.array([0.0, 2e6, -2e6]),
                     np.array([1e-4, 0.0, 0.0]), np.full(3, 1e-3), np.arange(3), 1.0, (1.0, 1.0), "dry_run", {})
    pump, cons = flow_model(fs, 2e-3, 4e-5, P0, (0.96, 0.90, P0 + 1e7), b_ci, b_p)
    r_ci, r_p = np.exp(1e7 / 1e9), np.exp(1e7 / 5e8)
    # (7): at p0 the pump delivers V_th n eta_vol0; at p_voln eta_voln, at the tank's
    # density when delivering and at the supply line's when it takes oil back
    np.testing.assert_allclose(pump, [4e-5 * 2.0 * 0.96, 4e-5 * 2.0 * 0.90 / r_ci, -4e-5 * 2.0 * 0.90 * r_p / r_ci], rtol=1e-12)
    # (12) + (14): the screw's flow, the cylinder's compression, the supply line's at its density
    np.testing.assert_allclose(cons, [1e-4, 1e-3 / 1e9 * 2e6 + (r_p / r_ci) * 2e-3 / 5e8 * 1e6, -(1e-3 / 1e9 * 2e6 + (r_p / r_ci) * 2e-3 / 5e8 * 1e6)], rtol=1e-12)


def test_block_sums_integrate_each_block():
    fs = FlowSamples("blocks", np.arange(6.0), *[np.zeros(6)] * 7, np.array([0, 0, 0, 1, 1, 2]), 0.5, (1.0, 1.0), "dry_run", {})
    np.testing.assert_allclose(block_sums(fs, np.arange(6.0)), [0.5 * 3.0, 0.5 * 7.0, 0.5 * 5.0])
    np.testing.assert_array_equal(fs.starts, [0, 3, 5])


def _cubic_samples(dt: float, nb: int, n_blocks: int):
    """Interval values (the means of their end samples, as `flow_samples` takes them) of
    the flow f(t) = t^3 on one stretch of samples, in blocks of `nb` intervals; and f."""
    t = np.arange(nb * n_blocks + 1) * dt
    f = t**3
    mid = 0.5 * (f[:-1] + f[1:])
    size = mid.size
    z = np.zeros(size)
    fs = FlowSamples("cubic", 0.5 * (t[:-1] + t[1:]), *[z] * 7, np.arange(size) // nb, dt, (1.0, 1.0), "dry_run", {})
    return fs, mid, t


def test_pumped_volume_corrects_the_trapezoid_rule_at_the_block_ends():
    from imm_ident.fitters.pump import block_sums, pumped_volume

    dt, nb = 0.01, 10
    fs, flow, t = _cubic_samples(dt, nb, 5)
    edges = t[::nb]
    exact = (edges[1:] ** 4 - edges[:-1] ** 4) / 4.0
    plain = block_sums(fs, flow) - exact
    corrected = pumped_volume(fs, flow) - exact
    # the trapezoid rule errs by dt^2/12 (f'(b) - f'(a)); with that term taken off,
    # the blocks with neighbours on both sides are exact for a cubic
    np.testing.assert_allclose(plain, dt**2 / 12.0 * 3.0 * (edges[1:] ** 2 - edges[:-1] ** 2), rtol=1e-9)
    np.testing.assert_allclose(corrected[1:-1], 0.0, atol=1e-12 * np.max(np.abs(plain)))
    # the first and last blocks take the slope one-sided from inside: still much better
    assert np.all(np.abs(corrected[[0, -1]]) < 0.2 * np.abs(plain[[0, -1]]))


def test_trapezoid_error_follows_the_curvature():
    from imm_ident.fitters.pump import trapezoid_error

    dt, nb = 0.01, 10
    fs, flow, t = _cubic_samples(dt, nb, 5)
    # a straight line has none; the cubic's grows with its second derivative 6 t
    np.testing.assert_allclose(trapezoid_error(fs, 2.0 + 3.0 * fs.t), 0.0, atol=1e-15)
    err = trapezoid_error(fs, flow)
    assert np.all(np.diff(err[1:]) > 0)
    # dt^3 f''/12 per interval, in quadrature over the block's nb intervals
    tb = fs.t[fs.starts[2]: fs.starts[3]]
    np.testing.assert_allclose(err[2], np.sqrt(np.sum((dt**3 * 6.0 * tb / 12.0) ** 2)), rtol=0.05)
