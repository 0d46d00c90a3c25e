"""The zoo of reference machines (datagen/): seeded, inside the ranges file, consistent by
its rules, its logs readable with the channels and rates drawn, its recipes loadable."""

from __future__ import annotations

import math
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from datagen import experiments as ex
from datagen import zoo
from datagen.machines import BAR, MM, draw_servo, draw_valve
from datagen.ranges import CLASSES, POLYMERS, RANGES, machine_class
from datagen import bundled as ds
from imm_ident.models.curves import evaluate_curve
from imm_ident.profile.io import check_plain

ROOT = Path(__file__).resolve().parents[2]
N_DRAWS = 150


def rng(k: int) -> np.random.Generator:
    return zoo.machine_rng(11, k)


def within(name: str, value: float) -> bool:
    return value in RANGES[name]


def v(section: dict, key: str) -> float:
    return section[key]["value"]


# --- drawing ---------------------------------------------------------------------------


def test_members_are_reproducible_for_a_seed_and_differ_between_seeds():
    a, b, c = zoo.member(3, 4), zoo.member(3, 4), zoo.member(4, 4)
    assert a.design.profile == b.design.profile and a.design.facts == b.design.facts
    assert [s.plan for s in a.logs] == [s.plan for s in b.logs]
    assert [(s.layer, s.seed, s.t0_ns) for s in a.logs] == [(s.layer, s.seed, s.t0_ns) for s in b.logs]
    assert c.design.profile != a.design.profile
    assert zoo.member(3, 5).drive == "valve" and a.drive == "servo_pump"


@pytest.mark.parametrize("k", range(N_DRAWS))
def test_servo_draw_inside_the_ranges_and_consistent(k):
    d = draw_servo(rng(k), f"t{k}")
    check_plain(d.profile)  # the profile schema accepts it
    f, p = d.facts, d.profile
    c, fr, pump = p["constants"], p["friction"], p["pump"]
    D = v(c, "screw_diameter")
    cls = machine_class(f["clamp_force"])
    assert within("clamp_force", f["clamp_force"]) and within("screw_diameter", D / MM)
    A_s = math.pi * D**2 / 4
    ir = 2 * v(c, "cylinder_area") / A_s
    assert within("intensification", round(ir, 2))  # rule 2: 2 A_ci = IR A_screw (A_ci rounded)
    p_sys = f["system_pressure"]
    assert within("system_pressure", p_sys / BAR)
    assert cls.specific_bar[0] <= ir * p_sys / BAR * 1.01 and ir * p_sys / BAR <= cls.specific_bar[1] * 1.01  # rule 1
    assert cls.speed_mm_s[0] <= f["v_max"] / MM <= cls.speed_mm_s[1]
    stroke = f["stroke"]
    assert within("stroke", round(stroke / D, 2))
    assert v(c, "cylinder_volume_at_zero") > v(c, "cylinder_area") * stroke  # the chamber holds the stroke
    # rule 3: the pump delivers the oil flow of the top speed at the top motor speed
    q_oil = 2 * v(c, "cylinder_area") * f["v_max"]
    assert q_oil <= v(c, "pump_displacement") * f["n_max"] * v(pump, "eta_voln") * 1.001
    assert cls.pump_cm3[0] <= v(c, "pump_displacement") * 1e6 <= cls.pump_cm3[1]
    assert within("motor_speed", f["n_max"] * 60)
    # rule 5: the motor holds the system pressure, at the efficiency of the profile's curve
    eta_sys = float(evaluate_curve(pump["eta_hm"], np.array([p_sys]))[0])
    assert f["torque_max"] >= v(c, "pump_displacement") * p_sys / (2 * math.pi * eta_sys) * 0.999
    assert within("eta_hm", round(eta_sys, 3))
    assert np.all(np.diff(pump["eta_hm"]["y"]) >= 0) and pump["eta_hm"]["x"][-1] == pytest.approx(p_sys)
    assert within("eta_vol0", v(pump, "eta_vol0")) and within("eta_voln", v(pump, "eta_voln"))
    assert v(pump, "eta_voln") < v(pump, "eta_vol0")
    assert v(pump, "p_voln") == pytest.approx(p_sys + v(c, "ambient_pressure"), rel=1e-3)
    assert within("dead_time", v(pump, "dead_time") / MM)
    assert cls.mass_kg[0] <= v(c, "moving_mass") <= cls.mass_kg[1]
    F_max = p_sys * 2 * v(c, "cylinder_area")
    share = v(fr, "d_c") / F_max * 100
    assert RANGES["coulomb"].lo * 0.999 <= share <= RANGES["coulomb_worn"].hi * 1.001
    vel = (v(fr, "d_v") * f["v_max"] + v(fr, "d_q") * f["v_max"] ** 2) / F_max * 100
    assert within("velocity_friction", round(vel, 3))
    assert within("v_t0", v(fr, "v_t0") / MM)
    oil = p["oil"]
    assert within("oil_density", v(oil, "density")) and within("beta_cylinder", v(oil["cylinder"], "beta0") / 1e9)
    assert within("beta_supply", v(oil["supply_line"], "beta0") / 1e9)
    (pid, poly), = p["polymers"].items()
    assert pid in POLYMERS and within("flow_index", v(poly, "flow_index"))
    bm = poly["bulk_modulus"]
    k100 = v(bm, "beta0") + v(bm, "beta1") * 1e8 + v(bm, "beta2") * 1e16
    assert within("melt_k0", round(v(bm, "beta0") / 1e9, 3)) and within("melt_k100", round(k100 / 1e9, 3))
    for mold in p["molds"].values():
        fs, fe = v(mold, "fill_start"), v(mold, "fill_end")
        assert 0 < fe < fs and fs + 0.005 < stroke  # an injection starts 5 mm behind the fill start
        x, y = np.array(mold["r_no_x"]["x"]), np.array(mold["r_no_x"]["y"])
        assert x[0] == pytest.approx(fe) and x[-1] == pytest.approx(fs, abs=1e-4)
        assert np.all(np.diff(x) > 0) and np.all(np.diff(y) <= 0)  # rising as the screw moves forward
        assert y[0] >= 1.9 * np.median(y)
        assert within("t_fz1", v(mold, "t_fz1")) and within("t_fz2", v(mold, "t_fz2"))
    # the controller's limits are the machine's: top motor speed, torque, 95 % of p_sys
    ctrl = ex.servo_controller(d)
    assert ctrl["speed_max"] == f["n_max"] and ctrl["torque_max"] == f["torque_max"]
    assert ctrl["pressure_limit"] == pytest.approx(0.95 * p_sys, rel=0.01)
    assert f["h"] <= f["dt_out"] / 2 and round(f["dt_out"] / f["h"]) * f["h"] == pytest.approx(f["dt_out"])


