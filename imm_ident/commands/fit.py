"""`imm-ident fit SUBSYSTEM LOG... [-p PROFILE]` (cli.md, fitters.md).

Reads the logs and the profile, runs the subsystem's fitter, prints its report (or JSON),
draws its plots, and merges its section plus a `fits` record into the profile
atomically. A failed fit (exit 1) or bad input (exit 2) leaves the profile untouched.
Without `-p` the profile is MACHINE.yaml, MACHINE the logs' machine id, in the current
folder or beside a log, else `$IMM_IDENT_PROFILE` (`find_profile`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from imm_ident.commands import parse_key_values as parse_options  # KEY=VALUE fitter settings
from imm_ident.registry import fitter_names

SUBSYSTEMS = fitter_names()  # the registry's fitters (imm_ident/registry.py)


def fit(
    subsystem: Annotated[str, typer.Argument(help=f"What to fit: {', '.join(SUBSYSTEMS)}.", show_default=False)],
    logs: Annotated[list[Path], typer.Argument(help="Logs (MCAP or CSV) of the experiment the fitter needs.", show_default=False)],
    profile: Annotated[
        Optional[Path],
        typer.Option("-p", "--profile", show_default=False,
                     help="Profile holding the constants; the fit is merged into it. Default: MACHINE.yaml (the logs' "
                          "machine id) in the current folder or beside the logs, else $IMM_IDENT_PROFILE."),
    ] = None,
    channel_map: Annotated[Optional[Path], typer.Option("--map", help="Channel map (logs.md) applied to every log.")] = None,
    plots: Annotated[Optional[Path], typer.Option("--plots", help="Write PNG figures of the fit into this folder.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as JSON instead of the text report.")] = False,
    polymer: Annotated[Optional[str], typer.Option("--polymer", help="Polymer id (default: from the logs' metadata).")] = None,
    mold: Annotated[Optional[str], typer.Option("--mold", help="Mold id (default: from the logs' metadata).")] = None,
    dry: Annotated[bool, typer.Option("--dry", help="Fit and report, but leave the profile as it is.")] = False,
    option: Annotated[
        Optional[list[str]],
        typer.Option("--option", "-O", metavar="KEY=VALUE",
                     help="A fitter setting (repeatable), e.g. -O mold_volume=4.0e-5 or -O pressure_limit=1.2e8 for filling."),
    ] = None,
) -> int:
    """Fit one subsystem from logs and merge it into PROFILE."""
    import sys

    from imm_ident.errors import BadInput

    if subsystem not in SUBSYSTEMS:
        raise BadInput(f"unknown subsystem '{subsystem}' (one of: {', '.join(SUBSYSTEMS)})")
    extra = parse_options(option or [])
    log_objs = read_logs(logs, channel_map)
    if profile is None:
        profile = find_profile(logs, log_objs)
        print(f"profile: {profile}", file=sys.stderr)
    result, fitter = run_fit(subsystem, logs, profile, channel_map=channel_map, polymer=polymer, mold=mold, options=extra,
                             log_objs=log_objs)

    from imm_ident.fitters.base import dumps

    if as_json:
        typer.echo(dumps(result.to_json()))
    else:
        typer.echo(result.report())
    if plots is not None:
        for p in fitter.plot(result, plots):
            print(f"plot: {p}", file=sys.stderr)
    if not result.ok:
        why = result.failure or "; ".join(result.warnings) or "no usable result"
        print(f"error: {subsystem} fit refused ({why}); {profile} left as it was", file=sys.stderr)
        return 1
    if not dry:
        write_result(profile, result, logs)
        print(f"wrote {' and '.join('.'.join(s) for s in [result.section] + [r.section for r in result.also])} into {profile}", file=sys.stderr)
    return 0


def _options(polymer: str | None, mold: str | None) -> dict:
    return {k: v for k, v in (("polymer", polymer), ("mold", mold)) if v is not None}


def run_fit(subsystem: str, logs: list[Path], profile: Path, *, channel_map=None, polymer=None, mold=None, options=None,
            log_objs=None):
    """Read inputs and run one fitter; returns (FitResult, fitter), the result with its
    identifiability account (`identifiability.settle`). No file is written.

    `log_objs`: the logs already read (`read_logs`), else they are read here."""
    from imm_ident.fitters.base import get_fitter
    from imm_ident.logs.geometry import for_profile
    from imm_ident.profile import read_profile

    prof = read_profile(profile)
    log_objs = read_logs(logs, channel_map) if log_objs is None else log_objs
    fitter = get_fitter(subsystem, prof["machine"]["drive"], **_options(polymer, mold), **(options or {}))
    from imm_ident.identifiability import settle

    return settle(fitter.fit(for_profile(log_objs, prof), prof), prof), fitter


def read_logs(logs: list[Path], channel_map=None) -> list:
    """The logs, read (a warning for topics it could not read); logs of different machines
    (metadata `machine`) in one fit are bad input."""
    import sys

    from imm_ident.logs import read_log

    log_objs = [read_log(p, channel_map=channel_map) for p in logs]
    for text in filter(None, (lg.unread_warning() for lg in log_objs)):
        print(f"warning: {text}", file=sys.stderr)
    machine_of_logs(logs, log_objs)
    return log_objs


def machine_of_logs(paths: list[Path], log_objs: list) -> str | None:
    """The machine id the logs' metadata name (None when none names one); BadInput when two differ."""
    from imm_ident.errors import BadInput

    named = [(p, str(lg.metadata["machine"])) for p, lg in zip(paths, log_objs) if lg.metadata.get("machine")]
    ids = list(dict.fromkeys(m for _, m in named))
    if len(ids) > 1:
        first = {m: p for p, m in reversed(named)}
        raise BadInput("logs of different machines in one fit: " + ", ".join(f"{first[m]} is {m}" for m in ids)
                       + "; fit each machine's logs into its own profile")
    return ids[0] if ids else None


