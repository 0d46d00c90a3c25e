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
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from imm_ident import registry
from imm_ident.errors import BadInput, SimulationError
from imm_ident.fitters.core.access import ambient
from imm_ident.fitters.core.offsets import runs, zero_reading
from imm_ident.validation import ChannelComparison, compare_channel

PRESSURES = {"cylinder_pressure", "pump_pressure", "line_pressure", "melt_pressure"}

#: the state names `initial_state` takes, per drive (pressures gauge): the registry's
STATE = {d.name: d.state for d in registry.DRIVES}

#: Readings beyond these [Pa] at a rest are not taken for a zero error (the rest is then
#: not at tank pressure): twice the largest zero error of shared/spec/machine-ranges.md
#: section 9 (1 % FS) on the largest standard transducers (600 bar hydraulic, 5000 bar melt).
ZERO_LIMIT = {"cylinder_pressure": 1.2e6, "pump_pressure": 1.2e6, "line_pressure": 1.2e6, "melt_pressure": 1.0e7}

#: A zero reading this many of its standard errors from zero is a zero error. At three a
#: transducer without one is corrected by a reading of noise on one channel in 370
#: (a valve sweep of the zoo: -0.24 bar read on a true zero from a 0.2 s rest at 250 Hz,
#: and its cylinder pressure fitted 6 points under its noise floor); at four on one in
#: 16000, while the zero errors of machine-ranges.md section 9 are tens of standard errors.
ZERO_SIGMAS = 4.0
#: a servo replay's step resolves the hydraulic natural frequency: h omega <= H_OMEGA
H_OMEGA = 0.4
#: [s] the straight line through the first samples of a piece that starts moving
START_WINDOW = 0.01
#: [Pa] a start this far below zero gauge is named in a warning (noise stays well inside)
NEGATIVE_START = 2.0e4
#: [m] a rest this close to the end stop or the melt is not taken for a zero reading
CLEARANCE = 5.0e-4
#: [rev/s] the pump turns (fitters.core.offsets.standstill: 12 rpm, above the speed noise)
N_STILL = 0.2
#: [s] left out before the pump first turns: the pressure builds before the screw moves
SETTLE = 0.02


@dataclass(frozen=True)
class LogValidation:
    """One log's replay compared: per channel figures, the offsets it was corrected by,
    warnings, and `error` when the replay failed (then `channels` is empty)."""

    log: str
    channels: list[ChannelComparison]
    plots: list[Path] = field(default_factory=list)
    offsets: dict[str, float] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    error: str | None = None

    @property
    def passed(self) -> bool:
        return self.error is None and all(c.passed for c in self.channels)

    def to_json(self) -> dict[str, Any]:
        return {"log": self.log, "passed": self.passed, "error": self.error, "offsets": dict(self.offsets),
                "warnings": list(self.warnings), "channels": [c.to_json() for c in self.channels]}


def check_log_matches(profile: dict, log: Any) -> None:
    """A log of another machine, or of a mold the profile lacks, is bad input."""
    mid = profile["machine"]["id"]
    if log.machine and log.machine != mid:
        raise BadInput(f"log is of machine '{log.machine}', the profile is of '{mid}'", path=log.path)
    if log.mold and log.mold not in (profile.get("molds") or {}):
        raise BadInput(f"log is of mold '{log.mold}', which the profile has no model of (molds: "
                       f"{', '.join(profile.get('molds') or {}) or 'none'})", path=log.path)


class Replay:
    """What a replay does differently on one drive (the registry's drive entry names
    its class): which logs it takes, the pieces it simulates, when the machine first
    acts, where the transducers rest at tank pressure, and the simulation itself."""

    def __init__(self, entry: registry.Drive) -> None:
        self.name = entry.name
        self.state = entry.state
        self.outputs = entry.outputs

    def check(self, log: Any) -> None:
        """BadInput for a log this drive's replay cannot take."""
        raise NotImplementedError

    def pieces(self, log: Any) -> list[tuple[float, float]]:
        raise NotImplementedError

    def acts_at(self, profile: Mapping, log: Any, t0: float, t1: float) -> float:
        """[s] When the drive first acts in the piece [t0, t1] (t1: not at all)."""
        raise NotImplementedError

    def at_tank(self, profile: Mapping, log: Any, x: Any, rest: np.ndarray) -> np.ndarray:
        """The samples of the rest `rest` at which the pressures are at tank pressure."""
        return rest

    def compared(self, log: Any) -> tuple[str, ...]:
        """The output channels a validation of `log` compares (those that move in it)."""
        return self.outputs

    def run(self, profile: dict, log: Any, spans: Sequence[tuple[float, float]], states: Sequence[Mapping[str, float]]):
        raise NotImplementedError


