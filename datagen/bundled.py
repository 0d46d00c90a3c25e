"""The bundled reference datasets: `python -m datagen.bundled` regenerates them all.

Two reference machines (`examples/demo-servo-01.yaml`, `examples/demo-valve-01.yaml`,
copied beside their logs as `truth.yaml`) run the experiments of logs.md on the
project's own simulators (`imm_ident.sim.servo`, `imm_ident.sim.valve`); the sensor
layer (`imm_ident.sim.sensors`) then makes each clean run look like a machine's
controller recorded it, and `imm_ident.logs.write_log` writes it as MCAP or CSV in the
units a controller exports.

Everything is fixed: the experiment programs below, one seed per log (derived from
the log's name), the log start times (`T0_NS`, no wall clock anywhere), the float
formatting of the CSVs. A rerun gives the same bytes; `tests/datagen/test_bundled.py`
regenerates one log and compares.

    python -m datagen.bundled                  # everything into datasets/
    python -m datagen.bundled --only relief_valve_steps_2V.csv --out /tmp/x
    python -m datagen.bundled --list
"""

from __future__ import annotations

import argparse
import shutil
import sys
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from imm_ident.errors import SimulationError
from imm_ident.logs.model import Channel
from imm_ident.sim.presets import SERVO_SENSORS, VALVE_SENSORS
from imm_ident.sim.sensors import SensorLayer, measure

ROOT = Path(__file__).resolve().parent.parent  # the repository: this tool is not installed
EXAMPLES = ROOT / "examples"
DATASETS = ROOT / "datasets"

#: Seed of the whole collection; each log's seed is derived from it and its name.
BASE_SEED = 20261214
#: Start of the first log, 2026-03-02T08:00:00Z [ns since the epoch]; log k starts
#: k * 10 min later (a fixed, plausible test-day schedule, never the wall clock).
T0_NS = 1_772_438_400_000_000_000
T_STEP_NS = 600_000_000_000

SERVO_UNITS = {
    "screw_position": "mm",
    "screw_velocity": "mm/s",
    "cylinder_pressure": "bar",
    "pump_pressure": "bar",
    "melt_pressure": "bar",
    "pump_speed": "rpm",
    "pump_speed_setpoint": "rpm",
    "motor_torque": "N m",
    "melt_temperature": "degC",
}
VALVE_UNITS = {
    "screw_position": "mm",
    "screw_velocity": "mm/s",
    "line_pressure": "bar",
    "cylinder_pressure": "bar",
    "flow_valve_voltage": "V",
    "relief_valve_voltage": "V",
}

#: Printing precision per export unit, a little finer than the sensor resolution.
DECIMALS = {"mm": 4, "mm/s": 3, "bar": 4, "rpm": 2, "N m": 3, "degC": 2, "V": 4, "s": 6, "ms": 3, "MPa": 6, "psi": 3}

#: The machine stands still this long before each servo experiment starts [s]: the
#: rest a real log has, where a fitter finds the zero of every sensor.
REST = 0.3
#: Pull-back between the strokes of a flow-valve sweep (logs.md: not modelled, but a
#: real log holds it): duration [s] = PULL_BACK[0] + travel / PULL_BACK[1] [m/s].
PULL_BACK = (0.25, 0.15)


@dataclass(frozen=True)
class LogPlan:
    """One bundled log: which machine, which experiment program, how it is recorded."""

    machine: str
    name: str
    experiment: str
    program: dict[str, Any]
    description: str
    mold: str | None = None
    polymer: str | None = None
    drop: tuple[str, ...] = ()
    csv: dict[str, str] = field(default_factory=dict)
    vendor: bool = False
    #: held out: no fitter sees it, only `validate` (the recipes' validation logs)
    validation: bool = False
    #: standstill before a servo experiment or a relief-valve step test [s]
    rest: float = REST
    #: pull-back of a flow-valve sweep: duration [s] = pull_back[0] + travel / pull_back[1] [m/s]
    pull_back: tuple[float, float] = PULL_BACK

    @property
    def path(self) -> Path:
        return Path(self.machine) / self.name

    @property
    def stem(self) -> str:
        return self.name.rsplit(".", 1)[0]

    @property
    def seed(self) -> int:
        return BASE_SEED + zlib.crc32(f"{self.machine}/{self.name}".encode())

    @property
    def metadata(self) -> dict[str, str]:
        meta = {"experiment": self.experiment, "machine": self.machine}
        if self.mold is not None:
            meta["mold"] = self.mold
        if self.polymer is not None:
            meta["polymer"] = self.polymer
        return meta


SERVO = "demo-servo-01"
VALVE = "demo-valve-01"

#: Output of the simulators: the servo machine's controller runs on its 1 ms output
#: grid (the cycle its set points are logged on); the valve machine's commands are
#: programmed steps, its output at 5 kHz, finer than the logging.
SERVO_SIM = {"dt_out": 1.0e-3, "h": 2.5e-4}
VALVE_SIM = {"sample_rate": 5000.0}

