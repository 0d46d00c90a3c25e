"""2-sigma coverage of the standard errors over re-recordings of the bundled logs (issue 15).

    python benchmarks/stderr_coverage.py --draws 20 --jobs 2
    python benchmarks/stderr_coverage.py --draws 3 --machines demo-valve-01 --fits relief-valve

For each bundled machine the experiments its recipe fits on are simulated once from the
true profile (`datagen.bundled.simulate`) and recorded again through the dataset's
sensor layer with other noise seeds (draw k: each log's own seed + 1000 k, as
benchmarks/packing_redraws.py does), written as the bundled files are (same names,
formats, units, the vendor CSV with its channel map). Each draw is one calibration of
the machine's recipe from its bundled start profile (`imm_ident.calibration`, the fits
and truth checks, no validation, no plots), one worker process per draw (`--jobs`);
its result is cached as JSON per draw, so a rerun only calibrates the draws it lacks
(`--fresh`: all again, after a change of a fitter).

Tabulated per parameter, over the draws (docs/coverage.md explains the columns):

- within tolerance: the share of draws whose value is within the recipe's tolerance;
- 2-sigma coverage: among the values written with a standard error, the share with
  |fitted - true| <= 2 stderr (issue 15's goal: at least 90 %);
- median |error| / stderr: about 0.67 when the stderr is the estimate's real spread
  (the median of |z| for a normal z), smaller when the band is too wide, larger when it
  is too narrow.

A curve's row pools its knots over the draws (the truth evaluated at each fitted knot,
the knot's own `y_stderr`); the parameters are those the recipe checks against the truth
and every other fitted scalar the truth profile has.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

MACHINES = ("demo-servo-01", "demo-valve-01")
GOAL = 0.90
#: seed offset of draw k (k >= 1) from each bundled log's own seed
SEED_STEP = 1000


def kept_fits(recipe, fits: tuple[str, ...]) -> list[str]:
    """The recipe fits `fits` names (by fit or fitter name) and the ones they need; all
    of them without `fits`."""
    if not fits:
        return list(recipe.fits)
    keep: list[str] = []
    todo = [k for k in recipe.fits if k in fits or k.split("@")[0] in fits]
    while todo:
        k = todo.pop()
        if k not in keep:
            keep.append(k)
            todo.extend(recipe.needs(k))
    return keep


def recipe_plans(machine: str, fits: tuple[str, ...]) -> list:
    """The plans of the logs the bundled recipe of `machine` fits on (those of `fits`
    and the fits they need)."""
    import datagen.bundled as ds
    from imm_ident.recipe import load_recipe

    recipe = load_recipe(ROOT / "recipes" / f"{machine}.yaml")
    names = {p.name for k in kept_fits(recipe, fits) for p in recipe.fits[k]}
    return [p for p in ds.PLANS if p.machine == machine and p.name in names]


def draw_recipe(machine: str, folder: Path, fits: tuple[str, ...]) -> Path:
    """The bundled recipe rewritten for a draw's folder (its logs beside it), without
    validation; with `fits`, only those recipe fits, the ones they need, and the truth
    checks of what they write."""
    from ruamel.yaml import YAML

    from imm_ident.recipe import load_recipe

    src = ROOT / "recipes" / f"{machine}.yaml"
    yaml = YAML(typ="rt")
    doc = yaml.load(src.read_text(encoding="utf-8"))
    prefix = f"../datasets/{machine}/"
    for key, paths in doc["fit"].items():
        doc["fit"][key] = [str(p).replace(prefix, "") for p in paths]
    shutil.copyfile(src.parent / doc["constants"], folder / "start.yaml")
    doc["constants"] = "start.yaml"
    doc.pop("validate", None)
    doc["truth"]["profile"] = "truth.yaml"
    doc["output"] = f"out/{machine}.yaml"
    if fits:
        keep = kept_fits(load_recipe(src), fits)
        for k in [k for k in doc["fit"] if k not in keep]:
            del doc["fit"][k]
        for k in [k for k in (doc.get("options") or {}) if k not in keep]:
            del doc["options"][k]
        from datagen.scoring import writer_of

        molds = list(yaml.load((folder / "truth.yaml").read_text(encoding="utf-8")).get("molds") or {})
        tol = doc["truth"]["tolerances"]
        for key in [k for k in tol if writer_of(str(k), molds) not in keep]:
            del tol[key]
    path = folder / "recipe.yaml"
    with path.open("w", encoding="utf-8") as fh:
        yaml.dump(doc, fh)
    return path


def prepare_draw(machine: str, plans: list, clean: list, k: int, root: Path, fits: tuple[str, ...]) -> Path:
    """Draw k of a machine's logs, recorded and written under `root`; its folder."""
    import datagen.bundled as ds

    folder = root / machine
    for plan, resp in zip(plans, clean):
        if not (folder / plan.name).exists():
            ds.write_plan(plan, ds.record_log(plan, resp, seed=plan.seed + SEED_STEP * k), root)
    shutil.copyfile(ds.truth_path(machine), folder / "truth.yaml")
    draw_recipe(machine, folder, fits)
    return folder


