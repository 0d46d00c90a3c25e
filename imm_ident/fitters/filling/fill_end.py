"""Step 4 of `fit filling`: the fill end x_s,fe, where r_no stops following the screw
position and starts to follow time, (25) of [1].

[1] Froehlich, Kemmetmueller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (seeds/001).

`locate_fill_end` takes it from the mold volume when given (x_s,fe = x_s,f0 - V_mo / A_ac,
Sec. 3.3.2), from a given pressure limit (Remark 4), else from the data: a change-point
fit of a smooth ln r_no,x(x) before against (24) after, over a grid of candidate fill ends
above the lowest point of every log (`find_fill_end`: each log passes the fill end), then
the chi-square profile of the packing fit over the fill end (`profile_fill_end`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import FitFailed
from imm_ident.fitters.filling.curve import build_curve
from imm_ident.fitters.filling.packing import fit_packing
from imm_ident.fitters.filling.injection import FillStart, Prepared, first_true
from imm_ident.fitters.melt import ProcessConstants


@dataclass(frozen=True)
class ChangePoint:
    """The change point of r_no,x(x) -> r_no,t(t) and the scan's cost profile."""

    x: float  # fill end [m] (nan: not found)
    stderr: float  # [m]
    candidates: np.ndarray  # the fill ends tried [m]
    costs: np.ndarray  # their reduced cost


@dataclass(frozen=True)
class ProfileMinimum:
    """The minimum of the packing fit's chi-square profile over the fill end."""

    x: float  # [m] (nan: none)
    stderr: float  # [m] (nan: the minimum at a grid point)


@dataclass(frozen=True)
class FillEnd:
    """The fill end x_s,fe the fitter goes on with, and how it was found."""

    x: float  # [m]
    stderr: float | None  # [m]
    note: str | None  # why there is no stderr
    method: str
    profiled: bool  # from the packing fit's chi-square profile (refined by the packing fit)


def set_fill_end(preps: Sequence[Prepared], x_fe: float) -> None:
    """t_fe and i_fe of every log at the fill end x_fe."""
    for pr in preps:
        pr.t_fe, pr.i_fe = crossing_time(pr, x_fe)


def crossing_time(pr: Prepared, x_fe: float) -> tuple[float, int]:
    """First time after the fill start that the screw reaches x_fe (nan if never)."""
    x = pr.sig.x_s
    i = first_true(x <= x_fe, max(pr.i_f0, 0))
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
        t_fe, _ = crossing_time(pr, x_fe)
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


