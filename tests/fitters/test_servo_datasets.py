"""Servo-pump fitters on the bundled demo-servo-01 logs, against truth.yaml (issue 7).

Also the `fit` command end to end through a real subprocess (exit codes, the profile
section written and read back), and a dry run exported as a vendor CSV read through a
channel map.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "datasets" / "demo-servo-01"
pytestmark = pytest.mark.skipif(not (DATA / "truth.yaml").exists() or not list(DATA.glob("dry_run_*.mcap")), reason="bundled dataset demo-servo-01 not generated")


@pytest.fixture(scope="module")
def truth():
    from imm_ident.profile import read_profile

    return read_profile(DATA / "truth.yaml")


@pytest.fixture(scope="module")
def dry():
    from imm_ident.logs import read_log

    return [read_log(p) for p in sorted(DATA.glob("dry_run_*.mcap"))]


@pytest.fixture(scope="module")
def cushions():
    from imm_ident.logs import read_log

    return [read_log(p) for p in sorted(DATA.glob("melt_cushion_*.mcap"))]


def rel(a, b):
    return abs(a - b) / abs(b)


def test_friction_on_bundled_dry_runs(truth, dry):
    from imm_ident.fitters.friction import FrictionFitter

    res = FrictionFitter().fit(dry, truth)
    fr = truth["friction"]
    got = {k: e.value for k, e in res.params.items()}
    assert rel(got["d_c"], fr["d_c"]["value"]) < 0.03
    assert rel(got["d_v"], fr["d_v"]["value"]) < 0.03
    assert rel(got["d_q"], fr["d_q"]["value"]) < 0.10
    assert rel(got["v_t0"], fr["v_t0"]["value"]) < 0.10
    # the error bars are honest: each truth lies within 4 standard errors
    for k, e in res.params.items():
        assert abs(e.value - fr[k]["value"]) < 4 * e.stderr, (k, e)


def test_pump_on_bundled_logs(truth, dry, cushions):
    from imm_ident.fitters.pump import PumpFitter
    from imm_ident.models.curves import evaluate_curve

    res = PumpFitter().fit(dry + cushions, truth)
    pu = truth["pump"]
    got = {k: e.value for k, e in res.params.items()}
    assert abs(got["dead_time"] - pu["dead_time"]["value"]) < 1e-3
    assert abs(got["eta_vol0"] - pu["eta_vol0"]["value"]) < 0.005
    assert abs(got["eta_voln"] - pu["eta_voln"]["value"]) < 0.005
    assert rel(got["inertia"], pu["inertia"]["value"]) < 0.10
    c = res.curves["eta_hm"]
    xs = np.linspace(c.x[0], c.x[-1], 50)
    assert c.x[-1] > 1.5e7
    assert np.max(np.abs(evaluate_curve((c.x, c.y, c.interpolation), xs) - evaluate_curve(pu["eta_hm"], xs))) < 0.01
    # the pump-pressure transducer's zero error (+0.6 bar, dataset card) is found
    assert abs(res.metrics["pump_pressure_offset"] - 0.6e5) < 0.1e5
    # the motor friction (no tolerance in issue 7) within three of its error bars; the
    # drive's held torque leads the speed by part of its 1 ms cycle
    for k in ("d_c_mot", "d_v_mot"):
        assert abs(res.params[k].value - pu[k]["value"]) < 3 * res.params[k].stderr, k
    assert 0.2e-3 < res.metrics["torque_lead"] < 1.0e-3


def test_pump_and_supply_line_from_the_starting_profile(truth, dry, cushions):
    """The batch calibration (recipes/demo-servo-01.yaml): the profile gives the
    cylinder's modulus but not the supply line's. `pump` fits the supply line with
    eta_vol and writes both; `bulk-modulus` on the dry runs alone, with the pump's
    eta_vol, agrees."""
    import copy

    from imm_ident.fitters.bulk_modulus import BulkModulusFitter
    from imm_ident.fitters.pump import PumpFitter
    from imm_ident.models.oil import bulk_modulus

    prof = copy.deepcopy(truth)
    del prof["oil"]["supply_line"]
    res = PumpFitter().fit(dry + cushions, prof)
    pu = truth["pump"]
    assert abs(res.params["eta_vol0"].value - pu["eta_vol0"]["value"]) < 0.005
    assert abs(res.params["eta_voln"].value - pu["eta_voln"]["value"]) < 0.005
    # honest error bar, and the two are told apart (correlation below 0.95)
    e = res.params["eta_voln"]
    assert abs(e.value - pu["eta_voln"]["value"]) < 4 * e.stderr
    assert abs(res.metrics["corr_eta_voln_supply_line_beta1"]) < 0.95
    tb = [truth["oil"]["supply_line"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    pg = np.linspace(1.1e6, 2.15e7, 50)
    got = [res.metrics["supply_line.beta0"], res.metrics["supply_line.beta1"], 0.0]
    assert np.max(np.abs(bulk_modulus(pg, *got) / bulk_modulus(pg, *tb) - 1)) < 0.05
    (written,) = res.also
    assert [written.extra["supply_line"][k]["value"] for k in ("beta0", "beta1", "beta2")] == got
    for k in ("eta_vol0", "eta_voln"):
        prof["pump"][k] = {"value": res.params[k].value, "unit": "1"}
    oil = BulkModulusFitter().fit(dry, prof)
    sl = [oil.extra["supply_line"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    assert np.max(np.abs(bulk_modulus(pg, *sl) / bulk_modulus(pg, *tb) - 1)) < 0.05


def test_polymer_bulk_modulus_on_bundled_cushions(truth, cushions):
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter
    from imm_ident.models.antechamber import polymer_bulk_modulus

    res = BulkModulusFitter().fit(cushions, truth)
    assert res.section == ("polymers", "PP")
    tb = [truth["polymers"]["PP"]["bulk_modulus"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    bm = [res.extra["bulk_modulus"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    assert rel(bm[0], tb[0]) < 0.03
    pg = np.linspace(res.metrics["p_min"], res.metrics["p_max"], 50)
    assert np.max(np.abs(polymer_bulk_modulus(pg, *bm) / polymer_bulk_modulus(pg, *tb) - 1)) < 0.03
    assert rel(res.params["screw_stiffness"].value, truth["polymers"]["PP"]["screw_stiffness"]["value"]) < 0.10


def test_oil_bulk_modulus_on_bundled_dry_runs(truth, dry):
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter
    from imm_ident.models.oil import bulk_modulus

    res = BulkModulusFitter().fit(dry, truth)
    assert res.section == ("oil",)
    sl = [res.extra["supply_line"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    tb = [truth["oil"]["supply_line"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    pg = np.linspace(1e6, res.metrics["p_max"], 50)
    assert np.max(np.abs(bulk_modulus(pg, *sl) / bulk_modulus(pg, *tb) - 1)) < 0.05


def test_friction_from_vendor_csv_through_a_map(truth, dry, tmp_path):
    """A dry run exported with vendor column names, bar/mm and a flipped position sign."""
    from imm_ident.fitters.friction import FrictionFitter
    from imm_ident.logs import read_log, write_log
    from imm_ident.logs.model import Channel

    log = dry[0]
    flipped = dict(log.channels)
    x = log["screw_position"]
    flipped["screw_position"] = Channel("screw_position", x.t, -x.values)
    log2 = type(log)(path=None, format="memory", metadata=dict(log.metadata), channels=flipped)
    names = {"screw_position": "Inj1.rActPos", "cylinder_pressure": "Inj1.rActPress", "screw_velocity": "Inj1.rActVel", "pump_speed": "Pump1.rRpm"}
    keep = {k: v for k, v in log2.channels.items() if k in names}
    log2 = type(log)(path=None, format="memory", metadata=dict(log.metadata), channels=keep)
    csv = write_log(tmp_path / "export.csv", log2, units={"screw_position": "mm", "cylinder_pressure": "bar", "screw_velocity": "mm/s", "pump_speed": "rpm"}, rename=names, sep=";", decimal=",")
    mp = tmp_path / "map.yaml"
    mp.write_text(
        "channels:\n"
        "  screw_position: {source: Inj1.rActPos, unit: mm, scale: -1}\n"
        "  cylinder_pressure: {source: Inj1.rActPress, unit: bar}\n"
        "  pump_speed: {source: Inj1.rRpm, unit: rpm}\n"
        "metadata: {experiment: dry_run, machine: demo-servo-01}\n".replace("Inj1.rRpm", "Pump1.rRpm")
    )
    back = read_log(csv, channel_map=mp)
    assert "screw_velocity" not in back
    res = FrictionFitter().fit([back], truth)
    # the same log without its velocity channel, straight from memory: the same fit
    same = type(log)(path=None, format="memory", metadata=dict(log.metadata), channels={k: v for k, v in log.channels.items() if k != "screw_velocity"})
    direct = FrictionFitter().fit([same], truth)
    assert set(res.params) == set(direct.params)
    for k, e in direct.params.items():
        scale = e.stderr if e.stderr is not None else 0.01 * abs(e.value) + 1e-12
        assert abs(res.params[k].value - e.value) < 0.1 * scale, k


# ------------------------------------------------------------------------------------
# the command, through a real subprocess
# ------------------------------------------------------------------------------------


def test_cli_fit_pump_writes_its_section(run_cli, tmp_path):
    from imm_ident.profile import read_profile

    prof = tmp_path / "machine.yaml"
    shutil.copy(DATA / "truth.yaml", prof)
    before = read_profile(prof)
    logs = sorted(DATA.glob("dry_run_*.mcap"))[:2] + sorted(DATA.glob("melt_cushion_*.mcap"))
    r = run_cli("fit", "pump", *logs, "-p", prof)
    assert r.returncode == 0, r.stderr
    assert "[[Fit: pump -> pump]]" in r.stdout and "eta_voln" in r.stdout
    after = read_profile(prof)
    assert after["pump"]["eta_voln"]["source"] == "fit/pump"
    assert after["pump"]["eta_voln"]["stderr"] > 0
    assert after["pump"]["eta_hm"]["interpolation"] == "pchip"
    assert after["friction"] == before["friction"]  # only its own section
    assert after["fits"][-1]["subsystem"] == "pump"


def test_fit_bulk_modulus_writes_nested_polymer_section(tmp_path):
    """The nested bulk_modulus mapping goes through FitResult.extra into polymers.PP."""
    from imm_ident.commands.fit import run_fit, write_result
    from imm_ident.profile import read_profile

    prof = tmp_path / "machine.yaml"
    shutil.copy(DATA / "truth.yaml", prof)
    logs = sorted(DATA.glob("melt_cushion_*.mcap"))
    result, _ = run_fit("bulk-modulus", logs, prof)
    write_result(prof, result, logs)
    pp = read_profile(prof)["polymers"]["PP"]
    assert pp["bulk_modulus"]["beta0"]["source"] == "fit/bulk_modulus"
    assert pp["bulk_modulus"]["beta1"]["stderr"] > 0
    assert pp["screw_stiffness"]["source"] == "fit/bulk_modulus"
    assert pp["flow_index"]["source"] == "given"  # the rest of the polymer is kept


def test_cli_bad_input_exit_2(run_cli, tmp_path):
    prof = tmp_path / "machine.yaml"
    shutil.copy(DATA / "truth.yaml", prof)
    text = prof.read_text()
    r = run_cli("fit", "friction", DATA / "melt_cushion_small.mcap", "-p", prof)
    assert r.returncode == 2 and "dry_run" in r.stderr
    assert prof.read_text() == text


# ------------------------------------------------------------------------------------
# the bundled experiments recorded at 250 Hz with doubled noise and a pressure offset
# ------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def slow_logs():
    """The bundled dry runs and cushions, re-recorded: 250 Hz, every sensor's noise doubled,
    a +0.5 bar zero error on the cylinder pressure (besides the pump's +0.6 bar)."""
    from dataclasses import replace
    from pathlib import Path as P

    datasets = pytest.importorskip("datagen.bundled")
    from imm_ident.sim.sensors import SensorLayer, measure

    prof = datasets.load_profile(datasets.SERVO)
    out = []
    for plan in datasets.PLANS:
        if plan.machine != datasets.SERVO or plan.experiment not in ("dry_run", "melt_cushion"):
            continue
        layer = datasets.sensor_layer(plan)
        sens = {k: replace(s, noise=2 * s.noise) for k, s in layer.sensors.items()}
        sens["cylinder_pressure"] = replace(sens["cylinder_pressure"], offset=0.5e5)
        log = measure(datasets.simulate(plan, prof), SensorLayer(sensors=sens, rate=250.0, jitter=layer.jitter, drop=layer.drop), seed=plan.seed + 1)
        log.path = P(plan.name)
        out.append(log)
    return out


def test_servo_fitters_at_250_hz_doubled_noise(truth, slow_logs):
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter
    from imm_ident.fitters.friction import FrictionFitter
    from imm_ident.fitters.pump import PumpFitter
    from imm_ident.models.antechamber import polymer_bulk_modulus

    dry = [lg for lg in slow_logs if lg.experiment == "dry_run"]
    cush = [lg for lg in slow_logs if lg.experiment == "melt_cushion"]
    fr = FrictionFitter().fit(dry, truth)
    t = truth["friction"]
    assert rel(fr.params["d_c"].value, t["d_c"]["value"]) < 0.06
    assert rel(fr.params["v_t0"].value, t["v_t0"]["value"]) < 0.20
    assert abs(fr.metrics["cylinder_pressure_offset"] - 0.5e5) < 0.05e5
    assert abs(fr.metrics["cylinder_pressure_offset"] - 0.5e5) < 3 * fr.metrics["cylinder_pressure_offset_stderr"]
    assert rel(fr.params["d_v"].value, t["d_v"]["value"]) < 0.06
    assert rel(fr.params["d_q"].value, t["d_q"]["value"]) < 0.20
    # the error bars are honest (they carry the pooled offset's error too), and at this
    # noise 6 % is only about 1.4 of d_v's: a quarter of the samples with four times the
    # variance make them four times those at 1 kHz
    for k in ("d_v", "d_q", "d_c"):
        assert abs(fr.params[k].value - t[k]["value"]) < 3 * fr.params[k].stderr, k
    pu = PumpFitter().fit(dry + cush, truth)
    tp = truth["pump"]
    assert abs(pu.params["dead_time"].value - tp["dead_time"]["value"]) < 2e-3
    assert abs(pu.params["eta_vol0"].value - tp["eta_vol0"]["value"]) < 0.01
    assert rel(pu.params["inertia"].value, tp["inertia"]["value"]) < 0.20
    from imm_ident.models.curves import evaluate_curve
    from imm_ident.models.oil import bulk_modulus

    c = pu.curves["eta_hm"]
    xs = np.linspace(c.x[0], c.x[-1], 50)
    assert c.x[-1] > 1.5e7
    assert np.max(np.abs(evaluate_curve((c.x, c.y, c.interpolation), xs) - evaluate_curve(tp["eta_hm"], xs))) < 0.02
    oil = BulkModulusFitter().fit(dry, truth)
    sl = [oil.extra["supply_line"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    tb = [truth["oil"]["supply_line"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    po = np.linspace(1e6, oil.metrics["p_max"], 50)
    assert np.max(np.abs(bulk_modulus(po, *sl) / bulk_modulus(po, *tb) - 1)) < 0.10
    bm = BulkModulusFitter().fit(cush, truth)
    tb = [truth["polymers"]["PP"]["bulk_modulus"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    got = [bm.extra["bulk_modulus"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    assert rel(got[0], tb[0]) < 0.06
    pg = np.linspace(bm.metrics["p_min"], bm.metrics["p_max"], 50)
    assert np.max(np.abs(polymer_bulk_modulus(pg, *got) / polymer_bulk_modulus(pg, *tb) - 1)) < 0.06


def test_eta_voln_and_motor_friction_at_250_hz(truth, slow_logs):
    """eta_voln within twice its tolerance (it came out 0.7-1.5 points low while the
    Hampel filter cut the corners of the compression steps); the motor friction, which
    the torque's clock and the pump transducer's noise biased by +40 to +57 % (d_v_mot),
    within three of its error bars."""
    from imm_ident.fitters.pump import PumpFitter

    pu = PumpFitter().fit(slow_logs, truth)
    tp = truth["pump"]
    e = pu.params["eta_voln"]
    assert abs(e.value - tp["eta_voln"]["value"]) < 0.01
    assert abs(e.value - tp["eta_voln"]["value"]) < 3 * e.stderr
    for k in ("d_c_mot", "d_v_mot"):
        assert abs(pu.params[k].value - tp[k]["value"]) < 3 * pu.params[k].stderr, k
    assert abs(pu.metrics["pump_pressure_offset"] - 0.6e5) < 3 * pu.metrics["pump_pressure_offset_stderr"]
