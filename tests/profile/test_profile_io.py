"""The profile layer: round trips, PyYAML-proof floats, errors with lines, atomic merging."""

from __future__ import annotations

import hashlib
import math
import os
import shutil
from pathlib import Path

import pytest
import yaml

from imm_ident.errors import BadInput, ProfileError
from imm_ident.profile import (
    ProfileInvalid,
    fits_record,
    load_profile,
    missing_for_simulation,
    read_profile,
    update_profile,
    write_profile,
)
from imm_ident.profile.io import float_text
from tests.helpers.profiles import SERVO, VALVE, comment_lines, same_typed

METRICS = {"rmse": 12.5, "nrmse": 0.0123, "r2": 0.998, "n_samples": 4000}


def pyyaml_agrees(path: Path) -> None:
    """PyYAML (YAML 1.1) reads the file as the same data, floats as floats."""
    same_typed(yaml.safe_load(path.read_text()), read_profile(path))


@pytest.fixture
def servo(tmp_path: Path) -> Path:
    p = tmp_path / "servo.yaml"
    shutil.copy(SERVO, p)
    return p


@pytest.fixture
def valve(tmp_path: Path) -> Path:
    p = tmp_path / "valve.yaml"
    shutil.copy(VALVE, p)
    return p


# --- round trips ---------------------------------------------------------------------


@pytest.mark.parametrize("example", [SERVO, VALVE], ids=["servo", "valve"])
def test_read_write_read_is_byte_identical(example: Path, tmp_path: Path):
    p = tmp_path / example.name
    shutil.copy(example, p)
    data = read_profile(p)
    write_profile(p, data)
    assert p.read_bytes() == example.read_bytes()
    assert read_profile(p) == data


@pytest.mark.parametrize("example", [SERVO, VALVE], ids=["servo", "valve"])
def test_examples_are_valid_complete_and_pyyaml_reads_floats(example: Path):
    data = read_profile(example)
    assert missing_for_simulation(data) == []
    pyyaml_agrees(example)


def test_read_gives_plain_floats_in_file_order():
    data = read_profile(SERVO)
    assert list(data)[:4] == ["schema", "machine", "constants", "friction"]
    sd = data["constants"]["screw_diameter"]
    assert type(sd["value"]) is float and sd["value"] == 0.04
    assert type(data["constants"]["end_stop_position"]["value"]) is float
    assert type(data["pump"]["eta_hm"]["x"]) is list and all(type(v) is float for v in data["pump"]["eta_hm"]["x"])
    assert data["molds"]["A"]["polymer"] == "PP"


def test_load_profile_gives_the_typed_model():
    m = load_profile(VALVE)
    assert type(m).__name__ == "ValveProfile"
    assert m.flow_valve.flow_coefficient.interpolation == "linear"
    assert m.constants.supply_pressure.value == 1.9e7


def test_integer_written_value_reads_as_float_and_is_written_back_as_float(servo: Path):
    text = servo.read_text().replace("moving_mass: {value: 120.0,", "moving_mass: {value: 120,")
    servo.write_text(text)
    data = read_profile(servo)
    assert type(data["constants"]["moving_mass"]["value"]) is float
    write_profile(servo, data)
    assert "moving_mass: {value: 120.0, unit: kg" in servo.read_text()
    pyyaml_agrees(servo)


def test_floats_pyyaml_would_misread_are_respelled(servo: Path):
    text = servo.read_text().replace("value: 2.01325e+7", "value: 2.01325e7").replace("value: 5.0e-12", "value: 5e-12")
    servo.write_text(text)
    with pytest.raises(AssertionError):
        pyyaml_agrees(servo)  # as written by hand: PyYAML reads strings
    write_profile(servo, read_profile(servo))
    out = servo.read_text()
    assert "p_voln: {value: 2.01325e+7," in out and "screw_stiffness: {value: 5.0e-12," in out
    pyyaml_agrees(servo)