@pytest.mark.parametrize("k", range(N_DRAWS))
def test_valve_draw_inside_the_ranges_and_consistent(k):
    d = draw_valve(rng(k), f"t{k}")
    check_plain(d.profile)
    f, p = d.facts, d.profile
    c, fv, rv = p["constants"], p["flow_valve"], p["relief_valve"]
    assert within("screw_diameter", f["screw_diameter"] / MM)
    ir = v(c, "actuator_area") / f["A_screw"]
    assert within("intensification", round(ir, 2))
    margin = (v(c, "supply_pressure") - v(c, "relief_pressure_max")) / BAR
    assert within("relief_margin", round(margin, 2))
    assert v(c, "actuator_volume_at_zero") / v(c, "actuator_area") > f["stroke"]
    dz, sat = v(fv, "dead_zone_voltage"), v(fv, "saturation_voltage")
    assert within("dead_band", dz * 10) and within("saturation", sat) and dz < sat
    kx, ky = np.array(fv["flow_coefficient"]["x"]), np.array(fv["flow_coefficient"]["y"])
    assert kx[0] == pytest.approx(dz) and kx[-1] == pytest.approx(sat) and ky[0] == 0.0
    assert np.all(np.diff(kx) > 0) and np.all(np.diff(ky) > 0)
    # wide open, the valve passes the top speed's flow against the friction and the orifice
    p_line = v(p["friction"], "coulomb_force") / v(c, "actuator_area") + (f["q_oil"] / v(fv, "orifice_coefficient")) ** 2
    assert ky[-1] * math.sqrt(v(c, "supply_pressure") - p_line) == pytest.approx(f["q_oil"], rel=2e-3)
    cal = rv["calibration"]
    assert np.all(np.diff(cal["x"]) > 0) and np.all(np.diff(cal["y"]) > 0)
    assert cal["y"][-1] == pytest.approx(v(c, "relief_pressure_max"))
    assert within("relief_frequency", v(rv, "natural_frequency")) and within("relief_damping", v(rv, "damping_ratio"))
    assert within("valve_delay", v(fv, "delay") / MM) and within("relief_delay", v(rv, "delay") / MM)
    share = v(p["friction"], "coulomb_force") / f["F_max"] * 100
    assert within("coulomb", share) and within("beta_valve", v(p["oil"], "bulk_modulus") / 1e9)


