"""What the logs determine: the identifiability account of fitted parameters (issue 15, items 3, 5).

For each parameter of a least-squares fit, `assess` gives a status (`determined`, `weak`,
`undetermined`), the reason, a 95 % interval and, for a parameter that is not determined,
one line on the experiment of logs.md that would inform it.

The account reads the fit's Jacobian J = d(weighted residuals)/d(parameters) at the
solution and the reported standard errors; with an objective it also profiles the
likelihood. Its pieces:

- **Correlations** of the covariance (J^T J)^-1: a pair beyond `CORRELATION_WEAK` is weak.
- **Collinearity index** of the scaled sensitivities (Brun, Reichert, Kuensch: Practical
  identifiability analysis of large environmental simulation models, Water Resources
  Research 37 (2001) 1015-1030, eq. (6)): with the columns of J normalised to unit length,
  gamma_K = 1 / sqrt(lambda_min(S_K^T S_K)) for a subset K of parameters. gamma = 10 means a
  change of the output that one parameter makes can be undone to 10 % by the others of K;
  Brun et al. take 10-15 as the edge of what a fit separates. Normalising the columns
  makes the index free of the parameters' units and of the residuals' weights.
- **Not excited**: the parameter's standard error with all others known,
  sqrt(s / J_j^T J_j) (s the residual scale behind the reported errors), is as large as
  the parameter itself: the logs hardly depend on it.
- **At a bound** of the fit.
- **The 95 % interval**: theta +/- 1.96 stderr (`covariance`) where the cost is near
  quadratic in the parameter; else, and for every weak parameter, where the profile
  likelihood crosses its 95 % level (`profile likelihood`): the parameter held at a
  value, the others fitted again from the previous point (warm start), until the cost
  rises by chi2(1, 0.95) = 3.84 times the residual scale s. One parameter per worker
  process (`profile_intervals`); an interval that reaches a bound of the fit before its
  level says so (`bound_hits`).

`s` is what turns a cost difference into a chi-square one: the reported errors are
s (J^T J)^-1, so s_j = stderr_j^2 / [(J^T J)^-1]_jj per parameter; for a fit whose errors
include the residuals' correlation (`core.stats.effective_samples_factor`) the profile's
level is widened by the same factor, and the two intervals agree for a quadratic cost.

`account(result, profile)` gives the `FitResult` of a fitter its account from the
problems its fit recorded (`fitters.core.sensitivity`) and, for parameters outside any of
them, from its standard errors and correlations alone; `withhold` keeps an undetermined
parameter out of the profile (its previous value, `stderr: null` and the note).
"""

from __future__ import annotations

import itertools
import math
import os
from dataclasses import dataclass, field, replace
from typing import Any, Callable, Mapping, Sequence

import numpy as np

__all__ = ["CHI2_95", "COLLINEARITY_WEAK", "CORRELATION_WEAK", "Identifiability", "account", "assess",
           "collinearity", "profile_interval", "settle", "withhold"]

CHI2_95 = 3.841458820694124  # the 95 % quantile of chi-square with one degree of freedom
Z_95 = 1.959963984540054
# Brun et al. (2001): collinearity indices above 10-15 mark parameter sets the data do not
# separate; the upper end, so that a pair correlated at 0.995 (gamma = 14) is still determined
COLLINEARITY_WEAK = 15.0
CORRELATION_WEAK = 0.995  # |r| of a pair: gamma = 1 / sqrt(1 - |r|) = 14
# a parameter whose 95 % interval is wider than +/- this share of its value is weak
RELATIVE_WEAK = 0.25
# the profile's rise at theta +/- 1.96 stderr against 3.84 s: outside this band the cost is
# not near quadratic and the covariance interval is replaced by the profile's
QUADRATIC_BAND = (0.7, 1.4)


