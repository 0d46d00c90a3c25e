"""MCAP files written by the `mcap` writers with non-default options, corrupted ones, and
ROS 2 files shaped as rosbag2 writes them: what the reader makes of each."""

from __future__ import annotations

import json
import struct
from pathlib import Path

import numpy as np
import pytest

from imm_ident.errors import LogError
from imm_ident.logs import read_log

T0 = 1_760_000_000_000_000_000
N = 400


def _write(path, **options):
    """Two JSON topics (one multi-field, one single-field), a CBOR and a text topic."""
    from mcap.writer import Writer

    with open(path, "wb") as f:
        w = Writer(f, **options)
        w.start()
        js = {"type": "object", "properties": {"screw_position": {"type": "number"}, "cylinder_pressure": {"type": "number"}}}
        s1 = w.register_schema("injection_unit", "jsonschema", json.dumps(js).encode())
        c1 = w.register_channel("/injection_unit", "json", s1, {"unit.screw_position": "mm", "unit.cylinder_pressure": "bar"})
        s2 = w.register_schema("value", "jsonschema", json.dumps({"type": "object", "properties": {"data": {"type": "number"}}}).encode())
        c2 = w.register_channel("/imm/pump_speed", "json", s2, {"unit": "rpm"})
        c3 = w.register_channel("/diagnostics", "cbor", 0, {})
        c4 = w.register_channel("/operator_notes", "text", 0, {})
        w.add_metadata("imm_ident.experiment", {"experiment": "dry_run", "machine": "m-1"})
        for i in range(N):
            lt = T0 + i * 1_000_000
            w.add_message(c1, lt, json.dumps({"screw_position": 100.0 - 0.1 * i, "cylinder_pressure": 0.5 * i}).encode(), lt)
            if i % 4 == 0:
                w.add_message(c2, lt, json.dumps({"data": 10.0 * i}).encode(), lt)
                w.add_message(c3, lt, b"\xa1\x61x\x01", lt)
            if i % 100 == 0:
                w.add_message(c4, lt, b"shot ok", lt)
        w.finish()
    return path


