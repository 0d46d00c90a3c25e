"""What the valve machine's fitters share: the logs' check, one grid, the zero reference, metrics.

- `check_logs`: every log is of the experiment and has the channels (one-line errors);
- `on_common_grid`: channels on the stamps of the fastest of them;
- `initial_rest`, `rest_zero`: the unpressurised rest at a log's start and the constant
  sensor offset it reads (logs.md: logs start with the pump flow shut off by the valve);
- `level_metrics`: rmse, nrmse and r2 of a fitted quantity per level.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.fitters.core.offsets import clipped_floor, zero_reading

__all__ = ["ZERO_LIMIT", "RestZero", "check_logs", "initial_rest", "level_metrics", "on_common_grid", "rest_zero"]

#: the largest believable transducer zero error, as a share of the supply pressure (of the
#: relief valve's top setting for its fit): zero errors of 0.2-1 % of a transducer's full
#: scale, two of them added where a log's zero drifted, on standard spans up to 1.8 times
#: the supply pressure give up to 3.5 % (4.3 bar at 171 bar on a zoo machine); a rest that
#: reads more is not at tank pressure
ZERO_LIMIT = 0.05


def check_logs(logs: Sequence[Any], experiment: str, channels: Sequence[str], needed_by: str) -> None:
    """Every log is of `experiment` and carries `channels` (one-line LogError otherwise)."""
    if not logs:
        raise BadInput(f"{needed_by} needs at least one {experiment} log")
    for log in logs:
        log.require_experiment(experiment)
        log.require(*channels, needed_by=f"{needed_by}; record it in the {experiment} log")


def on_common_grid(log: Any, names: Sequence[str]) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """The channels `names` on one time base: the stamps of the fastest of them, over the
    span all of them cover (t [s], {name: values}).

    The fastest channel keeps its samples as logged; the others are interpolated
    linearly onto its stamps. A uniform grid at the median rate would interpolate every
    channel, and a log's stamps drift against such a grid (100 Hz stamps rounded to the
    microsecond have a median rate of 100.01 Hz: the grid slides 2.6 ms over 26 s).
    Linear interpolation at a fraction of a sample is a low-pass that grows with that
    fraction: a relief transient of 24 Hz logged at 100 Hz lost up to a fifth of its
    swing, more the later in the log, and its damping ratio came out 16 % high.
    """
    fastest = max(names, key=lambda n: log[n].rate)
    t = np.asarray(log[fastest].t, dtype=float)
    lo = max(float(log[n].t[0]) for n in names)
    hi = min(float(log[n].t[-1]) for n in names)
    df = log.resample(t=t[(t >= lo) & (t <= hi)], channels=list(names))
    df = df.dropna()
    t = df.index.to_numpy(dtype=float)
    return t, {n: df[n].to_numpy(dtype=float) for n in names}


def initial_rest(t: np.ndarray, cmd: np.ndarray, level_max: float, min_duration: float = 0.04, min_samples: int = 8) -> np.ndarray | None:
    """Mask of the rest before the first command above `level_max`, if long enough.

    Logs start with the machine unpressurised (pump flow shut off by the valve): those
    samples read the sensors' zero, which is the reference against a constant offset. A
    rest is taken however short (`min_samples` readings over `min_duration` s at least,
    the zero reading's error says what it is worth): a log whose 0.1-0.25 s rest was
    passed over kept its transducer's zero error in every plateau (issue 19).
    """
    above = np.nonzero(cmd > level_max)[0]
    if above.size == 0:
        return None
    k = int(above[0])
    # leave the last 50 ms before the step out (line delay, filters)
    stop = t[k] - 0.05
    m = t <= stop
    if m.sum() < min_samples or stop - t[0] < min_duration:
        return None
    return m


@dataclass(frozen=True)
class RestZero:
    """A pressure sensor's constant offset read at a rest at zero pressure."""

    value: float  # the offset to subtract [Pa]; 0 when none is removed
    stderr: float  # error of the zero it leaves [Pa] (the reading's, or the offset left in; 0: unknown)
    note: str | None  # why no offset is removed, when there is no zero to read


def rest_zero(values: np.ndarray, rest: np.ndarray | None, limit: float) -> RestZero:
    """Constant sensor offset read during a rest at zero pressure, and the error of the
    zero it leaves; or 0 and a reason.

    The reading is the fitter core's (`core.offsets.zero_reading`, the same for every
    fitter); a rest that drifts is no zero, and an offset within 3 of its own standard
    errors is left in (removing it would add the reading's noise for nothing). A zero
    error below the transducer's span clips the rest's readings at its bottom code
    (`core.offsets.clipped_floor` over the whole log): their zero is then the censored
    mean, and the drift is judged on the unclipped share of each half of the rest.
    """
    if rest is None:
        return RestZero(0.0, 0.0, "no rest at zero pressure at the log start; a constant sensor offset is not removed")
    v = values[rest]
    floor = clipped_floor(values)
    if floor is not None and not np.any(v <= floor):
        floor = None
    med = float(np.median(v))
    spread = 1.4826 * float(np.median(np.abs(v - med)))
    if floor is None:
        drift = abs(float(np.median(v[: v.size // 2])) - float(np.median(v[v.size // 2 :])))
        steady = drift <= max(3 * spread, 1e-9 * limit)
    else:  # a drifting zero moves the share of clipped readings between the halves
        a, b = v[: v.size // 2] <= floor, v[v.size // 2 :] <= floor
        pm = 0.5 * (float(np.mean(a)) + float(np.mean(b)))
        se = math.sqrt(max(pm * (1 - pm), 0.25 / v.size) * (1 / a.size + 1 / b.size))
        steady = abs(float(np.mean(a)) - float(np.mean(b))) <= 4 * se
    reading = zero_reading("", np.arange(values.size, dtype=float), values, rest, limit=limit, floor=floor)
    if reading is None or not steady:
        return RestZero(0.0, 0.0, f"the rest at the log start is not at a steady zero (reads {med:.4g} Pa); no offset removed")
    if abs(reading.value) < 3 * reading.stderr:
        return RestZero(0.0, math.hypot(reading.value, reading.stderr), None)
    return RestZero(reading.value, reading.stderr, None)


def level_metrics(y: np.ndarray, model: np.ndarray) -> dict[str, float]:
    """rmse [unit of y], nrmse (rmse over the range of y; nan for a constant y) and r2
    (nan for a constant y) of `model` against the levels `y`."""
    resid = y - model
    rmse = float(np.sqrt(np.mean(resid**2)))
    ss = float(np.sum((y - y.mean()) ** 2))
    return {
        "rmse": rmse,
        "nrmse": rmse / float(np.ptp(y)) if np.ptp(y) > 0 else float("nan"),
        "r2": 1.0 - float(np.sum(resid**2)) / ss if ss > 0 else float("nan"),
    }