@dataclass(frozen=True)
class Identifiability:
    """What the logs say of one parameter.

    `interval` [the parameter's unit] is the 95 % interval, `interval_method` how it was
    had; `bound_hits` the sides ("lower", "upper") where the profile ran into a bound of
    the fit before its 95 % level, so that the interval is open there.
    `collinearity_index` is the largest of Brun et al.'s gamma over the parameter subsets
    that hold this one (up to four parameters).
    """

    status: str  # "determined" | "weak" | "undetermined"
    reason: str | None
    interval: tuple[float, float] | None
    interval_method: str | None  # "covariance" | "profile likelihood"
    next_experiment: str | None
    collinearity_index: float | None = None
    bound_hits: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {"status": self.status, "reason": self.reason,
                "interval": None if self.interval is None else [float(v) for v in self.interval],
                "interval_method": self.interval_method, "next_experiment": self.next_experiment,
                "collinearity_index": self.collinearity_index, "bound_hits": list(self.bound_hits)}

    def line(self, name: str, unit: str = "") -> str:
        """One line of a text report."""
        iv = ""
        if self.interval is not None:
            lo, hi = self.interval
            open_ = {"lower": "(bound) ", "upper": " (bound)"}
            iv = (f"  95 % [{'(bound) ' if 'lower' in self.bound_hits else ''}{lo:.4g}, {hi:.4g}"
                  f"{open_['upper'] if 'upper' in self.bound_hits else ''}] {unit} ({self.interval_method})")
        return f"{name:<22} {self.status:<12}{iv}" + (f"  {self.reason}" if self.reason else "")


# ---- the pieces ------------------------------------------------------------------------
def collinearity(jacobian: np.ndarray, subset: Sequence[int]) -> float:
    """Brun et al.'s collinearity index gamma_K of the columns `subset` of `jacobian`:
    1 / sqrt of the smallest eigenvalue of S^T S, S those columns normalised to unit
    length; inf where a column is zero or the columns are dependent."""
    s = np.asarray(jacobian, float)[:, list(subset)]
    norms = np.linalg.norm(s, axis=0)
    if np.any(~np.isfinite(norms)) or np.any(norms == 0):
        return math.inf
    s = s / norms
    lam = float(np.linalg.eigvalsh(s.T @ s)[0])
    return math.inf if lam <= 1e-300 else 1.0 / math.sqrt(lam)


def _worst_subset(jacobian: np.ndarray, j: int, free: Sequence[int], max_size: int = 4) -> tuple[float, tuple[int, ...]]:
    """The smallest subset of `free` with `j` whose index passes COLLINEARITY_WEAK (the
    largest index at that size), else the largest index over all subsets up to
    `max_size`; (gamma, the other members)."""
    others = [k for k in free if k != j]
    best: tuple[float, tuple[int, ...]] = (1.0, ())
    for size in range(1, min(max_size, len(others) + 1)):
        top = max(((collinearity(jacobian, (j, *c)), c) for c in itertools.combinations(others, size)),
                  key=lambda gc: gc[0], default=(1.0, ()))
        if top[0] > best[0]:
            best = top
        if best[0] > COLLINEARITY_WEAK:
            break
    return best


def _covariance(jacobian: np.ndarray) -> np.ndarray:
    """(J^T J)^-1 by the pseudo-inverse (a dependent column gives inf on its diagonal)."""
    jtj = jacobian.T @ jacobian
    d = np.sqrt(np.clip(np.diag(jtj), 1e-300, None))
    scaled = jtj / np.outer(d, d)  # equilibrated: parameters of very different units
    w, v = np.linalg.eigh(scaled)
    keep = w > 1e-13 * max(float(w[-1]), 1e-300)
    inv = (v[:, keep] / w[keep]) @ v[:, keep].T
    cov = inv / np.outer(d, d)
    if not np.all(keep):
        null = v[:, ~keep]
        # a direction the data do not see: its parameters' variances are unbounded
        hit = np.any(np.abs(null) > 1e-6, axis=1)
        cov[hit, hit] = np.inf
    return cov


# ---- the profile likelihood -----------------------------------------------------------
@dataclass(frozen=True)
class ProfileTask:
    """One parameter's profile: where it starts, its 95 % level of the cost, its bounds."""

    name: str
    value: float
    stderr: float
    level: float  # the cost rise of the 95 % interval: 3.84 s
    lower: float = -math.inf
    upper: float = math.inf


