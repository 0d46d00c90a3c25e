"""The checks of r_no,x against its samples (`curve.stroke_checks`) and where the packing
fit's residuals begin (`packing.resolved_from`), on small synthetic inputs."""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import quad

from tests.helpers.filling_traces import CONSTANTS
from imm_ident.fitters.filling import Bins, PackingWindow, ResistanceCurve
from imm_ident.fitters.core.checks import unbiased
from imm_ident.fitters.filling.curve import stroke_checks
from imm_ident.fitters.filling.packing import resolved_from
from imm_ident.models.mold import mold_flow


def _curve(level: float, seed: int = 3) -> tuple[ResistanceCurve, np.ndarray]:
    """4000 samples of ln r_no about a flat curve at 0 (sd 0.04, its centre at `level`),
    one in five of them from a tail 0.12 below (flows overstated); returns the curve and
    ln r_no,x at the samples."""
    rng = np.random.default_rng(seed)
    y = level + rng.normal(0.0, 0.04, 4000)
    y[::5] -= rng.exponential(0.12, y[::5].size)
    x = np.linspace(0.01, 0.03, y.size)
    empty = Bins(np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0))
    curve = ResistanceCurve(np.array([0.01, 0.03]), np.zeros(2), np.full(2, 0.01), empty, x, y, np.full(y.size, 0.04))
    return curve, np.zeros(y.size)


def test_a_tail_of_low_samples_does_not_fail_the_median_curve():
    curve, model = _curve(0.0)
    # the mean is pulled off by the tail: a check of the mean refuses the right curve
    assert not unbiased(curve.sample_ln_r - model, what="ln r").passed
    checks = {ck.name: ck for ck in stroke_checks(curve, model, tol=0.01)}
    assert checks["unbiased residuals"].passed, checks["unbiased residuals"].detail


def test_a_curve_that_misses_the_samples_level_fails():
    curve, model = _curve(0.03)  # three quarters of the scatter above the curve
    checks = {ck.name: ck for ck in stroke_checks(curve, model, tol=0.01)}
    assert not checks["unbiased residuals"].passed, checks["unbiased residuals"].detail
    # within the accuracy the knots were chosen for it passes
    assert {ck.name: ck for ck in stroke_checks(curve, model, tol=0.04)}["unbiased residuals"].passed


def _window(rate: float, sigma: float = 1e-6) -> tuple[PackingWindow, np.ndarray]:
    """A packing window whose pressure decays from 1000 to 500 bar with a 10 ms time
    constant right after the fill end (a fast stroke's braking); r_no constant."""
    t = np.arange(0.0, 0.3, 1.0 / rate)
    p = 5e7 + 5e7 * np.exp(-t / 0.01)
    z = np.zeros_like(t)
    w = PackingWindow(t, z, p, z, z, z, sigma, z, np.diff(t))
    return w, np.full(t.size, 1e8)


def _travel(t0: float, t1: float) -> float:
    c = CONSTANTS
    return quad(lambda s: float(mold_flow(5e7 + 5e7 * math.exp(-s / 0.01) + c.p0, c.p0, 1e8, c.n, c.A_no)), t0, t1, limit=200)[0] / c.A_ac


def test_residuals_begin_where_the_sampling_resolves_the_flow():
    c = CONSTANTS
    w, r = _window(100.0)
    j0 = resolved_from(w, r, c)
    assert 0 < j0 < w.t.size - 8
    q = mold_flow(w.p_gauge + c.p0, c.p0, r, c.n, c.A_no) / c.A_ac
    trap = np.concatenate([[0.0], np.cumsum(0.5 * (q[1:] + q[:-1]) * w.dt)])
    exact = np.array([_travel(0.0, tk) for tk in w.t])
    # from j0 on, the trapezoid's travel (relative to j0) is within a few position noises
    # of the exact one; from the first sample on it is not
    late = (trap - trap[j0]) - (exact - exact[j0])
    assert np.max(np.abs(late[j0:])) < w.sigma
    assert np.max(np.abs(trap - exact)) > 5 * w.sigma


def test_a_log_fast_enough_is_fitted_from_its_first_sample():
    w, r = _window(2000.0)
    assert resolved_from(w, r, CONSTANTS) == 0
