"""Greedy D- and A-optimal choice within a budget (imm_ident/plan/design.py)."""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.plan import design


def test_stderr_and_criterion_of_a_diagonal_information():
    F = np.diag([4.0, 25.0])
    value, se = design.evaluate(F, "d")
    assert se == pytest.approx([0.5, 0.2])
    assert value == pytest.approx(np.log(100.0))
    assert design.evaluate(F, "a")[0] == pytest.approx(-(0.25 + 0.04))


def test_greedy_takes_what_informs_the_weak_parameter_first():
    F0 = np.diag([100.0, 1.0])  # the second parameter is weak
    infos = [np.diag([100.0, 0.0]), np.diag([0.0, 50.0]), np.zeros((2, 2))]
    steps = design.greedy(F0, infos, [60.0, 60.0, 10.0], budget_s=600.0, kind="d")
    chosen = [s.index for s in steps]
    assert chosen[0] == 1
    assert 2 not in chosen  # no information: never chosen, however cheap
    assert steps[0].stderr_after[1] == pytest.approx(1 / np.sqrt(51.0))


def test_greedy_keeps_to_the_budget_and_weighs_the_time():
    F0 = np.eye(2)
    infos = [np.diag([10.0, 10.0]), np.diag([9.0, 9.0])]
    # the second is nearly as good at a third of the time: it comes first, and the budget
    # leaves no room for the first after it
    steps = design.greedy(F0, infos, [300.0, 100.0], budget_s=350.0, kind="a")
    assert [s.index for s in steps] == [1]


def test_greedy_stops_when_no_standard_error_falls_by_the_minimum_gain():
    F0 = np.diag([1.0e6, 1.0e6])
    infos = [np.diag([1.0, 1.0])]  # a millionth more information
    assert design.greedy(F0, infos, [10.0], budget_s=1000.0, kind="d") == []
