"""The packing parameters of (24) over other recordings of the bundled shots.

    python benchmarks/packing_redraws.py [--seeds 8] [--molds AB] [--noisy SENSOR,...] [--drop CHANNEL,...]
                                         [--pack-noise MODE]

The four fitting injections of each mold (slow, fast and the two packing tests of
datasets/demo-servo-01) are simulated once and recorded again through the dataset's
sensor layer with other noise seeds; `fit filling` runs on each draw against the true
profile. Prints r_fz, t_fz1, t_fz2 against the truth and whether issue 8's tolerances
hold, and how many draws pass. With `--noisy` only the named sensors keep their noise
(the others are noise-free), to find which noise moves the estimates; `--drop` leaves
channels out of the logs (`melt_pressure`: the force-balance path).

`--pack-noise` replaces the noise of the packing fit's pressure alone (everything
before it sees the recorded logs): each draw is recorded a second time without any
sensor noise, and the packing fit gets that noise-free pressure plus `none`, `white`
(Gaussian noise of the recorded noise's level), `flipped` (the recorded noise with its
sign turned), `slow` or `fast` (its 25-sample moving average, 25 ms at 1 kHz, or the
rest). The recorded "noise" is the recorded packing pressure minus the noise-free one,
so it also holds what differs between them systematically.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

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
    ap.add_argument("--pack-noise", choices=("recorded", *PACK_NOISE), default="recorded", help="noise of the packing fit's pressure")
    args = ap.parse_args()

    import datagen.bundled as ds
    import imm_ident.fitters.filling.fitter as filling  # where the fitter looks packing_pressure up
    from imm_ident.fitters.filling import FillingFitter

    prof = ds.load_profile(ds.SERVO)
    keep = None if args.noisy is None else set(args.noisy.split(","))
    for mold in args.molds:
        plans = [p for p in ds.PLANS if p.name in LOGS[mold]]
        clean = [ds.simulate(p, prof) for p in plans]
        truth = prof["molds"][mold]
        passed = 0
        def layer_of(plan, noisy):
            """The plan's sensors, with the noise of those `--noisy` does not name (or of all) off."""
            layer = ds.sensor_layer(plan)
            if keep is not None or not noisy:
                layer = dataclasses.replace(layer, sensors={k: v if noisy and k in keep else dataclasses.replace(v, noise=0.0) for k, v in layer.sensors.items()})
            if args.drop:
                layer = dataclasses.replace(layer, drop=tuple(layer.drop) + tuple(args.drop.split(",")))
            return layer

        for seed in range(1, args.seeds + 1):

            def record(noisy):
                return [ds.record_log(plan, resp, layer=layer_of(plan, noisy), seed=plan.seed + 1000 * seed) for plan, resp in zip(plans, clean)]

            logs = record(True)
            if args.pack_noise == "recorded":
                res = FillingFitter(mold=mold).fit(logs, prof)
            else:
                res = fit_with_packing_noise(filling, FillingFitter(mold=mold), record(False), logs, prof, args.pack_noise, seed)
            err = {k: res.params[k].value / truth[k]["value"] - 1.0 for k in TOL}
            ok = all(abs(err[k]) < TOL[k] for k in TOL)
            passed += ok
            se = {k: (res.params[k].stderr or float("nan")) / truth[k]["value"] for k in TOL}
            cells = "  ".join(f"{k} {100 * err[k]:+6.1f} % (se {100 * se[k]:4.1f})" for k in TOL)
            fe = 1e6 * (res.params["fill_end"].value - truth["fill_end"]["value"])
            print(f"mold {mold} draw {seed}: {cells}  fill end {fe:+.1f} um  {'within' if ok else 'MISSES'}", flush=True)
        print(f"mold {mold}: {passed} of {args.seeds} draws within the tolerances")
    return 0


PACK_NOISE = ("none", "white", "flipped", "slow", "fast")


def fit_with_packing_noise(filling, fitter, quiet_logs, logs, prof, mode, seed):
    """`fitter` on `logs` with the packing fit's pressure replaced by the one of
    `quiet_logs` (the same draw without sensor noise) plus the noise `mode` says."""
    original = filling.packing_pressure
    quiet = []

    def capture(log, pr, c_fb, **kw):
        warning = original(log, pr, c_fb, **kw)
        quiet.append((pr.sig.t, pr.p_pack))
        return warning

    def replace(log, pr, c_fb, **kw):
        warning = original(log, pr, c_fb, **kw)
        t, p = quiet[len(done)]
        done.append(log.name)
        p_quiet = np.interp(pr.sig.t, t, p)
        noise = pr.p_pack - p_quiet
        if mode == "none":
            noise = 0.0 * noise
        elif mode == "white":
            noise = np.random.default_rng(1000 * seed + len(done)).normal(0.0, pr.sigma_pack, noise.size)
        elif mode == "flipped":
            noise = -noise
        elif mode in ("slow", "fast"):
            slow = np.convolve(noise, np.ones(25) / 25, "same")
            noise = slow if mode == "slow" else noise - slow
        pr.p_pack = p_quiet + noise
        return warning

    done: list[str] = []
    try:
        filling.packing_pressure = capture
        fitter.fit(quiet_logs, prof)
        filling.packing_pressure = replace
        return fitter.fit(logs, prof)
    finally:
        filling.packing_pressure = original


if __name__ == "__main__":
    raise SystemExit(main())
