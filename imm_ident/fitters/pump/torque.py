"""The drive torque (10) of [1] with (9) and (11): J_p, d_c_mot, d_v_mot and eta_hm.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

    tau_el = 2 pi J_p dn_p/dt + V_th (p_p - p_t) / (2 pi eta_hm(p_p - p_t)) + sgn(n_p) d_c_mot + n_p d_v_mot

is linear in J_p, d_c_mot, d_v_mot and in 1/eta_hm at knots over the pressures reached
(`torque_design`): a robust linear start, then eta_hm itself as the profile's pchip curve
(`fit_torque`). `torque_lead` finds how far the logged torque leads the speed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Callable

import numpy as np

from imm_ident.errors import FitFailed
from imm_ident.fitters.base import CurveEstimate, Estimate
from imm_ident.fitters.core.checks import Check, better_than_constant, lmfit_checks
from imm_ident.fitters.core.estimates import fit_metrics, param_report
from imm_ident.fitters.core.signals import despike, grow, odd_window, smooth
from imm_ident.fitters.core.stats import effective_samples_factor

__all__ = ["TorqueDesign", "TorqueFit", "TorqueSamples", "fit_torque", "lead_uncertainty", "torque_design", "torque_lead", "torque_samples",
           "with_timing_error"]


@dataclass
class TorqueSamples:
    """One log's samples of the drive torque on the torque's clock, on the intervals
    between samples: time t [s], torque tau [N m], speed n [rev/s], its rate dn
    [rev/s^2], the pressure rise dp = p_p - p_t [Pa]."""

    log: str
    t: np.ndarray
    tau: np.ndarray
    n: np.ndarray
    dn: np.ndarray
    dp: np.ndarray  # p_p - p_t [Pa]
    window: int = 5  # samples of the smoothing filter


def torque_samples(log: Any, profile: dict[str, Any], offsets: dict[str, float | None], *, t_s: float = 0.02, supply: tuple[np.ndarray, np.ndarray] | None = None, lead: float = 0.0) -> TorqueSamples:
    """Drive torque with speed, acceleration and pressure rise on the torque's clock.

    The torque often comes slower (over a fieldbus) than the speed. Everything is put on a
    uniform grid at the torque's rate and passes the same smoothing filter (`t_s` [s]).
    Eq. (10) is then taken on the intervals between samples: the speed difference over
    an interval is exactly the mean acceleration there, and the torque, speed and
    pressure are taken at its middle (the trapezoid rule for their means). A central
    difference of the smoothed speed instead is the acceleration averaged over two
    intervals, set against the torque at one instant: where the pump's acceleration
    jumps (a speed step starting, 900 rev/s^2 give 110 N m of inertia torque) that
    mismatch was 15-30 N m over a few samples at 250 Hz, which the outlier cut hid on
    clean logs and which with noise pulled d_c_mot and d_v_mot 6-40 % low.

    The pressure rise is that of the supply line as the volume balance takes it
    (`supply` = (t [s], p [Pa gauge, offset removed]) of `FlowSamples.supply_series`:
    the cylinder transducer plus the valve drop (13a) where that drop is small), else
    the pump transducer. It is a regressor of (10): the pump transducer's noise
    (0.5-1 bar) on it attenuates the hydraulic torque's slope at the low pressures of
    the strokes, where the pressure follows the speed, and d_v_mot took that up
    (+17 % at 1 kHz, +70 % at 250 Hz with doubled noise).

    `lead` [s]: how far the logged torque leads the speed it drives; the torque logged
    at t - lead is taken for the time t (`torque_lead`).
    """
    log.require("pump_speed", "pump_pressure", "motor_torque", needed_by="`imm-ident fit pump`")
    tq = log["motor_torque"]
    n_ch, p_ch = log["pump_speed"], log["pump_pressure"]
    rate = tq.rate
    t0 = max(tq.t[0], n_ch.t[0], p_ch.t[0])
    t1 = min(tq.t[-1], n_ch.t[-1], p_ch.t[-1])
    tt = t0 + np.arange(int((t1 - t0) * rate)) / rate
    if tt.size < 50:
        raise FitFailed("pump: too few samples of motor_torque overlap pump_speed and pump_pressure", path=log.path)
    dt = 1.0 / rate
    w = odd_window(rate, t_s)
    # spikes out on the torque's own samples (interpolated, a spike splits over two)
    tau = smooth(np.interp(tt - lead, tq.t, despike(tq.values)[0]), w, 0, dt)
    n = smooth(np.interp(tt, n_ch.t, n_ch.values), w, 0, dt)
    if supply is not None:
        dp = smooth(np.interp(tt, *supply), w, 0, dt)
    else:
        dp = smooth(np.interp(tt, p_ch.t, p_ch.values), w, 0, dt) - (offsets.get("pump_pressure") or 0.0)
    # on the intervals: exact mean acceleration, the rest at the middle (trapezoid)
    mid = lambda y: 0.5 * (y[:-1] + y[1:])  # noqa: E731
    dn = np.diff(n) / dt
    tt, tau, n, dp = mid(tt), mid(tau), mid(n), mid(dp)
    h = w
    sl = slice(h, tt.size - h)
    return TorqueSamples(log.name, tt[sl], tau[sl], n[sl], dn[sl], dp[sl], w)


def _huber(X: np.ndarray, y: np.ndarray, iterations: int = 8) -> tuple[np.ndarray, np.ndarray, float]:
    """Linear least squares with Huber weights (IRLS): coefficients, residuals, robust sigma."""
    w = np.ones(y.size)
    for _ in range(iterations):
        Xw = X * w[:, None]
        th = np.linalg.solve(X.T @ Xw + 1e-12 * np.eye(X.shape[1]), Xw.T @ y)
        r = y - X @ th
        s = 1.4826 * float(np.median(np.abs(r - np.median(r)))) or 1e-3
        z = np.abs(r) / (1.345 * s)
        w = np.where(z <= 1.0, 1.0, 1.0 / np.maximum(z, 1e-12))
    return th, r, s


def _knots(p_lo: float, p_max: float) -> np.ndarray:
    """Knots of the eta_hm curve over the pressure rises reached, closer where it bends
    (at low pressure the constant friction share of the torque dominates, Fig. 7)."""
    return p_lo + np.array([0.0, 0.05, 0.12, 0.25, 0.5, 0.75, 1.0]) * (p_max - p_lo)


@dataclass(frozen=True)
class TorqueDesign:
    """The linear model of (10) over the samples of all logs: the design matrix X (columns
    2 pi dn_p/dt, sgn(n_p), n_p and, per knot k, phi_k(dp) V_th dp / (2 pi)), the torque
    tau [N m], the usable samples `ok`, the `knots` [Pa] of eta_hm with their hat
    functions `phi`, and the speed n [rev/s], its rate dn [rev/s^2], the rise dp [Pa]."""

    X: np.ndarray
    tau: np.ndarray
    ok: np.ndarray
    knots: np.ndarray
    phi: np.ndarray
    n: np.ndarray
    dn: np.ndarray
    dp: np.ndarray


def torque_design(ts: list[TorqueSamples], V_th: float, knots: np.ndarray | None = None, *, n_still: float) -> TorqueDesign:
    """The linear model of (10) (`TorqueDesign`); the samples with |n_p| <= `n_still`
    [rev/s] are not usable. `knots` [Pa] over the pressure rises reached when not given."""
    if knots is None:
        dp_max = max(float(np.percentile(s.dp, 99.5)) for s in ts)
        # below the lowest pressures reached the torque (9) says nothing of eta_hm
        dp_all = np.concatenate([s.dp[np.abs(s.n) > n_still] for s in ts])
        dp_lo = max(0.0, float(np.percentile(dp_all, 1.0))) if dp_all.size else 0.0
        knots = _knots(dp_lo, max(dp_max, dp_lo + 1e5))
    tau = np.concatenate([s.tau for s in ts])
    n = np.concatenate([s.n for s in ts])
    dn = np.concatenate([s.dn for s in ts])
    dp = np.concatenate([s.dp for s in ts])
    # at standstill the Coulomb term sgn(n_p) d_c_mot (11) is undefined (static
    # friction) and the sign of a noisy speed is random: leave those samples out
    ok = np.isfinite(tau) & np.isfinite(n) & np.isfinite(dp) & (np.abs(n) > n_still)
    # hat functions of the knots: V_th dp / (2 pi eta_hm(dp)) = sum_k w_k phi_k(dp) V_th dp / (2 pi)
    phi = np.empty((dp.size, knots.size))
    dpc = np.clip(dp, knots[0], knots[-1])
    for k in range(knots.size):
        e = np.zeros(knots.size)
        e[k] = 1.0
        phi[:, k] = np.interp(dpc, knots, e)
    X = np.column_stack([2 * math.pi * dn, np.sign(n), n, phi * (V_th * dp / (2 * math.pi))[:, None]])  # eqs. (9)-(11)
    return TorqueDesign(X, tau, ok, knots, phi, n, dn, dp)


def torque_lead(make: Callable[[float], list[TorqueSamples]], V_th: float, dt: float, *, n_still: float, lead_gain: float) -> float:
    """How far the logged torque leads the speed [s].

    A drive holds its torque command over a control cycle, and the speed it logs is
    the one that command produces by the cycle's end: the torque leads its speed by
    part of a cycle (half the 1 ms cycle on the bundled logs), and a fieldbus or a
    current filter may delay it instead. Where the pump accelerates fast the inertia
    term of (10) turns such a shift into a torque error (0.5 ms at 400 rev/s^2 per
    4 ms: about 1.5 N m), which pulled d_c_mot and d_v_mot low. The lead is the one
    that minimises the Huber loss of the linear model (10), a bounded scalar search
    from 0 to one torque sample: a held command leads, it does not lag. It is kept
    only when it lowers that loss by more than `lead_gain` (5 %): on the synthetic
    logs of the tests, whose torque has no lead, the search finds a spurious
    0.4-0.7 ms that lowers the loss by 4 % at most and bends eta_hm at low
    pressure by 2 points; on the bundled experiments (0.6-0.8 ms) it drops by
    10-21 %.
    `make(lead)` returns the torque samples. 0 when it is not kept.
    """
    from scipy.optimize import minimize_scalar

    d0 = torque_design(make(0.0), V_th, n_still=n_still)
    s0 = _huber(d0.X[d0.ok], d0.tau[d0.ok])[2]

    def loss(X, y, ok) -> float:
        _, r, _ = _huber(X[ok], y[ok], iterations=4)
        z = np.abs(r) / (1.345 * s0)
        return float(np.sum(np.where(z <= 1.0, 0.5 * z * z, z - 0.5)))

    def cost(lead: float) -> float:
        d = torque_design(make(lead), V_th, d0.knots, n_still=n_still)
        return loss(d.X, d.tau, d.ok)

    sol = minimize_scalar(cost, bounds=(0.0, dt), method="bounded", options={"xatol": 1e-3 * dt})
    if sol.fun > (1.0 - lead_gain) * loss(d0.X, d0.tau, d0.ok):
        return 0.0
    return float(sol.x)

@dataclass(frozen=True)
class TorqueFit:
    """What the torque fit gives the pump's result: `params` (inertia, d_c_mot, d_v_mot),
    `curves` (eta_hm), their correlations, metrics, warnings and checks; and for the
    figures the samples and `model(_, n, dn, dp)`, the fitted torque (10) [N m]."""

    params: dict[str, Estimate]
    curves: dict[str, CurveEstimate]
    correlations: dict[tuple[str, str], float]
    metrics: dict[str, float]
    warnings: list[str]
    checks: list[Check]
    samples: list[TorqueSamples]
    model: Callable[..., np.ndarray]


def fit_torque(ts: list[TorqueSamples], V_th: float, *, n_still: float, eta_hm_max_stderr: float) -> TorqueFit:
    """Eq. (10) rearranged is linear in J_p, d_c_mot, d_v_mot and in 1/eta_hm at the
    knots (1/eta_hm interpolated linearly between them): a linear lmfit model, then
    eta_hm's knots themselves with the pchip curve between them. Knots whose stderr
    exceeds `eta_hm_max_stderr` are left out of the curve."""
    import lmfit

    params: dict[str, Estimate] = {}
    curves: dict[str, CurveEstimate] = {}
    corr: dict[tuple[str, str], float] = {}
    metrics: dict[str, float] = {}
    warnings: list[str] = []
    checks: list[Check] = []
    design = torque_design(ts, V_th, n_still=n_still)
    X, tau, ok, knots, phi, n, dn, dp = design.X, design.tau, design.ok, design.knots, design.phi, design.n, design.dn, design.dp
    names = ["inertia", "d_c_mot", "d_v_mot"] + [f"inv_eta_{k}" for k in range(knots.size)]
    pars = lmfit.Parameters()
    pars.add("inertia", value=0.01, min=1e-6, max=10.0)
    pars.add("d_c_mot", value=1.0, min=0.0, max=200.0)
    pars.add("d_v_mot", value=0.01, min=0.0, max=10.0)
    for k in range(knots.size):
        pars.add(f"inv_eta_{k}", value=1.0 / 0.85, min=1.0, max=5.0)

    # robust start: iteratively reweighted least squares (Huber), then the outlier cut
    th0, r, s_ = _huber(X[ok], tau[ok])
    # intervals the torque's clock does not resolve: a step of the acceleration by
    # da inside an interval makes the trapezoid mean of the torque there off by up
    # to pi J_p |da|, and da shows as the second difference of the intervals' mean
    # accelerations, which that error equals (pi J_p |d2|; for a smooth change it
    # overstates the error sixfold); at 250 Hz a speed step's 2 ms torque pulse is
    # caught or missed by a sample. Those within the noise are kept, the others left
    # out: chosen by the speed signal, not by the torque's residual, so that the
    # torque's noise selects nothing
    J0 = max(float(th0[0]), 0.0)

    def unresolved(s: TorqueSamples) -> np.ndarray:
        d2 = np.convolve(s.dn, [1.0, -2.0, 1.0], mode="same") if s.dn.size > 2 else np.zeros(s.dn.size)
        # a second difference within 5 of its own noise (the speed's) is no step
        noise = 1.4826 * float(np.median(np.abs(d2 - np.median(d2)))) if d2.size else 0.0
        step = (math.pi * J0 * np.abs(d2) > s_) & (np.abs(d2) > 5.0 * noise)
        # the smoothing spreads such an error over its window: grown by half of it
        return grow(step, s.window // 2 + 1)

    fast = ok & np.concatenate([unresolved(s) for s in ts])
    if fast.any() and int((ok & ~fast).sum()) > 10 * X.shape[1]:
        ok &= ~fast
        th0, r, s_ = _huber(X[ok], tau[ok])
    metrics["torque_unresolved_intervals"] = int(fast.sum())
    sigma = s_
    keep = ok.copy()
    keep[ok] = np.abs(r) < 5 * sigma
    Xk, yk = X[keep], tau[keep]
    for nm, v in zip(names, th0):
        pars[nm].set(value=float(np.clip(v, pars[nm].min + 1e-12, pars[nm].max - 1e-12)))

    def residual(pars):
        th = np.array([pars[nm].value for nm in names])
        return yk - Xk @ th

    def jac(pars):
        return -Xk

    lin = lmfit.minimize(residual, pars, method="leastsq", Dfun=jac)
    # refine with the curve the profile stores: eta_hm itself, pchip between the knots
    from imm_ident.models.curves import evaluate_curve

    keep_dn, keep_n, keep_dp = dn[keep], n[keep], dp[keep]
    base = np.column_stack([2 * math.pi * keep_dn, np.sign(keep_n), keep_n])
    hyd = V_th * keep_dp / (2 * math.pi)
    cpars = lmfit.Parameters()
    for nm in ("inertia", "d_c_mot", "d_v_mot"):
        cpars.add(nm, value=lin.params[nm].value, min=pars[nm].min, max=pars[nm].max)
    for k in range(knots.size):
        cpars.add(f"eta_hm_{k}", value=float(np.clip(1.0 / lin.params[f"inv_eta_{k}"].value, 0.21, 0.999)), min=0.2, max=1.0)

    def residual_c(p):
        eta = evaluate_curve((knots, np.array([p[f"eta_hm_{k}"].value for k in range(knots.size)]), "pchip"), np.maximum(keep_dp, 0.0))
        return yk - (base @ np.array([p["inertia"].value, p["d_c_mot"].value, p["d_v_mot"].value]) + hyd / eta)  # eq. (10) with (9), (11)

    final = lmfit.minimize(residual_c, cpars, method="leastsq")
    residual = residual_c
    names = ["inertia", "d_c_mot", "d_v_mot"] + [f"eta_hm_{k}" for k in range(knots.size)]
    resid = residual(final.params)
    infl = effective_samples_factor(resid)
    rep = param_report(final, names, infl)
    errs, c2, atb = rep.stderr, rep.correlations, rep.at_bound
    for nme, unit in (("inertia", "kg m^2"), ("d_c_mot", "N m"), ("d_v_mot", "N m s")):
        params[nme] = rep.estimate(nme, final.params[nme].value, unit)
        if nme in atb:
            warnings.append(f"{nme} is at a bound of the fit ({final.params[nme].value:.4g})")
    # knots the pressures reached do not support are left out
    y = np.array([final.params[f"eta_hm_{k}"].value for k in range(knots.size)])
    ye = [errs[f"eta_hm_{k}"] for k in range(knots.size)]
    support = np.array([float(np.sum(phi[keep, k] * (dp[keep] > 0.02 * knots[-1]))) for k in range(knots.size)])
    good = [k for k in range(knots.size) if ye[k] is not None and ye[k] < eta_hm_max_stderr and support[k] > 20 and f"eta_hm_{k}" not in atb]
    if len(good) < knots.size:
        warnings.append(f"eta_hm: {knots.size - len(good)} of {knots.size} knots not determined by these logs (stderr above {eta_hm_max_stderr:g}, too few samples near them, or at a bound); left out")
    if len(good) >= 2:
        curves["eta_hm"] = CurveEstimate(
            tuple(float(knots[k]) for k in good), tuple(float(y[k]) for k in good), "Pa", "1",
            tuple(float(ye[k]) for k in good), "pchip",
        )
    else:
        warnings.append("eta_hm not determined: the pump pressure hardly varies in these logs")
    corr.update({k: v for k, v in c2.items() if not (k[0].startswith("eta_hm") and k[1].startswith("eta_hm"))})
    m = fit_metrics(tau[keep], tau[keep] - resid, len(names))
    metrics.update({f"torque_{k}": v for k, v in m.items() if k in ("rmse", "nrmse", "r2")})
    # eta_hm's knots at a bound are left out above, not judged: the others are
    mech = final.params.copy()
    for k in range(knots.size):
        mech[f"eta_hm_{k}"].set(vary=False)
    checks.append(better_than_constant(tau[keep], tau[keep] - resid, what="drive torque"))
    checks.extend(c for c in lmfit_checks(final, residual_c, what="drive torque", starts=[cpars], inflate=infl) if c.name != "bounds")
    checks.extend(c for c in lmfit_checks(mech, residual_c, what="drive torque", inflate=infl) if c.name == "bounds")
    if float(np.max(np.abs(dn[keep]))) * 2 * math.pi * final.params["inertia"].value < 3 * sigma:
        warnings.append("too little excitation for the inertia: the pump speed hardly accelerates")
    fp = final.params.valuesdict()

    def model(_p, n_, dn_, dp_):
        from imm_ident.models.pump import drive_torque

        eta = evaluate_curve((knots, np.array([fp[f"eta_hm_{k}"] for k in range(knots.size)]), "pchip"), np.maximum(dp_, 0.0))
        return drive_torque(dn_, n_, dp_, 0.0, V_th, eta, fp["inertia"], fp["d_c_mot"], fp["d_v_mot"])  # eq. (10) rearranged

    return TorqueFit(params, curves, corr, metrics, warnings, checks, ts, model)


def lead_uncertainty(speed_period: float) -> float:
    """The standard uncertainty [s] of the torque's timing against the speed: one sample
    period of the speed's clock [s], over which a uniform distribution has the standard
    deviation period / sqrt(12).

    `torque_lead` takes the lead that fits (10) best, but (10) with a pure time shift is
    an approximation of how a drive logs its torque (a command held over its cycle, a
    current filter, a fieldbus): on the bundled dry runs the lead that gives the true
    J_p (0.85 ms) and the one that gives the true d_c_mot (0 ms) are a cycle apart, and
    the best fit (0.56 ms) leaves J_p 0.3-0.6 % low and d_c_mot 1.5-3 % low on every
    noise draw, several of their statistical errors (docs/coverage.md). The speed's clock
    is the finest time the log resolves; within one of its periods the lead is not known.
    """
    return speed_period / math.sqrt(12.0)


def with_timing_error(tq: TorqueFit, shifted: tuple[TorqueFit, TorqueFit]) -> TorqueFit:
    """`tq` with the torque's timing uncertainty in its errors (GUM type B): `shifted` are
    the same fit with the lead moved down and up by its standard uncertainty
    (`lead_uncertainty`), so half their difference is each parameter's sensitivity to the
    lead times that uncertainty; it is added in quadrature to the statistical error of
    J_p, d_c_mot, d_v_mot and of eta_hm's knots (matched by their pressure)."""
    lo, hi = shifted

    def widened(se: float | None, a: float | None, b: float | None) -> float | None:
        if se is None or a is None or b is None:
            return se
        return math.hypot(se, 0.5 * (b - a))

    params = {k: replace(e, stderr=widened(e.stderr, lo.params[k].value if k in lo.params else None,
                                          hi.params[k].value if k in hi.params else None))
              for k, e in tq.params.items()}
    curves = dict(tq.curves)
    c = curves.get("eta_hm")
    if c is not None and c.y_stderr is not None:
        def at(fit: TorqueFit, x: float) -> float | None:
            other = fit.curves.get("eta_hm")
            if other is None:
                return None
            hits = [y for xo, y in zip(other.x, other.y) if math.isclose(xo, x, rel_tol=1e-9)]
            return hits[0] if hits else None

        curves["eta_hm"] = replace(c, y_stderr=tuple(widened(se, at(lo, x), at(hi, x)) for x, se in zip(c.x, c.y_stderr)))
    return replace(tq, params=params, curves=curves)
