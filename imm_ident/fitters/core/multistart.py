"""Several starts of one fit, the best kept: the fitters' robust multistart.

A least-squares fit of a nonlinear model finds the minimum nearest its start; a fitter
that cannot tell where the global one lies runs the fit from several starts (a grid, the
best few of a coarse scan, its own start scaled) and keeps the result of least cost.
`best_of` is that loop: `run(start)` fits from one start, `cost(result)` scores it (by
default lmfit's chi-square; a robust fit passes its robust cost). A cost that is not a
number never wins; ties keep the earlier start.
"""

from __future__ import annotations

import math
from typing import Any, Callable, Iterable, TypeVar

S = TypeVar("S")
R = TypeVar("R")

__all__ = ["best_of"]


def _chisqr(result: Any) -> float:
    return float(result.chisqr)


def best_of(starts: Iterable[S], run: Callable[[S], R], cost: Callable[[R], float] = _chisqr) -> tuple[R | None, float]:
    """(result, cost) of the start whose fit has the least cost; (None, inf) when no fit
    gave a cost that is a number."""
    best: R | None = None
    best_cost = math.inf
    for start in starts:
        result = run(start)
        c = float(cost(result))
        if c < best_cost:
            best, best_cost = result, c
    return best, best_cost
