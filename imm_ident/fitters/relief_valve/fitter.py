"""`imm-ident fit relief-valve`: the fitter of the relief valve, from the steps of its modules.

Loads the logs and their steady plateaus (`steady`), fits the calibration (`calibration`),
the transient over the steps (`transient`) and its delay from the steps' onsets
(`delay`), and assembles, judges and plots the result.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.fitters.base import CurveEstimate, Estimate, FitResult, Segment
from imm_ident.fitters.core import access
from imm_ident.fitters.core.checks import better_than_constant, judge, lmfit_checks
from imm_ident.fitters.core.valve_logs import ZERO_LIMIT, check_logs, level_metrics
from imm_ident.fitters.relief_valve.calibration import calibrate
from imm_ident.fitters.relief_valve.delay import transient_params
from imm_ident.fitters.relief_valve.steady import ReliefPlateau, load_relief_log, steady_pressures
from imm_ident.fitters.relief_valve.transient import fit_transient, step_windows
from imm_ident.models.relief_valve import second_order_step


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
        for lg in logs:
            if "line_pressure" not in lg and "cylinder_pressure" not in lg:
                lg.require("line_pressure", needed_by="fit relief-valve; record it in the relief_valve_steps log")
        p_max = access.value(profile, "constants.relief_pressure_max", needed_by="relief-valve", default=0.0)
        p_limit = ZERO_LIMIT * p_max if p_max else 5e5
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
        cal = calibrate(used, rls)
        used, V, P, sP, model = cal.used, cal.V, cal.P, cal.sP, cal.model
        warnings.extend(cal.warnings)
        corr = dict(cal.correlations)
        # transient: each step from the steady level before to the one after (keyed by plateau end)
        steady = {(q.log, q.t_end): q.pressure for q in plats}
        wins = step_windows(rls, steady, self.horizon)
        if len(wins) < 2:
            raise BadInput(f"{logs[0].name}: fewer than two relief-voltage steps with a steady level before and after")
        tr = fit_transient(wins, rls, profile, horizon=self.horizon)
        warnings.extend(tr.warnings)
        wins = tr.wins
        params: dict[str, Estimate] = {}
        if not wins:
            # the calibration stands on the steady plateaus; the transient is not determined
            warnings.append("no relief-voltage step rises freely: natural_frequency, damping_ratio and delay are left "
                            "out; record relief_valve_steps at a larger flow (the thesis used 5 V)")
        else:
            tp = transient_params(tr, rls)
            params = tp.params
            corr.update(tp.correlations)
            warnings.extend(tp.warnings)
        cal_curve = CurveEstimate(
            x=tuple(float(v) for v in cal.x), y=tuple(float(v) for v in cal.y), x_unit="V", y_unit="Pa",
            y_stderr=tuple(cal.y_stderr) if all(np.isfinite(cal.y_stderr)) else None, interpolation="linear",
        )
        metrics = {
            **level_metrics(P, model),
            "n_samples": sum(int(np.count_nonzero((rl.t >= q.w_start) & (rl.t <= q.w_end))) for rl in rls for q in used if q.log == rl.name),
            "n_plateaus": len(used),
            "n_steps": len(wins),
        }
        checks = [better_than_constant(P, model, what="steady pressure per relief-voltage level")]
        if params:
            wn, z, d = (params[k].value for k in ("natural_frequency", "damping_ratio", "delay"))
            rt = np.concatenate([second_order_step(w.t, w.t_step, w.p_from, w.p_to, wn, z, d) - w.p for w in wins])
            pall = np.concatenate([w.p for w in wins])
            metrics["n_samples"] += int(pall.size)
            metrics["transient_rmse"] = float(np.sqrt(np.mean(rt**2)))
            metrics["transient_r2"] = 1.0 - float(np.sum(rt**2)) / float(np.sum((pall - pall.mean()) ** 2))
            checks += [better_than_constant(pall, pall + rt, what="pressure over the steps"),
                       *lmfit_checks(tr.result, tr.residual, what="pressure over the steps", sign=-1.0)]
        for rl in rls:
            if rl.offset:
                metrics[f"offset_{rl.channel}" + ("" if len(rls) == 1 else f" ({rl.name})")] = rl.offset
        if len(used) < 6:
            warnings.append(f"only {len(used)} plateaus for a three-knot calibration: too few segments")
        segs = tuple(Segment(q.log, q.w_start, q.w_end, f"steady {q.voltage:.3g} V") for q in used)
        segs += tuple(Segment(w.log, w.t[0], w.t[-1], "step") for w in wins)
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

    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        from imm_ident import plotting

        return plotting.relief_valve_figures(result, Path(outdir))
