"""The `fits` records of a profile: what a fitter run wrote, from which logs (profile.md)."""

from __future__ import annotations

import datetime as _dt
import hashlib
import numbers
import os
from pathlib import Path
from typing import Any, Mapping, Sequence

from imm_ident.errors import BadInput


def now_utc() -> str:
    """ISO 8601 UTC time, seconds; from SOURCE_DATE_EPOCH when that is set (reproducible builds)."""
    sde = os.environ.get("SOURCE_DATE_EPOCH")
    if sde is not None and sde.strip():
        try:
            t = _dt.datetime.fromtimestamp(int(sde.strip()), tz=_dt.timezone.utc)
        except (ValueError, OverflowError, OSError):
            raise BadInput(f"SOURCE_DATE_EPOCH={sde!r} is not a whole number of seconds") from None
    else:
        t = _dt.datetime.now(tz=_dt.timezone.utc)
    return t.strftime("%Y-%m-%dT%H:%M:%SZ")


def sha256_file(path: str | Path) -> str:
    h = hashlib.sha256()
    try:
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
    except OSError as exc:
        raise BadInput(f"cannot read log for its checksum: {exc.strerror}", path=path) from None
    return h.hexdigest()


def _metric(name: str, v: Any) -> Any:
    if v is None or isinstance(v, bool):
        return v
    if isinstance(v, numbers.Integral):
        return int(v)
    if isinstance(v, numbers.Real):
        return float(v)
    raise BadInput(f"fits record: metric {name!r} is not a number: {v!r}")


def fits_record(
    *,
    subsystem: str,
    logs: Sequence[str | Path],
    method: str = "",
    metrics: Mapping[str, Any] | None = None,
    warnings: Sequence[str] = (),
    correlations: Mapping[str, float] | None = None,
) -> dict[str, Any]:
    """The `fits` record of one fitter run (profile.md): logs as given with their sha256,
    the method, metrics, warnings, this tool's version and the time (SOURCE_DATE_EPOCH);
    with `correlations` (`KEY:KEY` by key paths, as `FitResult.key_correlations` gives
    them) those too, where there are any."""
    from imm_ident import __version__

    extra = {"correlations": {str(k): float(v) for k, v in correlations.items()}} if correlations else {}
    return {
        "subsystem": str(subsystem),
        "logs": [{"path": str(p), "sha256": sha256_file(p)} for p in logs],
        "method": str(method),
        "metrics": {str(k): _metric(str(k), v) for k, v in (metrics or {}).items()},
        "warnings": [str(w) for w in warnings],
        "tool": f"imm-ident {__version__}",
        "created": now_utc(),
        **extra,
    }
