"""The servo machine's logs made ready for its fitters (friction, pump, bulk-modulus).

`prepare` puts a log on one uniform time base (the fastest rate of the channels a fit
needs), with the analog transducers despiked on their own samples, slower channels put
on the grid by a cubic spline, and the screw's position, velocity and acceleration
smoothed: a `Signals`. `quieter_velocity` takes the less noisy of a logged velocity and
the position's derivative, `zero_flow_reading` a pressure sensor's zero error from the
standstills of a dry run (the barrel empty, nothing holds the screw).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput, LogError
from imm_ident.fitters.core.offsets import ZeroReading, standstill, zero_reading
from imm_ident.fitters.core.signals import despike, odd_window, quieter, smooth

__all__ = ["DESPIKE", "Signals", "check_logs", "prepare", "quieter_velocity", "slow_channels_cubic", "zero_flow_reading"]


def check_logs(logs: Sequence[Any], kinds: tuple[str, ...], needed_by: str) -> None:
    """At least one log, and each of one of the experiment `kinds`; else a BadInput/LogError."""
    if not logs:
        raise BadInput(f"`imm-ident fit {needed_by}` needs at least one log of kind {' or '.join(kinds)}")
    for log in logs:
        log.require_experiment(*kinds)


DESPIKE = ("cylinder_pressure", "pump_pressure", "melt_pressure", "motor_torque")


@dataclass
class Signals:
    """One log on one uniform time base, smoothed, with derivatives (SI, gauge)."""

    name: str
    t: np.ndarray
    dt: float
    raw: dict[str, np.ndarray]  # resampled, not smoothed
    x: np.ndarray  # smoothed screw position [m]
    v: np.ndarray  # smoothed screw velocity [m/s]
    a: np.ndarray  # screw acceleration [m/s^2]
    window: int  # samples of the smoothing window of v
    window_a: int  # samples of the smoothing window of a and of the pressures
    velocity_derived: bool
    experiment: str = ""
    spikes: dict[str, int] | None = None  # single-sample outliers removed per channel

    def smooth(self, name: str, wide: bool = True, deriv: int = 0) -> np.ndarray:
        """Channel `name` smoothed; deriv=1 differentiates the smoothed signal, so that
        every term of a balance passes the same linear filter and the balance holds."""
        y = smooth(self.raw[name], self.window_a if wide else self.window, 0, self.dt)
        for _ in range(deriv):
            y = np.gradient(y, self.dt)
        return y


def slow_channels_cubic(df: Any, chans: dict[str, Any], rate: float) -> None:
    """Channels logged slower than `rate` put on the grid by a cubic spline, in place.

    The log's resampling is linear. Between the samples of a slower channel (a drive's
    speed over the fieldbus at half the base rate) a straight line cuts every curve:
    on a sinusoid of angular frequency w sampled every dt it lowers the amplitude by
    about (w dt)^2 / 12 on average, 1.7 % for the 9 Hz oscillation of a pressure loop at
    125 Hz. The balances that compare such a channel with a faster one (the pump's flow
    against the pressure's rise) then see a gain that is not there, and the oil's
    compliance takes it (the supply line's beta1 2.7 against 4 on noise-free logs). A
    cubic spline's error goes as dt^4: the same channel then agrees with the base-rate
    ones as a base-rate channel would.
    """
    from scipy.interpolate import CubicSpline

    t = df.index.to_numpy(dtype=float)
    for name in df.columns:
        ch = chans[name]
        # the mean rate (cheaper than the median spacing, and the same for a slower clock)
        if ch.t.size >= 4 and (ch.t.size - 1) / max(ch.t[-1] - ch.t[0], 1e-300) < 0.95 * rate and np.all(np.diff(ch.t) > 0):
            inside = (t >= ch.t[0]) & (t <= ch.t[-1])
            y = np.full(t.size, np.nan)
            y[inside] = CubicSpline(ch.t, ch.values)(t[inside])
            df[name] = y


def prepare(log: Any, required: Sequence[str], optional: Sequence[str], needed_by: str, *, t_v: float = 0.025, t_a: float = 0.05) -> Signals:
    """Resample `log` on the fastest rate of its required channels; smooth x, v, a.

    Velocity comes from `screw_velocity` when the log has it, else from the derivative
    of `screw_position` (Savitzky-Golay over `t_v` seconds); acceleration and the
    pressures are smoothed over `t_a` seconds.
    """
    from dataclasses import replace

    log.require(*required, needed_by=f"`imm-ident fit {needed_by}`")
    names = list(dict.fromkeys([*required, *[c for c in optional if c in log]]))
    rate = max(log[c].rate for c in required)
    if not math.isfinite(rate) or rate <= 0:
        raise LogError(f"channel '{required[0]}' has too few samples", path=log.path)
    # analog transducers spike (EMI, ADC glitches); encoders and set points do not. On
    # the channel's own samples: resampling a jittered clock splits a spike over two
    # neighbours, which then vouch for each other
    spikes = {}
    chans = dict(log.channels)
    for c in names:
        if c in DESPIKE:
            vals, spikes[c] = despike(log[c].values)
            chans[c] = replace(log[c], values=vals)
        else:
            spikes[c] = 0
    df = replace(log, channels=chans).resample(rate=rate, channels=names)
    slow_channels_cubic(df, chans, rate)
    df = df.dropna()
    if len(df) < 50:
        raise LogError("fewer than 50 samples where all needed channels overlap", path=log.path)
    t = df.index.to_numpy(dtype=float)
    dt = float(np.median(np.diff(t)))
    raw = {c: df[c].to_numpy(dtype=float) for c in df.columns}
    w = odd_window(1.0 / dt, t_v)
    wa = odd_window(1.0 / dt, t_a)
    x = smooth(raw["screw_position"], w, 0, dt) if "screw_position" in raw else None
    # the acceleration is the derivative of the velocity smoothed like the pressures
    # (window t_a), so that the force balance holds for the smoothed signals
    if "screw_velocity" in raw:
        v = smooth(raw["screw_velocity"], w, 0, dt)
        a = np.gradient(smooth(raw["screw_velocity"], wa, 0, dt), dt)
        derived = False
    elif "screw_position" in raw:
        v = smooth(raw["screw_position"], w, 1, dt)
        a = np.gradient(np.gradient(smooth(raw["screw_position"], wa, 0, dt), dt), dt)
        derived = True
    else:
        v = a = None
        derived = False
    return Signals(log.name, t, dt, raw, x, v, a, w, wa, derived, str(log.experiment), spikes)


def quieter_velocity(sig: Signals) -> Signals:
    """`sig` with v and a from whichever of screw_velocity and the derivative of
    screw_position is the less noisy (a velocity transducer at 250 Hz scatters by
    0.4 mm/s where a 1 um encoder's derivative over 25 ms scatters by 0.01 mm/s).

    The noise of each is `velocity_noise`. Only when the log has both; `sig` unchanged
    otherwise.
    """
    from dataclasses import replace

    if sig.velocity_derived or sig.x is None or "screw_velocity" not in sig.raw:
        return sig
    v_x = smooth(sig.raw["screw_position"], sig.window, 1, sig.dt)
    if not quieter(sig.v, v_x, sig.dt)[1]:
        return sig
    a_x = np.gradient(np.gradient(smooth(sig.raw["screw_position"], sig.window_a, 0, sig.dt), sig.dt), sig.dt)
    return replace(sig, v=v_x, a=a_x, velocity_derived=True)


def zero_flow_reading(sig: Signals, channel: str, x_stop: float, *, v_still: float = 5e-4, n_still: float = 0.2) -> ZeroReading | None:
    """The zero error of a pressure sensor from the standstills of a dry run.

    A standstill of a dry run (`core.offsets.standstill`, however short): the screw at
    rest away from the end stop and, when the log has it, the pump standing. With the
    barrel empty nothing else holds the screw, so the injection chamber is at tank
    pressure and the mean reading is the sensor's zero error. None when the log has no
    such stretch (melt cushion and injection logs never have: the melt may hold the screw).
    """
    if sig.experiment != "dry_run":
        return None
    still = standstill(sig.t, sig.raw["screw_position"], speed=sig.raw.get("pump_speed"), v_still=v_still, n_still=n_still)
    still &= sig.x > x_stop + 2e-3
    return zero_reading(sig.name, sig.t, sig.raw[channel], still)
