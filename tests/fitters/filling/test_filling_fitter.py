"""The filling fitter (imm_ident.fitters.filling): simulate -> fit -> recover (issue 8
tolerances).

Synthetic injections come from `tests/helpers/injection.py` (the paper's
(21), (23)-(25) with a prescribed velocity and packing pressure, seeded sensor noise);
the bundled injections of datasets/demo-servo-01, and the same programs simulated at
250 Hz with doubled noise and without the melt sensor (on which the flow index is
checked too), go through the fitter and the command.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

from imm_ident.errors import ProfileError
from imm_ident.fitters.filling import FillingFitter
from imm_ident.fitters.flow_index import FlowIndexFitter
from imm_ident.models.curves import evaluate_curve

from tests.helpers.injection import injection_log, truth_profile, with_profile_gaps
from tests.helpers.process_logs import DATASET, bundled, logs, needs_dataset


@functools.lru_cache(maxsize=None)
def filling_fit(mold: str, kind: str):
    return FillingFitter().fit(list(logs(mold, (0.04, 0.12), kind)), truth_profile())


def curve_errors(result, mold: str):
    """Relative error of r_no,x over the filling stroke, the last 2 % before the fill end left out."""
    m = truth_profile()["molds"][mold]
    x_f0, x_fe = m["fill_start"]["value"], m["fill_end"]["value"]
    xg = np.linspace(x_fe + 0.02 * (x_f0 - x_fe), x_f0, 400)
    c = result.curves["r_no_x"]
    fitted = evaluate_curve({"x": c.x, "y": c.y, "interpolation": c.interpolation}, xg)
    rel = np.abs(fitted / evaluate_curve(m["r_no_x"], xg) - 1.0)
    return float(np.median(rel)), float(rel.max())


def test_filling_without_melt_sensor_needs_friction():
    prof = with_profile_gaps(truth_profile(), "friction")
    with pytest.raises(ProfileError, match=r"friction\.d_v.*imm-ident fit friction"):
        FillingFitter().fit(list(logs("A", (0.04, 0.12), "nosensor")), prof)


def test_filling_needs_flow_index():
    prof = with_profile_gaps(truth_profile(), "polymers.PP.flow_index")
    with pytest.raises(ProfileError, match=r"polymers\.PP\.flow_index.*imm-ident fit flow-index"):
        FillingFitter().fit(list(logs("A", (0.04, 0.12), "sensor")), prof)


@pytest.mark.parametrize("mold", ["A", "B"])
@pytest.mark.parametrize("kind, k", [("sensor", 1.0), ("nosensor", 2.0)])
def test_filling_recovers_curve_fill_start_and_end(mold, kind, k):
    res = filling_fit(mold, kind)
    m = truth_profile()["molds"][mold]
    assert res.section == ("molds", mold) and res.extra == {"polymer": "PP"}
    med, worst = curve_errors(res, mold)
    assert med < 0.05 * k
    assert worst < 0.15 * k
    assert abs(res.params["fill_start"].value - m["fill_start"]["value"]) < 0.5e-3 * k
    assert abs(res.params["fill_end"].value - m["fill_end"]["value"]) < 0.5e-3 * k
    c = res.curves["r_no_x"]
    assert c.interpolation == "pchip" and c.y_stderr is not None and len(c.y_stderr) == len(c.x)
    assert all(s > 0 for s in c.y_stderr)
    # the adaptive knots: denser where the mold's curve is steep (the gate, the fill end)
    x = np.array(c.x)
    assert x[0] == pytest.approx(res.params["fill_end"].value) and x[-1] == pytest.approx(res.params["fill_start"].value)


@functools.lru_cache(maxsize=None)
def packing_fit(mold: str):
    """The two injections of `filling_fit` and two packing tests at 1500 bar melt."""
    prof = truth_profile()
    high = tuple(injection_log(prof, mold, v, seed=31 + i, p_hold=1.5e8) for i, v in enumerate((0.04, 0.12)))
    return FillingFitter().fit(list(logs(mold, (0.04, 0.12), "sensor") + high), prof)


def within_tolerance_and_errors(res, m, k=1.0):
    """Issue 8's packing tolerances (times k), and the stated errors cover the deviations."""
    for key, tol in (("t_fz1", 0.10), ("t_fz2", 0.10), ("r_fz", 0.15)):
        e, true = res.params[key], m[key]["value"]
        assert abs(e.value / true - 1.0) < tol * k, (key, e.value, true)
        assert e.stderr is not None and abs(e.value - true) < 3.0 * e.stderr, (key, e.value, e.stderr, true)


