"""The joint estimation itself: which parameters the logs inform, the bounded
least-squares fit of the output error (`scipy.optimize.least_squares`, trust-region
reflective, with the Jacobian of `Problem.jacobian`), and its result.

Which parameters (when `--params` does not say): those whose scaled sensitivity the
logs carry. With the Jacobian J of the weighted residuals over every candidate at the
start, scaled by each parameter's own size, a parameter is kept when its relative
standard error sqrt(s [(J^T J)^-1]_jj) over the kept set is below REL_INFORMED; the
worst is dropped and the rest tested again until all pass (a parameter the logs hardly
move, or one that others undo, is left as the profile has it). The identifiability
account (`imm_ident.identifiability.assess`) decides instead where it is installed:
its `undetermined` parameters are left out.

Standard errors: s (J^T J)^-1 at the solution, s the residuals' mean square per degree
of freedom, times the effective-sample factor of the residuals' correlation in time
(`fitters.core.stats.effective_samples_factor`, the length-weighted mean over the
compared channels).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import numpy as np

from imm_ident.fitters.base import Estimate
from imm_ident.refine.problem import Problem, channel_costs, describe_failures

#: a parameter whose relative standard error over the kept set exceeds this is not
#: informed by the logs (left out of the default set)
REL_INFORMED = 0.5
#: the optimiser stops when the cost falls by less than this share in a step
FTOL = 1.0e-4
#: at most this many evaluations of every log's residuals
MAX_NFEV = 30


@dataclass(frozen=True)
class Refined:
    """One refined parameter: start and refined value [SI], standard error (None: none
    could be had, `note` says why), bounds, unit."""

    key: str
    start: float
    value: float
    stderr: float | None
    unit: str
    lower: float
    upper: float
    note: str | None = None

    @property
    def at_bound(self) -> bool:
        tol = 1e-6 * max(abs(self.value), 1e-300)
        return abs(self.value - self.lower) <= tol or abs(self.value - self.upper) <= tol


@dataclass(frozen=True)
class RefineResult:
    """The outcome of a refinement (data): the parameters, correlations, the cost before
    and after per log and channel, the nuisance values, what was left out and why.

    `section`, `params`, `curves`, `nested_params` and `metrics` give it the shape of a
    fitter's result for the calibration report (`params` keyed by full key paths)."""

    refined: list[Refined]
    correlations: dict[tuple[str, str], float]
    costs_before: dict[str, dict[str, dict[str, float]]]
    costs_after: dict[str, dict[str, dict[str, float]]]
    offsets: dict[str, dict[str, float]]
    initial_positions: dict[str, list[float]]
    left_out: dict[str, str]
    warnings: tuple[str, ...]
    n_residuals: int
    n_replays: int
    seconds: float
    cost_before: float
    cost_after: float
    status: str
    ok: bool = True
    failure: str | None = None
    subsystem: str = "refine"
    section: tuple[str, ...] = ()
    curves: dict = field(default_factory=dict)
    plot_data: Any = None  # nothing to draw from; the shape of a fitter's result
    method: str = "output error over all logs (scipy least_squares, trf), zero errors projected out, initial positions free"

    @property
    def params(self) -> dict[str, Estimate]:
        return {r.key: Estimate(r.value, r.unit, r.stderr, r.note) for r in self.refined}

    def nested_params(self) -> dict:
        return {}

    @property
    def metrics(self) -> dict[str, float]:
        n = max(self.n_residuals, 1)
        return {"rmse": math.sqrt(2 * self.cost_after / n), "nrmse": math.sqrt(self.cost_after / max(self.cost_before, 1e-300)),
                "r2": 1.0 - self.cost_after / max(self.cost_before, 1e-300), "n_samples": int(self.n_residuals),
                "cost_before": self.cost_before, "cost_after": self.cost_after, "replays": int(self.n_replays)}

    def to_json(self) -> dict[str, Any]:
        return {
            "ok": self.ok, "failure": self.failure, "status": self.status, "method": self.method,
            "params": {r.key: {"start": r.start, "value": r.value, "stderr": r.stderr, "unit": r.unit,
                               "lower": None if math.isinf(r.lower) else r.lower, "upper": None if math.isinf(r.upper) else r.upper,
                               "at_bound": r.at_bound, "note": r.note} for r in self.refined},
            "correlations": {f"{a}:{b}": c for (a, b), c in self.correlations.items()},
            "cost": {"before": self.costs_before, "after": self.costs_after},
            "offsets": self.offsets, "initial_positions": self.initial_positions,
            "left_out": self.left_out, "warnings": list(self.warnings), "metrics": self.metrics,
            "seconds": self.seconds,
        }

    def report(self) -> str:
        lines = ["[[Refine: output error over all logs]]", f"    method       = {self.method}",
                 f"    status       = {self.status}",
                 f"    residuals    = {self.n_residuals} in {len(self.costs_after)} log(s), {self.n_replays} replays, {self.seconds:.1f} s",
                 f"    cost         = {self.cost_before:.6g} -> {self.cost_after:.6g} (half the sum of squared residuals in noise levels)",
                 "[[Parameters]] start -> refined +/- stderr"]
        for r in self.refined:
            err = "n/a" if r.stderr is None else f"{r.stderr:.3g}"
            rel = "" if r.stderr is None or r.value == 0 else f" ({abs(r.stderr / r.value) * 100:.2f}%)"
            move = "" if r.start == 0 else f"  [{(r.value - r.start) / abs(r.start) * 100:+.2f} %]"
            flag = "  (at a bound)" if r.at_bound else ""
            lines.append(f"    {r.key:<28} {r.start: .6g} -> {r.value: .6g} +/- {err}{rel} [{r.unit}]{move}{flag}"
                         + (f"  ({r.note})" if r.note else ""))
        if self.correlations:
            strong = sorted(((k, v) for k, v in self.correlations.items() if abs(v) >= 0.5), key=lambda kv: -abs(kv[1]))
            lines.append("[[Correlations]] (unreported correlations are < 0.5)")
            lines.extend(f"    C({a}, {b}) = {v:+.4f}" for (a, b), v in strong[:30])
            if len(strong) > 30:
                lines.append(f"    ... and {len(strong) - 30} more (--json)")
        lines.append("[[Cost per log and channel]] mean squared residual in noise levels, before -> after (RMS error)")
        for log, chans in self.costs_after.items():
            parts = []
            for ch, a in chans.items():
                b = self.costs_before.get(log, {}).get(ch, {})
                parts.append(f"{ch} {b.get('cost', float('nan')):.3g} -> {a['cost']:.3g}")
            lines.append(f"    {log}: " + ", ".join(parts))
        if self.left_out:
            lines.append("[[Left as they were]]")
            lines.extend(f"    {k}: {why}" for k, why in self.left_out.items())
        if self.warnings:
            lines.append("[[Warnings]]")
            lines.extend(f"    - {w}" for w in self.warnings)
        if self.failure:
            lines.append(f"[[Refused]] {self.failure}")
        return "\n".join(lines)


