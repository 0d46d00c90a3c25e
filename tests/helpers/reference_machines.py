"""Reference machines that are not the bundled ones, and their logs (issue 19).

The bundled machines are what the fitters were built on; a fitter is right when it is
right on a machine it has never seen. `large_servo_machine()` is the case at the top of
issue 19: a 300 t class servo-pump unit (50 mm screw, two 9e-3 m^2 cylinders, 600 kg
moving mass, a 63 cm^3/rev pump, Coulomb friction 2.6 kN), every other value sized for
that class from /work/shared/spec/machine-ranges.md. `dry_runs()` runs its dry runs on the
project's simulator under another controller tuning than the bundled datasets', with a
short standstill before each, and records them through a sensor layer of its own
(`recorded`). The builder is small on purpose: the zoo of issue 19 can take it over.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from ruamel.yaml import YAML

from imm_ident.sim.sensors import Sensor, SensorLayer, measure

ROOT = Path(__file__).resolve().parents[2]
BAR = 1.0e5
MM = 1.0e-3
MPA = 1.0e6


def _bundled_servo() -> dict:
    return YAML(typ="safe").load((ROOT / "examples" / "demo-servo-01.yaml").read_text())


def _set(profile: dict, path: str, value: float) -> None:
    node = profile
    *head, last = path.split(".")
    for k in head:
        node = node[k]
    node[last]["value"] = float(value)


def large_servo_machine() -> dict:
    """The larger servo machine of issue 19 as a plain profile dict (SI).

    Sizes (machine-ranges.md): 300 t class, screw 50 mm (section 2: 50-110 mm); intensification
    2 A_ci / A_screw = 0.018 / 1.96e-3 = 9.2 (section 3: 8-15); 63 cm^3/rev pump (section 3:
    25-200 for 100-300 t) giving 175 mm/s at 50 rev/s; moving mass 600 kg (section 4:
    30-500 kg screw-and-pistons, 600 with a heavy crosshead); Coulomb 2.6 kN = 1.6 % of the
    160 kN injection force at 175 bar (section 5: 1-5 %); viscous 6 kN s/m, 1 kN at
    175 mm/s (section 5: 1-5 %); eta_voln 0.87 at 200 bar (a worn pump, section 6 lower
    end), the supply line a long hose (beta0 0.5 GPa, section 7).
    """
    p = copy.deepcopy(_bundled_servo())
    p["machine"]["id"] = "large-servo-50"
    values = {
        "constants.screw_diameter": 0.050,
        "constants.cylinder_area": 9.0e-3,
        # 0.25 m stroke of A_ci plus 0.35 l of dead volume
        "constants.cylinder_volume_at_zero": 0.25 * 9.0e-3 + 0.35e-3,
        "constants.supply_line_volume": 2.5e-3,
        "constants.pump_displacement": 6.3e-5,
        "constants.moving_mass": 600.0,
        "constants.screw_dead_length": 0.010,
        "constants.wetted_length": 1.0,
        "constants.nozzle_area": 1.9635e-5,  # 5 mm bore
        "constants.valve_area": 1.2e-4,
        "friction.d_v": 6000.0,
        "friction.d_q": 12000.0,
        "friction.d_c": 2600.0,
        "friction.v_t0": 0.010,
        "pump.eta_vol0": 0.97,
        "pump.eta_voln": 0.87,
        "pump.inertia": 0.05,
        "pump.d_c_mot": 3.0,
        "pump.d_v_mot": 0.06,
        "pump.dead_time": 0.003,
        "oil.supply_line.beta0": 5.0e8,
    }
    for k, v in values.items():
        _set(p, k, v)
    return p


@dataclass(frozen=True)
class DryRun:
    """One dry-run program: a speed staircase and a pressure hold against the stop."""

    name: str
    rate: float  # logging rate [Hz]
    speed_positions: tuple[float, ...]  # [m], descending
    speed_profile: tuple[float, ...]  # u = -v_s [m/s]
    stop_pressures: tuple[float, ...] = (3 * MPA, 9 * MPA)  # held against the stop [Pa gauge]
    cylinder_offset: float = 0.0  # zero error of the cylinder-pressure transducer [Pa]
    seed: int = 1
    rest: float = 0.15  # standstill before the run [s] (issue 19: 0.15 s, half the bundled datasets')
    controller: dict = field(default_factory=dict)


#: Another controller than the bundled datasets' (stiffer speed loop, slower integral,
#: lower acceleration limit, sized for the larger pump and motor).
TUNING = {"kp_speed": 35.0, "ki_speed": 400.0, "accel_max": 2.0, "speed_max": 55.0, "torque_max": 450.0, "kp_pressure": 2.0e-6, "ki_pressure": 1.2e-4}

#: The three dry runs of issue 19: 250, 500 and 1000 Hz, other speeds and phases than the
#: bundled ones; the 500 Hz one with a +1 bar zero error on the cylinder pressure.
ISSUE_19 = (
    DryRun("dry_250Hz", 250.0, (0.24, 0.20, 0.14, 0.08), (0.008, 0.025, 0.06, 0.12), (2 * MPA, 8 * MPA), seed=11),
    DryRun("dry_500Hz_offset", 500.0, (0.24, 0.16, 0.09), (0.015, 0.045, 0.10), (4 * MPA, 12 * MPA), cylinder_offset=1.0 * BAR, seed=12),
    DryRun("dry_1000Hz", 1000.0, (0.24, 0.18, 0.10, 0.05), (0.03, 0.08, 0.15, 0.04), (3 * MPA, 14 * MPA), seed=13),
)

#: Standstill before each cushion test [s], as before the dry runs.
REST = 0.15


def sensors(rate: float, cylinder_offset: float = 0.0) -> SensorLayer:
    """This machine's controller: other transducers and clock phases than the bundled ones.

    A 0-250 bar cylinder transducer with 0.08 bar noise on a 16-bit input, a 0-250 bar pump
    transducer with 0.4 bar on 12 bits and a +0.4 bar zero error, a 2 um encoder, the
    drive's speed and torque over the fieldbus at half the base rate, delayed 1 ms.
    """
    return SensorLayer(
        sensors={
            "screw_position": Sensor(noise=1.0e-6, resolution=2.0e-6),
            "screw_velocity": Sensor(noise=0.3 * MM, resolution=0.01 * MM, phase=0.4e-3),
            "cylinder_pressure": Sensor(noise=0.08 * BAR, offset=cylinder_offset, span=(-5 * BAR, 250 * BAR), bits=16, phase=0.2e-3),
            "pump_pressure": Sensor(noise=0.4 * BAR, offset=0.4 * BAR, span=(-5 * BAR, 250 * BAR), bits=12),
            "pump_speed": Sensor(noise=0.4 / 60, resolution=0.1 / 60, rate=rate / 2, phase=1e-3),
            "pump_speed_setpoint": Sensor(nearest=True),
            "motor_torque": Sensor(noise=1.0, resolution=0.01, rate=rate / 2, phase=1e-3),
        },
        rate=rate,
        jitter=0.05 / rate,
        drop=("servo_valve_opening",),
        tick=1e-6,
    )


def dry_run_log(profile: dict, run: DryRun):
    """One dry run simulated, a standstill of `run.rest` put before it, and recorded."""
    from datagen.bundled import with_rest
    from imm_ident.sim import servo

    opts = {
        "dt_out": 1.0e-3, "h": 2.5e-4, "x_start": run.speed_positions[0],
        "speed_positions": run.speed_positions, "speed_profile": run.speed_profile,
        "packing_times": tuple(0.6 * k for k in range(len(run.stop_pressures))) + (0.6 * len(run.stop_pressures),),
        "packing_pressures": run.stop_pressures + (run.stop_pressures[-1],),
        **TUNING, **run.controller,
    }
    resp = servo.run_experiment(profile, "dry_run", options=opts)
    clean = servo.response_to_log(resp, {"experiment": "dry_run", "machine": profile["machine"]["id"]})
    if run.rest > 0:
        clean = with_rest(clean, run.rest)
    log = measure(clean, sensors(run.rate, run.cylinder_offset), seed=run.seed)
    log.metadata = {"experiment": "dry_run", "machine": profile["machine"]["id"]}
    log.path = Path(f"{run.name}.mcap")
    return log


#: Melt cushion tests (the paper's Fig. 9) of the same machine: (name, rate, cushion [m], seed).
CUSHIONS = (("cushion_small_500Hz", 500.0, 0.015, 21), ("cushion_large_1000Hz", 1000.0, 0.10, 22))


def cushion_log(profile: dict, name: str, rate: float, cushion: float, seed: int, ramp_time: float = 2.0):
    """One melt cushion test (nozzle shut, 170 bar hydraulic reached in `ramp_time` [s], PP),
    a standstill before it, recorded."""
    from datagen.bundled import with_rest
    from imm_ident.sim import servo

    opts = {"dt_out": 1.0e-3, "h": 2.5e-4, "cushion": cushion, "peak_pressure": 17 * MPA, "ramp_time": ramp_time, "hold_time": 0.5,
            **{k: v for k, v in TUNING.items() if k not in ("accel_max",)}}
    meta = {"experiment": "melt_cushion", "machine": profile["machine"]["id"], "polymer": "PP"}
    clean = servo.response_to_log(servo.run_experiment(profile, "melt_cushion", polymer="PP", options=opts), meta)
    log = measure(with_rest(clean, REST), sensors(rate), seed=seed)
    log.metadata = meta
    log.path = Path(f"{name}.mcap")
    return log


def cushions(profile: dict | None = None) -> list:
    """The melt cushion tests of `CUSHIONS` on `profile` (default: `large_servo_machine()`)."""
    profile = large_servo_machine() if profile is None else profile
    return [cushion_log(profile, *c) for c in CUSHIONS]


def dry_runs(profile: dict | None = None, runs: tuple[DryRun, ...] = ISSUE_19) -> list:
    """The dry runs of issue 19 on `profile` (default: `large_servo_machine()`)."""
    profile = large_servo_machine() if profile is None else profile
    return [dry_run_log(profile, r) for r in runs]


def write_logs(logs: list, folder: Path) -> list[Path]:
    """The logs written as MCAP (bar, mm, rpm, as a controller exports them) into `folder`."""
    from imm_ident.logs import write_log

    folder.mkdir(parents=True, exist_ok=True)
    units = {"screw_position": "mm", "screw_velocity": "mm/s", "cylinder_pressure": "bar", "pump_pressure": "bar", "pump_speed": "rpm", "pump_speed_setpoint": "rpm"}
    return [write_log(folder / Path(str(log.path)).name, log, units={k: v for k, v in units.items() if k in log}) for log in logs]


def write_profile(profile: dict, path: Path) -> Path:
    """`profile` as a YAML file the CLI reads."""
    from imm_ident.profile import write_profile as write

    write(path, profile)
    return path