@pytest.mark.parametrize("x, text", [(1e-12, "1.0e-12"), (2e7, "2.0e+7"), (1e20, "1.0e+20"), (0.04, "0.04"),
                                     (-1.2566e-05, "-1.2566e-5"), (1.0, "1.0"), (5e-324, "5.0e-324"), (101325.0, "101325.0"),
                                     (2.01325e7, "20132500.0"), (1.2e9, "1.2e+9"), (0.0001, "0.0001"), (1e-5, "1.0e-5"),
                                     (-0.0, "-0.0"), (123.456, "123.456"), (0.1 + 0.2, "0.30000000000000004")])
def test_float_text(x: float, text: str):
    assert float_text(x) == text
    assert yaml.safe_load(text) == x and type(yaml.safe_load(text)) is float


def test_strings_pyyaml_would_misread_are_quoted(tmp_path: Path):
    data = read_profile(VALVE)
    data["machine"]["id"] = "1e5"  # valid id; a float to PyYAML if left plain
    data["friction"]["coulomb_force"] = {"value": 800.0, "unit": "N", "stderr": None, "note": "no", "source": "fit/friction"}
    p = tmp_path / "v.yaml"
    write_profile(p, data)
    assert read_profile(p) == data
    pyyaml_agrees(p)


def test_fresh_file_has_the_layout_of_the_examples(tmp_path: Path):
    data = read_profile(SERVO)
    p = tmp_path / "fresh.yaml"
    write_profile(p, data)
    text = p.read_text()
    assert "  d_c: {value: 1500.0, unit: N, source: given}\n" in text
    assert "    x: [0.0, 2.0e+6, 5.0e+6, 1.0e+7, 1.5e+7, 2.0e+7]\n" in text
    assert "#" not in text
    same_typed(read_profile(p), data)
    pyyaml_agrees(p)


def test_numpy_values_from_a_fitter_are_written_as_plain_floats(servo: Path):
    import numpy as np

    update_profile(servo, ("pump",), {
        "inertia": {"value": np.float64(0.021), "unit": "kg m^2", "stderr": np.float32(0.5), "source": "fit/pump"},
        "eta_hm": {"x": np.array([0.0, 1.0e7]), "y": np.array([0.8, 0.9]), "x_unit": "Pa", "y_unit": "1",
                   "interpolation": "linear", "source": "fit/pump"}},
        fits_record(subsystem="pump", logs=[], metrics={**METRICS, "n_samples": np.int64(12)}))
    text = servo.read_text()
    assert "  inertia: {value: 0.021, unit: kg m^2, stderr: 0.5, source: fit/pump}\n" in text
    assert "    x: [0.0, 1.0e+7]\n    y: [0.8, 0.9]\n" in text
    assert "      n_samples: 12\n" in text
    pyyaml_agrees(servo)


def test_write_refuses_an_invalid_profile_and_leaves_the_file(servo: Path):
    before = servo.read_bytes()
    data = read_profile(servo)
    data["pump"]["eta_vol0"]["value"] = 1.2
    with pytest.raises(ProfileInvalid, match=r"pump\.eta_vol0\.value: 1\.2 is out of range: must be <= 1\.0"):
        write_profile(servo, data)
    assert servo.read_bytes() == before


# --- merging ---------------------------------------------------------------------------


