"""Prediction bands of a validation (issue 15, item 4): parameter sets drawn from the
profile's uncertainty, each replayed through the simulator, and the band their outputs
span.

What is drawn (`uncertain_parameters`, `draw_profiles`): every parameter of the profile
with a standard error (`stderr` > 0), and every knot of a curve with `y_stderr`; the
others (given values, `stderr: null`) are held at their value. The draws are normal
about the profile's values with those standard errors and, where the profile's `fits`
records hold them (`correlations`, keyed `KEY:KEY` by the key paths, a curve's knot as
`pump.eta_hm[2]`), their correlations; the latest record that names a pair wins, and a
set of correlations that is no correlation matrix (pairs from different fits) is taken
to its nearest one. A draw is kept inside the schema's physical ranges
(`profile.schema.physical_range`: an efficiency in (0, 1], a modulus > 0, ...) by
drawing again whole parameter sets that leave it; what is still outside after
REDRAW_ROUNDS rounds is clipped and counted.

What is replayed (`prediction_bands`): each drawn profile with the nominal replay's
transducer zero errors and initial states (they are the log's, not the machine's), its
outputs interpolated onto each measured channel's own time stamps. A draw whose
simulation fails (diverges, gives NaN, a value the simulator refuses) is counted and its
reason kept; it never stops the validation. The band is the central LEVEL of the
surviving draws' outputs, sample by sample (the 2.5 and 97.5 percentiles), and the share
of measured samples (corrected by the zero errors) inside it is reported per channel.

The band is that of the simulated outputs: it holds the uncertainty of the parameters,
not the sensor's noise, so that on a well-determined machine it is narrower than the
noise and most noisy samples fall outside it. The share inside the band widened by the
channel's noise (`inside_with_noise`: each half-width combined in quadrature with
1.96 sigma, sigma the robust noise of the measured channel from its first differences,
`fitters.segments.noise_sigma`) is the prediction band a measured sample should fall in
95 % of the time when the model and its uncertainties are right.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import numpy as np

from imm_ident.errors import ImmIdentError

#: the central share of the draws a band spans
LEVEL = 0.95
#: parameter sets drawn by default (issue 15: at least 100)
DEFAULT_DRAWS = 100
#: the seed of the draws by default: a validation run twice gives the same band
DEFAULT_SEED = 0
#: fewer surviving draws than this give no band (a 95 % band needs 1 / 0.05 draws at least)
MIN_DRAWS = 20
#: rounds of drawing again the sets that leave the physical ranges, before clipping
REDRAW_ROUNDS = 20
#: the quantile of the normal distribution for LEVEL (two-sided)
Z_LEVEL = 1.959963984540054
#: failure reasons kept per band (the count is always whole)
KEPT_REASONS = 3


# ---- what is drawn --------------------------------------------------------------------------
@dataclass(frozen=True)
class Uncertain:
    """One drawn quantity: a scalar parameter (`friction.d_c`) or a curve's knot
    (`pump.eta_hm[2]`), its value and standard error [SI] and its physical range."""

    key: str
    value: float
    stderr: float
    bounds: Mapping[str, float] = field(default_factory=dict)

    def inside(self, x: np.ndarray) -> np.ndarray:
        """Which of the values `x` are within the physical range."""
        ok = np.isfinite(x)
        b = self.bounds
        if "gt" in b:
            ok &= x > b["gt"]
        if "ge" in b:
            ok &= x >= b["ge"]
        if "lt" in b:
            ok &= x < b["lt"]
        if "le" in b:
            ok &= x <= b["le"]
        return ok

    def clip(self, x: np.ndarray) -> np.ndarray:
        """`x` moved into the physical range (an open end: just inside it)."""
        b = self.bounds
        lo = b.get("ge", b.get("gt", -np.inf))
        hi = b.get("le", b.get("lt", np.inf))
        if "gt" in b:
            lo = np.nextafter(lo, np.inf) if lo == 0 else lo + 1e-12 * abs(lo)
        if "lt" in b:
            hi = hi - 1e-12 * max(abs(hi), 1.0)
        return np.clip(x, lo, hi)


def uncertain_parameters(profile: Mapping) -> list[Uncertain]:
    """Every parameter of `profile` with a standard error > 0 and every knot of a curve
    with `y_stderr` > 0, in the profile's order (the `fits` records left out)."""
    from imm_ident.profile.schema import physical_range

    drive = profile["machine"]["drive"]
    out: list[Uncertain] = []

    def bounds(key: str) -> dict[str, float]:
        try:
            return physical_range(drive, key)
        except KeyError:
            return {}

    def walk(prefix: str, node: Any) -> None:
        if not isinstance(node, Mapping):
            return
        if "value" in node and "unit" in node:
            se, v = node.get("stderr"), node.get("value")
            if _positive(se) and v is not None and math.isfinite(float(v)):
                out.append(Uncertain(prefix, float(v), float(se), bounds(prefix)))
            return
        if "x" in node and "y" in node:
            ses = node.get("y_stderr") or []
            b = bounds(prefix)
            for i, (y, se) in enumerate(zip(node["y"], ses)):
                if _positive(se):
                    out.append(Uncertain(f"{prefix}[{i}]", float(y), float(se), b))
            return
        for k, v in node.items():
            walk(f"{prefix}.{k}" if prefix else str(k), v)

    for section, node in profile.items():
        if section not in ("schema", "machine", "fits"):
            walk(str(section), node)
    return out


