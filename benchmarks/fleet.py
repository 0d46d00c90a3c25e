"""A fleet of recipes on Dask distributed: wall time, throughput and peak memory per worker.

    python benchmarks/fleet.py [--servo 5] [--valve 15] [--workers 1 2] [--plots]

The recipes are the bundled machines under other seeds of the sensor layer: every log
of the bundled recipes simulated once per machine and recorded again with a new seed per
recipe (`datagen.bundled.record_log`), each recipe with its own machine id, the
bundled recipe's fits, validation and truth checks. They run

- serially, in one fresh process (`calibrate_many` with one job: the baseline),
- on a LocalCluster of 1 and of 2 single-threaded worker processes, started for the run
  (its start-up is in the wall time),

and the figures are: wall time, recipes per second per worker, the peak RSS of each
worker (of the serial process), and the overhead against the serial run
(wall x workers / serial wall - 1: the share of worker time not spent calibrating), and
the CPU time of the serial process and of the workers with its overhead (workers' CPU /
serial CPU - 1: what the engine costs in work, which what else the machine runs disturbs
far less than wall time).
The logs go to build/fleet-bench/ (made once, kept for the next run).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
WORK = ROOT / "build" / "fleet-bench"
RESULTS = ROOT / "benchmarks" / "results"
RECIPES = {"demo-servo-01": ROOT / "recipes" / "demo-servo-01.yaml", "demo-valve-01": ROOT / "recipes" / "demo-valve-01.yaml"}


def of_machine(plan, machine_id: str):
    """`plan` whose logs name `machine_id` as their machine (the file's metadata), so that
    `validate` takes them for that machine's logs; everything else, its seed included, is
    the bundled plan's."""
    import dataclasses

    class Renamed(type(plan)):
        @property
        def metadata(self) -> dict[str, str]:
            return {**super().metadata, "machine": machine_id}

        @property
        def seed(self) -> int:
            return plan.seed

    return Renamed(**{f.name: getattr(plan, f.name) for f in dataclasses.fields(plan)})


def make_recipes(machine: str, seeds: range) -> list[Path]:
    """One recipe per seed for `machine`, its logs recorded anew; made once."""
    from ruamel.yaml import YAML

    from datagen import bundled as D
    from imm_ident.recipe import load_recipe

    bundled = load_recipe(RECIPES[machine])
    names = {p.name for ps in bundled.fits.values() for p in ps} | {p.name for p in bundled.validate_logs}
    plans = [p for p in D.PLANS if p.machine == machine and p.name in names]
    todo = [s for s in seeds if not (WORK / f"{machine}-s{s}" / "recipe.yaml").is_file()]
    if todo:
        profile = D.load_profile(machine)
        clean = {p.name: D.simulate(p, profile) for p in plans}
    out = []
    for s in seeds:
        d = WORK / f"{machine}-s{s}"
        out.append(d / "recipe.yaml")
        if s not in todo:
            continue
        d.mkdir(parents=True, exist_ok=True)
        mid = f"{machine}-s{s}"
        for plan in plans:
            t0_ns = D.T0_NS + D.T_STEP_NS * D.PLANS.index(plan)
            plan = of_machine(plan, mid)
            log = D.record_log(plan, clean[plan.name], seed=plan.seed + 1000 * s, t0_ns=t0_ns)
            for p in D.write_plan(plan, log, d / "_tmp"):
                os.replace(p, d / p.name)
        shutil.rmtree(d / "_tmp", ignore_errors=True)
        start = Path(bundled.constants).read_text().replace(f"id: {machine}", f"id: {mid}")
        (d / "start.yaml").write_text(start)
        doc = {
            "machine": {**bundled.machine, "id": mid},
            "constants": "start.yaml",
            "fit": {k: [p.name for p in ps] for k, ps in bundled.fits.items()},
            "options": {k: dict(v) for k, v in bundled.options.items()},
            "validate": {"logs": [p.name for p in bundled.validate_logs], "min_fit_percent": dict(bundled.min_fit_percent)},
            "truth": {"profile": str(bundled.truth), "tolerances": {t.key: (f"{t.bound * 100:g}%" if t.relative else t.bound)
                                                                   for t in bundled.tolerances}},
        }
        y = YAML(typ="safe", pure=True)
        with open(d / "recipe.yaml", "w", encoding="utf-8") as fh:
            y.dump(doc, fh)
        print(f"made {d}", file=sys.stderr, flush=True)
    return out


SERIAL = """
import json, resource, sys, time
from imm_ident.batch import calibrate_many
t = time.perf_counter()
res = calibrate_many(sys.argv[2:], out_dir=sys.argv[1], plots={plots})
u = resource.getrusage(resource.RUSAGE_SELF)
print(json.dumps({{"wall": time.perf_counter() - t, "codes": [r.code for r in res],
                  "rss": u.ru_maxrss / 1024, "cpu": u.ru_utime + u.ru_stime}}))
"""


def serial(recipes: list[Path], out: Path, plots: bool) -> dict:
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-c", SERIAL.format(plots=plots), str(out), *map(str, recipes)],
                       capture_output=True, text=True, check=True)
    got = json.loads(r.stdout.strip().splitlines()[-1])
    got["wall"] = time.perf_counter() - t0  # the interpreter's start-up counts, as a worker's does
    return got


