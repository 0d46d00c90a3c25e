"""`imm-ident refine` of the bundled servo machine over its fits' logs: wall and CPU time,
against one replay of every log measured in the same run, and what it does to the
truth checks and to r_no,x over the whole filling stroke.

    python benchmarks/refine.py [--profile out/demo-servo-01.yaml] [--recipe recipes/demo-servo-01.yaml]
                                [--logs LOG...] [--params molds.A.r_no_x,...]

`--profile` is the recipe's calibrated profile *before* any refinement (run
`imm-ident calibrate` on a copy of the recipe without its `refine:` key, or take the
profile of an earlier run). The baseline is one replay of each log through the same
profile (what one evaluation of the output error costs): the ratio says how many such
passes the refinement costs. Then the recipe's truth checks on the refined profile, and
the worst r_no,x knot error of each mold against its true curve at every fitted knot,
the fill start included. Goal (issue 15): under 60 s wall on this 2-core machine.
"""

from __future__ import annotations

import argparse
import resource
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def worst_knot(profile: dict, truth: dict, mold: str) -> tuple[float, float]:
    """The largest relative error [1] of a mold's r_no,x knots against the true curve, and its x [m]."""
    import numpy as np

    from imm_ident.models.curves import evaluate_curve

    c = profile["molds"][mold]["r_no_x"]
    x, y = np.asarray(c["x"], float), np.asarray(c["y"], float)
    yt = np.asarray(evaluate_curve(truth["molds"][mold]["r_no_x"], x), float)
    err = np.abs(y / yt - 1.0)
    i = int(np.argmax(err))
    return float(err[i]), float(x[i])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--profile", default=str(ROOT / "out" / "demo-servo-01.yaml"))
    ap.add_argument("--recipe", default=str(ROOT / "recipes" / "demo-servo-01.yaml"))
    ap.add_argument("--logs", nargs="*", help="the logs to refine over (default: the recipe's refine:, else its fits' logs)")
    ap.add_argument("--params", help="as refine --params (default: every fitted value the logs inform)")
    args = ap.parse_args()

    from imm_ident.calibration import check_truth
    from imm_ident.logs import read_log
    from imm_ident.profile import read_profile
    from imm_ident.recipe import load_recipe
    from imm_ident.refine import refine_logs, refined_profile
    from imm_ident.replay import replay_log

    recipe = load_recipe(args.recipe)
    paths = [Path(p) for p in args.logs] if args.logs else (
        recipe.refine or list(dict.fromkeys(p for ps in recipe.fits.values() for p in ps)))
    profile = read_profile(args.profile)
    truth = read_profile(recipe.truth)
    logs = [read_log(p, channel_map=recipe.channel_map) for p in paths]
    replay_log(profile, logs[0])  # the kernel loaded from numba's cache, outside the timings

    c0, t0 = time.process_time(), time.perf_counter()
    for lg in logs:
        replay_log(profile, lg)
    base_wall, base_cpu = time.perf_counter() - t0, time.process_time() - c0

    c0, t0 = time.process_time(), time.perf_counter()
    params = args.params.split(",") if args.params else None
    result = refine_logs(profile, logs, paths, params=params, profile_path=args.profile,
                         progress=lambda m: print(m, file=sys.stderr))
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    load = Path("/proc/loadavg").read_text().split()[0] if Path("/proc/loadavg").exists() else "?"

    print(f"logs {len(logs)}, parameters {len(result.refined)} (+ {sum(len(v) for v in result.initial_positions.values())} "
          f"initial positions), {len(result.left_out)} left out, {result.n_replays} replays; load {load}")
    print(f"{'what':<34} {'wall [s]':>9} {'CPU [s]':>9}")
    print(f"{'one replay of every log':<34} {base_wall:>9.2f} {base_cpu:>9.2f}")
    print(f"{'refine':<34} {wall:>9.2f} {cpu:>9.2f}   ratio {wall / base_wall:.0f}x wall, {cpu / base_cpu:.0f}x CPU")
    print(f"cost {result.cost_before:.6g} -> {result.cost_after:.6g} ({result.status}); peak RSS "
          f"{resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MiB")

    new = refined_profile(profile, result)
    before, after = check_truth(profile, truth, recipe.tolerances), check_truth(new, truth, recipe.tolerances)
    print(f"truth checks: {sum(t.passed for t in before)}/{len(before)} before, {sum(t.passed for t in after)}/{len(after)} after")
    for b, a in zip(before, after):
        if not a.passed or not b.passed:
            print(f"    {a.key}: {b.error_text} -> {a.error_text} (tolerance {a.tolerance})")
    for mold in sorted(truth.get("molds") or {}):
        if mold in (profile.get("molds") or {}):
            (eb, xb), (ea, xa) = worst_knot(profile, truth, mold), worst_knot(new, truth, mold)
            print(f"r_no_x of mold {mold}, worst knot over the whole stroke: {eb * 100:.1f} % at {xb * 1e3:.2f} mm -> "
                  f"{ea * 100:.1f} % at {xa * 1e3:.2f} mm")


if __name__ == "__main__":
    main()
