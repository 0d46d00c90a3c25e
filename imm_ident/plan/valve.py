"""The valve machine's parameters for a plan (the thesis, 6.1-6.20), and its candidates.

The fitted values: the flow valve's dead zone, saturation, K_v curve (each knot past the
dead zone's), delay, orifice and leakage coefficients; the relief valve's calibration
curve (each knot), natural frequency, damping ratio and delay; the ram's Coulomb force
and breakaway velocity. Where the profile has none, the nominal values of
`nominal.yaml` (`valve:`) stand in, as for the servo machine.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np

from imm_ident.plan.operating import OperatingPoint, Parameter, _curve, _limits, _nominal, _scalar, get_value

DRIVE = "valve"
SCALARS = ("flow_valve.dead_zone_voltage", "flow_valve.saturation_voltage", "flow_valve.delay",
           "flow_valve.orifice_coefficient", "flow_valve.leakage_coefficient", "flow_valve.orifice_coefficient_packing",
           "relief_valve.natural_frequency", "relief_valve.damping_ratio", "relief_valve.delay",
           "friction.coulomb_force", "friction.breakaway_velocity")
#: the nominal K_v curve's knots, as shares of the open range from the dead zone
KV_KNOTS = (0.0, 0.25, 0.5, 0.75, 1.0)
#: the nominal relief calibration: command [V] -> share of relief_pressure_max
RELIEF_KNOTS = ((0.8, 0.05), (5.0, 0.5), (9.9, 1.0))
#: the ram's speed at full opening against the supply pressure that sets the nominal K_v [m/s]
RAM_SPEED = 0.1


def share_base(of: str, profile: Mapping) -> float:
    c = lambda name: float(get_value(profile, f"constants.{name}"))  # noqa: E731
    k_max = c("actuator_area") * RAM_SPEED / math.sqrt(c("supply_pressure"))  # 6.13 at full opening
    return {
        "k_max": k_max,
        "leak": k_max * math.sqrt(c("supply_pressure")) / c("supply_pressure"),
        "relief": c("relief_pressure_max"),
        "force": c("actuator_area") * c("supply_pressure"),
    }[of]


def valve_parameters(prof: dict, assumed: dict) -> tuple[list[Parameter], list[str]]:
    lim = _limits(DRIVE, prof, {})
    params: list[Parameter] = []
    for key in SCALARS:
        p = _scalar(DRIVE, prof, key, lim, assumed)
        if p is not None:
            params.append(p)
    dz = get_value(prof, "flow_valve.dead_zone_voltage")
    sat = get_value(prof, "flow_valve.saturation_voltage")
    k_max = share_base("k_max", prof)
    kv = _curve(DRIVE, prof, "flow_valve.flow_coefficient", "flow_valve.flow_coefficient",
                [dz + s * (sat - dz) for s in KV_KNOTS], [s * k_max for s in KV_KNOTS], "V", "m^3 s^-1 Pa^-0.5",
                assumed, _nominal(DRIVE, "flow_valve.flow_coefficient")["source"])
    params += [p for p in kv if p.value != 0.0]  # the knot at the dead zone is zero by (6.13): not a parameter
    p_max = share_base("relief", prof)
    params += _curve(DRIVE, prof, "relief_valve.calibration", "relief_valve.calibration", [v for v, _ in RELIEF_KNOTS],
                     [s * p_max for _, s in RELIEF_KNOTS], "V", "Pa", assumed,
                     _nominal(DRIVE, "relief_valve.calibration")["source"])
    return params, []


def valve_candidates(op: OperatingPoint) -> list:
    """Flow-valve staircases and relief-valve steps within the limits (candidates module doc)."""
    from imm_ident.plan.candidates import Candidate, overhead

    lim = op.limits
    prof = op.profile
    v_top = min(10.0, lim["flow_voltage_max"])
    dz = get_value(prof, "flow_valve.dead_zone_voltage")
    sat = get_value(prof, "flow_valve.saturation_voltage")
    span = sat - dz
    stroke = lim["stroke"]
    shape = {"x_start": round(stroke, 4), "x_end": round(0.1 * stroke, 4), "rest_time": 0.3, "plateau_time": 1.5,
             "min_plateau_time": 0.6, "stop_time": 0.3}
    grids = {
        "coarse": np.arange(1.0, v_top + 1e-9, 1.0),
        "dead_zone": np.arange(max(0.1, dz - 0.45), min(v_top, dz + 1.2), 0.15),
        "saturation": np.arange(max(dz, sat - 1.2), min(v_top, sat + 0.6) + 1e-9, 0.15),
        "middle": dz + span * np.array([0.1, 0.3, 0.5, 0.7, 0.9]),
    }
    out = []
    for tag, volts in grids.items():
        volts = [round(float(v), 2) for v in volts if 0.0 < v <= v_top]
        if not volts:
            continue
        run = len(volts) * (0.3 + 1.5 + 0.3)
        out.append(Candidate(
            f"flow_valve_sweep_{tag}", "flow_valve_sweep", {"voltages": volts, **shape}, 
            {"flow-valve voltages": ", ".join(f"{v:g}" for v in volts) + " V", "plateau time": "up to 1.5 s (as the stroke allows)",
             "rest and stop at 0 V": "0.3 s each", "stroke": f"{shape['x_start'] * 1e3:.0f} -> {shape['x_end'] * 1e3:.0f} mm",
             "relief valve": "10 V (wide open)"},
            run, run + overhead(DRIVE, "flow_valve_sweep"),
            description=f"flow-valve sweep, {len(volts)} levels {volts[0]:g}-{volts[-1]:g} V, ram into open air",
        ))
    cal = prof["relief_valve"]["calibration"]
    r_top = min(lim["relief_voltage_max"], float(cal["x"][-1]))
    for share in (0.1, 0.5):
        vf = round(dz + share * span, 2)
        volts = [round(float(v), 3) for v in np.linspace(float(cal["x"][0]), r_top, 12)]
        opts = {"flow_voltage": vf, "voltages": volts, "step_time": 1.0, "x_start": round(0.2 * stroke, 4)}
        run = (len(volts) + 1) * 1.0
        out.append(Candidate(
            f"relief_valve_steps_{vf:g}V", "relief_valve_steps", opts,
            {"flow-valve voltage": f"{vf:g} V", "relief-valve voltages": ", ".join(f"{v:g}" for v in volts) + " V",
             "step time": "1.0 s", "ram against the solid mold at": f"{opts['x_start'] * 1e3:.0f} mm"},
            run, run + overhead(DRIVE, "relief_valve_steps"),
            description=f"relief-valve steps {volts[0]:g}-{volts[-1]:g} V with the flow valve at {vf:g} V",
        ))
    return out
