"""The flow-valve fitter (imm_ident.fitters.flow_valve): simulate -> measure -> fit ->
recover.

The valve simulator (imm_ident.sim.valve) runs the true machine of
examples/demo-valve-01.yaml; a sensor layer adds noise, ADC quantization, a jittered
clock and a constant offset on one pressure sensor (tests/helpers/valve_logs.py); the
fitter must recover the true values within the tolerances of issue 6: dead zone within
0.05 V, saturation within 0.1 V, K_v within 3 % over 3-8 V, the delay within one sample
period. Every log is fitted at 1 kHz and again at 200 Hz with doubled noise. The bad
input, plot and outlier tests feed the same sweeps (and the relief steps) to the
relief-valve and valve-friction fitters beside it.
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
from imm_ident.sim.sensors import measure
from tests.helpers.valve_logs import BAR, RATES, fitted, layer, measured, truth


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
