"""Both bundled calibrations against a stored baseline: same verdicts, same values.

    python benchmarks/compare_profiles.py            # exit 0: no difference, 1: a difference
    python benchmarks/compare_profiles.py --record   # store this tree's results as the baseline

The safety net of issue 14's redesign ("behaviour unchanged"). Each recipe runs as its
own process (`imm-ident calibrate RECIPE --out TMP --json`, plots included, so that a
broken figure fails too) into a temporary folder. Then:

- the verdicts must be equal: the machine's pass/fail, each fit's ok, each truth
  check's pass/fail, each validated channel's pass/fail, and the figures drawn (a plot
  that fails is reported, not fatal, so the files are compared by name);
- every fitted value must agree with the baseline's within the baseline's own standard
  error (`|new - old| <= stderr`); a value without one (given, default, at a bound)
  must be equal to 1e-9 relative; a curve's x must be equal and each y within its
  `y_stderr`; no parameter may appear or vanish.

The baseline is benchmarks/baseline/NAME.yaml (the profile) and NAME.verdicts.json (the
verdicts, the validation fit percents for information). To re-record it after an
intended change of results, run with `--record` on the commit that makes the change and
commit the files with it, saying in the message why the values moved.
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any, Iterator

ROOT = Path(__file__).resolve().parents[1]
BASELINE = ROOT / "benchmarks" / "baseline"
RECIPES = [ROOT / "recipes" / "demo-servo-01.yaml", ROOT / "recipes" / "demo-valve-01.yaml"]
EXACT = 1e-9  # relative: a value without a standard error must not move


def calibrate(recipe: Path, out: Path) -> dict[str, Any]:
    """Run one recipe in its own process; its JSON summary (exit 0 or 1 both count)."""
    proc = subprocess.run([sys.executable, "-m", "imm_ident", "calibrate", str(recipe), "--out", str(out), "--json"],
                          capture_output=True, text=True, cwd=ROOT)
    if proc.returncode not in (0, 1):
        sys.exit(f"{recipe.name}: calibrate exited {proc.returncode}\n{proc.stderr[-3000:]}")
    (summary,) = json.loads(proc.stdout)
    return summary


def verdicts(summary: dict[str, Any], out: Path) -> dict[str, Any]:
    """What decides pass/fail, by name, from a `calibrate --json` summary, and the
    figures written into `out`."""
    plots = out / f"{summary['machine']}-plots"
    return {
        "figures": sorted(str(p.relative_to(plots)) for p in plots.rglob("*.png")),
        "passed": summary["passed"],
        "fits": {f["subsystem"]: f["ok"] for f in summary["fits"]},
        "truth": {t["key"]: t["passed"] for t in summary["truth"]},
        "validation": {f"{Path(v['log']).name} {c['channel']}": c["passed"]
                       for v in summary["validation"] for c in v["channels"]},
        "fit_percent": {f"{Path(v['log']).name} {c['channel']}": c["fit_percent"]
                        for v in summary["validation"] for c in v["channels"]},
    }


def leaves(node: Any, path: str = "") -> Iterator[tuple[str, dict[str, Any]]]:
    """Every parameter (a mapping with `value`) and curve (with `x` and `y`) of a profile,
    by its dotted path; the fit records are provenance, not values."""
    if isinstance(node, dict):
        if "value" in node or ("x" in node and "y" in node):
            yield path, node
            return
        for k, v in node.items():
            if path == "" and k == "fits":
                continue
            yield from leaves(v, f"{path}.{k}" if path else str(k))


def _close(new: Any, old: Any, stderr: Any) -> bool:
    if old is None or new is None or isinstance(old, str) or isinstance(new, str):
        return new == old
    new, old = float(new), float(old)
    if math.isnan(old):
        return math.isnan(new)
    if isinstance(stderr, (int, float)) and math.isfinite(stderr) and stderr > 0:
        return abs(new - old) <= stderr
    return abs(new - old) <= EXACT * max(abs(old), 1e-300)


def compare_profiles(new: dict[str, Any], old: dict[str, Any]) -> list[str]:
    """The differences between two profiles, one line each (empty: none)."""
    a, b = dict(leaves(new)), dict(leaves(old))
    diffs = [f"{k}: new, not in the baseline" for k in sorted(a.keys() - b.keys())]
    diffs += [f"{k}: in the baseline, missing now" for k in sorted(b.keys() - a.keys())]
    for k in sorted(a.keys() & b.keys()):
        n, o = a[k], b[k]
        if "value" in o:
            if not _close(n.get("value"), o["value"], o.get("stderr")):
                diffs.append(f"{k}: {n.get('value')!r} against {o['value']!r} +/- {o.get('stderr')!r}")
            continue
        if len(n["x"]) != len(o["x"]) or not all(_close(p, q, None) for p, q in zip(n["x"], o["x"])):
            diffs.append(f"{k}: curve x {n['x']!r} against {o['x']!r}")
            continue
        errs = o.get("y_stderr") or [None] * len(o["y"])
        bad = [i for i, (p, q, s) in enumerate(zip(n["y"], o["y"], errs)) if not _close(p, q, s)]
        if len(n["y"]) != len(o["y"]) or bad:
            diffs.append(f"{k}: curve y differs at points {bad or 'count'}: {n['y']!r} against {o['y']!r}")
    return diffs


def compare_verdicts(new: dict[str, Any], old: dict[str, Any]) -> list[str]:
    diffs = [] if new["passed"] == old["passed"] else [f"verdict {new['passed']} against {old['passed']}"]
    if "figures" in old and new["figures"] != old["figures"]:
        diffs.append(f"figures: {sorted(set(old['figures']) - set(new['figures']))} missing, "
                     f"{sorted(set(new['figures']) - set(old['figures']))} new")
    for group in ("fits", "truth", "validation"):
        for k in sorted(new[group].keys() | old[group].keys()):
            if new[group].get(k) != old[group].get(k):
                diffs.append(f"{group} {k}: {new[group].get(k)} against {old[group].get(k)}")
    return diffs


def main() -> int:
    from ruamel.yaml import YAML

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("recipes", nargs="*", type=Path, default=RECIPES)
    ap.add_argument("--record", action="store_true", help="store this tree's results as the baseline")
    args = ap.parse_args()
    yaml = YAML(typ="safe")
    failed = False
    with tempfile.TemporaryDirectory() as tmp:
        for recipe in args.recipes:
            summary = calibrate(recipe.resolve(), Path(tmp))
            name = summary["machine"]
            profile_path = Path(summary["profile"])
            new_v = verdicts(summary, Path(tmp))
            if args.record:
                BASELINE.mkdir(parents=True, exist_ok=True)
                (BASELINE / f"{name}.yaml").write_text(profile_path.read_text())
                (BASELINE / f"{name}.verdicts.json").write_text(json.dumps(new_v, indent=1, sort_keys=True) + "\n")
                print(f"{name}: baseline recorded ({'PASS' if new_v['passed'] else 'FAIL'})")
                continue
            old_v = json.loads((BASELINE / f"{name}.verdicts.json").read_text())
            diffs = compare_verdicts(new_v, old_v)
            diffs += compare_profiles(yaml.load(profile_path.read_text()), yaml.load((BASELINE / f"{name}.yaml").read_text()))
            n_values = sum(1 for _ in leaves(yaml.load(profile_path.read_text())))
            drift = max((abs(new_v["fit_percent"][k] - v) for k, v in old_v["fit_percent"].items()
                         if k in new_v["fit_percent"] and v is not None and new_v["fit_percent"][k] is not None), default=0.0)
            if diffs:
                failed = True
                print(f"{name}: {len(diffs)} difference(s)\n  " + "\n  ".join(diffs))
            else:
                print(f"{name}: same verdicts ({'PASS' if new_v['passed'] else 'FAIL'}), {n_values} values within their "
                      f"standard errors; validation fit percents within {drift:.3g} points")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
