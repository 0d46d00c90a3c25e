"""`imm-ident fit filling`: the mold model (23)-(25) of the servo-pump machine.

[1] Froehlich, Kemmetmueller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (seeds/001).

From one or more `injection` logs into one mold:

1. the melt pressure p_ac (melt sensor, else force balance (1), see `melt`), with the
   pressure before the melt contact taken as ambient (22), which removes a constant
   sensor offset;
2. the fill start x_s,f0: where the screw touches the melt; the first part of the rise
   is pure compression (q_no is negligible at low pressure), so (21) with q_no = 0,
   integrated back from each early sample to p0, gives x_s,f0 from every sample;
3. the flow into the mold q_no from (21) solved for it, and the pointwise resistance
   r_no = (p_ac - p0) / (q_no / A_no)^n from (23);
4. the fill end x_s,fe: from the mold volume when given (x_s,fe = x_s,f0 - V_mo / A_ac),
   from a given pressure limit (Remark 4), else where the resistance stops following the
   screw position and starts to follow time, (25): a change-point fit of a smooth
   ln r_no,x(x) before against (24) after, over a grid of candidate fill ends above the
   lowest point of every log (each log passes the fill end), then the chi-square profile
   of the packing fit of step 6 over the fill end;
5. r_no,x(x) over the filling stroke: robust medians of ln r_no in position bins of all
   logs together, knots chosen adaptively (a knot is added where the pchip through the
   knots so far misses the bins by more than their error), pchip, pointwise errors;
6. r_fz, t_fz1, t_fz2 of (24) by lmfit on the screw position after the fill end ((21)
   integrated with the measured pressure, unsmoothed; one position offset per log), with
   r_no,t(t_fe) = r_no,x(x_s,fe) (continuity of (25)) fitted too and written as the end
   knot of r_no,x; the melt's compressibility 1/beta of the bulk-modulus fit corrected by
   a constant and a pressure-linear term fitted alongside; the fill end freed within
   20 um; in packing the force balance (1) on the precise cylinder pressure is combined
   with the melt sensor (inverse-variance weights) when the profile has friction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput, FitFailed, LogError, ProfileError
from imm_ident.fitters.base import CurveEstimate, Estimate, FitResult, Segment
from imm_ident.fitters.core import upstream
from imm_ident.fitters.core.checks import better_than_constant, judge, lmfit_checks, unbiased
from imm_ident.fitters.core.stats import effective_samples_factor
from imm_ident.fitters.melt import (
    MeltSignals,
    ProcessConstants,
    _noise_sigma,
    _quantum,
    bulk_modulus,
    melt_signals,
    mold_inflow,
    mold_inflow_sigma,
    process_constants,
)

R_UNIT = "Pa s^n m^-n"
# the largest relative noise of q_no at which a sample enters ln r_no (see `prepare`)
MAX_REL_FLOW_SD = 0.25


# --------------------------------------------------------------------------------------
# per-log preparation
# --------------------------------------------------------------------------------------


@dataclass
class Prepared:
    """One injection log after steps 1-3: signals, fill start, pointwise resistance."""

    sig: MeltSignals
    i_move: int  # first sample of the injection stroke
    i_f0: int  # first sample after the melt contact
    x_f0: float  # fill start estimate of this log [m]
    x_f0_sd: float  # its spread [m]
    t_f0: float
    offset: float  # pressure offset removed [Pa]
    q: np.ndarray  # flow into the mold [m^3/s]
    ln_r: np.ndarray  # ln of the pointwise resistance (nan where undefined)
    sd_ln_r: np.ndarray  # its 1-sigma noise
    sd_q: np.ndarray | None = None  # 1-sigma noise of q [m^3/s]
    t_fe: float = math.nan  # fill end time of this log [s]
    i_fe: int = -1
    x_raw: np.ndarray | None = None  # the encoder's position on the grid, unsmoothed [m]
    p_pack: np.ndarray | None = None  # gauge melt pressure for the packing fit, unsmoothed [Pa]
    sigma_pack: float = math.nan  # noise of p_pack [Pa]
    pack_source: str = ""
    x_quantum: float = 0.0  # the encoder count [m] (0: none seen)
    offset_sd: float = 0.0  # standard error of `offset` [Pa]


def _first(mask: np.ndarray, start: int = 0) -> int:
    idx = np.flatnonzero(mask[start:])
    return int(idx[0] + start) if idx.size else -1


def compression_offset(p_gauge: np.ndarray, x_s: np.ndarray, c: ProcessConstants, steps: int = 24) -> np.ndarray:
    """Screw travel [m] that compresses the melt from p0 to `p_gauge` with q_no = 0.

    (21) of [1] with q_no = 0 is dp/dt = -K(p, x) v_s, i.e. dx/dp = -1/K with
    1/K = (x_s0 + x_s + r_s (p + beta)) / beta; integrated from p_gauge down to 0
    (trapezoidal in p, x updated on the way), it gives x_s,f0 - x_s.
    """
    p_gauge = np.asarray(p_gauge, dtype=float)
    x = np.asarray(x_s, dtype=float).copy()
    h = p_gauge / steps
    for k in range(steps):
        p = p_gauge - k * h
        beta = bulk_modulus(p, c)
        inv_k = (c.x_s0 + x + c.r_s * (p + c.p0 + beta)) / beta
        x_mid = x + 0.5 * h * inv_k
        pm = p - 0.5 * h
        beta_m = bulk_modulus(pm, c)
        x = x + h * (c.x_s0 + x_mid + c.r_s * (pm + c.p0 + beta_m)) / beta_m
    return x - np.asarray(x_s, dtype=float)


def pressure_rise(p_raw: np.ndarray, i_move: int, sigma: float, dt: float, *, valid: np.ndarray | None = None,
                  hold: float = 0.01, persist: float = 0.03, z: float = 6.0) -> int:
    """First sample at or after `i_move` from which the melt pressure stays clearly above
    its level at the start of the stroke (-1 if it never does).

    By (22) of [1] the pressure is p0 until the screw touches the melt. A threshold
    relative to the peak (a share of it) is no contact detector: after a runner of low
    resistance the filling pressure can lie below 5 % of a packing test's peak, and the
    whole runner stretch was then taken for the baseline (its pressure for the sensor's
    zero, the gate for the contact). Here the reference is the median of the samples
    before the stroke (or its first `hold` [s] when there are none), and the rise the
    first sample whose forward mean over `hold` [s] exceeds it by `z` of that mean's
    noise (`sigma` [Pa] white) and stays above for `persist` [s]: a spike of a few
    samples (the stroke's acceleration in the force balance (1)) is not the contact.
    """
    p = np.asarray(p_raw, dtype=float)
    ok = np.ones(p.size, dtype=bool) if valid is None else np.asarray(valid, dtype=bool)
    m = max(3, int(round(hold / dt)))
    k = max(m, int(round(persist / dt)))
    before = p[max(0, i_move - 10 * m) : i_move]
    before = before[ok[max(0, i_move - 10 * m) : i_move]]
    ref = float(np.median(before)) if before.size >= 3 else float(np.median(p[i_move : i_move + m]))
    cs = np.concatenate([[0.0], np.cumsum(np.where(ok, p, ref))])
    fwd = (cs[m:] - cs[:-m]) / m  # fwd[i]: mean of p[i : i + m]
    above = (fwd > ref + z * sigma / math.sqrt(m)) & ok[: fwd.size]
    # persistent: above at every one of the next k samples
    run = np.convolve(above.astype(float), np.ones(k), "valid") >= k - 0.5
    i = _first(run, i_move)
    return i


def prepare(log, c: ProcessConstants, *, window: float, needed_by: str = "filling") -> Prepared:
    """Steps 1-3 of the module docstring for one log."""
    from imm_ident.models.mold import filling_resistance_from_flow

    sig = melt_signals(log, c, window=window, needed_by=needed_by)
    v = sig.v_s
    vmax = float(np.max(-v[sig.valid])) if sig.valid.any() else 0.0
    if not vmax > 1e-3:
        raise LogError("no injection stroke: the screw never moves forward faster than 1 mm/s", path=log.path)
    i_move = _first((-v > 0.3 * vmax) & sig.valid)
    p = sig.p_ac
    pmax = float(np.max(p[i_move:][sig.valid[i_move:]]))
    # the rise: where the pressure leaves the level it had when the stroke began; the
    # baseline before it is ambient by (22)
    i_rise = pressure_rise(sig.p_raw, i_move, max(sig.sigma_p, 1.0), sig.dt, valid=sig.valid)
    guard = max(2, int(round(0.5 * sig.window / sig.dt)))
    base_end = i_rise - guard
    # a controller's cycle export may start with the stroke: one sample at rest is a baseline
    if i_rise < 0 or base_end < 1:
        raise LogError("melt contact not found: the melt pressure does not rise during the injection stroke", path=log.path)
    # the stroke before the contact; the screw at rest before it when that is short
    base_start = i_move if base_end - i_move >= 5 else 0
    base = sig.p_raw[base_start:base_end]
    offset = float(np.median(base))
    sigma = max(sig.sigma_p, 1.0)
    # a median's standard error over the baseline's independent samples
    offset_sd = 1.2533 * sigma * math.sqrt(effective_samples_factor(base) / base.size) if base.size > 1 else sigma
    p_raw = sig.p_raw - offset
    p_s = sig.p_ac - offset
    sig = MeltSignals(**{**sig.__dict__, "p_raw": p_raw, "p_ac": p_s})
    # early rise: above the noise, and while the melt is only compressed (q_no from (21)
    # below 5 % of the screw's displacement flow; q_no grows like p^(1/n))
    q = mold_inflow(sig, c)
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = q / (c.A_ac * np.abs(v))
    p_lo = max(5.0 * sigma, 0.003 * pmax)
    # the last baseline sample before the rise (a spike earlier on, from the start of
    # the stroke's acceleration in the force balance, is not the contact)
    below = np.flatnonzero(p_raw[i_move:i_rise] < p_lo / 2.0)
    i0 = i_move + (int(below[-1]) + 1 if below.size else 0)
    i_lo = _first(p_raw > p_lo, i0)
    i_end = _first((frac > 0.05) & (p_raw > p_lo) & (np.arange(frac.size) > i_lo + 2), i_lo)
    sel = np.arange(i0, i_end if i_end > 0 else i0 + 1)
    sel = sel[(p_raw[sel] >= p_lo) & (p_s[sel] < 0.5 * pmax)]
    if sel.size < 2:  # no clean compression stretch: the first samples above the noise
        sel = np.arange(i0, i0 + 4)
        sel = sel[(sel < p_raw.size) & (p_raw[sel] >= p_lo)]
        if sel.size == 0:
            sel = np.array([i0])
    est = sig.x_s[sel] + compression_offset(p_raw[sel], sig.x_s[sel], c)
    x_f0 = float(np.median(est))
    x_f0_sd = float(1.2533 * np.std(est) / math.sqrt(sel.size)) if sel.size > 1 else float("nan")
    i_f0 = _first(sig.x_s <= x_f0, i_move)
    t_f0 = float(np.interp(-x_f0, -sig.x_s[i_move:], sig.t[i_move:])) if i_f0 > 0 else float(sig.t[i0])
    sd_q = mold_inflow_sigma(sig, c, sig.sigma_v, sig.sigma_dp)
    n = c.n if c.n is not None else 1.0  # flow-index runs without n: ln_r unused there
    r = filling_resistance_from_flow(q, p_s + c.p0, c.p0, n, c.A_no)
    with np.errstate(divide="ignore", invalid="ignore"):
        ln_r = np.log(r)
        sd = np.hypot(sigma / np.maximum(p_s, 1.0), n * sd_q / np.maximum(q, 1e-30))
    bad = ~np.isfinite(ln_r) | ~sig.valid | (q <= 0) | (p_s <= 3 * sigma)
    # ln q_no is linear in the flow's noise only while that is small against the flow: where
    # the screw creeps (a slow stroke stalling against the mold) q_no from (21) is mostly
    # noise, the samples with q <= 0 are dropped and the rest overstate the flow; with a
    # small n that is a small sd of ln r (inside the 0.3 cut of `build_curve`) but a bias
    # that the bins' medians take in (ln r -0.4 over the last 0.1 mm of a creeping stroke)
    bad |= sd_q > MAX_REL_FLOW_SD * q
    # the contact transient: a good part of the stroke still compresses the melt, and the
    # smoothed derivatives are biased within a window of the kink at the contact (a
    # compression share of 10-40 % left zoo-1-022's r_no,x 17 % low 2.5 mm below x_s,f0)
    bad |= (q < 0.9 * c.A_ac * np.abs(v)) & (sig.x_s > x_f0 - 3e-3)
    bad[: max(i_f0, 0) + int(round(2.0 * sig.window / sig.dt))] = True
    ln_r[bad] = np.nan
    sd[bad] = np.nan
    ch = log["screw_position"]
    x_raw = np.interp(sig.t, ch.t, ch.values)
    return Prepared(sig, i_move, i_f0, x_f0, x_f0_sd, t_f0, offset, q, ln_r, sd, sd_q,
                    x_raw=x_raw, p_pack=p_raw, sigma_pack=sig.sigma_p, pack_source=sig.source, x_quantum=_quantum(ch.values), offset_sd=offset_sd)


def packing_pressure(log, pr: Prepared, c_fb: ProcessConstants | None, *, window: float, max_rms: float = 3e5) -> str | None:
    """Put the force-balance melt pressure (1) into `pr.p_pack` when it is the better one.

    In packing the screw nearly stands still, so the force balance (1) with (5) is accurate
    (friction and inertia terms of a few bar), and the cylinder pressure transducer's noise
    times 2 A_ci / A_ac is about a fifth of a 2500-bar melt sensor's. The force balance
    also gives the level: the melt sensor is aligned to it by the median difference over
    the high-pressure part of the log, because its own zero, taken from the short stroke
    before the melt contact, is uncertain by a bar or two, and an error of that size in
    the packing pressure moves r_fz and t_fz1 by about 10 %. When the two disagree by more than `max_rms` [Pa] rms (25 ms averages, i.e. the
    friction in the profile does not fit this log) the melt sensor is kept; returns a
    warning then, else None.
    """
    if c_fb is None or pr.sig.source != "melt_pressure" or "cylinder_pressure" not in log:
        return None
    s2 = melt_signals(log, c_fb, window=window, prefer_melt_sensor=False)
    s = pr.sig
    p_fb = np.interp(s.t, s2.t, s2.p_raw)
    ok = np.interp(s.t, s2.t, s2.valid.astype(float)) > 0.5
    hi = ok & s.valid & (s.p_ac > 0.5 * float(np.max(s.p_ac[s.valid])))
    if hi.sum() < 50:
        return None
    d = s.p_raw - p_fb
    level = float(np.median(d[hi]))
    k = max(1, int(round(0.025 / s.dt)))
    dd = np.convolve(np.where(hi, d - level, 0.0), np.ones(k), "valid") / k
    cnt = np.convolve(hi.astype(float), np.ones(k), "valid") / k
    rms = float(np.sqrt(np.mean(dd[cnt > 0.999] ** 2))) if np.any(cnt > 0.999) else math.inf
    if not rms < max_rms:
        return f"{log.name}: force-balance melt pressure differs from the melt sensor by {rms / 1e5:.1f} bar rms in packing; the packing fit uses the melt sensor"
    # the two measurements' noise is independent: weighted by their inverse variances
    s_fb, s_m = _noise_sigma(p_fb[hi]), _noise_sigma(s.p_raw[hi])
    if not (s_fb > 0 and s_m > 0):
        return None
    w_fb = s_m**2 / (s_m**2 + s_fb**2)
    pr.p_pack = np.where(ok, w_fb * p_fb + (1.0 - w_fb) * (s.p_raw - level), s.p_raw - level)
    pr.sigma_pack = float(s_fb * s_m / math.hypot(s_fb, s_m))
    pr.pack_source = f"force balance (1) and melt sensor, weights {w_fb:.2f} : {1.0 - w_fb:.2f}"
    return None


# --------------------------------------------------------------------------------------
# fill end
# --------------------------------------------------------------------------------------


def _set_fill_end(preps: Sequence[Prepared], x_fe: float) -> None:
    """t_fe and i_fe of every log at the fill end x_fe."""
    for pr in preps:
        pr.t_fe, pr.i_fe = _crossing_time(pr, x_fe)


def _crossing_time(pr: Prepared, x_fe: float) -> tuple[float, int]:
    """First time after the fill start that the screw reaches x_fe (nan if never)."""
    x = pr.sig.x_s
    i = _first(x <= x_fe, max(pr.i_f0, 0))
    if i <= 0:
        return math.nan, -1
    t0, t1, x0, x1 = pr.sig.t[i - 1], pr.sig.t[i], x[i - 1], x[i]
    t = float(t0 + (t1 - t0) * (x0 - x_fe) / (x0 - x1)) if x0 != x1 else float(t1)
    return t, i


def _ln_r_packing(tau, ln_r_fe, ln_r_fz, t1, t2):
    from imm_ident.models.mold import r_no_packing

    return np.log(r_no_packing(tau, 0.0, math.exp(ln_r_fe), math.exp(ln_r_fz), t1, t2))


@dataclass
class _Window:
    x: np.ndarray
    tau: np.ndarray  # time since the (candidate) fill end, nan before
    y: np.ndarray
    w: np.ndarray
    pre: np.ndarray
    log: np.ndarray


def _end_window(preps: Sequence[Prepared], x_fe: float, pre_len: float, post_len: float, max_sd: float):
    xs, taus, ys, ws, pres, logs = [], [], [], [], [], []
    for k, pr in enumerate(preps):
        t_fe, _ = _crossing_time(pr, x_fe)
        if not math.isfinite(t_fe):  # this log never reached x_fe: all of it is filling
            t_fe = math.inf
        s = pr.sig
        ok = np.isfinite(pr.ln_r) & (pr.sd_ln_r < max_sd)
        pre = ok & (s.t < t_fe) & (s.x_s <= x_fe + pre_len) & (s.x_s > x_fe)
        post = ok & (s.t >= t_fe) & (s.t <= t_fe + post_len)
        m = pre | post
        xs.append(s.x_s[m])
        taus.append(np.where(pre[m], np.nan, s.t[m] - t_fe))
        ys.append(pr.ln_r[m])
        ws.append(1.0 / np.maximum(pr.sd_ln_r[m], 0.01))
        pres.append(pre[m])
        logs.append(np.full(int(m.sum()), k))
    return _Window(*(np.concatenate(a) for a in (xs, taus, ys, ws, pres, logs)))


def _changepoint_cost(win: _Window, x_fe: float, start: np.ndarray | None):
    """Weighted fit of quadratic ln r_x(x) before and (24) after x_fe; returns (cost, params)."""
    from scipy.optimize import least_squares

    u = (win.x - x_fe) * 1e3  # [mm]
    pre, post = win.pre, ~win.pre
    if pre.sum() < 4 or post.sum() < 6:
        return math.inf, start
    # linear start for the polynomial
    if start is None:
        A = np.vstack([np.ones(pre.sum()), u[pre], u[pre] ** 2]).T
        coef = np.linalg.lstsq(A * win.w[pre, None], win.y[pre] * win.w[pre], rcond=None)[0]
        start = np.array([coef[0], coef[1], coef[2], coef[0], math.log(0.05), math.log(0.2)])

    def resid(th):
        a, b, c2, lrfz, lt1, lt2 = th
        m = np.empty_like(win.y)
        m[pre] = a + b * u[pre] + c2 * u[pre] ** 2
        m[post] = _ln_r_packing(win.tau[post], a, lrfz, math.exp(lt1), math.exp(lt2))
        return (win.y - m) * win.w

    a0 = float(np.median(win.y[pre]))
    lo = [a0 - 5.0, -20.0, -20.0, a0 - 10.0, math.log(1e-3), math.log(5e-3)]  # b, c per mm
    hi = [a0 + 5.0, 20.0, 20.0, a0 + 10.0, math.log(1.0), math.log(5.0)]
    th0 = np.clip(start, np.array(lo) + 1e-9, np.array(hi) - 1e-9)
    sol = least_squares(resid, th0, bounds=(lo, hi), loss="soft_l1", f_scale=3.0, max_nfev=60)
    return float(np.sum(sol.fun**2)) / max(sol.fun.size - 6, 1), sol.x


def find_fill_end(preps: Sequence[Prepared], x_lo: float, x_hi: float, *, pre_len=1.0e-3, post_len=0.06, max_sd=0.2):
    """Fill end by the change point between r_no,x(x) and r_no,t(t), eq. (25) of [1].

    Scans candidate fill ends from x_hi down to x_lo (every 0.25 mm, refined to 0.05 mm
    around the best; `fit_packing` refines it further); at each, fits a quadratic ln r_no,x in position on the last
    `pre_len` [m] before it and (24) in time on the `post_len` [s] after it, all logs
    together. Returns (x_fe, stderr, cost profile).
    """
    profile_x: list[float] = []
    profile_c: list[float] = []

    def scan(cands):
        start = None
        best = (math.inf, math.nan)
        for xc in cands:
            win = _end_window(preps, xc, pre_len, post_len, max_sd)
            if win is None:
                continue
            cost, start = _changepoint_cost(win, xc, start)
            profile_x.append(float(xc))
            profile_c.append(cost)
            if cost < best[0]:
                best = (cost, float(xc))
        return best[1]

    x_best = scan(np.arange(x_hi, x_lo, -2.5e-4))
    if not math.isfinite(x_best):
        return math.nan, math.nan, (np.array(profile_x), np.array(profile_c))
    x_fe = scan(np.arange(x_best + 2.5e-4, x_best - 2.5e-4 - 1e-12, -5e-5))
    # error bar: where the reduced cost rises by 1/N_eff over its minimum
    win = _end_window(preps, x_fe, pre_len, post_len, max_sd)
    npts = win.y.size if win is not None else 1
    allc = np.array(profile_x)
    allk = np.array(profile_c)
    okc = np.isfinite(allk)
    near = allc[okc][allk[okc] <= allk[okc].min() * (1.0 + 1.0 / max(npts, 1))]
    sd = float(max(np.ptp(near) / 2.0, 1e-5)) if near.size else math.nan
    return x_fe, sd, (allc, allk)


def profile_fill_end(preps: Sequence[Prepared], c: ProcessConstants, x_f0: float, centres: Sequence[float], *, tol: float, span: tuple[float, float], half: float = 2.4e-4, step: float = 6e-5):
    """Fill end by the profile of the packing fit's chi-square over `span` (lo, hi) [m].

    With the fill end held at each candidate (every `step` [m] over the span, then down
    to 0.01 mm around the best; the best within `half` of each of the `centres`, the
    change points, is among those compared), r_no,x is rebuilt from the samples above it and
    (24) with r_no,t(t_fe) free is fitted on 0.4 s of packing from the candidate on; the
    reduced chi-square against the candidate is smooth with one sharp minimum (the
    position of the mold's sudden change from r_no,x(x) to r_no,t(t)); a parabola through
    the best three gives the fill end and its error. Returns (x_fe, stderr) or (nan, nan).
    """
    seen: dict[float, float] = {}
    npts: dict[float, int] = {}
    nlogs: dict[float, int] = {}
    state: dict[str, Any] = {"start": None}

    def cost(xc: float) -> float:
        key = round(xc, 7)
        if key in seen:
            return seen[key]
        _set_fill_end(preps, xc)
        try:
            curve, _ = build_curve(preps, xc, x_f0, tol=tol, x_max=xc + 3e-3)
        except FitFailed:
            seen[key] = math.inf
            return math.inf
        st = [state["start"]] if state["start"] is not None else None
        pk = fit_packing(preps, curve, c, xc, starts=st, max_nfev=60, max_len=0.4)
        val = pk["chisqr"] / max(pk["n"], 1) if pk["ok"] else math.inf
        npts[key] = int(pk["n"])
        nlogs[key] = int(pk["n_logs"])
        if pk["ok"] and math.isfinite(val):
            state["start"] = pk["start"]
        seen[key] = val
        return val

    x_lo_all = min(float(np.min(pr.sig.x_s[pr.sig.valid])) for pr in preps) + 5e-5
    grid = sorted(round(float(x), 7) for x in np.arange(span[1], span[0], -step) if x > x_lo_all)
    for x in grid:
        cost(x)
    region = [-math.inf, math.inf]

    def valid() -> dict[float, float]:
        # candidates are compared on the same logs: those every log's window reaches
        full = max(nlogs.values(), default=0)
        return {k: v for k, v in seen.items() if nlogs.get(k, 0) == full and region[0] <= k <= region[1]}

    # the best candidate near each centre; windows far apart are not compared by their
    # reduced chi-square (a window deep in packing has no flow left to miss) but on the
    # same samples, from above the highest of them
    ok = valid()
    winners = []
    for xc in centres:
        near = {k: v for k, v in ok.items() if math.isfinite(xc) and abs(k - xc) <= half + 1e-9 and math.isfinite(v)}
        if near:
            winners.append(min(near, key=near.get))
    # the local minima of the profile over the whole range, the three lowest
    ks = sorted(k for k, v in ok.items() if math.isfinite(v))
    loc = [k for i, k in enumerate(ks) if (i == 0 or ok[ks[i - 1]] > ok[k]) and (i == len(ks) - 1 or ok[ks[i + 1]] > ok[k])]
    # nearby minima are told apart by their reduced chi-square (their windows are
    # almost the same), distant ones on common samples below
    loc = sorted(loc, key=ok.get)
    if loc:
        winners += [loc[0]] + [k for k in loc[1:] if abs(k - loc[0]) > 3e-4][:2]
    winners = sorted(set(winners))
    if len(winners) > 1 and winners[-1] - winners[0] > 2 * step:
        x_top = winners[-1] + 2e-4
        chi = {}
        for xw in winners:
            _set_fill_end(preps, xw)
            try:
                curve, _ = build_curve(preps, xw, x_f0, tol=tol, x_max=x_top + 3e-3)
            except FitFailed:
                continue
            pk = fit_packing(preps, curve, c, xw, x_top=x_top, max_nfev=80, max_len=0.4)
            if pk["ok"]:
                chi[xw] = pk["chisqr"]
        if chi:
            xb = min(chi, key=chi.get)
            region[:] = [xb - half, xb + half]
    elif winners:
        region[:] = [winners[0] - half, winners[0] + half]

    for width in (4e-5, 2e-5, 1e-5):
        ok = valid()
        if not ok:
            break
        best = min(ok, key=ok.get)
        for x in best + np.array([-width, width]):
            if x > x_lo_all:
                cost(float(x))
    ok = valid()
    if not ok:
        return math.nan, math.nan
    xs = np.array(sorted(ok))
    ys = np.array([ok[k] for k in xs])
    if not np.isfinite(ys).any():
        return math.nan, math.nan
    i = int(np.nanargmin(np.where(np.isfinite(ys), ys, np.nan)))
    if 0 < i < xs.size - 1 and all(np.isfinite(ys[i - 1 : i + 2])):
        a2, a1, a0 = np.polyfit(xs[i - 1 : i + 2] - xs[i], ys[i - 1 : i + 2], 2)
        if a2 > 0:
            h = float(min(xs[i] - xs[i - 1], xs[i + 1] - xs[i]))
            dx = float(np.clip(-a1 / (2 * a2), -h, h))
            # chi-square N * (reduced): a rise by the reduced chi-square at the minimum is
            # one sigma (the residuals' scale taken from the data)
            n_pts = max(npts.get(round(float(xs[i]), 7), 1), 1)
            sd = float(math.sqrt(max(ys[i], 1.0) / (a2 * n_pts)))
            return float(xs[i] + dx), max(sd, 1e-6)
    return float(xs[i]), math.nan


# --------------------------------------------------------------------------------------
# r_no,x curve
# --------------------------------------------------------------------------------------


def _weighted_median(y: np.ndarray, w: np.ndarray) -> float:
    order = np.argsort(y)
    cw = np.cumsum(w[order])
    return float(y[order][np.searchsorted(cw, 0.5 * cw[-1])])


def position_bins(x, y, sd, *, min_count: int, min_width: float, max_width: float = 5e-4, target_sd: float = 0.01):
    """Consecutive samples (sorted by x) grouped into bins: each closes when it holds at
    least `min_count` samples over `min_width` [m] and enough of them for a standard error
    of about `target_sd` (in ln r), or when it is `max_width` [m] wide. Returns the bin
    centre x, the inverse-variance weighted median of y, its standard error and the count.
    """
    order = np.argsort(x)
    x, y, sd = x[order], y[order], sd[order]
    w = 1.0 / np.maximum(sd, 1e-3) ** 2
    cw = np.concatenate([[0.0], np.cumsum(w)])
    need = 1.0 / target_sd**2
    cx, cy, cs, cn = [], [], [], []
    i = 0
    n = x.size
    while i < n:
        j = i + min_count
        while j < n and (x[j - 1] - x[i] < min_width or cw[j] - cw[i] < need) and x[j - 1] - x[i] < max_width:
            j += 1
        j = min(j, n)
        if n - j < min_count:  # fold a short tail into the last bin
            j = n
        xb, yb, wb = x[i:j], y[i:j], w[i:j]
        med = _weighted_median(yb, wb)
        # standard error: the propagated noise, or the scatter when that is larger
        prop = 1.0 / math.sqrt(float(np.sum(wb)))
        mad = 1.4826 * float(np.median(np.abs(yb - med)))
        scatter = 1.2533 * mad / math.sqrt(yb.size) if yb.size >= 5 else 0.0
        cx.append(float(np.average(xb, weights=wb)))
        cy.append(med)
        cs.append(max(1.2533 * prop, scatter))
        cn.append(yb.size)
        i = j
    return np.array(cx), np.array(cy), np.array(cs), np.array(cn)


def select_knots(bx, by, bs, *, tol: float, max_knots: int = 40) -> np.ndarray:
    """Indices of bins to use as pchip knots: greedy insertion where the curve misses.

    Starts with the two end bins; adds the bin of the largest miss |y - pchip| measured
    in units of max(tol, 2.5 stderr) while that exceeds 1.
    """
    from scipy.interpolate import PchipInterpolator

    if bx.size <= 3:
        return np.arange(bx.size)
    knots = [0, bx.size - 1]
    scale = np.maximum(tol, 2.5 * bs)
    while len(knots) < max_knots:
        k = np.array(sorted(knots))
        f = PchipInterpolator(bx[k], by[k]) if k.size > 2 else (lambda z, k=k: np.interp(z, bx[k], by[k]))
        miss = np.abs(by - f(bx)) / scale
        miss[k] = 0.0
        i = int(np.argmax(miss))
        if miss[i] <= 1.0:
            break
        knots.append(i)
    return np.array(sorted(knots))


def build_curve(preps: Sequence[Prepared], x_fe: float, x_f0: float, *, tol: float, x_max: float | None = None):
    """r_no,x(x) between fill end and fill start from all logs: bins, knots, pchip.

    Returns the profile-shaped curve mapping (x, y, interpolation) and the working data
    (knots in ln r with stderr, bins, samples). `x_max` [m] builds only the part below it
    (the fill-end scan needs no more).
    """
    if x_max is not None:
        x_f0 = min(x_f0, x_max)
    xs, ys, ss = [], [], []
    for pr in preps:
        s = pr.sig
        m = np.isfinite(pr.ln_r) & (s.t < pr.t_fe) & (s.x_s > x_fe) & (s.x_s <= x_f0) & (pr.sd_ln_r < 0.3)
        xs.append(s.x_s[m])
        ys.append(pr.ln_r[m])
        ss.append(pr.sd_ln_r[m])
    xa, ya, sa = (np.concatenate(a) for a in (xs, ys, ss))
    if xa.size < 10:
        raise FitFailed(f"only {xa.size} usable samples on the filling stroke {x_fe * 1e3:.2f}..{x_f0 * 1e3:.2f} mm")
    bx, by, bs, _ = position_bins(xa, ya, sa, min_count=3, min_width=5e-5)
    kn = select_knots(bx, by, bs, tol=tol)
    # end knots at the fill end and the fill start, extended linearly in ln r
    kx, ky, ks = _extend_ends(bx[kn], by[kn], bs[kn], bx, by, bs, x_fe, x_f0)
    curve = {"x": [float(v) for v in kx], "y": [float(v) for v in np.exp(ky)], "interpolation": "pchip"}
    return curve, {"knots": (kx, ky, ks), "bins": (bx, by, bs), "samples": (xa, ya)}


# --------------------------------------------------------------------------------------
# the fitter
# --------------------------------------------------------------------------------------


class FillingFitter:
    """Mold model of (23)-(25): fill start and end, r_no,x(x), r_fz, t_fz1, t_fz2.

    Parameters
    ----------
    polymer : polymer id; default from the logs' metadata (or the mold's section)
    mold : mold id; default from the logs' metadata
    mold_volume : V_mo [m^3]; when given, x_s,fe = x_s,f0 - V_mo / A_ac (Sec. 3.3.2)
    pressure_limit : gauge melt pressure [Pa] of Remark 4; when given (or when the mold's
        section has `pressure_limit`), x_s,fe is where p_ac first exceeds it
    window : smoothing window [s] of the derivatives
    tol : relative accuracy [1] the r_no,x knots are chosen for
    """

    subsystem = "filling"
    experiments = ("injection",)

    def __init__(
        self,
        polymer: str | None = None,
        mold: str | None = None,
        mold_volume: float | None = None,
        pressure_limit: float | None = None,
        window: float = 0.008,
        tol: float = 0.01,
    ) -> None:
        self.polymer = polymer
        self.mold = mold
        self.mold_volume = mold_volume
        self.pressure_limit = pressure_limit
        self.window = window
        self.tol = tol

    # ----------------------------------------------------------------------------------
    def _ids(self, logs: Sequence[Any], profile: dict[str, Any]) -> tuple[str, str]:
        for lg in logs:
            lg.require_experiment(*self.experiments)
        molds = {lg.mold for lg in logs}
        mold = self.mold
        if mold is None:
            if None in molds:
                bad = next(lg for lg in logs if lg.mold is None)
                raise LogError("injection log has no 'mold' metadata (give --mold)", path=bad.path)
            if len(molds) > 1:
                raise BadInput(f"logs are of different molds ({', '.join(sorted(molds))}); fit filling takes one mold at a time")
            mold = molds.pop()
        polymer = self.polymer
        if polymer is None:
            pols = {lg.polymer for lg in logs} - {None}
            if len(pols) > 1:
                raise BadInput(f"logs are of different polymers ({', '.join(sorted(pols))})")
            polymer = pols.pop() if pols else profile.get("molds", {}).get(mold, {}).get("polymer")
            if polymer is None:
                raise LogError("injection log has no 'polymer' metadata (give --polymer)", path=logs[0].path)
        return mold, polymer

    def fit(self, logs: Sequence[Any], profile: dict[str, Any]) -> FitResult:
        from imm_ident.models.curves import evaluate_curve
        from imm_ident.models.mold import fill_end_position

        if not logs:
            raise BadInput("fit filling needs at least one injection log")
        mold, polymer = self._ids(logs, profile)
        force_balance = any("melt_pressure" not in lg for lg in logs)
        c = process_constants(profile, polymer, force_balance=force_balance, need_flow_index=True, needed_by="filling")
        warnings = list(c.warnings)
        preps = [prepare(lg, c, window=self.window) for lg in logs]
        uses = list(c.uses) + sorted({ch for pr in preps for ch in pr.sig.channels})
        # the packing fit's pressure: the force balance (1) where the profile allows it
        c_fb = c if force_balance else None
        if c_fb is None and any("cylinder_pressure" in lg for lg in logs):
            try:
                c_fb = process_constants(profile, polymer, force_balance=True, need_flow_index=True, needed_by="filling")
            except ProfileError:
                warnings.append("packing fit on the melt sensor alone: the profile has no friction for the force balance (1) (run `imm-ident fit friction`), so r_fz, t_fz1, t_fz2 are poorly determined")
        for lg, pr in zip(logs, preps):
            w = packing_pressure(lg, pr, c_fb, window=self.window) if not force_balance else None
            if w:
                warnings.append(w)
        if any(pr.pack_source.startswith("force balance (1) and") for pr in preps):
            uses += [u for u in c_fb.uses if u not in uses] + ["cylinder_pressure"]
        for lg, pr in zip(logs, preps):
            if abs(pr.offset) > max(3.0 * pr.sig.sigma_p, 1e5):
                warnings.append(f"{lg.name}: melt pressure {pr.offset / 1e5:+.2f} bar before the melt contact taken as a sensor offset and removed")
        x_f0s = np.array([pr.x_f0 for pr in preps])
        x_f0 = float(np.median(x_f0s))
        sd_f0 = float(np.std(x_f0s, ddof=1) / math.sqrt(len(preps))) if len(preps) > 1 else preps[0].x_f0_sd
        if len(preps) > 1 and np.ptp(x_f0s) > 1e-3:
            warnings.append(f"fill start differs by {np.ptp(x_f0s) * 1e3:.2f} mm between the logs (different shot sizes?)")
        # ---- fill end -------------------------------------------------------------------
        mold_sec = profile.get("molds", {}).get(mold, {})
        p_limit = self.pressure_limit
        if p_limit is None and isinstance(mold_sec.get("pressure_limit"), dict):
            p_limit = float(mold_sec["pressure_limit"]["value"])
        lows = [float(np.min(pr.sig.x_s[pr.sig.valid])) for pr in preps]
        # every log passes the fill end: it lies above the lowest point of each of them
        x_min, x_reach = min(lows), max(lows)
        method_fe = ""
        profiled = False  # the fill end from the packing fit's chi-square profile
        sd_fe: float | None
        note_fe = None
        if self.mold_volume is not None:
            x_fe = float(fill_end_position(x_f0, self.mold_volume, c.A_ac))
            sd_fe = sd_f0
            method_fe = "mold volume"
            if x_fe < x_min:
                raise FitFailed(f"fill end by the mold volume, {x_fe * 1e3:.2f} mm, is beyond the smallest screw position reached, {x_min * 1e3:.2f} mm")
        elif p_limit is not None:
            xs = []
            for lg, pr in zip(logs, preps):
                i = _first(pr.sig.p_ac > p_limit, max(pr.i_f0, 0))
                if i <= 0:
                    raise FitFailed(f"{lg.name}: melt pressure never exceeds the pressure limit {p_limit / 1e5:.1f} bar (Remark 4)")
                xs.append(float(np.interp(p_limit, pr.sig.p_ac[i - 1 : i + 1], pr.sig.x_s[i - 1 : i + 1])))
            x_fe = float(np.mean(xs))
            sd_fe = float(np.std(xs, ddof=1) / math.sqrt(len(xs))) if len(xs) > 1 else None
            note_fe = None if sd_fe is not None else "one log: no spread to estimate from"
            method_fe = "pressure limit (Remark 4)"
        else:
            x_fe, sd_fe, _ = find_fill_end(preps, x_reach + 5e-5, min(x_f0 - 2e-3, x_reach + 4e-3))
            method_fe = "change point r_no,x(x) -> r_no,t(t)"
            if not math.isfinite(x_fe):
                raise FitFailed("fill end not found: too few usable samples after the filling stroke (is there a packing phase in the logs?)")
            # the packing fit's chi-square profile over the fill end decides, around the
            # change point and around the best of the coarse scan of candidates (the one or
            # the other can be off by more than 0.2 mm)
            span = (x_reach + 5e-5, min(x_f0 - 2e-3, max(x_fe, x_reach) + 1.2e-3))
            x_p, sd_p = profile_fill_end(preps, c, x_f0, [x_fe], tol=self.tol, span=span, step=8e-5, half=1.2e-4)
            if math.isfinite(x_p):
                x_fe = x_p
                sd_fe = sd_p if math.isfinite(sd_p) else None
                note_fe = None if sd_fe is not None else "minimum of the chi-square profile at a grid point"
                method_fe = "the packing fit's chi-square profile over the fill end (around the change point r_no,x(x) -> r_no,t(t) and the coarse scan)"
                profiled = True
        _set_fill_end(preps, x_fe)
        # ---- r_no,x curve, then (24) with r_no,t(t_fe) = r_no,x(x_s,fe) from the packing ------
        curve_dict, cdata = build_curve(preps, x_fe, x_f0, tol=self.tol)
        if profiled:
            # the packing parameters move by tens of percent with the fill end a few um
            # away (a few ms of t_fe at the creeping end of a slow filling): the fill end
            # is freed within 20 um, from three starts 10 um apart, the best chi-square kept
            pack = None
            for dx in (-1e-5, 0.0, 1e-5):
                pk = fit_packing(preps, curve_dict, c, x_fe + dx, free_fill_end=True, span=2e-5, compliance_terms=2, judge_fit=True)
                if pk["ok"] and (pack is None or pk["chisqr"] < pack["chisqr"]):
                    pack = pk
            if pack is None:
                pack = pk
            elif pack.get("x_fe_at_edge"):
                # the freed fill end ran to the edge of its 20 um: the chi-square profile's
                # minimum stands, and the packing parameters are fitted from it
                pack = fit_packing(preps, curve_dict, c, x_fe, compliance_terms=2, judge_fit=True)
            if sd_fe is not None and "inflate" in pack:
                sd_fe *= math.sqrt(pack["inflate"])  # the profile's chi-square, from correlated residuals too
            if pack["ok"] and pack.get("x_fe") is not None:
                x_fe = pack["x_fe"]
                if pack.get("x_fe_stderr") is not None:
                    sd_fe = math.hypot(pack["x_fe_stderr"], sd_fe) if sd_fe is not None else pack["x_fe_stderr"]
                _set_fill_end(preps, x_fe)
                curve_dict, cdata = build_curve(preps, x_fe, x_f0, tol=self.tol)
        else:
            pack = fit_packing(preps, curve_dict, c, x_fe, compliance_terms=2, judge_fit=True)
        if pack["ok"] and abs(curve_dict["x"][0] - x_fe) < 1e-9 and "values" in pack:
            # the end knot of r_no,x is the resistance the packing phase starts from (25)
            kx, ky, ks = cdata["knots"]
            ky = ky.copy()
            ks = ks.copy()
            ky[0] = math.log(pack["values"]["r_fe"])
            if pack.get("d_ln_r_fe_stderr") is not None:
                ks[0] = pack["d_ln_r_fe_stderr"]
            curve_dict = {**curve_dict, "y": [float(v) for v in np.exp(ky)]}
            cdata = {**cdata, "knots": (kx, ky, ks)}
        warnings.extend(pack["warnings"])
        kx, ky, ks = cdata["knots"]
        bx, by, bs = cdata["bins"]
        xa, ya = cdata["samples"]
        curve = CurveEstimate(
            x=tuple(kx),
            y=tuple(np.exp(ky)),
            x_unit="m",
            y_unit=R_UNIT,
            y_stderr=tuple(np.exp(ky) * ks),
            interpolation="pchip",
        )
        # ---- metrics ------------------------------------------------------------------------
        ln_model = np.log(evaluate_curve(curve_dict, xa))
        res = ya - ln_model
        ss_tot = float(np.sum((ya - ya.mean()) ** 2))
        metrics = {
            "rmse": float(np.sqrt(np.mean(res**2))),
            "nrmse": float(np.sqrt(np.mean(res**2)) / max(np.ptp(ya), 1e-12)),
            "r2": float(1.0 - np.sum(res**2) / ss_tot) if ss_tot > 0 else float("nan"),
            "n_samples": int(xa.size + pack["n"]),
            "n_knots": int(kx.size),
            "packing_rmse_x": pack["rmse"],
        }
        params = {
            "fill_start": Estimate(x_f0, "m", sd_f0 if sd_f0 is not None and math.isfinite(sd_f0) else None,
                                   None if sd_f0 is not None and math.isfinite(sd_f0) else "one early-rise sample only"),
            "fill_end": Estimate(x_fe, "m", sd_fe if sd_fe is not None and math.isfinite(sd_fe) else None, note_fe if note_fe else (None if sd_fe is not None and math.isfinite(sd_fe) else "no error bar from the change-point scan")),
            **pack["params"],
        }
        if p_limit is not None and self.mold_volume is None:
            params["pressure_limit"] = Estimate(float(p_limit), "Pa", None, "given (Remark 4)")
        segments = []
        for lg, pr in zip(logs, preps):
            s = pr.sig
            segments.append(Segment(lg.name, pr.t_f0, pr.t_fe, "filling"))
            segments.append(Segment(lg.name, pr.t_fe, min(pr.t_fe + pack["post_len"], float(s.t[-1])), "packing"))
        method = (
            f"p_ac from {', '.join(sorted({pr.sig.source for pr in preps}))}; q_no from (21); r_no from (23); "
            f"fill end by {method_fe}; r_no,x pchip on {kx.size} adaptive knots; "
            f"(24) by lmfit on the packing positions (21) with p_ac from {', '.join(sorted({pr.pack_source for pr in preps}))}, "
            f"the melt's compressibility corrected by {100 * pack.get('k_comp', 0.0):+.2f} % (and {100 * pack.get('k_comp1', 0.0):+.2f} % per 50 MPa)"
        )
        ok = bool(pack["ok"])
        plot_data = {
            "preps": preps,
            "logs": [lg.name for lg in logs],
            "curve": curve_dict,
            "bins": (bx, by, bs),
            "x_fe": x_fe,
            "x_f0": x_f0,
            "pack": pack,
            "n": c.n,
        }
        checks = [better_than_constant(ya, ln_model, what="ln r_no over the filling stroke"), unbiased(res, what="ln r_no over the filling stroke"),
                  *pack.get("checks", [])]
        result = judge(FitResult(
            subsystem="filling",
            section=("molds", mold),
            params=params,
            curves={"r_no_x": curve},
            extra={"polymer": polymer},
            method=method,
            metrics=metrics,
            correlations=pack["correlations"],
            warnings=tuple(warnings),
            segments=tuple(segments),
            uses=tuple(dict.fromkeys(uses)),
            ok=ok,
            plot_data=plot_data,
        ), checks)
        used = tuple(dict.fromkeys((*c.defaults, *(c_fb.defaults if c_fb is not None else ()))))
        return upstream.marginalise(result, used, lambda prof: self.fit(logs, prof), profile)

    # ----------------------------------------------------------------------------------
    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        """filling.png: r_no,x with bins, knots and residuals; the packing fit; p_ac(t)."""
        from imm_ident.plotting import pyplot, save

        plt = pyplot()

        from imm_ident.models.curves import evaluate_curve

        d = result.plot_data
        if d is None:
            return []
        fig, axes = plt.subplots(4, 1, figsize=(8, 13), height_ratios=[2.2, 1, 1.8, 1.8])
        bx, by, bs = d["bins"]
        curve = d["curve"]
        ax = axes[0]
        for k, pr in enumerate(d["preps"]):
            s = pr.sig
            m = np.isfinite(pr.ln_r) & (s.t < pr.t_fe)
            ax.semilogy(s.x_s[m] * 1e3, np.exp(pr.ln_r[m]), ".", ms=1.5, color=f"C{k}", alpha=0.5, label=f"{d['logs'][k]}: (23) pointwise")
        ax.errorbar(bx * 1e3, np.exp(by), yerr=np.exp(by) * bs, fmt="o", ms=2.5, color="0.3", lw=0.8, label="position bins (median)")
        xg = np.linspace(d["x_fe"], d["x_f0"], 600)
        ax.semilogy(xg * 1e3, evaluate_curve(curve, xg), "k", lw=1.5, label="r_no,x fitted (pchip)")
        ax.semilogy(np.array(curve["x"]) * 1e3, curve["y"], "s", ms=4, mfc="none", color="k", label="knots")
        for x, lab in ((d["x_fe"], "fill end"), (d["x_f0"], "fill start")):
            ax.axvline(x * 1e3, color="C3", lw=0.8, ls="--")
            ax.text(x * 1e3, ax.get_ylim()[1], lab, fontsize=7, color="C3", va="top")
        ax.set_xlabel("screw position x_s [mm]")
        ax.set_ylabel("r_no [Pa s^n m^-n]")
        ax.invert_xaxis()
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3, which="both")
        ax = axes[1]
        ax.plot(bx * 1e3, by - np.log(evaluate_curve(curve, bx)), "o", ms=2.5, color="0.3")
        ax.axhline(0, color="k", lw=0.8)
        ax.set_xlabel("screw position x_s [mm]")
        ax.set_ylabel("ln r residual")
        ax.invert_xaxis()
        ax.grid(alpha=0.3)
        ax = axes[2]
        pack = d["pack"]
        for k, (dat, mod) in enumerate(zip(pack.get("data", []), pack.get("model", []))):
            t, x = dat[0], dat[1]
            ax.plot(t - t[0], x * 1e3, ".", ms=1.5, color=f"C{k}", label="x_s measured" if k == 0 else None)
            ax.plot(t - t[0], mod * 1e3, "k", lw=1, label="(21), (23), (24) fitted" if k == 0 else None)
        vals = pack.get("values", {})
        if vals:
            ax.set_title("packing: r_fz={r_fz:.3g}, t_fz1={t_fz1:.3g} s, t_fz2={t_fz2:.3g} s".format(**vals), fontsize=9)
        ax.set_xlabel("time from the packing window start [s]")
        ax.set_ylabel("x_s [mm]")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        ax = axes[3]
        for k, pr in enumerate(d["preps"]):
            s = pr.sig
            ax.plot(s.t, s.p_ac / 1e5, lw=0.8, color=f"C{k}", label=f"{d['logs'][k]} ({s.source})")
        for seg in result.segments:
            ax.axvspan(seg.t_start, seg.t_end, color="C2" if seg.label == "filling" else "C1", alpha=0.08)
        ax.set_xlabel("time [s]  (shaded: filling, packing segments)")
        ax.set_ylabel("p_ac [bar]")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        return [save(fig, outdir, "filling")]


def _extend_ends(kx, ky, ks, bx, by, bs, x_fe, x_f0, span=1.0e-3):
    """Put knots at the fill end and the fill start: ln r extended by a weighted line
    through the bins within `span` [m] of that end (held when there are fewer than 3)."""

    def line_at(sel, x_at):
        if sel.sum() < 3:
            return None
        w = 1.0 / np.maximum(bs[sel], 1e-3) ** 2
        A = np.vstack([np.ones(sel.sum()), bx[sel] - x_at]).T
        coef, *_ = np.linalg.lstsq(A * np.sqrt(w)[:, None], by[sel] * np.sqrt(w), rcond=None)
        return float(coef[0])

    kx, ky, ks = list(kx), list(ky), list(ks)
    if kx[0] > x_fe + 1e-9:
        if len(kx) >= 2 and kx[0] - x_fe < 0.25 * span:
            # a short way to the fill end, where the curve is steepest: the end secant
            y0 = ky[0] + (ky[1] - ky[0]) / (kx[1] - kx[0]) * (x_fe - kx[0])
        else:
            y0 = line_at(bx <= bx[0] + span, x_fe)
        kx.insert(0, x_fe)
        ky.insert(0, ky[0] if y0 is None else y0)
        ks.insert(0, ks[0] * 1.5)
    if kx[-1] < x_f0 - 1e-9:
        # held: next to the contact the bins are few and the transient biases them
        kx.append(x_f0)
        ky.append(ky[-1])
        ks.append(ks[-1] * 1.5)
    return np.array(kx), np.array(ky), np.array(ks)


def _cumtrapz(y: np.ndarray, dt: np.ndarray) -> np.ndarray:
    """Cumulative trapezoidal integral of y over the time steps dt (np.diff(t)), from 0."""
    out = np.empty_like(y)
    out[0] = 0.0
    np.cumsum(0.5 * (y[1:] + y[:-1]) * dt, out=out[1:])
    return out


def at_edge(value: float, lo: float, hi: float, *, log: bool, share: float = 0.01) -> bool:
    """Whether a value lies within `share` of its range [lo, hi] from either end.

    With `log` on a log scale (the packing time constants span three decades: 1 % of
    1 ms..1 s is 7 % above 1 ms), else linearly (ln r_fz is a log already). A bounded least-squares
    solver stops strictly inside its bounds, so "at a bound" to the last digit misses
    the solutions that ran into one.
    """
    if log:
        value, lo, hi = math.log(max(value, 1e-300)), math.log(lo), math.log(hi)
    return min(value - lo, hi - value) < share * (hi - lo)


def fit_packing(
    preps: Sequence[Prepared],
    curve: dict,
    c: ProcessConstants,
    x_fe0: float,
    *,
    free_fill_end: bool = False,
    span: float = 1.5e-4,
    max_len: float = 0.8,
    x_top: float | None = None,
    starts: Sequence[tuple[float, float, float]] | None = None,
    max_nfev: int = 200,
    compliance_terms: int = 1,
    hold: dict[str, float] | None = None,
    judge_fit: bool = False,
) -> dict[str, Any]:
    """r_fz, t_fz1, t_fz2 of (24) by lmfit on the screw position after the fill end.

    In packing the flow into the mold is small and a differentiated position would be
    mostly noise, so the fit is on the position itself (output error): from the fill
    end on, x_s(t) = x_s,fe - int (q_no / A_ac + dp_ac/dt / K) dt, which is (21) solved for
    v_s and integrated, with q_no = A_no ((p_ac - p0) / r_no,t)^(1/n) from (23), (24), the
    measured melt pressure, and r_no,t(t_fe) = r_no,x(x_s,fe) (continuity of (25)).
    All logs together, several starts for the two time constants.

    The position moves little in packing (a few tenths of a mm), so the fit is sensitive
    to where it starts: with `free_fill_end` the fill end x_s,fe is a parameter too,
    within `span` [m] of `x_fe0` (t_fe of each log follows from its smoothed position,
    so that it moves continuously with x_s,fe), and the samples before each log's t_fe
    are modelled with r_no,x(x_s), its end scaled as r_no,t(t_fe) is.

    The compression term int dp / K uses the polymer's beta(p) from the profile. A
    sub-percent error of it (the bulk-modulus fit's, at the ends of its pressure range)
    moves the packing positions by microns, as much as the whole flow into the mold
    after the first 0.1 s; `compliance_terms` 1 fits a relative correction k0 of 1/beta,
    2 also one linear in pressure, k1 (p - 80 MPa) / 50 MPa. `hold` holds parameters
    (`ln_r_fz`, `t_fz1`, `t_fz2`, ...) at given values (for chi-square comparisons).
    `judge_fit` runs the fit's checks (`out["checks"]`): for the final fit only, not for
    the many of the fill end's chi-square profile.

    `x_top` [m] fixes where each log's window starts (the first sample at or below it;
    default: the top of the fill-end range), so that fits with different fill ends are
    compared on the same samples; `starts` gives (ln r_fz, t_fz1, t_fz2) start values.
    """
    import lmfit

    from imm_ident.models.mold import mold_flow, r_no_packing

    from imm_ident.models.curves import curve_knots, evaluate_knots

    knots = curve_knots(curve)  # the same curve many times: knot slopes once
    at_fill_end: dict[float, float] = {}  # r_no,x at the fill ends tried: the optimiser repeats them

    def r_at(x_fe: float) -> float:
        r = at_fill_end.get(x_fe)
        if r is None:
            r = at_fill_end[x_fe] = float(evaluate_knots(knots, x_fe))
        return r

    lo_fe = x_fe0 - (span if free_fill_end else 0.0)
    hi_fe = x_fe0 + (span if free_fill_end else 0.0)
    data = []
    for pr in preps:
        s = pr.sig
        i0 = _first(s.x_s <= (hi_fe if x_top is None else x_top), max(pr.i_f0, 0))
        if i0 <= 0:
            continue
        i0 = max(i0 - 1, 1)
        p_fe = float(s.p_ac[i0])
        m = np.zeros(s.t.size, dtype=bool)
        m[i0:] = True
        # packing lasts while the pressure is held; stop where it is released, and after
        # `max_len` [s], when the gate has long frozen (Fig. 6b of [1]: after ~0.3 s)
        drop = _first(s.p_ac < 0.1 * p_fe, i0)
        if drop > 0:
            m[drop:] = False
        m &= s.t <= s.t[i0] + max_len
        m &= s.valid
        idx = np.flatnonzero(m)
        gaps = np.flatnonzero(np.diff(idx) != 1)
        if gaps.size:  # the first contiguous stretch only
            idx = idx[: gaps[0] + 1]
        if idx.size < 8:
            continue
        t = s.t[idx]
        # the encoder's position and the pressure unsmoothed: a smoothing filter on x_s
        # and another on p_ac leave residuals of about 1 um at every pressure step, which
        # is the size of the whole effect of (24) after the first 0.1 s
        x = pr.x_raw[idx] if pr.x_raw is not None else s.x_s[idx]
        pg = pr.p_pack[idx] if pr.p_pack is not None else s.p_raw[idx]
        # compression of (21), int dp/K: summed over the pressure increments, so that the
        # pressure noise stays a pointwise (white) error and does not accumulate
        beta = bulk_modulus(pg, c)
        compliance = (c.x_s0 + x + c.r_s * (pg + c.p0 + beta)) / beta
        step = 0.5 * (compliance[1:] + compliance[:-1]) * np.diff(pg)
        x_comp = np.concatenate([[0.0], np.cumsum(step)])
        sigma_p = pr.sigma_pack if math.isfinite(pr.sigma_pack) else s.sigma_p
        # position noise: the pressure noise through the compliance, and the encoder count
        sig_k = math.hypot(float(np.median(compliance)) * sigma_p, pr.x_quantum / math.sqrt(12.0))
        uu = (0.5 * (pg[1:] + pg[:-1]) - 8e7) / 5e7
        x_comp1 = np.concatenate([[0.0], np.cumsum(step * uu)])
        # the crossing of the fill end on the smoothed position: t_fe continuous in x_fe
        data.append((t, x, pg, x_comp, max(sig_k, 1e-8), x_comp1, s.x_s[idx], np.diff(t)))
    n_pts = sum(d[0].size for d in data)
    out: dict[str, Any] = {"warnings": [], "correlations": {}, "n": int(n_pts), "n_logs": len(data), "rmse": float("nan"), "ok": True, "data": data}
    names = ("r_fz", "t_fz1", "t_fz2")
    if n_pts < 10:
        out["ok"] = False
        out["warnings"].append(f"packing phase: only {n_pts} usable samples after the fill end; r_fz, t_fz1, t_fz2 not determined")
        out["params"] = {}
        out["post_len"] = 0.0
        return out

    r_fill = [evaluate_knots(knots, d[1]) for d in data]  # r_no,x at the measured positions

    def model(v, d, r_x):
        """Modelled position on the samples of `d`: (21) integrated with (23), r_no,x(x_s)
        before the log's fill end and (24) after it (25); also returns t_fe (nan: never)."""
        t, _, pg, x_comp, _, _, x, dt = d
        x_fe = v["x_fe"]
        k = _first(x <= x_fe, 0)
        # within the few um above the fill end the curve is its end knot, which r_fe replaces
        r = r_x * math.exp(v["d_ln_r_fe"])
        t_fe = math.nan
        if k == 0:  # the window starts at the fill end
            t_fe = float(t[0])
        elif k > 0:
            t_fe = float(t[k - 1] + (t[k] - t[k - 1]) * (x[k - 1] - x_fe) / (x[k - 1] - x[k])) if x[k - 1] != x[k] else float(t[k])
        if k >= 0:
            r_fe = r_at(x_fe) * math.exp(v["d_ln_r_fe"])
            r[k:] = r_no_packing(t[k:], t_fe, r_fe, math.exp(v["ln_r_fz"]), v["t_fz1"], v["t_fz2"])
        q = mold_flow(pg + c.p0, c.p0, r, c.n, c.A_no)
        return x[0] - (1.0 + v["k_comp"]) * x_comp - v["k_comp1"] * d[5] - _cumtrapz(q, dt) / c.A_ac, t_fe

    def one_resid(v, d, rx):
        r = d[1] - model(v, d, rx)[0]
        return r - np.mean(r)  # one position offset per log

    def resid(p):
        v = p.valuesdict()
        return np.concatenate([one_resid(v, d, rx) / d[4] for d, rx in zip(data, r_fill)])

    r_fe0 = r_at(x_fe0)
    ln_fe = math.log(r_fe0)

    def params(x_fe, ln_r_fz, t1, t2, vary_fe, d_fe=0.0):
        pars = lmfit.Parameters()
        if vary_fe:
            pars.add("x_fe", value=x_fe, min=lo_fe, max=hi_fe)
        else:
            pars.add("x_fe", value=x_fe, vary=False)
        pars.add("ln_r_fz", value=ln_r_fz, min=ln_fe - 10, max=ln_fe + 10)
        # r_no,t(t_fe) = r_no,x(x_s,fe) (25): the end of r_no,x is extrapolated from the bins
        # above the fill end, where it is steepest: the packing data set it
        pars.add("d_ln_r_fe", value=d_fe, min=-0.7, max=0.7)
        # the melt's compressibility from the bulk-modulus fit, corrected by (1 + k0 + k1 u),
        # u = (p - 80 MPa) / 50 MPa: a sub-percent error of beta(p) moves the positions in
        # packing by as much as the whole flow of the last 0.1 s
        pars.add("k_comp", value=0.0, min=-0.05, max=0.05, vary=compliance_terms >= 1)
        pars.add("k_comp1", value=0.0, min=-0.05, max=0.05, vary=compliance_terms >= 2)
        # time constants of freezing: milliseconds to seconds (Fig. 6b of [1]: solid after ~0.3 s)
        pars.add("t_fz1", value=t1, min=1e-3, max=1.0)
        pars.add("t_fz2", value=t2, min=5e-3, max=5.0)
        for name, value in (hold or {}).items():
            pars[name].set(value=value, vary=False)
        return pars

    # several starts of the time constants with the fill end held, then all free; once
    # more from the fill end found, as the time constants move a lot with it
    tried: list[Any] = []  # the starting parameter sets, for the fit's check against them

    def multistart(x_fe):
        best = None
        for lr, t1, t2 in starts or ((ln_fe, 0.03, 0.1), (ln_fe, 0.1, 0.5), (ln_fe, 0.01, 0.03)):
            tried.append(params(x_fe, lr, t1, t2, False))
            r = lmfit.minimize(resid, tried[-1], method="least_squares", loss="soft_l1", f_scale=5.0, max_nfev=max_nfev)
            if best is None or r.chisqr < best.chisqr:
                best = r
        return best

    best = multistart(x_fe0)
    if free_fill_end:
        b = best.params
        free = lmfit.minimize(
            resid, params(b["x_fe"].value, b["ln_r_fz"].value, b["t_fz1"].value, b["t_fz2"].value, True, b["d_ln_r_fe"].value), method="least_squares", loss="soft_l1", f_scale=5.0, max_nfev=400
        )
        if free.chisqr <= best.chisqr:
            best = free
    assert best is not None
    p = best.params
    r_fz = math.exp(p["ln_r_fz"].value)
    # the position residuals are correlated over many samples (the model is an integral,
    # its misses drift): lmfit's standard errors, for white residuals, scaled by the
    # square root of the samples per independent one, per log
    v0 = p.valuesdict()
    infl = float(np.average([effective_samples_factor(one_resid(v0, d, rx)) for d, rx in zip(data, r_fill)],
                            weights=[d[0].size for d in data]))
    out["inflate"] = infl
    params: dict[str, Estimate] = {}
    lm_names = {"r_fz": "ln_r_fz", "t_fz1": "t_fz1", "t_fz2": "t_fz2"}
    for k in names:
        par = p[lm_names[k]]
        val = r_fz if k == "r_fz" else par.value
        se = par.stderr * math.sqrt(infl) if par.stderr is not None else None
        if k == "r_fz" and se is not None:
            se = r_fz * se  # lmfit gives the stderr of ln r_fz: chain rule
        note = None
        if at_edge(par.value, par.min, par.max, log=k != "r_fz"):
            # the bound's value, not the data's: not written (fitters.md: a parameter the
            # logs cannot determine is never invented); the profile keeps what it had
            shown = f"{val:.4g}" + (" Pa s^n m^-n" if k == "r_fz" else " s")
            rng = f"{math.exp(par.min) if k == 'r_fz' else par.min:.4g}..{math.exp(par.max) if k == 'r_fz' else par.max:.4g}"
            out["warnings"].append(f"{k} = {shown} at the edge of its range {rng}: the packing phase does not determine it; not written (the profile keeps its value)")
            out.setdefault("at_edge", []).append(k)
            continue
        if se is None or not math.isfinite(se):
            se, note = None, "singular covariance"
        params[k] = Estimate(float(val), R_UNIT if k == "r_fz" else "s", None if se is None else float(se), note)
    lm = ("ln_r_fz", "t_fz1", "t_fz2")
    for i, a in enumerate(lm):
        for b in lm[i + 1 :]:
            cc = (p[a].correl or {}).get(b)
            if cc is not None:
                na, nb = ("r_fz" if a == "ln_r_fz" else a), ("r_fz" if b == "ln_r_fz" else b)
                out["correlations"][(na, nb)] = float(cc)
                if abs(cc) > 0.95:
                    out["warnings"].append(f"{na} and {nb} correlated ({cc:+.3f}): the packing phase does not separate them well")
    v = p.valuesdict()
    res = np.concatenate([one_resid(v, d, rx) for d, rx in zip(data, r_fill)])
    # the time constants and r_fz at an edge are left out above, not judged here
    judged = best.params.copy()
    for nm in ("ln_r_fz", "t_fz1", "t_fz2"):
        judged[nm].set(vary=False)
    if judge_fit:
        out["checks"] = [c for c in lmfit_checks(best, resid, what="packing positions", starts=tried, inflate=infl) if c.name != "bounds"]
        out["checks"] += [c for c in lmfit_checks(judged, resid, what="packing positions", inflate=infl) if c.name == "bounds"]
    out["rmse"] = float(np.sqrt(np.mean(res**2)))
    out["params"] = params
    out["chisqr"] = float(best.chisqr)
    out["start"] = (p["ln_r_fz"].value, p["t_fz1"].value, p["t_fz2"].value)
    out["d_ln_r_fe"] = float(v["d_ln_r_fe"])
    out["k_comp"], out["k_comp1"] = float(v["k_comp"]), float(v["k_comp1"])
    se_fe = p["d_ln_r_fe"].stderr
    out["d_ln_r_fe_stderr"] = float(se_fe * math.sqrt(infl)) if se_fe is not None and math.isfinite(se_fe) else None
    out["values"] = {"r_fe": r_at(v["x_fe"]) * math.exp(v["d_ln_r_fe"]), "r_fz": r_fz, "t_fz1": v["t_fz1"], "t_fz2": v["t_fz2"]}
    out["model"] = [d[1] - one_resid(v, d, rx) for d, rx in zip(data, r_fill)]
    ends = [d[0][-1] - model(v, d, rx)[1] for d, rx in zip(data, r_fill)]
    out["post_len"] = float(max([e for e in ends if math.isfinite(e)] or [0.0]))
    if free_fill_end:
        xp = p["x_fe"]
        out["x_fe"] = float(xp.value)
        at_bound = min(xp.value - lo_fe, hi_fe - xp.value) < 1e-3 * span
        out["x_fe_at_edge"] = bool(at_bound)
        out["x_fe_stderr"] = None if (xp.stderr is None or at_bound or not math.isfinite(xp.stderr)) else float(xp.stderr * math.sqrt(infl))
        if at_bound:
            out["warnings"].append("fill end from the packing fit at the edge of its search range around the change point")
    return out
