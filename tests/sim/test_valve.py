"""Whole-run physics of the valve-machine simulator (thesis 6.1-6.20, 6.1.4)."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml

from imm_ident.errors import BadInput, ProfileError, SimulationError
from imm_ident.models.actuator import orifice_flow
from imm_ident.models.flow_valve import delayed_command, flow_coefficient, valve_flow
from imm_ident.models.relief_valve import second_order_step
from imm_ident.sim.valve import ValveMachine, response_to_log, run_experiment

PROFILE = yaml.safe_load((Path(__file__).parents[2] / "examples" / "demo-valve-01.yaml").read_text())
P0 = 101325.0


def machine(**changes) -> ValveMachine:
    prof = copy.deepcopy(PROFILE)
    for path, value in changes.items():
        sec, key = path.split("__")
        prof[sec][key]["value"] = value
    return ValveMachine.from_profile(prof)


def const(T, vf, vr):
    t = np.array([0.0, T])
    return t, np.array([vf, vf], float), np.array([vr, vr], float)


@pytest.mark.parametrize("V", [3.0, 5.0, 8.6, 9.5])
def test_steady_stroke_matches_the_algebra(V):
    """Plateau: Q = K_v sqrt(P_sup - P_line), orifice drop (Q/C_v)^2, P_a = F_c / A_a."""
    m = machine()
    r = m.simulate(*const(1.0, V, 10.0), x0=0.14)
    ss = m.steady_state(V)
    sel = r.t > 0.9
    # the slowest mode (the valve's sqrt against the oil capacity) still creeps at 3 V
    assert np.ptp(r["screw_velocity"][sel]) < 1e-4 * abs(ss["v"])
    assert r["screw_velocity"][sel].mean() == pytest.approx(ss["v"], rel=1e-4)
    assert r["cylinder_pressure"][sel].mean() - P0 == pytest.approx(800.0 / 2e-3, rel=1e-6)
    assert r["line_pressure"][sel].mean() - P0 == pytest.approx(ss["line_pressure"], rel=1e-4)
    # and the algebra itself, by hand at 5 V: K_v = 1.55e-8 + ... -> v about -33 mm/s
    if V == 5.0:
        q = ss["K_v"] * np.sqrt(1.9e7 - ss["line_pressure"])
        assert q == pytest.approx(ss["Q"], rel=1e-9)
        assert ss["line_pressure"] - 4e5 == pytest.approx((q / 2e-7) ** 2, rel=1e-9)


def test_stick_slip_below_the_breakaway_velocity_moves_at_the_mean_flow():
    # 1.8 V gives about 0.5 mm/s, below D_v = 2 mm/s: the ram sticks and slips (6.18),
    # and on average moves as the valve flow allows
    m = machine()
    r = m.simulate(*const(4.0, 1.8, 10.0), x0=0.14)
    n_break = sum(1 for name, _ in r.meta["event_list"] if name == "breakaway")
    assert n_break > 100
    sel = r.t > 1.0
    x, t = r["screw_position"][sel], r.t[sel]
    assert (x[-1] - x[0]) / (t[-1] - t[0]) == pytest.approx(m.steady_state(1.8)["v"], rel=0.01)
    # it never slides properly: the velocity stays inside the stick band
    assert np.max(np.abs(r["screw_velocity"][sel])) < 0.002
    # at rest until the first breakaway (the pressure building up to F_c / A_a)
    tb = r.events["breakaway"]
    assert np.all(r["ram_at_rest"][r.t < tb] == 1.0) and r["ram_at_rest"][np.searchsorted(r.t, tb) + 1] == 0.0


def test_dead_zone_and_saturation_in_a_sweep():
    r = run_experiment(PROFILE, "flow_valve_sweep", options={"voltages": [1.5, 9.5, 10.0], "plateau_time": 0.8})
    p = r.meta["plateaus"]
    v = [r["screw_velocity"][(r.t > q["t_end"] - 0.1) & (r.t < q["t_end"])].mean() for q in p]
    assert v[0] == 0.0  # dead zone: no flow, the ram never leaves x_start
    assert np.all(r["screw_position"][r.t < p[1]["t_start"]] == 0.14)
    assert v[1] == pytest.approx(v[2], rel=1e-9) and v[1] < -0.05  # wide open above 9.1 V
    # the pull-back puts the ram back at the start between strokes
    assert r["screw_position"][np.searchsorted(r.t, p[2]["t_start"]) - 1] == 0.14
    assert np.all(np.diff(r.t) > 0)


def test_ram_stays_still_below_breakaway():
    # F_c / A_a = 1.5e6 Pa, but the relief valve at 0.844 V holds the line at 1.07e6 Pa
    m = machine(friction__coulomb_force=3000.0)
    r = m.simulate(*const(1.0, 6.0, 0.844), x0=0.1)
    assert np.all(r["screw_position"] == 0.1) and np.all(r["screw_velocity"] == 0.0)
    assert "breakaway" not in r.events
    assert r["line_pressure"][-1] - P0 == pytest.approx(1.07e6, rel=1e-6)
    # with the relief opened it breaks away when P_a A_a reaches F_c
    r = m.simulate(*const(1.0, 6.0, 10.0), x0=0.1)
    tb = r.events["breakaway"]
    pa = np.interp(tb, r.t, r["cylinder_pressure"]) - P0
    assert pa * 2e-3 == pytest.approx(3000.0, rel=0.01)
    assert np.all(r["screw_position"][r.t < tb] == 0.1)
    assert r["screw_position"][-1] < 0.09


def test_relief_steps_settle_at_the_calibration():
    r = run_experiment(PROFILE, "relief_valve_steps", options={"voltages": [0.844, 3.0, 6.0, 9.91], "step_time": 0.8})
    for s in r.meta["steps"]:
        sel = (r.t > s["t_end"] - 0.05) & (r.t < s["t_end"])
        assert r["line_pressure"][sel].mean() - P0 == pytest.approx(s["pressure_setting"], rel=1e-6)
    # two lines through (0.844, 1.07e6), (4.5, 8e6), (9.91, 1.75e7): 3 V -> 5.1567e6 Pa
    assert r.meta["steps"][1]["pressure_setting"] == pytest.approx(1.07e6 + 6.93e6 * (3 - 0.844) / 3.656, rel=1e-12)
    assert np.all(r["screw_position"] == 0.03)


def test_relief_transient_is_the_second_order_step():
    m = machine()
    t = np.array([0.0, 0.5, 0.5 + 1e-7, 1.5])
    # a step the line can follow at full flow (its steepest rise, about 1.4e8 Pa/s, is
    # below beta/V_l Q = 2.4e8 Pa/s)
    vr = np.array([2.0, 2.0, 4.0, 4.0])
    r = m.simulate(t, np.full(4, 10.0), vr, x0=0.03, fixed=True)
    p_from, p_to = m.relief_setting(2.0), m.relief_setting(4.0)
    ref = second_order_step(r.t, 0.5, p_from, p_to, 60.0, 0.45, 0.02)
    sel = r.t > 0.3
    assert np.max(np.abs(r["line_pressure"][sel] - P0 - ref[sel])) < 2e4  # one step of 1e-4 s at the steepest


def test_kernel_agrees_with_the_model_functions():
    m = machine()
    t = np.array([0.0, 0.2, 0.6, 1.0])
    vf = np.array([0.0, 4.0, 9.0, 2.0])
    r = m.simulate(t, vf, np.full(4, 10.0), x0=0.14)
    fc = PROFILE["flow_valve"]["flow_coefficient"]
    Vd = delayed_command(r.t, t, vf, 0.03)
    K = flow_coefficient(Vd, fc["x"], fc["y"], 1.71, 9.1)
    q = valve_flow(K, 1.9e7 + P0, r["line_pressure"])
    assert r["valve_flow"] == pytest.approx(q, rel=1e-9, abs=1e-15)
    q2 = orifice_flow(r["line_pressure"][1:], r["cylinder_pressure"][1:], 2e-7)
    assert r["orifice_flow"][1:] == pytest.approx(q2, rel=1e-9, abs=1e-12)


def test_kernel_pchip_curves_match_the_models():
    prof = copy.deepcopy(PROFILE)
    prof["flow_valve"]["flow_coefficient"]["interpolation"] = "pchip"
    prof["relief_valve"]["calibration"]["interpolation"] = "pchip"
    m = ValveMachine.from_profile(prof)
    t = np.array([0.0, 1.0])
    r = m.simulate(t, np.array([1.8, 9.0]), np.array([10.0, 10.0]), x0=0.14)
    fc = prof["flow_valve"]["flow_coefficient"]
    K = flow_coefficient(delayed_command(r.t, t, [1.8, 9.0], 0.03), fc["x"], fc["y"], 1.71, 9.1, "pchip")
    assert r["valve_flow"] == pytest.approx(valve_flow(K, 1.9e7 + P0, r["line_pressure"]), rel=1e-9, abs=1e-15)
    assert m.relief_setting(2.0) != pytest.approx(machine().relief_setting(2.0), rel=1e-3)  # pchip is not the lines
    r = m.simulate(np.array([0.0, 1.0]), np.full(2, 10.0), np.full(2, 2.0), x0=0.03, fixed=True)
    assert r["line_pressure"][-1] - P0 == pytest.approx(m.relief_setting(2.0), rel=1e-9)


def test_oil_is_conserved_with_the_valve_closed():
    # ram against the mold, no leak: V_l P_l + V_a P_a is constant (6.5, 6.15)
    m = machine(flow_valve__leakage_coefficient=0.0, flow_valve__orifice_coefficient_packing=1e-8)
    r = m.simulate(*const(0.5, 0.0, 10.0), x0=0.05, fixed=True, line_pressure0=5e6)
    V_a = 4e-4 - 2e-3 * 0.05
    oil = 6e-4 * (r["line_pressure"] - P0) + V_a * (r["cylinder_pressure"] - P0)
    assert abs(r["cylinder_pressure"][-1] - P0) > 1e6  # oil did move
    assert np.max(np.abs(oil - oil[0])) < 1e-9 * oil[0]
    # free ram: line + actuator oil balance V_l dP_l + V_a dP_a + beta dV_a = 0 (trapezoid)
    # (a gentle release: neither the line's zero-gauge floor nor cavitation is reached)
    m = machine(flow_valve__leakage_coefficient=0.0)
    r = m.simulate(*const(0.3, 0.0, 10.0), x0=0.1, line_pressure0=1.2e6)
    x, pl, pa = r["screw_position"], r["line_pressure"], r["cylinder_pressure"]
    assert x[-1] < 0.0997 and "stick" in r.events
    assert pl.min() > P0 and pa.min() > 0.0
    Va = 4e-4 - 2e-3 * x
    resid = 6e-4 * np.diff(pl) + 0.5 * (Va[1:] + Va[:-1]) * np.diff(pa) + 1e9 * np.diff(Va)
    assert abs(resid.sum()) < 1e-4 * 6e-4 * 1.2e6


def test_injection_cycle_tracks_velocity_then_packs():
    r = run_experiment(PROFILE, "injection")
    ts = r.events["switch_over"]
    assert r["screw_position"][r.t >= ts][0] == pytest.approx(0.03)
    mid = (r["screw_position"] > 0.095) & (r["screw_position"] < 0.12)
    assert r["screw_velocity"][mid].mean() == pytest.approx(-0.07, rel=0.03)
    # packing at 8e6 Pa gauge for 1 s, then 6e6: the line follows the relief setting
    sel = (r.t > ts + 0.7) & (r.t < ts + 1.0)
    assert r["line_pressure"][sel].mean() - P0 == pytest.approx(8e6, rel=2e-3)
    assert [p[0] for p in r.phases] == ["idle", "velocity", "packing"]


def test_response_to_log_is_gauge_si():
    r = machine().simulate(*const(0.2, 5.0, 10.0), x0=0.14)
    log = response_to_log(r, {"experiment": "flow_valve_sweep"})
    assert set(log.channels) == {"screw_position", "screw_velocity", "line_pressure", "cylinder_pressure",
                                 "flow_valve_voltage", "relief_valve_voltage"}
    assert log["line_pressure"].values[0] == 0.0
    assert log.metadata == {"experiment": "flow_valve_sweep", "machine": "demo-valve-01"}


def test_bad_inputs():
    m = machine()
    with pytest.raises(BadInput, match="flow_valve_voltage = 11.0 V at t = 1.0 s is outside 0-10 V"):
        m.simulate(np.array([0.0, 1.0]), np.array([0.0, 11.0]), np.array([5.0, 5.0]), x0=0.1)
    # a measured command a little below 0 V (ADC noise) is clipped, not refused
    r = m.simulate(np.array([0.0, 0.1]), np.array([-0.05, -0.05]), np.array([10.0, 10.05]), x0=0.1)
    assert r["flow_valve_voltage"][0] == 0.0 and r["relief_valve_voltage"][-1] == 10.0
    with pytest.raises(BadInput, match="outside the stroke"):
        m.simulate(*const(1.0, 5.0, 5.0), x0=-0.01)
    with pytest.raises(BadInput, match="negative stroke"):
        run_experiment(PROFILE, "flow_valve_sweep", options={"x_start": 0.05, "x_end": 0.1})
    with pytest.raises(BadInput, match="voltages must lie in 0-10 V"):
        run_experiment(PROFILE, "relief_valve_steps", options={"voltages": [1.0, 12.0]})
    with pytest.raises(BadInput, match="unknown option"):
        run_experiment(PROFILE, "relief_valve_steps", options={"no_such": 1})
    prof = copy.deepcopy(PROFILE)
    del prof["flow_valve"]["orifice_coefficient"]
    with pytest.raises(ProfileError, match="missing flow_valve.orifice_coefficient"):
        ValveMachine.from_profile(prof)
    prof = copy.deepcopy(PROFILE)
    prof["oil"]["bulk_modulus"]["value"] = -1.0
    with pytest.raises(ProfileError, match="oil.bulk_modulus must be positive"):
        ValveMachine.from_profile(prof)


def test_divergence_says_where():
    # the scheme is robust for any physical input (even 10 ms steps), so poison the state
    m = machine()
    t, vf, vr = const(0.5, 9.0, 10.0)
    y0 = np.array([0.1, 0.0, P0, np.nan, 1e7, 0.0])
    with pytest.raises(SimulationError, match=r"stopped at t = 0.000000 s with a non-finite state: x = 0.1 m"):
        m._run(0.0, 0.5, in_t=t, in_vf=vf, in_vr=vr, y0=y0, stuck=True, fixed=0, x_contact=0.0, dt=1e-4, decim=10)
    with pytest.raises(BadInput, match="initial pressures"):
        m.simulate(t, vf, vr, x0=0.1, cylinder_pressure0=np.nan)


def test_kernel_is_compiled_for_one_signature():
    # a strided, read-only input and a controller run reach the kernel with the same
    # argument types: a second signature would compile it again (seconds)
    from imm_ident.sim import _valve_kernel as k

    run_experiment(PROFILE, "injection", options={"duration": 0.3})
    t = np.repeat(np.linspace(0.0, 0.3, 301), 2)[::2]
    vf = np.repeat(np.full(301, 5.0), 2)[::2]
    vf.flags.writeable = False
    assert not vf.flags.c_contiguous
    machine().simulate(t, vf, np.full(301, 10.0), x0=0.14)
    # (its helpers are compiled into it, with no signatures of their own)
    assert len(k.integrate.signatures) == 1