def test_update_replaces_only_the_keys_given_and_keeps_comments(servo: Path, monkeypatch, tmp_path: Path):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    log = tmp_path / "dry_run.csv"
    log.write_text("t,x\n0,1\n")
    before = servo.read_text()
    new = {"d_c": {"value": 1480.5, "unit": "N", "stderr": 11.25, "source": "fit/friction"},
           "v_t0": {"value": 0.0079, "unit": "m/s", "stderr": None, "note": "at a bound", "source": "fit/friction"}}
    update_profile(servo, ("friction",), new, fits_record(subsystem="friction", logs=[log], method="lmfit leastsq",
                                                          metrics=METRICS, warnings=["only 3 strokes"]))
    after = servo.read_text()
    assert comment_lines(after) == comment_lines(before)
    old_lines, new_lines = before.splitlines(), after.splitlines()
    changed = [(a, b) for a, b in zip(old_lines, new_lines) if a != b]
    assert changed == [
        ("  d_c: {value: 1500.0, unit: N, source: given}", "  d_c: {value: 1480.5, unit: N, stderr: 11.25, source: fit/friction}"),
        ("  v_t0: {value: 0.008, unit: m/s, source: given}",
         "  v_t0: {value: 0.0079, unit: m/s, stderr: null, note: at a bound, source: fit/friction}"),
        ("fits: []", "fits:"),
    ]
    data = read_profile(servo)
    assert data["friction"]["d_v"] == {"value": 4000.0, "unit": "N s/m", "source": "given"}
    assert data["friction"]["d_c"] == new["d_c"]
    rec = data["fits"][0]
    assert rec["subsystem"] == "friction" and rec["created"] == "2023-11-14T22:13:20Z"
    assert rec["logs"] == [{"path": str(log), "sha256": hashlib.sha256(log.read_bytes()).hexdigest()}]
    assert rec["metrics"]["n_samples"] == 4000 and type(rec["metrics"]["n_samples"]) is int
    assert rec["tool"].startswith("imm-ident ")
    pyyaml_agrees(servo)


