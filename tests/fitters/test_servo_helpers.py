"""The friction fit's helpers (quieter_velocity, balanced_subsample), the per-group
weights of `core.stats.group_weights`, on small inputs."""

from __future__ import annotations

import numpy as np

from imm_ident.fitters.core.stats import effective_samples_factor, group_weights
from imm_ident.fitters.friction import Signals, balanced_subsample, odd_window, quieter_velocity, smooth


def test_balanced_subsample_spreads_over_the_speeds():
    # 90 % of the samples on one slow plateau, the rest over four faster speeds
    v = np.concatenate([np.full(9000, -0.004), *[np.full(250, s) for s in (-0.01, -0.03, -0.08, -0.15)]])
    idx = balanced_subsample(v, 1000)
    assert np.all(np.diff(idx) > 0) and idx.min() >= 0 and idx.max() < v.size
    speeds, counts = np.unique(v[idx], return_counts=True)
    assert speeds.size == 5  # every speed is represented
    assert counts.max() < 2 * counts.min()  # and none decides alone
    assert np.mean(v[idx] == -0.004) < 0.35  # the slow plateau's 90 % are down to a fifth or so
    assert 800 <= idx.size <= 1300


def _signals(x_raw, v_raw, rate=250.0):
    dt = 1.0 / rate
    w, wa = odd_window(rate, 0.025), odd_window(rate, 0.05)
    t = np.arange(x_raw.size) * dt
    return Signals("synthetic", t, dt, {"screw_position": x_raw, "screw_velocity": v_raw}, smooth(x_raw, w, 0, dt),
                   smooth(v_raw, w, 0, dt), np.gradient(smooth(v_raw, wa, 0, dt), dt), w, wa, False)


def test_quieter_velocity_takes_the_less_noisy_one():
    rng = np.random.default_rng(3)
    t = np.arange(2500) / 250.0
    v_true = -0.01 - 0.01 * (t > 5)
    x_true = 0.2 + np.cumsum(v_true) / 250.0
    x_enc = np.round(x_true / 1e-6) * 1e-6  # a 1 um encoder
    # a velocity transducer scattering by 0.4 mm/s: the encoder's derivative wins
    noisy_v = _signals(x_enc, v_true + 4e-4 * rng.standard_normal(t.size))
    got = quieter_velocity(noisy_v)
    assert got.velocity_derived
    flat = (np.abs(t - 5) > 0.3) & (t > 0.3) & (t < 9.7)
    assert np.std(got.v[flat] - v_true[flat]) < 0.5 * np.std(noisy_v.v[flat] - v_true[flat])
    # a quiet transducer beside a coarse, noisy position: kept as it is
    x_bad = np.round((x_true + 2e-5 * rng.standard_normal(t.size)) / 5e-6) * 5e-6
    quiet_v = _signals(x_bad, v_true + 1e-5 * rng.standard_normal(t.size))
    assert quieter_velocity(quiet_v) is quiet_v


def test_group_weights_without_a_spread_between_groups():
    rng = np.random.default_rng(5)
    sizes = (200, 2000, 500, 300, 800)
    # every group's mean exactly on the curve: nothing between them
    r = np.concatenate([(e := 2.0 * rng.standard_normal(n)) - e.mean() for n in sizes])
    g = np.repeat(np.arange(len(sizes)), sizes)
    w, tau2 = group_weights(r, g, 2)
    assert tau2 == 0.0
    for k in range(len(sizes)):
        m = g == k
        expect = 1.0 / (np.var(r[m], ddof=1) * effective_samples_factor(r[m]))
        assert np.allclose(w[m], expect, rtol=1e-9)


def test_group_weights_with_levels_of_their_own():
    rng = np.random.default_rng(7)
    sizes = (20000, 300, 300, 300, 300, 300, 300, 300)
    levels = 5.0 * rng.standard_normal(len(sizes))  # each group's own level, sd 5
    r = np.concatenate([lv + rng.standard_normal(n) for lv, n in zip(levels, sizes)])
    g = np.repeat(np.arange(len(sizes)), sizes)
    w, tau2 = group_weights(r - np.mean(levels), g, 1)
    assert 4.0 < tau2 < 100.0  # 25 drawn, from eight levels
    # the long group counts as one measurement of its level, not as 20000 samples
    share = [w[g == k].sum() for k in range(len(sizes))]
    assert share[0] < 1.2 * max(share[1:])
    assert np.isclose(share[0], 1.0 / (tau2 + np.var(r[g == 0], ddof=1) * effective_samples_factor(r[g == 0]) / sizes[0]))


def test_group_weights_too_few_groups_for_a_spread():
    r = np.concatenate([np.full(50, 3.0), np.full(50, -3.0)]) + np.random.default_rng(1).standard_normal(100)
    g = np.repeat([0, 1], 50)
    _, tau2 = group_weights(r, g, 2)
    assert tau2 == 0.0
