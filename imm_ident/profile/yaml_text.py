"""The profile's YAML dialect: ruamel.yaml set up for round trips, floats spelled so that
PyYAML (YAML 1.1) reads them as floats too, strings quoted where such a reader would
take them for something else (profile.md)."""

from __future__ import annotations

from decimal import Decimal
import math
import re
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.constructor import RoundTripConstructor
from ruamel.yaml.representer import RoundTripRepresenter
from ruamel.yaml.scalarfloat import ScalarFloat



# PyYAML's (YAML 1.1) implicit resolvers: a plain scalar matching one of these is not a
# string to PyYAML (pyyaml/lib/yaml/resolver.py)
_PYYAML_FLOAT = re.compile(
    r"^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+][0-9]+)?|\.[0-9_]+(?:[eE][-+][0-9]+)?"
    r"|[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+\.[0-9_]*|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"
)
_PYYAML_NOT_STR = [
    re.compile(r"^(?:yes|Yes|YES|no|No|NO|true|True|TRUE|false|False|FALSE|on|On|ON|off|Off|OFF)$"),
    _PYYAML_FLOAT,
    re.compile(r"^(?:[-+]?0b[0-1_]+|[-+]?0[0-7_]+|[-+]?(?:0|[1-9][0-9_]*)|[-+]?0x[0-9a-fA-F_]+"
               r"|[-+]?[1-9][0-9_]*(?::[0-5]?[0-9])+)$"),
    re.compile(r"^(?:<<|=|~|null|Null|NULL|)$"),
    re.compile(r"^(?:[0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]"
               r"|[0-9][0-9][0-9][0-9]-[0-9][0-9]?-[0-9][0-9]?(?:[Tt]|[ \t]+)[0-9][0-9]?:[0-9][0-9]:[0-9][0-9]"
               r"(?:\.[0-9]*)?(?:[ \t]*(?:Z|[-+][0-9][0-9]?(?::[0-9][0-9])?))?)$"),
]
# text left plain: ASCII letters, digits and _ . / ( ) ^ + - = and inner spaces
_PLAIN_SAFE = re.compile(r"^[A-Za-z0-9_./(](?:[A-Za-z0-9_./()^+=\- ]*[A-Za-z0-9_./()^+=\-])?$")
_NUMBER_TEXT = re.compile(r"^([-+]?)([0-9]*)(?:\.([0-9]*))?(?:[eE]([-+]?)([0-9]+))?$")


def float_text(x: float) -> str:
    """The shortest text that gives `x` back in YAML 1.2 and in PyYAML: 1.0e-12, 2.5e+20."""
    if math.isnan(x):
        return ".nan"
    if math.isinf(x):
        return ".inf" if x > 0 else "-.inf"
    if x == 0.0:
        return "-0.0" if math.copysign(1.0, x) < 0 else "0.0"
    # repr's digits are the shortest that give x back; spell them positionally or with an
    # exponent, whichever is shorter (1.2e+9, 101325.0, 0.008, 1.0e-12)
    sign, digits, exp = Decimal(repr(float(x))).normalize().as_tuple()
    ds = "".join(map(str, digits))
    point = len(ds) + exp  # digits before the decimal point
    if point <= 0:
        positional = "0." + "0" * -point + ds
    elif point >= len(ds):
        positional = ds + "0" * (point - len(ds)) + ".0"
    else:
        positional = ds[:point] + "." + ds[point:]
    e = point - 1
    scientific = f"{ds[0]}.{ds[1:] or '0'}e{'+' if e >= 0 else '-'}{abs(e)}"
    text = positional if len(positional) <= len(scientific) else scientific
    return ("-" if sign else "") + text


def _pyyaml_safe_float_text(text: str, value: float) -> str:
    """`text` (a YAML 1.2 float) made readable as a float by PyYAML, keeping its spelling."""
    if _PYYAML_FLOAT.match(text) and _same_float(_parse_float(text), value):
        return text
    m = _NUMBER_TEXT.match(text)
    if m:
        sign, ipart, fpart, esign, edigits = m.groups()
        fixed = f"{sign}{ipart or '0'}.{fpart or '0'}"
        if edigits is not None:
            fixed += f"e{esign or '+'}{edigits}"
        if _PYYAML_FLOAT.match(fixed) and _same_float(_parse_float(fixed), value):
            return fixed
    return float_text(value)


def _parse_float(text: str) -> float:
    t = text.replace("_", "").lower()
    if t.endswith(".nan"):
        return math.nan
    if t.endswith(".inf"):
        return -math.inf if t.startswith("-") else math.inf
    try:
        return float(t)
    except ValueError:
        return math.nan


def _same_float(a: float, b: float) -> bool:
    return a == b or (math.isnan(a) and math.isnan(b))


class _Constructor(RoundTripConstructor):
    """Round-trip constructor that remembers how each float was spelled in the file."""

    def construct_yaml_float(self, node: Any) -> Any:
        value = super().construct_yaml_float(node)
        if isinstance(value, ScalarFloat):
            value._imm_text = node.value  # written back as it was, if the value is unchanged
        return value


_Constructor.add_constructor("tag:yaml.org,2002:float", _Constructor.construct_yaml_float)


class _Representer(RoundTripRepresenter):
    """Round-trip representer with PyYAML-proof floats and strings, and `null` for None."""

    def represent_none(self, data: Any) -> Any:
        return self.represent_scalar("tag:yaml.org,2002:null", "null")

    def represent_float(self, data: Any) -> Any:
        return self.represent_scalar("tag:yaml.org,2002:float", float_text(data))

    def represent_scalar_float(self, data: Any) -> Any:
        text = getattr(data, "_imm_text", None)
        if text is None or not _same_float(_parse_float(text), float(data)):
            text = super().represent_scalar_float(data).value
        return self.represent_scalar("tag:yaml.org,2002:float", _pyyaml_safe_float_text(text, float(data)))

    def represent_str(self, data: Any) -> Any:
        # plain only for words, units, ids and paths that both YAML 1.1 and 1.2 read alike
        if not _PLAIN_SAFE.match(data) or any(rx.match(data) for rx in _PYYAML_NOT_STR):
            style = "'" if all(" " <= c <= "~" for c in data) else '"'  # escapes for the rest
            return self.represent_scalar("tag:yaml.org,2002:str", data, style=style)
        return super().represent_str(data)


_Representer.add_representer(type(None), _Representer.represent_none)
_Representer.add_representer(float, _Representer.represent_float)
_Representer.add_representer(ScalarFloat, _Representer.represent_scalar_float)
_Representer.add_representer(str, _Representer.represent_str)


def _yaml() -> YAML:
    y = YAML(typ="rt")
    y.Representer = _Representer
    y.Constructor = _Constructor
    y.preserve_quotes = True
    y.width = 100_000  # never fold a long curve list
    y.indent(mapping=2, sequence=4, offset=2)
    y.allow_duplicate_keys = False
    return y