def test_update_twice_with_source_date_epoch_is_reproducible(servo: Path, tmp_path: Path, monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1800000000")
    other = tmp_path / "other.yaml"
    shutil.copy(servo, other)
    for p in (servo, other):
        rec = fits_record(subsystem="pump", logs=[SERVO], method="m", metrics=METRICS)
        update_profile(p, ("pump",), {"dead_time": {"value": 0.0041, "unit": "s", "stderr": 1.0e-4, "source": "fit/pump"}}, rec)
    assert servo.read_bytes() == other.read_bytes()


def test_update_adds_new_entries_of_a_nested_section(servo: Path):
    poly = {"flow_index": {"value": 0.4, "unit": "1", "stderr": 0.01, "source": "fit/flow_index"}}
    update_profile(servo, ("polymers", "PE"), poly, fits_record(subsystem="flow_index", logs=[], metrics=METRICS))
    update_profile(servo, ("polymers", "PP"), {"screw_stiffness": {"value": 6.0e-12, "unit": "m/Pa", "stderr": 1.0e-13,
                                                                   "source": "fit/bulk_modulus"}})
    data = read_profile(servo)
    assert list(data["polymers"]) == ["PP", "PE"]
    assert data["polymers"]["PE"] == poly
    pp = data["polymers"]["PP"]
    assert pp["screw_stiffness"]["value"] == 6.0e-12 and pp["flow_index"]["value"] == 0.35
    assert list(pp) == ["flow_index", "bulk_modulus", "screw_stiffness", "screw_friction", "melt_temperature", "tait"]
    assert len(data["fits"]) == 1 and data["molds"] == read_profile(SERVO)["molds"]
    pyyaml_agrees(servo)


def test_update_creates_a_missing_section_before_fits(tmp_path: Path):
    start = {"schema": "imm-ident/profile/1", "machine": {"id": "m1", "drive": "valve"},
             "constants": read_profile(VALVE)["constants"], "fits": []}
    p = tmp_path / "start.yaml"
    write_profile(p, start)
    curve = {"x": [0.844, 4.5, 9.91], "y": [1.07e6, 8.0e6, 1.75e7], "x_unit": "V", "y_unit": "Pa",
             "y_stderr": [1.0e4, 2.0e4, 3.0e4], "interpolation": "linear", "source": "fit/relief_valve"}
    update_profile(p, ("relief_valve",), {"calibration": curve}, fits_record(subsystem="relief_valve", logs=[], metrics=METRICS))
    data = read_profile(p)
    assert list(data) == ["schema", "machine", "constants", "relief_valve", "fits"]
    assert data["relief_valve"]["calibration"] == curve
    assert "    y_stderr: [1.0e+4, 2.0e+4, 3.0e+4]\n" in p.read_text()
    pyyaml_agrees(p)


def test_update_that_would_break_the_profile_leaves_it(servo: Path):
    before = servo.read_bytes()
    with pytest.raises(ProfileInvalid, match=r"friction\.d_c\.unit: wrong unit 'kN': expected 'N'"):
        update_profile(servo, ("friction",), {"d_c": {"value": 1.5, "unit": "kN", "stderr": 0.1, "source": "fit/friction"}},
                       fits_record(subsystem="friction", logs=[], metrics=METRICS))
    with pytest.raises(ProfileInvalid, match=r"fits\[0\]\.metrics: .*metrics need rmse"):
        update_profile(servo, ("friction",), {}, fits_record(subsystem="friction", logs=[], metrics={"n": 1}))
    assert servo.read_bytes() == before


def test_update_refuses_a_malformed_existing_profile(servo: Path):
    servo.write_text(servo.read_text().replace("d_q:", "d_qq:"))
    before = servo.read_bytes()
    with pytest.raises(ProfileInvalid, match=r"line 39: friction\.d_qq: unknown key 'd_qq'"):
        update_profile(servo, ("friction",), {"d_c": {"value": 1.0, "unit": "N", "stderr": 0.1, "source": "fit/friction"}})
    assert servo.read_bytes() == before


def test_interrupted_write_leaves_the_old_profile(servo: Path, monkeypatch):
    before = servo.read_bytes()

    def crash(src, dst):
        raise OSError("simulated crash between write and rename")

    monkeypatch.setattr(os, "replace", crash)
    with pytest.raises(OSError, match="simulated crash"):
        update_profile(servo, ("friction",), {"d_c": {"value": 1.0, "unit": "N", "stderr": 0.1, "source": "fit/friction"}},
                       fits_record(subsystem="friction", logs=[], metrics=METRICS))
    monkeypatch.undo()
    assert servo.read_bytes() == before
    assert sorted(q.name for q in servo.parent.iterdir()) == ["servo.yaml"]  # no temp file left
    assert read_profile(servo)["friction"]["d_c"]["value"] == 1500.0


def test_interrupted_whole_write_leaves_the_old_profile(servo: Path, monkeypatch):
    before = servo.read_bytes()
    data = read_profile(servo)
    data["friction"]["d_c"]["value"] = 1.0

    def crash(fd):
        raise OSError("disk full")

    monkeypatch.setattr(os, "fsync", crash)
    with pytest.raises(OSError, match="disk full"):
        write_profile(servo, data)
    monkeypatch.undo()
    assert servo.read_bytes() == before
    assert sorted(q.name for q in servo.parent.iterdir()) == ["servo.yaml"]


def test_update_of_a_missing_profile_is_an_error(tmp_path: Path):
    with pytest.raises(ProfileError, match="no such profile"):
        update_profile(tmp_path / "none.yaml", ("friction",), {})
    assert not (tmp_path / "none.yaml").exists()


def test_write_drops_keys_not_given_and_keeps_the_other_comments(servo: Path):
    data = read_profile(servo)
    del data["molds"]["B"]
    del data["polymers"]["PP"]["tait"]
    before = servo.read_text()
    write_profile(servo, data)
    after = servo.read_text()
    assert "  B:\n" not in after and "tait:" not in after and "b1:" not in after
    kept = [c for c in comment_lines(before) if "two-domain Tait" not in c and "constant wall thickness" not in c
            and "longer, narrower" not in c]
    assert comment_lines(after) == kept
    assert read_profile(servo) == data


def test_tags_in_lists_and_keys_name_their_path(servo: Path):
    text = servo.read_text().replace("y: [0.70, 0.80,", "y: [0.70, !!float 0.80,").replace("  d_v: {value", "  !k d_v: {value")
    servo.write_text(text)
    with pytest.raises(ProfileInvalid) as info:
        read_profile(servo)
    assert [(i.key, i.line) for i in info.value.issues] == [("friction.d_v", 38), ("pump.eta_hm.y[1]", 49)]


def test_yaml_1_1_directive_is_refused(servo: Path):
    servo.write_text("%YAML 1.1\n---\n" + servo.read_text())
    with pytest.raises(ProfileInvalid, match="a %YAML 1.1 directive"):
        read_profile(servo)


def test_write_keeps_file_mode_and_symlink(servo: Path, tmp_path: Path):
    os.chmod(servo, 0o640)
    link = tmp_path / "link.yaml"
    link.symlink_to(servo)
    update_profile(link, ("friction",), {"d_c": {"value": 1.0, "unit": "N", "stderr": 0.1, "source": "fit/friction"}})
    assert link.is_symlink() and os.stat(servo).st_mode & 0o777 == 0o640
    assert read_profile(servo)["friction"]["d_c"]["value"] == 1.0


def test_fits_record(tmp_path: Path, monkeypatch):
    import numpy as np

    monkeypatch.setenv("SOURCE_DATE_EPOCH", "0")
    log = tmp_path / "a.mcap"
    log.write_bytes(b"abc")
    rec = fits_record(subsystem="pump", logs=[log], method="lmfit", metrics={"rmse": np.float64(0.5), "n_samples": np.int64(7)},
                      warnings=("w",))
    assert rec["logs"] == [{"path": str(log), "sha256": "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"}]
    assert rec["created"] == "1970-01-01T00:00:00Z"
    assert type(rec["metrics"]["rmse"]) is float and type(rec["metrics"]["n_samples"]) is int
    assert rec["warnings"] == ["w"] and rec["method"] == "lmfit"
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "soon")
    with pytest.raises(BadInput, match="SOURCE_DATE_EPOCH"):
        fits_record(subsystem="pump", logs=[log])
    monkeypatch.delenv("SOURCE_DATE_EPOCH")
    with pytest.raises(BadInput, match="cannot read log"):
        fits_record(subsystem="pump", logs=[tmp_path / "missing.mcap"])