def _check(log):
    np.testing.assert_allclose(log["screw_position"].values, (100.0 - 0.1 * np.arange(N)) * 1e-3, rtol=1e-14)
    np.testing.assert_allclose(log["cylinder_pressure"].values, 0.5 * np.arange(N) * 1e5, rtol=1e-14)
    np.testing.assert_allclose(log["pump_speed"].values, 10.0 * np.arange(0, N, 4) / 60.0, rtol=1e-14)
    np.testing.assert_allclose(log["screw_position"].t, np.arange(N) * 1e-3, atol=1e-12)
    assert log.metadata == {"experiment": "dry_run", "machine": "m-1"}
    counts = {t.topic: t.messages for t in log.topics}
    assert counts == {"/injection_unit": N, "/imm/pump_speed": N // 4, "/diagnostics": N // 4, "/operator_notes": N // 100}
    unread = {t.topic: t.note for t in log.unread_topics}
    assert set(unread) == {"/diagnostics", "/operator_notes"}
    assert "'cbor'" in unread["/diagnostics"] and "'text'" in unread["/operator_notes"]
    assert "2 topics not read" in log.unread_warning()


WRITER_OPTIONS = {
    "default": {},
    "no repeated channels": dict(repeat_channels=False),
    "no repeated schemas": dict(repeat_schemas=False),
    "neither repeated": dict(repeat_channels=False, repeat_schemas=False),
    "unchunked": dict(use_chunking=False),
    "unchunked, nothing repeated": dict(use_chunking=False, repeat_channels=False, repeat_schemas=False),
    "no summary": dict(use_chunking=False, repeat_channels=False, repeat_schemas=False, use_statistics=False,
                       use_summary_offsets=False, index_types=0),
    "uncompressed chunks": dict(compression="none", chunk_size=2048),
    "lz4 chunks": dict(compression="lz4", chunk_size=4096),
    "small chunks, no statistics": dict(chunk_size=1024, use_statistics=False),
    "no message index": dict(index_types=0, chunk_size=4096),
    "data CRC": dict(enable_data_crcs=True, chunk_size=4096),
    "no CRCs": dict(enable_crcs=False),
}


@pytest.mark.parametrize("name", list(WRITER_OPTIONS))
def test_writer_options(tmp_path, name):
    from mcap.writer import CompressionType, IndexType

    opts = dict(WRITER_OPTIONS[name])
    if "compression" in opts:
        opts["compression"] = {"none": CompressionType.NONE, "lz4": CompressionType.LZ4}[opts["compression"]]
    if "index_types" in opts:
        opts["index_types"] = IndexType.NONE
    log = read_log(_write(tmp_path / "w.mcap", **opts))
    _check(log)
    assert log.format == "mcap (json)"


def test_window_read_of_a_file_without_repeated_channels(tmp_path):
    p = _write(tmp_path / "w.mcap", repeat_channels=False, chunk_size=2048)
    log = read_log(p, channels=["screw_position"], window=(0.1, 0.2))
    np.testing.assert_allclose(log["screw_position"].t, np.arange(100, 200) * 1e-3, atol=1e-12)
    assert list(log.channels) == ["screw_position"]


def _summary(p):
    from mcap.reader import make_reader

    with open(p, "rb") as f:
        return make_reader(f).get_summary()


def test_a_changed_digit_in_a_chunk_is_a_crc_error_naming_the_chunk(tmp_path):
    from mcap.writer import CompressionType

    p = _write(tmp_path / "w.mcap", compression=CompressionType.NONE, chunk_size=4096)
    data = bytearray(p.read_bytes())
    cis = _summary(p).chunk_indexes
    at = data.index(b'"cylinder_pressure": 1', cis[2].chunk_start_offset) + len(b'"cylinder_pressure": ')
    (ci,) = [c for c in cis if c.chunk_start_offset < at < c.chunk_start_offset + c.chunk_length]
    data[at] = ord("7")  # a plausible pressure, only the CRC can tell
    p.write_bytes(bytes(data))
    with pytest.raises(LogError, match=rf"corrupt MCAP file: chunk CRC mismatch .*, at byte {ci.chunk_start_offset}$"):
        read_log(p)


def test_a_changed_digit_in_an_unchunked_file_is_a_data_crc_error(tmp_path):
    p = _write(tmp_path / "w.mcap", use_chunking=False, enable_data_crcs=True)
    data = bytearray(p.read_bytes())
    at = data.index(b'"cylinder_pressure": 1') + len(b'"cylinder_pressure": ')
    data[at] = ord("7")
    p.write_bytes(bytes(data))
    with pytest.raises(LogError, match=r"data section CRC mismatch \(DataEnd record\), at byte \d+$"):
        read_log(p)


def test_a_changed_byte_in_the_summary_is_a_crc_error(tmp_path):
    p = _write(tmp_path / "w.mcap")
    data = bytearray(p.read_bytes())
    at = _summary(p).chunk_indexes[0].chunk_start_offset  # the offset's bytes, in the summary
    pos = data.rindex(struct.pack("<Q", at))
    data[pos] ^= 0x01
    p.write_bytes(bytes(data))
    with pytest.raises(LogError, match=r"summary CRC mismatch"):
        read_log(p)


def _message_index_entries(p, topic="/injection_unit"):
    """Byte positions of the (log_time, offset) pairs of the topic's message indexes."""
    s = _summary(p)
    (cid,) = [c.id for c in s.channels.values() if c.topic == topic]
    data = p.read_bytes()
    out = []
    for ci in s.chunk_indexes:
        at = ci.message_index_offsets[cid]
        op, _n, rcid, nbytes = struct.unpack_from("<BQHI", data, at)
        assert op == 0x07 and rcid == cid
        out.extend(range(at + 15, at + 15 + nbytes, 16))
    return out


def test_flipped_bytes_in_a_message_index_change_no_time(tmp_path):
    p = _write(tmp_path / "w.mcap", chunk_size=4096)
    good = read_log(p)
    data = bytearray(p.read_bytes())
    for e in _message_index_entries(p)[::7]:
        data[e + 7] ^= 0xFF  # the top byte of log_time: -3.4e9 s were read from such a file
    p.write_bytes(bytes(data))
    log = read_log(p)
    np.testing.assert_array_equal(log["screw_position"].t, good["screw_position"].t)
    np.testing.assert_array_equal(log["cylinder_pressure"].values, good["cylinder_pressure"].values)


def test_a_message_index_pointing_elsewhere_is_not_trusted(tmp_path):
    p = _write(tmp_path / "w.mcap", chunk_size=4096)
    good = read_log(p)
    data = bytearray(p.read_bytes())
    e = _message_index_entries(p)[3]
    data[e + 8] ^= 0x10  # the offset of one message
    p.write_bytes(bytes(data))
    log = read_log(p)
    np.testing.assert_array_equal(log["screw_position"].values, good["screw_position"].values)
    np.testing.assert_array_equal(log["screw_position"].t, good["screw_position"].t)
    assert any("read record by record" in n for n in log.notes)


# --- ROS 2, as rosbag2 records it --------------------------------------------------------
FLOAT64 = "float64 data\n"
HEADER = """================================================================================
MSG: std_msgs/Header
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
"""
INJECTION_UNIT = """# imm_msgs/msg/InjectionUnit
std_msgs/Header header
float64 screw_position  # m
float64 cylinder_pressure  # Pa
uint8 MODE_AUTO=1
uint8 mode
""" + HEADER
JOINT_STATE = """std_msgs/Header header
string[] name
float64[] position
float64[] velocity
float64[] effort
""" + HEADER
# a service-introspection topic (ROS 2 Iron and later): its type is no message the
# parser accepts, and the parser prints "Error with: ..." on stderr on such lines
SERVICE_EVENT = """service_msgs/ServiceEventInfo info
SetBool_Request[<=1] request
SetBool_Response[<=1] response
bad_line_without_a_name
================================================================================
MSG: service_msgs/ServiceEventInfo
uint8 event_type
int64 sequence_number
"""


def _ros2_file(path):
    from mcap_ros2.writer import Writer

    with open(path, "wb") as f:
        w = Writer(f)
        s_p = w.register_msgdef("std_msgs/msg/Float64", FLOAT64)
        s_iu = w.register_msgdef("imm_msgs/msg/InjectionUnit", INJECTION_UNIT)
        s_js = w.register_msgdef("sensor_msgs/msg/JointState", JOINT_STATE)
        raw = w._writer  # the event's payload cannot be encoded from its schema: written raw
        s_ev = raw.register_schema("std_srvs/srv/SetBool_Event", "ros2msg", SERVICE_EVENT.encode())
        c_ev = raw.register_channel("/valve/set_enabled/_service_event", "cdr", s_ev, {})
        w.add_metadata("imm_ident.experiment", {"experiment": "dry_run", "machine": "ros-1"})
        for i in range(200):
            lt = T0 + i * 2_000_000
            stamp = {"sec": lt // 10**9, "nanosec": lt % 10**9}
            w.write_message("/imm/pump_speed", s_p, {"data": 5.0 * i}, log_time=lt, publish_time=lt)
            w.write_message("/injection_unit", s_iu, {"header": {"stamp": stamp, "frame_id": "iu"},
                                                      "screw_position": 0.1 - 1e-4 * i, "cylinder_pressure": 1e5 * i,
                                                      "mode": 1}, log_time=lt, publish_time=lt)
            w.write_message("/joint_states", s_js, {"header": {"stamp": stamp, "frame_id": ""}, "name": ["screw"],
                                                    "position": [0.1], "velocity": [0.0], "effort": [0.0]},
                            log_time=lt, publish_time=lt)
            if i % 50 == 0:
                raw.add_message(c_ev, lt, b"\x00\x01\x00\x00\x01", lt)
        w.finish()
    return path


def test_ros2_file_with_a_service_event_topic(tmp_path, capfd):
    log = read_log(_ros2_file(tmp_path / "bag.mcap"))
    out = capfd.readouterr()
    assert out.err == "" and out.out == ""  # mcap_ros2's parser printed "Error with: ..."
    np.testing.assert_allclose(log["pump_speed"].values, 5.0 * np.arange(200), rtol=1e-14)
    np.testing.assert_allclose(log["screw_position"].values, 0.1 - 1e-4 * np.arange(200), rtol=1e-14)
    np.testing.assert_allclose(log["cylinder_pressure"].values, 1e5 * np.arange(200), rtol=1e-14)
    assert "mode" in log.channels and "MODE_AUTO" not in log.channels  # a constant is no field
    info = {t.topic: t for t in log.topics}
    assert info["/joint_states"].messages == 200 and info["/joint_states"].note == "no numeric fields"
    ev = info["/valve/set_enabled/_service_event"]
    assert ev.messages == 4 and ev.channels == () and "cannot be parsed" in ev.note
    assert log.format == "mcap (cdr)"


def test_ros2_idl_schema_is_listed_not_refused(tmp_path):
    from mcap.writer import Writer

    p = tmp_path / "idl.mcap"
    with open(p, "wb") as f:
        w = Writer(f)
        w.start()
        s = w.register_schema("std_msgs/msg/Float64", "ros2idl", b"module std_msgs { module msg { struct Float64 { double data; }; }; };")
        c = w.register_channel("/imm/pump_speed", "cdr", s, {})
        w.add_message(c, T0, b"\x00\x01\x00\x00" + struct.pack("<d", 1.0), T0)
        w.finish()
    log = read_log(p)
    assert log.channels == {}
    assert log.format == "mcap (1 message on 1 topic, no numeric fields)"
    assert "IDL" in log.topics[0].note


def test_fit_warns_of_the_topics_it_did_not_read(tmp_path, capsys):
    from imm_ident.cli import main

    p = _write(tmp_path / "w.mcap", repeat_channels=False)
    prof = tmp_path / "p.yaml"
    prof.write_text((Path(__file__).parents[2] / "recipes" / "demo-servo-01.start.yaml").read_text())
    try:
        main(["fit", "pump", str(p), "-p", str(prof), "--dry"])
    except SystemExit:
        pass  # the log is no dry run the pump fit can use: the warning comes first
    err = capsys.readouterr().err
    warning = next(line for line in err.splitlines() if line.startswith("warning:"))
    assert "w.mcap: 2 topics not read: '/diagnostics' (cbor, 100 messages" in warning
    assert "'/operator_notes' (text, 4 messages" in warning
