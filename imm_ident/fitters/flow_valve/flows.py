"""Per plateau of a flow-valve sweep: the valve's flow coefficient and the orifice's flow.

The flow balance of line and actuator (6.5, 6.14 of the thesis),

    W(t) = -A_a x + int V_l/beta dP_line + int V_a/beta dP_a + C_1 int P_a dt,

is the oil volume the valve delivered; dW/dt = K_v(V) sqrt(P_sup - P_line) (6.2). Over a
plateau K_v is the slope of W against S(t) = int sqrt(P_sup - P_line) dt (`plateau_flows`),
exact while the pressures still move, no derivative of a noisy signal taken.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from imm_ident.fitters import segments as seg
from imm_ident.fitters.flow_valve.sweep import LineConstants, SweepData
from imm_ident.models.actuator import actuator_volume


@dataclass(frozen=True)
class Line:
    """A straight line y = slope x + intercept with the standard errors of both."""

    slope: float
    intercept: float
    slope_stderr: float  # nan with fewer than 4 points kept
    intercept_stderr: float


def robust_line(x: np.ndarray, y: np.ndarray) -> Line:
    """Slope, intercept and their standard errors of y = a x + b, robust to outliers.

    Least squares, then one pass that drops points beyond 5 robust sigmas; the slope's
    error is scaled for correlated residuals (lag-1 autocorrelation, effective n).
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    keep = np.isfinite(x) & np.isfinite(y)
    a = b = 0.0
    for _ in range(2):
        A = np.vstack([x[keep], np.ones(keep.sum())]).T
        (a, b), *_ = np.linalg.lstsq(A, y[keep], rcond=None)
        r = y - (a * x + b)
        s = 1.4826 * np.median(np.abs(r[keep] - np.median(r[keep]))) + 1e-300
        keep = keep & (np.abs(r) < 5 * s)
    xs, rs = x[keep], (y - (a * x + b))[keep]
    n = xs.size
    if n < 4:
        return Line(float(a), float(b), float("nan"), float("nan"))
    s2 = float(np.sum(rs**2) / (n - 2))
    r1 = float(np.corrcoef(rs[:-1], rs[1:])[0, 1]) if np.std(rs) > 0 else 0.0
    r1 = min(max(r1, 0.0), 0.99)
    infl = (1 + r1) / (1 - r1)
    sxx = float(np.sum((xs - xs.mean()) ** 2))
    sa = math.sqrt(s2 * infl / sxx) if sxx > 0 else float("nan")
    sb = math.sqrt(s2 * infl * (1.0 / n + xs.mean() ** 2 / sxx)) if sxx > 0 else float("nan")
    return Line(float(a), float(b), sa, sb)


@dataclass
class PlateauFlow:
    """What one voltage plateau of a sweep says about the flow."""

    log: str
    voltage: float
    t_start: float  # plateau start [s]
    t_end: float
    w_start: float  # window used [s]
    w_end: float
    moving: bool
    K_v: float  # flow coefficient [m^3 s^-1 Pa^-0.5]
    K_v_stderr: float
    q_valve: float  # mean valve flow [m^3/s]
    q_orifice: float  # mean flow into the actuator [m^3/s]
    q_orifice_stderr: float
    dp_valve: float  # mean P_sup - P_line [Pa]
    dp_orifice: float  # mean P_line - P_a [Pa]
    dp_orifice_stderr: float
    p_a: float  # mean actuator pressure, gauge [Pa]
    p_a_stderr: float
    velocity: float  # mean ram velocity [m/s]
    n: int


@dataclass(frozen=True)
class DeliveredVolume:
    """Oil volumes of a sweep from its start, sample by sample (`delivered_volume`)."""

    valve: np.ndarray  # W: delivered by the valve [m^3] (6.5)
    actuator: np.ndarray  # W2: into the actuator through the orifice [m^3] (6.14)
    root_drop: np.ndarray  # S: int sqrt(P_sup - P_line) dt [Pa^0.5 s] (6.2)


