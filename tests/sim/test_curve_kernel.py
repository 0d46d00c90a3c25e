"""The compiled curve evaluation both simulator kernels use (imm_ident/sim/_curve_kernel.py)
against the Python one, `imm_ident.models.curves.evaluate_curve`."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit

from imm_ident.models import curves
from imm_ident.sim._curve_kernel import curve_at


@njit(cache=False)
def _evaluate(xk, yk, mk, xs, lo0, out, los):
    lo = lo0
    for i in range(xs.size):
        out[i], lo = curve_at(xk, yk, mk, xs[i], lo)
        los[i] = lo


def _compiled(knots, xs, lo0=0):
    out = np.zeros(xs.size)
    los = np.zeros(xs.size, dtype=np.int64)
    _evaluate(*(np.ascontiguousarray(a, dtype=float) for a in knots), xs, lo0, out, los)
    return out, los


def _random_curve(rng, kind):
    n = int(rng.integers(1, 9))
    x = np.cumsum(rng.uniform(0.05, 3.0, n)) + rng.uniform(-5, 5)
    y = rng.normal(0.0, 10.0, n)
    if rng.random() < 0.5:
        y = np.sort(y)  # monotone data, where pchip keeps the shape
    return {"x": x.tolist(), "y": y.tolist(), "interpolation": kind}


@pytest.mark.parametrize("kind", ["linear", "pchip"])
def test_compiled_curve_agrees_with_evaluate_curve_on_random_curves(kind):
    rng = np.random.default_rng(20261217)
    for _ in range(200):
        curve = _random_curve(rng, kind)
        x = np.asarray(curve["x"])
        span = x[-1] - x[0] + 1.0
        # inside, outside on both sides, on every knot, in no order (the interval guess
        # of the previous call is wrong as often as right)
        xs = np.concatenate([rng.uniform(x[0] - 0.3 * span, x[-1] + 0.3 * span, 50), x])
        rng.shuffle(xs)
        got, _ = _compiled(curves.curve_knots(curve), xs)
        want = curves.evaluate_curve(curve, xs)
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12 * np.max(np.abs(curve["y"])))


def test_interval_guess_is_kept_when_right_and_found_when_wrong():
    knots = curves.curve_knots({"x": [0.0, 1.0, 2.0, 3.0, 4.0], "y": [0.0, 1.0, 0.5, 2.0, 2.5], "interpolation": "pchip"})
    xs = np.array([2.5, 2.7, 0.2, 3.9, 3.1])
    got, los = _compiled(knots, xs, lo0=2)
    assert los.tolist() == [2, 2, 0, 3, 3]
    # the guess only saves the search: the values are those of a fresh search
    fresh = np.array([_compiled(knots, np.array([x]), lo0=0)[0][0] for x in xs])
    np.testing.assert_array_equal(got, fresh)
    # held at the ends, the guess left alone
    held, los = _compiled(knots, np.array([-1.0, 9.0]), lo0=1)
    assert held.tolist() == [0.0, 2.5] and los.tolist() == [1, 1]


def test_pchip_knots_are_interpolated_and_linear_curves_are_piecewise_linear():
    x = np.array([0.0, 1.0, 3.0])
    y = np.array([1.0, 3.0, 4.0])
    for kind in ("linear", "pchip"):
        got, _ = _compiled(curves.curve_knots((x, y, kind)), x)
        np.testing.assert_allclose(got, y, rtol=0, atol=1e-15)
    got, _ = _compiled(curves.curve_knots((x, y, "linear")), np.array([0.5, 2.0]))
    np.testing.assert_allclose(got, [2.0, 3.5], rtol=1e-15)
