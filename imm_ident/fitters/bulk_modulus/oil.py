"""The oil's effective bulk moduli (Remark 2 of [1]) of the supply line from dry runs.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

The volume balance (7), (12), (14) of the phases where the pump compresses the oil
against the end stop (and every other delivering stretch, the pump taking oil back
included), with the pump's volumetric efficiency (8) from the profile (`fit pump`): the
samples and generalised least squares of `imm_ident.fitters.pump`. Against the end stop
both volumes see nearly the same pressure, so only their sum is determined: the
cylinder's modulus is taken from the profile, the supply line's is fitted.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput, FitFailed
from imm_ident.fitters.base import Estimate, FitResult, Segment
from imm_ident.fitters.bulk_modulus.plots import OilFigure
from imm_ident.fitters.bulk_modulus.polymer import UNITS
from imm_ident.fitters.core.access import ambient, constant, value
from imm_ident.fitters.core.checks import judge
from imm_ident.fitters.core.estimates import param_report, show_nested
from imm_ident.fitters.core.lmfit_stats import correlation_warnings
from imm_ident.fitters.core.offsets import runs
from imm_ident.fitters.core.stats import effective_samples_factor
from imm_ident.fitters.pump import ETA_PRIORS, fit_volume_balance, flow_metrics, oil_poly, pooled_flow_samples, priors, supply_metrics
from imm_ident.fitters.pump.joint_oil import modulus_source

__all__ = ["fit_oil"]


def fit_oil(logs: Sequence[Any], profile: dict[str, Any]) -> FitResult:
    """`oil`: the supply line's effective bulk modulus from dry run `logs`, the cylinder's
    and the pump's volumetric efficiency (8) from the profile."""

    warnings: list[str] = []
    eta0 = value(profile, "pump.eta_vol0", needed_by="bulk-modulus")
    etan = value(profile, "pump.eta_voln", needed_by="bulk-modulus")
    p_voln = value(profile, "pump.p_voln", needed_by="bulk-modulus")
    # one zero error per transducer, pooled over the dry runs (as the pump fit does)
    flows = pooled_flow_samples(logs, profile, "bulk-modulus")
    samples, pooled = flows.samples, flows.offsets
    warnings.extend(flows.warnings)
    p0 = ambient(profile)
    # the compression phases: the screw at rest against the stop, the pressure rising
    comp = [s for s in samples if s.t.size]
    A = constant(profile, "cylinder_area", "bulk-modulus")
    V0 = constant(profile, "cylinder_volume_at_zero", "bulk-modulus")
    x_stop = value(profile, "constants.end_stop_position", needed_by="bulk-modulus", default=0.0)

    def at_stop(s):
        return ((V0 - s.V_ci / 2.0) / A < x_stop + 1e-3) & (s.dp_ci > 1e6)

    hp = sum(int(np.sum(at_stop(s))) for s in comp)
    if hp < 20:
        raise FitFailed("bulk-modulus (oil): no compression against the end stop in these dry runs (pump delivering, screw at the stop, pressure rising)")
    cyl = oil_poly(profile, "cylinder")
    sup = oil_poly(profile, "supply_line")
    if cyl is None:
        raise BadInput("profile has no oil.cylinder bulk modulus: against the end stop only the sum of the cylinder's and the supply line's compliance is seen; give the cylinder's (a steel chamber: about the oil's own modulus)")
    # a fitted eta_vol is no exact value: against the end stop the pump's leakage and
    # the supply line's compliance trade off, and eta_voln's error belongs in beta1's
    # (issue 19: taken as exact, beta1 = 8.15 +/- 0.20 against 5.38 on zoo-1-006)
    if modulus_source(profile, "supply_line") == "fit/pump":
        warnings.append("the profile's oil.supply_line was fitted by `fit pump` together with eta_vol (dry runs and melt cushions); "
                        "this fit on dry runs alone, eta_vol held within its stderr, replaces it")
    prior = priors(profile, ETA_PRIORS)
    if prior:
        warnings.append("the profile's fitted " + " and ".join(f"pump.{k}" for k in prior) + " fitted again alongside the oil, each held to its value within its stderr")
    vb = fit_volume_balance(
        comp, profile, vary_eta=False, vary_oil=True, p_voln=p_voln, eta=(eta0, etan),
        oil={"cylinder": cyl, **({"supply_line": sup} if sup else {})}, needed_by="bulk-modulus", vary=("supply_line",), prior=prior,
    )
    final, resid = vb.result, vb.resid
    names = [n for n, p in final.params.items() if p.vary]
    rep = param_report(final, names, effective_samples_factor(resid))
    corr, atb = rep.correlations, rep.at_bound
    vals = final.params.valuesdict()
    sl = {}
    for k in ("beta0", "beta1", "beta2"):
        nm = f"supply_line_{k}"
        if nm in names:
            sl[k] = rep.estimate(nm, vals[nm], UNITS[k]).to_profile("bulk_modulus")
        else:
            sl[k] = Estimate(vals[nm], UNITS[k], None, "not fitted: held at the profile's value or 0").to_profile("bulk_modulus")
    for k in atb:
        warnings.append(f"{k} is at a bound of the fit ({vals[k]:.4g})")
    warnings.extend(correlation_warnings(corr))
    warnings.append("oil.cylinder held at the profile's value (only the sum of both compliances is seen against the end stop)")
    p_hi = max(float(np.max(s.p_p)) for s in comp)
    if p_hi - p0 < 5e6:
        warnings.append(f"too little excitation: the pressure against the stop reaches only {(p_hi - p0) / 1e5:.0f} bar")
    segments = []
    for s in comp:
        for i0, i1 in runs(at_stop(s)):
            if i1 - i0 > 5:
                segments.append(Segment(s.log, float(s.t[i0]), float(s.t[i1 - 1]), "compression against the end stop"))
    metrics = {
        **{k: v for k, v in flow_metrics(comp, vals, vb.model, vb.keep, len(names)).items() if k in ("rmse", "nrmse", "r2")},  # volume per block [m^3]
        "n_samples": int(sum(s.t.size for s in comp)),
        "n_blocks": int(resid.size),
        "p_max": p_hi,
    }
    metrics.update({f"{k}_offset": po.value for k, po in pooled.items()})
    metrics.update({f"{k}_offset_stderr": po.stderr for k, po in pooled.items()})
    # the supply line's pressure: the cylinder's plus the valve drop (13a) where small
    metrics.update(supply_metrics(comp))
    show_nested(metrics, "supply_line", sl)
    return judge(FitResult(
        subsystem="bulk-modulus",
        section=("oil",),
        params={},
        extra={"supply_line": sl},
        method="volume balance (7), (8), (12), (14) summed over blocks, eta_vol from the profile; lmfit",
        metrics=metrics,
        correlations=corr,
        warnings=tuple(warnings),
        segments=tuple(segments),
        uses=("pump.eta_vol0", "pump.eta_voln", "pump.p_voln", "oil.cylinder", "constants.cylinder_area", "constants.cylinder_volume_at_zero", "constants.supply_line_volume", "constants.pump_displacement"),
        ok=True,
        plot_data=OilFigure(comp, vals, vb.model, p0),
    ), vb.checks)
