"""Batch calibration of one machine from a recipe (`imm-ident calibrate`).

Order of work: fits in dependency order into a working copy of the profile, checks of
the recovered values against a truth profile (reference machines), validation by
replaying logs the fits did not see, then the plots, the HTML report and JUnit. The
output profile is replaced atomically, and only when every fit succeeded; a failing fit
fails its machine (its dependents are skipped), not the batch.
"""

from __future__ import annotations

import math
import os
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from imm_ident import __version__
from imm_ident.errors import BadInput, ImmIdentError
from imm_ident.recipe import Recipe, Tolerance, fitter_of, load_recipe


def _progress(machine: str, msg: str) -> None:
    print(f"[{machine}] {msg}", file=sys.stderr, flush=True)


@dataclass
class FitOutcome:
    subsystem: str
    logs: list[Path]
    ok: bool
    seconds: float
    result: Any = None
    error: str | None = None
    plots: list[Path] = field(default_factory=list)
    plot_error: str | None = None
    exit_code: int = 0  # what `imm-ident fit` would exit with: 1 the fit failed, 2 bad input


@dataclass
class TruthCheck:
    key: str
    fitted: float | None
    true: float | None
    tolerance: str
    passed: bool
    error_text: str
    known: str | None = None  # the recipe says this check is known to fail, and why

    @property
    def counts(self) -> bool:
        """Whether this check decides the machine's verdict."""
        return self.known is None


@dataclass
class ValidationOutcome:
    log: Path
    channels: list[Any]
    plots: list[Path] = field(default_factory=list)
    error: str | None = None
    bands: Any = None  # the prediction bands (`replay.bands.Bands`), when drawn

    @property
    def passed(self) -> bool:
        return self.error is None and all(c.passed for c in self.channels)


@dataclass
class MachineOutcome:
    machine: str
    recipe: Path
    profile_path: Path
    report_path: Path | None = None
    fits: list[FitOutcome] = field(default_factory=list)
    truth_checks: list[TruthCheck] = field(default_factory=list)
    validations: list[ValidationOutcome] = field(default_factory=list)
    baseline: dict | None = None
    seconds: float = 0.0
    error: str | None = None
    tool: str = __version__

    @property
    def passed(self) -> bool:
        return (
            self.error is None
            and all(f.ok for f in self.fits)
            and all(t.passed for t in self.truth_checks if t.counts)
            and all(v.passed for v in self.validations)
        )

    def summary(self) -> str:
        nf = sum(f.ok for f in self.fits)
        nt = sum(t.passed for t in self.truth_checks)
        nk = sum(not t.counts and not t.passed for t in self.truth_checks)
        nv = sum(c.passed for v in self.validations for c in v.channels)
        nvt = sum(len(v.channels) for v in self.validations)
        s = f"{nf}/{len(self.fits)} fits"
        if self.truth_checks:
            s += f", {nt}/{len(self.truth_checks)} parameters within tolerance"
            if nk:
                s += f" ({nk} known to miss)"
        if nvt:
            s += f", {nv}/{nvt} validated channels above threshold"
        if self.error:
            s += f"; {self.error}"
        return s

    def baseline_value(self, section: tuple[str, ...], name: str) -> float | None:
        return _value(self.baseline, ".".join((*section, name))) if self.baseline else None


def _value(profile: dict | None, key: str) -> Any:
    """A parameter's value (or a curve, or any other node) at a dotted key path."""
    from imm_ident.profile.check import get_dotted

    node = get_dotted(profile, key)
    return node["value"] if isinstance(node, dict) and "value" in node else node


