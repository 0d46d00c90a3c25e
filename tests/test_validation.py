"""fit percent, RMSE and max error of cli.md, per phase."""

import numpy as np
import pytest

from imm_ident.validation import compare_channel, metrics


def test_perfect_fit_is_100_percent():
    t = np.linspace(0, 1, 101)
    y = np.sin(6 * t)
    m = metrics(t, y, y.copy())
    assert m.fit_percent == pytest.approx(100.0)
    assert m.rmse == 0.0


def test_mean_predictor_is_zero_percent():
    t = np.linspace(0, 1, 101)
    y = np.sin(6 * t)
    m = metrics(t, y, np.full_like(y, y.mean()))
    assert m.fit_percent == pytest.approx(0.0, abs=1e-12)


def test_known_error_gives_matlab_compare_figure_and_max_error_time():
    t = np.arange(5.0)
    y = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    ys = np.array([0.0, 1.0, 2.5, 3.0, 4.0])
    m = metrics(t, y, ys)
    # ||e|| = 0.5, ||y - 2|| = sqrt(10)
    assert m.fit_percent == pytest.approx(100 * (1 - 0.5 / np.sqrt(10)))
    assert m.max_error == pytest.approx(-0.5)
    assert m.max_error_time == 2.0
    assert m.rmse == pytest.approx(np.sqrt(0.25 / 5))


def test_compare_interpolates_sim_and_splits_phases():
    t_meas = np.linspace(0, 2, 201)
    y = t_meas**2
    t_sim = np.linspace(0, 2, 21)
    c = compare_channel("x", t_meas, y, t_sim, t_sim**2, phases=[("a", 0, 1), ("b", 1, 2)], threshold=99.0)
    assert c.overall.fit_percent > 99.0
    assert set(c.phases) == {"a", "b"}
    assert c.passed
    c2 = compare_channel("x", t_meas, y, t_sim, 0 * t_sim, threshold=50.0)
    assert not c2.passed
