"""The dead time of the pump's speed loop (Sec. 3.2.2 of [1]).

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

The loop is ideal but delayed, n_p(t) = n_p^d(t - t_dt). The delay is the one that
minimises the squared difference of measured speed and delayed setpoint; a
cross-correlation of the derivatives gives the start, a bounded scalar search on the
interpolated setpoint the sub-sample value.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import FitFailed
from imm_ident.fitters.core.signals import smooth
from imm_ident.fitters.core.stats import effective_samples_factor

__all__ = ["DeadTime", "PooledDeadTime", "dead_time", "pooled_dead_time"]


@dataclass(frozen=True)
class DeadTime:
    """The dead time of one log: t_dt [s], its stderr [s] (NaN without excitation), the
    rms speed error [rev/s] at t_dt, and the series compared: the measured speed n [rev/s]
    at t [s], its setpoint n_sp at t_sp."""

    log: str
    value: float
    stderr: float
    rms_error: float
    t: np.ndarray
    n: np.ndarray
    t_sp: np.ndarray
    n_sp: np.ndarray


@dataclass(frozen=True)
class PooledDeadTime:
    """t_dt [s] over several logs, its stderr [s] (None without one), the mean rms speed
    error [rev/s], and each log's `DeadTime`."""

    value: float
    stderr: float | None
    rms_error: float
    logs: tuple[DeadTime, ...]


def pooled_dead_time(logs: Sequence[Any]) -> PooledDeadTime:
    """The dead time of each log weighted by its error; the logs' scatter when they
    disagree beyond their error bars."""
    est = [dead_time(lg) for lg in logs]
    w = np.array([1.0 / e.stderr**2 if np.isfinite(e.stderr) and e.stderr > 0 else 0.0 for e in est])
    taus = np.array([e.value for e in est])
    tau = float(np.sum(w * taus) / np.sum(w)) if w.sum() > 0 else float(np.mean(taus))
    err = float(1.0 / math.sqrt(w.sum())) if w.sum() > 0 else None
    if len(est) > 1 and err is not None:
        # logs that disagree beyond their error bars: take the scatter instead
        err = max(err, float(np.std(taus, ddof=1) / math.sqrt(len(taus))))
    return PooledDeadTime(tau, err, float(np.mean([e.rms_error for e in est])), tuple(est))


def dead_time(log: Any, *, max_delay: float = 0.1) -> DeadTime:
    """t_dt [s], its stderr and the rms speed error [rev/s] of one log (speed vs setpoint)."""
    from scipy.optimize import minimize_scalar

    n = log["pump_speed"]
    nd = log["pump_speed_setpoint"]
    t = n.t
    y = n.values
    dt = float(np.median(np.diff(t)))
    # coarse: cross-correlation of the derivatives on a uniform grid
    tg = np.arange(max(t[0], nd.t[0]), min(t[-1], nd.t[-1]), dt)
    if tg.size < 100:
        raise FitFailed("pump: too few samples of pump_speed and pump_speed_setpoint overlap for the dead time", path=log.path)
    ya = np.gradient(smooth(np.interp(tg, t, y), 5, 0, dt), dt)
    yb = np.gradient(np.interp(tg, nd.t, nd.values), dt)
    k = int(round(max_delay / dt))
    nfft = 1 << int(np.ceil(np.log2(2 * ya.size)))
    cc = np.fft.irfft(np.fft.rfft(ya, nfft) * np.conj(np.fft.rfft(yb, nfft)), nfft)[: k + 1]  # lags 0..k
    lag0 = float(np.argmax(cc)) * dt

    def sse(tau, mask=None):
        r = y - np.interp(t - tau, nd.t, nd.values)
        if mask is not None:
            r = r[mask]
        return float(np.dot(r, r))

    inside = (t - max_delay > nd.t[0]) & (t < nd.t[-1])
    mask = inside
    tau = lag0
    for _ in range(2):
        sol = minimize_scalar(lambda s: sse(s, mask), bounds=(max(0.0, tau - 2 * dt), tau + 2 * dt), method="bounded", options={"xatol": 1e-7})
        tau = float(sol.x)
        r = y - np.interp(t - tau, nd.t, nd.values)
        sig = 1.4826 * float(np.median(np.abs(r[inside] - np.median(r[inside])))) or 1e-9
        mask = inside & (np.abs(r) < 6 * sig)  # speed or torque limits: the loop does not track there
    r = (y - np.interp(t - tau, nd.t, nd.values))[mask]
    slope = np.interp(t - tau, nd.t, np.gradient(nd.values, nd.t))[mask]
    s2 = float(np.dot(r, r)) / max(1, r.size - 1)
    info = effective_samples_factor(r)
    den = float(np.dot(slope, slope))
    err = math.sqrt(s2 / den * info) if den > 0 else float("nan")
    return DeadTime(log.name, tau, err, math.sqrt(s2), t, y, nd.t, nd.values)
