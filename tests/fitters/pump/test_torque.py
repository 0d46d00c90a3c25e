"""fitters/pump/torque.py: the torque lead's uncertainty in the errors of (10)'s parameters."""

from __future__ import annotations

import math

import pytest

from imm_ident.fitters.base import CurveEstimate, Estimate
from imm_ident.fitters.pump.torque import TorqueFit, lead_uncertainty, with_timing_error


def torque_fit(inertia: float, stderr: float | None, eta: tuple[float, ...], x: tuple[float, ...] = (1e6, 5e6, 1e7)) -> TorqueFit:
    return TorqueFit(params={"inertia": Estimate(inertia, "kg m^2", stderr), "d_c_mot": Estimate(1.5, "N m", None, "at a bound")},
                     curves={"eta_hm": CurveEstimate(x, eta, "Pa", "1", (0.001,) * len(x), "pchip")},
                     correlations={}, metrics={}, warnings=[], checks=[], samples=[], model=lambda *a: None)


def test_lead_uncertainty_is_uniform_over_one_speed_period():
    assert lead_uncertainty(1e-3) == pytest.approx(1e-3 / math.sqrt(12.0))


def test_timing_error_adds_half_the_shifted_change_in_quadrature():
    tq = torque_fit(0.0200, 0.0001, (0.80, 0.85, 0.90))
    lo = torque_fit(0.0197, 0.0001, (0.79, 0.85, 0.90))
    hi = torque_fit(0.0203, 0.0001, (0.81, 0.85), x=(1e6, 5e6))  # one knot fewer
    out = with_timing_error(tq, (lo, hi))
    assert out.params["inertia"].value == 0.0200
    assert out.params["inertia"].stderr == pytest.approx(math.hypot(0.0001, 0.0003))
    assert out.params["d_c_mot"].stderr is None and out.params["d_c_mot"].note == "at a bound"  # no error bar stays none
    se = out.curves["eta_hm"].y_stderr
    assert se[0] == pytest.approx(math.hypot(0.001, 0.01)) and se[1] == pytest.approx(0.001)
    assert se[2] == 0.001  # a knot the shifted fit lacks keeps its statistical error
    assert out.curves["eta_hm"].y == tq.curves["eta_hm"].y
