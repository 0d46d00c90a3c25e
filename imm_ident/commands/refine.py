"""`imm-ident refine PROFILE LOG... [--params SECTION.KEY,...] [--json] [--plots DIR]` (cli.md, issue 15).

Joint output-error refinement of the profile over every given log at once
(`imm_ident.refine`): each log replayed with its measured inputs, every output channel
compared, weighted by its noise level; zero errors and initial positions per log as
nuisance values; bounds from the schema's physical ranges. The refined values are
written with `source: fit/refine` and a `fits` record, atomically. Bad input (a log of
another machine, a profile the simulator cannot run, an unknown `--params` key) is exit
2 and leaves the profile untouched; a refinement that finds nothing to do or fails is
exit 1, also untouched.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated, Optional

import typer


def refine(
    profile: Annotated[Path, typer.Argument(help="The machine profile to refine (it is updated in place).", show_default=False)],
    logs: Annotated[list[Path], typer.Argument(help="Logs (MCAP or CSV) of the machine, any experiments its replay takes.",
                                               show_default=False)],
    params: Annotated[
        Optional[str],
        typer.Option("--params", metavar="SECTION.KEY,...",
                     help="Refine only these (comma separated key paths; a curve such as molds.A.r_no_x stands for its "
                          "knots, molds.A.r_no_x[3] for one). Default: every fitted value the logs inform."),
    ] = None,
    channel_map: Annotated[Optional[Path], typer.Option("--map", help="Channel map (logs.md) applied to every log.")] = None,
    plots: Annotated[Optional[Path], typer.Option("--plots", help="Write each log's replay by the refined profile here (PNG).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as JSON instead of the text report.")] = False,
    dry: Annotated[bool, typer.Option("--dry", help="Refine and report, but leave the profile as it is.")] = False,
) -> int:
    """Refine PROFILE by the simulation error over all LOGs at once."""
    from imm_ident.commands.fit import read_logs
    from imm_ident.errors import BadInput
    from imm_ident.fitters.base import dumps
    from imm_ident.profile import read_profile
    from imm_ident.refine import refine_logs, write_refined

    names = [p.strip() for p in params.split(",") if p.strip()] if params is not None else None
    if params is not None and not names:
        raise BadInput("--params: no key given")
    prof = read_profile(profile)
    log_objs = read_logs(logs, channel_map)
    result = refine_logs(prof, log_objs, logs, params=names, profile_path=profile,
                         progress=lambda msg: print(msg, file=sys.stderr, flush=True))
    typer.echo(dumps(result.to_json()) if as_json else result.report())
    if not result.ok:
        print(f"error: refine refused ({result.failure}); {profile} left as it was", file=sys.stderr)
        return 1
    if plots is not None:
        _plot(prof, result, log_objs, plots)
    if not dry:
        written = write_refined(profile, result, prof, logs)
        print(f"wrote {len(written)} refined value(s) into {profile}" if written else f"nothing to write; {profile} left as it was",
              file=sys.stderr)
    return 0


def _plot(profile: dict, result, logs: list, outdir: Path) -> None:
    """Each log replayed by the refined profile against its measurements."""
    from imm_ident.refine import refined_profile
    from imm_ident.replay import validate_log

    new = refined_profile(profile, result)
    for lg in logs:
        for p in validate_log(new, lg, plot_dir=outdir).plots:
            print(f"plot: {p}", file=sys.stderr)
