"""r_no,x(x) of (23), (25): position bins, the adaptive choice of pchip knots, the curve."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator

from tests.helpers.filling_traces import CURVE, X_FE, make_trace
from imm_ident.errors import FitFailed
from imm_ident.fitters.filling import build_curve, position_bins, select_knots, set_fill_end
from imm_ident.models.curves import evaluate_curve


def test_position_bins_hold_enough_samples_and_their_median():
    rng = np.random.default_rng(5)
    x = rng.uniform(0.02, 0.03, 4000)
    sd = np.full(x.size, 0.05)
    y = 17.0 + 100.0 * (x - 0.02) + rng.normal(0.0, 0.05, x.size)
    bx, by, bs, n = position_bins(x, y, sd, min_count=3, min_width=5e-5, target_sd=0.01)
    assert n.sum() == x.size and np.all(n >= 3) and np.all(np.diff(bx) > 0)
    # closed when the standard error reaches 0.01: (1.2533 * 0.05 / 0.01)^2 / 1.2533^2 = 25 samples or more
    assert np.median(n) >= 25
    # the propagated error of a median, or the bin's scatter where that is larger
    prop = 1.2533 * 0.05 / np.sqrt(n)
    assert np.all(bs >= prop - 1e-12) and np.median(bs / prop) < 1.3
    z = (by - (17.0 + 100.0 * (bx - 0.02))) / bs
    assert abs(np.mean(z)) < 0.3 and 0.5 < np.std(z) < 1.5  # unbiased, errors of the right size


def test_a_straight_line_needs_only_its_end_knots():
    bx = np.linspace(0.02, 0.03, 60)
    by = 18.0 - 50.0 * (bx - 0.02)
    assert list(select_knots(bx, by, np.full(bx.size, 0.005), tol=0.01)) == [0, bx.size - 1]


def test_knots_go_where_the_curve_bends():
    bx = np.linspace(0.02, 0.03, 80)
    kink = 0.024
    by = 18.0 - 300.0 * np.minimum(bx - kink, 0.0) + 20.0 * np.maximum(bx - kink, 0.0)
    bs = np.full(bx.size, 0.01)
    kn = select_knots(bx, by, bs, tol=0.01)
    assert kn[0] == 0 and kn[-1] == bx.size - 1
    assert np.min(np.abs(bx[kn] - kink)) <= bx[1] - bx[0]  # a knot at the bend
    assert len(kn) <= 6  # and few elsewhere: the two lines are straight
    # the stopping rule: every bin within max(tol, 2.5 stderr) of the pchip through the knots
    f = PchipInterpolator(bx[kn], by[kn])
    assert np.all(np.abs(by - f(bx)) <= np.maximum(0.01, 2.5 * bs) + 1e-12)


def test_build_curve_recovers_r_no_x_with_end_knots():
    tr = make_trace(seed=7)
    set_fill_end([tr.prep], X_FE)
    curve = build_curve([tr.prep], X_FE, 0.0272, tol=0.01)
    assert curve.x[0] == X_FE and curve.x[-1] == 0.0272
    assert np.all(np.diff(curve.x) > 0) and curve.x.size == curve.ln_r.size == curve.sd.size
    m = curve.mapping
    assert m["interpolation"] == "pchip" and m["y"] == [float(v) for v in np.exp(curve.ln_r)]
    xg = np.linspace(X_FE, 0.0272, 200)
    rel = np.abs(evaluate_curve(m, xg) / evaluate_curve(CURVE, xg) - 1.0)
    # knots are added until every bin is within 2.5 of its errors (1.25 % here) of the
    # curve: off the truth by that and a bin's error at most
    sd = float(np.median(curve.bins.sd))
    assert np.median(rel) < 1.5 * sd and np.max(rel) < 5.0 * sd
    # the fill end's knot replaced by the packing fit's value (25), the rest kept
    end = curve.with_end_knot(np.log(1.0e8), 0.02)
    assert end.ln_r[0] == np.log(1.0e8) and end.sd[0] == 0.02 and np.array_equal(end.ln_r[1:], curve.ln_r[1:])
    assert curve.ln_r[0] != end.ln_r[0]  # the original is unchanged
    with pytest.raises(FitFailed, match="usable samples on the filling stroke"):
        build_curve([tr.prep], 0.0270, 0.0271, tol=0.01)
