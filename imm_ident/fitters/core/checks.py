"""A fitter's judgement of its own result (issue 19, item 3).

A fit that fails is never written. Before a fitter calls its result ok it runs the checks
below on its own residuals and parameters; `judge` turns the first failed one into the
result's one-line `failure` (and `ok = False`), which `imm-ident fit` reports with exit 1
and the profile untouched, and `calibrate` as the machine's failure.

Each check is a small pure function returning a `Check`; thresholds are keyword
arguments with the reason for their default in the docstring, so that a fitter that
needs another one says so where it calls it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Sequence

import numpy as np

from imm_ident.fitters.core.lmfit_stats import at_bound, bound_side


@dataclass(frozen=True)
class Check:
    """One check of a fit's result: its name, whether it passed, and a one-line detail."""

    name: str
    passed: bool
    detail: str

    def line(self) -> str:
        return f"{'ok' if self.passed else 'FAILED'}: {self.name}: {self.detail}"


def better_than_constant(y: np.ndarray, yfit: np.ndarray, *, what: str, r2_min: float = 0.0) -> Check:
    """The fitted model reproduces `y` better than its mean does (r2 > `r2_min`).

    r2 = 1 - sum (y - yfit)^2 / sum (y - mean y)^2; below 0 the model is worse than a
    constant, whatever its parameters mean. Fitters whose model holds a constant (a
    Coulomb term, an offset) reach r2 >= 0 at any least-squares optimum, so r2 < 0 means
    the optimiser stopped somewhere else.
    """
    y = np.asarray(y, float)
    r = y - np.asarray(yfit, float)
    ss = float(np.sum((y - y.mean()) ** 2))
    if y.size < 2 or ss <= 0:
        return Check("better than a constant", True, f"{what}: no spread to compare with")
    r2 = 1.0 - float(np.sum(r**2)) / ss
    ok = bool(np.isfinite(r2) and r2 > r2_min)
    return Check("better than a constant", ok, f"{what}: r2 = {r2:.4g}" + ("" if ok else f" (needs > {r2_min:g}: the fitted model reproduces the data worse than their mean)"))


def unbiased(resid: np.ndarray, *, what: str, inflate: float = 1.0, z_max: float = 5.0, share_max: float = 0.25) -> Check:
    """The residuals' mean is near zero against their scatter.

    Fails when the mean is both significant (|mean| above `z_max` standard errors of a
    mean, sd sqrt(inflate / n), `inflate` the residuals' correlation length in samples)
    and material (above `share_max` of their standard deviation). The second condition
    keeps a model error that a large sample makes significant but that is small against
    the noise; a fit whose residuals sit a quarter of their scatter off zero over the
    whole of its data has missed a level that it could have fitted.
    """
    r = np.asarray(resid, float)
    r = r[np.isfinite(r)]
    if r.size < 3:
        return Check("unbiased residuals", True, f"{what}: too few residuals to judge")
    m, sd = float(np.mean(r)), float(np.std(r, ddof=1))
    if sd <= 0:
        return Check("unbiased residuals", True, f"{what}: residuals without scatter")
    z = m / (sd * math.sqrt(max(inflate, 1.0) / r.size))
    ok = not (abs(z) > z_max and abs(m) > share_max * sd)
    return Check("unbiased residuals", ok, f"{what}: mean {m:.4g} = {m / sd:+.2f} sd ({z:+.3g} standard errors)")


def groups_unbiased(resid: np.ndarray, groups: Sequence[np.ndarray], labels: Sequence[str], *, what: str, sigma: float, share_max: float = 3.0) -> Check:
    """No group of samples (a plateau, a step, a log) sits far from the fitted model.

    A group fails when its mean residual exceeds `share_max` times `sigma`, the scatter of
    single residuals about the fit: a model that passes 3 sigma away from everything one
    plateau measured does not describe that plateau, however well it fits the others.
    """
    worst, name = 0.0, ""
    r = np.asarray(resid, float)
    for g, lab in zip(groups, labels):
        if np.count_nonzero(g) == 0:
            continue
        m = float(np.mean(r[g]))
        if abs(m) > abs(worst):
            worst, name = m, lab
    if sigma <= 0 or not name:
        return Check("no group off the model", True, f"{what}: nothing to compare")
    ok = abs(worst) <= share_max * sigma
    return Check("no group off the model", ok, f"{what}: worst mean residual {worst:.4g} ({worst / sigma:+.2f} sigma) on {name}")


