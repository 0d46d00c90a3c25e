"""`imm-ident fit pump`: the servo pump's dead time, efficiencies, inertia and friction.

- `fitter`: `PumpFitter`, the three fits in turn and the result they make;
- `dead_time`: the speed loop's dead time (Sec. 3.2.2 of the paper);
- `flow_samples`: a log's samples of the volume balance, the transducers' zeros pooled;
- `volume_balance`: the balance (7), (12), (14) and its fit for eta_vol (8) and the oil;
- `torque`: the drive torque (10) with (9), (11) for J_p, d_c_mot, d_v_mot and eta_hm;
- `inputs`: the oil moduli, priors and valve drop the balance takes from the profile;
- `joint_oil`: the oil moduli fitted with eta_vol, written as the `oil` section, or why not;
- `plots`: the figures.
"""

from imm_ident.fitters.pump.dead_time import DeadTime, PooledDeadTime, dead_time, pooled_dead_time
from imm_ident.fitters.pump.fitter import KINDS, PumpFitter
from imm_ident.fitters.pump.flow_samples import FlowSamples, PooledFlowSamples, flow_samples, pooled_flow_samples, supply_metrics
from imm_ident.fitters.pump.inputs import ETA_PRIORS, OIL_PRIORS, oil_poly, priors, valve_drop_coefficient
from imm_ident.fitters.pump.torque import TorqueFit, TorqueSamples, fit_torque, torque_samples
from imm_ident.fitters.pump.volume_balance import VolumeBalanceFit, block_sums, density_ratio, fit_volume_balance, flow_metrics, flow_model, pumped_volume, trapezoid_error

__all__ = [
    "ETA_PRIORS", "KINDS", "OIL_PRIORS", "DeadTime", "FlowSamples", "PooledDeadTime", "PooledFlowSamples", "PumpFitter", "TorqueFit", "TorqueSamples",
    "VolumeBalanceFit", "block_sums", "dead_time", "density_ratio", "fit_torque", "fit_volume_balance", "flow_metrics", "flow_model", "flow_samples", "pumped_volume", "trapezoid_error",
    "oil_poly", "pooled_dead_time", "pooled_flow_samples", "priors", "supply_metrics", "torque_samples", "valve_drop_coefficient",
]
