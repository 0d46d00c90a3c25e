"""The zoo of reference machines: `python -m datagen.zoo --seed S --count N --out DIR`.

Member k of seed S (`zoo-S-kkk`) is a servo-pump machine for even k and a valve machine
for odd k, drawn by `datagen.machines` from `numpy.random.SeedSequence(S, spawn_key=(k,))`,
so a seed gives the same machines, logs and bytes on every run. Named members
(`NAMED`) are fixed cases written down in issues. Each member is a folder:

    truth.yaml         the true profile the logs were simulated with
    start.yaml         what a user knows: construction data and given values
    recipe.yaml        `imm-ident calibrate` it: the fits, the tolerances of the
                       bundled recipes, the validation logs
    *.mcap, *.csv      the logs, in the units the machine's controller exports
    card.json          the drawn quantities, each log's rate, zero errors and seed
    README.md          what the machine and its logs are

    python -m datagen.zoo --seed 1 --count 50 --out zoo/ --jobs 2
    python -m datagen.zoo --seed 1 --machine 7 --out zoo/        # member 7 only
    python -m datagen.zoo --machine issue19-servo --out zoo/     # a named member
    python -m datagen.zoo --docs docs/zoo.md                     # the ranges table into the docs
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
import zlib
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable

import numpy as np

from datagen import experiments as ex
from datagen.machines import BAR, MM, Design, draw_servo, draw_valve
from datagen import bundled as ds
from imm_ident.errors import ImmIdentError

ROOT = Path(__file__).resolve().parent.parent
BUNDLED_RECIPES = {"servo_pump": ROOT / "recipes" / "demo-servo-01.yaml", "valve": ROOT / "recipes" / "demo-valve-01.yaml"}
#: one test day per member after the bundled datasets' (log start times, never the wall clock)
DAY_NS = 86_400_000_000_000
ATTEMPTS = 5


@dataclass
class Member:
    """A zoo machine ready to be written: its design, its logs' plans and sensors."""

    name: str
    design: Design
    logs: list[ex.LogSpec]
    transducers: ex.Transducers
    seed: int
    attempt: int = 0

    @property
    def drive(self) -> str:
        return self.design.drive


def machine_rng(seed: int, key: int, attempt: int = 0) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence(entropy=seed, spawn_key=(key, attempt)))


def file_name(rng, plan: ds.LogPlan, vendor_ok: bool) -> ds.LogPlan:
    """The plan with its file name: MCAP mostly, CSV in either dialect, now and then a
    controller's trace export with its own column names (servo injections)."""
    r = rng.random()
    if vendor_ok and r < 0.1:
        return replace(plan, name=plan.name + ".csv", vendor=True)
    if r < 0.65:
        return replace(plan, name=plan.name + ".mcap")
    if r < 0.85:
        return replace(plan, name=plan.name + ".csv")
    return replace(plan, name=plan.name + ".csv", csv={"sep": ";", "decimal": ","})


def assemble(design: Design, rng, seed: int, plans: list[ds.LogPlan], transducers: ex.Transducers, *,
             rates: dict[str, float] | None = None, drifts: dict[str, dict[str, float]] | None = None,
             formats: dict[str, str] | None = None) -> list[ex.LogSpec]:
    """Each plan with its file name, sensor layer, seed and start time. `rates`, `drifts`
    and `formats` (by plan name before the extension) fix what is otherwise drawn."""
    rates, drifts, formats = rates or {}, drifts or {}, formats or {}
    specs = []
    day = zlib.crc32(design.name.encode()) % 3650
    for i, plan in enumerate(plans):
        stem = plan.name
        if stem in formats:
            plan = replace(plan, name=stem + formats[stem])
        else:
            plan = file_name(rng, plan, vendor_ok=design.drive == "servo_pump" and plan.experiment == "injection")
        drop = ("screw_velocity",) if rng.random() < 0.25 else ()
        layer, offsets = ex.log_layer(transducers, rng, rate=rates.get(stem), drop=drop, drift=drifts.get(stem))
        log_seed = int(np.random.SeedSequence(entropy=seed, spawn_key=(zlib.crc32(f"{design.name}/{stem}".encode()),)).generate_state(1)[0])
        specs.append(ex.LogSpec(plan, layer, log_seed, ds.T0_NS + DAY_NS * (1 + day) + ds.T_STEP_NS * i, offsets))
    return specs


