"""`imm-ident plan PROFILE [--have LOG...]` (cli.md, issue 16): the experiments that would
determine the machine's parameters, chosen by the Fisher information of the simulator's
output sensitivities (`imm_ident.plan`)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Optional

import typer


def plan(
    profile: Annotated[Path, typer.Argument(help="Machine profile (YAML): a starting profile is enough.", show_default=False)],
    have: Annotated[
        Optional[list[Path]],
        typer.Option("--have", help="A log already recorded on the machine (repeatable): its information is counted."),
    ] = None,
    limits: Annotated[
        Optional[Path],
        typer.Option("--limits", help="YAML of the machine's limits: stroke, speed_max, pressure_max, pump_speed_max, "
                                      "torque_max (servo); flow_voltage_max, relief_voltage_max, stroke (valve); each a "
                                      "number in SI or {value, unit}."),
    ] = None,
    budget: Annotated[float, typer.Option("--budget", help="Machine time for the plan [min].")] = 60.0,
    criterion: Annotated[str, typer.Option("--criterion", help="d: maximise det of the information; a: minimise the trace of its inverse.")] = "d",
    out: Annotated[Optional[Path], typer.Option("--out", help="Folder of the plan file (default: MACHINE-plan/).")] = None,
    map_file: Annotated[Optional[Path], typer.Option("--map", help="Channel map for the --have logs.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="The plan as JSON on stdout.")] = False,
) -> int:
    """Plan the experiments that determine the machine's parameters; write a plan file."""
    import json
    import sys

    from imm_ident.commands.simulate import _read_profile
    from imm_ident.errors import BadInput, ProfileError
    from imm_ident.logs import read_logs
    from imm_ident.plan import make_plan
    from imm_ident.plan.sheet import plan_text, write_plan

    prof = _read_profile(profile)
    drive = (prof.get("machine") or {}).get("drive")
    if drive not in ("servo_pump", "valve"):
        raise ProfileError(f"machine.drive is '{drive}', expected servo_pump or valve", path=profile)
    _check_constants(prof, profile)
    if not budget > 0:
        raise BadInput(f"--budget must be positive, got {budget} min")
    out_dir = out if out is not None else Path(f"{(prof.get('machine') or {}).get('id') or profile.stem}-plan")
    if out_dir.exists() and not out_dir.is_dir():
        raise BadInput("--out: exists and is not a folder", path=out_dir)
    lim = read_limits(limits) if limits is not None else {}
    logs = read_logs(have or [], channel_map=map_file)
    machine_id = str((prof.get("machine") or {}).get("id", ""))
    for log in logs:
        other = log.metadata.get("machine")
        if other and machine_id and other != machine_id:
            raise BadInput(f"a log of machine '{other}', the profile is of '{machine_id}'", path=log.path)
        if not log.metadata.get("experiment"):
            raise BadInput("no experiment in the log's metadata (logs.md)", path=log.path)

    def progress(text: str) -> None:
        print(f"plan: {text}", file=sys.stderr)

    result = make_plan(prof, have=logs, limits=lim, budget_s=budget * 60.0, criterion=criterion.lower(),
                       limits_path=str(limits) if limits else "--limits", progress=progress)
    target = write_plan(result, out_dir, profile, [(Path(p), log.metadata) for p, log in zip(have or [], logs)])
    if as_json:
        typer.echo(json.dumps(result.to_json(), indent=2))
    else:
        typer.echo(plan_text(result))
    print(f"wrote {target} ({sum(result.seconds.values()):.1f} s: {result.candidates} candidates)", file=sys.stderr)
    return 0


def _check_constants(prof: dict, path: Path) -> None:
    """The construction data the simulator needs: a profile without them cannot be planned for."""
    from imm_ident import registry
    from imm_ident.errors import ProfileError
    from imm_ident.fitters.core.access import has_value

    entry = registry.drive(prof["machine"]["drive"])
    missing = [f"constants.{k}" for k in entry.requires["constants"] if not has_value(prof, f"constants.{k}")]
    if missing:
        raise ProfileError(f"missing the constants the simulator needs: {', '.join(missing)}", path=path)


def read_limits(path: Path) -> dict[str, float]:
    """`--limits` YAML: {name: number [SI] | {value, unit}}, checked; SI values."""
    from ruamel.yaml import YAML
    from ruamel.yaml.error import YAMLError

    from imm_ident.errors import BadInput
    from imm_ident.logs.units import lookup, to_si

    known = {"stroke": "length", "speed_max": "velocity", "pressure_max": "pressure", "pump_speed_max": "speed",
             "torque_max": "torque", "flow_voltage_max": "voltage", "relief_voltage_max": "voltage"}
    if not path.is_file():
        raise BadInput("no such limits file", path=path)
    try:
        doc: Any = YAML(typ="safe").load(path.read_text())
    except YAMLError as exc:
        raise BadInput(f"not readable as YAML: {str(exc).splitlines()[0]}", path=path) from None
    if not isinstance(doc, dict):
        raise BadInput("limits are a mapping of name: value", path=path)
    out: dict[str, float] = {}
    for key, raw in doc.items():
        if key not in known:
            raise BadInput(f"unknown limit '{key}' (one of: {', '.join(known)})", path=path)
        unit = None
        if isinstance(raw, dict):
            unit, raw = raw.get("unit"), raw.get("value")
        try:
            v = float(raw)
        except (TypeError, ValueError):
            raise BadInput(f"limit '{key}': expected a number, got {raw!r}", path=path) from None
        if unit is not None:
            u = lookup(str(unit))
            if u is None:
                raise BadInput(f"limit '{key}': unknown unit '{unit}'", path=path)
            if u.kind != known[key]:
                raise BadInput(f"limit '{key}': unit '{unit}' is a {u.kind}, not a {known[key]}", path=path)
            v = float(to_si(v, u))
        out[key] = v
    return out
