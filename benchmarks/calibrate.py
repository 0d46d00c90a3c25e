"""Whole calibration of each bundled machine: wall time and peak memory.

    python benchmarks/calibrate.py [recipes/demo-servo-01.yaml ...] [--repeat N]

Each calibration runs as its own process (as a user runs it), plots and report included.
The baseline, measured in the same run, is reading the same recipe's logs with
`imm-ident inspect`, so the ratio says what fitting and validating costs beyond I/O.
Goal (issue 9): under 30 s per machine on this machine.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run(cmd: list[str]) -> tuple[float, float, int]:
    """Wall time [s], peak RSS of the child [MiB], exit code."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    err = proc.stderr.read().decode() if proc.stderr else ""
    if proc.returncode not in (0, 1):
        print(err[-2000:], file=sys.stderr)
    return wall, usage.ru_maxrss / 1024.0, proc.returncode


def recipe_logs(path: Path) -> list[str]:
    sys.path.insert(0, str(ROOT))
    from imm_ident.recipe import load_recipe

    r = load_recipe(path)
    logs = {str(p) for paths in r.fits.values() for p in paths} | {str(p) for p in r.validate_logs}
    return sorted(logs)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("recipes", nargs="*", default=[str(ROOT / "recipes/demo-servo-01.yaml"), str(ROOT / "recipes/demo-valve-01.yaml")])
    ap.add_argument("--repeat", type=int, default=1)
    args = ap.parse_args()
    exe = [sys.executable, "-m", "imm_ident"]
    print(f"{'recipe':<28} {'calibrate [s]':>14} {'peak [MiB]':>11} {'exit':>5} {'inspect [s]':>12} {'ratio':>7}")
    for r in args.recipes:
        logs = recipe_logs(Path(r))
        for _ in range(args.repeat):
            with tempfile.TemporaryDirectory() as out:
                base, _, _ = run([*exe, "inspect", *logs])
                wall, rss, code = run([*exe, "calibrate", r, "--out", out])
            print(f"{Path(r).name:<28} {wall:>14.2f} {rss:>11.0f} {code:>5} {base:>12.2f} {wall / base:>7.1f}")


if __name__ == "__main__":
    main()
