"""The parameters a refinement moves: scalars and curve knots of a profile, with their
scales, their box bounds from the schema's physical ranges and the logs each one acts on.

A parameter is named by its dotted key path (profile.md): `friction.d_c`,
`polymers.PP.bulk_modulus.beta0`; a curve's knot by the path and the knot's index,
`molds.A.r_no_x[3]` (its y value; the x of the knots stay). `--params molds.A.r_no_x`
names every knot of the curve.
"""

from __future__ import annotations

import copy
import math
import re
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

from imm_ident.errors import BadInput
from imm_ident.profile.check import get_dotted

#: the sections whose values the drive's simulator reads and a refinement may move
#: (constants are construction data, never fitted: profile.md)
SECTIONS = {"servo_pump": ("friction", "pump", "oil", "polymers", "molds"),
            "valve": ("flow_valve", "relief_valve", "friction", "oil")}
#: an open bound of a physical range (gt 0: beta0 > 0) is kept this share of the
#: parameter's scale inside, so that the simulator never sees the excluded value itself
OPEN_MARGIN = 1e-6

#: the finite-difference step in standard errors of the value
STEP_OF_STDERR = 0.1

_KNOT = re.compile(r"^(.*)\[(\d+)\]$")


@dataclass(frozen=True)
class Parameter:
    """One scalar the refinement moves: `key` its name, `path` the key path of its profile
    node, `knot` the index of a curve's y (None: a scalar's value), `start` its value in
    the profile [SI], `scale` the unit of the optimiser's variable (x = value / scale),
    `lower`/`upper` the box of the schema's range [SI], `logs` the indices of the logs it
    acts on (a mold's values only on that mold's injections)."""

    key: str
    path: tuple[str, ...]
    knot: int | None
    start: float
    scale: float
    lower: float
    upper: float
    unit: str
    logs: tuple[int, ...]
    step: float = 1e-3  # the finite-difference step, relative to scale


def candidates(profile: Mapping[str, Any], drive: str) -> list[str]:
    """The names of every fitted value of the sections a refinement moves (source
    `fit/...`): scalars, and every knot of a fitted curve."""
    out: list[str] = []

    def walk(prefix: str, node: Any) -> None:
        if not isinstance(node, Mapping):
            return
        if "value" in node and "unit" in node:
            if str(node.get("source", "")).startswith("fit/") and isinstance(node.get("value"), (int, float)):
                out.append(prefix)
            return
        if "x" in node and "y" in node:
            if str(node.get("source", "")).startswith("fit/"):
                out.extend(f"{prefix}[{i}]" for i in range(len(node["y"])))
            return
        for k, v in node.items():
            walk(f"{prefix}.{k}", v)

    for section in SECTIONS[drive]:
        node = profile.get(section)
        if isinstance(node, Mapping):
            for k, v in node.items():
                walk(f"{section}.{k}", v)
    return out


def expand(profile: Mapping[str, Any], drive: str, names: Sequence[str]) -> list[str]:
    """`--params` names as parameter names: a curve stands for all its knots. An unknown
    name, a constant or a value that is not a number is BadInput naming it."""
    out: list[str] = []
    for name in names:
        name = name.strip()
        m = _KNOT.match(name)
        base = m.group(1) if m else name
        section = base.split(".", 1)[0]
        node = get_dotted(profile, base)
        if section not in SECTIONS[drive]:
            why = "construction data, never fitted" if section == "constants" else \
                f"not a section a {drive} refinement moves ({', '.join(SECTIONS[drive])})"
            raise BadInput(f"--params: '{name}' is {why}")
        if not isinstance(node, Mapping) or not (("value" in node and "unit" in node) or ("x" in node and "y" in node)):
            raise BadInput(f"--params: unknown key '{name}' (the profile has no parameter or curve there)")
        if "x" in node:
            n = len(node["y"])
            if m and int(m.group(2)) >= n:
                raise BadInput(f"--params: '{name}': the curve has {n} knots (0..{n - 1})")
            out.extend([name] if m else [f"{base}[{i}]" for i in range(n)])
        elif m:
            raise BadInput(f"--params: '{name}': {base} is a scalar, not a curve")
        elif not isinstance(node.get("value"), (int, float)):
            raise BadInput(f"--params: '{name}' has no value in the profile (still to be filled in)")
        else:
            out.append(name)
    return list(dict.fromkeys(out))


