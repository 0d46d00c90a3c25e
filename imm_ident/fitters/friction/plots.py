"""The friction fit's figures: eq. (2) over the samples' forces, and each log's strokes in time."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from imm_ident.fitters.base import FitResult
from imm_ident.fitters.friction.strokes import Plateau, StrokeData

__all__ = ["FrictionFigure", "plot_friction"]


@dataclass(frozen=True)
class FrictionFigure:
    """What the figures show: every sample's velocity v [m/s] and friction force F [N]
    (the fitted force offset removed), the samples kept, the fitted `values` of eq. (2),
    the plateaus and each log's stroke samples."""

    v: np.ndarray
    F: np.ndarray
    keep: np.ndarray
    values: dict[str, float]
    plateaus: list[Plateau]
    data: list[StrokeData]


def plot_friction(result: FitResult, outdir: Path) -> list[Path]:
    """The servo friction fit's figures in `outdir` (none without its `FrictionFigure`)."""
    if not isinstance(result.plot_data, FrictionFigure):
        return []
    from imm_ident.plotting import pyplot, save

    plt = pyplot()

    from imm_ident.models.friction import cylinder_friction

    pd_ = result.plot_data
    v, F, keep, vals = pd_.v, pd_.F, pd_.keep, pd_.values
    fig, (ax, axr) = plt.subplots(2, 1, figsize=(8, 7), height_ratios=[3, 1.3])
    step = max(1, v.size // 20000)
    ax.plot(1e3 * v[::step], F[::step], ".", ms=1.5, color="0.6", label="samples: -2 A_ci p_ci - m_s dv/dt")
    if (~keep).any():
        ax.plot(1e3 * v[~keep], F[~keep], "x", ms=3, color="C3", label="outliers (left out)")
    pls = pd_.plateaus
    if pls:
        ax.plot([1e3 * p.velocity for p in pls], [p.force for p in pls], "o", color="C1", label="constant-velocity segments")
    vg = np.linspace(min(v.min(), -1e-4), 0, 400)
    ax.plot(1e3 * vg, cylinder_friction(vg, vals["d_v"], vals["d_q"], vals["d_c"], vals["v_t0"]), "C0", lw=2, label="eq. (2) fitted")
    ax.set_xlabel("screw velocity v_s [mm/s]")
    ax.set_ylabel("friction force F_fr [N]")
    ax.set_title("friction: " + ", ".join(f"{k}={vals[k]:.4g}" for k in ("d_v", "d_q", "d_c", "v_t0")), fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    res = F - cylinder_friction(v, vals["d_v"], vals["d_q"], vals["d_c"], vals["v_t0"])
    axr.plot(1e3 * v[::step], res[::step], ".", ms=1.5, color="C0")
    axr.axhline(0, color="k", lw=0.8)
    axr.set_xlabel("screw velocity v_s [mm/s]")
    axr.set_ylabel("residual [N]")
    axr.grid(alpha=0.3)
    out = [save(fig, outdir, "friction")]
    # one time plot per log with the segments marked
    for d in pd_.data:
        fig, ax = plt.subplots(figsize=(9, 3.5))
        ax.plot(d.t, d.force, ".", ms=1, color="0.5", label="F_fr from (1), (5)")
        ax.plot(d.t, cylinder_friction(d.v, vals["d_v"], vals["d_q"], vals["d_c"], vals["v_t0"]), ".", ms=1, color="C0", label="eq. (2)")
        for seg in result.segments:
            if seg.log == d.log and seg.label.startswith("constant"):
                ax.axvspan(seg.t_start, seg.t_end, color="C1", alpha=0.15)
            elif seg.log == d.log and seg.label.startswith("zero"):
                ax.axvspan(seg.t_start, seg.t_end, color="C2", alpha=0.15)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("force [N]")
        ax.set_title(f"{d.log}: injection strokes (orange: constant velocity, green: zero flow)", fontsize=9)
        ax.legend(fontsize=8)
        stem = Path(d.log).stem.replace("<", "").replace(">", "") or "log"
        out.append(save(fig, outdir, f"friction_{stem}"))
    return out

