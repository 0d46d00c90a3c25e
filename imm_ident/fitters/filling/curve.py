"""Step 5 of `fit filling`: the resistance r_no,x(x) of (23), (25) over the filling stroke.

[1] Froehlich, Kemmetmueller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (seeds/001).

The pointwise ln r_no of all logs (`prepare`) between the fill end and the fill start are
put into position bins (robust medians with their errors, `position_bins`), pchip knots
are chosen adaptively among the bins (a knot is added where the pchip through the knots
so far misses the bins by more than their error, `select_knots`), and the curve is
extended to knots at the fill end and the fill start.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import FitFailed
from imm_ident.fitters.filling.injection import Prepared


@dataclass(frozen=True)
class Bins:
    """Position bins of ln r_no: centre [m], weighted median, its standard error, count."""

    x: np.ndarray
    ln_r: np.ndarray
    sd: np.ndarray
    count: np.ndarray


@dataclass(frozen=True)
class ResistanceCurve:
    """r_no,x(x) as pchip knots in ln r_no with their standard errors, and what it was built from."""

    x: np.ndarray  # knot positions, the fill end first [m]
    ln_r: np.ndarray  # ln r_no,x at the knots [ln Pa s^n m^-n]
    sd: np.ndarray  # standard errors of ln_r [1]
    bins: Bins
    sample_x: np.ndarray  # the pointwise samples the bins hold [m]
    sample_ln_r: np.ndarray

    @property
    def mapping(self) -> dict[str, Any]:
        """The profile-shaped curve (profile.md): x [m], y [Pa s^n m^-n], pchip."""
        return {"x": [float(v) for v in self.x], "y": [float(v) for v in np.exp(self.ln_r)], "interpolation": "pchip"}

    def with_end_knot(self, ln_r: float, sd: float | None) -> ResistanceCurve:
        """The curve with the fill end's knot set to `ln_r` (and its error to `sd` when given)."""
        y, s = self.ln_r.copy(), self.sd.copy()
        y[0] = ln_r
        if sd is not None:
            s[0] = sd
        return replace(self, ln_r=y, sd=s)


def _weighted_median(y: np.ndarray, w: np.ndarray) -> float:
    order = np.argsort(y)
    cw = np.cumsum(w[order])
    return float(y[order][np.searchsorted(cw, 0.5 * cw[-1])])


def position_bins(x, y, sd, *, min_count: int, min_width: float, max_width: float = 5e-4, target_sd: float = 0.01):
    """Consecutive samples (sorted by x) grouped into bins: each closes when it holds at
    least `min_count` samples over `min_width` [m] and enough of them for a standard error
    of about `target_sd` (in ln r), or when it is `max_width` [m] wide. Returns the bin
    centre x, the inverse-variance weighted median of y, its standard error and the count.
    """
    order = np.argsort(x)
    x, y, sd = x[order], y[order], sd[order]
    w = 1.0 / np.maximum(sd, 1e-3) ** 2
    cw = np.concatenate([[0.0], np.cumsum(w)])
    need = 1.0 / target_sd**2
    cx, cy, cs, cn = [], [], [], []
    i = 0
    n = x.size
    while i < n:
        j = i + min_count
        while j < n and (x[j - 1] - x[i] < min_width or cw[j] - cw[i] < need) and x[j - 1] - x[i] < max_width:
            j += 1
        j = min(j, n)
        if n - j < min_count:  # fold a short tail into the last bin
            j = n
        xb, yb, wb = x[i:j], y[i:j], w[i:j]
        med = _weighted_median(yb, wb)
        # standard error: the propagated noise, or the scatter when that is larger
        prop = 1.0 / math.sqrt(float(np.sum(wb)))
        mad = 1.4826 * float(np.median(np.abs(yb - med)))
        scatter = 1.2533 * mad / math.sqrt(yb.size) if yb.size >= 5 else 0.0
        cx.append(float(np.average(xb, weights=wb)))
        cy.append(med)
        cs.append(max(1.2533 * prop, scatter))
        cn.append(yb.size)
        i = j
    return np.array(cx), np.array(cy), np.array(cs), np.array(cn)


