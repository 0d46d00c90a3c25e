"""The sensor layer (imm_ident/sim/sensors.py) on synthetic clean logs."""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.errors import BadInput
from imm_ident.logs.model import Channel, Log
from imm_ident.sim.sensors import Sensor, SensorLayer, measure, quantize, sample_clock


def clean_log(duration: float = 2.0) -> Log:
    t = np.linspace(0.0, duration, 20001)  # 10 kHz, finer than the 1 kHz logging
    x = 0.1 - 0.02 * t
    chans = {
        "screw_position": Channel("screw_position", t, x),
        "screw_velocity": Channel("screw_velocity", t, np.full_like(t, -0.02)),
        "cylinder_pressure": Channel("cylinder_pressure", t, 5.0e6 + 1.0e6 * np.sin(2 * np.pi * t)),
        "pump_pressure": Channel("pump_pressure", t, np.full_like(t, 6.0e6)),
        "motor_torque": Channel("motor_torque", t, 20.0 + 0 * t),
        "pump_speed_setpoint": Channel("pump_speed_setpoint", t, np.full_like(t, 10.0)),
    }
    return Log(path=None, format="memory", metadata={"experiment": "dry_run", "machine": "m"}, channels=chans)


LAYER = SensorLayer(
    sensors={
        "screw_position": Sensor(resolution=1e-6),
        "screw_velocity": Sensor(noise=2e-4, resolution=1e-5),
        "cylinder_pressure": Sensor(noise=5e4, span=(0.0, 2.5e7), bits=16),
        "pump_pressure": Sensor(noise=5e4, span=(0.0, 2.5e7), bits=12, offset=4e4),
        "motor_torque": Sensor(noise=0.75, span=(-200.0, 200.0), bits=12, rate=250.0, phase=3e-4),
    },
    rate=1000.0,
    jitter=20e-6,
    drop=("screw_velocity",),
)


def test_clock_is_strictly_increasing_with_small_jitter():
    rng = np.random.default_rng(1)
    t = sample_clock(0.0, 5.0, 1000.0, 20e-6, rng)
    assert t[0] == 0.0
    d = np.diff(t)
    assert d.min() > 0
    assert 0.3e-3 < d.min() and d.max() < 1.7e-3
    dev = t - np.round(t * 1000) / 1000
    assert 10e-6 < dev.std() < 30e-6
    assert 5000 <= t.size <= 5001  # the last stamp may jitter past the end


def test_clock_jitter_clipped_keeps_order_even_when_huge():
    t = sample_clock(0.0, 1.0, 1000.0, 1.0, np.random.default_rng(0))
    assert np.all(np.diff(t) > 0)


def test_measure_rates_drop_and_metadata():
    out = measure(clean_log(), LAYER, seed=7)
    assert "screw_velocity" not in out.channels
    assert out.metadata == {"experiment": "dry_run", "machine": "m"}
    assert out["cylinder_pressure"].rate == pytest.approx(1000.0, rel=1e-3)
    assert out["motor_torque"].rate == pytest.approx(250.0, rel=1e-3)
    assert out["screw_position"].t[0] == 0.0
    for ch in out.channels.values():
        assert np.all(np.diff(ch.t) > 0)
        assert ch.t[-1] <= 2.0


def test_noise_offset_and_quantization_sizes():
    log = clean_log()
    out = measure(log, LAYER, seed=7)
    x = out["screw_position"]
    # encoder: multiples of 1 um, error at most half a count
    assert np.allclose(x.values / 1e-6, np.round(x.values / 1e-6), atol=1e-6)
    err = x.values - (0.1 - 0.02 * x.t)
    assert np.abs(err).max() <= 0.5e-6 + 1e-12
    p = out["cylinder_pressure"]
    res = p.values - (5.0e6 + 1.0e6 * np.sin(2 * np.pi * p.t))
    assert res.std() == pytest.approx(5e4, rel=0.1)
    assert abs(res.mean()) < 5e3
    lsb = 2.5e7 / (2**16 - 1)
    assert np.allclose(np.round(p.values / lsb) * lsb, p.values, rtol=0, atol=1e-6)
    pp = out["pump_pressure"]
    assert (pp.values - 6.0e6).mean() == pytest.approx(4e4, abs=6e3)
    lsb12 = 2.5e7 / (2**12 - 1)
    assert np.allclose(np.round(pp.values / lsb12) * lsb12, pp.values, rtol=0, atol=1e-6)
    assert np.min(np.diff(np.unique(pp.values))) == pytest.approx(lsb12)
    # set-point without a sensor: exact
    assert np.all(out["pump_speed_setpoint"].values == 10.0)


