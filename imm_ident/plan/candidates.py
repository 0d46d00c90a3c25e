"""The experiments a plan chooses from: parametrised experiments of logs.md (issue 16).

Each `Candidate` is one run the simulator makes under the machine controller
(`imm-ident simulate`'s `run_experiment` with these options, SI) and that an operator can
enter on the machine: the `settings` are what the experiment sheet shows, in machine
units. Every candidate lies within the machine's limits (stroke, screw speed, hydraulic
pressure, pump speed and torque; valve voltages): `servo_candidates` and
`valve_candidates` only make such ones, and `check_limits` refuses a set of limits under
which none is left.

The shapes are those of the bundled datasets' experiments (datagen/): dry runs as speed
staircases over the stroke ending against the end stop with held pressure levels; melt
cushion compressions to a peak pressure; injections per mold at a speed with the
machine's usual packing or a packing test at one hydraulic pressure from the fill end;
flow-valve staircases and relief-valve steps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Mapping

from imm_ident.errors import BadInput
from imm_ident.plan.operating import OperatingPoint, get_value, nominal_table

BAR = 1.0e5
MM = 1.0e-3


@dataclass(frozen=True)
class Candidate:
    """One experiment the plan may choose.

    name : short id (`dry_run_slow`, `injection_A_pack_fast_150bar`)
    experiment : kind of logs.md
    options : `run_experiment` options [SI] (`simulate --plan` passes them on)
    settings : what an operator enters, in machine units: {label: "value unit"}
    run_s : simulated time [s]; duration_s : machine time with setting up [s]
    mold, polymer : for injections and melt cushions
    """

    name: str
    experiment: str
    options: dict[str, Any]
    settings: dict[str, str]
    run_s: float
    duration_s: float
    mold: str | None = None
    polymer: str | None = None
    description: str = ""
    extra: dict[str, Any] = field(default_factory=dict)


def overhead(drive: str, experiment: str) -> float:
    """Machine time [s] besides the recorded run (nominal.yaml `overhead.*`)."""
    return float(nominal_table()[drive][f"overhead.{experiment}"]["value"])


def _r(x: float, step: float) -> float:
    return round(round(x / step) * step, 10)


def _pressure_program(levels: list[float], hold: float, ramp: float = 0.05) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """packing_times, packing_pressures [Pa gauge] of held levels, each `hold` s, stepped in `ramp` s."""
    t, p = [0.0], [levels[0]]
    for i, lv in enumerate(levels):
        if i:
            t.append(t[-1] + ramp)
            p.append(lv)
        t.append(t[-1] + hold)
        p.append(lv)
    return tuple(round(v, 4) for v in t), tuple(p)


def _fmt_list(values, unit: str, scale: float, digits: int = 0) -> str:
    return ", ".join(f"{v / scale:.{digits}f}" for v in values) + f" {unit}"


# ---- the servo machine -----------------------------------------------------------------------------
def servo_candidates(op: OperatingPoint) -> list[Candidate]:
    lim = op.limits
    p_max, v_max, stroke = lim["pressure_max"], lim["speed_max"], lim["stroke"]
    ctrl = {"pressure_limit": p_max, "speed_max": lim["pump_speed_max"], "torque_max": lim["torque_max"]}
    out: list[Candidate] = []
    x_stop = get_value(op.profile, "constants.end_stop_position") or 0.0
    x_start = math.floor(stroke / 0.001 + 1e-9) * 0.001  # rounded down: within the stroke
    dry = (
        ("slow", (0.02, 0.04, 0.08, 0.16), (0.2, 0.5, 0.8)),
        ("mid", (0.1, 0.25, 0.5), (0.1, 0.4, 0.7)),
        ("fast", (0.3, 0.6, 0.95), (0.3, 0.9)),
        ("full", (0.95,), (0.5,)),
    )
    for tag, shares, holds in dry:
        speeds = [_r(s * v_max, 0.0005) for s in shares]
        room = x_start - x_stop - 0.01
        lengths = [u * 0.6 for u in speeds]  # each plateau 0.6 s where the stroke has room
        k = min(1.0, room / sum(lengths))
        pos = [x_start]
        for ln in lengths[:-1]:
            pos.append(_r(pos[-1] - k * ln, 0.0005))
        levels = [_r(h * p_max, 5 * BAR) for h in holds]
        times, pressures = _pressure_program(levels, 0.6)
        run = sum((pos[i] - (pos[i + 1] if i + 1 < len(pos) else x_stop)) / u for i, u in enumerate(speeds)) + times[-1] + 0.5
        opts = {"x_start": x_start, "speed_positions": tuple(pos), "speed_profile": tuple(speeds),
                "packing_times": times, "packing_pressures": pressures, "t_end": round(run, 2), **ctrl}
        out.append(Candidate(
            f"dry_run_{tag}", "dry_run", opts,
            {"start position": f"{x_start / MM:.1f} mm", "speed change positions": _fmt_list(pos, "mm", MM, 1),
             "speeds": _fmt_list(speeds, "mm/s", MM, 1), "end-stop pressures": _fmt_list(levels, "bar", BAR),
             "hold time per pressure": "0.6 s", "injection pressure limit": f"{p_max / BAR:.0f} bar"},
            run, run + overhead("servo_pump", "dry_run"),
            description=f"dry run, staircase {_fmt_list(speeds, 'mm/s', MM)} into the end stop, held at {_fmt_list(levels, 'bar', BAR)}",
        ))
    for poly in op.polymers:
        for c_share, p_share in ((0.1, 0.5), (0.1, 0.9), (0.4, 0.5), (0.4, 0.9)):
            cushion = _r(c_share * stroke, 0.001)
            peak = _r(p_share * p_max, 5 * BAR)
            opts = {"cushion": cushion, "peak_pressure": peak, "ramp_time": 2.0, "hold_time": 0.5, "approach_speed": 0.01,
                    "pressure_limit": p_max, "speed_max": lim["pump_speed_max"], "torque_max": lim["torque_max"]}
            run = 0.003 / 0.01 + 0.3 + 2 * 2.0 + 2 * 0.5
            opts["t_end"] = round(run, 2)
            out.append(Candidate(
                f"melt_cushion_{poly}_{cushion / MM:.0f}mm_{peak / BAR:.0f}bar", "melt_cushion", opts,
                {"polymer": poly, "melt contact (cushion) position": f"{cushion / MM:.1f} mm", "approach speed": "10.0 mm/s",
                 "peak hydraulic pressure": f"{peak / BAR:.0f} bar", "ramp time": "2.0 s", "hold time": "0.5 s"},
                run, run + overhead("servo_pump", "melt_cushion"), polymer=poly,
                description=f"melt cushion of {poly} at {cushion / MM:.0f} mm, compressed to {peak / BAR:.0f} bar hydraulic",
            ))
    for mold in op.molds:
        x0 = get_value(op.profile, f"molds.{mold}.fill_start")
        x1 = get_value(op.profile, f"molds.{mold}.fill_end")
        poly = (op.profile["molds"][mold].get("polymer") or (op.polymers[0] if op.polymers else None))
        x_start = _r(x0 + 0.005, 0.0005)
        switch = _r(x1 + 0.001, 0.0001)
        if x_start > stroke:
            continue
        for s_share in (0.2, 0.5, 0.9):
            speed = _r(s_share * v_max, 0.001)
            fill_s = (x_start - switch) / speed + speed / 3.0
            for pack in ("usual", 0.6, 0.9):
                if pack == "usual":
                    level, tag, what = _r(0.35 * p_max, 5 * BAR), "", "usual packing"
                else:
                    level = _r(pack * p_max, 5 * BAR)
                    tag, what = f"_pack_{level / BAR:.0f}bar", "packing test"
                after = _r(0.2 * p_max, 5 * BAR)
                times, pressures = (0.0, 1.5, 1.55, 2.0), (level, level, after, after)
                run = fill_s + 0.1 + times[-1]
                opts = {"speed": speed, "x_start": x_start, "switch_over": "position", "switch_value": switch,
                        "packing_times": times, "packing_pressures": pressures, "t_end": round(run, 2), **ctrl}
                out.append(Candidate(
                    f"injection_{mold}_{speed / MM:.0f}mms{tag}", "injection", opts,
                    {"mold": mold, "start position": f"{x_start / MM:.1f} mm", "injection speed": f"{speed / MM:.0f} mm/s",
                     "switch-over position": f"{switch / MM:.1f} mm",
                     "packing pressure (hydraulic)": f"{level / BAR:.0f} bar for 1.5 s from the switch-over",
                     "holding pressure after": f"{after / BAR:.0f} bar for 0.45 s", "injection pressure limit": f"{p_max / BAR:.0f} bar"},
                    run, run + overhead("servo_pump", "injection"), mold=mold, polymer=poly,
                    description=f"injection into mold {mold} at {speed / MM:.0f} mm/s, {what} at {level / BAR:.0f} bar hydraulic",
                ))
    return out


def valve_candidates(op: OperatingPoint) -> list[Candidate]:
    from imm_ident.plan.valve import valve_candidates as make

    return make(op)


def check_limits(limits: Mapping[str, float], drive: str, path: str) -> None:
    """Refuse limits under which no experiment is possible: one line naming the limit."""
    need = {"servo_pump": {"pressure_max": 2.0 * BAR, "speed_max": 1.0 * MM, "stroke": 0.01, "pump_speed_max": 1.0,
                           "torque_max": 1.0},
            "valve": {"flow_voltage_max": 0.0, "relief_voltage_max": 0.0, "stroke": 0.01}}[drive]
    for key, low in need.items():
        v = limits.get(key)
        if v is not None and not (math.isfinite(v) and v > low):
            raise BadInput(f"{path}: limit {key} = {v:g} leaves no feasible experiment (it must exceed {low:g} SI)")
