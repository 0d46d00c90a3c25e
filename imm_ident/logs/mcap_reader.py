"""MCAP logs (logs.md, "MCAP"): JSON, protobuf and ROS 2 messages.

Each message holds one or more numeric fields; a field is a channel named by the field
(``topic/field`` when two topics share a field name); a topic whose only numeric field is
``data`` or ``value`` names its channel by the topic's last path element
(``/imm/cylinder_pressure``). Time is the message record's ``log_time`` [ns]; units come
from the channel metadata ``unit.<field>``; the experiment words from the Metadata record
``imm_ident.experiment``.

Which path a file takes:

- **Indexed** (a summary with a chunk index and message indexes): chunk by chunk through
  the chunk index; only chunks that hold a wanted topic and overlap the time window are
  decompressed (CRC checked), and the wanted messages are found through the chunk's
  message index, checked against the records it points at (opcode, channel), their times
  read from the records. An index that does not match its chunk is not trusted: that
  chunk is walked record by record. Channels and schemas the summary does not repeat
  are taken from the data section: its top-level records, then the chunks in order until
  every channel the indexes name is known (usually the first chunk).
- **Linear** (anything else: no summary, no chunk or message indexes): one walk over
  every record of the data section and of every chunk.

Both check every CRC they come across (chunks, the summary; the data section's on a whole
read) and raise `LogError` naming the record and its byte offset. A topic the reader
cannot decode (another message encoding, an IDL schema, a ROS 2 type its parser refuses)
is listed in `Log.topics` with the reason and its message count, and the other topics are
read. Dependencies are never allowed to print on stderr.

Speed: field names come from the schemas, so choosing channels costs no decoding. JSON
payloads of one topic within a chunk are parsed in bulk by pyarrow's JSON reader straight
into columns (``json.loads`` per message is the fallback); protobuf and ROS 2 use the mcap
decoder factories per message.

This module decides what to read; `mcap_topics` knows the topics (fields, decoders,
decoding) and `mcap_scan` collects the messages, `mcap_records` reads the records.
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
from imm_ident.logs import mcap_records as rec
from imm_ident.logs.maps import ChannelMap
from imm_ident.logs.mcap_scan import _Collector, _Defs, _gather_u64, _index_offsets, _scan_chunk
from imm_ident.logs.mcap_topics import EXPERIMENT_RECORD, _MSG_HEADER, _Topic, _corrupt, _numeric_keys, _prepare, _sources
from imm_ident.logs.model import Log, TopicInfo
from imm_ident.logs.resolve import finish_channel, plan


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
        try:
            return _read(f, size, path, cmap, extra_meta, channels, window)
        except rec.Corrupt as exc:
            raise _corrupt(path, exc) from None


def _read(f, size: int, path, cmap, extra_meta, channels, window) -> Log:
    if f.read(len(rec.MAGIC)) != rec.MAGIC:
        raise rec.Corrupt("not an MCAP file: no magic", 0)
    footer = rec.read_footer(f, size)
    summary = rec.read_summary(f, size, footer) if footer is not None and footer[0] else None
    why = None
    if summary is not None and _indexed(summary):
        log = _read_indexed(f, summary, path, cmap, extra_meta, channels, window)
        if log is not None:
            return log
        why = ("the message indexes do not hold the messages the statistics count, or name channels no "
               "Channel record defines: read record by record")
    elif summary is not None and summary.chunk_indexes:
        why = "the chunks have no message indexes: read record by record"
    end = summary.start if summary is not None else (size - len(rec.MAGIC) - rec.FOOTER_SIZE if footer else size)
    log = _read_linear(f, end, path, cmap, extra_meta, channels, window)
    if why:
        log.notes.append(why)
    return log


def _indexed(s: rec.Summary) -> bool:
    """Can the chunks be read through the summary's chunk and message indexes?"""
    if not s.chunk_indexes or not all(ci.message_index_offsets for ci in s.chunk_indexes):
        return False
    return s.statistics is None or s.statistics.chunk_count == len(s.chunk_indexes)


def _used_channels(s: rec.Summary) -> set[int]:
    used = {cid for ci in s.chunk_indexes for cid in ci.message_index_offsets}
    if s.statistics is not None:
        used |= {cid for cid, n in s.statistics.channel_message_counts.items() if n}
    return used


