"""Recipes: paths relative to the recipe, globs, dependency order, and bad recipes."""

from __future__ import annotations

import textwrap

import pytest

from imm_ident.errors import RecipeError
from imm_ident.recipe import load_recipe


@pytest.fixture
def tree(tmp_path):
    (tmp_path / "logs").mkdir()
    for n in ("dry_run_1.mcap", "dry_run_2.mcap", "cushion.mcap", "inj_A_slow.mcap", "inj_A_fast.mcap"):
        (tmp_path / "logs" / n).write_bytes(b"")
    (tmp_path / "constants.yaml").write_text("schema: imm-ident/profile/1\n")
    return tmp_path


def write(tree, text):
    p = tree / "r.yaml"
    p.write_text(textwrap.dedent(text))
    return p


GOOD = """\
    machine: {id: m1, drive: servo_pump}
    constants: constants.yaml
    fit:
      filling: [logs/inj_A_slow.mcap]
      flow-index: [logs/inj_A_*.mcap]
      bulk-modulus: [logs/cushion.mcap]
      friction: [logs/dry_run_*.mcap]
      pump: [logs/dry_run_*.mcap, logs/cushion.mcap]
    validate:
      logs: [logs/inj_A_fast.mcap]
      min_fit_percent: {cylinder_pressure: 90, screw_position: 95}
    truth:
      profile: constants.yaml
      tolerances: {friction.d_c: 3%, pump.dead_time: 0.001}
    output: out/m1.yaml
"""


def test_good_recipe_resolves_paths_and_globs(tree):
    r = load_recipe(write(tree, GOOD))
    assert r.name == "m1"
    assert [p.name for p in r.fits["friction"]] == ["dry_run_1.mcap", "dry_run_2.mcap"]
    assert [p.name for p in r.fits["flow-index"]] == ["inj_A_fast.mcap", "inj_A_slow.mcap"]
    assert r.min_fit_percent == {"cylinder_pressure": 90.0, "screw_position": 95.0}
    assert r.output == tree / "out" / "m1.yaml"
    tol = {t.key: t for t in r.tolerances}
    assert tol["friction.d_c"].relative and tol["friction.d_c"].bound == pytest.approx(0.03)
    assert not tol["pump.dead_time"].relative and tol["pump.dead_time"].bound == pytest.approx(0.001)


def test_fit_order_respects_dependencies(tree):
    order = load_recipe(write(tree, GOOD)).fit_order()
    pos = {s: i for i, s in enumerate(order)}
    assert pos["friction"] < pos["pump"] < pos["bulk-modulus"] < pos["filling"]
    assert pos["flow-index"] < pos["filling"]
    assert set(order) == {"filling", "flow-index", "bulk-modulus", "friction", "pump"}


@pytest.mark.parametrize(
    "bad, message, line",
    [
        (GOOD.replace("friction: [logs/dry", "frictionn: [logs/dry"), "unknown fitter 'frictionn'", 7),
        (GOOD.replace("logs/cushion.mcap]\n      friction", "logs/nothere.mcap]\n      friction"), "no such file 'logs/nothere.mcap'", 6),
        (GOOD.replace("[logs/dry_run_*.mcap]\n      pump", "[logs/wet_run_*.mcap]\n      pump"), "glob 'logs/wet_run_*.mcap' matches no file", 7),
        (GOOD + "    colour: blue\n", "unknown key 'colour'", 16),
        (GOOD.replace("min_fit_percent", "min_fit"), "unknown key 'validate.min_fit'", 11),
        (GOOD.replace("3%", "three percent"), "tolerance 'friction.d_c'", 14),
    ],
)
def test_bad_recipes_name_the_line(tree, bad, message, line):
    with pytest.raises(RecipeError) as exc:
        load_recipe(write(tree, bad))
    assert message in str(exc.value)
    assert f"r.yaml:{line}:" in str(exc.value)


def test_bad_recipe_through_the_cli_is_exit_2_one_line(run_cli, tree):
    p = write(tree, GOOD.replace("friction: [logs/dry", "frictionn: [logs/dry"))
    r = run_cli("calibrate", str(p))
    assert r.returncode == 2
    assert "unknown fitter 'frictionn'" in r.stderr
    assert "Traceback" not in r.stderr


def test_missing_recipe_file_is_exit_2(run_cli, tmp_path):
    r = run_cli("calibrate", str(tmp_path / "none.yaml"))
    assert r.returncode == 2
    assert "no such recipe file" in r.stderr


