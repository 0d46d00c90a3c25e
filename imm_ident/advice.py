"""What to do next (issue 15, item 5): the experiment of logs.md that would inform a parameter.

Each fitter's registry entry (`imm_ident.registry`, `Fitter.advice`) holds, per parameter,
one line naming the experiment kind of logs.md and its settings, with fields that
`next_experiments` fills from the fit and the profile: `{mold}` ("mold A"), `{polymer}`, `{fill_end}`
and `{fill_start}` (as the fit found them, in mm), and the pressures of the machine:
`{p_top}` its top hydraulic pressure (the pump's nominal pressure p_voln of (8) gauge, or
the valve machine's highest relief setting), `{p_pack}` the packing pressure of a packing
test, 90 % of it, and `{p_pack_melt}` the melt pressure that gives through the
intensification 2 A_ci / A_ac of the paper's two cylinders (in brackets, or nothing). A
field the fit and the profile cannot fill is said in words.
"""

from __future__ import annotations

import math
import string
from typing import Any, Mapping

__all__ = ["context", "next_experiments"]

# a packing test holds the melt near the top of what the machine gives, with room for the
# pressure loop's overshoot
PACKING_SHARE = 0.9

_WORDS = {  # a field the fit and the profile cannot fill, in words
    "p_top": "the machine's top hydraulic pressure",
    "p_pack": "about 90 % of the machine's top hydraulic pressure",
    "p_pack_melt": "",
    "fill_end": "the fill end",
    "fill_start": "the fill start",
    "mold": "the mold",
    "polymer": "this polymer",
}


class _Fields(string.Formatter):
    """str.format that says a missing field in words instead of raising."""

    def __init__(self, values: Mapping[str, Any]) -> None:
        self.values = values

    def get_value(self, key: Any, args: Any, kwargs: Any) -> Any:
        v = self.values.get(key)
        return _WORDS.get(key, str(key)) if v is None else v

    def format_field(self, value: Any, format_spec: str) -> str:
        return format(value, format_spec) if not isinstance(value, str) else value


def _value(profile: Mapping[str, Any], *path: str) -> float | None:
    node: Any = profile
    for k in path:
        node = node.get(k) if isinstance(node, Mapping) else None
    v = node.get("value") if isinstance(node, Mapping) else None
    return float(v) if isinstance(v, (int, float)) and math.isfinite(v) else None


def context(result: Any, profile: Mapping[str, Any]) -> dict[str, Any]:
    """The fields of the advice lines for `result` (a FitResult) on `profile`."""
    out: dict[str, Any] = {}
    sec = tuple(result.section)
    if len(sec) == 2 and sec[0] == "molds":
        out["mold"] = f"mold {sec[1]}"
        out["polymer"] = result.extra.get("polymer")
    elif len(sec) == 2 and sec[0] == "polymers":
        out["polymer"] = sec[1]
    for k in ("fill_end", "fill_start"):
        e = result.params.get(k)
        if e is not None:
            out[k] = f"the {k.replace('_', ' ')} ({1e3 * e.value:.1f} mm)"
    p0 = _value(profile, "constants", "ambient_pressure") or 101325.0
    top = _value(profile, "pump", "p_voln")
    top = top - p0 if top is not None else _value(profile, "constants", "relief_pressure_max")
    if top is not None and top > 0:
        out["p_top"] = f"{top / 1e5:.0f} bar hydraulic"
        out["p_pack"] = f"{PACKING_SHARE * top / 1e5:.0f} bar hydraulic"
        a_ci, d_s = _value(profile, "constants", "cylinder_area"), _value(profile, "constants", "screw_diameter")
        if a_ci and d_s:
            # the force balance (1) at rest: two cylinders of A_ci on the screw's A_ac
            out["p_pack_melt"] = f" (about {PACKING_SHARE * top * 2 * a_ci / (math.pi * d_s**2 / 4) / 1e5:.0f} bar melt)"
    return out


def next_experiments(result: Any, profile: Mapping[str, Any]) -> dict[str, str]:
    """Parameter name -> the one line on what would inform it, for each parameter its
    fitter's registry entry advises on (also those the fit left out)."""
    from imm_ident import registry

    drive = (profile.get("machine") or {}).get("drive") if isinstance(profile, Mapping) else None
    try:
        entry = registry.fitter(result.subsystem, drive)
    except KeyError:
        return {}
    fields = _Fields(context(result, profile))
    return {n: fields.format(text) for n, text in entry.advice}


def for_key(key: str, profile: Mapping[str, Any] | None = None) -> str | None:
    """The line on what would inform the dotted profile key `key` (`molds.A.r_fz`,
    `friction.d_c`), from the entry of the fitter that writes it; the machine's settings
    from `profile` where given. None where no fitter advises on it."""
    from imm_ident import registry

    profile = profile or {}
    drive = (profile.get("machine") or {}).get("drive")
    path = key.split(".")
    for entry in registry.FITTERS:
        if drive is not None and drive not in entry.drives:
            continue
        if not any(registry.key_matches(w, key) and len(w.split(".")) == len(path) for w in entry.writes):
            continue
        text = dict(entry.advice).get(path[-1])
        if text is None:
            continue
        section = tuple(path[:-1])
        stub = type("Section", (), {"section": section, "params": {}, "extra": {}})()
        values = context(stub, profile)
        if section and section[0] == "molds":
            sec = profile.get("molds", {}).get(section[1], {}) if isinstance(profile.get("molds"), Mapping) else {}
            fe = sec.get("fill_end", {}).get("value") if isinstance(sec.get("fill_end"), Mapping) else None
            if fe is not None:
                values["fill_end"] = f"the fill end ({1e3 * float(fe):.1f} mm)"
        return _Fields(values).format(text)
    return None
