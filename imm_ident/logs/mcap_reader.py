"""MCAP logs (logs.md, "MCAP"): JSON, protobuf and ROS 2 messages.

Each message holds one or more numeric fields; a field is a channel named by the field
(``topic/field`` when two topics share a field name); a topic whose only numeric field is
``data`` or ``value`` names its channel by the topic's last path element
(``/imm/cylinder_pressure``). Time is the message's ``log_time`` [ns]; units come from the
channel metadata ``unit.<field>``; the experiment words from the Metadata record
``imm_ident.experiment``.

Speed. Field names come from the schemas (jsonschema properties, the protobuf descriptor,
the ROS 2 message definition), so choosing channels costs no decoding. Messages are then
read chunk by chunk through the summary's chunk index and each chunk's message index:
only chunks that hold a wanted topic and overlap the time window are decompressed, and
only the wanted messages are cut out of them. JSON payloads of one topic are parsed in
bulk by pyarrow's JSON reader straight into columns (``json.loads`` per message is the
fallback); protobuf and ROS 2 use the mcap decoder factories per message. A file without
a chunk index is read through `mcap`'s own `iter_messages` with `topics=` and the window.
"""

from __future__ import annotations

import io
import json
import struct
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np

from imm_ident.errors import LogError
from imm_ident.logs.maps import ChannelMap
from imm_ident.logs.model import Log
from imm_ident.logs.resolve import Source, arrow_floats, finish_channel, plan

EXPERIMENT_RECORD = "imm_ident.experiment"
_SINGLE_FIELDS = ("data", "value")
_ROS_NUMERIC = {
    "float32", "float64", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "byte", "char",
}
_REC = struct.Struct("<BQ")
_MSG = struct.Struct("<HIQQ")  # channel_id, sequence, log_time, publish_time
_MSG_HEADER = 9 + _MSG.size


class _Corrupt(Exception):
    pass


def _corrupt(path, exc: BaseException) -> LogError:
    text = str(exc).strip() or type(exc).__name__
    return LogError(f"truncated or corrupt MCAP file ({text.splitlines()[0][:160]})", path=path)


# --- schema introspection: numeric fields per topic, without decoding messages ----------
def _json_fields(schema) -> list[str] | None:
    if schema is None or not schema.data:
        return None
    try:
        js = json.loads(schema.data)
    except ValueError:
        return None
    props = js.get("properties") if isinstance(js, dict) else None
    if not isinstance(props, dict):
        return None
    out = []
    for name, spec in props.items():
        typ = spec.get("type") if isinstance(spec, dict) else None
        types = typ if isinstance(typ, list) else [typ]
        if "number" in types or "integer" in types:
            out.append(name)
    return out


def _ros2_fields(schema) -> list[str]:
    text = schema.data.decode("utf-8", errors="replace")
    main = text.split("\n=====")[0] if "\n=====" in text else text.split("=" * 10)[0]
    out = []
    for line in main.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        parts = line.split()
        if len(parts) < 2 or "=" in line.split()[1] or (len(parts) > 2 and parts[2].startswith("=")):
            continue  # constants (`float64 PI=3.14`, `int8 A = 1`)
        typ, name = parts[0], parts[1]
        if typ in _ROS_NUMERIC:
            out.append(name)
    return out


def _proto_fields(decoder) -> list[str]:
    from google.protobuf.descriptor import FieldDescriptor as FD

    numeric = {FD.CPPTYPE_DOUBLE, FD.CPPTYPE_FLOAT, FD.CPPTYPE_INT32, FD.CPPTYPE_INT64, FD.CPPTYPE_UINT32, FD.CPPTYPE_UINT64}
    msg = decoder(b"")
    repeated = getattr(FD, "LABEL_REPEATED", 3)
    return [
        f.name
        for f in msg.DESCRIPTOR.fields
        if f.cpp_type in numeric and getattr(f, "label", None) != repeated and not getattr(f, "is_repeated", False)
    ]


