"""The topics of an MCAP log: numeric fields from the schemas without decoding a
message, the decoder of each topic, and decoding a topic's payloads into columns
(`imm_ident.logs.mcap_reader` says which messages are read)."""

from __future__ import annotations

import contextlib
import io
import json
from collections import defaultdict
from typing import Any

import numpy as np

from imm_ident.errors import LogError
from imm_ident.logs import mcap_records as rec
from imm_ident.logs.model import TopicInfo
from imm_ident.logs.resolve import Source, arrow_floats


EXPERIMENT_RECORD = "imm_ident.experiment"
_SINGLE_FIELDS = ("data", "value")
_ROS_NUMERIC = {
    "float32", "float64", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "byte", "char",
}
_MSG_HEADER = 9 + 2 + 4 + 8 + 8  # opcode, length, channel_id, sequence, log_time, publish_time


def _corrupt(path, exc: BaseException) -> LogError:
    text = str(exc).strip() or type(exc).__name__
    return LogError(f"truncated or corrupt MCAP file: {text.splitlines()[0][:200]}", path=path)


@contextlib.contextmanager
def _quiet():
    """Keep a dependency's prints off stderr (mcap_ros2's schema parser prints its errors)."""
    sink = io.StringIO()
    with contextlib.redirect_stderr(sink), contextlib.redirect_stdout(sink):
        yield sink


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


# --- topics -------------------------------------------------------------------------
class _Topic:
    """One MCAP channel: what it is, whether it can be read, what was found of it."""

    def __init__(self, channel: rec.Channel, schema: rec.Schema | None):
        self.channel = channel
        self.schema = schema
        self.topic: str = channel.topic
        self.encoding: str = channel.message_encoding
        self.fields: list[str] = []
        self.decoder = None
        self.note: str | None = None  # why the topic is not read (None: it is)
        self.ready = False  # fields known (a schemaless JSON topic waits for a message)
        self.count = 0  # messages found

    def info(self, names: list[str]) -> TopicInfo:
        s = self.schema
        note = self.note
        if note is None and not self.fields:
            note = "no numeric fields" if self.count else None
        return TopicInfo(self.topic, self.encoding, s.name if s else "", s.encoding if s else "", self.count,
                         tuple(names), note)


def _prepare(tp: _Topic) -> None:
    """Decide whether `tp` can be read and, from its schema, which numeric fields it has."""
    if tp.note is not None:
        return
    enc, sch = tp.encoding, tp.schema
    try:
        if enc == "json":
            flds = _json_fields(sch)
            tp.fields, tp.ready = (flds, True) if flds is not None else ([], False)
        elif enc == "protobuf":
            if sch is None or sch.encoding != "protobuf":
                tp.note = "protobuf message without a protobuf schema"
            else:
                tp.fields, tp.ready = _proto_fields(_decoder_for(tp)), True
        elif enc == "cdr":
            if sch is None or sch.encoding != "ros2msg":
                what = f"a '{sch.encoding}' schema" if sch is not None else "no schema"
                tp.note = f"ROS 2 message with {what} (only ros2msg schemas are read; IDL is not)"
            else:
                _decoder_for(tp)  # a type its parser refuses is found now, not mid-read
                tp.fields, tp.ready = _ros2_fields(sch), True
        else:
            tp.note = f"message encoding '{enc}' is not read (json, protobuf, ROS 2 cdr)"
    except Exception as exc:
        text = (str(exc).strip() or type(exc).__name__).splitlines()[0][:120]
        tp.note = f"schema '{sch.name if sch else ''}' cannot be parsed ({text})"
        tp.fields, tp.ready, tp.decoder = [], False, None


def _decoder_for(tp: _Topic):
    if tp.decoder is None:
        if tp.encoding == "protobuf":
            from mcap_protobuf.decoder import DecoderFactory
        else:
            from mcap_ros2.decoder import DecoderFactory
        with _quiet():
            tp.decoder = DecoderFactory().decoder_for(tp.encoding, _mcap_schema(tp.schema))
        if tp.decoder is None:
            raise ValueError(f"no {tp.encoding} decoder for schema encoding '{tp.schema.encoding}'")
    return tp.decoder


def _mcap_schema(s: rec.Schema):
    from mcap.records import Schema

    return Schema(id=s.id, name=s.name, encoding=s.encoding, data=s.data)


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
    i = 0
    try:
        with _quiet():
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
