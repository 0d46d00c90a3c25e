"""Step 6 of `fit filling`: r_fz, t_fz1, t_fz2 of (24) from the screw position in packing.

[1] Froehlich, Kemmetmueller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (seeds/001).

After the fill end the flow into the mold is small and a differentiated position would
be mostly noise, so the fit is on the position itself (output error): (21) integrated
with the measured pressure, unsmoothed, one position offset per log, with
r_no,t(t_fe) = r_no,x(x_s,fe) (continuity of (25)) fitted too. `packing_windows` cuts
each log's packing phase (`PackingWindow`), `fit_packing` fits all of them together
(`PackingFit`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from imm_ident.fitters.base import Estimate
from imm_ident.fitters.core.checks import lmfit_checks
from imm_ident.fitters.core.lmfit_stats import correlation_warnings, correlations, stderr
from imm_ident.fitters.core.stats import effective_samples_factor
from imm_ident.fitters.filling.injection import Prepared, first_true
from imm_ident.fitters.melt import ProcessConstants, bulk_modulus
from imm_ident.models.antechamber import melt_compliance
from imm_ident.fitters.core.multistart import best_of
from imm_ident.fitters.core.sensitivity import from_lmfit

R_UNIT = "Pa s^n m^-n"
# the pressure about which the second compressibility correction is linear, and its scale [Pa]
_P_MID, _P_SCALE = 8e7, 5e7


@dataclass(frozen=True)
class PackingWindow:
    """One log's samples from just above the fill end to the end of packing."""

    t: np.ndarray  # [s]
    x: np.ndarray  # the encoder's screw position, unsmoothed [m]
    p_gauge: np.ndarray  # melt pressure, gauge, unsmoothed [Pa]
    x_comp: np.ndarray  # screw travel into the melt's compression, int dp / K of (21), from 0 [m]
    x_comp1: np.ndarray  # the same weighted by (p - 80 MPa) / 50 MPa, for the linear correction [m]
    sigma: float  # the position's noise [m]
    x_smooth: np.ndarray  # smoothed position, for the crossing of the fill end [m]
    dt: np.ndarray  # np.diff(t) [s]


@dataclass
class PackingFit:
    """What `fit_packing` found; `ok` False (too few samples) leaves the fit's fields empty."""

    ok: bool
    n: int  # samples fitted
    n_logs: int
    windows: list[PackingWindow]
    warnings: list[str] = field(default_factory=list)
    params: dict[str, Estimate] = field(default_factory=dict)  # r_fz, t_fz1, t_fz2 the data determine
    correlations: dict[tuple[str, str], float] = field(default_factory=dict)
    at_edge: list[str] = field(default_factory=list)  # parameters at the edge of their range, not written
    checks: list[Any] = field(default_factory=list)  # the fit's checks (judge_fit only)
    rmse: float = math.nan  # of the positions [m]
    chisqr: float = math.nan
    inflate: float | None = None  # samples per independent residual (the stderrs are scaled by its root)
    start: tuple[float, float, float] | None = None  # (ln r_fz, t_fz1, t_fz2) found: a start for the next fit
    d_ln_r_fe: float = 0.0  # ln r_no,t(t_fe) - ln r_no,x(x_s,fe) of the curve given
    d_ln_r_fe_stderr: float | None = None
    k_comp: float = 0.0  # relative correction of 1/beta [1]
    k_comp1: float = 0.0  # its part linear in (p - 80 MPa) / 50 MPa [1]
    values: dict[str, float] | None = None  # r_fe, r_fz, t_fz1, t_fz2 as fitted (also at an edge)
    model: list[np.ndarray] = field(default_factory=list)  # modelled position per window [m]
    post_len: float = 0.0  # the longest packing phase fitted after a fill end [s]
    x_fe: float | None = None  # the freed fill end (free_fill_end only) [m]
    x_fe_stderr: float | None = None
    x_fe_at_edge: bool = False
    problem: Any = None  # the final fit for the identifiability account (judge_fit only)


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


