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


def _write_mcap(path: Path, log: Log, units, rename, chunk_size: int) -> None:
    from mcap.writer import CompressionType, Writer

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

    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as f:
        w = Writer(f, chunk_size=chunk_size, compression=CompressionType.ZSTD)
        w.start(profile="", library="imm_ident")
        ids = []
        for topic, fields, meta, _ns, _data in plan:
            schema = {
                "title": topic,
                "type": "object",
                "properties": {fld: {"type": "number"} for fld in fields},
            }
            sid = w.register_schema(name=f"imm_ident{topic.replace('/', '.')}", encoding="jsonschema",
                                    data=json.dumps(schema).encode())
            ids.append(w.register_channel(topic=topic, message_encoding="json", schema_id=sid, metadata=meta))
        if log.metadata:
            w.add_metadata("imm_ident.experiment", {str(k): str(v) for k, v in log.metadata.items()})
        # interleave the topics in log-time order, as a recorder would
        all_ns = np.concatenate([p[3] for p in plan]) if plan else np.empty(0, np.int64)
        which = np.concatenate([np.full(p[3].size, i, dtype=np.int32) for i, p in enumerate(plan)]) if plan else all_ns
        idx = np.concatenate([np.arange(p[3].size) for p in plan]) if plan else all_ns
        order = np.argsort(all_ns, kind="stable")
        datas = [p[4] for p in plan]
        seq = [0] * len(plan)
        add = w.add_message
        for lt, k, j in zip(all_ns[order].tolist(), which[order].tolist(), idx[order].tolist()):
            add(channel_id=ids[k], log_time=lt, data=datas[k][j], publish_time=lt, sequence=seq[k])
            seq[k] += 1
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
