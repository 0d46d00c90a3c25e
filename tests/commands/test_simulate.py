"""`imm-ident simulate` through a real subprocess and through typer's CliRunner."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from imm_ident.cli import app
from imm_ident.logs import read_log

VALVE = Path(__file__).parents[2] / "examples" / "demo-valve-01.yaml"


def test_flow_valve_sweep_to_mcap_in_machine_units(run_cli, tmp_path):
    out = tmp_path / "sweep.mcap"
    r = run_cli("simulate", str(VALVE), "--experiment", "flow_valve_sweep", "--option", "voltages=[1.0, 5.0]",
            "--units", "bar,mm", "-o", str(out))
    assert r.returncode == 0, r.stderr
    assert "wrote" in r.stdout and "Traceback" not in r.stderr
    log = read_log(out)
    assert log.experiment == "flow_valve_sweep" and log.machine == "demo-valve-01"
    assert log["screw_position"].unit == "mm" and log["line_pressure"].unit == "bar"
    # read back in SI: the ram starts at 0.14 m, and the 5 V plateau needs 4e5 Pa gauge in P_a
    assert log["screw_position"].values[0] == pytest.approx(0.14)
    pa = log["cylinder_pressure"].values[(log["screw_velocity"].values < -0.03)]
    assert np.median(pa) == pytest.approx(4e5, rel=1e-3)


def test_relief_valve_steps_to_csv_measured(run_cli, tmp_path):
    out = tmp_path / "steps.csv"
    r = run_cli("simulate", str(VALVE), "-e", "relief_valve_steps", "--duration", "4", "--seed", "7",
            "--units", "bar", "-o", str(out))
    assert r.returncode == 0, r.stderr
    header = [ln for ln in out.read_text().splitlines() if not ln.startswith("#")][0]
    assert "line_pressure [bar]" in header
    log = read_log(out)
    assert log.experiment == "relief_valve_steps"
    # the sensor layer adds noise: not the exact, constant ram position
    assert np.ptp(log["screw_position"].values) > 0
    assert log.duration == pytest.approx(4.0, abs=0.01)


def test_bad_voltage_is_one_line_exit_2(run_cli, tmp_path):
    r = run_cli("simulate", str(VALVE), "-e", "relief_valve_steps", "--option", "voltages=[1, 11]", "-o", str(tmp_path / "x.mcap"))
    assert r.returncode == 2
    assert "voltages must lie in 0-10 V" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "x.mcap").exists()


runner = CliRunner()


def invoke(*args):
    from imm_ident.cli import main

    try:
        main(list(args))
    except SystemExit as exc:
        return exc.code
    return 0


@pytest.mark.parametrize(
    "args, message",
    [
        (["-e", "dry_run"], "is not one the valve machine runs"),
        (["-e", "flow_valve_sweep", "--option", "x_start=0.05", "--option", "x_end=0.1"], "negative stroke"),
        (["-e", "flow_valve_sweep", "--duration", "-1"], "--duration must be positive"),
        (["-e", "relief_valve_steps", "--units", "furlong"], "unknown unit 'furlong'"),
        (["-e", "relief_valve_steps", "--option", "nonsense"], "expected KEY=VALUE"),
    ],
)
def test_bad_input_exit_2(tmp_path, capsys, args, message):
    code = invoke("simulate", str(VALVE), *args, "-o", str(tmp_path / "x.mcap"))
    err = capsys.readouterr().err
    assert code == 2, err
    assert message in err


def test_profile_missing_what_the_drive_needs(tmp_path, capsys):
    prof = yaml.safe_load(VALVE.read_text())
    del prof["flow_valve"]["orifice_coefficient"]
    bad = tmp_path / "p.yaml"
    bad.write_text(yaml.safe_dump(prof))
    code = invoke("simulate", str(bad), "-e", "injection", "-o", str(tmp_path / "x.csv"))
    err = capsys.readouterr().err
    assert code == 2
    assert "flow_valve.orifice_coefficient" in err and str(bad) in err


def test_cli_runner_writes_injection_csv(tmp_path):
    out = tmp_path / "cycle.csv"
    res = runner.invoke(app, ["simulate", str(VALVE), "-e", "injection", "--duration", "3", "-o", str(out)])
    assert res.exit_code == 0, res.output
    log = read_log(out)
    assert log.metadata["mold"] == "solid"
    # packing: the line ends at the packing pressure of the default program (6e6 Pa, 8e6 first)
    assert log["line_pressure"].values[-1] == pytest.approx(8e6, rel=1e-3)
