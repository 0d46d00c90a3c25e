"""Writing a profile (profile.md): merged into the round-trip tree of the existing file.

Its comments, key order and the spelling of unchanged numbers stay as they were. The
text is written beside the profile, fsynced and renamed over it, all under the
profile's write lock (`imm_ident.profile.lock`), so that concurrent writers each merge
into the other's result instead of replacing it."""

from __future__ import annotations

import datetime as _dt
import io
import math
import numbers
import os
import stat
import tempfile
from pathlib import Path
from typing import Any, Mapping, Sequence

from pydantic import BaseModel
from ruamel.yaml.comments import CommentedMap, CommentedSeq
from ruamel.yaml.scalarstring import DoubleQuotedScalarString

from imm_ident.errors import BadInput, ProfileError
from imm_ident.profile import schema as S
from imm_ident.profile.lock import profile_lock
from imm_ident.profile.reading import (
    ProfileInvalid,
    ProfileIssue,
    _TypeIssue,
    _dotted,
    _iso,
    _parse,
    _read_text,
    check_plain,
    check_text,
    to_plain,
)
from imm_ident.profile.records import fits_record
from imm_ident.profile.yaml_text import _same_float, _yaml


_PARAM_ORDER = ("value", "unit", "stderr", "note", "source")
_CURVE_ORDER = ("x", "y", "x_unit", "y_unit", "y_stderr", "interpolation", "note", "source")


def _kind(x: Any) -> str:
    if isinstance(x, bool):
        return "bool"
    if isinstance(x, int):
        return "int"
    if isinstance(x, float):
        return "float"
    if isinstance(x, str):
        return "str"
    if x is None:
        return "none"
    if isinstance(x, Mapping):
        return "map"
    if isinstance(x, (list, tuple)):
        return "seq"
    return type(x).__name__


def _same_scalar(old: Any, new: Any) -> bool:
    if _kind(old) != _kind(new):
        return False
    if isinstance(new, float):
        return _same_float(float(old), new) and math.copysign(1.0, old) == math.copysign(1.0, new)
    return old == new


def _is_param(d: Mapping) -> bool:
    return "value" in d and "unit" in d


def _is_curve(d: Mapping) -> bool:
    return "x" in d and "y" in d


def _fresh(value: Any, *, flow: bool = False) -> Any:
    """A new round-trip node for `value`, in the layout of the example profiles."""
    if isinstance(value, Mapping):
        m = CommentedMap()
        inner_flow = flow or _is_param(value) or "sha256" in value
        for k, v in value.items():
            m[k] = _fresh(v, flow=inner_flow)
            if k in ("sha256", "created") and isinstance(v, str):
                m[k] = DoubleQuotedScalarString(v)
        if inner_flow:
            m.fa.set_flow_style()
        else:
            m.fa.set_block_style()
        return m
    if isinstance(value, (list, tuple)):
        s = CommentedSeq(_fresh(v, flow=flow) for v in value)
        numbers = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
        if flow or not value or numbers:
            s.fa.set_flow_style()
        else:
            s.fa.set_block_style()
        return s
    return value


def _insert(mapping: CommentedMap, key: str, node: Any, order: Sequence[str]) -> None:
    """Put a new key after its nearest predecessor in `order` that exists, else before a successor."""
    keys = list(mapping.keys())
    if key in order:
        i = list(order).index(key)
        for prev in reversed(order[:i]):
            if prev in mapping:
                mapping.insert(keys.index(prev) + 1, key, node)
                return
        for nxt in order[i + 1:]:
            if nxt in mapping:
                mapping.insert(keys.index(nxt), key, node)
                return
    mapping[key] = node


def _delete(mapping: CommentedMap, key: Any) -> None:
    """Delete `key`, keeping the comment lines around it (they belong to their neighbours).

    ruamel keeps the comment lines after a value on that key (`ca.items[key][2]`, after its
    own end-of-line comment) and sometimes the lines before a key on it (`[1]`).
    """
    keys = list(mapping)
    i = keys.index(key)
    entry = mapping.ca.items.pop(key, None)
    del mapping[key]
    if not entry:
        return
    prev = keys[i - 1] if i > 0 else None
    nxt = keys[i + 1] if i + 1 < len(keys) else None
    after = entry[2] if len(entry) > 2 else None
    if after is not None:
        lines = after.value.split("\n", 1)[1] if "\n" in after.value else ""  # drop its own eol comment
        if lines.strip():
            if prev is not None:
                slot = mapping.ca.items.setdefault(prev, [None, None, None, None])
                if slot[2] is None:
                    after.value = "\n" + lines  # the token keeps its mark (the emitter needs it)
                    slot[2] = after
                else:
                    slot[2].value = slot[2].value + lines
            elif nxt is not None:
                slot = mapping.ca.items.setdefault(nxt, [None, None, None, None])
                after.value = lines
                slot[1] = [after] + list(slot[1] or [])
    before = entry[1] if len(entry) > 1 else None
    if before and nxt is not None:
        slot = mapping.ca.items.setdefault(nxt, [None, None, None, None])
        slot[1] = list(before) + list(slot[1] or [])