def random_member(seed: int, k: int, attempt: int = 0) -> Member:
    """Member k of the zoo of `seed`: servo for even k, valve for odd k."""
    rng = machine_rng(seed, k, attempt)
    name = f"zoo-{seed}-{k:03d}"
    if k % 2 == 0:
        design = draw_servo(rng, name)
        plans = ex.servo_plans(design, rng)
        tr = ex.servo_transducers(design, rng)
    else:
        design = draw_valve(rng, name)
        plans = ex.valve_plans(design, rng)
        tr = ex.valve_transducers(design, rng)
    return Member(name, design, assemble(design, rng, seed, plans, tr), tr, seed, attempt)


def issue19_servo(seed: int, attempt: int = 0) -> Member:
    """The larger servo machine of issue 19: 50 mm screw, two 9e-3 m^2 cylinders, 600 kg,
    63 cm^3/rev, Coulomb friction 2600 N, eta_voln 0.87, supply-line beta1 4; three dry
    runs at 250, 500 and 1000 Hz, each after a 0.15 s standstill, the second with a +1 bar
    zero error on its cylinder-pressure transducer; the zoo's own controller, speeds and
    phases."""
    name = "issue19-servo"
    rng = machine_rng(seed, zlib.crc32(name.encode()), attempt)
    design = draw_servo(rng, name, screw_diameter=0.050, cylinder_area=9.0e-3, moving_mass=600.0, pump_displacement=63.0e-6,
                        d_c=2600.0, eta_voln=0.87, supply_beta1=4.0, n_molds=1)
    design.note = ("Issue 19's case. Outside the ranges file where the issue fixes it: the moving mass (600 kg; "
                   "section 4 gives 2-4 screw masses, 24-48 kg for 50 mm) and eta_voln (0.87; section 6: 0.90-0.98).")
    plans = ex.servo_plans(design, rng, n_dry=3, dry_rest=0.15)
    tr = ex.servo_transducers(design, rng)
    tr.sensors["cylinder_pressure"] = replace(tr.sensors["cylinder_pressure"], offset=0.0)
    tr.zero["cylinder_pressure"] = 0.0
    dry = [p.name for p in plans if p.experiment == "dry_run" and not p.validation]
    rates = dict(zip(dry, (250.0, 500.0, 1000.0)))
    drifts = {n: {} for n in dry}
    drifts[dry[1]] = {"cylinder_pressure": 1.0 * BAR}
    formats = {n: ".mcap" for n in dry}
    return Member(name, design, assemble(design, rng, seed, plans, tr, rates=rates, drifts=drifts, formats=formats), tr, seed, attempt)


def issue19_valve(seed: int, attempt: int = 0) -> Member:
    """Issue 19's valve machine: its flow-valve sweeps step in 0.5 V levels, so that they
    only bracket the dead zone (1.8 V) between the 1.5 V level (no flow) and the 2.0 V
    level (flow)."""
    name = "issue19-valve"
    rng = machine_rng(seed, zlib.crc32(name.encode()), attempt)
    design = draw_valve(rng, name, dead_zone_voltage=1.8)
    design.note = "Issue 19's case: flow-valve sweeps in 0.5 V levels that bracket the dead zone between 1.5 and 2.0 V."
    plans = ex.valve_plans(design, rng, grid_step=0.5, corners=False)
    tr = ex.valve_transducers(design, rng)
    return Member(name, design, assemble(design, rng, seed, plans, tr), tr, seed, attempt)


NAMED: dict[str, Callable[..., Member]] = {"issue19-servo": issue19_servo, "issue19-valve": issue19_valve}
NAMED_DRIVES = {"issue19-servo": "servo_pump", "issue19-valve": "valve"}