def find_fill_end(preps: Sequence[Prepared], x_lo: float, x_hi: float, *, pre_len=1.0e-3, post_len=0.06, max_sd=0.2) -> ChangePoint:
    """Fill end by the change point between r_no,x(x) and r_no,t(t), eq. (25) of [1].

    Scans candidate fill ends from x_hi down to x_lo (every 0.25 mm, refined to 0.05 mm
    around the best; `fit_packing` refines it further); at each, fits a quadratic ln r_no,x in position on the last
    `pre_len` [m] before it and (24) in time on the `post_len` [s] after it, all logs
    together.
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
        return ChangePoint(math.nan, math.nan, np.array(profile_x), np.array(profile_c))
    x_fe = scan(np.arange(x_best + 2.5e-4, x_best - 2.5e-4 - 1e-12, -5e-5))
    # error bar: where the reduced cost rises by 1/N_eff over its minimum
    win = _end_window(preps, x_fe, pre_len, post_len, max_sd)
    npts = win.y.size if win is not None else 1
    allc = np.array(profile_x)
    allk = np.array(profile_c)
    okc = np.isfinite(allk)
    near = allc[okc][allk[okc] <= allk[okc].min() * (1.0 + 1.0 / max(npts, 1))]
    sd = float(max(np.ptp(near) / 2.0, 1e-5)) if near.size else math.nan
    return ChangePoint(x_fe, sd, allc, allk)


def profile_fill_end(preps: Sequence[Prepared], c: ProcessConstants, x_f0: float, centres: Sequence[float], *, tol: float, span: tuple[float, float], half: float = 2.4e-4, step: float = 6e-5) -> ProfileMinimum:
    """Fill end by the profile of the packing fit's chi-square over `span` (lo, hi) [m].

    With the fill end held at each candidate (every `step` [m] over the span, then down
    to 0.01 mm around the best; the best within `half` of each of the `centres`, the
    change points, is among those compared), r_no,x is rebuilt from the samples above it and
    (24) with r_no,t(t_fe) free is fitted on 0.4 s of packing from the candidate on; the
    reduced chi-square against the candidate is smooth with one sharp minimum (the
    position of the mold's sudden change from r_no,x(x) to r_no,t(t)); a parabola through
    the best three gives the fill end and its error.
    """
    seen: dict[float, float] = {}
    npts: dict[float, int] = {}
    nlogs: dict[float, int] = {}
    state: dict[str, Any] = {"start": None}

    def cost(xc: float) -> float:
        key = round(xc, 7)
        if key in seen:
            return seen[key]
        set_fill_end(preps, xc)
        try:
            curve = build_curve(preps, xc, x_f0, tol=tol, x_max=xc + 3e-3)
        except FitFailed:
            seen[key] = math.inf
            return math.inf
        st = [state["start"]] if state["start"] is not None else None
        pk = fit_packing(preps, curve.mapping, c, xc, starts=st, max_nfev=60, max_len=0.4)
        val = pk.chisqr / max(pk.n, 1) if pk.ok else math.inf
        npts[key] = pk.n
        nlogs[key] = pk.n_logs
        if pk.ok and math.isfinite(val):
            state["start"] = pk.start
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
            set_fill_end(preps, xw)
            try:
                curve = build_curve(preps, xw, x_f0, tol=tol, x_max=x_top + 3e-3)
            except FitFailed:
                continue
            pk = fit_packing(preps, curve.mapping, c, xw, x_top=x_top, max_nfev=80, max_len=0.4)
            if pk.ok:
                chi[xw] = pk.chisqr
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
        return ProfileMinimum(math.nan, math.nan)
    xs = np.array(sorted(ok))
    ys = np.array([ok[k] for k in xs])
    if not np.isfinite(ys).any():
        return ProfileMinimum(math.nan, math.nan)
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
            return ProfileMinimum(float(xs[i] + dx), max(sd, 1e-6))
    return ProfileMinimum(float(xs[i]), math.nan)


def locate_fill_end(preps: Sequence[Prepared], c: ProcessConstants, start: FillStart, *, mold_volume: float | None,
                    pressure_limit: float | None, tol: float) -> FillEnd:
    """The fill end by the mold volume V_mo [m^3] when given, else by the gauge
    `pressure_limit` [Pa] of Remark 4 when given, else from the data (the change point,
    then the packing fit's chi-square profile around it); FitFailed when it cannot be had.
    """
    from imm_ident.models.mold import fill_end_position

    lows = [float(np.min(pr.sig.x_s[pr.sig.valid])) for pr in preps]
    # every log passes the fill end: it lies above the lowest point of each of them
    x_min, x_reach = min(lows), max(lows)
    if mold_volume is not None:
        x_fe = float(fill_end_position(start.x, mold_volume, c.A_ac))
        if x_fe < x_min:
            raise FitFailed(f"fill end by the mold volume, {x_fe * 1e3:.2f} mm, is beyond the smallest screw position reached, {x_min * 1e3:.2f} mm")
        return FillEnd(x_fe, start.stderr, None, "mold volume", False)
    if pressure_limit is not None:
        xs = []
        for pr in preps:
            s = pr.sig
            i = first_true(s.p_ac > pressure_limit, max(pr.i_f0, 0))
            if i <= 0:
                raise FitFailed(f"{s.log}: melt pressure never exceeds the pressure limit {pressure_limit / 1e5:.1f} bar (Remark 4)")
            xs.append(float(np.interp(pressure_limit, s.p_ac[i - 1 : i + 1], s.x_s[i - 1 : i + 1])))
        sd = float(np.std(xs, ddof=1) / math.sqrt(len(xs))) if len(xs) > 1 else None
        return FillEnd(float(np.mean(xs)), sd, None if sd is not None else "one log: no spread to estimate from", "pressure limit (Remark 4)", False)
    cp = find_fill_end(preps, x_reach + 5e-5, min(start.x - 2e-3, x_reach + 4e-3))
    if not math.isfinite(cp.x):
        raise FitFailed("fill end not found: too few usable samples after the filling stroke (is there a packing phase in the logs?)")
    # the packing fit's chi-square profile over the fill end decides, around the change
    # point and around the best of the coarse scan of candidates (the one or the other can
    # be off by more than 0.2 mm)
    span = (x_reach + 5e-5, min(start.x - 2e-3, max(cp.x, x_reach) + 1.2e-3))
    best = profile_fill_end(preps, c, start.x, [cp.x], tol=tol, span=span, step=8e-5, half=1.2e-4)
    if not math.isfinite(best.x):
        return FillEnd(cp.x, cp.stderr, None, "change point r_no,x(x) -> r_no,t(t)", False)
    sd = best.stderr if math.isfinite(best.stderr) else None
    return FillEnd(best.x, sd, None if sd is not None else "minimum of the chi-square profile at a grid point",
                   "the packing fit's chi-square profile over the fill end (around the change point r_no,x(x) -> r_no,t(t) and the coarse scan)", True)