@pytest.mark.parametrize("mold", ["A", "B"])
def test_filling_packing_parameters(mold):
    res = packing_fit(mold)
    m = truth_profile()["molds"][mold]
    within_tolerance_and_errors(res, m)
    assert abs(res.params["fill_end"].value - m["fill_end"]["value"]) < 0.02e-3
    # the compressibility correction of the packing fit stays small with the true polymer
    assert "compressibility corrected by" in res.method


def test_filling_packing_needs_the_high_pressure_logs():
    """Without the packing tests the three parameters are not separated: their stated
    errors are larger than the tolerances (and the report says they are correlated)."""
    res = filling_fit("A", "sensor")
    assert res.params["t_fz1"].stderr > 0.10 * truth_profile()["molds"]["A"]["t_fz1"]["value"]
    assert any("correlated" in w for w in res.warnings)


def test_filling_packing_model_reproduces_positions_and_flags_correlations():
    """What the packing fit does deliver: the screw position after the fill end within a
    few encoder counts, and a warning wherever (24)'s parameters trade off."""
    for mold in ("A", "B"):
        res = filling_fit(mold, "sensor")
        assert res.metrics["packing_rmse_x"] < 3e-6
        strong = [k for k, r in res.correlations.items() if abs(r) > 0.95]
        for a, b in strong:
            assert any(a in w and b in w and "correlated" in w for w in res.warnings)
        for k in ("r_fz", "t_fz1", "t_fz2"):
            e = res.params[k]
            assert e.value > 0 and (e.stderr is not None or e.note)


def test_filling_section_values_and_report_and_plot(tmp_path):
    res = filling_fit("A", "sensor")
    sec = res.section_values()
    for key in ("polymer", "fill_start", "fill_end", "r_no_x", "r_fz", "t_fz1", "t_fz2"):
        assert key in sec
    assert sec["r_no_x"]["x_unit"] == "m" and sec["r_no_x"]["y_unit"] == "Pa s^n m^-n"
    assert sec["fill_end"]["source"] == "fit/filling"
    text = res.report()
    assert "fill_end" in text and "r_no_x" in text
    paths = FillingFitter().plot(res, tmp_path)
    assert paths and all(p.exists() and p.stat().st_size > 10_000 for p in paths)


def test_filling_pressure_offset_is_removed():
    prof = truth_profile()
    base = logs("A", (0.04, 0.12), "sensor")
    shifted = []
    for lg in base:
        ch = lg.channels["melt_pressure"]
        from dataclasses import replace

        new = dict(lg.channels)
        new["melt_pressure"] = replace(ch, values=ch.values + 3e5)
        shifted.append(replace(lg, channels=new, metadata=dict(lg.metadata)))
    res = FillingFitter().fit(shifted, prof)
    assert any("offset" in w for w in res.warnings)
    assert abs(res.params["fill_start"].value - 0.055) < 0.5e-3
    med, _ = curve_errors(res, "A")
    assert med < 0.05


# --------------------------------------------------------------------------------------
# the bundled dataset (datasets/demo-servo-01, made by the project's own simulator)
# --------------------------------------------------------------------------------------


@needs_dataset
@pytest.mark.parametrize("mold, drop_melt, k", [("A", False, 1.0), ("B", False, 1.0), ("A", True, 2.0)])
def test_bundled_filling(mold, drop_melt, k):
    from imm_ident.profile import read_profile

    prof = read_profile(DATASET / "truth.yaml")
    res = FillingFitter().fit(bundled(mold, drop_melt=drop_melt), prof)
    m = prof["molds"][mold]
    assert abs(res.params["fill_start"].value - m["fill_start"]["value"]) < 0.5e-3 * k
    assert abs(res.params["fill_end"].value - m["fill_end"]["value"]) < 0.5e-3 * k
    med, worst = curve_errors(res, mold)
    assert med < 0.05 * k
    assert worst < 0.15 * k
    if drop_melt:
        assert "force balance (1)" in res.method


