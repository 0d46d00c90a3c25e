"""`imm-ident simulate PROFILE --experiment KIND -o LOG` (cli.md): run the model, write a log.

Runs the simulator of the profile's `machine.drive` as its registry entry names it
(`imm_ident.registry`: `simulate_valve` runs `imm_ident.sim.valve`, `simulate_servo`
`imm_ident.sim.servo`), on the experiments the entry lists. The log is written by
`imm_ident.logs.write_log` (MCAP or CSV by the suffix of LOG) with the experiment's
metadata of logs.md; `--units` converts channels from SI on writing.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, Optional

import typer

from imm_ident import registry
from imm_ident.commands import parse_key_values as parse_options  # KEY=VALUE experiment settings

VALVE_KINDS = registry.drive("valve").experiments
SERVO_KINDS = registry.drive("servo_pump").experiments


def simulate(
    profile: Annotated[Path, typer.Argument(help="Machine profile (YAML, profile.md) to simulate.", show_default=False)],
    output: Annotated[Path, typer.Option("-o", "--output", help="Log to write: NAME.mcap or NAME.csv.", show_default=False)],
    experiment: Annotated[
        Optional[str],
        typer.Option(
            "--experiment",
            "-e",
            help="Experiment of logs.md: flow_valve_sweep, relief_valve_steps, injection (valve machine); "
            "dry_run, melt_cushion, injection (servo machine).",
            show_default=False,
        ),
    ] = None,
    mold: Annotated[Optional[str], typer.Option("--mold", help="Mold id (profile `molds`), for injection.")] = None,
    polymer: Annotated[Optional[str], typer.Option("--polymer", help="Polymer id (profile `polymers`).")] = None,
    units: Annotated[
        Optional[str],
        typer.Option(
            "--units",
            help="Units to write instead of SI, comma separated, e.g. 'bar,mm,rpm': each applies to every "
            "channel of its kind (a length unit also sets the velocity, mm -> mm/s).",
        ),
    ] = None,
    duration: Annotated[Optional[float], typer.Option("--duration", help="Length of the whole run in seconds (default: the experiment's own).")] = None,
    seed: Annotated[
        Optional[int],
        typer.Option("--seed", help="Record through the bundled datasets' sensor layer (noise, ADC, clock jitter) with this seed; without it the log is exact."),
    ] = None,
    option: Annotated[
        Optional[list[str]],
        typer.Option("--option", help="Experiment option KEY=VALUE (YAML value), e.g. --option flow_voltage=2; repeatable."),
    ] = None,
    plan: Annotated[Optional[Path], typer.Option("--plan", help="A plan file of `imm-ident plan`: run its step --step.")] = None,
    step: Annotated[Optional[int], typer.Option("--step", help="The step of --plan to run (1, 2, ...).")] = None,
) -> int:
    """Simulate one experiment on the machine of PROFILE and write it as a log."""
    import sys

    from imm_ident.errors import BadInput

    options = parse_options(option or [])
    if plan is not None or step is not None:
        if plan is None or step is None:
            raise BadInput("--plan and --step go together")
        if experiment is not None:
            raise BadInput("--experiment and --plan exclude each other: the plan's step names the experiment")
        from imm_ident.plan.sheet import read_step

        planned = read_step(plan, step)
        experiment = planned["experiment"]
        mold = mold or planned.get("mold")
        polymer = polymer or planned.get("polymer")
        options = {**planned.get("options", {}), **options}
    elif experiment is None:
        raise BadInput("give --experiment KIND (or --plan PLAN --step N)")
    result = run_simulation(profile, experiment, mold=mold, polymer=polymer, duration=duration, seed=seed, options=options)
    from imm_ident.logs import write_log

    unit_map = parse_units(units, list(result.channels))
    write_log(output, result, units=unit_map)
    typer.echo(
        f"wrote {output}: {experiment} on {result.metadata.get('machine', '?')}, "
        f"{result.duration:.3f} s, channels {', '.join(result.channels)}"
    )
    if seed is None:
        print("note: exact signals (no sensor layer); pass --seed N for measured-looking ones", file=sys.stderr)
    return 0


def parse_units(text: str | None, channels: list[str]) -> dict[str, str] | None:
    """'bar,mm,rpm' to {channel: unit} for the channels of each unit's kind."""
    if not text:
        return None
    from imm_ident.errors import BadInput
    from imm_ident.logs.units import channel_kind, lookup

    by_kind: dict[str, str] = {}
    for sym in (s.strip() for s in text.split(",")):
        if not sym:
            continue
        u = lookup(sym)
        if u is None:
            raise BadInput(f"--units: unknown unit '{sym}'")
        by_kind[u.kind] = sym
    if "length" in by_kind and "velocity" not in by_kind and lookup(by_kind["length"] + "/s") is not None:
        by_kind["velocity"] = by_kind["length"] + "/s"
    return {ch: by_kind[channel_kind(ch)] for ch in channels if channel_kind(ch) in by_kind}


