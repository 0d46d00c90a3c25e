"""The plan as a file, as JSON and as text: a recipe plus the experiment sheet.

`DIR/plan.yaml` is a recipe (`imm-ident calibrate DIR/plan.yaml` once every step's log
is recorded under the name the step gives, `imm-ident simulate PROFILE --plan
DIR/plan.yaml --step N -o DIR/LOG` makes one in silico) with a `plan` section: per
experiment its kind, the settings an operator enters (machine units), the options the
simulator runs it with (SI), its duration and the parameters it informs; the predicted
standard error of every parameter before and after; the parameters not informed and why;
the values assumed nominal.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import numpy as np

#: the fitters of the servo machine's recipe, per experiment, in the bundled recipe's order
SERVO_FITS = (
    ("friction", ("dry_run",)),
    ("pump", ("dry_run", "melt_cushion")),
    ("bulk-modulus", ("melt_cushion",)),
    ("bulk-modulus@oil", ("dry_run",)),
    ("pump@refit", ("dry_run", "melt_cushion")),
)
VALVE_FITS = (
    ("flow-valve", ("flow_valve_sweep",)),
    ("relief-valve", ("relief_valve_steps",)),
    ("friction", ("flow_valve_sweep",)),
)


def log_name(e) -> str:
    return f"step-{e.step:02d}-{e.candidate.name}.mcap"


def _num(v: Any) -> Any:
    if isinstance(v, (tuple, list, np.ndarray)):
        return [_num(x) for x in v]
    if isinstance(v, (float, np.floating)):
        return float(f"{float(v):.6g}")
    return v


def _stderr_rows(plan) -> dict[str, dict[str, Any]]:
    rows = {}
    for j, p in enumerate(plan.parameters):
        rows[p.key] = {"value": _num(p.value), "unit": p.unit, "before": _num(plan.stderr_before[j]),
                       "after": _num(plan.stderr_after[j]), "prior": _num(plan.stderr_prior[j])}
    return rows


def plan_json(plan) -> dict[str, Any]:
    return {
        "machine": plan.machine,
        "criterion": plan.criterion,
        "budget_s": plan.budget_s,
        "duration_s": round(plan.duration_s, 1),
        "experiments": [
            {"step": e.step, "experiment": e.candidate.experiment, "name": e.candidate.name, "mold": e.candidate.mold,
             "polymer": e.candidate.polymer, "settings": e.candidate.settings, "duration_s": round(e.candidate.duration_s, 1),
             "informs": list(e.informs), "log": log_name(e)}
            for e in plan.experiments
        ],
        "predicted_stderr": {k: {"before": v["before"], "after": v["after"], "unit": v["unit"]} for k, v in _stderr_rows(plan).items()},
        "not_informed": [{"parameter": k, "reason": why} for k, why in plan.not_informed],
        "assumed": plan.assumed,
        "notes": list(plan.notes),
    }


def recipe_fits(plan, logs: dict[str, list[str]]) -> tuple[dict[str, list[str]], dict[str, dict]]:
    """The recipe's `fit` and `options` for the logs of each experiment kind (and mold)."""
    drive = plan.machine.get("drive")
    fit: dict[str, list[str]] = {}
    options: dict[str, dict] = {}
    for name, kinds in (SERVO_FITS if drive == "servo_pump" else VALVE_FITS):
        files = [f for k in kinds for f in logs.get(k, [])]
        if files:
            fit[name] = files
    if drive == "servo_pump":
        molds = sorted({m for k in logs if k.startswith("injection@") for m in [k.split("@", 1)[1]]})
        if molds:  # the flow index from one mold's injections at several speeds, as the bundled recipe
            fit["flow-index"] = logs[f"injection@{molds[0]}"]
        for i, mold in enumerate(molds):
            name = "filling" if i == 0 else f"filling@{mold}"
            fit[name] = logs[f"injection@{mold}"]
            options[name] = {"mold": mold}
    return fit, options