def knots(fitted: dict, true: dict, lo: float = -math.inf, hi: float = math.inf) -> list[tuple[float, float, float | None]]:
    """(fitted, true, stderr) at every fitted knot of a curve with x in [lo, hi]."""
    from imm_ident.models.curves import evaluate_curve

    x = np.asarray(fitted["x"], float)
    y = np.asarray(fitted["y"], float)
    se = fitted.get("y_stderr")
    se = [None] * x.size if se is None else list(se)
    inside = (x >= lo) & (x <= hi)
    y_true = np.asarray(evaluate_curve(true, x[inside]), float)
    return [(float(a), float(b), None if s is None else float(s)) for a, b, s in
            zip(y[inside], y_true, [s for s, i in zip(se, inside) if i])]


def fitted_entries(profile: dict, truth: dict, checked: set[str]) -> list[dict]:
    """Every fitted scalar or curve of `profile` with a value in `truth`, not among the
    keys in `checked`: key, and (fitted, true, stderr) per point."""
    out = []

    def walk(node, path):
        if not isinstance(node, dict):
            return
        src = node.get("source")
        if isinstance(src, str) and src.startswith("fit/") and path not in checked:
            true = get(truth, path)
            if isinstance(true, dict) and "value" in node and true.get("value") is not None:
                out.append({"key": path, "points": [(float(node["value"]), float(true["value"]),
                                                       None if node.get("stderr") is None else float(node["stderr"]))]})
            elif isinstance(true, dict) and "x" in node and "x" in true:
                out.append({"key": path, "points": knots(node, true)})
            return
        for k, v in node.items():
            if k not in ("fits", "machine", "constants"):
                walk(v, f"{path}.{k}" if path else str(k))

    walk(profile, "")
    return out


def get(profile: dict, key: str):
    from imm_ident.profile.check import get_dotted

    return get_dotted(profile, key)


def calibrate_draw(folder: str) -> dict:
    """Calibrate one draw's recipe in this process; per fit and per parameter what came out."""
    from imm_ident.calibration import calibrate_recipe
    from imm_ident.profile import read_profile

    folder = Path(folder)
    t0, c0 = time.perf_counter(), time.process_time()
    with tempfile.TemporaryDirectory() as tmp:
        o = calibrate_recipe(folder / "recipe.yaml", out_dir=Path(tmp), plots=False)
        fitted = o.profile_path if o.profile_path.exists() else Path(tmp) / f"{o.machine}.partial.yaml"
        profile = read_profile(fitted)
    truth = read_profile(folder / "truth.yaml")
    from imm_ident.recipe import load_recipe

    recipe = load_recipe(folder / "recipe.yaml")
    passed = {t.key: t.passed for t in o.truth_checks}
    params = []
    for tol in recipe.tolerances:
        key, lo, hi = tol.key, -math.inf, math.inf
        if key.endswith("]") and "[" in key:
            key, rng = key[:-1].split("[", 1)
            a, b = rng.split(":")
            lo, hi = float(a) if a else -math.inf, float(b) if b else math.inf
        node, true = get(profile, key), get(truth, key)
        if not isinstance(node, dict) or not isinstance(true, dict):
            points = []
        elif "x" in node:
            points = knots(node, true, lo, hi)
        elif node.get("value") is None:
            points = []
        else:
            points = [(float(node["value"]), float(true["value"]), None if node.get("stderr") is None else float(node["stderr"]))]
        params.append({"key": tol.key, "passed": passed.get(tol.key), "points": points})
    checked = {p["key"].split("[", 1)[0] for p in params}
    params += [dict(e, passed=None) for e in fitted_entries(profile, truth, checked)]
    return {"draw": folder.parent.name, "machine": o.machine, "passed": o.passed,
            "fits": {f.subsystem: {"ok": f.ok, "error": f.error} for f in o.fits}, "params": params,
            "seconds": round(time.perf_counter() - t0, 1), "cpu": round(time.process_time() - c0, 1)}