def test_adc_clips_at_span():
    layer = SensorLayer(sensors={"cylinder_pressure": Sensor(span=(0.0, 5.5e6), bits=12)})
    out = measure(clean_log(), layer, seed=1)
    assert out["cylinder_pressure"].values.max() == pytest.approx(5.5e6)


def test_same_seed_same_values_other_seed_other_values():
    a = measure(clean_log(), LAYER, seed=3)
    b = measure(clean_log(), LAYER, seed=3)
    c = measure(clean_log(), LAYER, seed=4)
    for name in a.channels:
        assert np.array_equal(a[name].t, b[name].t) and np.array_equal(a[name].values, b[name].values)
    assert not np.array_equal(a["cylinder_pressure"].values, c["cylinder_pressure"].values)


def test_channel_streams_are_independent_of_other_channels():
    a = measure(clean_log(), LAYER, seed=3)
    b = measure(clean_log(), SensorLayer(sensors=LAYER.sensors, rate=1000.0, jitter=20e-6), seed=3)
    assert np.array_equal(a["cylinder_pressure"].values, b["cylinder_pressure"].values)


def test_quantize_and_bad_sensors():
    assert quantize(np.array([0.26, -0.26]), 0.5).tolist() == [0.5, -0.5]
    with pytest.raises(BadInput):
        Sensor(noise=-1.0)
    with pytest.raises(BadInput):
        Sensor(bits=12)
    with pytest.raises(BadInput):
        Sensor(span=(1.0, 0.0))
    with pytest.raises(BadInput):
        SensorLayer(rate=0.0)


def test_time_stamps_on_a_microsecond_tick_print_short():
    layer = SensorLayer(sensors={}, rate=1000.0, jitter=20e-6, tick=1e-6)
    out = measure(clean_log(), layer, seed=5)
    t = out["screw_position"].t
    assert np.all(np.diff(t) > 0)
    assert all(len(repr(v).split(".")[-1]) <= 6 for v in t[:500].tolist())
    assert np.all(np.rint(t * 1e6) / 1e6 == t)


def test_hold_samples_a_step_command_without_intermediate_values():
    t = np.linspace(0.0, 1.0, 5001)
    cmd = 5.0 * (np.floor(t * 20.0 + 0.5) % 2)  # a square wave: 20 steps
    log = Log(None, "memory", {}, {"flow_valve_voltage": Channel("flow_valve_voltage", t, cmd)})
    held = measure(log, SensorLayer(sensors={"flow_valve_voltage": Sensor(hold=True)}, jitter=50e-6), seed=2)
    assert set(np.unique(held["flow_valve_voltage"].values)) == {0.0, 5.0}
    lerp = measure(log, SensorLayer(sensors={}, jitter=50e-6), seed=2)
    assert len(np.unique(lerp["flow_valve_voltage"].values)) > 2  # why commands need hold


def test_nearest_takes_the_controller_cycle_value():
    t = np.arange(1001) * 1e-3
    sp = np.floor(t * 1000.0 + 0.5)  # one value per 1 ms cycle
    log = Log(None, "memory", {}, {"pump_speed_setpoint": Channel("pump_speed_setpoint", t, sp)})
    out = measure(log, SensorLayer(sensors={"pump_speed_setpoint": Sensor(nearest=True)}, jitter=30e-6), seed=4)
    ch = out["pump_speed_setpoint"]
    assert np.array_equal(ch.values, np.round(ch.t * 1000.0))
    with pytest.raises(BadInput):
        Sensor(hold=True, nearest=True)
