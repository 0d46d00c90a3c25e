"""The valve fitters on the bundled datasets/demo-valve-01 logs, against its truth.yaml.

Tolerances of issue 6: dead zone within 0.05 V, saturation within 0.1 V, K_v within 3 %
over 3-8 V, relief knots within 1 % in pressure, natural frequency and damping within
5 %, delays within one sample period, F_c within 5 %; the same on a sweep resampled to
200 Hz with doubled noise and on a vendor-style CSV export read through a channel map.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from imm_ident.fitters.flow_valve import FlowValveFitter
from imm_ident.fitters.friction_valve import ValveFrictionFitter
from imm_ident.fitters.relief_valve import ReliefValveFitter
from imm_ident.models.curves import evaluate_curve

DATA = Path(__file__).resolve().parents[2] / "datasets" / "demo-valve-01"
SWEEPS = ["flow_valve_sweep_1.mcap", "flow_valve_sweep_2.mcap"]
RELIEF = ["relief_valve_steps_5V.mcap", "relief_valve_steps_2V.csv"]

pytestmark = pytest.mark.skipif(
    not all((DATA / n).exists() for n in [*SWEEPS, *RELIEF, "truth.yaml"]),
    reason="datasets/demo-valve-01 is not generated (python -m datagen.bundled)",
)

_LOGS: dict = {}


def log(name: str):
    from imm_ident.logs import read_log

    if name not in _LOGS:
        _LOGS[name] = read_log(DATA / name)
    return _LOGS[name]


def truth() -> dict:
    from imm_ident.profile import read_profile

    return read_profile(DATA / "truth.yaml")


def resampled(lg, rate: float, noise: dict[str, float], seed: int = 11):
    """`lg` sampled at `rate` with extra white noise per channel (sigma, SI)."""
    from imm_ident.logs.model import Channel, Log

    rng = np.random.default_rng(seed)
    t0 = max(c.t[0] for c in lg.channels.values())
    t1 = min(c.t[-1] for c in lg.channels.values())
    t = np.arange(t0, t1, 1 / rate)
    ch = {}
    for name, c in lg.channels.items():
        v = c.at(t) + (rng.normal(0, noise[name], t.size) if name in noise else 0.0)
        ch[name] = Channel(name, t, v, c.source, c.unit)
    return Log(path=None, format="memory", metadata=dict(lg.metadata), channels=ch)


def check_flow_valve(res, tv, dt):
    p = res.params
    assert abs(p["dead_zone_voltage"].value - tv["dead_zone_voltage"]["value"]) < 0.05
    assert abs(p["saturation_voltage"].value - tv["saturation_voltage"]["value"]) < 0.1
    assert abs(p["delay"].value - tv["delay"]["value"]) < dt
    c = res.curves["flow_coefficient"]
    V = np.linspace(3.0, 8.0, 101)
    rel = evaluate_curve((c.x, c.y, c.interpolation), V) / evaluate_curve(tv["flow_coefficient"], V) - 1
    assert np.max(np.abs(rel)) < 0.03
    assert p["orifice_coefficient"].value == pytest.approx(tv["orifice_coefficient"]["value"], rel=0.05)


@pytest.mark.parametrize("names", [SWEEPS, SWEEPS[:1]], ids=["both-sweeps", "sweep-1"])
def test_flow_valve_on_the_bundled_sweeps(names):
    tv = truth()["flow_valve"]
    res = FlowValveFitter().fit([log(n) for n in names], truth())
    check_flow_valve(res, tv, 1e-3)
    assert {s.log for s in res.segments} == set(names)


def test_flow_valve_on_a_sweep_resampled_to_200hz_with_doubled_noise():
    # the bundled sensors: 0.3 bar, 2 um; adding sqrt(3) times that doubles the noise
    k = np.sqrt(3.0)
    lg = resampled(log(SWEEPS[0]), 200.0, {"line_pressure": 0.3e5 * k, "cylinder_pressure": 0.3e5 * k, "screw_position": 2e-6 * k})
    res = FlowValveFitter().fit([lg], truth())
    check_flow_valve(res, truth()["flow_valve"], 1 / 200)
    fr = ValveFrictionFitter().fit([lg], truth())
    assert fr.params["coulomb_force"].value == pytest.approx(truth()["friction"]["coulomb_force"]["value"], rel=0.05)


def test_relief_valve_on_the_bundled_steps():
    prof = truth()
    rv = prof["relief_valve"]
    res = ReliefValveFitter().fit([log(n) for n in RELIEF], prof)
    c = res.curves["calibration"]
    tx, ty = np.array(rv["calibration"]["x"]), np.array(rv["calibration"]["y"])
    assert np.max(np.abs(evaluate_curve((c.x, c.y, "linear"), tx) / ty - 1)) < 0.01
    p = res.params
    assert p["natural_frequency"].value == pytest.approx(rv["natural_frequency"]["value"], rel=0.05)
    assert p["damping_ratio"].value == pytest.approx(rv["damping_ratio"]["value"], rel=0.05)
    assert abs(p["delay"].value - rv["delay"]["value"]) < 1e-3
    # the 2 V log's rises are flow-limited: left out of the transient, said so
    assert any("free second-order" in w for w in res.warnings)


def test_relief_valve_low_flow_alone_is_not_a_transient():
    # the steady plateaus still give the calibration; the transient, which no step shows
    # freely, is left out with the log named, not written and not the whole fit refused
    prof = truth()
    res = ReliefValveFitter().fit([log(RELIEF[1])], prof)
    assert res.ok
    assert not {"natural_frequency", "damping_ratio", "delay"} & set(res.params)
    assert any(w.startswith(f"{RELIEF[1]}: no step rises freely") for w in res.warnings)
    assert any("left out" in w and "natural_frequency" in w for w in res.warnings)
    c = res.curves["calibration"]
    rv = prof["relief_valve"]["calibration"]
    inside = (np.array(c.x) >= min(rv["x"])) & (np.array(c.x) <= max(rv["x"]))
    true = evaluate_curve((rv["x"], rv["y"], "linear"), np.array(c.x)[inside])
    assert np.max(np.abs(np.array(c.y)[inside] / true - 1)) < 0.01


def test_valve_friction_on_the_bundled_sweeps():
    prof = truth()
    res = ValveFrictionFitter().fit([log(n) for n in SWEEPS], prof)
    assert res.params["coulomb_force"].value == pytest.approx(prof["friction"]["coulomb_force"]["value"], rel=0.05)
    dv = res.params["breakaway_velocity"]
    # sweep 1 logs the velocity, sweep 2 does not: the sticks of sweep 1 give D_v
    assert dv.stderr is not None
    assert dv.value == pytest.approx(prof["friction"]["breakaway_velocity"]["value"], rel=0.25)


def test_vendor_csv_export_of_a_bundled_sweep(tmp_path):
    from imm_ident.logs import read_log

    from tests.helpers.valve_logs import write_vendor_csv

    csv = tmp_path / "trace.csv"
    mp = write_vendor_csv(log(SWEEPS[0]), csv)
    lg = read_log(csv, channel_map=mp)
    res = FlowValveFitter().fit([lg], truth())
    check_flow_valve(res, truth()["flow_valve"], 1e-3)