def summarise(results: list[dict]) -> list[dict]:
    rows: dict[tuple[str, str], dict] = {}
    for r in results:
        for p in r["params"]:
            row = rows.setdefault((r["machine"], p["key"]), {"machine": r["machine"], "param": p["key"], "draws": 0, "checked": 0,
                                                             "within": 0, "points": 0, "covered": 0, "z": []})
            row["draws"] += bool(p["points"])
            if p["passed"] is not None:
                row["checked"] += 1
                row["within"] += bool(p["passed"])
            for fitted, true, se in p["points"]:
                if se is not None and se > 0:
                    row["points"] += 1
                    row["covered"] += abs(fitted - true) <= 2.0 * se
                    row["z"].append(abs(fitted - true) / se)
    out = []
    for row in rows.values():
        z = row.pop("z")
        row["within_share"] = row["within"] / row["checked"] if row["checked"] else math.nan
        row["coverage"] = row["covered"] / row["points"] if row["points"] else math.nan
        row["median_z"] = float(np.median(z)) if z else math.nan
        row["worst_z"] = float(np.max(z)) if z else math.nan
        out.append(row)
    return sorted(out, key=lambda x: (x["machine"], x["param"]))


def pct(x: float) -> str:
    return "-" if math.isnan(x) else f"{100 * x:.0f} %"


