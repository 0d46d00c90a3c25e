"""`imm-ident plan` and `simulate --plan`: bad input, the plan file, a planned step run."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest
import yaml

from imm_ident.logs import read_log

ROOT = Path(__file__).parents[2]
START = ROOT / "recipes" / "demo-servo-01.start.yaml"
TRUTH = ROOT / "datasets" / "demo-servo-01" / "truth.yaml"


def _one_line(r):
    lines = [ln for ln in r.stderr.splitlines() if ln.startswith("error:")]
    assert r.returncode == 2, r.stderr
    assert len(lines) == 1 and "Traceback" not in r.stderr
    return lines[0]


def test_a_budget_shorter_than_any_experiment(cli, tmp_path):
    line = _one_line(cli("plan", START, "--budget", "0.2", "--out", tmp_path / "p"))
    assert "--budget 0.2 min is shorter than any experiment" in line
    assert not (tmp_path / "p").exists()


def test_limits_that_make_every_candidate_infeasible(cli, tmp_path):
    lim = tmp_path / "limits.yaml"
    lim.write_text("pressure_max: {value: 0, unit: bar}\n")
    line = _one_line(cli("plan", START, "--limits", lim, "--out", tmp_path / "p"))
    assert str(lim) in line and "pressure_max" in line and "no feasible experiment" in line


@pytest.mark.parametrize("text, what", [("stroke: {value: 2, unit: bar}\n", "unit 'bar' is a pressure, not a length"),
                                        ("strok: 0.1\n", "unknown limit 'strok'"),
                                        ("stroke: [1]\n", "expected a number")])
def test_bad_limits_files(cli, tmp_path, text, what):
    lim = tmp_path / "limits.yaml"
    lim.write_text(text)
    line = _one_line(cli("plan", START, "--limits", lim))
    assert str(lim) in line and what in line


def test_a_profile_without_the_constants_the_simulator_needs(cli, tmp_path):
    doc = yaml.safe_load(START.read_text())
    del doc["constants"]["nozzle_area"], doc["constants"]["valve_area"]
    prof = tmp_path / "bare.yaml"
    prof.write_text(yaml.safe_dump(doc))
    line = _one_line(cli("plan", prof))
    assert str(prof) in line and "constants.nozzle_area" in line and "constants.valve_area" in line


def test_out_that_is_a_file(cli, tmp_path):
    f = tmp_path / "taken"
    f.write_text("x")
    assert "not a folder" in _one_line(cli("plan", START, "--out", f))


def _plan_file(tmp_path: Path) -> Path:
    """A plan file of one dry run, as `imm-ident plan` writes one."""
    plan = {"machine": {"id": "demo-servo-01", "drive": "servo_pump"}, "constants": str(START), "fit": {},
            "plan": {"experiments": [{"step": 1, "experiment": "dry_run", "name": "dry_run_fast", "log": "step-01.mcap",
                                      "options": {"x_start": 0.15, "speed_positions": [0.15, 0.1], "speed_profile": [0.05, 0.1],
                                                  "packing_times": [0.0, 0.6], "packing_pressures": [5.0e6, 5.0e6],
                                                  "t_end": 3.0}}]}}
    path = tmp_path / "plan.yaml"
    path.write_text(yaml.safe_dump(plan))
    return path


def test_simulate_runs_a_planned_step(cli, tmp_path):
    plan = _plan_file(tmp_path)
    out = tmp_path / "step-01.mcap"
    r = cli("simulate", TRUTH, "--plan", plan, "--step", 1, "-o", out, "--seed", 3)
    assert r.returncode == 0, r.stderr
    log = read_log(out)
    assert log.experiment == "dry_run"
    x = log["screw_position"].values
    assert x[0] == pytest.approx(0.15, abs=1e-5) and x.min() < 0.001  # the planned stroke into the end stop
    assert log["screw_position"].t[-1] == pytest.approx(3.0, abs=0.01)


@pytest.mark.parametrize("args, what", [(("--step", 2), "no step 2 in the plan (it has 1)"),
                                        (("--step", 1, "-e", "dry_run"), "--experiment and --plan exclude each other"),
                                        ((), "--plan and --step go together")])
def test_simulate_plan_bad_steps(cli, tmp_path, args, what):
    plan = _plan_file(tmp_path)
    r = cli("simulate", TRUTH, "--plan", plan, *args, "-o", tmp_path / "x.mcap")
    assert what in _one_line(r)
