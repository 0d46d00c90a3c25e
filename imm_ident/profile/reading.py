"""Reading and checking a profile (profile.md): every error names the key path and the line.

A first pass over the parser events refuses tags, anchors and aliases, which a profile
never holds; then the document is checked against the typed model of
`imm_ident.profile.schema`."""

from __future__ import annotations

import datetime as _dt
import difflib
import numbers
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from pydantic import BaseModel, ValidationError
from ruamel.yaml import YAML
from ruamel.yaml.comments import CommentedMap, CommentedSeq
from ruamel.yaml.error import MarkedYAMLError, YAMLError
from ruamel.yaml.events import (
    AliasEvent,
    CollectionEndEvent,
    CollectionStartEvent,
    DocumentStartEvent,
    MappingStartEvent,
    ScalarEvent,
)

from imm_ident.errors import ProfileError
from imm_ident.profile import schema as S
from imm_ident.profile.yaml_text import _yaml


class ProfileIssue:
    """One problem of a profile: where (key path, line) and what."""

    __slots__ = ("key", "line", "message")

    def __init__(self, key: str, line: int | None, message: str) -> None:
        self.key, self.line, self.message = key, line, message

    def __str__(self) -> str:
        where = f"line {self.line}: " if self.line else ""
        return f"{where}{self.key + ': ' if self.key else ''}{self.message}"

    def to_json(self) -> dict[str, Any]:
        return {"key": self.key, "line": self.line, "message": self.message}


class ProfileInvalid(ProfileError):
    """A profile that breaks profile.md; `issues` holds every problem found, first first."""

    def __init__(self, issues: Sequence[ProfileIssue], *, path: str | Path | None = None) -> None:
        self.issues = list(issues)
        first = self.issues[0]
        more = f" (and {len(self.issues) - 1} more)" if len(self.issues) > 1 else ""
        self.key, self.line = first.key, first.line
        super().__init__(f"{first}{more}", path=path)


