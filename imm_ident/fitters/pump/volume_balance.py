"""The volume balance of pump, supply line and cylinder, (7), (12) and (14) of [1],
and its fit for the volumetric efficiency (8) and the oil's bulk moduli.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

The oil the pump delivers, eq. (7) at the tank density, goes into the screw motion and
the compression of the cylinder chamber (12) and of the supply line (14). Written for
the volume flow at the cylinder's density:

    rho0/rho_ci V_th n_p eta_vol(p_p) = -2 A_ci v_s + 2 (V_ci0 - A_ci x_s)/beta_ci dp_ci/dt
                                         + rho_p/rho_ci V_p/beta_p dp_p/dt

`flow_model` is that equation, sample by sample; `fit_volume_balance` compares its two
sides summed over blocks of samples.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Sequence

import numpy as np

from imm_ident.fitters.core.access import ambient, constant
from imm_ident.fitters.core.checks import Check, lmfit_checks
from imm_ident.fitters.core.estimates import fit_metrics
from imm_ident.fitters.pump.flow_samples import FlowSamples
from imm_ident.fitters.core.multistart import best_of

__all__ = ["VolumeBalanceFit", "block_sums", "density_ratio", "fit_volume_balance", "flow_metrics", "flow_model", "pumped_volume", "trapezoid_error"]


def density_ratio(p_abs: np.ndarray, beta: Sequence[float], p0: float) -> np.ndarray:
    """rho(p)/rho(p0) of the liquid oil, eq. (6) of [1] integrated."""
    from imm_ident.models.oil import compressibility_integral

    return np.exp(compressibility_integral(np.maximum(p_abs, 1.0), *beta, p0))


def flow_model(fs: FlowSamples, V_p: float, V_th: float, p0: float, eta: tuple[float, float, float], beta_ci: Sequence[float], beta_p: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
    """(pump side, consumer side) volume flows [m^3/s] at the cylinder density, per sample."""
    from imm_ident.models.oil import bulk_modulus
    from imm_ident.models.pump import volumetric_efficiency

    eta_vol = volumetric_efficiency(fs.p_p, p0, *eta)  # eq. (8)
    r_ci = density_ratio(fs.p_ci, beta_ci, p0)
    r_p = density_ratio(fs.p_p, beta_p, p0)
    # eq. (7): the upstream density, the tank's when delivering, the supply line's back
    pump = V_th * fs.n * eta_vol * np.where(fs.n >= 0.0, 1.0, r_p) / r_ci
    cons = fs.q_screw + fs.V_ci / bulk_modulus(fs.p_ci, *beta_ci) * fs.dp_ci  # eq. (12)
    cons = cons + (r_p / r_ci) * V_p / bulk_modulus(fs.p_p, *beta_p) * fs.dp_p  # eq. (14)
    return pump, cons


def block_sums(fs: FlowSamples, y: np.ndarray) -> np.ndarray:
    """The integral of `y` over each block of `fs` (the sum times the sample interval)."""
    return np.add.reduceat(y, fs.starts) * fs.dt


def pumped_volume(fs: FlowSamples, pump: np.ndarray) -> np.ndarray:
    """The integral of the pumped flow `pump` [m^3/s] (interval values, the means of
    their end samples) over each block [m^3], by the trapezoid rule with its end
    correction (Euler-Maclaurin): sum - dt^2/12 (f'(end) - f'(start)), the slopes from
    the neighbouring intervals. The trapezoid rule alone errs by that term wherever a
    block ends inside a transient (the pump's speed steps at 100 Hz: a 20 ms ramp is two
    samples), and that error follows the pressure build against the stop, so it trades
    with the supply line's compliance (zoo-1-016: eta_voln 1.3 points low)."""
    st = fs.starts
    last = np.r_[st[1:], fs.t.size] - 1
    if fs.t.size < 2:
        return block_sums(fs, pump)
    step = np.diff(fs.t) < 1.5 * fs.dt  # interval i and i + 1 adjoin
    slope = np.diff(pump) / fs.dt  # at the sample between intervals i and i + 1
    # the slope at a block's start and end sample: across it where both intervals are
    # there, else one-sided from inside the block
    i0 = np.clip(st - 1, 0, slope.size - 1)
    s_start = np.where((st > 0) & step[i0], slope[i0], slope[np.clip(st, 0, slope.size - 1)])
    i1 = np.clip(last, 0, slope.size - 1)
    s_end = np.where((last < slope.size) & step[i1], slope[i1], slope[np.clip(last - 1, 0, slope.size - 1)])
    return block_sums(fs, pump) - fs.dt**2 / 12.0 * (s_end - s_start)