def _numeric_keys(obj: Any) -> list[str]:
    if isinstance(obj, dict):
        return [k for k, v in obj.items() if v is None or (isinstance(v, (int, float)) and not isinstance(v, bool))]
    return []


# --- the reader ------------------------------------------------------------------------
class _Topic:
    def __init__(self, channel, schema):
        self.channel = channel
        self.schema = schema
        self.topic: str = channel.topic
        self.encoding: str = channel.message_encoding
        self.fields: list[str] = []
        self.decoder = None


def read_mcap(
    path: Path,
    *,
    cmap: ChannelMap | None,
    extra_meta: dict[str, str],
    channels=None,
    window=None,
) -> Log:
    try:
        f = open(path, "rb")
    except OSError as exc:
        raise LogError(f"cannot read: {exc.strerror or exc}", path=path) from None
    with f:
        size = f.seek(0, io.SEEK_END)
        f.seek(0)
        if size == 0:
            raise LogError("empty file", path=path)
        return _read(f, path, cmap, extra_meta, channels, window)


def _read(f, path, cmap, extra_meta, channels, window) -> Log:
    from mcap.reader import SeekingReader

    try:
        reader = SeekingReader(f)
        summary = reader.get_summary()
        metadata: dict[str, str] = {}
        for m in reader.iter_metadata():
            if m.name == EXPERIMENT_RECORD:
                metadata.update({str(k): str(v) for k, v in m.metadata.items()})
        if summary is not None and not summary.metadata_indexes and (
            summary.statistics is None or summary.statistics.metadata_count
        ):
            metadata.update(_scan_metadata(f))  # written without a metadata index
    except LogError:
        raise
    except Exception as exc:
        raise _corrupt(path, exc) from None
    if summary is None:
        return _read_linear(f, path, cmap, extra_meta, channels, window, metadata)

    topics: dict[int, _Topic] = {}
    for cid, ch in summary.channels.items():
        schema = summary.schemas.get(ch.schema_id) if ch.schema_id else None
        topics[cid] = _Topic(ch, schema)
    stats = summary.statistics
    counts = dict(stats.channel_message_counts) if stats is not None else {}
    for cid, tp in topics.items():
        if counts and counts.get(cid, 0) == 0:
            continue
        tp.fields = _fields_of(reader, tp, path)
    t0 = stats.message_start_time if (stats is not None and stats.message_count) else None
    if t0 is None:
        starts = [ci.message_start_time for ci in summary.chunk_indexes]
        t0 = min(starts) if starts else 0

    sources = _sources(topics)
    pl = plan(sources, cmap, wanted=channels, path=path)
    need: dict[int, list[str]] = defaultdict(list)
    for p in pl.channels:
        cid, fld = p.source.key
        if fld not in need[cid]:
            need[cid].append(fld)
    lo_ns, hi_ns = _window_ns(window, t0)

    times: dict[int, np.ndarray] = {}
    columns: dict[tuple[int, str], np.ndarray] = {}
    if need:
        try:
            if summary.chunk_indexes and all(ci.message_index_offsets for ci in summary.chunk_indexes):
                times, columns = _collect_indexed(f, summary, topics, need, counts, lo_ns, hi_ns, path)
            else:
                times, payloads = _collect_iter(reader, topics, set(need), lo_ns, hi_ns)
                for cid, flds in need.items():
                    for fld, arr in _decode(topics[cid], payloads.get(cid, []), flds, path).items():
                        columns[(cid, fld)] = arr
        except LogError:
            raise
        except Exception as exc:
            raise _corrupt(path, exc) from None
    # seconds from the log start, one array per topic (its channels share it)
    seconds = {}
    for cid, lt in times.items():
        lt = lt.view(np.int64) if lt.dtype == np.uint64 else lt
        lt -= np.int64(t0)
        seconds[cid] = lt * 1e-9

    warnings = list(pl.warnings)
    quality: dict[str, dict[str, int]] = {}
    out = {}
    for p in pl.channels:
        cid, fld = p.source.key
        t = seconds.get(cid)
        if t is None or t.size == 0:
            warnings.append(f"channel '{p.name}': no samples" + (" in the window" if window is not None else ""))
            continue
        ch = finish_channel(p, t, columns[(cid, fld)], path=path, warnings=warnings, quality=quality, sort=True)
        if ch is not None:
            out[p.name] = ch
    return Log(
        path=path,
        format=_format_name(topics, need),
        metadata={**metadata, **extra_meta},
        channels=out,
        t0_ns=int(t0),
        warnings=warnings,
        quality=quality,
    )


