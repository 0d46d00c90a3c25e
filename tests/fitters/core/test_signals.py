"""Signal conditioning of the fitters (imm_ident/fitters/core/signals.py): windows,
smoothing at its edge cases, despiking."""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.fitters.core.signals import despike, grow, odd_window, smooth


def test_odd_window_is_odd_and_at_least_the_minimum():
    assert odd_window(1000.0, 0.025) == 25
    assert odd_window(1000.0, 0.024) == 25  # 24 samples: one more to be odd
    assert odd_window(100.0, 0.01) == 5  # one sample asked for: the minimum
    assert odd_window(100.0, 0.01, minimum=7) == 7
    assert all(odd_window(r, s) % 2 == 1 for r in (125.0, 250.0, 1000.0, 2048.0) for s in (0.005, 0.02, 0.1))


def test_smooth_keeps_a_quadratic_and_differentiates_it():
    dt = 0.01
    t = np.arange(200) * dt
    y = 3.0 - 2.0 * t + 0.5 * t**2
    inner = slice(10, -10)  # the mirrored ends are the fitters' to leave out
    np.testing.assert_allclose(smooth(y, 11, 0, dt)[inner], y[inner], rtol=0, atol=1e-12)
    np.testing.assert_allclose(smooth(y, 11, 1, dt)[inner], (-2.0 + t)[inner], rtol=0, atol=1e-10)
    np.testing.assert_allclose(smooth(y, 11, 2, dt)[inner], 1.0, rtol=0, atol=1e-8)


def test_smooth_shortens_a_window_longer_than_the_signal():
    y = np.array([0.0, 1.0, 4.0, 9.0, 16.0, 25.0])  # 6 samples of t^2, window 31
    out = smooth(y, 31, 0, 1.0)
    assert out.shape == y.shape
    # the window becomes the 5 samples an even-length signal allows, a quadratic is kept inside
    np.testing.assert_allclose(out[2:4], y[2:4], atol=1e-12)


def test_smooth_of_two_samples():
    y = np.array([1.0, 3.0])
    np.testing.assert_array_equal(smooth(y, 5, 0, 0.5), y)
    assert smooth(y, 5, 0, 0.5) is not y
    np.testing.assert_allclose(smooth(y, 5, 1, 0.5), [4.0, 4.0])  # the plain gradient
    np.testing.assert_array_equal(smooth(y, 5, 2, 0.5), [0.0, 0.0])


def _noisy(n=400, seed=0):
    """A slow curve in white noise (sd 0.01) that has no spike of its own."""
    rng = np.random.default_rng(seed)
    y = 0.5 * np.sin(np.linspace(0, 3, n)) + 0.01 * rng.standard_normal(n)
    assert despike(y)[1] == 0
    return y


def test_despike_removes_a_single_sample_outlier_and_leaves_the_rest():
    y = _noisy()
    dirty = y.copy()
    dirty[200] += 1.0  # a hundred sigmas
    out, n = despike(dirty)
    assert n == 1
    assert abs(out[200] - y[200]) < 0.05
    np.testing.assert_array_equal(np.delete(out, 200), np.delete(dirty, 200))
    assert dirty[200] == y[200] + 1.0  # the input is not changed


def test_despike_leaves_the_ends_short_signals_and_flat_ones():
    y = _noisy()
    for i in (0, 1, y.size - 2, y.size - 1):  # no neighbours on one side to judge by
        dirty = y.copy()
        dirty[i] += 1.0
        out, n = despike(dirty)
        assert n == 0 and out[i] == dirty[i]
    short = np.r_[np.zeros(10), 5.0, np.zeros(9)]  # shorter than three windows
    out, n = despike(short)
    assert n == 0 and np.array_equal(out, short)
    flat = np.r_[np.full(50, 2.0), 7.0, np.full(50, 2.0)]  # no scatter to tell a spike by
    out, n = despike(flat)
    assert n == 0 and np.array_equal(out, flat)


def test_despike_leaves_two_adjacent_outliers_and_a_step():
    y = _noisy()
    pair = y.copy()
    pair[200:202] += 1.0  # they vouch for each other
    out, n = despike(pair)
    assert n == 0 and np.array_equal(out, pair)
    step = y + np.where(np.arange(y.size) >= 200, 1.0, 0.0)  # a real jump, one sample wide
    out, n = despike(step)
    assert n == 0 and np.array_equal(out, step)


@pytest.mark.parametrize("n", [0, 1, 3])
def test_grow_widens_by_n_samples_on_both_sides(n):
    m = np.zeros(20, bool)
    m[10] = True
    g = grow(m, n)
    assert np.flatnonzero(g).tolist() == list(range(10 - n, 11 + n))
    assert g is not m
    assert not grow(np.zeros(5, bool), 2).any()


def test_despike_keeps_ramp_corners_and_peaks():
    """A 250 Hz pressure step (3 bar a sample) with an overshoot peak two samples wide:
    nothing is a spike; single spikes on it, on the ramp and on the flat, are."""
    rng = np.random.default_rng(0)
    k = np.arange(2000)
    y = np.where(k < 1000, 0.0, np.minimum((k - 1000) * 3.2e5, 40e5))
    y = y + 3e5 * np.exp(-0.5 * ((k - 1014) / 1.2) ** 2)  # overshoot at the ramp's end
    y = y + rng.normal(0.0, 0.1e5, k.size)
    out, n = despike(y)
    assert n == 0 and np.array_equal(out, y)
    spiked = y.copy()
    at = [300, 1005, 1500]
    spiked[at] += 40e5
    out, n = despike(spiked)
    assert n == 3
    assert np.max(np.abs(out[at] - y[at])) < 1e5
