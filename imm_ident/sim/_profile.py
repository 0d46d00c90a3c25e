"""Reading a simulator's machine from a profile: numbers, sections and curves.

Both simulators (`imm_ident.sim.servo`, `imm_ident.sim.valve`) read their profile through
these, so a missing value gives the one form of error everywhere: a `ProfileError`
naming the key, the model that needs it and where the value comes from (the fitter that
writes it, or that it is construction data: `imm_ident.fitters.core.access`).
"""

from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np

from imm_ident.errors import ProfileError
from imm_ident.fitters.core.access import has_value, provider_hint, value
from imm_ident.fitters.core.access import key_path as _path
from imm_ident.models import curves


def missing(key: str | Sequence[str], needed_by: str) -> ProfileError:
    """The error for a value the profile does not have."""
    path = _path(key)
    return ProfileError(f"missing {'.'.join(path)} (needed by the {needed_by}; {provider_hint(path)})")


def section(profile: Mapping, key: str | Sequence[str], needed_by: str) -> Mapping:
    """The mapping at `key` ("section.name" or a key path), or the 'missing' error naming
    the first part of the path that is not there."""
    path = _path(key)
    node: Any = profile
    for i, part in enumerate(path):
        if not isinstance(node, Mapping) or part not in node:
            raise missing(path[: i + 1], needed_by)
        node = node[part]
    if not isinstance(node, Mapping):
        raise ProfileError(f"{'.'.join(path)} is not a section (needed by the {needed_by})")
    return node


def number(profile: Mapping, key: str | Sequence[str], needed_by: str, default: float | None = None) -> float:
    """The value [SI] at `key`, `default` when it is missing and a default is given, else
    the 'missing' error; a value that is there but no number is an error of its own."""
    path = _path(key)
    if has_value(profile, path):
        return value(profile, path, needed_by=needed_by)
    node: Any = section(profile, path[:-1], needed_by) if len(path) > 1 else profile
    entry = node.get(path[-1])
    if isinstance(entry, Mapping):
        entry = entry.get("value")
    if entry is None:
        if default is not None:
            return float(default)
        raise missing(path, needed_by)
    raise ProfileError(f"{'.'.join(path)} is not a number: {entry!r} (needed by the {needed_by})")


def curve(profile: Mapping, key: str | Sequence[str], needed_by: str, *, min_knots: int = 1) -> dict[str, Any]:
    """The profile curve at `key` as {x, y, interpolation} (x, y float arrays), checked as
    `imm_ident.models.curves` evaluates it, with at least `min_knots` knots."""
    path = _path(key)
    entry = section(profile, path, needed_by)
    name = ".".join(path)
    if "x" not in entry or "y" not in entry:
        raise ProfileError(f"{name} is not a curve with x and y (needed by the {needed_by})")
    try:
        x, y, _ = curves.curve_knots(entry)
    except (TypeError, ValueError) as exc:
        raise ProfileError(f"{name} is not a usable curve: {exc}") from None
    if x.size < min_knots:
        raise ProfileError(f"{name} is not a usable curve: it needs at least {min_knots} knots, has {x.size}")
    return {"x": np.asarray(x, dtype=float), "y": np.asarray(y, dtype=float), "interpolation": str(entry.get("interpolation", "linear"))}
