"""The drives and fitters of imm-ident, declared once (issue 14).

Everything that names a drive or a fitter takes it from here: the CLI's fitter names
(`imm-ident fit`), the recipe's fitter names and their order (`recipe.DEPENDS`), which
fit provides a profile key (the "missing" messages of `fitters.core.access`), the keys a
drive's simulator needs (`profile.check.REQUIRED`, `imm-ident init`), the experiments
`imm-ident simulate` runs, the output channels a validation compares, the replay and the
sensor presets of a drive. Adding a fitter is one module in `imm_ident/fitters/` and one
`Fitter` entry below (README, "Adding a fitter").

The table is data: classes and functions are named by dotted paths ("module:attr") and
imported only when used (`load`), so that `imm-ident --help` imports no fitter.

Key paths are dotted profile keys (profile.md): `friction.d_v`, `oil.supply_line.beta0`;
`*` stands for any polymer or mold id (`polymers.*.flow_index`, `molds.*.r_no_x`).
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any

__all__ = ["DRIVES", "FITTERS", "Drive", "Fitter", "depends", "drive", "drive_names", "fitter", "fitter_names",
           "key_matches", "load", "writers"]


@dataclass(frozen=True)
class Drive:
    """A machine type: its model, what it runs, what a validation compares.

    `simulate` runs one experiment of `experiments` on a profile and gives a `Log`
    (`commands.simulate`); `replay` is the drive's replay of a log's inputs
    (`imm_ident.replay`); `sensors` the bundled machines' sensor layer
    (`imm_ident.sim.presets`). `requires` are the keys the simulator needs, by section
    (`profile.check.missing_for_simulation`); `molds` says whether the model has the
    filling model of molds and polymers (their keys are then required too).
    """

    name: str  # machine.drive
    model: str  # the simulator's machine, built from a profile
    simulate: str  # (profile, experiment, *, mold, polymer, options) -> Log
    replay: str  # the drive's replay (imm_ident.replay)
    sensors: str  # the sensor layer `simulate --seed` records through
    experiments: tuple[str, ...]  # the kinds of logs.md `simulate` runs
    outputs: tuple[str, ...]  # output channels a replay is compared on (validation)
    state: tuple[str, ...]  # the initial state of a replay (pressures gauge)
    requires: dict[str, tuple[str, ...]]  # section -> keys the simulator needs
    molds: bool  # the model simulates molds and polymers (the filling model)
    source: str  # the seed the model follows


@dataclass(frozen=True)
class Fitter:
    """One fitter of one or more drives.

    `reads` are the profile keys it cannot do without in one of its modes (a missing
    one is a one-line ProfileError), `optional` those it takes where the profile has
    them (a default, a fallback or a term left out otherwise) or where some logs need
    them (the force balance (1) of a log without a melt sensor); `writes` the keys its
    result writes.
    `channels` are what each of its logs must carry, `optional_channels` what it takes
    where a log has it (or one of its modes needs it). `options` are the keyword
    arguments of the class (`-O KEY=VALUE`, recipe `options`). `depends` are the fits
    whose keys it reads: a recipe runs them first.
    """

    name: str  # the subsystem name of cli.md: `imm-ident fit NAME`
    drives: tuple[str, ...]
    implementation: str  # "module:Class", imported when the fitter is used
    experiments: tuple[str, ...]
    channels: tuple[str, ...]
    writes: tuple[str, ...]
    reads: tuple[str, ...] = ()
    optional: tuple[str, ...] = ()
    optional_channels: tuple[str, ...] = ()
    options: tuple[str, ...] = ()
    depends: tuple[str, ...] = ()
    summary: str = ""
    # per parameter, the experiment of logs.md (and its settings) that would inform it when
    # a fit leaves it weak or undetermined (`imm_ident.advice`; fields filled from the fit)
    advice: tuple[tuple[str, str], ...] = ()


_BULK = ("beta0", "beta1", "beta2")
_SERVO_CONSTANTS = ("screw_diameter", "cylinder_area", "cylinder_volume_at_zero", "supply_line_volume", "pump_displacement",
                    "moving_mass", "end_stop_position", "screw_dead_length", "wetted_length", "nozzle_area",
                    "valve_contraction", "valve_area", "ambient_pressure")
_VALVE_CONSTANTS = ("supply_pressure", "line_volume", "actuator_area", "actuator_volume_at_zero", "moving_mass",
                    "relief_pressure_max", "ambient_pressure")
_SERVO_FRICTION = tuple(f"friction.{k}" for k in ("d_v", "d_q", "d_c", "v_t0"))
_VALVE_FRICTION = ("friction.coulomb_force", "friction.breakaway_velocity")
_PUMP = tuple(f"pump.{k}" for k in ("eta_vol0", "eta_voln", "p_voln", "eta_hm", "inertia", "d_c_mot", "d_v_mot", "dead_time"))
_FLOW_VALVE = tuple(f"flow_valve.{k}" for k in ("dead_zone_voltage", "saturation_voltage", "flow_coefficient", "delay",
                                                "orifice_coefficient", "orifice_coefficient_packing", "leakage_coefficient"))
_RELIEF_VALVE = tuple(f"relief_valve.{k}" for k in ("calibration", "natural_frequency", "damping_ratio", "delay"))
_SWEEP_CHANNELS = ("flow_valve_voltage", "screw_position", "line_pressure", "cylinder_pressure")


def _keys(section: str, names: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(f"{section}.{n}" for n in names)


DRIVES: tuple[Drive, ...] = (
    Drive(
        name="servo_pump",
        model="imm_ident.sim.servo:ServoMachine",
        simulate="imm_ident.commands.simulate:simulate_servo",
        replay="imm_ident.replay.drives:ServoReplay",
        sensors="imm_ident.sim.presets:SERVO_SENSORS",
        experiments=("dry_run", "melt_cushion", "injection"),
        outputs=("screw_position", "screw_velocity", "cylinder_pressure", "pump_pressure", "melt_pressure", "motor_torque"),
        state=("screw_position", "screw_velocity", "cylinder_pressure", "pump_pressure", "melt_pressure"),
        requires={
            "constants": _SERVO_CONSTANTS,
            "friction": tuple(k.split(".", 1)[1] for k in _SERVO_FRICTION),
            "pump": tuple(k.split(".", 1)[1] for k in _PUMP),
            "oil": ("density", *(f"cylinder.{b}" for b in _BULK), *(f"supply_line.{b}" for b in _BULK),
                    "vapour_pressure_upper", "vapour_pressure_lower"),
        },
        molds=True,
        source="the paper, eqs. (1)-(25)",
    ),
    Drive(
        name="valve",
        model="imm_ident.sim.valve:ValveMachine",
        simulate="imm_ident.commands.simulate:simulate_valve",
        replay="imm_ident.replay.drives:ValveReplay",
        sensors="imm_ident.sim.presets:VALVE_SENSORS",
        experiments=("flow_valve_sweep", "relief_valve_steps", "injection"),
        outputs=("screw_position", "screw_velocity", "line_pressure", "cylinder_pressure"),
        state=("screw_position", "line_pressure", "cylinder_pressure"),
        requires={
            "constants": _VALVE_CONSTANTS,
            "flow_valve": tuple(k.split(".", 1)[1] for k in _FLOW_VALVE),
            "relief_valve": tuple(k.split(".", 1)[1] for k in _RELIEF_VALVE),
            "friction": tuple(k.split(".", 1)[1] for k in _VALVE_FRICTION),
            "oil": ("bulk_modulus",),
        },
        molds=False,
        source="the thesis, 6.1-6.20",
    ),
)

# in the order `imm-ident fit --help` and a recipe's error list them
FITTERS: tuple[Fitter, ...] = (
    Fitter(
        name="flow-valve",
        drives=("valve",),
        implementation="imm_ident.fitters.flow_valve:FlowValveFitter",
        experiments=("flow_valve_sweep",),
        channels=_SWEEP_CHANNELS,
        reads=_keys("constants", ("supply_pressure", "line_volume", "actuator_area", "actuator_volume_at_zero"))
        + ("oil.bulk_modulus",),
        optional=("flow_valve.leakage_coefficient",),
        writes=tuple(k for k in _FLOW_VALVE if k != "flow_valve.orifice_coefficient_packing"),
        options=("interpolation", "min_plateau", "rest_level"),
        summary="flow valve of the thesis (6.1-6.3, 6.13, 6.14): dead zone, saturation, K_v curve, delay, C_v, C_1",
        advice=(("dead_zone_voltage", "a flow_valve_sweep with more voltage levels, 0.1 V apart, around the dead zone"),
                ("saturation_voltage", "a flow_valve_sweep with more voltage levels, 0.2 V apart, up to 10 V"),
                ("delay", "a flow_valve_sweep whose voltage steps start from a moving ram (a step up from a level above the dead zone)"),
                ("orifice_coefficient", "a flow_valve_sweep with strokes held at 4 or more voltage levels above the dead zone"),
                ("leakage_coefficient", "a flow_valve_sweep with long holds (1 s or more) at 3 or more levels near the dead zone")),
    ),
    Fitter(
        name="relief-valve",
        drives=("valve",),
        implementation="imm_ident.fitters.relief_valve:ReliefValveFitter",
        experiments=("relief_valve_steps",),
        channels=("relief_valve_voltage", "line_pressure"),
        optional_channels=("cylinder_pressure", "flow_valve_voltage"),
        optional=("constants.relief_pressure_max", "constants.supply_pressure", "constants.line_volume", "oil.bulk_modulus",
                  "flow_valve.dead_zone_voltage", "flow_valve.saturation_voltage", "flow_valve.flow_coefficient"),
        writes=_RELIEF_VALVE,
        options=("min_plateau", "horizon", "rest_level"),
        summary="relief valve of the thesis (6.7-6.12): calibration curve and the pressure transient",
        advice=(("natural_frequency", "relief_valve_steps of 1-2 V each, 1 s per level, from 2 V to 10 V"),
                ("damping_ratio", "relief_valve_steps of 1-2 V each, 1 s per level, from 2 V to 10 V"),
                ("delay", "relief_valve_steps logged at 1 kHz or faster, each held 0.5 s or more")),
    ),
    Fitter(
        name="friction",
        drives=("servo_pump",),
        implementation="imm_ident.fitters.friction:FrictionFitter",
        experiments=("dry_run",),
        channels=("screw_position", "cylinder_pressure"),
        optional_channels=("screw_velocity", "pump_speed"),
        reads=("constants.cylinder_area", "constants.moving_mass"),
        optional=("constants.end_stop_position",),
        writes=_SERVO_FRICTION,
        options=("v_move", "outlier_sigma"),
        summary="cylinder friction of the paper, eq. (2), from dry runs",
        advice=(("d_c", "a dry_run with strokes at 2, 5 and 10 mm/s, where the Coulomb term of (2) dominates"),
                ("v_t0", "a dry_run with strokes at 2, 5 and 10 mm/s, the ramp of the Coulomb term of (2)"),
                ("d_v", "a dry_run with strokes at 5 or more speeds spread from 20 mm/s to the top speed"),
                ("d_q", "a dry_run with strokes at 5 or more speeds spread from 20 mm/s to the top speed, two of them above 120 mm/s")),
    ),
    Fitter(
        name="friction",
        drives=("valve",),
        implementation="imm_ident.fitters.friction_valve:ValveFrictionFitter",
        experiments=("flow_valve_sweep",),
        channels=_SWEEP_CHANNELS,
        reads=_keys("constants", ("actuator_area", "moving_mass", "supply_pressure", "line_volume", "actuator_volume_at_zero"))
        + ("oil.bulk_modulus",),
        optional=("flow_valve.delay",),
        writes=_VALVE_FRICTION,
        options=("min_plateau", "rest_level"),
        summary="Coulomb friction of the ram of the thesis (6.18), from flow-valve sweeps",
        advice=(("coulomb_force", "a flow_valve_sweep with strokes at 3 or more levels just above the dead zone (slow ram)"),
                ("breakaway_velocity", "a flow_valve_sweep with strokes at 3 or more levels just above the dead zone (slow ram)")),
    ),
    Fitter(
        name="pump",
        drives=("servo_pump",),
        implementation="imm_ident.fitters.pump:PumpFitter",
        experiments=("dry_run", "melt_cushion"),
        channels=("screw_position", "cylinder_pressure", "pump_pressure", "pump_speed", "motor_torque"),
        optional_channels=("screw_velocity", "servo_valve_opening", "pump_speed_setpoint"),
        reads=_keys("constants", ("cylinder_area", "cylinder_volume_at_zero", "supply_line_volume", "pump_displacement")),
        optional=("constants.ambient_pressure", "constants.end_stop_position", "constants.valve_contraction",
                  "constants.valve_area", "oil.density", "pump.p_voln", *(f"oil.cylinder.{b}" for b in _BULK),
                  *(f"oil.supply_line.{b}" for b in _BULK)),
        writes=_PUMP,
        options=("n_min", "n_still", "eta_hm_max_stderr", "lead_gain"),
        depends=("friction",),
        summary="pump and servo motor of the paper, eqs. (7)-(11): eta_vol, eta_hm, inertia, friction torque, dead time",
        advice=(("eta_vol0", "a dry_run with end-stop holds at 20 bar and below, the pump's leakage at low pressure"),
                ("eta_voln", "melt_cushion tests held 1 s or more at 3 pressures up to {p_top}"),
                ("p_voln", "melt_cushion tests held 1 s or more at 3 pressures up to {p_top}"),
                ("inertia", "a dry_run with speed steps at the acceleration limit (the torque of (10) in the steps)"),
                ("d_c_mot", "a dry_run with constant-speed strokes at 3 or more speeds, low and high"),
                ("d_v_mot", "a dry_run with constant-speed strokes at 3 or more speeds, low and high"),
                ("dead_time", "a dry_run with steps of the speed set point (pump_speed_setpoint logged)")),
    ),
    Fitter(
        name="bulk-modulus",
        drives=("servo_pump",),
        implementation="imm_ident.fitters.bulk_modulus:BulkModulusFitter",
        experiments=("melt_cushion", "dry_run"),
        channels=("screw_position",),
        optional_channels=("melt_pressure", "cylinder_pressure", "screw_velocity", "pump_pressure", "pump_speed",
                           "servo_valve_opening"),
        # the oil's modulus (dry runs): the volume balance of the pump fit; the polymer's
        # from a log without a melt sensor: the force balance (1) with the friction
        reads=_keys("constants", ("cylinder_area", "cylinder_volume_at_zero", "supply_line_volume", "pump_displacement",
                                  "moving_mass", "screw_diameter"))
        + _SERVO_FRICTION + ("pump.eta_vol0", "pump.eta_voln", "pump.p_voln"),
        optional=("constants.ambient_pressure", "constants.end_stop_position", "constants.screw_dead_length",
                  "constants.wetted_length", "constants.valve_contraction", "constants.valve_area", "oil.density",
                  "polymers.*.screw_friction", "polymers.*.flow_index", "polymers.*.screw_stiffness",
                  *(f"oil.cylinder.{b}" for b in _BULK)),
        writes=(*(f"polymers.*.bulk_modulus.{b}" for b in _BULK), "polymers.*.screw_stiffness",
                *(f"oil.supply_line.{b}" for b in _BULK)),
        options=("polymer", "t_block"),
        depends=("friction", "pump"),  # the oil's modulus uses the pump's eta_vol
        summary="bulk moduli of the paper, eq. (20): the polymer's from melt cushions, the supply line's oil from dry runs",
        advice=(("screw_stiffness", "two melt_cushion tests of {polymer} with different cushion lengths (about 20 and 90 mm of melt) to {p_top}"),),
    ),
    Fitter(
        name="flow-index",
        drives=("servo_pump",),
        implementation="imm_ident.fitters.flow_index:FlowIndexFitter",
        experiments=("injection",),
        channels=("screw_position",),
        optional_channels=("melt_pressure", "cylinder_pressure", "screw_velocity"),
        reads=("constants.screw_diameter", "constants.nozzle_area", "constants.screw_dead_length",
               *(f"polymers.*.bulk_modulus.{b}" for b in _BULK), "polymers.*.screw_stiffness"),
        optional=("constants.ambient_pressure", "constants.cylinder_area", "constants.moving_mass",
                  "constants.end_stop_position", "constants.wetted_length", *_SERVO_FRICTION, "polymers.*.screw_friction"),
        writes=("polymers.*.flow_index",),
        options=("polymer", "mold", "bin_width", "velocity_band", "compression_max", "min_speed_ratio", "window"),
        depends=("friction", "bulk-modulus"),
        summary="power-law flow index of the paper, eqs. (3), (23) and Remark 5, from injections at several speeds",
        advice=(("flow_index", "injections into {mold} at 2 or more speeds at least 4 times apart (say 20 % and 90 % of the top speed)"),),
    ),
    Fitter(
        name="filling",
        drives=("servo_pump",),
        implementation="imm_ident.fitters.filling:FillingFitter",
        experiments=("injection",),
        channels=("screw_position",),
        optional_channels=("melt_pressure", "cylinder_pressure", "screw_velocity"),
        reads=("constants.screw_diameter", "constants.nozzle_area", "constants.screw_dead_length",
               *(f"polymers.*.bulk_modulus.{b}" for b in _BULK), "polymers.*.screw_stiffness", "polymers.*.flow_index"),
        optional=("constants.ambient_pressure", "constants.cylinder_area", "constants.moving_mass",
                  "constants.end_stop_position", "constants.wetted_length", *_SERVO_FRICTION, "polymers.*.screw_friction",
                  "molds.*.polymer", "molds.*.pressure_limit"),
        writes=("molds.*.polymer", "molds.*.fill_start", "molds.*.fill_end", "molds.*.r_no_x", "molds.*.r_fz",
                "molds.*.t_fz1", "molds.*.t_fz2", "molds.*.pressure_limit"),
        options=("polymer", "mold", "mold_volume", "pressure_limit", "window", "tol"),
        depends=("friction", "pump", "bulk-modulus", "flow-index"),
        summary="a mold of the paper, eqs. (23)-(25): fill start and end, r_no(x), freezing r_fz, t_fz1, t_fz2",
        advice=(("fill_start", "an injection into {mold} at a constant slow speed from well behind the fill start, melt_pressure logged"),
                ("fill_end", "an injection into {mold} with switch-over by position past {fill_end}, melt_pressure logged"),
                *((k, "a packing test of {mold} (logs.md `injection`): filled as before, then packing at {p_pack}{p_pack_melt} "
                      "from {fill_end}, held 1 s or more")
                  for k in ("r_fz", "t_fz1", "t_fz2"))),
    ),
)


# ---- lookups ---------------------------------------------------------------------------
def drive_names() -> tuple[str, ...]:
    return tuple(d.name for d in DRIVES)


def drive(name: str) -> Drive:
    """The drive `name` (machine.drive); KeyError for another."""
    for d in DRIVES:
        if d.name == name:
            return d
    raise KeyError(name)


def fitter_names() -> tuple[str, ...]:
    """The fitter names, each once, in the registry's order."""
    return tuple(dict.fromkeys(f.name for f in FITTERS))