class ServoReplay(Replay):
    """The servo-pump machine: the measured pump speed (or the set point delayed by the
    dead time) drives the model over the whole log."""

    def check(self, log: Any) -> None:
        exp = log.experiment
        if exp not in ("dry_run", "melt_cushion", "injection"):
            raise BadInput(f"experiment '{exp}' is not one of a servo-pump machine", path=log.path)
        log.require("screw_position", needed_by="servo-pump replay")
        if "pump_speed" not in log and "pump_speed_setpoint" not in log:
            log.require("pump_speed", needed_by="servo-pump replay")

    def pieces(self, log: Any) -> list[tuple[float, float]]:
        ch = _speed_channel(log)
        return [(float(ch.t[0]), float(ch.t[-1]))]

    def acts_at(self, profile: Mapping, log: Any, t0: float, t1: float) -> float:
        # until the pump turns (|n_p| of the speed input at N_STILL or more), less SETTLE
        n = _speed_channel(log)
        sel = (n.t >= t0) & (n.t <= t1)
        t, acts = n.t[sel], np.abs(n.values[sel]) >= N_STILL
        return float(t[int(np.argmax(acts))]) - SETTLE if acts.any() else float(t1)

    def at_tank(self, profile: Mapping, log: Any, x: Any, rest: np.ndarray) -> np.ndarray:
        # at tank pressure only off the end stop and the melt
        for x_off in (_value(profile, "constants", "end_stop_position"), _melt_front(profile, log)):
            if x_off is not None:
                rest &= x.values > x_off + CLEARANCE
        return rest

    def run(self, profile: dict, log: Any, spans: Sequence[tuple[float, float]], states: Sequence[Mapping[str, float]]):
        return _replay_servo(profile, log, states[0], self.outputs)


class ValveReplay(Replay):
    """The valve machine: the two logged valve voltages drive the model, stroke by stroke."""

    def check(self, log: Any) -> None:
        exp = log.experiment
        if exp not in ("flow_valve_sweep", "relief_valve_steps"):
            raise BadInput(f"experiment '{exp}' cannot be replayed on a valve machine", path=log.path)
        log.require("flow_valve_voltage", "relief_valve_voltage", "screw_position", needed_by="valve-machine replay")

    def pieces(self, log: Any) -> list[tuple[float, float]]:
        vf = log["flow_valve_voltage"]
        if log.experiment == "relief_valve_steps":
            return [(float(vf.t[0]), float(vf.t[-1]))]
        x = log["screw_position"]
        out = [(a, b) for a, b in _forward_strokes(x.t, x.values) if np.count_nonzero((vf.t >= a) & (vf.t <= b)) >= 10]
        if not out:
            raise BadInput("no stroke long enough to replay", path=log.path)
        return out

    def acts_at(self, profile: Mapping, log: Any, t0: float, t1: float) -> float:
        # until the flow-valve command first leaves its dead zone: the last sample before
        vf = log["flow_valve_voltage"]
        sel = (vf.t >= t0) & (vf.t <= t1)
        t, acts = vf.t[sel], vf.values[sel] > (_value(profile, "flow_valve", "dead_zone_voltage") or 0.0)
        return float(t[max(int(np.argmax(acts)) - 1, 0)]) if acts.any() else float(t1)

    def compared(self, log: Any) -> tuple[str, ...]:
        if log.experiment == "relief_valve_steps":  # the ram is held: only pressures move
            return ("line_pressure", "cylinder_pressure")
        return self.outputs

    def run(self, profile: dict, log: Any, spans: Sequence[tuple[float, float]], states: Sequence[Mapping[str, float]]):
        return _replay_valve(profile, log, spans, states, self.outputs)