@dataclass(frozen=True)
class ProfileResult:
    name: str
    interval: tuple[float, float]
    bound_hits: tuple[str, ...]
    evaluations: int
    points: tuple[tuple[float, float], ...] = ()  # (value, cost rise) evaluated


def profile_interval(task: ProfileTask, cost: Callable[[str, float], float], cost0: float, *, max_steps: int = 12,
                     rtol: float = 0.05) -> ProfileResult:
    """Where the profile cost of `task.name` rises by `task.level` over `cost0`, each side.

    For a quadratic cost sqrt(rise) is linear in the parameter, so each step is a secant
    step on sqrt(rise) towards sqrt(level), from theta +/- 1.96 stderr; a step that
    overshoots more than fourfold is held to four times the last distance, and a side
    stops at its bound (a bound hit) or after `max_steps` evaluations (the last point
    with a rise below the level is then the interval's end, flagged as a bound hit of the
    search). `cost(name, value)` is the fit's least cost with the parameter held at
    `value` (warm-started by the caller from its previous point). The interval's end is
    found to within `rtol` of sqrt(level).
    """
    target = math.sqrt(task.level)
    ends: list[float] = []
    hits: list[str] = []
    points: list[tuple[float, float]] = []
    n_eval = 0
    for side, bound in ((-1.0, task.lower), (1.0, task.upper)):
        step = Z_95 * task.stderr if task.stderr > 0 and math.isfinite(task.stderr) else 0.1 * max(abs(task.value), 1e-12)
        below = (0.0, 0.0)  # (distance, sqrt rise) inside the level
        above: tuple[float, float] | None = None
        room = abs(bound - task.value) if math.isfinite(bound) else math.inf
        d = min(step, room)
        end, hit = None, None
        for _ in range(max_steps):
            theta = task.value + side * d
            rise = max(cost(task.name, theta) - cost0, 0.0)
            n_eval += 1
            points.append((theta, rise))
            g = math.sqrt(rise) if math.isfinite(rise) else math.inf
            if abs(g - target) <= rtol * target:
                end = theta
                break
            if g < target:
                below = (d, g)
                if d >= room * (1 - 1e-9):  # at the bound and still below the level
                    end, hit = theta, "lower" if side < 0 else "upper"
                    break
            else:
                above = (d, g)
            if above is None:  # extrapolate on the secant through the start (0, 0) or the last point inside
                d0, g0 = below
                nd = d0 + (target - g0) * (d0 / g0) if g0 > 0 else 4.0 * max(d0, step)
                nd = min(max(nd, 1.2 * d0), 4.0 * max(d0, step), room)
            else:  # interpolate between the last points on either side of the level
                (d0, g0), (d1, g1) = below, above
                nd = d0 + (target - g0) * (d1 - d0) / (g1 - g0) if math.isfinite(g1) and g1 > g0 else 0.5 * (d0 + d1)
                nd = min(max(nd, d0 + 0.05 * (d1 - d0)), d1 - 0.05 * (d1 - d0))
            d = nd
        if end is None:  # steps used up: the last distance known to lie inside
            end = task.value + side * below[0]
            hit = hit or ("lower" if side < 0 else "upper")
        ends.append(end)
        if hit:
            hits.append(hit)
    return ProfileResult(task.name, (min(ends), max(ends)), tuple(hits), n_eval, tuple(points))


_JOBS: dict[int, tuple[Callable[[str, float], float], float]] = {}  # the objective a forked worker profiles


def _profile_job(args: tuple[int, ProfileTask]) -> ProfileResult:
    key, task = args
    cost, cost0 = _JOBS[key]
    return profile_interval(task, cost, cost0)