MPA = 1.0e6
#: Packing programs of the injections (`packing` in a plan's program): after the
#: switch-over the pressure is held at `base` x `pressure` until the fill end, then
#: stepped up at given times after the fill end to given multiples of `pressure`, so
#: that the flow into the freezing part (eq. (24)) shows at several pressures while it
#: is still measurable (the first 0.2 s); held until `hold` [s] after the switch-over,
#: then reduced to `after` [Pa, hydraulic gauge]. The fill end is found by a first run.
PACKING_SLOW = {"packing": {"pressure": 6.5 * MPA, "base": 1.0, "steps": ((0.06, 1.3), (0.15, 1.6)), "hold": 1.5, "after": 4 * MPA}}
PACKING_MID = {"packing": {"pressure": 9 * MPA, "base": 1.0, "steps": ((0.06, 1.25), (0.15, 1.5)), "hold": 1.5, "after": 5 * MPA}}
PACKING_FAST = {"packing": {"pressure": 12 * MPA, "base": 1.0, "steps": ((0.06, 1.2), (0.15, 1.4)), "hold": 1.5, "after": 6 * MPA}}
#: The packing tests of each mold: packing at 175 bar hydraulic (about 1700 bar melt,
#: 2200 bar at the first overshoot; the cylinder transducer's 250 bar is not reached)
#: from the fill end on, after a slow filling (PACKING_HIGH: stepped up at the fill end)
#: and after a fast one (PACKING_HIGH_FAST: from the switch-over on). The flow into the
#: freezing part goes like p^(1/n), so at the high pressure it stays measurable for
#: longer, which is what separates r_fz, t_fz1 and t_fz2 of (24).
PACKING_HIGH = {"packing": {"pressure": 6.5 * MPA, "base": 1.0, "steps": ((0.0, 175 / 65),), "hold": 1.5, "after": 4 * MPA}}
PACKING_HIGH_FAST = {"packing": {"pressure": 17.5 * MPA, "base": 1.0, "steps": (), "hold": 1.5, "after": 6 * MPA}}
RAMP = 0.01  # [s] of each packing-pressure step


def packing_program(run, pressure: float, base: float, steps, hold: float, after: float) -> dict:
    """Controller options of a stepped packing program, timed on the fill end of a first run.

    `run(options)` simulates with the given packing options and returns the Response.
    """
    probe = run({"packing_times": (0.0, hold), "packing_pressures": (base * pressure, base * pressure)})
    t_sw = probe.events.get("switch_over")
    t_fe = probe.events.get("fill_end")
    if t_sw is None or t_fe is None:
        raise SimulationError("stepped packing: the first run has no switch-over or no fill end")
    d = max(0.0, round(float(t_fe - t_sw), 3))
    times, levels = [0.0], [base * pressure]
    for dt, k in steps:
        times += [d + dt, d + dt + RAMP]
        levels += [levels[-1], k * pressure]
    end = max(hold, times[-1] + 0.5)
    times += [end, end + 0.05, end + 1.5]
    levels += [levels[-1], after, after]
    return {"packing_times": tuple(times), "packing_pressures": tuple(levels)}


def _steps(times: list[float], levels: list[float], ramp: float = 0.05) -> dict:
    """A pressure program of held levels (dry-run end-stop holds): step times [s], levels [Pa]."""
    t, p = [0.0], [levels[0]]
    for ts, lv in zip(times, levels[1:]):
        t += [ts, ts + ramp]
        p += [p[-1], lv]
    t.append(t[-1] + (t[-1] - t[-3] if len(t) > 3 else 0.6))
    p.append(p[-1])
    return {"packing_times": tuple(t), "packing_pressures": tuple(p)}


