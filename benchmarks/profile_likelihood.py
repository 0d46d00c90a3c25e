"""The identifiability account's profile likelihood: 6 parameters on the bundled servo logs (issue 15).

    python benchmarks/profile_likelihood.py [--workers 2] [--serial]

Fits mold A and mold B of datasets/demo-servo-01 from their slow and fast injections
without the packing tests (the upstream values from truth.yaml), so that the account
profiles r_fz, t_fz1 and t_fz2 of (24) of each mold: six parameters, each profile a
chain of packing fits with the parameter held, warm-started. Prints, per mold, the wall
and CPU time of the account (`identifiability.account`) with `--workers` worker processes
(one parameter each), the profile fits it ran and each parameter's status and interval;
with `--serial` the same account in this process alone, the baseline of the ratio.
Goal: the six under 3 min wall on the 2-core machine.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

DATA = ROOT / "datasets" / "demo-servo-01"
SHOTS = {"A": ["injection_A_slow.mcap", "injection_A_fast.mcap"], "B": ["injection_B_slow.mcap", "injection_B_fast.csv"]}


def _account(results, profile, workers):
    from imm_ident.identifiability import account

    c0, w0 = time.process_time(), time.perf_counter()
    children0 = os.times().children_user + os.times().children_system
    out = [account(r, profile, workers=workers) for r in results]
    wall = time.perf_counter() - w0
    cpu = time.process_time() - c0 + os.times().children_user + os.times().children_system - children0
    return out, wall, cpu


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--serial", action="store_true", help="also run the account in one process, the baseline")
    args = ap.parse_args()

    from imm_ident.fitters.filling import FillingFitter
    from imm_ident.logs import read_log
    from imm_ident.profile import read_profile

    truth = read_profile(DATA / "truth.yaml")
    results = []
    for mold, names in SHOTS.items():
        t0 = time.perf_counter()
        results.append(FillingFitter().fit([read_log(DATA / n) for n in names], truth))
        print(f"fit filling {mold} (no packing tests): {time.perf_counter() - t0:.1f} s wall", file=sys.stderr)

    runs = [("workers", args.workers)] + ([("serial", 1)] if args.serial else [])
    print(f"{'run':<10} {'params':>6} {'wall [s]':>9} {'CPU [s]':>8}  goal < 180 s wall")
    walls = {}
    for label, n in runs:
        out, wall, cpu = _account(results, truth, n)
        walls[label] = wall
        k = sum(a.interval_method == "profile likelihood" for r in out for a in r.identifiability.values())
        print(f"{label + f' ({n})':<10} {k:>6} {wall:>9.1f} {cpu:>8.1f}  {'met' if wall < 180 else 'NOT met'}")
    for r in out:
        for name, a in r.identifiability.items():
            if a.interval is not None:
                print(f"  molds.{r.section[1]}.{name:<10} {a.status:<12} [{a.interval[0]:.4g}, {a.interval[1]:.4g}] "
                      f"({a.interval_method}{', bound: ' + ', '.join(a.bound_hits) if a.bound_hits else ''})")
    if "serial" in walls:
        print(f"serial / {args.workers} workers: {walls['serial'] / walls['workers']:.2f}x")


if __name__ == "__main__":
    main()
