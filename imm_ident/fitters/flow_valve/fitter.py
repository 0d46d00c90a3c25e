"""`imm-ident fit flow-valve`: the fitter of the flow valve, from the steps of its modules.

Reads the profile's constants, loads the sweeps (`sweep`), estimates the leakage
(`leakage`), the line delay (`delay`), the plateau flows (`flows`), the curve K_v(V) with
dead zone and saturation (`curve`) and the orifice (`orifice`), and assembles, judges and
plots the result.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.fitters.base import CurveEstimate, Estimate, FitResult, Segment
from imm_ident.fitters.core import access
from imm_ident.fitters.core.checks import better_than_constant, judge, lmfit_checks
from imm_ident.fitters.core.lmfit_stats import correlation_warnings, correlations
from imm_ident.fitters.core.valve_logs import ZERO_LIMIT, check_logs, level_metrics
from imm_ident.fitters.flow_valve.curve import fit_curve, merge_voltages, piecewise
from imm_ident.fitters.flow_valve.delay import line_delay
from imm_ident.fitters.flow_valve.flows import plateau_flows
from imm_ident.fitters.flow_valve.leakage import leakage_from_stalls
from imm_ident.fitters.flow_valve.orifice import KV_UNIT, fit_orifice
from imm_ident.fitters.flow_valve.sweep import LineConstants, load_sweep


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
        who = "flow-valve"
        consts = LineConstants.read(profile, who)
        leak_key = "flow_valve.leakage_coefficient"
        C_1_prof = access.value(profile, leak_key, needed_by=who) if access.has_value(profile, leak_key) else None
        warnings: list[str] = []
        uses = list(LineConstants.KEYS) + (["flow_valve.leakage_coefficient (leak term of the flow balance)"] if C_1_prof is not None else []) + list(self.channels)

        sweeps = [load_sweep(lg, p_limit=ZERO_LIMIT * consts.p_sup, rest_level=self.rest_level, min_plateau=self.min_plateau) for lg in logs]
        for sw in sweeps:
            warnings.extend(f"{sw.name}: {n}" for n in sw.notes)
        # leakage (6.14) first: the decay of a trapped pressure needs no K_v, and the leak
        # belongs in every plateau's flow balance (left out, it takes a constant flow off
        # each K_v: -0.06 % at the top to -1.2 % at the lowest level on a zoo machine,
        # 10-50 times the knots' errors)
        leak = leakage_from_stalls(sweeps, consts, rest_level=self.rest_level)
        C_1 = C_1_prof if C_1_prof is not None else (leak.value if leak.known else 0.0)
        # delay first: it sets where each plateau's window starts
        first_pass = []
        for sw in sweeps:
            first_pass += plateau_flows(sw, consts, C_1=C_1, delay=0.0)
        if not any(pf.moving for pf in first_pass):
            raise BadInput(f"{logs[0].name}: no plateau of flow_valve_voltage moves the ram; is this a flow_valve_sweep?")
        delay = line_delay(sweeps, first_pass, consts, C_1=C_1, rest_level=self.rest_level)
        if delay.estimate is None:
            warnings.append("no step from rest onto an opening plateau: the line delay is not excited")
        flows = []
        for sw in sweeps:
            flows += plateau_flows(sw, consts, C_1=C_1, delay=delay.value)
        V = np.array([f.voltage for f in flows])
        K = np.array([f.K_v for f in flows])
        sK = np.array([f.K_v_stderr if np.isfinite(f.K_v_stderr) else np.nan for f in flows])
        floor = 1e-5 * np.nanmax(np.abs(K))
        sK = np.where(np.isfinite(sK), np.maximum(sK, floor), np.nanmax(sK))
        levels = merge_voltages(V, K, sK)
        Vm, Km, sKm = levels.voltage, levels.K_v, levels.K_v_stderr
        curve = fit_curve(Vm, Km, sKm, interpolation=self.interpolation)
        warnings.extend(curve.warnings)
        corr = correlations(curve.lmfit_result)
        warnings.extend(correlation_warnings(corr))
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
        if delay.estimate is not None:
            params["delay"] = delay.estimate
        orifice = fit_orifice(flows)
        if orifice is not None:
            params["orifice_coefficient"] = orifice.estimate
            corr.update(orifice.correlations)
            warnings.extend(orifice.warnings)
        else:
            warnings.append("fewer than three moving plateaus: the orifice coefficient is not fitted")
        # leakage (6.14): decay of a trapped pressure while the valve is shut and the ram stands
        if leak.known:
            params["leakage_coefficient"] = Estimate(leak.value, "m^3 s^-1 Pa^-1", leak.stderr)
        else:
            keep = C_1_prof if C_1_prof is not None else 0.0
            why = "kept from the profile" if C_1_prof is not None else "0 = leakage neglected"
            params["leakage_coefficient"] = Estimate(keep, "m^3 s^-1 Pa^-1", None, f"not excited by these logs ({leak.count} stall(s) with a trapped pressure); value {why}")
        # metrics of the fitted quantity: K_v per plateau against the curve
        model = piecewise(Vm, curve.x, curve.y)
        metrics = {
            **level_metrics(Km, model),
            "n_samples": int(sum(f.n for f in flows)),
            "n_plateaus": len(flows),
            "n_steps": len(delay.steps),
        }
        for sw in sweeps:
            for ch, off in sw.offsets.items():
                if off:
                    metrics[f"offset_{ch}" + ("" if len(sweeps) == 1 else f" ({sw.name})")] = off
        if len(flows) < 5:
            warnings.append(f"only {len(flows)} voltage plateaus: too few segments for a reliable curve")
        segs = tuple(Segment(f.log, f.w_start, f.w_end, f"plateau {f.voltage:.3g} V") for f in flows)
        segs += tuple(Segment(d.log, d.t_step, d.t_step + d.delay, "step delay") for d in delay.steps)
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
            "flows": flows, "Vm": Vm, "Km": Km, "sKm": sKm, "curve": curve, "delays": delay.steps,
            "sweeps": sweeps, "orifice": orifice.result if orifice is not None else None,
        }
        # the dead zone's line is judged by its bracket (core.brackets), not by its bounds
        checks = [better_than_constant(Km, model, what="K_v per voltage level"),
                  *(c for c in lmfit_checks(curve.lmfit_result, curve.line_residual, what="the dead zone's line", sign=-1.0) if c.name != "bounds")]
        if orifice is not None:
            checks += lmfit_checks(orifice.result, orifice.residual, what="orifice pressure drop", starts=[orifice.start], sign=-1.0)
        return judge(FitResult(
            subsystem=self.subsystem, section=("flow_valve",), params=params, curves=curves, method=method,
            metrics=metrics, correlations=corr, warnings=tuple(dict.fromkeys(warnings)), segments=segs,
            uses=tuple(uses), ok=True, plot_data=plot_data,
        ), checks)

    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        from imm_ident import plotting

        return plotting.flow_valve_figures(result, Path(outdir))