def markdown(rows: list[dict], results: list[dict], meta: dict) -> str:
    fails = [(r["machine"], r["draw"], f, v["error"]) for r in results for f, v in r["fits"].items() if not v["ok"]]
    lines = [
        f"Run of {meta['date']}: `python benchmarks/stderr_coverage.py {meta['args']}`; "
        + ", ".join(f"{m} {sum(r['machine'] == m for r in results)} draws ({sum(r['machine'] == m and r['passed'] for r in results)} "
                    f"passed every check)" for m in meta["machines"]) + f"; {len(fails)} fits failed.",
        "",
        "| machine | parameter | draws | within tolerance | 2-sigma coverage | median \\|error\\|/stderr | largest | goal |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for row in rows:
        within = pct(row["within_share"]) if row["checked"] else "-"
        cov = pct(row["coverage"]) + (f" of {row['points']}" if row["points"] not in (0, row["draws"]) else "")
        goal = "-" if math.isnan(row["coverage"]) else ("met" if row["coverage"] >= GOAL else "not met")
        z = "-" if math.isnan(row["median_z"]) else f"{row['median_z']:.2f}"
        w = "-" if math.isnan(row["worst_z"]) else f"{row['worst_z']:.1f}"
        lines.append(f"| {row['machine']} | `{row['param']}` | {row['draws']} | {within} | {cov} | {z} | {w} | {goal} |")
    if fails:
        lines += ["", "Fits that failed:", "", "| machine | draw | fit | reason |", "|---|---|---|---|"]
        lines += [f"| {m} | {d} | {f} | {(e or '').replace('|', '/')[:160]} |" for m, d, f, e in fails]
    return "\n".join(lines)


def clean_logs(machine: str, plans: list, path: Path, fresh: bool) -> list:
    """The plans' simulated responses from the true profile; those simulated before are
    kept in `path` (a pickle of this benchmark's own, by log name) for the next run, and
    all are simulated again with `fresh`."""
    import pickle

    import datagen.bundled as ds

    kept = {} if fresh or not path.exists() else pickle.loads(path.read_bytes())
    todo = [p for p in plans if p.name not in kept]
    if todo:
        t0 = time.perf_counter()
        prof = ds.load_profile(machine)
        kept.update({p.name: ds.simulate(p, prof) for p in todo})
        print(f"[coverage] {machine}: {len(todo)} experiments simulated in {time.perf_counter() - t0:.0f} s", file=sys.stderr, flush=True)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(pickle.dumps(kept))
    return [kept[p.name] for p in plans]


def run(machines: list[str], draws: int, cache: Path, jobs: int, fresh: bool, fits: tuple[str, ...] = ()) -> list[dict]:
    """Record, calibrate (what is not cached) and collect the draws of `machines`."""
    import datagen.bundled as ds

    results, todo = [], []
    tag = "all" if not fits else "only-" + "-".join(sorted(fits))
    for machine in machines:
        res_dir = cache / machine / "results" / tag
        res_dir.mkdir(parents=True, exist_ok=True)
        missing = [k for k in range(1, draws + 1) if fresh or not (res_dir / f"draw-{k:02d}.json").exists()]
        results += [json.loads((res_dir / f"draw-{k:02d}.json").read_text()) for k in range(1, draws + 1) if k not in missing]
        if not missing:
            continue
        plans = recipe_plans(machine, fits)
        clean = clean_logs(machine, plans, cache / machine / "clean.pickle", fresh)
        for k in missing:
            folder = prepare_draw(machine, plans, clean, k, cache / machine / f"draw-{k:02d}", fits)
            todo.append((machine, k, folder, res_dir / f"draw-{k:02d}.json"))
    if len(results):
        print(f"[coverage] {len(results)} draw(s) reused from {cache}", file=sys.stderr, flush=True)

    def done(i: int, machine: str, k: int, path: Path, r: dict) -> None:
        text = json.dumps(r, indent=1) + "\n"
        path.write_text(text)
        results.append(json.loads(text))  # as a later run reads it from the cache
        nf = sum(f["ok"] for f in r["fits"].values())
        print(f"[coverage] {i}/{len(todo)} {machine} draw {k}: {nf}/{len(r['fits'])} fits ok, "
              f"{'passed' if r['passed'] else 'FAILED'}; {r['cpu']:.0f} s CPU", file=sys.stderr, flush=True)

    if jobs <= 1:
        for i, (machine, k, folder, path) in enumerate(todo, 1):
            done(i, machine, k, path, calibrate_draw(str(folder)))
    elif todo:
        from concurrent.futures import ProcessPoolExecutor, as_completed

        with ProcessPoolExecutor(max_workers=jobs) as pool:
            futures = {pool.submit(calibrate_draw, str(folder)): (machine, k, path) for machine, k, folder, path in todo}
            for i, fut in enumerate(as_completed(futures), 1):
                machine, k, path = futures[fut]
                done(i, machine, k, path, fut.result())
    return sorted(results, key=lambda r: (r["machine"], r["draw"]))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--draws", type=int, default=20, help="re-recordings per machine (default 20)")
    ap.add_argument("--machines", default=",".join(MACHINES), help="comma-separated machine ids (default both)")
    ap.add_argument("--fits", default="", help="only these recipe fits (comma-separated) and the fits they need")
    ap.add_argument("--jobs", type=int, default=max(1, min(2, os.cpu_count() or 1)))
    ap.add_argument("--cache", type=Path, default=ROOT / ".coverage-cache", help="draws and results (default .coverage-cache/)")
    ap.add_argument("--fresh", action="store_true", help="calibrate every draw again")
    ap.add_argument("--json", type=Path, help="write the results and the table as JSON")
    args = ap.parse_args(argv)
    machines = [m.strip() for m in args.machines.split(",") if m.strip()]
    unknown = [m for m in machines if m not in MACHINES]
    if unknown:
        ap.error(f"unknown machine {', '.join(unknown)} (one of {', '.join(MACHINES)})")
    fits = tuple(f.strip() for f in args.fits.split(",") if f.strip())
    t0 = time.perf_counter()
    results = run(machines, args.draws, args.cache, args.jobs, args.fresh, fits)
    rows = summarise(results)
    given = [a for a in (argv if argv is not None else sys.argv[1:])]
    for opt in ("--json", "--cache"):
        if opt in given:
            i = given.index(opt)
            del given[i:i + 2]
    meta = {"date": time.strftime("%Y-%m-%d"), "args": " ".join(a for a in given if a != "--fresh"),
            "machines": machines}
    text = markdown(rows, results, meta)
    print(text)
    if args.json:
        args.json.write_text(json.dumps({"meta": meta, "rows": rows, "results": results}, indent=1) + "\n")
    cpu = sum(r["cpu"] for r in results)
    print(f"[coverage] {len(results)} draws, {cpu:.0f} s CPU of calibration, {time.perf_counter() - t0:.0f} s wall", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
