"""Joint refinement of a profile over all given logs by the output (simulation) error
(issue 15; `imm-ident refine PROFILE LOG...`, recipes' `refine:`).

The per-subsystem fitters fit each part by its own equation error; this step takes their
profile as the start and moves its values so that the simulator, driven by each log's
measured inputs, reproduces every output channel of every log at once:

    profile, logs --> cases (problem.make_case: compared channels, noise levels, initial
                      states, zero errors)
                  --> parameters (parameters: what the logs inform, scales, bounds from
                      the schema's physical ranges, which logs each acts on)
                  --> estimate.refine (least_squares over the weighted residuals, zero
                      errors projected out, initial positions free)
                  --> RefineResult (values, stderrs, correlations, cost per log and
                      channel) --> the profile, `source: fit/refine`, one `fits` record

`refine_logs(profile, logs, paths, params=...)` runs it on a read profile and logs;
`sections(result, profile)` gives what it writes; `write_refined` writes it atomically.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from imm_ident.errors import BadInput
from imm_ident.refine.estimate import RefineResult, Refined, refine
from imm_ident.refine.parameters import candidates, expand

__all__ = ["RefineResult", "Refined", "check_simulable", "refine_logs", "refined_profile", "sections", "write_refined"]


def check_simulable(profile: Mapping[str, Any], path: str | Path | None, logs: Sequence[Any]) -> None:
    """BadInput naming what the simulator needs and the profile lacks (the values the
    replay takes a sourced default for aside), for the molds the logs use."""
    from imm_ident.fitters.core import upstream
    from imm_ident.profile import missing_for_simulation

    drive = profile["machine"]["drive"]
    defaulted = set(upstream.defaults_of(drive))
    molds = {lg.mold for lg in logs if lg.experiment == "injection" and lg.mold}
    missing = [m for m in missing_for_simulation(profile) if m.split(" ")[0].split(":")[0] not in defaulted
               and (not m.startswith("molds.") or m.split(".")[1] in molds)]
    if missing:
        more = f" (and {len(missing) - 3} more)" if len(missing) > 3 else ""
        raise BadInput(f"the simulator needs {', '.join(missing[:3])}{more}, which the profile lacks: fit or give it first",
                       path=path)


def refine_logs(profile: dict, logs: Sequence[Any], paths: Sequence[str | Path], *, params: Sequence[str] | None = None,
                profile_path: str | Path | None = None, nuisance: bool = True,
                progress: Callable[[str], None] | None = None) -> RefineResult:
    """Refine `profile` (a read profile) over `logs` (read, in the order of `paths`).

    `params`: the parameter names to refine (`--params`; a curve stands for its knots),
    None: every fitted value the logs inform. Bad input (a log of another machine, a
    profile the simulator cannot run, an unknown name) raises BadInput before any fit.
    """
    from imm_ident.logs.geometry import for_profile
    from imm_ident.refine.parameters import build
    from imm_ident.refine.problem import Problem, make_case

    drive = profile["machine"]["drive"]
    if not logs:
        raise BadInput("refine needs at least one log")
    from imm_ident.replay import check_log_matches

    names = expand(profile, drive, params) if params else candidates(profile, drive)
    for lg in logs:
        check_log_matches(profile, lg)  # a log of another machine, or of a mold the profile lacks
    check_simulable(profile, profile_path, logs)
    logs = for_profile(list(logs), profile)
    cases = [make_case(profile, lg, str(p)) for lg, p in zip(logs, paths)]
    if not names:
        raise BadInput("the profile has no fitted value to refine (run the fits first, or name them with --params)",
                       path=profile_path)
    problem = Problem(profile, build(profile, drive, names, [c.log for c in cases]), cases, nuisance=nuisance)
    return refine(problem, select=not params, progress=progress)


def sections(result: RefineResult, profile: Mapping[str, Any]) -> dict[tuple[str, ...], dict[str, Any]]:
    """The profile entries a refinement writes, by section: every refined value that has
    a standard error, with `source: fit/refine` (a curve whole, its refined knots' y and
    y_stderr replaced); a value without one keeps what the profile has."""
    import copy
    import re

    from imm_ident.profile.check import get_dotted

    out: dict[tuple[str, ...], dict[str, Any]] = {}
    curves: dict[str, dict[str, Any]] = {}
    for r in result.refined:
        if r.stderr is None:
            continue
        m = re.match(r"^(.*)\[(\d+)\]$", r.key)
        if m:
            base, knot = m.group(1), int(m.group(2))
            if base not in curves:
                curves[base] = copy.deepcopy(dict(get_dotted(profile, base)))
            cur = curves[base]
            cur["y"] = [float(v) for v in cur["y"]]
            cur["y"][knot] = r.value
            if cur.get("y_stderr") is not None:
                cur["y_stderr"] = [float(v) for v in cur["y_stderr"]]
                cur["y_stderr"][knot] = r.stderr
            cur["source"] = "fit/refine"
            cur.pop("note", None)
            continue
        path = tuple(r.key.split("."))
        out.setdefault(path[:-1], {})[path[-1]] = {"value": r.value, "unit": r.unit, "stderr": r.stderr, "source": "fit/refine"}
    for base, cur in curves.items():
        path = tuple(base.split("."))
        out.setdefault(path[:-1], {})[path[-1]] = cur
    return out


def write_refined(profile_path: str | Path, result: RefineResult, profile: Mapping[str, Any], logs: Sequence[str | Path]) -> list[str]:
    """Merge the refined values and a `fits` record into the profile atomically (every
    section in one replacement); the keys written."""
    from imm_ident.profile import fits_record
    from imm_ident.profile.io import update_profile_sections

    new = sections(result, profile)
    if not new:
        return []
    record = fits_record(subsystem="refine", logs=list(logs), method=result.method, metrics=result.metrics,
                         warnings=list(result.warnings))
    update_profile_sections(profile_path, new, record)
    return [".".join((*s, k)) for s, v in new.items() for k in v]


def refined_profile(profile: Mapping[str, Any], result: RefineResult) -> dict:
    """A copy of the read `profile` with what `write_refined` would write merged in."""
    import copy

    out = copy.deepcopy(dict(profile))
    for section, values in sections(result, profile).items():
        node = out
        for k in section:
            node = node.setdefault(k, {})
        node.update(copy.deepcopy(values))
    return out
