"""What the identifiability account needs of an lmfit fit, recorded by the fitter (issue 15).

A fitter that fits with lmfit records its final fit as a `Problem` with `from_lmfit`: the
Jacobian of the residuals it minimised at the solution (central differences, in the
profile's units), the standard errors it reports, the bounds, the least cost, and two
callables over the same residual function: `residuals(theta)` at a parameter vector and
`profile(name, value)`, the least cost with one parameter held (the same minimiser and
options as the fit, warm-started from the last point of the same parameter and side).
`imm_ident.identifiability.account` turns the problems of a `FitResult` into its account;
the fitter writes no statistics of its own for it.

Parameters fitted as logarithms (`ln_r_fz` for r_fz) are given in the profile's units:
the Jacobian's column is divided by the value (d r / d theta = d r / d ln theta / theta),
the held value is taken as its logarithm.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from imm_ident.fitters.core.lmfit_stats import stderr as lmfit_stderr

__all__ = ["Problem", "from_lmfit"]


@dataclass(frozen=True)
class Problem:
    """One least-squares fit as the identifiability account reads it.

    `names` are the profile's names of its varying parameters where it has them (the
    others, nuisance parameters, by their lmfit names); `values`, `stderr`, `lower`,
    `upper` in the same units; `jacobian` d(weighted residuals)/d(parameters), shape
    (n_residuals, len(names)); `cost` the sum of squared weighted residuals at the solution.
    """

    names: tuple[str, ...]
    values: tuple[float, ...]
    jacobian: np.ndarray
    stderr: tuple[float | None, ...]
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    cost: float
    residuals: Callable[[np.ndarray], np.ndarray] | None = None
    profile: Callable[[str, float], float] | None = None
    reported: tuple[str, ...] = ()  # the profile's parameters among `names` (the rest are nuisances)

    def stderr_of(self, params: Mapping[str, Any]) -> list[float | None]:
        """The standard errors the result reports (its `params`' Estimates, which may hold
        more than the fit's own: an upstream default's range, say), the fit's own for the
        nuisance parameters."""
        out = []
        for n, s in zip(self.names, self.stderr):
            e = params.get(n)
            out.append(e.stderr if e is not None and abs(e.value - self.values[self.names.index(n)]) <= 1e-9 * max(abs(e.value), 1e-300) else s)
        return out


def from_lmfit(result: Any, resid_fn: Callable[[Any], np.ndarray], *, names: Mapping[str, str] | None = None,
               log: Sequence[str] = (), inflate: float = 1.0, minimize: Mapping[str, Any] | None = None) -> Problem:
    """The `Problem` of an lmfit `result` whose residuals are `resid_fn(params)`.

    `names` maps lmfit names to the profile's (`{"ln_r_fz": "r_fz"}`); `log` lists the
    lmfit names that are the logarithms of their profile parameter; `inflate` is the
    residuals' correlation factor the reported errors are scaled by (their square root);
    `minimize` the keyword arguments of `lmfit.minimize` of the fit (method, loss, ...)
    for the profile's fits.
    """
    import lmfit

    names = dict(names or {})
    best = result.params
    free = [n for n, p in best.items() if p.vary]
    shown = tuple(names.get(n, n) for n in free)
    lm_vals = np.array([best[n].value for n in free], float)
    is_log = np.array([n in log for n in free])

    def to_profile(v: np.ndarray) -> np.ndarray:
        out = np.array(v, float)
        out[is_log] = np.exp(out[is_log])
        return out

    def to_lmfit(theta: np.ndarray) -> np.ndarray:
        out = np.array(theta, float)
        out[is_log] = np.log(np.maximum(out[is_log], 1e-300))
        return out

    def with_values(v: np.ndarray) -> Any:
        p = best.copy()
        for n, x in zip(free, v):
            p[n].set(value=float(np.clip(x, p[n].min, p[n].max)))
        return p

    r0 = np.asarray(resid_fn(best), float)
    J = np.empty((r0.size, len(free)))
    for j, n in enumerate(free):
        p = best[n]
        se = lmfit_stderr(p)
        span = p.max - p.min
        h = 0.05 * se if se is not None and se > 0 else 1e-4 * max(abs(p.value), 1e-3 * span if math.isfinite(span) else 1.0, 1e-12)
        up, dn = min(p.value + h, p.max), max(p.value - h, p.min)
        v_up, v_dn = lm_vals.copy(), lm_vals.copy()
        v_up[j], v_dn[j] = up, dn
        J[:, j] = (np.asarray(resid_fn(with_values(v_up)), float) - np.asarray(resid_fn(with_values(v_dn)), float)) / (up - dn)
    vals = to_profile(lm_vals)
    J = np.where(is_log, J / np.where(vals != 0, vals, 1.0), J)  # d r / d theta = d r / d ln theta / theta
    errs = []
    for j, n in enumerate(free):
        se = lmfit_stderr(best[n], inflate)
        errs.append(None if se is None else (vals[j] * se if is_log[j] else se))
    lower = tuple(float(math.exp(best[n].min) if is_log[j] else best[n].min) for j, n in enumerate(free))
    upper = tuple(float(math.exp(best[n].max) if is_log[j] else best[n].max) for j, n in enumerate(free))
    kws = dict(minimize or {})
    last: dict[tuple[str, int], Any] = {}  # warm starts: the last held fit of each parameter and side

    def residuals(theta: np.ndarray) -> np.ndarray:
        return np.asarray(resid_fn(with_values(to_lmfit(np.asarray(theta, float)))), float)

    def profile(name: str, value: float) -> float:
        j = shown.index(name)
        lm_name = free[j]
        x = math.log(max(value, 1e-300)) if is_log[j] else float(value)
        side = int(np.sign(x - lm_vals[j]))
        start = last.get((name, side), best).copy()
        start[lm_name].set(value=float(np.clip(x, best[lm_name].min, best[lm_name].max)), vary=False)
        try:
            fit = lmfit.minimize(resid_fn, start, **kws)
        except (ValueError, FloatingPointError, ZeroDivisionError):  # a held value the model cannot take
            return math.inf
        r = np.asarray(resid_fn(fit.params), float)
        c = float(np.sum(r**2))
        if math.isfinite(c):
            last[(name, side)] = fit.params
        return c if math.isfinite(c) else math.inf

    return Problem(shown, tuple(float(v) for v in vals), J, tuple(errs), lower, upper, float(np.sum(r0**2)),
                   residuals=residuals, profile=profile, reported=tuple(n for n in shown if n in names.values()))