def _replace(old: Any, new: Any, *, top: bool = False) -> Any:
    """`new` in place of `old`, reusing old nodes (comments, flow style, number spelling)."""
    if isinstance(old, CommentedMap) and isinstance(new, Mapping):
        for k in [k for k in old if k not in new]:
            _delete(old, k)
        order = S.TOP_ORDER if top else _PARAM_ORDER if _is_param(new) else _CURVE_ORDER if _is_curve(new) else tuple(new)
        for k, v in new.items():
            if k in old:
                child = _replace(old[k], v)
                if isinstance(child, CommentedMap) and not child:
                    child = _fresh({})  # an emptied mapping: `{}`, without the comments of its keys
                    entry = old.ca.items.get(k)
                    if entry and len(entry) > 3:
                        entry[3] = None
                old[k] = child
            else:
                _insert(old, k, _fresh(v, flow=old.fa.flow_style()), order if k in order else tuple(new))
        return old
    if isinstance(old, CommentedSeq) and isinstance(new, (list, tuple)):
        if len(old) == len(new):
            for i, v in enumerate(new):
                old[i] = _replace(old[i], v)
            return old
        seq = _fresh(list(new), flow=bool(old.fa.flow_style()) and all(not isinstance(v, Mapping) for v in new))
        return seq
    if not isinstance(new, (Mapping, list, tuple)) and not isinstance(old, (Mapping, list, tuple)) and _same_scalar(old, new):
        return old
    return _fresh(new)


def _normalise(tree: Any) -> None:
    """Dates and times that ruamel read as timestamps become quoted ISO text."""
    if isinstance(tree, CommentedMap):
        for k in list(tree):
            v = tree[k]
            if isinstance(v, (_dt.datetime, _dt.date)):
                tree[k] = DoubleQuotedScalarString(_iso(v))
            else:
                _normalise(v)
    elif isinstance(tree, CommentedSeq):
        for i, v in enumerate(tree):
            if isinstance(v, (_dt.datetime, _dt.date)):
                tree[i] = DoubleQuotedScalarString(_iso(v))
            else:
                _normalise(v)


def dump_text(tree: Any) -> str:
    """The YAML text of a round-trip tree (or plain data)."""
    _normalise(tree)
    buf = io.StringIO()
    _yaml().dump(tree, buf)
    return buf.getvalue()


def _plain_input(data: Any, what: str) -> dict[str, Any]:
    if isinstance(data, BaseModel):
        data = data.model_dump(by_alias=True, exclude_unset=True)
    try:
        return to_plain(data)
    except _TypeIssue as exc:
        raise ProfileInvalid([ProfileIssue(_dotted(exc.loc), None, exc.message)], path=what) from None


def _existing_tree(path: Path) -> CommentedMap | None:
    try:
        return _parse(path.read_text(encoding="utf-8"), path)
    except (OSError, UnicodeDecodeError, ProfileError):
        return None


def _finish(path: Path, tree: CommentedMap, expect: dict[str, Any] | None = None) -> None:
    """Check what will be written, then replace the file atomically."""
    text = dump_text(tree)
    # what is written must read back as a valid profile, equal to what was meant
    _, plain, _ = check_text(text, path=path)
    if expect is not None and not _equal(plain, expect):
        raise ProfileError("internal: the written text does not read back as the data given", path=path)
    atomic_write(path, text)


