"""One module per CLI command. Module level imports stay light (typer, stdlib only)."""

from __future__ import annotations

from typing import Any


def parse_key_values(items: list[str]) -> dict[str, Any]:
    """`--option KEY=VALUE` strings to a dict, each value read as YAML 1.2 (numbers,
    booleans, lists, mappings; anything else stays text)."""
    from ruamel.yaml import YAML
    from ruamel.yaml.error import YAMLError

    from imm_ident.errors import BadInput

    yaml = YAML(typ="safe", pure=True)
    out: dict[str, Any] = {}
    for item in items:
        key, sep, text = item.partition("=")
        if not sep or not key.strip().isidentifier():
            raise BadInput(f"bad --option '{item}': expected KEY=VALUE")
        try:
            out[key.strip()] = yaml.load(text) if text.strip() else ""
        except YAMLError as exc:
            raise BadInput(f"bad --option '{item}': the value is not YAML ({str(exc).splitlines()[0]})") from None
    return out
