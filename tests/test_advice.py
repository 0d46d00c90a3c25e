"""What to do next (imm_ident/advice.py): the registry's lines with the fit's and the machine's settings."""

from __future__ import annotations

import pytest

from imm_ident import registry
from imm_ident.advice import context, next_experiments
from imm_ident.fitters.base import Estimate, FitResult


def _filling(fill_end: float = 0.0232) -> FitResult:
    return FitResult("filling", ("molds", "A"), {"fill_end": Estimate(fill_end, "m", 1e-6), "r_fz": Estimate(8e7, "Pa s^n m^-n", 1e7)},
                     extra={"polymer": "PP"})


def _servo(p_voln: float | None = 200e5 + 101325.0) -> dict:
    prof = {"machine": {"id": "m", "drive": "servo_pump"},
            "constants": {"cylinder_area": {"value": 6.0e-3, "unit": "m^2"}, "screw_diameter": {"value": 0.040, "unit": "m"},
                          "ambient_pressure": {"value": 101325.0, "unit": "Pa"}}}
    if p_voln is not None:
        prof["pump"] = {"p_voln": {"value": p_voln, "unit": "Pa"}}
    return prof


def test_packing_advice_takes_the_pressure_from_the_pump_and_the_fill_end_from_the_fit():
    lines = next_experiments(_filling(), _servo())
    text = lines["r_fz"]
    # 90 % of 200 bar gauge; melt: 180 bar * 2 * 6e-3 / (pi 0.04^2 / 4) = 1719 bar
    assert "packing test of mold A" in text and "180 bar hydraulic" in text and "about 1719 bar melt" in text
    assert "fill end (23.2 mm)" in text
    assert "fill_end" in lines and "t_fz1" in lines  # also those the fit left out


def test_a_machine_without_a_known_top_pressure_is_said_in_words():
    text = next_experiments(_filling(), _servo(None))["r_fz"]
    assert "packing at about 90 % of the machine's top hydraulic pressure from the fill end (23.2 mm)" in text


def test_the_valve_machine_takes_its_top_pressure_from_the_relief_valve():
    prof = {"machine": {"id": "v", "drive": "valve"}, "constants": {"relief_pressure_max": {"value": 140e5, "unit": "Pa"}}}
    assert context(_filling(), prof)["p_top"] == "140 bar hydraulic"


@pytest.mark.parametrize("entry", registry.FITTERS, ids=lambda f: f"{f.name}-{f.drives[0]}")
def test_every_advice_names_a_parameter_its_fitter_writes_and_an_experiment(entry):
    written = {w.rsplit(".", 1)[-1] for w in entry.writes}
    for name, text in entry.advice:
        assert name in written, (entry.name, name)
        assert any(kind in text for kind in ("dry_run", "melt_cushion", "injection", "flow_valve_sweep", "relief_valve_steps",
                                              "packing test")), text


def test_a_dotted_key_gets_the_line_of_the_fitter_that_writes_it():
    from imm_ident.advice import for_key

    prof = _servo()
    prof["molds"] = {"B": {"fill_end": {"value": 0.0261, "unit": "m"}}}
    text = for_key("molds.B.t_fz2", prof)
    assert text.startswith("a packing test of mold B") and "180 bar hydraulic" in text and "fill end (26.1 mm)" in text
    assert for_key("friction.d_c", prof).startswith("a dry_run")
    assert for_key("flow_valve.delay", prof) is None  # a valve machine's key on a servo machine
    assert for_key("flow_valve.delay").startswith("a flow_valve_sweep")
    assert for_key("constants.cylinder_area", prof) is None  # given, not fitted


def test_assess_takes_the_registry_advice_for_dotted_keys():
    import numpy as np

    from imm_ident.identifiability import assess

    # two nearly equal columns, the errors those of their covariance: neither determined,
    # each with the line of its key
    J = np.array([[1.0, 1.0], [1.0, 1.001], [0.5, 0.5]]) * np.array([1e-6, 2e3])
    se = np.sqrt(np.diag(np.linalg.inv(J.T @ J)))
    acc = assess(["molds.A.r_fz", "molds.A.t_fz1"], [1e8, 0.05], J, se)
    assert all(a.status != "determined" for a in acc.values())
    assert acc["molds.A.t_fz1"].next_experiment.startswith("a packing test of mold A")
