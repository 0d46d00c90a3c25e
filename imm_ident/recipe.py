"""Recipes for `imm-ident calibrate` (cli.md): which logs feed which fitter, and the checks.

A recipe is data, never code. Paths are relative to the recipe file (absolute paths work
too) and may be globs; a glob that matches nothing is an error. Errors name the recipe
and the line of the offending key.

```yaml
machine: {id: demo-servo-01, drive: servo_pump}
constants: ../examples/demo-servo-01.constants.yaml   # or an inline mapping
map: channel-map.yaml                                  # optional, for every log
fit:
  friction: [../datasets/demo-servo-01/dry_run_*.mcap]
  filling: [../datasets/demo-servo-01/injection_A_*.mcap]
  filling@B: [../datasets/demo-servo-01/injection_B_*.mcap]   # a second run, another mold
options:                                               # optional, per fit key
  filling@B: {mold: B}
refine: all                                            # optional, after the fits: a list of logs, or all the fits' logs
validate:
  logs: [../datasets/demo-servo-01/injection_A_fast.mcap]
  min_fit_percent: {cylinder_pressure: 90, screw_position: 95}
truth:                                                 # optional, for reference machines
  profile: ../datasets/demo-servo-01/truth.yaml
  tolerances: {friction.d_c: 3%, pump.dead_time: 0.001}
  known: {pump.dead_time: "why this check is known to fail"}   # optional: reported, not failing
output: out/demo-servo-01.yaml
```
"""

from __future__ import annotations

import glob as _glob
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from imm_ident import registry
from imm_ident.errors import RecipeError

FITTERS = registry.fitter_names()

# what each fit needs in the profile before it runs (the registry's `depends`: friction
# and pump before filling, flow index before r_no)
DEPENDS: dict[str, tuple[str, ...]] = registry.depends()

_TOP_KEYS = {"machine", "constants", "map", "fit", "validate", "truth", "output", "options", "refine", "plan"}  # plan: the sheet of `imm-ident plan`
_VALIDATE_KEYS = {"logs", "min_fit_percent"}
_TRUTH_KEYS = {"profile", "tolerances", "known"}


@dataclass(frozen=True)
class Tolerance:
    """`relative` (fraction) or `absolute` (SI) bound on |fitted - true|."""

    key: str
    bound: float
    relative: bool

    def check(self, fitted: float, true: float) -> bool:
        err = abs(fitted - true)
        return err <= (self.bound * abs(true) if self.relative else self.bound)

    def describe(self) -> str:
        return f"{self.bound * 100:g} %" if self.relative else f"{self.bound:g}"


@dataclass(frozen=True)
class Recipe:
    path: Path
    machine: dict[str, str]
    constants: Path | dict[str, Any]
    channel_map: Path | None
    fits: dict[str, list[Path]]  # in the recipe's order
    options: dict[str, dict[str, Any]]
    validate_logs: list[Path]
    min_fit_percent: dict[str, float]
    truth: Path | None
    tolerances: list[Tolerance] = field(default_factory=list)
    known: dict[str, str] = field(default_factory=dict)  # truth checks known to fail: key -> why
    output: Path | None = None
    refine: list[Path] = field(default_factory=list)  # the logs `imm-ident refine` runs over after the fits (none: no refine)

    @property
    def name(self) -> str:
        return self.machine.get("id") or self.path.stem

    def needs(self, key: str) -> list[str]:
        """The keys `key` waits for (see `fit_order`): of each fitter it depends on, the
        keys the recipe lists before it, or all of them when none is listed before it."""
        keys = list(self.fits)
        out = []
        for fitter in DEPENDS.get(fitter_of(key), ()):
            same = [k for k in keys if fitter_of(k) == fitter]
            before = [k for k in same if keys.index(k) < keys.index(key)]
            out += before or same
        return out

    def fit_order(self) -> list[str]:
        """The recipe's fits ordered so that each runs after those it depends on.

        A key is a fitter name, or `name@label` for another run of the same fitter
        (`filling@B`: the filling of another mold; `pump@refit`: the pump again once the
        oil is known). Dependencies go by fitter name: a key waits for the keys of the
        fitters it needs that the recipe lists before it, or for all of them when none is
        listed before it; otherwise the recipe's order is kept.
        """
        keys = list(self.fits)
        need = {k: self.needs(k) for k in keys}
        order: list[str] = []
        pending = list(keys)
        while pending:
            ready = [k for k in pending if all(d in order for d in need[k])]
            if not ready:  # DEPENDS is acyclic; this guards against a future edit
                raise RecipeError(f"fits depend on each other in a circle: {', '.join(pending)}", path=self.path)
            order.append(ready[0])
            pending.remove(ready[0])
        return order


def fitter_of(key: str) -> str:
    """The fitter a recipe key runs: `filling@B` -> `filling`."""
    return key.split("@", 1)[0]


def _line(node: Any, key: Any) -> int | None:
    try:
        return node.lc.key(key)[0] + 1
    except Exception:  # plain dicts or lists carry no positions
        return None


def _err(path: Path, msg: str, line: int | None = None) -> RecipeError:
    where = f"{path}:{line}" if line else str(path)
    return RecipeError(msg, path=where)


def _paths(recipe: Path, node: Any, key: Any, value: Any, *, must_exist: bool = True) -> list[Path]:
    items = value if isinstance(value, list) else [value]
    out: list[Path] = []
    for item in items:
        if not isinstance(item, str):
            raise _err(recipe, f"'{key}': expected a path or glob, got {item!r}", _line(node, key))
        pattern = item if Path(item).is_absolute() else os.path.normpath(recipe.parent / item)
        if any(ch in item for ch in "*?["):
            hits = sorted(_glob.glob(pattern))
            if not hits:
                raise _err(recipe, f"'{key}': glob '{item}' matches no file", _line(node, key))
            out.extend(Path(h) for h in hits)
        else:
            p = Path(pattern)
            if must_exist and not p.exists():
                raise _err(recipe, f"'{key}': no such file '{item}'", _line(node, key))
            out.append(p)
    return out