@needs_dataset
@pytest.mark.parametrize("mold", ["A", "B"])
def test_bundled_packing_parameters(mold):
    """Issue 8's packing tolerances on the bundled injections the recipe fits: slow and
    fast (stepped packing) and the two packing tests at 150 bar hydraulic."""
    from imm_ident.logs import read_log
    from imm_ident.profile import read_profile

    prof = read_profile(DATASET / "truth.yaml")
    fast = "injection_B_fast.csv" if mold == "B" else "injection_A_fast.mcap"
    names = [f"injection_{mold}_slow.mcap", fast, f"injection_{mold}_pack_slow.mcap", f"injection_{mold}_pack_fast.mcap"]
    res = FillingFitter().fit([read_log(DATASET / f) for f in names], prof)
    m = prof["molds"][mold]
    assert abs(res.params["fill_end"].value - m["fill_end"]["value"]) < 0.02e-3
    within_tolerance_and_errors(res, m)


@needs_dataset
def test_bundled_filling_cli_writes_section(run_cli, tmp_path):
    import shutil

    from imm_ident.profile import read_profile

    prof = tmp_path / "profile.yaml"
    shutil.copy(DATASET / "truth.yaml", prof)
    logs_b = [str(f) for f in sorted(DATASET.glob("injection_B_*")) if f.suffix in (".mcap", ".csv")]
    r = run_cli("fit", "filling", *logs_b, "-p", str(prof), "--plots", str(tmp_path / "plots"))
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "plots" / "filling.png").exists()
    p = read_profile(prof)
    sec = p["molds"]["B"]
    assert sec["fill_end"]["source"] == "fit/filling"
    assert len(sec["r_no_x"]["y_stderr"]) == len(sec["r_no_x"]["x"])
    assert p["fits"][-1]["subsystem"] == "filling"
    assert "fill_end" in r.stdout and "[[Parameters]]" in r.stdout


@functools.lru_cache(maxsize=None)
def _simulated_250hz(mold: str):
    """The bundled injection programs of `mold`, simulated by the project's simulator and
    recorded at 250 Hz, with doubled sensor noise and without the melt sensor."""
    import dataclasses

    ds = pytest.importorskip("datagen.bundled")
    from imm_ident.sim.sensors import measure

    if not all(hasattr(ds, a) for a in ("PLANS", "SERVO", "SERVO_SENSORS", "simulate", "load_profile")):
        pytest.skip("datagen.bundled has no injection plans to simulate")

    prof = ds.load_profile(ds.SERVO)
    plans = [p for p in ds.PLANS if p.experiment == "injection" and p.mold == mold and not p.validation]
    base = ds.SERVO_SENSORS
    sensors = {k: dataclasses.replace(v, noise=2.0 * v.noise) for k, v in base.sensors.items()}
    layer = dataclasses.replace(base, sensors=sensors, rate=250.0, drop=tuple(base.drop) + ("melt_pressure",))
    return prof, [measure(ds.simulate(p, prof), layer, seed=100 + i) for i, p in enumerate(plans)]


@needs_dataset
@pytest.mark.parametrize("mold", ["A", "B"])
def test_simulated_250hz_without_melt_sensor_doubled_noise(mold):
    prof, lgs = _simulated_250hz(mold)
    assert len(lgs) >= 2 and all("melt_pressure" not in lg for lg in lgs)
    n = FlowIndexFitter().fit(lgs, prof).params["flow_index"].value
    assert abs(n - prof["polymers"]["PP"]["flow_index"]["value"]) < 0.04
    res = FillingFitter().fit(lgs, prof)
    m = prof["molds"][mold]
    assert abs(res.params["fill_start"].value - m["fill_start"]["value"]) < 1.0e-3
    assert abs(res.params["fill_end"].value - m["fill_end"]["value"]) < 1.0e-3
    med, worst = curve_errors(res, mold)
    assert med < 0.10 and worst < 0.30
    # the packing tests are among the plans: (24) within twice issue 8's tolerances
    within_tolerance_and_errors(res, m, k=2.0)