PLANS: tuple[LogPlan, ...] = (
    # --- demo-servo-01: dry runs (paper, Fig. 7): six staircases, 5-170 mm/s in all ------
    LogPlan(
        SERVO, "dry_run_1.mcap", "dry_run",
        {"x_start": 0.20, "speed_positions": (0.20, 0.19, 0.17, 0.13), "speed_profile": (0.005, 0.01, 0.02, 0.04),
         **_steps([0.6, 1.2, 1.8], [2 * MPA, 6 * MPA, 10 * MPA, 14 * MPA])},
        "Dry run (empty barrel), slow staircase: 5, 10, 20, 40 mm/s from 200 mm (the rear end of the stroke) to the end stop, then held "
        "against the stop under pressure control at 20, 60, 100 and 140 bar.",
    ),
    LogPlan(
        SERVO, "dry_run_2.mcap", "dry_run",
        {"x_start": 0.20, "speed_positions": (0.20, 0.11), "speed_profile": (0.03, 0.07),
         **_steps([0.5, 1.0, 1.5], [4 * MPA, 9 * MPA, 15 * MPA, 18 * MPA])},
        "Dry run: 30 then 70 mm/s from 200 mm to the end stop, then held against the stop at 40, 90, 150 and "
        "180 bar.",
    ),
    LogPlan(
        SERVO, "dry_run_3.mcap", "dry_run",
        {"x_start": 0.20, "speed_positions": (0.20,), "speed_profile": (0.17,),
         "packing_times": (0.0, 1.5, 2.0, 2.6), "packing_pressures": (1 * MPA, 16 * MPA, 16 * MPA, 4 * MPA)},
        "Dry run: one stroke at 170 mm/s (near the top speed) from 200 mm to the end stop, then a pressure ramp "
        "against the stop from 10 to 160 bar and back to 40 bar. No velocity channel (the controller does not "
        "export it).",
        drop=("screw_velocity",),
    ),
    LogPlan(
        SERVO, "dry_run_4.mcap", "dry_run",
        {"x_start": 0.20, "speed_positions": (0.20, 0.10), "speed_profile": (0.11, 0.06),
         **_steps([0.8], [3 * MPA, 12 * MPA])},
        "Dry run: 110 then 60 mm/s (a deceleration step) from 200 mm to the end stop, then held at 30 and "
        "120 bar.",
    ),
    LogPlan(
        SERVO, "dry_run_5.mcap", "dry_run",
        {"x_start": 0.20, "speed_positions": (0.20, 0.09), "speed_profile": (0.14, 0.09),
         **_steps([0.8], [5 * MPA, 17 * MPA])},
        "Dry run: 140 then 90 mm/s from 200 mm to the end stop, then held at 50 and 170 bar.",
    ),
    LogPlan(
        SERVO, "dry_run_6.mcap", "dry_run",
        {"x_start": 0.20, "speed_positions": (0.20, 0.11, 0.045), "speed_profile": (0.05, 0.16, 0.015),
         **_steps([0.8], [8 * MPA, 2 * MPA])},
        "Dry run: 50 mm/s, a fast acceleration to 160 mm/s, and a hard deceleration to 15 mm/s before the end "
        "stop, then held at 80 and 20 bar.",
    ),
    LogPlan(
        SERVO, "dry_run_7.mcap", "dry_run",
        {"x_start": 0.20, "speed_positions": (0.20, 0.16, 0.08), "speed_profile": (0.02, 0.08, 0.13),
         **_steps([0.8], [5 * MPA, 10 * MPA])},
        "Validation only (no fitter sees it): a dry run at 20, 80 and 130 mm/s to the end stop, then held at 50 "
        "and 100 bar.",
        validation=True,
    ),
    # --- melt cushion tests (paper, Fig. 9) ---------------------------------------------
    LogPlan(
        SERVO, "melt_cushion_small.mcap", "melt_cushion",
        {"cushion": 0.012, "peak_pressure": 17 * MPA, "ramp_time": 2.0, "hold_time": 0.5},
        "Melt cushion test, small cushion: nozzle closed, the screw touches the melt at 12 mm (20 mm of melt with "
        "the dead length) and compresses it to 170 bar hydraulic (about 1600 bar melt), holds, and releases.",
        polymer="PP",
    ),
    LogPlan(
        SERVO, "melt_cushion_large.mcap", "melt_cushion",
        {"cushion": 0.090, "peak_pressure": 17 * MPA, "ramp_time": 2.0, "hold_time": 0.5},
        "Melt cushion test, large cushion: the screw touches the melt at 90 mm and compresses it to 170 bar "
        "hydraulic, holds, and releases.",
        polymer="PP",
    ),
    # --- injections (paper, Figs. 10-12) ------------------------------------------------
    LogPlan(
        SERVO, "injection_A_slow.mcap", "injection", {"speed": 0.03, **PACKING_SLOW},
        "Injection into mold A at 30 mm/s (about 20 % of the top speed), switch-over by position 1 mm before the "
        "fill end; packing at 65 bar hydraulic (about the pressure at the end of the filling) until the fill end, "
        "stepped up to 85 bar 60 ms and to 104 bar 150 ms after the fill end (the flow into the freezing part at "
        "three pressures), held to 1.5 s, then 40 bar.",
        mold="A", polymer="PP",
    ),
    LogPlan(
        SERVO, "injection_A_fast.mcap", "injection", {"speed": 0.14, **PACKING_FAST},
        "Injection into mold A at 140 mm/s (near the top speed; the injection pressure limiter takes over near the "
        "fill end); packing at 120 bar hydraulic until the fill end, stepped up to 144 bar 60 ms and to 168 bar "
        "150 ms after it, held to 1.5 s, then 60 bar.",
        mold="A", polymer="PP",
    ),
    LogPlan(
        SERVO, "injection_B_slow.mcap", "injection", {"speed": 0.03, **PACKING_SLOW},
        "Injection into mold B at 30 mm/s, switch-over by position 1 mm before the fill end; packing stepped as "
        "in injection_A_slow (65, 85, 104 bar, then 40 bar). No velocity channel.",
        mold="B", polymer="PP", drop=("screw_velocity",),
    ),
    LogPlan(
        SERVO, "injection_B_fast.csv", "injection", {"speed": 0.14, **PACKING_FAST},
        "Injection into mold B at 140 mm/s; packing stepped as in injection_A_fast (120, 144, 168 bar, then "
        "60 bar). Exported as the controller's trace CSV "
        "with its own variable names, time in ms and its own signs; injection_B_fast.map.yaml maps it.",
        mold="B", polymer="PP", vendor=True,
    ),
    LogPlan(
        SERVO, "injection_A_mid.mcap", "injection", {"speed": 0.08, **PACKING_MID},
        "Validation only (no fitter sees it): injection into mold A at 80 mm/s; packing at 90 bar "
        "until the fill end, stepped to 113 and 135 bar 60 and 150 ms after it, then 50 bar.",
        mold="A", polymer="PP", validation=True,
    ),
    LogPlan(
        SERVO, "injection_B_mid.mcap", "injection", {"speed": 0.08, **PACKING_MID},
        "Validation only (no fitter sees it): injection into mold B at 80 mm/s; packing at 90 bar "
        "until the fill end, stepped to 113 and 135 bar 60 and 150 ms after it, then 50 bar.",
        mold="B", polymer="PP", validation=True,
    ),
    # --- demo-valve-01: flow-valve sweeps (thesis 6.1.3) ---------------------------------
    LogPlan(
        VALVE, "flow_valve_sweep_1.mcap", "flow_valve_sweep", {},
        "Flow-valve sweep into open air: 17 voltage levels from 0.5 to 10 V (below the dead zone, through the "
        "curve, above saturation), each held while the ram strokes forward from 140 mm, the relief valve wide "
        "open; 0 V and a pull-back between the strokes.",
    ),
    LogPlan(
        VALVE, "flow_valve_sweep_2.mcap", "flow_valve_sweep",
        {"voltages": [1.6, 1.75, 1.85, 1.95, 2.1, 2.3, 2.7, 3.25, 4.5, 5.5, 6.5, 7.5, 8.3, 8.8, 9.0, 9.2, 9.4, 9.7],
         "stall": {"voltage": 6.0, "at_stop": 0.08, "duration": 2.5}},
        "Flow-valve sweep, fine near the corners: 18 levels from 1.6 V with close steps just above the dead zone "
        "and around saturation; then a last stroke at 6 V into the front end stop, the flow valve shut 80 ms "
        "after the stop, and 2.5 s of the trapped pressure decaying by the seal leakage. No velocity channel.",
        drop=("screw_velocity",),
    ),
    LogPlan(
        VALVE, "flow_valve_sweep_3.mcap", "flow_valve_sweep", {"voltages": [2.2, 3.5, 4.8, 6.2, 7.7, 9.3]},
        "Validation only (no fitter sees it): a flow-valve sweep at 2.2, 3.5, 4.8, 6.2, 7.7 and 9.3 V, levels "
        "between those of the fitted sweeps.",
        validation=True,
    ),
    # --- relief-valve steps (thesis 6.1.4.1) ---------------------------------------------
    LogPlan(
        VALVE, "relief_valve_steps_2V.csv", "relief_valve_steps",
        {"flow_voltage": 2.0, "voltages": [0.844, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2], "step_time": 1.0},
        "Relief-valve steps with the ram against a solid mold and the flow valve at 2 V (low flow): relief "
        "voltage from 0.844 to 2.2 V in steps of about 100 psi, 1 s each (the thesis's low-flow test stays "
        "below 3.4e6 Pa). Exported as a European CSV (semicolon, decimal comma).",
        csv={"sep": ";", "decimal": ","},
    ),
    LogPlan(
        VALVE, "relief_valve_steps_5V.mcap", "relief_valve_steps", {"flow_voltage": 5.0},
        "Relief-valve steps with the flow valve at 5 V: relief voltage from 0.844 to 9.91 V in 25 steps "
        "(about 1.07e6 to 1.75e7 Pa), 1 s each.",
    ),
    # --- demo-servo-01: packing tests (added after the first collection: appended, so that
    # every earlier log keeps its start time and its bytes) -------------------------------
    LogPlan(
        SERVO, "injection_A_pack_slow.mcap", "injection", {"speed": 0.03, **PACKING_HIGH},
        "Packing test of mold A after a slow filling: filled at 30 mm/s as injection_A_slow, then stepped to "
        "175 bar hydraulic at the fill end (about 1700 bar melt, so that the flow into the freezing part stays "
        "measurable for longer), held to 1.5 s, then 40 bar.",
        mold="A", polymer="PP",
    ),
    LogPlan(
        SERVO, "injection_A_pack_fast.mcap", "injection", {"speed": 0.14, **PACKING_HIGH_FAST},
        "Packing test of mold A after a fast filling: filled at 140 mm/s, packing at 175 bar hydraulic from the "
        "switch-over (1300-2240 bar melt in the first 0.3 s after the fill end), held to 1.5 s, then 60 bar.",
        mold="A", polymer="PP",
    ),
    LogPlan(
        SERVO, "injection_B_pack_slow.mcap", "injection", {"speed": 0.03, **PACKING_HIGH},
        "Packing test of mold B after a slow filling, as injection_A_pack_slow.",
        mold="B", polymer="PP",
    ),
    LogPlan(
        SERVO, "injection_B_pack_fast.mcap", "injection", {"speed": 0.14, **PACKING_HIGH_FAST},
        "Packing test of mold B after a fast filling, as injection_A_pack_fast.",
        mold="B", polymer="PP",
    ),
)


