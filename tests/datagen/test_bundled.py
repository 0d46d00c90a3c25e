"""The bundled reference datasets (datasets/): complete, readable, reproducible, and
each experiment does what its name says."""

from __future__ import annotations

import filecmp
import functools
from pathlib import Path

import numpy as np
import pytest

from datagen import bundled as ds

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "datasets"
LOG_SUFFIXES = (".mcap", ".csv")

BAR = 1.0e5
MM = 1.0e-3


def bundled_logs() -> list[Path]:
    return sorted(p for p in DATA.rglob("*") if p.suffix in LOG_SUFFIXES)


@functools.lru_cache(maxsize=None)
def _read(path: Path):
    from imm_ident.logs import read_log

    return read_log(path)


def read(plan: ds.LogPlan):
    return _read(DATA / plan.path)


def truth(machine: str) -> dict:
    return ds.load_profile(machine)


# --- the collection ------------------------------------------------------------------


def test_every_plan_is_bundled_and_nothing_else():
    expected = {DATA / p.path for p in ds.PLANS}
    assert set(bundled_logs()) == expected
    for p in ds.PLANS:
        if p.vendor:
            assert (DATA / p.machine / f"{p.stem}.map.yaml").is_file()


def test_both_machines_have_all_experiments_of_logs_md():
    kinds = {(p.machine, p.experiment) for p in ds.PLANS}
    assert kinds == {
        (ds.SERVO, "dry_run"),
        (ds.SERVO, "melt_cushion"),
        (ds.SERVO, "injection"),
        (ds.VALVE, "flow_valve_sweep"),
        (ds.VALVE, "relief_valve_steps"),
    }
    names = {p.name for p in ds.PLANS}
    for n in ("injection_A_slow", "injection_A_fast", "injection_B_slow", "injection_B_fast"):
        assert any(x.startswith(n + ".") for x in names), n
    assert sum(p.experiment == "dry_run" for p in ds.PLANS) >= 3
    assert sum(p.experiment == "melt_cushion" for p in ds.PLANS) == 2
    held = {p.name for p in ds.PLANS if p.validation}
    assert {"flow_valve_sweep_3.mcap", "injection_A_mid.mcap", "injection_B_mid.mcap"} <= held
    assert any("2V" in n for n in names) and any("5V" in n for n in names)


def test_truth_is_the_example_profile():
    for machine in (ds.SERVO, ds.VALVE):
        assert filecmp.cmp(DATA / machine / "truth.yaml", ROOT / "examples" / f"{machine}.yaml", shallow=False)


def test_dataset_cards_describe_every_log():
    for machine in (ds.SERVO, ds.VALVE):
        card = (DATA / machine / "README.md").read_text(encoding="utf-8")
        for p in ds.PLANS:
            if p.machine == machine:
                assert f"### `{p.name}`" in card, p.name
                if p.validation:
                    assert f"### `{p.name}` (validation only)" in card, p.name


def test_whole_collection_stays_under_20_mb():
    total = sum(p.stat().st_size for p in DATA.rglob("*") if p.is_file())
    assert total < 20 * 2**20, f"{total / 2**20:.1f} MB"


def test_csv_dialects_are_what_the_plans_say():
    euro = [p for p in ds.PLANS if p.csv.get("decimal") == ","]
    vendor = [p for p in ds.PLANS if p.vendor]
    assert euro and vendor
    for p in euro:
        head = [ln for ln in (DATA / p.path).read_text(encoding="utf-8").splitlines()[:40] if not ln.startswith("#")]
        assert ";" in head[0] and "," in head[1] and "." not in head[1]
    for p in vendor:
        text = (DATA / p.path).read_text(encoding="utf-8")
        header = [ln for ln in text.splitlines() if not ln.startswith("#")][0]
        assert "screw_position" not in header  # vendor names only; the map says which is which
        assert (DATA / p.machine / f"{p.stem}.map.yaml").read_text(encoding="utf-8").count("source:") >= 5


# --- readable by the project's own reader ----------------------------------------------


def test_inspect_reads_every_bundled_file(run_cli):
    logs = [str(p) for p in bundled_logs()]
    r = run_cli("inspect", *logs)
    if "not implemented yet" in r.stderr:
        pytest.skip("imm-ident inspect is not implemented yet")
    assert r.returncode == 0, r.stderr[-2000:]


