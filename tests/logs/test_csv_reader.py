"""CSV logs in both dialects, written by hand and by `write_log`, read back in SI."""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.errors import LogError
from imm_ident.logs import Channel, Log, read_log, write_log


def _rows(n=50):
    t = np.arange(n) * 0.002
    x_mm = 100.0 - 10.0 * t
    p_bar = 20.0 + np.sin(t)
    return t, x_mm, p_bar


def test_comma_point_dialect_with_metadata_lines(tmp_path):
    t, x, pb = _rows()
    lines = ["# experiment: injection", "# machine: demo-servo-01", "# mold: A", "# polymer: PP",
             "time [s],screw_position [mm],cylinder_pressure [bar],pump_speed"]
    lines += [f"{float(a)!r},{float(b)!r},{float(c)!r},{5.0}" for a, b, c in zip(t, x, pb)]
    p = tmp_path / "inj.csv"
    p.write_text("\n".join(lines) + "\n")
    log = read_log(p)
    assert log.metadata == {"experiment": "injection", "machine": "demo-servo-01", "mold": "A", "polymer": "PP"}
    assert log.mold == "A"
    np.testing.assert_allclose(log["screw_position"].values, x * 1e-3, rtol=1e-14)
    np.testing.assert_allclose(log["cylinder_pressure"].values, pb * 1e5, rtol=1e-14)
    np.testing.assert_array_equal(log["pump_speed"].values, 5.0)  # no unit: SI
    np.testing.assert_allclose(log["cylinder_pressure"].t, t, atol=1e-15)
    assert log["cylinder_pressure"].source == "cylinder_pressure [bar]"
    assert log.format.startswith("csv (sep ','")


def test_semicolon_decimal_comma_dialect_with_ms_time(tmp_path):
    t, x, pb = _rows()
    lines = ["# experiment: dry_run", "time [ms];screw_position [mm];cylinder_pressure [bar]"]
    lines += [f"{1000 * a:.3f};{b:.6f};{c:.9f}".replace(".", ",") for a, b, c in zip(t, x, pb)]
    p = tmp_path / "eu.csv"
    p.write_text("\r\n".join(lines) + "\r\n")
    log = read_log(p)
    assert "decimal ','" in log.format
    np.testing.assert_allclose(log["screw_position"].values, x * 1e-3, rtol=1e-9)
    np.testing.assert_allclose(log["cylinder_pressure"].values, pb * 1e5, rtol=1e-9)
    np.testing.assert_allclose(log["screw_position"].t, t, atol=1e-9)


def test_time_relative_to_first_row(tmp_path):
    p = tmp_path / "offset.csv"
    p.write_text("time [s],pump_speed [rpm]\n10.5,60\n10.6,120\n10.7,180\n")
    log = read_log(p)
    np.testing.assert_allclose(log["pump_speed"].t, [0.0, 0.1, 0.2], atol=1e-12)
    np.testing.assert_allclose(log["pump_speed"].values, [1.0, 2.0, 3.0])
    assert log.t0_ns == 10_500_000_000


@pytest.mark.parametrize("dialect", [{}, {"sep": ";", "decimal": ","}])
def test_write_log_csv_round_trip(tmp_path, dialect):
    n = 300
    t = np.arange(n) / 1000.0
    src = Log(None, "memory", {"experiment": "relief_valve_steps", "machine": "demo-valve-01"}, {
        "line_pressure": Channel("line_pressure", t, 3e6 + 1e4 * np.cos(t)),
        "relief_valve_voltage": Channel("relief_valve_voltage", t, np.round(t * 10) / 3),
        "screw_position": Channel("screw_position", t[::5], 0.05 + 0 * t[::5]),  # slower channel
        "melt_temperature": Channel("melt_temperature", t[::50], 480.0 + t[::50]),
    })
    units = {"line_pressure": "bar", "screw_position": "mm", "melt_temperature": "degC", "time": "ms"}
    p = write_log(tmp_path / "rt.csv", src, units=units, **dialect)
    text = p.read_text()
    assert text.startswith("# experiment: relief_valve_steps\n# machine: demo-valve-01\n")
    sep = dialect.get("sep", ",")
    assert text.splitlines()[2].split(sep)[:2] == ["time [ms]", "line_pressure [bar]"]
    back = read_log(p)
    assert back.metadata == src.metadata
    assert back.warnings == []
    for name, ch in src.channels.items():
        assert len(back[name]) == len(ch), name  # blank cells are "no sample", not NaN
        np.testing.assert_allclose(back[name].values, ch.values, rtol=1e-12, err_msg=name)
        np.testing.assert_allclose(back[name].t, ch.t, atol=1e-12, err_msg=name)


