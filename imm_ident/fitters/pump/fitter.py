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

from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import FitFailed
from imm_ident.fitters.base import CurveEstimate, Estimate, FitResult, Segment
from imm_ident.fitters.core.access import ambient, constant, has_value, value
from imm_ident.fitters.core.checks import Check, judge
from imm_ident.fitters.core.estimates import estimate, param_report
from imm_ident.fitters.core.lmfit_stats import correlation_warnings
from imm_ident.fitters.core.offsets import runs
from imm_ident.fitters.core.servo_logs import check_logs
from imm_ident.fitters.core.stats import effective_samples_factor
from imm_ident.fitters.pump.dead_time import pooled_dead_time
from imm_ident.fitters.pump.flow_samples import pooled_flow_samples, supply_metrics
from imm_ident.fitters.pump.joint_oil import ETA_VOLN_UNDETERMINED, ETA_VOLN_WEAK, joint_oil, joint_priors, undetermined_warning, unknown_moduli, unwritten_bounds
from imm_ident.fitters.pump.plots import DeadTimeFigure, FlowFigure, plot_pump
from imm_ident.fitters.pump.torque import TorqueSamples, fit_torque, lead_uncertainty, torque_lead, torque_samples, with_timing_error
from imm_ident.fitters.pump.volume_balance import fit_volume_balance, flow_metrics

__all__ = ["KINDS", "PumpFitter"]

