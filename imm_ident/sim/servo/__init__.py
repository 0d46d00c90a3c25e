"""Simulator of the servo-pump injection unit (the paper, seeds/001, eqs. (1)-(25)).

    machine = ServoMachine.from_profile(profile, mold="A")
    r = simulate(machine, experiment="injection", controller=ServoController(...), t_end=5.0)
    r = simulate(machine, experiment="injection", inputs=log)      # replay a log's inputs
    log = response_to_log(r, {"experiment": "injection", "machine": "demo-servo-01", ...})
    r = run_experiment(profile, "dry_run", options={...})          # a ready-made experiment

State (x_s, v_s, p_ci, p_p, p_ac), pressures absolute. The pump speed is an input: in
replay, the measured speed (or the set point delayed by t_dt, the paper's ideal speed
loop); with a controller, its set points delayed by t_dt. The drive torque is eq. (10)
rearranged. Solvers: "fast" (compiled fixed-step ROS2 with exact event location,
`servo_kernel`), or "bdf"/"radau"/"lsoda" (scipy's solve_ivp over the same model written
with `imm_ident.models`, replay only: the baseline and the reference of the benchmark).

The modules, in the order a run goes through them: `machine` (the `ServoMachine` from a
profile), `inputs` (logged inputs, initial state), `fast` (the compiled kernel) or
`reference` (solve_ivp), `output` (the `Response`, and the log written from it).
"""

from __future__ import annotations

import math
from typing import Any, Mapping

from imm_ident.errors import BadInput
from imm_ident.sim.response import Response
from imm_ident.sim.servo.fast import H_DEFAULT, H_REPLAY, JAC_AGE, JAC_EVERY, kernel_values, pack_parameters, run_fast
from imm_ident.sim.servo.inputs import ReplayInputs, as_replay, initial_state
from imm_ident.sim.servo.machine import (
    AIR_GAS_CONSTANT, DP_REG, OIL_TEMPERATURE, P_FLOOR, V_REG, ServoMachine, hydraulic_frequency,
)
from imm_ident.sim.servo.output import LOG_CHANNELS, PRESSURES, SolverRun, build_response, gauge, response_to_log
from imm_ident.sim.servo.reference import python_rhs, run_scipy

__all__ = [
    "AIR_GAS_CONSTANT", "DP_REG", "EXPERIMENTS", "H_DEFAULT", "H_REPLAY", "JAC_AGE", "JAC_EVERY", "LOG_CHANNELS",
    "OIL_TEMPERATURE", "PRESSURES", "P_FLOOR", "ReplayInputs", "ServoMachine", "SolverRun", "V_REG", "gauge",
    "hydraulic_frequency", "kernel_values", "pack_parameters", "python_rhs", "response_to_log", "run_experiment",
    "simulate",
]

EXPERIMENTS = ("dry_run", "melt_cushion", "injection")


