r"""Choosing the experiments: greedy D- or A-optimal design within a time budget.

The information of the plan is the prior's (the profile's standard errors, or the
nominal ones, `Parameter.prior`), plus the `--have` logs', plus that of each chosen
experiment (`fisher`), all in the scaled parameters theta_j / s_j. Each step adds the
candidate with the largest gain of the criterion per minute of machine time that still
fits in the budget:

- D: the gain of log det F (the volume of the confidence ellipsoid shrinks by exp(-gain/2));
- A: the fall of trace F^-1, the sum of the squared relative standard errors.

It stops when the budget is spent or when no candidate left lowers any parameter's
standard error by `MIN_GAIN` (10 %) or more.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

MIN_GAIN = 0.1


@dataclass(frozen=True)
class Step:
    index: int  # into the candidates
    gain: float  # of the criterion
    stderr_before: np.ndarray  # scaled
    stderr_after: np.ndarray  # scaled


def _factor(F: np.ndarray) -> tuple[np.ndarray, float] | None:
    """(covariance, log det F) from one Cholesky factor; None when F is not positive definite."""
    try:
        L = np.linalg.cholesky(F)
    except np.linalg.LinAlgError:
        return None
    Li = np.linalg.inv(L)
    return Li.T @ Li, 2.0 * float(np.sum(np.log(np.diag(L))))


def stderr(F: np.ndarray) -> np.ndarray:
    """Standard errors of the scaled parameters from the information F."""
    f = _factor(F)
    C = f[0] if f is not None else np.linalg.pinv(F, hermitian=True)
    return np.sqrt(np.clip(np.diag(C), 0.0, None))


def evaluate(F: np.ndarray, kind: str) -> tuple[float, np.ndarray]:
    """(criterion, standard errors) of F: the criterion to maximise is log det F (D) or
    -trace F^-1 (A)."""
    f = _factor(F)
    if f is None:
        return -np.inf, stderr(F)
    C, logdet = f
    se = np.sqrt(np.clip(np.diag(C), 0.0, None))
    return (logdet if kind == "d" else -float(np.trace(C))), se


def greedy(F0: np.ndarray, infos: Sequence[np.ndarray], durations: Sequence[float], budget_s: float, kind: str) -> list[Step]:
    """The chosen candidates in order (module doc)."""
    F = F0.copy()
    chosen: list[Step] = []
    left = set(range(len(infos)))
    spent = 0.0
    while left:
        base, se0 = evaluate(F, kind)
        best, best_score, best_eval = None, 0.0, None
        for i in sorted(left):
            if spent + durations[i] > budget_s:
                continue
            value, se1 = evaluate(F + infos[i], kind)
            if not np.any(se1 < (1.0 - MIN_GAIN) * se0):
                continue
            gain = value - base
            score = gain / durations[i]
            if gain > 0 and score > best_score:
                best, best_score, best_eval = i, score, (gain, se1)
        if best is None:
            break
        chosen.append(Step(best, best_eval[0], se0, best_eval[1]))
        F = F + infos[best]
        spent += durations[best]
        left.discard(best)
    return chosen
