"""The kernels' parameter vectors (imm_ident/sim/_layout.py and the two tables): the index
constants numba compiles and the packers agree, slot by slot."""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.sim import _servo_layout, _valve_kernel, servo_kernel
from imm_ident.sim._layout import Layout, Slot


def _constants_follow_the_table(layout, module, count):
    i = 0
    for s in layout.slots:
        value = getattr(module, s.name)
        assert type(value) is int and value == i, s.name  # plain ints: numba's constants
        i += s.width
    assert getattr(module, count) == i == layout.size


def _read_back(layout, module, P, values):
    """Every named slot of P, read through the module's constant, equals its source."""
    assert P.shape == (layout.size,)
    for s in layout.slots:
        i = getattr(module, s.name)
        want = np.atleast_1d(np.asarray(values[s.source], dtype=float))
        np.testing.assert_array_equal(P[i : i + s.width], want, err_msg=s.name)


def test_servo_tables_make_the_kernels_constants():
    _constants_follow_the_table(_servo_layout.PARAMETERS, servo_kernel, "N_PAR")
    _constants_follow_the_table(_servo_layout.CONTROLLER, servo_kernel, "N_CTRL")


def test_valve_table_makes_the_kernels_constants():
    _constants_follow_the_table(_valve_kernel.PARAMETERS, _valve_kernel, "N_PAR")


@pytest.mark.parametrize("melt", ["polynomial", "tait", None])
def test_servo_packer_fills_every_named_slot(servo_truth, melt):
    from imm_ident.sim.servo import ServoMachine, kernel_values, pack_parameters

    if melt is None:
        m = ServoMachine.from_profile(servo_truth)
    else:
        mold = next(iter(servo_truth["molds"]))
        m = ServoMachine.from_profile(servo_truth, mold=mold, melt_model=melt)
    P = pack_parameters(m, dp_reg=123.0, v_reg=4.5e-5)[0]
    _read_back(_servo_layout.PARAMETERS, servo_kernel, P, kernel_values(m, dp_reg=123.0, v_reg=4.5e-5))
    k = servo_kernel
    # by hand, from the machine, for slots of each kind (field, vector, derived, option)
    assert P[k.I_MS] == m.m_s and P[k.I_P0] == m.p0 and P[k.I_TDT] == m.t_dt
    assert tuple(P[k.I_BP0 : k.I_BP0 + 3]) == m.beta_p and P[k.I_PVU] == m.p_vap_u
    assert P[k.I_DPREG] == 123.0 and P[k.I_VREG] == 4.5e-5
    assert P[k.I_INVN] == 1.0 / m.n
    assert P[k.I_MELT] == {"polynomial": 1.0, "tait": 2.0, None: 0.0}[melt]
    assert P[k.I_MOLD] == (0.0 if melt is None else 1.0)
    if melt == "tait":
        assert tuple(P[k.I_TB1 : k.I_TC1 + 1]) == m.tait
    else:
        assert not np.any(P[k.I_TB1 : k.I_TC1 + 1])
    if melt is None:
        assert P[k.I_XSF0] == 1.0e9 and P[k.I_XSFE] == -1.0e9


def test_servo_controller_packer_fills_every_named_slot():
    from imm_ident.sim.controller import SWITCH_KINDS, ServoController

    c = ServoController(switch_over="pressure", switch_value=7.5e6, kp_speed=11.0, torque_max=150.0)
    C = c.pack()[0]
    k = servo_kernel
    assert C.shape == (k.N_CTRL,)
    assert C[k.C_ON] == 1.0 and C[k.C_SWKIND] == SWITCH_KINDS.index("pressure") == k.SW_PRESSURE
    assert C[k.C_SWVAL] == 7.5e6 and C[k.C_KPV] == 11.0 and C[k.C_TAUMAX] == 150.0
    for s in _servo_layout.CONTROLLER.slots:
        if s.source not in ("on", "switch_kind"):
            assert C[getattr(k, s.name)] == getattr(c, s.source), s.name


def test_valve_packer_fills_every_named_slot(valve_truth):
    from imm_ident.sim.valve import ValveMachine

    m = ValveMachine.from_profile(valve_truth)
    P = m._par(1e-4, 0.025)
    k = _valve_kernel
    p0 = m.ambient_pressure
    assert P.shape == (k.N_PAR,)
    assert P[k.P_SUP] == m.supply_pressure + p0 and P[k.P_RMAX] == m.relief_pressure_max + p0
    assert P[k.P0] == p0 and P[k.M] == m.moving_mass and P[k.BETA] == m.bulk_modulus
    assert P[k.X_CONTACT] == 0.025 and P[k.X_REAR] == 0.99 * m.stroke
    assert P[k.TAU] == m.delay and P[k.TAU_R] == m.relief_delay and P[k.P_FLOOR] == m.pressure_floor
    # the relief transient's transition matrix over one step: exp(A h) has (1, 0) entry
    # -wn^2 h + O(h^2) and diagonal 1 - O(h)
    wn = m.relief_natural_frequency
    assert P[k.PHI10] == pytest.approx(-wn * wn * 1e-4, rel=0.05) and 0.0 < P[k.PHI00] <= 1.0
    for s in k.PARAMETERS.slots:
        if hasattr(m, s.source):
            assert P[getattr(k, s.name)] == getattr(m, s.source), s.name


def test_layout_rejects_a_value_of_the_wrong_width_and_a_missing_source():
    layout = Layout(Slot("A", "a", "m", ""), Slot("B", "b", "Pa", "", 2))
    ns: dict = {}
    layout.define(ns)
    assert ns == {"A": 0, "B": 1, "N_PAR": 3}
    np.testing.assert_array_equal(layout.pack({"a": 1.0, "b": (2.0, 3.0)}), [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="B takes 2"):
        layout.pack({"a": 1.0, "b": (2.0, 3.0, 4.0)})
    with pytest.raises(KeyError):
        layout.pack({"a": 1.0})
    with pytest.raises(ValueError, match="duplicate"):
        Layout(Slot("A", "a", "m", ""), Slot("A", "b", "m", ""))
