"""Standard errors, bounds and correlations of lmfit results (fitters/core/lmfit_stats.py)."""

import numpy as np
import lmfit

from imm_ident.fitters.core import lmfit_stats as ls


def _fit(x, y, lo=-np.inf):
    p = lmfit.Parameters()
    p.add("a", 1.0, min=lo)
    p.add("b", 0.0)
    return lmfit.minimize(lambda q: q["a"] * x + q["b"] - y, p)


def test_stderr_and_correlation_of_a_line():
    rng = np.random.default_rng(1)
    x = np.linspace(10.0, 11.0, 200)  # far from zero: slope and intercept correlated
    y = 2.0 * x + 1.0 + 0.01 * rng.standard_normal(x.size)
    r = _fit(x, y)
    e, note = ls.stderr_note(r.params["a"])
    assert note is None and 0 < e < 0.01
    assert ls.stderr(r.params["a"], inflate=4.0) == 2.0 * e
    corr = ls.correlations(r)
    assert list(corr) == [("a", "b")] and corr[("a", "b")] < -0.99
    assert ls.correlation_warnings(corr) and not ls.correlation_warnings({("a", "b"): 0.5})


def test_at_bound_and_its_side():
    x = np.linspace(0.0, 1.0, 50)
    r = _fit(x, -1.0 * x, lo=0.0)  # the slope wants -1, the bound holds it at 0
    assert ls.at_bound(r.params["a"]) and ls.bound_side(r.params["a"]) == 1
    assert ls.stderr_note(r.params["a"]) == (None, "at a bound of the fit")
    assert not ls.at_bound(r.params["b"])
    r.params["b"].vary = False
    assert ls.stderr_note(r.params["b"]) == (None, "held fixed")