KINDS = ("dry_run", "melt_cushion")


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
            dt = pooled_dead_time(with_sp)
            params["dead_time"] = estimate(dt.value, "s", dt.stderr, False)
            metrics["dead_time_rms_speed_error"] = dt.rms_error
            plot["dead_time"] = DeadTimeFigure(dt.value, dt.logs[0])
            uses += ["pump_speed", "pump_speed_setpoint"]
        else:
            warnings.append("no log has pump_speed_setpoint and pump_speed: dead_time not fitted")

        # 2. volumetric efficiency ------------------------------------------------------
        # one zero error per transducer, pooled over the dry runs (the cushions never
        # show one); each log's own scatters with the noise over its short rest
        flows = pooled_flow_samples(logs, profile, "pump", n_min=self.n_min)
        all_samples = flows.samples
        warnings.extend(flows.warnings)
        mean_off = {k: po.value for k, po in flows.offsets.items()}
        for k, po in flows.offsets.items():
            metrics[f"{k}_offset"] = po.value
            metrics[f"{k}_offset_stderr"] = po.stderr
        samples = [s for s in all_samples if s.t.size > 10]
        if not samples:
            raise FitFailed("pump: no samples with the pump delivering (pump_speed > 1 rev/s) in the logs")
        # the moduli the profile lacks (or this fit wrote before) are fitted with eta_vol
        oil = unknown_moduli(profile)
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
        prior = joint_priors(profile)
        if prior:
            warnings.append("the profile's fitted oil moduli (" + ", ".join(k.replace("_beta", ".beta") for k in prior) + ") fitted again alongside eta_vol, each held to its value within its stderr")
        vb = fit_volume_balance(
            samples, profile, vary_eta=True, vary_oil=vary_oil, p_voln=p_voln, eta=None, oil={k: v for k, v in oil.items() if v is not None}, needed_by="pump",
            vary=tuple(k for k, v in oil.items() if v is None) or ("cylinder", "supply_line"), prior=prior,
        )
        final, resid = vb.result, vb.resid
        names = [n for n, p in final.params.items() if p.vary]
        rep = param_report(final, names, effective_samples_factor(resid))
        errs, c2, atb = rep.stderr, rep.correlations, rep.at_bound
        corr.update({k: v for k, v in c2.items() if k[0].startswith("eta") and k[1].startswith("eta")} if not vary_oil else c2)
        supply = sorted({s.supply for s in samples})
        metrics.update(supply_metrics(samples))
        # the measured pump-cylinder pressure difference against the valve drop (13a)
        if abs(metrics.get("valve_drop_ratio", 1.0) - 1.0) > 0.2:
            warnings.append(f"the measured pressure drop across the open valve is {metrics['valve_drop_ratio']:.2f} times that of (13a) with constants.valve_contraction and valve_area: check them (the supply line's pressure is taken as the cylinder's plus that drop)")
        also: tuple[FitResult, ...] = ()
        determined = errs.get("eta_voln") is not None and errs["eta_voln"] <= ETA_VOLN_UNDETERMINED and "eta_voln" not in atb
        if vary_oil:
            # one estimation: the moduli fitted alongside are written with eta_vol (the
            # `oil` section), where eta_voln is determined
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
            if "eta_voln" in names and "supply_line_beta1" in names and ("eta_voln", "supply_line_beta1") in c2:
                metrics["corr_eta_voln_supply_line_beta1"] = float(c2[("eta_voln", "supply_line_beta1")])
            if determined:
                res_oil, notes = joint_oil(vals, errs, atb, fitted)
                also = (res_oil,) if res_oil is not None else ()
                warnings.append(f"the profile's oil lacks {' and '.join(fitted)}: fitted jointly with eta_vol (linear in pressure)"
                                + (" and written with it" if also else "") + f": {txt}")
                warnings.extend(notes)
                if "cylinder" in fitted and errs["eta_voln"] > ETA_VOLN_WEAK:
                    warnings.append(f"eta_voln +/- {errs['eta_voln']:.2g} is only weakly separated from the cylinder's compliance fitted alongside: "
                                    "oil.cylinder from the oil's data sheet in the profile would determine it better")
            else:
                warnings.append(undetermined_warning(final.params["eta_voln"].value, errs.get("eta_voln"), fitted, c2, any(s.kind == "melt_cushion" for s in samples)))
        uses.append("pump_pressure" if supply == ["pump_pressure"] else "constants.valve_contraction, constants.valve_area (valve drop (13a))")
        params["eta_vol0"] = estimate(final.params["eta_vol0"].value, "1", errs["eta_vol0"], "eta_vol0" in atb)
        if determined or not vary_oil:
            params["eta_voln"] = estimate(final.params["eta_voln"].value, "1", errs["eta_voln"], "eta_voln" in atb)
            params["p_voln"] = Estimate(p_voln, "Pa", None, "given" if p_voln_given else "put at the highest pump pressure reached; eq. (8) has only two free parameters")
        metrics["eta_voln_fitted"] = float(final.params["eta_voln"].value)
        if errs.get("eta_voln") is not None:
            metrics["eta_voln_fitted_stderr"] = float(errs["eta_voln"])
        if (p_max - p0) < 0.3 * (p_voln - p0):
            warnings.append(f"too little excitation for eta_voln: the pump pressure reaches only {(p_max - p0) / 1e5:.3g} bar of p_voln = {(p_voln - p0) / 1e5:.3g} bar")
        hi = sum(int(np.sum(s.p_p - p0 > 0.5 * (p_max - p0))) for s in samples)
        if hi < 50:
            warnings.append("few samples with flow at high pressure: eta_voln is poorly determined (add melt_cushion logs)")
        for nme in atb:
            warnings.append(f"{nme} is at a bound of the fit ({final.params[nme].value:.4g})")
        fm = flow_metrics(samples, final.params.valuesdict(), vb.model, vb.keep, len(names))
        checks.extend(vb.checks if determined or not vary_oil else unwritten_bounds(vb.checks))
        metrics.update({f"flow_{k}": fm[k] for k in ("rmse", "nrmse", "r2")})
        metrics["flow_blocks"] = int(resid.size)
        metrics["flow_chi2_reduced"] = float(np.sum(resid**2) / max(1, resid.size - len(names)))
        plot["flow"] = FlowFigure(samples, final.params.valuesdict(), p_voln, vb.model, p0)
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
            lead = torque_lead(make, V_th, dt_tq, n_still=self.n_still, lead_gain=self.lead_gain)
            metrics["torque_lead"] = lead
            uses.append("motor_torque")
            tq = fit_torque(make(lead), V_th, n_still=self.n_still, eta_hm_max_stderr=self.eta_hm_max_stderr)
            # the lead is known to a period of the speed's clock: its share of the errors
            u_lead = lead_uncertainty(float(np.median([np.median(np.diff(lg["pump_speed"].t)) for lg in with_tq])))
            tq = with_timing_error(tq, tuple(fit_torque(make(lead + s * u_lead), V_th, n_still=self.n_still,
                                                        eta_hm_max_stderr=self.eta_hm_max_stderr) for s in (-1.0, 1.0)))
            metrics["torque_lead_uncertainty"] = u_lead
            params.update(tq.params)
            curves.update(tq.curves)
            corr.update(tq.correlations)
            metrics.update(tq.metrics)
            warnings.extend(tq.warnings)
            checks.extend(tq.checks)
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
            also=also,
        ), checks)

    # ----------------------------------------------------------------------------------
    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        return plot_pump(result, outdir)
