"""Simulator of the valve-controlled machine (the thesis, seeds/000, Ch. 6).

`ValveMachine.from_profile(profile)` reads the constants, `flow_valve`, `relief_valve`,
`friction` and `oil` sections (`machine`); `ValveMachine.simulate(...)` replays the two
valve voltages as a log gives them (`integration`, on the compiled kernel);
`run_experiment(profile, experiment, options=...)` makes the experiments of logs.md
(`flow_valve_sweep`, `relief_valve_steps`, and `injection`, an injection + packing cycle
under the machine controller documented in docs/models-valve.md; `experiments`).
`response_to_log` turns a `Response` into a `Log` (canonical channels, SI, gauge
pressures).

Pressures: the models run in absolute pressure (p = p_gauge + ambient_pressure). The
pressure *settings* of the profile -- `supply_pressure`, `relief_pressure_max` and the
relief calibration -- are what a gauge on the machine reads, so gauge; they are
converted once, in `integration.pack_parameters`.
"""

from __future__ import annotations

from typing import Mapping

from imm_ident.models.oil import AMBIENT_PRESSURE
from imm_ident.sim.response import Response
from imm_ident.sim.valve.experiments import DEFAULTS, VALVE_EXPERIMENTS, run_experiment
from imm_ident.sim.valve.integration import EVENT_NAMES, SIGNALS, VOLTAGE_SLACK, ValveRun, pack_parameters, simulate
from imm_ident.sim.valve.machine import NEEDED_BY, ValveMachine

__all__ = [
    "DEFAULTS", "EVENT_NAMES", "LOG_CHANNELS", "NEEDED_BY", "SIGNALS", "VALVE_EXPERIMENTS", "VOLTAGE_SLACK",
    "ValveMachine", "ValveRun", "pack_parameters", "response_to_log", "run_experiment", "simulate",
]

# what the machine's own log holds (logs.md), with SI units
LOG_CHANNELS = {
    "screw_position": "m",
    "screw_velocity": "m/s",
    "line_pressure": "Pa",
    "cylinder_pressure": "Pa",
    "flow_valve_voltage": "V",
    "relief_valve_voltage": "V",
}


def response_to_log(resp: Response, metadata: Mapping[str, str]):
    """The machine's log of a valve-machine run: canonical channels, SI, gauge pressures.

    Parameters
    ----------
    resp : a `Response` of this module
    metadata : experiment words of logs.md (experiment, machine, mold, polymer)

    Returns
    -------
    imm_ident.logs.Log with the channels of `LOG_CHANNELS`
    """
    from imm_ident.logs.from_response import response_to_log as adapt

    return adapt(resp, LOG_CHANNELS, LOG_CHANNELS, pressures=("line_pressure", "cylinder_pressure"),
                 ambient_pressure=float(resp.meta.get("ambient_pressure", AMBIENT_PRESSURE)), source="sim", metadata=metadata)