def check_truth(profile: dict, truth: dict, tolerances: list[Tolerance], undetermined: dict[str, str] | None = None) -> list[TruthCheck]:
    """Compare recovered parameters with the truth; curves knot by knot.

    `undetermined` maps the dotted keys the fits' identifiability account left undetermined
    to the reason: their check fails with it, whatever value the profile kept (a value the
    logs did not determine is not a recovered one)."""
    import numpy as np

    from imm_ident.models.curves import evaluate_curve

    checks = []
    for tol in tolerances:
        key, lo, hi = tol.key, -math.inf, math.inf
        if key.endswith("]") and "[" in key:  # a curve over part of its range: name[lo:hi]
            key, rng = key[:-1].split("[", 1)
            a, b = rng.split(":")
            lo, hi = float(a) if a else -math.inf, float(b) if b else math.inf
        if key in (undetermined or {}):
            checks.append(TruthCheck(tol.key, None, _value(truth, key), tol.describe(), False,
                                     f"undetermined by these logs ({undetermined[key]}); not checked"))
            continue
        fitted, true = _value(profile, key), _value(truth, key)
        if fitted is None or true is None:
            checks.append(TruthCheck(tol.key, None, None, tol.describe(), False, "missing in " + ("fit" if fitted is None else "truth")))
            continue
        if isinstance(fitted, dict) and "x" in fitted:  # a curve: every fitted knot
            x = np.asarray(fitted["x"], float)
            y_fit = np.asarray(fitted["y"], float)
            inside = (x >= lo) & (x <= hi)
            x, y_fit = x[inside], y_fit[inside]
            if x.size == 0:
                checks.append(TruthCheck(tol.key, None, None, tol.describe(), False, "no fitted knot in the range"))
                continue
            y_true = np.asarray(evaluate_curve(true, x), float)
            err = np.abs(y_fit - y_true)
            bound = tol.bound * np.abs(y_true) if tol.relative else np.full_like(err, tol.bound)
            worst = int(np.argmax(err / np.where(bound > 0, bound, np.inf)))
            ok = bool(np.all(err <= bound))
            text = (f"{err[worst] / abs(y_true[worst]) * 100:.2f} % at x={x[worst]:.4g}" if tol.relative
                    else f"{err[worst]:.3g} at x={x[worst]:.4g}")
            checks.append(TruthCheck(tol.key, float(y_fit[worst]), float(y_true[worst]), tol.describe(), ok, text))
            continue
        fitted, true = float(fitted), float(true)
        ok = tol.check(fitted, true)
        text = f"{(fitted - true) / abs(true) * 100:+.2f} %" if tol.relative and true != 0 else f"{fitted - true:+.3g}"
        checks.append(TruthCheck(tol.key, fitted, true, tol.describe(), ok, text))
    return checks


def _start_profile(recipe: Recipe) -> dict:
    from imm_ident.profile import read_profile

    if isinstance(recipe.constants, dict):
        data = {"schema": "imm-ident/profile/1", "machine": dict(recipe.machine), "constants": recipe.constants}
    else:
        data = read_profile(recipe.constants)
    mid = (data.get("machine") or {}).get("id")
    if mid != recipe.machine.get("id"):
        raise BadInput(f"machine '{recipe.machine.get('id')}' of the recipe, but constants are of '{mid}'", path=recipe.path)
    drive = recipe.machine.get("drive")
    if drive and drive != data["machine"].get("drive"):
        raise BadInput(f"drive '{drive}' of the recipe, but constants say '{data['machine'].get('drive')}'", path=recipe.path)
    data.setdefault("fits", [])
    return data


def output_paths(recipe: Recipe, out_dir: Path | None) -> tuple[Path, Path]:
    """Where a recipe's outputs go: (folder, profile). `--out` wins; else the recipe's
    `output`; else out/ beside the recipe. The profile is named after the machine."""
    file_name = recipe.output.name if recipe.output else f"{recipe.name}.yaml"
    if out_dir is None:
        out_dir = recipe.output.parent if recipe.output else recipe.path.parent / "out"
    return Path(out_dir), Path(out_dir) / file_name