def delivered_volume(sw: SweepData, c: LineConstants, *, C_1: float) -> DeliveredVolume:
    """Oil delivered by the valve and into the actuator [m^3], and int sqrt(dp) dt.

    W2 = -A_a x + int V_a/beta dP_a + C_1 int P_a dt (6.14), W = W2 + V_l/beta P_line (6.5),
    S = int sqrt(P_sup - P_line) dt (6.2), all from the log's start; C_1 the leakage
    coefficient [m^3 s^-1 Pa^-1].
    """
    p_sup, A_a, V_l, V_a0, beta = c.p_sup, c.A_a, c.V_l, c.V_a0, c.beta
    t, x, p_l, p_a = sw.t, sw.x, sw.p_l, sw.p_a
    dt = np.diff(t)
    V_a = actuator_volume(x, A_a, V_a0)

    def cumint(f: np.ndarray) -> np.ndarray:
        return np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * dt)])

    comp_l = np.concatenate([[0.0], np.cumsum(V_l / beta * np.diff(p_l))])  # 6.5
    comp_a = np.concatenate([[0.0], np.cumsum(0.5 * (V_a[1:] + V_a[:-1]) / beta * np.diff(p_a))])  # 6.14
    W2 = -A_a * x + comp_a + C_1 * cumint(p_a)  # into the actuator: orifice flow Q_2, 6.14
    W = W2 + comp_l  # out of the valve
    S = cumint(np.sqrt(np.maximum(p_sup - p_l, 0.0)))  # 6.2
    return DeliveredVolume(W, W2, S)


def plateau_flows(sw: SweepData, c: LineConstants, *, C_1: float, delay: float) -> list[PlateauFlow]:
    """Flow balance of line and actuator (6.5, 6.14) integrated over each plateau.

    W(t) = -A_a x + int V_l/beta dP_line + int V_a/beta dP_a + C_1 int P_a dt is the
    oil volume delivered by the valve, and dW/dt = K_v sqrt(P_sup - P_line) (6.2): K_v is
    the slope of W against S(t) = int sqrt(P_sup - P_line) dt over the plateau's window,
    which stays exact while the pressures still move. Each window starts `delay` [s] (the
    line delay, 6.3) after its plateau.
    """
    t, x, p_l, p_a = sw.t, sw.x, sw.p_l, sw.p_a
    vol = delivered_volume(sw, c, C_1=C_1)
    W, W2, S = vol.valve, vol.actuator, vol.root_drop
    sx = seg.noise_sigma(x)
    out = []
    for p in sw.plateaus:
        if p.level <= 0.05:
            continue
        # skip the line delay and the start transient; stop before the end stop
        w0 = p.t_start + delay + max(0.05, 0.05 * p.duration)
        w1 = p.t_end - 0.02
        m = (t >= w0) & (t <= w1)
        if m.sum() < 20:
            continue
        xs = x[m]
        travel = float(xs[0] - xs.min())
        moving = travel > max(20 * sx, 2e-4)
        if moving:
            near_stop = xs <= xs.min() + max(5 * sx, 5e-5)
            k_stop = int(np.argmax(near_stop))
            if k_stop < near_stop.size - 1 and np.all(near_stop[k_stop:]):
                # stopped at the end of travel (end stop): use only the motion before it
                idx = np.nonzero(m)[0]
                w1 = t[idx[k_stop]] - 0.05
                m = (t >= w0) & (t <= w1)
                if m.sum() < 20:
                    continue
        k_line = robust_line(S[m], W[m])
        tt = t[m]
        q_line = robust_line(tt, W2[m])
        dpo = p_l[m] - p_a[m]
        n = int(m.sum())
        spo = seg.noise_sigma(dpo) / math.sqrt(n) * 3 + 1.4826 * np.median(np.abs(dpo - np.median(dpo))) / math.sqrt(n)
        out.append(
            PlateauFlow(
                log=sw.name,
                voltage=p.level,
                t_start=p.t_start,
                t_end=p.t_end,
                w_start=float(tt[0]),
                w_end=float(tt[-1]),
                moving=moving,
                K_v=k_line.slope,
                K_v_stderr=k_line.slope_stderr,
                q_valve=float((W[m][-1] - W[m][0]) / (tt[-1] - tt[0])),
                q_orifice=q_line.slope,
                q_orifice_stderr=q_line.slope_stderr,
                dp_valve=float(np.mean(c.p_sup - p_l[m])),
                dp_orifice=float(np.median(dpo)),
                dp_orifice_stderr=float(spo),
                p_a=float(np.median(p_a[m])),
                p_a_stderr=float(1.4826 * np.median(np.abs(p_a[m] - np.median(p_a[m]))) / math.sqrt(n)),
                velocity=float((xs[-1] - xs[0]) / (tt[-1] - tt[0])) if moving else 0.0,
                n=n,
            )
        )
    return out

