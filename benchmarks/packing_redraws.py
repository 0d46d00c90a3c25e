"""The packing parameters of (24) over other recordings of the bundled shots.

    python benchmarks/packing_redraws.py [--seeds 8] [--molds AB] [--noisy SENSOR,...] [--drop CHANNEL,...]

The four fitting injections of each mold (slow, fast and the two packing tests of
datasets/demo-servo-01) are simulated once and recorded again through the dataset's
sensor layer with other noise seeds; `fit filling` runs on each draw against the true
profile. Prints r_fz, t_fz1, t_fz2 against the truth and whether issue 8's tolerances
hold, and how many draws pass. With `--noisy` only the named sensors keep their noise
(the others are noise-free), to find which noise moves the estimates; `--drop` leaves
channels out of the logs (`melt_pressure`: the force-balance path).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

TOL = {"r_fz": 0.15, "t_fz1": 0.10, "t_fz2": 0.10}
LOGS = {
    "A": ["injection_A_slow.mcap", "injection_A_fast.mcap", "injection_A_pack_slow.mcap", "injection_A_pack_fast.mcap"],
    "B": ["injection_B_slow.mcap", "injection_B_fast.csv", "injection_B_pack_slow.mcap", "injection_B_pack_fast.mcap"],
}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=8, help="number of re-recordings per mold")
    ap.add_argument("--molds", default="AB")
    ap.add_argument("--noisy", help="comma-separated sensors that keep their noise (default: all)")
    ap.add_argument("--drop", default="", help="comma-separated channels left out of the logs")
    args = ap.parse_args()

    import imm_ident.datasets as ds
    from imm_ident.fitters.filling import FillingFitter
    from imm_ident.sim.sensors import measure

    prof = ds.load_profile(ds.SERVO)
    keep = None if args.noisy is None else set(args.noisy.split(","))
    for mold in args.molds:
        plans = [p for p in ds.PLANS if p.name in LOGS[mold]]
        clean = [ds.simulate(p, prof) for p in plans]
        truth = prof["molds"][mold]
        passed = 0
        for seed in range(1, args.seeds + 1):
            logs = []
            for plan, resp in zip(plans, clean):
                layer = ds.sensor_layer(plan)
                if keep is not None:
                    layer = dataclasses.replace(layer, sensors={k: v if k in keep else dataclasses.replace(v, noise=0.0) for k, v in layer.sensors.items()})
                if args.drop:
                    layer = dataclasses.replace(layer, drop=tuple(layer.drop) + tuple(args.drop.split(",")))
                log = measure(resp, layer, seed=plan.seed + 1000 * seed)
                log.metadata = plan.metadata
                logs.append(ds.export_ready(log, ds.units_of(plan)))
            res = FillingFitter(mold=mold).fit(logs, prof)
            err = {k: res.params[k].value / truth[k]["value"] - 1.0 for k in TOL}
            ok = all(abs(err[k]) < TOL[k] for k in TOL)
            passed += ok
            se = {k: (res.params[k].stderr or float("nan")) / truth[k]["value"] for k in TOL}
            cells = "  ".join(f"{k} {100 * err[k]:+6.1f} % (se {100 * se[k]:4.1f})" for k in TOL)
            fe = 1e6 * (res.params["fill_end"].value - truth["fill_end"]["value"])
            print(f"mold {mold} draw {seed}: {cells}  fill end {fe:+.1f} um  {'within' if ok else 'MISSES'}", flush=True)
        print(f"mold {mold}: {passed} of {args.seeds} draws within the tolerances")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
