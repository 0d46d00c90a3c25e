"""Each fitter on the bundled logs: CPU and wall time of `fit()` (fitters.md: under 2 s).

    python benchmarks/fitters.py [--repeat N]

The logs of each fit are those of the bundled recipes; the profile a fitter starts from
is the machine's truth.yaml (so the earlier fits it relies on are there). The baseline,
measured in the same run, is reading those logs; imports (lmfit, scipy) are paid once
before timing, as they are in a calibration.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    import lmfit  # noqa: F401  paid once, not per fit

    from imm_ident.fitters.base import get_fitter
    from imm_ident.logs import read_log
    from imm_ident.profile import read_profile
    from imm_ident.recipe import fitter_of, load_recipe

    print(f"{'machine':<15} {'fit':<13} {'logs':>4} {'read [s]':>9} {'fit cpu [s]':>12} {'fit wall [s]':>13} {'fit/read':>9} {'< 2 s':>6}")
    for name in ("demo-valve-01", "demo-servo-01"):
        recipe = load_recipe(ROOT / "recipes" / f"{name}.yaml")
        truth = read_profile(recipe.truth)
        for key in recipe.fit_order():
            paths = recipe.fits[key]
            t0 = time.perf_counter()
            logs = [read_log(p) for p in paths]
            t_read = time.perf_counter() - t0
            fitter = get_fitter(fitter_of(key), truth["machine"]["drive"], **recipe.options.get(key, {}))
            fitter.fit(logs, truth)  # warm caches (numba, first-call costs)
            cpu, wall = [], []
            for _ in range(args.repeat):
                c0, w0 = time.process_time(), time.perf_counter()
                fitter.fit(logs, truth)
                cpu.append(time.process_time() - c0)
                wall.append(time.perf_counter() - w0)
            c, w = min(cpu), min(wall)
            print(f"{name:<15} {key:<13} {len(logs):>4} {t_read:>9.2f} {c:>12.2f} {w:>13.2f} {w / t_read:>9.1f} {'yes' if c < 2 else 'NO':>6}")


if __name__ == "__main__":
    main()