@pytest.mark.parametrize("plan", ds.PLANS, ids=lambda p: p.name)
def test_every_log_has_its_metadata_and_channels(plan):
    log = read(plan)
    assert log.experiment == plan.experiment
    assert log.machine == plan.machine
    if plan.experiment == "injection":
        assert log.mold == plan.mold
    if plan.experiment in ("injection", "melt_cushion"):
        assert log.polymer == "PP"
    needed = {
        "dry_run": ("screw_position", "cylinder_pressure", "pump_pressure", "pump_speed", "pump_speed_setpoint", "motor_torque"),
        "melt_cushion": ("screw_position", "cylinder_pressure", "pump_pressure", "pump_speed", "melt_pressure"),
        "injection": ("screw_position", "cylinder_pressure", "pump_pressure", "pump_speed", "pump_speed_setpoint"),
        "flow_valve_sweep": ("screw_position", "line_pressure", "cylinder_pressure", "flow_valve_voltage"),
        "relief_valve_steps": ("line_pressure", "relief_valve_voltage", "flow_valve_voltage"),
    }[plan.experiment]
    log.require(*needed)
    for name in plan.drop:
        assert name not in log
    for ch in log.channels.values():
        assert np.all(np.diff(ch.t) > 0), ch.name
        assert np.all(np.isfinite(ch.values)), ch.name


# --- reproducible ----------------------------------------------------------------------


def test_regenerating_logs_gives_the_same_bytes(tmp_path):
    # one CSV and one MCAP of the valve machine (both writers, the quickest simulator) and
    # one controller run of the servo machine (its solver settings are the datasets' own)
    names = ["relief_valve_steps_2V.csv", "relief_valve_steps_5V.mcap", "melt_cushion_small.mcap"]
    ds.generate(tmp_path, only=names, verbose=False)
    for plan in ds.PLANS:
        if plan.name in names:
            assert (tmp_path / plan.path).read_bytes() == (DATA / plan.path).read_bytes(), plan.name


# --- each experiment does what its name says -------------------------------------------


def plans(experiment: str) -> list[ds.LogPlan]:
    return [p for p in ds.PLANS if p.experiment == experiment]


def pressures_in_range(log, hi: float) -> None:
    for name in ("cylinder_pressure", "pump_pressure", "line_pressure"):
        if name in log:
            v = log[name].values
            assert v.min() > -3.0 * BAR and v.max() < hi, (name, v.min(), v.max())


def held_speeds(x, t_until: float) -> list[float]:
    """Forward speeds [m/s] held for at least 0.2 s (5 mm/s bins) before `t_until`."""
    t, xv = x.t, x.values
    v = np.gradient(xv, t)
    fwd = -v[(v < -2 * MM) & (t < t_until)]
    hist, edges = np.histogram(fwd, bins=np.arange(0.0, 0.2, 0.005))
    return [float(e) for e, n in zip(edges, hist) if n > 200]


def test_dry_runs_together_cover_a_staircase_of_speeds():
    speeds = set()
    for p in plans("dry_run"):
        x = read(p)["screw_position"]
        speeds.update(held_speeds(x, x.t[-1]))
    assert len(speeds) >= 8, sorted(speeds)
    assert min(speeds) < 0.01 and max(speeds) > 0.15


@pytest.mark.parametrize("plan", plans("dry_run"), ids=lambda p: p.name)
def test_dry_run_reaches_the_end_stop_after_a_staircase(plan):
    log = read(plan)
    x = log["screw_position"]
    stop = truth(plan.machine)["constants"]["end_stop_position"]["value"]
    assert x.values.min() == pytest.approx(stop, abs=0.05 * MM)
    i_stop = int(np.argmax(x.values <= stop + 0.05 * MM))
    assert x.t[-1] - x.t[i_stop] > 0.3  # held against the stop under pressure control
    # forward strokes at constant speeds, each held over a stretch
    assert len(held_speeds(x, t_until=x.t[i_stop])) >= 1
    pressures_in_range(log, 250.0 * BAR)
    p = log["cylinder_pressure"]
    assert p.values[p.t > x.t[i_stop] + 0.2].max() > 20.0 * BAR  # pressure control at the stop


@pytest.mark.parametrize("plan", plans("melt_cushion"), ids=lambda p: p.name)
def test_melt_cushion_compresses_the_melt_without_reaching_the_stop(plan):
    log = read(plan)
    x = log["screw_position"].values
    pm = log["melt_pressure"].values
    assert x.min() > 1.0 * MM
    assert pm.max() > 800.0 * BAR and pm.max() < 2400.0 * BAR
    pressures_in_range(log, 250.0 * BAR)


def test_the_two_cushions_differ_in_volume():
    starts = sorted(read(p)["screw_position"].values.min() for p in plans("melt_cushion"))
    assert starts[1] > 3 * starts[0]


@pytest.mark.parametrize("plan", plans("injection"), ids=lambda p: p.name)
def test_injection_fills_the_mold_and_packs(plan):
    log = read(plan)
    mold = truth(plan.machine)["molds"][plan.mold]
    x = log["screw_position"]
    assert x.values[0] > mold["fill_start"]["value"]
    assert x.values.min() < mold["fill_end"]["value"] + 0.3 * MM  # filled
    t_fill = x.t[int(np.argmax(x.values < mold["fill_end"]["value"] + 0.3 * MM))]
    assert x.t[-1] - t_fill > 0.5  # a packing phase follows
    pressures_in_range(log, 250.0 * BAR)


