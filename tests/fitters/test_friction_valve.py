"""The valve machine's friction fitter (imm_ident.fitters.friction_valve): simulate ->
measure -> fit -> recover.

Flow-valve sweeps of the true machine of examples/demo-valve-01.yaml through the sensor
layer of tests/helpers/valve_logs.py, with a 0.4 bar offset on the cylinder sensor; the
fitter must recover F_c within 5 % (issue 6) at 1 kHz and at 200 Hz with doubled noise,
and the breakaway velocity or a bracket of it (6.18).
"""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.fitters.friction_valve import ValveFrictionFitter
from imm_ident.sim.sensors import Sensor, SensorLayer, measure
from tests.helpers.valve_logs import BAR, RATES, clean, fitted, measured, truth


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
