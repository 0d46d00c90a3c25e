"""write_log -> read_log gives the SI values back, for random logs, units and dialects."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from imm_ident.logs import Channel, Log, read_log, write_log

UNITS = {
    "screw_position": ["m", "mm", "um", "in"],
    "screw_velocity": ["m/s", "mm/s"],
    "cylinder_pressure": ["Pa", "bar", "MPa", "psi"],
    "pump_speed": ["rev/s", "rpm", "rad/s"],
    "motor_torque": ["N m", "Nm"],
    "flow_valve_voltage": ["V", "mV"],
    "melt_temperature": ["K", "degC"],
}


@st.composite
def logs(draw):
    names = draw(st.lists(st.sampled_from(sorted(UNITS)), min_size=1, max_size=5, unique=True))
    n = draw(st.integers(3, 60))
    dt = draw(st.sampled_from([1e-3, 2e-3, 0.01]))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    chans, units = {}, {}
    for k, name in enumerate(names):
        step = 1 if k == 0 else draw(st.sampled_from([1, 1, 2, 5]))  # some slower channels
        t = np.arange(0, n, step) * dt
        scale = 10.0 ** draw(st.integers(-4, 7))
        chans[name] = Channel(name, t, rng.normal(0.0, scale, t.size))
        units[name] = draw(st.sampled_from(UNITS[name]))
    meta = {"experiment": "dry_run", "machine": draw(st.sampled_from(["m-1", "press 7", "demo-servo-01"]))}
    return Log(None, "memory", meta, chans, t0_ns=draw(st.integers(0, 2**62))), units


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=logs(), fmt=st.sampled_from(["mcap", "csv", "csv-eu"]))
def test_round_trip(tmp_path, case, fmt):
    log, units = case
    kw = {"sep": ";", "decimal": ","} if fmt == "csv-eu" else {}
    p = write_log(tmp_path / f"rt.{fmt.split('-')[0]}", log, units=units, **kw)
    back = read_log(p)
    assert back.metadata == log.metadata
    assert back.warnings == []
    assert set(back.channels) == set(log.channels)
    for name, ch in log.channels.items():
        b = back[name]
        assert b.unit == units[name]
        # values pass through one conversion to the export unit and one back; an offset
        # (degC) costs digits of the offset's size
        atol = 1e-13 * 273.15 if units[name] == "degC" else 0.0
        np.testing.assert_allclose(b.values, ch.values, rtol=1e-13, atol=atol, err_msg=name)
        t0 = min(c.t[0] for c in log.channels.values())
        np.testing.assert_allclose(b.t, ch.t - t0, atol=1e-9, err_msg=name)