def write_plan(plan, out_dir: Path, profile_path: Path, have_paths: list[Path]) -> Path:
    """Write DIR/plan.yaml (module doc), atomically; returns its path."""
    from ruamel.yaml import YAML

    out_dir.mkdir(parents=True, exist_ok=True)
    target = out_dir / "plan.yaml"
    def rel(p) -> str:
        """A path relative to the plan file where it lies near it, else absolute."""
        r = os.path.relpath(Path(p).resolve(), out_dir.resolve())
        return r if not r.startswith(os.path.join("..", "..", "..")) else str(Path(p).resolve())

    logs: dict[str, list[str]] = {}

    def add(kind: str, mold: str | None, path: str) -> None:
        logs.setdefault(kind, []).append(path)
        if kind == "injection" and mold:
            logs.setdefault(f"injection@{mold}", []).append(path)

    for path, meta in have_paths:
        add(meta.get("experiment", ""), meta.get("mold"), rel(path))
    for e in plan.experiments:
        add(e.candidate.experiment, e.candidate.mold, log_name(e))
    fit, options = recipe_fits(plan, logs)
    doc: dict[str, Any] = {
        "machine": dict(plan.machine),
        "constants": rel(profile_path),
        "fit": fit,
    }
    if options:
        doc["options"] = options
    doc["output"] = f"{plan.machine.get('id', 'machine')}.yaml"
    stderr = _stderr_rows(plan)
    doc["plan"] = {
        "criterion": plan.criterion,
        "budget_s": plan.budget_s,
        "duration_s": round(plan.duration_s, 1),
        "have": [rel(p) for p, _ in have_paths],
        "experiments": [
            {"step": e.step, "experiment": e.candidate.experiment, "name": e.candidate.name,
             **({"mold": e.candidate.mold} if e.candidate.mold else {}),
             **({"polymer": e.candidate.polymer} if e.candidate.polymer else {}),
             "log": log_name(e), "description": e.candidate.description,
             "settings": dict(e.candidate.settings), "duration_s": round(e.candidate.duration_s, 1),
             "informs": list(e.informs), "options": {k: _num(v) for k, v in e.candidate.options.items()}}
            for e in plan.experiments
        ],
        "predicted_stderr": stderr,
        "not_informed": [{"parameter": k, "reason": why} for k, why in plan.not_informed],
        "assumed": dict(plan.assumed),
        "notes": list(plan.notes),
    }
    yaml = YAML()
    yaml.default_flow_style = False  # block style: a wrapped flow mapping of long settings reads back wrong
    yaml.width = 4096
    tmp = target.with_name(f".{target.name}.tmp")
    with tmp.open("w", encoding="utf-8") as fh:
        fh.write(f"# imm-ident plan for {plan.machine.get('id', '?')} ({plan.criterion.upper()}-optimal, "
                 f"{plan.duration_s / 60:.1f} of {plan.budget_s / 60:g} min).\n"
                 "# Record each step's log under its `log` name beside this file (on the machine, or in silico with\n"
                 "#   imm-ident simulate PROFILE --plan THIS --step N -o LOG), then: imm-ident calibrate THIS\n")
        yaml.dump(doc, fh)
    tmp.replace(target)
    return target


def _fmt_se(se: float, value: float, unit: str) -> str:
    if not math.isfinite(se):
        return "inf"
    rel = f" ({se / abs(value):.1%})" if value else ""
    return f"{se:.3g} {unit}{rel}".replace(" ()", "")


def plan_text(plan) -> str:
    """The experiment sheet as text."""
    lines = [f"plan for {plan.machine.get('id', '?')} ({plan.machine.get('drive', '?')}): {len(plan.experiments)} experiments, "
             f"{plan.duration_s / 60:.1f} of {plan.budget_s / 60:g} min, {plan.criterion.upper()}-optimal over "
             f"{plan.candidates} candidates"]
    if plan.assumed:
        lines.append("")
        lines.append("assumed (the profile has no value):")
        lines += [f"  {k}: {v}" for k, v in plan.assumed.items()]
    for e in plan.experiments:
        c = e.candidate
        lines.append("")
        lines.append(f"step {e.step}: {c.experiment} ({c.name}), {c.duration_s:.0f} s -> {log_name(e)}")
        lines.append(f"  {c.description}")
        lines += [f"  {k}: {v}" for k, v in c.settings.items()]
        lines.append(f"  informs: {', '.join(e.informs) or '-'}")
    lines.append("")
    lines.append("predicted standard errors (before -> after):")
    width = max(len(p.key) for p in plan.parameters)
    for j, p in enumerate(plan.parameters):
        lines.append(f"  {p.key:<{width}}  {_fmt_se(plan.stderr_before[j], p.value, p.unit):>24} -> "
                     f"{_fmt_se(plan.stderr_after[j], p.value, p.unit)}")
    if plan.not_informed:
        lines.append("")
        lines.append("not informed:")
        lines += [f"  {k}: {why}" for k, why in plan.not_informed]
    for n in plan.notes:
        lines.append(f"note: {n}")
    return "\n".join(lines)


def read_step(path: Path, step: int) -> dict[str, Any]:
    """Step `step` (1-based) of the plan file at `path`: experiment, mold, polymer, options [SI]."""
    from ruamel.yaml import YAML
    from ruamel.yaml.error import YAMLError

    from imm_ident.errors import BadInput

    if not Path(path).is_file():
        raise BadInput("no such plan file", path=path)
    try:
        doc = YAML(typ="safe").load(Path(path).read_text(encoding="utf-8"))
    except YAMLError as exc:
        raise BadInput(f"not readable as YAML: {str(exc).splitlines()[0]}", path=path) from None
    steps = (doc or {}).get("plan", {}).get("experiments") if isinstance(doc, dict) else None
    if not isinstance(steps, list):
        raise BadInput("not a plan file (no plan.experiments)", path=path)
    for e in steps:
        if isinstance(e, dict) and e.get("step") == step:
            if "experiment" not in e:
                raise BadInput(f"plan.experiments step {step} names no experiment", path=path)
            return e
    raise BadInput(f"no step {step} in the plan (it has {len(steps)})", path=path)