def _drive(profile: Mapping) -> Replay:
    """The replay of the profile's drive (its registry entry's `replay`)."""
    name = profile["machine"]["drive"]
    try:
        entry = registry.drive(name)
    except KeyError:
        raise BadInput(f"unknown drive '{name}'") from None
    return registry.load(entry.replay)(entry)


def _prepared(profile: Mapping, log: Any) -> Any:
    """The log as the profile's machine sees it (screw volume as position), checked."""
    from imm_ident.logs.geometry import for_profile

    check_log_matches(profile, log)
    (log,) = for_profile([log], profile)
    _drive(profile).check(log)
    return log


# ---- what is replayed ---------------------------------------------------------------------
def _speed_channel(log: Any):
    return log["pump_speed"] if "pump_speed" in log else log["pump_speed_setpoint"]


def pieces(profile: Mapping, log: Any) -> list[tuple[float, float]]:
    """The (t_start, t_end) spans [s] a replay of `log` simulates.

    Servo machine: the span of the pump-speed input. Valve machine: relief-valve steps
    in one piece; a sweep's forward strokes, each from the end of one pull-back to the
    start of the next (the pull-backs are not modelled, logs.md), those with fewer than
    10 command samples left out.
    """
    log = _prepared(profile, log)
    return _pieces(_drive(profile), log)


def _pieces(drive: Replay, log: Any) -> list[tuple[float, float]]:
    return drive.pieces(log)


def _forward_strokes(t: np.ndarray, x: np.ndarray, v_back: float = 1e-3, travel: float = 1e-3) -> list[tuple[float, float]]:
    """Spans of a sweep between its pull-backs. A pull-back moves the ram back (x rising)
    faster than `v_back` [m/s] over 20 ms and by more than `travel` [m] in all: the
    position's noise does the first now and then, never the second."""
    n = max(2, int(round(0.02 / np.median(np.diff(t)))))  # 20 ms difference quotient
    v = np.zeros_like(x)
    v[n:] = (x[n:] - x[:-n]) / (t[n:] - t[:-n])
    back = v > v_back
    for i0, i1 in runs(back):
        if x[min(i1, x.size - 1)] - x[max(i0 - n, 0)] < travel:
            back[i0:i1] = False
    back = np.convolve(back, np.ones(n, bool), mode="same")[: t.size] > 0  # widen by the window
    return [(float(t[i0]), float(t[i1 - 1])) for i0, i1 in runs(~back)]


def _rest_end(profile: Mapping, drive: Replay, log: Any, t0: float, t1: float) -> float | None:
    """End [s] of the rest a piece starts with, None when the machine acts at once.

    The machine rests until its drive first acts: servo, until the pump turns (|n_p| of
    the speed input at N_STILL or more), less SETTLE (the pressure builds before the screw
    moves); valve, until the flow-valve command first leaves its dead zone (no flow into
    the line before it). The position is not asked: its noise on a valve machine's
    transducer moves more than a standing ram.
    """
    t_act = drive.acts_at(profile, log, t0, t1)
    x = log["screw_position"]
    return t_act if np.count_nonzero((x.t >= t0) & (x.t <= t_act)) >= 3 else None


# ---- zero errors ----------------------------------------------------------------------------
def zero_errors(profile: Mapping, log: Any) -> dict[str, float]:
    """Each pressure transducer's zero error [Pa] that the log's rests show (module doc).

    A channel without such a rest, or whose reading is within ZERO_SIGMAS of its
    standard errors of zero, is left out (no correction).
    """
    log = _prepared(profile, log)
    return _zero_errors(profile, _drive(profile), log)


def _zero_errors(profile: Mapping, drive: Replay, log: Any) -> dict[str, float]:
    x = log["screw_position"]
    rest_end = _rest_end(profile, drive, log, float(x.t[0]), float(x.t[-1]))
    if rest_end is None:
        return {}
    rest = drive.at_tank(profile, log, x, x.t <= rest_end)
    out: dict[str, float] = {}
    for name, limit in ZERO_LIMIT.items():
        if name not in log or name not in drive.outputs:
            continue
        ch = log[name]
        mask = np.interp(ch.t, x.t, rest.astype(float), left=0.0, right=0.0) > 0.999
        r = zero_reading(log.name, ch.t, ch.values, mask, limit=limit)
        if r is not None and abs(r.value) > ZERO_SIGMAS * r.stderr:
            out[name] = r.value
    return out