def _positive(se: Any) -> bool:
    try:
        return se is not None and math.isfinite(float(se)) and float(se) > 0.0
    except (TypeError, ValueError):
        return False


def correlation_matrix(profile: Mapping, params: Sequence[Uncertain]) -> np.ndarray:
    """The correlations of `params` that the profile's `fits` records hold (identity
    elsewhere; the latest record naming a pair wins), taken to the nearest correlation
    matrix when the pairs of several fits do not make one."""
    index = {p.key: i for i, p in enumerate(params)}
    r = np.eye(len(params))
    for record in profile.get("fits") or []:
        for pair, c in ((record or {}).get("correlations") or {}).items():
            a, _, b = str(pair).partition(":")
            if a in index and b in index and a != b and c is not None and math.isfinite(float(c)):
                i, j = index[a], index[b]
                r[i, j] = r[j, i] = max(-1.0, min(1.0, float(c)))
    if len(params) and np.any(r != np.eye(len(params))):
        w, v = np.linalg.eigh(r)
        if w.min() < 0.0:  # the nearest positive semi-definite matrix, unit diagonal again
            r = (v * np.clip(w, 0.0, None)) @ v.T
            d = np.sqrt(np.clip(np.diag(r), 1e-300, None))
            r = r / np.outer(d, d)
    return r


@dataclass(frozen=True)
class Draws:
    """Parameter sets drawn from a profile: `values[k, i]` of `params[i]` in draw k, the
    profiles they make (`profiles[k]`, without the `fits` records), and how many values
    had to be clipped into their physical range."""

    params: list[Uncertain]
    values: np.ndarray
    profiles: list[dict]
    clipped: int
    seed: int


def draw_profiles(profile: Mapping, n: int, *, seed: int = DEFAULT_SEED) -> Draws:
    """`n` parameter sets drawn from the profile's standard errors and correlations,
    inside the physical ranges (module doc), as profiles."""
    params = uncertain_parameters(profile)
    rng = np.random.default_rng(seed)
    m = len(params)
    if m == 0 or n <= 0:
        return Draws(params, np.empty((max(n, 0), m)), [], 0, seed)
    mean = np.array([p.value for p in params])
    sd = np.array([p.stderr for p in params])
    w, v = np.linalg.eigh(correlation_matrix(profile, params))
    root = v * np.sqrt(np.clip(w, 0.0, None))  # root @ root.T is the correlation matrix

    def draw(k: int) -> np.ndarray:
        return mean + (rng.standard_normal((k, m)) @ root.T) * sd

    def inside(x: np.ndarray) -> np.ndarray:
        ok = np.ones(x.shape[0], bool)
        for i, p in enumerate(params):
            ok &= p.inside(x[:, i])
        return ok

    values = draw(n)
    bad = ~inside(values)
    for _ in range(REDRAW_ROUNDS):
        if not bad.any():
            break
        values[bad] = draw(int(bad.sum()))
        bad = ~inside(values)
    clipped = 0
    for i, p in enumerate(params):
        out = ~p.inside(values[:, i])
        clipped += int(out.sum())
        values[out, i] = p.clip(values[out, i])
    base = {k: val for k, val in profile.items() if k != "fits"}
    return Draws(params, values, [_with_values(base, params, row) for row in values], clipped, seed)


