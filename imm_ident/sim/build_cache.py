"""Rebuild the compiled simulator kernels shipped in `imm_ident/sim/kernel_cache/`.

    python -m imm_ident.sim.build_cache

Run after a change to `servo_kernel.py` or `_valve_kernel.py` (the tests say so) and
commit the result. It empties the directory and, in a fresh interpreter, runs one
controller run and one replay of each machine, which compiles every kernel function
with the one signature the simulators use; see `imm_ident.sim._jit`.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time

RUNS = """
from pathlib import Path
import imm_ident.sim._jit  # before numba: the generic CPU target
from imm_ident.profile import read_profile
from imm_ident.sim import servo, valve
from imm_ident.sim.servo import ReplayInputs, response_to_log
root = Path({root!r})
sp = read_profile(root / "examples" / "demo-servo-01.yaml")
resp = servo.run_experiment(sp, "injection", mold="A", polymer="PP")
log = response_to_log(resp)
m = servo.ServoMachine.from_profile(sp, polymer="PP", mold="A")
servo.simulate(m, experiment="injection", inputs=ReplayInputs.from_log(log))
vp = read_profile(root / "examples" / "demo-valve-01.yaml")
for kind in ("flow_valve_sweep", "relief_valve_steps", "injection"):
    valve.run_experiment(vp, kind)
"""


def main() -> int:
    from imm_ident.sim._jit import CACHE_DIR

    root = CACHE_DIR.parents[2]
    CACHE_DIR.mkdir(exist_ok=True)
    for f in CACHE_DIR.iterdir():
        if f.suffix in (".nbi", ".nbc"):
            f.unlink()
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "NUMBA_CPU_NAME", "NUMBA_CPU_FEATURES", "NUMBA_DISABLE_JIT")}
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", RUNS.format(root=str(root))], check=True, env=env)
    files = sorted(CACHE_DIR.glob("*.nb*"))
    size = sum(f.stat().st_size for f in files)
    print(f"{CACHE_DIR}: {len(files)} files, {size / 1024:.0f} kB, built in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