def truth_path(machine: str) -> Path:
    return EXAMPLES / f"{machine}.yaml"


def load_profile(machine: str) -> dict:
    """The true profile of a machine as the plain nested dict the simulators take."""
    try:
        from imm_ident.profile import read_profile
    except ImportError:  # the profile reader is not there yet: the plain YAML is the same
        from ruamel.yaml import YAML

        with open(truth_path(machine), encoding="utf-8") as fh:
            return YAML(typ="safe", pure=True).load(fh)
    return read_profile(truth_path(machine))


def simulate(plan: LogPlan, profile: dict):
    """The clean log of one plan (SI, gauge), from the simulator of the profile's drive."""
    if (profile.get("machine") or {}).get("drive") == "servo_pump":
        from imm_ident.sim import servo

        program = dict(plan.program)
        packing = program.pop("packing", None)

        def run(extra: dict):
            opts = {**SERVO_SIM, **program, **extra}
            return servo.run_experiment(profile, plan.experiment, mold=plan.mold, polymer=plan.polymer, options=opts)

        resp = run(packing_program(run, **packing) if packing is not None else {})
        log = servo.response_to_log(resp, plan.metadata)
        if plan.polymer is not None and "melt_temperature" not in log:
            # the melt model is the polynomial (20): the nozzle thermocouple reads the
            # polymer's (constant) melt temperature
            T = profile["polymers"][plan.polymer]["melt_temperature"]["value"]
            t = log["screw_position"].t
            log.channels["melt_temperature"] = Channel("melt_temperature", t, np.full(t.size, float(T)), "sim", "K")
        return with_rest(log, plan.rest)
    from imm_ident.sim import valve

    program = dict(plan.program)
    stall = program.pop("stall", None)
    resp = valve.run_experiment(profile, plan.experiment, options={**VALVE_SIM, **program})
    log = valve.response_to_log(resp, plan.metadata)
    if plan.experiment == "relief_valve_steps":
        return with_rest(log, plan.rest, zero=("flow_valve_voltage",))
    resets = list(resp.meta.get("resets", []))
    if stall is not None:
        log, t_join = with_stall(log, profile, program, **stall)
        resets.append(t_join)
    return with_pull_backs(log, resets, plan.pull_back)


