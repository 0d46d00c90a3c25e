"""`imm-ident schema` and `imm-ident validate PROFILE` through a real subprocess."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from xml.etree import ElementTree as ET

import pytest

from imm_ident.profile import SCHEMA_FILE, json_schema

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_shipped_schema_is_the_generated_one():
    assert json.loads(SCHEMA_FILE.read_text()) == json_schema()
    assert SCHEMA_FILE.read_text() == json.dumps(json_schema(), indent=2) + "\n"


def test_examples_point_editors_at_the_shipped_schema():
    for ex in EXAMPLES.glob("*.yaml"):
        first = ex.read_text().splitlines()[0]
        assert first == "# yaml-language-server: $schema=../imm_ident/profile/schema.json"
        assert (ex.parent / "../imm_ident/profile/schema.json").resolve() == SCHEMA_FILE.resolve()


def test_schema_command_prints_the_schema(run_cli):
    r = run_cli("schema")
    assert r.returncode == 0, r.stderr
    schema = json.loads(r.stdout)
    assert schema == json.loads(SCHEMA_FILE.read_text())
    servo = schema["$defs"]["ServoConstants"]["properties"]["screw_diameter"]
    assert "[m]" in servo["description"]
    assert schema["$defs"]["Param_m_positive"]["properties"]["unit"]["const"] == "m"


def test_examples_validate_against_the_json_schema():
    jsonschema = pytest.importorskip("jsonschema")
    from imm_ident.profile import read_profile

    schema = json.loads(SCHEMA_FILE.read_text())
    for ex in EXAMPLES.glob("*.yaml"):
        jsonschema.validate(read_profile(ex), schema)
    bad = read_profile(EXAMPLES / "demo-servo-01.yaml")
    bad["friction"]["d_c"]["unit"] = "kN"
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(bad, schema)


@pytest.mark.parametrize("name", ["demo-servo-01.yaml", "demo-valve-01.yaml"])
def test_validate_complete_example_exits_0(run_cli, name: str):
    r = run_cli("validate", EXAMPLES / name)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.strip().splitlines()
    assert len(lines) == 1 and "valid and complete for simulation" in lines[0]


def test_validate_incomplete_exits_1_and_says_what_is_missing(run_cli, tmp_path: Path):
    p = tmp_path / "p.yaml"
    text = (EXAMPLES / "demo-servo-01.yaml").read_text()
    start = text.index("pump:\n")
    end = text.index("oil:\n")
    p.write_text(text[:start] + text[end:].replace("  B:\n    # paper", "  B:\n    # (PE)\n    # paper").replace(
        "polymer: PP\n    fill_start: {value: 0.050", "polymer: PE\n    fill_start: {value: 0.050"))
    r = run_cli("validate", p, "--junit", tmp_path / "j.xml")
    assert r.returncode == 1, r.stderr
    assert r.stdout.count("\n") == 1
    assert "valid but incomplete for simulation" in r.stdout
    assert "missing pump (the whole section); molds.B.polymer: 'PE' is not in polymers" in r.stdout
    suite = ET.parse(tmp_path / "j.xml").getroot().find("testsuite")
    assert suite.get("failures") == "1"
    cases = {c.get("name"): c for c in suite.iter("testcase")}
    assert cases["schema"].find("failure") is None
    assert "pump (the whole section)" in cases["simulation-ready"].find("failure").text


def test_validate_malformed_exits_2_with_the_line(run_cli, tmp_path: Path):
    p = tmp_path / "bad.yaml"
    text = (EXAMPLES / "demo-valve-01.yaml").read_text()
    p.write_text(text.replace("damping_ratio: {value: 0.45, unit: '1'", "damping_ratio: {value: 0.45, unit: '%'"))
    line = text[: text.index("damping_ratio:")].count("\n") + 1
    r = run_cli("validate", p, "--json", "--junit", tmp_path / "j.xml")
    assert r.returncode == 2
    assert r.stderr.strip() == f"error: {p}: line {line}: relief_valve.damping_ratio.unit: wrong unit '%': expected '1'"
    out = json.loads(r.stdout)
    assert out["valid"] is False and out["errors"] == [
        {"key": "relief_valve.damping_ratio.unit", "line": line, "message": "wrong unit '%': expected '1'"}]
    suite = ET.parse(tmp_path / "j.xml").getroot().find("testsuite")
    assert suite.get("failures") == "1"
    assert "relief_valve.damping_ratio.unit" in suite.find("testcase/failure").text


def test_validate_json_of_a_valid_profile(run_cli, tmp_path: Path):
    p = tmp_path / "v.yaml"
    shutil.copy(EXAMPLES / "demo-valve-01.yaml", p)
    r = run_cli("validate", p, "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["valid"] and out["complete"] and out["drive"] == "valve" and out["missing"] == []


@pytest.mark.parametrize(
    "args, message",
    [
        (["--min-fit", "cylinder_pressure"], "bad --min-fit 'cylinder_pressure'"),
        (["--min-fit", "cylinder_pressure=120"], "PERCENT in 0..100"),
    ],
)
def test_validate_options_give_exit_2(run_cli, args: list[str], message: str):
    r = run_cli("validate", EXAMPLES / "demo-servo-01.yaml", *args)
    assert r.returncode == 2
    assert message in r.stderr and "Traceback" not in r.stderr


def test_validate_missing_file_exits_2(run_cli, tmp_path: Path):
    r = run_cli("validate", tmp_path / "nope.yaml")
    assert r.returncode == 2
    assert r.stderr.strip() == f"error: {tmp_path / 'nope.yaml'}: no such profile"


def test_validate_in_process_with_cli_runner(tmp_path: Path):
    from typer.testing import CliRunner

    from imm_ident.cli import app
    from imm_ident.profile import ProfileInvalid

    runner = CliRunner()
    r = runner.invoke(app, ["validate", str(EXAMPLES / "demo-servo-01.yaml")])
    assert r.exit_code == 0, r.output
    assert "valid and complete for simulation (demo-servo-01, servo_pump" in r.output
    bad = tmp_path / "bad.yaml"
    bad.write_text((EXAMPLES / "demo-servo-01.yaml").read_text().replace("unit: N s/m", "unit: Ns/m"))
    r = runner.invoke(app, ["validate", str(bad)])
    assert isinstance(r.exception, ProfileInvalid)  # cli.main turns it into exit 2
    assert (r.exception.key, r.exception.line) == ("friction.d_v.unit", 38)
    r = runner.invoke(app, ["schema"])
    assert r.exit_code == 0 and json.loads(r.output) == json_schema()