# --- bad profiles: each class names the key path and the line ----------------------------

BAD = [
    # (what, replace this, by that, key path, line of the error - line where `by that` starts, message part)
    ("unknown key", "  d_q: {value", "  d_qx: {value", "friction.d_qx", 0, "unknown key 'd_qx' (did you mean 'd_q'?)"),
    ("unknown section", "friction:\n", "frictions:\n", "frictions", 0, "unknown key 'frictions'"),
    ("unknown key in a parameter", "d_c: {value: 1500.0, unit: N,", "d_c: {value: 1500.0, unit: N, err: 1.0,",
     "friction.d_c.err", 0, "unknown key 'err'"),
    ("missing unit", "d_c: {value: 1500.0, unit: N,", "d_c: {value: 1500.0,", "friction.d_c.unit", 0,
     "missing unit (expected 'N')"),
    ("wrong unit", "wetted_length: {value: 0.80, unit: m,", "wetted_length: {value: 0.80, unit: mm,",
     "constants.wetted_length.unit", 0, "wrong unit 'mm': expected 'm'"),
    ("wrong curve unit", "    y_unit: '1'\n    interpolation: pchip", "    y_unit: '%'\n    interpolation: pchip",
     "pump.eta_hm.y_unit", 0, "wrong y_unit '%': expected '1'"),
    ("efficiency above 1", "eta_voln: {value: 0.93,", "eta_voln: {value: 1.03,", "pump.eta_voln.value", 0,
     "1.03 is out of range: must be <= 1.0"),
    ("efficiency curve at 0", "y: [0.70, 0.80,", "y: [0.0, 0.80,", "pump.eta_hm.y[0]", 0, "must be > 0.0"),
    ("negative bulk modulus", "beta0: {value: 1.2e+9,", "beta0: {value: -1.2e+9,", "oil.cylinder.beta0.value", 0,
     "-1200000000.0 is out of range: must be > 0.0"),
    ("flow index", "flow_index: {value: 0.35,", "flow_index: {value: 1.5,", "polymers.PP.flow_index.value", 0,
     "must be < 1.5"),
    ("negative volume", "cylinder_volume_at_zero: {value: 1.4e-3,", "cylinder_volume_at_zero: {value: -1.4e-3,",
     "constants.cylinder_volume_at_zero.value", 0, "must be > 0.0"),
    ("zero mass", "moving_mass: {value: 120.0,", "moving_mass: {value: 0.0,", "constants.moving_mass.value", 0, "must be > 0.0"),
    ("curve x not increasing", "x: [0.0, 2.0e+6, 5.0e+6, 1.0e+7,", "x: [0.0, 2.0e+6, 1.0e+7, 5.0e+6,", "pump.eta_hm.x", 0,
     "x must increase strictly: x[3] = 5000000.0 after x[2] = 10000000.0"),
    ("curve lengths", "y: [0.70, 0.80, 0.86,", "y: [0.80, 0.86,", "pump.eta_hm.y", 0, "y has 5 values for 6 x values"),
    ("interpolation", "interpolation: pchip\n    source: given\n  # servo", "interpolation: cubic\n    source: given\n  # servo",
     "pump.eta_hm.interpolation", 0, "'cubic' is not allowed: expected 'linear' or 'pchip'"),
    ("stderr null without note", "d_c: {value: 1500.0, unit: N, source: given}", "d_c: {value: 1500.0, unit: N, stderr: null}",
     "friction.d_c.stderr", 0, "stderr is null without a note"),
    ("fitted without stderr", "d_c: {value: 1500.0, unit: N, source: given}", "d_c: {value: 1500.0, unit: N, source: fit/friction}",
     "friction.d_c.value", 0, "a fitted parameter needs stderr"),
    ("bad source", "d_c: {value: 1500.0, unit: N, source: given}", "d_c: {value: 1500.0, unit: N, source: guessed}",
     "friction.d_c.source", 0, "'guessed' does not match"),
    ("text for a number", "d_c: {value: 1500.0,", "d_c: {value: lots,", "friction.d_c.value", 0, "expected a number, got 'lots'"),
    ("infinite value", "d_c: {value: 1500.0,", "d_c: {value: .inf,", "friction.d_c.value", 0, "not a finite number"),
    ("fill order", "fill_end: {value: 0.0232,", "fill_end: {value: 0.0600,", "molds.A.fill_end", 0, "must lie below fill_start"),
    ("vapour order", "vapour_pressure_lower: {value: 2.0e+3,", "vapour_pressure_lower: {value: 3.0e+4,",
     "oil.vapour_pressure_lower", 0, "must be below vapour_pressure_upper"),
    ("valve key on a servo machine", "  d_q: {value", "  coulomb_force: {value", "friction.coulomb_force", 0, "unknown key"),
    ("float tag", "d_c: {value: 1500.0,", "d_c: {value: !!float 1500,", "friction.d_c.value", 0, "a YAML tag (tag:yaml.org,2002:float)"),
    ("local tag", "d_c: {value: 1500.0,", "d_c: {value: !pint 1500.0,", "friction.d_c.value", 0, "a YAML tag (!pint)"),
    ("python tag", "d_c: {value: 1500.0,", "d_c: {value: !!python/object:os.system 1,", "friction.d_c.value", 0, "a YAML tag"),
    ("anchor", "d_c: {value: 1500.0,", "d_c: &dc {value: 1500.0,", "friction.d_c", 0, "an anchor (&dc)"),
    ("alias", "  v_t0: {value: 0.008, unit: m/s, source: given}", "  v_t0: *dc", "friction.v_t0", 0, "an alias (*dc)"),
    ("duplicate key", "  v_t0: {value: 0.008, unit: m/s, source: given}",
     "  v_t0: {value: 0.008, unit: m/s, source: given}\n  d_c: {value: 1.0, unit: N}", "", 1, "duplicate key \"d_c\""),
    ("syntax error", "d_c: {value: 1500.0, unit: N, source: given}", "d_c: {value: 1500.0, unit: N, source: given", "", 1,
     "YAML:"),
    ("not a mapping", "d_c: {value: 1500.0, unit: N, source: given}", "d_c: [1500.0, N]", "friction.d_c", 0,
     "expected a mapping, got a list"),
    ("null parameter", "d_c: {value: 1500.0, unit: N, source: given}", "d_c: null", "friction.d_c", 0,
     "expected a mapping, got None"),
    ("empty section", "friction:\n  # cylinder seal friction of a 100 t unit: 1.5 kN breakaway, about 2.3 kN at 150 mm/s\n"
     "  d_v: {value: 4000.0, unit: N s/m, source: given}\n  d_q: {value: 8000.0, unit: N s^2/m^2, source: given}\n"
     "  d_c: {value: 1500.0, unit: N, source: given}\n  v_t0: {value: 0.008, unit: m/s, source: given}\n", "friction:\n",
     "friction", 0, "expected a mapping, got None"),
    ("scalar for a parameter", "d_c: {value: 1500.0, unit: N, source: given}", "d_c: 1500.0", "friction.d_c", 0,
     "expected a mapping, got 1500.0 (a parameter is {value: ..., unit: ...})"),
    ("unknown drive", "drive: servo_pump", "drive: servo", "machine.drive", 0, "unknown drive 'servo' (servo_pump or valve)"),
    ("unknown schema", "schema: imm-ident/profile/1", "schema: imm-ident/profile/2", "schema", 0, "unknown schema"),
    ("second document", "fits: []", "fits: []\n---\nfits: []", "", 1, "more than one YAML document"),
    ("number as key", "  B:\n", "  7:\n", "molds.7", 0, "key 7 must be text"),
]


