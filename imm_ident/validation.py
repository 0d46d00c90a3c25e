"""Comparing a simulation with a measured log (validate, calibrate).

`fit_percent` is MATLAB's `compare` figure of cli.md:
100 (1 - ||y - y_sim|| / ||y - mean(y)||). The simulation is interpolated onto the
measured channel's own time stamps; only the time span both cover is compared.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Iterable

import numpy as np

from imm_ident import registry

# output channels a replay can be compared on (inputs are replayed, not compared): the
# registry's drive entries
OUTPUTS = {d.name: d.outputs for d in registry.DRIVES}


@dataclass(frozen=True)
class Metrics:
    fit_percent: float
    rmse: float
    max_error: float
    max_error_time: float
    n_samples: int

    def to_json(self) -> dict[str, Any]:
        return {
            "fit_percent": self.fit_percent,
            "rmse": self.rmse,
            "max_error": self.max_error,
            "max_error_time": self.max_error_time,
            "n_samples": self.n_samples,
        }


@dataclass(frozen=True)
class ChannelComparison:
    channel: str
    unit: str
    overall: Metrics
    phases: dict[str, Metrics] = field(default_factory=dict)
    threshold: float | None = None

    @property
    def passed(self) -> bool:
        return self.threshold is None or (np.isfinite(self.overall.fit_percent) and self.overall.fit_percent >= self.threshold)

    def to_json(self) -> dict[str, Any]:
        d = {"channel": self.channel, "unit": self.unit, **self.overall.to_json()}
        d["threshold"] = self.threshold
        d["passed"] = self.passed
        d["phases"] = {k: v.to_json() for k, v in self.phases.items()}
        return d


def metrics(t: np.ndarray, y: np.ndarray, y_sim: np.ndarray) -> Metrics:
    """Fit percent, RMSE and the largest error (with its time) of y_sim against y."""
    ok = np.isfinite(y) & np.isfinite(y_sim)
    t, y, y_sim = t[ok], y[ok], y_sim[ok]
    if y.size == 0:
        nan = float("nan")
        return Metrics(nan, nan, nan, nan, 0)
    err = y - y_sim
    spread = np.linalg.norm(y - y.mean())
    fit = 100.0 * (1.0 - np.linalg.norm(err) / spread) if spread > 0 else float("nan")
    i = int(np.argmax(np.abs(err)))
    return Metrics(float(fit), float(np.sqrt(np.mean(err**2))), float(err[i]), float(t[i]), int(y.size))


def compare_channel(
    name: str,
    t_meas: np.ndarray,
    y_meas: np.ndarray,
    t_sim: np.ndarray,
    y_sim: np.ndarray,
    *,
    unit: str = "",
    phases: Iterable[tuple[str, float, float]] = (),
    threshold: float | None = None,
) -> ChannelComparison:
    """Compare one channel overall and per phase (name, t_start, t_end)."""
    inside = (t_meas >= t_sim[0]) & (t_meas <= t_sim[-1])
    t, y = t_meas[inside], y_meas[inside]
    ys = np.interp(t, t_sim, y_sim)
    per_phase: dict[str, Metrics] = {}
    for pname, t0, t1 in phases:
        sel = (t >= t0) & (t <= t1)
        if sel.sum() >= 2:
            per_phase[pname] = metrics(t[sel], y[sel], ys[sel])
    return ChannelComparison(name, unit, metrics(t, y, ys), per_phase, threshold)