def test_fast_injections_are_faster():
    for mold in ("A", "B"):
        dur = {}
        for p in plans("injection"):
            if p.mold == mold:
                x = read(p)["screw_position"]
                f = truth(p.machine)["molds"][mold]
                t_a = x.t[np.argmax(x.values < f["fill_start"]["value"] - 1 * MM)]
                t_b = x.t[np.argmax(x.values < f["fill_end"]["value"] + 2 * MM)]
                dur[p.stem.rsplit("_", 1)[1]] = t_b - t_a
        assert dur["fast"] * 2.5 < dur["slow"], dur
        assert dur["fast"] < dur["mid"] < dur["slow"], dur


@pytest.mark.parametrize("plan", plans("relief_valve_steps"), ids=lambda p: p.name)
def test_relief_steps_reach_steady_states(plan):
    log = read(plan)
    vr = log["relief_valve_voltage"]
    p = log["line_pressure"]
    steps = np.flatnonzero(np.diff(vr.values) != 0)
    edges = np.concatenate([[0], steps + 1, [vr.values.size]])
    n_steady = 0
    for a, b in zip(edges[:-1], edges[1:]):
        t0, t1 = vr.t[a], vr.t[b - 1]
        if t1 - t0 < 0.3:
            continue
        tail = (p.t > t1 - 0.1) & (p.t <= t1)
        seg = p.values[tail]
        assert seg.std() < 1.0 * BAR, (t0, seg.std())
        n_steady += 1
    assert n_steady >= 5
    pressures_in_range(log, 200.0 * BAR)
    fv = log["flow_valve_voltage"]
    assert np.all(fv.values[fv.t < 0.25] == 0.0)  # a rest with the valves shut, at zero pressure
    assert np.abs(p.values[p.t < 0.25]).max() < 2.0 * BAR
    on = fv.values[fv.t > 0.5]
    assert np.ptp(on) < 1e-9 and on[0] > 1.0  # then the flow valve held at its setting


@pytest.mark.parametrize("plan", plans("flow_valve_sweep"), ids=lambda p: p.name)
def test_flow_valve_sweep_spans_dead_zone_to_saturation(plan):
    log = read(plan)
    fv = truth(plan.machine)["flow_valve"]
    V = log["flow_valve_voltage"].values
    x = log["screw_position"].values
    assert np.ptp(x) > 20 * MM
    pressures_in_range(log, 200.0 * BAR)
    levels = np.unique(np.round(V[V > 0], 3))
    if plan.validation:  # held-out sweeps: levels between those of the fitted ones
        assert len(levels) >= 5
    else:
        assert (levels < fv["dead_zone_voltage"]["value"] + 0.3).sum() >= 2
        assert (levels > fv["saturation_voltage"]["value"]).sum() >= 1
        assert len(levels) >= 8


# --- realism of the recording ------------------------------------------------------------


@pytest.mark.parametrize("plan", ds.PLANS, ids=lambda p: p.name)
def test_positions_are_continuous_and_clocks_jitter(plan):
    log = read(plan)
    x = log["screw_position"]
    assert np.abs(np.diff(x.values)).max() < 0.5 * MM  # no jumps (pull-backs are strokes)
    d = np.diff(x.t)
    assert 0.99e-3 < np.median(d) < 1.01e-3 and d.std() > 5e-6 and d.min() > 0.3e-3


def test_slower_channels_and_units_as_exported():
    log = read(next(p for p in ds.PLANS if p.name == "injection_A_slow.mcap"))
    assert log["motor_torque"].rate == pytest.approx(250.0, rel=0.01)
    assert log["melt_temperature"].rate == pytest.approx(10.0, rel=0.01)
    units = {name: ch.unit for name, ch in log.channels.items()}
    assert units["cylinder_pressure"] == "bar" and units["screw_position"] == "mm"
    assert units["pump_speed"] == "rpm" and units["screw_velocity"] == "mm/s"


def test_pump_pressure_sensor_has_its_zero_error():
    log = read(next(p for p in ds.PLANS if p.name == "dry_run_1.mcap"))
    rest = log["pump_pressure"].values[log["pump_pressure"].t < 0.25]
    offset = ds.SERVO_SENSORS.sensors["pump_pressure"].offset
    assert rest.mean() == pytest.approx(offset, abs=0.1 * BAR)
    assert abs(log["cylinder_pressure"].values[log["cylinder_pressure"].t < 0.25].mean()) < 0.05 * BAR


def test_csv_numbers_have_fixed_decimals():
    plan = next(p for p in ds.PLANS if p.csv.get("decimal") == ",")
    lines = [ln for ln in (DATA / plan.path).read_text(encoding="utf-8").splitlines() if not ln.startswith("#")][1:2000]
    for ln in lines:
        for cell in ln.split(";"):
            assert len(cell.split(",")[-1]) <= 6, ln
