"""`imm-ident fit flow-valve`: the proportional flow valve of the valve machine.

From flow-valve sweeps (logs.md, `flow_valve_sweep`; thesis 6.1.3): the flow valve is
held at a series of voltage plateaus while the ram moves into open air. Per plateau the
steady flow through the valve, from the flow balance of line and actuator (6.5, 6.14),

    Q = -A_a dx/dt + V_l/beta dP_line/dt + V_a/beta dP_a/dt + C_1 P_a,

against the pressure drop across the valve gives K_v(V) = Q / sqrt(P_sup - P_line)
(6.1-6.2). Over the plateaus: the dead-zone voltage, the saturation voltage and the
monotone curve between them; from the voltage steps, the line delay tau (6.3); from the
pressure drop P_line - P_a against the flow, the orifice coefficient C_v (6.13); from
stalls with the valve shut, the leakage C_1 (6.14) when the logs excite it.

The equations are those of `imm_ident.models.flow_valve` and `imm_ident.models.actuator`;
docs/fitters-valve.md writes down what is fitted and how. Shared pieces for the other
valve fitters (profile look-up, the zero reference, the per-plateau sweep analysis) live
here too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput, ProfileError
from imm_ident.fitters.base import CurveEstimate, Estimate, FitResult, Segment
from imm_ident.fitters.core.brackets import bracketed
from imm_ident.fitters.core.checks import better_than_constant, judge, lmfit_checks
from imm_ident.fitters.core.offsets import clipped_floor, zero_reading
from imm_ident.fitters import segments as seg

KV_UNIT = "m^3 s^-1 Pa^-0.5"

# what provides a profile value when it is missing (for the one-line error)
PROVIDERS = {
    ("constants",): "the machine's construction data (constants section, from the maker's data sheet)",
    ("oil",): "the machine's oil data (oil.bulk_modulus, from the oil data sheet or `imm-ident fit bulk-modulus`)",
    ("flow_valve",): "`imm-ident fit flow-valve` on a flow_valve_sweep log",
    ("friction",): "`imm-ident fit friction` on a flow_valve_sweep log",
    ("relief_valve",): "`imm-ident fit relief-valve` on a relief_valve_steps log",
}


# ----------------------------------------------------------------------------------------
# profile and log access shared by the valve fitters
# ----------------------------------------------------------------------------------------
def profile_value(profile: dict, section: str, key: str, *, needed_by: str, default: float | None = None, required: bool = True) -> float | None:
    """A scalar `profile[section][key]["value"]`; missing -> BadInput naming it and its provider."""
    entry = (profile.get(section) or {}).get(key)
    if isinstance(entry, dict) and entry.get("value") is not None:
        return float(entry["value"])
    if isinstance(entry, (int, float)):
        return float(entry)
    if default is not None or not required:
        return default
    who = PROVIDERS.get((section,), "the profile")
    raise ProfileError(f"missing {section}.{key} (needed by {needed_by}); it comes from {who}")


def check_logs(logs: Sequence[Any], experiment: str, channels: Sequence[str], needed_by: str) -> None:
    """Every log is of `experiment` and carries `channels` (one-line LogError otherwise)."""
    if not logs:
        raise BadInput(f"{needed_by} needs at least one {experiment} log")
    for log in logs:
        log.require_experiment(experiment)
        log.require(*channels, needed_by=f"{needed_by}; record it in the {experiment} log")


def on_common_grid(log: Any, names: Sequence[str]) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """The channels `names` on one uniform grid at the fastest channel's rate."""
    df = log.resample(channels=list(names))
    df = df.dropna()
    t = df.index.to_numpy(dtype=float)
    return t, {n: df[n].to_numpy(dtype=float) for n in names}


#: the largest believable transducer zero error, as a share of the supply pressure (of the
#: relief valve's top setting for its fit): zero errors of 0.2-1 % of a transducer's full
#: scale, two of them added where a log's zero drifted, on standard spans up to 1.8 times
#: the supply pressure give up to 3.5 % (4.3 bar at 171 bar on a zoo machine); a rest that
#: reads more is not at tank pressure
ZERO_LIMIT = 0.05


def initial_rest(t: np.ndarray, cmd: np.ndarray, level_max: float, min_duration: float = 0.04, min_samples: int = 8) -> np.ndarray | None:
    """Mask of the rest before the first command above `level_max`, if long enough.

    Logs start with the machine unpressurised (pump flow shut off by the valve): those
    samples read the sensors' zero, which is the reference against a constant offset. A
    rest is taken however short (`min_samples` readings over `min_duration` s at least,
    the zero reading's error says what it is worth): a log whose 0.1-0.25 s rest was
    passed over kept its transducer's zero error in every plateau (issue 19).
    """
    above = np.nonzero(cmd > level_max)[0]
    if above.size == 0:
        return None
    k = int(above[0])
    # leave the last 50 ms before the step out (line delay, filters)
    stop = t[k] - 0.05
    m = t <= stop
    if m.sum() < min_samples or stop - t[0] < min_duration:
        return None
    return m