def _with_values(base: Mapping, params: Sequence[Uncertain], row: np.ndarray) -> dict:
    """A copy of `base` with each drawn quantity set to its value in `row` (the sections
    no quantity is drawn in are shared, not copied: a replay only reads them)."""
    touched = {p.key.split(".", 1)[0] for p in params}
    out = {k: copy.deepcopy(v) if k in touched else v for k, v in base.items()}
    for p, x in zip(params, row):
        key, knot = p.key, None
        if key.endswith("]"):
            key, idx = key[:-1].split("[")
            knot = int(idx)
        node: Any = out
        for part in key.split("."):
            node = node[part]
        if knot is None:
            node["value"] = float(x)
        else:
            node["y"] = list(node["y"])
            node["y"][knot] = float(x)
    return out


# ---- the band --------------------------------------------------------------------------------
@dataclass(frozen=True)
class ChannelBand:
    """One channel's band on its measured time stamps `t` [s]: the central LEVEL of the
    draws' outputs (`lower`, `upper`, NaN where fewer than MIN_DRAWS draws give a value),
    the draws' median, the channel's noise [SI], and the shares of measured samples
    inside the band and inside it widened by the noise (module doc)."""

    channel: str
    t: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    median: np.ndarray
    noise: float
    inside: float
    inside_with_noise: float
    n_samples: int

    def widened(self) -> tuple[np.ndarray, np.ndarray]:
        """The band widened by the noise: each half-width about the median combined in
        quadrature with Z_LEVEL noise."""
        zn = Z_LEVEL * self.noise
        lo = self.median - np.hypot(self.median - self.lower, zn)
        hi = self.median + np.hypot(self.upper - self.median, zn)
        return lo, hi

    def to_json(self) -> dict[str, Any]:
        def share(x: float) -> float | None:  # JSON has no NaN: no sample inside the band's span
            return x if math.isfinite(x) else None

        return {"inside": share(self.inside), "inside_with_noise": share(self.inside_with_noise), "noise": self.noise,
                "n_samples": self.n_samples}


@dataclass(frozen=True)
class Bands:
    """The prediction bands of one log: per channel its `ChannelBand`; how many parameter
    sets were drawn, how many of their simulations failed (and the first reasons), how
    many drawn values were clipped into their range, the seed, and `note` when there is
    no band (nothing uncertain in the profile, too few draws survived)."""

    draws: int
    failed: int
    seed: int
    varied: int
    clipped: int = 0
    channels: dict[str, ChannelBand] = field(default_factory=dict)
    reasons: list[str] = field(default_factory=list)
    note: str | None = None
    level: float = LEVEL

    def to_json(self) -> dict[str, Any]:
        return {"level": self.level, "draws": self.draws, "failed": self.failed, "seed": self.seed,
                "parameters_drawn": self.varied, "clipped": self.clipped, "reasons": list(self.reasons), "note": self.note,
                "channels": {k: c.to_json() for k, c in self.channels.items()}}

    def line(self) -> str:
        """One line for a text report."""
        head = f"band {self.level:.0%} of {self.draws} draws over {self.varied} parameters (seed {self.seed})"
        if self.failed:
            head += f", {self.failed} simulation(s) failed" + (f" ({self.reasons[0]})" if self.reasons else "")
        if self.note:
            return f"{head}: {self.note}"
        shares = ", ".join(f"{k} {c.inside:.0%} inside ({c.inside_with_noise:.0%} with noise)" if c.n_samples else f"{k} no band"
                           for k, c in self.channels.items())
        return f"{head}: {shares}"


