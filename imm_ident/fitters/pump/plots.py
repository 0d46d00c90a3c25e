"""The pump fit's figures: the dead time, the volume balance per block with eq. (8),
the drive torque (10) and the eta_hm knots."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from imm_ident.fitters.base import FitResult
from imm_ident.fitters.pump.dead_time import DeadTime
from imm_ident.fitters.pump.flow_samples import FlowSamples
from imm_ident.fitters.pump.torque import TorqueFit
from imm_ident.fitters.pump.volume_balance import block_sums, pumped_volume

__all__ = ["DeadTimeFigure", "FlowFigure", "plot_pump"]


@dataclass(frozen=True)
class DeadTimeFigure:
    """The dead time t_dt [s] fitted, and the log whose speed and setpoint are shown."""

    value: float
    log: DeadTime


@dataclass(frozen=True)
class FlowFigure:
    """The volume balance fitted: its samples, the fitted `values`, p_voln [Pa abs], the
    balance `model(values, samples)` -> (pump side, consumer side) and the ambient
    pressure p0 [Pa abs]."""

    samples: list[FlowSamples]
    values: dict[str, float]
    p_voln: float
    model: Callable[[dict[str, float], FlowSamples], tuple[np.ndarray, np.ndarray]]
    p0: float


def plot_pump(result: FitResult, outdir: Path) -> list[Path]:
    """The pump fit's figures (those its `plot_data` has) in `outdir`; the files written."""
    from imm_ident.plotting import pyplot

    pdata = result.plot_data or {}
    out: list[Path] = []
    outdir = Path(outdir)
    plt = pyplot()
    if "dead_time" in pdata:
        out.append(_dead_time(plt, pdata["dead_time"], outdir))
    if "flow" in pdata:
        out.append(_volume_balance(plt, pdata["flow"], outdir))
    if "torque" in pdata:
        out.extend(_torque(plt, pdata["torque"], result, outdir))
    return out


def _dead_time(plt: Any, fig_data: DeadTimeFigure, outdir: Path) -> Path:
    from imm_ident.plotting import save

    tau, d = fig_data.value, fig_data.log
    fig, (ax, axr) = plt.subplots(2, 1, figsize=(9, 6), sharex=True, height_ratios=[3, 1])
    ax.plot(d.t_sp, d.n_sp, color="0.6", lw=1, label="setpoint n_p^d")
    ax.plot(d.t_sp + tau, d.n_sp, "C1", lw=1, label=f"setpoint delayed by t_dt = {1e3 * tau:.3f} ms")
    ax.plot(d.t, d.n, "C0.", ms=1, label="measured n_p")
    ax.set_ylabel("pump speed [rev/s]")
    ax.legend(fontsize=8)
    axr.plot(d.t, d.n - np.interp(d.t - tau, d.t_sp, d.n_sp), "C0.", ms=1)
    axr.set_ylabel("residual [rev/s]")
    axr.set_xlabel("time [s]")
    return save(fig, outdir, "pump_dead_time")


def _volume_balance(plt: Any, f: FlowFigure, outdir: Path) -> Path:
    from imm_ident.models.pump import volumetric_efficiency
    from imm_ident.plotting import save

    samples, p, p_voln, model, p0 = f.samples, f.values, f.p_voln, f.model, f.p0
    fig, (ax, axr) = plt.subplots(2, 1, figsize=(9, 6), height_ratios=[3, 1])
    for s in samples:
        # per block: the efficiency the consumed volume asks for, against the block's mean pressure
        pump, cons = model(p, s)
        eta_s = volumetric_efficiency(s.p_p, p0, p["eta_vol0"], p["eta_voln"], p_voln)  # eq. (8)
        Q0 = pumped_volume(s, pump / eta_s)
        p_b = block_sums(s, s.p_p) / block_sums(s, np.ones_like(s.p_p))
        ax.plot((p_b - p0) / 1e5, block_sums(s, cons) / Q0, "o", ms=3, label=f"{s.log} ({s.kind})")
        Q = pumped_volume(s, pump)
        axr.plot(s.t[s.starts], (Q - block_sums(s, cons)) / Q, "o", ms=3)
    pg = np.linspace(p0, max(float(np.max(s.p_p)) for s in samples), 200)
    ax.plot((pg - p0) / 1e5, volumetric_efficiency(pg, p0, p["eta_vol0"], p["eta_voln"], p_voln), "k", lw=2, label="eq. (8) fitted")
    ax.set_xlabel("pump pressure [bar gauge]")
    ax.set_ylabel("volumetric efficiency [1]")
    ax.set_ylim(0.85, 1.01)
    ax.set_title("volume balance per 0.1 s block (markers) and eq. (8)", fontsize=9)
    ax.legend(fontsize=7)
    axr.set_xlabel("time of the block [s]")
    axr.set_ylabel("rel. volume residual")
    return save(fig, outdir, "pump_volumetric_efficiency")


def _torque(plt: Any, tq: TorqueFit, result: FitResult, outdir: Path) -> list[Path]:
    from imm_ident.plotting import save

    out = []
    fig, (ax, axr) = plt.subplots(2, 1, figsize=(9, 6), height_ratios=[3, 1])
    ts = tq.samples[0]
    mod = tq.model(None, ts.n, ts.dn, ts.dp)
    ax.plot(ts.t, ts.tau, "C0.", ms=1, label=f"measured motor_torque ({ts.log})")
    ax.plot(ts.t, mod, "C1", lw=1, label="eq. (10) with (9), (11) fitted")
    ax.set_ylabel("torque [N m]")
    ax.legend(fontsize=8)
    axr.plot(ts.t, ts.tau - mod, "C0.", ms=1)
    axr.set_ylabel("residual [N m]")
    axr.set_xlabel("time [s]")
    out.append(save(fig, outdir, "pump_torque"))
    if "eta_hm" in result.curves:
        c = result.curves["eta_hm"]
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.errorbar(np.array(c.x) / 1e5, c.y, yerr=c.y_stderr, fmt="o-", capsize=3, label="eta_hm knots fitted")
        ax.set_xlabel("pressure rise p_p - p_t [bar]")
        ax.set_ylabel("hydromechanic efficiency [1]")
        ax.legend(fontsize=8)
        out.append(save(fig, outdir, "pump_eta_hm"))
    return out