def packing_windows(preps: Sequence[Prepared], c: ProcessConstants, x_top: float, max_len: float) -> list[PackingWindow]:
    """Each log's packing phase: from the sample before the first at or below `x_top` [m]
    to where the pressure is released or after `max_len` [s]; logs with fewer than 8
    such samples are left out."""
    windows = []
    for pr in preps:
        s = pr.sig
        i0 = first_true(s.x_s <= x_top, max(pr.i_f0, 0))
        if i0 <= 0:
            continue
        i0 = max(i0 - 1, 1)
        p_fe = float(s.p_ac[i0])
        m = np.zeros(s.t.size, dtype=bool)
        m[i0:] = True
        # packing lasts while the pressure is held; stop where it is released, and after
        # `max_len` [s], when the gate has long frozen (Fig. 6b of [1]: after ~0.3 s)
        drop = first_true(s.p_ac < 0.1 * p_fe, i0)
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
        compliance = melt_compliance(x, pg + c.p0, bulk_modulus(pg, c), c.x_s0, c.r_s)
        step = 0.5 * (compliance[1:] + compliance[:-1]) * np.diff(pg)
        x_comp = np.concatenate([[0.0], np.cumsum(step)])
        sigma_p = pr.sigma_pack if math.isfinite(pr.sigma_pack) else s.sigma_p
        # position noise: the pressure noise through the compliance, and the encoder count
        sig_k = math.hypot(float(np.median(compliance)) * sigma_p, pr.x_quantum / math.sqrt(12.0))
        uu = (0.5 * (pg[1:] + pg[:-1]) - _P_MID) / _P_SCALE
        x_comp1 = np.concatenate([[0.0], np.cumsum(step * uu)])
        # the crossing of the fill end on the smoothed position: t_fe continuous in x_fe
        windows.append(PackingWindow(t, x, pg, x_comp, x_comp1, max(sig_k, 1e-8), s.x_s[idx], np.diff(t)))
    return windows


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
) -> PackingFit:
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
    `judge_fit` runs the fit's checks (`PackingFit.checks`): for the final fit only, not for
    the many of the fill end's chi-square profile.

    `x_top` [m] fixes where each log's window starts (the first sample at or below it;
    default: the top of the fill-end range), so that fits with different fill ends are
    compared on the same samples; `starts` gives (ln r_fz, t_fz1, t_fz2) start values.
    """
    import lmfit

    from imm_ident.models.curves import curve_knots, evaluate_knots
    from imm_ident.models.mold import mold_flow, r_no_packing

    knots = curve_knots(curve)  # the same curve many times: knot slopes once
    at_fill_end: dict[float, float] = {}  # r_no,x at the fill ends tried: the optimiser repeats them

    def r_at(x_fe: float) -> float:
        r = at_fill_end.get(x_fe)
        if r is None:
            r = at_fill_end[x_fe] = float(evaluate_knots(knots, x_fe))
        return r

    lo_fe = x_fe0 - (span if free_fill_end else 0.0)
    hi_fe = x_fe0 + (span if free_fill_end else 0.0)
    windows = packing_windows(preps, c, hi_fe if x_top is None else x_top, max_len)
    n_pts = sum(w.t.size for w in windows)
    out = PackingFit(ok=True, n=int(n_pts), n_logs=len(windows), windows=windows)
    if n_pts < 10:
        out.ok = False
        out.warnings.append(f"packing phase: only {n_pts} usable samples after the fill end; r_fz, t_fz1, t_fz2 not determined")
        return out

    r_fill = [evaluate_knots(knots, w.x) for w in windows]  # r_no,x at the measured positions

    def model(v, w: PackingWindow, r_x):
        """Modelled position on the samples of `w`: (21) integrated with (23), r_no,x(x_s)
        before the log's fill end and (24) after it (25); also returns t_fe (nan: never)."""
        t, x = w.t, w.x_smooth
        x_fe = v["x_fe"]
        k = first_true(x <= x_fe, 0)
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
        q = mold_flow(w.p_gauge + c.p0, c.p0, r, c.n, c.A_no)
        return x[0] - (1.0 + v["k_comp"]) * w.x_comp - v["k_comp1"] * w.x_comp1 - _cumtrapz(q, w.dt) / c.A_ac, t_fe

    def one_resid(v, w: PackingWindow, rx):
        r = w.x - model(v, w, rx)[0]
        return r - np.mean(r)  # one position offset per log

    def resid(p):
        v = p.valuesdict()
        return np.concatenate([one_resid(v, w, rx) / w.sigma for w, rx in zip(windows, r_fill)])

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
        def run(start):
            lr, t1, t2 = start
            tried.append(params(x_fe, lr, t1, t2, False))
            return lmfit.minimize(resid, tried[-1], method="least_squares", loss="soft_l1", f_scale=5.0, max_nfev=max_nfev)

        return best_of(starts or ((ln_fe, 0.03, 0.1), (ln_fe, 0.1, 0.5), (ln_fe, 0.01, 0.03)), run)[0]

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
    v = p.valuesdict()
    # the position residuals are correlated over many samples (the model is an integral,
    # its misses drift): lmfit's standard errors, for white residuals, scaled by the
    # square root of the samples per independent one, per log
    infl = float(np.average([effective_samples_factor(one_resid(v, w, rx)) for w, rx in zip(windows, r_fill)],
                            weights=[w.t.size for w in windows]))
    out.inflate = infl
    _estimates(out, p, infl)
    if judge_fit:
        # the time constants and r_fz at an edge are left out above, not judged here
        judged = best.params.copy()
        for nm in ("ln_r_fz", "t_fz1", "t_fz2"):
            judged[nm].set(vary=False)
        out.checks = [ck for ck in lmfit_checks(best, resid, what="packing positions", starts=tried, inflate=infl) if ck.name != "bounds"]
        out.checks += [ck for ck in lmfit_checks(judged, resid, what="packing positions", inflate=infl) if ck.name == "bounds"]
        out.problem = from_lmfit(best, resid, names={v: k for k, v in _LMFIT_NAMES.items()}, log=("ln_r_fz",), inflate=infl,
                                 minimize={"method": "least_squares", "loss": "soft_l1", "f_scale": 5.0, "max_nfev": max_nfev})
    res = np.concatenate([one_resid(v, w, rx) for w, rx in zip(windows, r_fill)])
    out.rmse = float(np.sqrt(np.mean(res**2)))
    out.chisqr = float(best.chisqr)
    out.start = (p["ln_r_fz"].value, p["t_fz1"].value, p["t_fz2"].value)
    out.d_ln_r_fe = float(v["d_ln_r_fe"])
    out.k_comp, out.k_comp1 = float(v["k_comp"]), float(v["k_comp1"])
    out.d_ln_r_fe_stderr = stderr(p["d_ln_r_fe"], infl)
    out.values = {"r_fe": r_at(v["x_fe"]) * math.exp(v["d_ln_r_fe"]), "r_fz": math.exp(v["ln_r_fz"]), "t_fz1": v["t_fz1"], "t_fz2": v["t_fz2"]}
    out.model = [w.x - one_resid(v, w, rx) for w, rx in zip(windows, r_fill)]
    ends = [w.t[-1] - model(v, w, rx)[1] for w, rx in zip(windows, r_fill)]
    out.post_len = float(max([e for e in ends if math.isfinite(e)] or [0.0]))
    if free_fill_end:
        xp = p["x_fe"]
        out.x_fe = float(xp.value)
        # the search range is a few tens of um: within 0.1 % of it is at its edge
        out.x_fe_at_edge = bool(min(xp.value - lo_fe, hi_fe - xp.value) < 1e-3 * span)
        out.x_fe_stderr = None if out.x_fe_at_edge else stderr(xp, infl)
        if out.x_fe_at_edge:
            out.warnings.append("fill end from the packing fit at the edge of its search range around the change point")
    return out