def profile_intervals(tasks: Sequence[ProfileTask], cost: Callable[[str, float], float], cost0: float,
                      *, workers: int | None = None) -> dict[str, ProfileResult]:
    """`profile_interval` of each task, one parameter per worker process.

    The workers are forked, so that the objective (a closure over the fit's data) needs no
    pickling; in a process that may not fork children (a daemonic worker of a batch), with
    one task, or with `workers` 1 they run here one after the other."""
    import multiprocessing as mp

    if not tasks:
        return {}
    n = min(len(tasks), workers or os.cpu_count() or 1)
    can_fork = "fork" in mp.get_all_start_methods() and not mp.current_process().daemon
    if n <= 1 or not can_fork:
        return {t.name: profile_interval(t, cost, cost0) for t in tasks}
    from concurrent.futures import ProcessPoolExecutor

    key = id(cost)
    _JOBS[key] = (cost, cost0)
    try:
        with ProcessPoolExecutor(max_workers=n, mp_context=mp.get_context("fork")) as pool:
            return {r.name: r for r in pool.map(_profile_job, [(key, t) for t in tasks])}
    finally:
        _JOBS.pop(key, None)


# ---- the account --------------------------------------------------------------------------
def _fmt_names(names: Sequence[str]) -> str:
    return ", ".join(names)


