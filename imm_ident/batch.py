"""Batches of calibrations: one task per recipe, run here, on a local Dask cluster or on
a scheduler (`imm-ident calibrate RECIPE...`, `imm_ident.fleet`).

A `MachineTask` names a recipe and the inputs it was submitted with; `run_task`
calibrates its machine (`imm_ident.calibration.calibrate_recipe`) and writes the run
record beside the profile; `calibrate_many` plans the tasks (skipping up-to-date
profiles on `--resume`) and runs them serially or on the fleet engine.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from imm_ident import __version__, calibration
from imm_ident.calibration import MachineOutcome, junit_cases, output_paths, without_plot_data
from imm_ident.errors import BadInput, ImmIdentError, RecipeError
from imm_ident.recipe import Recipe, load_recipe


RUN_SCHEMA = "imm-ident/run/1"


@dataclass(frozen=True)
class MachineTask:
    """What a worker gets for one recipe: paths and recipe data, never live objects.

    Workers read the recipe and its logs from the same paths as the client (a shared
    file system); `recipe_sha256` is the recipe as the client read it, and a worker that
    finds another refuses to run it. `tool` is the client's version of imm-ident.
    """

    recipe: str
    recipe_sha256: str
    machine: str
    out_dir: str | None
    baseline: str | None
    plots: bool
    tool: str = __version__
    bands: int = 0  # parameter sets drawn for each validation log's prediction bands (0: none)
    seed: int = 0


@dataclass
class MachineResult:
    """One machine's result in a batch, however it ran: `code` is its exit code (cli.md),
    `record` its run record (the JSON summary and JUnit cases), `outcome` the full
    outcome when it ran now (None when it was skipped by `--resume` or could not run)."""

    recipe: str
    machine: str
    code: int
    record: dict[str, Any]
    outcome: MachineOutcome | None = None
    error: str | None = None
    resumed: bool = False

    def cases(self) -> list:
        from imm_ident.junit import Case

        return [Case(**c) for c in self.record.get("cases", [])]

    def line(self) -> str:
        """One line for the progress on stderr."""
        if self.error is not None:
            return f"{self.machine}: {'error' if self.code == 2 else 'FAILED'}: {self.error}"
        s = self.record["summary"]
        verdict = "PASS" if s["passed"] else "FAIL"
        if self.resumed:
            return f"{self.machine}: skipped, profile up to date for this recipe and these logs (last run: {verdict})"
        return f"{self.machine}: {verdict} ({self.outcome.summary()}) in {self.outcome.seconds:.1f} s"


def sha256_text(path: str | Path) -> str:
    from imm_ident.profile.io import sha256_file

    return sha256_file(path)


def input_key(recipe: Recipe) -> dict[str, str]:
    """The resume key of a recipe: the sha256 of every file its run reads (the recipe,
    the starting profile, the channel maps, each log with the map and metadata files
    beside it, the truth) by absolute path, and the version of imm-ident."""
    from imm_ident.logs.maps import sidecars

    files: list[Path] = [recipe.path]
    for extra in (recipe.constants, recipe.channel_map, recipe.truth):
        if isinstance(extra, Path):
            files.append(extra)
    for log in [p for paths in recipe.fits.values() for p in paths] + list(recipe.refine) + list(recipe.validate_logs):
        files.append(log)
        files.extend(s for s in sidecars(log) if s.is_file())
    key = {"tool": f"imm-ident {__version__}"}
    for f in files:
        key.setdefault(str(Path(f).resolve()), sha256_text(f))
    return key


def run_record_path(profile_path: Path) -> Path:
    """The run record beside a profile: `NAME.run.json` for `NAME.yaml`."""
    return profile_path.with_name(profile_path.stem + ".run.json")


def outcome_summary(o: MachineOutcome, recipe: str) -> dict[str, Any]:
    """The JSON summary of one machine (`calibrate --json`)."""
    return {
        "recipe": recipe, "machine": o.machine, "passed": o.passed,
        "profile": str(o.profile_path), "report": str(o.report_path),
        "fits": [{"subsystem": f.subsystem, "ok": f.ok, "seconds": f.seconds, "error": f.error,
                  "identifiability": {k: a.to_json() for k, a in f.result.identifiability.items()} if f.result is not None else {}}
                 for f in o.fits],
        "truth": [t.__dict__ for t in o.truth_checks],
        "validation": [{"log": str(v.log), "error": v.error, "channels": [c.to_json() for c in v.channels],
                        **({"bands": v.bands.to_json()} if v.bands is not None else {})} for v in o.validations],
    }


def _record(summary: dict, cases: list) -> dict[str, Any]:
    """What a result keeps of a run, and its run record repeats: the summary and the JUnit cases."""
    return {"summary": summary, "cases": [c.__dict__ for c in cases]}


def _failure(task: MachineTask, error: str, code: int) -> MachineResult:
    from imm_ident.junit import Case

    summary = {"recipe": task.recipe, "machine": task.machine, "passed": False, "error": error}
    return MachineResult(task.recipe, task.machine, code, _record(summary, [Case(task.machine, "calibration", 0.0, error)]),
                         error=error)


def run_task(task: MachineTask) -> MachineResult:
    """Calibrate one machine (on a worker, or here). Bad input is that machine's result
    (exit 2); any other exception is raised, for the scheduler to retry."""
    from imm_ident.fitters.base import dumps
    from imm_ident.profile.io import atomic_write

    try:
        if task.tool != __version__:
            raise BadInput(f"this worker runs imm-ident {__version__}, the client {task.tool}")
        if sha256_text(task.recipe) != task.recipe_sha256:
            raise RecipeError("changed since the batch was submitted", path=task.recipe)
        recipe = load_recipe(task.recipe)
        key = input_key(recipe)
        o = without_plot_data(calibration.calibrate_recipe(task.recipe, out_dir=None if task.out_dir is None else Path(task.out_dir),
                                               baseline=None if task.baseline is None else Path(task.baseline),
                                               plots=task.plots, bands=task.bands, seed=task.seed))
    except ImmIdentError as exc:
        return _failure(task, str(exc), exc.exit_code)
    record = _record(outcome_summary(o, task.recipe), junit_cases(o))
    if all(f.ok for f in o.fits):  # the profile was replaced: say what it was made from
        atomic_write(run_record_path(o.profile_path), dumps({
            "schema": RUN_SCHEMA, "machine": o.machine, "recipe": task.recipe, "inputs": key,
            "profile": {"path": str(o.profile_path), "sha256": sha256_text(o.profile_path)}, **record}) + "\n")
    return MachineResult(task.recipe, o.machine, 0 if o.passed else 1, record, outcome=o)


def resumable(recipe: Recipe, profile_path: Path) -> dict[str, Any] | None:
    """The run record of an up-to-date profile, or None when the recipe must run.

    Up to date: the run record beside the profile was made from the same files (the
    same sha256 by path, the same imm-ident), the profile is the one it wrote (its
    sha256), and the profile's own `fits` records name the same logs by sha256.
    """
    import json

    path = run_record_path(profile_path)
    try:
        rec = json.loads(path.read_text(encoding="utf-8"))
        if rec.get("schema") != RUN_SCHEMA or not profile_path.is_file():
            return None
        if rec["profile"]["sha256"] != sha256_text(profile_path) or rec["inputs"] != input_key(recipe):
            return None
        from imm_ident.profile import read_profile

        fitted = {log["sha256"] for f in read_profile(profile_path).get("fits", []) for log in f["logs"]}
        wanted = {rec["inputs"][str(p.resolve())] for paths in recipe.fits.values() for p in paths}
        return rec if wanted <= fitted else None
    except (OSError, ValueError, KeyError, TypeError, ImmIdentError):
        return None  # no record, or one this version cannot read: run again


def _plan(recipes: list[str], *, out_dir, baseline, plots: bool, resume: bool, bands: int = 0,
          seed: int = 0) -> tuple[list[MachineTask], list[MachineResult]]:
    """The tasks to run, and the results known before running: bad recipes (exit 2)
    and, with `resume`, the machines whose profile is up to date."""
    tasks, known = [], []
    outputs: dict[Path, str] = {}
    for r in recipes:
        try:
            recipe = load_recipe(r)
        except ImmIdentError as exc:
            known.append(_failure(MachineTask(r, "", Path(r).stem, None, None, plots), str(exc), exc.exit_code))
            continue
        _, profile = output_paths(recipe, out_dir)
        profile = profile.resolve()
        if profile in outputs:
            raise BadInput(f"writes the same profile {profile} as {outputs[profile]}: one recipe per machine and folder", path=r)
        outputs[profile] = r
        rec = resumable(recipe, profile) if resume else None
        if rec is not None:
            known.append(MachineResult(r, recipe.name, 0 if rec["summary"]["passed"] else 1, rec, resumed=True))
            continue
        tasks.append(MachineTask(r, sha256_text(r), recipe.name, None if out_dir is None else str(out_dir),
                                 None if baseline is None else str(baseline), plots, bands=bands, seed=seed))
    return tasks, known


def _serial(tasks: list[MachineTask], retries: int):
    """The tasks run one after the other in this process, each tried 1 + `retries` times."""
    for task in tasks:
        for attempt in range(retries + 1):
            try:
                yield run_task(task)
                break
            except Exception as exc:  # a bug: this machine fails, not the batch
                if attempt == retries:
                    yield _failure(task, crash_text(exc, retries + 1), 1)


def crash_text(exc: BaseException, attempts: int) -> str:
    """The error of a task that raised on every attempt."""
    tries = f"{attempts} attempt{'s' if attempts != 1 else ''}"
    return f"internal error ({tries}): {type(exc).__name__}: {exc}"


def calibrate_many(
    recipes: list[str],
    *,
    out_dir=None,
    baseline=None,
    plots: bool = True,
    jobs: int = 1,
    scheduler: str | None = None,
    retries: int = 1,
    resume: bool = False,
    bands: int = 0,
    seed: int = 0,
) -> list[MachineResult]:
    """Run several recipes, one task each, and return their results in the given order.

    With `scheduler` (a Dask scheduler's address) the tasks go to that cluster; else with
    `jobs` > 1 to a local cluster of that many single-threaded worker processes; else they
    run here, one after the other. Whichever runs them, each result is reported on stderr
    as it comes in, and a task that raises is tried again `retries` times and then is
    that machine's failure. With `resume`, machines whose profile is up to date for the
    same recipe and logs are not run again (`resumable`). `bands`, `seed`: the
    prediction bands of the validation (`calibration.calibrate_recipe`).
    """
    tasks, known = _plan(recipes, out_dir=out_dir, baseline=baseline, plots=plots, resume=resume, bands=bands, seed=seed)
    results: dict[str, MachineResult] = {}
    total, done = len(known) + len(tasks), [0]

    def report(res: MachineResult) -> None:
        results[res.recipe] = res
        done[0] += 1
        print(f"[{done[0]}/{total}] {res.line()}", file=sys.stderr, flush=True)

    for res in known:
        report(res)
    if scheduler is not None or (jobs > 1 and len(tasks) > 1):
        from imm_ident.fleet import dask_results

        stream = dask_results(tasks, scheduler=scheduler, workers=min(jobs, len(tasks)), retries=retries)
    else:
        stream = _serial(tasks, retries)
    for res in stream:
        report(res)
    return [results[r] for r in recipes]