def trapezoid_error(fs: FlowSamples, flow: np.ndarray) -> np.ndarray:
    """The error [m^3] of each block's integral of `flow` [m^3/s] by the trapezoid rule
    on its intervals, from the flow's curvature: dt^3 f''/12 per interval, f'' from the
    second difference of the interval values; its sign is not known (the curvature of
    an unresolved transient), so the intervals' errors add in quadrature."""
    d2 = np.zeros_like(flow)
    if flow.size > 2:
        step = np.diff(fs.t) < 1.5 * fs.dt  # neighbours within one stretch of samples
        inner = step[:-1] & step[1:]
        d2[1:-1] = np.where(inner, flow[2:] - 2.0 * flow[1:-1] + flow[:-2], 0.0)
    return np.sqrt(np.add.reduceat((fs.dt * d2 / 12.0) ** 2, fs.starts))


def flow_metrics(samples: list[FlowSamples], values: dict[str, float], model, keep: np.ndarray, nvarys: int) -> dict[str, float]:
    """rmse [m^3], nrmse, r2 of the consumed volume per block against the pumped one."""
    y, yf = [], []
    for s in samples:
        pump, cons = model(values, s)
        y.append(block_sums(s, cons))
        yf.append(pumped_volume(s, pump))
    y, yf = np.concatenate(y)[keep], np.concatenate(yf)[keep]
    return fit_metrics(y, yf, nvarys)


@dataclass(frozen=True)
class VolumeBalanceFit:
    """The volume balance fitted: the lmfit `result`, the blocks kept by the outlier cut
    (`keep`, over the blocks of all samples in order), the whitened residuals of the kept
    blocks (`resid`, the priors' left out), `model(values, samples)` -> (pump side,
    consumer side) volume flows [m^3/s] per sample, and the `core.checks` of the result."""

    result: Any
    keep: np.ndarray
    resid: np.ndarray
    model: Callable[[dict[str, float], FlowSamples], tuple[np.ndarray, np.ndarray]]
    checks: list[Check]


