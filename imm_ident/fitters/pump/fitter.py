"""`imm-ident fit pump`: the servo pump's dead time, efficiencies, inertia and friction.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

From dry runs (and melt cushion tests, which reach high pressure at low flow):

1. Dead time t_dt of the speed loop (Sec. 3.2.2 of [1]): the loop is ideal but delayed,
   n_p(t) = n_p^d(t - t_dt). The delay is the one that minimises the squared difference
   of measured speed and delayed setpoint; a cross-correlation of the derivatives gives
   the start, a bounded scalar search on the interpolated setpoint the sub-sample value.
2. Volumetric efficiency (8). The oil the pump delivers, eq. (7) at the tank density,
   goes into the screw motion and the compression of the cylinder chamber (12) and of
   the supply line (14). Written for the volume flow at the cylinder's density:

       rho0/rho_ci V_th n_p eta_vol(p_p) = -2 A_ci v_s + 2 (V_ci0 - A_ci x_s)/beta_ci dp_ci/dt
                                            + rho_p/rho_ci V_p/beta_p dp_p/dt

   Low-pressure strokes give eta_vol0; the end-stop compression and melt cushion tests,
   at high pressure, give eta_voln. The pump taking oil back (n_p < 0, a cushion's
   release) counts too, with the supply line's density in (7). The supply line's
   pressure is the cylinder's (the quieter transducer) plus the valve drop (13a) where
   that drop is small. Blocks that share a pressure reading at their common end are
   fitted by generalised least squares. The bulk moduli come from the profile's `oil`
   section; a modulus it lacks is fitted jointly, linear in pressure, and reported in
   the metrics and a warning (not written: that is `imm-ident fit bulk-modulus`). Against
   the end stop only eta_vol/C is seen; the melt cushions, where the screw moves at high
   pressure, separate eta_vol from the supply line's compliance. Eq. (8) has two free
   parameters: with p_voln not given, p_voln is put at the highest pump pressure reached
   and eta_voln fitted there.
3. Drive torque (10) with (9) and (11):
       tau_el = 2 pi J_p dn_p/dt + V_th (p_p - p_t) / (2 pi eta_hm(p_p - p_t)) + sgn(n_p) d_c_mot + n_p d_v_mot
   gives J_p, d_c_mot, d_v_mot and the eta_hm curve (knots over the pressures reached).

Writes the section `pump`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import FitFailed
from imm_ident.fitters.base import CurveEstimate, Estimate, FitResult, Segment
from imm_ident.fitters.core.checks import Check, better_than_constant, judge, lmfit_checks
from imm_ident.fitters.core.upstream import defaults
from imm_ident.fitters.core.access import ambient, constant, has_value, value
from imm_ident.fitters.core.estimates import estimate, fit_metrics, param_report
from imm_ident.fitters.core.lmfit_stats import correlation_warnings
from imm_ident.fitters.core.offsets import PooledOffset, ZeroReading, offset_warnings, pool_offsets, runs
from imm_ident.fitters.core.servo_logs import Signals, check_logs, prepare, zero_flow_reading
from imm_ident.fitters.core.signals import despike, grow, odd_window, smooth
from imm_ident.fitters.core.stats import effective_samples_factor

KINDS = ("dry_run", "melt_cushion")


# --------------------------------------------------------------------------------------
# oil compliance helpers (shared with bulk_modulus)
# --------------------------------------------------------------------------------------


def oil_poly(profile: dict[str, Any], cavity: str) -> tuple[float, float, float] | None:
    """beta0, beta1, beta2 of `oil.<cavity>` in the profile, or None when absent."""
    keys = [("oil", cavity, k) for k in ("beta0", "beta1", "beta2")]
    if not all(has_value(profile, k) for k in keys):
        return None
    return tuple(value(profile, k, needed_by="pump") for k in keys)  # type: ignore[return-value]


def priors(profile: dict[str, Any], paths: dict[str, tuple[str, ...]]) -> dict[str, tuple[float, float]]:
    """`fit_volume_balance`'s priors: {name: (value, stderr)} for each profile value of
    `paths` ({name: key path}) that carries a standard error (fitted by an earlier fit).
    A value without one (a data sheet's, a default) is not among them: it stays fixed."""
    out = {}
    for name, path in paths.items():
        node: Any = profile
        try:
            for k in path:
                node = node[k]
            value, err = float(node["value"]), float(node["stderr"])
        except (KeyError, TypeError, ValueError):
            continue
        if math.isfinite(err) and err > 0:
            out[name] = (value, err)
    return out


OIL_PRIORS = {f"{cav}_{k}": ("oil", cav, k) for cav in ("cylinder", "supply_line") for k in ("beta0", "beta1")}
ETA_PRIORS = {k: ("pump", k) for k in ("eta_vol0", "eta_voln")}


def density_ratio(p_abs: np.ndarray, beta: Sequence[float], p0: float) -> np.ndarray:
    """rho(p)/rho(p0) of the liquid oil, eq. (6) of [1] integrated."""
    from imm_ident.models.oil import compressibility_integral

    return np.exp(compressibility_integral(np.maximum(p_abs, 1.0), *beta, p0))


@dataclass
class FlowSamples:
    """Samples of the volume balance of pump, supply line and cylinder (one log).

    `block` numbers consecutive stretches of `t_block` seconds inside the runs where the
    pump delivers or takes oil back; the fit compares the balance summed over each block,
    which turns the pressure derivatives into pressure differences over the block (their
    noise no longer grows with the sample rate). `p_p` is the supply line's pressure the
    balance uses: the cylinder pressure plus the valve drop (13a) when `supply` says so
    (the cylinder transducer is the quieter one), else the pump pressure transducer.
    """

    log: str
    t: np.ndarray
    n: np.ndarray  # pump speed [rev/s], negative when the pump takes oil back
    p_p: np.ndarray  # supply line pressure [Pa abs], offset removed
    p_ci: np.ndarray  # cylinder pressure [Pa abs], offset removed
    dp_p: np.ndarray  # [Pa/s]
    dp_ci: np.ndarray  # [Pa/s]
    q_screw: np.ndarray  # -2 A_ci v_s [m^3/s]
    V_ci: np.ndarray  # 2 (V_ci0 - A_ci x_s) [m^3]
    block: np.ndarray  # block number of each sample
    dt: float
    sigma_p: tuple[float, float]  # white noise of cylinder pressure and of p_p as used [Pa]
    kind: str
    offsets: dict[str, float | None]
    supply: str = "pump_pressure"  # where p_p comes from
    drop_ratio: float | None = None  # measured valve drop / drop of (13a) with the constants
    from_ci: np.ndarray | None = None  # per sample: p_p from the cylinder transducer
    # the supply line's pressure [Pa gauge, offset removed] over the whole log, not
    # smoothed, as the balance takes it: (t, p) for the torque fit
    supply_series: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def starts(self) -> np.ndarray:
        return np.flatnonzero(np.diff(self.block, prepend=-1))

    @property
    def correlated(self) -> bool:
        """p_p comes from the cylinder transducer (somewhere in this log)."""
        return self.supply != "pump_pressure"

    def end_noise(self, Cc: np.ndarray, Cp: np.ndarray) -> np.ndarray:
        """Volume noise [m^3] of the compressions at each sample from the pressure noise:
        one transducer for both volumes where p_p comes from the cylinder's."""
        one = Cc * self.sigma_p[0] + Cp * self.sigma_p[0]
        two = np.hypot(Cc * self.sigma_p[0], Cp * self.sigma_p[1])
        return two if self.from_ci is None else np.where(self.from_ci, one, two)

    def block_runs(self, keep: np.ndarray | None = None) -> list[np.ndarray]:
        """Blocks (indices) in runs of contiguous blocks: the end of one is the start of
        the next, so they share the pressure noise at their common end."""
        st = self.starts
        kb = np.ones(st.size, bool) if keep is None else np.asarray(keep, bool)
        gap = np.ones(st.size, bool)
        if st.size > 1:
            gap[1:] = np.diff(self.t)[st[1:] - 1] > 1.5 * self.dt
        out, cur = [], []
        for k in range(st.size):
            if (gap[k] or not kb[k]) and cur:
                out.append(np.array(cur))
                cur = []
            if kb[k]:
                cur.append(k)
        if cur:
            out.append(np.array(cur))
        return out


def valve_drop_coefficient(profile: dict[str, Any]) -> float | None:
    """k of the valve drop p_p - p_ci = k Q |Q| [Pa s^2/m^6], eq. (13a) fully open, or None."""
    keys = ("constants.valve_contraction", "constants.valve_area")
    if not all(has_value(profile, k) for k in keys):
        return None
    aA = value(profile, keys[0], needed_by="pump") * value(profile, keys[1], needed_by="pump")
    # the density enters the valve drop only; without one, the sourced default
    rho = value(profile, "oil.density", needed_by="pump", default=defaults()["oil.density"].value)
    return rho / (2.0 * aA * aA) if aA > 0 else None


FLOW_CHANNELS = (["screw_position", "cylinder_pressure", "pump_pressure", "pump_speed"], ["screw_velocity", "servo_valve_opening"])
PRESSURES = ("cylinder_pressure", "pump_pressure")


def flow_signals(log: Any, needed_by: str) -> Signals:
    """One log prepared for `flow_samples` (light smoothing: the block sums average)."""
    return prepare(log, *FLOW_CHANNELS, needed_by, t_a=0.005)


def zero_readings(sig: Signals, profile: dict[str, Any]) -> dict[str, ZeroReading | None]:
    """The zero readings of both pressure transducers in one prepared log (dry runs)."""
    x_stop = value(profile, "constants.end_stop_position", needed_by="pump", default=0.0)
    return {ch: zero_flow_reading(sig, ch, x_stop) for ch in PRESSURES}


def pooled_flow_samples(logs: Sequence[Any], profile: dict[str, Any], needed_by: str, **kw: Any) -> tuple[list[FlowSamples], dict[str, PooledOffset], list[str]]:
    """`flow_samples` of several logs with each transducer's zero error pooled over them.

    One sensor, one zero error (`friction.pool_offsets`): the zero readings of all dry
    runs are pooled, and every log (melt cushions, which never show one, included) is
    corrected with the pool's value, unless the readings disagree (then each dry run
    keeps its own and a warning says so). Returns the samples in the order of `logs`,
    the pooled offsets per channel and the warnings.
    """
    sigs = [flow_signals(lg, needed_by) for lg in logs]
    reads = [zero_readings(sg, profile) for sg in sigs]
    pooled: dict[str, PooledOffset] = {}
    warnings: list[str] = []
    for ch in PRESSURES:
        po = pool_offsets([r[ch] for r in reads])
        if po is None:
            warnings.append(f"no zero-flow stretch to take the {ch} offset from; assumed zero")
            continue
        pooled[ch] = po
        warnings.extend(offset_warnings(ch, po, [r[ch] for r in reads]))
    samples = []
    for k, (lg, sg) in enumerate(zip(logs, sigs)):
        offs = {ch: po.per_log[k] for ch, po in pooled.items()}
        samples.append(flow_samples(lg, profile, needed_by, offsets=offs, sig=sg, **kw))
    return samples, pooled, warnings


def supply_metrics(samples: Sequence[FlowSamples]) -> dict[str, float]:
    """How the volume balance took the supply line's pressure: the share of logs where it
    is the cylinder's plus the valve drop (13a), and the measured drop against (13a)."""
    out = {"flow_supply_pressure_from_cylinder": float(np.mean([s.correlated for s in samples]))}
    ratios = [s.drop_ratio for s in samples if s.drop_ratio is not None]
    if ratios:
        out["valve_drop_ratio"] = float(np.median(ratios))
    return out


def flow_samples(
    log: Any,
    profile: dict[str, Any],
    needed_by: str,
    *,
    offsets: dict[str, float],
    n_min: float = 1.0,
    t_block: float = 0.1,
    sig: Signals | None = None,
) -> FlowSamples:
    """The volume-balance samples of one dry run or melt cushion log (pump running).

    `offsets` [Pa]: the pressure transducers' zero errors (pooled over the logs by
    `pooled_flow_samples`; a transducer missing there is taken as zero). `sig` passes the
    log already prepared by `flow_signals`.
    """
    from imm_ident.fitters.segments import noise_sigma
    from imm_ident.models.oil import bulk_modulus

    A = constant(profile, "cylinder_area", needed_by)
    V0 = constant(profile, "cylinder_volume_at_zero", needed_by)
    constant(profile, "supply_line_volume", needed_by)
    constant(profile, "pump_displacement", needed_by)
    p0 = ambient(profile)
    sig = flow_signals(log, needed_by) if sig is None else sig
    offs: dict[str, float | None] = {ch: offsets.get(ch) for ch in PRESSURES}
    # light smoothing only: the block sums below do the averaging
    p_ci = sig.smooth("cylinder_pressure") - (offs["cylinder_pressure"] or 0.0) + p0
    p_pm = sig.smooth("pump_pressure") - (offs["pump_pressure"] or 0.0) + p0
    n = sig.smooth("pump_speed")
    # the screw volume from the position (an encoder): summed over a block it is a
    # position difference, with less noise than a summed velocity signal
    x = sig.smooth("screw_position")
    v = np.gradient(x, sig.dt)
    w50 = odd_window(1.0 / sig.dt, 0.05)
    v_slow = smooth(v, w50, 0, sig.dt)
    n_slow = smooth(n, w50, 0, sig.dt)
    # the pump delivers with the screw not moving back (a pull-back fills the return
    # chamber, which the model leaves out), or it takes oil back from a chamber under
    # pressure (the melt of a cushion pushing the screw back is in the model); no cavitation
    forward = (n_slow > n_min) & (v_slow < 5e-4) & ~grow(v_slow > 1e-3, w50)
    back = (n_slow < -n_min) & (p_ci > p0 + 5e5)
    ok = (forward | back) & (p_ci > p0 - 0.5e5) & (p_pm > p0 - 0.5e5)
    h = sig.window_a
    ok[:h] = False
    ok[-h:] = False
    s_ci, s_pm = noise_sigma(sig.raw["cylinder_pressure"]), noise_sigma(sig.raw["pump_pressure"])
    # the supply line's pressure: the cylinder's plus the drop across the open valve
    # (13a) for the valve flow of the cylinder balance (12), when the profile gives the
    # valve and the cylinder's modulus; its transducer is the quieter one
    k_sv = valve_drop_coefficient(profile)
    cyl = oil_poly(profile, "cylinder")
    p_p, supply, ratio = p_pm, "pump_pressure", None
    if k_sv is not None and cyl is not None:
        Vc = 2.0 * (V0 - A * x)
        q_sv = -2.0 * A * v + Vc / bulk_modulus(p_ci, *cyl) * np.gradient(smooth(p_ci, odd_window(1.0 / sig.dt, 0.01), 0, sig.dt), sig.dt)
        x_sv = np.clip(sig.raw["servo_valve_opening"], 0.05, 1.0) if "servo_valve_opening" in sig.raw else 1.0
        drop = k_sv * q_sv * np.abs(q_sv) / x_sv**2
        # the measured difference confirms the drop where it is clear
        hi = ok & (np.abs(drop) > 5.0 * s_pm)
        if int(hi.sum()) > 100:
            ratio = float(np.dot(drop[hi], (p_pm - p_ci)[hi]) / np.dot(drop[hi], drop[hi]))
        # where the drop is large (fast strokes, the oscillations against the stop) its
        # estimate is less sure than the pump transducer: the measured pump pressure there
        use = np.abs(drop) < max(2.0 * s_pm, 0.2e5)
        p_p, supply, from_ci = np.where(use, p_ci + drop, p_pm), "cylinder_pressure + valve drop (13a)", use
        # the same unsmoothed, for the torque fit (which smooths its signals itself)
        raw_p = np.where(use, sig.raw["cylinder_pressure"] - (offs["cylinder_pressure"] or 0.0) + drop, sig.raw["pump_pressure"] - (offs["pump_pressure"] or 0.0))
    else:
        from_ci = np.zeros(p_ci.size, bool)
        raw_p = sig.raw["pump_pressure"] - (offs["pump_pressure"] or 0.0)
    # on the intervals between samples: differences of pressure and position are exact
    # over an interval, speed and pressures are taken at its middle (trapezoid rule)
    mid = lambda y: 0.5 * (y[:-1] + y[1:])  # noqa: E731
    dp_ci = np.diff(p_ci) / sig.dt
    dp_p = np.diff(p_p) / sig.dt
    v = np.diff(x) / sig.dt
    p_ci, p_p, n, x = mid(p_ci), mid(p_p), mid(n), mid(x)
    from_ci = from_ci[:-1] & from_ci[1:]
    t_mid = mid(sig.t)
    ok = ok[:-1] & ok[1:]
    nb = max(2, int(round(t_block / sig.dt)))
    block = np.full(ok.size, -1)
    k = 0
    for i0, i1 in runs(ok):
        if i1 - i0 < max(2, nb // 4):
            ok[i0:i1] = False
            continue
        idx = np.arange(i0, i1)
        nblk = max(1, (i1 - i0) // nb)
        block[i0:i1] = k + np.minimum((idx - i0) // nb, nblk - 1)
        k += nblk
    return FlowSamples(
        log.name,
        t_mid[ok],
        n[ok],
        p_p[ok],
        p_ci[ok],
        dp_p[ok],
        dp_ci[ok],
        -2.0 * A * v[ok],
        2.0 * (V0 - A * x[ok]),
        block[ok],
        sig.dt,
        (s_ci, s_pm),
        str(log.experiment),
        offs,
        supply,
        ratio,
        from_ci[ok],
        (sig.t, raw_p),
    )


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
    return np.add.reduceat(y, fs.starts) * fs.dt


def flow_metrics(samples: list[FlowSamples], values: dict[str, float], model, keep: np.ndarray, nvarys: int) -> dict[str, float]:
    """rmse [m^3], nrmse, r2 of the consumed volume per block against the pumped one."""
    y, yf = [], []
    for s in samples:
        pump, cons = model(values, s)
        y.append(block_sums(s, cons))
        yf.append(block_sums(s, pump))
    y, yf = np.concatenate(y)[keep], np.concatenate(yf)[keep]
    return fit_metrics(y, yf, nvarys)


def fit_volume_balance(samples: list[FlowSamples], profile: dict[str, Any], *, vary_eta: bool, vary_oil: bool, p_voln: float, eta: tuple[float, float] | None, oil: dict[str, tuple[float, float, float]] | None, needed_by: str, vary: tuple[str, ...] = ("cylinder", "supply_line"), prior: dict[str, tuple[float, float]] | None = None):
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

    Returns (lmfit result, kept blocks, whitened residuals of the kept blocks, model, the
    `core.checks` of the result).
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
        floors.append(2e-4 * Q)
        sig_blocks.append(np.hypot(np.sqrt(2.0) * e[st] / np.maximum(Q, 1e-12), 2e-4))
    sig_all = np.concatenate(sig_blocks)

    def residual(pars, keep=None):
        p = pars.valuesdict()
        out = []
        for s in samples:
            pump, cons = model(p, s)
            Q = block_sums(s, pump)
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
    best, best_c = None, np.inf
    for st_ in starts:
        r = lmfit.minimize(residual, st_, method="least_squares", loss="soft_l1", f_scale=2.0)
        c = float(np.sum(np.sqrt(1.0 + residual(r.params) ** 2 / 4.0)))
        if c < best_c:
            best, best_c = r, c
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
            d = block_sums(s, pump) - block_sums(s, cons)
            out.extend(solve_triangular(L, d[g], lower=True) for g, L in mats)
        return np.r_[np.concatenate(out) if out else np.zeros(0), prior_residual(p)]

    final = lmfit.minimize(residual_gls, best.params, method="leastsq")
    resid = residual_gls(final.params)[: -len(prior) or None]
    # the fit's judgement of itself: on the whitened residuals, against the starts
    checks = lmfit_checks(final, residual_gls, what="volume balance per block", starts=starts, sign=-1.0)
    return final, keep, resid, model, checks


# --------------------------------------------------------------------------------------
# dead time
# --------------------------------------------------------------------------------------


def dead_time(log: Any, *, max_delay: float = 0.1) -> tuple[float, float, float, dict[str, Any]]:
    """t_dt [s], its stderr and the rms speed error [rev/s] of one log (speed vs setpoint)."""
    from scipy.optimize import minimize_scalar

    n = log["pump_speed"]
    nd = log["pump_speed_setpoint"]
    t = n.t
    y = n.values
    dt = float(np.median(np.diff(t)))
    # coarse: cross-correlation of the derivatives on a uniform grid
    tg = np.arange(max(t[0], nd.t[0]), min(t[-1], nd.t[-1]), dt)
    if tg.size < 100:
        raise FitFailed("pump: too few samples of pump_speed and pump_speed_setpoint overlap for the dead time", path=log.path)
    ya = np.gradient(smooth(np.interp(tg, t, y), 5, 0, dt), dt)
    yb = np.gradient(np.interp(tg, nd.t, nd.values), dt)
    k = int(round(max_delay / dt))
    nfft = 1 << int(np.ceil(np.log2(2 * ya.size)))
    cc = np.fft.irfft(np.fft.rfft(ya, nfft) * np.conj(np.fft.rfft(yb, nfft)), nfft)[: k + 1]  # lags 0..k
    lag0 = float(np.argmax(cc)) * dt

    def sse(tau, mask=None):
        r = y - np.interp(t - tau, nd.t, nd.values)
        if mask is not None:
            r = r[mask]
        return float(np.dot(r, r))

    inside = (t - max_delay > nd.t[0]) & (t < nd.t[-1])
    mask = inside
    tau = lag0
    for _ in range(2):
        sol = minimize_scalar(lambda s: sse(s, mask), bounds=(max(0.0, tau - 2 * dt), tau + 2 * dt), method="bounded", options={"xatol": 1e-7})
        tau = float(sol.x)
        r = y - np.interp(t - tau, nd.t, nd.values)
        sig = 1.4826 * float(np.median(np.abs(r[inside] - np.median(r[inside])))) or 1e-9
        mask = inside & (np.abs(r) < 6 * sig)  # speed or torque limits: the loop does not track there
    r = (y - np.interp(t - tau, nd.t, nd.values))[mask]
    slope = np.interp(t - tau, nd.t, np.gradient(nd.values, nd.t))[mask]
    s2 = float(np.dot(r, r)) / max(1, r.size - 1)
    info = effective_samples_factor(r)
    den = float(np.dot(slope, slope))
    err = math.sqrt(s2 / den * info) if den > 0 else float("nan")
    return tau, err, math.sqrt(s2), {"t": t, "n": y, "t_sp": nd.t, "n_sp": nd.values, "excitation": float(np.max(np.abs(slope))) if slope.size else 0.0}


# --------------------------------------------------------------------------------------
# torque
# --------------------------------------------------------------------------------------


@dataclass
class TorqueSamples:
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


class PumpFitter:
    """Dead time, volumetric efficiency (8), inertia and friction (10)-(11), eta_hm (9)."""

    subsystem = "pump"
    experiments = KINDS

    def __init__(self, *, n_min: float = 1.0, n_still: float = 0.5, eta_hm_max_stderr: float = 0.005, lead_gain: float = 0.05) -> None:
        self.n_min = n_min
        self.lead_gain = lead_gain  # relative drop of the torque loss a torque lead must bring
        self.eta_hm_max_stderr = eta_hm_max_stderr  # knots less sure than this are left out
        self.n_still = n_still

    def fit(self, logs: Sequence[Any], profile: dict[str, Any]) -> FitResult:
        check_logs(logs, KINDS, "pump")
        p0 = ambient(profile)
        V_th = constant(profile, "pump_displacement", "pump")
        warnings: list[str] = []
        params: dict[str, Estimate] = {}
        curves: dict[str, CurveEstimate] = {}
        corr: dict[tuple[str, str], float] = {}
        metrics: dict[str, float] = {}
        segments: list[Segment] = []
        plot: dict[str, Any] = {}
        checks: list[Check] = []
        uses = ["constants.pump_displacement", "constants.cylinder_area", "constants.cylinder_volume_at_zero", "constants.supply_line_volume"]

        # 1. dead time ------------------------------------------------------------------
        with_sp = [lg for lg in logs if "pump_speed_setpoint" in lg and "pump_speed" in lg]
        if with_sp:
            est = [dead_time(lg) for lg in with_sp]
            w = np.array([1.0 / e[1] ** 2 if np.isfinite(e[1]) and e[1] > 0 else 0.0 for e in est])
            taus = np.array([e[0] for e in est])
            tau = float(np.sum(w * taus) / np.sum(w)) if w.sum() > 0 else float(np.mean(taus))
            err = float(1.0 / math.sqrt(w.sum())) if w.sum() > 0 else None
            if len(est) > 1 and err is not None:
                # logs that disagree beyond their error bars: take the scatter instead
                err = max(err, float(np.std(taus, ddof=1) / math.sqrt(len(taus))))
            params["dead_time"] = estimate(tau, "s", err, False)
            metrics["dead_time_rms_speed_error"] = float(np.mean([e[2] for e in est]))
            plot["dead_time"] = (tau, est[0][3])
            uses += ["pump_speed", "pump_speed_setpoint"]
        else:
            warnings.append("no log has pump_speed_setpoint and pump_speed: dead_time not fitted")

        # 2. volumetric efficiency ------------------------------------------------------
        # one zero error per transducer, pooled over the dry runs (the cushions never
        # show one); each log's own scatters with the noise over its short rest
        all_samples, pooled, w_off = pooled_flow_samples(logs, profile, "pump", n_min=self.n_min)
        warnings.extend(w_off)
        mean_off = {k: po.value for k, po in pooled.items()}
        for k, po in pooled.items():
            metrics[f"{k}_offset"] = po.value
            metrics[f"{k}_offset_stderr"] = po.stderr
        samples = [s for s in all_samples if s.t.size > 10]
        if not samples:
            raise FitFailed("pump: no samples with the pump delivering (pump_speed > 1 rev/s) in the logs")
        oil = {c: oil_poly(profile, c) for c in ("cylinder", "supply_line")}
        vary_oil = any(v is None for v in oil.values())
        if not vary_oil:
            uses += ["oil.cylinder", "oil.supply_line"]
        elif oil["cylinder"] is not None:
            uses.append("oil.cylinder")
        p_max = max(float(np.max(s.p_p)) for s in samples)
        if has_value(profile, "pump.p_voln"):
            p_voln = value(profile, "pump.p_voln", needed_by="pump")
            p_voln_given = True
            uses.append("pump.p_voln")
        else:
            p_voln = p_max
            p_voln_given = False
        # only the moduli the profile lacks are fitted alongside (a given cylinder modulus
        # stays given: against the end stop only the sum of the two compliances shows)
        # a fitted modulus (on the dry runs, `fit bulk-modulus`) is no exact value: its
        # error goes into eta_voln, with which the supply line's compliance trades off at
        # the end stop (issue 19: beta1 = 2.43 +/- 0.43 against 4 moved eta_voln by seven
        # of its standard errors when taken as exact)
        prior = priors(profile, OIL_PRIORS)
        if prior:
            warnings.append("the profile's fitted oil moduli (" + ", ".join(k.replace("_beta", ".beta") for k in prior) + ") fitted again alongside eta_vol, each held to its value within its stderr")
        final, keep, resid, model, vb_checks = fit_volume_balance(
            samples, profile, vary_eta=True, vary_oil=vary_oil, p_voln=p_voln, eta=None, oil={k: v for k, v in oil.items() if v is not None}, needed_by="pump",
            vary=tuple(k for k, v in oil.items() if v is None) or ("cylinder", "supply_line"), prior=prior,
        )
        names = [n for n, p in final.params.items() if p.vary]
        infl = effective_samples_factor(resid)
        rep = param_report(final, names, infl)
        errs, c2, atb = rep.stderr, rep.correlations, rep.at_bound
        corr.update({k: v for k, v in c2.items() if k[0].startswith("eta") and k[1].startswith("eta")} if not vary_oil else c2)
        supply = sorted({s.supply for s in samples})
        metrics.update(supply_metrics(samples))
        # the measured pump-cylinder pressure difference against the valve drop (13a)
        if abs(metrics.get("valve_drop_ratio", 1.0) - 1.0) > 0.2:
            warnings.append(f"the measured pressure drop across the open valve is {metrics['valve_drop_ratio']:.2f} times that of (13a) with constants.valve_contraction and valve_area: check them (the supply line's pressure is taken as the cylinder's plus that drop)")
        if vary_oil:
            # the moduli fitted alongside are reported, not written (`imm-ident fit
            # bulk-modulus` writes the oil section)
            vals = final.params.valuesdict()
            fitted = [c for c in ("cylinder", "supply_line") if oil[c] is None]
            for cav in fitted:
                for k in ("beta0", "beta1"):
                    nm = f"{cav}_{k}"
                    metrics[f"{cav}.{k}"] = float(vals[nm])
                    if errs.get(nm) is not None:
                        metrics[f"{cav}.{k}.stderr"] = float(errs[nm])
            txt = "; ".join(
                f"oil.{cav}: beta0 = {vals[cav + '_beta0']:.4g} Pa" + (f" +/- {errs[cav + '_beta0']:.2g}" if errs.get(cav + "_beta0") else "")
                + f", beta1 = {vals[cav + '_beta1']:.3g}" + (f" +/- {errs[cav + '_beta1']:.2g}" if errs.get(cav + "_beta1") else "")
                for cav in fitted
            )
            warnings.append(f"profile lacks {' and '.join('oil.' + c for c in fitted)}: fitted jointly with eta_vol (linear in pressure), not written (`imm-ident fit bulk-modulus` writes the oil section): {txt}")
            if "eta_voln" in names and "supply_line_beta1" in names and ("eta_voln", "supply_line_beta1") in c2:
                metrics["corr_eta_voln_supply_line_beta1"] = float(c2[("eta_voln", "supply_line_beta1")])
        uses.append("pump_pressure" if supply == ["pump_pressure"] else "constants.valve_contraction, constants.valve_area (valve drop (13a))")
        for nme in ("eta_vol0", "eta_voln"):
            params[nme] = estimate(final.params[nme].value, "1", errs[nme], nme in atb)
        params["p_voln"] = Estimate(p_voln, "Pa", None, "given" if p_voln_given else "put at the highest pump pressure reached; eq. (8) has only two free parameters")
        if (p_max - p0) < 0.3 * (p_voln - p0):
            warnings.append(f"too little excitation for eta_voln: the pump pressure reaches only {(p_max - p0) / 1e5:.3g} bar of p_voln = {(p_voln - p0) / 1e5:.3g} bar")
        hi = sum(int(np.sum(s.p_p - p0 > 0.5 * (p_max - p0))) for s in samples)
        if hi < 50:
            warnings.append("few samples with flow at high pressure: eta_voln is poorly determined (add melt_cushion logs)")
        for nme in atb:
            warnings.append(f"{nme} is at a bound of the fit ({final.params[nme].value:.4g})")
        fm = flow_metrics(samples, final.params.valuesdict(), model, keep, len(names))
        checks.extend(vb_checks)
        metrics.update({f"flow_{k}": fm[k] for k in ("rmse", "nrmse", "r2")})
        metrics["flow_blocks"] = int(resid.size)
        metrics["flow_chi2_reduced"] = float(np.sum(resid**2) / max(1, resid.size - len(names)))
        plot["flow"] = (samples, final.params.valuesdict(), p_voln, model)
        for s in samples:
            for i0, i1 in runs(np.diff(s.t, prepend=s.t[0]) < 0.01):
                if i1 - i0 > 20:
                    segments.append(Segment(s.log, float(s.t[i0]), float(s.t[i1 - 1]), "pump delivering (volume balance)"))

        # 3. torque ---------------------------------------------------------------------
        with_tq = [lg for lg in logs if "motor_torque" in lg]
        if with_tq:
            series = {id(lg): fs.supply_series for lg, fs in zip(logs, all_samples)}

            def make(lead: float) -> list[TorqueSamples]:
                return [torque_samples(lg, profile, {"pump_pressure": mean_off.get("pump_pressure")}, supply=series.get(id(lg)), lead=lead) for lg in with_tq]

            dt_tq = float(np.median([np.median(np.diff(lg["motor_torque"].t)) for lg in with_tq]))
            lead = self._torque_lead(make, V_th, dt_tq)
            metrics["torque_lead"] = lead
            ts = make(lead)
            uses.append("motor_torque")
            tq = self._fit_torque(ts, V_th, params, curves, corr, metrics, warnings, checks)
            plot["torque"] = tq
        else:
            warnings.append("no log has motor_torque: inertia, d_c_mot, d_v_mot and eta_hm not fitted")

        warnings.extend(correlation_warnings(corr))
        if "torque_r2" in metrics:
            metrics.setdefault("r2", metrics["torque_r2"])
        # the headline figures: the torque fit when there is one, else the volume balance
        for k in ("rmse", "nrmse", "r2"):
            metrics.setdefault(k, metrics.get(f"torque_{k}", metrics[f"flow_{k}"]))
        metrics["n_samples"] = int(sum(s.t.size for s in samples))
        return judge(FitResult(
            subsystem="pump",
            section=("pump",),
            params=params,
            curves=curves,
            method="dead time: least squares of n_p(t) - n_p^d(t - t_dt); eta_vol (8): volume balance (7), (12), (14); J_p, d_c_mot, d_v_mot, eta_hm: drive torque (9)-(11); lmfit",
            metrics=metrics,
            correlations=corr,
            warnings=tuple(warnings),
            segments=tuple(segments),
            uses=tuple(dict.fromkeys(uses)),
            ok=bool(params),
            plot_data=plot,
        ), checks)

    def _torque_design(self, ts: list[TorqueSamples], V_th: float, knots: np.ndarray | None = None):
        """The linear model of (10): design matrix, torque, usable samples, knots, hats."""
        if knots is None:
            dp_max = max(float(np.percentile(s.dp, 99.5)) for s in ts)
            # below the lowest pressures reached the torque (9) says nothing of eta_hm
            dp_all = np.concatenate([s.dp[np.abs(s.n) > self.n_still] for s in ts])
            dp_lo = max(0.0, float(np.percentile(dp_all, 1.0))) if dp_all.size else 0.0
            knots = _knots(dp_lo, max(dp_max, dp_lo + 1e5))
        tau = np.concatenate([s.tau for s in ts])
        n = np.concatenate([s.n for s in ts])
        dn = np.concatenate([s.dn for s in ts])
        dp = np.concatenate([s.dp for s in ts])
        # at standstill the Coulomb term sgn(n_p) d_c_mot (11) is undefined (static
        # friction) and the sign of a noisy speed is random: leave those samples out
        ok = np.isfinite(tau) & np.isfinite(n) & np.isfinite(dp) & (np.abs(n) > self.n_still)
        # hat functions of the knots: V_th dp / (2 pi eta_hm(dp)) = sum_k w_k phi_k(dp) V_th dp / (2 pi)
        phi = np.empty((dp.size, knots.size))
        dpc = np.clip(dp, knots[0], knots[-1])
        for k in range(knots.size):
            e = np.zeros(knots.size)
            e[k] = 1.0
            phi[:, k] = np.interp(dpc, knots, e)
        X = np.column_stack([2 * math.pi * dn, np.sign(n), n, phi * (V_th * dp / (2 * math.pi))[:, None]])  # eqs. (9)-(11)
        return X, tau, ok, knots, phi, n, dn, dp

    def _torque_lead(self, make, V_th: float, dt: float) -> float:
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

        X, tau, ok, knots, *_ = self._torque_design(make(0.0), V_th)
        s0 = _huber(X[ok], tau[ok])[2]

        def loss(X, y, ok) -> float:
            _, r, _ = _huber(X[ok], y[ok], iterations=4)
            z = np.abs(r) / (1.345 * s0)
            return float(np.sum(np.where(z <= 1.0, 0.5 * z * z, z - 0.5)))

        def cost(lead: float) -> float:
            return loss(*self._torque_design(make(lead), V_th, knots)[:3])

        sol = minimize_scalar(cost, bounds=(0.0, dt), method="bounded", options={"xatol": 1e-3 * dt})
        if sol.fun > (1.0 - self.lead_gain) * loss(X, tau, ok):
            return 0.0
        return float(sol.x)

    def _fit_torque(self, ts: list[TorqueSamples], V_th, params, curves, corr, metrics, warnings, checks):
        """Eq. (10) rearranged is linear in J_p, d_c_mot, d_v_mot and in 1/eta_hm at the
        knots (1/eta_hm interpolated linearly between them): a linear lmfit model."""
        import lmfit

        X, tau, ok, knots, phi, n, dn, dp = self._torque_design(ts, V_th)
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
            params[nme] = estimate(final.params[nme].value, unit, errs[nme], nme in atb)
            if nme in atb:
                warnings.append(f"{nme} is at a bound of the fit ({final.params[nme].value:.4g})")
        # knots the pressures reached do not support are left out
        y = np.array([final.params[f"eta_hm_{k}"].value for k in range(knots.size)])
        ye = [errs[f"eta_hm_{k}"] for k in range(knots.size)]
        support = np.array([float(np.sum(phi[keep, k] * (dp[keep] > 0.02 * knots[-1]))) for k in range(knots.size)])
        good = [k for k in range(knots.size) if ye[k] is not None and ye[k] < self.eta_hm_max_stderr and support[k] > 20 and f"eta_hm_{k}" not in atb]
        if len(good) < knots.size:
            warnings.append(f"eta_hm: {knots.size - len(good)} of {knots.size} knots not determined by these logs (stderr above {self.eta_hm_max_stderr:g}, too few samples near them, or at a bound); left out")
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

        return {"ts": ts, "params": None, "knots": knots, "keep": keep, "model": model, "tau": tau, "n": n, "dn": dn, "dp": dp}

    # ----------------------------------------------------------------------------------
    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        from imm_ident.plotting import pyplot, save

        plt = pyplot()

        pdata = result.plot_data or {}
        out: list[Path] = []
        outdir = Path(outdir)
        if "dead_time" in pdata:
            tau, d = pdata["dead_time"]
            fig, (ax, axr) = plt.subplots(2, 1, figsize=(9, 6), sharex=True, height_ratios=[3, 1])
            ax.plot(d["t_sp"], d["n_sp"], color="0.6", lw=1, label="setpoint n_p^d")
            ax.plot(d["t_sp"] + tau, d["n_sp"], "C1", lw=1, label=f"setpoint delayed by t_dt = {1e3 * tau:.3f} ms")
            ax.plot(d["t"], d["n"], "C0.", ms=1, label="measured n_p")
            ax.set_ylabel("pump speed [rev/s]")
            ax.legend(fontsize=8)
            axr.plot(d["t"], d["n"] - np.interp(d["t"] - tau, d["t_sp"], d["n_sp"]), "C0.", ms=1)
            axr.set_ylabel("residual [rev/s]")
            axr.set_xlabel("time [s]")
            out.append(save(fig, outdir, "pump_dead_time"))
        if "flow" in pdata:
            samples, p, p_voln, model = pdata["flow"]
            fig, (ax, axr) = plt.subplots(2, 1, figsize=(9, 6), height_ratios=[3, 1])
            p0 = 101325.0
            from imm_ident.models.pump import volumetric_efficiency

            for s in samples:
                # per block: the efficiency the consumed volume asks for, against the block's mean pressure
                pump, cons = model(p, s)
                eta_s = volumetric_efficiency(s.p_p, p0, p["eta_vol0"], p["eta_voln"], p_voln)
                Q0 = block_sums(s, pump / eta_s)
                p_b = block_sums(s, s.p_p) / block_sums(s, np.ones_like(s.p_p))
                ax.plot((p_b - p0) / 1e5, block_sums(s, cons) / Q0, "o", ms=3, label=f"{s.log} ({s.kind})")
                Q = block_sums(s, pump)
                axr.plot(s.t[s.starts], (Q - block_sums(s, cons)) / Q, "o", ms=3)
            pg = np.linspace(p0, max(float(np.max(s.p_p)) for s in samples), 200)
            ax.plot((pg - p0) / 1e5, volumetric_efficiency(pg, p0, p["eta_vol0"], p["eta_voln"], p_voln), "k", lw=2, label="eq. (8) fitted")
            ax.set_xlabel("pump pressure [bar gauge]")
            ax.set_ylabel("volumetric efficiency [1]")
            ax.set_ylim(0.85, 1.01)
            ax.set_title("volume balance per 0.1 s block (markers) and eq. (8)", fontsize=9)
            ax.legend(fontsize=7)
            axr.set_xlabel("time of the block [s]")
            axr.set_ylabel("rel. volume residual")
            out.append(save(fig, outdir, "pump_volumetric_efficiency"))
        if "torque" in pdata:
            tq = pdata["torque"]
            fig, (ax, axr) = plt.subplots(2, 1, figsize=(9, 6), height_ratios=[3, 1])
            ts = tq["ts"][0]
            mod = tq["model"](tq["params"], ts.n, ts.dn, ts.dp)
            ax.plot(ts.t, ts.tau, "C0.", ms=1, label=f"measured motor_torque ({ts.log})")
            ax.plot(ts.t, mod, "C1", lw=1, label="eq. (10) with (9), (11) fitted")
            ax.set_ylabel("torque [N m]")
            ax.legend(fontsize=8)
            axr.plot(ts.t, ts.tau - mod, "C0.", ms=1)
            axr.set_ylabel("residual [N m]")
            axr.set_xlabel("time [s]")
            out.append(save(fig, outdir, "pump_torque"))
            if "eta_hm" in result.curves:
                c = result.curves["eta_hm"]
                fig, ax = plt.subplots(figsize=(7, 4))
                ax.errorbar(np.array(c.x) / 1e5, c.y, yerr=c.y_stderr, fmt="o-", capsize=3, label="eta_hm knots fitted")
                ax.set_xlabel("pressure rise p_p - p_t [bar]")
                ax.set_ylabel("hydromechanic efficiency [1]")
                ax.legend(fontsize=8)
                out.append(save(fig, outdir, "pump_eta_hm"))
        return out