PROFILE_ENV = "IMM_IDENT_PROFILE"


def find_profile(paths: list[Path], log_objs: list) -> Path:
    """The profile a fit without -p goes into (cli.md): MACHINE.yaml in the current folder,
    then beside each log, then $IMM_IDENT_PROFILE; one line on how to make one otherwise."""
    import os

    from imm_ident.errors import BadInput
    from imm_ident.profile import read_profile

    machine = machine_of_logs(paths, log_objs)
    if machine is not None:
        for folder in dict.fromkeys([Path.cwd()] + [Path(p).resolve().parent for p in paths]):
            if (folder / f"{machine}.yaml").is_file():
                found = folder / f"{machine}.yaml"
                return Path(os.path.relpath(found)) if folder == Path.cwd() else found
    env = os.environ.get(PROFILE_ENV, "").strip()
    if env:
        found = Path(env)
        if not found.is_file():
            raise BadInput(f"{PROFILE_ENV}={env}: no such profile")
        other = read_profile(found)["machine"]["id"]
        if machine is not None and other != machine:
            raise BadInput(f"{PROFILE_ENV}={env} is the profile of machine {other}, the logs are of {machine}; "
                           "pass -p PROFILE", path=None)
        return found
    mid = machine or "ID"
    where = f"no {machine}.yaml here or beside the logs" if machine else "the logs name no machine (metadata 'machine')"
    raise BadInput(f"no profile: {where}, and {PROFILE_ENV} is not set; make one with "
                   f"`imm-ident init --drive servo_pump|valve --machine {mid}` and fill it in, or pass -p PROFILE")


def write_result(profile: Path, result, logs: list[Path]) -> None:
    """Merge the fit's section and its `fits` record into the profile, atomically."""
    from imm_ident.profile import fits_record, update_profile

    record = fits_record(
        subsystem=result.subsystem.replace("-", "_"),
        logs=logs,
        method=result.method,
        metrics=result.metrics,
        warnings=list(result.warnings),
        correlations=result.key_correlations(),
    )
    update_profile(profile, result.section, result.section_values(), record, more=result.more_sections())
