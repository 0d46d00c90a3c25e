"""The injection strokes of a dry run as the friction fit takes them.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

`stroke_samples` turns one dry run into the friction force of its injection strokes,
F_fr = -2 A_ci p_ci - m_s dv_s/dt ((1) and (5) of [1] with p_ac = p0), with its
constant-velocity plateaus (`Plateau`) and what was found on the way (`StrokeInfo`: the
log's zero reading of the cylinder pressure, its strokes, its speeds). The rest are the
small steps of the fit on those samples: a start from the plateaus alone, a log's force
offset against eq. (2) of other logs, a subsample balanced over the speeds, and eq. (2)
for a fixed v_t0 by linear least squares.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any, Sequence

import numpy as np

from imm_ident.fitters.core.access import constant, has_value
from imm_ident.fitters.core.offsets import ZeroReading, runs
from imm_ident.fitters.core.servo_logs import Signals, prepare, quieter_velocity, zero_flow_reading
from imm_ident.fitters.core.signals import grow, odd_window, smooth
from imm_ident.fitters.core.stats import effective_samples_factor

__all__ = [
    "UNITS", "Plateau", "StrokeData", "StrokeInfo", "balanced_subsample", "linear_fit", "on_plateau", "overlap_offset", "plateau_index",
    "plateau_line", "plateau_velocity", "stroke_samples",
]

UNITS = {"d_v": "N s/m", "d_q": "N s^2/m^2", "d_c": "N", "v_t0": "m/s"}


@dataclass(frozen=True)
class Plateau:
    """A constant-velocity stretch of an injection stroke of log `log`, from t0 to t1
    [s], at the mean `velocity` [m/s, < 0] with the median friction `force` [N]."""

    log: str
    t0: float
    t1: float
    velocity: float
    force: float


@dataclass(frozen=True)
class StrokeInfo:
    """What `stroke_samples` found in a log besides the samples: whether the velocity is
    the position's derivative, the sample rate [Hz], the spikes removed, the zero reading
    of the cylinder pressure (None without a standstill) and its stretches, the injection
    strokes (t0, t1) [s] and the range of |v_s| [m/s] over their samples (None without)."""

    velocity_derived: bool
    rate: float
    spikes: int
    reading: ZeroReading | None
    still: list[tuple[float, float]]
    strokes: list[tuple[float, float]]
    v_range: tuple[float, float] | None = None


@dataclass(frozen=True)
class StrokeData:
    """Samples of the injection strokes of one log that enter the friction fit."""

    log: str
    t: np.ndarray
    v: np.ndarray
    force: np.ndarray  # F_fr from (1) and (5) [N]
    plateaus: list[Plateau]
    info: StrokeInfo | None = field(default=None, compare=False)

    def shifted(self, dF: float) -> "StrokeData":
        """The same samples with the force shifted by dF [N] (another pressure offset:
        dF = 2 A_ci d(offset))."""
        return replace(self, force=self.force + dF, plateaus=[replace(p, force=p.force + dF) for p in self.plateaus])


def stroke_samples(log: Any, profile: dict[str, Any], *, v_move: float = 1e-3, min_stroke: float = 0.1, offset: float = 0.0) -> StrokeData:
    """The friction force of the injection strokes of one dry run, and what was found (`info`).

    F_fr = -2 A_ci (p_ci - offset) - m_s a over the samples with v_s < -v_move, the screw
    off the end stop, in strokes of at least `min_stroke` seconds; samples near a
    pull-back (v_s > v_move) or near the end stop are left out. The log's own zero
    reading of the cylinder pressure is `info.reading` (a `ZeroReading` or None):
    the fitter pools those of all logs and shifts the force with `StrokeData.shifted`.
    """
    A_ci = constant(profile, "cylinder_area", "friction")
    m_s = constant(profile, "moving_mass", "friction")
    x_stop = constant(profile, "end_stop_position", "friction") if has_value(profile, "constants.end_stop_position") else 0.0
    sig = quieter_velocity(prepare(log, ["screw_position", "cylinder_pressure"], ["screw_velocity", "pump_speed"], "friction"))
    reading = zero_flow_reading(sig, "cylinder_pressure", x_stop)
    p = sig.smooth("cylinder_pressure") - offset
    force = -2.0 * A_ci * p - m_s * sig.a  # eqs. (1) and (5) of [1] with p_ac = p0
    near_stop = grow(sig.x < x_stop + 1e-3, sig.window_a)
    near_pull = grow(sig.v > v_move, sig.window_a)
    inj = (sig.v < -v_move) & ~near_stop & ~near_pull
    strokes = [(i0, i1) for i0, i1 in runs(inj) if (i1 - i0) * sig.dt >= min_stroke]
    sel = np.zeros(sig.t.size, bool)
    for i0, i1 in strokes:
        # smoothing windows reach over the edges of a stroke: leave half a window out
        h = sig.window_a // 2
        sel[i0 + h : max(i0 + h, i1 - h)] = True
    # constant-velocity plateaus: |a| small for at least 0.1 s, and the velocity smoothed
    # over 0.1 s within 10 % (+ 0.5 mm/s) of its mean (the 25 ms velocity's own noise,
    # a velocity transducer's or an encoder's at a slow rate, would hide a plateau)
    plateaus = []
    v_range = None
    if sel.any():
        vs = np.abs(sig.v[sel])
        w_wide = odd_window(1.0 / sig.dt, 0.1)
        v_wide = smooth(sig.v, w_wide, 0, sig.dt)
        a_wide = smooth(sig.v, w_wide, 1, sig.dt)
        a_thr = max(0.02, 0.05 * float(np.percentile(np.abs(a_wide[sel]), 99)))
        flat = sel & (np.abs(a_wide) < a_thr)
        for i0, i1 in runs(flat):
            if (i1 - i0) * sig.dt >= 0.1:
                vv = v_wide[i0:i1]
                if np.ptp(vv) < 0.1 * np.abs(vv).mean() + 5e-4:
                    vm = plateau_velocity(sig, i0, i1)
                    plateaus.append(Plateau(log.name, float(sig.t[i0]), float(sig.t[i1 - 1]), vm, float(np.median(force[i0:i1]))))
        v_range = (float(vs.min()), float(vs.max()))
    info = StrokeInfo(
        sig.velocity_derived, 1.0 / sig.dt, sum((sig.spikes or {}).values()), reading, list(reading.stretches) if reading is not None else [],
        [(float(sig.t[i0]), float(sig.t[i1 - 1])) for i0, i1 in strokes], v_range,
    )
    return StrokeData(log.name, sig.t[sel], sig.v[sel], force[sel], plateaus, info)


def plateau_velocity(sig: Signals, i0: int, i1: int) -> float:
    """Mean screw velocity [m/s] over samples i0..i1-1: the distance travelled over the
    time (the position's noise over the plateau's length, not the velocity's per sample);
    the mean of the velocity channel when the log has no position."""
    if sig.x is None or i1 - i0 < 2:
        return float(np.mean(sig.v[i0:i1]))
    t, x = sig.t[i0:i1], sig.raw["screw_position"][i0:i1]
    return float(np.polyfit(t - t[0], x, 1)[0])


def plateau_line(plateaus: Sequence[Plateau]) -> tuple[float, float] | None:
    """d_v, d_c of a straight line F = d_v v - d_c through the plateaus' mean forces.

    `plateaus` are those of the injection strokes (v < 0). The
    starting guess that knows nothing of the machine: with one speed the line is flat
    (d_v = 0), without a plateau there is none.
    """
    if not plateaus:
        return None
    vm = np.array([p.velocity for p in plateaus], float)
    Fm = np.array([p.force for p in plateaus], float)
    if vm.size >= 2 and np.ptp(vm) > 0:
        slope, icpt = np.polyfit(vm, Fm, 1)
    else:
        slope, icpt = 0.0, float(np.mean(Fm))
    return max(float(slope), 0.0), max(-float(icpt), 0.0)


def overlap_offset(log: StrokeData, values: dict[str, float], v_range: tuple[float, float]) -> tuple[float, float] | None:
    """A log's force offset [N] against eq. (2) fitted to other logs, and its error.

    `values` are d_v, d_q, d_c, v_t0 fitted to the logs whose zero is known, `v_range`
    the |v_s| they covered [m/s]. Over the samples of `log` inside that range, the mean
    difference of its force from (2) is its offset; the error is their scatter over the
    square root of the effective number of independent samples. None with fewer than 20
    shared samples.
    """
    from imm_ident.models.friction import cylinder_friction

    m = (np.abs(log.v) >= v_range[0]) & (np.abs(log.v) <= v_range[1])
    if int(m.sum()) < 20:
        return None
    r = log.force[m] - cylinder_friction(log.v[m], values["d_v"], values["d_q"], values["d_c"], values["v_t0"])  # eq. (2)
    infl = effective_samples_factor(r)
    return float(np.mean(r)), float(np.std(r, ddof=1) * math.sqrt(infl / r.size))


def on_plateau(d: StrokeData) -> np.ndarray:
    """True for the samples of `d` on one of its constant-velocity plateaus."""
    return plateau_index(d) > 0


def plateau_index(d: StrokeData) -> np.ndarray:
    """1 + the index of the plateau each sample of `d` lies on, 0 for the transients."""
    k = np.zeros(d.t.size, int)
    for j, p in enumerate(d.plateaus):
        k[(d.t >= p.t0) & (d.t <= p.t1)] = j + 1
    return k


def balanced_subsample(v: np.ndarray, n: int, bins: int = 24) -> np.ndarray:
    """Indices of about `n` samples spread evenly over log |v| (at most n / occupied bins
    from each of `bins` bins, evenly strided within it): a long slow plateau of one log
    (80 % of all samples, say) would otherwise decide a robust fit alone and call the
    other speeds outliers."""
    lv = np.log(np.maximum(np.abs(v), 1e-12))
    edges = np.linspace(lv.min(), lv.max() + 1e-12, bins + 1)
    b = np.clip(np.digitize(lv, edges) - 1, 0, bins - 1)
    occupied = np.unique(b)
    cap = max(1, n // occupied.size)
    out = []
    for k in occupied:
        idx = np.flatnonzero(b == k)
        out.append(idx[:: max(1, idx.size // cap)])
    return np.sort(np.concatenate(out))


def linear_fit(v: np.ndarray, F: np.ndarray, v_t0: float, w: np.ndarray | None = None, const: bool = False) -> tuple[np.ndarray, float]:
    """d_v, d_q, d_c of eq. (2) (and a constant) for a fixed v_t0 by linear least squares."""
    cols = [v, v * np.abs(v), np.tanh(v / v_t0)] + ([np.ones_like(v)] if const else [])
    X = np.column_stack(cols)
    if w is not None:
        X = X * w[:, None]
        F = F * w
    coef = np.linalg.solve(X.T @ X + 1e-12 * np.eye(X.shape[1]) * np.trace(X.T @ X), X.T @ F)
    r = F - X @ coef
    return coef, float(np.dot(r, r))

