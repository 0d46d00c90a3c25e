"""The flow valve's line delay tau (6.3 of the thesis): from a voltage step out of rest to
the start of the flow.

The delivered volume W of the flow balance (`flows.delivered_volume`) is flat before the
flow starts and grows at the valve's flow right after; each step out of rest onto an
opening plateau gives its onset by a hinge fit (`hinge_onset`, `step_delays`), and the
steps together the delay (`line_delay`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from imm_ident.fitters import segments as seg
from imm_ident.fitters.base import Estimate
from imm_ident.fitters.flow_valve.flows import PlateauFlow, delivered_volume
from imm_ident.fitters.flow_valve.sweep import LineConstants, SweepData


@dataclass(frozen=True)
class StepDelay:
    """The delay after one step out of rest."""

    log: str
    t_step: float  # the command's step [s]
    delay: float  # from the step to the flow's onset [s]


@dataclass(frozen=True)
class LineDelay:
    """The line delay of a set of sweeps: its estimate (None when no step excites it), the
    value the plateau windows use (0 without an estimate) and the steps it comes from."""

    estimate: Estimate | None
    value: float  # [s]
    steps: list[StepDelay]


def hinge_onset(t: np.ndarray, y: np.ndarray, t_lo: float, t_hi: float, resolution: float) -> tuple[float, float]:
    """Onset time t0 of y = b + a (t - t0)_+ + c (t - t0)_+^2 on [t_lo, t_hi], and its SSE.

    A grid over t0 at `resolution` [s], each point a linear least-squares fit of (b, a, c).
    """
    def scan(grid: np.ndarray) -> tuple[float, float]:
        best = (float("nan"), float("inf"))
        for t0 in grid:
            h = np.maximum(t - t0, 0.0)
            A = np.vstack([np.ones_like(t), h, h * h]).T
            coef, *_ = np.linalg.lstsq(A, y, rcond=None)
            sse = float(np.sum((A @ coef - y) ** 2))
            if coef[1] > 0 and sse < best[1]:
                best = (float(t0), sse)
        return best

    coarse = max(resolution, (t_hi - t_lo) / 200)
    t0, sse = scan(np.arange(t_lo, t_hi + coarse, coarse))
    if not np.isfinite(t0) or coarse <= resolution:
        return t0, sse
    return scan(np.arange(t0 - coarse, t0 + coarse + resolution, resolution))


def step_delays(sw: SweepData, W: np.ndarray, *, rest_level: float, min_rise_voltage: float, max_delay: float = 0.5) -> list[StepDelay]:
    """The delay of every step out of rest onto a plateau that moves the ram (6.3).

    The delivered volume W (`delivered_volume`) is flat before the flow starts and grows
    at the valve's flow Q right after: W = b + Q (t - t0)_+ (+ a small curvature as the
    line pressure builds), whatever the pressures do meanwhile. The line pressure's rise
    above 10 noise sigmas bounds the search; t0 is the onset (`hinge_onset`).
    """
    t, p = sw.t, sw.p_l
    dt = float(np.median(np.diff(t)))
    sigma = max(seg.noise_sigma(p), 1.0)
    out = []
    for st in sw.steps:
        if not (st.level_from <= rest_level and st.level_to >= min_rise_voltage):
            continue
        ts = st.t_step
        pre = (t >= ts - 0.05) & (t < ts)
        if pre.sum() < 3:
            continue
        base = float(np.median(p[pre]))
        after = (t >= ts) & (t <= min(ts + max_delay + 0.5, st.after.t_end))
        ia = np.nonzero(after)[0]
        rise = np.nonzero(p[ia] - base > 10 * sigma)[0]
        if rise.size == 0:
            continue
        t_cross = float(t[ia[rise[0]]])
        t_hi = min(t_cross + max(t_cross - ts, 0.05), st.after.t_end)
        w = (t >= ts - 0.05) & (t <= t_hi)
        t0, _ = hinge_onset(t[w], W[w], ts - 2 * dt, t_cross, dt / 20)
        if np.isfinite(t0):
            out.append(StepDelay(sw.name, ts, max(t0 - ts, 0.0)))
    return out


def line_delay(sweeps: Sequence[SweepData], first_pass: Sequence[PlateauFlow], c: LineConstants, *, C_1: float,
               rest_level: float) -> LineDelay:
    """tau (6.3) as the median of the steps' delays out of rest onto a plateau whose K_v
    (of `first_pass`, the plateau flows without a delay) is above 20 % of the largest.

    Its error: the steps' scatter (1.2533 sigma / sqrt(n), at least 3 steps), never below a
    sample period's uniform error over the steps.
    """
    moving_v = [pf.voltage for pf in first_pass if pf.moving]
    kmax = max(pf.K_v for pf in first_pass)
    v_strong = min([pf.voltage for pf in first_pass if pf.K_v > 0.2 * kmax] or [max(moving_v)])
    delays: list[StepDelay] = []
    for sw in sweeps:
        W = delivered_volume(sw, c, C_1=C_1).valve
        delays += step_delays(sw, W, rest_level=rest_level, min_rise_voltage=v_strong)
    if not delays:
        return LineDelay(None, 0.0, [])
    dd = np.array([d.delay for d in delays])
    tau = float(np.median(dd))
    tau_se = float(1.2533 * np.std(dd, ddof=1) / math.sqrt(dd.size)) if dd.size >= 3 else None
    dt = min(float(np.median(np.diff(sw.t))) for sw in sweeps)
    if tau_se is not None:
        tau_se = max(tau_se, dt / math.sqrt(12 * dd.size))
    return LineDelay(Estimate(tau, "s", tau_se, None if tau_se is not None else f"only {dd.size} step(s) out of rest"), tau, delays)
