"""The two process-curve files of a real Arburg machine (shared/external/real/): read,
their strokes found, and the filling fit run on the CSV with the example start profile."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from imm_ident.logs import read_log
from imm_ident.logs.geometry import for_profile, screw_area

ROOT = Path(__file__).resolve().parents[2]
REAL = ROOT.parent / "shared" / "external" / "real"
if not REAL.is_dir():
    REAL = Path("/work/shared/external/real")
CSV = REAL / "upper_workpiece_cycle_00001.csv"
CHART = REAL / "lower_workpiece_cycle_00002.txt"
MAP = ROOT / "examples" / "maps" / "arburg-uni-kassel.map.yaml"
START = ROOT / "examples" / "arburg-uni-kassel.start.yaml"


def test_the_csv_reads_with_the_example_map():
    log = read_log(CSV, channel_map=MAP)
    assert any("row index: dropped" in n for n in log.notes)
    assert "" not in log.channels and "Unnamed: 0" not in log.channels
    p = log["melt_pressure"]
    assert p.unit == "bar" and len(p) == 2048
    np.testing.assert_allclose(log["screw_volume"].values[0], 41.14374923706055e-6, rtol=1e-12)
    np.testing.assert_allclose(log["injection_flow"].values.max(), 71.84009552001953e-6, rtol=1e-12)
    assert log["screw_volume"].t[-1] == pytest.approx(20.47, abs=1e-6)
    assert log.experiment == "injection" and log.mold == "upper-workpiece"
    assert {"injection_pressure_target", "state"} <= set(log.channels)  # unmapped columns kept


def test_the_measurement_chart_reads_natively():
    log = read_log(CHART)
    assert log.format == "Arburg MeasurementChart"
    assert log.metadata["machine no."] == "265995" and log.metadata["sampling rate"] == "0.0300"
    # units from its unit row, names from its code row (the alias table knows Arburg's codes)
    assert log["melt_pressure"].source == "p3001I (Einspritzdruck, Ist)"
    np.testing.assert_allclose(log["melt_pressure"].values[:3], np.array([55, 57, 59]) * 1e5)
    np.testing.assert_allclose(log["screw_volume"].values[0], 117.5e-6)
    np.testing.assert_allclose(log["injection_flow"].values[0], 52.2e-6)
    assert log["p3001S"].unit == "bar"
    assert len(log["screw_volume"]) == 498 and log["screw_volume"].rate == pytest.approx(1 / 0.03)


def test_a_map_may_name_the_charts_codes():
    log = read_log(CHART, channel_map={"channels": {"cylinder_pressure": {"source": "p3001I"}}})
    assert "cylinder_pressure" in log.channels and "melt_pressure" not in log.channels


@pytest.mark.parametrize("path, args", [(CSV, ("--map", str(MAP))), (CHART, ())])
def test_inspect_shows_the_strokes(run_cli, path, args):
    r = run_cli("inspect", str(path), *args)
    assert r.returncode == 0, r.stderr
    assert "injection stroke" in r.stdout and "pull-back" in r.stdout  # injecting, then dosing
    first = next(line for line in r.stdout.splitlines() if line.strip().startswith("injection stroke"))
    assert float(first.split()[2]) < 0.1  # the shot starts the file


def test_the_profile_turns_volumes_into_positions():
    log = read_log(CSV, channel_map=MAP)
    (seen,) = for_profile([log], {"constants": {"screw_diameter": {"value": 0.04, "unit": "m"}}})
    a = screw_area(0.04)
    np.testing.assert_allclose(seen["screw_position"].values, log["screw_volume"].values / a)
    np.testing.assert_allclose(seen["screw_velocity"].values, -log["injection_flow"].values / a)
    inj = seen["injection_flow"].values > 1e-6
    assert (seen["screw_velocity"].values[inj] < 0).all()  # injecting: v_s < 0 (logs.md)
    assert "screw_position" not in log.channels  # the log itself is left as read


def test_fit_filling_on_the_real_csv_runs_to_a_report(run_cli, tmp_path):
    prof = tmp_path / "arburg.yaml"
    shutil.copy(START, prof)
    r = run_cli("fit", "filling", str(CSV), "--map", str(MAP), "-p", str(prof))
    assert r.returncode in (0, 1), r.stderr
    assert "Traceback" not in r.stderr
    assert "[[Fit: filling -> molds.upper-workpiece]]" in r.stdout
    assert "r_no_x" in r.stdout and "[[Warnings]]" in r.stdout