def drive_of(key: int | str) -> str:
    """The drive of a member, without drawing it (servo for even k, valve for odd k)."""
    return NAMED_DRIVES[key] if isinstance(key, str) else ("servo_pump" if key % 2 == 0 else "valve")


def member(seed: int, key: int | str, attempt: int = 0) -> Member:
    """A member by index or by name."""
    if isinstance(key, str) and not key.isdigit():
        if key not in NAMED:
            raise SystemExit(f"no zoo member named '{key}' (named: {', '.join(NAMED)})")
        return NAMED[key](seed, attempt)
    return random_member(seed, int(key), attempt)


# ---------------------------------------------------------------------------------------
# writing a member's folder
# ---------------------------------------------------------------------------------------


def start_profile(design: Design) -> dict:
    """What a user knows before calibrating: construction data, the oil's data sheet, the
    polymer data that are given rather than fitted (as recipes/demo-*.start.yaml)."""
    p = design.profile
    start = {"schema": p["schema"], "machine": dict(p["machine"]), "constants": p["constants"]}
    if design.drive == "servo_pump":
        oil = p["oil"]
        start["oil"] = {k: oil[k] for k in ("cylinder", "density", "vapour_pressure_upper", "vapour_pressure_lower")}
        start["pump"] = {"p_voln": p["pump"]["p_voln"]}
        start["polymers"] = {pid: {k: poly[k] for k in ("screw_friction", "melt_temperature")} for pid, poly in p["polymers"].items()}
    else:
        start["oil"] = p["oil"]
        packing = dict(p["flow_valve"]["orifice_coefficient_packing"], source="default")
        start["flow_valve"] = {"orifice_coefficient_packing": packing}
    start["fits"] = []
    return start


def bundled_tolerances(drive: str) -> dict[str, str]:
    """The truth tolerances of the bundled recipe of a drive, as written there."""
    from ruamel.yaml import YAML

    with open(BUNDLED_RECIPES[drive], encoding="utf-8") as fh:
        return {str(k): str(v) for k, v in YAML(typ="safe", pure=True).load(fh)["truth"]["tolerances"].items()}


def tolerances(design: Design) -> dict[str, str]:
    """The bundled recipe's tolerances, per polymer and mold of this machine, the curve
    ranges by the same rules (r_no,x without the last 2 % of the filling stroke before
    the fill end; K_v(V) over the middle of the curve, the bundled [3:8] of 1.71-9.1 V)."""
    tol = bundled_tolerances(design.drive)
    out: dict[str, str] = {}
    p = design.profile
    if design.drive == "valve":
        fv = p["flow_valve"]
        dz, sat = fv["dead_zone_voltage"]["value"], fv["saturation_voltage"]["value"]
        lo, hi = dz + 0.17 * (sat - dz), dz + 0.85 * (sat - dz)
        for key, v in tol.items():
            out[f"flow_valve.flow_coefficient[{lo:.2f}:{hi:.2f}]" if key.startswith("flow_valve.flow_coefficient") else key] = v
        return out
    pid = design.polymer
    for key, v in tol.items():
        if key.startswith("polymers."):
            out[f"polymers.{pid}." + key.split(".", 2)[2]] = v
        elif key.startswith("molds.A."):
            for mold in design.molds:
                m = p["molds"][mold]
                rest = key.split(".", 2)[2]
                if rest.startswith("r_no_x["):
                    fs, fe = m["fill_start"]["value"], m["fill_end"]["value"]
                    rest = f"r_no_x[{fe + 0.02 * (fs - fe):.5f}:]"
                out[f"molds.{mold}.{rest}"] = v
        elif not key.startswith("molds."):
            out[key] = v
    return out


#: the bundled recipes' validation thresholds [%]
MIN_FIT = {"servo_pump": {"cylinder_pressure": 95.0, "screw_position": 95.0},
           "valve": {"screw_position": 95.0, "line_pressure": 85.0, "cylinder_pressure": 75.0}}
