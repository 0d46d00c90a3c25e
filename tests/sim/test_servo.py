"""Servo-pump simulator: physical checks on whole runs, events, replay, the log it writes."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from ruamel.yaml import YAML

from imm_ident.errors import BadInput, ProfileError
from imm_ident.models import antechamber
from imm_ident.sim import servo
from imm_ident.sim import servo_kernel as k
from imm_ident.sim.controller import ServoController
from imm_ident.sim.servo import ServoMachine, gauge, response_to_log, run_experiment, simulate

PROFILE = YAML(typ="safe").load((Path(__file__).parents[2] / "examples" / "demo-servo-01.yaml").read_text())


@pytest.fixture(scope="module")
def dry():
    return ServoMachine.from_profile(PROFILE)


@pytest.fixture(scope="module")
def mold_a():
    return ServoMachine.from_profile(PROFILE, mold="A")


def ramp(t_end, n, t_ramp=0.05, t0=0.0, rate=1000.0):
    t = np.arange(0.0, t_end + 1e-12, 1.0 / rate)
    return t, n * np.clip((t - t0) / t_ramp, 0.0, 1.0)


# --- the compiled right-hand side is the model of imm_ident.models ----------------------
@pytest.mark.parametrize("which", ["dry", "A", "tait"])
def test_kernel_rhs_equals_python_rhs(which):
    if which == "dry":
        m = ServoMachine.from_profile(PROFILE)
    elif which == "A":
        m = ServoMachine.from_profile(PROFILE, mold="A")
    else:
        m = ServoMachine.from_profile(PROFILE, polymer="PP", melt_model="tait").with_cushion(0.03)
    P, rx, ry, rm, *_ = servo.pack_parameters(m)
    rng = np.random.default_rng(1)
    dy = np.zeros(5)
    for _ in range(60):
        y = np.array([rng.uniform(0.0, 0.06), rng.uniform(-0.2, 0.05), rng.uniform(0.0, 2e7), rng.uniform(0.0, 2e7), rng.uniform(1e5, 1.5e8)])
        n_p, x_sv = rng.uniform(-20, 55), rng.uniform(0, 1)
        at_stop, contact, filled = bool(rng.integers(2)), bool(rng.integers(2)), bool(rng.integers(2))
        ref, F_ref = servo.python_rhs(0.7, y, m, n_p, x_sv, at_stop, contact, filled, 0.5, 1.2e8)
        # the kernel integrates the oil masses m = rho(p) V instead of p_ci, p_p
        Vc = 2 * (m.V_ci0 - m.A_ci * y[0])
        (rho_c, beta_c), (rho_p, beta_p) = m.oil_ci(y[2]), m.oil_p(y[3])
        ym = y.copy()
        ym[2], ym[3] = rho_c * Vc, rho_p * m.V_p
        F = k.rhs(0.7, ym, P, rx, ry, rm, n_p, x_sv, at_stop, contact, filled, 0.5, 1.2e8, dy)
        np.testing.assert_allclose(k.oil_pressures(ym, P), y[2:4], rtol=1e-10)
        dm_c = rho_c * (Vc / beta_c * ref[2] - 2 * m.A_ci * y[1])  # d(rho V)/dt from eq. (12)
        dm_p = rho_p * m.V_p / beta_p * ref[3]  # from eq. (14)
        np.testing.assert_allclose(dy[[0, 1, 4]], ref[[0, 1, 4]], rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(dy[2:4], [dm_c, dm_p], rtol=1e-8, atol=1e-12)
        assert F == pytest.approx(F_ref, rel=1e-9, abs=1e-6)


# --- conservation and steady states --------------------------------------------------------
def test_oil_mass_conserved_with_valve_closed(dry):
    # valve shut: the chamber is a closed volume; 10 bar in it drive the screw forward
    # into cavitation and back while the pump feeds the dead-ended supply line
    t, n = ramp(0.6, 3.0)
    inputs = {"pump_speed": (t, n), "servo_valve_opening": (t, np.zeros_like(t))}
    r = simulate(dry, experiment="dry_run", inputs=inputs, x0={"screw_position": 0.1, "cylinder_pressure": 1.0e6, "pump_pressure": 0.0})
    x, pci, pp = r["screw_position"], r["cylinder_pressure"], r["pump_pressure"]
    assert np.ptp(x) > 1e-4  # the screw did move
    m_c = dry.oil_ci(pci)[0] * 2.0 * (dry.V_ci0 - dry.A_ci * x)
    assert np.max(np.abs(m_c / m_c[0] - 1.0)) < 2e-6
    # supply line: mass = initial + integral of the pump flow, eq. (7)
    from imm_ident.models import pump

    eta = pump.volumetric_efficiency(pp, dry.p0, dry.eta_vol0, dry.eta_voln, dry.p_voln)
    rho_up = dry.oil_p(pump.pump_upstream_pressure(r["pump_speed"], pp, dry.p0))[0]
    mdot = pump.pump_mass_flow(r["pump_speed"], rho_up, dry.V_th, eta)
    inflow = np.concatenate([[0.0], np.cumsum(0.5 * (mdot[1:] + mdot[:-1]) * np.diff(r.t))])
    m_p = dry.oil_p(pp)[0] * dry.V_p
    assert inflow[-1] > 0.05  # 50 g pumped in
    assert np.max(np.abs(m_p - m_p[0] - inflow)) < 1e-4 * inflow[-1]


def test_constant_speed_steady_state_matches_the_algebra(dry):
    n = 20.0
    t, ns = ramp(1.2, n, t_ramp=0.1)
    r = simulate(dry, experiment="dry_run", inputs={"pump_speed": (t, ns)}, x0={"screw_position": 0.18})
    i = np.searchsorted(r.t, 1.0)
    v, pci, pp = r["screw_velocity"][i], r["cylinder_pressure"][i], r["pump_pressure"][i]
    assert np.ptp(r["screw_velocity"][i - 100 : i]) < 1e-5  # settled
    from imm_ident.models import cylinder, friction, pump

    eta = pump.volumetric_efficiency(pp, dry.p0, dry.eta_vol0, dry.eta_voln, dry.p_voln)
    m_p = pump.pump_mass_flow(n, dry.rho0, dry.V_th, eta)
    rho_ci = dry.oil_ci(pci)[0]
    # mass balance: the chamber grows at 2 A_ci |v| with density rho_ci, eq. (12) at rest
    assert -v == pytest.approx(m_p / (rho_ci * 2 * dry.A_ci), rel=1e-5)
    # force balance (1) with F_tot = 0: 2 A_ci (p_ci - p0) = -F_fr(v)
    F_fr = friction.cylinder_friction(v, dry.d_v, dry.d_q, dry.d_c, dry.v_t0)
    assert pci - dry.p0 == pytest.approx(-F_fr / (2 * dry.A_ci), rel=1e-5)
    # valve (13a): m_sv = m_p gives the drop p_p - p_ci
    m_sv = cylinder.valve_mass_flow(pp, pci, dry.p0, 1.0, dry.alpha_sv, dry.A_sv, lambda p: dry.oil_p(p)[0], dp_reg=servo.DP_REG)
    assert m_sv == pytest.approx(m_p, rel=1e-5)


def test_melt_cushion_px_curve_is_eq21_integrated():
    from scipy.integrate import solve_ivp

    r = run_experiment(PROFILE, "melt_cushion", options={"cushion": 0.03, "peak_pressure": 1.2e7, "ramp_time": 1.0, "hold_time": 0.2})
    m = ServoMachine.from_profile(PROFILE, polymer="PP").with_cushion(0.03)
    t_c = r.events["melt_contact"]
    t_top = t_c + 1.0
    sel = (r.t > t_c) & (r.t < t_top)
    x, p = r["screw_position"][sel], r["melt_pressure"][sel]
    assert p.max() > 1.0e8  # about 1100 bar reached
    # q_no = 0: dx/dp = -(x_s0 + x + r_s (p + beta)) / beta, from (x_sf0, p0)
    f = lambda pp, xx: -(m.x_s0 + xx + m.r_s * (pp + antechamber.polymer_bulk_modulus(pp, *m.beta_ac))) / antechamber.polymer_bulk_modulus(pp, *m.beta_ac)
    sol = solve_ivp(f, (m.p0, p.max()), [m.x_sf0], rtol=1e-11, atol=1e-13, dense_output=True)
    order = np.argsort(p)
    x_ref = sol.sol(p[order])[0]
    assert np.max(np.abs(x[order] - x_ref)) < 2e-6  # 2 um over a 1.7 mm compression
    assert x_ref.min() < m.x_sf0 - 1e-3


def test_end_stop_reached_without_overshoot(dry):
    r = run_experiment(PROFILE, "dry_run")
    x = r["screw_position"]
    t_es = r.events["end_stop"]
    assert x.min() == dry.x_stop  # never in front of the stop
    after = r.t > t_es
    assert np.all(x[after] == dry.x_stop) and np.all(r["screw_velocity"][after] == 0.0)
    # it arrived moving: 50 mm/s in the last stroke segment
    assert r["screw_velocity"][r.t < t_es][-5] < -0.03
    assert r.events["switch_over"] == t_es
    assert [p[0] for p in r.phases] == ["velocity_control", "pressure_control"]
    # holds the packing pressure against the stop: 60 bar at the end
    assert gauge(r, "cylinder_pressure")[-1] == pytest.approx(6.0e6, rel=0.02)


def test_pressure_never_below_zero_in_cavitation(dry):
    # screw at 150 mm/s, then the pump stops in 5 ms: the moving mass pulls the chamber
    # and the supply line into the vapour region (the paper's footnote 3, case ii)
    t = np.arange(0.0, 0.4 + 1e-12, 1e-3)
    n = np.interp(t, [0.0, 0.1, 0.2, 0.205, 0.4], [0.0, 50.0, 50.0, -10.0, -10.0])
    r = simulate(dry, experiment="dry_run", inputs={"pump_speed": (t, n)}, x0={"screw_position": 0.19}, dt_out=2e-4)
    for name in ("cylinder_pressure", "pump_pressure"):
        p = r[name]
        assert np.all(p >= 0.0) and np.all(np.isfinite(p))
    assert min(r["pump_pressure"].min(), r["cylinder_pressure"].min()) < dry.p_vap_u  # it cavitated


# --- accuracy against a tight reference ------------------------------------------------------
def test_fast_solver_matches_radau_reference(dry):
    t, n = ramp(0.4, 30.0, t_ramp=0.05)
    inputs = {"pump_speed": (t, n)}
    fast = simulate(dry, experiment="dry_run", inputs=inputs, x0={"screw_position": 0.15})
    ref = simulate(dry, experiment="dry_run", inputs=inputs, x0={"screw_position": 0.15}, solver="Radau", rtol=1e-8)
    dx = np.max(np.abs(fast["screw_position"] - ref["screw_position"]))
    dp = np.max(np.abs(fast["cylinder_pressure"] - ref["cylinder_pressure"]))
    assert dx < 2e-5 and dp < 2e4  # 20 um, 0.2 bar
    assert np.ptp(ref["cylinder_pressure"]) > 1e5


# --- events, replay and the log -----------------------------------------------------------
def test_injection_events_and_phases(mold_a):
    r = run_experiment(PROFILE, "injection", mold="A", options={"speed": "slow"})
    ev = r.events
    assert ev["melt_contact"] < ev["switch_over"] < ev["fill_end"]
    x_at = lambda te: np.interp(te, r.t, r["screw_position"])
    assert x_at(ev["melt_contact"]) == pytest.approx(mold_a.x_sf0, abs=2e-6)
    assert x_at(ev["fill_end"]) == pytest.approx(mold_a.x_sfe, abs=2e-6)
    assert x_at(ev["switch_over"]) == pytest.approx(mold_a.x_sfe + 0.001, abs=2e-6)
    names = [p[0] for p in r.phases]
    assert {"approach", "filling", "packing"} <= set(names)
    # flow into the mold only after contact; r_no jumps to r_no,t continuously at the fill end
    assert np.all(r["q_no"][r.t < ev["melt_contact"]] == 0.0)
    assert r["q_no"].max() > 3e-5
    i = np.searchsorted(r.t, ev["fill_end"])
    assert r["r_no"][i] == pytest.approx(r["r_no"][i - 1], rel=0.05)
    # the screw crosses a 31.8 mm fill stroke at about 30 mm/s
    v = r["screw_velocity"][(r.t > ev["melt_contact"] + 0.2) & (r.t < ev["switch_over"] - 0.1)]
    assert np.median(v) == pytest.approx(-0.03, rel=0.05)


def test_replay_of_a_controller_log_reproduces_it():
    r = run_experiment(PROFILE, "injection", mold="B", options={"speed": "fast", "t_end": 1.0})
    log = response_to_log(r)
    m = ServoMachine.from_profile(PROFILE, mold="B")
    rep = simulate(m, experiment="injection", inputs=log)
    assert rep.t[0] == r.t[0] and rep.t[-1] == pytest.approx(r.t[-1])
    assert np.max(np.abs(rep["screw_position"] - r["screw_position"])) < 5e-5
    assert np.max(np.abs(rep["cylinder_pressure"] - r["cylinder_pressure"])) < 3e5
    # the set point, delayed by t_dt, is the same input
    rep2 = simulate(m, experiment="injection", inputs={"pump_speed_setpoint": (log["pump_speed_setpoint"].t, log["pump_speed_setpoint"].values)}, x0={"screw_position": r["screw_position"][0]})
    assert np.max(np.abs(rep2["screw_position"] - r["screw_position"])) < 5e-5
    np.testing.assert_allclose(rep2["pump_speed_setpoint"], log["pump_speed_setpoint"].values)
    later = r.t >= r.t[0] + m.t_dt  # before t0 + t_dt the delayed set point is not in the log
    np.testing.assert_allclose(rep2["pump_speed"][later], r["pump_speed"][later], atol=1e-9)


def test_response_to_log_is_canonical_and_gauge():
    r = run_experiment(PROFILE, "melt_cushion", options={"t_end": 0.5})
    log = response_to_log(r, {"machine": "demo-servo-01"})
    assert log.metadata["experiment"] == "melt_cushion" and log.metadata["polymer"] == "PP"
    for name in ("screw_position", "screw_velocity", "cylinder_pressure", "pump_pressure", "melt_pressure", "pump_speed", "pump_speed_setpoint", "motor_torque", "servo_valve_opening"):
        assert name in log
    np.testing.assert_allclose(log["cylinder_pressure"].values, r["cylinder_pressure"] - 101325.0)
    assert abs(log["melt_pressure"].values[0]) < 1e-6  # decompressed melt: 0 bar gauge
    assert "q_no" not in log


def test_tait_and_polynomial_melt_models_are_interchangeable():
    opts = {"cushion": 0.03, "peak_pressure": 1.0e7, "ramp_time": 0.5, "hold_time": 0.1, "t_end": 1.0}
    poly = run_experiment(PROFILE, "melt_cushion", options=opts)
    tait = run_experiment(PROFILE, "melt_cushion", options={**opts, "melt_model": "tait"})
    i = np.argmax(poly["melt_pressure"])
    # same hydraulic set point, the same melt pressure (force balance); a softer Tait melt needs more stroke
    assert tait["melt_pressure"][i] == pytest.approx(poly["melt_pressure"][i], rel=0.05)
    assert tait["screw_position"][i] < poly["screw_position"][i] - 1e-4


# --- bad input --------------------------------------------------------------------------
def test_bad_inputs_are_clear():
    bad = {**PROFILE, "constants": {k_: v for k_, v in PROFILE["constants"].items() if k_ != "valve_area"}}
    with pytest.raises(ProfileError, match="constants.valve_area"):
        ServoMachine.from_profile(bad)
    with pytest.raises(ProfileError, match="no mold 'C'"):
        ServoMachine.from_profile(PROFILE, mold="C")
    m = ServoMachine.from_profile(PROFILE)
    t = np.linspace(0, 0.1, 11)
    with pytest.raises(BadInput, match="0..1"):
        simulate(m, experiment="dry_run", inputs={"pump_speed": (t, t), "servo_valve_opening": (t, t * 20)})
    with pytest.raises(BadInput, match="exactly one"):
        simulate(m, experiment="dry_run")
    with pytest.raises(BadInput, match="empty barrel"):
        simulate(ServoMachine.from_profile(PROFILE, mold="A"), experiment="dry_run", inputs={"pump_speed": (t, t)})
    with pytest.raises(BadInput, match="unknown option 'speeed'"):
        run_experiment(PROFILE, "injection", options={"speeed": 0.1})
    with pytest.raises(BadInput, match="descending"):
        ServoController(speed_positions=(0.1, 0.2), speed_profile=(0.1, 0.1))
    with pytest.raises(BadInput, match="stroke"):
        simulate(m, experiment="dry_run", inputs={"pump_speed": (t, t)}, x0={"screw_position": 0.5})


def test_fill_end_by_pressure_limit_remark4():
    import copy

    prof = copy.deepcopy(PROFILE)
    prof["molds"]["A"]["pressure_limit"] = {"value": 4.0e7, "unit": "Pa", "source": "given"}
    r = run_experiment(prof, "injection", mold="A", options={"speed": "slow", "switch_over": "pressure", "switch_value": 1.0e7, "t_end": 2.0})
    t_fe = r.events["fill_end"]
    # the melt pressure reaches the limit (400 bar gauge) before the screw reaches x_s,fe
    assert np.interp(t_fe, r.t, gauge(r, "melt_pressure")) == pytest.approx(4.0e7, rel=5e-4)  # 1 kHz samples around it
    assert np.interp(t_fe, r.t, r["screw_position"]) > 0.0232 + 1e-3
    assert r.events["melt_contact"] < t_fe


# --- compiled once, replay default -------------------------------------------------------
def test_kernel_is_compiled_for_one_signature(mold_a):
    # a strided, read-only log channel and a controller run reach the kernel with the same
    # argument types: a second signature would compile the whole kernel again (seconds)
    r = run_experiment(PROFILE, "injection", mold="A", options={"speed": "slow", "t_end": 0.3})
    t = np.repeat(r.t, 2)[::2]
    n = np.repeat(r["pump_speed"], 2)[::2]
    n.flags.writeable = False
    assert not n.flags.c_contiguous
    simulate(mold_a, experiment="injection", inputs={"pump_speed": (t, n)}, x0={"screw_position": r["screw_position"][0]})
    assert len(k.simulate_kernel.signatures) == 1
    # the compiled functions it calls: at most one signature each (none when the kernel
    # came from numba's cache, one when it was compiled in this process); its other
    # helpers are compiled into it, with no signatures of their own
    for f in (k.rhs, k.oil_pressures):
        assert len(f.signatures) <= 1, f


def test_replay_default_step_and_its_accuracy(mold_a):
    r = run_experiment(PROFILE, "injection", mold="A", options={"speed": "slow", "t_end": 2.0})
    log = response_to_log(r)
    rep = simulate(mold_a, experiment="injection", inputs=log)
    fine = simulate(mold_a, experiment="injection", inputs=log, h=servo.H_DEFAULT, jac_every=servo.JAC_EVERY)
    assert rep.meta["h"] == servo.H_REPLAY and fine.meta["h"] == servo.H_DEFAULT
    assert r.meta["h"] == servo.H_DEFAULT  # under a controller: the step the datasets were made with
    # the 1 ms replay stays within the error budget of docs/models-servo.md (about 12 um and
    # 0.35 bar from a tight reference over a whole cycle; 0.5 ms is about half of that)
    assert np.max(np.abs(rep["screw_position"] - fine["screw_position"])) < 2e-5
    assert np.max(np.abs(rep["cylinder_pressure"] - fine["cylinder_pressure"])) < 0.6e5
    assert abs(rep.events["fill_end"] - fine.events["fill_end"]) < 1e-4
