"""How often the relief valve's delay lies inside its 2-sigma band, over machines and logs.

Draws valve machines from examples/demo-valve-01.yaml with another relief valve (natural
frequency log-uniform over --wn, damping ratio 0.05-0.5, delay uniform over 0..--delay-max,
rounded to the simulator's 0.1 ms step, which rounds a delay up to a whole step) and line
volume (uniform over --line-volume; the flow valve at 10 V, so that a fast relief valve
still rises freely), simulates `relief_valve_steps` at each rate, records it through the
bundled datasets' sensor layer at that rate (clock jitter 2 % of a period) with each
seed, fits `relief-valve` with the true profile, and prints per rate how many delays lie
within two standard errors of the truth, the errors and the band widths.

    python benchmarks/relief_delay.py                                   # section 8's relief valves
    python benchmarks/relief_delay.py --wn 40,314 --delay-max 0.03 --line-volume 1e-4,6e-4 \
        --rates 250,1000 --seeds 3,4 --machines 8 --machine-seed 21      # slower ones, as the bundled
    python benchmarks/relief_delay.py --jsonl runs.jsonl                # also every run, one JSON line each
"""

from __future__ import annotations

import argparse
import copy
import json
import math
import sys
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def draw_machine(base: dict, rng: np.random.Generator, wn: tuple[float, float], delay_max: float,
                 line_volume: tuple[float, float]) -> dict:
    p = copy.deepcopy(base)
    rv = p["relief_valve"]
    rv["natural_frequency"]["value"] = float(np.exp(rng.uniform(np.log(wn[0]), np.log(wn[1]))))
    rv["damping_ratio"]["value"] = float(rng.uniform(0.05, 0.5))
    rv["delay"]["value"] = round(float(rng.uniform(0.0, delay_max)), 4)
    p["constants"]["line_volume"]["value"] = float(rng.uniform(*line_volume))
    return p


def recorded_steps(profile: dict, rate: float, seed: int):
    from imm_ident.sim.presets import VALVE_SENSORS
    from imm_ident.sim import valve
    from imm_ident.sim.sensors import measure

    resp = valve.run_experiment(profile, "relief_valve_steps", options={"flow_voltage": 10.0, "sample_rate": rate})
    log = valve.response_to_log(resp, {"experiment": "relief_valve_steps", "machine": "drawn"})
    return measure(log, replace(VALVE_SENSORS, rate=rate, jitter=0.02 / rate), seed=seed)


def summary(runs: list[dict]) -> list[str]:
    lines = ["rate [Hz]  fitted  in 2-sigma band  |error| median / max [ms]  2-sigma band median [ms]"]
    for rate in sorted({r["rate"] for r in runs}):
        rs = [r for r in runs if r["rate"] == rate and r["delay"] is not None]
        n_all = sum(1 for r in runs if r["rate"] == rate)
        if not rs:
            lines.append(f"{rate:9.0f}  0/{n_all}")
            continue
        err = sorted(abs(r["delay"] - r["true_delay"]) for r in rs)
        band = sorted(2 * r["stderr"] for r in rs if r["stderr"] is not None)
        inside = sum(1 for r in rs if r["stderr"] is not None and abs(r["delay"] - r["true_delay"]) <= 2 * r["stderr"])
        lines.append(f"{rate:9.0f}  {len(rs)}/{n_all}  {inside}/{len(rs)}  {1e3 * err[len(err) // 2]:.2f} / {1e3 * err[-1]:.2f}  "
                     f"{1e3 * band[len(band) // 2]:.2f}")
    return lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--machines", type=int, default=10)
    ap.add_argument("--machine-seed", type=int, default=11)
    ap.add_argument("--seeds", default="1,2", help="sensor-layer seeds, comma separated")
    ap.add_argument("--rates", default="250,500,1000,2000", help="log rates [Hz], comma separated")
    ap.add_argument("--wn", default="314,3142", help="natural frequency range [rad/s] (machine-ranges.md 8: 50-500 Hz)")
    ap.add_argument("--delay-max", type=float, default=0.005, help="largest delay [s] (machine-ranges.md 8: 0-5 ms)")
    ap.add_argument("--line-volume", default="5e-5,2e-4", help="line volume range [m^3]")
    ap.add_argument("--jsonl", type=Path, help="write every run here, one JSON line each")
    a = ap.parse_args(argv)

    from imm_ident.errors import ImmIdentError
    from imm_ident.fitters.relief_valve import ReliefValveFitter
    from imm_ident.profile import read_profile

    base = read_profile(ROOT / "examples" / "demo-valve-01.yaml")
    rng = np.random.default_rng(a.machine_seed)
    wn = tuple(float(x) for x in a.wn.split(","))
    vl = tuple(float(x) for x in a.line_volume.split(","))
    runs = []
    out = a.jsonl.open("w") if a.jsonl else None
    for i in range(a.machines):
        prof = draw_machine(base, rng, wn, a.delay_max, vl)
        rv = prof["relief_valve"]
        for rate in (float(x) for x in a.rates.split(",")):
            for seed in (int(x) for x in a.seeds.split(",")):
                run = {"machine": i, "rate": rate, "seed": seed, "natural_frequency": rv["natural_frequency"]["value"],
                       "damping_ratio": rv["damping_ratio"]["value"], "true_delay": rv["delay"]["value"],
                       "delay": None, "stderr": None, "error": None}
                try:
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        res = ReliefValveFitter().fit([recorded_steps(prof, rate, seed)], prof)
                    d = res.params["delay"]
                    run.update(delay=d.value, stderr=d.stderr, fitted_natural_frequency=res.params["natural_frequency"].value,
                               fitted_damping_ratio=res.params["damping_ratio"].value)
                except ImmIdentError as exc:  # e.g. no step rises freely: bad input, said so
                    run["error"] = str(exc)
                runs.append(run)
                if out:
                    out.write(json.dumps(run) + "\n")
                    out.flush()
                print(f"machine {i} {rate:.0f} Hz seed {seed}: " + (
                    f"delay {1e3 * run['delay']:.3f} +/- {1e3 * run['stderr']:.3f} ms (true {1e3 * run['true_delay']:.1f})"
                    if run["delay"] is not None and run["stderr"] is not None else f"{run['error'] or 'no error bar'}"),
                    file=sys.stderr)
    print("\n".join(summary(runs)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