def build(profile: Mapping[str, Any], drive: str, names: Sequence[str], logs: Sequence[Any]) -> list[Parameter]:
    """The `Parameter` of each name (`candidates`, `expand`) for these logs."""
    from imm_ident.profile.schema import physical_range

    out = []
    for name in names:
        m = _KNOT.match(name)
        base, knot = (m.group(1), int(m.group(2))) if m else (name, None)
        node = get_dotted(profile, base)
        value = float(node["y"][knot] if knot is not None else node["value"])
        unit = str(node.get("y_unit") if knot is not None else node.get("unit"))
        generic = re.sub(r"^(polymers|molds)\.[^.]+", r"\1.*", base)
        try:
            rng = physical_range(drive, generic)
        except KeyError:
            raise BadInput(f"'{name}' is not a parameter of a {drive} profile") from None
        scale = _scale(node, knot, value)
        lower = rng.get("ge", rng.get("gt", -math.inf))
        upper = rng.get("le", rng.get("lt", math.inf))
        if "gt" in rng:
            lower += OPEN_MARGIN * scale
        if "lt" in rng:
            upper -= OPEN_MARGIN * scale
        out.append(Parameter(name, tuple(base.split(".")), knot, value, scale, lower, upper, unit, acts_on(base, logs),
                             _step(node, knot, scale)))
    return out


def _scale(node: Mapping[str, Any], knot: int | None, value: float) -> float:
    """The parameter's own size: its value, else its standard error, else 1."""
    if value != 0.0:
        return abs(value)
    se = (node.get("y_stderr") or [None] * (knot + 1))[knot] if knot is not None else node.get("stderr")
    return abs(float(se)) if se else 1.0


def _step(node: Mapping[str, Any], knot: int | None, scale: float) -> float:
    """The finite-difference step relative to the scale: STEP_OF_STDERR of the value's
    standard error where the profile has one (a fill start known to 6 um is moved by
    0.6 um, not by 55 um = 1e-3 of its value), within [1e-6, 1e-3]."""
    se = (node.get("y_stderr") or [None] * (knot + 1))[knot] if knot is not None else node.get("stderr")
    if not se or not math.isfinite(float(se)):
        return 1e-3
    return min(1e-3, max(1e-6, STEP_OF_STDERR * float(se) / scale))


def acts_on(base: str, logs: Sequence[Any]) -> tuple[int, ...]:
    """The logs whose replay a value at key path `base` enters: a mold's only its
    injections, a polymer's only the logs with melt (cushion tests, injections), the
    machine's every log."""
    parts = base.split(".")
    if parts[0] == "molds":
        return tuple(i for i, lg in enumerate(logs) if lg.experiment == "injection" and lg.mold == parts[1])
    if parts[0] == "polymers":
        return tuple(i for i, lg in enumerate(logs) if lg.experiment in ("melt_cushion", "injection")
                     and (lg.polymer in (None, parts[1])))
    return tuple(range(len(logs)))


def with_values(profile: Mapping[str, Any], params: Sequence[Parameter], values: Sequence[float]) -> dict:
    """A copy of `profile` with each parameter set to its value [SI]."""
    out = copy.deepcopy({k: v for k, v in profile.items() if k != "fits"})
    for p, v in zip(params, values):
        node = out
        for k in p.path:
            node = node[k]
        if p.knot is None:
            node["value"] = float(v)
        else:
            y = list(node["y"])
            y[p.knot] = float(v)
            node["y"] = y
    return out
