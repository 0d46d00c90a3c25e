"""The output error of a refinement: noise levels, compared samples, bad points, the
Jacobian over parameter columns, a round trip on a bundled valve sweep."""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.errors import SimulationError
from imm_ident.refine.parameters import build
from imm_ident.refine.problem import BAD, Problem, make_case, noise_level


def test_noise_level_of_white_noise_on_a_smooth_signal():
    rng = np.random.default_rng(3)
    t = np.linspace(0.0, 5.0, 5000)
    y = 100.0 * np.sin(2 * np.pi * 0.4 * t) + rng.normal(0.0, 0.3, t.size)
    assert noise_level(y) == pytest.approx(0.3, rel=0.1)


def test_noise_level_of_a_quantized_channel_is_its_resolution_over_sqrt12():
    t = np.linspace(0.0, 1.0, 2000)
    y = np.round(2e-4 * t / 1e-6) * 1e-6  # a slow ramp read by a 1 um encoder: no visible noise
    assert noise_level(y) == pytest.approx(1e-6 / np.sqrt(12.0), rel=1e-6)


@pytest.fixture(scope="module")
def sweep(valve_data):
    from imm_ident.logs import read_log

    return read_log(valve_data / "flow_valve_sweep_1.mcap")


def test_the_case_compares_the_moving_channels_on_thinned_samples(valve_truth, sweep):
    case = make_case(valve_truth, sweep, "sweep")
    names = [c.name for c in case.channels]
    assert set(names) <= {"screw_position", "screw_velocity", "line_pressure", "cylinder_pressure"}
    assert "screw_position" in names and "line_pressure" in names
    for c in case.channels:
        assert np.all(np.diff(c.t) >= 0.002 * 0.999) and c.sigma > 0
        assert c.offset == c.name.endswith("_pressure")
    assert case.n_pieces > 1  # a sweep is replayed stroke by stroke


def test_a_failed_replay_is_a_bad_point_not_a_crash(valve_truth, sweep, monkeypatch):
    import imm_ident.replay as replay

    problem = Problem(valve_truth, build(valve_truth, "valve", ["oil.bulk_modulus"], [sweep]), [make_case(valve_truth, sweep, "sweep")])

    def fail(*args, **kwargs):
        raise SimulationError("valve simulation gave a non-finite line_pressure at t = 1 s")

    monkeypatch.setattr(replay, "replay_log", fail)
    r = problem.residuals(problem.x0())
    assert r.size == problem.n_rows and np.all(r == BAD)
    assert "non-finite line_pressure" in problem.failures[0]


def test_residuals_project_out_the_zero_errors_and_the_jacobian_goes_column_by_column(valve_truth, sweep):
    case = make_case(valve_truth, sweep, "sweep")
    params = build(valve_truth, "valve", ["flow_valve.orifice_coefficient"], [sweep])
    problem = Problem(valve_truth, params, [case], nuisance=False)
    x = problem.x0()
    r = problem.residuals(x)
    for ch, (rows, projected) in zip(case.channels, case.blocks):
        if projected:
            assert abs(r[rows].mean()) < 1e-9
    n = problem.n_replays
    jac = problem.jacobian(x)
    assert problem.n_replays == n + 1  # one column, one log: one replay
    assert jac.shape == (problem.n_rows, 1) and np.linalg.norm(jac) > 0


def test_round_trip_an_orifice_coefficient_off_by_8_percent_comes_back(valve_truth, sweep):
    from imm_ident.refine.estimate import refine

    true = valve_truth["flow_valve"]["orifice_coefficient"]["value"]
    start = dict(valve_truth, flow_valve=dict(valve_truth["flow_valve"]))
    start["flow_valve"]["orifice_coefficient"] = dict(valve_truth["flow_valve"]["orifice_coefficient"], value=1.08 * true)
    case = make_case(start, sweep, "sweep")
    problem = Problem(start, build(start, "valve", ["flow_valve.orifice_coefficient"], [case.log]), [case], nuisance=False)
    res = refine(problem, select=False)
    (got,) = res.refined
    assert res.cost_after < res.cost_before
    assert abs(got.value - true) < 0.01 * true, (got.value, true)
    assert got.stderr is not None and got.stderr > 0
