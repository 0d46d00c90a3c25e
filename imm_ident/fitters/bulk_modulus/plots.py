"""The bulk-modulus fit's figures: the cushions' p-x curves with beta_ac(p) (20), or the
oil's moduli with the volume balance's residuals."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from imm_ident.fitters.base import FitResult

__all__ = ["OilFigure", "PolymerFigure", "plot_bulk_modulus"]


@dataclass(frozen=True)
class PolymerFigure:
    """The cushions' samples (`CushionData`), the fitted `values`, `g(values, d, x_s0)`
    (screw travel per pressure of eq. (21)) and the ambient pressure p0 [Pa abs]."""

    data: list[Any]
    values: dict[str, float]
    g: Callable[..., np.ndarray]
    p0: float


@dataclass(frozen=True)
class OilFigure:
    """The dry runs' volume-balance samples, the fitted `values`, the balance `model` and
    the ambient pressure p0 [Pa abs]."""

    samples: list[Any]
    values: dict[str, float]
    model: Callable[..., tuple[np.ndarray, np.ndarray]]
    p0: float


def plot_bulk_modulus(result: FitResult, outdir: Path) -> list[Path]:
    """The figures of a polymer or an oil result in `outdir`; the files written."""
    from imm_ident.plotting import pyplot, save

    plt = pyplot()

    pdata = result.plot_data
    if isinstance(pdata, PolymerFigure):
        from imm_ident.models.antechamber import polymer_bulk_modulus

        vals, data, g, p0 = pdata.values, pdata.data, pdata.g, pdata.p0
        fig, (ax, axb) = plt.subplots(1, 2, figsize=(12, 5))
        for d in data:
            # p-x curve: measured, and integrated from the first sample with the model
            ax.plot(1e3 * d.x, (d.p - p0) / 1e5, ".", ms=1.5, label=f"{d.log} ({d.source})")
            xm = d.x[0] + np.cumsum(-g(vals, d, vals["x_s0"]) * d.dp * d.dt)
            ax.plot(1e3 * xm, (d.p - p0) / 1e5, "k", lw=0.8)
        ax.set_xlabel("screw position x_s [mm]")
        ax.set_ylabel("melt pressure [bar gauge]")
        ax.set_title("p-x curves (black: eq. (21) fitted)", fontsize=9)
        ax.legend(fontsize=7)
        pmax = max(float(d.p.max()) for d in data)
        pg = np.linspace(p0, pmax, 200)
        axb.plot((pg - p0) / 1e5, polymer_bulk_modulus(pg, vals["beta0"], vals["beta1"], vals["beta2"]) / 1e9, "C0", lw=2, label="beta_ac(p), eq. (20) fitted")
        axb.set_xlabel("melt pressure [bar gauge]")
        axb.set_ylabel("bulk modulus [GPa]")
        axb.legend(fontsize=8)
        return [save(fig, outdir, f"bulk_modulus_{result.section[-1]}")]
    if isinstance(pdata, OilFigure):
        from imm_ident.models.oil import bulk_modulus

        vals, p0 = pdata.values, pdata.p0
        fig, (ax, axr) = plt.subplots(2, 1, figsize=(9, 6), height_ratios=[2, 1])
        pmax = max(float(np.max(s.p_p)) for s in pdata.samples)
        pg = np.linspace(p0, pmax, 200)
        for cav in ("cylinder", "supply_line"):
            ax.plot((pg - p0) / 1e5, bulk_modulus(pg, vals[f"{cav}_beta0"], vals[f"{cav}_beta1"], vals[f"{cav}_beta2"]) / 1e9, label=f"oil.{cav}")
        ax.set_xlabel("pressure [bar gauge]")
        ax.set_ylabel("effective bulk modulus [GPa]")
        ax.legend(fontsize=8)
        for s in pdata.samples:
            pump, cons = pdata.model(vals, s)
            axr.plot(s.t, (pump - cons) / np.maximum(pump, 1e-9), ".", ms=1, label=s.log)
        axr.set_xlabel("time [s]")
        axr.set_ylabel("rel. flow residual")
        return [save(fig, outdir, "bulk_modulus_oil")]
    return []