#: [percent points] a member's threshold stays this far below what its logs' own sensor
#: noise leaves a perfect model (`noise_ceiling`)
NOISE_MARGIN = 5.0


def noise_ceiling(profile: dict, log, layer, name: str) -> float | None:
    """The fit percent (cli.md: 100 (1 - ||e|| / ||y - mean y||)) of a perfect model on
    channel `name` of a recorded log, e the channel's sensor error alone (white noise and
    quantisation, `Sensor`), over the samples a replay compares (`imm_ident.replay.pieces`);
    None when the log lacks the channel."""
    from imm_ident.replay import pieces
    from imm_ident.sim.sensors import Sensor

    if name not in log.channels:
        return None
    s = layer.sensors.get(name) or Sensor()
    var = s.noise**2 + sum(q * q / 12.0 for q in (s.lsb, s.resolution) if q)
    ch = log[name]
    inside = np.zeros(ch.t.size, bool)
    for t0, t1 in pieces(profile, log):
        inside |= (ch.t >= t0) & (ch.t <= t1)
    y = ch.values[inside]
    spread = float(np.linalg.norm(y - y.mean())) if y.size else 0.0
    return 100.0 * (1.0 - np.sqrt(var * y.size) / spread) if spread > 0 else None


def min_fit(m: Member, held: list) -> dict[str, float]:
    """The validation thresholds of a member: the bundled recipe's, each capped at
    NOISE_MARGIN below the lowest `noise_ceiling` of its channel over the held-out logs
    (`held`: (LogSpec, recorded log) pairs), rounded to whole percent, not below zero. The
    zoo's noise is 0.5-3x the bundled machines'; at 3x a small pressure swing leaves even
    the true profile under the bundled figure, and a threshold no profile can reach tells
    nothing."""
    out = {}
    for name, bundled in MIN_FIT[m.drive].items():
        ceilings = [c for spec, log in held if (c := noise_ceiling(m.design.profile, log, spec.layer, name)) is not None]
        cap = math.floor(min(ceilings) - NOISE_MARGIN + 0.5) if ceilings else bundled
        out[name] = float(max(0.0, min(bundled, cap)))
    return out


def recipe_text(m: Member, thresholds: dict[str, float] | None = None) -> str:
    """The member's recipe: the bundled recipe's fits on this machine's logs, validated
    with `thresholds` (default: the bundled recipe's, MIN_FIT)."""
    thresholds = MIN_FIT[m.drive] if thresholds is None else thresholds
    gate = "{" + ", ".join(f"{k}: {v:g}" for k, v in thresholds.items()) + "}"
    fitted = [s.plan for s in m.logs if not s.plan.validation]
    held = [s.plan.name for s in m.logs if s.plan.validation]

    def names(pred) -> str:
        return "[" + ", ".join(p.name for p in fitted if pred(p)) + "]"

    lines = [f"# Calibration of zoo machine {m.name} (written by python -m datagen.zoo).",
             f"machine: {{id: {m.name}, drive: {m.drive}}}", "constants: start.yaml", "fit:"]
    if m.drive == "servo_pump":
        dry = names(lambda p: p.experiment == "dry_run")
        both = names(lambda p: p.experiment in ("dry_run", "melt_cushion"))
        lines += [f"  friction: {dry}", f"  pump: {both}",
                  f"  bulk-modulus: {names(lambda p: p.experiment == 'melt_cushion')}"]
        first = m.design.molds[0]
        lines.append(f"  flow-index: {names(lambda p: p.mold == first and p.name.split('.')[0].endswith(('_slow', '_fast')) and '_pack_' not in p.name)}")
        for mold in m.design.molds:
            key = "filling" if mold == first else f"filling@{mold}"
            lines.append(f"  {key}: {names(lambda p, mold=mold: p.mold == mold)}")
        lines.append("options:")
        for mold in m.design.molds:
            lines.append(f"  {'filling' if mold == first else 'filling@' + mold}: {{mold: {mold}}}")
        lines += ["validate:", f"  logs: [{', '.join(held)}]", f"  min_fit_percent: {gate}"]
    else:
        sweeps = names(lambda p: p.experiment == "flow_valve_sweep")
        lines += [f"  flow-valve: {sweeps}", f"  relief-valve: {names(lambda p: p.experiment == 'relief_valve_steps')}",
                  f"  friction: {sweeps}",
                  "validate:", f"  logs: [{', '.join(held)}]", f"  min_fit_percent: {gate}"]
    lines += ["truth:", "  profile: truth.yaml", "  tolerances:"]
    lines += [f"    {k}: {v}" for k, v in tolerances(m.design).items()]
    lines.append(f"output: out/{m.name}.yaml")
    return "\n".join(lines) + "\n"


