"""How a zoo machine's calibration came out, parameter by parameter (issue 19's goals).

`calibrate_one(folder)` runs a member's recipe in this process through
`imm_ident.calibration` and returns a plain dict: per fit whether it succeeded and why
not, per truth check the fitted and true values, the standard error the profile gives
it, and its status (`classify`). `benchmarks/zoo.py` tabulates these over the zoo; the
tests assert the goals on a few members.
"""

from __future__ import annotations

import json
import re
import tempfile
import time
from pathlib import Path

#: which recipe fit writes a profile key (the last fit of the recipe that writes it); the
#: pump writes the oil it fits with eta_vol, recipes written before that also refit them
WRITER = (
    (r"^friction\.", "friction"),
    (r"^pump\.", "pump"),
    (r"^oil\.", "pump"),
    (r"^polymers\.[^.]+\.bulk_modulus", "bulk-modulus"),
    (r"^polymers\.[^.]+\.flow_index", "flow-index"),
    (r"^flow_valve\.", "flow-valve"),
    (r"^relief_valve\.", "relief-valve"),
)


#: the later fits of recipes written before the pump wrote its oil: they wrote last
REFITS = ((r"^pump\.", "pump@refit"), (r"^oil\.", "bulk-modulus@oil"))


def writer_of(key: str, molds: list[str], fits: dict | None = None) -> str:
    """The recipe fit that writes a profile key (the first mold's filling is `filling`);
    with the recipe's `fits`, an older recipe's refit where it has one."""
    m = re.match(r"^molds\.([^.]+)\.", key)
    if m:
        return "filling" if m.group(1) == molds[0] else f"filling@{m.group(1)}"
    for pattern, fit in REFITS:
        if fits is not None and fit in fits and re.match(pattern, key):
            return fit
    for pattern, fit in WRITER:
        if re.match(pattern, key):
            return fit
    return "?"


def generic(key: str) -> str:
    """A parameter's name across machines: polymer and mold ids and curve ranges elided."""
    key = re.sub(r"^polymers\.[^.]+\.", "polymers.<polymer>.", key)
    key = re.sub(r"^molds\.[^.]+\.", "molds.<mold>.", key)
    return re.sub(r"\[[^\]]*\]$", "[...]", key)


def node_stderr(profile: dict | None, key: str, fitted: float | None) -> tuple[float | None, str | None]:
    """The stderr a profile gives a parameter (a curve's at the checked knot) and its note."""
    from imm_ident.profile.check import get_dotted

    if profile is None:
        return None, None
    name = key.split("[", 1)[0]
    node = get_dotted(profile, name)
    if not isinstance(node, dict):
        return None, None
    if "x" in node:
        errs = node.get("y_stderr")
        if errs is None or fitted is None:
            return None, node.get("note")
        i = min(range(len(node["y"])), key=lambda j: abs(node["y"][j] - fitted))
        return errs[i], node.get("note")
    return node.get("stderr"), node.get("note")


def classify(fit: dict | None, check: dict, stderr: float | None) -> str:
    """ok | wrong | undetermined | refused | bad input | skipped | error | missing: how the
    fit that writes a parameter (`fit`, None when it did not run) and its truth check
    (`check`) came out; `stderr` the standard error written with the value."""
    if fit is None:
        return "error"
    if not fit["ok"]:
        err = fit["error"] or ""
        if err.startswith("skipped"):
            return "skipped"
        if err.startswith("internal error"):
            return "error"
        return "bad input" if fit.get("exit_code") == 2 else "refused"
    if check["fitted"] is None:
        return "missing"
    if stderr is None:
        return "undetermined"
    return "ok" if check["passed"] else "wrong"


