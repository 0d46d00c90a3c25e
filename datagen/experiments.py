"""What a zoo machine runs and how its controller records it.

Each machine gets the experiments of logs.md that its recipe fits (dry runs, melt
cushion tests, injections and packing tests per mold; flow-valve sweeps and
relief-valve steps), shaped at random within what such a test looks like on a real
machine: speed staircases with random speeds, plateau lengths and standstills, end-stop
holds at random pressure levels and hold times, packing programs sized from the mold,
voltage grids of random steps, pull-backs of random speed. The experiments are
`datagen.bundled.LogPlan`s, so the bundled datasets' machinery simulates them
(`datagen.bundled.simulate`: packing programs, standstills, stalls, pull-backs).

Each log is recorded through its own `SensorLayer` (`imm_ident.sim.sensors`): a base
rate of 100 Hz-2 kHz drawn per log, slower fieldbus channels, the machine's
transducers (spans chosen for its pressures, noise 0.5-3x the bundled sensors' per
full scale, ADC bits, encoder resolutions), a zero error on any transducer (the
machine's own, and now and then a drift in one log), and the units its controller
exports.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from datagen.machines import BAR, MM, Design, log_uniform, sig, uniform
from datagen.ranges import RANGES
from datagen import bundled as ds
from imm_ident.models.flow_valve import flow_coefficient
from imm_ident.models.relief_valve import relief_calibration
from imm_ident.sim.sensors import Sensor, SensorLayer

RPM = 1.0 / 60.0
MPA = 1.0e6
#: Full scales [Pa] of the pressure transducers a machine builder picks from (HYDAC
#: HDA 4000 and melt transducer series; 207 and 345 bar are 3000 and 5000 psi).
HYDRAULIC_FS = tuple(v * BAR for v in (100, 160, 207, 250, 345, 400, 600))
MELT_FS = tuple(v * BAR for v in (1500, 2000, 2500, 3000, 3500, 4000, 5000))
LOG_RATES = (100.0, 200.0, 250.0, 500.0, 1000.0, 2000.0)
RATE_WEIGHTS = (0.08, 0.1, 0.14, 0.26, 0.3, 0.12)


@dataclass(frozen=True)
class LogSpec:
    """One log of a zoo machine: its plan, its sensors, its seed and start time."""

    plan: ds.LogPlan
    layer: SensorLayer
    seed: int
    t0_ns: int
    #: the transducer zero errors of this log [SI], for the machine's card
    offsets: dict[str, float] = field(default_factory=dict)


def full_scale(choices: tuple[float, ...], need: float) -> float:
    """The smallest standard full scale at or above `need`."""
    return next((c for c in choices if c >= need), choices[-1])


def servo_controller(d: Design) -> dict:
    """The controller options every experiment of a servo machine runs with."""
    f = d.facts
    ctrl = {k: f[k] for k in ("kp_speed", "ki_speed", "kp_pressure", "ki_pressure", "kp_limit", "accel_max", "speed_min")}
    ctrl.update(speed_max=f["n_max"], torque_max=f["torque_max"], pressure_limit=sig(0.95 * f["system_pressure"], 3),
                dt_out=f["dt_out"], h=f["h"])
    return ctrl


# ---------------------------------------------------------------------------------------
# servo machine
# ---------------------------------------------------------------------------------------


def staircase(rng, speeds: list[float], x_start: float, room: float) -> tuple[tuple, tuple]:
    """Speed positions and speeds of a staircase: each speed held a random 0.3-1.0 s, the
    lengths scaled down together when the stroke `room` [m] is too short for them."""
    lengths = np.array([u * rng.uniform(0.3, 1.0) for u in speeds])
    lengths *= min(1.0, room / lengths.sum())
    pos = x_start - np.concatenate([[0.0], np.cumsum(lengths)[:-1]])
    return tuple(round(float(p), 5) for p in pos), tuple(sig(u, 3) for u in speeds)


def end_stop_holds(rng, p_sys: float, k: int) -> dict:
    levels = [sig(rng.uniform(0.08, 0.9) * p_sys, 2) for _ in range(k)]
    holds = np.cumsum([round(rng.uniform(0.3, 0.8), 2) for _ in range(k - 1)])
    return ds._steps(list(holds), levels) if k > 1 else {"packing_times": (0.0, round(rng.uniform(0.4, 0.8), 2)),
                                                          "packing_pressures": (levels[0], levels[0])}


def servo_plans(d: Design, rng: np.random.Generator, *, n_dry: int | None = None, dry_rest: float | None = None,
                dry_speeds: list[list[float]] | None = None) -> list[ds.LogPlan]:
    """The experiments of a servo machine: dry runs, melt cushion tests, per mold a slow
    and a fast injection with stepped packing, two packing tests and a validation shot."""
    f = d.facts
    ctrl = servo_controller(d)
    p_sys, v_max, stroke = f["system_pressure"], f["v_max"], f["stroke"]
    plans = []
    n_dry = n_dry or int(rng.integers(3, 6))
    u_lo = max(3.0 * MM, 0.02 * v_max)
    for i in range(n_dry + 1):
        x0 = round(stroke * rng.uniform(0.9, 0.98), 4)
        if dry_speeds is not None and i < len(dry_speeds):
            speeds = dry_speeds[i]
        elif i == 0:  # the slow staircase: the Coulomb term's transition
            speeds = list(rng.uniform(3.0, 6.0) * MM * 2.0 ** np.arange(int(rng.integers(3, 5))))
        else:
            speeds = [log_uniform(rng, u_lo, 0.95 * v_max) for _ in range(int(rng.integers(1, 4)))]
        pos, spd = staircase(rng, speeds, x0, 0.85 * x0)
        program = {"x_start": x0, "speed_positions": pos, "speed_profile": spd, **end_stop_holds(rng, p_sys, int(rng.integers(1, 5))), **ctrl}
        validation = i == n_dry
        plans.append(ds.LogPlan(
            d.name, f"dry_run_{i + 1}", "dry_run", program,
            ("Validation only: " if validation else "") + "Dry run at " + ", ".join(f"{u / MM:.0f}" for u in spd)
            + " mm/s to the end stop, then held at " + ", ".join(f"{p / BAR:.0f}" for p in program["packing_pressures"][::2]) + " bar.",
            validation=validation, rest=dry_rest if dry_rest is not None else round(rng.uniform(0.1, 0.5), 2),
        ))
    poly = d.polymer
    for tag, c in (("small", rng.uniform(0.05, 0.1)), ("large", rng.uniform(0.35, 0.5))):
        program = {"cushion": round(c * stroke, 4), "peak_pressure": sig(rng.uniform(0.75, 0.9) * p_sys, 2),
                   "ramp_time": round(rng.uniform(1.5, 2.5), 2), "hold_time": round(rng.uniform(0.3, 0.8), 2),
                   "approach_speed": sig(rng.uniform(0.005, 0.02), 2), **ctrl}
        plans.append(ds.LogPlan(d.name, f"melt_cushion_{tag}", "melt_cushion", program,
                                f"Melt cushion test, melt contact at {program['cushion'] / MM:.1f} mm, up to "
                                f"{program['peak_pressure'] / BAR:.0f} bar hydraulic.", polymer=poly,
                                rest=round(rng.uniform(0.1, 0.5), 2)))
    for mold in d.molds:
        plans += injection_plans(d, rng, mold, ctrl)
    return plans


def injection_plans(d: Design, rng: np.random.Generator, mold: str, ctrl: dict) -> list[ds.LogPlan]:
    f = d.facts
    p_sys, v_max = f["system_pressure"], f["v_max"]
    poly = d.polymer
    speeds = {"slow": rng.uniform(0.15, 0.3) * v_max, "fast": rng.uniform(0.75, 0.95) * v_max, "mid": rng.uniform(0.45, 0.6) * v_max}
    plans = []
    for kind in ("slow", "fast", "pack_slow", "pack_fast", "mid"):
        u = sig(speeds[kind.replace("pack_", "")], 3)
        if kind.startswith("pack"):
            high = sig(rng.uniform(0.8, 0.9) * p_sys, 2)
            base = sig(rng.uniform(0.25, 0.4) * p_sys, 2)
            packing = ({"pressure": base, "base": 1.0, "steps": ((0.0, high / base),)} if kind == "pack_slow"
                       else {"pressure": high, "base": 1.0, "steps": ()})
            text = f"packing test at {high / BAR:.0f} bar hydraulic"
        else:
            base = sig(rng.uniform(*((0.25, 0.4) if kind == "slow" else (0.4, 0.6))) * p_sys, 2)
            k1, k2 = rng.uniform(1.15, 1.3), rng.uniform(1.35, 1.6)
            k2 = min(k2, 0.9 * p_sys / base)
            k1 = min(k1, 0.5 * (1 + k2))
            t1, t2 = round(rng.uniform(0.04, 0.08), 3), round(rng.uniform(0.12, 0.2), 3)
            packing = {"pressure": base, "base": 1.0, "steps": ((t1, round(k1, 3)), (t2, round(k2, 3)))}
            text = f"packing at {base / BAR:.0f} bar, stepped up {t1 * 1e3:.0f} and {t2 * 1e3:.0f} ms after the fill end"
        packing.update(hold=round(rng.uniform(1.2, 1.8), 2), after=sig(rng.uniform(0.2, 0.35) * p_sys, 2))
        program = {"speed": u, "packing": packing, **ctrl}
        plans.append(ds.LogPlan(d.name, f"injection_{mold}_{kind}", "injection", program,
                                ("Validation only: " if kind == "mid" else "") + f"Injection into mold {mold} at {u / MM:.0f} mm/s; {text}.",
                                mold=mold, polymer=poly, validation=kind == "mid", rest=round(rng.uniform(0.1, 0.5), 2)))
    return plans


# ---------------------------------------------------------------------------------------
# valve machine
# ---------------------------------------------------------------------------------------


def valve_plans(d: Design, rng: np.random.Generator, *, grid_step: float | None = None, corners: bool = True) -> list[ds.LogPlan]:
    """Two fitted flow-valve sweeps (a grid of levels; levels close to the corners with a
    stall stroke, or with `corners=False` the grid again), a validation sweep,
    relief-valve steps at a low and a middle flow."""
    fv = d.profile["flow_valve"]
    dz, sat = fv["dead_zone_voltage"]["value"], fv["saturation_voltage"]["value"]
    stroke = d.facts["stroke"]
    shape = {"x_start": round(0.9 * stroke, 4), "x_end": round(0.1 * stroke, 4), "rest_time": round(rng.uniform(0.2, 0.5), 2),
             "plateau_time": round(rng.uniform(1.0, 2.0), 2), "min_plateau_time": round(rng.uniform(0.4, 0.8), 2),
             "stop_time": round(rng.uniform(0.2, 0.4), 2)}
    pull = (round(rng.uniform(0.15, 0.5), 2), round(rng.uniform(0.1, 0.3), 2))
    step = grid_step or float(rng.choice([0.25, 0.5, 0.5, 0.75, 1.0]))
    grid = [round(float(v), 3) for v in np.arange(step, 10.0 + 1e-9, step)]
    span = sat - dz
    fine = sorted({round(float(v), 2) for v in
                   [dz - 0.1, dz + 0.04 * span, dz + 0.1 * span, dz + 0.2 * span, dz + 0.35 * span, dz + 0.55 * span,
                    dz + 0.75 * span, sat - 0.08 * span, sat - 0.03 * span, sat + 0.02 * (10 - sat), min(10.0, sat + 0.3)]
                   if 0.0 < v <= 10.0})
    between = sorted({round(float(v), 2) for v in dz + span * rng.uniform(0.1, 0.95, 6)})
    stall = {"voltage": round(dz + rng.uniform(0.4, 0.7) * span, 2), "at_stop": stall_time(d, rng), "duration": round(rng.uniform(1.5, 3.0), 2)}
    if not corners:
        fine = grid
    plans = [
        ds.LogPlan(d.name, "flow_valve_sweep_1", "flow_valve_sweep", {"voltages": grid, **shape},
                   f"Flow-valve sweep in {step:g} V levels from {grid[0]:g} to {grid[-1]:g} V; 0 V and a pull-back between the strokes.",
                   pull_back=pull),
        ds.LogPlan(d.name, "flow_valve_sweep_2", "flow_valve_sweep", {"voltages": fine, **shape, "stall": stall},
                   f"Flow-valve sweep{', levels close to the corners' if corners else ' at'} ({', '.join(f'{v:g}' for v in fine)} V); then a stroke at "
                   f"{stall['voltage']:g} V into the front stop, shut {stall['at_stop'] * 1e3:.0f} ms after it, and the trapped pressure "
                   f"for {stall['duration']:g} s.", pull_back=pull),
        ds.LogPlan(d.name, "flow_valve_sweep_3", "flow_valve_sweep", {"voltages": between, **shape},
                   f"Validation only: a flow-valve sweep at {', '.join(f'{v:g}' for v in between)} V.", validation=True, pull_back=pull),
    ]
    for tag, share in (("low", rng.uniform(0.05, 0.15)), ("mid", rng.uniform(0.35, 0.6))):
        vf = round(dz + share * span, 2)
        volts = relief_voltages(d, rng, vf)
        step_time = round(max(rng.uniform(0.6, 1.5), settle_time(d)), 2)
        plans.append(ds.LogPlan(d.name, f"relief_valve_steps_{tag}", "relief_valve_steps",
                                {"flow_voltage": vf, "voltages": volts, "step_time": step_time, "x_start": round(0.2 * stroke, 4)},
                                f"Relief-valve steps with the flow valve at {vf:g} V: {len(volts)} steps from {volts[0]:g} to "
                                f"{volts[-1]:g} V, {step_time:g} s each.", rest=round(rng.uniform(0.1, 0.5), 2)))
    return plans


def settle_time(d: Design) -> float:
    """Time [s] the relief transient needs to settle to 2 % (4 / (zeta omega_n)), plus its delay."""
    rv = d.profile["relief_valve"]
    return 4.0 / (rv["damping_ratio"]["value"] * rv["natural_frequency"]["value"]) + rv["delay"]["value"]


def stall_time(d: Design, rng) -> float:
    """How long after the front stop the flow valve shuts: well before the trapped oil
    reaches the top relief setting (with_stall's assumption)."""
    c, fv = d.profile["constants"], d.profile["flow_valve"]
    q = d.facts["q_oil"] * 0.7
    volume = c["line_volume"]["value"] + c["actuator_volume_at_zero"]["value"]
    t_fill = c["relief_pressure_max"]["value"] * volume / (d.profile["oil"]["bulk_modulus"]["value"] * q)
    return round(min(rng.uniform(0.05, 0.12), 0.4 * t_fill), 3)


def relief_voltages(d: Design, rng, vf: float) -> list[float]:
    """Relief-valve command levels for a flow voltage: from the lowest calibration knot up
    to the setting the flow can still reach against the seal leak (thesis 6.1.4.1: 2 V
    cannot reach the higher pressures)."""
    c, fv, rv = d.profile["constants"], d.profile["flow_valve"], d.profile["relief_valve"]
    kv = fv["flow_coefficient"]
    K = float(flow_coefficient(vf, kv["x"], kv["y"], fv["dead_zone_voltage"]["value"], fv["saturation_voltage"]["value"], "linear"))
    C1, p_sup = fv["leakage_coefficient"]["value"], c["supply_pressure"]["value"]
    # K sqrt(p_sup - p) = C1 p: the highest pressure the flow holds
    p_max = ((-K**2 + math.sqrt(K**4 + 4 * C1**2 * K**2 * p_sup)) / (2 * C1**2)) if C1 > 0 else p_sup
    cal = rv["calibration"]
    v_hi = float(cal["x"][-1])
    vs = np.linspace(cal["x"][0], v_hi, 200)
    reach = vs[relief_calibration(vs, cal["x"], cal["y"], "linear") <= 0.8 * p_max]
    top = float(reach[-1]) if reach.size else float(cal["x"][0]) + 0.5
    k = int(rng.integers(6, 20))
    return [round(float(v), 3) for v in np.linspace(cal["x"][0], top, k)]


# ---------------------------------------------------------------------------------------
# sensors
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Transducers:
    """A machine's sensors (the base `Sensor` of each channel) and export units."""

    sensors: dict[str, Sensor]
    units: dict[str, str]
    full_scale: dict[str, float]
    zero: dict[str, float]  # the machine's zero errors [SI]


def zero_error(rng, scale: float, p: float = 0.35) -> float:
    """A transducer zero error: with probability p, +/-(0.2-1) % of `scale`."""
    if rng.random() >= p:
        return 0.0
    return float(rng.choice([-1.0, 1.0]) * uniform(rng, "zero_error") / 100 * scale)


def noise_factor(rng, base: float) -> float:
    n = RANGES["noise"]
    return float(np.clip(base * rng.uniform(0.8, 1.25), n.lo, n.hi))


def servo_transducers(d: Design, rng: np.random.Generator) -> Transducers:
    f = d.facts
    k = uniform(rng, "noise")
    fs_h = full_scale(HYDRAULIC_FS, 1.25 * f["system_pressure"])
    fs_m = full_scale(MELT_FS, 1.3 * f["specific_pressure"])
    t_fs = f["torque_max"]
    B = ds.SERVO_SENSORS.sensors
    pos_zero = float(rng.choice([-1.0, 1.0]) * uniform(rng, "position_zero") * MM) if rng.random() < 0.2 else 0.0
    zero = {"cylinder_pressure": zero_error(rng, fs_h), "pump_pressure": zero_error(rng, fs_h),
            "melt_pressure": zero_error(rng, fs_m), "motor_torque": zero_error(rng, t_fs, 0.2), "screw_position": pos_zero}
    sensors = {
        "screw_position": Sensor(resolution=float(rng.choice([1e-6, 2e-6, 5e-6])), offset=pos_zero),
        "screw_velocity": Sensor(noise=B["screw_velocity"].noise * noise_factor(rng, k), resolution=0.01 * MM),
        "cylinder_pressure": Sensor(noise=B["cylinder_pressure"].noise * fs_h / (250 * BAR) * noise_factor(rng, k),
                                    span=(-0.02 * fs_h, fs_h), bits=int(rng.choice([14, 16])), offset=zero["cylinder_pressure"]),
        "pump_pressure": Sensor(noise=B["pump_pressure"].noise * fs_h / (250 * BAR) * noise_factor(rng, k),
                                span=(-0.02 * fs_h, fs_h), bits=int(rng.choice([12, 14])), offset=zero["pump_pressure"]),
        "melt_pressure": Sensor(noise=B["melt_pressure"].noise * fs_m / (2500 * BAR) * noise_factor(rng, k),
                                span=(-0.02 * fs_m, fs_m), bits=16, offset=zero["melt_pressure"]),
        "pump_speed": Sensor(noise=B["pump_speed"].noise * noise_factor(rng, k), resolution=0.1 * RPM),
        "pump_speed_setpoint": Sensor(nearest=True),
        "motor_torque": Sensor(noise=B["motor_torque"].noise * t_fs / 180.0 * noise_factor(rng, k), resolution=0.01,
                               rate=float(rng.choice([250.0, 500.0, 1000.0])), phase=round(rng.uniform(0.0, 1.0), 1) * 1e-3,
                               offset=zero["motor_torque"]),
        "melt_temperature": Sensor(noise=0.3, resolution=0.1, rate=10.0, phase=20e-3),
    }
    pressure = str(rng.choice(["bar", "bar", "bar", "bar", "MPa", "psi"]))
    units = dict(ds.SERVO_UNITS)
    units.update({k: pressure for k in ("cylinder_pressure", "pump_pressure", "melt_pressure")})
    return Transducers(sensors, units, {"hydraulic": fs_h, "melt": fs_m}, zero)


def valve_transducers(d: Design, rng: np.random.Generator) -> Transducers:
    c = d.profile["constants"]
    k = uniform(rng, "noise")
    fs = full_scale(HYDRAULIC_FS, 1.1 * c["supply_pressure"]["value"])
    span_x = math.ceil(d.facts["stroke"] * 1.1 / 0.05) * 0.05
    B = ds.VALVE_SENSORS.sensors
    pos_zero = float(rng.choice([-1.0, 1.0]) * uniform(rng, "position_zero") * MM) if rng.random() < 0.2 else 0.0
    zero = {"line_pressure": zero_error(rng, fs), "cylinder_pressure": zero_error(rng, fs), "screw_position": pos_zero}
    noise_p = B["line_pressure"].noise * fs / (207 * BAR)
    bits = int(rng.choice([12, 14, 16]))
    sensors = {
        "screw_position": Sensor(noise=B["screw_position"].noise * noise_factor(rng, k), span=(0.0, span_x), bits=16, offset=pos_zero),
        "screw_velocity": Sensor(noise=B["screw_velocity"].noise * noise_factor(rng, k), resolution=0.01 * MM),
        "line_pressure": Sensor(noise=noise_p * noise_factor(rng, k), span=(-0.015 * fs, fs), bits=bits, offset=zero["line_pressure"]),
        "cylinder_pressure": Sensor(noise=noise_p * noise_factor(rng, k), span=(-0.015 * fs, fs), bits=bits, offset=zero["cylinder_pressure"]),
        "flow_valve_voltage": Sensor(hold=True),
        "relief_valve_voltage": Sensor(hold=True),
    }
    units = dict(ds.VALVE_UNITS)
    pressure = str(rng.choice(["bar", "bar", "psi", "MPa"]))
    units.update(line_pressure=pressure, cylinder_pressure=pressure)
    return Transducers(sensors, units, {"hydraulic": fs}, zero)


def log_layer(t: Transducers, rng: np.random.Generator, *, rate: float | None = None, drop: tuple[str, ...] = (),
              drift: dict[str, float] | None = None, slow: tuple[str, ...] = ("motor_torque",)) -> tuple[SensorLayer, dict[str, float]]:
    """One log's sensor layer: its base rate, the machine's sensors, and now and then (or
    as `drift` says) a further zero error on one pressure transducer; the log's offsets."""
    rate = float(rng.choice(LOG_RATES, p=RATE_WEIGHTS)) if rate is None else rate
    sensors = dict(t.sensors)
    if drift is None:
        drift = {}
        if rng.random() < 0.2:
            name = str(rng.choice([n for n in sensors if n.endswith("_pressure")]))
            scale = t.full_scale["melt" if name == "melt_pressure" else "hydraulic"]
            drift[name] = float(rng.choice([-1.0, 1.0]) * uniform(rng, "zero_error") / 100 * scale)
    for name, extra in drift.items():
        sensors[name] = replace(sensors[name], offset=sensors[name].offset + extra)
    for name in slow:  # a fieldbus channel is never faster than the log
        s = sensors.get(name)
        if s is not None and s.rate is not None and s.rate > rate:
            sensors[name] = replace(s, rate=None, phase=0.0)
    jitter = min(rng.uniform(5e-6, 30e-6), 0.05 / rate)
    layer = SensorLayer(sensors=sensors, rate=rate, jitter=jitter, drop=drop + ("servo_valve_opening",), tick=1e-6)
    offsets = {n: s.offset for n, s in sensors.items() if s.offset}
    return layer, offsets
