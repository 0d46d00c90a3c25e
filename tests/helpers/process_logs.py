"""The injections the filling and flow-index tests share: synthetic ones of
tests/helpers/injection.py, made once per mold, speeds and sensor set (`logs`), and the
bundled ones of datasets/demo-servo-01 (`bundled`, with `needs_dataset` to skip where
the dataset is not built).
"""

from __future__ import annotations

import functools
from pathlib import Path

import pytest

from tests.helpers.injection import injection_log, truth_profile

ROOT = Path(__file__).resolve().parents[2]
DATASET = ROOT / "datasets" / "demo-servo-01"

SENSOR = {"melt_sensor": True}
NO_SENSOR = {"melt_sensor": False, "rate": 250.0, "noise": 2.0, "velocity": False}


@functools.lru_cache(maxsize=None)
def logs(mold: str, speeds: tuple[float, ...], kind: str):
    """Injections of `mold`, one per speed of `speeds`: with the melt sensor ("sensor") or
    without it, at 250 Hz, doubled noise and no velocity channel ("nosensor"); made once."""
    kw = SENSOR if kind == "sensor" else NO_SENSOR
    prof = truth_profile()
    return tuple(injection_log(prof, mold, v, seed=11 + i, **kw) for i, v in enumerate(speeds))


needs_dataset = pytest.mark.skipif(not (DATASET / "truth.yaml").exists(), reason="datasets/demo-servo-01 not built")


def bundled(mold: str, *, drop_melt: bool = False):
    """The bundled injections of `mold` (MCAP and vendor CSV), read afresh; without the
    melt sensor if `drop_melt`."""
    from imm_ident.logs import read_log

    files = [f for f in sorted(DATASET.glob(f"injection_{mold}_*")) if f.suffix in (".mcap", ".csv")]
    lgs = [read_log(f) for f in files]
    if drop_melt:
        for lg in lgs:
            lg.channels.pop("melt_pressure", None)
    return lgs