def assess(names: Sequence[str], values: Sequence[float], jacobian: Any, stderr: Sequence[float | None],
           lower: Sequence[float] | None = None, upper: Sequence[float] | None = None, *,
           profile: Callable[[str, float], float] | None = None, hints: Mapping[str, str] | None = None,
           cost: float | None = None, residuals: Callable[[np.ndarray], np.ndarray] | None = None,
           report: Sequence[str] | None = None, workers: int | None = None) -> dict[str, Identifiability]:
    """The identifiability of each parameter of one least-squares fit.

    `jacobian` d(weighted residuals)/d(parameters) at the solution, shape (n_residuals,
    n_params), columns in `names` order, parameters in their own units; `stderr` the
    reported standard errors (None: none could be had); `lower`, `upper` the fit's bounds.
    `profile(name, value)` is the fit's least cost (sum of squared weighted residuals)
    with `name` held at `value`; `cost` the least cost itself (default: from `residuals`,
    else from `profile` at the solution). `residuals(theta)` the weighted residuals at a
    parameter vector: the cheap test of whether the cost is near quadratic along the
    covariance's line (without it `profile` is asked, two fits per parameter). `hints`
    maps a parameter to the one line on what would inform it (None: for names that are
    dotted profile keys, `molds.A.r_fz`, the registry's, `advice.for_key`). `report`: the names to
    give an account of (default all; the others, nuisance parameters, still count in the
    correlations and collinearities).
    """
    names = list(names)
    k = len(names)
    theta = np.asarray(values, float)
    J = np.asarray(jacobian, float).reshape(-1, k)
    lo = np.full(k, -np.inf) if lower is None else np.asarray(lower, float)
    hi = np.full(k, np.inf) if upper is None else np.asarray(upper, float)
    se = np.array([np.nan if s is None else float(s) for s in stderr])
    if hints is None:  # dotted profile keys (`molds.A.r_fz`): the registry's advice
        from imm_ident.advice import for_key

        hints = {n: line for n in names if "." in n and (line := for_key(n)) is not None}
    hints = dict(hints)
    wanted = names if report is None else [n for n in names if n in report]

    cov = _covariance(J)
    diag = np.diag(cov)
    # the residual scale behind the reported errors, per parameter: stderr^2 = s C_jj
    with np.errstate(divide="ignore", invalid="ignore"):
        s_j = np.where((diag > 0) & np.isfinite(diag) & np.isfinite(se), se**2 / diag, np.nan)
    if cost is None and residuals is not None:
        cost = float(np.sum(np.asarray(residuals(theta), float) ** 2))
    if cost is None and profile is not None:
        cost = float(profile(names[0], float(theta[0])))
    if np.any(np.isfinite(s_j)):
        s_all = float(np.nanmedian(s_j))
    else:  # no error bar at all (a singular covariance): the residuals' own scale
        s_all = cost / max(J.shape[0] - np.linalg.matrix_rank(J), 1) if cost is not None else 1.0
    s_j = np.where(np.isfinite(s_j), s_j, s_all)
    # where the fit gave no error bar but the logs determine the parameter all the same
    # (another one made the fit's covariance singular), its error from the pseudo-inverse
    se = np.where(np.isfinite(se) | ~np.isfinite(diag), se, np.sqrt(s_all * np.abs(diag)))
    with np.errstate(divide="ignore", invalid="ignore"):
        sd = np.sqrt(np.where(np.isfinite(diag), diag, np.inf))
        corr = cov / np.outer(sd, sd)
    col2 = np.sum(J**2, axis=0)
    # a parameter the residuals do not depend on is collinear with nothing: it is not excited
    free = [j for j in range(k) if col2[j] > 0 and np.isfinite(col2[j])]

    pre: dict[str, dict[str, Any]] = {}
    for j, n in enumerate(names):
        if n not in wanted:
            continue
        span = hi[j] - lo[j]
        ref = abs(theta[j]) if theta[j] != 0 else (1e-3 * span if math.isfinite(span) else math.nan)
        tol_b = 1e-6 * max(span if math.isfinite(span) else 0.0, abs(theta[j]), 1e-30)
        at_bound = bool(abs(theta[j] - lo[j]) <= tol_b or abs(theta[j] - hi[j]) <= tol_b)
        se_cond = math.sqrt(s_j[j] / col2[j]) if col2[j] > 0 else math.inf
        gamma, members = _worst_subset(J, j, free) if j in free else (math.inf, ())
        row = np.where(np.arange(k) == j, 0.0, np.nan_to_num(corr[j], nan=0.0))
        partner = int(np.argmax(np.abs(row))) if k > 1 else j
        r = float(row[partner]) if k > 1 else 0.0
        status, reason = "determined", None
        if col2[j] == 0 or not Z_95 * se_cond < ref:
            status, reason = "undetermined", "not excited by these logs"
        elif not math.isfinite(se[j]) and not at_bound:
            status, reason = "undetermined", ("collinear with " + _fmt_names([names[m] for m in members]) if members else "singular covariance")
        elif math.isfinite(se[j]) and not Z_95 * se[j] < ref:
            status, reason = "undetermined", f"its 95 % interval holds zero (+/- {Z_95 * se[j]:.3g} on {theta[j]:.4g})"
        elif at_bound:
            status, reason = "weak", "at a bound of the fit"
        collinear = gamma > COLLINEARITY_WEAK or abs(r) > CORRELATION_WEAK
        pre[n] = {"j": j, "status": status, "reason": reason, "gamma": gamma, "members": members, "partner": partner, "r": r,
                  "ref": ref, "collinear": collinear}

    # the profile likelihood for the weak, the collinear, the widely spread, and where the cost
    # is not near quadratic along the covariance's line through theta +/- 1.96 stderr
    needs_profile: list[str] = []
    for n, a in pre.items():
        j = a["j"]
        if a["status"] == "undetermined" and math.isfinite(se[j]):
            continue
        if a["status"] == "weak" or a["collinear"] or not math.isfinite(se[j]) or Z_95 * se[j] > RELATIVE_WEAK * a["ref"]:
            needs_profile.append(n)
            continue
        if cost is None:
            continue
        lvl = CHI2_95 * s_j[j]
        rises = []
        for side in (-1.0, 1.0):
            d = side * Z_95 * se[j]
            if residuals is not None and np.all(np.isfinite(cov[:, j])) and cov[j, j] > 0:
                step = np.clip(theta + cov[:, j] / cov[j, j] * d, lo, hi)  # the others where the linearised fit puts them
                rises.append(float(np.sum(np.asarray(residuals(step), float) ** 2)) - cost)
            elif profile is not None:
                rises.append(float(profile(n, theta[j] + d)) - cost)
        ratios = [x / lvl for x in rises if math.isfinite(x)]
        # along the line the others sit at their linearised optimum: a rise outside the band
        # says the cost is no parabola there, whichever way
        if len(ratios) < len(rises) or any(not (QUADRATIC_BAND[0] <= q <= QUADRATIC_BAND[1]) for q in ratios):
            needs_profile.append(n)
            a["nonquadratic"] = True

    results: dict[str, ProfileResult] = {}
    if profile is not None and cost is not None and needs_profile:
        tasks = [ProfileTask(n, float(theta[pre[n]["j"]]), float(se[pre[n]["j"]]) if math.isfinite(se[pre[n]["j"]]) else 0.0,
                             CHI2_95 * float(s_j[pre[n]["j"]]), float(lo[pre[n]["j"]]), float(hi[pre[n]["j"]]))
                 for n in needs_profile]
        results = profile_intervals(tasks, profile, cost, workers=workers)

    # the interval, and how wide it is against the value
    for n, a in pre.items():
        j = a["j"]
        a["interval"], a["method"], a["hits"] = None, None, ()
        pr = results.get(n)
        if pr is not None:
            a["interval"], a["method"], a["hits"] = pr.interval, "profile likelihood", pr.bound_hits
        elif math.isfinite(se[j]):
            a["interval"], a["method"] = (float(theta[j] - Z_95 * se[j]), float(theta[j] + Z_95 * se[j])), "covariance"
        if a["status"] == "undetermined":
            continue
        if len(a["hits"]) == 2:
            a["status"], a["reason"] = "undetermined", "the profile likelihood stays below its 95 % level from bound to bound"
            continue
        if a["interval"] is not None:
            lo_i, hi_i = a["interval"]
            down, up = (theta[j] - lo_i) / a["ref"], (hi_i - theta[j]) / a["ref"]
            if a["hits"] and a["status"] == "determined":
                a["status"], a["reason"] = "weak", f"its 95 % interval reaches the {a['hits'][0]} bound of the fit"
            elif max(down, up) > RELATIVE_WEAK and a["status"] == "determined":
                a["status"], a["reason"] = "weak", f"95 % interval -{100 * down:.0f} % / +{100 * up:.0f} % of its value"
            a["spread"] = max(down, up)
    # a parameter collinear with one the logs do not determine is not determined either: the
    # logs fix only the combination
    weak_first = {n for n, a in pre.items() if a["status"] != "determined"}
    for n, a in pre.items():
        if a.get("nonquadratic") and a["status"] == "determined" and a["reason"] is None:
            a["reason"] = "cost not near quadratic: interval from the profile likelihood"
        if not a["collinear"]:
            continue
        if a["gamma"] > COLLINEARITY_WEAK:
            group, what = [names[m] for m in a["members"]], f"collinearity index {a['gamma']:.3g} with"
        else:
            group, what = [names[a["partner"]]], f"correlated ({a['r']:+.3f}) with"
        loose = [g for g in group if g in weak_first]
        if a["status"] == "determined" and loose:
            a["status"], a["reason"] = "weak", f"{what} {_fmt_names(group)} ({_fmt_names(loose)} not determined)"
        elif a["status"] == "determined":
            a["reason"] = f"{what} {_fmt_names(group)}, but each determined within {100 * RELATIVE_WEAK:.0f} %"
        elif a["status"] == "weak" and a["reason"] and "interval" in a["reason"]:
            a["reason"] = f"{a['reason']}; {what} {_fmt_names(group)}"

    return {n: Identifiability(a["status"], a["reason"], a["interval"], a["method"],
                               hints.get(n) if a["status"] != "determined" else None,
                               None if not math.isfinite(a["gamma"]) else round(float(a["gamma"]), 4), tuple(a["hits"]))
            for n, a in pre.items()}


