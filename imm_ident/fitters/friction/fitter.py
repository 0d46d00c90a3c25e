"""`imm-ident fit friction`: cylinder friction (2) of the servo-pump machine from dry runs.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

On a dry run the barrel is empty, so p_ac = p0 and F_fr,s = 0, and the force balance (1)
with the momentum balance (5) gives the friction force from measured signals:

    F_fr = -2 A_ci (p_ci - p0) - m_s dv_s/dt        (1) and (5) of [1], gauge p_ci

which is fitted with F_fr,c(v_s) of eq. (2). Only the injection strokes (v_s < 0, the
screw off the end stop) are used; pull-back strokes, rest and the end-stop phase are left
out, and the inertia term is kept where the velocity changes. A constant offset of the
cylinder pressure sensor is taken from the zero-flow stretches (screw at rest away from
the end stop, pump standing), where the true gauge pressure is zero: with v_s = 0 the
friction (2) vanishes and any pressure would accelerate the screw.

The valve machine's friction is `imm_ident.fitters.friction_valve` (the registry picks it by drive).

This module is the fit; `strokes` makes its samples, `plots` its figures.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import FitFailed
from imm_ident.fitters.base import Estimate, FitResult, Segment
from imm_ident.fitters.core.access import constant
from imm_ident.fitters.core.checks import Check, at_bound, better_than_constant, better_than_start, finite, groups_unbiased, judge, pushed_to_bound, share_kept, unbiased
from imm_ident.fitters.core.estimates import estimate, fit_metrics, param_report
from imm_ident.fitters.core.lmfit_stats import correlation_warnings
from imm_ident.fitters.core.offsets import offset_warnings, pool_offsets
from imm_ident.fitters.core.servo_logs import check_logs
from imm_ident.fitters.core.stats import effective_samples_factor, group_weights
from imm_ident.fitters.friction.plots import FrictionFigure, plot_friction
from imm_ident.fitters.friction.strokes import UNITS, Plateau, StrokeData, balanced_subsample, linear_fit, on_plateau, overlap_offset, plateau_index, plateau_line, stroke_samples
from imm_ident.fitters.core.multistart import best_of
from imm_ident.fitters.core.sensitivity import from_lmfit

__all__ = ["FrictionFitter"]


class FrictionFitter:
    """Cylinder friction (2) of the servo-pump machine from dry runs."""

    subsystem = "friction"
    experiments = ("dry_run",)

    def __init__(self, *, v_move: float = 1e-3, outlier_sigma: float = 5.0) -> None:
        self.v_move = v_move
        self.outlier_sigma = outlier_sigma

    # ----------------------------------------------------------------------------------
    def fit(self, logs: Sequence[Any], profile: dict[str, Any]) -> FitResult:
        import lmfit

        check_logs(logs, ("dry_run",), "friction")
        warnings: list[str] = []
        data: list[StrokeData] = []
        for log in logs:
            data.append(stroke_samples(log, profile, v_move=self.v_move))
            if not data[-1].info.strokes:
                warnings.append(f"{log.name}: no injection stroke found (v_s < 0 for 0.1 s off the end stop)")
        # one sensor, one zero error: the zero readings of all logs pooled (each log's
        # own scatters with the noise over its short rest, and differing offsets of logs
        # at different speeds go into d_v and d_q); logs without one take the pool's
        infos = [d.info for d in data]
        pooled = pool_offsets([i.reading for i in infos])
        overlap: dict[int, float] = {}  # log -> stderr [Pa] of a zero taken from shared speeds
        if pooled is not None:
            A_ci = constant(profile, "cylinder_area", "friction")
            data = [d.shifted(2.0 * A_ci * off) for d, off in zip(data, pooled.per_log)]
            anchored = [k for k, i in enumerate(infos) if i.reading is not None]
            ref = None
            if len(anchored) < len(logs):
                # logs without a standstill: eq. (2) from the logs with one, and the speeds
                # they share tell each other log's zero
                ref = self.fit([logs[j] for j in anchored], profile)
                v_ref = np.concatenate([np.abs(data[j].v) for j in anchored])
            for k, (log, info) in enumerate(zip(logs, infos)):
                if info.reading is not None:
                    continue
                est = overlap_offset(data[k], ref.plot_data.values, (float(v_ref.min()), float(v_ref.max()))) if ref is not None and ref.ok else None
                if est is not None:  # and the reference curve's own error (its d_c's, the pool's share in it)
                    est = (est[0], math.hypot(est[1], ref.params["d_c"].stderr or 0.0))
                if est is not None and abs(est[0]) > 3.0 * est[1]:
                    data[k] = data[k].shifted(-est[0])
                    overlap[k] = est[1] / (2.0 * A_ci)
                    zero = pooled.per_log[k] - est[0] / (2.0 * A_ci)
                    warnings.append(
                        f"{log.name}: no standstill; its cylinder_pressure zero from its forces against eq. (2) of the logs that have one, at the speeds it shares with them: "
                        f"{zero / 1e5:+.3f} +/- {overlap[k] / 1e5:.3f} bar, {abs(est[0]) / est[1]:.3g} sigma from the others' {pooled.value / 1e5:+.3f} bar: this log is corrected with it"
                    )
                else:
                    how = "" if est is None else f" (the speeds it shares with the others agree with it within {est[1] / (2e5 * A_ci):.3f} bar)"
                    warnings.append(f"{log.name}: no standstill (screw at rest off the end stop) to take the cylinder-pressure offset from; used that of the other logs{how}")
            warnings.extend(offset_warnings("cylinder_pressure", pooled, [i.reading for i in infos]))
        v = np.concatenate([d.v for d in data]) if data else np.empty(0)
        F = np.concatenate([d.force for d in data]) if data else np.empty(0)
        plateaus = [pl for d in data for pl in d.plateaus]
        if v.size < 20:
            raise FitFailed("friction: no usable injection-stroke samples in the logs (need v_s < 0 off the end stop)")

        # --- starts: variable projection over v_t0 (d_v, d_q, d_c are linear) ---------
        vmax = float(np.max(np.abs(v)))
        fmax = float(np.max(np.abs(F))) or 1.0
        # v_t0 between a thousandth and half of the fastest speed logged: scales with the machine
        grid = np.geomspace(1e-3 * vmax, 0.5 * vmax, 40)
        costs = []
        # the robust search runs on a subsample; the final fit uses every sample
        sub = balanced_subsample(v, 3000)
        vs_, Fs_ = v[sub], F[sub]
        # no zero-flow stretch in any log: the sensor's zero error becomes a free force
        # offset c = -2 A_ci offset, kept only if the strokes determine it
        free_offset = pooled is None
        for vt in grid:
            coef, c = linear_fit(vs_, Fs_, vt, const=free_offset)
            costs.append((c, vt, coef))
        costs.sort(key=lambda r: r[0])
        # three starts: the best of the grid, a start from the plateaus alone (a straight
        # line through their mean forces, F = d_v v - d_c for v < 0, whatever the size of
        # the machine) at its v_t0, and the best grid point a factor 1.6 or more away in v_t0
        starts = [costs[0]]
        line = plateau_line(plateaus)
        if line is not None:
            starts.append((np.inf, costs[0][1], np.array([line[0], 0.0, line[1], 0.0])))
        starts += [r for r in costs[1:] if abs(math.log(r[1] / costs[0][1])) > 0.5][: 3 - len(starts)]

        from imm_ident.models.friction import cylinder_friction

        def residual(pars, vv, FF):
            p = pars.valuesdict()
            return FF - cylinder_friction(vv, p["d_v"], p["d_q"], p["d_c"], p["v_t0"]) - p["force_offset"]  # eq. (2)

        def jacobian(pars, vv, FF):
            p = pars.valuesdict()
            z = vv / p["v_t0"]
            th = np.tanh(z)
            # d(residual)/d(d_v, d_q, d_c, v_t0[, force_offset]), the varying parameters in order
            cols = [vv, vv * np.abs(vv), th, p["d_c"] * (1.0 - th * th) * (-z / p["v_t0"])]
            if pars["force_offset"].vary:
                cols.append(np.ones_like(vv))
            return -np.column_stack(cols)

        def make_params(coef, vt):
            pars = lmfit.Parameters()
            # bounds from the data's own scales: no term may exceed a hundred times the
            # largest force logged at the fastest speed logged
            pars.add("d_v", value=min(max(coef[0], 1e-6 * fmax / vmax), 10 * fmax / vmax), min=0.0, max=100 * fmax / vmax)
            pars.add("d_q", value=min(max(coef[1], 1e-6 * fmax / vmax**2), 10 * fmax / vmax**2), min=0.0, max=100 * fmax / vmax**2)
            pars.add("d_c", value=min(max(coef[2], 1e-6 * fmax), 10 * fmax), min=0.0, max=100 * fmax)
            pars.add("v_t0", value=vt, min=1e-4 * vmax, max=vmax)
            pars.add("force_offset", value=float(coef[3]) if free_offset else 0.0, vary=free_offset)
            return pars

        scale = float(np.median(np.abs(F - np.median(F)))) or 1.0
        f_scale = 0.05 * scale
        def robust_cost(r):
            z = (residual(r.params, vs_, Fs_) / f_scale) ** 2
            return float(np.sum(2.0 * (np.sqrt(1.0 + z) - 1.0)))  # soft_l1 of scipy

        start_params = []

        def run(start):
            _, vt, coef = start
            start_params.append(make_params(coef, vt))
            return lmfit.minimize(residual, start_params[-1], args=(vs_, Fs_), method="least_squares", loss="soft_l1", f_scale=f_scale)

        best, _ = best_of(starts, run, cost=robust_cost)
        # outliers out, then a plain least-squares fit for the covariance
        res0 = residual(best.params, v, F)
        # each log's plateaus and its transients against their own scatter about their own
        # median (a level of a whole log is the checks' business): on a plateau
        # the force is the pressure's noise alone, in a transient also the inertia term's
        # (a second derivative of the position); one scale for both, set by the long quiet
        # plateaus, would call every transient an outlier
        group = np.concatenate([2 * k + on_plateau(d) for k, d in enumerate(data)])
        keep = np.ones(v.size, bool)
        for g in np.unique(group):
            m = group == g
            centre = float(np.median(res0[m]))
            sigma = 1.4826 * float(np.median(np.abs(res0[m] - centre))) or 1.0
            keep[m] = np.abs(res0[m] - centre) < self.outlier_sigma * sigma
        n_out = int((~keep).sum())
        # the final fit weighted per plateau (and per log's transients): each one's mean
        # force is known to its scatter over its effective samples plus a spread between
        # plateaus (core.stats.group_weights); by sample count a long slow plateau of one
        # 2 kHz log decided d_v and d_q alone (zoo-1-044: d_q -31 %, 3 of its errors)
        plateau_of = np.concatenate([plateau_index(d) + 1000 * k for k, d in enumerate(data)])[keep]
        sw = np.ones(int(keep.sum()))

        def wresidual(pars, vv, FF):
            return residual(pars, vv, FF) * sw

        def wjacobian(pars, vv, FF):
            return jacobian(pars, vv, FF) * sw[:, None]

        # the plateaus and the transients (whose levels carry the inertia term's errors
        # too) each with their own spread between groups
        transient = plateau_of % 1000 == 0
        final = best
        for _ in range(3):
            r_k = residual(final.params, v[keep], F[keep])
            weights = np.empty(r_k.size)
            weights[~transient], tau2 = group_weights(r_k[~transient], plateau_of[~transient], sum(final.params[n].vary for n in final.params))
            weights[transient], tau2_t = group_weights(r_k[transient], plateau_of[transient], 0)
            sw = np.sqrt(weights)
            final = lmfit.minimize(wresidual, final.params, args=(v[keep], F[keep]), method="leastsq", Dfun=wjacobian, scale_covar=False)
        fitted_offset = None
        if free_offset:
            A_ci = constant(profile, "cylinder_area", "friction")
            e_c = final.params["force_offset"].stderr
            c_dc = (final.params["force_offset"].correl or {}).get("d_c", 1.0)
            if e_c is not None and np.isfinite(e_c) and e_c / (2 * A_ci) < 1e4 and abs(c_dc) < 0.995:
                fitted_offset = (-final.params["force_offset"].value / (2 * A_ci), e_c / (2 * A_ci))
                warnings.append(
                    f"cylinder-pressure offset fitted as a free parameter (no zero-flow stretch): {fitted_offset[0] / 1e5:+.3f} +/- {fitted_offset[1] / 1e5:.3f} bar"
                )
            else:
                pars = final.params.copy()
                pars["force_offset"].set(value=0.0, vary=False)
                final = lmfit.minimize(wresidual, pars, args=(v[keep], F[keep]), method="leastsq", Dfun=wjacobian, scale_covar=False)
                warnings.append("no log has a zero-flow stretch and the strokes do not determine a pressure offset: taken as zero; a sensor offset would go into d_c")
        resid = residual(final.params, v[keep], F[keep])
        inflate = effective_samples_factor(resid)
        names = ["d_v", "d_q", "d_c", "v_t0"]
        rep = param_report(final, names)  # the weights carry the correlated scatter
        errs, corr, atb = dict(rep.stderr), rep.correlations, rep.at_bound
        vals = {n: float(final.params[n].value) for n in names}
        if pooled is not None:
            # the pressure offset's own error moves the force of a log as a whole: its
            # share of each parameter's variance, by the linearised fit (J^+ of the shift)
            src = np.concatenate([np.full(d.v.size, k) for k, d in enumerate(data)])[keep]
            J = -wjacobian(final.params, v[keep], F[keep])[:, :4]
            readings = [i.reading for i in infos]
            own = {k: readings[k].stderr for k in range(len(infos)) if pooled.own_reading(k, readings)} | overlap
            # the logs sharing the pool's offset move together; each log with its own alone
            groups = [~np.isin(src, list(own))] + [src == k for k in own]
            sig_o = [pooled.stderr] + list(own.values())
            add = np.zeros(4)
            for g, so in zip(groups, sig_o):
                if g.any():
                    sens = np.linalg.lstsq(J, g * sw, rcond=None)[0]
                    add += (sens * 2.0 * A_ci * so) ** 2
            for j, n in enumerate(names):
                if errs[n] is not None:
                    errs[n] = math.sqrt(errs[n] ** 2 + add[j])

        params: dict[str, Estimate] = {}
        for n in names:
            params[n] = estimate(vals[n], UNITS[n], errs[n], n in atb)
        # is the Coulomb ramp excited? v_t0 needs samples of |v_s| comparable to v_t0
        n_low = int(np.sum(np.abs(v[keep]) < 3.0 * vals["v_t0"]))
        vt_err = errs["v_t0"]
        if n_low < 20 or vt_err is None or vt_err > 0.5 * vals["v_t0"]:
            params.pop("v_t0")
            warnings.append(
                f"v_t0 is not determined by these logs (only {n_low} samples below 3 v_t0 = {3e3 * vals['v_t0']:.3g} mm/s); not written, the profile keeps its value"
            )
        for n in atb:
            warnings.append(f"{n} is at a bound of the fit ({vals[n]:.4g} {UNITS[n]})")
        warnings.extend(correlation_warnings(corr))
        speeds = sorted({round(abs(pl.velocity), 4) for pl in plateaus})
        if len(plateaus) < 3:
            warnings.append(f"too few constant-velocity segments ({len(plateaus)}); at least 3 speeds are needed for d_v, d_q and d_c")
        if speeds and max(speeds) < 3.0 * min(speeds):
            warnings.append(
                f"narrow speed range ({1e3 * min(speeds):.3g}..{1e3 * max(speeds):.3g} mm/s): d_q and d_v are correlated; use a staircase over a wider range of speeds"
            )
        if n_out:
            warnings.append(f"{n_out} outlier samples (beyond {self.outlier_sigma:g} sigma) left out")
        if any(i.velocity_derived for i in infos):
            warnings.append("screw_velocity derived from screw_position (smoothing derivative)")

        metrics = fit_metrics(F[keep], F[keep] - resid, 4 + int(fitted_offset is not None))
        metrics["n_outliers"] = n_out
        metrics["n_spikes_removed"] = int(sum(i.spikes for i in infos))
        metrics["residual_correlation_samples"] = float(inflate)
        if pooled is not None:
            metrics["cylinder_pressure_offset"] = pooled.value
            metrics["cylinder_pressure_offset_stderr"] = pooled.stderr
            metrics["cylinder_pressure_offset_logs"] = pooled.n_readings
            metrics["cylinder_pressure_offset_chi2_reduced"] = pooled.chi2 / pooled.dof if pooled.dof else 0.0
        elif fitted_offset is not None:
            metrics["cylinder_pressure_offset"] = float(fitted_offset[0])
            metrics["cylinder_pressure_offset_stderr"] = float(fitted_offset[1])
        segments = []
        for d, info in zip(data, infos):
            for t0, t1 in info.strokes:
                segments.append(Segment(d.log, t0, t1, "injection stroke"))
            for pl in d.plateaus:
                segments.append(Segment(d.log, pl.t0, pl.t1, f"constant velocity {1e3 * pl.velocity:.4g} mm/s"))
            for t0, t1 in info.still:
                segments.append(Segment(d.log, t0, t1, "zero flow (pressure offset)"))
        checks = self._checks(final, start_params, residual, (wresidual, wjacobian), v, F, keep, data, plateaus, inflate)
        return judge(FitResult(
            subsystem="friction",
            section=("friction",),
            params=params,
            method="eq. (2) fitted to F_fr = -2 A_ci p_ci - m_s dv/dt (eqs. (1), (5)) on injection strokes; lmfit least_squares (soft_l1) from a v_t0 grid, then leastsq without outliers",
            metrics=metrics,
            correlations=corr,
            warnings=tuple(warnings),
            segments=tuple(segments),
            uses=("constants.cylinder_area", "constants.moving_mass", "constants.end_stop_position", "screw_position", "cylinder_pressure", "screw_velocity (optional)", "pump_speed (optional)"),
            ok=bool(final.success or final.nfev > 0) and all(np.isfinite(list(vals.values()))),
            plot_data=FrictionFigure(v, F - final.params["force_offset"].value, keep, vals, plateaus, data),
            problems=(from_lmfit(final, lambda p: wresidual(p, v[keep], F[keep]), names={n: n for n in names},
                                 minimize={"method": "leastsq", "scale_covar": False}),),
        ), checks)

    @staticmethod
    def _checks(final: Any, starts: Sequence[Any], residual: Any, weighted: tuple[Any, Any], v: np.ndarray, F: np.ndarray, keep: np.ndarray, data: Sequence[StrokeData], plateaus: Sequence[Plateau], inflate: float) -> list[Check]:
        """The friction fit's judgement of itself (`core.checks`), on every sample.

        Better than a constant over all samples (the outliers included: a fit that calls
        half the data outliers explains the other half); few outliers; residuals without
        a level of their own, overall and per log and plateau (a log whose pressure zero
        is off by 1 bar sits 2 A_ci 1e5 N off the others); every parameter at a bound
        pushed there by the data; the final parameters at least as good as the best start.
        The overall level, the bounds and the start judge the sum the fit minimised, that
        of `weighted` (the residual and its Jacobian with the per-plateau weights, on the
        kept samples): a fit weighted per plateau leaves the plain mean off zero where the
        long plateaus lie off the short ones.
        """
        wresidual, wjacobian = weighted
        r_all = residual(final.params, v, F)
        r = r_all[keep]
        sigma = float(np.std(r, ddof=1)) if r.size > 1 else 0.0
        src = np.concatenate([np.full(d.v.size, k) for k, d in enumerate(data)])
        groups = [src == k for k in range(len(data))]
        labels = [d.log for d in data]
        for pl in plateaus:
            lg, t0, t1, vm = pl.log, pl.t0, pl.t1, pl.velocity
            d = next(x for x in data if x.log == lg)
            k = labels.index(lg)
            g = np.zeros(src.size, bool)
            g[np.flatnonzero(src == k)[(d.t >= t0) & (d.t <= t1)]] = True
            groups.append(g)
            labels.append(f"{lg} plateau at {1e3 * vm:.4g} mm/s")
        rw = wresidual(final.params, v[keep], F[keep])
        out = [
            finite({n: float(final.params[n].value) for n in UNITS}, what="friction"),
            share_kept(int(keep.sum()), int(keep.size), what="friction samples"),
            better_than_constant(F, F - r_all, what="friction force, all samples"),
            unbiased(rw, what="friction force, weighted", inflate=effective_samples_factor(rw)),
            groups_unbiased(r_all, [g & keep for g in groups], labels, what="friction force", sigma=sigma),
        ]
        names = [n for n in final.params if final.params[n].vary]
        J = None
        for j, n in enumerate(names):
            p = final.params[n]
            if J is None and at_bound(p):
                J = -wjacobian(final.params, v[keep], F[keep])
            if J is not None:
                out.append(pushed_to_bound(n, p.value, p.min, p.max, rw, -J[:, j], sigma=float(np.std(rw, ddof=1)), inflate=effective_samples_factor(rw)))
        cost = float(np.sum(rw**2))
        cost0 = np.inf
        for p0 in starts:
            p0 = p0.copy()
            for n in final.params:  # the start under the final fit's constraints
                if not final.params[n].vary:
                    p0[n].set(value=final.params[n].value, vary=False)
            cost0 = min(cost0, float(np.sum(wresidual(p0, v[keep], F[keep]) ** 2)))
        out.append(better_than_start(cost, cost0, what="friction sum of squares"))
        return out

    # ----------------------------------------------------------------------------------
    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        return plot_friction(result, outdir)
