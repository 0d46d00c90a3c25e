"""A flow-valve sweep log on one grid: zero-corrected pressures, ram velocity, plateaus, steps.

The first step of every valve-machine fit on `flow_valve_sweep` logs (logs.md; thesis
6.1.3): the flow-valve fit, the valve friction fit and the leakage estimate all start
from a `SweepData`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from imm_ident.fitters import segments as seg
from imm_ident.fitters.core import access
from imm_ident.fitters.core.valve_logs import initial_rest, on_common_grid, rest_zero


@dataclass(frozen=True)
class LineConstants:
    """The constants of the flow balance of line and actuator (6.5, 6.14 of the thesis)."""

    p_sup: float  # supply pressure, gauge [Pa]
    V_l: float  # line volume [m^3]
    A_a: float  # actuator area [m^2]
    V_a0: float  # actuator volume at x = 0 [m^3]
    beta: float  # oil bulk modulus [Pa]

    @classmethod
    def read(cls, profile: dict, needed_by: str) -> "LineConstants":
        """From the profile's constants and oil.bulk_modulus (a ProfileError naming a missing one)."""
        return cls(
            p_sup=access.constant(profile, "supply_pressure", needed_by),
            V_l=access.constant(profile, "line_volume", needed_by),
            A_a=access.constant(profile, "actuator_area", needed_by),
            V_a0=access.constant(profile, "actuator_volume_at_zero", needed_by),
            beta=access.value(profile, "oil.bulk_modulus", needed_by=needed_by),
        )

    #: the profile keys `read` takes
    KEYS = ("constants.supply_pressure", "constants.line_volume", "constants.actuator_area",
            "constants.actuator_volume_at_zero", "oil.bulk_modulus")


@dataclass
class SweepData:
    """One sweep log, on one grid, with its plateaus and steps."""

    name: str
    t: np.ndarray
    V: np.ndarray
    x: np.ndarray
    p_l: np.ndarray  # gauge, offset removed [Pa]
    p_a: np.ndarray
    v: np.ndarray  # ram velocity [m/s]
    plateaus: list[seg.Plateau]
    steps: list[seg.Step]
    offsets: dict[str, float] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    v_meas: np.ndarray | None = None  # the logged screw_velocity, when there is one [m/s]


def load_sweep(log: Any, *, p_limit: float, rest_level: float = 0.5, min_plateau: float = 0.3, window: float = 0.02) -> SweepData:
    """Resample a sweep, remove the pressure sensors' zero offsets, find plateaus and steps.

    Parameters
    ----------
    log : a flow_valve_sweep log
    p_limit : the largest believable zero error [Pa] (`core.valve_logs.ZERO_LIMIT` of the supply pressure)
    rest_level : flow-valve voltages up to this are the valve shut [V]
    min_plateau : shortest voltage plateau [s]
    window : of the ram velocity's sliding line [s]
    """
    names = ["flow_valve_voltage", "screw_position", "line_pressure", "cylinder_pressure"]
    if "screw_velocity" in log:
        names.append("screw_velocity")
    t, d = on_common_grid(log, names)
    V = d["flow_valve_voltage"]
    rest = initial_rest(t, V, rest_level)
    offsets, notes = {}, []
    for ch in ("line_pressure", "cylinder_pressure"):
        zero = rest_zero(d[ch], rest, p_limit)
        offsets[ch] = zero.value
        if zero.note and zero.note not in notes:
            notes.append(zero.note)
    p_l = d["line_pressure"] - offsets["line_pressure"]
    p_a = d["cylinder_pressure"] - offsets["cylinder_pressure"]
    x = d["screw_position"]
    v = seg.local_slope(t, x, window)
    pls = seg.find_plateaus(t, V, min_duration=min_plateau)
    steps = seg.find_steps(t, V, min_duration=min_plateau)
    return SweepData(log.name, t, V, x, p_l, p_a, v, pls, steps, offsets, notes, d.get("screw_velocity"))
