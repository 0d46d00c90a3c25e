"""The orifice between line and actuator (6.13 of the thesis): its coefficient C_v.

Over the moving plateaus of a sweep (`flows.PlateauFlow`), the pressure drop against the
flow into the actuator, P_line - P_a = Q_2 |Q_2| / C_v^2 + a relative sensor offset, is
fitted by robust lmfit least squares (`fit_orifice`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Sequence

import numpy as np

from imm_ident.fitters.base import Estimate
from imm_ident.fitters.core.lmfit_stats import correlation_warnings, correlations, stderr_note
from imm_ident.fitters.flow_valve.flows import PlateauFlow

KV_UNIT = "m^3 s^-1 Pa^-0.5"


@dataclass(frozen=True)
class OrificeFit:
    """C_v with its error (or why there is none), and the lmfit fit it comes from."""

    estimate: Estimate
    result: Any  # lmfit MinimizerResult: orifice_coefficient, dp_offset
    residual: Callable[[Any], np.ndarray]  # (model - data) / error, of lmfit Parameters
    start: Any  # the fit's starting Parameters
    correlations: dict[tuple[str, str], float]
    warnings: list[str]


def fit_orifice(flows: Sequence[PlateauFlow]) -> OrificeFit | None:
    """C_v (6.13) from the plateaus that move the ram forward; None with fewer than three.

    Each plateau's error combines its pressure drop's, its flow's through the slope
    d(dp)/dQ = 2 Q / C_v^2, and 0.2 % of the drop; the stderr is scaled by sqrt(reduced
    chi-square) when above 1. C_v is 'not excited' (no error) when the drop changes by
    less than 5 % over the plateaus or its error exceeds half its value.
    """
    import lmfit

    moving = [f for f in flows if f.moving and f.q_orifice > 0]
    if len(moving) < 3:
        return None
    q = np.array([f.q_orifice for f in moving])
    dpo = np.array([f.dp_orifice for f in moving])
    sdp = np.array([max(f.dp_orifice_stderr, 1.0) for f in moving])
    cv0 = float(np.sqrt(np.sum(q**2 * q**2) / max(np.sum(q**2 * (dpo - dpo.min())), 1e-300))) if np.any(dpo > dpo.min()) else 1e-6
    op = lmfit.Parameters()
    op.add("orifice_coefficient", value=cv0, min=cv0 * 1e-3, max=cv0 * 1e3)
    op.add("dp_offset", value=float(dpo.min()))

    def ores(pp):
        cv = pp["orifice_coefficient"].value
        sq = np.array([f.q_orifice_stderr if np.isfinite(f.q_orifice_stderr) else 0.0 for f in moving])
        sig = np.sqrt(sdp**2 + (2 * q / cv**2 * sq) ** 2 + (0.002 * dpo) ** 2)
        return (q * np.abs(q) / cv**2 + pp["dp_offset"].value - dpo) / sig  # 6.13

    fit = lmfit.minimize(ores, op, method="least_squares", loss="soft_l1", f_scale=3.0)
    pc = fit.params["orifice_coefficient"]
    cse, cnote = stderr_note(pc)
    if fit.redchi > 1 and cse is not None:
        cse *= math.sqrt(fit.redchi)
    warnings: list[str] = []
    drop_rel = float(np.ptp(dpo) / (np.mean(np.abs(dpo)) + 1e-300))
    if drop_rel < 0.05 or (cse is not None and cse > 0.5 * pc.value):
        est = Estimate(pc.value, KV_UNIT, None, "not excited: the pressure drop across the orifice hardly changes with the flow")
        warnings.append("orifice_coefficient is not excited by these logs (pressure drop too small against the noise)")
    else:
        est = Estimate(pc.value, KV_UNIT, cse, cnote)
    corr = correlations(fit)
    return OrificeFit(est, fit, ores, op, corr, warnings + correlation_warnings(corr))
