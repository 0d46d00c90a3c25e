"""The valve fitters through the real command line: files in, profile section out.

`imm-ident fit flow-valve` / `fit relief-valve` on MCAP logs written by the log writer,
and on a vendor-style CSV export (other column names, mm and bar, semicolons and
decimal commas) read through a channel map.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from tests.helpers.valve_logs import ROOT, measured, truth, write_vendor_csv

EXAMPLE = ROOT / "examples" / "demo-valve-01.yaml"


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    from imm_ident.logs import write_log

    d = tmp_path_factory.mktemp("valve")
    sweep = d / "sweep.mcap"
    relief = d / "relief.mcap"
    units = {"screw_position": "mm", "screw_velocity": "mm/s", "line_pressure": "bar", "cylinder_pressure": "bar"}
    write_log(sweep, measured("flow_valve_sweep", 1000.0, "cylinder_pressure"), units=units)
    write_log(relief, measured("relief_valve_steps", 1000.0, "none"), units=units)
    return d, sweep, relief


def fresh_profile(d: Path, name: str) -> Path:
    p = d / name
    shutil.copyfile(EXAMPLE, p)
    return p


def test_cli_flow_valve_writes_its_section(run_cli, files):
    d, sweep, _ = files
    prof = fresh_profile(d, "p_flow.yaml")
    r = run_cli("fit", "flow-valve", str(sweep), "-p", str(prof), "--json", "--plots", str(d / "plots"))
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["section"] == "flow_valve"
    assert abs(out["params"]["dead_zone_voltage"]["value"] - 1.71) < 0.05
    from imm_ident.profile import read_profile

    p = read_profile(prof)
    assert p["flow_valve"]["dead_zone_voltage"]["source"] == "fit/flow_valve"
    assert p["flow_valve"]["flow_coefficient"]["source"] == "fit/flow_valve"
    assert p["flow_valve"]["leakage_coefficient"]["stderr"] is None
    assert p["relief_valve"]["calibration"]["source"] == "given"  # only its own section
    assert any(f["subsystem"] == "flow_valve" for f in p["fits"])
    assert list((d / "plots").glob("*.png"))


def test_cli_relief_valve_text_report(cli, files):
    d, _, relief = files
    prof = fresh_profile(d, "p_relief.yaml")
    r = cli("fit", "relief-valve", str(relief), "-p", str(prof))
    code, out, err = r.returncode, r.stdout, r.stderr
    assert code == 0, err
    assert "natural_frequency" in out and "[[Parameters]]" in out
    from imm_ident.profile import read_profile

    rv = read_profile(prof)["relief_valve"]
    assert rv["calibration"]["source"] == "fit/relief_valve" and len(rv["calibration"]["x"]) == 3
    assert rv["damping_ratio"]["value"] == pytest.approx(0.45, rel=0.05)


def test_cli_wrong_log_is_exit_2(run_cli, files):
    d, sweep, _ = files
    prof = fresh_profile(d, "p_bad.yaml")
    before = prof.read_bytes()
    r = run_cli("fit", "relief-valve", str(sweep), "-p", str(prof))
    assert r.returncode == 2
    assert "relief_valve_steps" in r.stderr and "Traceback" not in r.stderr
    assert prof.read_bytes() == before


def test_vendor_csv_through_a_map(cli, tmp_path):
    from imm_ident.fitters.flow_valve import FlowValveFitter
    from imm_ident.fitters.friction_valve import ValveFrictionFitter
    from imm_ident.logs import read_log

    csv = tmp_path / "trace.csv"
    mp = write_vendor_csv(measured("flow_valve_sweep", 200.0, "cylinder_pressure"), csv)
    log = read_log(csv, channel_map=mp)
    assert log.experiment == "flow_valve_sweep"
    prof = truth()
    fv = FlowValveFitter().fit([log], prof).params
    assert abs(fv["dead_zone_voltage"].value - 1.71) < 0.05
    assert abs(fv["saturation_voltage"].value - 9.1) < 0.1
    assert abs(fv["delay"].value - 0.03) < 1 / 200
    fr = ValveFrictionFitter().fit([log], prof).params
    assert fr["coulomb_force"].value == pytest.approx(800.0, rel=0.05)
    # and through the command line with --map
    prof_path = tmp_path / "p.yaml"
    shutil.copyfile(EXAMPLE, prof_path)
    before = prof_path.read_bytes()
    r = cli("fit", "flow-valve", str(csv), "-p", str(prof_path), "--map", str(mp), "--json", "--dry")
    code, out, err = r.returncode, r.stdout, r.stderr
    assert code == 0, err
    assert abs(json.loads(out)["params"]["saturation_voltage"]["value"] - 9.1) < 0.1
    assert prof_path.read_bytes() == before  # --dry


def test_cli_friction_on_a_valve_machine_dispatches_to_the_valve_fitter(cli, files):
    d, sweep, _ = files
    prof = fresh_profile(d, "p_friction.yaml")
    r = cli("fit", "friction", str(sweep), "-p", str(prof), "--json", "--plots", str(d / "fplots"))
    code, out, err = r.returncode, r.stdout, r.stderr
    assert code == 0, err
    res = json.loads(out)
    assert res["section"] == "friction"
    assert res["params"]["coulomb_force"]["value"] == pytest.approx(800.0, rel=0.05)
    assert (d / "fplots" / "friction_valve.png").exists()
    from imm_ident.profile import read_profile

    assert read_profile(prof)["friction"]["coulomb_force"]["source"] == "fit/friction"