def with_stall(log, profile: dict, program: dict, *, voltage: float, at_stop: float, duration: float):
    """A last stroke of a sweep that runs into the front end stop, then a stall.

    The flow valve at `voltage` drives the ram from the sweep's start into the front
    stop; `at_stop` [s] after the stop it shuts (before the pressure reaches the relief
    setting, so all the oil went into the line and the actuator), and the trapped
    pressure is logged for `duration` [s]: it decays only by the leak (6.14). Returns
    the log with the stroke appended after a reset, and the reset time.
    """
    from imm_ident.sim import valve

    m = valve.ValveMachine.from_profile(profile)
    x0 = float(program.get("x_start", valve.DEFAULTS["flow_valve_sweep"]["x_start"]))
    vr = float(program.get("relief_voltage", valve.DEFAULTS["flow_valve_sweep"]["relief_voltage"]))
    rest = float(program.get("rest_time", valve.DEFAULTS["flow_valve_sweep"]["rest_time"]))
    rate = VALVE_SIM["sample_rate"]
    eps = 1e-6

    def run(t_off: float, t_end: float):
        t = np.array([0.0, rest - eps, rest, t_off - eps, t_off, t_end])
        vf = np.array([0.0, 0.0, voltage, voltage, 0.0, 0.0])
        return m.simulate(t, vf, np.full(t.size, vr), x0=x0, sample_rate=rate)

    probe = run(60.0, 61.0)
    t_stop = dict(probe.events).get("end_stop")
    if t_stop is None:
        raise SimulationError(f"the stall stroke at {voltage} V does not reach the front stop within 60 s")
    t_off = round((t_stop + at_stop) * rate) / rate
    seg = valve.response_to_log(run(t_off, t_off + duration), log.metadata)
    t_join = float(log["screw_position"].t[-1]) + 1.0 / rate
    chans = {}
    for name, ch in log.channels.items():
        extra = seg.channels[name]
        chans[name] = Channel(name, np.concatenate([ch.t, extra.t + t_join]), np.concatenate([ch.values, extra.values]),
                              ch.source, ch.unit)
    log.channels = chans
    return log, t_join