def test_the_classes_cover_the_claimed_range_without_gaps():
    assert CLASSES[0].clamp_t[0] == RANGES["clamp_force"].lo and CLASSES[-1].clamp_t[1] == RANGES["clamp_force"].hi
    assert all(a.clamp_t[1] == b.clamp_t[0] for a, b in zip(CLASSES, CLASSES[1:]))
    ds_ = [draw_servo(rng(k), "t").facts["screw_diameter"] / MM for k in range(60)]
    assert min(ds_) < 30 and max(ds_) > 70  # small and large machines both drawn


@pytest.mark.parametrize("k", range(0, 40, 2))
def test_sensor_layers_inside_the_ranges(k):
    m = zoo.member(5, k)
    for spec in m.logs:
        layer = spec.layer
        assert layer.rate in ex.LOG_RATES
        for name, s in layer.sensors.items():
            if name.endswith("_pressure") and s.offset:
                scale = m.transducers.full_scale["melt" if name == "melt_pressure" else "hydraulic"]
                assert abs(s.offset) <= 2 * RANGES["zero_error"].hi / 100 * scale * 1.001  # the machine's + a drift
            if s.rate is not None and name == "motor_torque":
                assert s.rate <= layer.rate
        cyl = layer.sensors["cylinder_pressure"]
        assert cyl.span[1] >= 1.25 * m.design.facts["system_pressure"]
        base = ds.SERVO_SENSORS.sensors["cylinder_pressure"]
        factor = cyl.noise / (base.noise * cyl.span[1] / (250 * BAR))
        assert RANGES["noise"].lo <= factor <= RANGES["noise"].hi


# --- the named members -------------------------------------------------------------------


def test_issue19_servo_is_the_case_of_the_issue():
    m = zoo.member(1, "issue19-servo")
    c, p = m.design.profile["constants"], m.design.profile
    assert v(c, "screw_diameter") == 0.050 and v(c, "cylinder_area") == 9.0e-3
    assert v(c, "moving_mass") == 600.0 and v(c, "pump_displacement") == 63.0e-6
    assert v(p["friction"], "d_c") == 2600.0 and v(p["pump"], "eta_voln") == 0.87
    assert v(p["oil"]["supply_line"], "beta1") == 4.0
    dry = [s for s in m.logs if s.plan.experiment == "dry_run" and not s.plan.validation]
    assert [s.layer.rate for s in dry] == [250.0, 500.0, 1000.0]
    assert [s.plan.rest for s in dry] == [0.15] * 3
    assert [s.offsets.get("cylinder_pressure", 0.0) for s in dry] == [0.0, 1.0 * BAR, 0.0]
    # another controller than the bundled one
    assert ex.servo_controller(m.design)["kp_speed"] != 20.0


def test_issue19_valve_sweeps_in_half_volt_levels_around_its_dead_zone():
    m = zoo.member(1, "issue19-valve")
    sweeps = [s.plan for s in m.logs if s.plan.experiment == "flow_valve_sweep" and not s.plan.validation]
    assert len(sweeps) == 2
    for sweep in sweeps:  # the fitted sweeps only bracket the dead zone
        levels = np.array(sweep.program["voltages"])
        assert np.allclose(np.diff(levels), 0.5) and 1.5 in levels and 2.0 in levels
    assert v(m.design.profile["flow_valve"], "dead_zone_voltage") == 1.8


# --- written members -----------------------------------------------------------------------