@pytest.mark.parametrize("what, old, new, key, offset, msg", BAD, ids=[b[0] for b in BAD])
def test_bad_profile_names_key_and_line(servo: Path, what, old, new, key, offset, msg):
    text = servo.read_text()
    assert text.count(old) == 1, f"test setup: {old!r} found {text.count(old)} times"
    line = text[: text.index(old)].count("\n") + 1 + new[: len(new) - len(new.lstrip("\n"))].count("\n") + offset
    servo.write_text(text.replace(old, new))
    with pytest.raises(ProfileInvalid) as info:
        read_profile(servo)
    exc = info.value
    assert isinstance(exc, ProfileError) and exc.exit_code == 2
    first = exc.issues[0]
    assert (first.key, first.line) == (key, line), str(exc)
    assert msg in first.message, str(exc)
    assert str(exc).startswith(f"{servo}: line {line}: ")
    assert "\n" not in str(exc)


def test_block_list_item_error_names_its_own_line(servo: Path):
    text = servo.read_text().replace("    y: [0.70, 0.80, 0.86, 0.90, 0.91, 0.915]\n",
                                     "    y:\n      - 0.70\n      - 0.80\n      - 1.86\n      - 0.90\n      - 0.91\n      - 0.915\n")
    servo.write_text(text)
    with pytest.raises(ProfileInvalid) as info:
        read_profile(servo)
    assert (info.value.key, info.value.line) == ("pump.eta_hm.y[2]", 52)


