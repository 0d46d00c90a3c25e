"""`imm-ident calibrate RECIPE... [--out DIR] [--junit FILE] [--jobs N]` (cli.md)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer


def calibrate(
    recipes: Annotated[list[Path], typer.Argument(help="Recipe files (YAML); several run as a batch.", show_default=False)],
    out: Annotated[Optional[Path], typer.Option("--out", help="Folder for profiles, plots and reports (default: the recipe's `output`).")] = None,
    junit: Annotated[Optional[Path], typer.Option("--junit", help="Write a JUnit XML file: one case per fit, truth check and validated channel.")] = None,
    jobs: Annotated[int, typer.Option("--jobs", "-j", min=1, help="Recipes to run in parallel processes.")] = 1,
    baseline: Annotated[Optional[Path], typer.Option("--baseline", help="A previous profile: the report shows each parameter's drift from it.")] = None,
    no_plots: Annotated[bool, typer.Option("--no-plots", help="Skip the figures (faster).")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print the outcome as JSON.")] = False,
) -> int:
    """Run every fit of each recipe in dependency order, validate, and write profile and report."""
    import sys

    from imm_ident.calibration import calibrate_many, fmt_outcome, junit_cases
    from imm_ident.errors import BadInput
    from imm_ident.junit import Case, annotate, write_junit

    if baseline is not None and not baseline.is_file():
        raise BadInput("no such baseline profile", path=baseline)
    results = calibrate_many([str(r) for r in recipes], out_dir=out, baseline=baseline, plots=not no_plots, jobs=jobs)
    cases: list[Case] = []
    worst = 0
    summary = []
    for recipe, outcome, error, code in results:
        worst = max(worst, code)
        if outcome is None:
            print(f"error: {error}", file=sys.stderr)
            cases.append(Case(Path(recipe).stem, "recipe", 0.0, error))
            summary.append({"recipe": recipe, "passed": False, "error": error})
            continue
        cases.extend(junit_cases(outcome))
        if not as_json:
            typer.echo(fmt_outcome(outcome))
        summary.append({
            "recipe": recipe, "machine": outcome.machine, "passed": outcome.passed,
            "profile": str(outcome.profile_path), "report": str(outcome.report_path),
            "fits": [{"subsystem": f.subsystem, "ok": f.ok, "seconds": f.seconds, "error": f.error} for f in outcome.fits],
            "truth": [t.__dict__ for t in outcome.truth_checks],
            "validation": [{"log": str(v.log), "error": v.error, "channels": [c.to_json() for c in v.channels]} for v in outcome.validations],
        })
    if as_json:
        from imm_ident.fitters.base import dumps

        typer.echo(dumps(summary))
    if junit is not None:
        write_junit(junit, cases)
    annotate(cases)
    return worst