def _dotted(loc: Iterable[Any]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


# ---------------------------------------------------------------------------------------
# reading
# ---------------------------------------------------------------------------------------


def _line(mark: Any) -> int | None:
    return None if mark is None else mark.line + 1


def _scan_events(y: YAML, text: str) -> list[ProfileIssue]:
    """Tags, anchors, aliases and extra documents: refused, with their key path and line."""
    issues: list[ProfileIssue] = []
    docs = 0
    # the key path, followed through the events: one frame per open mapping or sequence,
    # [is_mapping, current key or index, expecting a key]
    frames: list[list[Any]] = []

    def node_path(ev: Any) -> tuple:
        """Key path of the node that starts now (and advance the innermost frame)."""
        if not frames:
            return ()
        top = frames[-1]
        if top[0]:
            if top[2]:  # a key: the path it opens
                return tuple(f[1] for f in frames[:-1]) + (str(ev.value) if isinstance(ev, ScalarEvent) else "?",)
            return tuple(f[1] for f in frames)
        top[1] += 1
        return tuple(f[1] for f in frames)

    def node_done(ev: Any) -> None:
        if frames and frames[-1][0]:
            top = frames[-1]
            if top[2]:
                top[1] = str(ev.value) if isinstance(ev, ScalarEvent) else "?"
            top[2] = not top[2]

    for ev in y.parse(text):
        line = _line(ev.start_mark)
        if isinstance(ev, DocumentStartEvent):
            docs += 1
            if docs > 1:
                issues.append(ProfileIssue("", line, "more than one YAML document; a profile is one"))
            if getattr(ev, "tags", None):
                issues.append(ProfileIssue("", line, "a %TAG directive; a profile holds no tags"))
            version = getattr(ev, "version", None)
            if version is not None and tuple(version) != (1, 2):
                issues.append(ProfileIssue("", line, f"a %YAML {'.'.join(map(str, version))} directive; a profile is YAML 1.2"))
        elif isinstance(ev, (AliasEvent, ScalarEvent, CollectionStartEvent)):
            key = _dotted(node_path(ev))
            if isinstance(ev, AliasEvent):
                issues.append(ProfileIssue(key, line, f"an alias (*{ev.anchor}); a profile holds no anchors or aliases"))
            else:
                if ev.anchor is not None:
                    issues.append(ProfileIssue(key, line, f"an anchor (&{ev.anchor}); a profile holds no anchors or aliases"))
                tag = ev.tag
                if tag is not None and not (isinstance(ev, ScalarEvent) and ev.implicit == (False, True) and str(tag) == "!"):
                    issues.append(ProfileIssue(key, line, f"a YAML tag ({tag}); a profile holds no tags"))
            if isinstance(ev, CollectionStartEvent):
                frames.append([isinstance(ev, MappingStartEvent), None if isinstance(ev, MappingStartEvent) else -1, True])
            else:
                node_done(ev)
        elif isinstance(ev, CollectionEndEvent):
            frames.pop()
            node_done(ev)
    return issues


def _read_text(path: str | Path) -> str:
    try:
        raw = Path(path).read_bytes()
    except FileNotFoundError:
        raise ProfileError("no such profile", path=path) from None
    except OSError as exc:
        raise ProfileError(f"cannot read: {exc.strerror}", path=path) from None
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise ProfileInvalid([ProfileIssue("", line, "not UTF-8 text")], path=path) from None


def _parse(text: str, path: str | Path | None) -> CommentedMap:
    """The round-trip tree of one profile document, or ProfileInvalid with the line."""
    y = _yaml()
    try:
        # a tag, anchor, alias or directive needs one of these characters; without them
        # the (slow) event pass can be skipped
        issues = _scan_events(y, text) if any(c in text for c in "!&*%") else []
        if issues:
            raise ProfileInvalid(issues, path=path)
        tree = y.load(text)
    except MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        what = (exc.problem or exc.context or "invalid YAML").strip()
        if "duplicate key" in what:
            what = what.replace("found duplicate key", "duplicate key").split(" with value")[0]
        raise ProfileInvalid([ProfileIssue("", _line(mark), f"YAML: {what}")], path=path) from None
    except YAMLError as exc:
        raise ProfileInvalid([ProfileIssue("", None, f"YAML: {exc}")], path=path) from None
    if tree is None:
        raise ProfileInvalid([ProfileIssue("", 1, "empty profile")], path=path)
    if not isinstance(tree, CommentedMap):
        raise ProfileInvalid([ProfileIssue("", 1, "the top level must be a mapping (schema, machine, constants, ...)")], path=path)
    return tree


def to_plain(node: Any, *, _in_fits: bool = False, _loc: tuple = ()) -> Any:
    """The tree as plain Python: dict, list, str, float, int (only in `fits`), bool, None.

    Numbers outside `fits` are all floats: a parameter written `1` is the float 1.0.
    """
    if isinstance(node, Mapping):
        out: dict[str, Any] = {}
        for k, v in node.items():
            if not isinstance(k, str):
                raise _TypeIssue(_loc + (str(k),), f"key {k!r} must be text", raw=_loc + (k,))
            out[str(k)] = to_plain(v, _in_fits=_in_fits or (not _loc and k == "fits"), _loc=_loc + (str(k),))
        return out
    if isinstance(node, (list, tuple)):
        return [to_plain(v, _in_fits=_in_fits, _loc=_loc + (i,)) for i, v in enumerate(node)]
    if node is None:
        return None
    if isinstance(node, str):
        return str(node)
    if isinstance(node, bool) or type(node).__name__ == "bool_":  # numpy bools too
        return bool(node)
    if isinstance(node, numbers.Integral):
        return int(node) if _in_fits else float(node)
    if isinstance(node, numbers.Real):
        return float(node)
    if isinstance(node, (_dt.datetime, _dt.date)):
        return _iso(node)
    if hasattr(node, "tolist"):  # numpy arrays and scalars given by a fitter
        return to_plain(node.tolist(), _in_fits=_in_fits, _loc=_loc)
    raise _TypeIssue(_loc, f"unsupported value {node!r}")


class _TypeIssue(Exception):
    def __init__(self, loc: tuple, message: str, raw: tuple | None = None) -> None:
        self.loc, self.message, self.raw = loc, message, loc if raw is None else raw


def _iso(t: _dt.date) -> str:
    if isinstance(t, _dt.datetime):
        if t.tzinfo is not None:
            t = t.astimezone(_dt.timezone.utc).replace(tzinfo=None)
        return t.strftime("%Y-%m-%dT%H:%M:%S") + (f".{t.microsecond:06d}".rstrip("0") if t.microsecond else "") + "Z"
    return t.isoformat()


def _line_of(tree: Any, loc: Sequence[Any]) -> int | None:
    """Line (1-based) of the deepest node of `loc` that exists in the tree."""
    node, line = tree, 1
    for part in loc:
        try:
            if isinstance(node, CommentedMap) and part in node:
                line = node.lc.key(part)[0] + 1
                child = node[part]
                if child is not None and not isinstance(child, (CommentedMap, CommentedSeq)):
                    line = node.lc.value(part)[0] + 1  # an empty value: its key's line
                node = child
            elif isinstance(node, CommentedSeq) and isinstance(part, int) and 0 <= part < len(node):
                line = node.lc.item(part)[0] + 1
                node = node[part]
            else:
                break
        except (KeyError, IndexError, TypeError, AttributeError):
            break
    return line


_VOCAB: set[str] = set()


def _vocabulary() -> set[str]:
    if not _VOCAB:
        for tab in (S.SERVO_CONSTANTS, S.VALVE_CONSTANTS, S.SERVO_FRICTION, S.VALVE_FRICTION, S.PUMP,
                    S.BULK_POLY, S.TAIT, S.FLOW_VALVE, S.RELIEF_VALVE):
            _VOCAB.update(tab)
        _VOCAB.update(S.TOP_ORDER)
        for model in (S.ServoOil, S.ValveOil, S.Polymer, S.Mold, S.Parameter, S.Curve, S.FitRecord, S.LogRef):
            _VOCAB.update(model.model_fields)
        _VOCAB.discard("schema_")
    return _VOCAB


_RANGE_TEXT = {"gt": "> {}", "ge": ">= {}", "lt": "< {}", "le": "<= {}"}


def _message(err: dict[str, Any]) -> str:
    kind, ctx, inp = err["type"], err.get("ctx") or {}, err.get("input")
    if kind == "extra_forbidden":
        name = str(err["loc"][-1])
        close = difflib.get_close_matches(name, sorted(_vocabulary()), n=1, cutoff=0.75)
        return f"unknown key '{name}'" + (f" (did you mean '{close[0]}'?)" if close else "")
    if kind == "missing":
        return f"missing '{err['loc'][-1]}'"
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        bound = next((_RANGE_TEXT[k].format(v) for k, v in ctx.items() if k in _RANGE_TEXT), "")
        return f"{inp!r} is out of range: must be {bound}"
    if kind in ("float_type", "int_type", "float_parsing"):
        return f"expected a number, got {inp!r}"
    if kind == "finite_number":
        return f"{inp!r} is not a finite number"
    if kind in ("model_type", "dict_type", "model_attributes_type"):
        hint = " (a parameter is {value: ..., unit: ...})" if isinstance(inp, (int, float)) and not isinstance(inp, bool) else ""
        return f"expected a mapping, got {_shown(inp)}{hint}"
    if kind == "list_type":
        return f"expected a list, got {_shown(inp)}"
    if kind == "string_type":
        return f"expected text, got {inp!r}"
    if kind == "literal_error":
        return f"{inp!r} is not allowed: expected {ctx.get('expected', '')}"
    if kind == "string_pattern_mismatch":
        return f"{inp!r} does not match {ctx.get('pattern', '')}"
    if kind == "too_short":
        return f"too short: needs at least {ctx.get('min_length')} entries"
    return err["msg"]


def _shown(x: Any) -> str:
    if isinstance(x, dict):
        return "a mapping"
    if isinstance(x, list):
        return "a list"
    return repr(x)


def _issues_from(exc: ValidationError, tree: Any | None) -> list[ProfileIssue]:
    issues = []
    for err in exc.errors():
        loc = tuple(err["loc"])
        at = (err.get("ctx") or {}).get("at")
        if at:
            loc = loc + (at,)
        line = _line_of(tree, loc) if tree is not None else None
        issues.append(ProfileIssue(_dotted(loc), line, _message(err)))
    issues.sort(key=lambda i: (i.line or 0))
    return issues


def _check_machine(plain: dict[str, Any], tree: Any) -> list[ProfileIssue]:
    issues = []
    machine = plain.get("machine")
    if "schema" not in plain:
        issues.append(ProfileIssue("schema", 1, f"missing 'schema' (expected '{S.SCHEMA_ID}')"))
    elif plain["schema"] != S.SCHEMA_ID:
        issues.append(ProfileIssue("schema", _line_of(tree, ("schema",)),
                                   f"unknown schema {plain['schema']!r}: this version reads '{S.SCHEMA_ID}'"))
    if not isinstance(machine, dict):
        issues.append(ProfileIssue("machine", _line_of(tree, ("machine",)),
                                   "missing 'machine' (id and drive)" if machine is None else "expected a mapping (id, drive)"))
    elif machine.get("drive") not in S.DRIVES:
        what = "missing 'drive'" if "drive" not in machine else f"unknown drive {machine['drive']!r}"
        issues.append(ProfileIssue("machine.drive", _line_of(tree, ("machine", "drive")),
                                   f"{what} (servo_pump or valve)"))
    return issues


def check_plain(plain: Any, tree: Any = None, *, path: str | Path | None = None) -> BaseModel:
    """Validate a plain profile mapping; the model, or ProfileInvalid with every issue."""
    if not isinstance(plain, dict):
        raise ProfileInvalid([ProfileIssue("", 1, "the top level must be a mapping")], path=path)
    issues = _check_machine(plain, tree)
    if issues:
        raise ProfileInvalid(issues, path=path)
    model_cls = S.MODELS[plain["machine"]["drive"]]
    try:
        return model_cls.model_validate(plain)
    except ValidationError as exc:
        raise ProfileInvalid(_issues_from(exc, tree), path=path) from None


def _plain_of(tree: Any, path: str | Path | None) -> Any:
    try:
        return to_plain(tree)
    except _TypeIssue as exc:
        raise ProfileInvalid([ProfileIssue(_dotted(exc.loc), _line_of(tree, exc.raw), exc.message)], path=path) from None


def check_text(text: str, *, path: str | Path | None = None) -> tuple[CommentedMap, dict[str, Any], BaseModel]:
    """Parse and check a profile's text: (round-trip tree, plain mapping, model).

    The plain mapping still holds the values to be filled in (`value: null`)."""
    tree = _parse(text, path)
    plain = _plain_of(tree, path)
    model = check_plain(plain, tree, path=path)
    return tree, plain, model


def _is_unfilled(node: Any) -> bool:
    return isinstance(node, dict) and "unit" in node and "value" in node and node["value"] is None


def unfilled(plain: Mapping[str, Any]) -> list[tuple[str, str]]:
    """The given values still to be filled in (`value: null`): (key path, unit), in file order."""
    out: list[tuple[str, str]] = []

    def walk(node: Any, loc: str) -> None:
        if _is_unfilled(node):
            out.append((loc, str(node["unit"])))
        elif isinstance(node, dict):
            for k, v in node.items():
                if k != "fits":
                    walk(v, f"{loc}.{k}" if loc else str(k))

    walk(plain, "")
    return out


def strip_unfilled(plain: Any) -> Any:
    """`plain` without the values still to be filled in: to a fitter or a simulator they are
    not there (their own "missing ..." messages then name them)."""
    if isinstance(plain, dict):
        return {k: strip_unfilled(v) for k, v in plain.items() if not _is_unfilled(v)}
    return plain


def read_profile(path: str | Path) -> dict[str, Any]:
    """The profile at `path`, fully checked, as the plain nested mapping of profile.md.

    Keys are in file order; numbers are Python floats (ints only in `fits` metrics).
    Values still to be filled in (`value: null`) are left out; `read_unfilled` lists them.
    Raises ProfileError (exit 2) naming the key path and line of the first problem.
    """
    _, plain, _ = check_text(_read_text(path), path=path)
    return strip_unfilled(plain)


def read_unfilled(path: str | Path) -> list[tuple[str, str]]:
    """The given values of the profile at `path` still to be filled in: (key path, unit)."""
    _, plain, _ = check_text(_read_text(path), path=path)
    return unfilled(plain)


def load_profile(path: str | Path) -> BaseModel:
    """The profile at `path` as its typed model (`ServoProfile` or `ValveProfile`)."""
    _, _, model = check_text(_read_text(path), path=path)
    return model