def _scan_metadata(f) -> dict[str, str]:
    """Metadata records found by walking the file (chunks are skipped, not decompressed)."""
    from mcap.records import Metadata
    from mcap.stream_reader import StreamReader

    f.seek(0)
    out: dict[str, str] = {}
    for rec in StreamReader(f, emit_chunks=True).records:
        if isinstance(rec, Metadata) and rec.name == EXPERIMENT_RECORD:
            out.update({str(k): str(v) for k, v in rec.metadata.items()})
    return out


def _format_name(topics: dict[int, _Topic], need) -> str:
    encs = sorted({tp.encoding for cid, tp in topics.items() if tp.fields})
    return "mcap (" + ", ".join(encs or ["no messages"]) + ")"


def _window_ns(window, t0: int) -> tuple[int | None, int | None]:
    if window is None:
        return None, None
    lo, hi = window
    return (
        None if lo is None else int(t0 + round(lo * 1e9)),
        None if hi is None else int(t0 + round(hi * 1e9)),
    )


def _decoder_for(tp: _Topic):
    if tp.decoder is None:
        if tp.encoding == "protobuf":
            from mcap_protobuf.decoder import DecoderFactory
        elif tp.encoding == "cdr":
            from mcap_ros2.decoder import DecoderFactory
        else:
            return None
        tp.decoder = DecoderFactory().decoder_for(tp.encoding, tp.schema)
    return tp.decoder


def _fields_of(reader, tp: _Topic, path) -> list[str]:
    enc = tp.encoding
    if enc == "json":
        flds = _json_fields(tp.schema)
        if flds is not None:
            return flds
        for _s, _c, msg in reader.iter_messages(topics=[tp.topic]):
            try:
                return _numeric_keys(json.loads(msg.data))
            except ValueError as exc:
                raise LogError(f"topic '{tp.topic}': message is not JSON ({exc})", path=path) from None
        return []
    if enc == "protobuf":
        dec = _decoder_for(tp)
        if dec is None:
            raise LogError(f"topic '{tp.topic}': protobuf message without a protobuf schema", path=path)
        return _proto_fields(dec)
    if enc == "cdr":
        if tp.schema is None or tp.schema.encoding != "ros2msg":
            raise LogError(f"topic '{tp.topic}': CDR message without a ros2msg schema (IDL is not supported)", path=path)
        return _ros2_fields(tp.schema)
    raise LogError(f"topic '{tp.topic}': unsupported message encoding '{enc}' (json, protobuf or ROS 2 cdr)", path=path)


def _sources(topics: dict[int, _Topic]) -> list[Source]:
    count: dict[str, int] = defaultdict(int)
    for tp in topics.values():
        for fld in tp.fields:
            count[fld] += 1
    out = []
    for cid, tp in topics.items():
        topic = tp.topic
        bare = topic.lstrip("/")
        last = bare.rsplit("/", 1)[-1] if bare else topic
        meta = tp.channel.metadata or {}
        single = len(tp.fields) == 1 and tp.fields[0] in _SINGLE_FIELDS
        for fld in tp.fields:
            unit = meta.get(f"unit.{fld}")
            full = f"{topic}/{fld}"
            if single:
                name = last
                aliases = (topic, bare, full, f"{bare}/{fld}")
                unit = unit if unit is not None else meta.get(f"unit.{last}", meta.get("unit"))
            elif count[fld] == 1:
                name = fld
                aliases = (f"{bare}/{fld}", full)
            else:
                name = f"{bare}/{fld}"
                aliases = (full,)
            out.append(Source(key=(cid, fld), name=name, aliases=aliases, unit=unit, label=full))
    return out


