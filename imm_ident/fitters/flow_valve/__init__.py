"""`imm-ident fit flow-valve`: the proportional flow valve of the valve machine.

From flow-valve sweeps (logs.md, `flow_valve_sweep`; thesis 6.1.3): the flow valve is
held at a series of voltage plateaus while the ram moves into open air. Per plateau the
steady flow through the valve, from the flow balance of line and actuator (6.5, 6.14),

    Q = -A_a dx/dt + V_l/beta dP_line/dt + V_a/beta dP_a/dt + C_1 P_a,

against the pressure drop across the valve gives K_v(V) = Q / sqrt(P_sup - P_line)
(6.1-6.2). Over the plateaus: the dead-zone voltage, the saturation voltage and the
monotone curve between them; from the voltage steps, the line delay tau (6.3); from the
pressure drop P_line - P_a against the flow, the orifice coefficient C_v (6.13); from
stalls with the valve shut, the leakage C_1 (6.14) when the logs excite it.

One module per step, named dataclasses between them:

- `sweep`: a sweep log on one grid, zero-corrected, with its plateaus and steps (`SweepData`);
- `flows`: the delivered volume and, per plateau, K_v and the orifice flow (`PlateauFlow`);
- `leakage`: C_1 from the stalls with a trapped pressure (`Leakage`);
- `delay`: the line delay from the steps out of rest (`LineDelay`);
- `curve`: K_v(V) with dead zone and saturation (`CurveFit`);
- `orifice`: C_v (`OrificeFit`);
- `fitter`: `FlowValveFitter`, which runs them, reports and plots.

The equations are those of `imm_ident.models.flow_valve` and `imm_ident.models.actuator`;
docs/fitters-valve.md writes down what is fitted and how. The log access the valve
fitters share is `imm_ident.fitters.core.valve_logs`.
"""

from imm_ident.fitters.core.valve_logs import ZERO_LIMIT, check_logs, initial_rest, on_common_grid
from imm_ident.fitters.flow_valve.curve import CurveFit, PlateauLevels, fit_curve, isotonic, merge_voltages, piecewise
from imm_ident.fitters.flow_valve.delay import LineDelay, StepDelay, hinge_onset, line_delay, step_delays
from imm_ident.fitters.flow_valve.fitter import FlowValveFitter
from imm_ident.fitters.flow_valve.flows import DeliveredVolume, Line, PlateauFlow, delivered_volume, plateau_flows, robust_line
from imm_ident.fitters.flow_valve.leakage import Leakage, leakage_from_stalls
from imm_ident.fitters.flow_valve.orifice import KV_UNIT, OrificeFit, fit_orifice
from imm_ident.fitters.flow_valve.sweep import LineConstants, SweepData, load_sweep

__all__ = [
    "KV_UNIT", "ZERO_LIMIT", "CurveFit", "DeliveredVolume", "FlowValveFitter", "Leakage", "Line", "LineConstants", "LineDelay",
    "OrificeFit", "PlateauFlow", "PlateauLevels", "StepDelay", "SweepData", "check_logs", "delivered_volume",
    "fit_curve", "fit_orifice", "hinge_onset", "initial_rest", "isotonic", "leakage_from_stalls", "line_delay",
    "load_sweep", "merge_voltages", "on_common_grid", "piecewise", "plateau_flows", "robust_line", "step_delays",
]