def test_a_rerun_keeps_its_place_after_what_it_follows(tree):
    r = load_recipe(write(tree, """\
        machine: {id: m1, drive: servo_pump}
        constants: constants.yaml
        fit:
          filling: [logs/inj_A_slow.mcap]
          friction: [logs/dry_run_*.mcap]
          pump: [logs/dry_run_*.mcap]
          bulk-modulus@oil: [logs/dry_run_*.mcap]
          pump@refit: [logs/dry_run_*.mcap]
    """))
    order = r.fit_order()
    assert order.index("friction") < order.index("pump") < order.index("bulk-modulus@oil") < order.index("pump@refit")
    assert order.index("pump@refit") < order.index("filling")  # filling waits for every pump run


def test_a_key_waits_for_the_runs_listed_before_it(tree):
    """`needs` is the one rule: the order follows it, and so does the skip after a failure
    (a filling listed before bulk-modulus@oil neither waits for it nor is skipped by it)."""
    r = load_recipe(write(tree, """\
        machine: {id: m1, drive: servo_pump}
        constants: constants.yaml
        fit:
          friction: [logs/dry_run_*.mcap]
          bulk-modulus: [logs/dry_run_*.mcap]
          filling: [logs/inj_A_slow.mcap]
          bulk-modulus@oil: [logs/dry_run_*.mcap]
          pump: [logs/dry_run_*.mcap]
    """))
    assert "bulk-modulus@oil" not in r.needs("filling") and "bulk-modulus" in r.needs("filling")
    order = r.fit_order()
    for k in r.fits:
        assert all(order.index(d) < order.index(k) for d in r.needs(k))
    assert order.index("filling") < order.index("bulk-modulus@oil")


def test_known_failures_must_name_a_tolerance(tree):
    bad = GOOD.replace("      tolerances: {friction.d_c: 3%, pump.dead_time: 0.001}",
                       "      tolerances: {friction.d_c: 3%, pump.dead_time: 0.001}\n      known: {friction.d_q: not excited}")
    with pytest.raises(RecipeError) as exc:
        load_recipe(write(tree, bad))
    assert "truth.known 'friction.d_q' is not one of the tolerances" in str(exc.value)
    good = GOOD.replace("      tolerances: {friction.d_c: 3%, pump.dead_time: 0.001}",
                        "      tolerances: {friction.d_c: 3%, pump.dead_time: 0.001}\n      known: {friction.d_c: seal wear}")
    assert load_recipe(write(tree, good)).known == {"friction.d_c": "seal wear"}


def test_outcome_of_a_worker_process_pickles(tmp_path):
    """--jobs N sends each machine's outcome back from its process."""
    import pickle

    from imm_ident.calibration import FitOutcome, MachineOutcome, without_plot_data
    from imm_ident.fitters.base import Estimate, FitResult

    def local_model(x):  # what fitters keep for their plots: not picklable
        return x

    o = MachineOutcome("m", tmp_path / "r.yaml", tmp_path / "p.yaml")
    res = FitResult("pump", ("pump",), {"inertia": Estimate(0.02, "kg m^2", 1e-4)}, plot_data={"model": local_model})
    o.fits = [FitOutcome("pump", [], True, 0.1, res)]
    with pytest.raises(Exception):
        pickle.dumps(o)  # the plot data holds a local function
    assert pickle.loads(pickle.dumps(without_plot_data(o))).fits[0].result.params["inertia"].value == 0.02


