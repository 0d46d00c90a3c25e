"""Validation by replay: a log's measured inputs through the simulator, outputs compared.

Servo machine: the measured pump speed (or the commanded speed delayed by the fitted
dead time) and the valve opening drive the model, as the paper's Figs. 7-12 do; valve
machine: the two valve voltages, stroke by stroke. Every output channel the log has is
compared (`validate_log`).

Besides its inputs a replay takes two things from the log, as a machine's logs give
them (noise, transducer zero errors, any rate):

- the transducers' zero errors (`zero_errors`): each pressure transducer's reading
  where the true pressure is known. Servo machine: the screw at rest off the end stop,
  the pump standing and no melt in contact (the chamber and the supply line at tank
  pressure, the melt decompressed, eq. (22)); valve machine: at rest before the flow
  valve's first command beyond its dead zone (both chambers at tank pressure). The
  readings are the fitters' (`fitters.core.offsets.zero_reading`); one within
  ZERO_SIGMAS of its standard errors of zero is taken as none. The log's channels are
  corrected by them wherever they are read: for the initial state and in the comparison;
- the initial state at the start of each replayed piece (`initial_states`): over a rest
  at the start the mean of its samples, else the intercept of a straight line through
  the first 10 ms of samples (never a single noisy sample); pressures from the corrected
  readings, a start below zero gauge (a zero error no rest showed) taken as zero with a
  warning.

Both are inputs of the replay, so that an estimation on top of it (issue 15: per-log
initial states and sensor offsets as nuisance parameters) can set them:

    resp = replay_log(profile, log)                                   # both from the log
    resp = replay_log(profile, log, offsets={"cylinder_pressure": -1.2e5},
                      initial_state={"screw_position": 0.101})        # given; the rest from the log
    resp.meta["offsets"], resp.meta["initial_states"], resp.meta["warnings"]
    pieces(profile, log)       # the (t_start, t_end) spans replayed: one, or a sweep's strokes
    zero_errors(profile, log)  # the offsets replay_log takes by default
    initial_states(profile, log, offsets=...)   # the initial states it takes by default

`offsets` maps a channel to its zero error [SI]: reading = true value + offset; a channel
it does not name has none (`{}`: no correction). `initial_state` is one mapping of state
names (servo: screw_position [m], screw_velocity [m/s], cylinder_pressure,
pump_pressure, melt_pressure [Pa gauge]; valve: screw_position [m], line_pressure,
cylinder_pressure [Pa gauge]) for the first piece, or a list of them, one per piece; a
name a mapping lacks is taken from the log. A simulation that fails or gives a
non-finite value raises `SimulationError` (exit code 1); `validate_log` reports it as
that log's failed validation, never a crash.

The package: `drives` (each drive's Replay and the shared limits), `replaying` (spans,
zero errors, initial states, `replay_log`), `compare` (`validate_log` and its figure).
"""

from __future__ import annotations

from imm_ident.replay.compare import simulated_gauge, validate_log
from imm_ident.replay.drives import (
    CLEARANCE, H_OMEGA, N_STILL, NEGATIVE_START, PRESSURES, SETTLE, START_WINDOW, STATE, ZERO_LIMIT, ZERO_SIGMAS,
    LogValidation, Replay, ServoReplay, ValveReplay, check_log_matches, replay_step,
)
from imm_ident.replay.replaying import initial_states, pieces, replay_log, with_defaults, zero_errors

__all__ = [
    "CLEARANCE", "H_OMEGA", "N_STILL", "NEGATIVE_START", "PRESSURES", "SETTLE", "START_WINDOW", "STATE", "ZERO_LIMIT",
    "ZERO_SIGMAS", "LogValidation", "Replay", "ServoReplay", "ValveReplay", "check_log_matches", "initial_states",
    "pieces", "replay_log", "replay_step", "simulated_gauge", "validate_log", "with_defaults", "zero_errors",
]
