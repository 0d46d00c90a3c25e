"""The valve fitters' shared log handling (imm_ident.fitters.core.valve_logs)."""

from __future__ import annotations

import numpy as np

from imm_ident.fitters.core.valve_logs import on_common_grid
from imm_ident.logs.model import Channel, Log


def test_common_grid_keeps_the_fastest_channels_samples():
    """Stamps at 100.01 Hz (a logger's clock 100 ppm off, or 100 Hz stamps with jitter
    whose median step the microsecond rounding puts at 9999 us, as on a zoo machine),
    with jitter: a uniform grid at the median rate slides against them. The fastest channel must
    come back as logged (a 24 Hz swing keeps its amplitude), the slower one interpolated
    onto its stamps."""
    rng = np.random.default_rng(3)
    n = 2601
    t = np.round(np.arange(n) * 0.009999 + rng.normal(0.0, 3e-5, n), 6)
    t[0] = 0.0
    p = 1e6 * np.sin(2 * np.pi * 24.0 * t)
    ts = np.arange(0.0, 25.99 + 1e-9, 0.05)
    log = Log(path=None, format="memory", metadata={}, channels={
        "line_pressure": Channel("line_pressure", t, p),
        "relief_valve_voltage": Channel("relief_valve_voltage", ts, ts / 26.0),
    })
    grid, d = on_common_grid(log, ["relief_valve_voltage", "line_pressure"])
    keep = (t >= ts[0]) & (t <= ts[-1])
    np.testing.assert_array_equal(grid, t[keep])
    np.testing.assert_array_equal(d["line_pressure"], p[keep])
    np.testing.assert_allclose(d["relief_valve_voltage"], grid / 26.0, atol=1e-12)
