"""The relief-valve fitter (imm_ident.fitters.relief_valve): simulate -> measure -> fit ->
recover.

The valve simulator (imm_ident.sim.valve) runs the relief steps of the true machine of
examples/demo-valve-01.yaml through the sensor layer of tests/helpers/valve_logs.py;
the fitter must recover the calibration knots within 1 % in pressure, natural frequency
and damping within 5 % and the delay within one sample period (issue 6), at 1 kHz and
at 200 Hz with doubled noise, and remove a sensor's offset against the unpressurised
start.
"""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.fitters.relief_valve import ReliefValveFitter
from imm_ident.models.curves import evaluate_curve
from imm_ident.sim.sensors import measure
from tests.helpers.valve_logs import BAR, RATES, fitted, layer, truth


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
