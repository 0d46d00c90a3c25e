"""Collecting an MCAP log's messages: columns per topic, and the scan of a chunk's
records for their message offsets (`imm_ident.logs.mcap_reader`)."""

from __future__ import annotations

import struct
from collections import defaultdict

import numpy as np

from imm_ident.logs import mcap_records as rec
from imm_ident.logs.mcap_topics import _MSG_HEADER, _Topic, _decode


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


class _Collector:
    """Times [ns] and decoded columns per topic, filled chunk by chunk."""

    def __init__(self, topics: dict[int, _Topic], need: dict[int, list[str]], sizes: dict[int, int | None],
                 window: tuple[int | None, int | None], path):
        self.topics, self.need, self.path = topics, need, path
        self.lo, self.hi = window
        self.t = {cid: _Column(sizes.get(cid), np.int64) for cid in need}
        self.v = {(cid, f): _Column(sizes.get(cid), np.float64) for cid, fl in need.items() for f in fl}
        self.seen = dict.fromkeys(need, 0)

    def add(self, cid: int, u8: np.ndarray, buf, off: np.ndarray) -> None:
        """Messages of channel `cid` whose records start at `off` in `buf` (`u8` its bytes)."""
        lt = _gather_u64(u8, off + 15)
        if self.lo is not None or self.hi is not None:
            m = np.ones(lt.size, dtype=bool)
            if self.lo is not None:
                m &= lt >= self.lo
            if self.hi is not None:
                m &= lt < self.hi
            lt, off = lt[m], off[m]
        if lt.size == 0:
            return
        ends = off + 9 + _gather_u64(u8, off + 1)
        if int(ends.max()) > u8.size or int(ends.min()) < _MSG_HEADER:
            raise rec.Corrupt(f"message records of channel {cid} run past their chunk")
        data = [buf[a:b] for a, b in zip((off + _MSG_HEADER).tolist(), ends.tolist())]
        cols = _decode(self.topics[cid], data, self.need[cid], self.path, first=self.seen[cid])
        self.seen[cid] += len(data)
        self.t[cid].add(lt)
        for f in self.need[cid]:
            self.v[(cid, f)].add(cols[f])

    def arrays(self):
        return {c: col.array() for c, col in self.t.items()}, {k: col.array() for k, col in self.v.items()}


def _gather_u64(u8: np.ndarray, at: np.ndarray) -> np.ndarray:
    """The little-endian u64 at each byte offset `at` of `u8`, as int64."""
    return u8[at[:, None] + np.arange(8)].copy().view("<i8").ravel()


class _Defs:
    """Schema and Channel records, as the summary repeats them or as the data section has them."""

    def __init__(self, schemas=None, channels=None):
        self.schemas: dict[int, rec.Schema] = dict(schemas or {})
        self.channels: dict[int, rec.Channel] = dict(channels or {})

    def add(self, op: int, b: rec.Body) -> None:
        if op == rec.SCHEMA:
            sch = rec.schema(b)
            self.schemas.setdefault(sch.id, sch)
        elif op == rec.CHANNEL:
            c = rec.channel(b)
            self.channels.setdefault(c.id, c)

    def cover(self, used: set[int]) -> bool:
        """Are the channels `used` and their schemas all known?"""
        return used <= set(self.channels) and all(
            self.channels[c].schema_id == 0 or self.channels[c].schema_id in self.schemas for c in used)

    def topics(self) -> dict[int, _Topic]:
        out = {}
        for cid, c in self.channels.items():
            out[cid] = tp = _Topic(c, self.schemas.get(c.schema_id) if c.schema_id else None)
            if c.schema_id and tp.schema is None:
                tp.note = f"its schema {c.schema_id} is in no Schema record of the file"
        return out


def _scan_chunk(buf: bytes, base: int, defs: _Defs | None = None) -> dict[int, np.ndarray]:
    """Message record offsets per channel in a chunk's records, walked one by one; the
    Schema and Channel records on the way go into `defs` when it is given."""
    offs: dict[int, list[int]] = defaultdict(list)
    for op, b in rec.walk(buf, 0, len(buf), base):
        if op == rec.MESSAGE:
            if b.end - b.pos < _MSG_HEADER - 9:
                raise rec.Corrupt("Message record is cut short", b.at)
            offs[struct.unpack_from("<H", buf, b.pos)[0]].append(b.pos - 9)
        elif defs is not None:
            defs.add(op, b)
    return {cid: np.asarray(v, dtype=np.int64) for cid, v in offs.items()}


def _index_offsets(idx: bytes, at: int, cid: int, u8: np.ndarray) -> np.ndarray | None:
    """Record offsets of channel `cid` from its message index at `at` of `idx`, or None
    when the index does not point at that channel's message records."""
    if at < 0 or at + 15 > len(idx):
        return None
    op, _n, rcid, nbytes = struct.unpack_from("<BQHI", idx, at)
    if op != rec.MESSAGE_INDEX or rcid != cid or nbytes % 16 or at + 15 + nbytes > len(idx):
        return None
    off = np.frombuffer(idx, dtype="<u8", count=nbytes // 16 * 2, offset=at + 15)[1::2].astype(np.int64)
    if off.size == 0:
        return off
    if int(off.min()) < 0 or int(off.max()) + _MSG_HEADER > u8.size or (u8[off] != rec.MESSAGE).any():
        return None
    if (u8[off + 9] | (u8[off + 10].astype(np.int64) << 8) != cid).any():
        return None
    return off