# --- collecting the wanted messages -------------------------------------------------
def _decompress(compression: str, data: bytes, size: int) -> bytes:
    if compression == "zstd":
        import zstandard

        return zstandard.ZstdDecompressor().decompress(data, max_output_size=size)
    if compression == "lz4":
        import lz4.frame

        return lz4.frame.decompress(data)
    if compression == "":
        return data
    raise _Corrupt(f"unsupported chunk compression '{compression}'")


class _Column:
    """A growing float64 (or int64) array: preallocated when the count is known."""

    def __init__(self, capacity: int | None, dtype):
        self.dtype = dtype
        self.buf = np.empty(capacity, dtype) if capacity else None
        self.parts: list[np.ndarray] = []
        self.n = 0

    def add(self, a: np.ndarray) -> None:
        k = a.size
        if self.buf is not None and self.n + k <= self.buf.size:
            self.buf[self.n : self.n + k] = a
        else:
            if self.buf is not None:  # the count was wrong: fall back to parts
                self.parts.append(self.buf[: self.n].copy())
                self.buf = None
            self.parts.append(np.asarray(a, dtype=self.dtype))
        self.n += k

    def array(self) -> np.ndarray:
        if self.buf is not None:
            return self.buf if self.n == self.buf.size else self.buf[: self.n].copy()
        return np.concatenate(self.parts) if self.parts else np.empty(0, self.dtype)


