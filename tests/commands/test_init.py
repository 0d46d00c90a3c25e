"""`imm-ident init`, `validate` of what it writes, and `fit` finding its profile (issue 18).

Through real subprocesses, in a fresh folder as a new user would: init writes every given
value as `value: null` with its unit, meaning and data-sheet place; validate names each
one still to fill in; filled with the bundled machines' true values, the bundled recipes'
fits and truth checks pass on it, so it holds everything the fitters and the simulator
need; `fit` without -p finds MACHINE.yaml or $IMM_IDENT_PROFILE.
"""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest
from ruamel.yaml import YAML

from imm_ident.profile import read_profile, read_unfilled
from imm_ident.profile.check import REQUIRED
from imm_ident.profile.start import given_values, starting_profile

ROOT = Path(__file__).resolve().parents[2]
VALVE_LOGS = ROOT / "datasets" / "demo-valve-01"
SERVO_LOGS = ROOT / "datasets" / "demo-servo-01"


# --- init ---------------------------------------------------------------------------------

@pytest.mark.parametrize("drive", ["valve", "servo_pump"])
def test_init_writes_machine_yaml_with_every_given_value_to_fill_in(run_cli, tmp_path: Path, drive: str):
    r = run_cli("init", "--drive", drive, "--machine", "press-7", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    prof = tmp_path / "press-7.yaml"
    assert r.stdout == "" and f"wrote press-7.yaml: " in r.stderr
    data = read_profile(prof)  # reads: a valid profile
    assert data["machine"] == {"id": "press-7", "drive": drive}
    todo = read_unfilled(prof)
    assert todo == [(g.key, g.unit) for g in given_values(drive) if g.required]
    # all of the drive's construction data, each with its unit, meaning and data-sheet place
    assert {k for k, _ in todo} >= {f"constants.{c}" for c in REQUIRED[drive]["constants"]}
    text = prof.read_text()
    for g in given_values(drive):
        if g.required:
            assert re.search(rf"# {re.escape(g.what)} \[{re.escape(g.unit)}\]\n\s+#   data sheet: ", text), g.key
    assert f"{len(todo)} given values to fill in" in r.stderr


def test_validate_names_each_value_still_to_fill_in(run_cli, tmp_path: Path):
    assert run_cli("init", "--drive", "valve", "--machine", "v1", cwd=tmp_path).returncode == 0
    r = run_cli("validate", "v1.yaml", cwd=tmp_path)
    assert r.returncode == 1
    todo = read_unfilled(tmp_path / "v1.yaml")
    assert f"{len(todo)} given value(s) still to fill in (value: null): " in r.stdout
    listed = r.stdout.split("(value: null): ")[1].split("; then to fit: ")[0].split("; ")
    assert listed == [f"{k} [{u}]" for k, u in todo]
    assert "then to fit: flow_valve.dead_zone_voltage" in r.stdout and "relief_valve (the whole section)" in r.stdout
    j = json.loads(run_cli("validate", "v1.yaml", "--json", cwd=tmp_path).stdout)
    assert j["valid"] and not j["complete"] and [u["key"] for u in j["unfilled"]] == [k for k, _ in todo]
    # filled in one by one: each filled value leaves the list
    text = (tmp_path / "v1.yaml").read_text().replace("supply_pressure: {value: null,", "supply_pressure: {value: 1.9e+7,")
    (tmp_path / "v1.yaml").write_text(text)
    r = run_cli("validate", "v1.yaml", cwd=tmp_path)
    assert r.returncode == 1 and "constants.supply_pressure" not in r.stdout and f"{len(todo) - 1} given value(s)" in r.stdout


def test_a_placeholder_is_checked_like_a_value(run_cli, tmp_path: Path):
    assert run_cli("init", "--drive", "valve", "--machine", "v1", cwd=tmp_path).returncode == 0
    p = tmp_path / "v1.yaml"
    good = p.read_text()
    p.write_text(good.replace("line_volume: {value: null, unit: m^3", "line_volume: {value: null, unit: l"))
    r = run_cli("validate", "v1.yaml", cwd=tmp_path)
    assert r.returncode == 2 and re.search(r"line \d+: constants\.line_volume\.unit: wrong unit 'l': expected 'm\^3'", r.stderr)
    p.write_text(good.replace("line_volume:", "line_volum:"))
    r = run_cli("validate", "v1.yaml", cwd=tmp_path)
    assert r.returncode == 2 and "unknown key 'line_volum' (did you mean 'line_volume'?)" in r.stderr


def test_init_never_overwrites_without_force(run_cli, tmp_path: Path):
    assert run_cli("init", "--drive", "valve", "--machine", "m", cwd=tmp_path).returncode == 0
    p = tmp_path / "m.yaml"
    p.write_text(p.read_text().replace("supply_pressure: {value: null,", "supply_pressure: {value: 1.9e+7,"))
    before = p.read_bytes()
    r = run_cli("init", "--drive", "servo_pump", "--machine", "m", cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.strip() == "error: m.yaml: exists already; pass --force to replace it"
    assert p.read_bytes() == before
    r = run_cli("init", "--drive", "servo_pump", "--machine", "m", "--force", cwd=tmp_path)
    assert r.returncode == 0 and read_profile(p)["machine"]["drive"] == "servo_pump"
    assert sorted(q.name for q in tmp_path.iterdir()) == ["m.yaml"]


def test_init_without_machine_or_output_prints_it(run_cli, tmp_path: Path):
    r = run_cli("init", "--drive", "valve", cwd=tmp_path)
    assert r.returncode == 0 and list(tmp_path.iterdir()) == []
    assert r.stdout == starting_profile("valve", "new-machine")
    r = run_cli("init", "--drive", "valve", "--machine", "x", "-o", "-", cwd=tmp_path)
    assert r.returncode == 0 and "  id: x\n" in r.stdout and list(tmp_path.iterdir()) == []


def test_init_to_a_named_file_takes_its_stem_as_the_id(run_cli, tmp_path: Path):
    r = run_cli("init", "--drive", "servo_pump", "-o", "sub/press-9.yaml", "--polymer", "PP", cwd=tmp_path)
    assert r.returncode == 2 and "cannot write beside it" in r.stderr  # no such folder: nothing made
    (tmp_path / "sub").mkdir()
    r = run_cli("init", "--drive", "servo_pump", "-o", "sub/press-9.yaml", "--polymer", "PP", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    data = read_profile(tmp_path / "sub" / "press-9.yaml")
    assert data["machine"]["id"] == "press-9"
    assert ("polymers.PP.screw_friction", "N s^n m^-(n+3)") in read_unfilled(tmp_path / "sub" / "press-9.yaml")
    assert "# melt_temperature: {value: null, unit: K, source: given}" in (tmp_path / "sub" / "press-9.yaml").read_text()


@pytest.mark.parametrize("args, message", [
    (["--drive", "hydraulic"], "--drive 'hydraulic' is not a drive (servo_pump or valve)"),
    (["--drive", "valve", "--polymer", "PP"], "--polymer: the valve machine's model uses no polymer data"),
    (["--drive", "valve", "--machine", "press 7"], "--machine 'press 7' is not an id"),
])
def test_init_bad_options_are_exit_2_one_line(run_cli, tmp_path: Path, args, message):
    r = run_cli("init", *args, cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.startswith(f"error: {message}") and r.stderr.count("\n") == 1
    assert list(tmp_path.iterdir()) == []


# --- filled in, it is all the fitters and the simulator need -------------------------------

def fill_from(profile: Path, truth: Path) -> list[str]:
    """Fill every value: null of `profile` with the true machine's value; the keys filled."""
    y = YAML()
    y.preserve_quotes = True
    data = y.load(profile.read_text())
    true = read_profile(truth)
    filled = []
    for key, _ in read_unfilled(profile):
        node, src = data, true
        *where, name = key.split(".")
        for part in where:
            node, src = node[part], src[part]
        node[name]["value"] = float(src[name]["value"])
        filled.append(key)
    with profile.open("w") as f:
        y.dump(data, f)
    return filled


@pytest.mark.parametrize("machine, drive, polymers", [("demo-valve-01", "valve", []), ("demo-servo-01", "servo_pump", ["PP"])])
def test_an_init_profile_filled_in_calibrates_the_bundled_machine(run_cli, tmp_path: Path, machine, drive, polymers):
    """The bundled recipe, its constants replaced by an init profile filled in with the true
    values: every fit runs, every truth check and the validation pass (exit 0), and no
    fit touches a given value (the pump writes back the p_voln it was given)."""
    args = ["init", "--drive", drive, "--machine", machine] + [a for p in polymers for a in ("--polymer", p)]
    assert run_cli(*args, cwd=tmp_path).returncode == 0
    start = tmp_path / f"{machine}.yaml"
    filled = fill_from(start, ROOT / "datasets" / machine / "truth.yaml")
    assert read_unfilled(start) == []
    recipe = YAML().load((ROOT / "recipes" / f"{machine}.yaml").read_text())
    recipe["constants"] = str(start)
    rel = lambda p: str((ROOT / "recipes" / p).resolve())  # noqa: E731
    recipe["fit"] = {k: [rel(p) for p in v] for k, v in recipe["fit"].items()}
    recipe["validate"]["logs"] = [rel(p) for p in recipe["validate"]["logs"]]
    recipe["truth"]["profile"] = rel(recipe["truth"]["profile"])
    recipe["output"] = str(tmp_path / "out.yaml")
    with (tmp_path / "recipe.yaml").open("w") as f:
        YAML().dump(recipe, f)
    r = run_cli("calibrate", "recipe.yaml", cwd=tmp_path)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    out = read_profile(tmp_path / "out.yaml")
    assert run_cli("validate", "out.yaml", cwd=tmp_path).returncode == 0
    for key in filled:
        node = out
        for part in key.split("."):
            node = node[part]
        assert node["source"] == "given" or (key == "pump.p_voln" and node.get("note") == "given"), key


# --- fit finds its profile ----------------------------------------------------------------

def valve_start(folder: Path) -> Path:
    p = folder / "demo-valve-01.yaml"
    shutil.copy(ROOT / "recipes" / "demo-valve-01.start.yaml", p)
    return p


def test_fit_without_p_uses_machine_yaml_in_the_current_folder(run_cli, tmp_path: Path):
    prof = valve_start(tmp_path)
    r = run_cli("fit", "friction", VALVE_LOGS / "flow_valve_sweep_1.mcap", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "profile: demo-valve-01.yaml" in r.stderr and "wrote friction into demo-valve-01.yaml" in r.stderr
    assert read_profile(prof)["friction"]["coulomb_force"]["source"] == "fit/friction"


def test_fit_without_p_uses_machine_yaml_beside_the_log(run_cli, tmp_path: Path):
    logs = tmp_path / "logs"
    logs.mkdir()
    shutil.copy(VALVE_LOGS / "flow_valve_sweep_1.mcap", logs)
    prof = valve_start(logs)
    work = tmp_path / "elsewhere"
    work.mkdir()
    r = run_cli("fit", "friction", "../logs/flow_valve_sweep_1.mcap", cwd=work)
    assert r.returncode == 0, r.stderr
    assert f"profile: {prof}" in r.stderr
    assert [f["subsystem"] for f in read_profile(prof)["fits"]] == ["friction"]


def test_fit_without_p_falls_back_to_the_environment(run_cli, tmp_path: Path):
    prof = tmp_path / "any-name.yaml"
    shutil.copy(ROOT / "recipes" / "demo-valve-01.start.yaml", prof)
    r = run_cli("fit", "friction", VALVE_LOGS / "flow_valve_sweep_1.mcap", cwd=tmp_path, env={"IMM_IDENT_PROFILE": str(prof)})
    assert r.returncode == 0, r.stderr
    assert read_profile(prof)["friction"]["coulomb_force"]["source"] == "fit/friction"
    # a profile of another machine there is refused, and left as it was
    other = tmp_path / "other.yaml"
    other.write_text(prof.read_text().replace("id: demo-valve-01", "id: press-8"))
    before = other.read_bytes()
    r = run_cli("fit", "friction", VALVE_LOGS / "flow_valve_sweep_1.mcap", cwd=tmp_path, env={"IMM_IDENT_PROFILE": str(other)})
    assert r.returncode == 2 and "is the profile of machine press-8, the logs are of demo-valve-01" in r.stderr
    assert other.read_bytes() == before
    r = run_cli("fit", "friction", VALVE_LOGS / "flow_valve_sweep_1.mcap", cwd=tmp_path, env={"IMM_IDENT_PROFILE": str(tmp_path / "none.yaml")})
    assert r.returncode == 2 and "IMM_IDENT_PROFILE=" in r.stderr and "no such profile" in r.stderr


def test_fit_without_any_profile_says_in_one_line_how_to_make_one(run_cli, tmp_path: Path):
    r = run_cli("fit", "friction", VALVE_LOGS / "flow_valve_sweep_1.mcap", cwd=tmp_path)
    assert r.returncode == 2 and r.stdout == ""
    assert r.stderr.count("\n") == 1
    assert "no demo-valve-01.yaml here or beside the logs" in r.stderr
    assert "`imm-ident init --drive servo_pump|valve --machine demo-valve-01`" in r.stderr


def test_init_then_fit_as_the_tool_is_known(run_cli, tmp_path: Path):
    """`imm-ident init`, the data-sheet values filled in, then `imm-ident fit friction log.mcap`."""
    assert run_cli("init", "--drive", "valve", "--machine", "demo-valve-01", cwd=tmp_path).returncode == 0
    fill_from(tmp_path / "demo-valve-01.yaml", VALVE_LOGS / "truth.yaml")
    shutil.copy(VALVE_LOGS / "flow_valve_sweep_1.mcap", tmp_path / "log.mcap")
    r = run_cli("fit", "friction", "log.mcap", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert read_profile(tmp_path / "demo-valve-01.yaml")["friction"]["coulomb_force"]["source"] == "fit/friction"


def test_logs_of_different_machines_in_one_fit_are_exit_2(run_cli, tmp_path: Path):
    prof = valve_start(tmp_path)
    before = prof.read_bytes()
    for extra in ([], ["-p", str(prof)]):
        r = run_cli("fit", "friction", VALVE_LOGS / "flow_valve_sweep_1.mcap", SERVO_LOGS / "dry_run_1.mcap", *extra, cwd=tmp_path)
        assert r.returncode == 2 and "logs of different machines in one fit" in r.stderr
        assert "flow_valve_sweep_1.mcap is demo-valve-01" in r.stderr and "dry_run_1.mcap is demo-servo-01" in r.stderr
    assert prof.read_bytes() == before
