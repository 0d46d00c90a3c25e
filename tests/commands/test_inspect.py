"""`imm-ident inspect`: the table, --json, --map, and bad input (exit 2).

Every case runs through the CLI entry point (`imm_ident.cli.main`, the exception-to-exit-code
mapping included); the table and three bad inputs also through a real `python -m imm_ident`
subprocess.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from imm_ident.logs import Channel, Log, write_log


def _dry_run(tmp_path, suffix=".mcap", **kw):
    # two injection strokes at -50 mm/s and a pull-back, 1 kHz
    t = np.arange(0, 3.0, 0.001)
    v = np.where(t < 1.0, -0.05, np.where(t < 1.5, 0.0, np.where(t < 2.2, 0.04, -0.03)))
    x = 0.15 + np.concatenate(([0.0], np.cumsum(v[1:] * np.diff(t))))
    ch = {
        "screw_position": Channel("screw_position", t, x),
        "screw_velocity": Channel("screw_velocity", t, v),
        "cylinder_pressure": Channel("cylinder_pressure", t, 2e6 * (v < 0)),
    }
    log = Log(None, "memory", {"experiment": "dry_run", "machine": "demo-servo-01"}, ch)
    return write_log(tmp_path / f"dry{suffix}", log, **kw)


def test_inspect_table(run_cli, tmp_path):
    p = _dry_run(tmp_path, units={"cylinder_pressure": "bar"})
    r = run_cli("inspect", p)
    assert r.returncode == 0, r.stderr
    out = r.stdout
    assert "mcap (json), 3 channels, duration 2.999 s" in out
    assert "experiment=dry_run, machine=demo-servo-01" in out
    line = next(s for s in out.splitlines() if s.strip().startswith("cylinder_pressure"))
    assert "/injection_unit/cylinder_pressure" in line and " bar " in line and " 3000 " in line
    assert "2e+06" in line  # max in SI (Pa)
    assert "segments found: 2 injection strokes, 1 pull-back" in out


def test_inspect_json_and_counts(tmp_path, cli):
    p = tmp_path / "gappy.csv"
    rows = [f"{t:.3f},{'NaN' if i == 5 else i}" for i, t in enumerate(np.r_[np.arange(0, 1, 0.01), np.arange(2, 3, 0.01)])]
    rows.insert(10, rows[9])  # one duplicate row
    p.write_text("# experiment: dry_run\n# machine: m\ntime [s],pump_speed [rpm]\n" + "\n".join(rows) + "\n")
    r = cli("inspect", p, "--json")
    assert r.returncode == 0, r.stderr
    rec = json.loads(r.stdout)["logs"][0]
    assert rec["format"].startswith("csv")
    c = rec["channels"][0]
    assert c["name"] == "pump_speed" and c["unit"] == "rpm" and c["source"] == "pump_speed [rpm]"
    # gaps: the 1 s hole, and the step over the dropped NaN sample
    assert (c["nan"], c["duplicates"], c["gaps"]) == (1, 1, 2)
    assert c["samples"] == 199
    assert c["rate_hz"] == pytest.approx(100.0)
    assert c["max_si"] == pytest.approx(199 / 60)
    assert any("NaN" in w for w in rec["warnings"])


def test_inspect_with_map(tmp_path, cli):
    p = _dry_run(tmp_path, suffix=".csv", rename={"cylinder_pressure": "P_ist"}, units={"cylinder_pressure": "bar"})
    m = tmp_path / "m.yaml"
    m.write_text("channels:\n  cylinder_pressure: {source: P_ist, unit: bar}\n")
    r = cli("inspect", p, "--map", m, "--json")
    assert r.returncode == 0, r.stderr
    names = [c["name"] for c in json.loads(r.stdout)["logs"][0]["channels"]]
    assert "cylinder_pressure" in names and "P_ist" not in names


def _mcap_bytes(tmp_path):
    return _dry_run(tmp_path).read_bytes()


@pytest.mark.parametrize(
    "name, content, message",
    [
        ("empty.mcap", b"", "empty file"),
        ("empty.csv", b"", "empty file"),
        ("cut.mcap", "truncate", "truncated or corrupt MCAP"),
        ("junk.mcap", b"\x89MCAP0\r\n" + b"\x07" * 300, "truncated or corrupt MCAP"),
        ("notime.csv", b"pressure [bar],x\n1,2\n", "no time column"),
        ("unit.csv", b"time [s],cylinder_pressure [barr]\n0,1\n", "channel 'cylinder_pressure': unknown unit 'barr'"),
        ("kind.csv", b"time [s],screw_position [bar]\n0,1\n", "unit 'bar' is a pressure unit"),
        ("back.csv", b"time [s],pump_speed\n0,1\n1,2\n0.5,3\n", "line 4: time goes backwards"),
        ("nans.csv", b"time [s],pump_speed\n0,nan\n1,nan\n2,3\n", "2 of 3 samples are NaN"),
        ("missing.csv", None, "no such file"),
    ],
)
def test_bad_input_is_one_line_exit_2(tmp_path, cli, name, content, message):
    p = tmp_path / name
    if content == "truncate":
        data = _mcap_bytes(tmp_path)
        p.write_bytes(data[: len(data) // 2])
    elif content is not None:
        p.write_bytes(content)
    r = cli("inspect", p)
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert message in r.stderr
    assert str(p) in r.stderr
    assert "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_map_naming_missing_source_exit_2(tmp_path, cli):
    p = _dry_run(tmp_path)
    m = tmp_path / "m.yaml"
    m.write_text("channels:\n  pump_speed: {source: /pump/rpm, unit: rpm}\n")
    r = cli("inspect", p, "--map", m)
    assert r.returncode == 2
    assert "names source '/pump/rpm' for 'pump_speed'" in r.stderr


def test_bad_input_through_a_real_subprocess(run_cli, tmp_path):
    data = _mcap_bytes(tmp_path)
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: len(data) // 2])
    notime = tmp_path / "notime.csv"
    notime.write_bytes(b"pressure [bar],x\n1,2\n")
    unit = tmp_path / "unit.csv"
    unit.write_bytes(b"time [s],cylinder_pressure [barr]\n0,1\n")
    for p, message in ((cut, "truncated or corrupt MCAP"), (notime, "no time column"), (unit, "unknown unit 'barr'")):
        r = run_cli("inspect", p)
        assert r.returncode == 2, (p, r.stdout, r.stderr)
        assert message in r.stderr and str(p) in r.stderr
        assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
