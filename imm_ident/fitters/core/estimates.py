"""A fit's numbers as its FitResult carries them: estimates, their report, the metrics.

`param_report` collects, for the named parameters of an lmfit result, what
`core.lmfit_stats` says of each (standard error scaled by the residuals' correlation
factor, at a bound or not, correlations: one tolerance for all fitters); `estimate` turns
a value with that into an `Estimate` (no error bar at a bound, with the reason); and
`fit_metrics` gives the rmse, nrmse and r2 of data against the fitted model;
`show_nested` puts parameters written through `FitResult.extra` among the metrics.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from imm_ident.fitters.base import Estimate
from imm_ident.fitters.core import lmfit_stats

__all__ = ["ParamReport", "estimate", "fit_metrics", "param_report", "show_nested"]


@dataclass(frozen=True)
class ParamReport:
    """What an lmfit result says of its parameters `names`.

    `stderr` [the parameter's unit] scaled by sqrt(inflate), None where lmfit gives none;
    `correlations` of each pair once; `at_bound` the names at one of their bounds
    (`lmfit_stats.at_bound`)."""

    stderr: dict[str, float | None]
    correlations: dict[tuple[str, str], float]
    at_bound: tuple[str, ...]

    def estimate(self, name: str, value: float, unit: str) -> Estimate:
        """The `Estimate` of parameter `name` at `value` [unit] with its error from here."""
        return estimate(value, unit, self.stderr[name], name in self.at_bound)


def param_report(result: Any, names: Sequence[str], inflate: float = 1.0) -> ParamReport:
    """Standard errors (scaled by sqrt(inflate)), correlations and the parameters at a
    bound of the lmfit `result`, for the parameters `names`."""
    params = result.params
    return ParamReport(
        stderr={n: lmfit_stats.stderr(params[n], inflate) for n in names},
        correlations=lmfit_stats.correlations(result, names),
        at_bound=tuple(n for n in names if lmfit_stats.at_bound(params[n])),
    )


def estimate(value: float, unit: str, stderr: float | None, at_bound: bool, why: str = "singular covariance") -> Estimate:
    """An `Estimate`: no error bar at a bound of the fit, nor without a stderr (`why`)."""
    if at_bound:
        return Estimate(value, unit, None, "at a bound of the fit")
    if stderr is None:
        return Estimate(value, unit, None, why)
    return Estimate(value, unit, stderr)


def fit_metrics(y: np.ndarray, yfit: np.ndarray, nvarys: int) -> dict[str, float]:
    """rmse [unit of y], nrmse (of y's range), r2, sample and parameter counts."""
    r = y - yfit
    rmse = float(np.sqrt(np.mean(r**2)))
    span = float(np.ptp(y)) or 1.0
    ss = float(np.sum((y - y.mean()) ** 2)) or 1.0
    n = int(y.size)
    return {
        "rmse": rmse,
        "nrmse": rmse / span,
        "r2": 1.0 - float(np.sum(r**2)) / ss,
        "n_samples": n,
        "n_params": nvarys,
    }


def show_nested(metrics: dict[str, Any], name: str, entries: dict[str, dict[str, Any]]) -> None:
    """Nested parameters (written through FitResult.extra) shown in the report's metrics:
    `name.key` and `name.key.stderr` for each profile entry of `entries`, in place."""
    for k, e in entries.items():
        metrics[f"{name}.{k}"] = float(e["value"])
        if e.get("stderr") is not None:
            metrics[f"{name}.{k}.stderr"] = float(e["stderr"])
