"""The fitters' multistart (imm_ident/fitters/core/multistart.py)."""

import math

import lmfit
import numpy as np

from imm_ident.fitters.core.multistart import best_of


def test_the_start_in_the_global_basin_wins():
    # y = sin(w t): a fit of w from near 1 finds the local minimum there, from near 3 the true 3
    t = np.linspace(0.0, 6.0, 400)
    y = np.sin(3.0 * t)

    def run(w0):
        p = lmfit.Parameters()
        p.add("w", value=w0, min=0.1, max=10.0)
        return lmfit.minimize(lambda q: np.sin(q["w"].value * t) - y, p)

    local = run(1.0)
    assert abs(local.params["w"].value - 3.0) > 0.1  # the single start misses
    best, cost = best_of((1.0, 2.9, 5.0), run)
    assert abs(best.params["w"].value - 3.0) < 1e-6 and cost == best.chisqr


def test_costs_that_are_no_number_never_win_and_ties_keep_the_first():
    costs = {"a": math.nan, "b": 2.0, "c": 1.0, "d": 1.0}
    best, c = best_of("abcd", lambda s: s, cost=costs.get)
    assert (best, c) == ("c", 1.0)
    assert best_of(["a"], lambda s: s, cost=costs.get) == (None, math.inf)