def band_of(channel: str, t: np.ndarray, y: np.ndarray, outputs: np.ndarray, *, noise: float | None = None) -> ChannelBand:
    """The band of the simulated `outputs` (one row per draw, on the time stamps `t`)
    and the shares of the measured samples `y` inside it (module doc); `noise` [SI]
    the channel's (None: `channel_noise` of `y`)."""
    outputs = np.asarray(outputs, float).reshape(-1, t.size)
    finite = np.isfinite(outputs)
    enough = finite.sum(axis=0) >= MIN_DRAWS
    q = (1.0 - LEVEL) / 2.0
    lower = np.full(t.size, np.nan)
    upper = np.full(t.size, np.nan)
    median = np.full(t.size, np.nan)
    if enough.any():
        cols = outputs[:, enough]
        if finite[:, enough].all():
            lo, mid, hi = np.quantile(cols, [q, 0.5, 1.0 - q], axis=0)
        else:
            lo, mid, hi = np.nanquantile(cols, [q, 0.5, 1.0 - q], axis=0)
        lower[enough], median[enough], upper[enough] = lo, mid, hi
    noise = channel_noise(y) if noise is None else float(noise)
    band = ChannelBand(channel, t, lower, upper, median, noise, math.nan, math.nan, 0)
    ok = enough & np.isfinite(y)
    n = int(ok.sum())
    if n == 0:
        return band
    wlo, whi = band.widened()
    inside = float(np.mean((y[ok] >= lower[ok]) & (y[ok] <= upper[ok])))
    inside_noise = float(np.mean((y[ok] >= wlo[ok]) & (y[ok] <= whi[ok])))
    return ChannelBand(channel, t, lower, upper, median, noise, inside, inside_noise, n)


def channel_noise(y: np.ndarray) -> float:
    """The robust noise [SI] of a measured channel from its first differences
    (`fitters.segments.noise_sigma`); for a channel whose differences are mostly zero
    (a quantised transducer moving slowly) the quantisation's, its smallest step over
    sqrt(12)."""
    from imm_ident.fitters.segments import noise_sigma

    sigma = noise_sigma(y)
    if sigma > 0.0:
        return sigma
    steps = np.abs(np.diff(np.asarray(y, float)))
    steps = steps[np.isfinite(steps) & (steps > 0.0)]
    return float(steps.min() / math.sqrt(12.0)) if steps.size else 0.0


def prediction_bands(profile: dict, log: Any, nominal: Any, channels: Sequence[str], *, draws: int = DEFAULT_DRAWS,
                     seed: int = DEFAULT_SEED) -> Bands:
    """The prediction bands of `channels` of `log` (prepared for `profile`, as
    `validate_log` has it): `draws` parameter sets replayed with the zero errors and
    initial states of the `nominal` replay (a `Response` of `replay_log`), the band and
    the share of measured samples inside it per channel (module doc)."""
    from imm_ident.fitters.core.access import ambient
    from imm_ident.replay.compare import simulated_gauge
    from imm_ident.replay.replaying import replay_log

    drawn = draw_profiles(profile, draws, seed=seed)
    if not drawn.params:
        return Bands(0, 0, seed, 0, note="no parameter of the profile has a standard error: no band")
    offsets, states = nominal.meta["offsets"], nominal.meta["initial_states"]
    p0 = ambient(profile)
    measured = {}
    for name in channels:
        ch = log.channels[name]
        sel = (ch.t >= nominal.t[0]) & (ch.t <= nominal.t[-1])
        measured[name] = (ch.t[sel], ch.values[sel] - offsets.get(name, 0.0))
    outputs: dict[str, list[np.ndarray]] = {name: [] for name in channels}
    failed, reasons = 0, []
    for prof in drawn.profiles:
        try:
            resp = replay_log(prof, log, initial_state=states, offsets=offsets)
            sims = {name: simulated_gauge(resp, name, p0) for name in channels}
        except (ImmIdentError, ArithmeticError, ValueError, np.linalg.LinAlgError) as exc:
            failed += 1
            if len(reasons) < KEPT_REASONS:
                reasons.append(getattr(exc, "message", None) or f"{type(exc).__name__}: {exc}")
            continue
        for name in channels:
            t, _ = measured[name]
            ys = sims[name]
            outputs[name].append(np.full(t.size, np.nan) if ys is None else np.interp(t, resp.t, ys, left=np.nan, right=np.nan))
    common = dict(draws=draws, failed=failed, seed=seed, varied=len(drawn.params), clipped=drawn.clipped, reasons=reasons)
    if draws - failed < MIN_DRAWS:
        return Bands(**common, note=f"only {draws - failed} of {draws} simulations succeeded (a band needs {MIN_DRAWS}): no band")
    bands = {name: band_of(name, *measured[name], np.array(outputs[name])) for name in channels}
    return Bands(**common, channels=bands)
