"""The example profiles, and comparing profiles: as data (equal values of equal types), by comments."""

from __future__ import annotations

from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
SERVO = EXAMPLES / "demo-servo-01.yaml"
VALVE = EXAMPLES / "demo-valve-01.yaml"


def same_typed(a, b, where="") -> None:
    """Equal values of equal types, floats compared bit for bit (NaN equal to NaN)."""
    assert type(a) is type(b), f"{where}: {type(a).__name__} {a!r} vs {type(b).__name__} {b!r}"
    if isinstance(a, dict):
        assert list(a) == list(b), f"{where}: keys {list(a)} vs {list(b)}"
        for k in a:
            same_typed(a[k], b[k], f"{where}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            same_typed(x, y, f"{where}[{i}]")
    elif isinstance(a, float):
        assert repr(a) == repr(b), f"{where}: {a!r} vs {b!r}"
    else:
        assert a == b, f"{where}: {a!r} vs {b!r}"


def comment_lines(text: str) -> list[str]:
    return [ln.strip() for ln in text.splitlines() if ln.strip().startswith("#")]
