"""Values a fitter takes from an earlier fit, or their sourced default (issue 19, item 6).

A parameter an upstream fit could not determine (the friction fit leaves `v_t0` out when
the logs do not excite the Coulomb ramp) must not block the fits after it. `value` reads
a profile value; when it is missing and `imm_ident/profile/defaults.yaml` holds a default
for it, that default is used and an `UpstreamDefault` records it (value, range, source)
for the report. `marginalise` then widens the fitted errors by the effect of the default's
range: the fit is repeated at both ends of the range, and for a value taken as uniform
over it each parameter's extra standard error is |theta(hi) - theta(lo)| / sqrt(12).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, replace
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable, Sequence

from imm_ident.errors import ProfileError
from imm_ident.fitters.core.access import has_value
from imm_ident.fitters.core.access import value as access_value
from imm_ident.fitters.base import nested_parameters

DEFAULTS_FILE = Path(__file__).resolve().parents[2] / "profile" / "defaults.yaml"


@dataclass(frozen=True)
class Default:
    """A sourced default of a profile value: value and range [SI], unit, source."""

    key: str
    value: float
    unit: str
    low: float
    high: float
    source: str


@lru_cache(maxsize=1)
def defaults() -> dict[str, Default]:
    """The defaults of `defaults.yaml`, by dotted profile key."""
    from ruamel.yaml import YAML

    raw = YAML(typ="safe", pure=True).load(DEFAULTS_FILE.read_text(encoding="utf-8")) or {}
    out = {}
    for key, d in raw.items():
        lo, hi = (float(x) for x in d["range"])
        out[key] = Default(key, float(d["value"]), str(d["unit"]), lo, hi, " ".join(str(d["source"]).split()))
        check_default(out[key])
    return out


def _parameter_model(model: type, key: str) -> type | None:
    """The schema model of the parameter `key` ("section.name") in the profile model
    `model` (schema.ServoProfile or schema.ValveProfile), or None where it has none."""
    section, name = key.split(".", 1)
    field = model.model_fields.get(section)
    sub = field.annotation if field is not None else None
    param = getattr(sub, "model_fields", {}).get(name)
    return param.annotation if param is not None else None


def defaults_of(drive: str) -> dict[str, Default]:
    """The defaults of the values a `drive` machine's profile has (its schema model's
    sections and parameters): friction.v_t0 is the servo machine's, friction.
    breakaway_velocity the valve machine's."""
    from imm_ident.profile import schema

    model = schema.MODELS.get(drive)
    if model is None:
        return {}
    return {key: d for key, d in defaults().items() if _parameter_model(model, key) is not None}


def check_default(d: Default) -> None:
    """A default agrees with the schema's glossary (imm_ident/profile/schema.py): the key
    is a parameter there, in its unit, and the value and both ends of the range lie in
    its physical range; else a ProfileError naming the key."""
    from pydantic import ValidationError

    from imm_ident.profile import schema

    params = [cls for cls in (_parameter_model(m, d.key) for m in schema.MODELS.values()) if isinstance(cls, type)]
    if not params:
        raise ProfileError(f"{DEFAULTS_FILE}: {d.key} is no parameter of the profile schema")
    if not d.low <= d.value <= d.high:
        raise ProfileError(f"{DEFAULTS_FILE}: {d.key}: value {d.value:g} outside its range {d.low:g}..{d.high:g}")
    for cls in params:
        for v in (d.value, d.low, d.high):
            try:
                cls.model_validate({"value": v, "unit": d.unit})
            except ValidationError as exc:
                raise ProfileError(f"{DEFAULTS_FILE}: {d.key}: {v:g} {d.unit} is not a valid {d.key} ({exc.errors()[0]['msg']})") from None


def value(profile: dict[str, Any], path: Sequence[str], *, needed_by: str, used: list[Default]) -> float:
    """The profile's value at `path`, or its default (appended to `used`), or a ProfileError."""
    key = ".".join(path)
    d = defaults().get(key)
    if d is None or has_value(profile, path):
        return access_value(profile, tuple(path), needed_by=needed_by)
    if all(u.key != key for u in used):
        used.append(d)
    return d.value


def warning(d: Default, needed_by: str) -> str:
    return (
        f"{d.key} is not in the profile (an earlier fit left it undetermined): {needed_by} uses its default "
        f"{d.value:g} {d.unit} ({d.source}); its range {d.low:g}..{d.high:g} {d.unit} is marginalised into the errors"
    )


def with_value(profile: dict[str, Any], key: str, v: float, unit: str) -> dict[str, Any]:
    """A copy of `profile` with `key` set to `v` (source: default)."""
    out = copy.deepcopy(profile)
    node = out
    *head, last = key.split(".")
    for k in head:
        node = node.setdefault(k, {})
    node[last] = {"value": float(v), "unit": unit, "source": "default"}
    return out


def marginalise(result: Any, used: Sequence[Default], fit_at: Callable[[dict[str, Any]], Any], profile: dict[str, Any]) -> Any:
    """`result` with each parameter's error widened by the defaults' ranges.

    For every default used, `fit_at(profile with the default at its low end)` and at its
    high end are fitted; a parameter's extra variance is (theta_hi - theta_lo)^2 / 12
    (uniform over the range), added to its own. A parameter without an error bar keeps
    none. Nested parameter mappings (`extra`) are widened the same way.
    """
    if not used or not result.ok:
        return result
    extra: dict[str, float] = {}
    for d in used:
        ends = [fit_at(with_value(profile, d.key, x, d.unit)) for x in (d.low, d.high)]
        for name in result.params:
            vals = [r.params[name].value for r in ends if name in r.params]
            if len(vals) == 2:
                extra[name] = extra.get(name, 0.0) + (vals[1] - vals[0]) ** 2 / 12.0
        for name, node in nested_parameters(result.extra).items():
            vals = [nested_parameters(r.extra).get(name, {}).get("value") for r in ends]
            if all(v is not None for v in vals):
                extra["extra:" + name] = extra.get("extra:" + name, 0.0) + (vals[1] - vals[0]) ** 2 / 12.0
    params = {}
    for name, e in result.params.items():
        add = extra.get(name, 0.0)
        params[name] = replace(e, stderr=math.sqrt(e.stderr**2 + add)) if e.stderr is not None and add > 0 else e
    new_extra = copy.deepcopy(result.extra)
    for name, node in nested_parameters(new_extra).items():
        add = extra.get("extra:" + name, 0.0)
        if node.get("stderr") is not None and add > 0:
            node["stderr"] = math.sqrt(float(node["stderr"]) ** 2 + add)
    return replace(result, params=params, extra=new_extra)
