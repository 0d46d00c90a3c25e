"""What an lmfit result says about its parameters: standard errors, bounds, correlations.

One tolerance for "at a bound" (`AT_BOUND_TOLERANCE` of the parameter's range) and one
for "correlated" (`CORRELATION_LIMIT`), used by every fitter and by the checks of
`core.checks`.
"""

from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np

__all__ = ["AT_BOUND_TOLERANCE", "CORRELATION_LIMIT", "at_bound", "bound_side", "correlation_warnings", "correlations", "stderr", "stderr_note"]

AT_BOUND_TOLERANCE = 1e-6  # of the parameter's range (or of its magnitude when unbounded)
CORRELATION_LIMIT = 0.95


def bound_side(p: Any) -> int:
    """+1 at the lower bound, -1 at the upper (the inward direction), 0 inside."""
    span = (p.max - p.min) if np.isfinite(p.max - p.min) else abs(p.value) + 1.0
    tol = AT_BOUND_TOLERANCE * max(span, abs(p.value), 1e-30)
    if np.isfinite(p.min) and abs(p.value - p.min) <= tol:
        return 1
    if np.isfinite(p.max) and abs(p.value - p.max) <= tol:
        return -1
    return 0


def at_bound(p: Any) -> bool:
    """Whether an lmfit parameter sits at one of its bounds."""
    return bound_side(p) != 0


def stderr(p: Any, inflate: float = 1.0) -> float | None:
    """The parameter's standard error scaled by sqrt(inflate) (the residuals' correlation
    factor), or None where lmfit gives none."""
    e = p.stderr
    return None if e is None or not np.isfinite(e) else float(e) * math.sqrt(inflate)


def stderr_note(p: Any, inflate: float = 1.0) -> tuple[float | None, str | None]:
    """(stderr, note): None with the reason when there is none ('held fixed', 'at a bound',
    'singular covariance')."""
    if not p.vary:
        return None, "held fixed"
    if at_bound(p):
        return None, "at a bound of the fit"
    e = stderr(p, inflate)
    return (e, None) if e is not None else (None, "singular covariance")


def correlations(result: Any, names: Sequence[str] | None = None) -> dict[tuple[str, str], float]:
    """The parameters' correlations of an lmfit result (or its Parameters), each pair once."""
    params = getattr(result, "params", result)
    names = list(params) if names is None else list(names)
    out: dict[tuple[str, str], float] = {}
    for i, a in enumerate(names):
        c = params[a].correl or {}
        for b in names[i + 1 :]:
            r = c.get(b)
            if r is not None and np.isfinite(r):
                out[(a, b)] = float(r)
    return out


def correlation_warnings(corr: dict[tuple[str, str], float], limit: float = CORRELATION_LIMIT) -> list[str]:
    """A warning for each pair correlated beyond `limit`."""
    return [f"parameters {a} and {b} are correlated ({c:+.3f}); the logs do not separate them well" for (a, b), c in corr.items() if abs(c) > limit]
