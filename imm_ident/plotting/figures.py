"""The standard fit figure: data, fitted model, residuals, the segments used (fitters.md 5).

Generic helpers any fitter or the validation can use (`figure`, `subplots`, `new_figure`,
`data_model`, `residuals`, `mark_segments`, `save`, and the one-shot `fit_figure`).
matplotlib is imported here only, lazily, so importing a fitter stays light. The figures are drawn with matplotlib's object-oriented API on a
`Figure` with its own Agg canvas: no display needed, and neither pyplot nor the backend
of the user's process (a notebook's, say) is touched.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np


def figure(*, figsize: tuple[float, float] | None = None, dpi: float | None = None, layout: str | None = None):
    """A matplotlib `Figure` on an Agg canvas of its own (off-screen; pyplot never sees it)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, dpi=dpi, layout=layout)
    FigureCanvasAgg(fig)
    return fig


def subplots(nrows: int = 1, ncols: int = 1, *, figsize: tuple[float, float] | None = None, dpi: float | None = None, layout: str | None = None, **kwargs):
    """(figure, axes) as `pyplot.subplots` gives them, on a `figure()` (kwargs: `Figure.subplots`')."""
    fig = figure(figsize=figsize, dpi=dpi, layout=layout)
    return fig, fig.subplots(nrows, ncols, **kwargs)


class _Figures:
    """What the fitters take from pyplot (`plt.subplots`), on figures pyplot never sees."""

    subplots = staticmethod(subplots)


def pyplot() -> _Figures:
    """`plt` for the fitters' `plt = pyplot(); fig, ax = plt.subplots(...)`: `subplots` above."""
    return _Figures()


def new_figure(nrows: int = 2, *, height_ratios: Sequence[float] | None = None, sharex: bool = True, title: str = "", width: float = 8.0):
    """(figure, axes) with `nrows` stacked axes; the default is data over residuals (3:1)."""
    if height_ratios is None:
        height_ratios = [3, 1] if nrows == 2 else [1] * nrows
    fig, axes = subplots(nrows, 1, sharex=sharex, figsize=(width, 2.2 * sum(height_ratios) / max(height_ratios) + 1.0), gridspec_kw={"height_ratios": height_ratios}, squeeze=False)
    if title:
        fig.suptitle(title, fontsize=10)
    return fig, list(axes[:, 0])


def data_model(ax, x, y, *, model_x=None, model_y=None, y_err=None, data_label: str = "data", model_label: str = "model", marker: str = ".", band=None):
    """Data points (with error bars when given) and the fitted model line (with a band)."""
    x = np.asarray(x)
    y = np.asarray(y)
    if y_err is not None:
        ax.errorbar(x, y, yerr=y_err, fmt=marker, ms=4, lw=0.8, label=data_label, color="C0")
    else:
        ax.plot(x, y, marker, ms=3 if x.size < 2000 else 1, label=data_label, color="C0")
    if model_y is not None:
        mx = x if model_x is None else np.asarray(model_x)
        ax.plot(mx, model_y, "-", lw=1.2, color="C3", label=model_label)
        if band is not None:
            ax.fill_between(mx, np.asarray(model_y) - band, np.asarray(model_y) + band, color="C3", alpha=0.2, lw=0)
    ax.legend(fontsize=7, loc="best")
    ax.grid(alpha=0.3)


def residuals(ax, x, r, *, ylabel: str = "residual", marker: str = "."):
    """Residuals (data - model) about a zero line."""
    x = np.asarray(x)
    ax.axhline(0.0, color="k", lw=0.6)
    ax.plot(x, r, marker, ms=3 if x.size < 2000 else 1, color="C0")
    ax.set_ylabel(ylabel, fontsize=8)
    ax.grid(alpha=0.3)


def mark_segments(ax, segments: Iterable[Any], *, log: str | None = None, color: str = "C2", alpha: float = 0.12):
    """Shade the segments used: `Segment` objects (filtered by `log`) or (t0, t1) pairs."""
    for s in segments:
        if hasattr(s, "t_start"):
            if log is not None and getattr(s, "log", None) != log:
                continue
            t0, t1 = s.t_start, s.t_end
        else:
            t0, t1 = s
        ax.axvspan(t0, t1, color=color, alpha=alpha, lw=0)


def save(fig, outdir: Path, name: str, *, dpi: int = 110) -> Path:
    """Write `fig` as `outdir/name.png` (folder made when needed)."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    path = outdir / f"{name}.png"
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    return path


def fit_figure(outdir: Path, name: str, *, x, y, model_y, model_x=None, y_err=None, band=None, xlabel: str = "", ylabel: str = "", title: str = "", segments=None, resid=None) -> Path:
    """One-shot standard figure: data and model on top, residuals below, segments shaded."""
    fig, (a0, a1) = new_figure(2, title=title)
    data_model(a0, x, y, model_x=model_x, model_y=model_y, y_err=y_err, band=band)
    a0.set_ylabel(ylabel, fontsize=8)
    if resid is None:
        mx = x if model_x is None else model_x
        resid = np.asarray(y) - np.interp(np.asarray(x), np.asarray(mx), np.asarray(model_y))
    residuals(a1, x, resid)
    a1.set_xlabel(xlabel, fontsize=8)
    if segments is not None:
        for a in (a0, a1):
            mark_segments(a, segments)
    return save(fig, outdir, name)
