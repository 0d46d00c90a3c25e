"""The identifiability account (imm_ident/identifiability.py) on small fits whose answers are known.

An exponential decay y = a exp(-t / tau) + c with white noise of known sigma: over several
time constants every parameter is determined and the profile likelihood's interval is the
covariance's; seen over a tenth of its time constant, a and tau trade against c and the
account calls them weak or undetermined; a parameter the model does not read is not
excited. The sums of two decays with equal time constants are collinear.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from imm_ident.fitters.base import Estimate, FitResult
from imm_ident.fitters.core.sensitivity import from_lmfit
from imm_ident.identifiability import (CHI2_95, Identifiability, ProfileTask, assess, collinearity, profile_interval,
                                       profile_intervals, withhold)

SIGMA = 0.01


def _decay_fit(t_end: float, *, seed: int = 3, extra: bool = False, tau_min: float = 1e-3):
    import lmfit

    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, t_end, 400)
    y = 2.0 * np.exp(-t / 0.5) + 0.3 + rng.normal(0.0, SIGMA, t.size)

    def resid(p):
        v = p.valuesdict()
        return (y - (v["a"] * np.exp(-t / v["tau"]) + v["c"])) / SIGMA

    pars = lmfit.Parameters()
    pars.add("a", value=1.5, min=0.0, max=10.0)
    pars.add("tau", value=0.3, min=tau_min, max=5.0)
    pars.add("c", value=0.0, min=-5.0, max=5.0)
    if extra:
        pars.add("unused", value=1.0, min=0.0, max=2.0)  # the model does not read it
    fit = lmfit.minimize(resid, pars, method="least_squares")
    return fit, resid


def _assess(fit, resid, **kw):
    prob = from_lmfit(fit, resid, minimize={"method": "least_squares"})
    return prob, assess(prob.names, prob.values, prob.jacobian, prob.stderr, prob.lower, prob.upper, profile=prob.profile,
                        cost=prob.cost, residuals=prob.residuals, workers=1, **kw)


def test_collinearity_index_of_orthogonal_equal_and_nearly_equal_columns():
    j = np.array([[1.0, 0.0, 1.0], [0.0, 1.0, 1.0 + 1e-3]])
    assert collinearity(j, (0, 1)) == pytest.approx(1.0)
    # two columns at angle phi: lambda_min = 1 - cos(phi), gamma = 1 / sqrt(1 - cos phi)
    a, b = np.array([1.0, 0.0]), np.array([math.cos(0.1), math.sin(0.1)])
    assert collinearity(np.column_stack([a, b]), (0, 1)) == pytest.approx(1.0 / math.sqrt(1.0 - math.cos(0.1)), rel=1e-9)
    assert collinearity(np.column_stack([a, a]), (0, 1)) == math.inf
    assert collinearity(np.column_stack([a, np.zeros(2)]), (0, 1)) == math.inf


def test_well_excited_decay_is_determined_with_the_covariance_interval():
    fit, resid = _decay_fit(3.0)
    prob, acc = _assess(fit, resid)
    assert set(acc) == {"a", "tau", "c"}
    for name, truth in (("a", 2.0), ("tau", 0.5), ("c", 0.3)):
        a = acc[name]
        assert a.status == "determined", (name, a)
        assert a.interval_method == "covariance"
        lo, hi = a.interval
        assert lo < truth < hi
        assert a.next_experiment is None


def test_profile_interval_of_a_quadratic_cost_is_the_covariance_interval():
    fit, resid = _decay_fit(3.0)
    prob = from_lmfit(fit, resid, minimize={"method": "least_squares"})
    se = prob.stderr[prob.names.index("tau")]
    lvl = CHI2_95 * se**2 / np.linalg.inv(prob.jacobian.T @ prob.jacobian)[1, 1]
    pr = profile_interval(ProfileTask("tau", prob.values[1], se, lvl, prob.lower[1], prob.upper[1]), prob.profile, prob.cost)
    lo, hi = pr.interval
    assert lo == pytest.approx(prob.values[1] - 1.96 * se, rel=0.02)
    assert hi == pytest.approx(prob.values[1] + 1.96 * se, rel=0.02)
    assert pr.bound_hits == ()
    # the ends lie on the 95 % level of the profile, to the tolerance of the search
    for end in pr.interval:
        rise = prob.profile("tau", end) - prob.cost
        assert math.sqrt(rise) == pytest.approx(math.sqrt(lvl), rel=0.06)


def test_a_tenth_of_the_time_constant_determines_nothing():
    # amplitude, time constant and level trade off: each 95 % interval holds zero
    fit, resid = _decay_fit(0.05)
    _, acc = _assess(fit, resid, hints={"tau": "log for 2 s"})
    for n in ("a", "tau", "c"):
        assert acc[n].status == "undetermined", (n, acc[n])
        assert "holds zero" in acc[n].reason
    assert acc["tau"].next_experiment == "log for 2 s"


def test_a_weak_set_is_profiled_and_its_collinear_members_are_weak_too():
    # over 0.6 time constants the level c is known to +/- 27 %; a and tau, collinear with
    # it, are then weak as well, each with its profile likelihood's interval
    fit, resid = _decay_fit(0.3)
    _, acc = _assess(fit, resid, hints={"tau": "log for 2 s"})
    assert acc["c"].status == "weak" and "interval" in acc["c"].reason
    for n in ("a", "tau"):
        assert acc[n].status == "weak", (n, acc[n])
        assert "collinearity index" in acc[n].reason and "c not determined" in acc[n].reason
        assert acc[n].interval_method == "profile likelihood"
    assert acc["tau"].next_experiment == "log for 2 s"
    assert acc["a"].next_experiment is None  # no hint given for it
    lo, hi = acc["tau"].interval
    assert lo < 0.5 < hi


def test_a_parameter_the_model_does_not_read_is_not_excited():
    fit, resid = _decay_fit(3.0, extra=True)
    _, acc = _assess(fit, resid)
    assert acc["unused"].status == "undetermined"
    assert acc["unused"].reason == "not excited by these logs"
    assert acc["tau"].status == "determined"


def test_two_equal_decays_are_collinear():
    import lmfit

    t = np.linspace(0.0, 2.0, 300)
    y = np.exp(-t / 0.4) + np.exp(-t / 0.41) + np.random.default_rng(1).normal(0.0, SIGMA, t.size)

    def resid(p):
        v = p.valuesdict()
        return (y - v["a1"] * np.exp(-t / v["t1"]) - v["a2"] * np.exp(-t / v["t2"])) / SIGMA

    pars = lmfit.Parameters()
    for n, v in (("a1", 1.2), ("t1", 0.3), ("a2", 0.8), ("t2", 0.6)):
        pars.add(n, value=v, min=1e-3, max=5.0)
    fit = lmfit.minimize(resid, pars, method="least_squares")
    _, acc = _assess(fit, resid)
    for n in ("a1", "t1", "a2", "t2"):
        assert acc[n].status in ("weak", "undetermined"), (n, acc[n])
        assert acc[n].collinearity_index > 15


def test_a_profile_that_runs_into_a_bound_says_so():
    # the fit's lower bound of tau (0.499) inside the 95 % interval the data give (0.489..0.520)
    fit, resid = _decay_fit(0.4, tau_min=0.499)
    prob, acc = _assess(fit, resid)
    a = acc["tau"]
    assert a.interval_method == "profile likelihood"
    assert a.bound_hits == ("lower",)
    assert a.status == "weak" and "lower bound" in a.reason
    assert a.interval[0] == pytest.approx(0.499)


def test_profiles_in_worker_processes_agree_with_the_serial_ones():
    fit, resid = _decay_fit(0.3)
    prob = from_lmfit(fit, resid, minimize={"method": "least_squares"})
    tasks = [ProfileTask(n, v, s, CHI2_95 * 1.0, lo, hi) for n, v, s, lo, hi in
             zip(prob.names, prob.values, prob.stderr, prob.lower, prob.upper)]
    serial = profile_intervals(tasks, prob.profile, prob.cost, workers=1)
    forked = profile_intervals(tasks, prob.profile, prob.cost, workers=2)
    for n in prob.names:
        assert forked[n].interval == pytest.approx(serial[n].interval, rel=1e-6)


def test_withhold_keeps_the_previous_value_or_writes_nothing():
    und = Identifiability("undetermined", "not excited by these logs", None, None, "a packing test")
    result = FitResult("filling", ("molds", "A"), {"r_fz": Estimate(3e8, "Pa s^n m^-n", 1e8), "t_fz1": Estimate(0.2, "s", 0.5),
                                                  "fill_end": Estimate(0.023, "m", 1e-6)},
                       identifiability={"r_fz": und, "t_fz1": und,
                                        "fill_end": Identifiability("determined", None, (0.0229, 0.0231), "covariance", None)})
    profile = {"molds": {"A": {"r_fz": {"value": 1e8, "unit": "Pa s^n m^-n", "source": "given"}}}}
    out = withhold(result, profile)
    values = out.section_values()
    assert values["r_fz"]["value"] == 1e8 and values["r_fz"]["stderr"] is None
    assert values["r_fz"]["note"].startswith("undetermined by these logs") and values["r_fz"]["source"] == "given"
    assert "t_fz1" not in values  # no previous value: nothing written
    assert values["fill_end"]["value"] == 0.023 and values["fill_end"]["stderr"] == 1e-6
    assert out.identifiability["t_fz1"].status == "undetermined"  # the account keeps it
    assert any("t_fz1" in w and "not written" in w for w in out.warnings)


# --------------------------------------------------------------------------------------
# the showing case of issue 15 on the bundled servo machine (datasets/demo-servo-01)
# --------------------------------------------------------------------------------------
BUNDLED = Path(__file__).resolve().parents[1] / "datasets" / "demo-servo-01"
PACKING = ("r_fz", "t_fz1", "t_fz2")


def _fit_filling_json(run_cli, tmp_path, names):
    import json
    import shutil

    prof = tmp_path / "profile.yaml"
    shutil.copy(BUNDLED / "truth.yaml", prof)
    r = run_cli("fit", "filling", *[BUNDLED / n for n in names], "-p", prof, "--json")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout), prof


@pytest.mark.slow
def test_bundled_filling_without_the_packing_tests_names_the_packing_test(run_cli, tmp_path):
    out, _ = _fit_filling_json(run_cli, tmp_path, ["injection_A_slow.mcap", "injection_A_fast.mcap"])
    acc = out["identifiability"]
    for k in PACKING:
        assert acc[k]["status"] in ("weak", "undetermined"), (k, acc[k])
        assert acc[k]["reason"]
        assert acc[k]["interval_method"] == "profile likelihood"
        nxt = acc[k]["next_experiment"]
        assert "packing test of mold A" in nxt and "bar hydraulic" in nxt and "fill end (23.2 mm)" in nxt
    assert acc["fill_start"]["status"] == acc["fill_end"]["status"] == "determined"


@pytest.mark.slow
def test_bundled_filling_with_the_packing_tests_determines_them(run_cli, tmp_path):
    from imm_ident.profile import read_profile

    out, prof = _fit_filling_json(run_cli, tmp_path, ["injection_A_slow.mcap", "injection_A_fast.mcap",
                                                      "injection_A_pack_slow.mcap", "injection_A_pack_fast.mcap"])
    acc = out["identifiability"]
    truth = read_profile(BUNDLED / "truth.yaml")["molds"]["A"]
    for k in PACKING:
        assert acc[k]["status"] == "determined", (k, acc[k])
        assert acc[k]["next_experiment"] is None
        lo, hi = acc[k]["interval"]
        assert lo < out["params"][k]["value"] < hi
        assert lo <= truth[k]["value"] * 1.1 and hi >= truth[k]["value"] * 0.9  # near the truth's tolerance
    written = read_profile(prof)["molds"]["A"]
    assert all(written[k]["stderr"] is not None and written[k]["source"] == "fit/filling" for k in PACKING)
