"""`imm-ident fit pump`: the servo pump's dead time, efficiencies, inertia and friction."""

from imm_ident.fitters.pump.fitter import ETA_PRIORS, OIL_PRIORS, PumpFitter, fit_volume_balance, flow_metrics, oil_poly, pooled_flow_samples, priors, supply_metrics

__all__ = ["ETA_PRIORS", "OIL_PRIORS", "PumpFitter", "fit_volume_balance", "flow_metrics", "oil_poly", "pooled_flow_samples", "priors", "supply_metrics"]