def with_rest(log, duration: float, zero: tuple[str, ...] = ("screw_velocity", "pump_speed", "pump_speed_setpoint", "motor_torque")):
    """The log with the machine at rest for `duration` [s] before it starts.

    The simulations start from rest (v = 0, pressures at zero gauge, pump stopped), so
    the rest is that state held: the channels `zero` (speeds, set-points, torque, a
    valve command) at zero, the others at their first value.
    """
    chans = {}
    for name, ch in log.channels.items():
        dt = float(ch.t[1] - ch.t[0])
        n = int(round(duration / dt))
        t_rest = np.arange(n) * dt
        still = 0.0 if name in zero else ch.values[0]
        chans[name] = Channel(name, np.concatenate([t_rest, ch.t + n * dt]), np.concatenate([np.full(n, still), ch.values]),
                              ch.source, ch.unit)
    log.channels = chans
    return log


def with_pull_backs(log, resets: list[float], pull_back: tuple[float, float] = PULL_BACK):
    """Insert the pull-back the simulator leaves out at each reset of a flow-valve sweep.

    At a reset the simulation jumps the ram back to the start (logs.md: the pull-back is
    not modelled). A machine takes time for it: here a smooth (cosine) stroke back over
    the `pull_back` time (`PULL_BACK` by default), the ram positive-velocity, the
    injection side on tank (its pressures decay to zero in a few ms), the flow valve at
    0 V; everything after is shifted by that time.
    """
    ref = log["screw_position"]
    t = ref.t
    dt = float(t[1] - t[0])
    pieces: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {n: [] for n in log.channels}
    shift = 0.0
    start = 0
    for tr in list(resets) + [None]:
        stop = t.size if tr is None else int(np.searchsorted(t, tr - 0.5 * dt))
        for name, ch in log.channels.items():
            pieces[name].append((ch.t[start:stop] + shift, ch.values[start:stop]))
        if tr is None:
            break
        x_a, x_b = float(ref.values[stop - 1]), float(ref.values[stop])
        n = int(round((pull_back[0] + abs(x_b - x_a) / pull_back[1]) / dt))
        s = np.arange(1, n + 1) / (n + 1)
        tt = t[stop - 1] + shift + np.arange(1, n + 1) * dt
        for name, ch in log.channels.items():
            last = float(ch.values[stop - 1])
            if name == "screw_position":
                v = x_a + (x_b - x_a) * 0.5 * (1.0 - np.cos(np.pi * s))
            elif name == "screw_velocity":
                v = (x_b - x_a) * 0.5 * np.pi * np.sin(np.pi * s) / (n * dt)
            elif name.endswith("_pressure"):
                v = last * np.exp(-(tt - tt[0] + dt) / 5e-3)
            else:  # valve commands: held (the flow valve is at 0 V here)
                v = np.full(n, last)
            pieces[name].append((tt, v))
        shift += n * dt
        start = stop
    log.channels = {
        name: Channel(name, np.concatenate([p[0] for p in ps]), np.concatenate([p[1] for p in ps]), log.channels[name].source,
                      log.channels[name].unit)
        for name, ps in pieces.items()
    }
    return log


def sensor_layer(plan: LogPlan) -> SensorLayer:
    base = SERVO_SENSORS if plan.machine == SERVO else VALVE_SENSORS
    return SensorLayer(sensors=base.sensors, rate=base.rate, jitter=base.jitter, drop=base.drop + plan.drop, tick=base.tick)


def units_of(plan: LogPlan) -> dict[str, str]:
    return SERVO_UNITS if plan.machine == SERVO else VALVE_UNITS


def measured_log(plan: LogPlan, profile: dict | None = None):
    """The log of one plan as the machine's controller records it (still SI in memory)."""
    profile = load_profile(plan.machine) if profile is None else profile
    return record_log(plan, simulate(plan, profile))


def record_log(plan: LogPlan, clean, *, layer: SensorLayer | None = None, seed: int | None = None,
               t0_ns: int | None = None, units: dict[str, str] | None = None):
    """`clean`, the plan's simulated response, through a sensor layer (the plan's unless
    `layer`; seed the plan's unless `seed`): the log as the controller exports it, in
    `units` (the plan's machine's unless given), starting at `t0_ns` (a bundled plan's
    slot of the test day unless given)."""
    log = measure(clean, sensor_layer(plan) if layer is None else layer, seed=plan.seed if seed is None else seed)
    log.metadata = plan.metadata
    log.t0_ns = T0_NS + T_STEP_NS * PLANS.index(plan) if t0_ns is None else t0_ns
    return export_ready(log, units_of(plan) if units is None else units)