def zero_offset(values: np.ndarray, rest: np.ndarray | None, limit: float) -> tuple[float, str | None]:
    """Constant sensor offset read during a rest at zero pressure, or 0 with a reason
    (`zero_offset_reading` without the error)."""
    off, _, note = zero_offset_reading(values, rest, limit)
    return off, note


def zero_offset_reading(values: np.ndarray, rest: np.ndarray | None, limit: float) -> tuple[float, float, str | None]:
    """Constant sensor offset read during a rest at zero pressure, the error of the zero
    it leaves (the reading's, or the offset left in), and None; or 0, 0 and a reason.

    The reading is the fitter core's (`core.offsets.zero_reading`, the same for every
    fitter); a rest that drifts is no zero, and an offset within 3 of its own standard
    errors is left in (removing it would add the reading's noise for nothing). A zero
    error below the transducer's span clips the rest's readings at its bottom code
    (`core.offsets.clipped_floor` over the whole log): their zero is then the censored
    mean, and the drift is judged on the unclipped share of each half of the rest.
    """
    if rest is None:
        return 0.0, 0.0, "no rest at zero pressure at the log start; a constant sensor offset is not removed"
    v = values[rest]
    floor = clipped_floor(values)
    if floor is not None and not np.any(v <= floor):
        floor = None
    med = float(np.median(v))
    spread = 1.4826 * float(np.median(np.abs(v - med)))
    if floor is None:
        drift = abs(float(np.median(v[: v.size // 2])) - float(np.median(v[v.size // 2 :])))
        steady = drift <= max(3 * spread, 1e-9 * limit)
    else:  # a drifting zero moves the share of clipped readings between the halves
        a, b = v[: v.size // 2] <= floor, v[v.size // 2 :] <= floor
        pm = 0.5 * (float(np.mean(a)) + float(np.mean(b)))
        se = math.sqrt(max(pm * (1 - pm), 0.25 / v.size) * (1 / a.size + 1 / b.size))
        steady = abs(float(np.mean(a)) - float(np.mean(b))) <= 4 * se
    reading = zero_reading("", np.arange(values.size, dtype=float), values, rest, limit=limit, floor=floor)
    if reading is None or not steady:
        return 0.0, 0.0, f"the rest at the log start is not at a steady zero (reads {med:.4g} Pa); no offset removed"
    if abs(reading.value) < 3 * reading.stderr:
        return 0.0, math.hypot(reading.value, reading.stderr), None
    return reading.value, reading.stderr, None


def robust_line(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float, float]:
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
        return float(a), float(b), float("nan"), float("nan")
    s2 = float(np.sum(rs**2) / (n - 2))
    r1 = float(np.corrcoef(rs[:-1], rs[1:])[0, 1]) if np.std(rs) > 0 else 0.0
    r1 = min(max(r1, 0.0), 0.99)
    infl = (1 + r1) / (1 - r1)
    sxx = float(np.sum((xs - xs.mean()) ** 2))
    sa = math.sqrt(s2 * infl / sxx) if sxx > 0 else float("nan")
    sb = math.sqrt(s2 * infl * (1.0 / n + xs.mean() ** 2 / sxx)) if sxx > 0 else float("nan")
    return float(a), float(b), sa, sb


def lmfit_stderr(par: Any) -> tuple[float | None, str | None]:
    """(stderr, note) of an lmfit parameter: None with a reason when there is none."""
    if not par.vary:
        return None, "held fixed"
    if par.stderr is None or not np.isfinite(par.stderr):
        at = at_bound(par)
        return None, "at a bound" if at else "singular covariance"
    return float(par.stderr), None


def at_bound(par: Any) -> bool:
    span = (abs(par.value) + 1e-300) * 1e-6
    return (np.isfinite(par.min) and par.value - par.min <= span) or (np.isfinite(par.max) and par.max - par.value <= span)


def correlation_warnings(result: Any, limit: float = 0.95) -> tuple[dict[tuple[str, str], float], list[str]]:
    """Correlations of an lmfit result (pairs once) and warnings for those above `limit`."""
    corr: dict[tuple[str, str], float] = {}
    warns = []
    names = list(result.params)
    for i, a in enumerate(names):
        c = result.params[a].correl or {}
        for b in names[i + 1 :]:
            if b in c and c[b] is not None and np.isfinite(c[b]):
                corr[(a, b)] = float(c[b])
                if abs(c[b]) > limit:
                    warns.append(f"parameters {a} and {b} are correlated ({c[b]:+.3f}); the logs hardly tell them apart")
    return corr, warns


# ----------------------------------------------------------------------------------------
# the sweep, plateau by plateau
# ----------------------------------------------------------------------------------------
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


@dataclass
class SweepData:
    """One sweep log, on one grid, with its plateaus and steps."""

    name: str
    t: np.ndarray
    V: np.ndarray
    x: np.ndarray
    p_l: np.ndarray  # gauge, offset removed [Pa]
    p_a: np.ndarray
    v: np.ndarray  # ram velocity [m/s]
    plateaus: list[seg.Plateau]
    steps: list[seg.Step]
    offsets: dict[str, float] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    v_meas: np.ndarray | None = None  # the logged screw_velocity, when there is one [m/s]


def load_sweep(log: Any, *, p_limit: float, rest_level: float = 0.5, min_plateau: float = 0.3, window: float = 0.02) -> SweepData:
    """Resample a sweep, remove the pressure sensors' zero offsets, find plateaus and steps."""
    names = ["flow_valve_voltage", "screw_position", "line_pressure", "cylinder_pressure"]
    if "screw_velocity" in log:
        names.append("screw_velocity")
    t, d = on_common_grid(log, names)
    V = d["flow_valve_voltage"]
    rest = initial_rest(t, V, rest_level)
    offsets, notes = {}, []
    for ch in ("line_pressure", "cylinder_pressure"):
        off, why = zero_offset(d[ch], rest, p_limit)
        offsets[ch] = off
        if why and why not in notes:
            notes.append(why)
    p_l = d["line_pressure"] - offsets["line_pressure"]
    p_a = d["cylinder_pressure"] - offsets["cylinder_pressure"]
    x = d["screw_position"]
    v = seg.local_slope(t, x, window)
    pls = seg.find_plateaus(t, V, min_duration=min_plateau)
    steps = seg.find_steps(t, V, min_duration=min_plateau)
    return SweepData(log.name, t, V, x, p_l, p_a, v, pls, steps, offsets, notes, d.get("screw_velocity"))


def delivered_volume(sw: SweepData, *, p_sup: float, A_a: float, V_l: float, V_a0: float, beta: float, C_1: float):
    """(W, W2, S): oil delivered by the valve and into the actuator [m^3], int sqrt(dp) dt.

    W2 = -A_a x + int V_a/beta dP_a + C_1 int P_a dt (6.14), W = W2 + V_l/beta P_line (6.5),
    S = int sqrt(P_sup - P_line) dt (6.2), all from the log's start.
    """
    from imm_ident.models.actuator import actuator_volume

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
    return W, W2, S


def plateau_flows(sw: SweepData, *, p_sup: float, A_a: float, V_l: float, V_a0: float, beta: float, C_1: float, delay: float, rest_level: float = 0.5) -> list[PlateauFlow]:
    """Flow balance of line and actuator (6.5, 6.14) integrated over each plateau.

    W(t) = -A_a x + int V_l/beta dP_line + int V_a/beta dP_a + C_1 int P_a dt is the
    oil volume delivered by the valve, and dW/dt = K_v sqrt(P_sup - P_line) (6.2): K_v is
    the slope of W against S(t) = int sqrt(P_sup - P_line) dt over the plateau's window,
    which stays exact while the pressures still move.
    """
    t, x, p_l, p_a = sw.t, sw.x, sw.p_l, sw.p_a
    W, W2, S = delivered_volume(sw, p_sup=p_sup, A_a=A_a, V_l=V_l, V_a0=V_a0, beta=beta, C_1=C_1)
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
        K, _, sK, _ = robust_line(S[m], W[m])
        tt = t[m]
        q2, _, sq2, _ = robust_line(tt, W2[m])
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
                K_v=K,
                K_v_stderr=sK,
                q_valve=float((W[m][-1] - W[m][0]) / (tt[-1] - tt[0])),
                q_orifice=q2,
                q_orifice_stderr=sq2,
                dp_valve=float(np.mean(p_sup - p_l[m])),
                dp_orifice=float(np.median(dpo)),
                dp_orifice_stderr=float(spo),
                p_a=float(np.median(p_a[m])),
                p_a_stderr=float(1.4826 * np.median(np.abs(p_a[m] - np.median(p_a[m]))) / math.sqrt(n)),
                velocity=float((xs[-1] - xs[0]) / (tt[-1] - tt[0])) if moving else 0.0,
                n=n,
            )
        )
    return out


# ----------------------------------------------------------------------------------------
# the delay (6.3): time from a voltage step to the start of the pressure rise
# ----------------------------------------------------------------------------------------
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


def step_delays(sw: SweepData, W: np.ndarray, *, rest_level: float, min_rise_voltage: float, max_delay: float = 0.5) -> list[tuple[float, float]]:
    """(t_step, delay) of every step out of rest onto a plateau that moves the ram (6.3).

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
            out.append((ts, max(t0 - ts, 0.0)))
    return out


# ----------------------------------------------------------------------------------------
# the curve K_v(V) with dead zone and saturation (6.1-6.2)
# ----------------------------------------------------------------------------------------
@dataclass
class CurveFit:
    dead_zone: float
    dead_zone_stderr: float | None
    dead_zone_note: str
    saturation: float
    saturation_stderr: float | None
    saturation_note: str | None
    saturated: bool
    x: np.ndarray  # knots [V], from dead zone to saturation
    y: np.ndarray
    y_stderr: np.ndarray
    interpolation: str
    lmfit_result: Any
    line_residual: Any  # residual function of the dead zone's line (lmfit Parameters -> array)
    warnings: list[str]
    cv_error: dict[str, float]


def merge_voltages(v: np.ndarray, k: np.ndarray, s: np.ndarray, tol: float = 0.02) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Weighted means of plateaus at the same voltage (within `tol` V), sorted by voltage."""
    order = np.argsort(v)
    v, k, s = v[order], k[order], s[order]
    gv, gk, gs = [], [], []
    i = 0
    while i < v.size:
        j = i
        while j + 1 < v.size and v[j + 1] - v[i] <= tol:
            j += 1
        w = 1.0 / s[i : j + 1] ** 2
        gv.append(float(np.mean(v[i : j + 1])))
        gk.append(float(np.sum(w * k[i : j + 1]) / np.sum(w)))
        spread = float(np.std(k[i : j + 1], ddof=1)) / math.sqrt(j + 1 - i) if j > i else 0.0
        gs.append(max(float(1.0 / math.sqrt(np.sum(w))), spread))
        i = j + 1
    return np.array(gv), np.array(gk), np.array(gs)


def piecewise(V: np.ndarray, knots_x: np.ndarray, knots_y: np.ndarray) -> np.ndarray:
    """K_v(V): zero below the first knot, linear between knots, held after the last."""
    return np.where(V <= knots_x[0], 0.0, np.interp(V, knots_x, knots_y))


def isotonic(y: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Weighted least-squares non-decreasing fit (pool adjacent violators)."""
    vals, wts, cnt = [], [], []
    for yi, wi in zip(y, w):
        vals.append(float(yi)); wts.append(float(wi)); cnt.append(1)
        while len(vals) > 1 and vals[-2] > vals[-1]:
            v2, w2, c2 = vals.pop(), wts.pop(), cnt.pop()
            vals[-1] = (vals[-1] * wts[-1] + v2 * w2) / (wts[-1] + w2)
            wts[-1] += w2
            cnt[-1] += c2
    return np.repeat(vals, cnt)


def fit_curve(V: np.ndarray, K: np.ndarray, sK: np.ndarray, *, interpolation: str = "auto", rel_floor: float = 5e-4) -> CurveFit:
    """Dead zone, saturation and the monotone curve between them, from plateau K_v (6.1-6.2).

    - Plateaus without flow (K_v within 3 errors of zero) lie in the dead zone.
    - The dead zone ends where the line through the lowest rising plateaus meets zero:
      past the spool's overlap the opening grows linearly (a corner at V_dz). The line is
      fitted by lmfit over the lowest rising plateaus that lie on one line (chi-square
      test, at least two).
    - The saturated plateaus are the largest top group (at least two) that agree on one
      K_sat (chi-square test, errors with a relative floor `rel_floor` for what the
      flow balance leaves out). The approach to wide open is gradual: between the last
      rising plateau and K_sat the curve takes the slope that changes the slope least
      (half the last rising segment's, the minimum of the squared slope changes), kept
      between the last rising and the first saturated plateau. Its error includes the
      spread between the straight extrapolation and the first saturated plateau.
    - In between, knots at the plateaus, made monotone (weighted isotonic regression);
      linear or pchip interpolation chosen by leave-one-out over the inner plateaus.
    """
    import lmfit
    from scipy.stats import chi2 as chi2_dist

    warnings: list[str] = []
    scale = float(np.max(K)) if np.max(K) > 0 else 1.0
    k, s = K / scale, np.maximum(sK / scale, 1e-9)
    se = np.sqrt(s**2 + (rel_floor * np.abs(k)) ** 2)
    n = V.size
    nz = k > np.maximum(3 * se, 1e-4)
    if nz.sum() < 2:
        raise BadInput("fewer than two plateaus with flow through the valve: the sweep does not open the valve")
    i1 = int(np.argmax(nz))
    # --- saturation: the largest flat top group ------------------------------------------
    j = n  # first saturated index; n = none
    for g in range(n - i1 - 2, 1, -1):
        grp = slice(n - g, n)
        w = 1 / se[grp] ** 2
        m = float(np.sum(w * k[grp]) / np.sum(w))
        c2 = float(np.sum(((k[grp] - m) / se[grp]) ** 2))
        if c2 <= chi2_dist.ppf(0.99, g - 1) and k[n - g - 1] < m - 2 * se[n - g - 1]:
            j = n - g
            break
    saturated = j < n
    # --- dead zone: the line through the lowest rising plateaus -----------------------
    rising = np.arange(i1, j)
    if rising.size < 2:
        raise BadInput("fewer than two rising plateaus between dead zone and saturation: the sweep has too few voltages")
    use = 2
    while use < rising.size:
        idx = rising[: use + 1]
        A = np.vstack([V[idx], np.ones(idx.size)]).T
        coef, *_ = np.linalg.lstsq(A / se[idx, None], k[idx] / se[idx], rcond=None)
        c2 = float(np.sum(((A @ coef - k[idx]) / se[idx]) ** 2))
        if c2 > chi2_dist.ppf(0.99, idx.size - 2):
            break
        use += 1
    idx = rising[:use]
    zero_idx = np.nonzero(~nz[:i1])[0]
    lp = lmfit.Parameters()
    slope0 = (k[idx[1]] - k[idx[0]]) / (V[idx[1]] - V[idx[0]])
    lp.add("slope", value=slope0, min=0.0)
    lp.add("dead_zone", value=V[idx[0]] - k[idx[0]] / max(slope0, 1e-12),
           min=float(V[zero_idx[-1]]) if zero_idx.size else -np.inf, max=float(V[idx[0]]))
    def line_residual(pp):  # model - data of the opening line, in errors
        return (pp["slope"].value * (V[idx] - pp["dead_zone"].value) - k[idx]) / se[idx]

    dz_res = lmfit.minimize(line_residual, lp, method="leastsq", scale_covar=False)
    dz = float(dz_res.params["dead_zone"].value)
    dz_se, dz_note = lmfit_stderr(dz_res.params["dead_zone"])
    if at_bound(dz_res.params["dead_zone"]):
        warnings.append("dead_zone_voltage is at a bound (the last zero-flow plateau or the first rising one)")
    # the levels only bracket it: between the last level without flow (0 V, the valve shut
    # at rest, when the sweep has none) and the first with flow
    v_lo = float(V[zero_idx[-1]]) if zero_idx.size else 0.0
    dz_b = bracketed(dz, dz_se, v_lo, float(V[idx[0]]), what="the dead zone is", unit="V",
                     low_says="no flow" if zero_idx.size else "the valve shut at rest; no level of the sweep is without flow",
                     high_says="flow", model="where the linear opening (6.1) through the lowest rising levels meets zero")
    dz_se = dz_b.stderr
    # --- knots between: monotone ------------------------------------------------------
    kr = isotonic(k[rising], 1 / se[rising] ** 2)
    kx = [dz] + [float(V[i]) for i in rising]
    ky = [0.0] + [float(v) for v in kr]
    # the knots' errors with the relative floor the fit itself takes for the flow balance
    ky_se = [0.0] + [float(se[i]) for i in rising]
    sat_se, sat_note = None, None
    if saturated:
        grp = slice(j, n)
        w = 1 / se[grp] ** 2
        k_sat = float(np.sum(w * k[grp]) / np.sum(w))
        k_sat_se = float(1 / math.sqrt(np.sum(1 / s[grp] ** 2)))
        vl, kl = float(V[rising[-1]]), float(kr[-1])
        vp, kp = float(V[rising[-2]]), float(kr[-2])
        s_prev = (kl - kp) / (vl - vp)
        rise = max(k_sat - kl, 0.0)
        v_first = float(V[j])
        if s_prev > 0 and rise > 0:
            v_ext = min(vl + rise / s_prev, v_first)
            sat = min(vl + rise / (0.5 * s_prev), v_first)
            # propagate the errors of the three K values, then add the model spread
            dk = np.array([kl, kp, k_sat])
            sd = np.array([s[rising[-1]], s[rising[-2]], k_sat_se])

            def vs(a):  # unclipped, so that a value at the first saturated plateau keeps an error
                sp = (a[0] - a[1]) / (vl - vp)
                return vl + max(a[2] - a[0], 0.0) / max(0.5 * sp, 1e-12)

            grad = []
            for q in range(3):
                h = max(sd[q], 1e-9)
                e = np.zeros(3)
                e[q] = h
                grad.append((vs(dk + e) - vs(dk - e)) / (2 * h))
            prop = float(np.sqrt(np.sum((np.array(grad) * sd) ** 2)))
            sat_se = math.sqrt(prop**2 + ((v_first - v_ext) / math.sqrt(12)) ** 2)
        else:
            sat = vl
            sat_se = (v_first - vl) / math.sqrt(12)
        sat_b = bracketed(sat, sat_se, vl, v_first, what="the saturation is", unit="V", low_says="K_v still rising",
                          high_says="saturated", model="where the approach to wide open of least slope change reaches K_sat")
        sat_se, sat_note = sat_b.stderr, sat_b.note
        if sat > kx[-1] + 1e-9:
            kx.append(sat)
            ky.append(k_sat)
            ky_se.append(k_sat_se)
        else:
            ky[-1] = max(ky[-1], k_sat)
    else:
        sat = float(V[-1])
    if nz.sum() < 4:
        warnings.append(f"only {int(nz.sum())} plateaus with flow: the curve between dead zone and saturation rests on few points")
    # linear or pchip between the knots: leave-one-out over the inner rising plateaus
    cv = {"linear": 0.0, "pchip": 0.0}
    if rising.size >= 4:
        from imm_ident.models.curves import evaluate_curve

        for drop in rising[1:-1]:
            keep = [ii for ii in rising if ii != drop]
            for kind in cv:
                pred = evaluate_curve((V[keep], k[keep], kind), V[drop])
                cv[kind] += float(((pred - k[drop]) / se[drop]) ** 2)
    if interpolation == "auto":
        interpolation = "pchip" if cv["pchip"] < 0.8 * cv["linear"] else "linear"
    return CurveFit(
        dead_zone=dz,
        dead_zone_stderr=dz_se,
        dead_zone_note=dz_b.note,
        saturation=float(sat),
        saturation_stderr=sat_se,
        saturation_note=sat_note,
        saturated=saturated,
        x=np.array(kx),
        y=np.maximum.accumulate(np.array(ky)) * scale,
        y_stderr=np.array(ky_se) * scale,
        interpolation=interpolation,
        lmfit_result=dz_res,
        line_residual=line_residual,
        warnings=warnings + ([f"dead_zone_voltage: {dz_note}"] if dz_note else []),
        cv_error=cv,
    )


# ----------------------------------------------------------------------------------------
# the fitter
# ----------------------------------------------------------------------------------------
class FlowValveFitter:
    """Flow-valve curve with dead zone and saturation (6.1-6.2), delay (6.3), C_v (6.13), C_1 (6.14).

    Parameters
    ----------
    interpolation : 'auto' (chosen by leave-one-out over the plateaus), 'linear' or 'pchip'
    min_plateau : shortest voltage plateau to use [s]
    rest_level : voltages up to this count as the valve shut between strokes [V]
    """

    subsystem = "flow-valve"
    experiments = ("flow_valve_sweep",)
    channels = ("flow_valve_voltage", "screw_position", "line_pressure", "cylinder_pressure")

    def __init__(self, *, interpolation: str = "auto", min_plateau: float = 0.3, rest_level: float = 0.5) -> None:
        if interpolation not in ("auto", "linear", "pchip"):
            raise BadInput(f"interpolation must be auto, linear or pchip, got '{interpolation}'")
        self.interpolation = interpolation
        self.min_plateau = min_plateau
        self.rest_level = rest_level

    def fit(self, logs: Sequence[Any], profile: dict) -> FitResult:
        check_logs(logs, "flow_valve_sweep", self.channels, "fit flow-valve")
        import lmfit

        who = "fit flow-valve"
        p_sup = profile_value(profile, "constants", "supply_pressure", needed_by=who)
        V_l = profile_value(profile, "constants", "line_volume", needed_by=who)
        A_a = profile_value(profile, "constants", "actuator_area", needed_by=who)
        V_a0 = profile_value(profile, "constants", "actuator_volume_at_zero", needed_by=who)
        beta = profile_value(profile, "oil", "bulk_modulus", needed_by=who)
        C_1_prof = profile_value(profile, "flow_valve", "leakage_coefficient", needed_by=who, required=False)
        warnings: list[str] = []
        uses = [
            "constants.supply_pressure", "constants.line_volume", "constants.actuator_area",
            "constants.actuator_volume_at_zero", "oil.bulk_modulus",
        ] + (["flow_valve.leakage_coefficient (leak term of the flow balance)"] if C_1_prof is not None else []) + list(self.channels)

        sweeps = [load_sweep(lg, p_limit=ZERO_LIMIT * p_sup, rest_level=self.rest_level, min_plateau=self.min_plateau) for lg in logs]
        for sw in sweeps:
            warnings.extend(f"{sw.name}: {n}" for n in sw.notes)
        # leakage (6.14) first: the decay of a trapped pressure needs no K_v, and the leak
        # belongs in every plateau's flow balance (left out, it takes a constant flow off
        # each K_v: -0.06 % at the top to -1.2 % at the lowest level on a zoo machine,
        # 10-50 times the knots' errors)
        c1, c1_se, c1_n = leakage_from_stalls(sweeps, A_a=A_a, V_l=V_l, V_a0=V_a0, beta=beta, rest_level=self.rest_level)
        c1_known = c1 is not None and c1_se is not None and c1_se < 0.3 * abs(c1)
        C_1 = C_1_prof if C_1_prof is not None else (c1 if c1_known else 0.0)
        # delay first: it sets where each plateau's window starts
        first_pass = []
        for sw in sweeps:
            first_pass += plateau_flows(sw, p_sup=p_sup, A_a=A_a, V_l=V_l, V_a0=V_a0, beta=beta, C_1=C_1, delay=0.0, rest_level=self.rest_level)
        moving_v = [pf.voltage for pf in first_pass if pf.moving]
        if not moving_v:
            raise BadInput(f"{logs[0].name}: no plateau of flow_valve_voltage moves the ram; is this a flow_valve_sweep?")
        kmax = max(pf.K_v for pf in first_pass)
        v_strong = min([pf.voltage for pf in first_pass if pf.K_v > 0.2 * kmax] or [max(moving_v)])
        delays = []
        for sw in sweeps:
            W, _, _ = delivered_volume(sw, p_sup=p_sup, A_a=A_a, V_l=V_l, V_a0=V_a0, beta=beta, C_1=C_1)
            delays += [(sw.name, ts, d) for ts, d in step_delays(sw, W, rest_level=self.rest_level, min_rise_voltage=v_strong)]
        if delays:
            dd = np.array([d for *_, d in delays])
            tau = float(np.median(dd))
            tau_se = float(1.2533 * np.std(dd, ddof=1) / math.sqrt(dd.size)) if dd.size >= 3 else None
            dt = min(float(np.median(np.diff(sw.t))) for sw in sweeps)
            if tau_se is not None:
                tau_se = max(tau_se, dt / math.sqrt(12 * dd.size))
            tau_est = Estimate(tau, "s", tau_se, None if tau_se is not None else f"only {dd.size} step(s) out of rest")
        else:
            tau = 0.0
            tau_est = None
            warnings.append("no step from rest onto an opening plateau: the line delay is not excited")
        flows = []
        for sw in sweeps:
            flows += plateau_flows(sw, p_sup=p_sup, A_a=A_a, V_l=V_l, V_a0=V_a0, beta=beta, C_1=C_1, delay=tau, rest_level=self.rest_level)
        V = np.array([f.voltage for f in flows])
        K = np.array([f.K_v for f in flows])
        sK = np.array([f.K_v_stderr if np.isfinite(f.K_v_stderr) else np.nan for f in flows])
        floor = 1e-5 * np.nanmax(np.abs(K))
        sK = np.where(np.isfinite(sK), np.maximum(sK, floor), np.nanmax(sK))
        Vm, Km, sKm = merge_voltages(V, K, sK)
        curve = fit_curve(Vm, Km, sKm, interpolation=self.interpolation)
        warnings.extend(curve.warnings)
        corr, cw = correlation_warnings(curve.lmfit_result)
        warnings.extend(cw)
        params: dict[str, Estimate] = {}
        params["dead_zone_voltage"] = Estimate(curve.dead_zone, "V", curve.dead_zone_stderr, curve.dead_zone_note)
        if curve.saturated:
            params["saturation_voltage"] = Estimate(curve.saturation, "V", curve.saturation_stderr, curve.saturation_note)
        else:
            params["saturation_voltage"] = Estimate(
                curve.saturation, "V", None,
                f"the sweep never reached saturation: K_v still rises at the highest level, {curve.saturation:.4g} V; the saturation lies beyond it, and the value is that level, a lower bound",
            )
            warnings.append(f"the sweep never reached saturation (K_v still rising at {curve.saturation:.3g} V); saturation_voltage is only a lower bound")
        if tau_est is not None:
            params["delay"] = tau_est
        # orifice (6.13): P_line - P_a = Q_2 |Q_2| / C_v^2 + a relative sensor offset
        moving = [f for f in flows if f.moving and f.q_orifice > 0]
        if len(moving) >= 3:
            q = np.array([f.q_orifice for f in moving])
            dpo = np.array([f.dp_orifice for f in moving])
            sdp = np.array([max(f.dp_orifice_stderr, 1.0) for f in moving])
            # errors in the flow enter via the slope d(dp)/dQ = 2 Q / C_v^2
            cv0 = float(np.sqrt(np.sum(q**2 * q**2) / max(np.sum(q**2 * (dpo - dpo.min())), 1e-300))) if np.any(dpo > dpo.min()) else 1e-6
            op = lmfit.Parameters()
            op.add("orifice_coefficient", value=cv0, min=cv0 * 1e-3, max=cv0 * 1e3)
            op.add("dp_offset", value=float(dpo.min()))

            def ores(pp):
                cv = pp["orifice_coefficient"].value
                sq = np.array([f.q_orifice_stderr if np.isfinite(f.q_orifice_stderr) else 0.0 for f in moving])
                sig = np.sqrt(sdp**2 + (2 * q / cv**2 * sq) ** 2 + (0.002 * dpo) ** 2)
                return (q * np.abs(q) / cv**2 + pp["dp_offset"].value - dpo) / sig

            ores_fit = lmfit.minimize(ores, op, method="least_squares", loss="soft_l1", f_scale=3.0)
            pc = ores_fit.params["orifice_coefficient"]
            cse, cnote = lmfit_stderr(pc)
            if ores_fit.redchi > 1 and cse is not None:
                cse *= math.sqrt(ores_fit.redchi)
            drop_rel = float(np.ptp(dpo) / (np.mean(np.abs(dpo)) + 1e-300))
            if drop_rel < 0.05 or (cse is not None and cse > 0.5 * pc.value):
                params["orifice_coefficient"] = Estimate(pc.value, KV_UNIT, None, "not excited: the pressure drop across the orifice hardly changes with the flow")
                warnings.append("orifice_coefficient is not excited by these logs (pressure drop too small against the noise)")
            else:
                params["orifice_coefficient"] = Estimate(pc.value, KV_UNIT, cse, cnote)
            c2, w2 = correlation_warnings(ores_fit)
            corr.update(c2)
            warnings.extend(w2)
        else:
            warnings.append("fewer than three moving plateaus: the orifice coefficient is not fitted")
            ores_fit = None
        # leakage (6.14): decay of a trapped pressure while the valve is shut and the ram stands
        if c1_known:
            params["leakage_coefficient"] = Estimate(c1, "m^3 s^-1 Pa^-1", c1_se)
        else:
            keep = C_1_prof if C_1_prof is not None else 0.0
            why = "kept from the profile" if C_1_prof is not None else "0 = leakage neglected"
            params["leakage_coefficient"] = Estimate(keep, "m^3 s^-1 Pa^-1", None, f"not excited by these logs ({c1_n} stall(s) with a trapped pressure); value {why}")
        # metrics of the fitted quantity: K_v per plateau against the curve
        model = piecewise(Vm, curve.x, curve.y) if curve.saturated else np.interp(Vm, curve.x, curve.y) * (Vm > curve.x[0])
        resid = Km - model
        rmse = float(np.sqrt(np.mean(resid**2)))
        ss = float(np.sum((Km - Km.mean()) ** 2))
        metrics = {
            "rmse": rmse,
            "nrmse": rmse / float(np.ptp(Km)) if np.ptp(Km) > 0 else float("nan"),
            "r2": 1.0 - float(np.sum(resid**2)) / ss if ss > 0 else float("nan"),
            "n_samples": int(sum(f.n for f in flows)),
            "n_plateaus": len(flows),
            "n_steps": len(delays),
        }
        for sw in sweeps:
            for ch, off in sw.offsets.items():
                if off:
                    metrics[f"offset_{ch}" + ("" if len(sweeps) == 1 else f" ({sw.name})")] = off
        if len(flows) < 5:
            warnings.append(f"only {len(flows)} voltage plateaus: too few segments for a reliable curve")
        segs = tuple(Segment(f.log, f.w_start, f.w_end, f"plateau {f.voltage:.3g} V") for f in flows)
        segs += tuple(Segment(name, ts, ts + d, "step delay") for name, ts, d in delays)
        y_se = tuple(float(v) for v in curve.y_stderr)
        curves = {
            "flow_coefficient": CurveEstimate(
                x=tuple(float(v) for v in curve.x), y=tuple(float(v) for v in curve.y), x_unit="V", y_unit=KV_UNIT,
                y_stderr=y_se, interpolation=curve.interpolation,
                note=None if curve.saturated else "ends at the highest plateau: saturation not reached",
            )
        }
        method = (
            "per plateau K_v = slope of the delivered volume (6.5, 6.14) against int sqrt(P_sup - P_line) dt (6.2); "
            f"dead zone where the lowest rising plateaus' line (lmfit) meets zero, {curve.interpolation} monotone knots, "
            "saturation from the largest flat top group (chi-square); "
            "delay by hinge fit of the delivered volume's onset after each step from rest (6.3); "
            "C_v by robust fit of P_line - P_a = Q|Q|/C_v^2 + offset (6.13)"
        )
        plot_data = {
            "flows": flows, "Vm": Vm, "Km": Km, "sKm": sKm, "curve": curve, "delays": delays,
            "sweeps": sweeps, "orifice": ores_fit,
        }
        # the dead zone's line is judged by its bracket (core.brackets), not by its bounds
        checks = [better_than_constant(Km, model, what="K_v per voltage level"),
                  *(c for c in lmfit_checks(curve.lmfit_result, curve.line_residual, what="the dead zone's line", sign=-1.0) if c.name != "bounds")]
        if ores_fit is not None:
            checks += lmfit_checks(ores_fit, ores, what="orifice pressure drop", starts=[op], sign=-1.0)
        return judge(FitResult(
            subsystem=self.subsystem, section=("flow_valve",), params=params, curves=curves, method=method,
            metrics=metrics, correlations=corr, warnings=tuple(dict.fromkeys(warnings)), segments=segs,
            uses=tuple(uses), ok=True, plot_data=plot_data,
        ), checks)

    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        from imm_ident import plotting

        return plotting.flow_valve_figures(result, Path(outdir))


def leakage_from_stalls(sweeps: Sequence[SweepData], *, A_a: float, V_l: float, V_a0: float, beta: float, rest_level: float, min_duration: float = 0.2):
    """C_1 from the decay of a trapped pressure with the valve shut and the ram still (6.14).

    With no flow in and no motion, line and actuator (joined by the orifice) lose oil
    only by the leak: (V_l + V_a)/beta dP_a/dt = -C_1 P_a. Stalls are the stretches of
    the shut-valve plateaus where the ram stands (its position within 10 noise sigmas)
    under a pressure above 20 noise sigmas, at least `min_duration` long, less their
    first 50 ms (line and actuator still equalising) and the line delay. Each gives
    C_1 = -(V_l + V_a)/beta (dP_a/dt) / P_a from a robust line; they are combined by
    weighted mean. Returns (C_1, stderr, count).
    """
    from imm_ident.models.actuator import actuator_volume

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
                slope, _, s_slope, _ = robust_line(tt, pa)
                pm = float(np.mean(pa))
                Vt = V_l + float(np.mean(actuator_volume(xs, A_a, V_a0)))
                if np.isfinite(s_slope):
                    est.append(-Vt / beta * slope / pm)
                    ses.append(Vt / beta * s_slope / pm)
    if not est:
        return None, None, 0
    e, s = np.array(est), np.array(ses)
    w = 1.0 / np.maximum(s, 1e-300) ** 2
    c1 = float(np.sum(w * e) / np.sum(w))
    se = float(1.0 / math.sqrt(np.sum(w)))
    if e.size > 2:
        se = max(se, float(np.sqrt(np.sum(w * (e - c1) ** 2) / np.sum(w) / (e.size - 1))))
    return c1, se, int(e.size)