@pytest.fixture(scope="module")
def valve_member(tmp_path_factory) -> Path:
    """issue19-valve written by the command line."""
    out = tmp_path_factory.mktemp("zoo")
    subprocess.run([sys.executable, "-m", "datagen.zoo", "--machine", "issue19-valve", "--out", str(out)], cwd=ROOT,
                   check=True, capture_output=True)
    return out / "issue19-valve"


@pytest.fixture(scope="module")
def servo_dry_runs(tmp_path_factory) -> tuple[zoo.Member, Path]:
    """The three fitted dry runs of issue19-servo, written as the zoo writes them."""
    out = tmp_path_factory.mktemp("zoo")
    m = zoo.member(1, "issue19-servo")
    m = replace(m, logs=[s for s in m.logs if s.plan.experiment == "dry_run" and not s.plan.validation])
    for spec in m.logs:
        clean = ds.simulate(spec.plan, m.design.profile)
        log = ds.record_log(spec.plan, clean, layer=spec.layer, seed=spec.seed, t0_ns=spec.t0_ns, units=m.transducers.units)
        ds.write_plan(spec.plan, log, out, units=m.transducers.units)
    return m, out / m.name


def test_a_written_member_has_its_folder(valve_member):
    names = {p.name for p in valve_member.iterdir()}
    assert {"truth.yaml", "start.yaml", "recipe.yaml", "card.json", "README.md"} <= names
    assert sum(n.endswith((".mcap", ".csv")) for n in names) == 5


def test_written_logs_read_back_with_their_channels_rates_and_units(valve_member):
    import json

    from imm_ident.logs import read_log

    card = json.loads((valve_member / "card.json").read_text())
    for entry in card["logs"]:
        log = read_log(valve_member / entry["file"])
        expected = {"screw_position", "line_pressure", "cylinder_pressure", "flow_valve_voltage", "relief_valve_voltage"}
        if "screw_velocity" not in entry["drop"]:
            expected.add("screw_velocity")
        assert set(log.channels) == expected
        assert log["screw_position"].rate == pytest.approx(entry["rate"], rel=0.01)
        assert log.metadata["experiment"] == entry["experiment"] and log.metadata["machine"] == "issue19-valve"
        x = log["screw_position"].values
        assert x.max() < card["facts"]["stroke"] and x.min() >= -1e-3


def test_a_written_log_is_the_same_bytes_again(valve_member, tmp_path):
    m = zoo.member(1, "issue19-valve")
    spec = next(s for s in m.logs if s.plan.name.startswith("relief_valve_steps_low"))
    log = ds.record_log(spec.plan, ds.simulate(spec.plan, m.design.profile), layer=spec.layer, seed=spec.seed,
                        t0_ns=spec.t0_ns, units=m.transducers.units)
    (path,) = ds.write_plan(spec.plan, log, tmp_path, units=m.transducers.units)
    assert path.read_bytes() == (valve_member / spec.plan.name).read_bytes()


def test_the_recipe_loads_and_its_tolerances_name_truth_values(valve_member):
    from imm_ident.calibration import check_truth
    from imm_ident.profile import read_profile
    from imm_ident.recipe import load_recipe

    r = load_recipe(valve_member / "recipe.yaml")
    assert list(r.fits) == ["flow-valve", "relief-valve", "friction"]
    assert all(p.is_file() for paths in r.fits.values() for p in paths) and r.validate_logs
    truth = read_profile(r.truth)
    assert all(c.passed for c in check_truth(truth, truth, r.tolerances))
    start = read_profile(valve_member / "start.yaml")
    assert "relief_valve" not in start and start["constants"] == truth["constants"]
    bundled = zoo.bundled_tolerances("valve")
    assert {t.key.split("[")[0] for t in r.tolerances} == {k.split("[")[0] for k in bundled}


