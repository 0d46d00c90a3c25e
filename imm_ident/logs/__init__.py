"""Reading and writing machine logs (logs.md): MCAP and CSV to one `Log` in SI.

    from imm_ident.logs import read_log, write_log
    log = read_log("dry_run_1.mcap", channel_map="press-7.map.yaml")
    log["cylinder_pressure"].values      # Pa gauge
    write_log("copy.csv", log, units={"cylinder_pressure": "bar"}, sep=";", decimal=",")
"""

from __future__ import annotations

from pathlib import Path
from typing import Iterable, Mapping

from imm_ident.errors import LogError
from imm_ident.logs.maps import ChannelMap, load_map
from imm_ident.logs.model import EXPERIMENTS, Channel, Log
from imm_ident.logs.writer import write_log

__all__ = ["EXPERIMENTS", "Channel", "ChannelMap", "Log", "load_map", "read_log", "read_logs", "write_log"]

_MCAP_MAGIC = b"\x89MCAP0\r\n"


def log_format(path: Path) -> str:
    """'mcap' or 'csv', from the suffix, else from the file's first bytes."""
    suffix = path.suffix.lower()
    if suffix == ".mcap":
        return "mcap"
    if suffix in (".csv", ".txt", ".tsv"):
        return "csv"
    with open(path, "rb") as f:
        head = f.read(8)
    return "mcap" if head == _MCAP_MAGIC else "csv"


def read_log(
    path: str | Path,
    *,
    channel_map: "str | Path | Mapping | ChannelMap | None" = None,
    channels: Iterable[str] | None = None,
    window: tuple[float | None, float | None] | None = None,
) -> Log:
    """Read one log (MCAP or CSV) into a `Log` of canonical SI channels.

    Parameters
    ----------
    path : the log file; ``NAME.map.yaml`` / ``NAME.meta.yaml`` beside it are applied.
    channel_map : a channel map (file, plain mapping or `ChannelMap`) for this log; the
        sidecar map, when present, is laid over it.
    channels : read only these (canonical) channels; others are not decoded.
    window : (start, end) [s] relative to the log start; only samples with
        ``start <= t < end`` are read (either bound may be None).

    Raises `LogError` (exit code 2) with a one-line message naming the file and the
    channel or line; recoverable problems (a few NaNs, duplicate stamps) are listed in
    `Log.warnings` instead.
    """
    from imm_ident.logs.maps import effective_map

    path = Path(path)
    if not path.exists():
        raise LogError("no such file", path=path)
    if path.is_dir():
        raise LogError("is a directory, not a log", path=path)
    if path.stat().st_size == 0:
        raise LogError("empty file", path=path)
    cmap, meta = effective_map(path, load_map(channel_map))
    wanted = None if channels is None else list(channels)
    if window is not None:
        if len(window) != 2:
            raise LogError("window must be (start, end) in seconds", path=path)
        lo, hi = window
        if lo is not None and hi is not None and hi < lo:
            raise LogError(f"window end {hi} s is before its start {lo} s", path=path)
    if log_format(path) == "mcap":
        from imm_ident.logs.mcap_reader import read_mcap

        log = read_mcap(path, cmap=cmap, extra_meta=meta, channels=wanted, window=window)
    else:
        from imm_ident.logs.csv_reader import read_csv

        log = read_csv(path, cmap=cmap, extra_meta=meta, channels=wanted, window=window)
    exp = log.metadata.get("experiment")
    if exp is not None and exp not in EXPERIMENTS:
        log.warnings.append(f"metadata: unknown experiment '{exp}' (one of: {', '.join(EXPERIMENTS)})")
    return log


def read_logs(
    paths: Iterable[str | Path],
    *,
    channel_map: "str | Path | Mapping | ChannelMap | None" = None,
    channels: Iterable[str] | None = None,
    window: tuple[float | None, float | None] | None = None,
) -> list[Log]:
    """`read_log` for each path, with one channel map for all (``--map``)."""
    cmap = load_map(channel_map)
    chans = None if channels is None else list(channels)
    return [read_log(p, channel_map=cmap, channels=chans, window=window) for p in paths]
