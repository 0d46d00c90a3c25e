"""Does the true profile pass validation on its own machine's held-out logs? (issue 19)

    python benchmarks/replay_truth.py --seed 1 --jobs 2 [--drive servo_pump] [--members zoo-1-000,issue19-valve]
    python benchmarks/replay_truth.py --seed 1 --jobs 2 --thresholds noise

Each zoo member's truth.yaml is replayed (`imm_ident.replay.validate_log`) against the
logs its recipe holds out for validation, with the recipe's thresholds. The truth is the
machine the logs were made with, so a log that fails here is a replay that is wrong
(its initial state, a zero error, a rate), not a fit. Prints one line per failed log and
the share of logs and of members that pass, per drive. Reads the zoo from
`.zoo-cache/seed-S/machines` (generate it with benchmarks/zoo.py first).

`--thresholds noise`: instead of the thresholds in the member's recipe.yaml, those the
zoo writes now (`datagen.zoo.min_fit`: the bundled ones, capped below what each log's
sensor noise leaves a perfect model), for members generated before it did.
"""

from __future__ import annotations

import argparse
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def replay_member(folder: str, noise_seed: int | None = None) -> dict:
    """Validate truth.yaml of one member on its recipe's validation logs."""
    from imm_ident.calibration import load_recipe
    from imm_ident.errors import ImmIdentError
    from imm_ident.logs import read_log
    from imm_ident.profile import read_profile
    from imm_ident.replay import validate_log

    folder = Path(folder)
    recipe = load_recipe(folder / "recipe.yaml")
    truth = read_profile(folder / "truth.yaml")
    out = {"machine": folder.name, "drive": truth["machine"]["drive"], "logs": []}
    thresholds = recipe.min_fit_percent
    if noise_seed is not None:
        thresholds = noise_thresholds(folder, recipe, noise_seed)
    for p in recipe.validate_logs:
        t0 = time.process_time()
        try:
            v = validate_log(truth, read_log(p, channel_map=recipe.channel_map), min_fit=thresholds)
            passed, error = v.passed, getattr(v, "error", None)
            channels = {c.channel: round(c.overall.fit_percent, 1) for c in v.channels}
        except ImmIdentError as exc:
            passed, error, channels = False, str(exc), {}
        except Exception as exc:  # a crash is what this benchmark looks for too
            passed, error, channels = False, f"crash: {type(exc).__name__}: {exc}", {}
        out["logs"].append({"log": p.name, "passed": passed, "error": error, "channels": channels,
                            "cpu": round(time.process_time() - t0, 2)})
    return out


def noise_thresholds(folder: Path, recipe, seed: int) -> dict[str, float]:
    """The thresholds `datagen.zoo.write_member` writes for this member now (its draw
    again, its held-out logs as written)."""
    import json

    from datagen import zoo
    from imm_ident.logs import read_log

    card = json.loads((folder / "card.json").read_text())
    tail = folder.name.rsplit("-", 1)[-1]
    m = zoo.member(seed, int(tail) if tail.isdigit() else folder.name, card.get("attempt", 0))
    held = [(s, read_log(folder / s.plan.name, channel_map=recipe.channel_map)) for s in m.logs if s.plan.validation]
    return zoo.min_fit(m, held)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cache", type=Path, default=None, help="zoo cache (default .zoo-cache/seed-S)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--drive", choices=("servo_pump", "valve"))
    ap.add_argument("--members", default="", help="comma-separated member names (default: all)")
    ap.add_argument("--thresholds", choices=("recipe", "noise"), default="recipe",
                    help="the recipe's thresholds, or those the zoo writes now (see above)")
    a = ap.parse_args(argv)
    machines = (a.cache or ROOT / ".zoo-cache" / f"seed-{a.seed}") / "machines"
    folders = sorted(p for p in machines.iterdir() if (p / "truth.yaml").exists())
    if a.members:
        want = set(a.members.split(","))
        folders = [p for p in folders if p.name in want]
    if a.drive:
        import json

        folders = [p for p in folders if json.loads((p / "card.json").read_text())["drive"] == a.drive]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=a.jobs) as ex:
        results = list(ex.map(replay_member, [str(p) for p in folders], [a.seed if a.thresholds == "noise" else None] * len(folders)))
    for r in results:
        for v in r["logs"]:
            if not v["passed"]:
                print(f"FAIL {r['machine']} {v['log']}: {v['error'] or v['channels']}")
    for drive in ("servo_pump", "valve"):
        rs = [r for r in results if r["drive"] == drive]
        if not rs:
            continue
        logs = [v for r in rs for v in r["logs"]]
        ok_logs = sum(v["passed"] for v in logs)
        ok_members = sum(all(v["passed"] for v in r["logs"]) for r in rs)
        print(f"{drive}: truth passes on {ok_members}/{len(rs)} members, {ok_logs}/{len(logs)} validation logs")
    print(f"{len(results)} members in {time.perf_counter() - t0:.0f} s wall")
    return 0


if __name__ == "__main__":
    sys.exit(main())
