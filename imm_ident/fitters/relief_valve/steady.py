"""The relief-valve steps on one grid and their steady pressures (thesis 6.1.4.1).

`load_relief_log` puts the pressure (line_pressure, else cylinder_pressure) and the relief
command on one grid with the sensor's zero removed and finds the relief-voltage plateaus
and steps while the pump feeds; `steady_pressures` gives each plateau's settled pressure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from imm_ident.fitters import segments as seg
from imm_ident.fitters.core.valve_logs import RestZero, initial_rest, on_common_grid, rest_zero


@dataclass
class ReliefPlateau:
    """One relief-voltage plateau and the pressure it settled at."""

    log: str
    voltage: float
    t_start: float
    t_end: float
    w_start: float  # window of the steady pressure [s]
    w_end: float
    pressure: float  # steady gauge pressure [Pa]
    stderr: float
    settled: bool


@dataclass
class ReliefLog:
    """One relief_valve_steps log on one grid, with its plateaus and steps while the pump feeds."""

    name: str
    t: np.ndarray
    Vr: np.ndarray
    p: np.ndarray  # gauge, offset removed [Pa]
    channel: str
    plateaus: list[seg.Plateau]
    steps: list[seg.Step]
    offset: float  # the pressure sensor's zero removed [Pa]
    note: str | None  # why no zero was removed, when none was
    Vf: np.ndarray | None = None  # flow-valve voltage on the same grid, when logged
    cmd_t: np.ndarray | None = None  # the relief command's own stamps and values, as logged
    cmd_v: np.ndarray | None = None
    offset_stderr: float = 0.0  # error of the zero the offset leaves [Pa] (0: unknown)


def load_relief_log(log: Any, *, min_plateau: float, rest_level: float, p_limit: float) -> ReliefLog:
    """The pressure (line_pressure, else cylinder_pressure) and the relief command on one grid."""
    channel = "line_pressure" if "line_pressure" in log else "cylinder_pressure"
    names = ["relief_valve_voltage", channel] + (["flow_valve_voltage"] if "flow_valve_voltage" in log else [])
    t, d = on_common_grid(log, names)
    if "flow_valve_voltage" in d:
        zero = rest_zero(d[channel], initial_rest(t, d["flow_valve_voltage"], rest_level), p_limit)
    else:
        zero = RestZero(0.0, 0.0, "no flow_valve_voltage channel to find the unpressurised start; a constant sensor offset is not removed")
    p = d[channel] - zero.value
    Vr = d["relief_valve_voltage"]
    # plateaus only where the pump feeds (after the first opening of the flow valve)
    pls = seg.find_plateaus(t, Vr, min_duration=min_plateau)
    steps = seg.find_steps(t, Vr, min_duration=min_plateau)
    if "flow_valve_voltage" in d:
        opened = np.nonzero(d["flow_valve_voltage"] > rest_level)[0]
        t_open = float(t[opened[0]]) if opened.size else float("inf")
        pls = [q for q in pls if q.t_end > t_open + 0.2]
        pls = [q if q.t_start >= t_open else seg.Plateau(t_open + 0.2, q.t_end, q.level, int(np.searchsorted(t, t_open + 0.2)), q.i_end, q.spread) for q in pls]
        steps = [s for s in steps if s.t_step > t_open]
    cmd = log["relief_valve_voltage"]
    return ReliefLog(log.name, t, Vr, p, channel, pls, steps, zero.value, zero.note, d.get("flow_valve_voltage"),
                     np.asarray(cmd.t, dtype=float), np.asarray(cmd.values, dtype=float), zero.stderr)


def steady_pressures(rl: ReliefLog, settle_fraction: float = 0.4) -> list[ReliefPlateau]:
    """Median pressure over the last part of each plateau, and whether it had settled."""
    out = []
    sigma = max(seg.noise_sigma(rl.p), 1.0)
    for q in rl.plateaus:
        w0 = q.t_end - settle_fraction * q.duration
        m = (rl.t >= w0) & (rl.t <= q.t_end)
        n = int(m.sum())
        if n < 10:
            continue
        pv = rl.p[m]
        med = float(np.median(pv))
        se = 1.2533 * max(1.4826 * float(np.median(np.abs(pv - med))), sigma) / math.sqrt(n)
        half = n // 2
        drift = abs(float(np.median(pv[half:])) - float(np.median(pv[:half])))
        settled = drift < 6 * se * math.sqrt(2) + 2e-3 * abs(med)
        out.append(ReliefPlateau(rl.name, q.level, q.t_start, q.t_end, float(rl.t[m][0]), float(rl.t[m][-1]), med, se, settled))
    return out

