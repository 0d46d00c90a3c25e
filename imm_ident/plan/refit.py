"""The operating point moved to what the `--have` logs say: the fitters run on them first.

A plan's information is local: it is the Fisher information at the operating point, and
a nominal value far from the machine's makes a prediction far from what the plan's
experiments will give (the packing parameters of (24) above all: the flow into the mold
after the fill end, which carries their information, scales with them). So before the
plan is made, each fitter of the registry whose experiments are among the `--have` logs
runs on them (in the registry's order, `filling` once per mold), on the profile completed
by the nominal values, and every value the profile lacked and the fit determined takes
the fitted value as its operating point. Only the values: the information of those logs
is counted once, by their replay (`fisher.log_information`). A fit that fails or is
refused leaves the nominal value, with a note.
"""

from __future__ import annotations

from typing import Any, Callable, Sequence

import numpy as np

from imm_ident import registry
from imm_ident.errors import ImmIdentError
from imm_ident.plan.operating import set_value


def _curve_at(curve: Any, x: Sequence[float]) -> list[float]:
    from imm_ident.models import curves

    knots = curves.curve_knots({"x": list(curve.x), "y": list(curve.y), "interpolation": curve.interpolation})
    return [float(v) for v in curves.evaluate_knots(knots, np.asarray(x, dtype=float))]


def refit(prof: dict, have: Sequence[Any], assumed: dict[str, str], say: Callable[[str], None] = lambda s: None) -> list[str]:
    """Fit the `--have` logs and move the assumed values of `prof` to the fitted ones, in
    place (module doc); returns the notes of fits that did not succeed."""
    from imm_ident.fitters.base import get_fitter

    drive = (prof.get("machine") or {}).get("drive")
    notes: list[str] = []
    done: set[str] = set()
    for entry in registry.FITTERS:
        if drive not in entry.drives or entry.name in done:
            continue
        done.add(entry.name)
        logs = [log for log in have if log.metadata.get("experiment") in entry.experiments]
        if not logs:
            continue
        groups: list[tuple[dict, list]] = [({}, logs)]
        if entry.name == "filling":
            molds = sorted({log.metadata.get("mold") for log in logs if log.metadata.get("mold")})
            groups = [({"mold": m}, [log for log in logs if log.metadata.get("mold") == m]) for m in molds]
        for options, group in groups:
            what = entry.name + (f" (mold {options['mold']})" if options else "")
            say(f"fit {what} on the --have logs, for the operating point")
            try:
                res = get_fitter(entry.name, drive, **options).fit(group, prof)
            except (ImmIdentError, ArithmeticError, ValueError, np.linalg.LinAlgError) as exc:
                notes.append(f"fit {what} on the --have logs failed ({exc}): its values stay nominal")
                continue
            if not res.ok:
                notes.append(f"fit {what} on the --have logs was refused ({res.failure}): its values stay nominal")
                continue
            base = ".".join(res.section)
            values = {f"{base}.{k}": e.value for k, e in res.params.items()}
            values.update({f"{base}.{k}": v.get("value") for k, v in res.nested_params().items() if isinstance(v, dict)})
            for key, v in values.items():
                if key in assumed and v is not None and np.isfinite(v):
                    set_value(prof, key, float(v))
                    assumed[key] = f"{float(v):.4g} (fit {entry.name} on the --have logs)"
            for name, cur in res.curves.items():
                key = f"{base}.{name}"
                node = prof
                for part in key.split("."):
                    node = node.get(part, {}) if isinstance(node, dict) else {}
                if key in assumed and isinstance(node, dict) and "x" in node:
                    node["y"] = _curve_at(cur, node["x"])
                    assumed[key] = (f"{len(node['x'])} knots at {', '.join(f'{y:.3g}' for y in node['y'])} "
                                    f"(fit {entry.name} on the --have logs)")
    return notes