def fitter(name: str, drive: str | None = None) -> Fitter:
    """The entry of fitter `name` for `drive` (None: its first entry); KeyError when there
    is none (an unknown name, or a fitter the drive has not)."""
    for f in FITTERS:
        if f.name == name and (drive is None or drive in f.drives):
            return f
    raise KeyError(name)


def depends() -> dict[str, tuple[str, ...]]:
    """Fitter name -> the fitter names it needs first, over all its drives' entries."""
    out: dict[str, tuple[str, ...]] = {}
    for f in FITTERS:
        out[f.name] = tuple(dict.fromkeys(out.get(f.name, ()) + f.depends))
    return out


def key_matches(pattern: str, key: str) -> bool:
    """Whether the dotted `key` is the declared `pattern` (`*` any one id) or a section
    holding it (`polymers.PP` holds `polymers.*.flow_index`)."""
    p, k = pattern.split("."), key.split(".")
    return len(k) <= len(p) and all(a in ("*", b) for a, b in zip(p, k))


def writers(key: str, drive: str | None = None) -> tuple[str, ...]:
    """The names of the fitters (of `drive`, None: any) that write `key` or into it."""
    return tuple(dict.fromkeys(f.name for f in FITTERS if (drive is None or drive in f.drives)
                               and any(key_matches(w, key) for w in f.writes)))


def load(target: str) -> Any:
    """The object a dotted "module:attr" path names, imported now."""
    module, _, attr = target.partition(":")
    return getattr(importlib.import_module(module), attr)
