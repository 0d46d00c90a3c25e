"""Validation by replay: a log's measured inputs through the simulator, outputs compared.

Servo machine: the measured pump speed (or the commanded speed delayed by the fitted
dead time) and the valve opening drive the model, as the paper's Figs. 7-12 do; valve
machine: the two valve voltages. Every output channel the log has is compared.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.validation import OUTPUTS, ChannelComparison, compare_channel

PRESSURES = {"cylinder_pressure", "pump_pressure", "line_pressure", "melt_pressure"}


@dataclass(frozen=True)
class LogValidation:
    log: str
    channels: list[ChannelComparison]
    plots: list[Path] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.channels)

    def to_json(self) -> dict[str, Any]:
        return {"log": self.log, "passed": self.passed, "channels": [c.to_json() for c in self.channels]}


def check_log_matches(profile: dict, log: Any) -> None:
    """A log of another machine, or of a mold the profile lacks, is bad input."""
    mid = profile["machine"]["id"]
    if log.machine and log.machine != mid:
        raise BadInput(f"log is of machine '{log.machine}', the profile is of '{mid}'", path=log.path)
    if log.mold and log.mold not in (profile.get("molds") or {}):
        raise BadInput(f"log is of mold '{log.mold}', which the profile has no model of (molds: "
                       f"{', '.join(profile.get('molds') or {}) or 'none'})", path=log.path)


def replay(profile: dict, log: Any):
    """Simulate the machine of `profile` with the inputs of `log`: a `Response`."""
    check_log_matches(profile, log)
    drive = profile["machine"]["drive"]
    if drive == "servo_pump":
        from imm_ident.sim.servo import replay_log
    elif drive == "valve":
        from imm_ident.sim.valve import replay_log
    else:
        raise BadInput(f"unknown drive '{drive}'")
    return replay_log(profile, log)


def simulated_gauge(resp: Any, name: str, p0: float) -> np.ndarray | None:
    """The simulated channel in the log's terms (pressures gauge)."""
    if name + "_gauge" in resp.signals:
        return np.asarray(resp.signals[name + "_gauge"], float)
    if name not in resp.signals:
        return None
    y = np.asarray(resp.signals[name], float)
    return y - p0 if name in PRESSURES else y


def validate_log(profile: dict, log: Any, *, min_fit: dict[str, float] | None = None, plot_dir: Path | None = None) -> LogValidation:
    """Replay one log and compare each output channel it has, overall and per phase."""
    min_fit = min_fit or {}
    resp = replay(profile, log)
    p0 = float(profile["constants"].get("ambient_pressure", {}).get("value", 101325.0))
    comps = []
    for name in OUTPUTS[profile["machine"]["drive"]]:
        if name not in log.channels:
            continue
        ys = simulated_gauge(resp, name, p0)
        if ys is None:
            continue
        ch = log.channels[name]
        comps.append(compare_channel(name, ch.t, ch.values, resp.t, ys, unit=_unit(name),
                                     phases=resp.phases, threshold=min_fit.get(name)))
    missing = [c for c in min_fit if c not in {x.channel for x in comps}]
    if missing:
        raise BadInput(f"threshold for channel '{missing[0]}', which the log lacks or the model does not give", path=log.path)
    plots = _plot(log, resp, comps, p0, plot_dir) if plot_dir is not None else []
    return LogValidation(str(log.path), comps, plots)


def _unit(name: str) -> str:
    return {"screw_position": "m", "screw_velocity": "m/s", "motor_torque": "N m"}.get(name, "Pa" if name in PRESSURES else "")


def _plot(log: Any, resp: Any, comps: list[ChannelComparison], p0: float, outdir: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    n = len(comps)
    if n == 0:
        return []
    fig, axes = plt.subplots(n, 2, figsize=(11, 2.2 * n), squeeze=False, gridspec_kw={"width_ratios": [3, 1.4]})
    for row, c in zip(axes, comps):
        ch = log.channels[c.channel]
        ys = simulated_gauge(resp, c.channel, p0)
        scale, unit = (1e-5, "bar") if c.channel in PRESSURES else ((1e3, "mm") if c.channel == "screw_position" else
                                                                     ((1e3, "mm/s") if c.channel == "screw_velocity" else (1.0, c.unit)))
        a, r = row
        a.plot(ch.t, ch.values * scale, lw=0.8, label="measured")
        a.plot(resp.t, ys * scale, lw=0.8, label="simulated")
        for i, (pname, t0, t1) in enumerate(resp.phases):
            a.axvspan(t0, t1, color=f"C{(i + 2) % 10}", alpha=0.08, label=pname if row is axes[0] else None)
        a.set_ylabel(f"{c.channel}\n[{unit}]", fontsize=8)
        a.set_title(f"fit {c.overall.fit_percent:.1f} %" + (f" (threshold {c.threshold:g} %)" if c.threshold else ""), fontsize=8)
        inside = (ch.t >= resp.t[0]) & (ch.t <= resp.t[-1])
        r.plot(ch.t[inside], (ch.values[inside] - np.interp(ch.t[inside], resp.t, ys)) * scale, lw=0.6, color="C3")
        r.set_title("residual", fontsize=8)
    axes[0, 0].legend(fontsize=7, loc="best")
    axes[-1, 0].set_xlabel("time [s]")
    axes[-1, 1].set_xlabel("time [s]")
    fig.tight_layout()
    path = outdir / f"{Path(log.name).stem}.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return [path]
