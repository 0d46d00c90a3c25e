"""The parameters of a refinement: which values, their bounds from the schema, the logs
each acts on, and the names `--params` takes."""

from __future__ import annotations

import math
from types import SimpleNamespace

import pytest

from imm_ident.errors import BadInput
from imm_ident.refine.parameters import acts_on, build, candidates, expand, with_values


def _fitted(profile: dict, *keys: str) -> dict:
    """`profile` with the values at these key paths marked fitted."""
    for key in keys:
        node = profile
        for k in key.split("."):
            node = node[k]
        node["source"] = "fit/test"
        if "value" in node:
            node["stderr"] = 0.01 * abs(node["value"])
    return profile


def test_candidates_are_the_fitted_values_and_every_knot_of_a_fitted_curve(servo_truth):
    prof = _fitted(servo_truth, "friction.d_c", "pump.eta_voln", "molds.A.r_no_x", "polymers.PP.bulk_modulus.beta0")
    names = candidates(prof, "servo_pump")
    n_knots = len(prof["molds"]["A"]["r_no_x"]["y"])
    assert names[:2] == ["friction.d_c", "pump.eta_voln"]
    assert "polymers.PP.bulk_modulus.beta0" in names
    assert [n for n in names if n.startswith("molds.A.r_no_x")] == [f"molds.A.r_no_x[{i}]" for i in range(n_knots)]
    assert "friction.d_v" not in names  # given, not fitted
    assert not any(n.startswith("constants.") for n in names)


def test_expand_takes_a_curve_for_its_knots_and_one_knot(servo_truth):
    n = len(servo_truth["molds"]["B"]["r_no_x"]["y"])
    assert expand(servo_truth, "servo_pump", ["molds.B.r_no_x"]) == [f"molds.B.r_no_x[{i}]" for i in range(n)]
    assert expand(servo_truth, "servo_pump", ["molds.B.r_no_x[2]", "friction.d_c"]) == ["molds.B.r_no_x[2]", "friction.d_c"]


@pytest.mark.parametrize("name, says", [
    ("friction.d_x", "unknown key 'friction.d_x'"),
    ("constants.moving_mass", "construction data"),
    ("molds.C.r_fz", "unknown key 'molds.C.r_fz'"),
    ("molds.A.r_no_x[99]", "knots"),
    ("friction.d_c[1]", "is a scalar"),
    ("machine.id", "not a section"),
])
def test_expand_names_a_bad_key(servo_truth, name, says):
    with pytest.raises(BadInput, match=r"--params: .*" ) as exc:
        expand(servo_truth, "servo_pump", [name])
    assert says in str(exc.value) and name.split("[")[0].split(".")[0] in str(exc.value)


def test_bounds_come_from_the_schema_ranges(servo_truth):
    logs = [SimpleNamespace(experiment="dry_run", mold=None, polymer=None)]
    eta, beta0, beta1, d_c = build(servo_truth, "servo_pump",
                                   ["pump.eta_voln", "oil.cylinder.beta0", "oil.cylinder.beta1", "friction.d_c"], logs)
    assert eta.upper == 1.0 and 0.0 < eta.lower < 1e-5  # efficiency (0, 1]
    assert 0.0 < beta0.lower < 1e-5 * beta0.start and math.isinf(beta0.upper)  # positive: open at zero
    assert math.isinf(beta1.lower) and math.isinf(beta1.upper)  # any
    assert d_c.lower == 0.0  # nonnegative: closed
    assert eta.scale == pytest.approx(servo_truth["pump"]["eta_voln"]["value"])


def test_a_mold_acts_on_its_injections_only_and_a_polymer_on_the_logs_with_melt():
    logs = [SimpleNamespace(experiment="dry_run", mold=None, polymer=None),
            SimpleNamespace(experiment="melt_cushion", mold=None, polymer="PP"),
            SimpleNamespace(experiment="injection", mold="A", polymer="PP"),
            SimpleNamespace(experiment="injection", mold="B", polymer="PP"),
            SimpleNamespace(experiment="injection", mold="B", polymer="PE")]
    assert acts_on("molds.B.r_fz", logs) == (3, 4)
    assert acts_on("polymers.PP.flow_index", logs) == (1, 2, 3)
    assert acts_on("friction.d_c", logs) == (0, 1, 2, 3, 4)


def test_with_values_sets_scalars_and_knots_on_a_copy(servo_truth):
    logs = [SimpleNamespace(experiment="injection", mold="A", polymer="PP")]
    params = build(servo_truth, "servo_pump", ["friction.d_c", "molds.A.r_no_x[1]"], logs)
    new = with_values(servo_truth, params, [123.0, 4.5e7])
    assert new["friction"]["d_c"]["value"] == 123.0 and new["molds"]["A"]["r_no_x"]["y"][1] == 4.5e7
    assert servo_truth["friction"]["d_c"]["value"] != 123.0 and servo_truth["molds"]["A"]["r_no_x"]["y"][1] != 4.5e7
