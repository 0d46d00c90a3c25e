"""The least-squares problem a fitter records for the identifiability account (fitters/core/sensitivity.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from imm_ident.fitters.core.sensitivity import from_lmfit

T = np.linspace(0.0, 2.0, 200)
SIGMA = 0.02


def _fit(log_tau: bool):
    import lmfit

    y = 1.5 * np.exp(-T / 0.4) + np.random.default_rng(7).normal(0.0, SIGMA, T.size)

    def resid(p):
        tau = math.exp(p["ln_tau"].value) if log_tau else p["tau"].value
        return (y - p["a"].value * np.exp(-T / tau)) / SIGMA

    pars = lmfit.Parameters()
    pars.add("a", value=1.0, min=0.0, max=10.0)
    if log_tau:
        pars.add("ln_tau", value=math.log(0.3), min=math.log(1e-3), max=math.log(10.0))
    else:
        pars.add("tau", value=0.3, min=1e-3, max=10.0)
    return lmfit.minimize(resid, pars, method="least_squares"), resid


@pytest.mark.parametrize("log_tau", [False, True])
def test_jacobian_errors_and_bounds_are_in_the_profile_units(log_tau):
    fit, resid = _fit(log_tau)
    prob = from_lmfit(fit, resid, names={"ln_tau": "tau"} if log_tau else {}, log=("ln_tau",) if log_tau else ())
    assert prob.names == ("a", "tau")
    a, tau = prob.values
    # d r / d a = -exp(-t/tau) / sigma, d r / d tau = -a t / tau^2 exp(-t/tau) / sigma
    assert prob.jacobian[:, 0] == pytest.approx(-np.exp(-T / tau) / SIGMA, rel=1e-5, abs=1e-6)
    assert prob.jacobian[:, 1] == pytest.approx(-a * T / tau**2 * np.exp(-T / tau) / SIGMA, rel=1e-4, abs=1e-4)
    assert prob.lower[1] == pytest.approx(1e-3) and prob.upper[1] == pytest.approx(10.0)
    # the error of tau from the covariance of the same residuals, whichever way it was fitted
    cov = np.linalg.inv(prob.jacobian.T @ prob.jacobian) * prob.cost / (T.size - 2)
    assert prob.stderr[1] == pytest.approx(math.sqrt(cov[1, 1]), rel=0.02)
    assert prob.cost == pytest.approx(float(np.sum(resid(fit.params) ** 2)))


def test_profile_and_residuals_callables():
    fit, resid = _fit(True)
    prob = from_lmfit(fit, resid, names={"ln_tau": "tau"}, log=("ln_tau",), minimize={"method": "least_squares"})
    a, tau = prob.values
    assert float(np.sum(prob.residuals(np.array([a, tau])) ** 2)) == pytest.approx(prob.cost, rel=1e-9)
    assert prob.profile("tau", tau) == pytest.approx(prob.cost, rel=1e-6)
    # held away from the optimum the least cost rises, and refitting a makes it lower than
    # holding a at its optimum too
    held = prob.profile("tau", 1.2 * tau)
    frozen = float(np.sum(prob.residuals(np.array([a, 1.2 * tau])) ** 2))
    assert prob.cost < held < frozen
    assert prob.reported == ("tau",)