def covariance(jac: np.ndarray, residuals: np.ndarray, n_free: int, factor: float = 1.0) -> tuple[np.ndarray, float]:
    """s (J^T J)^-1 times `factor`, and s (the mean square per degree of freedom);
    a singular direction gets an infinite variance."""
    m = residuals.size
    s = float(residuals @ residuals) / max(m - n_free, 1)
    u, sv, vt = np.linalg.svd(jac, full_matrices=False)
    tiny = sv.max(initial=0.0) * max(jac.shape) * np.finfo(float).eps
    inv = np.where(sv > tiny, 1.0 / np.where(sv > tiny, sv, 1.0) ** 2, np.inf)
    with np.errstate(invalid="ignore"):
        cov = (vt.T * np.where(np.isinf(inv), 0.0, inv)) @ vt
    singular = ~np.isfinite(inv)
    if singular.any():  # the parameters in a null direction have no variance bound
        weight = np.abs(vt[singular]).max(axis=0) > 1e-8
        cov[weight, :] = np.inf
        cov[:, weight] = np.inf
    return cov * s * factor, s


def informed(problem: Problem, jac: np.ndarray, residuals: np.ndarray) -> tuple[list[int], dict[int, str]]:
    """The indices of `problem.params` the logs inform, and why each other one is not
    (module doc). `jac` over every variable at the start."""
    n_par = len(problem.params)
    keep = list(range(n_par))
    why: dict[int, str] = {}
    for i in list(keep):
        if not np.any(jac[:, i]):
            keep.remove(i)
            why[i] = "no log's outputs move with it"
    assessed = _assess(problem, jac, residuals, keep)
    if assessed is not None:
        for i, (status, reason) in assessed.items():
            if status == "undetermined":
                keep.remove(i)
                why[i] = f"undetermined by these logs ({reason})" if reason else "undetermined by these logs"
        return keep, why
    nuis = list(range(n_par, problem.n_vars))
    while keep:
        cols = keep + nuis
        cov, _ = covariance(jac[:, cols], residuals, len(cols))
        rel = np.sqrt(np.diag(cov)[: len(keep)])  # x is the value over its own size: relative errors
        worst = int(np.argmax(rel))
        if rel[worst] <= REL_INFORMED:
            break
        i = keep.pop(worst)
        why[i] = (f"the logs do not determine it (relative standard error {rel[worst] * 100:.0f} % with the others free)"
                  if np.isfinite(rel[worst]) else "the logs do not determine it (others undo its effect)")
    return keep, why