# ---- a fit result's account ---------------------------------------------------------------
def from_stderr(name: str, est: Any, correlations: Mapping[tuple[str, str], float], hint: str | None) -> Identifiability:
    """The account of a parameter no recorded problem holds (a change point, a bracket, a
    fit outside lmfit): from its standard error and the fit's correlations alone."""
    partners = [(b if a == name else a, r) for (a, b), r in correlations.items() if name in (a, b) and math.isfinite(r)]
    partner, r = max(partners, key=lambda pr: abs(pr[1]), default=(None, 0.0))
    if est.stderr is None or not math.isfinite(est.stderr):
        # no error bar: the fitter's note says why; it wrote the value, so it is not undetermined
        return Identifiability("weak", f"no error bar ({est.note or 'none could be had'})", None, None, hint)
    interval = (float(est.value - Z_95 * est.stderr), float(est.value + Z_95 * est.stderr))
    if partner is not None and abs(r) > CORRELATION_WEAK:
        return Identifiability("weak", f"correlated with {partner} ({r:+.3f})", interval, "covariance", hint)
    if est.value != 0 and Z_95 * est.stderr > RELATIVE_WEAK * abs(est.value):
        return Identifiability("weak", f"95 % interval +/- {100 * Z_95 * est.stderr / abs(est.value):.0f} % of its value", interval, "covariance", hint)
    reason = f"correlated with {partner} ({r:+.3f}) but separated" if partner is not None and abs(r) > 0.95 else None
    return Identifiability("determined", reason, interval, "covariance", None)