def test_vendor_export_with_time_column_named_by_the_map(tmp_path):
    p = tmp_path / "press7.csv"
    p.write_text(
        "Cycle;Zeitstempel [ms];Injection1.sv_rActPressure [bar];Injection1.sv_rScrewVelocity [mm/s]\n"
        "1;0;10,5;-20\n1;10;11,0;-21\n1;20;11,5;-22\n"
    )
    cmap = tmp_path / "map.yaml"
    cmap.write_text(
        "time: {source: Zeitstempel, unit: ms}\n"
        "channels:\n"
        "  cylinder_pressure: {source: Injection1.sv_rActPressure, unit: bar}\n"
        "  screw_velocity: {source: 'Injection1.sv_rScrewVelocity [mm/s]', unit: mm/s, scale: -1}\n"
        "metadata: {experiment: dry_run, machine: press-7}\n"
    )
    log = read_log(p, channel_map=cmap)
    np.testing.assert_allclose(log["cylinder_pressure"].values, [10.5e5, 11.0e5, 11.5e5])
    np.testing.assert_allclose(log["screw_velocity"].values, [0.020, 0.021, 0.022])
    np.testing.assert_allclose(log["screw_velocity"].t, [0.0, 0.01, 0.02])
    assert log.experiment == "dry_run" and log.machine == "press-7"
    assert "Cycle" in log  # an unmapped column is kept under its own name


def test_a_few_nan_texts_are_dropped_with_a_warning(tmp_path):
    rows = [f"{i * 0.01!r},{'NaN' if i == 17 else i}" for i in range(200)]
    p = tmp_path / "nan.csv"
    p.write_text("time [s],pump_speed [rev/s]\n" + "\n".join(rows) + "\n")
    log = read_log(p)
    assert len(log["pump_speed"]) == 199
    assert log.quality["pump_speed"]["nan"] == 1
    assert any("'pump_speed': dropped 1 NaN sample of 200" in w for w in log.warnings)


def test_many_nans_are_an_error_naming_the_line(tmp_path):
    rows = [f"{i * 0.01!r},{'nan' if i % 4 == 1 else i}" for i in range(40)]
    p = tmp_path / "nan.csv"
    p.write_text("# experiment: dry_run\ntime [s],pump_speed\n" + "\n".join(rows) + "\n")
    with pytest.raises(LogError, match=r"channel 'pump_speed': 10 of 40 samples are NaN \(first at line 4\)"):
        read_log(p)


def test_duplicate_time_rows_are_dropped_with_a_warning(tmp_path):
    rows = ["0,1", "0.1,2", "0.1,2", "0.2,3"] + [f"{0.3 + 0.1 * i:.1f},{i}" for i in range(40)]
    p = tmp_path / "dup.csv"
    p.write_text("time [s],pump_speed\n" + "\n".join(rows) + "\n")
    log = read_log(p)
    assert len(log["pump_speed"]) == 43
    assert log.quality["pump_speed"]["duplicates"] == 1
    assert [w for w in log.warnings if "duplicate" in w] == [
        "time: dropped 1 row with a duplicate time stamp (kept the first of each, first at line 4)"
    ]


def test_many_duplicate_rows_are_an_error(tmp_path):
    rows = [f"{(i // 2) * 0.1:.1f},{i}" for i in range(40)]
    p = tmp_path / "dup.csv"
    p.write_text("time [s],pump_speed\n" + "\n".join(rows) + "\n")
    with pytest.raises(LogError, match=r"line 3: 20 of 40 rows repeat the time stamp"):
        read_log(p)


def test_nan_line_numbers_after_dropped_duplicates(tmp_path):
    rows = ["0,1", "0,1"] + [f"{0.1 * i:.1f},{'nan' if i % 3 == 0 else i}" for i in range(1, 40)]
    p = tmp_path / "dupnan.csv"
    p.write_text("time [s],pump_speed\n" + "\n".join(rows) + "\n")
    with pytest.raises(LogError, match=r"13 of 40 samples are NaN \(first at line 6\)"):
        read_log(p)


def test_subset_and_window(tmp_path):
    t, x, pb = _rows(100)
    lines = ["time [s],screw_position [mm],cylinder_pressure [bar],bogus [furlong]"]
    lines += [f"{float(a)!r},{float(b)!r},{float(c)!r},1" for a, b, c in zip(t, x, pb)]
    p = tmp_path / "sub.csv"
    p.write_text("\n".join(lines) + "\n")
    log = read_log(p, channels=["cylinder_pressure"], window=(0.05, 0.1))
    assert list(log.channels) == ["cylinder_pressure"]  # the unknown unit of 'bogus' is never looked at
    c = log["cylinder_pressure"]
    assert c.t[0] == pytest.approx(0.05) and c.t[-1] < 0.1 and len(c) == 25