def _outside_chunks(f, end: int, first: int, defs: _Defs) -> tuple[dict[str, str], tuple[int, int] | None]:
    """Metadata words and the DataEnd record (offset, CRC) of the data section, found by
    walking its top-level records from `first` without reading chunk bodies (a file
    without a metadata index may have its Metadata records anywhere between chunks); the
    Schema and Channel records there go into `defs`."""
    meta: dict[str, str] = {}
    data_end = None
    pos = first
    while pos + 9 <= end:
        f.seek(pos)
        op, n = struct.unpack("<BQ", f.read(9))
        if pos + 9 + n > end:
            raise rec.Corrupt(f"{rec.NAMES.get(op, 'record')} record runs past the data section (truncated file?)", pos)
        if op == rec.METADATA:
            name, words = rec.metadata(_body_at(f, pos, n))
            if name == EXPERIMENT_RECORD:
                meta.update(words)
        elif op == rec.DATA_END:
            data_end = (pos, struct.unpack("<I", f.read(4))[0] if n >= 4 else 0)
            break
        elif op in (rec.SCHEMA, rec.CHANNEL):
            defs.add(op, _body_at(f, pos, n))
        pos += 9 + n
    return meta, data_end


def _body_at(f, pos: int, n: int) -> rec.Body:
    f.seek(pos)
    raw = f.read(9 + n)
    return rec.body(raw, 0, pos)[1]


def _check_data_crc(f, data_end: tuple[int, int] | None) -> None:
    if data_end is None or not data_end[1]:
        return
    at, crc = data_end
    f.seek(0)
    got, left = 0, at
    while left > 0:
        block = f.read(min(left, 1 << 24))
        if not block:
            break
        got = rec.crc32(block, got)
        left -= len(block)
    if got != crc:
        raise rec.Corrupt(f"data section CRC mismatch (stored {crc:#010x}, computed {got:#010x}; DataEnd record)", at)


def _read_indexed(f, summary: rec.Summary, path, cmap, extra_meta, channels, window) -> Log | None:
    """Chunk by chunk through the summary; None when the indexes turn out not to hold."""
    stats = summary.statistics
    counts = dict(stats.channel_message_counts) if stats is not None else None
    notes: list[str] = []
    # metadata words and the DataEnd record: a walk over the records between the chunks
    defs = _Defs(summary.schemas, summary.channels)
    metadata, data_end = _outside_chunks(f, summary.start, len(rec.MAGIC), defs)
    used = _used_channels(summary)
    if not defs.cover(used):  # not repeated in the summary: from the chunks, in order
        n = 0
        for ci in summary.chunk_indexes:
            if defs.cover(used):
                break
            _scan_chunk(_load_chunk(f, ci)[0], 0, defs)
            n += 1
        if not defs.cover(used):
            return None
        notes.append(f"channels or schemas not repeated in the summary: taken from the data section "
                     f"({n} chunk{'s' if n != 1 else ''} walked)")
    topics = defs.topics()
    for tp in topics.values():
        _prepare(tp)
    # schemaless JSON topics: the fields of their first message
    chunk_of: dict[int, list[rec.ChunkIndex]] = defaultdict(list)
    for ci in summary.chunk_indexes:
        for cid in ci.message_index_offsets:
            chunk_of[cid].append(ci)
    for cid, tp in topics.items():
        if tp.note is None and not tp.ready and chunk_of.get(cid):
            ci = chunk_of[cid][0]
            buf, u8, idx = _load_chunk(f, ci)
            off = _index_offsets(idx, _index_at(ci, cid), cid, u8)
            if off is None:
                off = _scan_chunk(buf, 0).get(cid)
            if off is not None and off.size:
                _first_json_fields(tp, buf, u8, int(off[0]), path)
    t0 = stats.message_start_time if (stats is not None and stats.message_count) else None
    if t0 is None:
        t0 = min(ci.message_start_time for ci in summary.chunk_indexes)
    pl = plan(_sources(topics), cmap, wanted=channels, path=path)
    need = _needed(pl)
    lo, hi = _window_ns(window, t0)
    sizes = {cid: counts.get(cid) for cid in need} if (counts is not None and window is None) else {}
    col = _Collector(topics, need, sizes, (lo, hi), path)
    found: dict[int, int] = defaultdict(int)
    if channels is None and window is None:  # a whole read: the data section's CRC too
        _check_data_crc(f, data_end)
    for ci in summary.chunk_indexes:
        if lo is not None and ci.message_end_time < lo:
            continue
        if hi is not None and ci.message_start_time >= hi:
            continue
        here = [cid for cid in ci.message_index_offsets if cid in need]
        if not here:
            continue
        buf, u8, idx = _load_chunk(f, ci)
        scanned = None  # the chunk's message offsets from its records, once its index failed
        for cid in here:
            off = _index_offsets(idx, _index_at(ci, cid), cid, u8) if scanned is None else None
            if off is None:  # the index does not match the records: walk the chunk
                if scanned is None:
                    scanned = _scan_chunk(buf, 0)
                    notes.append(f"message index of the chunk at byte {ci.chunk_start_offset} does not match "
                                 f"its records: that chunk was read record by record")
                off = scanned.get(cid, np.empty(0, np.int64))
            found[cid] += off.size
            col.add(cid, u8, buf, off)
    # message counts of every topic: the statistics, else the message indexes
    for cid, tp in topics.items():
        if cid in need and window is None:
            tp.count = found[cid]
        elif counts is not None:
            tp.count = counts.get(cid, 0)
        else:
            tp.count = _index_count(f, chunk_of.get(cid, []), cid)
    if counts is not None and window is None and any(found[c] != counts.get(c, 0) for c in need):
        return None  # the indexes do not hold what the statistics say: trust the records
    times, columns = col.arrays()
    log = _finish(path, topics, pl, times, columns, t0, window, {**metadata, **extra_meta})
    log.notes.extend(notes)
    return log


