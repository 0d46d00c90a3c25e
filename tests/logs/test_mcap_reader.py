"""MCAP logs written with the real `mcap` writers (JSON, protobuf, ROS 2), read back in SI."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from imm_ident.errors import LogError
from imm_ident.logs import Channel, Log, read_log, write_log

T0 = 1_760_000_000_000_000_000  # an absolute start [ns since the epoch]


def _times(n: int, dt_ns: int) -> list[int]:
    return [T0 + i * dt_ns for i in range(n)]


def _json_writer(path: Path):
    from mcap.writer import Writer

    f = open(path, "wb")
    w = Writer(f)
    w.start()
    return f, w


def _json_channel(w, topic: str, fields: list[str], metadata=None) -> int:
    schema = {"type": "object", "properties": {k: {"type": "number"} for k in fields}}
    sid = w.register_schema(name=topic.strip("/"), encoding="jsonschema", data=json.dumps(schema).encode())
    return w.register_channel(topic=topic, message_encoding="json", schema_id=sid, metadata=metadata or {})


def test_json_multi_field_topic_with_units_and_metadata(tmp_path):
    p = tmp_path / "dry_run.mcap"
    n = 500
    x_mm = np.linspace(120.0, 20.0, n)
    p_bar = np.linspace(5.0, 80.0, n)
    rpm = np.linspace(0.0, 1500.0, n)
    f, w = _json_writer(p)
    c1 = _json_channel(w, "/injection_unit", ["screw_position", "cylinder_pressure"],
                       {"unit.screw_position": "mm", "unit.cylinder_pressure": "bar"})
    c2 = _json_channel(w, "/pump", ["pump_speed"], {"unit.pump_speed": "rpm"})
    w.add_metadata("imm_ident.experiment", {"experiment": "dry_run", "machine": "demo-servo-01"})
    for i, lt in enumerate(_times(n, 1_000_000)):
        w.add_message(c1, log_time=lt, publish_time=lt,
                      data=json.dumps({"screw_position": x_mm[i], "cylinder_pressure": p_bar[i]}).encode())
        if i % 2 == 0:
            w.add_message(c2, log_time=lt, publish_time=lt, data=json.dumps({"pump_speed": rpm[i]}).encode())
    w.finish()
    f.close()

    log = read_log(p)
    assert log.format == "mcap (json)"
    assert log.experiment == "dry_run" and log.machine == "demo-servo-01"
    assert log.t0_ns == T0
    np.testing.assert_allclose(log["screw_position"].values, x_mm * 1e-3, rtol=1e-14)
    np.testing.assert_allclose(log["cylinder_pressure"].values, p_bar * 1e5, rtol=1e-14)
    np.testing.assert_allclose(log["pump_speed"].values, rpm[::2] / 60.0, rtol=1e-14)
    np.testing.assert_allclose(log["screw_position"].t, np.arange(n) * 1e-3, atol=1e-12)
    np.testing.assert_allclose(log["pump_speed"].t, np.arange(0, n, 2) * 1e-3, atol=1e-12)
    assert log["cylinder_pressure"].unit == "bar"
    assert log["cylinder_pressure"].source == "/injection_unit/cylinder_pressure"
    assert log.warnings == []


def test_one_field_per_topic_layout_and_ambiguous_fields(tmp_path):
    p = tmp_path / "single.mcap"
    f, w = _json_writer(p)
    a = _json_channel(w, "/imm/cylinder_pressure", ["data"], {"unit.data": "bar"})
    b = _json_channel(w, "/imm/pump_speed", ["value"])
    c = _json_channel(w, "/left", ["temp"])
    d = _json_channel(w, "/right", ["temp"])
    for i, lt in enumerate(_times(10, 10_000_000)):
        w.add_message(a, log_time=lt, publish_time=lt, data=json.dumps({"data": float(i)}).encode())
        w.add_message(b, log_time=lt, publish_time=lt, data=json.dumps({"value": 2 * i}).encode())  # ints
        w.add_message(c, log_time=lt, publish_time=lt, data=json.dumps({"temp": 1.0}).encode())
        w.add_message(d, log_time=lt, publish_time=lt, data=json.dumps({"temp": 2.0}).encode())
    w.finish()
    f.close()
    log = read_log(p)
    assert set(log.channels) == {"cylinder_pressure", "pump_speed", "left/temp", "right/temp"}
    np.testing.assert_array_equal(log["cylinder_pressure"].values, np.arange(10) * 1e5)
    np.testing.assert_array_equal(log["pump_speed"].values, 2.0 * np.arange(10))
    assert log["right/temp"].values[0] == 2.0
    assert log.experiment is None


def test_json_without_schema_and_with_pretty_printed_messages(tmp_path):
    from mcap.writer import Writer

    p = tmp_path / "noschema.mcap"
    with open(p, "wb") as f:
        w = Writer(f)
        w.start()
        cid = w.register_channel(topic="/pump", message_encoding="json", schema_id=0)
        for i, lt in enumerate(_times(20, 1_000_000)):
            w.add_message(cid, log_time=lt, publish_time=lt,
                          data=json.dumps({"pump_speed": i * 0.5, "label": "x"}, indent=2).encode())
        w.finish()
    log = read_log(p)
    assert list(log.channels) == ["pump_speed"]
    np.testing.assert_array_equal(log["pump_speed"].values, np.arange(20) * 0.5)


def _proto_class():
    from google.protobuf import descriptor_pb2, descriptor_pool, message_factory

    fdp = descriptor_pb2.FileDescriptorProto(name="imm_test_pump.proto", package="immtest", syntax="proto3")
    m = fdp.message_type.add(name="Pump")
    F = descriptor_pb2.FieldDescriptorProto
    for i, (name, typ) in enumerate([("pump_speed", F.TYPE_DOUBLE), ("motor_torque", F.TYPE_FLOAT),
                                     ("pump_pressure", F.TYPE_INT32), ("label", F.TYPE_STRING)], 1):
        m.field.add(name=name, number=i, type=typ, label=F.LABEL_OPTIONAL)
    pool = descriptor_pool.DescriptorPool()
    pool.Add(fdp)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName("immtest.Pump"))


def test_protobuf_messages_with_units_from_a_sidecar_map(tmp_path):
    from mcap_protobuf.writer import Writer

    Pump = _proto_class()
    p = tmp_path / "pump_run.mcap"
    n = 200
    with open(p, "wb") as f:
        w = Writer(f)
        for i, lt in enumerate(_times(n, 2_000_000)):
            # zero values are not on the wire in proto3: they must still read as 0
            w.write_message("/pump", Pump(pump_speed=10.0 * i, motor_torque=0.5 * i, pump_pressure=i, label="a"),
                            log_time=lt, publish_time=lt)
        w.add_metadata("imm_ident.experiment", {"experiment": "melt_cushion", "machine": "m1", "polymer": "PP"})
        w.finish()
    (tmp_path / "pump_run.map.yaml").write_text(
        "channels:\n"
        "  pump_speed: {source: pump_speed, unit: rpm}\n"
        "  pump_pressure: {source: /pump/pump_pressure, unit: bar}\n"
    )
    log = read_log(p)
    assert log.format == "mcap (protobuf)"
    assert log.polymer == "PP"
    i = np.arange(n)
    np.testing.assert_allclose(log["pump_speed"].values, 10.0 * i / 60.0, rtol=1e-14)
    np.testing.assert_allclose(log["motor_torque"].values, 0.5 * i, rtol=1e-7)
    np.testing.assert_allclose(log["pump_pressure"].values, i * 1e5, rtol=1e-14)
    np.testing.assert_allclose(log["pump_speed"].t, i * 2e-3, atol=1e-12)
    assert "label" not in log


FLOAT64 = "float64 data\n"


def test_ros2_float64_topics(tmp_path):
    from mcap_ros2.writer import Writer

    p = tmp_path / "ros.mcap"
    n = 100
    with open(p, "wb") as f:
        w = Writer(f)
        schema = w.register_msgdef("std_msgs/msg/Float64", FLOAT64)
        for i, lt in enumerate(_times(n, 1_000_000)):
            w.write_message("/imm/cylinder_pressure", schema, {"data": 1e5 + 1000.0 * i}, log_time=lt, publish_time=lt)
            w.write_message("/imm/screw_position", schema, {"data": 0.1 - 1e-4 * i}, log_time=lt, publish_time=lt)
        w.finish()
    log = read_log(p, channels=["screw_position"])
    assert log.format == "mcap (cdr)"
    assert list(log.channels) == ["screw_position"]
    np.testing.assert_allclose(log["screw_position"].values, 0.1 - 1e-4 * np.arange(n), rtol=1e-14)
    full = read_log(p)
    np.testing.assert_allclose(full["cylinder_pressure"].values, 1e5 + 1000.0 * np.arange(n), rtol=1e-14)


def _demo_log(n=2000, rate=1000.0) -> Log:
    t = np.arange(n) / rate
    ch = {
        "screw_position": Channel("screw_position", t, 0.1 - 0.02 * t),
        "cylinder_pressure": Channel("cylinder_pressure", t, 2e6 + 1e5 * np.sin(t)),
        "pump_speed": Channel("pump_speed", t, 20.0 + t),
        "motor_torque": Channel("motor_torque", t, 50.0 * np.cos(t)),
        "pump_speed_setpoint": Channel("pump_speed_setpoint", t[::10], 20.0 + t[::10]),
        "melt_temperature": Channel("melt_temperature", t[::100], 500.0 + t[::100]),
    }
    return Log(None, "memory", {"experiment": "dry_run", "machine": "demo-servo-01"}, ch, t0_ns=T0)


def test_write_log_round_trip_layout_and_units(tmp_path):
    from mcap.reader import make_reader

    src = _demo_log()
    p = write_log(tmp_path / "rt.mcap", src, units={"cylinder_pressure": "bar", "screw_position": "mm",
                                                   "pump_speed": "rpm", "melt_temperature": "degC"})
    with open(p, "rb") as f:
        r = make_reader(f)
        s = r.get_summary()
        topics = {c.topic: c for c in s.channels.values()}
        assert set(topics) == {"/injection_unit", "/pump", "/pump/pump_speed_setpoint", "/melt"}
        assert topics["/injection_unit"].metadata["unit.cylinder_pressure"] == "bar"
        assert {ci.compression for ci in s.chunk_indexes} == {"zstd"}
        _, _, first = next(r.iter_messages(topics=["/injection_unit"]))
        assert set(json.loads(first.data)) == {"screw_position", "cylinder_pressure"}
    back = read_log(p)
    assert back.metadata == src.metadata and back.t0_ns == T0
    assert set(back.channels) == set(src.channels)
    for name, ch in src.channels.items():
        np.testing.assert_allclose(back[name].values, ch.values, rtol=1e-13, err_msg=name)
        np.testing.assert_allclose(back[name].t, ch.t, atol=1e-9, err_msg=name)


def test_vendor_names_and_map_back(tmp_path):
    src = _demo_log(200)
    rename = {"cylinder_pressure": "Injection1.sv_rActPressure", "pump_speed": "Pump1.sv_rCanRpm"}
    p = write_log(tmp_path / "vendor.mcap", src, units={"cylinder_pressure": "bar", "pump_speed": "rpm"}, rename=rename)
    raw = read_log(p)
    assert "Injection1.sv_rActPressure" in raw and "cylinder_pressure" not in raw
    cmap = {"channels": {"cylinder_pressure": {"source": "Injection1.sv_rActPressure", "unit": "bar"},
                         "pump_speed": {"source": "Pump1.sv_rCanRpm", "unit": "rpm", "scale": -1}}}
    log = read_log(p, channel_map=cmap)
    np.testing.assert_allclose(log["cylinder_pressure"].values, src["cylinder_pressure"].values, rtol=1e-13)
    np.testing.assert_allclose(log["pump_speed"].values, -src["pump_speed"].values, rtol=1e-13)
    assert log["pump_speed"].source == "/pump/Pump1.sv_rCanRpm"


def test_window_and_subset_read_only_what_they_need(tmp_path, monkeypatch):
    """A window/subset read skips other topics: a topic of garbage does not matter."""
    from mcap.writer import Writer

    p = tmp_path / "mixed.mcap"
    with open(p, "wb") as f:
        w = Writer(f, chunk_size=4096)
        w.start()
        good = _json_channel(w, "/injection_unit", ["screw_position"])
        bad = _json_channel(w, "/pump", ["pump_speed"])
        for i, lt in enumerate(_times(3000, 1_000_000)):
            w.add_message(good, log_time=lt, publish_time=lt, data=json.dumps({"screw_position": i * 1e-5}).encode())
            w.add_message(bad, log_time=lt, publish_time=lt, data=b"{not json")
        w.finish()
    with pytest.raises(LogError, match=r"topic '/pump': message 0 is not valid JSON"):
        read_log(p)

    import imm_ident.logs.mcap_reader as mr

    decoded = []
    real = mr._decompress
    monkeypatch.setattr(mr, "_decompress", lambda *a: decoded.append(1) or real(*a))
    log = read_log(p, channels=["screw_position"], window=(1.0, 1.5))
    c = log["screw_position"]
    assert len(c) == 500
    assert c.t[0] == pytest.approx(1.0) and c.t[-1] == pytest.approx(1.499)
    np.testing.assert_allclose(c.values, np.arange(1000, 1500) * 1e-5, rtol=1e-12)
    n_window = len(decoded)
    decoded.clear()
    read_log(p, channels=["screw_position"])
    assert 0 < n_window < len(decoded) / 3  # a window decompresses only the chunks it overlaps


def test_duplicate_stamps_and_a_few_nans_are_warnings(tmp_path):
    from mcap.writer import Writer

    p = tmp_path / "dups.mcap"
    with open(p, "wb") as f:
        w = Writer(f)
        w.start()
        cid = _json_channel(w, "/pump", ["pump_speed"])
        ts = _times(400, 1_000_000)
        for i, lt in enumerate(ts):
            v = "null" if i in (7, 99) else repr(float(i))
            w.add_message(cid, log_time=lt, publish_time=lt, data=('{"pump_speed": %s}' % v).encode())
            if i in (50, 51, 52):
                w.add_message(cid, log_time=lt, publish_time=lt, data=b'{"pump_speed": -1}')
        w.finish()
    log = read_log(p)
    c = log["pump_speed"]
    assert len(c) == 398
    assert (c.values >= 0).all()  # the later duplicates were dropped, the first kept
    assert log.quality["pump_speed"] == {"nan": 2, "duplicates": 3}
    assert any("dropped 2 NaN samples" in w and "pump_speed" in w for w in log.warnings)
    assert any("dropped 3 samples with a duplicate time stamp" in w for w in log.warnings)


def test_many_nans_are_an_error(tmp_path):
    src = _demo_log(300)
    v = src["pump_speed"].values.copy()
    v[::3] = np.nan
    src.channels["pump_speed"] = Channel("pump_speed", src["pump_speed"].t, v)
    p = write_log(tmp_path / "nan.mcap", src)
    with pytest.raises(LogError, match=r"channel 'pump_speed': 100 of 300 samples are NaN"):
        read_log(p)


def test_out_of_order_messages_are_put_in_log_time_order(tmp_path):
    p = tmp_path / "order.mcap"
    f, w = _json_writer(p)
    cid = _json_channel(w, "/pump", ["pump_speed"])
    order = [0, 2, 1, 3, 5, 4]
    for k in order:
        lt = T0 + k * 1_000_000
        w.add_message(cid, log_time=lt, publish_time=lt, data=json.dumps({"pump_speed": float(k)}).encode())
    w.finish()
    f.close()
    c = read_log(p)["pump_speed"]
    np.testing.assert_array_equal(c.values, np.arange(6.0))
    assert (np.diff(c.t) > 0).all()


@pytest.mark.parametrize("cut", [0.5, 0.9])
def test_truncated_mcap(tmp_path, cut):
    p = write_log(tmp_path / "full.mcap", _demo_log(3000))
    data = p.read_bytes()
    q = tmp_path / "cut.mcap"
    q.write_bytes(data[: int(len(data) * cut)])
    with pytest.raises(LogError, match="truncated or corrupt MCAP") as e:
        read_log(q)
    assert "cut.mcap" in str(e.value)


def test_corrupt_chunk(tmp_path):
    p = write_log(tmp_path / "full.mcap", _demo_log(3000))
    data = bytearray(p.read_bytes())
    mid = len(data) // 3
    data[mid : mid + 64] = b"\x00" * 64
    q = tmp_path / "bad.mcap"
    q.write_bytes(bytes(data))
    with pytest.raises(LogError, match="truncated or corrupt MCAP|not valid JSON|cannot be decoded"):
        read_log(q)


def test_wrong_kind_unit_in_channel_metadata(tmp_path):
    p = tmp_path / "kind.mcap"
    f, w = _json_writer(p)
    cid = _json_channel(w, "/injection_unit", ["screw_position"], {"unit.screw_position": "bar"})
    w.add_message(cid, log_time=T0, publish_time=T0, data=b'{"screw_position": 1}')
    w.finish()
    f.close()
    with pytest.raises(LogError, match=r"channel 'screw_position': unit 'bar' is a pressure unit"):
        read_log(p)


@pytest.mark.parametrize(
    "layout",
    [
        "no_summary",  # read linearly by the non-seeking reader
        "unchunked",  # a summary but no chunk index: mcap's iter_messages with topics/window
        "no_index",  # chunks without message or metadata indexes
    ],
)
def test_files_without_indexes(tmp_path, layout):
    from mcap.writer import IndexType, Writer

    kw = {
        "no_summary": dict(use_chunking=False, index_types=IndexType.NONE, repeat_channels=False,
                           repeat_schemas=False, use_statistics=False, use_summary_offsets=False),
        "unchunked": dict(use_chunking=False),
        "no_index": dict(index_types=IndexType.NONE),
    }[layout]
    p = tmp_path / f"{layout}.mcap"
    with open(p, "wb") as f:
        w = Writer(f, **kw)
        w.start()
        a = _json_channel(w, "/pump", ["pump_speed"], {"unit.pump_speed": "rpm"})
        b = _json_channel(w, "/melt", ["melt_temperature"], {"unit.melt_temperature": "degC"})
        w.add_metadata("imm_ident.experiment", {"experiment": "melt_cushion", "machine": "m"})
        for i, lt in enumerate(_times(100, 1_000_000)):
            w.add_message(a, log_time=lt, publish_time=lt, data=json.dumps({"pump_speed": 60.0 * i}).encode())
            w.add_message(b, log_time=lt, publish_time=lt, data=json.dumps({"melt_temperature": 200.0}).encode())
        w.finish()
    log = read_log(p, window=(0.010, 0.050))
    assert log.metadata == {"experiment": "melt_cushion", "machine": "m"}
    c = log["pump_speed"]
    np.testing.assert_allclose(c.values, np.arange(10, 50), rtol=1e-14)
    np.testing.assert_allclose(c.t, np.arange(10, 50) * 1e-3, atol=1e-12)
    np.testing.assert_allclose(log["melt_temperature"].values, 473.15)


@pytest.mark.parametrize("chunk_size, metadata", [(1 << 20, True), (3000, True), (700, False)])
def test_bulk_writer_makes_the_bytes_of_mcaps_writer(tmp_path, chunk_size, metadata):
    """write_log packs chunks in bulk; the file is byte for byte what mcap.writer.Writer makes."""
    from mcap.reader import make_reader

    from imm_ident.logs.writer import _write_mcap_reference

    src = _demo_log(1500)
    if not metadata:
        src.metadata = {}
    units = {"cylinder_pressure": "bar", "pump_speed": "rpm"}
    fast = write_log(tmp_path / "fast.mcap", src, units=units, chunk_size=chunk_size)
    ref = tmp_path / "ref.mcap"
    _write_mcap_reference(ref, src, units=units, chunk_size=chunk_size)
    assert fast.read_bytes() == ref.read_bytes()
    with open(fast, "rb") as f:
        r = make_reader(f, validate_crcs=True)
        n = sum(1 for _ in r.iter_messages())
        s = r.get_summary()
    assert n == s.statistics.message_count == 1500 * 2 + 150 + 15
    assert (len(s.chunk_indexes) > 5) == (chunk_size < 5000)
