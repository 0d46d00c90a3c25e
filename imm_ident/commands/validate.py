"""`imm-ident validate PROFILE [--log LOG...]` (cli.md).

Without logs: the static check of profile.md (every key known, units, physical ranges,
with the line of each problem) and the consistency check a simulator needs (every
parameter the drive's model uses is present; a mold names a polymer that exists).
One verdict line on stdout; exit 0 valid and complete, 1 valid but incomplete for
simulation or with given values still to be filled in (`value: null`, as `imm-ident
init` writes them: the line names each with its unit), 2 malformed.

With `--log`: each log's measured inputs are replayed through the simulator and every
output channel the log has is compared (fit percent of cli.md, RMSE, largest error and
its time; overall and per phase); exit 0 when every channel with a threshold
(`--min-fit CHANNEL=PERCENT`) reaches it, 1 when one falls below. With the profile's
standard errors, `--bands N` parameter sets (default 100, seeded by `--seed`) are
replayed as well: each channel's 95 % band of simulated outputs is drawn on the figures
and the share of measured samples inside it is reported (`imm_ident.replay.bands`);
`--no-bands` skips them.
"""

from __future__ import annotations

import sys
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
    bands: Annotated[int, typer.Option("--bands", metavar="N", help="With --log: parameter sets drawn from the profile's standard errors and correlations and replayed, for the 95 % band of simulated outputs (at least 20).")] = 100,
    no_bands: Annotated[bool, typer.Option("--no-bands", help="With --log: no prediction bands (only the nominal replay).")] = False,
    seed: Annotated[int, typer.Option("--seed", help="With --log: seed of the drawn parameter sets (the same seed, the same band).")] = 0,
) -> int:
    """Check PROFILE: is it well-formed, and complete enough to simulate its machine?"""
    thresholds = parse_min_fit(min_fit or [])
    draws = band_draws(bands, no_bands)
    result = check_profile(profile)
    if logs:
        return validate_logs(profile, result, logs, channel_map=channel_map, plots=plots, junit=junit,
                             as_json=as_json, thresholds=thresholds, bands=draws, seed=seed)
    del channel_map, plots  # used only with logs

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


def band_draws(bands: int, no_bands: bool) -> int:
    """The parameter sets to draw for the prediction bands (0: none); BadInput for fewer
    than a band needs."""
    from imm_ident.errors import BadInput
    from imm_ident.replay.bands import MIN_DRAWS

    if no_bands:
        return 0
    if bands < MIN_DRAWS:
        raise BadInput(f"--bands {bands}: a 95 % band needs at least {MIN_DRAWS} draws (--no-bands for none)")
    return bands


def check_profile(path: Path) -> dict[str, Any]:
    """The static and consistency checks of one profile, as a JSON-ready mapping.

    Keys: profile, valid, complete, drive, errors (key, line, message), missing,
    unfilled (the given values still `value: null`: key, unit), verdict.
    A file that cannot be read at all raises ProfileError.
    """
    from imm_ident.profile import ProfileInvalid, missing_for_simulation, read_profile, read_unfilled

    out: dict[str, Any] = {"profile": str(path), "valid": False, "complete": False, "drive": None,
                           "errors": [], "missing": [], "unfilled": [], "verdict": ""}
    try:
        plain = read_profile(path)
        unfilled = read_unfilled(path)
    except ProfileInvalid as exc:
        out["errors"] = [i.to_json() for i in exc.issues]
        out["verdict"] = f"{path}: malformed: {exc.message}"
        return out
    out["valid"] = True
    out["drive"] = plain["machine"]["drive"]
    missing = missing_for_simulation(plain)
    out["missing"] = missing
    out["unfilled"] = [{"key": k, "unit": u} for k, u in unfilled]
    out["complete"] = not missing and not unfilled
    polymers, molds = len(plain.get("polymers") or {}), len(plain.get("molds") or {})
    what = f"{plain['machine']['id']}, {out['drive']}, {polymers} polymer(s), {molds} mold(s), {len(plain.get('fits') or [])} fit(s)"
    if unfilled:
        # the values a user still has to give, apart from those the fits will bring
        keys = {k for k, _ in unfilled}
        to_fit = [m for m in missing if m not in keys]
        out["verdict"] = (f"{path}: valid but incomplete ({what}): {len(unfilled)} given value(s) still to fill in "
                          f"(value: null): {'; '.join(f'{k} [{u}]' for k, u in unfilled)}"
                          + (f"; then to fit: {'; '.join(to_fit)}" if to_fit else ""))
    elif missing:
        out["verdict"] = f"{path}: valid but incomplete for simulation ({what}): missing {'; '.join(missing)}"
    else:
        out["verdict"] = f"{path}: valid and complete for simulation ({what})"
    return out


