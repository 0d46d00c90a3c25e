"""Speed of `imm-ident plan` (issue 16: a servo plan in under 60 s wall on the 2-core machine).

Runs, in one process with warm kernels: the servo plan of the packing case
(recipes/demo-servo-01.start.yaml, the four bundled injections without packing tests as
--have, 20 min budget) and the valve plan from recipes/demo-valve-01.start.yaml alone;
per plan the wall and CPU time of each phase (the --have fits and replays, the
candidates' sensitivities, the choice) and the number of simulations; and, as the
baseline of the same run, the CPU time of one replay of a 5 s servo injection
(datasets/demo-servo-01/injection_A_mid.mcap), so that the plan's cost reads as so many
replays whatever the machine's load.

    python benchmarks/plan.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SERVO = ROOT / "datasets" / "demo-servo-01"


def _replay_cpu(profile, log, n: int = 5) -> float:
    from imm_ident.replay import replay_log

    replay_log(profile, log)
    t = time.process_time()
    for _ in range(n):
        replay_log(profile, log)
    return (time.process_time() - t) / n


def main() -> int:
    from imm_ident.logs import read_log, read_logs
    from imm_ident.plan import make_plan
    from imm_ident.profile import read_profile
    from imm_ident.sim import warm_kernels

    warm_kernels()
    truth = read_profile(SERVO / "truth.yaml")
    base = _replay_cpu(truth, read_log(SERVO / "injection_A_mid.mcap"))
    print(f"baseline: one replay of a 5 s servo injection, {base * 1e3:.1f} ms CPU")
    cases = (
        ("servo, packing case", ROOT / "recipes" / "demo-servo-01.start.yaml",
         [SERVO / f for f in ("injection_A_slow.mcap", "injection_A_fast.mcap", "injection_B_slow.mcap", "injection_B_fast.csv")]),
        ("valve, start profile alone", ROOT / "recipes" / "demo-valve-01.start.yaml", []),
    )
    for name, prof, have in cases:
        logs = read_logs(have)
        w, c = time.perf_counter(), time.process_time()
        plan = make_plan(read_profile(prof), have=logs, budget_s=1200.0)
        wall, cpu = time.perf_counter() - w, time.process_time() - c
        phases = ", ".join(f"{k} {v:.1f} s" for k, v in plan.seconds.items())
        print(f"{name}: {wall:.1f} s wall, {cpu:.1f} s CPU ({cpu / base:.0f} replays' worth); {plan.candidates} candidates, "
              f"{len(plan.parameters)} parameters, {len(plan.experiments)} experiments chosen; wall by phase: {phases}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