def decimal_values(v_si: np.ndarray, unit_symbol: str, decimals: int) -> np.ndarray:
    """SI values that print, once converted to `unit_symbol`, with at most `decimals` decimals.

    The export value is rounded to the decimals (as the controller's export does); the
    SI value is then chosen, to the last bit, so that `write_log`'s own conversion gives
    exactly that decimal number back. Files stay short, and their bytes fixed.
    """
    from imm_ident.logs.units import from_si, lookup, to_si

    unit = lookup(unit_symbol)
    scale = 10.0**decimals
    y = np.rint(from_si(np.asarray(v_si, dtype=float), unit) * scale) / scale
    y[y == 0.0] = 0.0  # no "-0.0"
    v = np.asarray(to_si(y, unit), dtype=float)
    for _ in range(8):
        back = from_si(v, unit)
        bad = back != y
        if not bad.any():
            break
        v[bad] = np.nextafter(v[bad], np.where(back[bad] > y[bad], -np.inf, np.inf) * np.sign(unit.factor))
    return v


def export_ready(log, units: dict[str, str]):
    """The log with every channel rounded to its export unit's decimals (`DECIMALS`)."""
    chans = {}
    for name, ch in log.channels.items():
        sym = units.get(name)
        v = ch.values if sym is None else decimal_values(ch.values, sym, DECIMALS[sym])
        chans[name] = Channel(name, ch.t, v, ch.source, ch.unit)
    log.channels = chans
    return log


def write_plan(plan: LogPlan, log, out: Path, *, units: dict[str, str] | None = None) -> list[Path]:
    """Write the measured log of one plan (and its sidecars) under `out` in `units` (the
    plan's machine's unless given); the paths."""
    from imm_ident.logs import write_log

    units = units_of(plan) if units is None else units
    target = out / plan.path
    target.parent.mkdir(parents=True, exist_ok=True)
    if plan.vendor:
        return write_vendor_csv(log, target, plan)
    if plan.name.endswith(".csv"):
        write_log(target, log, units=units, **plan.csv)
    else:
        write_log(target, log, units=units)
    return [target]


# --- vendor-style CSV ---------------------------------------------------------------
#: Column names of a controller's trace export and how they map to canonical channels
#: (the paper's sign of n_p: negative when delivering; velocity positive forward).
VENDOR_COLUMNS = {
    "screw_position": ("Injection1.sv_rScrewPosition", "mm", 1.0),
    "screw_velocity": ("Injection1.sv_rScrewVelocity", "mm/s", -1.0),
    "cylinder_pressure": ("Injection1.sv_rActPressure", "bar", 1.0),
    "pump_pressure": ("Pump1.sv_rSystemPressure", "bar", 1.0),
    "melt_pressure": ("Injection1.sv_rMeltPressure", "bar", 1.0),
    "pump_speed": ("Pump1.sv_rCanRpm", "rpm", -1.0),
    "pump_speed_setpoint": ("Pump1.sv_rSetRpm", "rpm", -1.0),
    "motor_torque": ("Pump1.sv_rMotorTorque", "N m", -1.0),
    "melt_temperature": ("Nozzle1.sv_rActTemp", "degC", 1.0),
}


def _fmt(values: np.ndarray, decimals: int, decimal: str = ".") -> list[str]:
    text = [f"{v:.{decimals}f}" for v in values]
    text = ["0." + "0" * decimals if t.strip("-0.") == "" else t for t in text]  # no "-0.000"
    return [t.replace(".", decimal) for t in text] if decimal != "." else text