def card(m: Member, durations: dict[str, float]) -> dict:
    return {
        "name": m.name, "drive": m.drive, "seed": m.seed, "attempt": m.attempt,
        "class": m.design.cls.name if m.design.cls else None, "note": m.design.note,
        "facts": m.design.facts, "full_scale": m.transducers.full_scale, "units": m.transducers.units,
        "logs": [{"file": s.plan.name, "experiment": s.plan.experiment, "description": s.plan.description,
                  "validation": s.plan.validation, "rate": s.layer.rate, "drop": list(s.layer.drop), "offsets": s.offsets,
                  "seed": s.seed, "rest": s.plan.rest, "duration": durations.get(s.plan.name)} for s in m.logs],
    }


def readme(m: Member, info: dict) -> str:
    f = m.design.facts
    lines = [f"# Zoo machine {m.name}", "",
             f"{'Servo-pump (the paper)' if m.drive == 'servo_pump' else 'Valve (the thesis)'} machine, class {info['class']}: "
             f"screw {f['screw_diameter'] / MM:.0f} mm, intensification {f['intensification']:.1f}, system pressure "
             f"{f['system_pressure'] / BAR:.0f} bar, top speed {f['v_max'] / MM:.0f} mm/s. Drawn by `python -m datagen.zoo` "
             f"(seed {m.seed}); `truth.yaml` holds every value. {m.design.note}", "", "| log | rate [Hz] | zero errors | what |", "|---|---|---|---|"]
    for log in info["logs"]:
        z = ", ".join(f"{k} {v:+.3g}" for k, v in log["offsets"].items()) or "-"
        lines.append(f"| `{log['file']}` | {log['rate']:g} | {z} | {log['description']} |")
    return "\n".join(lines) + "\n"


