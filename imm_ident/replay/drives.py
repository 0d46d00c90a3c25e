"""The drives' replays: what each machine replays, from which inputs, and its comparison
settings (`Replay`, `ServoReplay`, `ValveReplay`, named by the registry's drive entries),
and the limits and settings every replay shares."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from imm_ident import registry
from imm_ident.errors import BadInput, SimulationError
from imm_ident.fitters.core.offsets import runs
from imm_ident.validation import ChannelComparison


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
    bands: Any = None  # the prediction bands (`replay.bands.Bands`) when they were asked for

    @property
    def passed(self) -> bool:
        return self.error is None and all(c.passed for c in self.channels)

    def to_json(self) -> dict[str, Any]:
        out = {"log": self.log, "passed": self.passed, "error": self.error, "offsets": dict(self.offsets),
               "warnings": list(self.warnings), "channels": [c.to_json() for c in self.channels]}
        if self.bands is not None:
            out["bands"] = self.bands.to_json()
        return out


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


# ---- what the drives replay with -----------------------------------------------------------
def _speed_channel(log: Any):
    return log["pump_speed"] if "pump_speed" in log else log["pump_speed_setpoint"]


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
