"""Generic segment finders for fitters: plateaus of a command, steps, strokes.

Fitters find their own segments in the data (fitters.md, item 2); these helpers do it
for the common shapes, on plain arrays (time [s], values in SI), so that any fitter can
use them:

- `find_plateaus(t, u)`: stretches where a command signal is held constant (a flow-valve
  voltage, a relief-valve voltage, a speed setpoint);
- `find_steps(t, u)`: the jumps between consecutive plateaus, with the time each step
  took effect;
- `find_strokes(t, x)`: stretches where a position moves in one direction, with the
  part of each at constant velocity;
- `local_slope(t, y, window)`: a smoothed derivative by a sliding least-squares line,
  valid for non-uniform sampling;
- `noise_sigma(y)`: a robust estimate of white sensor noise from the sample differences.

Conventions: a step of a command is timed where the command crosses halfway between
its two levels, interpolated between samples (`find_steps`).
All indices are into the arrays passed in; `i_end` is exclusive.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Plateau:
    """A stretch where a signal stays at `level` (median of its samples)."""

    t_start: float
    t_end: float
    level: float
    i_start: int
    i_end: int  # exclusive
    spread: float  # robust spread (1.4826 MAD) of the samples about the level

    @property
    def duration(self) -> float:
        return self.t_end - self.t_start


@dataclass(frozen=True)
class Step:
    """A jump of a command from one plateau to the next."""

    t_step: float  # time of the jump: halfway crossing between the samples [s]
    level_from: float
    level_to: float
    before: Plateau
    after: Plateau

    @property
    def height(self) -> float:
        return self.level_to - self.level_from


@dataclass(frozen=True)
class Stroke:
    """A motion in one direction; `t_steady_*` bound its constant-velocity part."""

    t_start: float
    t_end: float
    i_start: int
    i_end: int  # exclusive
    velocity: float  # median velocity of the steady part [unit of x per s]
    t_steady_start: float
    t_steady_end: float

    @property
    def duration(self) -> float:
        return self.t_end - self.t_start


def noise_sigma(y: np.ndarray) -> float:
    """Robust standard deviation of white noise on `y`, from its first differences.

    For white noise of standard deviation s, the differences have standard deviation
    s sqrt(2); the median absolute deviation makes steps and slow trends count little.
    """
    y = np.asarray(y, dtype=float)
    y = y[np.isfinite(y)]
    if y.size < 3:
        return 0.0
    d = np.diff(y)
    mad = np.median(np.abs(d - np.median(d)))
    return float(1.4826 * mad / np.sqrt(2.0))


def find_plateaus(
    t: np.ndarray,
    u: np.ndarray,
    *,
    min_duration: float = 0.2,
    tol: float | None = None,
) -> list[Plateau]:
    """Stretches where the command `u` is held constant, longer than `min_duration` [s].

    A new plateau starts where a sample departs from the running plateau's first value
    by more than `tol` (default: 6 noise sigmas, at least 0.2 % of the signal's range),
    so quantization, noise and the odd intermediate sample of a resampled step do not
    split a plateau; stretches shorter than `min_duration` (ramps, the samples of a step
    itself) are dropped. Adjacent plateaus at the same level (within `tol`) are merged.
    """
    t = np.asarray(t, dtype=float)
    u = np.asarray(u, dtype=float)
    if t.size < 2:
        return []
    span = float(np.nanmax(u) - np.nanmin(u))
    if tol is None:
        tol = max(6.0 * noise_sigma(u), 2e-3 * span, 1e-12)
    # cut wherever a sample leaves the band around the current run's anchor value
    starts = [0]
    anchor = u[0]
    # vectorised pre-cut at big jumps, then a cheap scan for slow drifts inside runs
    for i in range(1, u.size):
        if abs(u[i] - anchor) > tol:
            starts.append(i)
            anchor = u[i]
    starts.append(u.size)
    runs = []
    for a, b in zip(starts[:-1], starts[1:]):
        if b - a >= 2 and t[b - 1] - t[a] >= min_duration:
            runs.append((a, b))
    merged: list[tuple[int, int]] = []
    for a, b in runs:
        if merged:
            pa, pb = merged[-1]
            gap_ok = all(abs(u[k] - np.median(u[pa:pb])) <= tol for k in range(pb, a))
            if gap_ok and abs(np.median(u[a:b]) - np.median(u[pa:pb])) <= tol:
                merged[-1] = (pa, b)
                continue
        merged.append((a, b))
    out = []
    for a, b in merged:
        seg = u[a:b]
        level = float(np.median(seg))
        spread = float(1.4826 * np.median(np.abs(seg - level)))
        out.append(Plateau(float(t[a]), float(t[b - 1]), level, a, b, spread))
    return out


def find_steps(
    t: np.ndarray,
    u: np.ndarray,
    *,
    min_duration: float = 0.2,
    tol: float | None = None,
    min_height: float = 0.0,
) -> list[Step]:
    """Jumps between consecutive plateaus of `u` of at least `min_height`.

    `t_step` is where `u`, linearly interpolated between its samples, crosses halfway
    from the earlier level to the new one. For a jump between two samples that is the
    middle between their stamps: the unbiased time of a step that may have happened
    anywhere between them (a command log holds each value from its stamp on, and the
    stamps jitter against the controller's own cycle).
    """
    t = np.asarray(t, dtype=float)
    u = np.asarray(u, dtype=float)
    pls = find_plateaus(t, u, min_duration=min_duration, tol=tol)
    steps = []
    for p, q in zip(pls[:-1], pls[1:]):
        h = q.level - p.level
        if abs(h) <= min_height or h == 0:
            continue
        a = p.i_end - 1
        seg_u = (u[a : q.i_start + 1] - p.level) / h  # 0 at the old level, 1 at the new
        above = np.nonzero(seg_u >= 0.5)[0]
        k = a + (int(above[0]) if above.size else seg_u.size - 1)
        if k > a:
            f0, f1 = (u[k - 1] - p.level) / h, (u[k] - p.level) / h
            frac = (0.5 - f0) / (f1 - f0) if f1 != f0 else 1.0
            t_step = float(t[k - 1] + frac * (t[k] - t[k - 1]))
        else:
            t_step = float(t[k])
        steps.append(Step(t_step, p.level, q.level, p, q))
    return steps


def local_slope(t: np.ndarray, y: np.ndarray, window: float) -> np.ndarray:
    """Derivative of `y` by a least-squares line over a centred window of `window` [s].

    The line's slope is a fixed convolution kernel on a uniform grid (numerically exact,
    no running sums); non-uniform time stamps are first interpolated onto a uniform grid
    at their median step and the slope is interpolated back. At the ends the window
    shrinks to the samples there are. Returns dy/dt at each sample [unit of y per s].
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    n = t.size
    if n < 3:
        return np.zeros(n)
    d = np.diff(t)
    dt = float(np.median(d))
    if np.max(np.abs(d - dt)) > 1e-6 * dt:
        tu = t[0] + dt * np.arange(int(np.floor((t[-1] - t[0]) / dt)) + 1)
        return np.interp(t, tu, local_slope(tu, np.interp(tu, t, y), window))
    h = max(1, int(round(0.5 * window / dt)))
    if 2 * h + 1 > n:
        h = (n - 1) // 2
    k = np.arange(-h, h + 1, dtype=float)
    kernel = k / (np.sum(k * k) * dt)
    out = np.empty(n)
    out[h : n - h] = np.convolve(y, kernel[::-1], mode="valid")
    for i in list(range(h)) + list(range(n - h, n)):
        lo, hi = max(0, i - h), min(n, i + h + 1)
        tt = t[lo:hi] - t[i]
        yy = y[lo:hi]
        tm = tt.mean()
        out[i] = float(np.sum((tt - tm) * (yy - yy.mean())) / np.sum((tt - tm) ** 2))
    return out


def find_strokes(
    t: np.ndarray,
    x: np.ndarray,
    *,
    direction: int = -1,
    min_speed: float | None = None,
    min_duration: float = 0.1,
    window: float = 0.02,
    steady_tol: float = 0.1,
    v: np.ndarray | None = None,
) -> list[Stroke]:
    """Motions of position `x` in `direction` (-1 forward, +1 back) and their steady parts.

    A stroke is a run of samples whose velocity (the `v` given, or `local_slope` of `x`
    over `window` [s]) has the sign of `direction` and a magnitude above `min_speed`
    (default: 5 times the velocity noise, at least 0.2 % of the peak speed), lasting at
    least `min_duration` [s]. Its steady part is the longest run inside it where the
    velocity stays within `steady_tol` (relative) of the stroke's median velocity.
    """
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    vel = local_slope(t, x, window) if v is None else np.asarray(v, dtype=float)
    s = direction * vel
    if min_speed is None:
        min_speed = max(5.0 * noise_sigma(vel), 2e-3 * float(np.nanmax(np.abs(vel)) or 1.0))
    moving = s > min_speed
    out = []
    edges = np.diff(np.concatenate([[0], moving.astype(int), [0]]))
    for a, b in zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]):
        if t[b - 1] - t[a] < min_duration:
            continue
        vm = float(np.median(vel[a:b]))
        ok = np.abs(vel[a:b] - vm) <= steady_tol * abs(vm)
        e = np.diff(np.concatenate([[0], ok.astype(int), [0]]))
        ra, rb = np.nonzero(e == 1)[0], np.nonzero(e == -1)[0]
        if ra.size == 0:
            continue
        k = int(np.argmax(rb - ra))
        sa, sb = a + int(ra[k]), a + int(rb[k])
        out.append(Stroke(float(t[a]), float(t[b - 1]), int(a), int(b), float(np.median(vel[sa:sb])), float(t[sa]), float(t[sb - 1])))
    return out


def mask_between(t: np.ndarray, t_start: float, t_end: float) -> np.ndarray:
    """Boolean mask of the samples of `t` inside [t_start, t_end]."""
    t = np.asarray(t)
    return (t >= t_start) & (t <= t_end)
