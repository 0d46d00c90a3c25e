"""`imm-ident fit relief-valve`: calibration and transient of the proportional relief valve.

From relief-valve steps (logs.md, `relief_valve_steps`; thesis 6.1.4.1): the ram is held
against a solid mold, the flow valve feeds a constant flow and the relief-valve voltage
is stepped through its range. Per voltage plateau the steady line pressure gives the
calibration, fitted as two continuous lines with a free breakpoint (three knots, the
thesis' "two linear continuous functions"); the pressure transient after each step is a
second-order response with a dead time, fitted jointly over all steps (natural
frequency, damping ratio, delay), with the model functions of
`imm_ident.models.relief_valve`; the delay then from each step's own onset against the
command's logged stamps (`delay_from_onsets`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput, FitFailed
from imm_ident.fitters import segments as seg
from imm_ident.fitters.base import CurveEstimate, Estimate, FitResult, Segment
from imm_ident.fitters.core.checks import better_than_constant, judge, lmfit_checks
from imm_ident.fitters.flow_valve import (
    ZERO_LIMIT,
    check_logs,
    correlation_warnings,
    initial_rest,
    lmfit_stderr,
    on_common_grid,
    at_bound,
    zero_offset_reading,
)


#: above this fraction of the Nyquist frequency a fitted natural frequency leaves the
#: delay known to about one sample period only: over relief valves of 50-500 Hz logged at
#: 250-2000 Hz (docs/fitters-valve.md) every delay outside its band came with a fitted
#: natural frequency above 0.62 of Nyquist (true ones above it, aliased), none below 0.6
ALIAS_LIMIT = 0.6


@dataclass
class ReliefPlateau:
    log: str
    voltage: float
    t_start: float
    t_end: float
    w_start: float
    w_end: float
    pressure: float  # steady gauge pressure [Pa]
    stderr: float
    settled: bool


@dataclass
class ReliefLog:
    name: str
    t: np.ndarray
    Vr: np.ndarray
    p: np.ndarray  # gauge, offset removed [Pa]
    channel: str
    plateaus: list[seg.Plateau]
    steps: list[seg.Step]
    offset: float
    note: str | None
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
        rest = initial_rest(t, d["flow_valve_voltage"], rest_level)
        off, off_se, note = zero_offset_reading(d[channel], rest, p_limit)
    else:
        off, off_se, note = 0.0, 0.0, "no flow_valve_voltage channel to find the unpressurised start; a constant sensor offset is not removed"
    p = d[channel] - off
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
    return ReliefLog(log.name, t, Vr, p, channel, pls, steps, off, note, d.get("flow_valve_voltage"),
                     np.asarray(cmd.t, dtype=float), np.asarray(cmd.values, dtype=float), off_se)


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


def _linear_knots(V: np.ndarray, p: np.ndarray, w: np.ndarray, kx: Sequence[float]) -> tuple[np.ndarray, float]:
    """Knot pressures of the held two-line curve at fixed knot voltages: weighted LS, chi2."""
    x0, xb, x1 = kx
    Vc = np.clip(V, x0, x1)
    # hat functions of the three knots
    B = np.zeros((V.size, 3))
    left = Vc <= xb
    B[left, 0] = (xb - Vc[left]) / (xb - x0)
    B[left, 1] = (Vc[left] - x0) / (xb - x0)
    B[~left, 1] = (x1 - Vc[~left]) / (x1 - xb)
    B[~left, 2] = (Vc[~left] - xb) / (x1 - xb)
    y, *_ = np.linalg.lstsq(B * w[:, None], p * w, rcond=None)
    return y, float(np.sum(((B @ y - p) * w) ** 2))


def fit_calibration(V: np.ndarray, p: np.ndarray, sp: np.ndarray):
    """Two continuous lines with a free breakpoint (6.1.4.1), ends held outside the knots.

    The outer knots sit at the lowest and highest plateau voltages unless the data show
    a held (flat) end, in which case that knot is free too (chosen by BIC). The knot
    voltages are first searched on a grid (the pressures are linear in them), then all
    six are polished together by robust (soft-L1) lmfit least squares.
    """
    import lmfit

    from imm_ident.models.relief_valve import relief_calibration

    lo, hi = float(V.min()), float(V.max())
    w = 1.0 / sp
    inner = np.unique(V)
    grid_b = np.linspace(lo, hi, 82)[1:-1]
    best_b = min(grid_b, key=lambda xb: _linear_knots(V, p, w, (lo, xb, hi))[1])
    span = hi - lo
    cands = []
    for free_lo in (False, True):
        for free_hi in (False, True):
            g0 = np.linspace(lo, lo + 0.4 * span, 9) if free_lo else [lo]
            g1 = np.linspace(hi - 0.4 * span, hi, 9) if free_hi else [hi]
            gb = np.linspace(best_b - 0.1 * span, best_b + 0.1 * span, 5)
            best = None
            for x0 in g0:
                for x1 in g1:
                    for xb in gb:
                        if not x0 + 1e-3 < xb < x1 - 1e-3:
                            continue
                        # a free end must leave at least one plateau on the held part
                        if free_lo and not np.any(V < x0):
                            continue
                        if free_hi and not np.any(V > x1):
                            continue
                        y, c2 = _linear_knots(V, p, w, (x0, xb, x1))
                        if best is None or c2 < best[0]:
                            best = (c2, (x0, xb, x1), y)
            if best is None:
                continue
            k = 4 + int(free_lo) + int(free_hi)
            cands.append((best[0] + k * math.log(max(V.size, 2)), free_lo, free_hi, best[1], best[2]))
    del inner
    _, free_lo, free_hi, kx, ky = min(cands, key=lambda c: c[0])
    pars = lmfit.Parameters()
    pars.add("x0", value=kx[0], vary=free_lo, min=lo - 1e-9, max=hi)
    pars.add("xb", value=kx[1], min=lo, max=hi)
    pars.add("x1", value=kx[2], vary=free_hi, min=lo, max=hi + 1e-9)
    for name, yv in zip(("y0", "yb", "y1"), ky):
        pars.add(name, value=float(yv))

    def res(pp):
        kk = [pp["x0"].value, pp["xb"].value, pp["x1"].value]
        if not kk[0] < kk[1] < kk[2]:
            return 1e6 * np.ones_like(p)
        return (relief_calibration(V, kk, [pp["y0"].value, pp["yb"].value, pp["y1"].value]) - p) / sp

    try:
        with np.errstate(invalid="ignore"):  # a singular covariance gives stderr None, said in the report
            return lmfit.minimize(res, pars, method="least_squares", loss="soft_l1", f_scale=3.0)
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise FitFailed(f"the relief calibration fit did not converge ({exc})") from None


def _windows(rls: Sequence[ReliefLog], steady: dict[tuple[str, float], float], horizon: float):
    """Per step: (t, p, t_step, p_from, p_to, log) over the plateau after it (up to `horizon` s)."""
    wins = []
    for rl in rls:
        for st in rl.steps:
            a = steady.get((rl.name, st.before.t_end))
            b = steady.get((rl.name, st.after.t_end))
            if a is None or b is None or abs(b - a) < 1.0:
                continue
            m = (rl.t >= st.t_step - 0.05) & (rl.t <= min(st.t_step + horizon, st.after.t_end))
            if m.sum() < 10:
                continue
            wins.append((rl.t[m], rl.p[m], st.t_step, a, b, rl.name))
    return wins


def command_interval(rl: ReliefLog, st: seg.Step) -> tuple[float, float]:
    """When the relief command of step `st` changed, as its log can tell: after its last
    stamp at the old level and at or before its first stamp at the new one [s].

    A command log holds each value from its stamp on, so the step happened somewhere in
    between; a resampled or smoothed export widens the stretch by its intermediate samples.
    """
    t, v = rl.cmd_t, rl.cmd_v
    h = st.after.level - st.before.level
    f = (v - st.before.level) / h
    lo_i = int(np.searchsorted(t, st.before.t_start))
    hi_i = int(np.searchsorted(t, st.after.t_end, side="right"))
    mid = int(np.searchsorted(t, st.t_step))
    tol = max(0.05, 4.0 * seg.noise_sigma(v[lo_i:hi_i]) / abs(h))
    old = np.nonzero(np.abs(f[lo_i:mid]) <= tol)[0]
    new = np.nonzero(np.abs(f[mid:hi_i] - 1.0) <= tol)[0]
    if not old.size or not new.size:  # no clean level on a side: a sample period either way
        dt = float(np.median(np.diff(t)))
        return st.t_step - dt, st.t_step + dt
    return float(t[lo_i + old[-1]]), float(t[mid + new[0]])


def _log_prob_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """log(Phi(b) - Phi(a)) for a < b, accurate in both tails."""
    from scipy.special import log_ndtr

    flip = a > 0  # Phi(b) - Phi(a) = Phi(-a) - Phi(-b)
    lo, hi = np.where(flip, -b, a), np.where(flip, -a, b)
    lb, la = log_ndtr(hi), log_ndtr(lo)
    return lb + np.log1p(-np.exp(np.minimum(la - lb, -1e-300)))


@dataclass(frozen=True)
class DelayEstimate:
    """The relief transient's delay from the steps' own onsets and their command stamps."""

    value: float  # [s]
    stderr: float  # [s]
    wn: Any  # lmfit parameter of the onset fit
    zeta: Any
    widened: float  # factor the onsets' errors were widened by for agreeing with each other (1: not)


def delay_from_onsets(wins, intervals: Sequence[tuple[float, float]], wn: float, zeta: float, delay: float,
                      sigma: float) -> DelayEstimate | None:
    """The delay of 6.1.4.1 when each step's command time is known only to its log's stamps.

    The joint fit times every step at the middle between the command's last old and first
    new stamp; off by up to half a sample period per step, those errors smear the mean
    response, which the fit then takes for a slower second-order rise that starts earlier
    (natural frequency and delay trade off at the start of a step). Here each step gets
    its own onset o_k (command time + delay) in one fit with a common natural frequency and
    damping ratio; the delay is then what every step allows: o_k minus a command time in
    that step's stamp interval (s_lo, s_hi], with o_k's error sigma_k,

        L(d) = sum_k log[Phi((o_k - s_lo,k - d) / sigma_k) - Phi((o_k - s_hi,k - d) / sigma_k)],

    the value the middle of {d >= 0: L(d) >= max L - 1/2} and its error half that width
    (a flat top, when every step switched at the same phase of the log's clock, gives the
    whole stamp interval as the band); the part of the onsets' error that all steps share
    (through the common wn, zeta) is added, and so is one step's onset error (L assumes
    the switch times spread evenly over their intervals). Onsets that disagree beyond their errors (the
    best d further outside the steps' intervals than a chi-square of their errors allows)
    get their errors widened until they agree. None when fewer than two onsets have an
    error bar.
    """
    import lmfit
    from scipy.optimize import least_squares
    from scipy.sparse import lil_matrix

    from imm_ident.models.relief_valve import second_order_step

    n = len(wins)
    dt = float(np.median([np.median(np.diff(w[0])) for w in wins]))
    reach = max(5 * dt, 0.01)
    x0 = np.array([wn, zeta] + [ts + delay for _, _, ts, *_rest in wins])
    lb = np.array([1.0, 0.02] + [o - reach for o in x0[2:]])
    ub = np.array([math.pi / dt, 3.0] + [o + reach for o in x0[2:]])
    x0 = np.clip(x0, lb, ub)
    sizes = [w[0].size for w in wins]
    rows = np.cumsum([0] + sizes)
    # each onset moves its own step only: a sparse Jacobian, differenced in three groups
    sparsity = lil_matrix((rows[-1], n + 2), dtype=int)
    sparsity[:, :2] = 1
    for k in range(n):
        sparsity[rows[k]:rows[k + 1], 2 + k] = 1

    def res(x):
        return np.concatenate([(second_order_step(t, x[2 + k], a, b, x[0], x[1], 0.0) - p) / sigma
                               for k, (t, p, _, a, b, _) in enumerate(wins)])

    fit = least_squares(res, x0, bounds=(lb, ub), jac_sparsity=sparsity, loss="soft_l1", f_scale=3.0, x_scale="jac")
    J = fit.jac.toarray() if hasattr(fit.jac, "toarray") else np.asarray(fit.jac)
    try:
        redchi = float(np.sum(fit.fun**2)) / max(rows[-1] - (n + 2), 1)
        covar = np.linalg.inv(J.T @ J) * redchi
    except np.linalg.LinAlgError:
        covar = None
    var = np.diag(covar) if covar is not None else np.full(n + 2, np.nan)

    def parameter(name: str, i: int):
        par = lmfit.Parameter(name, value=float(fit.x[i]), min=float(lb[i]), max=float(ub[i]))
        par.stderr = float(np.sqrt(var[i])) if np.isfinite(var[i]) and var[i] > 0 else None
        return par

    o = fit.x[2:]
    se = np.sqrt(np.where(var[2:] > 0, var[2:], np.nan))
    ok = np.isfinite(se) & (se > 0)
    if ok.sum() < 2:
        return None
    lo = o[ok] - np.array([iv[1] for iv in intervals])[ok]  # d >= o_k - s_hi
    hi = o[ok] - np.array([iv[0] for iv in intervals])[ok]  # d <  o_k - s_lo
    sk = se[ok]
    # the shared part of the onsets' error: var of their mean beyond the independent part
    common = 0.0
    if covar is not None:
        idx = [2 + k for k in np.nonzero(ok)[0]]
        c = covar[np.ix_(idx, idx)]
        common = max(0.0, (float(c.sum()) - float(np.trace(c))) / len(idx) ** 2)
    widened = 1.0
    for _ in range(12):
        s = sk * widened
        span = float(np.max(hi - lo))
        grid = np.linspace(max(0.0, float(np.min(lo - 5 * s))), float(np.max(hi + 5 * s)) + 1e-12,
                           int(min(20000, max(2000, 40 * (np.max(hi + 5 * s) - np.min(lo - 5 * s)) / min(np.min(s), span + 1e-9)))))
        L = np.sum([_log_prob_between((lo_k - grid) / s_k, (hi_k - grid) / s_k) for lo_k, hi_k, s_k in zip(lo, hi, s)], axis=0)
        # consistent onsets: the best d lies outside a step's interval by no more than its
        # error allows (chi-square of those distances, 3 sigma of its spread above n)
        best = float(grid[int(np.argmax(L))])
        chi2 = float(np.sum((np.maximum(0.0, np.maximum(lo - best, best - hi)) / s) ** 2))
        if chi2 <= lo.size + 3.0 * math.sqrt(2.0 * lo.size):
            break
        widened *= max(1.2, math.sqrt(chi2 / lo.size))
    inside = grid[L >= L.max() - 0.5]
    value = 0.5 * (inside[0] + inside[-1])
    half = max(0.5 * (inside[-1] - inside[0]), float(grid[1] - grid[0]))
    # L takes the switch times as spread evenly over their stamp intervals; when they are
    # not (a controller switching in step with its logger puts them all at one end, but for
    # a few that a clock's rounding moves a stamp on), the best d can sit up to about one
    # step's onset error off: no band narrower than that
    floor = float(np.median(sk)) * widened
    return DelayEstimate(float(value), float(math.sqrt(half**2 + common + floor**2)), parameter("natural_frequency", 0),
                         parameter("damping_ratio", 1), widened)


def odd_steps(wins, wn: float, zeta: float, delay: float, sigma: float) -> np.ndarray:
    """Steps whose own second-order fit is far from the others' (robust, needs 5 steps).

    Each step is fitted alone from the joint values; a step whose natural frequency or
    damping ratio differs from the median of all steps by more than 20 % (and 5 robust
    spreads) follows some other law -- a rise limited by the flow, a disturbance.
    """
    from scipy.optimize import least_squares

    from imm_ident.models.relief_valve import second_order_step

    n = len(wins)
    if n < 5:
        return np.zeros(n, dtype=bool)
    est = np.zeros((n, 2))
    for i, (t, p, ts, a, b, _) in enumerate(wins):
        r = least_squares(
            lambda q: (second_order_step(t, ts, a, b, q[0], q[1], q[2]) - p) / sigma,
            [wn, zeta, delay], bounds=([0.5, 0.02, 0.0], [np.inf, 3.0, np.inf]), loss="soft_l1", f_scale=3.0, max_nfev=60,
        )
        est[i] = r.x[:2]
    bad = np.zeros(n, dtype=bool)
    for j in range(2):
        med = float(np.median(est[:, j]))
        mad = 1.4826 * float(np.median(np.abs(est[:, j] - med)))
        bad |= np.abs(est[:, j] - med) > max(0.2 * abs(med), 5 * mad)
    return bad


def max_unit_rate(wn: float, zeta: float) -> float:
    """Largest slope [1/s] of the unit second-order step response (6.1.4.1), numerically."""
    from imm_ident.models.relief_valve import second_order_step

    T = np.linspace(0.0, 20.0 / max(wn * min(zeta, 1.0), 1e-6), 4001)
    g = second_order_step(T, 0.0, 0.0, 1.0, wn, zeta, 0.0)
    return float(np.max(np.diff(g) / np.diff(T)))


def fill_rate_fn(rl: ReliefLog, profile: dict):
    """p -> fastest line-pressure rise the flow valve can feed [Pa/s] (6.2, 6.5), or None.

    Needs the flow valve's curve and the constants in the profile and the flow-valve
    voltage in the log (its median over the steps); the ram is fixed, so all the flow
    compresses the line: dP/dt = K_v(V) sqrt(P_sup - p) beta / V_l.
    """
    from imm_ident.fitters.flow_valve import profile_value

    fv = profile.get("flow_valve") or {}
    curve = fv.get("flow_coefficient")
    try:
        dz = profile_value(profile, "flow_valve", "dead_zone_voltage", needed_by="", required=False)
        sat = profile_value(profile, "flow_valve", "saturation_voltage", needed_by="", required=False)
        p_sup = profile_value(profile, "constants", "supply_pressure", needed_by="", required=False)
        V_l = profile_value(profile, "constants", "line_volume", needed_by="", required=False)
        beta = profile_value(profile, "oil", "bulk_modulus", needed_by="", required=False)
    except (TypeError, ValueError):
        return None
    if rl.Vf is None or not isinstance(curve, dict) or None in (dz, sat, p_sup, V_l, beta):
        return None
    from imm_ident.models.flow_valve import flow_coefficient, valve_flow

    V = float(np.median(rl.Vf[rl.t > rl.t[-1] * 0.1]))
    K = float(flow_coefficient(V, curve["x"], curve["y"], dz, sat, curve.get("interpolation", "linear")))
    return lambda p: float(valve_flow(K, p_sup, p)) * beta / V_l


def transient_params(tfit, wins, rls: Sequence[ReliefLog], sigma_p: float, dt: float):
    """Natural frequency, damping ratio and delay (6.1.4.1) of the joint step fit `tfit`
    over the free steps `wins`, the delay from the steps' own onsets (`delay_from_onsets`):
    (correlations, warnings, {name: Estimate})."""
    params: dict[str, Estimate] = {}
    corr, warnings = correlation_warnings(tfit)
    # the delay from each step's own onset and its command's stamps (delay_from_onsets)
    intervals = {(rl.name, st.t_step): command_interval(rl, st) for rl in rls for st in rl.steps}
    wn, z, d = (tfit.params[k].value for k in ("natural_frequency", "damping_ratio", "delay"))
    onsets = delay_from_onsets(wins, [intervals[(nm, ts)] for _, _, ts, _, _, nm in wins], wn, z, d, sigma_p)
    final = dict(tfit.params)
    if onsets is not None:
        final["natural_frequency"], final["damping_ratio"] = onsets.wn, onsets.zeta
        if onsets.widened > 1.0:
            warnings.append(f"the steps' onsets disagree beyond their errors: the delay's error is widened "
                            f"{onsets.widened:.3g} times for them to agree")
    for n, unit in (("natural_frequency", "rad/s"), ("damping_ratio", "1"), ("delay", "s")):
        par = final[n]
        se, note = lmfit_stderr(par)
        if n == "delay" and onsets is not None:
            se_d = onsets.stderr
            if onsets.wn.value * dt > ALIAS_LIMIT * math.pi:
                # a rise within a sample or two: its start is known to about a sample
                se_d = math.hypot(se_d, dt)
                warnings.append(f"the transient is barely resolved by the log's sampling (natural frequency "
                                f"{onsets.wn.value:.4g} rad/s, above {ALIAS_LIMIT:g} of the Nyquist frequency; it may "
                                "be an alias of a faster one): the delay is known to about one sample period")
            params[n] = Estimate(onsets.value, unit, se_d, None)
            continue
        if at_bound(par):
            warnings.append(f"{n} is at a bound of the fit")
            se, note = None, "at a bound"
        params[n] = Estimate(float(par.value), unit, se, note)
    return corr, warnings, params


class ReliefValveFitter:
    """Relief-valve calibration (two lines, three knots) and its second-order transient with delay.

    Parameters
    ----------
    min_plateau : shortest relief-voltage plateau to use [s]
    horizon : longest stretch after a step used for the transient [s]
    rest_level : flow-valve voltages up to this count as the pump shut off [V]
    """

    subsystem = "relief-valve"
    experiments = ("relief_valve_steps",)

    def __init__(self, *, min_plateau: float = 0.3, horizon: float = 1.0, rest_level: float = 0.5) -> None:
        self.min_plateau = min_plateau
        self.horizon = horizon
        self.rest_level = rest_level

    def fit(self, logs: Sequence[Any], profile: dict) -> FitResult:
        check_logs(logs, "relief_valve_steps", ("relief_valve_voltage",), "fit relief-valve")
        import lmfit

        from imm_ident.models.relief_valve import relief_calibration, second_order_step

        for lg in logs:
            if "line_pressure" not in lg and "cylinder_pressure" not in lg:
                lg.require("line_pressure", needed_by="fit relief-valve; record it in the relief_valve_steps log")
        p_max = ((profile.get("constants") or {}).get("relief_pressure_max") or {}).get("value")
        p_limit = ZERO_LIMIT * float(p_max) if p_max else 5e5
        warnings: list[str] = []
        rls = [load_relief_log(lg, min_plateau=self.min_plateau, rest_level=self.rest_level, p_limit=p_limit) for lg in logs]
        plats: list[ReliefPlateau] = []
        for rl in rls:
            if rl.note:
                warnings.append(f"{rl.name}: {rl.note}")
            plats += steady_pressures(rl)
        used = [q for q in plats if q.settled]
        if len(plats) - len(used):
            warnings.append(f"{len(plats) - len(used)} plateau(s) had not settled and are left out of the calibration")
        if len(used) < 4:
            raise BadInput(f"{logs[0].name}: only {len(used)} settled relief-voltage plateaus; the calibration needs at least 4")
        V = np.array([q.voltage for q in used])
        P = np.array([q.pressure for q in used])
        sP = np.array([max(q.stderr, 1e-4 * abs(q.pressure), 1.0) for q in used])
        cal = fit_calibration(V, P, sP)
        kx = [cal.params[n].value for n in ("x0", "xb", "x1")]
        ky = [cal.params[n].value for n in ("y0", "yb", "y1")]
        model = relief_calibration(V, kx, ky)
        # plateaus that stay well below the setting: the flow could not build the pressure
        short = (P < model - np.maximum(5 * sP, 0.02 * np.abs(model)))
        if short.any():
            warnings.append(f"{int(short.sum())} plateau(s) stay below the relief setting (flow too small to reach it) and are left out")
            V, P, sP = V[~short], P[~short], sP[~short]
            used = [q for q, s in zip(used, short) if not s]
            cal = fit_calibration(V, P, sP)
            kx = [cal.params[n].value for n in ("x0", "xb", "x1")]
            ky = [cal.params[n].value for n in ("y0", "yb", "y1")]
            model = relief_calibration(V, kx, ky)
        y_se = []
        for n in ("y0", "yb", "y1"):
            se, _ = lmfit_stderr(cal.params[n])
            y_se.append(float("nan") if se is None else se)
        # every plateau of a log shares its zero's error: the knots move with it
        off_se = math.sqrt(float(np.mean([rl.offset_stderr**2 for rl in rls if any(q.log == rl.name for q in used)])))
        y_se = [math.hypot(v, off_se) for v in y_se]
        corr, cw = correlation_warnings(cal)
        # the breakpoint's pressure follows its voltage along the lines: say that, not "hardly told apart"
        warnings.extend(
            f"the breakpoint's voltage and pressure are correlated ({corr[('xb', 'yb')]:+.3f}): it moves along the lines; "
            "both still have their own error bars" if w.startswith("parameters xb and yb") else w
            for w in cw
        )
        for n in ("xb",):
            if at_bound(cal.params[n]):
                warnings.append("the calibration breakpoint is at the end of the voltage range: the data show one line")
        # transient: each step from the steady level before to the one after (keyed by plateau end)
        steady = {(q.log, q.t_end): q.pressure for q in plats}
        wins = _windows(rls, steady, self.horizon)
        if len(wins) < 2:
            raise BadInput(f"{logs[0].name}: fewer than two relief-voltage steps with a steady level before and after")
        dt = min(float(np.median(np.diff(rl.t))) for rl in rls)
        wn0, z0, d0 = self._initial_transient(wins, dt)
        # keep what the transient needs: 10 time constants of its envelope after the delay
        keep_t = min(self.horizon, d0 + 10.0 / max(z0 * wn0, 1e-3) + 0.05)
        wins = [(t[t <= ts + keep_t], p[t <= ts + keep_t], ts, a, b, nm) for t, p, ts, a, b, nm in wins]
        tp = lmfit.Parameters()
        tp.add("natural_frequency", value=wn0, min=1.0, max=2 * math.pi / (2 * dt))
        tp.add("damping_ratio", value=z0, min=0.02, max=3.0)
        tp.add("delay", value=d0, min=0.0, max=self.horizon / 2)

        def tres(pp):
            wn, z, d = pp["natural_frequency"].value, pp["damping_ratio"].value, pp["delay"].value
            return np.concatenate([second_order_step(t, ts, a, b, wn, z, d) - p for t, p, ts, a, b, _ in wins])

        sigma_p = max(float(np.median([seg.noise_sigma(rl.p) for rl in rls])), 1.0)
        fill = {rl.name: fill_rate_fn(rl, profile) for rl in rls}
        # a rise the flow cannot follow (a small flow fills the line slower than the relief
        # valve would let the pressure rise, thesis 6.1.4.1: 2 V cannot build 3.4e6 Pa fast)
        # is no second-order response: such up-steps are left out, and so are steps whose
        # rms is far above the others'; then the joint fit is repeated
        n_all = len(wins)
        limited = 0
        for _ in range(4):
            tfit = lmfit.minimize(tres, tp, method="least_squares", loss="soft_l1", f_scale=3 * sigma_p)
            wn, z, d = (tfit.params[k].value for k in ("natural_frequency", "damping_ratio", "delay"))
            rms = np.array([np.sqrt(np.mean((second_order_step(t, ts, a, b, wn, z, d) - p) ** 2)) for t, p, ts, a, b, _ in wins])
            bad = rms > np.maximum(3 * np.median(rms), 2 * sigma_p)
            bad |= odd_steps(wins, wn, z, d, sigma_p)
            g = max_unit_rate(wn, z)
            for i, (t, p, ts, a, b, nm) in enumerate(wins):
                f = fill[nm]
                if f is not None and b > a and (b - a) * g > 0.7 * f(a):
                    bad[i] = True
            if not bad.any():
                break
            keep = [w for w, bb in zip(wins, bad) if not bb]
            if len(keep) < 2:
                wins = keep
                break
            limited += int(bad.sum())
            wins = keep
            tp = tfit.params
        if len(wins) < 2:  # one step alone does not determine the transient
            wins = []
        if len(wins) < n_all:
            warnings.append(
                f"{n_all - len(wins)} step(s) do not follow a free second-order response (the flow cannot fill the "
                "line as fast) and are left out of the transient fit"
            )
        free_logs = {w[-1] for w in wins}
        for rl in rls:
            if rl.steps and rl.name not in free_logs:
                warnings.append(f"{rl.name}: no step rises freely (the flow valve feeds too little to fill the line as "
                                "fast as the relief valve lets the pressure rise): left out of the transient fit")
        params: dict[str, Estimate] = {}
        if not wins:
            # the calibration stands on the steady plateaus; the transient is not determined
            warnings.append("no relief-voltage step rises freely: natural_frequency, damping_ratio and delay are left "
                            "out; record relief_valve_steps at a larger flow (the thesis used 5 V)")
        else:
            corr_t, warn_t, params = transient_params(tfit, wins, rls, sigma_p, dt)
            corr.update(corr_t)
            warnings.extend(warn_t)
        cal_curve = CurveEstimate(
            x=tuple(float(v) for v in kx), y=tuple(float(v) for v in ky), x_unit="V", y_unit="Pa",
            y_stderr=tuple(y_se) if all(np.isfinite(y_se)) else None, interpolation="linear",
        )
        resid = P - model
        rmse = float(np.sqrt(np.mean(resid**2)))
        ss = float(np.sum((P - P.mean()) ** 2))
        metrics = {
            "rmse": rmse,
            "nrmse": rmse / float(np.ptp(P)) if np.ptp(P) > 0 else float("nan"),
            "r2": 1.0 - float(np.sum(resid**2)) / ss if ss > 0 else float("nan"),
            "n_samples": sum(int(np.count_nonzero((rl.t >= q.w_start) & (rl.t <= q.w_end))) for rl in rls for q in used if q.log == rl.name),
            "n_plateaus": len(used),
            "n_steps": len(wins),
        }
        checks = [better_than_constant(P, model, what="steady pressure per relief-voltage level")]
        if params:
            tr = np.concatenate([second_order_step(t, ts, a, b, params["natural_frequency"].value, params["damping_ratio"].value,
                                                   params["delay"].value) - p for t, p, ts, a, b, _ in wins])
            pall = np.concatenate([p for _, p, *_ in wins])
            metrics["n_samples"] += int(pall.size)
            metrics["transient_rmse"] = float(np.sqrt(np.mean(tr**2)))
            metrics["transient_r2"] = 1.0 - float(np.sum(tr**2)) / float(np.sum((pall - pall.mean()) ** 2))
            checks += [better_than_constant(pall, pall + tr, what="pressure over the steps"),
                       *lmfit_checks(tfit, tres, what="pressure over the steps", sign=-1.0)]
        for rl in rls:
            if rl.offset:
                metrics[f"offset_{rl.channel}" + ("" if len(rls) == 1 else f" ({rl.name})")] = rl.offset
        if len(used) < 6:
            warnings.append(f"only {len(used)} plateaus for a three-knot calibration: too few segments")
        segs = tuple(Segment(q.log, q.w_start, q.w_end, f"steady {q.voltage:.3g} V") for q in used)
        segs += tuple(Segment(name, t[0], t[-1], "step") for t, _, _, _, _, name in wins)
        channel = sorted({rl.channel for rl in rls})
        return judge(FitResult(
            subsystem=self.subsystem,
            section=("relief_valve",),
            params=params,
            curves={"calibration": cal_curve},
            method=(
                "steady pressure = median of the last 40 % of each relief-voltage plateau; two continuous lines "
                "with a free breakpoint by robust lmfit least squares (BIC over held ends); second-order step "
                "response with dead time fitted jointly over all steps (6.1.4.1)"
            ),
            metrics=metrics,
            correlations=corr,
            warnings=tuple(dict.fromkeys(warnings)),
            segments=segs,
            uses=tuple(["relief_valve_voltage", *channel, "flow_valve_voltage (zero reference, optional)", "constants.relief_pressure_max (optional)"]),
            ok=True,
            plot_data={"plateaus": used, "V": V, "P": P, "sP": sP, "wins": wins, "rls": rls},
        ), checks)

    @staticmethod
    def _initial_transient(wins, dt: float) -> tuple[float, float, float]:
        """Starting values from the mean normalised step response, over a grid of starts."""
        import lmfit

        from imm_ident.models.relief_valve import second_order_step

        T = np.arange(0.0, min(w[0][-1] - w[2] for w in wins), dt)
        acc = np.zeros_like(T)
        wsum = 0.0
        for t, p, ts, a, b, _ in wins:
            g = (np.interp(ts + T, t, p) - a) / (b - a)
            acc += (b - a) ** 2 * g
            wsum += (b - a) ** 2
        g = acc / wsum
        wmax = min(math.pi / dt, 2000.0)
        grid = [(wn, z, d) for wn in np.geomspace(3.0, wmax, 18) for z in (0.15, 0.3, 0.5, 0.75, 1.2)
                for d in np.linspace(0.0, min(0.2, T[-1] / 3), 11)]
        sse = [float(np.sum((second_order_step(T, 0.0, 0.0, 1.0, wn, z, d) - g) ** 2)) for wn, z, d in grid]
        order = np.argsort(sse)
        best = None
        for i in order[:3]:
            wn, z, d = grid[int(i)]
            pars = lmfit.Parameters()
            pars.add("wn", value=wn, min=0.5, max=math.pi / dt)
            pars.add("z", value=z, min=0.02, max=3.0)
            pars.add("d", value=d, min=0.0, max=max(T[-1] / 2, dt))
            r = lmfit.minimize(lambda pp: second_order_step(T, 0.0, 0.0, 1.0, pp["wn"].value, pp["z"].value, pp["d"].value) - g, pars, method="leastsq")
            if best is None or r.chisqr < best.chisqr:
                best = r
        return best.params["wn"].value, best.params["z"].value, best.params["d"].value

    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        from imm_ident import plotting

        return plotting.relief_valve_figures(result, Path(outdir))