# the packing parameters by their lmfit names (r_fz is fitted as its logarithm)
_LMFIT_NAMES = {"r_fz": "ln_r_fz", "t_fz1": "t_fz1", "t_fz2": "t_fz2"}


def _estimates(out: PackingFit, p: Any, infl: float) -> None:
    """r_fz, t_fz1, t_fz2 with their standard errors into `out.params`, those at the edge of
    their range left out with a warning; their correlations with warnings."""
    for k, lm in _LMFIT_NAMES.items():
        par = p[lm]
        val = math.exp(par.value) if k == "r_fz" else par.value
        se = stderr(par, infl)
        if k == "r_fz" and se is not None:
            se = val * se  # lmfit gives the stderr of ln r_fz: chain rule
        if at_edge(par.value, par.min, par.max, log=k != "r_fz"):
            # the bound's value, not the data's: not written (fitters.md: a parameter the
            # logs cannot determine is never invented); the profile keeps what it had
            shown = f"{val:.4g}" + (f" {R_UNIT}" if k == "r_fz" else " s")
            rng = f"{math.exp(par.min) if k == 'r_fz' else par.min:.4g}..{math.exp(par.max) if k == 'r_fz' else par.max:.4g}"
            out.warnings.append(f"{k} = {shown} at the edge of its range {rng}: the packing phase does not determine it; not written (the profile keeps its value)")
            out.at_edge.append(k)
            continue
        out.params[k] = Estimate(float(val), R_UNIT if k == "r_fz" else "s", se, None if se is not None else "singular covariance")
    names = {lm: k for k, lm in _LMFIT_NAMES.items()}
    out.correlations = {(names[a], names[b]): r for (a, b), r in correlations(p, list(names)).items()}
    out.warnings.extend(correlation_warnings(out.correlations))