def _value(profile: Mapping, section: str, key: str) -> float | None:
    node = (profile.get(section) or {}).get(key)
    value = node.get("value") if isinstance(node, Mapping) else node
    try:
        return None if value is None else float(value)
    except (TypeError, ValueError):
        return None


def _melt_front(profile: Mapping, log: Any) -> float | None:
    """Where the screw meets the melt in this log [m]: the mold's fill start, the melt
    contact of a cushion test; None for a dry run."""
    if log.experiment == "melt_cushion":
        return _melt_contact(log)
    if log.experiment == "injection" and log.mold:
        return _value((profile.get("molds") or {}), log.mold, "fill_start")
    return None


def _melt_contact(log: Any) -> float:
    """Where the screw first meets the melt in a cushion test: the melt (or cylinder)
    pressure leaves its starting level."""
    name = "melt_pressure" if "melt_pressure" in log else "cylinder_pressure"
    log.require("screw_position", name, needed_by="melt cushion replay")
    p = log[name]
    x = log["screw_position"].at(p.t)
    base = np.median(p.values[: max(5, p.values.size // 50)])
    rise = np.flatnonzero(p.values > base + 0.02 * (np.max(p.values) - base))
    return float(x[rise[0]]) if rise.size else float(x[0])


# ---- initial states -------------------------------------------------------------------------
def _start_value(ch: Any, t0: float, rest_end: float | None) -> float:
    """A channel's value at t0: the mean over the rest [t0, rest_end] (within 4 robust
    sigmas of its median), else the intercept at t0 of a straight line through the
    samples of the first START_WINDOW (at least three)."""
    if rest_end is not None:
        v = ch.values[(ch.t >= t0) & (ch.t <= rest_end)]
        if v.size >= 3:
            med = float(np.median(v))
            s = 1.4826 * float(np.median(np.abs(v - med)))
            inside = v[np.abs(v - med) <= 4.0 * s] if s > 0 else v
            return float(np.mean(inside))
    i0 = int(np.searchsorted(ch.t, t0))
    i1 = max(int(np.searchsorted(ch.t, t0 + START_WINDOW, side="right")), i0 + 3)
    t, v = ch.t[i0:i1], ch.values[i0:i1]
    if t.size < 3:
        return float(ch.at(np.array([t0]))[0])
    slope, icpt = np.polyfit(t - t0, v, 1)
    return float(icpt)


def _start_slope(ch: Any, t0: float) -> float:
    i0 = int(np.searchsorted(ch.t, t0))
    i1 = max(int(np.searchsorted(ch.t, t0 + START_WINDOW, side="right")), i0 + 3)
    t, v = ch.t[i0:i1], ch.values[i0:i1]
    return float(np.polyfit(t - t0, v, 1)[0]) if t.size >= 3 else 0.0


def initial_states(profile: Mapping, log: Any, *, offsets: Mapping[str, float] | None = None) -> tuple[list[dict[str, float]], list[str]]:
    """The state at the start of each piece (`pieces`) as the log shows it, and warnings.

    `offsets` as in `replay_log` (None: `zero_errors`). Pressures gauge [Pa], corrected by
    the offsets; a start below zero gauge is taken as zero (a warning names it when it is
    below by more than NEGATIVE_START).
    """
    log = _prepared(profile, log)
    drive = _drive(profile)
    if offsets is None:
        offsets = _zero_errors(profile, drive, log)
    return _initial_states(profile, drive, log, _pieces(drive, log), offsets)


def _initial_states(profile: Mapping, drive: Replay, log: Any, spans: Sequence[tuple[float, float]], offsets: Mapping[str, float]) -> tuple[list[dict[str, float]], list[str]]:
    states, warnings = [], []
    for k, (t0, t1) in enumerate(spans):
        rest_end = _rest_end(profile, drive, log, t0, t1)
        st: dict[str, float] = {}
        for name in drive.state:
            if name == "screw_velocity":
                continue
            if name not in log or not len(log[name]):
                continue
            value = _start_value(log[name], t0, rest_end) - float(offsets.get(name, 0.0))
            if name in PRESSURES and value < 0.0:
                if value < -NEGATIVE_START:
                    where = f" of stroke {k + 1}" if len(spans) > 1 else ""
                    warnings.append(f"{log.name}: {name} reads {value / 1e5:+.2f} bar at the start{where} (t = {t0:.3f} s), "
                                    "below tank pressure: a zero error no rest showed? started at 0 bar gauge")
                value = 0.0
            st[name] = value
        if "screw_velocity" in drive.state:
            if rest_end is not None:
                st["screw_velocity"] = 0.0
            elif "screw_velocity" in log and len(log["screw_velocity"]):
                st["screw_velocity"] = _start_value(log["screw_velocity"], t0, None)
            else:
                st["screw_velocity"] = _start_slope(log["screw_position"], t0)
        states.append(st)
    return states, warnings


# ---- the replay -------------------------------------------------------------------------------
def replay_log(profile: dict, log: Any, *, initial_state: Mapping[str, float] | Sequence[Mapping[str, float]] | None = None,
               offsets: Mapping[str, float] | None = None):
    """Simulate the machine of `profile` with the inputs of `log`: a `Response`.

    `initial_state` and `offsets` as the module doc says (None: from the log). The
    response's meta holds what was used: `offsets`, `initial_states` (one per piece),
    `pieces`, `warnings` (the simulator's defaults, starts below tank pressure).
    Raises `SimulationError` when the simulation fails or gives non-finite values,
    `BadInput` for a log or a state the machine cannot run.
    """
    log = _prepared(profile, log)
    drive = _drive(profile)
    profile, warnings = with_defaults(profile)
    spans = _pieces(drive, log)
    offs = _zero_errors(profile, drive, log) if offsets is None else {str(k): float(v) for k, v in offsets.items()}
    states, start_warnings = _initial_states(profile, drive, log, spans, offs)
    warnings += start_warnings
    for k, given in enumerate(_given_states(initial_state, len(spans), log)):
        unknown = set(given) - set(drive.state)
        if unknown:
            raise BadInput(f"unknown initial state '{sorted(unknown)[0]}' (a {drive.name} replay takes: {', '.join(drive.state)})", path=log.path)
        states[k].update({n: float(v) for n, v in given.items()})
    try:
        resp = drive.run(profile, log, spans, states)
    except (ArithmeticError, ValueError, np.linalg.LinAlgError) as exc:  # the numerics, not the input
        raise SimulationError(f"replay failed: {type(exc).__name__}: {exc}", path=log.path) from exc
    except SimulationError as exc:
        raise SimulationError(exc.message, path=log.path) from exc
    warnings = list(resp.meta.get("warnings", [])) + warnings
    meta = dict(resp.meta, offsets=offs, initial_states=states, pieces=spans, warnings=warnings)
    return replace(resp, meta=meta)


def with_defaults(profile: Mapping) -> tuple[dict, list[str]]:
    """`profile` with the sourced default of each value of its drive's model that an
    earlier fit may have left undetermined (`fitters.core.upstream`: friction.v_t0 of the
    servo machine, friction.breakaway_velocity of the valve machine) where it lacks one,
    as the downstream fitters take them; and a warning per default used."""
    from imm_ident.fitters.core import upstream

    out, warnings = dict(profile), []
    for key, d in upstream.defaults_of(_drive(profile).name).items():
        if not upstream.has_parameter(out, key.split(".")):
            out = upstream.with_value(out, key, d.value, d.unit)
            warnings.append(f"{key} is not in the profile (an earlier fit left it undetermined): the replay uses its "
                            f"default {d.value:g} {d.unit} ({d.source})")
    return out, warnings


def _given_states(initial_state, n: int, log: Any) -> list[Mapping[str, float]]:
    if initial_state is None:
        return []
    if isinstance(initial_state, Mapping):
        return [initial_state]
    given = list(initial_state)
    if len(given) != n:
        raise BadInput(f"{len(given)} initial states for {n} replayed pieces", path=log.path)
    return given


def _finite(resp: Any, names: Sequence[str], where: str) -> None:
    """A response whose outputs are not all finite is a failed simulation."""
    for name in names:
        y = np.asarray(resp.signals.get(name, ()), float)
        bad = ~np.isfinite(y)
        if bad.any():
            t = float(resp.t[int(np.argmax(bad))])
            raise SimulationError(f"{where} simulation gave a non-finite {name} at t = {t:.6g} s")


def _replay_servo(profile: dict, log: Any, state: Mapping[str, float], outputs: Sequence[str]):
    """The measured pump speed (else the set point delayed by t_dt) drives the model."""
    from imm_ident.sim.servo import ServoMachine, simulate

    exp = log.experiment
    polymer = log.polymer if exp in ("melt_cushion", "injection") else None
    if polymer is None and exp != "dry_run":
        polymer = next(iter(profile.get("polymers") or {}), None)
    machine = ServoMachine.from_profile(profile, polymer=polymer, mold=log.mold if exp == "injection" else None)
    if exp == "melt_cushion":
        machine = machine.with_cushion(_melt_contact(log))
    resp = simulate(machine, experiment=exp, inputs=log, x0=dict(state), metadata={"log": log.name}, h=replay_step(machine))
    _finite(resp, outputs, "servo")
    return resp


def replay_step(machine: Any) -> float:
    """[s] The servo replay's step: the simulator's replay step (H_REPLAY, 1 ms), shorter
    where the machine's hydraulic natural frequency needs it (h omega <= H_OMEGA, the
    rule the zoo's machines are simulated by). A stiffer machine stepped at 1 ms rings at
    the friction's kink near v = 0: a zoo machine (omega ~ 2000 1/s) chattered at +-0.1
    m/s through its packing, its pressures 50 % off, where at 0.17 ms they fit 99 %."""
    from imm_ident.sim.servo import H_REPLAY, hydraulic_frequency

    return min(H_REPLAY, H_OMEGA / hydraulic_frequency(machine))


def _replay_valve(profile: dict, log: Any, spans: Sequence[tuple[float, float]], states: Sequence[Mapping[str, float]],
                  outputs: Sequence[str]):
    """The two logged valve voltages drive the model, piece by piece, each from its own
    initial state; the pull-backs between a sweep's strokes are gaps (NaN)."""
    from imm_ident.sim.valve import ValveMachine

    machine = ValveMachine.from_profile(profile)
    vf = log["flow_valve_voltage"]
    x = log["screw_position"]
    fixed = log.experiment == "relief_valve_steps"
    parts = []
    for (t0, t1), st in zip(spans, states):
        sel = (vf.t >= t0) & (vf.t <= t1)
        t = vf.t[sel]
        r = machine.simulate(
            t, vf.values[sel], log["relief_valve_voltage"].at(t), x0=float(st.get("screw_position", x.at(t[:1])[0])),
            fixed=fixed, line_pressure0=st.get("line_pressure"), cylinder_pressure0=st.get("cylinder_pressure"), t_end=float(t[-1]))
        _finite(r, outputs, "valve")
        parts.append(r)
    if len(parts) == 1:
        return parts[0]
    ts, sig = [], {k: [] for k in parts[0].signals}
    for r in parts:  # NaN at both ends of every gap: nothing is interpolated across it
        ts += [r.t, [r.t[-1] + 1e-9]]
        for k in sig:
            sig[k] += [np.asarray(r.signals[k], float), [np.nan]]
    phases = tuple(ph for r in parts for ph in r.phases)
    events = {f"{k}@{i}": v for i, r in enumerate(parts) for k, v in r.events.items()}
    return replace(parts[0], t=np.concatenate(ts[:-1]), signals={k: np.concatenate(v[:-1]) for k, v in sig.items()},
                   phases=phases, events=events)


# ---- the comparison -----------------------------------------------------------------------------
def simulated_gauge(resp: Any, name: str, p0: float) -> np.ndarray | None:
    """The simulated channel in the log's terms (pressures gauge)."""
    if name + "_gauge" in resp.signals:
        return np.asarray(resp.signals[name + "_gauge"], float)
    if name not in resp.signals:
        return None
    y = np.asarray(resp.signals[name], float)
    return y - p0 if name in PRESSURES else y


def validate_log(profile: dict, log: Any, *, min_fit: dict[str, float] | None = None, plot_dir: Path | None = None,
                 offsets: Mapping[str, float] | None = None) -> LogValidation:
    """Replay one log and compare each output channel it has, overall and per phase.

    The measured channels are corrected by the zero errors (`offsets`, None: the log's
    own, `zero_errors`) before they are compared. A replay that fails (`SimulationError`)
    is a failed validation with its reason in `error`.
    """
    min_fit = min_fit or {}
    log = _prepared(profile, log)
    outputs = _drive(profile).compared(log)
    known = [c for c in outputs if c in log.channels]
    missing = [c for c in min_fit if c not in known]
    if missing:
        raise BadInput(f"threshold for channel '{missing[0]}', which the log lacks or the model does not give", path=log.path)
    try:
        resp = replay_log(profile, log, offsets=offsets)
    except SimulationError as exc:
        return LogValidation(str(log.path), [], error=exc.message)
    offs = resp.meta["offsets"]
    p0 = ambient(profile)
    comps = []
    for name in known:
        ys = simulated_gauge(resp, name, p0)
        if ys is None:
            continue
        ch = log.channels[name]
        comps.append(compare_channel(name, ch.t, ch.values - offs.get(name, 0.0), resp.t, ys, unit=_unit(name),
                                     phases=resp.phases, threshold=min_fit.get(name)))
    plots = _plot(log, resp, comps, p0, offs, plot_dir) if plot_dir is not None else []
    return LogValidation(str(log.path), comps, plots, offsets=dict(offs), warnings=list(resp.meta["warnings"]))


def _unit(name: str) -> str:
    """The SI unit of a canonical channel (logs.md)."""
    from imm_ident.logs.units import SI_UNIT, channel_kind

    return SI_UNIT.get(channel_kind(name) or "", "")


def _plot(log: Any, resp: Any, comps: list[ChannelComparison], p0: float, offsets: Mapping[str, float], outdir: Path) -> list[Path]:
    from imm_ident.plotting import save, subplots

    n = len(comps)
    if n == 0:
        return []
    fig, axes = subplots(n, 2, figsize=(11, 2.2 * n), squeeze=False, gridspec_kw={"width_ratios": [3, 1.4]})
    for k, (row, c) in enumerate(zip(axes, comps)):
        ch = log.channels[c.channel]
        y = ch.values - offsets.get(c.channel, 0.0)
        ys = simulated_gauge(resp, c.channel, p0)
        scale, unit = (1e-5, "bar") if c.channel in PRESSURES else ((1e3, "mm") if c.channel == "screw_position" else
                                                                     ((1e3, "mm/s") if c.channel == "screw_velocity" else (1.0, c.unit)))
        a, r = row
        a.plot(ch.t, y * scale, lw=0.8, label="measured" + (" (zero error removed)" if c.channel in offsets else ""))
        a.plot(resp.t, ys * scale, lw=0.8, label="simulated")
        for i, (pname, t0, t1) in enumerate(resp.phases):
            a.axvspan(t0, t1, color=f"C{(i + 2) % 10}", alpha=0.08, label=pname if k == 0 else None)
        a.set_ylabel(f"{c.channel}\n[{unit}]", fontsize=8)
        a.set_title(f"fit {c.overall.fit_percent:.1f} %" + (f" (threshold {c.threshold:g} %)" if c.threshold else ""), fontsize=8)
        inside = (ch.t >= resp.t[0]) & (ch.t <= resp.t[-1])
        r.plot(ch.t[inside], (y[inside] - np.interp(ch.t[inside], resp.t, ys)) * scale, lw=0.6, color="C3")
        r.set_title("residual", fontsize=8)
    axes[0, 0].legend(fontsize=7, loc="best")
    axes[-1, 0].set_xlabel("time [s]")
    axes[-1, 1].set_xlabel("time [s]")
    return [save(fig, outdir, Path(log.name).stem, dpi=90)]


__all__ = ["LogValidation", "Replay", "STATE", "ServoReplay", "ValveReplay", "check_log_matches", "initial_states", "pieces", "replay_log", "simulated_gauge",
           "validate_log", "with_defaults", "zero_errors"]
