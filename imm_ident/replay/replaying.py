"""A log replayed through the simulator: the spans replayed, the transducers' zero errors,
the initial state of each span, and `replay_log`."""

from __future__ import annotations

from dataclasses import replace
from typing import Any, Mapping, Sequence

import numpy as np

from imm_ident.errors import BadInput, SimulationError
from imm_ident.fitters.core.offsets import zero_reading
from imm_ident.replay.drives import NEGATIVE_START, PRESSURES, START_WINDOW, ZERO_LIMIT, ZERO_SIGMAS, Replay, _drive, _prepared


# ---- what is replayed ---------------------------------------------------------------------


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
    from imm_ident.fitters.core.access import has_value

    out, warnings = dict(profile), []
    for key, d in upstream.defaults_of(_drive(profile).name).items():
        if not has_value(out, key):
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