def account(result: Any, profile: Mapping[str, Any] | None = None, *, workers: int | None = None) -> Any:
    """`result` (a FitResult) with its identifiability account and without its problems'
    objectives (which do not pickle): every scalar parameter of `result.params` gets one,
    from the problem that holds it (`result.problems`, recorded by the fitter through
    `fitters.core.sensitivity`) or else from its standard error and correlations."""
    from imm_ident.advice import next_experiments
    from imm_ident.fitters.base import Estimate

    hints = next_experiments(result, profile or {})
    acc: dict[str, Identifiability] = {}
    for prob in result.problems:
        report = [n for n in prob.names if (n in result.params or n in prob.reported) and n not in acc]
        if not report:
            continue
        got = assess(prob.names, prob.values, prob.jacobian, prob.stderr_of(result.params), prob.lower, prob.upper,
                     profile=prob.profile, cost=prob.cost, residuals=prob.residuals, hints=hints, report=report,
                     workers=workers)
        for n, a in got.items():
            if n not in result.params and a.status != "undetermined":
                # the fitter's own test kept it out (its warnings say why)
                a = replace(a, status="undetermined", reason="left out by the fit" + (f"; {a.reason}" if a.reason else ""),
                            next_experiment=hints.get(n))
            acc[n] = a
    for name, est in result.params.items():
        if name not in acc and est.note != "given (Remark 4)":
            acc[name] = from_stderr(name, est, result.correlations, hints.get(name))
    for name, d in result.nested_params().items():  # written through `extra` (bulk_modulus.beta0, ...)
        if name not in acc and isinstance(d.get("value"), (int, float)):
            est = Estimate(float(d["value"]), str(d.get("unit", "")), d.get("stderr"), d.get("note"))
            acc[name] = from_stderr(name, est, result.correlations, hints.get(name))
    for name, a in acc.items():
        if a.status != "determined" and a.next_experiment is None and name in hints:
            acc[name] = replace(a, next_experiment=hints[name])
    return replace(result, identifiability=acc, problems=())


UNDETERMINED_NOTE = "undetermined by these logs"


def withhold(result: Any, profile: Mapping[str, Any] | None) -> Any:
    """`result` with its undetermined parameters kept out of the profile: each keeps the
    profile's previous value (with `stderr: null` and the note), or is not written where
    there was none. The account keeps them."""
    from imm_ident.fitters.base import Estimate

    section: Any = profile or {}
    for k in result.section:
        section = section.get(k, {}) if isinstance(section, Mapping) else {}
    params = dict(result.params)
    warnings = list(result.warnings)
    for name, a in result.identifiability.items():
        if a.status != "undetermined" or name not in params:
            continue
        note = f"{UNDETERMINED_NOTE}: {a.reason}" if a.reason else UNDETERMINED_NOTE
        prev = section.get(name) if isinstance(section, Mapping) else None
        if isinstance(prev, Mapping) and prev.get("value") is not None:
            params[name] = Estimate(float(prev["value"]), params[name].unit, None, note, source=prev.get("source"))
            warnings.append(f"{name} {note}: not written, the profile keeps its previous value {float(prev['value']):.4g} {params[name].unit}")
        else:
            del params[name]
            warnings.append(f"{name} {note}: not written (the profile had no value)")
    return replace(result, params=params, warnings=tuple(warnings))


def settle(result: Any, profile: Mapping[str, Any] | None, *, workers: int | None = None) -> Any:
    """A fitter's result as `fit` and `calibrate` report and write it: with its
    identifiability account, its undetermined parameters withheld (`withhold`). A failed
    fit gets no account (nothing of it is written)."""
    if not result.ok:
        return replace(result, problems=())
    return withhold(account(result, profile, workers=workers), profile)