def on_cluster(recipes: list[Path], out: Path, plots: bool, workers: int) -> dict:
    from distributed import Client, LocalCluster

    from imm_ident.batch import calibrate_many

    t0 = time.perf_counter()
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        res = calibrate_many([str(r) for r in recipes], out_dir=out, plots=plots, scheduler=cluster.scheduler_address)
        wall = time.perf_counter() - t0
        with Client(cluster.scheduler_address) as client:
            usage = client.run(lambda: resource.getrusage(resource.RUSAGE_SELF))
    return {"wall": wall, "codes": [r.code for r in res], "rss_per_worker": sorted(u.ru_maxrss / 1024 for u in usage.values()),
            "cpu": sum(u.ru_utime + u.ru_stime for u in usage.values())}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--servo", type=int, default=5, help="recipes of demo-servo-01 (seeds 1..N)")
    ap.add_argument("--valve", type=int, default=15, help="recipes of demo-valve-01 (seeds 1..N)")
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--plots", action="store_true", help="draw the figures too (default: --no-plots)")
    args = ap.parse_args()
    recipes = make_recipes("demo-servo-01", range(1, args.servo + 1)) + make_recipes("demo-valve-01", range(1, args.valve + 1))
    n = len(recipes)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        base = serial(recipes, Path(tmp) / "serial", args.plots)
        rows.append({"run": "serial, one process", "workers": 1, **base})
        print(f"serial: {base['wall']:.1f} s", file=sys.stderr, flush=True)
        for w in args.workers:
            got = on_cluster(recipes, Path(tmp) / f"w{w}", args.plots, w)
            rows.append({"run": f"LocalCluster, {w} worker{'s' if w > 1 else ''}", "workers": w, **got})
            print(f"{w} workers: {got['wall']:.1f} s", file=sys.stderr, flush=True)
    print(f"{n} recipes ({args.servo} servo, {args.valve} valve), plots {'on' if args.plots else 'off'}, {os.cpu_count()} cores")
    print(f"{'run':<24} {'wall [s]':>9} {'CPU [s]':>8} {'recipes/s/worker':>17} {'peak RSS/worker [MiB]':>22} {'overhead':>9} "
          f"{'CPU overhead':>13} {'exit codes':>11}")
    for row in rows:
        w = row["workers"]
        rss = row.get("rss_per_worker", [row.get("rss")])
        over = row["wall"] * w / base["wall"] - 1.0
        codes = ",".join(sorted({str(c) for c in row["codes"]}))
        print(f"{row['run']:<24} {row['wall']:>9.1f} {row.get('cpu', float('nan')):>8.1f} {n / row['wall'] / w:>17.3f} "
              f"{'/'.join(f'{r:.0f}' for r in rss):>22} "
              f"{over:>+9.1%} {row.get('cpu', float('nan')) / base.get('cpu', float('nan')) - 1.0:>+13.1%} {codes:>11}")
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / "fleet.json").write_text(json.dumps({"recipes": n, "rows": rows}, indent=2))


if __name__ == "__main__":
    main()
