"""Candidates within the machine's limits; the operating point from a profile (imm_ident/plan)."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest

from imm_ident.errors import BadInput
from imm_ident.plan import candidates
from imm_ident.plan.operating import operating_point
from imm_ident.profile import read_profile

ROOT = Path(__file__).parents[2]
BAR = 1.0e5


@pytest.fixture(scope="module")
def start_with_molds():
    """The bundled start profile with the true molds' geometry (no log needed)."""
    prof = copy.deepcopy(read_profile(ROOT / "recipes" / "demo-servo-01.start.yaml"))
    truth = read_profile(ROOT / "datasets" / "demo-servo-01" / "truth.yaml")
    prof["molds"] = {m: {k: copy.deepcopy(v) for k, v in truth["molds"][m].items() if k in ("polymer", "fill_start", "fill_end", "r_no_x")}
                     for m in ("A", "B")}
    return prof


def test_operating_point_names_every_nominal_it_assumed(start_with_molds):
    op = operating_point(start_with_molds)
    assert "friction.d_c" in op.assumed and "pump.dead_time" in op.assumed and "molds.A.r_fz" in op.assumed
    assert "molds.A.fill_start" not in op.assumed  # the profile has it
    keys = [p.key for p in op.parameters]
    assert "oil.supply_line.beta2" not in keys  # held at its value (prior 0 in nominal.yaml)
    assert {"molds.A.r_fz", "molds.B.t_fz2", "polymers.PP.flow_index", "pump.eta_hm.y[0]"} <= set(keys)
    given = next(p for p in op.parameters if p.key == "molds.A.r_no_x.y[0]")
    assert not given.assumed


@pytest.mark.parametrize("limits", [{}, {"pressure_max": 120 * BAR, "speed_max": 0.08, "stroke": 0.12, "torque_max": 120.0}])
def test_servo_candidates_stay_within_the_limits(start_with_molds, limits):
    op = operating_point(start_with_molds, limits=limits)
    cands = candidates.servo_candidates(op)
    kinds = {c.experiment for c in cands}
    assert kinds == {"dry_run", "melt_cushion", "injection"}
    lim = op.limits
    for c in cands:
        o = c.options
        for p in o.get("packing_pressures", ()):
            assert p <= lim["pressure_max"] + 1e-6
        assert o.get("peak_pressure", 0.0) <= lim["pressure_max"] + 1e-6
        for u in o.get("speed_profile", ()) + ((o["speed"],) if "speed" in o else ()):
            assert u <= lim["speed_max"] + 1e-9
        assert o.get("x_start", 0.0) <= lim["stroke"] + 1e-9
        assert o["torque_max"] == lim["torque_max"] and o["pressure_limit"] == lim["pressure_max"]
        assert c.duration_s > c.run_s > 0
    assert {c.mold for c in cands if c.experiment == "injection"} == ({"A", "B"} if not limits else {"A", "B"} & {
        m for m in "AB" if start_with_molds["molds"][m]["fill_start"]["value"] + 0.005 <= limits["stroke"]})


def test_limits_that_leave_no_experiment_are_refused():
    with pytest.raises(BadInput, match="limits.yaml: limit pressure_max = 0 leaves no feasible experiment"):
        candidates.check_limits({"pressure_max": 0.0}, "servo_pump", "limits.yaml")
