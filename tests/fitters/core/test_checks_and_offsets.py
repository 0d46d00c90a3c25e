"""The fitter core's small pieces on hand-made inputs (imm_ident/fitters/core)."""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.fitters.base import FitResult
from imm_ident.fitters.core import checks as ck
from imm_ident.fitters.core.offsets import ZeroReading, offset_warnings, pool_offsets, standstill, zero_reading


def test_better_than_constant():
    x = np.linspace(0, 1, 200)
    y = 3 * x + np.random.default_rng(0).normal(0, 0.1, x.size)
    assert ck.better_than_constant(y, 3 * x, what="line").passed
    c = ck.better_than_constant(y, -3 * x, what="line")
    assert not c.passed and "r2 = -" in c.detail
    assert ck.better_than_constant(np.ones(5), np.zeros(5), what="flat").passed  # no spread: nothing to judge


def test_unbiased_needs_a_significant_and_material_mean():
    rng = np.random.default_rng(1)
    r = rng.normal(0, 1.0, 10_000)
    assert ck.unbiased(r, what="noise").passed
    assert ck.unbiased(r + 0.1, what="small level").passed  # significant (10 se) but a tenth of the scatter
    c = ck.unbiased(r + 0.5, what="level")
    assert not c.passed and "+0.49 sd" in c.detail
    # correlated residuals: the same level with 400 correlated samples per independent one
    assert ck.unbiased(rng.normal(0, 1.0, 400) + 0.3, what="few", inflate=100.0).passed


def test_groups_unbiased_names_the_group():
    r = np.zeros(300)
    r[200:] = 5.0
    g = [np.arange(300) < 100, (np.arange(300) >= 100) & (np.arange(300) < 200), np.arange(300) >= 200]
    c = ck.groups_unbiased(r, g, ["a", "b", "c"], what="force", sigma=1.0)
    assert not c.passed and "on c" in c.detail
    assert ck.groups_unbiased(r, g, ["a", "b", "c"], what="force", sigma=2.0).passed


def test_pushed_to_bound():
    # model y = a x with a >= 0, data y = -x: the data push a to its bound 0
    x = np.linspace(0.1, 1, 50)
    resid = -x - 0.0 * x  # data - model at a = 0
    assert ck.pushed_to_bound("a", 0.0, 0.0, 10.0, resid, -x, sigma=0.01).passed
    # data y = 0 (noise): a = 0 is not pushed, the bound holds it where the data leave it
    noise = np.random.default_rng(2).normal(0, 0.01, x.size)
    c = ck.pushed_to_bound("a", 0.0, 0.0, 10.0, noise, -x, sigma=0.01)
    assert not c.passed and "at a bound" in c.detail
    # an upper bound: data y = 20 x against a <= 10
    assert ck.pushed_to_bound("a", 10.0, 0.0, 10.0, 10 * x, -x, sigma=0.01).passed
    assert ck.pushed_to_bound("a", 3.0, 0.0, 10.0, noise, -x, sigma=0.01).passed  # inside
    assert not ck.pushed_to_bound("a", 0.0, 0.0, 10.0, noise, np.zeros_like(x), sigma=0.01).passed  # no influence


def test_better_than_start_and_share_kept():
    assert ck.better_than_start(1.0, 2.0, what="s").passed
    assert not ck.better_than_start(2.0, 1.0, what="s").passed
    assert not ck.better_than_start(float("nan"), 1.0, what="s").passed
    assert ck.share_kept(95, 100, what="s").passed
    assert not ck.share_kept(60, 100, what="s").passed


def test_judge_refuses_with_the_first_failure():
    res = FitResult("friction", ("friction",), {})
    good = ck.judge(res, [ck.Check("a", True, "fine")])
    assert good.ok and good.failure is None and len(good.checks) == 1
    bad = ck.judge(res, [ck.Check("a", True, "fine"), ck.Check("b", False, "off by 3"), ck.Check("c", False, "later")])
    assert not bad.ok and bad.failure == "b: off by 3"
    assert "[[Refused]] b: off by 3" in bad.report()
    assert bad.to_json()["failure"] == "b: off by 3"


def test_standstill_short_and_the_pump():
    t = np.arange(0, 1.0, 1 / 250)
    x = np.where(t < 0.15, 0.24, 0.24 - 0.02 * (t - 0.15))
    still = standstill(t, x)
    assert still[: int(0.1 * 250)].all() and not still[t > 0.2].any()
    n = np.where(t > 0.12, 10.0, 0.0)  # the pump starts before the screw moves
    still_p = standstill(t, x, speed=n)
    assert not still_p[(t > 0.12) & (t < 0.15)].any() and still_p[t < 0.09].all()


