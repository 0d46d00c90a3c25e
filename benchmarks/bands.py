"""What the prediction bands of a validation cost (issue 15, item 4).

Per bundled machine, the validation logs of its recipe are validated on a calibrated
profile (default: the stored calibration of benchmarks/baseline/), plots included, once
plainly and once with the bands (--draws parameter sets), each --repeat times in the same
run; it prints per log the CPU and wall seconds of both, their ratio, and what the bands
add to a whole `calibrate` of the machine (the sum over its validation logs, median of the
repeats). With --calibrate it also runs the whole `imm-ident calibrate` of each recipe
with --no-bands and with the bands, one after the other, and prints both walls.

    python benchmarks/bands.py                          # both machines, 100 draws, 3 repeats
    python benchmarks/bands.py --machines demo-servo-01 --draws 200
    python benchmarks/bands.py --calibrate              # also the whole calibrations (minutes)
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def timed(fn):
    c0, w0 = time.process_time(), time.perf_counter()
    out = fn()
    return out, time.process_time() - c0, time.perf_counter() - w0


def validation_costs(machine: str, profile_path: Path, draws: int, repeat: int, plots: Path) -> list[dict]:
    from imm_ident.logs import read_log
    from imm_ident.profile import read_profile
    from imm_ident.recipe import load_recipe
    from imm_ident.replay import validate_log

    recipe = load_recipe(ROOT / "recipes" / f"{machine}.yaml")
    profile = read_profile(profile_path)
    rows = []
    for path in recipe.validate_logs:
        log = read_log(path, channel_map=recipe.channel_map)
        validate_log(profile, log, bands=min(draws, 20))  # the kernels compiled or loaded, caches warm
        plain, banded = [], []
        for _ in range(repeat):
            _, c, w = timed(lambda: validate_log(profile, log, min_fit=recipe.min_fit_percent, plot_dir=plots / "plain"))
            plain.append((c, w))
            v, c, w = timed(lambda: validate_log(profile, log, min_fit=recipe.min_fit_percent, plot_dir=plots / "bands",
                                                 bands=draws))
            banded.append((c, w))
        b = v.bands
        rows.append({"machine": machine, "log": path.name, "plain_cpu": statistics.median(c for c, _ in plain),
                     "plain_wall": statistics.median(w for _, w in plain), "bands_cpu": statistics.median(c for c, _ in banded),
                     "bands_wall": statistics.median(w for _, w in banded), "failed": b.failed, "draws": b.draws,
                     "inside": {k: (ch.inside, ch.inside_with_noise) for k, ch in b.channels.items()}})
    return rows


def whole_calibrations(machine: str, draws: int) -> list[tuple[float, float]]:
    """(wall, CPU) [s] of a whole calibrate with --no-bands, then with the bands."""
    import resource

    out_times = []
    for extra in (["--no-bands"], ["--bands", str(draws)]):
        with tempfile.TemporaryDirectory() as out:
            c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
            t0 = time.perf_counter()
            r = subprocess.run([sys.executable, "-m", "imm_ident", "calibrate", str(ROOT / "recipes" / f"{machine}.yaml"),
                                "--out", out, *extra], check=False, capture_output=True, text=True)
            c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
            print(f"  calibrate {' '.join(extra)}: exit {r.returncode}; " + "; ".join(
                line.strip() for line in r.stderr.splitlines() if "band 95%" in line) or "no bands")
            out_times.append((time.perf_counter() - t0, c1.ru_utime - c0.ru_utime + c1.ru_stime - c0.ru_stime))
    return out_times


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--machines", default="demo-servo-01,demo-valve-01")
    ap.add_argument("--draws", type=int, default=100)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--calibrate", action="store_true", help="also the whole calibrations, without and with bands")
    args = ap.parse_args(argv)
    print(f"load average at start: {os.getloadavg()[0]:.1f} (2 cores, shared)")
    with tempfile.TemporaryDirectory() as tmp:
        for machine in args.machines.split(","):
            rows = validation_costs(machine, ROOT / "benchmarks" / "baseline" / f"{machine}.yaml", args.draws, args.repeat,
                                    Path(tmp))
            print(f"\n{machine}: validation of the recipe's logs on benchmarks/baseline/{machine}.yaml, plots included, "
                  f"median of {args.repeat}")
            print(f"  {'log':<28} {'plain CPU [s]':>13} {'bands CPU [s]':>13} {'ratio':>7} {'plain wall':>10} {'bands wall':>10} "
                  f"{'ratio':>7}  failed draws")
            for r in rows:
                print(f"  {r['log']:<28} {r['plain_cpu']:>13.3f} {r['bands_cpu']:>13.3f} {r['bands_cpu'] / r['plain_cpu']:>7.1f} "
                      f"{r['plain_wall']:>10.3f} {r['bands_wall']:>10.3f} {r['bands_wall'] / r['plain_wall']:>7.1f}  "
                      f"{r['failed']}/{r['draws']}")
                print("    inside the band (with noise): " + ", ".join(f"{k} {a:.0%} ({b:.0%})" for k, (a, b) in r["inside"].items()))
            added = sum(r["bands_wall"] - r["plain_wall"] for r in rows)
            added_cpu = sum(r["bands_cpu"] - r["plain_cpu"] for r in rows)
            print(f"  the bands add to a calibrate of {machine}: {added:.1f} s wall, {added_cpu:.1f} s CPU "
                  f"({args.draws} draws on {len(rows)} log(s))")
            if args.calibrate:
                (pw, pc), (bw, bc) = whole_calibrations(machine, args.draws)
                print(f"  whole calibrate: {pw:.1f} s wall ({pc:.1f} s CPU) with --no-bands, {bw:.1f} s wall ({bc:.1f} s CPU) "
                      f"with --bands {args.draws}: added {bw - pw:+.1f} s wall, {bc - pc:+.1f} s CPU (ratio {bw / pw:.2f}, {bc / pc:.2f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
