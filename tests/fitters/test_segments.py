"""Hand-checkable tests of the generic segment finders (imm_ident.fitters.segments)."""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.fitters import segments as seg


def staircase(rate=1000.0, noise=0.0, seed=0):
    t = np.arange(0, 6.0, 1 / rate)
    u = np.select([t < 1, t < 2.5, t < 4, t >= 4], [0.0, 3.0, 3.0 + 2.0, 1.0])
    u = u + np.random.default_rng(seed).normal(0, noise, t.size)
    return t, u


def test_plateaus_of_a_clean_staircase():
    t, u = staircase()
    pls = seg.find_plateaus(t, u)
    assert [round(p.level, 9) for p in pls] == [0.0, 3.0, 5.0, 1.0]
    assert pls[1].t_start == pytest.approx(1.0) and pls[1].t_end == pytest.approx(2.5 - 1e-3)
    assert pls[1].i_start == 1000 and pls[1].i_end == 2500


def test_plateaus_survive_noise_and_quantization():
    t, u = staircase(noise=0.01, seed=1)
    u = np.round(u / 0.005) * 0.005
    pls = seg.find_plateaus(t, u)
    assert len(pls) == 4
    assert [p.level for p in pls] == pytest.approx([0.0, 3.0, 5.0, 1.0], abs=0.01)


def test_short_stretches_are_not_plateaus():
    t, u = staircase()
    u[(t > 3.0) & (t < 3.1)] = 9.0  # 0.1 s blip, shorter than min_duration
    pls = seg.find_plateaus(t, u, min_duration=0.2)
    assert 9.0 not in [round(p.level) for p in pls]


def test_steps_are_timed_halfway_between_the_samples():
    t, u = staircase()
    steps = seg.find_steps(t, u)
    assert [s.t_step for s in steps] == pytest.approx([1.0 - 5e-4, 2.5 - 5e-4, 4.0 - 5e-4])
    assert [s.height for s in steps] == pytest.approx([3.0, 2.0, -4.0])
    # linearly resampled at 200 Hz: still within one (new) sample period
    t2 = np.arange(0, 6.0, 1 / 200) + 0.0021
    u2 = np.interp(t2, t, u)
    s2 = seg.find_steps(t2, u2)
    assert all(abs(a.t_step - b.t_step) <= 1 / 200 for a, b in zip(s2, steps))


def test_local_slope_is_exact_on_a_line_and_on_jittered_stamps():
    rng = np.random.default_rng(2)
    t = np.arange(0, 1, 1e-3) + rng.uniform(-2e-4, 2e-4, 1000)
    y = 3.0 - 0.25 * t
    assert seg.local_slope(t, y, 0.02) == pytest.approx(np.full(t.size, -0.25), abs=1e-9)


def test_noise_sigma_of_white_noise_on_a_ramp():
    rng = np.random.default_rng(3)
    y = np.linspace(0, 100, 20000) + rng.normal(0, 0.5, 20000)
    assert seg.noise_sigma(y) == pytest.approx(0.5, rel=0.05)


def test_strokes_forward_with_their_steady_part():
    t = np.arange(0, 4, 1e-3)
    # rest, accelerate over 0.1 s to -50 mm/s, hold, stop at 2.0 s; then pull back
    v = np.interp(t, [0, 0.5, 0.6, 2.0, 2.01, 2.5, 2.6, 3.5, 3.51, 4], [0, 0, -0.05, -0.05, 0, 0, 0.1, 0.1, 0, 0])
    x = 0.14 + np.concatenate([[0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    fwd = seg.find_strokes(t, x, direction=-1)
    assert len(fwd) == 1
    s = fwd[0]
    assert s.velocity == pytest.approx(-0.05, rel=1e-3)
    assert 0.55 < s.t_steady_start < 0.62 and 1.98 < s.t_steady_end <= 2.0
    back = seg.find_strokes(t, x, direction=+1)
    assert len(back) == 1 and back[0].velocity == pytest.approx(0.1, rel=1e-3)