def test_dry_runs_keep_their_rates_standstill_and_zero_error(servo_dry_runs):
    from imm_ident.logs import read_log

    m, folder = servo_dry_runs
    for spec, rate in zip(m.logs, (250.0, 500.0, 1000.0)):
        log = read_log(folder / spec.plan.name)
        assert log["screw_position"].rate == pytest.approx(rate, rel=0.01)
        p = log["cylinder_pressure"]
        still = p.values[p.t < 0.14]  # the 0.15 s standstill, the pressures at zero gauge
        assert np.median(still) == pytest.approx(spec.offsets.get("cylinder_pressure", 0.0), abs=0.15 * BAR)
        x = log["screw_position"]
        assert np.ptp(x.values[x.t < 0.14]) < 0.02 * MM  # at rest
    offset_log = read_log(folder / m.logs[1].plan.name)["cylinder_pressure"]
    assert np.median(offset_log.values[offset_log.t < 0.14]) > 0.7 * BAR


def test_servo_recipe_names_the_fits_of_the_bundled_recipe(tmp_path):
    from imm_ident.recipe import load_recipe

    from imm_ident.profile import write_profile

    m = zoo.member(1, "issue19-servo")
    (tmp_path / "recipe.yaml").write_text(zoo.recipe_text(m))
    write_profile(tmp_path / "start.yaml", zoo.start_profile(m.design))
    write_profile(tmp_path / "truth.yaml", m.design.profile)
    for spec in m.logs:  # the recipe's globs need the files, not their contents here
        (tmp_path / spec.plan.name).write_bytes(b"")
    r = load_recipe(tmp_path / "recipe.yaml")
    bundled = load_recipe(ROOT / "recipes" / "demo-servo-01.yaml")
    assert set(r.fits) == set(bundled.fits) - {"filling@B"}
    assert r.options == {"filling": {"mold": "A"}}
    bounds = {t.key.split("[")[0]: (t.bound, t.relative) for t in r.tolerances}
    assert bounds["friction.d_c"] == (0.03, True) and bounds["pump.dead_time"] == (0.001, False)
    keys = {t.key.split("[")[0] for t in r.tolerances}
    assert keys == {t.key.split("[")[0].replace("PP", m.design.polymer) for t in bundled.tolerances if not t.key.startswith("molds.B")}


# --- scoring a calibration -------------------------------------------------------------------


def test_scoring_names_the_fit_that_writes_a_parameter_and_how_it_came_out():
    from datagen.scoring import classify, generic, writer_of

    assert writer_of("molds.A.r_fz", ["A", "B"]) == "filling" and writer_of("molds.B.t_fz1", ["A", "B"]) == "filling@B"
    # the pump writes the oil it fits with eta_vol; a recipe made before that refits both
    assert writer_of("pump.eta_voln", ["A"]) == "pump" and writer_of("oil.supply_line.beta0", ["A"]) == "pump"
    older = {"pump": {}, "bulk-modulus@oil": {}, "pump@refit": {}}
    assert writer_of("pump.eta_voln", ["A"], older) == "pump@refit" and writer_of("oil.supply_line.beta0", ["A"], older) == "bulk-modulus@oil"
    assert writer_of("oil.supply_line.beta0", ["A"], {"pump": {}, "bulk-modulus": {}}) == "pump"
    assert writer_of("polymers.PC.flow_index", ["A"]) == "flow-index" and writer_of("relief_valve.delay", []) == "relief-valve"
    assert generic("molds.B.r_no_x[0.0123:]") == "molds.<mold>.r_no_x[...]"
    assert generic("polymers.PA6.bulk_modulus.beta0") == "polymers.<polymer>.bulk_modulus.beta0"
    ok = {"ok": True, "error": None}
    assert classify(ok, {"fitted": 1.0, "passed": False}, 0.1) == "wrong"
    assert classify(ok, {"fitted": 1.0, "passed": True}, 0.1) == "ok"
    assert classify(ok, {"fitted": 1.0, "passed": False}, None) == "undetermined"
    assert classify(ok, {"fitted": None, "passed": False}, None) == "missing"
    assert classify({"ok": False, "error": "fit failed: r2 = -14.7", "exit_code": 1}, {"fitted": 1.0, "passed": False}, 0.1) == "refused"
    assert classify({"ok": False, "error": "skipped: friction failed"}, {"fitted": None, "passed": False}, None) == "skipped"
    assert classify({"ok": False, "error": "profile has no friction.v_t0", "exit_code": 2}, {"fitted": None, "passed": False}, None) == "bad input"
    assert classify({"ok": False, "error": "no fill end in any log", "exit_code": 1}, {"fitted": None, "passed": False}, None) == "refused"