def write_member(m: Member, out: Path) -> Path:
    """Simulate and write one member's folder under `out`; card.json last (it marks the
    folder complete). A member whose experiments fail to simulate is drawn again."""
    from imm_ident.profile import write_profile

    folder = out / m.name
    folder.mkdir(parents=True, exist_ok=True)
    durations, held = {}, []
    for spec in m.logs:
        clean = ds.simulate(spec.plan, m.design.profile)
        log = ds.record_log(spec.plan, clean, layer=spec.layer, seed=spec.seed, t0_ns=spec.t0_ns, units=m.transducers.units)
        ds.write_plan(spec.plan, log, out, units=m.transducers.units)
        durations[spec.plan.name] = round(log.duration, 3)
        if spec.plan.validation:
            held.append((spec, log))
    write_profile(folder / "truth.yaml", m.design.profile)
    write_profile(folder / "start.yaml", start_profile(m.design))
    (folder / "recipe.yaml").write_text(recipe_text(m, min_fit(m, held)), encoding="utf-8")
    info = card(m, durations)
    (folder / "README.md").write_text(readme(m, info), encoding="utf-8")
    (folder / "card.json").write_text(json.dumps(info, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return folder


def make(seed: int, key: int | str, out: Path) -> tuple[Path, float]:
    """Draw and write one member, drawing again (another attempt) when its experiments
    do not simulate; (folder, CPU seconds of this process)."""
    t0 = time.process_time()
    for attempt in range(ATTEMPTS):
        m = member(seed, key, attempt)
        try:
            return write_member(m, out), time.process_time() - t0
        except ImmIdentError as exc:
            print(f"[zoo] {m.name}: attempt {attempt} does not simulate ({exc}); drawing again", file=sys.stderr)
            for p in (out / m.name).glob("*"):
                p.unlink()
    raise RuntimeError(f"zoo member {key} of seed {seed}: no draw in {ATTEMPTS} simulates")


def is_complete(folder: Path) -> bool:
    return (folder / "card.json").is_file()


def member_names(seed: int, count: int) -> list[str]:
    return [f"zoo-{seed}-{k:03d}" for k in range(count)]


def generate(seed: int, keys: list[int | str], out: Path, *, jobs: int = 1, reuse: bool = True, progress=None) -> list[Path]:
    """Write the members `keys` of `seed` under `out` (complete folders reused)."""
    out.mkdir(parents=True, exist_ok=True)
    todo, done = [], []
    for key in keys:
        name = key if isinstance(key, str) and not key.isdigit() else f"zoo-{seed}-{int(key):03d}"
        (done if reuse and is_complete(out / name) else todo).append((key, out / name))
    folders = [f for _, f in done]
    say = progress or (lambda msg: print(msg, file=sys.stderr, flush=True))
    if done:
        say(f"[zoo] {len(done)} member(s) reused from {out}")
    if jobs <= 1:
        for i, (key, _) in enumerate(todo):
            folder, sec = make(seed, key, out)
            say(f"[zoo] {i + 1}/{len(todo)} {folder.name}: {sec:.1f} s CPU")
            folders.append(folder)
    else:
        from concurrent.futures import ProcessPoolExecutor, as_completed

        with ProcessPoolExecutor(max_workers=jobs) as pool:
            futures = [pool.submit(make, seed, key, out) for key, _ in todo]
            for i, fut in enumerate(as_completed(futures)):
                folder, sec = fut.result()
                say(f"[zoo] {i + 1}/{len(todo)} {folder.name}: {sec:.1f} s CPU")
                folders.append(folder)
    return sorted(folders)


DOCS_BEGIN = "<!-- ranges:begin (written by python -m datagen.zoo --docs) -->"
DOCS_END = "<!-- ranges:end -->"


def write_docs(path: Path) -> None:
    from datagen.ranges import markdown

    replace_between(path, DOCS_BEGIN, DOCS_END, markdown())


def replace_between(path: Path, begin: str, end: str, body: str) -> None:
    """Replace the text between two marker lines of a docs page."""
    text = path.read_text(encoding="utf-8")
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    path.write_text(head + begin + "\n\n" + body + "\n\n" + end + tail, encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m datagen.zoo", description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=1, help="seed of the zoo (default 1)")
    ap.add_argument("--count", type=int, default=50, help="members 0..count-1 (default 50)")
    ap.add_argument("--machine", action="append", help="only this member: an index or a name (repeatable)")
    ap.add_argument("--named", action="store_true", help="also the named members (" + ", ".join(NAMED) + ")")
    ap.add_argument("--out", type=Path, default=Path("zoo"), help="target directory (default zoo/)")
    ap.add_argument("--jobs", type=int, default=1, help="worker processes")
    ap.add_argument("--fresh", action="store_true", help="write complete members again instead of reusing them")
    ap.add_argument("--docs", type=Path, help="write the ranges table into this docs page and exit")
    args = ap.parse_args(argv)
    if args.docs:
        write_docs(args.docs)
        return 0
    keys: list[int | str] = list(args.machine) if args.machine else list(range(args.count))
    if args.named:
        keys += list(NAMED)
    t0 = time.perf_counter()
    folders = generate(args.seed, keys, args.out, jobs=args.jobs, reuse=not args.fresh)
    print(f"[zoo] {len(folders)} member(s) in {args.out} ({time.perf_counter() - t0:.1f} s)", file=sys.stderr)
    for f in folders:
        print(f)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
