"""Each log's transducer zero errors, and whether the logs agree (issue 19, item 4).

A pressure transducer's zero error shows wherever the true pressure is known: at a
standstill of a dry run (the screw at rest off the end stop, the pump standing: nothing
holds the screw, so the chamber is at tank pressure), before a valve machine's first
command, before the melt contact. `standstill` finds such stretches, however short, from
the raw signals; `zero_reading` takes a transducer's mean there with its standard error;
`pool_offsets` pools one sensor's readings over several logs and names the logs that
disagree with the others beyond their noise (each such log is corrected with its own
reading, never averaged in). A zero error below the transducer's span clips the readings
at its bottom code (`clipped_floor`); `zero_reading(..., floor=...)` then takes the
censored-normal maximum-likelihood mean (`censored_mean`), not the mean of the clipped
values, which would put the zero too high.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from imm_ident.fitters.core.stats import effective_samples_factor


@dataclass(frozen=True)
class ZeroReading:
    """A sensor's zero reading over the zero-flow stretches of one log.

    `value` [Pa] is the mean of the readings within 4 robust sigmas of their median,
    `stderr` [Pa] its standard error (the readings' scatter over the square root of the
    effective number of independent samples), `n` the samples, `stretches` (t0, t1) [s].
    """

    log: str
    value: float
    stderr: float
    n: int
    stretches: tuple[tuple[float, float], ...]


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Index ranges [i0, i1) of the True runs of a boolean array."""
    m = np.concatenate(([False], np.asarray(mask, bool), [False]))
    d = np.diff(m.astype(np.int8))
    return list(zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1)))


def standstill(t: np.ndarray, x: np.ndarray, *, speed: np.ndarray | None = None, v_still: float = 5e-4, n_still: float = 0.2, window: float = 0.02, settle: float = 0.02) -> np.ndarray:
    """Samples where the screw stands and the pump does not turn, from the raw signals.

    The screw stands where its position over +-`window` seconds (at least 2 samples) moves
    slower than `v_still` [m/s] (0.5 mm/s: 25 encoder counts of 1 um per 20 ms; motion of
    a dry run is 5 mm/s and more); the pump stands where |`speed`| < `n_still` [rev/s]
    (12 rpm: the drive's speed noise is a few rpm). `settle` [s] is left out after a
    motion ends and before one begins: the pressure settles after the screw stops, and the
    pump builds pressure before the screw moves. A standstill is taken however short; its
    zero reading's error says how much it is worth.
    """
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    if t.size < 5:
        return np.zeros(t.size, bool)
    dt = float(np.median(np.diff(t)))
    from scipy.ndimage import maximum_filter1d, minimum_filter1d

    k = max(2, int(round(window / dt)))
    # the largest excursion of the position within +-k samples
    size = 2 * k + 1
    moving = (maximum_filter1d(x, size, mode="nearest") - minimum_filter1d(x, size, mode="nearest")) > v_still * 2 * k * dt
    if speed is not None:
        moving |= np.abs(np.asarray(speed, float)) >= n_still
    n_settle = int(round(settle / dt))
    if n_settle > 0 and moving.any():
        moving = np.convolve(moving.astype(float), np.ones(2 * n_settle + 1), mode="same") > 0.5
    return ~moving


def clipped_floor(values: np.ndarray, *, min_count: int = 5, share: float = 0.01) -> float | None:
    """The bottom code of a transducer whose readings pile up there, or None.

    A zero error below the span's lower end (or a negative pressure the span does not
    reach) clips the readings at the ADC's bottom code: the lowest value then repeats far
    more often than the lowest value of unclipped noise does (once or twice). A pile-up
    is at least `min_count` readings, and `share` of those below the median, at exactly
    the lowest value.
    """
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    if v.size < 2 * min_count:
        return None
    lo = float(v.min())
    k = int(np.count_nonzero(v == lo))
    below = int(np.count_nonzero(v < np.median(v)))
    return lo if k >= max(min_count, share * below) else None


