"""`imm-ident refine`: bad input is exit 2 with one line naming it and the profile
untouched; a refinement writes `source: fit/refine` and a `fits` record."""

from __future__ import annotations

import hashlib
import shutil

import pytest


def _sha(path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture
def valve_profile(tmp_path, valve_data):
    """The valve machine's true profile with its orifice coefficient 8 % off."""
    text = (valve_data / "truth.yaml").read_text()
    old = "orifice_coefficient: {value: 2.0e-7"
    assert old in text
    path = tmp_path / "demo-valve-01.yaml"
    path.write_text(text.replace(old, "orifice_coefficient: {value: 2.16e-7"))
    return path


def _one_error_line(r, *needles):
    assert r.returncode == 2, (r.returncode, r.stderr)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), r.stderr
    for n in needles:
        assert n in lines[0], lines[0]


def test_unknown_params_key_is_exit_2_naming_it(cli, valve_profile, valve_data):
    before = _sha(valve_profile)
    r = cli("refine", valve_profile, valve_data / "flow_valve_sweep_1.mcap", "--params", "flow_valve.orifice_coefficient,friction.nope")
    _one_error_line(r, "friction.nope")
    assert _sha(valve_profile) == before


def test_logs_of_another_machine_are_exit_2_naming_the_log(cli, valve_profile, servo_data):
    before = _sha(valve_profile)
    r = cli("refine", valve_profile, servo_data / "dry_run_1.mcap", "--params", "flow_valve.orifice_coefficient")
    _one_error_line(r, "dry_run_1.mcap", "demo-servo-01")
    assert _sha(valve_profile) == before


def test_a_profile_the_simulator_cannot_run_is_exit_2_naming_what_it_lacks(cli, tmp_path, repo_root, servo_data):
    start = tmp_path / "demo-servo-01.yaml"
    shutil.copy(repo_root / "recipes" / "demo-servo-01.start.yaml", start)
    before = _sha(start)
    r = cli("refine", start, servo_data / "dry_run_1.mcap")
    _one_error_line(r, str(start), "the simulator needs", "friction")
    assert _sha(start) == before


def test_refine_writes_fit_refine_and_a_fits_record(run_cli, valve_profile, valve_data, tmp_path):
    from imm_ident.profile import read_profile

    r = run_cli("refine", valve_profile, valve_data / "flow_valve_sweep_1.mcap", "--params", "flow_valve.orifice_coefficient",
                "--json", "--plots", tmp_path / "plots")
    assert r.returncode == 0, r.stderr
    assert list((tmp_path / "plots").glob("*.png"))  # the log replayed by the refined profile
    import json

    out = json.loads(r.stdout)
    got = read_profile(valve_profile)
    node = got["flow_valve"]["orifice_coefficient"]
    assert node["source"] == "fit/refine" and node["stderr"] > 0
    assert node["value"] == pytest.approx(out["params"]["flow_valve.orifice_coefficient"]["value"])
    assert abs(node["value"] - 2.0e-7) < abs(2.16e-7 - 2.0e-7) / 4  # most of the 8 % taken back
    assert got["fits"][-1]["subsystem"] == "refine"
    assert got["fits"][-1]["logs"][0]["path"].endswith("flow_valve_sweep_1.mcap")
    costs = out["cost"]
    log = next(iter(costs["after"]))
    assert sum(c["cost"] for c in costs["after"][log].values()) < sum(c["cost"] for c in costs["before"][log].values())