def _read_profile(path: Path) -> dict:
    """The profile as a plain dict (imm_ident.profile.read_profile checks it fully)."""
    from imm_ident.errors import ProfileError

    if not path.is_file():
        raise ProfileError("no such profile file", path=path)
    try:
        from imm_ident.profile import read_profile
    except ImportError:  # pragma: no cover - only before the profile layer exists
        from ruamel.yaml import YAML, YAMLError

        try:
            data = YAML(typ="safe").load(path.read_text())
        except YAMLError as exc:
            raise ProfileError(f"not readable as YAML: {str(exc).splitlines()[0]}", path=path) from None
        if not isinstance(data, dict):
            raise ProfileError("not a profile (expected a mapping)", path=path)
        return data
    return read_profile(path)


def run_simulation(
    profile: Path,
    experiment: str,
    *,
    mold: str | None = None,
    polymer: str | None = None,
    duration: float | None = None,
    seed: int | None = None,
    options: dict[str, Any] | None = None,
):
    """Read the profile, run the experiment on its drive's simulator; returns a `Log` (SI, gauge)."""
    from imm_ident.errors import BadInput, ProfileError

    prof = _read_profile(profile)
    drive = (prof.get("machine") or {}).get("drive")
    machine_id = str((prof.get("machine") or {}).get("id", ""))
    try:
        entry = registry.drive(drive)
    except KeyError:
        raise ProfileError(f"machine.drive is '{drive}', expected {' or '.join(registry.drive_names())}", path=profile) from None
    if experiment not in entry.experiments:
        raise BadInput(f"--experiment '{experiment}' is not one the {drive} machine runs ({', '.join(entry.experiments)})")
    if duration is not None and not duration > 0:
        raise BadInput(f"--duration must be positive, got {duration} s")
    try:
        from imm_ident.profile import missing_for_simulation
    except ImportError:  # pragma: no cover
        missing = []
    else:
        missing = missing_for_simulation(prof)
    if not entry.molds:  # a model without the filling model needs no mold or polymer
        missing = [m for m in missing if not m.startswith(("molds", "polymers"))]
    if missing:
        raise ProfileError(f"missing what the {drive} model needs: {', '.join(missing)}", path=profile)
    opts = dict(options or {})
    if duration is not None:
        opts["duration"] = duration
    metadata = {"experiment": experiment, "machine": machine_id}
    try:
        log = registry.load(entry.simulate)(prof, experiment, mold=mold, polymer=polymer, options=opts, metadata=metadata)
    except ProfileError as exc:
        if exc.path is not None:
            raise
        raise ProfileError(exc.message, path=profile) from None
    if seed is not None:
        log = _measure(log, drive, seed)
    return log


def simulate_valve(prof: dict, experiment: str, *, mold: str | None, polymer: str | None, options: dict, metadata: dict):
    """The valve machine's run of `experiment` (`imm_ident.sim.valve`) as a `Log`."""
    from imm_ident.sim.valve import response_to_log, run_experiment

    resp = run_experiment(prof, experiment, options=options)
    if experiment == "injection":
        # the thesis' packing phase presses against an already solid mold (6.1.4)
        metadata["mold"] = mold or "solid"
        metadata["polymer"] = polymer or "unspecified"
    else:
        metadata.update({k: v for k, v in (("mold", mold), ("polymer", polymer)) if v})
    return response_to_log(resp, metadata)


def simulate_servo(prof: dict, experiment: str, *, mold: str | None, polymer: str | None, options: dict, metadata: dict):
    """The servo-pump machine's run of `experiment` (`imm_ident.sim.servo`) as a `Log`."""
    from imm_ident.logs.model import Log
    from imm_ident.sim import servo

    resp = servo.run_experiment(prof, experiment, mold=mold, polymer=polymer, options=options or None)
    metadata.update({k: v for k, v in (("mold", mold), ("polymer", polymer)) if v})
    if isinstance(resp, Log):
        resp.metadata.update({k: v for k, v in metadata.items() if k not in resp.metadata})
        return resp
    return servo.response_to_log(resp, metadata)


def _measure(log, drive: str, seed: int):
    """Record the clean log through the sensor layer of the bundled datasets (the drive's
    registry entry names it)."""
    from imm_ident.sim.sensors import measure

    return measure(log, registry.load(registry.drive(drive).sensors), seed=int(seed))
