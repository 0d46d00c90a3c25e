"""`imm-ident calibrate RECIPE... [--out DIR] [--junit FILE] [--jobs N | --scheduler ADDRESS]` (cli.md)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer


def calibrate(
    recipes: Annotated[list[Path], typer.Argument(help="Recipe files (YAML); several run as a batch.", show_default=False)],
    out: Annotated[Optional[Path], typer.Option("--out", help="Folder for profiles, plots and reports (default: the recipe's `output`).")] = None,
    junit: Annotated[Optional[Path], typer.Option("--junit", help="Write a JUnit XML file: one case per fit, truth check and validated channel.")] = None,
    jobs: Annotated[Optional[int], typer.Option("--jobs", "-j", min=1, help="Recipes to run at once, on a local Dask cluster of this many single-threaded workers (default 1: one after the other, here).", show_default=False)] = None,
    scheduler: Annotated[Optional[str], typer.Option("--scheduler", help="Address of a Dask scheduler (tcp://HOST:8786): one task per recipe on its workers, which must see the recipes and logs at the same paths.", show_default=False)] = None,
    retries: Annotated[int, typer.Option("--retries", min=0, help="How often a task that raised is run again before it counts as its machine's failure.")] = 1,
    resume: Annotated[bool, typer.Option("--resume", help="Skip machines whose profile is up to date for the same recipe and logs (sha256; NAME.run.json beside the profile).")] = False,
    baseline: Annotated[Optional[Path], typer.Option("--baseline", help="A previous profile: the report shows each parameter's drift from it.")] = None,
    no_plots: Annotated[bool, typer.Option("--no-plots", help="Skip the figures (faster).")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print the outcome as JSON.")] = False,
    bands: Annotated[int, typer.Option("--bands", metavar="N", help="Parameter sets drawn from the fitted profile's standard errors and correlations and replayed on each validation log, for the 95 % band of simulated outputs (at least 20).")] = 100,
    no_bands: Annotated[bool, typer.Option("--no-bands", help="No prediction bands on the validation (faster).")] = False,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the drawn parameter sets (the same seed, the same bands).")] = 0,
) -> int:
    """Run every fit of each recipe in dependency order, validate, and write profile and report."""
    from imm_ident.batch import calibrate_many
    from imm_ident.calibration import fmt_outcome
    from imm_ident.commands.validate import band_draws
    from imm_ident.errors import BadInput
    from imm_ident.junit import Case, annotate, write_junit

    if baseline is not None and not baseline.is_file():
        raise BadInput("no such baseline profile", path=baseline)
    if scheduler is not None and jobs is not None:
        raise BadInput("--jobs and --scheduler: the scheduler's workers decide how many run at once; give one of them")
    draws = band_draws(bands, no_bands)
    results = calibrate_many([str(r) for r in recipes], out_dir=out, baseline=baseline, plots=not no_plots,
                             jobs=jobs or 1, scheduler=scheduler, retries=retries, resume=resume, bands=draws, seed=seed)
    cases: list[Case] = []
    for res in results:
        cases.extend(res.cases())
        if not as_json and res.outcome is not None:
            typer.echo(fmt_outcome(res.outcome))
        elif not as_json and res.resumed:
            s = res.record["summary"]
            typer.echo(f"{res.machine}: {'PASS' if s['passed'] else 'FAIL'} (up to date, not run again)\n"
                       f"  profile: {s['profile']}\n  report:  {s['report']}")
    if as_json:
        from imm_ident.fitters.base import dumps

        typer.echo(dumps([dict(res.record["summary"], resumed=res.resumed) for res in results]))
    if junit is not None:
        write_junit(junit, cases)
    annotate(cases)
    return max((res.code for res in results), default=0)
