"""The K_v curve of the flow valve (imm_ident/fitters/flow_valve/curve.py) on synthetic plateaus.

Plateau K_v values drawn from a known curve (dead zone 1.7 V, linear opening to 4 V, a
smooth approach to K_sat at 9 V, thesis 6.1-6.2) with seeded noise of a known standard
error: the dead zone, the saturation, the knots and the interpolation are recovered.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from imm_ident.errors import BadInput
from imm_ident.fitters.flow_valve.curve import fit_curve, isotonic, merge_voltages, piecewise

DEAD_ZONE, SATURATION, K_SAT = 1.7, 9.0, 1.0e-7  # [V], [V], [m^3 s^-1 Pa^-0.5]
SIGMA = 2e-4 * K_SAT  # the plateaus' standard error
VOLTAGES = np.array([0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.5, 9.2, 9.5, 10.0])


def true_kv(V: np.ndarray) -> np.ndarray:
    """Zero to the dead zone, linear to 4 V (30 % of K_sat), a cubic with zero end slope to
    K_sat at the saturation, held above it."""
    k4 = 0.3 * K_SAT
    slope = k4 / (4.0 - DEAD_ZONE)
    h = SATURATION - 4.0
    u = np.clip((V - 4.0) / h, 0.0, 1.0)
    rise = (2 * u**3 - 3 * u**2 + 1) * k4 + (u**3 - 2 * u**2 + u) * h * slope + (-2 * u**3 + 3 * u**2) * K_SAT
    return np.where(V <= DEAD_ZONE, 0.0, np.where(V <= 4.0, slope * (V - DEAD_ZONE), rise))


def plateaus(seed: int, V: np.ndarray = VOLTAGES, kv=true_kv) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    sK = np.full(V.size, SIGMA)
    return V, kv(V) + rng.normal(0.0, SIGMA, V.size), sK


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_dead_zone_is_where_the_opening_line_meets_zero(seed):
    c = fit_curve(*plateaus(seed))
    # the line through 2-4 V meets zero at the truth to a few mV at this noise ...
    assert abs(c.dead_zone - DEAD_ZONE) < 0.01
    # ... but the levels only bracket it, between 1.5 V (no flow) and 2 V: that error
    assert c.dead_zone_stderr == pytest.approx(0.5 / math.sqrt(12), rel=1e-9)
    assert "1.5 V (no flow)" in c.dead_zone_note and "2 V (flow)" in c.dead_zone_note


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_saturation_lies_between_the_last_rising_and_the_first_saturated_level(seed):
    c = fit_curve(*plateaus(seed))
    assert c.saturated
    assert 8.5 <= c.saturation <= 9.2
    assert abs(c.saturation - SATURATION) < 2 * c.saturation_stderr
    assert c.saturation_stderr >= 0.7 / math.sqrt(12) * (1 - 1e-9)  # never below its bracket's


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_knots_run_from_the_dead_zone_through_the_rising_levels_to_saturation(seed):
    V, K, sK = plateaus(seed)
    c = fit_curve(V, K, sK)
    rising = V[(V > 1.5) & (V < 9.0)]
    assert c.x[0] == c.dead_zone and c.y[0] == 0.0
    np.testing.assert_array_equal(c.x[1:-1], rising)
    assert c.x[-1] == c.saturation
    assert np.all(np.diff(c.y) >= 0)  # monotone
    # the knots are the levels themselves, within their errors; the last K_sat
    np.testing.assert_array_less(np.abs(c.y[1:-1] - true_kv(rising)), 4 * c.y_stderr[1:-1])
    assert abs(c.y[-1] - K_SAT) < 4 * SIGMA / math.sqrt(3)
    assert c.y_stderr[0] == 0.0 and np.all(c.y_stderr[1:] > 0)
    # the fitted curve reproduces the plateaus where it has knots
    np.testing.assert_array_less(np.abs(piecewise(rising, c.x, c.y) - true_kv(rising)), 4 * SIGMA)


def test_a_smooth_curve_is_interpolated_by_pchip_and_the_choice_can_be_forced():
    V, K, sK = plateaus(3)
    c = fit_curve(V, K, sK)
    assert c.interpolation == "pchip" and c.cv_error["pchip"] < 0.8 * c.cv_error["linear"]
    forced = fit_curve(V, K, sK, interpolation="linear")
    assert forced.interpolation == "linear"
    np.testing.assert_array_equal(forced.x, c.x)  # the knots do not depend on it


def test_a_curve_with_corners_at_its_levels_is_interpolated_linearly():
    # slopes alternating 3:1 between the levels: a cubic through the corners swings
    # between them, straight lines do not
    V = np.array([1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0])
    corners = np.arange(2.0, 8.01, 0.5)
    steps = np.where(np.arange(corners.size - 1) % 2 == 0, 0.15, 0.05)
    knots_y = np.concatenate([[0.0, 0.09], 0.09 + np.cumsum(steps)]) * K_SAT

    def kinked(v):
        return np.where(v <= DEAD_ZONE, 0.0, np.interp(v, np.concatenate([[DEAD_ZONE], corners]), knots_y))

    c = fit_curve(*plateaus(4, V, kinked))
    assert c.interpolation == "linear" and c.cv_error["linear"] < c.cv_error["pchip"]


def test_a_sweep_that_never_saturates_ends_at_its_highest_level():
    V = VOLTAGES[VOLTAGES <= 8.0]
    c = fit_curve(*plateaus(5, V))
    assert not c.saturated
    assert c.saturation == 8.0 and c.x[-1] == 8.0
    assert c.saturation_stderr is None


def test_too_few_levels_with_flow_are_bad_input():
    V = np.array([0.5, 1.0, 1.5, 2.0])
    with pytest.raises(BadInput, match="fewer than two plateaus with flow"):
        fit_curve(*plateaus(6, V))


def test_few_rising_levels_take_the_linear_interpolation_and_say_so():
    V = np.array([1.0, 1.5, 2.0, 3.0, 10.0])
    c = fit_curve(*plateaus(7, V))
    assert c.interpolation == "linear" and c.cv_error == {"linear": 0.0, "pchip": 0.0}
    assert any("plateaus with flow" in w for w in c.warnings)


def test_merge_voltages_takes_the_weighted_mean_of_plateaus_at_one_voltage():
    levels = merge_voltages(np.array([3.0, 2.0, 3.01]), np.array([1.0, 5.0, 4.0]), np.array([1.0, 1.0, 2.0]))
    np.testing.assert_allclose(levels.voltage, [2.0, 3.005])
    # weights 1 and 1/4: (1 + 4/4) / 1.25 = 1.6; error the larger of 1/sqrt(1.25) and the spread
    np.testing.assert_allclose(levels.K_v, [5.0, 1.6])
    assert levels.K_v_stderr[1] == pytest.approx(max(1 / math.sqrt(1.25), np.std([1.0, 4.0], ddof=1) / math.sqrt(2)))


def test_isotonic_pools_adjacent_violators():
    np.testing.assert_allclose(isotonic(np.array([1.0, 3.0, 2.0, 4.0]), np.ones(4)), [1.0, 2.5, 2.5, 4.0])
    np.testing.assert_allclose(isotonic(np.array([1.0, 3.0, 2.0]), np.array([1.0, 1.0, 3.0])), [1.0, 2.25, 2.25])


def test_saturation_is_reached_at_half_the_last_rising_slope():
    # noise-free levels rising 0.1 K per volt to 8 V, 0.05 K from 8 to 8.5 V, saturated at
    # 0.705 K from 9.5 V: at half the last slope (0.05 K/V) the curve reaches K_sat 0.5 V on
    # (the least change of slope, thesis 6.1-6.2), at 9 V; its error is the bracket's
    V = np.array([1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 8.5, 9.5, 10.0])
    k = np.array([0.0, 0.0, 0.03, 0.13, 0.23, 0.33, 0.43, 0.53, 0.63, 0.68, 0.705, 0.705])
    c = fit_curve(V, k * K_SAT, np.full(V.size, 1e-12))
    assert c.saturated
    assert c.saturation == pytest.approx(9.0, abs=1e-9)
    assert c.saturation_stderr == pytest.approx(1.0 / math.sqrt(12), rel=1e-9)  # between 8.5 and 9.5 V
    assert c.dead_zone == pytest.approx(1.7, abs=1e-9)
    np.testing.assert_allclose(c.x, [1.7, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 8.5, 9.0], atol=1e-9)
    np.testing.assert_allclose(c.y / K_SAT, [0.0, *k[2:10], 0.705], atol=1e-9)
