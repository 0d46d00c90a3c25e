"""The figure of `fit filling`: r_no,x with bins, knots and residuals; the packing fit; p_ac(t)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from imm_ident.fitters.base import FitResult
from imm_ident.fitters.filling.curve import ResistanceCurve
from imm_ident.fitters.filling.packing import PackingFit
from imm_ident.fitters.filling.injection import Prepared


@dataclass(frozen=True)
class FillingPlotData:
    """What the figure shows, kept on the fit result (`FitResult.plot_data`)."""

    preps: Sequence[Prepared]
    logs: list[str]
    curve: ResistanceCurve
    x_fe: float  # [m]
    x_f0: float  # [m]
    pack: PackingFit
    n: float | None  # flow behaviour index [1]


def plot_filling(result: FitResult, outdir: Path) -> list[Path]:
    """filling.png: r_no,x with bins, knots and residuals; the packing fit; p_ac(t)."""
    from imm_ident.models.curves import evaluate_curve
    from imm_ident.plotting import pyplot, save

    d = result.plot_data
    if d is None:
        return []
    plt = pyplot()
    fig, axes = plt.subplots(4, 1, figsize=(8, 13), height_ratios=[2.2, 1, 1.8, 1.8])
    bx, by, bs = d.curve.bins.x, d.curve.bins.ln_r, d.curve.bins.sd
    curve = d.curve.mapping
    ax = axes[0]
    for k, pr in enumerate(d.preps):
        s = pr.sig
        m = np.isfinite(pr.ln_r) & (s.t < pr.t_fe)
        ax.semilogy(s.x_s[m] * 1e3, np.exp(pr.ln_r[m]), ".", ms=1.5, color=f"C{k}", alpha=0.5, label=f"{d.logs[k]}: (23) pointwise")
    ax.errorbar(bx * 1e3, np.exp(by), yerr=np.exp(by) * bs, fmt="o", ms=2.5, color="0.3", lw=0.8, label="position bins (median)")
    xg = np.linspace(d.x_fe, d.x_f0, 600)
    ax.semilogy(xg * 1e3, evaluate_curve(curve, xg), "k", lw=1.5, label="r_no,x fitted (pchip)")
    ax.semilogy(np.array(curve["x"]) * 1e3, curve["y"], "s", ms=4, mfc="none", color="k", label="knots")
    for x, lab in ((d.x_fe, "fill end"), (d.x_f0, "fill start")):
        ax.axvline(x * 1e3, color="C3", lw=0.8, ls="--")
        ax.text(x * 1e3, ax.get_ylim()[1], lab, fontsize=7, color="C3", va="top")
    ax.set_xlabel("screw position x_s [mm]")
    ax.set_ylabel("r_no [Pa s^n m^-n]")
    ax.invert_xaxis()
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    ax = axes[1]
    ax.plot(bx * 1e3, by - np.log(evaluate_curve(curve, bx)), "o", ms=2.5, color="0.3")
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel("screw position x_s [mm]")
    ax.set_ylabel("ln r residual")
    ax.invert_xaxis()
    ax.grid(alpha=0.3)
    ax = axes[2]
    pack = d.pack
    for k, (win, mod) in enumerate(zip(pack.windows, pack.model)):
        t, x = win.t, win.x
        ax.plot(t - t[0], x * 1e3, ".", ms=1.5, color=f"C{k}", label="x_s measured" if k == 0 else None)
        ax.plot(t - t[0], mod * 1e3, "k", lw=1, label="(21), (23), (24) fitted" if k == 0 else None)
    vals = pack.values or {}
    if vals:
        ax.set_title("packing: r_fz={r_fz:.3g}, t_fz1={t_fz1:.3g} s, t_fz2={t_fz2:.3g} s".format(**vals), fontsize=9)
    ax.set_xlabel("time from the packing window start [s]")
    ax.set_ylabel("x_s [mm]")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    ax = axes[3]
    for k, pr in enumerate(d.preps):
        s = pr.sig
        ax.plot(s.t, s.p_ac / 1e5, lw=0.8, color=f"C{k}", label=f"{d.logs[k]} ({s.source})")
    for seg in result.segments:
        ax.axvspan(seg.t_start, seg.t_end, color="C2" if seg.label == "filling" else "C1", alpha=0.08)
    ax.set_xlabel("time [s]  (shaded: filling, packing segments)")
    ax.set_ylabel("p_ac [bar]")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    return [save(fig, outdir, "filling")]