def zoh(ch_t: np.ndarray, ch_v: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Zero-order hold of a slower channel on the time stamps `t` (a PLC trace repeats it)."""
    i = np.searchsorted(ch_t, t, side="right") - 1
    return ch_v[np.clip(i, 0, ch_v.size - 1)]


def write_vendor_csv(log, target: Path, plan: LogPlan) -> list[Path]:
    """A trace export: one clock (time in ms), vendor column names, a channel map beside it."""
    from imm_ident.logs.units import from_si, lookup

    base = max(log.channels.values(), key=len)
    t = base.t
    cols: list[tuple[str, list[str]]] = [("Time", _fmt(t * 1e3, DECIMALS["ms"]))]
    mapping: dict[str, dict] = {}
    for name, (col, unit, scale) in VENDOR_COLUMNS.items():
        if name not in log.channels:
            continue
        ch = log.channels[name]
        v = ch.values if len(ch) == len(base) and np.array_equal(ch.t, t) else zoh(ch.t, ch.values, t)
        raw = from_si(v, lookup(unit)) * scale
        cols.append((col, _fmt(raw, DECIMALS[unit])))
        mapping[name] = {"source": col, "unit": unit} | ({"scale": -1} if scale < 0 else {})
    lines = [f"# {k}: {v}" for k, v in plan.metadata.items()]
    lines.append(",".join(c for c, _ in cols))
    for row in zip(*(v for _, v in cols)):
        lines.append(",".join(row))
    target.write_text("\n".join(lines) + "\n", encoding="utf-8")
    map_path = target.with_name(plan.stem + ".map.yaml")
    map_lines = [
        f"# Channel map of the trace export {target.name}: vendor column names, units,",
        "# and the controller's signs (pump speed and torque negative when delivering,",
        "# velocity positive while injecting).",
        "time: {source: Time, unit: ms}",
        "channels:",
    ]
    for name, m in mapping.items():
        extra = f", scale: {m['scale']}" if "scale" in m else ""
        map_lines.append(f"  {name}: {{source: \"{m['source']}\", unit: {m['unit']}{extra}}}")
    map_lines.append("metadata:")
    map_lines += [f"  {k}: {v}" for k, v in plan.metadata.items()]
    map_path.write_text("\n".join(map_lines) + "\n", encoding="utf-8")
    return [target, map_path]


CARD_BEGIN = "<!-- logs:begin (written by python -m datagen.bundled) -->"
CARD_END = "<!-- logs:end -->"


def log_rows(plan: LogPlan, log) -> str:
    """The dataset card's entry of one log: file, experiment, what it does, what it holds."""
    units = units_of(plan)
    chans = []
    for name, ch in log.channels.items():
        unit = units.get(name, "SI")
        rate = f", {ch.rate:.0f} Hz" if abs(ch.rate - 1000.0) > 5 else ""
        chans.append(f"`{name}` [{unit}{rate}]")
    fmt = "CSV" if plan.name.endswith(".csv") else "MCAP"
    if plan.vendor:
        fmt += f", vendor column names, channel map `{plan.stem}.map.yaml`"
    elif plan.csv.get("decimal") == ",":
        fmt += ", European dialect (`;` and decimal comma)"
    meta = ", ".join(f"{k}={v}" for k, v in plan.metadata.items() if k not in ("machine",))
    held = " (validation only)" if plan.validation else ""
    return (
        f"### `{plan.name}`{held}\n\n{plan.description}\n\n"
        f"- {fmt}; {meta}; {log.duration:.2f} s, seed {plan.seed}\n"
        f"- channels: {', '.join(chans)}\n"
    )


def update_card(card: Path, entries: list[str]) -> None:
    """Replace the generated section of a dataset card (the text between the markers)."""
    text = card.read_text(encoding="utf-8")
    head, rest = text.split(CARD_BEGIN, 1)
    _, tail = rest.split(CARD_END, 1)
    card.write_text(head + CARD_BEGIN + "\n\n" + "\n".join(entries) + "\n" + CARD_END + tail, encoding="utf-8")


def generate(out: Path = DATASETS, only: list[str] | None = None, verbose: bool = True) -> list[Path]:
    """Write the chosen logs (all by default) and each machine's `truth.yaml` under `out`.

    With all logs of a machine made, the generated section of its dataset card
    (`out/<machine>/README.md`, when there is one) is rewritten too.
    """
    chosen = [p for p in PLANS if only is None or p.name in only or str(p.path) in only]
    if only is not None and not chosen:
        raise SystemExit(f"no bundled log named {', '.join(only)} (see --list)")
    written: list[Path] = []
    profiles = {m: load_profile(m) for m in sorted({p.machine for p in chosen})}
    for machine in profiles:
        (out / machine).mkdir(parents=True, exist_ok=True)
        shutil.copyfile(truth_path(machine), out / machine / "truth.yaml")
        written.append(out / machine / "truth.yaml")
    entries: dict[str, list[str]] = {m: [] for m in profiles}
    for plan in chosen:
        log = measured_log(plan, profiles[plan.machine])
        paths = write_plan(plan, log, out)
        entries[plan.machine].append(log_rows(plan, log))
        written += paths
        if verbose:
            for p in paths:
                print(f"{p}  {p.stat().st_size / 1024:.0f} kB", file=sys.stderr)
    if only is None:
        for machine, rows in entries.items():
            card = out / machine / "README.md"
            if card.exists():
                update_card(card, rows)
    return written


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m datagen.bundled", description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=DATASETS, help="target directory (default: datasets/)")
    ap.add_argument("--only", nargs="+", help="file names of the logs to make (default: all)")
    ap.add_argument("--list", action="store_true", help="list the logs and exit")
    args = ap.parse_args(argv)
    if args.list:
        for p in PLANS:
            print(f"{p.path}\t{p.experiment}\t{p.description}")
        return 0
    generate(args.out, args.only)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