def _equal(a: Any, b: Any) -> bool:
    """Equal data, NaN equal to NaN, floats only equal to floats."""
    if isinstance(a, dict) and isinstance(b, dict):
        return list(a) == list(b) and all(_equal(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_equal(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, float):
        return _same_float(a, b)
    return _kind(a) == _kind(b) and a == b


def write_profile(path: str | Path, data: Mapping[str, Any] | BaseModel) -> None:
    """Write a whole profile. An existing file at `path` keeps its comments and key order
    wherever its keys survive; keys not in `data` are dropped. Checked before writing."""
    path = Path(path)
    plain = _plain_input(data, str(path))
    check_plain(plain, path=path)
    with profile_lock(path):
        tree = _existing_tree(path)
        if tree is None:
            tree = _fresh(plain)
        else:
            tree = _replace(tree, plain, top=True)
        _finish(path, tree, plain)


def update_profile(
    path: str | Path,
    section: Sequence[str],
    values: Mapping[str, Any],
    fits_record: Mapping[str, Any] | None = None,
    *,
    more: Sequence[tuple[Sequence[str], Mapping[str, Any]]] = (),
) -> None:
    """Merge `values` into the section at key path `section` and append `fits_record`.

    `more` holds further (section, values) pairs merged in the same write (one fit that
    writes two sections: both or neither), as `update_profile_sections` does.

    Only the keys given are replaced or added; the other keys of that section, every other
    section and all comments are kept. The existing profile must be valid, and so must the
    result; the file is replaced atomically (on any error it is left as it was). The
    profile's write lock is held from the read to the rename, so a concurrent writer's
    section is merged into, not replaced.
    """
    path = Path(path)
    section = tuple(section)
    if not section or any(not tuple(sec) for sec, _ in more):
        raise BadInput("update_profile: empty section path")
    if more:
        sections: dict[tuple[str, ...], dict[str, Any]] = {section: dict(values)}
        for sec, vals in more:
            sections.setdefault(tuple(sec), {}).update(vals)
        update_profile_sections(path, sections, fits_record)
        return
    new_values = _plain_input(dict(values), str(path))
    if not os.path.lexists(path):  # before the lock: its folder may not exist either
        raise ProfileError("no such profile", path=path)
    with profile_lock(path):  # the whole read-merge-replace: a concurrent writer's result is read, not lost
        _merge_into(path, section, new_values, fits_record)


def update_profile_sections(
    path: str | Path,
    sections: Mapping[tuple[str, ...], Mapping[str, Any]],
    fits_record: Mapping[str, Any] | None = None,
) -> None:
    """`update_profile` for several sections at once (a joint fit writes into each
    section it refined): every section's `values` merged and one `fits_record` appended
    in one atomic replacement under the lock, or nothing written."""
    path = Path(path)
    if not sections or any(not tuple(s) for s in sections):
        raise BadInput("update_profile_sections: empty section path")
    new = {tuple(s): _plain_input(dict(v), str(path)) for s, v in sections.items()}
    if not os.path.lexists(path):
        raise ProfileError("no such profile", path=path)
    with profile_lock(path):
        tree, _, _ = check_text(_read_text(path), path=path)
        for section, values in new.items():
            _merge_section(tree, path, section, values)
        _append_record_and_finish(tree, path, fits_record)


def _merge_into(path: Path, section: tuple[str, ...], new_values: dict[str, Any],
                fits_record: Mapping[str, Any] | None) -> None:
    """update_profile's read-merge-replace (the caller holds the lock)."""
    tree, _, _ = check_text(_read_text(path), path=path)
    _merge_section(tree, path, section, new_values)
    _append_record_and_finish(tree, path, fits_record)


def _merge_section(tree: CommentedMap, path: Path, section: tuple[str, ...], new_values: dict[str, Any]) -> None:
    """Merge `new_values` into the section at `section` of the round-trip tree."""
    node: Any = tree
    for depth, key in enumerate(section):
        if not isinstance(node, CommentedMap):
            raise ProfileError(f"{_dotted(section[:depth])} is not a mapping", path=path)
        if key not in node or node[key] is None:
            child = CommentedMap()
            if key in node:
                node[key] = child
            else:
                _insert(node, key, child, S.TOP_ORDER if depth == 0 else ())
        node = node[key]
    if not isinstance(node, CommentedMap):
        raise ProfileError(f"{_dotted(section)} is not a mapping", path=path)
    order = tuple(new_values)
    for k, v in new_values.items():
        if k in node:
            node[k] = _replace(node[k], v)
        else:
            _insert(node, k, _fresh(v), order)


def _append_record_and_finish(tree: CommentedMap, path: Path, fits_record: Mapping[str, Any] | None) -> None:
    """Append the `fits` record, check the whole result and replace the file with it."""
    if fits_record is not None:
        record = _plain_input({"fits": [dict(fits_record)]}, str(path))["fits"][0]
        fits = tree.get("fits")
        if not isinstance(fits, CommentedSeq):
            fits = CommentedSeq()
            if "fits" in tree:
                tree["fits"] = fits
            else:
                _insert(tree, "fits", fits, S.TOP_ORDER)
        fits.fa.set_block_style()
        fits.append(_fresh(record))
    try:
        check_plain(to_plain(tree), path=path)
    except ProfileInvalid as exc:
        raise ProfileInvalid(
            [ProfileIssue(i.key, None, i.message + " (in the values to be written; profile left as it was)") for i in exc.issues],
            path=path,
        ) from None
    _finish(path, tree)


def write_new_profile(path: str | Path, text: str, *, overwrite: bool = False) -> None:
    """Write the profile text `text` (checked first) to `path`, under the write lock.

    An existing file is a ProfileError unless `overwrite`; then it is replaced atomically.
    """
    path = Path(path)
    check_text(text, path=path)
    with profile_lock(path):
        if not overwrite and os.path.lexists(path):  # looked at under the lock: no race with another writer
            raise ProfileError("exists already; pass --force to replace it", path=path)
        atomic_write(path, text)


def atomic_write(path: str | Path, text: str) -> None:
    """Write `text` beside `path`, fsync it, rename it over `path`; on failure `path` is untouched."""
    target = Path(os.path.realpath(path))  # through a symlink: replace its target, keep the link
    directory = target.parent
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
    except OSError as exc:
        raise ProfileError(f"cannot write beside it: {exc.strerror}", path=path) from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        try:
            mode = stat.S_IMODE(os.stat(target).st_mode)
        except FileNotFoundError:
            umask = os.umask(0)
            os.umask(umask)
            mode = 0o666 & ~umask
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    try:  # make the rename itself durable
        dfd = os.open(directory, os.O_RDONLY)
        try:
            os.fsync(dfd)
        finally:
            os.close(dfd)
    except OSError:
        pass
