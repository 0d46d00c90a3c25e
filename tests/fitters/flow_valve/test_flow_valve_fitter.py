"""Round trips for the valve-machine fitters: simulate -> measure -> fit -> recover.

The valve simulator (imm_ident.sim.valve) runs the true machine of
examples/demo-valve-01.yaml; a sensor layer adds noise, ADC quantization, a jittered
clock and a constant offset on one pressure sensor; the fitters must recover the true
values within the tolerances of issue 6: dead zone within 0.05 V, saturation within
0.1 V, K_v within 3 % over 3-8 V, relief knots within 1 % in pressure, natural frequency
and damping within 5 %, delays within one sample period, F_c within 5 %. Every log is
fitted at 1 kHz and again at 200 Hz with doubled noise.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest

from imm_ident.errors import BadInput, LogError, ProfileError
from imm_ident.fitters.flow_valve import FlowValveFitter
from imm_ident.fitters.friction_valve import ValveFrictionFitter
from imm_ident.fitters.relief_valve import ReliefValveFitter
from imm_ident.models.curves import evaluate_curve
from imm_ident.sim.sensors import Sensor, SensorLayer, measure
from tests.helpers.valve_logs import BAR, clean, layer, measured, truth

_FITS: dict = {}


def fitted(fitter, kind: str, rate: float, offset_on: str):
    """The fit of one measured log (cached: the plot test reuses the round trips' fits)."""
    key = ("fit", type(fitter).__name__, kind, rate, offset_on)
    if key not in _FITS:
        _FITS[key] = fitter.fit([measured(kind, rate, offset_on)], truth())
    return _FITS[key]


RATES = [pytest.param(1000.0, id="1kHz"), pytest.param(200.0, id="200Hz-2xnoise")]


# --- flow valve ---------------------------------------------------------------------------
@pytest.mark.parametrize("rate", RATES)
def test_flow_valve_round_trip(rate):
    prof = truth()
    res = fitted(FlowValveFitter(), "flow_valve_sweep", rate, "cylinder_pressure")
    fv = prof["flow_valve"]
    p = res.params
    assert abs(p["dead_zone_voltage"].value - fv["dead_zone_voltage"]["value"]) < 0.05
    assert abs(p["saturation_voltage"].value - fv["saturation_voltage"]["value"]) < 0.1
    assert p["saturation_voltage"].stderr is not None
    assert abs(p["delay"].value - fv["delay"]["value"]) < 1.0 / rate
    assert p["orifice_coefficient"].value == pytest.approx(fv["orifice_coefficient"]["value"], rel=0.05)
    # K_v within 3 % over 3-8 V, evaluated between the knots too
    c = res.curves["flow_coefficient"]
    V = np.linspace(3.0, 8.0, 51)
    got = evaluate_curve((c.x, c.y, c.interpolation), V)
    want = evaluate_curve(fv["flow_coefficient"], V)
    assert np.max(np.abs(got / want - 1)) < 0.03
    assert c.y_stderr is not None and len(c.y_stderr) == len(c.x)
    assert all(np.diff(c.y) >= 0)  # monotone
    # the leak is not excited by a sweep: no error bar, and the note says so
    assert p["leakage_coefficient"].stderr is None and "not excited" in p["leakage_coefficient"].note
    # the offset on the cylinder sensor was read at the unpressurised start
    assert res.metrics["offset_cylinder_pressure"] == pytest.approx(0.4 * BAR, abs=0.05 * BAR)
    # the profile section it writes
    sec = res.section_values()
    assert res.section == ("flow_valve",)
    assert sec["flow_coefficient"]["x_unit"] == "V" and sec["delay"]["unit"] == "s"
    assert sec["leakage_coefficient"]["stderr"] is None and sec["leakage_coefficient"]["note"]
    assert "[[Parameters]]" in res.report() and "dead_zone_voltage" in res.report()


def test_flow_valve_sweep_without_saturation_says_so():
    volts = [0.5, 1.0, 1.5, 1.8, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]
    log = measured("flow_valve_sweep", 1000.0, "none", voltages=volts)
    res = FlowValveFitter().fit([log], truth())
    sat = res.params["saturation_voltage"]
    assert sat.stderr is None
    assert "never reached saturation" in sat.note
    assert sat.value == pytest.approx(8.0)  # the highest plateau, a lower bound, not invented
    assert any("saturation" in w for w in res.warnings)
    assert res.section_values()["saturation_voltage"]["stderr"] is None


# --- relief valve ---------------------------------------------------------------------------
@pytest.mark.parametrize("rate", RATES)
def test_relief_valve_round_trip(rate):
    prof = truth()
    res = fitted(ReliefValveFitter(), "relief_valve_steps", rate, "cylinder_pressure")
    rv = prof["relief_valve"]
    c = res.curves["calibration"]
    assert len(c.x) == 3
    tx, ty = np.array(rv["calibration"]["x"]), np.array(rv["calibration"]["y"])
    got = evaluate_curve((c.x, c.y, "linear"), tx)
    assert np.max(np.abs(got / ty - 1)) < 0.01
    p = res.params
    assert p["natural_frequency"].value == pytest.approx(rv["natural_frequency"]["value"], rel=0.05)
    assert p["damping_ratio"].value == pytest.approx(rv["damping_ratio"]["value"], rel=0.05)
    assert abs(p["delay"].value - rv["delay"]["value"]) < 1.0 / rate
    for k in ("natural_frequency", "damping_ratio", "delay"):
        assert p[k].stderr is not None and p[k].stderr > 0
    assert res.section == ("relief_valve",)
    assert res.metrics["transient_r2"] > 0.99


def relief_log_with_rest(offset_on: str, rate: float = 1000.0, seed: int = 3):
    """Relief steps that begin unpressurised (flow valve shut for 0.5 s), then 5 V flow."""
    from imm_ident.sim import valve

    m = valve.ValveMachine.from_profile(truth())
    volts = np.linspace(0.844, 9.91, 12)
    step = 0.8
    t_knots, vf, vr = [0.0, 0.5 - 1e-6, 0.5], [0.0, 0.0, 5.0], [volts[0]] * 3
    for i, V in enumerate(volts):
        ts = 1.0 + i * step
        t_knots += [ts - 1e-6, ts]
        vf += [5.0, 5.0]
        vr += [vr[-1], V]
    t_end = 1.0 + len(volts) * step
    t_knots.append(t_end)
    vf.append(5.0)
    vr.append(volts[-1])
    resp = m.simulate(np.array(t_knots), np.array(vf), np.array(vr), x0=0.03, fixed=True, t_end=t_end)
    log = valve.response_to_log(resp, {"experiment": "relief_valve_steps", "machine": "demo-valve-01"})
    return measure(log, layer(rate, 1.0, offset_on), seed=seed)


def test_relief_offset_removed_against_the_unpressurised_start():
    prof = truth()
    log = relief_log_with_rest("line_pressure")
    res = ReliefValveFitter().fit([log], prof)
    assert res.metrics["offset_line_pressure"] == pytest.approx(0.4 * BAR, abs=0.05 * BAR)
    c = res.curves["calibration"]
    tx, ty = np.array(prof["relief_valve"]["calibration"]["x"]), np.array(prof["relief_valve"]["calibration"]["y"])
    assert np.max(np.abs(evaluate_curve((c.x, c.y, "linear"), tx) / ty - 1)) < 0.01


# --- friction -------------------------------------------------------------------------------
@pytest.mark.parametrize("rate", RATES)
def test_valve_friction_round_trip(rate):
    prof = truth()
    res = fitted(ValveFrictionFitter(), "flow_valve_sweep", rate, "cylinder_pressure")
    assert res.section == ("friction",)
    assert res.params["coulomb_force"].value == pytest.approx(prof["friction"]["coulomb_force"]["value"], rel=0.05)
    assert res.params["coulomb_force"].stderr > 0
    # the 0.4 bar offset on the cylinder sensor is 80 N on A_a: it was removed
    assert abs(res.params["coulomb_force"].value - 800.0) < 0.4 * BAR * 2e-3 / 2
    dv = res.params["breakaway_velocity"]
    assert dv.stderr is not None and dv.stderr > 0
    if dv.note is None:
        assert dv.value == pytest.approx(prof["friction"]["breakaway_velocity"]["value"], rel=0.25)
    else:
        assert "bracketed" in dv.note
        assert abs(dv.value - prof["friction"]["breakaway_velocity"]["value"]) < 2 * dv.stderr


def test_breakaway_velocity_only_bracketed_is_written_inside_its_bracket():
    # a sweep that starts at 3 V: every plateau slides steadily, no stick shows where D_v
    # is; the slowest stroke (about 10 mm/s at 3 V) bounds it from above. The value written is
    # inside [0, that speed] with the bracket's error, never the bound without one
    prof = truth()
    lg = measured("flow_valve_sweep", 1000.0, "none", voltages=[0.5, 3.0, 4.0, 5.0, 6.0])
    res = ValveFrictionFitter().fit([lg], prof)
    dv = res.params["breakaway_velocity"]
    assert res.metrics["n_stick_slip"] == 0
    bound = min(r["speed"] for r in res.plot_data["rows"])
    assert 0.0 < dv.value < bound
    assert dv.stderr is not None and dv.stderr >= bound / np.sqrt(12) * (1 - 1e-9)
    assert "bracketed" in dv.note and f"{bound:.4g} m/s" in dv.note
    assert abs(dv.value - prof["friction"]["breakaway_velocity"]["value"]) < 2 * dv.stderr
    assert any("only bracketed" in w for w in res.warnings)


@pytest.mark.parametrize("rate", RATES)
def test_strokes_slower_than_the_breakaway_velocity_jerk(rate):
    # 6.18: below D_v the ram cannot slide; at 200 Hz its sticks are shorter than a few
    # samples and show as scatter of the velocity, not as a stick fraction
    from imm_ident.fitters.friction_valve import jerky

    res = fitted(ValveFrictionFitter(), "flow_valve_sweep", rate, "cylinder_pressure")
    Dv = truth()["friction"]["breakaway_velocity"]["value"]
    rows, sweeps = res.plot_data["rows"], res.plot_data["sweeps"]
    assert any(r["speed"] < Dv for r in rows) and any(r["speed"] > 5 * Dv for r in rows)
    for r in rows:
        if r["speed"] < Dv:
            assert jerky(r, sweeps), r["speed"]
        elif r["speed"] > 5 * Dv:
            assert not jerky(r, sweeps), r["speed"]


def test_stick_velocity_is_the_quieter_of_transducer_and_encoder():
    # a fine encoder (0.2 um) beside a velocity transducer scattering by 3 mm/s: the
    # sticks are looked for in the position's derivative; with the bundled sensors
    # (2 um encoder, 0.3 mm/s transducer) in the logged velocity
    from imm_ident.fitters.flow_valve import ZERO_LIMIT, load_sweep
    from imm_ident.fitters.friction_valve import stick_velocity

    def sweep(x_noise: float, bits: int, v_noise: float):
        p = dict(noise=0.3 * BAR, span=(-3 * BAR, 207 * BAR), bits=14)
        sensors = {"screw_position": Sensor(noise=x_noise, span=(0.0, 0.2), bits=bits),
                   "screw_velocity": Sensor(noise=v_noise, resolution=1e-5),
                   "line_pressure": Sensor(**p), "cylinder_pressure": Sensor(**p)}
        lg = measure(clean("flow_valve_sweep"), SensorLayer(sensors=sensors, rate=1000.0, jitter=2e-5), seed=11)
        return load_sweep(lg, p_limit=ZERO_LIMIT * truth()["constants"]["supply_pressure"]["value"])

    fine = sweep(2e-7, 24, 3e-3)
    v, derived = stick_velocity(fine)
    assert derived and np.std(v - fine.v_meas) > 1e-3
    bundled = sweep(2e-6, 16, 3e-4)
    v, derived = stick_velocity(bundled)
    assert not derived and np.array_equal(v, bundled.v_meas)


# --- bad input ------------------------------------------------------------------------------
def test_missing_channel_names_it():
    log = copy.copy(measured("flow_valve_sweep", 200.0, "none"))
    log.channels = {k: v for k, v in log.channels.items() if k != "line_pressure"}
    with pytest.raises(LogError, match="line_pressure"):
        FlowValveFitter().fit([log], truth())


def test_missing_constant_names_it_and_its_source():
    prof = truth()
    del prof["constants"]["actuator_area"]
    with pytest.raises(ProfileError, match=r"constants\.actuator_area.*constants"):
        FlowValveFitter().fit([measured("flow_valve_sweep", 200.0, "none")], prof)
    prof = truth()
    del prof["oil"]["bulk_modulus"]
    with pytest.raises(ProfileError, match=r"oil\.bulk_modulus"):
        ValveFrictionFitter().fit([measured("flow_valve_sweep", 200.0, "none")], prof)


def test_wrong_experiment_is_bad_input():
    log = measured("relief_valve_steps", 200.0, "none")
    with pytest.raises(BadInput, match="flow_valve_sweep"):
        FlowValveFitter().fit([log], truth())
    with pytest.raises(BadInput, match="relief_valve_steps"):
        ReliefValveFitter().fit([measured("flow_valve_sweep", 200.0, "none")], truth())


# --- plots ----------------------------------------------------------------------------------
def test_plots_are_written(tmp_path):
    for fitter, kind in ((FlowValveFitter(), "flow_valve_sweep"), (ReliefValveFitter(), "relief_valve_steps"), (ValveFrictionFitter(), "flow_valve_sweep")):
        res = fitted(fitter, kind, 200.0, "cylinder_pressure")
        paths = fitter.plot(res, tmp_path / res.subsystem)
        assert paths
        for p in paths:
            assert p.suffix == ".png" and p.stat().st_size > 5000


# --- outliers -------------------------------------------------------------------------------
def with_spikes(log, names, n=30, size=20 * BAR, seed=5):
    """A copy of `log` with `n` single-sample spikes of +-`size` on each channel of `names`."""
    from imm_ident.logs.model import Channel, Log

    rng = np.random.default_rng(seed)
    ch = dict(log.channels)
    for name in names:
        c = ch[name]
        v = c.values.copy()
        idx = rng.choice(v.size, n, replace=False)
        v[idx] += rng.choice([-1.0, 1.0], n) * size
        ch[name] = Channel(c.name, c.t, v, c.source, c.unit)
    return Log(path=None, format="memory", metadata=dict(log.metadata), channels=ch)


def test_a_few_outliers_do_not_move_the_fits():
    prof = truth()
    sweep = with_spikes(measured("flow_valve_sweep", 1000.0, "none"), ["line_pressure", "cylinder_pressure"])
    fv = FlowValveFitter().fit([sweep], prof).params
    assert abs(fv["dead_zone_voltage"].value - 1.71) < 0.05
    assert abs(fv["saturation_voltage"].value - 9.1) < 0.1
    assert abs(fv["delay"].value - 0.03) < 1e-3
    fr = ValveFrictionFitter().fit([sweep], prof).params
    assert fr["coulomb_force"].value == pytest.approx(800.0, rel=0.05)
    relief = with_spikes(measured("relief_valve_steps", 1000.0, "none"), ["line_pressure"])
    rv = ReliefValveFitter().fit([relief], prof)
    ty = np.array(prof["relief_valve"]["calibration"]["y"])
    c = rv.curves["calibration"]
    assert np.max(np.abs(evaluate_curve((c.x, c.y, "linear"), prof["relief_valve"]["calibration"]["x"]) / ty - 1)) < 0.01
    assert rv.params["damping_ratio"].value == pytest.approx(0.45, rel=0.05)


def test_leakage_is_fitted_where_a_stall_excites_it():
    """A last stroke into the front stop, then 6 s with the valve shut: the trapped
    pressure (up to the relief setting) decays through the seal leak only (6.14)."""
    from imm_ident.sim import valve

    m = valve.ValveMachine.from_profile(truth())
    tk, vf, t, resets = [0.0], [0.0], 0.5, []
    for V in [1.5, 2.0, 2.5, 3.0, 4.0, 6.0, 8.0, 9.5, 10.0]:
        tk += [t - 1e-6, t, t + 0.8 - 1e-6, t + 0.8]
        vf += [0.0, V, V, 0.0]
        t += 1.2
        resets.append(t - 0.1)
    tk += [t - 1e-6, t, t + 3.0 - 1e-6, t + 3.0, t + 9.0]
    vf += [0.0, 10.0, 10.0, 0.0, 0.0]
    resp = m.simulate(np.array(tk), np.array(vf), np.full(len(tk), 10.0), x0=0.14, resets=resets, t_end=t + 9.0)
    assert "end_stop" in resp.events
    log = measure(valve.response_to_log(resp, {"experiment": "flow_valve_sweep", "machine": "demo-valve-01"}), layer(1000.0, 1.0, "none"), seed=4)
    c1 = FlowValveFitter().fit([log], truth()).params["leakage_coefficient"]
    assert c1.stderr is not None and c1.note is None
    assert c1.value == pytest.approx(truth()["flow_valve"]["leakage_coefficient"]["value"], rel=0.1)
    assert c1.stderr < 0.1 * c1.value
