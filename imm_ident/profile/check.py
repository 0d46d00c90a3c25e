"""Is a valid profile complete enough to simulate its machine?

A profile may be valid but incomplete: a starting profile holds only `machine` and
`constants`, and each fitter adds its section. `missing_for_simulation` lists what the
drive's model (the paper's eqs. (1)-(25) for `servo_pump`, thesis 6.1-6.20 for `valve`)
still needs. Molds are optional (a dry run needs none), but every mold given must name a
polymer that exists, and both must hold what the filling model uses.
"""

from __future__ import annotations

from typing import Any, Mapping

from imm_ident import registry

_BULK = ("beta0", "beta1", "beta2")

# drive -> section -> the names the drive's model reads (the registry's drive entries)
REQUIRED: dict[str, dict[str, tuple[str, ...]]] = {d.name: dict(d.requires) for d in registry.DRIVES}
# what the filling model (eqs. (15)-(25)) reads from a mold and from its polymer
MOLD_REQUIRED = ("fill_start", "r_no_x", "r_fz", "t_fz1", "t_fz2")
POLYMER_REQUIRED = ("flow_index", *(f"bulk_modulus.{b}" for b in _BULK), "screw_stiffness", "screw_friction")


def get_dotted(d: Any, dotted: str) -> Any:
    """The node at a dotted key path (`molds.A.fill_end`), None where it is absent."""
    for part in dotted.split("."):
        if not isinstance(d, Mapping) or d.get(part) is None:
            return None
        d = d[part]
    return d


def missing_for_simulation(profile: Mapping[str, Any]) -> list[str]:
    """What a simulator of this profile's drive still lacks, as readable items.

    `profile` is a valid plain profile (read_profile). An empty list means complete.
    Items are key paths ("pump.eta_hm") or a sentence ("molds.B.polymer: 'PE' is not in
    polymers").
    """
    drive = profile["machine"]["drive"]
    missing: list[str] = []
    for section, names in REQUIRED[drive].items():
        if profile.get(section) is None:
            missing.append(f"{section} (the whole section)")
            continue
        missing.extend(f"{section}.{n}" for n in names if get_dotted(profile[section], n) is None)
    polymers = profile.get("polymers") or {}
    needed_polymers: list[str] = []
    for mold_id, mold in (profile.get("molds") or {}).items():
        where = f"molds.{mold_id}"
        missing.extend(f"{where}.{n}" for n in MOLD_REQUIRED if get_dotted(mold, n) is None)
        if get_dotted(mold, "fill_end") is None and get_dotted(mold, "pressure_limit") is None:
            missing.append(f"{where}.fill_end (or pressure_limit, Remark 4)")
        poly = mold.get("polymer")
        if poly is None:
            missing.append(f"{where}.polymer")
        elif poly not in polymers:
            missing.append(f"{where}.polymer: '{poly}' is not in polymers")
        elif poly not in needed_polymers:
            needed_polymers.append(poly)
    for poly in needed_polymers:
        missing.extend(f"polymers.{poly}.{n}" for n in POLYMER_REQUIRED if get_dotted(polymers[poly], n) is None)
    return missing