# ---- the simulation ------------------------------------------------------------------
def simulate(
    machine: ServoMachine,
    *,
    experiment: str = "injection",
    inputs: Any = None,
    controller: Any = None,
    t_end: float | None = None,
    dt_out: float = 1.0e-3,
    x0: Mapping | None = None,
    solver: str = "fast",
    h: float | None = None,
    jac_every: int | None = None,
    rtol: float = 1e-6,
    atol: Mapping | None = None,
    dp_reg: float = DP_REG,
    v_reg: float = V_REG,
    metadata: Mapping | None = None,
) -> Response:
    """Simulate the servo-pump unit; returns a `Response` (SI, pressures absolute).

    Parameters
    ----------
    machine : ServoMachine (with polymer and mold as the experiment needs)
    experiment : 'dry_run' | 'melt_cushion' | 'injection' (recorded in the metadata; a
        dry run needs a machine without polymer, a melt cushion one without mold)
    inputs : replay: a `Log`, a `ReplayInputs`, or a dict {'pump_speed': (t, n)} and
        optionally {'pump_speed_setpoint': (t, n), 'servo_valve_opening': (t, x)}
    controller : a `ServoController` (controller mode); exactly one of inputs/controller
    t_end : end time [s] (replay default: the end of the inputs; controller default:
        switch-over is unknown in advance, so it is required)
    dt_out : output sample interval [s]
    x0 : initial state overrides: screw_position [m], screw_velocity [m/s],
        cylinder_pressure, pump_pressure, melt_pressure [Pa gauge]
    solver : 'fast' (compiled ROS2) or a solve_ivp method ('BDF', 'Radau', 'LSODA';
        replay only)
    h : step length of the fast solver [s] (rounded down to divide dt_out); default
        H_DEFAULT (0.5 ms) with a controller, H_REPLAY (1 ms) in a replay
    jac_every : the fast solver's finite-difference Jacobian is refreshed every this
        many steps (and after every event); default: JAC_EVERY (8) with a controller,
        every JAC_AGE (4 ms) of steps in a replay
    rtol, atol : tolerances of the scipy solvers
    """
    if experiment not in EXPERIMENTS:
        raise BadInput(f"experiment '{experiment}' is not one of {', '.join(EXPERIMENTS)}")
    if experiment == "dry_run" and machine.melt_model != "none":
        raise BadInput("a dry run has an empty barrel: build the machine without polymer")
    if experiment == "melt_cushion" and machine.mold is not None:
        raise BadInput("a melt cushion test has the nozzle closed: build the machine without mold")
    if experiment in ("melt_cushion", "injection") and machine.melt_model == "none":
        raise BadInput(f"a {experiment} experiment needs a polymer")
    if (inputs is None) == (controller is None):
        raise BadInput("give exactly one of inputs (replay) or controller")
    if h is None:
        h = H_DEFAULT if controller is not None else H_REPLAY
    if dt_out <= 0 or h <= 0:
        raise BadInput("dt_out and h must be > 0")
    replay = None
    if inputs is not None:
        replay = as_replay(inputs)
    t0 = replay.t_start if replay is not None and replay.t_start is not None else 0.0
    if t_end is None:
        if replay is None:
            raise BadInput("t_end is required with a controller")
        t_end = replay.t_stop
    if not t_end > t0:
        raise BadInput(f"t_end {t_end} must be after the start {t0}")
    x_default = machine.x_sf0 + 0.005 if math.isfinite(machine.x_sf0) else 0.15
    x_default = min(x_default, 0.95 * machine.V_ci0 / machine.A_ci)
    init = dict(replay.x0) if replay is not None else {}
    init.update(x0 or {})
    y0 = initial_state(machine, init, x_default)
    n_out = int(math.floor((t_end - t0) / dt_out + 1e-9)) + 1
    meta = {"experiment": experiment, "machine": machine.meta.get("machine", ""), "solver": solver, "p0": machine.p0}
    if machine.mold:
        meta["mold"] = machine.mold
    if machine.polymer:
        meta["polymer"] = machine.polymer
    meta.update(metadata or {})
    if solver == "fast":
        raw = run_fast(machine, replay, controller, y0, t0, n_out, dt_out, h, dp_reg, v_reg, jac_every)
    else:
        if replay is None:
            raise BadInput(f"solver '{solver}' replays logged inputs only; use solver='fast' with a controller")
        raw = run_scipy(machine, replay, y0, t0, n_out, dt_out, solver, rtol, atol, dp_reg, v_reg)
    return build_response(machine, raw, meta, controller)



# ---- ready-made experiments ------------------------------------------------------------
def run_experiment(
    profile_dict: Mapping,
    experiment: str,
    *,
    mold: str | None = None,
    polymer: str | None = None,
    options: Mapping | None = None,
) -> Response:
    """Run one experiment of logs.md on the machine of a profile, with sane defaults.

    Parameters
    ----------
    profile_dict : a servo_pump profile (plain dict)
    experiment : 'dry_run' | 'melt_cushion' | 'injection'
    mold : mold id (injection; default: the first mold of the profile)
    polymer : polymer id (melt_cushion; injection defaults to the mold's polymer)
    options : overrides, see `imm_ident.sim.controller.EXPERIMENT_OPTIONS` and
        docs/models-servo.md: for every kind t_end (or duration) [s], dt_out, h, x_start [m],
        melt_model; controller fields (speed_profile, speed_positions, switch_over,
        switch_value, packing_times, packing_pressures, pressure_limit, ...);
        'speed' ('slow' | 'fast' | a speed [m/s]) for injection; 'cushion' (melt
        contact position [m]) and 'peak_pressure' [Pa gauge, cylinder] for melt_cushion.
    """
    from imm_ident.sim.controller import build_experiment

    machine, controller, kw = build_experiment(profile_dict, experiment, mold=mold, polymer=polymer, options=dict(options or {}))
    return simulate(machine, experiment=experiment, controller=controller, **kw)
