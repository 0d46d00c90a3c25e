"""Writing logs: MCAP (JSON messages) and CSV, in the layouts the readers take back.

MCAP: one topic per subsystem (`TOPIC_OF`), all channels of a topic that share their
time stamps in one JSON message (many fields per message), messages in log-time order,
zstd chunks, units in the channel metadata (``unit.<field>``), the experiment words in
the ``imm_ident.experiment`` Metadata record: the layout of logs.md that Foxglove plots.
Channels of one subsystem on different time stamps go to a topic of their own
(``/pump/pump_speed_setpoint`` with one field ``data``).

CSV: ``time [s]`` first, then ``name [unit]`` columns, ``# key: value`` metadata lines
on top; comma/point or semicolon/comma dialect. Channels on different time stamps are
written on the union of all stamps, with blank cells where a channel has no sample.

`units` converts from SI on the way out (``{"cylinder_pressure": "bar",
"screw_position": "mm", "time": "ms"}``); `rename` gives the written names (vendor-style
exports: ``{"cylinder_pressure": "Injection1.sv_rActPressure"}``), which a channel map
then maps back.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Mapping

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.logs.model import Log
from imm_ident.logs.units import CHANNEL_KIND, SI_UNIT, Unit, from_si, lookup, unit_for

#: Topic (subsystem) of each canonical channel in written MCAP logs.
TOPIC_OF = {
    "screw_position": "/injection_unit",
    "screw_velocity": "/injection_unit",
    "cylinder_pressure": "/injection_unit",
    "pump_pressure": "/pump",
    "pump_speed": "/pump",
    "pump_speed_setpoint": "/pump",
    "motor_torque": "/pump",
    "servo_valve_opening": "/valves",
    "flow_valve_voltage": "/valves",
    "relief_valve_voltage": "/valves",
    "line_pressure": "/valves",
    "melt_pressure": "/melt",
    "melt_temperature": "/melt",
}
OTHER_TOPIC = "/signals"


def _out_unit(name: str, units: Mapping[str, str] | None) -> tuple[Unit | None, str]:
    """(unit to convert to or None for SI, the unit text to write)."""
    sym = (units or {}).get(name)
    if sym is None:
        kind = CHANNEL_KIND.get(name)
        return None, SI_UNIT[kind] if kind else ""
    u = unit_for(name, sym) if name in CHANNEL_KIND else lookup(sym)
    if u is None:
        raise BadInput(f"write_log: unknown unit '{sym}' for channel '{name}'")
    return u, sym


def _values(log: Log, name: str, units) -> tuple[np.ndarray, str]:
    u, text = _out_unit(name, units)
    v = np.asarray(log.channels[name].values, dtype=np.float64)
    return (from_si(v, u) if u is not None else v), text


def write_log(
    path: str | Path,
    log: Log,
    *,
    units: Mapping[str, str] | None = None,
    rename: Mapping[str, str] | None = None,
    sep: str = ",",
    decimal: str = ".",
    format: str | None = None,
    chunk_size: int = 1 << 20,
) -> Path:
    """Write `log` as MCAP (suffix ``.mcap``) or CSV (``.csv``); returns the path.

    `units` / `rename` as in the module doc; `sep`/`decimal` choose the CSV dialect
    (``sep=";", decimal=","`` for European exports); `format` ("mcap"/"csv") overrides
    the suffix.
    """
    path = Path(path)
    fmt = (format or path.suffix.lstrip(".")).lower()
    if fmt == "mcap":
        _write_mcap(path, log, units, rename or {}, chunk_size)
    elif fmt == "csv":
        _write_csv(path, log, units, rename or {}, sep, decimal)
    else:
        raise BadInput(f"write_log: cannot tell the format from '{path.name}' (use .mcap or .csv)", path=path)
    return path


# --- MCAP ---------------------------------------------------------------------------
def _groups(log: Log) -> list[tuple[str, list[str]]]:
    """(topic, channel names) with one time base per topic."""
    by_topic: dict[str, list[str]] = {}
    for name in log.channels:
        by_topic.setdefault(TOPIC_OF.get(name, OTHER_TOPIC), []).append(name)
    out = []
    for topic, names in by_topic.items():
        bases: list[list[str]] = []
        for n in names:
            t = log.channels[n].t
            for b in bases:
                tb = log.channels[b[0]].t
                if tb.shape == t.shape and (tb is t or np.array_equal(tb, t)):
                    b.append(n)
                    break
            else:
                bases.append([n])
        for i, b in enumerate(bases):
            out.append((topic if i == 0 else f"{topic}/{b[0]}", b, i > 0 and len(b) == 1))
    return out


def _json_lines(cols: list[np.ndarray], fields: list[str]) -> list[bytes]:
    keys = [json.dumps(f) for f in fields]
    if all(np.isfinite(c).all() for c in cols):
        template = "{" + ",".join(f"{k}:%r" for k in keys) + "}"
        if len(cols) == 1:
            return [(template % (v,)).encode() for v in cols[0].tolist()]
        return [(template % row).encode() for row in zip(*[c.tolist() for c in cols])]
    out = []
    for row in zip(*[c.tolist() for c in cols]):
        out.append(
            ("{" + ",".join(f"{k}:{'null' if not np.isfinite(v) else repr(v)}" for k, v in zip(keys, row)) + "}").encode()
        )
    return out


def _mcap_plan(log: Log, units, rename):
    """Per topic: (topic, fields, channel metadata, log times [ns], JSON payloads)."""
    plan = []
    for topic, names, single in _groups(log):
        fields = [rename.get(n, n) for n in names]
        if single:  # a topic of its own: the one-field layout `/pump/<channel>` with `data`
            topic = topic.rsplit("/", 1)[0] + "/" + fields[0]
            fields = ["data"]
        cols, meta = [], {}
        for n, fld in zip(names, fields):
            v, text = _values(log, n, units)
            cols.append(v)
            if text:
                meta[f"unit.{fld}"] = text
        t = log.channels[names[0]].t
        ns = np.int64(log.t0_ns) + np.round(np.asarray(t, dtype=np.float64) * 1e9).astype(np.int64)
        plan.append((topic, fields, meta, ns, _json_lines(cols, fields)))
    return plan


def _schema_json(topic: str, fields: list[str]) -> bytes:
    schema = {"title": topic, "type": "object", "properties": {fld: {"type": "number"} for fld in fields}}
    return json.dumps(schema).encode()


def _schema_name(topic: str) -> str:
    return f"imm_ident{topic.replace('/', '.')}"


def _merged_order(plan) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """All messages in log-time order (stable across topics): times, topic index, index in topic."""
    if not plan:
        e = np.empty(0, np.int64)
        return e, e, e
    all_ns = np.concatenate([p[3] for p in plan])
    which = np.concatenate([np.full(p[3].size, i, dtype=np.int64) for i, p in enumerate(plan)])
    idx = np.concatenate([np.arange(p[3].size) for p in plan])
    order = np.argsort(all_ns, kind="stable")
    return all_ns[order], which[order], idx[order]


def _write_mcap(path: Path, log: Log, units, rename, chunk_size: int) -> None:
    """Write MCAP in bulk; the bytes are those `mcap.writer.Writer` makes (tested).

    `mcap`'s writer spends ~5 us of Python per message; here the message records of a
    chunk are packed in one loop and the message indexes with numpy, in the very layout
    that writer produces (schemas and channels in the first chunk, zstd level 3 chunks,
    message indexes after each chunk, the same summary), so that a log written either way
    is byte for byte the same file.
    """
    import struct
    import zlib

    import zstandard
    from mcap.opcode import Opcode
    from mcap.records import (
        Channel as McapChannel,
        Chunk,
        ChunkIndex,
        DataEnd,
        Footer,
        Header,
        Metadata,
        MetadataIndex,
        Schema,
        Statistics,
        SummaryOffset,
    )
    from mcap.data_stream import RecordBuilder
    from mcap.writer import MCAP0_MAGIC

    plan = _mcap_plan(log, units, rename)
    path.parent.mkdir(parents=True, exist_ok=True)
    schemas, channels = [], []
    first_chunk = RecordBuilder()
    for k, (topic, fields, meta, _ns, _data) in enumerate(plan):
        sc = Schema(id=k + 1, name=_schema_name(topic), encoding="jsonschema", data=_schema_json(topic, fields))
        ch = McapChannel(id=k + 1, topic=topic, message_encoding="json", schema_id=k + 1, metadata=meta)
        sc.write(first_chunk)
        ch.write(first_chunk)
        schemas.append(sc)
        channels.append(ch)
    lts, which, idx = _merged_order(plan)
    datas = [p[4] for p in plan]

    with open(path, "wb") as f:
        rb = RecordBuilder()
        f.write(MCAP0_MAGIC)
        Header("", "imm_ident").write(rb)
        f.write(rb.end())
        metadata_indexes = []
        n_metadata = 0
        if log.metadata:
            offset = f.tell()
            Metadata(name="imm_ident.experiment", metadata={str(k): str(v) for k, v in log.metadata.items()}).write(rb)
            metadata_indexes.append(MetadataIndex(offset=offset, length=rb.count, name="imm_ident.experiment"))
            f.write(rb.end())
            n_metadata = 1

        chunk_indexes = []
        counts: dict[int, int] = {}
        pack = struct.Struct("<BQHIQQ").pack
        head = first_chunk.end()

        def finalize(parts: list[bytes], n_bytes: int, index: dict[int, tuple[list, list]], t_lo: int, t_hi: int):
            chunk_data = b"".join(parts)
            compressed = zstandard.compress(chunk_data)
            chunk = Chunk(
                compression="zstd",
                data=compressed,
                message_start_time=t_lo,
                message_end_time=t_hi,
                uncompressed_crc=zlib.crc32(chunk_data),
                uncompressed_size=len(chunk_data),
            )
            start = f.tell()
            chunk.write(rb)
            length = rb.count
            f.write(rb.end())
            ci = ChunkIndex(
                message_start_time=t_lo,
                message_end_time=t_hi,
                chunk_start_offset=start,
                chunk_length=length,
                message_index_offsets={},
                message_index_length=0,
                compression="zstd",
                compressed_size=len(compressed),
                uncompressed_size=len(chunk_data),
            )
            mi_start = f.tell()
            out = []
            pos = 0
            for cid, (times, offs) in index.items():
                ci.message_index_offsets[cid] = mi_start + pos
                pairs = np.empty((len(times), 2), dtype="<u8")
                pairs[:, 0] = times
                pairs[:, 1] = offs
                rec = struct.pack("<BQHI", Opcode.MESSAGE_INDEX, 6 + 16 * len(times), cid, 16 * len(times)) + pairs.tobytes()
                out.append(rec)
                pos += len(rec)
            ci.message_index_length = pos
            f.write(b"".join(out))
            chunk_indexes.append(ci)

        parts: list[bytes] = [head]
        count = len(head)
        index: dict[int, tuple[list, list]] = {}
        t_lo = t_hi = 0
        n_in_chunk = 0
        for lt, k, j in zip(lts.tolist(), which.tolist(), idx.tolist()):
            cid = k + 1
            data = datas[k][j]
            if n_in_chunk == 0:
                t_lo = t_hi = lt
            else:
                if lt < t_lo:
                    t_lo = lt
                if lt > t_hi:
                    t_hi = lt
            entry = index.get(cid)
            if entry is None:
                entry = index[cid] = ([], [])
            entry[0].append(lt)
            entry[1].append(count)
            counts[cid] = counts.get(cid, 0) + 1
            parts.append(pack(Opcode.MESSAGE, 22 + len(data), cid, j, lt, lt))
            parts.append(data)
            count += 31 + len(data)
            n_in_chunk += 1
            if count > chunk_size:
                finalize(parts, count, index, t_lo, t_hi)
                parts, count, index, n_in_chunk = [], 0, {}, 0
        if n_in_chunk:
            finalize(parts, count, index, t_lo, t_hi)

        DataEnd(0).write(rb)
        f.write(rb.end())
        summary_start = f.tell()
        sb = RecordBuilder()
        offsets = []

        def group(opcode, records):
            g0 = sb.count
            for r in records:
                r.write(sb)
            offsets.append(SummaryOffset(group_opcode=opcode, group_start=summary_start + g0, group_length=sb.count - g0))

        stats = Statistics(
            attachment_count=0,
            channel_count=len(channels),
            channel_message_counts=counts,
            chunk_count=len(chunk_indexes),
            message_count=int(lts.size),
            metadata_count=n_metadata,
            message_start_time=int(lts.min()) if lts.size else 0,
            message_end_time=int(lts.max()) if lts.size else 0,
            schema_count=len(schemas),
        )
        group(Opcode.SCHEMA, schemas)
        group(Opcode.CHANNEL, channels)
        group(Opcode.STATISTICS, [stats])
        group(Opcode.CHUNK_INDEX, chunk_indexes)
        group(Opcode.ATTACHMENT_INDEX, [])
        group(Opcode.METADATA_INDEX, metadata_indexes)
        summary_offset_start = summary_start + sb.count
        for o in offsets:
            o.write(sb)
        summary = sb.end()
        crc = zlib.crc32(summary)
        crc = zlib.crc32(struct.pack("<BQQQ", Opcode.FOOTER, 8 + 8 + 4, summary_start, summary_offset_start), crc)
        f.write(summary)
        Footer(summary_start=summary_start, summary_offset_start=summary_offset_start, summary_crc=crc).write(rb)
        f.write(rb.end())
        f.write(MCAP0_MAGIC)


def _write_mcap_reference(path: Path, log: Log, units=None, rename=None, chunk_size: int = 1 << 20) -> None:
    """The same file through `mcap.writer.Writer`, message by message (the reference)."""
    from mcap.writer import CompressionType, Writer

    plan = _mcap_plan(log, units, rename or {})
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as f:
        w = Writer(f, chunk_size=chunk_size, compression=CompressionType.ZSTD)
        w.start(profile="", library="imm_ident")
        ids = []
        for topic, fields, meta, _ns, _data in plan:
            sid = w.register_schema(name=_schema_name(topic), encoding="jsonschema", data=_schema_json(topic, fields))
            ids.append(w.register_channel(topic=topic, message_encoding="json", schema_id=sid, metadata=meta))
        if log.metadata:
            w.add_metadata("imm_ident.experiment", {str(k): str(v) for k, v in log.metadata.items()})
        lts, which, idx = _merged_order(plan)
        datas = [p[4] for p in plan]
        for lt, k, j in zip(lts.tolist(), which.tolist(), idx.tolist()):
            w.add_message(channel_id=ids[k], log_time=lt, data=datas[k][j], publish_time=lt, sequence=j)
        w.finish()


# --- CSV ----------------------------------------------------------------------------
def _write_csv(path: Path, log: Log, units, rename, sep: str, decimal: str) -> None:
    import pandas as pd

    if sep == decimal:
        raise BadInput(f"write_log: separator and decimal mark are both '{sep}'", path=path)
    names = list(log.channels)
    ts = [log.channels[n].t for n in names]
    same = all(t.shape == ts[0].shape and np.array_equal(t, ts[0]) for t in ts[1:]) if ts else True
    t = ts[0] if (ts and same) else (np.unique(np.concatenate(ts)) if ts else np.empty(0))
    tu_sym = (units or {}).get("time")
    tu = lookup(tu_sym) if tu_sym else None
    if tu_sym and (tu is None or tu.kind != "time"):
        raise BadInput(f"write_log: '{tu_sym}' is not a time unit")
    data = {}
    tname = rename.get("time", "time")
    data[f"{tname} [{tu_sym or 's'}]"] = t / tu.factor if tu is not None else t
    for n in names:
        v, text = _values(log, n, units)
        col = rename.get(n, n)
        header = f"{col} [{text}]" if text else col
        if not same:
            full = np.full(t.size, np.nan)
            full[np.searchsorted(t, log.channels[n].t)] = v
            v = full
        data[header] = v
    df = pd.DataFrame(data)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", encoding="utf-8", newline="") as f:
        for k, val in log.metadata.items():
            f.write(f"# {k}: {val}\n")
        df.to_csv(f, sep=sep, decimal=decimal, index=False, na_rep="", lineterminator="\n")