def _collect_indexed(f, summary, topics, need: dict[int, list[str]], counts, lo: int | None, hi: int | None, path):
    """Times [ns] per wanted channel and decoded columns per (channel, field), chunk by chunk.

    Each chunk is decompressed once; the wanted messages are located through the chunk's
    message index, cut out and decoded in bulk while the chunk is at hand, straight into
    preallocated arrays (the summary's message counts give their sizes).
    """
    windowed = lo is not None or hi is not None
    tcol = {cid: _Column(None if windowed else counts.get(cid), np.int64) for cid in need}
    vcol = {(cid, fld): _Column(None if windowed else counts.get(cid), np.float64) for cid, flds in need.items() for fld in flds}
    seen = dict.fromkeys(need, 0)
    for ci in sorted(summary.chunk_indexes, key=lambda c: c.chunk_start_offset):
        if lo is not None and ci.message_end_time < lo:
            continue
        if hi is not None and ci.message_start_time >= hi:
            continue
        here = [cid for cid in ci.message_index_offsets if cid in need]
        if not here:
            continue
        f.seek(ci.chunk_start_offset)
        raw = f.read(ci.chunk_length)
        if len(raw) != ci.chunk_length or raw[0] != 0x06:
            raise _Corrupt(f"chunk at byte {ci.chunk_start_offset} is cut short or not a chunk")
        pos = 9 + 8 + 8
        usize, _crc, clen = struct.unpack_from("<QII", raw, pos)
        pos += 16
        compression = raw[pos : pos + clen].decode()
        pos += clen
        (rlen,) = struct.unpack_from("<Q", raw, pos)
        pos += 8
        if pos + rlen > len(raw):
            raise _Corrupt(f"chunk at byte {ci.chunk_start_offset} is cut short")
        buf = _decompress(compression, raw[pos : pos + rlen], usize)
        del raw
        if len(buf) != usize:
            raise _Corrupt(f"chunk at byte {ci.chunk_start_offset} decompresses to {len(buf)} bytes, not {usize}")
        # the message index records follow the chunk
        idx_start = ci.chunk_start_offset + ci.chunk_length
        f.seek(idx_start)
        idx = f.read(ci.message_index_length)
        if len(idx) != ci.message_index_length:
            raise _Corrupt(f"message index after chunk at byte {ci.chunk_start_offset} is cut short")
        u8 = np.frombuffer(buf, dtype=np.uint8)
        for cid in here:
            o = ci.message_index_offsets[cid] - idx_start
            op, _len = _REC.unpack_from(idx, o)
            if op != 0x07:
                raise _Corrupt(f"message index for channel {cid} not where the chunk index says")
            _rcid, nbytes = struct.unpack_from("<HI", idx, o + 9)
            pairs = np.frombuffer(idx, dtype="<u8", count=nbytes // 8, offset=o + 9 + 6).reshape(-1, 2)
            lt = pairs[:, 0]
            off = pairs[:, 1]
            if windowed:
                m = np.ones(lt.size, dtype=bool)
                if lo is not None:
                    m &= lt >= lo
                if hi is not None:
                    m &= lt < hi
                lt, off = lt[m], off[m]
            if lt.size == 0:
                continue
            off = off.astype(np.int64)
            if int(off.max()) + _MSG_HEADER > len(buf) or (u8[off] != 0x05).any():
                raise _Corrupt(f"message index for channel {cid} does not match the chunk's records")
            # record lengths (u64 after the opcode byte), gathered for all messages at once
            lengths = u8[off[:, None] + np.arange(1, 9)].copy().view("<u8").ravel().astype(np.int64)
            ends = off + 9 + lengths
            if int(ends.max()) > len(buf):
                raise _Corrupt(f"message records of channel {cid} run past their chunk")
            data = [buf[a:b] for a, b in zip((off + _MSG_HEADER).tolist(), ends.tolist())]
            cols = _decode(topics[cid], data, need[cid], path, first=seen[cid])
            seen[cid] += len(data)
            tcol[cid].add(lt.view(np.int64))
            for fld in need[cid]:
                vcol[(cid, fld)].add(cols[fld])
    times = {cid: c.array() for cid, c in tcol.items()}
    return times, {k: c.array() for k, c in vcol.items()}


def _collect_iter(reader, topics: dict[int, _Topic], want: set[int], lo, hi):
    names = [topics[cid].topic for cid in want]
    t: dict[int, list[int]] = defaultdict(list)
    payloads: dict[int, list[bytes]] = defaultdict(list)
    for _s, ch, msg in reader.iter_messages(topics=names, starting_at=lo, ending_before=hi, log_time_order=False):
        if ch.id in want:
            t[ch.id].append(msg.log_time)
            payloads[ch.id].append(msg.data)
    return {cid: np.asarray(v, dtype=np.uint64) for cid, v in t.items()}, payloads


def _read_linear(f, path, cmap, extra_meta, channels, window, metadata) -> Log:
    """An MCAP without a summary section: one pass with the non-seeking reader."""
    from mcap.reader import NonSeekingReader

    f.seek(0)
    topics: dict[int, _Topic] = {}
    times: dict[int, list[int]] = defaultdict(list)
    payloads: dict[int, list[bytes]] = defaultdict(list)
    try:
        rd = NonSeekingReader(f)
        for schema, ch, msg in rd.iter_messages(log_time_order=False):
            if ch.id not in topics:
                topics[ch.id] = _Topic(ch, schema)
            times[ch.id].append(msg.log_time)
            payloads[ch.id].append(msg.data)
    except Exception as exc:
        raise _corrupt(path, exc) from None
    for cid, tp in topics.items():
        if tp.encoding == "json":
            flds = _json_fields(tp.schema)
            if flds is None:
                try:
                    flds = _numeric_keys(json.loads(payloads[cid][0]))
                except ValueError as exc:
                    raise LogError(f"topic '{tp.topic}': message is not JSON ({exc})", path=path) from None
            tp.fields = flds
        else:
            tp.fields = _fields_of(None, tp, path)
    t0 = min((min(v) for v in times.values() if v), default=0)
    lo, hi = _window_ns(window, t0)
    pl = plan(_sources(topics), cmap, wanted=channels, path=path)
    warnings = list(pl.warnings)
    quality: dict[str, dict[str, int]] = {}
    out = {}
    decoded: dict[int, dict[str, np.ndarray]] = {}
    for p in pl.channels:
        cid, fld = p.source.key
        lt = np.asarray(times[cid], dtype=np.uint64)
        data = payloads[cid]
        m = np.ones(lt.size, dtype=bool)
        if lo is not None:
            m &= lt >= lo
        if hi is not None:
            m &= lt < hi
        if cid not in decoded:
            flds = [q.source.key[1] for q in pl.channels if q.source.key[0] == cid]
            sel = [d for d, k in zip(data, m) if k]
            decoded[cid] = _decode(topics[cid], sel, flds, path)
        t = (lt[m].astype(np.int64) - np.int64(t0)).astype(np.float64) * 1e-9
        ch = finish_channel(p, t, decoded[cid][fld], path=path, warnings=warnings, quality=quality, sort=True)
        if ch is not None:
            out[p.name] = ch
    return Log(path=path, format=_format_name(topics, None), metadata={**metadata, **extra_meta},
               channels=out, t0_ns=int(t0), warnings=warnings, quality=quality)


# --- decoding payloads ------------------------------------------------------------------
def _decode(tp: _Topic, data: list[bytes], fields: list[str], path, first: int = 0) -> dict[str, np.ndarray]:
    """Numeric `fields` of the payloads `data` (message numbers start at `first`)."""
    n = len(data)
    if n == 0:
        return {f: np.empty(0) for f in fields}
    if tp.encoding == "json":
        return _decode_json(tp, data, fields, path, first)
    dec = _decoder_for(tp)
    cols = {f: np.empty(n) for f in fields}
    try:
        for i, d in enumerate(data):
            msg = dec(d)
            for f in fields:
                cols[f][i] = getattr(msg, f)
    except Exception as exc:
        raise LogError(f"topic '{tp.topic}': message {first + i} cannot be decoded ({exc})", path=path) from None
    return cols


def _decode_json(tp: _Topic, data: list[bytes], fields: list[str], path, first: int = 0) -> dict[str, np.ndarray]:
    blob = b"\n".join(data)
    if blob.count(b"\n") == len(data) - 1:  # one message per line: pyarrow's bulk reader
        try:
            import pyarrow as pa
            import pyarrow.json as pj

            schema = pa.schema([(f, pa.float64()) for f in fields])
            table = pj.read_json(
                pa.py_buffer(blob),
                read_options=pj.ReadOptions(use_threads=False, block_size=max(1 << 20, min(len(blob) + 1, 1 << 26))),
                parse_options=pj.ParseOptions(explicit_schema=schema, unexpected_field_behavior="ignore"),
            )
            if table.num_rows == len(data):
                return {f: arrow_floats(table.column(f)) for f in fields}
        except Exception:
            pass  # NaN literals, nested values, ...: the exact path below says what is wrong
    cols = {f: np.empty(len(data)) for f in fields}
    loads = json.loads
    for i, d in enumerate(data):
        try:
            obj = loads(d)
        except ValueError as exc:
            raise LogError(f"topic '{tp.topic}': message {first + i} is not valid JSON ({exc})", path=path) from None
        if not isinstance(obj, dict):
            raise LogError(f"topic '{tp.topic}': message {first + i} is not a JSON object", path=path)
        for f in fields:
            v = obj.get(f)
            if v is None:
                cols[f][i] = np.nan
            elif isinstance(v, (int, float)) and not isinstance(v, bool):
                cols[f][i] = v
            else:
                raise LogError(f"topic '{tp.topic}', field '{f}': message {first + i} holds {v!r}, not a number", path=path)
    return cols