def test_zero_reading_mean_and_error():
    rng = np.random.default_rng(3)
    t = np.arange(0, 0.2, 1e-3)
    y = 0.3e5 + rng.normal(0, 0.05e5, t.size)
    mask = t < 0.1
    r = zero_reading("a.mcap", t, y, mask)
    assert r is not None and r.n == 100
    assert abs(r.value - 0.3e5) < 4 * r.stderr
    assert 0.5 * 0.05e5 / 10 < r.stderr < 2 * 0.05e5 / 10
    assert zero_reading("a.mcap", t, y, t < 0.005) is None  # 5 samples: too few
    assert zero_reading("a.mcap", t, y + 10e5, mask) is None  # 10 bar is no zero error


def test_pool_names_the_log_that_disagrees():
    rng = np.random.default_rng(4)
    reads = [ZeroReading(f"log{i}", rng.normal(0, 600.0), 600.0, 40, ((0.0, 0.1),)) for i in range(3)]
    reads[1] = ZeroReading("log1", 1.0e5, 1200.0, 40, ((0.0, 0.1),))
    po = pool_offsets(reads + [None])
    assert not po.consistent and po.own == ("log1",)
    assert po.per_log[1] == 1.0e5 and po.per_log[0] == po.per_log[2] == po.per_log[3] == po.value
    assert abs(po.value) < 3 * 600.0 and po.z[0] > 50
    (w,) = offset_warnings("cylinder_pressure", po, reads + [None])
    assert w.startswith("log1: the cylinder_pressure zero reads +1.000") and "corrected with its own" in w
    # two readings that disagree: no majority, each keeps its own
    po2 = pool_offsets(reads[:2])
    assert set(po2.own) == {"log0", "log1"} and po2.per_log == (reads[0].value, reads[1].value)
    assert "no majority" in offset_warnings("cylinder_pressure", po2, reads[:2])[0]


def test_clipped_rest_gives_the_censored_zero():
    # a zero error of -3.3 bar on a transducer whose bottom code is -3.1 bar: two thirds
    # of the rest's readings sit at that code, their plain mean is far too high
    from imm_ident.fitters.core.offsets import censored_mean, clipped_floor

    rng = np.random.default_rng(4)
    q = 500.0  # ADC step [Pa]
    raw = np.round((-3.3e5 + 0.4e5 * rng.standard_normal(600)) / q) * q
    floor = -3.1e5
    v = np.maximum(raw, floor)
    assert clipped_floor(v) == floor
    assert clipped_floor(raw) is None  # unclipped noise does not pile up at its lowest value
    mu, sd, se = censored_mean(v, floor, quantum=q)
    assert abs(mu + 3.3e5) < 3 * se and se < 0.1 * 0.4e5
    assert sd == pytest.approx(0.4e5, rel=0.15)
    assert np.mean(v) + 3.3e5 > 10 * se  # what the plain mean would have given
    r = zero_reading("a", np.arange(v.size) * 1e-3, v, np.ones(v.size, bool), floor=floor)
    assert abs(r.value + 3.3e5) < 3 * r.stderr


def test_initial_rest_however_short():
    from imm_ident.fitters.flow_valve import initial_rest

    t = np.arange(0.0, 2.0, 1e-3)
    cmd = np.where(t < 0.12, 0.0, 5.0)  # a 0.12 s rest before the first command
    m = initial_rest(t, cmd, 0.5)
    assert m is not None and m.sum() == pytest.approx(70, abs=2)
    assert initial_rest(t, np.where(t < 0.053, 0.0, 5.0), 0.5) is None  # 3 ms after the 50 ms margin: too short


def test_pool_offsets_one_zero_or_each_its_own():
    rng = np.random.default_rng(1)
    reads = [ZeroReading(f"log{i}", 0.5e5 + rng.normal(0, 2e3), 2e3, 50, ((0.0, 0.2),)) for i in range(6)]
    po = pool_offsets(reads + [None])
    assert po.consistent and po.n_readings == 6
    assert abs(po.stderr - 2e3 / np.sqrt(6)) < 1.0
    assert len(set(po.per_log)) == 1 and po.per_log[-1] == po.value  # all logs share it
    assert abs(po.value - 0.5e5) < 4 * po.stderr
    # a zero that moved by 0.1 bar between logs: each keeps its own
    drift = reads[:3] + [ZeroReading(r.log, r.value + 0.1e5, r.stderr, r.n, r.stretches) for r in reads[3:]]
    po = pool_offsets(drift)
    assert not po.consistent
    assert po.per_log == tuple(r.value for r in drift)
    assert pool_offsets([None, None]) is None