def write_junit(path: Path, result: dict[str, Any]) -> None:
    """Two test cases, `schema` and `simulation-ready`, in a JUnit XML file."""
    from imm_ident.junit import Case, write_junit as write

    name = str(result["profile"])
    schema_fail = ("\n".join(f"line {e['line']}: {e['key']}: {e['message']}" for e in result["errors"])
                   if result["errors"] else None)
    cases = [Case(name, "schema", failure=schema_fail)]
    if not result["valid"]:
        cases.append(Case(name, "simulation-ready", skipped="profile is malformed"))
    else:
        todo = [f"{u['key']} (value: null, still to fill in)" for u in result["unfilled"]]
        missing = [m for m in result["missing"] if m not in {u["key"] for u in result["unfilled"]}]
        cases.append(Case(name, "simulation-ready", failure="\n".join(todo + missing) or None))
    write(path, cases)


def validate_logs(profile: Path, result: dict[str, Any], logs: list[Path], *, channel_map, plots, junit, as_json,
                  thresholds: dict[str, float], bands: int = 0, seed: int = 0) -> int:
    """Replay each log through the profile's machine and compare; the exit code."""
    from imm_ident.errors import BadInput
    from imm_ident.junit import Case, annotate, write_junit as write
    from imm_ident.logs import read_log
    from imm_ident.profile import ProfileInvalid, ProfileIssue, read_profile
    from imm_ident.replay import validate_log

    if result["errors"]:
        raise ProfileInvalid([ProfileIssue(e["key"], e["line"], e["message"]) for e in result["errors"]], path=profile)
    from imm_ident.fitters.core.upstream import defaults

    blocking = [m for m in result["missing"] if m not in defaults()]  # the replay takes the others' defaults
    if blocking:
        raise BadInput(f"cannot simulate: missing {'; '.join(blocking)}", path=profile)
    prof = read_profile(profile)
    outcomes = [validate_log(prof, read_log(p, channel_map=channel_map), min_fit=thresholds, plot_dir=plots, bands=bands, seed=seed)
                for p in logs]
    passed = all(o.passed for o in outcomes)
    if as_json:
        import json

        typer.echo(json.dumps({"profile": str(profile), "passed": passed, "logs": [o.to_json() for o in outcomes]}, indent=2))
    else:
        for o in outcomes:
            if o.error is not None:  # the replay itself failed: no channel to compare
                typer.echo(f"{o.log}: replay failed: {o.error}")
                continue
            typer.echo(f"{o.log}:")
            band = o.bands.channels if o.bands is not None else {}
            typer.echo(f"  {'channel':<18} {'fit %':>7} {'min %':>6} {'rmse':>10} {'max error':>10} {'at [s]':>7}"
                       + (f" {'band %':>7} {'+noise':>7}" if band else "") + "  unit")
            for c in o.channels:
                m = c.overall
                mark = "" if c.passed else "  BELOW"
                b = band.get(c.channel)
                shares = "" if not band else (f" {100 * b.inside:>7.1f} {100 * b.inside_with_noise:>7.1f}" if b is not None and b.n_samples
                                              else f" {'-':>7} {'-':>7}")
                typer.echo(f"  {c.channel:<18} {m.fit_percent:>7.2f} {'' if c.threshold is None else f'{c.threshold:g}':>6} "
                           f"{m.rmse:>10.4g} {m.max_error:>10.4g} {m.max_error_time:>7.3f}{shares}  {c.unit}{mark}")
            if o.bands is not None:
                typer.echo(f"  {o.bands.line() if not band else o.bands.line().split(': ')[0]}"
                           + ("" if not band else ": band % = measured samples inside the band of simulated outputs, "
                              "+noise = inside it widened by the channel's noise"))
            for pth in o.plots:
                print(f"plot: {pth}", file=sys.stderr)
        n = sum(len(o.channels) for o in outcomes)
        bad = sum(not c.passed for o in outcomes for c in o.channels)
        failed = sum(o.error is not None for o in outcomes)
        typer.echo(f"{profile}: {'PASS' if passed else 'FAIL'}: {n - bad}/{n} channels of {len(outcomes)} log(s) at or above their thresholds"
                   + (f", {failed} replay(s) failed" if failed else ""))
    cases = [Case(str(profile), f"{Path(o.log).name} {c.channel}",
                  failure=None if c.passed else f"fit {c.overall.fit_percent:.2f} % below threshold {c.threshold:g} %")
             for o in outcomes for c in o.channels]
    cases += [Case(str(profile), f"{Path(o.log).name} replay", failure=f"replay failed: {o.error}") for o in outcomes if o.error is not None]
    if junit is not None:
        write(junit, cases)
    annotate(cases, str(profile))
    return 0 if passed else 1