def _load_chunk(f, ci: rec.ChunkIndex):
    f.seek(ci.chunk_start_offset)
    raw = f.read(ci.chunk_length)
    if len(raw) != ci.chunk_length:
        raise rec.Corrupt("chunk is cut short (truncated file?)", ci.chunk_start_offset)
    op, b = rec.body(raw, 0, ci.chunk_start_offset)
    if op != rec.CHUNK:
        raise rec.Corrupt("chunk index does not point at a Chunk record", ci.chunk_start_offset)
    buf = rec.open_chunk(raw, b, _decompress)
    del raw
    idx = f.read(ci.message_index_length)
    if len(idx) != ci.message_index_length:
        raise rec.Corrupt("message index after the chunk is cut short", ci.chunk_start_offset + ci.chunk_length)
    return buf, np.frombuffer(buf, dtype=np.uint8), idx


def _decompress(compression: str, data, size: int, at: int) -> bytes:
    return rec.decompress(compression, data, size, at)


def _index_at(ci: rec.ChunkIndex, cid: int) -> int:
    """Where channel `cid`'s message index starts in the bytes after the chunk."""
    return ci.message_index_offsets[cid] - ci.chunk_start_offset - ci.chunk_length


def _index_count(f, cis: list[rec.ChunkIndex], cid: int) -> int:
    n = 0
    for ci in cis:
        f.seek(ci.message_index_offsets[cid])
        head = f.read(15)
        if len(head) == 15:
            op, _n, rcid, nbytes = struct.unpack("<BQHI", head)
            if op == rec.MESSAGE_INDEX and rcid == cid:
                n += nbytes // 16
    return n


def _first_json_fields(tp: _Topic, buf, u8, off: int, path) -> None:
    end = off + 9 + int(_gather_u64(u8, np.array([off + 1]))[0])
    try:
        tp.fields = _numeric_keys(json.loads(buf[off + _MSG_HEADER : end]))
    except ValueError as exc:
        raise LogError(f"topic '{tp.topic}': message is not JSON ({exc})", path=path) from None
    tp.ready = True


