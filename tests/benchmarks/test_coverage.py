"""benchmarks/stderr_coverage.py: draws recorded with other noise, calibrated, cached, tabulated."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def load_benchmark():
    # loaded under another name: `coverage` is also an installed package's
    spec = importlib.util.spec_from_file_location("coverage_benchmark", ROOT / "benchmarks" / "stderr_coverage.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_summary_counts_points_within_two_stderr():
    cov = load_benchmark()
    results = [
        {"machine": "m", "draw": "draw-01", "params": [{"key": "a", "passed": True, "points": [(1.1, 1.0, 0.1)]},
                                                       {"key": "c", "passed": None, "points": [(2.0, 2.0, 0.1), (2.5, 2.0, 0.1)]}]},
        {"machine": "m", "draw": "draw-02", "params": [{"key": "a", "passed": False, "points": [(1.3, 1.0, 0.1)]},
                                                       {"key": "c", "passed": None, "points": [(2.1, 2.0, None)]}]},
    ]
    rows = {r["param"]: r for r in cov.summarise(results)}
    assert rows["a"]["draws"] == 2 and rows["a"]["within_share"] == 0.5
    assert rows["a"]["coverage"] == 0.5  # |0.1| <= 0.2 covered, |0.3| not
    assert rows["a"]["median_z"] == pytest.approx(2.0) and rows["a"]["worst_z"] == pytest.approx(3.0)
    # a curve pools its knots; a knot without stderr counts for no coverage
    assert rows["c"]["points"] == 2 and rows["c"]["coverage"] == 0.5 and math.isnan(rows["c"]["within_share"])


@pytest.mark.slow
def test_draws_are_other_noise_calibrated_and_cached(tmp_path, monkeypatch):
    cov = load_benchmark()
    results = cov.run(["demo-valve-01"], 2, tmp_path, jobs=1, fresh=False, fits=("relief-valve",))
    assert [r["draw"] for r in results] == ["draw-01", "draw-02"]
    for r in results:
        assert r["fits"] == {"relief-valve": {"ok": True, "error": None}}
        keys = {p["key"] for p in r["params"]}
        assert {"relief_valve.delay", "relief_valve.natural_frequency", "relief_valve.calibration"} <= keys
        assert not any(k.startswith("flow_valve.") for k in keys)  # only what the fit writes
    delay = [next(p for p in r["params"] if p["key"] == "relief_valve.delay")["points"][0] for r in results]
    assert delay[0][0] != delay[1][0]  # other noise, other values
    assert all(d[1] == 0.02 and d[2] > 0 for d in delay)
    # the draw's logs are the bundled files' names and formats, not their bytes
    bundled = ROOT / "datasets" / "demo-valve-01"
    for name in ("relief_valve_steps_2V.csv", "relief_valve_steps_5V.mcap"):
        drawn = tmp_path / "demo-valve-01" / "draw-01" / "demo-valve-01" / name
        assert drawn.exists() and drawn.read_bytes() != (bundled / name).read_bytes()
    # a second run calibrates nothing: the draws come from the cache
    monkeypatch.setattr(cov, "calibrate_draw", lambda folder: pytest.fail(f"calibrated {folder} again"))
    assert cov.run(["demo-valve-01"], 2, tmp_path, jobs=1, fresh=False, fits=("relief-valve",)) == results
