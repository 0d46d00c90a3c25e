"""Profile curves: {x, y, interpolation: linear | pchip}, held at the end values.

A curve of a profile (profile.md) is a mapping with `x` and `y` lists and an
`interpolation` word. Outside its range it is held at its end values. `pchip` is the
monotone piecewise cubic Hermite interpolant of Fritsch and Carlson, with the knot
slopes computed exactly as `scipy.interpolate.PchipInterpolator` does, so that the
compiled simulator (which evaluates the same Hermite cubics from `curve_knots`) and
this module agree to rounding.
"""

from __future__ import annotations

from typing import Any

import numpy as np

INTERPOLATIONS = ("linear", "pchip")


def _as_xy(curve: Any) -> tuple[np.ndarray, np.ndarray, str]:
    if isinstance(curve, dict):
        x, y = curve["x"], curve["y"]
        kind = str(curve.get("interpolation", "linear"))
    else:
        x, y = curve[0], curve[1]
        kind = str(curve[2]) if len(curve) > 2 else "linear"
    x = np.asarray(x, dtype=float).ravel()
    y = np.asarray(y, dtype=float).ravel()
    if kind not in INTERPOLATIONS:
        raise ValueError(f"curve interpolation '{kind}' is not one of {', '.join(INTERPOLATIONS)}")
    if x.size != y.size or x.size < 1:
        raise ValueError(f"curve needs as many x as y values and at least one knot (got {x.size}, {y.size})")
    if x.size > 1 and np.any(np.diff(x) <= 0):
        raise ValueError("curve x values must be strictly increasing")
    return x, y, kind


def pchip_slopes(x, y) -> np.ndarray:
    """Knot slopes [dy/dx] of the monotone cubic interpolant (scipy's PCHIP rule).

    Interior knots: weighted harmonic mean of the neighbouring secants, zero where the
    secants change sign; end knots: the three-point formula, limited to keep the curve
    monotone (Fritsch and Carlson 1980; Moler, Numerical Computing with MATLAB, 3.4).
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    n = x.size
    if n < 2:
        return np.zeros(n)
    h = np.diff(x)
    delta = np.diff(y) / h
    if n == 2:
        return np.array([delta[0], delta[0]])
    m = np.zeros(n)
    w1 = 2.0 * h[1:] + h[:-1]
    w2 = h[1:] + 2.0 * h[:-1]
    same = (np.sign(delta[:-1]) * np.sign(delta[1:])) > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        hm = (w1 + w2) / (w1 / delta[:-1] + w2 / delta[1:])
    m[1:-1] = np.where(same, hm, 0.0)
    m[0] = _edge_slope(h[0], h[1], delta[0], delta[1])
    m[-1] = _edge_slope(h[-1], h[-2], delta[-1], delta[-2])
    return m


def _edge_slope(h0, h1, m0, m1):
    d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
    if np.sign(d) != np.sign(m0):
        return 0.0
    if np.sign(m0) != np.sign(m1) and abs(d) > abs(3.0 * m0):
        return 3.0 * m0
    return float(d)


def curve_knots(curve: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(x, y, slopes) of a curve as cubic Hermite knots; linear curves get slopes = nan.

    The compiled simulator evaluates curves from these arrays (nan slopes: linear).
    """
    x, y, kind = _as_xy(curve)
    if kind == "pchip" and x.size > 2:
        m = pchip_slopes(x, y)
    else:
        m = np.full(x.size, np.nan)
    return x, y, m


def hermite_eval(xk, yk, mk, x):
    """Evaluate knots from `curve_knots` at `x`, held at the end values outside.

    Parameters
    ----------
    xk, yk : knots, xk strictly increasing
    mk : knot slopes, or nan for linear interpolation
    x : where to evaluate (scalar or array)
    """
    x = np.asarray(x, dtype=float)
    if xk.size == 1:
        return np.full_like(x, yk[0])
    xc = np.clip(x, xk[0], xk[-1])
    i = np.clip(np.searchsorted(xk, xc, side="right") - 1, 0, xk.size - 2)
    h = xk[i + 1] - xk[i]
    s = (xc - xk[i]) / h
    if np.isnan(mk[0]):
        return yk[i] + s * (yk[i + 1] - yk[i])
    s2 = s * s
    s3 = s2 * s
    h00 = 2 * s3 - 3 * s2 + 1
    h10 = s3 - 2 * s2 + s
    h01 = -2 * s3 + 3 * s2
    h11 = s3 - s2
    return h00 * yk[i] + h10 * h * mk[i] + h01 * yk[i + 1] + h11 * h * mk[i + 1]


def evaluate_curve(curve: Any, x):
    """Value of a profile curve at `x`, held at its end values outside its range.

    Parameters
    ----------
    curve : a profile curve mapping {x, y, interpolation} (interpolation defaults to
        linear), or a tuple (x, y) (linear) or (x, y, interpolation)
    x : abscissa in the curve's x unit (scalar or array)

    Returns
    -------
    y : curve value(s) in the curve's y unit, same shape as `x`
    """
    return evaluate_knots(curve_knots(curve), x)


def evaluate_knots(knots: tuple[np.ndarray, np.ndarray, np.ndarray], x):
    """`evaluate_curve` from the curve's `curve_knots`, for a curve evaluated many times."""
    out = hermite_eval(*knots, x)
    return float(out) if np.ndim(out) == 0 else out
