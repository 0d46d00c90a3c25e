"""The output error of a profile over several logs: each log replayed with its measured
inputs (`imm_ident.replay.replay_log`), every output channel it has compared on a
thinned grid of its samples, weighted by the channel's noise level.

Per log the nuisance values are the transducers' zero errors (one per pressure channel)
and the initial screw position of each replayed piece. The zero errors enter the
residuals linearly (reading = true value + offset), so they are projected out exactly
(variable projection, Golub and Pereyra 1973): per log and pressure channel the weighted
residual's mean is taken away, which is the residual at the best offset for every
value of the other parameters, and its Jacobian is the projected one. The initial
positions are parameters of the optimiser like the profile's; the initial pressures and
velocity stay those the log shows (`replay.initial_states`).

A replay that fails or gives non-finite values is a bad point: every residual of that
log is BAD (in noise units), so that the optimiser steps back, never a crash.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import SimulationError
from imm_ident.refine.parameters import Parameter, with_values

#: compared samples of one channel of one log are at least this far apart [s] ...
GRID_STEP = 0.002
#: ... and at most this many (a long log is thinned further)
GRID_MAX = 1500
#: the residual of a failed replay [noise levels]
BAD = 1.0e3
#: the noise level of a channel is at least this share of its range (a channel without
#: noise, a simulated one, would otherwise get an infinite weight)
NOISE_FLOOR = 1.0e-5


@dataclass(frozen=True)
class Compared:
    """One channel of one log as compared: the thinned sample times [s] and readings [SI],
    its error level sigma [SI] and whether a zero error is projected out.

    sigma is the channel's noise level (`noise_level`) or, where the start profile's
    replay misses the channel by more than that (a systematic error of the model or the
    replay, which no parameter may remove), that RMS miss: every channel of every log
    then starts at a mean squared residual of at most one, and none drowns the others
    because its sensor is quieter than the model is right."""

    name: str
    t: np.ndarray
    y: np.ndarray
    sigma: float
    offset: bool
    noise: float = 0.0  # the noise level alone (sigma is at least the start's RMS miss)


@dataclass
class Case:
    """One log of a refinement: the log (prepared for the profile), its compared channels,
    the initial state of each piece the replay starts from and the zero errors of the
    first replay (those the pressures' initial states were read with)."""

    log: Any
    path: str
    channels: list[Compared]
    states: list[dict[str, float]]
    offsets: dict[str, float]
    rows: slice = field(default_factory=lambda: slice(0, 0))
    blocks: list[tuple[slice, bool]] = field(default_factory=list)  # per channel: rows, offset projected

    @property
    def n_pieces(self) -> int:
        return len(self.states)


def noise_level(values: np.ndarray) -> float:
    """A channel's noise level [its unit] from the data: the robust spread of its second
    differences (white noise of sigma gives second differences of sigma sqrt(6)) over
    the samples at which it changes (a slower channel is held between updates), at
    least the quantization noise q / sqrt(12) of its resolution q (the smallest step
    between readings) and NOISE_FLOOR of its range."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    if v.size > 1:  # a slower channel held between its updates: its own samples only
        v = v[np.r_[True, np.diff(v) != 0]]
    if v.size < 5:
        return 1.0
    d2 = np.diff(v, 2)
    sigma = 1.4826 * float(np.median(np.abs(d2 - np.median(d2)))) / np.sqrt(6.0)
    steps = np.abs(np.diff(v))
    steps = steps[steps > 0]
    q = float(steps.min()) if steps.size else 0.0
    span = float(np.ptp(v))
    return max(sigma, q / np.sqrt(12.0), NOISE_FLOOR * span, np.finfo(float).tiny)


def make_case(profile: dict, log: Any, path: str) -> Case:
    """The case of one log: which channels are compared (the drive's outputs the log has),
    on which samples, with which noise level; the initial states and zero errors the
    replay takes from the log (`replay`)."""
    from imm_ident.fitters.core.access import ambient
    from imm_ident.replay import PRESSURES, initial_states, pieces, replay_log, simulated_gauge, zero_errors
    from imm_ident.replay.drives import _drive, _prepared

    log = _prepared(profile, log)
    drive = _drive(profile)
    offsets = zero_errors(profile, log)
    states, _ = initial_states(profile, log, offsets=offsets)
    spans = pieces(profile, log)
    try:  # where the replay has no output (between a sweep's strokes), nothing is compared
        resp = replay_log(profile, log, initial_state=states, offsets=offsets)
    except SimulationError:
        resp = None  # the refinement reports it at its start
    channels = []
    for name in drive.compared(log):
        if name not in log.channels or len(log.channels[name]) < 5:
            continue
        ch = log.channels[name]
        inside = np.zeros(ch.t.size, bool)
        for t0, t1 in spans:
            inside |= (ch.t >= t0) & (ch.t <= t1)
        if resp is not None:
            ys = simulated_gauge(resp, name, ambient(profile))
            if ys is None:
                continue
            inside &= np.isfinite(np.interp(ch.t, resp.t, ys))
        idx = np.flatnonzero(inside & np.isfinite(ch.values))
        if idx.size < 5:
            continue
        dt = float(np.median(np.diff(ch.t)))
        stride = max(1, int(round(GRID_STEP / dt)) if dt > 0 else 1, int(np.ceil(idx.size / GRID_MAX)))
        idx = idx[::stride]
        y = ch.values[idx] - offsets.get(name, 0.0)
        sigma = noise_level(ch.values)
        if resp is not None:  # a systematic miss of the start beyond the noise sets the level
            miss = y - np.interp(ch.t[idx], resp.t, ys)
            if name in PRESSURES:
                miss = miss - miss.mean()
            sigma = max(sigma, float(np.sqrt(np.mean(miss ** 2))))
        channels.append(Compared(name, ch.t[idx], y, sigma, name in PRESSURES, noise_level(ch.values)))
    return Case(log, path, channels, [dict(s) for s in states], dict(offsets))


class Problem:
    """The weighted, offset-projected residuals of `params` and the cases' initial
    positions, and their Jacobian by finite differences over parameter columns.

    The optimiser's variables are x = (profile values / scale ..., initial positions /
    POSITION_SCALE ...); `residuals(x)` gives every case's residuals stacked.
    """

    POSITION_SCALE = 1.0e-3  # [m] the initial positions in millimetres

    def __init__(self, profile: dict, params: Sequence[Parameter], cases: Sequence[Case], *, nuisance: bool = True) -> None:
        from imm_ident.fitters.core.access import ambient

        self.profile = {k: v for k, v in profile.items() if k != "fits"}
        self.params = list(params)
        self.cases = list(cases)
        self.p0 = ambient(profile)
        self.positions: list[tuple[int, int]] = []  # (case, piece) of each initial-position variable
        if nuisance:
            self.positions = [(k, j) for k, c in enumerate(self.cases) for j in range(c.n_pieces)
                              if "screw_position" in c.states[j]]
        row = 0
        for c in self.cases:
            c.blocks = []
            start = row
            for ch in c.channels:
                c.blocks.append((slice(row, row + ch.t.size), ch.offset))
                row += ch.t.size
            c.rows = slice(start, row)
        self.n_rows = row
        self.failures: dict[int, str] = {}  # case -> the last replay failure
        self._last: tuple[bytes, list[np.ndarray]] | None = None
        self.n_replays = 0

    # ---- the variables ------------------------------------------------------------------
    @property
    def n_vars(self) -> int:
        return len(self.params) + len(self.positions)

    def x0(self) -> np.ndarray:
        prof = [p.start / p.scale for p in self.params]
        pos = [self.cases[k].states[j]["screw_position"] / self.POSITION_SCALE for k, j in self.positions]
        return np.array(prof + pos, float)

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        lo = [p.lower / p.scale for p in self.params] + [-np.inf] * len(self.positions)
        hi = [p.upper / p.scale for p in self.params] + [np.inf] * len(self.positions)
        return np.array(lo, float), np.array(hi, float)

    def values(self, x: np.ndarray) -> np.ndarray:
        """The profile values [SI] of the variables x."""
        return np.asarray(x[: len(self.params)], float) * np.array([p.scale for p in self.params])

    def states(self, x: np.ndarray, k: int) -> list[dict[str, float]]:
        states = [dict(s) for s in self.cases[k].states]
        for i, (kk, j) in enumerate(self.positions):
            if kk == k:
                states[j]["screw_position"] = float(x[len(self.params) + i]) * self.POSITION_SCALE
        return states

    # ---- residuals ----------------------------------------------------------------------
    def case_residuals(self, x: np.ndarray, k: int, *, project: bool = True) -> np.ndarray:
        """The weighted residuals (y - offset - y_sim) / sigma of case k, zero errors
        projected out (or, `project=False`, at the offsets of the first replay)."""
        from imm_ident.replay import replay_log, simulated_gauge

        c = self.cases[k]
        out = np.empty(c.rows.stop - c.rows.start)
        prof = with_values(self.profile, self.params, self.values(x))
        self.n_replays += 1
        try:
            resp = replay_log(prof, c.log, initial_state=self.states(x, k), offsets=c.offsets)
            ok = True
        except SimulationError as exc:
            self.failures[k] = exc.message
            ok = False
        at = 0
        for ch in c.channels:
            n = ch.t.size
            ys = simulated_gauge(resp, ch.name, self.p0) if ok else None
            if ys is None:
                out[at:at + n] = BAD
            else:
                r = (ch.y - np.interp(ch.t, resp.t, ys)) / ch.sigma
                if not np.all(np.isfinite(r)):
                    self.failures[k] = f"the replay gave a non-finite {ch.name}"
                    r = np.full(n, BAD)
                elif project and ch.offset:
                    r = r - r.mean()
                out[at:at + n] = r
            at += n
        return out

    def residuals(self, x: np.ndarray) -> np.ndarray:
        parts = [self.case_residuals(x, k) for k in range(len(self.cases))]
        self._last = (np.asarray(x, float).tobytes(), parts)
        return np.concatenate(parts) if parts else np.zeros(0)

    def _base(self, x: np.ndarray) -> list[np.ndarray]:
        key = np.asarray(x, float).tobytes()
        if self._last is None or self._last[0] != key:
            self.residuals(x)
        return self._last[1]

    def jacobian(self, x: np.ndarray, step: float = 1e-3, columns: Sequence[int] | None = None) -> np.ndarray:
        """d(residuals)/dx by forward differences, column by column, each column
        replaying only the logs its variable acts on; `columns` restricts it (the others
        zero)."""
        x = np.asarray(x, float)
        base = self._base(x)
        lo, hi = self.bounds()
        jac = np.zeros((self.n_rows, self.n_vars))
        n_par = len(self.params)
        for i in (range(self.n_vars) if columns is None else columns):
            h = self.params[i].step * max(1.0, abs(x[i])) if i < n_par else step  # positions [mm]: 1 um
            if x[i] + h > hi[i]:
                h = -h  # backward at an upper bound
            xi = x.copy()
            xi[i] += h
            touched = self.params[i].logs if i < n_par else (self.positions[i - n_par][0],)
            for k in touched:
                rows = self.cases[k].rows
                jac[rows, i] = (self.case_residuals(xi, k) - base[k]) / h
        return jac

    # ---- what the offsets were ----------------------------------------------------------
    def offsets(self, x: np.ndarray) -> list[dict[str, float]]:
        """Each case's zero errors [SI] at x: those of the first replay plus the mean
        residual the projection took away."""
        out = []
        for k, c in enumerate(self.cases):
            r = self.case_residuals(x, k, project=False)
            offs = dict(c.offsets)
            for ch, (rows, proj) in zip(c.channels, c.blocks):
                if proj:
                    seg = r[rows.start - c.rows.start: rows.stop - c.rows.start]
                    offs[ch.name] = offs.get(ch.name, 0.0) + float(np.mean(seg)) * ch.sigma
            out.append(offs)
        return out


def channel_costs(problem: Problem, r: np.ndarray) -> list[dict[str, dict[str, float]]]:
    """Per case and channel: the mean squared weighted residual (1 at the noise level)
    and the RMS error [SI]."""
    out = []
    for c in problem.cases:
        d = {}
        for ch, (rows, _) in zip(c.channels, c.blocks):
            seg = r[rows]
            d[ch.name] = {"cost": float(np.mean(seg ** 2)), "rmse": float(np.sqrt(np.mean(seg ** 2)) * ch.sigma),
                          "sigma": ch.sigma, "n": int(seg.size)}
        out.append(d)
    return out


def describe_failures(problem: Problem) -> list[str]:
    return [f"{problem.cases[k].path}: {msg}" for k, msg in sorted(problem.failures.items())]


__all__ = ["BAD", "Case", "Compared", "GRID_MAX", "GRID_STEP", "Problem", "channel_costs", "make_case", "noise_level",
           "describe_failures"]

