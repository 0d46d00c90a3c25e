"""Simulated, measured logs of the bundled valve machine for the valve fitters' tests.

The valve simulator (imm_ident.sim.valve) runs the true machine of
examples/demo-valve-01.yaml (`truth`); `layer` is a sensor layer as a real DAQ records
it (noise, ADC quantization, a jittered clock, a constant offset on one pressure sensor);
`clean` and `measured` cache their logs per experiment and options; `fitted` caches a
fitter's fit of one measured log, so that the plot and outlier tests reuse the round
trips' fits; `RATES` are the two recordings every round trip runs at (1 kHz, and 200 Hz
with doubled noise); `write_vendor_csv` writes a log as a controller's CSV export with
its channel map.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest

from imm_ident.sim.sensors import Sensor, SensorLayer, measure

ROOT = Path(__file__).resolve().parents[2]
BAR = 1e5


def truth() -> dict:
    from imm_ident.profile import read_profile

    return read_profile(ROOT / "examples" / "demo-valve-01.yaml")


def layer(rate: float, noise_factor: float, offset_on: str) -> SensorLayer:
    """Sensors as a real DAQ: 0.3 bar noise, 14 bit over -3..207 bar, 16-bit position."""
    p = dict(noise=0.3 * BAR * noise_factor, span=(-3 * BAR, 207 * BAR), bits=14)
    sensors = {
        "screw_position": Sensor(noise=2e-6 * noise_factor, span=(0.0, 0.2), bits=16),
        "screw_velocity": Sensor(noise=3e-4 * noise_factor, resolution=1e-5),
        "line_pressure": Sensor(**p, offset=0.4 * BAR if offset_on == "line_pressure" else 0.0),
        "cylinder_pressure": Sensor(**p, offset=0.4 * BAR if offset_on == "cylinder_pressure" else 0.0),
    }
    return SensorLayer(sensors=sensors, rate=rate, jitter=0.02 / rate)


_CACHE: dict = {}


def clean(kind: str, **options):
    """A clean simulated log (cached per kind and options)."""
    from imm_ident.sim import valve

    key = (kind, tuple(sorted((k, str(v)) for k, v in options.items())))
    if key not in _CACHE:
        resp = valve.run_experiment(truth(), kind, options=options or None)
        _CACHE[key] = valve.response_to_log(resp, {"experiment": kind, "machine": "demo-valve-01"})
    return _CACHE[key]


def measured(kind: str, rate: float, offset_on: str, seed: int = 7, **options):
    noise = 1.0 if rate >= 1000 else 2.0
    key = ("measured", kind, rate, offset_on, seed, tuple(sorted((k, str(v)) for k, v in options.items())))
    if key not in _CACHE:
        _CACHE[key] = measure(clean(kind, **options), layer(rate, noise, offset_on), seed=seed)
    return _CACHE[key]


_FITS: dict = {}


def fitted(fitter, kind: str, rate: float, offset_on: str):
    """The fit of one measured log (cached: the plot test reuses the round trips' fits)."""
    key = ("fit", type(fitter).__name__, kind, rate, offset_on)
    if key not in _FITS:
        _FITS[key] = fitter.fit([measured(kind, rate, offset_on)], truth())
    return _FITS[key]


RATES = [pytest.param(1000.0, id="1kHz"), pytest.param(200.0, id="200Hz-2xnoise")]


def write_vendor_csv(log, path: Path) -> Path:
    """A controller's trace export: own column names, ms, mm, bar, ';' and decimal commas."""
    cols = {
        "Time_ms": ("time", 1e3),
        "FV.rCmd": ("flow_valve_voltage", 1.0),
        "RV.rCmd": ("relief_valve_voltage", 1.0),
        "Inj1.rPos": ("screw_position", 1e3),
        "Hyd.rLinePrs": ("line_pressure", 1 / BAR),
        "Inj1.rActPrs": ("cylinder_pressure", 1 / BAR),
    }
    t = log["screw_position"].t
    data = []
    for name, (ch, k) in cols.items():
        data.append(t * k if ch == "time" else log[ch].at(t) * k)
    arr = np.vstack(data).T
    buf = io.StringIO()
    np.savetxt(buf, arr, fmt="%.6f", delimiter=";")
    path.write_text(";".join(cols) + "\n" + buf.getvalue().replace(".", ","), encoding="utf-8")
    mp = path.with_name("vendor-map.yaml")
    mp.write_text(
        "channels:\n"
        '  flow_valve_voltage: {source: "FV.rCmd", unit: V}\n'
        '  relief_valve_voltage: {source: "RV.rCmd", unit: V}\n'
        '  screw_position: {source: "Inj1.rPos", unit: mm}\n'
        '  line_pressure: {source: "Hyd.rLinePrs", unit: bar}\n'
        '  cylinder_pressure: {source: "Inj1.rActPrs", unit: bar}\n'
        'time: {source: "Time_ms", unit: ms}\n'
        "metadata:\n"
        "  experiment: flow_valve_sweep\n"
        "  machine: demo-valve-01\n",
        encoding="utf-8",
    )
    return mp