def pushed_to_bound(name: str, value: float, lo: float, hi: float, resid: np.ndarray, dresid: np.ndarray, *, sigma: float, inflate: float = 1.0, z_min: float = 2.0) -> Check:
    """A parameter at a bound is there because the data push it there.

    `resid` are the residuals (data - model) at the solution, `dresid` their derivative
    with respect to the parameter. Moving the parameter inwards by d changes the sum of
    squares by -2 d (inward) r . dr/dtheta; the data push it to the bound when that change
    is positive by more than `z_min` times its noise, sigma ||dr/dtheta|| sqrt(inflate).
    A parameter away from its bounds passes. An optimiser that drifted along a flat valley
    until a bound stopped it fails: the value there is the bound's, not the data's.
    """
    inward = float(bound_side(_Bounded(value, lo, hi)))
    if inward == 0:
        return Check("bounds", True, f"{name} inside its bounds")
    g = np.asarray(dresid, float)
    norm = float(np.linalg.norm(g))
    if norm == 0 or sigma <= 0:
        return Check("bounds", False, f"{name} = {value:.4g} at a bound of the fit, and the data do not depend on it")
    # sum of squares S = r.r with r = data - model; dS/dtheta = 2 r . dr/dtheta
    z = inward * float(np.dot(np.asarray(resid, float), g)) / (sigma * norm * math.sqrt(max(inflate, 1.0)))
    ok = z > z_min
    return Check("bounds", ok, f"{name} = {value:.4g} at a bound of the fit; the data push it there at {z:.2f} sigma" + ("" if ok else f" (needs > {z_min:g})"))


def better_than_start(cost: float, cost_start: float, *, what: str, rel_tol: float = 1e-9) -> Check:
    """The fitted parameters reproduce the data at least as well as the starting guess."""
    if not np.isfinite(cost):
        return Check("better than the start", False, f"{what}: the fitted cost is not finite")
    if not np.isfinite(cost_start):
        return Check("better than the start", True, f"{what}: cost {cost:.4g} (the start's is not finite)")
    ok = cost <= cost_start * (1.0 + rel_tol)
    return Check("better than the start", ok, f"{what}: cost {cost:.4g} against {cost_start:.4g} at the start")


def share_kept(n_kept: int, n_total: int, *, what: str, min_share: float = 0.9) -> Check:
    """A robust fit that calls most of the data outliers fitted something else.

    Outlier rejection is for a few bad samples (spikes, a glitch); when more than
    1 - `min_share` of the samples lie beyond the outlier limit the model does not describe
    the data, and statistics over the kept samples alone would hide it.
    """
    share = n_kept / n_total if n_total else 1.0
    ok = share >= min_share
    return Check("outliers few", ok, f"{what}: {n_total - n_kept} of {n_total} samples left out as outliers ({100 * (1 - share):.3g} %)")


def finite(values: dict[str, float], *, what: str) -> Check:
    """Every fitted value is a finite number."""
    bad = [k for k, v in values.items() if not np.isfinite(v)]
    return Check("finite", not bad, f"{what}: " + (f"{', '.join(bad)} not finite" if bad else "all values finite"))


def judge(result: Any, checks: Sequence[Check]) -> Any:
    """The `FitResult` with its checks recorded; not ok, with the first failure's line,
    when one failed. A result already failed keeps its reason."""
    checks = tuple(checks)
    failed = [c for c in checks if not c.passed]
    out = replace(result, checks=tuple(result.checks) + checks)
    if failed and result.ok:
        c = failed[0]
        return replace(out, ok=False, failure=f"{c.name}: {c.detail}")
    return out


@dataclass(frozen=True)
class _Bounded:
    value: float
    min: float
    max: float


def lmfit_checks(final: Any, resid_fn: Any, *, what: str, starts: Sequence[Any] = (), inflate: float = 1.0, sign: float = 1.0) -> list[Check]:
    """The checks that any lmfit result allows, from its residual function alone.

    `final` is an lmfit result or its Parameters; `resid_fn(params)` gives the residuals the fit minimised (weighted or not); `sign`
    is +1 when they are data - model, -1 when model - data. Returns: finite values,
    unbiased residuals, each varying parameter at a bound pushed there by the data (its
    derivative by a finite step inwards), and the sum of squares no worse than at the
    best of `starts` (each taken under the final fit's fixed values).
    """
    params = getattr(final, "params", final)  # a MinimizerResult or its Parameters
    r = sign * np.asarray(resid_fn(params), float)
    out = [finite({n: float(p.value) for n, p in params.items() if p.vary}, what=what), unbiased(r, what=what, inflate=inflate)]
    sigma = float(np.std(r)) if r.size > 1 else 0.0
    for n, p in params.items():
        inward = bound_side(p) if p.vary else 0
        if inward == 0:
            continue
        span = (p.max - p.min) if np.isfinite(p.max - p.min) else max(abs(p.value), 1.0)
        h = inward * 1e-4 * span
        q = params.copy()
        q[n].set(value=p.value + h)
        dr = (sign * np.asarray(resid_fn(q), float) - r) / h
        out.append(pushed_to_bound(n, p.value, p.min, p.max, r, dr, sigma=sigma, inflate=inflate))
    if starts:
        cost0 = np.inf
        for s0 in starts:
            s0 = s0.copy()
            for n, p in params.items():
                if not p.vary and n in s0:
                    s0[n].set(value=p.value, vary=False)
            cost0 = min(cost0, float(np.sum(np.asarray(resid_fn(s0), float) ** 2)))
        out.append(better_than_start(float(np.sum(r**2)), cost0, what=what))
    return out