def _assess(problem: Problem, jac: np.ndarray, residuals: np.ndarray, keep: list[int]) -> dict[int, tuple[str, str | None]] | None:
    """The identifiability account's status of each kept parameter, None where the
    account is not installed."""
    try:
        from imm_ident.identifiability import assess
    except ImportError:
        return None
    nuis = list(range(len(problem.params), problem.n_vars))
    cols = keep + nuis
    cov, _ = covariance(jac[:, cols], residuals, len(cols))
    se = np.sqrt(np.diag(cov))
    lo, hi = problem.bounds()
    names = [problem.params[i].key for i in keep] + [f"nuisance[{j}]" for j in nuis]
    x0 = problem.x0()
    out = assess(names, x0[cols], jac[:, cols], se, lo[cols], hi[cols])
    return {i: (out[problem.params[i].key].status, out[problem.params[i].key].reason) for i in keep}


def refine(problem: Problem, *, select: bool = True, progress: Callable[[str], None] | None = None) -> RefineResult:
    """Fit the problem's parameters (with `select`, only those the logs inform) and the
    initial positions; the result with standard errors and costs."""
    from scipy.optimize import least_squares

    from imm_ident.fitters.core.stats import effective_samples_factor

    say = progress or (lambda _msg: None)
    t_start = time.perf_counter()
    x0 = problem.x0()
    r0 = problem.residuals(x0)
    names = [c.path for c in problem.cases]
    before = dict(zip(names, channel_costs(problem, r0)))
    cost0 = 0.5 * float(r0 @ r0)
    warnings = [f"replay failed at the start: {w}" for w in describe_failures(problem)]
    if problem.failures:
        return _failed(problem, before, cost0, warnings, t_start, "the profile's replay fails on a log: " + describe_failures(problem)[0])
    left_out: dict[str, str] = {}
    if select:
        say(f"sensitivities of {len(problem.params)} parameters over {len(problem.cases)} logs ...")
        jac0 = problem.jacobian(x0)
        keep, why = informed(problem, jac0, r0)
        left_out = {problem.params[i].key: w for i, w in why.items()}
        kept_cols = keep + list(range(len(problem.params), problem.n_vars))
        problem = _subset(problem, keep)
        jac0 = jac0[:, kept_cols]
        x0 = problem.x0()
        problem._last = (x0.tobytes(), problem._last[1])
    else:
        jac0 = None
    if not problem.params:
        return _failed(problem, before, cost0, warnings, t_start, "no parameter the logs inform", left_out=left_out)
    say(f"refining {len(problem.params)} parameters and {len(problem.positions)} initial positions ...")
    lo, hi = problem.bounds()
    x0 = np.clip(x0, lo, hi)
    first = {"jac": jac0}

    def jac(x: np.ndarray) -> np.ndarray:
        if first["jac"] is not None and np.array_equal(x, x0):
            j, first["jac"] = first["jac"], None
            return j
        return problem.jacobian(x)

    problem.failures.clear()
    sol = least_squares(problem.residuals, x0, jac=jac, bounds=(lo, hi), method="trf", x_scale="jac",
                        ftol=FTOL, xtol=1e-6, gtol=1e-8, max_nfev=MAX_NFEV)
    if problem.failures:
        warnings.append(f"{len(problem.failures)} log(s) had replays that failed on the way (bad points, stepped back from): "
                        + "; ".join(describe_failures(problem)[:3]))
    x = sol.x
    r = problem.residuals(x)
    cost = 0.5 * float(r @ r)
    if not cost < cost0 * (1 + 1e-12):
        x, r, cost = x0, problem.residuals(x0), cost0
        warnings.append("the refinement found no better point: the profile's values are kept")
    after = dict(zip(names, channel_costs(problem, r)))
    factor = _correlation_factor(problem, r, effective_samples_factor)
    n_offsets = sum(proj for c in problem.cases for _, proj in c.blocks)
    cov, _ = covariance(sol.jac, r, problem.n_vars + n_offsets, factor)
    n_par = len(problem.params)
    se = np.sqrt(np.diag(cov))[:n_par]
    values = problem.values(x)
    refined = []
    for p, v, e in zip(problem.params, values, se):
        stderr = float(e * p.scale) if np.isfinite(e) else None
        note = None if stderr is not None else "singular covariance: the logs do not separate it from others"
        refined.append(Refined(p.key, p.start, float(v), stderr, p.unit, p.lower, p.upper, note))
    corr = {}
    d = np.sqrt(np.diag(cov)[:n_par])
    for i in range(n_par):
        for j in range(i + 1, n_par):
            if np.isfinite(d[i]) and np.isfinite(d[j]) and d[i] > 0 and d[j] > 0:
                corr[(problem.params[i].key, problem.params[j].key)] = float(cov[i, j] / (d[i] * d[j]))
    for ref in refined:
        if ref.at_bound:
            warnings.append(f"{ref.key} ended at a bound of its physical range ({ref.value:g} {ref.unit})")
    offsets = dict(zip(names, problem.offsets(x)))
    positions = {names[k]: [s["screw_position"] for s in problem.states(x, k)] for k in range(len(problem.cases))}
    return RefineResult(refined, corr, before, after, offsets, positions, left_out, tuple(warnings), int(r.size),
                        problem.n_replays, time.perf_counter() - t_start, cost0, cost, sol.message)


def _correlation_factor(problem: Problem, r: np.ndarray, factor_of: Callable[[np.ndarray], float]) -> float:
    """The length-weighted mean effective-sample factor over the compared channels."""
    total, n = 0.0, 0
    for c in problem.cases:
        for rows, _ in c.blocks:
            seg = r[rows]
            total += factor_of(seg) * seg.size
            n += seg.size
    return total / n if n else 1.0


def _subset(problem: Problem, keep: Sequence[int]) -> Problem:
    sub = Problem.__new__(Problem)
    sub.__dict__.update(problem.__dict__)
    sub.params = [problem.params[i] for i in keep]
    return sub


def _failed(problem: Problem, before, cost0: float, warnings: list[str], t_start: float, why: str,
            left_out: dict[str, str] | None = None) -> RefineResult:
    return RefineResult([], {}, before, before, {}, {}, left_out or {}, tuple(warnings), problem.n_rows, problem.n_replays,
                        time.perf_counter() - t_start, cost0, cost0, "not run", ok=False, failure=why)


__all__ = ["FTOL", "MAX_NFEV", "REL_INFORMED", "RefineResult", "Refined", "covariance", "informed", "refine"]