def _read_linear(f, end: int, path, cmap, extra_meta, channels, window) -> Log:
    """Every record of the data section in turn (files the summary cannot serve)."""
    f.seek(0)
    data = f.read(end)
    defs = _Defs()
    metadata: dict[str, str] = {}
    parts: dict[int, list[tuple[Any, np.ndarray]]] = defaultdict(list)  # (buffer, record offsets)
    loose: dict[int, list[int]] = defaultdict(list)  # message records outside chunks
    for op, b in rec.walk(data, len(rec.MAGIC), len(data)):
        if op == rec.MESSAGE:
            if b.end - b.pos < _MSG_HEADER - 9:
                raise rec.Corrupt("Message record is cut short", b.at)
            loose[struct.unpack_from("<H", data, b.pos)[0]].append(b.at)
        elif op == rec.CHUNK:
            buf = rec.open_chunk(data, b, _decompress)
            for cid, off in _scan_chunk(buf, 0, defs).items():
                parts[cid].append((buf, off))
        elif op in (rec.SCHEMA, rec.CHANNEL):
            defs.add(op, b)
        elif op == rec.METADATA:
            name, words = rec.metadata(b)
            if name == EXPERIMENT_RECORD:
                metadata.update(words)
        elif op == rec.DATA_END:
            crc = struct.unpack_from("<I", data, b.pos)[0] if b.end - b.pos >= 4 else 0
            if crc and rec.crc32(memoryview(data)[: b.at]) != crc:
                raise rec.Corrupt("data section CRC mismatch (DataEnd record)", b.at)
            break
    for cid, off in loose.items():
        parts[cid].insert(0, (data, np.asarray(off, dtype=np.int64)))
    unknown = [cid for cid in parts if cid not in defs.channels]
    if unknown:
        raise rec.Corrupt(f"messages of channel {unknown[0]}, which no Channel record defines")
    topics = defs.topics()
    for tp in topics.values():
        _prepare(tp)
        if tp.note is None and not tp.ready and parts.get(tp.channel.id):
            buf, off = parts[tp.channel.id][0]
            _first_json_fields(tp, buf, np.frombuffer(buf, dtype=np.uint8), int(off[0]), path)
        tp.count = sum(o.size for _b, o in parts.get(tp.channel.id, []))
    starts = [int(_gather_u64(np.frombuffer(b, dtype=np.uint8), o + 15).min()) for ps in parts.values() for b, o in ps if o.size]
    t0 = min(starts) if starts else 0
    pl = plan(_sources(topics), cmap, wanted=channels, path=path)
    need = _needed(pl)
    col = _Collector(topics, need, {}, _window_ns(window, t0), path)
    for cid in need:
        for buf, off in parts.get(cid, []):
            col.add(cid, np.frombuffer(buf, dtype=np.uint8), buf, off)
    times, columns = col.arrays()
    return _finish(path, topics, pl, times, columns, t0, window, {**metadata, **extra_meta})


def _finish(path, topics, pl, times, columns, t0, window, metadata) -> Log:
    """Seconds from the log start, checked channels, the topic list."""
    seconds = {cid: (lt - np.int64(t0)) * 1e-9 for cid, lt in times.items()}
    warnings = list(pl.warnings)
    quality: dict[str, dict[str, int]] = {}
    out = {}
    names: dict[int, list[str]] = defaultdict(list)
    for p in pl.channels:
        cid, fld = p.source.key
        names[cid].append(p.name)
        t = seconds.get(cid)
        if t is None or t.size == 0:
            warnings.append(f"channel '{p.name}': no samples" + (" in the window" if window is not None else ""))
            continue
        ch = finish_channel(p, t, columns[(cid, fld)], path=path, warnings=warnings, quality=quality, sort=True)
        if ch is not None:
            out[p.name] = ch
    infos = [tp.info(names.get(cid, [])) for cid, tp in topics.items()]
    return Log(path=path, format=_format_name(infos, out), metadata=metadata, channels=out, t0_ns=int(t0),
               warnings=warnings, quality=quality, topics=infos)


def _format_name(infos: list[TopicInfo], channels) -> str:
    if channels:
        encs = sorted({i.message_encoding for i in infos if i.channels})
        return "mcap (" + ", ".join(encs) + ")"
    n = sum(i.messages for i in infos)
    if n == 0:
        return "mcap (no messages)"
    m = sum(1 for i in infos if i.messages)
    return f"mcap ({n} message{'s' if n != 1 else ''} on {m} topic{'s' if m != 1 else ''}, no numeric fields)"


def _needed(pl) -> dict[int, list[str]]:
    """The fields to decode per channel id, for the planned output channels."""
    need: dict[int, list[str]] = defaultdict(list)
    for p in pl.channels:
        cid, fld = p.source.key
        if fld not in need[cid]:
            need[cid].append(fld)
    return need


def _window_ns(window, t0: int) -> tuple[int | None, int | None]:
    if window is None:
        return None, None
    lo, hi = window
    return (
        None if lo is None else int(t0 + round(lo * 1e9)),
        None if hi is None else int(t0 + round(hi * 1e9)),
    )
