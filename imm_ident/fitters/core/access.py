"""Reading a fitter's inputs from a profile: one way, with one error when a value is missing.

Every fitter reads scalars (`value`), construction constants (`constant`) and the ambient
pressure (`ambient`) through these functions. A missing value raises a one-line
ProfileError that names the key, the command that needs it and where the value comes
from (`provider_hint`: the fitter that writes the key, or that it is construction data).
"""

from __future__ import annotations

from typing import Any, Sequence

from imm_ident.errors import ProfileError
from imm_ident.models.oil import AMBIENT_PRESSURE

__all__ = ["AMBIENT_PRESSURE", "ambient", "constant", "has_value", "key_path", "provider_hint", "value"]

# where the values of a section come from, when no fitter writes them
_GIVEN = {
    "constants": "it is construction data: add it to the profile's constants",
    "polymer": "add it to the polymer's section (data sheet)",
    "polymers": "add it to the polymer's section (data sheet)",
    "oil": "add it to the oil section (oil data sheet)",
}


def key_path(key: str | Sequence[str]) -> tuple[str, ...]:
    """A profile key as a key path: "oil.cylinder.beta0" -> ("oil", "cylinder", "beta0")."""
    return tuple(key.split(".")) if isinstance(key, str) else tuple(key)


def provider_hint(key: str | Sequence[str]) -> str:
    """Where the value at `key` comes from, as the tail of a 'missing' message: the
    fitter whose registry entry writes it (`imm_ident.registry`), else where a given
    value is found."""
    from imm_ident.registry import writers

    path = key_path(key)
    who = writers(".".join(path))
    if len(who) == 1:
        return f"run `imm-ident fit {who[0]}` first"
    if path and path[0] in _GIVEN:
        return _GIVEN[path[0]]
    if who:
        return "run " + " or ".join(f"`imm-ident fit {w}`" for w in who) + " first"
    return "add it to the profile"


def _lookup(profile: dict[str, Any], path: tuple[str, ...]) -> float | None:
    node: Any = profile
    for part in path:
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    if isinstance(node, dict):
        node = node.get("value")
    if node is None or isinstance(node, bool):
        return None
    try:
        return float(node)
    except (TypeError, ValueError):
        return None


def has_value(profile: dict[str, Any], key: str | Sequence[str]) -> bool:
    """Whether the profile holds a numeric value at `key` ("section.name" or a key path)."""
    return _lookup(profile, key_path(key)) is not None


def value(profile: dict[str, Any], key: str | Sequence[str], *, needed_by: str, default: float | None = None, hint: str | None = None) -> float:
    """The value [SI] at `key` ("section.name" or a key path), `default` when it is
    missing and a default is given, else a ProfileError: "profile has no KEY (needed by
    `imm-ident fit NEEDED_BY`; HINT)"."""
    path = key_path(key)
    v = _lookup(profile, path)
    if v is not None:
        return v
    if default is not None:
        return float(default)
    raise ProfileError(f"profile has no {'.'.join(path)} (needed by `imm-ident fit {needed_by}`; {hint or provider_hint(path)})")


def constant(profile: dict[str, Any], name: str, needed_by: str) -> float:
    """A construction constant [SI] of profile.md's constants section, or a ProfileError."""
    return value(profile, ("constants", name), needed_by=needed_by)


def ambient(profile: dict[str, Any]) -> float:
    """Ambient (= tank) pressure p0 [Pa, absolute]; 101325 Pa when the profile does not say (logs.md)."""
    return value(profile, ("constants", "ambient_pressure"), needed_by="", default=AMBIENT_PRESSURE)