def calibrate_recipe(
    recipe_path: str | Path,
    *,
    out_dir: Path | None = None,
    baseline: Path | None = None,
    plots: bool = True,
    bands: int = 0,
    seed: int = 0,
) -> MachineOutcome:
    """Run one recipe end to end. Bad recipe -> BadInput; fit failures are in the outcome.

    `bands` > 0: each validation log is replayed with that many parameter sets drawn
    from the fitted profile's uncertainty too (seeded by `seed`), for its prediction
    bands (`replay.bands`)."""
    t_start = time.perf_counter()
    recipe = load_recipe(recipe_path)  # a bad recipe fails here, before any heavy import

    from imm_ident.fitters.base import get_fitter
    from imm_ident.identifiability import settle
    from imm_ident.logs import read_log
    from imm_ident.logs.geometry import for_profile
    from imm_ident.profile import fits_record, read_profile, update_profile, write_profile

    name = recipe.name
    out_dir, profile_path = output_paths(recipe, out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    plot_dir = out_dir / f"{name}-plots"
    outcome = MachineOutcome(name, recipe.path, profile_path)
    if baseline is not None:
        outcome.baseline = read_profile(baseline)

    work = out_dir / f".{name}.work.yaml"
    write_profile(work, _start_profile(recipe))
    cache: dict[Path, Any] = {}

    def logs_for(paths: list[Path]) -> list[Any]:
        for p in paths:
            if p not in cache:
                cache[p] = read_log(p, channel_map=recipe.channel_map)
        return [cache[p] for p in paths]

    failed: set[str] = set()
    order = recipe.fit_order()
    _progress(name, f"{len(order)} fits: {', '.join(order)}")
    for sub in order:
        paths = recipe.fits[sub]
        t0 = time.perf_counter()
        blocked = [k for k in recipe.needs(sub) if k in failed]
        if blocked:
            outcome.fits.append(FitOutcome(sub, paths, False, 0.0, error=f"skipped: {', '.join(blocked)} failed"))
            failed.add(sub)
            _progress(name, f"fit {sub}: skipped ({', '.join(blocked)} failed)")
            continue
        _progress(name, f"fit {sub} ({len(paths)} log{'s' if len(paths) != 1 else ''}) ...")
        try:
            prof = read_profile(work)
            fitter = get_fitter(fitter_of(sub), prof["machine"]["drive"], **recipe.options.get(sub, {}))
            result = settle(fitter.fit(for_profile(logs_for(paths), prof), prof), prof)
            fo = FitOutcome(sub, paths, bool(result.ok), time.perf_counter() - t0, result=result)
            if result.ok:
                record = fits_record(subsystem=fitter_of(sub).replace("-", "_"), logs=paths, method=result.method,
                                     metrics=result.metrics, warnings=list(result.warnings),
                                     correlations=result.key_correlations())
                update_profile(work, result.section, result.section_values(), record, more=result.more_sections())
            else:
                fo.error = "fit refused: " + (result.failure or "; ".join(result.warnings))
                fo.exit_code = 1
            if plots:
                try:
                    fo.plots = list(fitter.plot(result, plot_dir / sub))
                except Exception as exc:  # a figure must not fail the fit: say so instead
                    fo.plot_error = f"plot failed: {type(exc).__name__}: {exc}"
                    _progress(name, f"fit {sub}: {fo.plot_error}")
        except ImmIdentError as exc:
            fo = FitOutcome(sub, paths, False, time.perf_counter() - t0, error=str(exc), exit_code=exc.exit_code)
        except Exception as exc:  # a bug in one fitter fails this machine only
            fo = FitOutcome(sub, paths, False, time.perf_counter() - t0, error=f"internal error: {type(exc).__name__}: {exc}",
                            exit_code=1)
        outcome.fits.append(fo)
        if not fo.ok:
            failed.add(sub)
        _progress(name, f"fit {sub}: {'ok' if fo.ok else 'FAILED'} in {fo.seconds:.2f} s" + ("" if fo.ok else f" ({fo.error})"))

    if recipe.refine:
        if failed:
            outcome.fits.append(FitOutcome("refine", recipe.refine, False, 0.0, error="skipped: a fit failed"))
            failed.add("refine")
            _progress(name, "refine: skipped (a fit failed)")
        else:
            fo = _refine(recipe, work, logs_for, name)
            outcome.fits.append(fo)
            if not fo.ok:
                failed.add("refine")

    fitted = read_profile(work)
    if recipe.truth is not None and recipe.tolerances:
        undetermined: dict[str, str] = {}  # in fit order: a later fit that determines a key clears it
        for f in outcome.fits:
            for n, a in (f.result.identifiability.items() if f.result is not None and f.ok else ()):
                key = ".".join((*f.result.section, n))
                if a.status == "undetermined":
                    undetermined[key] = a.reason or "no reason given"
                else:
                    undetermined.pop(key, None)
        outcome.truth_checks = check_truth(fitted, read_profile(recipe.truth), recipe.tolerances, undetermined)
        for t in outcome.truth_checks:
            t.known = recipe.known.get(t.key)
        bad = [t for t in outcome.truth_checks if not t.passed]
        _progress(name, f"truth: {len(outcome.truth_checks) - len(bad)}/{len(outcome.truth_checks)} within tolerance"
                  + "".join(f"\n    {t.key}: {t.error_text} (tolerance {t.tolerance})" + (" known: " + t.known if t.known is not None else "")
                            for t in bad)
                  + "".join(f"\n    {t.key}: known to miss, but within tolerance now" for t in outcome.truth_checks if t.known is not None and t.passed))

    if recipe.validate_logs and not failed:
        from imm_ident.replay import validate_log

        for p in recipe.validate_logs:
            _progress(name, f"validate {p.name} ...")
            try:
                v = validate_log(fitted, logs_for([p])[0], min_fit=recipe.min_fit_percent,
                                 plot_dir=plot_dir / "validation" if plots else None, bands=bands, seed=seed)
                vo = ValidationOutcome(p, v.channels, v.plots, error=v.error, bands=v.bands)
            except ImmIdentError as exc:
                vo = ValidationOutcome(p, [], error=str(exc))
            outcome.validations.append(vo)
            figures = ", ".join(f"{c.channel} {c.overall.fit_percent:.1f} %" for c in vo.channels)
            _progress(name, f"validate {p.name}: {'ok' if vo.passed else 'FAILED'} ({vo.error or figures})"
                      + (f"\n    {vo.bands.line()}" if vo.bands is not None else ""))
    elif recipe.validate_logs:
        outcome.error = "validation skipped: a fit failed"

    outcome.seconds = time.perf_counter() - t_start
    if all(f.ok for f in outcome.fits):
        os.replace(work, profile_path)
    else:
        partial = out_dir / f"{name}.partial.yaml"
        os.replace(work, partial)
        _progress(name, f"a fit failed: {profile_path} left as it was; what did fit is in {partial}")
    from imm_ident.report import write_report

    outcome.report_path = write_report(out_dir / f"{name}-report.html", outcome)
    return outcome


def _refine(recipe: Recipe, work: Path, logs_for, name: str) -> FitOutcome:
    """The recipe's `refine:` step on the working profile (`imm_ident.refine`), written
    into it as `imm-ident refine` would."""
    from imm_ident.profile import read_profile
    from imm_ident.refine import refine_logs, write_refined

    paths = recipe.refine
    t0 = time.perf_counter()
    _progress(name, f"refine ({len(paths)} logs) ...")
    try:
        prof = read_profile(work)
        result = refine_logs(prof, logs_for(paths), paths, profile_path=work, progress=lambda m: _progress(name, f"refine: {m}"))
        fo = FitOutcome("refine", paths, bool(result.ok), time.perf_counter() - t0, result=result)
        if result.ok:
            write_refined(work, result, prof, paths)
        else:
            fo.error, fo.exit_code = f"refine refused: {result.failure}", 1
    except ImmIdentError as exc:
        fo = FitOutcome("refine", paths, False, time.perf_counter() - t0, error=str(exc), exit_code=exc.exit_code)
    except Exception as exc:  # a bug in the refinement fails this machine only
        fo = FitOutcome("refine", paths, False, time.perf_counter() - t0, error=f"internal error: {type(exc).__name__}: {exc}",
                        exit_code=1)
    _progress(name, f"refine: {'ok' if fo.ok else 'FAILED'} in {fo.seconds:.2f} s" + ("" if fo.ok else f" ({fo.error})"))
    return fo


def junit_cases(outcome: MachineOutcome) -> list:
    from imm_ident.junit import Case

    cases = []
    for f in outcome.fits:
        cases.append(Case(outcome.machine, f"fit {f.subsystem}", f.seconds, None if f.ok else (f.error or "fit failed")))
    for t in outcome.truth_checks:
        text = f"{t.key}: error {t.error_text}, tolerance {t.tolerance}"
        if t.known is not None and not t.passed:
            cases.append(Case(outcome.machine, f"truth {t.key}", 0.0, skipped=f"known to miss ({t.known}): {text}"))
        else:
            cases.append(Case(outcome.machine, f"truth {t.key}", 0.0, None if t.passed else text))
    for v in outcome.validations:
        if v.error:
            cases.append(Case(outcome.machine, f"validate {v.log.name}", 0.0, v.error))
        for c in v.channels:
            fp = c.overall.fit_percent
            fail = None if c.passed else f"fit {fp:.2f} % below threshold {c.threshold:g} %"
            cases.append(Case(outcome.machine, f"validate {v.log.name} {c.channel}", 0.0, fail))
    if outcome.error:
        cases.append(Case(outcome.machine, "calibration", 0.0, outcome.error))
    return cases


def without_plot_data(o: "MachineOutcome") -> "MachineOutcome":
    """`o` with its fits' plot data dropped: the figures are drawn, and what a plot needed
    (models, closures) need not cross processes."""
    for f in o.fits:
        if f.result is not None:
            f.result = replace(f.result, plot_data=None)
    return o


def fmt_outcome(o: MachineOutcome) -> str:
    verdict = "PASS" if o.passed else "FAIL"
    lines = [f"{o.machine}: {verdict} ({o.summary()}) in {o.seconds:.1f} s"]
    lines.append(f"  profile: {o.profile_path if all(f.ok for f in o.fits) else '(not written: a fit failed)'}")
    lines.append(f"  report:  {o.report_path}")
    lines.extend(f"  validate {Path(v.log).name}: {v.bands.line()}" for v in o.validations if v.bands is not None)
    lines.extend(_failures(o))
    lines.extend(_not_determined(o))
    return "\n".join(lines)


def _not_determined(o: MachineOutcome) -> list[str]:
    """One line per fitted parameter the identifiability account did not call determined:
    status, reason, and what would inform it (the report has the whole account)."""
    out = []
    for f in o.fits:
        for k, a in (f.result.identifiability.items() if f.result is not None else ()):
            if a.status != "determined":
                out.append(f"  {f.subsystem} {'.'.join((*f.result.section, k))}: {a.status} ({a.reason})"
                           + (f"; next: {a.next_experiment}" if a.next_experiment else ""))
    return out


def _failures(o: MachineOutcome, most: int = 8) -> list[str]:
    """One line per failed fit, truth check and validated channel that decides the
    verdict (the first `most`, then how many more), so that a FAIL says why without
    opening the report."""
    out = [f"  fit {f.subsystem} failed: {f.error or 'see the report'}" for f in o.fits if not f.ok]
    for t in o.truth_checks:
        if t.counts and not t.passed:
            if t.fitted is None or t.true is None:
                out.append(f"  {t.key}: {t.error_text} (tolerance {t.tolerance})")
            else:
                out.append(f"  {t.key}: {t.fitted:.6g} against the true {t.true:.6g} ({t.error_text}; tolerance {t.tolerance})")
    for v in o.validations:
        name = Path(v.log).name
        if v.error:
            out.append(f"  validate {name}: {v.error}")
        for c in v.channels:
            if not c.passed:
                out.append(f"  validate {name}: {c.channel} fit {c.overall.fit_percent:.1f} % below {c.threshold:.1f} %")
    if len(out) > most:
        out = out[:most] + [f"  ... and {len(out) - most} more (see the report)"]
    return out