def censored_mean(values: np.ndarray, floor: float, *, quantum: float = 0.0) -> tuple[float, float, float]:
    """Mean, standard deviation and the mean's standard error of Gaussian readings of which
    those at or below `floor` are clipped there (censored-normal maximum likelihood).

    A clipped reading says only "at most `floor` + `quantum` / 2" (an ADC's bottom code
    also holds the readings that round to it): its likelihood is Phi((floor + quantum / 2
    - mu) / sigma), an unclipped one's the normal density. The error is the inverse of
    the observed information (numerically), for independent readings.
    """
    from scipy.optimize import minimize
    from scipy.special import log_ndtr

    v = np.asarray(values, float)
    cens = v <= floor
    free = v[~cens]
    floor = floor + 0.5 * quantum
    n_c = int(cens.sum())
    if free.size < 2:
        raise ValueError("fewer than two readings above the clipping floor")

    def nll(q: np.ndarray) -> float:
        mu, ls = q
        sg = math.exp(ls)
        z = (free - mu) / sg
        return float(0.5 * np.sum(z * z) + free.size * ls - n_c * log_ndtr((floor - mu) / sg))

    sd0 = float(np.std(free, ddof=1)) or 1.0
    res = minimize(nll, np.array([float(np.mean(free)) - 0.5 * sd0 * n_c / v.size, math.log(sd0)]), method="Nelder-Mead",
                   options={"xatol": 1e-6 * sd0, "fatol": 1e-9, "maxiter": 2000})
    mu, ls = res.x
    sg = math.exp(ls)
    # observed information by central differences
    h = np.array([1e-3 * sg, 1e-3])
    H = np.zeros((2, 2))
    for i in range(2):
        for j in range(2):
            ei, ej = np.eye(2)[i] * h[i], np.eye(2)[j] * h[j]
            H[i, j] = (nll(res.x + ei + ej) - nll(res.x + ei - ej) - nll(res.x - ei + ej) + nll(res.x - ei - ej)) / (4 * h[i] * h[j])
    try:
        se = math.sqrt(float(np.linalg.inv(H)[0, 0]))
    except (np.linalg.LinAlgError, ValueError):
        se = sg / math.sqrt(free.size)
    return float(mu), float(sg), se


def zero_reading(log: str, t: np.ndarray, values: np.ndarray, mask: np.ndarray, *, min_samples: int = 8, limit: float = 5e5,
                 floor: float | None = None) -> ZeroReading | None:
    """A sensor's zero reading over the True stretches of `mask`, or None without one.

    Readings beyond `limit` [SI] are not taken for a zero error (5 bar: a transducer
    whose zero is off by more is broken, or the chamber is not at tank pressure). The
    mean, not the median (a median of Gaussian noise scatters 1.25 times as much), of the
    readings within 4 robust sigmas of their median (a spike the filters left).
    `floor` [SI], the transducer's bottom code (`clipped_floor`): when readings of the
    stretches sit at it, they are clipped, and the zero is their censored-normal mean
    (`censored_mean`); None (the default) takes every reading at its value.
    """
    values = np.asarray(values, float)
    mask = np.asarray(mask, bool) & np.isfinite(values) & ((np.abs(values) < limit) | ((values <= floor) if floor is not None else False))
    pieces = [(i0, i1) for i0, i1 in runs(mask) if i1 - i0 >= min(min_samples, 3)]
    n = sum(i1 - i0 for i0, i1 in pieces)
    if n < min_samples:
        return None
    vals = np.concatenate([values[i0:i1] for i0, i1 in pieces])
    t = np.asarray(t, float)
    stretches = tuple((float(t[i0]), float(t[i1 - 1])) for i0, i1 in pieces)
    if floor is not None and np.any(vals <= floor) and np.count_nonzero(vals > floor) >= 2:
        infl = float(np.mean([effective_samples_factor(np.maximum(values[i0:i1], floor)) for i0, i1 in pieces]))
        steps = np.diff(np.unique(vals))
        mu, _, se = censored_mean(vals, floor, quantum=float(steps.min()) if steps.size else 0.0)
        return ZeroReading(log, mu, se * math.sqrt(infl), int(vals.size), stretches)
    med = float(np.median(vals))
    s = 1.4826 * float(np.median(np.abs(vals - med)))
    inside = vals[np.abs(vals - med) <= 4.0 * s] if s > 0 else vals
    if inside.size < 2:
        inside = vals
    infl = float(np.mean([effective_samples_factor(values[i0:i1]) for i0, i1 in pieces]))
    sd = float(np.std(inside, ddof=1)) if inside.size > 1 else 0.0
    # a quantised reading without scatter: the quantum's uniform error
    if sd == 0.0:
        q = np.diff(np.unique(values[mask]))
        sd = float(q.min()) / math.sqrt(12.0) if q.size else 0.0
    err = sd * math.sqrt(infl / inside.size)
    return ZeroReading(log, float(np.mean(inside)), err, int(inside.size), stretches)


@dataclass(frozen=True)
class PooledOffset:
    """One sensor's zero error from the zero readings of several logs.

    `value`, `stderr` [Pa]: the weighted mean of the readings that agree (all of them
    when `consistent`); `per_log`: the offset each log is corrected with, in the order
    given (the pool's, or the log's own when it is in `own`); `chi2`, `dof`: of all the
    readings about their weighted mean; `own`: the logs corrected with their own reading
    because it disagrees with the others, and `z` how far each is from the others [sigma].
    """

    value: float
    stderr: float
    per_log: tuple[float, ...]
    consistent: bool
    chi2: float
    dof: int
    n_readings: int
    own: tuple[str, ...] = ()
    z: tuple[float, ...] = ()

    def own_reading(self, k: int, readings: Sequence[ZeroReading | None]) -> bool:
        """Whether log k is corrected with its own reading."""
        r = readings[k]
        return r is not None and r.log in self.own


