"""`imm-ident fit relief-valve`: calibration and transient of the proportional relief valve.

From relief-valve steps (logs.md, `relief_valve_steps`; thesis 6.1.4.1): the ram is held
against a solid mold, the flow valve feeds a constant flow and the relief-valve voltage
is stepped through its range. Per voltage plateau the steady line pressure gives the
calibration, fitted as two continuous lines with a free breakpoint (three knots, the
thesis' "two linear continuous functions"); the pressure transient after each step is a
second-order response with a dead time, fitted jointly over all steps (natural
frequency, damping ratio, delay), with the model functions of
`imm_ident.models.relief_valve`; the delay then from each step's own onset against the
command's logged stamps (`delay_from_onsets`).

One module per step, named dataclasses between them:

- `steady`: a log on one grid with its plateaus and steps (`ReliefLog`), the plateaus'
  settled pressures (`ReliefPlateau`);
- `calibration`: the two lines (`Calibration`);
- `transient`: the steps' windows (`StepWindow`) and the joint second-order fit (`TransientFit`);
- `delay`: the delay from the steps' onsets and command stamps (`DelayEstimate`) and the
  transient's estimates (`TransientParams`);
- `fitter`: `ReliefValveFitter`, which runs them, reports and plots.
"""

from imm_ident.fitters.relief_valve.calibration import Calibration, calibrate, fit_calibration
from imm_ident.fitters.relief_valve.delay import (
    ALIAS_LIMIT,
    DelayEstimate,
    StampInterval,
    TransientParams,
    command_interval,
    delay_from_onsets,
    transient_params,
)
from imm_ident.fitters.relief_valve.fitter import ReliefValveFitter
from imm_ident.fitters.relief_valve.steady import ReliefLog, ReliefPlateau, load_relief_log, steady_pressures
from imm_ident.fitters.relief_valve.transient import (
    SecondOrder,
    StepWindow,
    TransientFit,
    fill_rate_fn,
    fit_transient,
    initial_transient,
    max_unit_rate,
    odd_steps,
    step_windows,
)

__all__ = [
    "ALIAS_LIMIT", "Calibration", "DelayEstimate", "ReliefLog", "ReliefPlateau", "ReliefValveFitter", "SecondOrder",
    "StampInterval", "StepWindow", "TransientFit", "TransientParams", "calibrate", "command_interval",
    "delay_from_onsets", "fill_rate_fn", "fit_calibration", "fit_transient", "initial_transient", "max_unit_rate",
    "odd_steps", "step_windows", "steady_pressures", "transient_params",
]