def test_every_error_is_reported_in_line_order(servo: Path):
    text = servo.read_text().replace("unit: m^3/rev", "unit: m^3").replace("d_v_mot:", "d_w_mot:")
    servo.write_text(text.replace("beta1: {value: 10.0, unit: '1'", "beta1: {value: 10.0, unit: '2'"))
    with pytest.raises(ProfileInvalid) as info:
        read_profile(servo)
    got = [(i.key, i.line) for i in info.value.issues]
    assert got == [("constants.pump_displacement.unit", 21), ("pump.d_w_mot", 57), ("polymers.PP.bulk_modulus.beta1.unit", 81)]
    assert str(info.value).endswith("(and 2 more)")


def test_missing_and_unreadable_files(tmp_path: Path):
    with pytest.raises(ProfileError, match="no such profile"):
        read_profile(tmp_path / "nope.yaml")
    (tmp_path / "empty.yaml").write_text("# nothing\n")
    with pytest.raises(ProfileInvalid, match="empty profile"):
        read_profile(tmp_path / "empty.yaml")
    (tmp_path / "list.yaml").write_text("- 1\n")
    with pytest.raises(ProfileInvalid, match="top level must be a mapping"):
        read_profile(tmp_path / "list.yaml")
    (tmp_path / "latin1.yaml").write_bytes(b"schema: imm-ident/profile/1\nmachine: {id: \xe9}\n")
    with pytest.raises(ProfileInvalid, match="line 2: not UTF-8"):
        read_profile(tmp_path / "latin1.yaml")