def test_a_failed_calibration_says_why_in_its_summary(tmp_path):
    """fmt_outcome names each failed fit, truth check and validated channel (at most eight
    lines, then how many more), and nothing for a machine that passed."""
    from types import SimpleNamespace

    from imm_ident.calibration import FitOutcome, MachineOutcome, TruthCheck, ValidationOutcome, fmt_outcome

    def channel(name, fit, threshold):
        return SimpleNamespace(channel=name, passed=fit >= threshold, threshold=threshold, overall=SimpleNamespace(fit_percent=fit))

    o = MachineOutcome("m1", tmp_path / "r.yaml", tmp_path / "m1.yaml")
    o.fits = [FitOutcome("pump", [], True, 1.0), FitOutcome("filling", [], False, 1.0, error="fill end not found")]
    o.truth_checks = [TruthCheck("friction.d_c", 260.0, 250.0, "5 %", True, "+4.00 %"),
                      TruthCheck("pump.eta_voln", 0.8, 0.9, "2 %", False, "-11.11 %"),
                      TruthCheck("friction.d_v", None, None, "5 %", False, "missing in fit"),
                      TruthCheck("friction.v_t0", 0.5, 1.0, "5 %", False, "-50.00 %", known="not excited")]
    o.validations = [ValidationOutcome(tmp_path / "inj.csv", [channel("melt_pressure", 61.0, 80.0), channel("screw_position", 99.0, 90.0)])]
    text = fmt_outcome(o)
    assert text.startswith("m1: FAIL")
    assert "fit filling failed: fill end not found" in text
    assert "pump.eta_voln: 0.8 against the true 0.9 (-11.11 %; tolerance 2 %)" in text
    assert "friction.d_v: missing in fit" in text
    assert "v_t0" not in text and "d_c" not in text and "screw_position" not in text  # passed or known to miss
    assert "validate inj.csv: melt_pressure fit 61.0 % below 80.0 %" in text
    o.truth_checks += [TruthCheck(f"k{i}", 1.0, 2.0, "1 %", False, "-50 %") for i in range(10)]
    assert "... and 6 more (see the report)" in fmt_outcome(o)  # 1 fit, 12 checks and 1 channel failed
    ok = MachineOutcome("m2", tmp_path / "r.yaml", tmp_path / "m2.yaml", fits=[FitOutcome("pump", [], True, 1.0)])
    assert fmt_outcome(ok).count("\n") == 2


def test_the_summary_names_each_parameter_not_determined_and_what_would_inform_it(tmp_path):
    from imm_ident.calibration import FitOutcome, MachineOutcome, check_truth, fmt_outcome
    from imm_ident.fitters.base import Estimate, FitResult
    from imm_ident.identifiability import Identifiability
    from imm_ident.recipe import Tolerance

    acc = {"fill_end": Identifiability("determined", None, (0.0231, 0.0233), "covariance", None),
           "r_fz": Identifiability("weak", "collinearity index 72 with t_fz1, t_fz2", (6e7, 1.2e8), "profile likelihood",
                                   "a packing test of mold A")}
    res = FitResult("filling", ("molds", "A"), {"fill_end": Estimate(0.0232, "m", 1e-6), "r_fz": Estimate(8e7, "Pa s^n m^-n", 1e7)},
                    identifiability=acc)
    o = MachineOutcome("m1", tmp_path / "r.yaml", tmp_path / "m1.yaml", fits=[FitOutcome("filling", [], True, 1.0, result=res)])
    text = fmt_outcome(o)
    assert "filling molds.A.r_fz: weak (collinearity index 72 with t_fz1, t_fz2); next: a packing test of mold A" in text
    assert "fill_end" not in text
    # a truth check on a key left undetermined fails, whatever value the profile holds
    prof = {"molds": {"A": {"r_fz": {"value": 1e8, "unit": "Pa s^n m^-n"}}}}
    tol = Tolerance("molds.A.r_fz", 0.15, True)
    (c,) = check_truth(prof, prof, [tol], {"molds.A.r_fz": "not excited by these logs"})
    assert not c.passed and c.error_text == "undetermined by these logs (not excited by these logs); not checked"
    (c,) = check_truth(prof, prof, [tol])
    assert c.passed


def test_refine_takes_a_list_of_logs_or_all_the_fits_logs(tree):
    assert load_recipe(write(tree, GOOD)).refine == []
    listed = load_recipe(write(tree, GOOD.replace("    validate:\n", "    refine: [logs/inj_A_*.mcap, logs/cushion.mcap]\n    validate:\n")))
    assert [p.name for p in listed.refine] == ["inj_A_fast.mcap", "inj_A_slow.mcap", "cushion.mcap"]
    every = load_recipe(write(tree, GOOD.replace("    validate:\n", "    refine: all\n    validate:\n")))
    assert sorted(p.name for p in every.refine) == ["cushion.mcap", "dry_run_1.mcap", "dry_run_2.mcap", "inj_A_fast.mcap",
                                                     "inj_A_slow.mcap"]  # the fits' logs, each once; not the validation's
    assert len(every.refine) == len(set(every.refine))


@pytest.mark.parametrize("value, message", [("everything", "expected a list of logs or 'all'"),
                                            ("[logs/none.mcap]", "no such file 'logs/none.mcap'")])
def test_a_bad_refine_names_its_line(tree, value, message):
    path = write(tree, GOOD.replace("    validate:\n", f"    refine: {value}\n    validate:\n"))
    with pytest.raises(RecipeError) as exc:
        load_recipe(path)
    assert message in str(exc.value) and f"{path}:" in str(exc.value)
