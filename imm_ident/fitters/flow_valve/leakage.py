"""The flow valve's leakage coefficient C_1 (6.14 of the thesis) from stalls of a sweep.

With the valve shut and the ram standing, line and actuator (joined by the orifice) lose
oil only by the leak: (V_l + V_a)/beta dP_a/dt = -C_1 P_a. Each such stall with a trapped
pressure gives one C_1; `leakage_from_stalls` combines them by weighted mean.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from imm_ident.fitters import segments as seg
from imm_ident.fitters.flow_valve.flows import robust_line
from imm_ident.fitters.flow_valve.sweep import LineConstants, SweepData
from imm_ident.models.actuator import actuator_volume


@dataclass(frozen=True)
class Leakage:
    """C_1 [m^3 s^-1 Pa^-1] from the stalls, None when no stall gives one."""

    value: float | None
    stderr: float | None
    count: int  # stalls used

    @property
    def known(self) -> bool:
        """Whether the stalls determine C_1: its error below 30 % of its size."""
        return self.value is not None and self.stderr is not None and self.stderr < 0.3 * abs(self.value)


def leakage_from_stalls(sweeps: Sequence[SweepData], c: LineConstants, *, rest_level: float, min_duration: float = 0.2) -> Leakage:
    """C_1 from the decay of a trapped pressure with the valve shut and the ram still (6.14).

    With no flow in and no motion, line and actuator (joined by the orifice) lose oil
    only by the leak: (V_l + V_a)/beta dP_a/dt = -C_1 P_a. Stalls are the stretches of
    the shut-valve plateaus where the ram stands (its position within 10 noise sigmas)
    under a pressure above 20 noise sigmas, at least `min_duration` long, less their
    first 50 ms (line and actuator still equalising) and the line delay. Each gives
    C_1 = -(V_l + V_a)/beta (dP_a/dt) / P_a from a robust line; they are combined by
    weighted mean.
    """
    V_l, A_a, V_a0, beta = c.V_l, c.A_a, c.V_a0, c.beta
    est, ses = [], []
    for sw in sweeps:
        sx = max(seg.noise_sigma(sw.x), 1e-9)
        sp = max(seg.noise_sigma(sw.p_a), 1.0)
        still_v = np.abs(seg.local_slope(sw.t, sw.x, 0.05)) < max(20 * sx / 0.05, 1e-5)
        for p in sw.plateaus:
            if p.level > rest_level or p.duration < min_duration:
                continue
            idx = np.arange(p.i_start, p.i_end)
            ok = still_v[idx] & (sw.p_a[idx] > 20 * sp)
            edges = np.diff(np.concatenate([[0], ok.astype(int), [0]]))
            for a, b in zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]):
                seg_i = idx[a:b]
                tt = sw.t[seg_i]
                m = tt >= tt[0] + 0.05
                if tt[-1] - tt[0] < min_duration or m.sum() < 50:
                    continue
                tt, pa, xs = tt[m], sw.p_a[seg_i][m], sw.x[seg_i][m]
                if np.ptp(xs) > max(10 * sx, 1e-5):
                    continue
                line = robust_line(tt, pa)
                slope, s_slope = line.slope, line.slope_stderr
                pm = float(np.mean(pa))
                Vt = V_l + float(np.mean(actuator_volume(xs, A_a, V_a0)))
                if np.isfinite(s_slope):
                    est.append(-Vt / beta * slope / pm)
                    ses.append(Vt / beta * s_slope / pm)
    if not est:
        return Leakage(None, None, 0)
    e, s = np.array(est), np.array(ses)
    w = 1.0 / np.maximum(s, 1e-300) ** 2
    c1 = float(np.sum(w * e) / np.sum(w))
    se = float(1.0 / math.sqrt(np.sum(w)))
    if e.size > 2:
        se = max(se, float(np.sqrt(np.sum(w * (e - c1) ** 2) / np.sum(w) / (e.size - 1))))
    return Leakage(c1, se, int(e.size))