def _weighted(rs: Sequence[ZeroReading]) -> tuple[float, float, float]:
    vals = np.array([r.value for r in rs])
    errs = np.array([max(r.stderr, 1.0) for r in rs])  # 1 Pa: a reading without scatter
    w = 1.0 / errs**2
    mean = float(np.sum(w * vals) / np.sum(w))
    return mean, float(1.0 / math.sqrt(np.sum(w))), float(np.sum(w * (vals - mean) ** 2))


def _agree(chi2: float, dof: int, p_min: float) -> bool:
    if dof <= 0:
        return True
    from scipy.special import gammaincc

    return float(gammaincc(0.5 * dof, 0.5 * chi2)) >= p_min  # chi-square survival


def pool_offsets(readings: Sequence[ZeroReading | None], *, p_min: float = 1e-3, z_out: float = 5.0) -> PooledOffset | None:
    """One sensor, one zero error: the zero readings of several logs pooled.

    Each log's own reading scatters with the sensor's noise over the few samples of its
    zero-flow stretch; their weighted mean is known sqrt(n) times better, and the logs
    then share one offset. When the readings disagree beyond their errors (chi-square
    probability below `p_min`), the reading furthest from the weighted mean of the others
    is taken out and keeps its own value, while it lies more than `z_out` combined sigmas
    from them (5: a zero error that moved, not noise of a short standstill) and the rest
    are more than half of the readings, until the rest agree: a log whose zero moved is
    named and corrected with its own. When no such majority agrees (a zero that drifted
    from log to log) every log with a reading keeps its own. Logs without a reading take
    the pool's value. None when no log has a reading.
    """
    rs = [r for r in readings if r is not None]
    if not rs:
        return None
    mean, err, chi2 = _weighted(rs)
    dof = len(rs) - 1
    consistent = _agree(chi2, dof, p_min)
    pool = list(rs)
    out: list[ZeroReading] = []
    zs: list[float] = []
    while not _agree(_weighted(pool)[2], len(pool) - 1, p_min) and 2 * (len(pool) - 1) > len(rs):
        best, bz = None, -1.0
        for r in pool:
            m, e, _ = _weighted([q for q in pool if q is not r])
            z = abs(r.value - m) / math.hypot(max(r.stderr, 1.0), e)
            if z > bz:
                best, bz = r, z
        if bz < z_out:  # no single reading stands out: the zero drifted from log to log
            break
        pool.remove(best)
        out.append(best)
        m, e, _ = _weighted(pool)
        zs.append((best.value - m) / math.hypot(max(best.stderr, 1.0), e))
    if _agree(_weighted(pool)[2], len(pool) - 1, p_min):
        p_mean, p_err, _ = _weighted(pool)
        own = tuple(r.log for r in out)
    else:  # no majority agrees: each log keeps its own
        p_mean, p_err = mean, err
        own = tuple(r.log for r in rs)
        zs = [(r.value - _weighted([q for q in rs if q is not r])[0]) / math.hypot(max(r.stderr, 1.0), _weighted([q for q in rs if q is not r])[1]) if len(rs) > 1 else 0.0 for r in rs]
    per_log = tuple(r.value if (r is not None and r.log in own) else p_mean for r in readings)
    return PooledOffset(p_mean, p_err, per_log, consistent, chi2, dof, len(rs), own, tuple(zs))


def offset_warnings(channel: str, pooled: PooledOffset | None, readings: Sequence[ZeroReading | None], *, unit: float = 1e5, unit_name: str = "bar") -> list[str]:
    """The report's notes when the zero readings of the logs disagree: each log corrected
    with its own reading, named with that reading and how far it is from the others."""
    if pooled is None or pooled.consistent:
        return []
    by_log = {r.log: r for r in readings if r is not None}
    head = f"the {channel} zero readings of the logs disagree (chi^2 = {pooled.chi2:.3g} for {pooled.dof} degrees of freedom)"
    if len(pooled.own) == pooled.n_readings:
        lst = ", ".join(f"{lg} {by_log[lg].value / unit:+.3f} {unit_name}" for lg in pooled.own)
        return [f"{head}, no majority of them agrees: each log is corrected with its own ({lst}), whose scatter goes into the fit"]
    out = []
    for lg, z in zip(pooled.own, pooled.z):
        r = by_log[lg]
        out.append(
            f"{lg}: the {channel} zero reads {r.value / unit:+.3f} +/- {r.stderr / unit:.3f} {unit_name}, {abs(z):.3g} sigma from the other logs' "
            f"{pooled.value / unit:+.3f} +/- {pooled.stderr / unit:.3f} {unit_name} ({head}): this log is corrected with its own zero"
        )
    return out
