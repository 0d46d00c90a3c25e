"""`imm-ident validate PROFILE --log LOG...`: replay, compare, thresholds, exit codes."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET


def test_true_profile_reproduces_an_injection(run_cli, servo_data, tmp_path):
    r = run_cli("validate", servo_data / "truth.yaml", "--log", servo_data / "injection_A_fast.mcap", "--json",
            "--min-fit", "cylinder_pressure=95", "--min-fit", "screw_position=95", "--junit", tmp_path / "j.xml",
            "--plots", tmp_path / "plots")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["passed"]
    chans = {c["channel"]: c for c in out["logs"][0]["channels"]}
    for key in ("channel", "fit_percent", "rmse", "max_error", "max_error_time"):
        assert key in chans["cylinder_pressure"]
    assert chans["cylinder_pressure"]["fit_percent"] > 95
    assert chans["screw_position"]["fit_percent"] > 95
    assert chans["cylinder_pressure"]["phases"], "per-phase figures"
    cases = ET.parse(tmp_path / "j.xml").getroot().iter("testcase")
    assert {c.get("name").split()[-1] for c in cases} >= {"cylinder_pressure", "screw_position"}
    assert (tmp_path / "plots" / "injection_A_fast.png").stat().st_size > 10_000


def test_a_wrong_model_falls_below_the_threshold(run_cli, servo_data, tmp_path):
    # the same machine with a mold that resists far less: the pressures no longer match
    from imm_ident.profile import read_profile, write_profile

    prof = read_profile(servo_data / "truth.yaml")
    mold = prof["molds"]["A"]
    mold["r_no_x"]["y"] = [0.1 * y for y in mold["r_no_x"]["y"]]
    mold["r_fz"]["value"] *= 0.01
    wrong = tmp_path / "wrong.yaml"
    write_profile(wrong, prof)
    r = run_cli("validate", wrong, "--log", servo_data / "injection_A_slow.mcap", "--min-fit", "cylinder_pressure=90")
    assert r.returncode == 1, r.stdout + r.stderr
    assert "BELOW" in r.stdout and "FAIL" in r.stdout


def test_valve_machine_sweep_replay(run_cli, valve_data):
    r = run_cli("validate", valve_data / "truth.yaml", "--log", valve_data / "flow_valve_sweep_2.mcap", "--min-fit", "screw_position=95", "--json")
    assert r.returncode == 0, r.stderr
    chans = {c["channel"]: c["fit_percent"] for c in json.loads(r.stdout)["logs"][0]["channels"]}
    assert chans["screw_position"] > 95
    assert chans["line_pressure"] > 80


def test_log_of_another_machine_is_exit_2(run_cli, servo_data, valve_data):
    r = run_cli("validate", servo_data / "truth.yaml", "--log", valve_data / "flow_valve_sweep_1.mcap")
    assert r.returncode == 2
    assert "log is of machine 'demo-valve-01'" in r.stderr
    assert "Traceback" not in r.stderr


def test_threshold_for_a_channel_the_log_lacks_is_exit_2(run_cli, valve_data):
    r = run_cli("validate", valve_data / "truth.yaml", "--log", valve_data / "flow_valve_sweep_2.mcap", "--min-fit", "melt_pressure=50")
    assert r.returncode == 2
    assert "melt_pressure" in r.stderr