# --- completeness for a simulator --------------------------------------------------------


def test_missing_for_simulation_servo():
    data = read_profile(SERVO)
    del data["pump"]["eta_hm"]
    del data["oil"]["supply_line"]["beta2"]
    data["molds"]["B"]["polymer"] = "PE"
    del data["molds"]["A"]["fill_end"]
    del data["polymers"]["PP"]["screw_friction"]
    assert missing_for_simulation(data) == [
        "pump.eta_hm",
        "oil.supply_line.beta2",
        "molds.A.fill_end (or pressure_limit, Remark 4)",
        "molds.B.polymer: 'PE' is not in polymers",
        "polymers.PP.screw_friction",
    ]
    data["molds"]["A"]["pressure_limit"] = {"value": 1.0e8, "unit": "Pa"}
    assert "molds.A.fill_end (or pressure_limit, Remark 4)" not in missing_for_simulation(data)


def test_missing_for_simulation_valve():
    data = read_profile(VALVE)
    del data["relief_valve"]
    del data["constants"]["line_volume"]
    assert missing_for_simulation(data) == ["constants.line_volume", "relief_valve (the whole section)"]


def test_starting_profile_is_valid_but_incomplete(tmp_path: Path):
    p = tmp_path / "start.yaml"
    write_profile(p, {"schema": "imm-ident/profile/1", "machine": {"id": "m", "drive": "servo_pump"},
                      "constants": read_profile(SERVO)["constants"]})
    gaps = missing_for_simulation(read_profile(p))
    assert gaps == ["friction (the whole section)", "pump (the whole section)", "oil (the whole section)"]


def test_nan_metric_survives(tmp_path: Path, servo: Path):
    rec = fits_record(subsystem="friction", logs=[], metrics={**METRICS, "r2": math.nan})
    update_profile(servo, ("friction",), {}, rec)
    assert math.isnan(read_profile(servo)["fits"][0]["metrics"]["r2"])
    assert math.isnan(yaml.safe_load(servo.read_text())["fits"][0]["metrics"]["r2"])


def test_a_fits_record_keeps_the_correlations_by_key_path(servo: Path):
    rec = fits_record(subsystem="friction", logs=[], metrics=METRICS,
                      correlations={"friction.d_v:friction.d_q": -0.93, "friction.d_c:friction.v_t0": 0.5})
    update_profile(servo, ("friction",), {}, rec)
    assert read_profile(servo)["fits"][-1]["correlations"] == {"friction.d_v:friction.d_q": -0.93,
                                                               "friction.d_c:friction.v_t0": 0.5}
    assert "correlations" not in fits_record(subsystem="friction", logs=[], metrics=METRICS, correlations={})
    text = servo.read_text()
    servo.write_text(text.replace("-0.93", "-1.5"))  # no correlation
    with pytest.raises(ProfileError, match="correlations"):
        read_profile(servo)
