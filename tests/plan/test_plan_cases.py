"""Issue 16's cases: the plan on the bundled machines, its steps run in silico and fitted.

Slow (minutes): each makes a plan (the sensitivities of every candidate) and fits logs.
"""

from __future__ import annotations

import copy
from pathlib import Path

import pytest

from imm_ident.commands.simulate import run_simulation
from imm_ident.fitters.base import get_fitter
from imm_ident.logs import read_log, read_logs, write_log
from imm_ident.plan import make_plan
from imm_ident.profile import read_profile

pytestmark = pytest.mark.slow

ROOT = Path(__file__).parents[2]
SERVO = ROOT / "datasets" / "demo-servo-01"
TOLERANCE = {"r_fz": 0.15, "t_fz1": 0.10, "t_fz2": 0.10}  # recipes/demo-servo-01.yaml (issue 8)


def test_packing_case_plans_packing_tests_that_meet_the_tolerances_and_the_prediction(tmp_path):
    """Mold A with its slow and fast injections only: the plan puts packing tests first;
    fitted from them (simulated on the true machine through the sensor layer), r_fz,
    t_fz1, t_fz2 come within issue 8's tolerances at standard errors within a factor 2
    of the predicted ones."""
    have = read_logs([SERVO / "injection_A_slow.mcap", SERVO / "injection_A_fast.mcap"])
    plan = make_plan(read_profile(ROOT / "recipes" / "demo-servo-01.start.yaml"), have=have, budget_s=15 * 60.0)
    keys = [p.key for p in plan.parameters]
    injections = [e for e in plan.experiments if e.candidate.experiment == "injection"]
    assert injections and "_pack_" in injections[0].candidate.name  # the first injection is a packing test
    assert all(f"molds.A.{k}" in injections[0].informs for k in TOLERANCE)
    truth = read_profile(SERVO / "truth.yaml")
    base = copy.deepcopy(read_profile(ROOT / "benchmarks" / "baseline" / "demo-servo-01.yaml"))
    base.pop("molds")
    logs = list(have)
    for e in injections:
        log = run_simulation(SERVO / "truth.yaml", "injection", mold="A", polymer=e.candidate.polymer, seed=11 + e.step,
                             options=e.candidate.options)
        write_log(tmp_path / f"step{e.step}.mcap", log)
        logs.append(read_log(tmp_path / f"step{e.step}.mcap"))
    fit = get_fitter("filling", "servo_pump", mold="A").fit(logs, base)
    for k, tol in TOLERANCE.items():
        j = keys.index(f"molds.A.{k}")
        true = truth["molds"]["A"][k]["value"]
        est = fit.params[k]
        assert abs(est.value - true) <= tol * true, (k, est.value, true)
        assert plan.stderr_after[j] < 0.5 * plan.stderr_before[j]  # the packing tests are what informs them
        assert 0.5 <= est.stderr / plan.stderr_after[j] <= 2.0, (k, est.stderr, plan.stderr_after[j])


def test_servo_plan_from_the_start_profile_alone_covers_every_section_it_can(tmp_path):
    """No logs and no molds: dry runs and melt cushions inform friction, pump, oil and the
    polymer; the note says that no injection could be planned."""
    plan = make_plan(read_profile(ROOT / "recipes" / "demo-servo-01.start.yaml"), budget_s=20 * 60.0)
    informed = {k for e in plan.experiments for k in e.informs}
    sections = {k.split(".")[0] if not k.startswith("polymers") else ".".join(k.split(".")[:2]) for k in informed}
    assert {"friction", "pump", "oil", "polymers.PP"} <= sections
    kinds = {e.candidate.experiment for e in plan.experiments}
    assert kinds == {"dry_run", "melt_cushion"}
    assert any("no mold" in n for n in plan.notes)
    assert plan.duration_s <= 20 * 60.0


def test_valve_plan_from_the_start_profile_alone_covers_every_section():
    plan = make_plan(read_profile(ROOT / "recipes" / "demo-valve-01.start.yaml"), budget_s=30 * 60.0)
    informed = {k for e in plan.experiments for k in e.informs}
    assert {k.split(".")[0] for k in informed} == {"flow_valve", "relief_valve", "friction"}
    assert {e.candidate.experiment for e in plan.experiments} == {"flow_valve_sweep", "relief_valve_steps"}
    for key in ("flow_valve.dead_zone_voltage", "flow_valve.saturation_voltage", "relief_valve.delay", "friction.coulomb_force"):
        assert key in informed
