"""The packing case of issue 16: does the plan's prediction hold when its tests are run?

From recipes/demo-servo-01.start.yaml (nominal values where it has none) and, as
--have, the bundled injections without the packing tests, `imm-ident plan` proposes
packing tests. Each planned injection of a mold is simulated on the true machine
(datasets/demo-servo-01/truth.yaml) through the bundled sensor layer with a seed, and
`fit filling` fits the mold from the --have injections plus those logs, on the calibrated
profile of the other sections (benchmarks/baseline/demo-servo-01.yaml). Per seed and
mold it tabulates r_fz, t_fz1, t_fz2: the error against the truth, the tolerance of
issue 8 (the bundled recipe's), the achieved standard error and the one predicted.

    python benchmarks/plan_packing.py --seeds 1,2,3,4,5 [--plan DIR/plan.yaml] [--write-docs]
"""

from __future__ import annotations

import argparse
import copy
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "datasets" / "demo-servo-01"
HAVE = {"A": ["injection_A_slow.mcap", "injection_A_fast.mcap"], "B": ["injection_B_slow.mcap", "injection_B_fast.csv"]}
TOLERANCE = {"r_fz": 0.15, "t_fz1": 0.10, "t_fz2": 0.10}  # recipes/demo-servo-01.yaml (issue 8)


def make_plan(out: Path, budget: float) -> Path:
    have = [a for m in HAVE.values() for f in m for a in ("--have", str(DATA / f))]
    cmd = [sys.executable, "-m", "imm_ident", "plan", str(ROOT / "recipes" / "demo-servo-01.start.yaml"), *have,
           "--budget", str(budget), "--out", str(out)]
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    print(f"plan: {time.perf_counter() - t:.1f} s wall", file=sys.stderr)
    return out / "plan.yaml"


def run_case(plan_file: Path, seed: int, work: Path) -> list[dict]:
    """The rows of one seed: per mold and packing parameter."""
    from ruamel.yaml import YAML

    from imm_ident.commands.simulate import run_simulation
    from imm_ident.fitters.base import get_fitter
    from imm_ident.logs import read_log, write_log
    from imm_ident.plan.sheet import read_step
    from imm_ident.profile import read_profile

    plan = YAML(typ="safe").load(plan_file.read_text())["plan"]
    truth = read_profile(DATA / "truth.yaml")
    base = copy.deepcopy(read_profile(ROOT / "benchmarks" / "baseline" / "demo-servo-01.yaml"))
    base.pop("molds", None)
    rows = []
    for mold, have in HAVE.items():
        steps = [e["step"] for e in plan["experiments"] if e.get("mold") == mold]
        logs = [read_log(DATA / f) for f in have]
        for step in steps:
            e = read_step(plan_file, step)
            log = run_simulation(DATA / "truth.yaml", e["experiment"], mold=mold, polymer=e.get("polymer"),
                                 seed=seed * 100 + step, options=e["options"])
            path = work / f"seed{seed}-step{step:02d}.mcap"
            write_log(path, log)
            logs.append(read_log(path))
        result = get_fitter("filling", "servo_pump", mold=mold).fit(logs, base)
        for key, tol in TOLERANCE.items():
            est = result.params.get(key)
            true = truth["molds"][mold][key]["value"]
            pred = plan["predicted_stderr"][f"molds.{mold}.{key}"]
            row = {"seed": seed, "mold": mold, "key": key, "steps": len(steps), "true": true,
                   "value": None if est is None else est.value, "stderr": None if est is None else est.stderr,
                   "before": pred["before"], "after": pred["after"], "tol": tol}
            rows.append(row)
    return rows


def table(rows: list[dict]) -> str:
    lines = ["| seed | mold | parameter | planned injections | error | tolerance | within | stderr achieved | predicted (before -> after) | achieved / predicted |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["value"] is None:
            lines.append(f"| {r['seed']} | {r['mold']} | {r['key']} | {r['steps']} | not fitted | | no | | | |")
            continue
        err = (r["value"] - r["true"]) / r["true"]
        ratio = r["stderr"] / r["after"] if r["stderr"] else float("nan")
        rel = lambda v: f"{v / r['true']:.1%}"  # noqa: E731
        lines.append(f"| {r['seed']} | {r['mold']} | {r['key']} | {r['steps']} | {err:+.1%} | {r['tol']:.0%} | "
                     f"{'yes' if abs(err) <= r['tol'] else 'no'} | {rel(r['stderr']) if r['stderr'] else '-'} | "
                     f"{rel(r['before'])} -> {rel(r['after'])} | {ratio:.2f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--plan", type=Path, help="a plan file made before (default: make one)")
    ap.add_argument("--budget", type=float, default=20.0, help="the plan's budget [min]")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        plan_file = args.plan or make_plan(work / "plan", args.budget)
        rows = []
        for seed in (int(s) for s in args.seeds.split(",")):
            t = time.perf_counter()
            rows += run_case(plan_file, seed, work)
            print(f"seed {seed}: {time.perf_counter() - t:.1f} s", file=sys.stderr)
    print(table(rows))
    bad = [r for r in rows if r["value"] is None or abs(r["value"] - r["true"]) > r["tol"] * r["true"]
           or not (0.5 <= (r["stderr"] or 0) / r["after"] <= 2.0)]
    print(f"\n{len(rows) - len(bad)} of {len(rows)} within tolerance and within a factor 2 of the predicted standard error")
    return 0


if __name__ == "__main__":
    sys.exit(main())