@pytest.mark.parametrize(
    "text, message",
    [
        ("", "empty file"),
        ("# experiment: dry_run\n", "empty file: no header line"),
        ("time [s],pump_speed\n", "empty file: a header but no rows"),
        ("pressure [bar],pump_speed\n1,2\n", "line 1: no time column (first column is 'pressure [bar]'"),
        ("time [s],pump_speed\n0,1\n0.2,2\n0.1,3\n", "line 4: time goes backwards"),
        ("time [s],cylinder_pressure [bra]\n0,1\n", "channel 'cylinder_pressure': unknown unit 'bra'"),
        ("time [s],screw_position [bar]\n0,1\n", "unit 'bar' is a pressure unit, but 'screw_position' is a length"),
        ("time [s],pump_speed\n0,1\n0.1,fast\n", "line 3, column 'pump_speed': not a number: 'fast'"),
        ("time [furlong],pump_speed\n0,1\n", "time column 'time': unknown unit 'furlong'"),
    ],
)
def test_bad_csv(tmp_path, text, message):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    with pytest.raises(LogError) as e:
        read_log(p)
    assert message in str(e.value)
    assert str(e.value).startswith(str(p))


def test_decimal_comma_found_past_integer_first_rows(tmp_path):
    p = tmp_path / "late.csv"
    p.write_text("time [s];pump_speed [rpm]\n0;0\n1;60\n1,5;90\n")
    np.testing.assert_allclose(read_log(p)["pump_speed"].values, [0.0, 1.0, 1.5])


def test_first_column_is_the_time_whatever_its_name_with_a_sidecar_map(tmp_path):
    p = tmp_path / "press7.csv"
    p.write_text("t_s,P_act,X_act\n0.000,10.0,120.0\n0.001,11.0,119.5\n0.002,12.5,119.0\n")
    (tmp_path / "press7.map.yaml").write_text(
        "channels:\n  cylinder_pressure: {source: P_act, unit: bar}\n  screw_position: {source: X_act, unit: mm}\n"
        "metadata: {experiment: dry_run, machine: press-7}\n")
    log = read_log(p)
    np.testing.assert_allclose(log["cylinder_pressure"].values, [10e5, 11e5, 12.5e5])
    np.testing.assert_allclose(log["screw_position"].t, [0.0, 0.001, 0.002])
    assert log["screw_position"].unit == "mm"  # the header has none: the map's
    assert log.experiment == "dry_run"


def test_time_unit_from_the_map(tmp_path):
    p = tmp_path / "ms.csv"
    p.write_text("stamp,pump_speed\n0,1\n5,2\n10,3\n")
    log = read_log(p, channel_map={"time": {"unit": "ms"}})
    np.testing.assert_allclose(log["pump_speed"].t, [0.0, 0.005, 0.010])


def test_headerless_file_with_columns_named_by_number(tmp_path):
    p = tmp_path / "raw.csv"
    p.write_text("0.0;1,5;100\n0.5;2,5;90\n1.0;3,5;80\n")
    log = read_log(p, channel_map={"channels": {"cylinder_pressure": {"source": 2, "unit": "bar"},
                                                "screw_position": {"source": 3, "unit": "mm"}}})
    np.testing.assert_allclose(log["cylinder_pressure"].values, [1.5e5, 2.5e5, 3.5e5])
    np.testing.assert_allclose(log["screw_position"].values, [0.1, 0.09, 0.08])
    np.testing.assert_allclose(log["screw_position"].t, [0.0, 0.5, 1.0])
    assert log.format == "csv (no header)"
    with pytest.raises(LogError, match=r"names column 7 for 'pump_speed', which the log does not have \(columns are counted from 1"):
        read_log(p, channel_map={"channels": {"pump_speed": 7}})


def test_unnamed_index_column_is_dropped_with_a_note(tmp_path):
    p = tmp_path / "pandas.csv"
    p.write_text(",time,pump_speed\n0,0.0,1\n1,0.01,2\n2,0.02,3\n")
    log = read_log(p)
    assert list(log.channels) == ["pump_speed"]
    np.testing.assert_allclose(log["pump_speed"].t, [0.0, 0.01, 0.02])
    assert any("row index: dropped" in n for n in log.notes)
    # an unnamed first column that is no counter is the time, as logs.md says
    q = tmp_path / "unnamed_time.csv"
    q.write_text(",pump_speed\n0.0,1\n0.5,2\n2.0,3\n")
    np.testing.assert_allclose(read_log(q)["pump_speed"].t, [0.0, 0.5, 2.0])


def test_opc_40077_names_need_no_map(tmp_path):
    p = tmp_path / "opc.csv"
    p.write_text("time [s],ActSpecificPressure [bar],HydraulicPressure [bar],ScrewVolume [cm3],Injection_Flow [cm3/s]\n"
                 "0,100,10,50,20\n0.01,200,20,49.8,20\n")
    log = read_log(p)
    assert set(log.channels) == {"melt_pressure", "cylinder_pressure", "screw_volume", "injection_flow"}
    np.testing.assert_allclose(log["melt_pressure"].values, [1e7, 2e7])
    np.testing.assert_allclose(log["screw_volume"].values, [50e-6, 49.8e-6])
    assert log["melt_pressure"].source == "ActSpecificPressure [bar]"
    with pytest.raises(LogError, match=r"unit 'bar' is a pressure unit, but 'screw_volume' is a volume"):
        p.write_text("time [s],ScrewVolume [bar]\n0,1\n")
        read_log(p)
