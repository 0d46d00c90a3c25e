"""`imm-ident validate PROFILE [--log LOG...]` (cli.md).

Without logs: the static check of profile.md (every key known, units, physical ranges,
with the line of each problem) and the consistency check a simulator needs (every
parameter the drive's model uses is present; a mold names a polymer that exists).
One verdict line on stdout; exit 0 valid and complete, 1 valid but incomplete for
simulation, 2 malformed. With logs (simulate and compare): not implemented yet.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Optional

import typer


def validate(
    profile: Annotated[Path, typer.Argument(help="The machine profile (YAML) to check.", show_default=False)],
    logs: Annotated[Optional[list[Path]], typer.Option("--log", help="A log to simulate and compare with (repeatable).")] = None,
    channel_map: Annotated[Optional[Path], typer.Option("--map", help="Channel map (logs.md) applied to every log.")] = None,
    plots: Annotated[Optional[Path], typer.Option("--plots", help="Write PNG figures of the comparison into this folder.")] = None,
    junit: Annotated[Optional[Path], typer.Option("--junit", help="Also write the checks as a JUnit XML file.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as JSON instead of the verdict line.")] = False,
    min_fit: Annotated[
        Optional[list[str]],
        typer.Option("--min-fit", metavar="CHANNEL=PERCENT", help="Least fit percent for a channel (repeatable)."),
    ] = None,
) -> int:
    """Check PROFILE: is it well-formed, and complete enough to simulate its machine?"""
    from imm_ident.errors import NotImplementedYet

    thresholds = parse_min_fit(min_fit or [])
    if logs:
        raise NotImplementedYet("validate --log (simulate and compare with logs) is not implemented yet")
    del channel_map, plots, thresholds  # used only with logs

    result = check_profile(profile)
    if junit is not None:
        write_junit(junit, result)
    if as_json:
        import json

        typer.echo(json.dumps(result, indent=2))
    if result["errors"]:
        from imm_ident.profile import ProfileInvalid, ProfileIssue

        raise ProfileInvalid([ProfileIssue(e["key"], e["line"], e["message"]) for e in result["errors"]], path=profile)
    if not as_json:
        typer.echo(result["verdict"])
    return 0 if result["complete"] else 1


def parse_min_fit(items: list[str]) -> dict[str, float]:
    """`CHANNEL=PERCENT` options as {channel: percent}; BadInput on a malformed one."""
    from imm_ident.errors import BadInput

    out: dict[str, float] = {}
    for item in items:
        name, sep, pct = item.partition("=")
        try:
            value = float(pct)
        except ValueError:
            value = float("nan")
        if not sep or not name.strip() or not (0.0 <= value <= 100.0):
            raise BadInput(f"bad --min-fit '{item}': expected CHANNEL=PERCENT with PERCENT in 0..100")
        out[name.strip()] = value
    return out


def check_profile(path: Path) -> dict[str, Any]:
    """The static and consistency checks of one profile, as a JSON-ready mapping.

    Keys: profile, valid, complete, drive, errors (key, line, message), missing, verdict.
    A file that cannot be read at all raises ProfileError.
    """
    from imm_ident.profile import ProfileInvalid, missing_for_simulation, read_profile

    out: dict[str, Any] = {"profile": str(path), "valid": False, "complete": False, "drive": None,
                           "errors": [], "missing": [], "verdict": ""}
    try:
        plain = read_profile(path)
    except ProfileInvalid as exc:
        out["errors"] = [i.to_json() for i in exc.issues]
        out["verdict"] = f"{path}: malformed: {exc.message}"
        return out
    out["valid"] = True
    out["drive"] = plain["machine"]["drive"]
    missing = missing_for_simulation(plain)
    out["missing"] = missing
    out["complete"] = not missing
    polymers, molds = len(plain.get("polymers") or {}), len(plain.get("molds") or {})
    what = f"{plain['machine']['id']}, {out['drive']}, {polymers} polymer(s), {molds} mold(s), {len(plain.get('fits') or [])} fit(s)"
    if missing:
        out["verdict"] = f"{path}: valid but incomplete for simulation ({what}): missing {'; '.join(missing)}"
    else:
        out["verdict"] = f"{path}: valid and complete for simulation ({what})"
    return out


def write_junit(path: Path, result: dict[str, Any]) -> None:
    """Two test cases, `schema` and `simulation-ready`, in a JUnit XML file."""
    from xml.etree import ElementTree as ET

    suite = ET.Element("testsuite", name="imm-ident validate", tests="2")
    failures = 0
    case = ET.SubElement(suite, "testcase", classname=str(result["profile"]), name="schema")
    if result["errors"]:
        failures += 1
        text = "\n".join(f"line {e['line']}: {e['key']}: {e['message']}" for e in result["errors"])
        ET.SubElement(case, "failure", message=f"{len(result['errors'])} problem(s)").text = text
    case = ET.SubElement(suite, "testcase", classname=str(result["profile"]), name="simulation-ready")
    if not result["valid"]:
        ET.SubElement(case, "skipped", message="profile is malformed")
    elif result["missing"]:
        failures += 1
        ET.SubElement(case, "failure", message=f"missing {len(result['missing'])} item(s)").text = "\n".join(result["missing"])
    suite.set("failures", str(failures))
    ET.ElementTree(suite).write(path, encoding="utf-8", xml_declaration=True)