def select_knots(bx, by, bs, *, tol: float, max_knots: int = 40) -> np.ndarray:
    """Indices of bins to use as pchip knots: greedy insertion where the curve misses.

    Starts with the two end bins; adds the bin of the largest miss |y - pchip| measured
    in units of max(tol, 2.5 stderr) while that exceeds 1.
    """
    from scipy.interpolate import PchipInterpolator

    if bx.size <= 3:
        return np.arange(bx.size)
    knots = [0, bx.size - 1]
    scale = np.maximum(tol, 2.5 * bs)
    while len(knots) < max_knots:
        k = np.array(sorted(knots))
        f = PchipInterpolator(bx[k], by[k]) if k.size > 2 else (lambda z, k=k: np.interp(z, bx[k], by[k]))
        miss = np.abs(by - f(bx)) / scale
        miss[k] = 0.0
        i = int(np.argmax(miss))
        if miss[i] <= 1.0:
            break
        knots.append(i)
    return np.array(sorted(knots))


def build_curve(preps: Sequence[Prepared], x_fe: float, x_f0: float, *, tol: float, x_max: float | None = None) -> ResistanceCurve:
    """r_no,x(x) between fill end and fill start from all logs: bins, knots, pchip.

    Uses each log's samples before its fill end time `t_fe` (set beforehand). `x_max` [m]
    builds only the part below it (the fill-end scan needs no more).
    """
    if x_max is not None:
        x_f0 = min(x_f0, x_max)
    xs, ys, ss = [], [], []
    for pr in preps:
        s = pr.sig
        m = np.isfinite(pr.ln_r) & (s.t < pr.t_fe) & (s.x_s > x_fe) & (s.x_s <= x_f0) & (pr.sd_ln_r < 0.3)
        xs.append(s.x_s[m])
        ys.append(pr.ln_r[m])
        ss.append(pr.sd_ln_r[m])
    xa, ya, sa = (np.concatenate(a) for a in (xs, ys, ss))
    if xa.size < 10:
        raise FitFailed(f"only {xa.size} usable samples on the filling stroke {x_fe * 1e3:.2f}..{x_f0 * 1e3:.2f} mm")
    bins = Bins(*position_bins(xa, ya, sa, min_count=3, min_width=5e-5))
    bx, by, bs = bins.x, bins.ln_r, bins.sd
    kn = select_knots(bx, by, bs, tol=tol)
    # end knots at the fill end and the fill start, extended linearly in ln r
    kx, ky, ks = _extend_ends(bx[kn], by[kn], bs[kn], bx, by, bs, x_fe, x_f0)
    return ResistanceCurve(kx, ky, ks, bins, xa, ya)


def _extend_ends(kx, ky, ks, bx, by, bs, x_fe, x_f0, span=1.0e-3):
    """Put knots at the fill end and the fill start: ln r extended by a weighted line
    through the bins within `span` [m] of that end (held when there are fewer than 3)."""

    def line_at(sel, x_at):
        if sel.sum() < 3:
            return None
        w = 1.0 / np.maximum(bs[sel], 1e-3) ** 2
        A = np.vstack([np.ones(sel.sum()), bx[sel] - x_at]).T
        coef, *_ = np.linalg.lstsq(A * np.sqrt(w)[:, None], by[sel] * np.sqrt(w), rcond=None)
        return float(coef[0])

    kx, ky, ks = list(kx), list(ky), list(ks)
    if kx[0] > x_fe + 1e-9:
        if len(kx) >= 2 and kx[0] - x_fe < 0.25 * span:
            # a short way to the fill end, where the curve is steepest: the end secant
            y0 = ky[0] + (ky[1] - ky[0]) / (kx[1] - kx[0]) * (x_fe - kx[0])
        else:
            y0 = line_at(bx <= bx[0] + span, x_fe)
        kx.insert(0, x_fe)
        ky.insert(0, ky[0] if y0 is None else y0)
        ks.insert(0, ks[0] * 1.5)
    if kx[-1] < x_f0 - 1e-9:
        # held: next to the contact the bins are few and the transient biases them
        kx.append(x_f0)
        ky.append(ky[-1])
        ks.append(ks[-1] * 1.5)
    return np.array(kx), np.array(ky), np.array(ks)
