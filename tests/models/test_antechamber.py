"""The melt antechamber's compliance, eq. (21) (imm_ident/models/antechamber.py)."""

import numpy as np

from imm_ident.models.antechamber import melt_compliance, melt_pressure_derivative


def test_compliance_is_the_rate_of_eq_21():
    p = np.array([1e5, 3e7, 1.2e8])
    x, v, beta = 0.03, -0.02, np.array([1.5e9, 1.8e9, 2.2e9])
    rate = melt_pressure_derivative(p, x, v, 0.0, beta, 0.01, 1e-12, 1.5e-3)
    assert np.allclose(rate * melt_compliance(x, p, beta, 0.01, 1e-12), -v)