def fit_volume_balance(samples: list[FlowSamples], profile: dict[str, Any], *, vary_eta: bool, vary_oil: bool, p_voln: float, eta: tuple[float, float] | None, oil: dict[str, tuple[float, float, float]] | None, needed_by: str, vary: tuple[str, ...] = ("cylinder", "supply_line"), prior: dict[str, tuple[float, float]] | None = None) -> VolumeBalanceFit:
    """lmfit of the block-summed volume balance for eta_vol0, eta_voln and/or the oil bulk moduli.

    First a robust fit (soft_l1) of each block's relative residual, (pumped - consumed
    volume) / pumped volume, weighted by its expected noise, for the start and the outlier
    cut. Then generalised least squares of the kept blocks: contiguous blocks share the
    pressure reading at their common end, so the errors of their sums are correlated (a
    pressure error at a block end is as much too much in one block as too little in the
    next); the residuals are whitened with the Cholesky factor of that covariance, run by
    run. Treated as independent, those errors cost a factor 2-3 in the standard error of
    eta_voln when the supply line's modulus is fitted alongside.

    `prior` maps oil parameters (`supply_line_beta1`, ...) to a value and standard error
    known from an earlier fit: they vary, each held to its value by a residual
    (parameter - value) / stderr beside the blocks', so that its error goes into eta_vol
    instead of a fitted value being taken as exact.

    """
    import lmfit
    from scipy.linalg import cholesky, solve_triangular

    from imm_ident.models.oil import bulk_modulus

    V_p = constant(profile, "supply_line_volume", needed_by)
    V_th = constant(profile, "pump_displacement", needed_by)
    p0 = ambient(profile)
    pars = lmfit.Parameters()
    e0, en = eta if eta is not None else (0.97, 0.92)
    pars.add("eta_vol0", value=e0, min=0.5, max=1.0, vary=vary_eta)
    pars.add("eta_voln", value=en, min=0.3, max=1.0, vary=vary_eta)
    oil = oil or {}
    for cav, start in (("cylinder", (1.2e9, 5.0, 0.0)), ("supply_line", (7e8, 3.0, 0.0))):
        b = oil.get(cav, start)
        # beta rises with pressure (Remark 2, Fig. 3): beta1 >= 0 keeps it positive
        pars.add(f"{cav}_beta0", value=b[0], min=1e8, max=5e9, vary=vary_oil and cav in vary)
        pars.add(f"{cav}_beta1", value=max(b[1], 0.0), min=0.0, max=50.0, vary=vary_oil and cav in vary)
        pars.add(f"{cav}_beta2", value=b[2], min=-1e-6, max=1e-6, vary=False)
    prior = {k: v for k, v in (prior or {}).items() if k in pars and v[1] > 0}
    for k in prior:
        pars[k].set(vary=True)

    def prior_residual(p) -> np.ndarray:
        return np.array([(p[k] - m) / e for k, (m, e) in prior.items()])

    def model(p, s):
        return flow_model(
            s, V_p, V_th, p0, (p["eta_vol0"], p["eta_voln"], p_voln),
            (p["cylinder_beta0"], p["cylinder_beta1"], p["cylinder_beta2"]),
            (p["supply_line_beta0"], p["supply_line_beta1"], p["supply_line_beta2"]),
        )

    # expected noise (fixed, from the start values): the pressure noise at each block end
    # times the compliance, and a floor of the speed noise per block
    p_start = pars.valuesdict()
    sig_blocks, ends_noise, floors = [], [], []
    for s in samples:
        pump, _ = model(p_start, s)
        Q = np.abs(block_sums(s, pump))
        Cc = s.V_ci / bulk_modulus(s.p_ci, p_start["cylinder_beta0"], p_start["cylinder_beta1"], 0.0)
        Cp = V_p / bulk_modulus(s.p_p, p_start["supply_line_beta0"], p_start["supply_line_beta1"], 0.0)
        e = s.end_noise(Cc, Cp)
        st = s.starts
        last = np.r_[st[1:], s.t.size] - 1
        ends_noise.append((e[st], e[last]))
        # a floor of 2e-4 of the pumped volume, and the trapezoid rule's error where the
        # flow changes within a few samples (a speed step at 100 Hz)
        floor = np.hypot(2e-4 * Q, trapezoid_error(s, pump))
        floors.append(floor)
        sig_blocks.append(np.hypot(np.sqrt(2.0) * e[st], floor) / np.maximum(Q, 1e-12))
    sig_all = np.concatenate(sig_blocks)

    def residual(pars, keep=None):
        p = pars.valuesdict()
        out = []
        for s in samples:
            pump, cons = model(p, s)
            Q = pumped_volume(s, pump)
            out.append((Q - block_sums(s, cons)) / np.maximum(np.abs(Q), 1e-12))
        r = np.concatenate(out) / sig_all
        return np.r_[r if keep is None else r[keep], prior_residual(p)]

    starts = [pars]
    if vary_oil:
        for f in (0.5, 2.0):
            alt = pars.copy()
            for cav in vary:
                alt[f"{cav}_beta0"].set(value=min(alt[f"{cav}_beta0"].value * f, 4.9e9))
            starts.append(alt)
    best, _ = best_of(starts, lambda st_: lmfit.minimize(residual, st_, method="least_squares", loss="soft_l1", f_scale=2.0),
                      cost=lambda r: float(np.sum(np.sqrt(1.0 + residual(r.params) ** 2 / 4.0))))
    z = residual(best.params)[: sig_all.size]
    keep = np.abs(z - np.median(z)) < 5.0 * max(1.0, 1.4826 * float(np.median(np.abs(z - np.median(z)))))

    # generalised least squares of the kept blocks, run by run
    offs = np.cumsum([0] + [s.starts.size for s in samples])
    whiten = []
    for i, s in enumerate(samples):
        kb = keep[offs[i] : offs[i + 1]]
        e_st, e_end = ends_noise[i]
        mats = []
        for g in s.block_runs(kb):
            m = g.size
            # the end of block j is the start of block j + 1 within a run
            se = np.r_[e_st[g], e_end[g[-1]]]
            cov = np.diag(se[:-1] ** 2 + se[1:] ** 2 + floors[i][g] ** 2)
            if m > 1:
                off = -se[1:-1] ** 2
                cov[np.arange(m - 1), np.arange(1, m)] = off
                cov[np.arange(1, m), np.arange(m - 1)] = off
            mats.append((g, cholesky(cov, lower=True)))
        whiten.append(mats)

    def residual_gls(pars):
        p = pars.valuesdict()
        out = []
        for s, mats in zip(samples, whiten):
            pump, cons = model(p, s)
            d = pumped_volume(s, pump) - block_sums(s, cons)
            out.extend(solve_triangular(L, d[g], lower=True) for g, L in mats)
        return np.r_[np.concatenate(out) if out else np.zeros(0), prior_residual(p)]

    final = lmfit.minimize(residual_gls, best.params, method="leastsq")
    resid = residual_gls(final.params)[: -len(prior) or None]
    # the fit's judgement of itself: on the whitened residuals, against the starts
    checks = lmfit_checks(final, residual_gls, what="volume balance per block", starts=starts, sign=-1.0)
    return VolumeBalanceFit(final, keep, resid, model, checks)
