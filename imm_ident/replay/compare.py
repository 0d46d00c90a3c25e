"""A replay compared with its log, channel by channel (`validate_log`), and its figure."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import numpy as np

from imm_ident.errors import BadInput, SimulationError
from imm_ident.fitters.core.access import ambient
from imm_ident.replay.drives import PRESSURES, STATE, LogValidation, Replay, ServoReplay, ValveReplay, _drive, _prepared, check_log_matches
from imm_ident.replay.replaying import initial_states, pieces, replay_log, with_defaults, zero_errors
from imm_ident.validation import ChannelComparison, compare_channel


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
                 offsets: Mapping[str, float] | None = None, bands: int = 0, seed: int = 0) -> LogValidation:
    """Replay one log and compare each output channel it has, overall and per phase.

    The measured channels are corrected by the zero errors (`offsets`, None: the log's
    own, `zero_errors`) before they are compared. A replay that fails (`SimulationError`)
    is a failed validation with its reason in `error`. With `bands` > 0, that many
    parameter sets drawn from the profile's uncertainty (seeded by `seed`) are replayed
    too, and each channel's 95 % band and the share of measured samples inside it are
    in `bands` and on the figure (`replay.bands`).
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
    band = None
    if bands > 0:
        from imm_ident.replay.bands import prediction_bands

        band = prediction_bands(profile, log, resp, [c.channel for c in comps], draws=bands, seed=seed)
    plots = _plot(log, resp, comps, p0, offs, plot_dir, band) if plot_dir is not None else []
    return LogValidation(str(log.path), comps, plots, offsets=dict(offs), warnings=list(resp.meta["warnings"]), bands=band)


def _unit(name: str) -> str:
    """The SI unit of a canonical channel (logs.md)."""
    from imm_ident.logs.units import SI_UNIT, channel_kind

    return SI_UNIT.get(channel_kind(name) or "", "")


def _plot(log: Any, resp: Any, comps: list[ChannelComparison], p0: float, offsets: Mapping[str, float], outdir: Path,
          bands: Any = None) -> list[Path]:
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
        band = bands.channels.get(c.channel) if bands is not None else None
        title = f"fit {c.overall.fit_percent:.1f} %" + (f" (threshold {c.threshold:g} %)" if c.threshold else "")
        if band is not None and band.n_samples:
            wlo, whi = band.widened()
            a.fill_between(band.t, wlo * scale, whi * scale, color="C1", alpha=0.12, lw=0,
                           label=f"{bands.level:.0%} band with noise" if k == 0 else None)
            a.fill_between(band.t, band.lower * scale, band.upper * scale, color="C1", alpha=0.35, lw=0,
                           label=f"{bands.level:.0%} band, {bands.draws - bands.failed} draws" if k == 0 else None)
            title += f"; {band.inside:.0%} of samples in the band ({band.inside_with_noise:.0%} with noise)"
        for i, (pname, t0, t1) in enumerate(resp.phases):
            a.axvspan(t0, t1, color=f"C{(i + 2) % 10}", alpha=0.08, label=pname if k == 0 else None)
        a.set_ylabel(f"{c.channel}\n[{unit}]", fontsize=8)
        a.set_title(title, fontsize=8)
        inside = (ch.t >= resp.t[0]) & (ch.t <= resp.t[-1])
        r.plot(ch.t[inside], (y[inside] - np.interp(ch.t[inside], resp.t, ys)) * scale, lw=0.6, color="C3")
        r.set_title("residual", fontsize=8)
        if band is not None and band.n_samples:  # the band about the simulation, where its width shows
            nominal = np.interp(band.t, resp.t, ys)
            wlo, whi = band.widened()
            r.fill_between(band.t, (wlo - nominal) * scale, (whi - nominal) * scale, color="C1", alpha=0.15, lw=0)
            r.fill_between(band.t, (band.lower - nominal) * scale, (band.upper - nominal) * scale, color="C1", alpha=0.6, lw=0)
            r.set_title("residual, and the band about the simulation", fontsize=8)
    axes[0, 0].legend(fontsize=7, loc="best")
    axes[-1, 0].set_xlabel("time [s]")
    axes[-1, 1].set_xlabel("time [s]")
    return [save(fig, outdir, Path(log.name).stem, dpi=90)]


__all__ = ["LogValidation", "Replay", "STATE", "ServoReplay", "ValveReplay", "check_log_matches", "initial_states", "pieces", "replay_log", "simulated_gauge",
           "validate_log", "with_defaults", "zero_errors"]
