"""A starting profile to fill in (`imm-ident init`): every given value a drive needs.

Which values: those the drive's simulator needs (its registry entry's `requires`, as
`profile.check.REQUIRED`; for a drive with the filling model the polymer part `POLYMER_REQUIRED`) that are given rather than fitted, i.e. that have a place on a
data sheet (`schema.DATA_SHEET`); the data-sheet values the model only takes when they
are there (a polymer's Tait block and melt temperature) follow as optional, commented
out. Unit and meaning come from the glossary (`schema.glossary_entry`). Each value is
written as `{value: null, unit: ..., source: given}`: a null value is still to be filled
in, which a reader leaves out and `validate` lists (`io.unfilled`).
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass
from typing import Sequence

from ruamel.yaml.comments import CommentedMap, CommentedSeq

from imm_ident import registry
from imm_ident.profile import schema as S
from imm_ident.profile.check import POLYMER_REQUIRED, REQUIRED


@dataclass(frozen=True)
class GivenValue:
    """One value a user gives: key path, SI unit, what it is, where it is found."""

    key: str
    unit: str
    what: str
    sheet: str
    required: bool


def _required(drive: str) -> set[str]:
    need = {f"{section}.{name}" for section, names in REQUIRED[drive].items() for name in names}
    if registry.drive(drive).molds:  # the filling model's polymer (profile.check)
        need |= {f"polymers.*.{name}" for name in POLYMER_REQUIRED}
    return need


def given_values(drive: str, polymers: Sequence[str] = ()) -> list[GivenValue]:
    """The given values of a `drive` profile in schema order, `polymers.*` once per id."""
    if drive not in S.DRIVES:
        raise KeyError(drive)
    need = _required(drive)
    out = []
    for key, sheet in S.DATA_SHEET[drive].items():
        unit, what = S.glossary_entry(drive, key)
        ids = polymers if key.startswith("polymers.*.") else [None]
        for pid in ids:
            out.append(GivenValue(key if pid is None else key.replace("*", pid, 1), unit, what, sheet, key in need))
    return out


def _slot(unit: str) -> CommentedMap:
    m = CommentedMap([("value", None), ("unit", unit), ("source", "given")])
    m.fa.set_flow_style()
    return m


def _node(root: CommentedMap, parts: list[str]) -> CommentedMap:
    node = root
    for part in parts:
        if part not in node:
            node[part] = CommentedMap()
        node = node[part]
    return node


def _wrapped(text: str, width: int = 88) -> str:
    return "\n".join(textwrap.wrap(text, width=width, subsequent_indent="    "))


def _describe(g: GivenValue) -> str:
    return f"{g.what} [{g.unit}]\n" + _wrapped(f"  data sheet: {g.sheet}")


def _optional_block(gs: list[GivenValue], prefix: str) -> str:
    """Commented-out entries of optional values, ready to be uncommented and filled in."""
    from imm_ident.profile.io import dump_text

    lines = ["optional, read when given (uncomment and fill in):"]
    tree = CommentedMap()
    for g in gs:
        *where, name = g.key[len(prefix) + 1:].split(".")
        _node(tree, where)[name] = _slot(g.unit)
    lines += dump_text(tree).rstrip("\n").split("\n")
    for what, sheet in dict.fromkeys((g.what if "tait." not in g.key else "the Tait block (17)-(19)", g.sheet) for g in gs):
        lines += _wrapped(f"  {what}: {sheet}").split("\n")
    return "\n".join(lines)


def starting_profile(drive: str, machine_id: str, polymers: Sequence[str] = ()) -> str:
    """The text of a starting profile: the given values to fill in, commented."""
    from imm_ident.profile.io import check_text, dump_text

    values = given_values(drive, polymers)
    root = CommentedMap([("schema", S.SCHEMA_ID), ("machine", CommentedMap([("id", machine_id), ("drive", drive)]))])
    optional: dict[str, list[GivenValue]] = {}
    for g in values:
        *where, name = g.key.split(".")
        if not g.required:
            optional.setdefault(".".join(g.key.split(".")[:2]), []).append(g)  # by polymer
            continue
        node = _node(root, where)
        node[name] = _slot(g.unit)
        node.yaml_set_comment_before_after_key(name, before=_describe(g), indent=2 * len(where))
    root["fits"] = CommentedSeq()
    root["fits"].fa.set_flow_style()
    for prefix, gs in optional.items():
        # before the next polymer, or before `fits` after the last one
        section, pid = prefix.split(".")
        ids = list(root[section])
        after = ids.index(pid) + 1
        owner, key = (root[section], ids[after]) if after < len(ids) else (root, "fits")
        owner.yaml_set_comment_before_after_key(key, before=_optional_block(gs, prefix), indent=4)
    head = [
        f"Starting profile of machine {machine_id} ({drive} drive), written by `imm-ident init`.",
        "Fill in every `value: null` from the machine's data sheets, in SI and in the unit each",
        "line names; `imm-ident validate` lists what is still to be filled in (exit 1 until it",
        "is complete). The fitted values come from `imm-ident fit SUBSYSTEM LOG...`, which finds",
        f"this profile by itself as {machine_id}.yaml in the current folder or beside the logs.",
    ]
    if registry.drive(drive).molds and not polymers:
        head.append("The process fits need a polymer section: `imm-ident init ... --polymer ID` (the logs' polymer).")
    root.yaml_set_start_comment("\n".join(head))
    text = dump_text(root)
    check_text(text)  # what init writes must read back as a valid profile
    return text