def _tolerance(recipe: Path, node: Any, key: str, raw: Any) -> Tolerance:
    text = str(raw).strip()
    try:
        if text.endswith("%"):
            return Tolerance(key, float(text[:-1]) / 100.0, True)
        return Tolerance(key, float(text), False)
    except ValueError:
        raise _err(recipe, f"tolerance '{key}': expected a number or 'N%', got {raw!r}", _line(node, key)) from None


def load_recipe(path: str | Path) -> Recipe:
    """Read and check a recipe; every problem is a `RecipeError` naming the line."""
    from ruamel.yaml import YAML
    from ruamel.yaml.error import YAMLError

    path = Path(path)
    if not path.is_file():
        raise RecipeError("no such recipe file", path=path)
    yaml = YAML(typ="rt")
    try:
        doc = yaml.load(path.read_text(encoding="utf-8"))
    except YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        raise _err(path, f"not valid YAML: {getattr(exc, 'problem', exc)}", mark.line + 1 if mark else None) from None
    if not isinstance(doc, dict):
        raise _err(path, "a recipe is a mapping (machine, constants, fit, validate, output)")
    for key in doc:
        if key not in _TOP_KEYS:
            raise _err(path, f"unknown key '{key}' (allowed: {', '.join(sorted(_TOP_KEYS))})", _line(doc, key))
    machine = doc.get("machine")
    if not isinstance(machine, dict) or "id" not in machine:
        raise _err(path, "'machine' must give at least 'id' (and 'drive')", _line(doc, "machine"))
    if "constants" not in doc:
        raise _err(path, "missing 'constants' (a profile path or an inline mapping)")
    constants = doc["constants"]
    constants = dict(constants) if isinstance(constants, dict) else _paths(path, doc, "constants", constants)[0]
    channel_map = _paths(path, doc, "map", doc["map"])[0] if doc.get("map") else None

    fit_node = doc.get("fit") or {}
    if not isinstance(fit_node, dict):
        raise _err(path, "'fit' must map fitter names to lists of logs", _line(doc, "fit"))
    fits: dict[str, list[Path]] = {}
    for sub, logs in fit_node.items():
        if fitter_of(str(sub)) not in FITTERS:
            raise _err(path, f"unknown fitter '{sub}' (one of: {', '.join(FITTERS)})", _line(fit_node, sub))
        fits[sub] = _paths(path, fit_node, sub, logs)

    options_node = doc.get("options") or {}
    options: dict[str, dict[str, Any]] = {}
    for sub, opts in options_node.items():
        if str(sub) not in fits:
            raise _err(path, f"options for '{sub}', which 'fit' does not run", _line(options_node, sub))
        options[sub] = dict(opts or {})

    refine = _refine_logs(path, doc, fits)

    val = doc.get("validate") or {}
    for key in val:
        if key not in _VALIDATE_KEYS:
            raise _err(path, f"unknown key 'validate.{key}' (allowed: logs, min_fit_percent)", _line(val, key))
    validate_logs = _paths(path, val, "logs", val["logs"]) if val.get("logs") else []
    min_fit = {}
    for ch, v in (val.get("min_fit_percent") or {}).items():
        try:
            min_fit[str(ch)] = float(v)
        except (TypeError, ValueError):
            raise _err(path, f"min_fit_percent '{ch}': expected a number, got {v!r}", _line(val["min_fit_percent"], ch)) from None

    truth_node = doc.get("truth") or {}
    for key in truth_node:
        if key not in _TRUTH_KEYS:
            raise _err(path, f"unknown key 'truth.{key}' (allowed: profile, tolerances, known)", _line(truth_node, key))
    truth = _paths(path, truth_node, "profile", truth_node["profile"])[0] if truth_node.get("profile") else None
    tol_node = truth_node.get("tolerances") or {}
    tolerances = [_tolerance(path, tol_node, str(k), v) for k, v in tol_node.items()]
    known_node = truth_node.get("known") or {}
    for k in known_node:
        if str(k) not in tol_node:
            raise _err(path, f"truth.known '{k}' is not one of the tolerances", _line(known_node, k))
    known = {str(k): str(v) for k, v in known_node.items()}

    output = None
    if doc.get("output"):
        out = str(doc["output"])
        output = Path(out) if Path(out).is_absolute() else Path(os.path.normpath(path.parent / out))
    return Recipe(
        path=path,
        machine={str(k): str(v) for k, v in machine.items()},
        constants=constants,
        channel_map=channel_map,
        fits=fits,
        options=options,
        validate_logs=validate_logs,
        min_fit_percent=min_fit,
        truth=truth,
        tolerances=tolerances,
        known=known,
        output=output,
        refine=refine,
    )


def _refine_logs(path: Path, doc: Any, fits: dict[str, list[Path]]) -> list[Path]:
    """The recipe's `refine:` logs: a list of paths or globs, or `all` (every log the fits
    read, each once, in the recipe's order); none without the key."""
    node = doc.get("refine")
    if node is None or node == []:
        return []
    if node == "all":
        logs = list(dict.fromkeys(p for paths in fits.values() for p in paths))
        if not logs:
            raise _err(path, "'refine: all', but 'fit' names no log", _line(doc, "refine"))
        return logs
    if isinstance(node, str) and not any(ch in node for ch in "*?[/."):
        raise _err(path, f"'refine': expected a list of logs or 'all', got {node!r}", _line(doc, "refine"))
    return list(dict.fromkeys(_paths(path, doc, "refine", node)))