def only_recipe(folder: Path, fitters: tuple[str, ...]) -> Path:
    """A copy of a member's recipe that runs only the fits of `fitters` and the fits they
    need, with the truth checks of what those fits write and no validation, written beside
    the recipe (its paths are relative to it) as `recipe.only-NAMES.yaml`."""
    from ruamel.yaml import YAML

    from imm_ident.recipe import fitter_of, load_recipe

    recipe = load_recipe(folder / "recipe.yaml")
    keep: list[str] = []
    todo = [k for k in recipe.fits if fitter_of(k) in fitters]
    while todo:
        k = todo.pop()
        if k not in keep:
            keep.append(k)
            todo.extend(recipe.needs(k))
    yaml = YAML(typ="rt")
    doc = yaml.load((folder / "recipe.yaml").read_text(encoding="utf-8"))
    for k in [k for k in doc["fit"] if k not in keep]:
        del doc["fit"][k]
    for k in [k for k in (doc.get("options") or {}) if k not in keep]:
        del doc["options"][k]
    doc.pop("validate", None)
    molds = list((yaml.load((folder / "truth.yaml").read_text(encoding="utf-8")).get("molds") or {}))
    tol = (doc.get("truth") or {}).get("tolerances") or {}
    for key in [k for k in tol if fitter_of(writer_of(str(k), molds)) not in fitters]:
        del tol[key]
    for key in [k for k in ((doc.get("truth") or {}).get("known") or {}) if k not in tol]:
        del doc["truth"]["known"][key]
    path = folder / f"recipe.only-{'-'.join(sorted(fitters))}.yaml"
    with path.open("w", encoding="utf-8") as fh:
        yaml.dump(doc, fh)
    return path


def calibrate_one(folder: str, fitters: tuple[str, ...] = ()) -> dict:
    """Calibrate one zoo member in this process; a plain dict of what came out. With
    `fitters`, only those fits (and the fits they need) run, and only their parameters
    are checked (`only_recipe`)."""
    from imm_ident.calibration import calibrate_recipe
    from imm_ident.errors import ImmIdentError
    from imm_ident.profile import read_profile

    folder = Path(folder)
    card = json.loads((folder / "card.json").read_text())
    t0, c0 = time.perf_counter(), time.process_time()
    out = {"machine": card["name"], "drive": card["drive"], "class": card["class"], "fits": {}, "params": [], "validation": []}
    with tempfile.TemporaryDirectory() as tmp:
        try:
            recipe = only_recipe(folder, fitters) if fitters else folder / "recipe.yaml"
            o = calibrate_recipe(recipe, out_dir=Path(tmp), plots=False)
        except ImmIdentError as exc:
            out.update(error=f"bad recipe: {exc}", seconds=time.perf_counter() - t0, cpu=time.process_time() - c0)
            return out
        fitted = o.profile_path if o.profile_path.exists() else Path(tmp) / f"{o.machine}.partial.yaml"
        profile = read_profile(fitted) if fitted.exists() else None
    for f in o.fits:
        out["fits"][f.subsystem] = {"ok": f.ok, "error": f.error, "exit_code": f.exit_code, "seconds": round(f.seconds, 2)}
    molds = list((read_profile(folder / "truth.yaml").get("molds") or {}))
    for t in o.truth_checks:
        writer = writer_of(t.key, molds, out["fits"])
        fit = out["fits"].get(writer) or out["fits"].get(writer.split("@")[0])
        check = {"fitted": t.fitted, "passed": t.passed}
        stderr, note = node_stderr(profile, t.key, t.fitted)
        status = classify(fit, check, stderr)
        covered = None
        if status in ("ok", "wrong") and stderr is not None and t.fitted is not None and t.true is not None:
            covered = abs(t.fitted - t.true) <= 2 * stderr
            if status == "wrong" and covered:  # off by more than the tolerance, but said so
                status = "imprecise"
        out["params"].append({"key": t.key, "param": generic(t.key), "fit": writer, "fitted": t.fitted, "true": t.true,
                              "stderr": stderr, "note": note, "tolerance": t.tolerance, "error_text": t.error_text,
                              "passed": t.passed, "status": status, "covered": covered,
                              "reason": None if fit is None or fit["ok"] else fit["error"]})
    for v in o.validations:
        out["validation"].append({"log": v.log.name, "passed": v.passed, "error": v.error,
                                  "channels": {c.channel: round(c.overall.fit_percent, 1) for c in v.channels}})
    out.update(passed=o.passed, seconds=round(time.perf_counter() - t0, 1), cpu=round(time.process_time() - c0, 1))
    return out
