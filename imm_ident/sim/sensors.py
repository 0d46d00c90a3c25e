"""A sensor layer: from a clean simulated `Log` to one that looks measured.

A simulator returns exact signals on its own time grid. A machine's controller logs
something else: each quantity passes a transducer (noise, a zero error), an ADC
(quantization over the sensor's span, clipping at its ends) or an encoder (a fixed
resolution), and is sampled by a clock that jitters. Some channels come from another
bus at a slower rate (the drive's torque over the fieldbus, a thermocouple), and some
machines do not log every quantity at all (velocity is often missing).

`measure(log, layer, seed=...)` does exactly this, channel by channel, configured by a
`SensorLayer` of one `Sensor` per channel. Everything random comes from a seeded
`numpy.random.Generator`, one independent stream per channel (so dropping or adding a
channel does not change the noise of the others), hence the same seed gives the same
bytes. Values stay in SI and gauge pressure: units as a controller exports them are the
log writer's job (`imm_ident.logs.write_log(..., units=...)`).
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field, replace
from typing import Mapping

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.logs.model import Channel, Log


@dataclass(frozen=True)
class Sensor:
    """One measurement chain: transducer, converter and the clock it is sampled on.

    Parameters
    ----------
    noise : standard deviation of white Gaussian noise [SI unit of the channel]
    offset : constant zero error added to every sample [SI]
    span : (low, high) input span of the ADC [SI]; readings are clipped to it
    bits : ADC resolution over `span` [bit]; None for no ADC quantization
    resolution : quantum of a digital source (encoder count, fieldbus LSB) [SI];
        applied after noise, None for none
    rate : own sample rate [Hz]; None samples on the log's base clock
    phase : delay of this channel's clock against the base clock [s]
    hold : sample and hold (the last clean value at or before each stamp) instead of
        interpolating: for digital commands, which change in steps
    nearest : the clean sample nearest to each stamp: a value the controller computed
        in its own cycle (the clean log on that cycle's grid), stamped with the jitter
    """

    noise: float = 0.0
    offset: float = 0.0
    span: tuple[float, float] | None = None
    bits: int | None = None
    resolution: float | None = None
    rate: float | None = None
    phase: float = 0.0
    hold: bool = False
    nearest: bool = False

    def __post_init__(self) -> None:
        if self.noise < 0:
            raise BadInput(f"sensor noise must be >= 0, got {self.noise}")
        if self.bits is not None and (self.span is None or not 1 <= self.bits <= 32):
            raise BadInput("an ADC needs a span and 1..32 bits")
        if self.span is not None and not self.span[1] > self.span[0]:
            raise BadInput(f"sensor span must be (low, high) with high > low, got {self.span}")
        if self.resolution is not None and not self.resolution > 0:
            raise BadInput(f"sensor resolution must be > 0, got {self.resolution}")
        if self.rate is not None and not self.rate > 0:
            raise BadInput(f"sensor rate must be > 0, got {self.rate}")
        if self.hold and self.nearest:
            raise BadInput("a sensor samples by hold or by nearest, not both")

    @property
    def lsb(self) -> float | None:
        """Quantization step of the ADC [SI], or None."""
        if self.bits is None or self.span is None:
            return None
        return (self.span[1] - self.span[0]) / (2**self.bits - 1)


@dataclass(frozen=True)
class SensorLayer:
    """How a machine's controller records a log.

    Parameters
    ----------
    sensors : one `Sensor` per canonical channel; a channel of the clean log without an
        entry is sampled on the base clock without any error (commands, set-points)
    rate : base clock [Hz] (the controller's logging cycle)
    jitter : standard deviation of the time-stamp jitter of each clock [s]; clipped to
        0.4 sample periods so that time stamps stay strictly increasing
    drop : channels this machine does not log
    tick : resolution of the time stamps [s] (a microsecond clock: 1e-6); None for none
    """

    sensors: Mapping[str, Sensor] = field(default_factory=dict)
    rate: float = 1000.0
    jitter: float = 0.0
    drop: tuple[str, ...] = ()
    tick: float | None = None

    def __post_init__(self) -> None:
        if not self.rate > 0:
            raise BadInput(f"base rate must be > 0, got {self.rate}")
        if self.jitter < 0:
            raise BadInput(f"jitter must be >= 0, got {self.jitter}")
        if self.tick is not None and not 0 < self.tick < 0.1 / self.rate:
            raise BadInput(f"time-stamp tick must be > 0 and under a tenth of a period, got {self.tick}")

    def with_sensor(self, name: str, **changes) -> "SensorLayer":
        """A copy with one sensor's settings changed (a new sensor when it had none)."""
        sensors = dict(self.sensors)
        sensors[name] = replace(sensors.get(name, Sensor()), **changes)
        return replace(self, sensors=sensors)


def channel_rng(seed: int, name: str) -> np.random.Generator:
    """The independent random stream of one channel, from the log's seed and the name."""
    return np.random.default_rng(np.random.SeedSequence(entropy=int(seed), spawn_key=(zlib.crc32(name.encode()),)))


def sample_clock(
    t_start: float,
    t_end: float,
    rate: float,
    jitter: float,
    rng: np.random.Generator,
    phase: float = 0.0,
    tick: float | None = None,
) -> np.ndarray:
    """Time stamps [s] of a clock at `rate` [Hz] with Gaussian jitter, inside [t_start, t_end].

    The jitter is clipped to +-0.4 periods, so stamps are strictly increasing; the first
    stamp of a clock without phase is `t_start` exactly. With `tick` [s] the stamps
    (relative to `t_start`) are whole ticks.
    """
    period = 1.0 / rate
    n = int(np.floor((t_end - t_start - phase) * rate + 1e-9)) + 1
    if n < 1:
        return np.empty(0)
    k = np.arange(n)
    dt = rng.normal(0.0, jitter, n) if jitter > 0 else np.zeros(n)
    np.clip(dt, -0.4 * period, 0.4 * period, out=dt)
    if phase == 0.0:
        dt[0] = 0.0
    rel = phase + k * period + dt
    if tick is not None:
        ticks_per_s = round(1.0 / tick)
        rel = np.rint(rel * ticks_per_s) / ticks_per_s  # whole ticks, each the nearest double
    t = t_start + rel
    return t[(t >= t_start) & (t <= t_end)]


def quantize(values: np.ndarray, step: float, origin: float = 0.0) -> np.ndarray:
    """Round to a grid of `step` through `origin` (ADC codes, encoder counts)."""
    return origin + np.round((values - origin) / step) * step


def measure_channel(ch: Channel, sensor: Sensor, t: np.ndarray, rng: np.random.Generator) -> Channel:
    """One channel as its sensor reports it at the time stamps `t` [s]."""
    if sensor.hold:
        i = np.searchsorted(ch.t, t, side="right") - 1
        v = ch.values[np.clip(i, 0, ch.t.size - 1)]
    elif sensor.nearest:
        i = np.clip(np.searchsorted(ch.t, t), 1, ch.t.size - 1)
        i = np.where(np.abs(ch.t[i - 1] - t) <= np.abs(ch.t[i] - t), i - 1, i)
        v = ch.values[i]
    else:
        v = np.interp(t, ch.t, ch.values)
    v = v + sensor.offset
    if sensor.noise > 0:
        v = v + rng.normal(0.0, sensor.noise, v.size)
    if sensor.span is not None:
        v = np.clip(v, sensor.span[0], sensor.span[1])
    if sensor.lsb is not None:
        v = quantize(v, sensor.lsb, sensor.span[0])
    if sensor.resolution is not None:
        v = quantize(v, sensor.resolution)
    return Channel(name=ch.name, t=t, values=v, source=ch.source, unit=ch.unit)


def measure(log: Log, layer: SensorLayer, *, seed: int) -> Log:
    """The log `log` (clean, SI, gauge) as a machine with sensors `layer` records it.

    Every kept channel is sampled on the base clock (or on its sensor's own clock) over
    the span the clean log covers, then passed through its `Sensor`. Metadata are kept.
    The result starts at t = 0 (the first base-clock stamp).
    """
    chans = {n: c for n, c in log.channels.items() if n not in layer.drop and c.t.size}
    if not chans:
        raise BadInput("nothing to measure: the clean log has no channels left", path=log.path)
    t_start = min(float(c.t[0]) for c in chans.values())
    t_end = max(float(c.t[-1]) for c in chans.values())
    base = sample_clock(t_start, t_end, layer.rate, layer.jitter, channel_rng(seed, "<clock>"), tick=layer.tick)
    out: dict[str, Channel] = {}
    for name, ch in chans.items():
        sensor = layer.sensors.get(name, Sensor())
        rng = channel_rng(seed, name)
        if sensor.rate is None:
            t = base
        else:
            t = sample_clock(
                t_start, t_end, sensor.rate, layer.jitter, channel_rng(seed, f"<clock>{name}"), sensor.phase, layer.tick
            )
        # a channel that covers less than the whole log is sampled only where it exists
        t = t[(t >= ch.t[0]) & (t <= ch.t[-1])]
        rel = t - t_start
        if layer.tick is not None:
            ticks_per_s = round(1.0 / layer.tick)
            rel = np.rint(rel * ticks_per_s) / ticks_per_s
        out[name] = measure_channel(Channel(ch.name, ch.t - t_start, ch.values, ch.source, ch.unit), sensor, rel, rng)
    return Log(
        path=None,
        format="memory",
        metadata=dict(log.metadata),
        channels=out,
        t0_ns=log.t0_ns,
        warnings=list(log.warnings),
    )


def sensor_report(layer: SensorLayer) -> list[dict]:
    """One row per sensor (for dataset cards): name, noise, offset, LSB, resolution, rate."""
    rows = []
    for name, s in layer.sensors.items():
        rows.append(
            {
                "channel": name,
                "noise": s.noise,
                "offset": s.offset,
                "span": s.span,
                "bits": s.bits,
                "lsb": s.lsb,
                "resolution": s.resolution,
                "rate": s.rate if s.rate is not None else layer.rate,
            }
        )
    return rows
