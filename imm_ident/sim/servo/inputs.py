"""What a servo-pump simulation starts from: logged inputs to replay, the initial state.

`ReplayInputs` holds a log's pump speed (measured, or the set point the inverter follows
delayed by t_dt) and servo-valve opening on their own time bases; `as_replay` takes a
`Log`, a mapping of (t, values) pairs or a `ReplayInputs`. `initial_state` checks and
completes the state (x_s, v_s, p_ci, p_p, p_ac) the run starts in.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.sim.servo.machine import ServoMachine


@dataclass(frozen=True)
class ReplayInputs:
    """Logged inputs: pump speed [rev/s] (measured, or set point to be delayed by t_dt),
    valve opening [1], and the initial state, on their own time bases [s]."""

    t_speed: np.ndarray
    speed: np.ndarray
    speed_is_setpoint: bool = False
    t_valve: np.ndarray | None = None
    valve: np.ndarray | None = None
    x0: dict = field(default_factory=dict)
    t_start: float | None = None
    t_stop: float | None = None

    @classmethod
    def from_log(cls, log, *, use: str = "measured") -> "ReplayInputs":
        """Inputs of a `Log` (gauge pressures): pump_speed (or pump_speed_setpoint with
        `use='setpoint'` or when the measured speed is absent), servo_valve_opening."""
        if use not in ("measured", "setpoint"):
            raise BadInput(f"replay input '{use}' is not 'measured' or 'setpoint'")
        name = "pump_speed" if (use == "measured" and "pump_speed" in log) else "pump_speed_setpoint"
        if name not in log:
            log.require("pump_speed", needed_by="servo-pump replay")
        ch = log[name]
        x0: dict[str, float] = {}
        for key in ("screw_position", "screw_velocity", "cylinder_pressure", "pump_pressure", "melt_pressure"):
            if key in log and len(log[key]):
                x0[key] = float(log[key].at(np.array([ch.t[0]]))[0])
        tv = vv = None
        if "servo_valve_opening" in log:
            tv, vv = log["servo_valve_opening"].t, log["servo_valve_opening"].values
        return cls(ch.t, ch.values, name == "pump_speed_setpoint", tv, vv, x0, float(ch.t[0]), float(ch.t[-1]))



def initial_state(m: ServoMachine, x0: Mapping | None, default_x: float) -> np.ndarray:
    x0 = dict(x0 or {})
    y = np.array(
        [
            x0.get("screw_position", default_x),
            x0.get("screw_velocity", 0.0),
            x0.get("cylinder_pressure", 0.0) + m.p0,
            x0.get("pump_pressure", x0.get("cylinder_pressure", 0.0)) + m.p0,
            x0.get("melt_pressure", 0.0) + m.p0,
        ],
        dtype=float,
    )
    if not np.all(np.isfinite(y)):
        raise BadInput(f"initial state is not finite: {y.tolist()}")
    if m.x_stop - 1e-3 <= y[0] < m.x_stop:
        y[0] = m.x_stop  # a measured start a little in front of the stop: sensor noise
    if y[0] < m.x_stop - 1e-9:
        raise BadInput(f"initial screw position {y[0]:.6g} m lies in front of the end stop ({m.x_stop} m)")
    if y[0] >= m.V_ci0 / m.A_ci:
        raise BadInput(f"initial screw position {y[0]:.6g} m is beyond the cylinder stroke ({m.V_ci0 / m.A_ci:.4g} m)")
    if m.melt_model == "none" or y[0] > m.x_sf0:
        y[4] = m.p0  # decompressed melt, eq. (22)
    return y



def as_replay(inputs) -> ReplayInputs:
    """`inputs` of `simulate` as `ReplayInputs`."""
    if isinstance(inputs, ReplayInputs):
        return inputs
    if isinstance(inputs, Mapping):
        if "pump_speed" in inputs:
            t, n = inputs["pump_speed"]
            setp = False
        elif "pump_speed_setpoint" in inputs:
            t, n = inputs["pump_speed_setpoint"]
            setp = True
        else:
            raise BadInput("replay inputs need 'pump_speed' or 'pump_speed_setpoint'")
        tv = vv = None
        if "servo_valve_opening" in inputs:
            tv, vv = (np.asarray(a, dtype=float) for a in inputs["servo_valve_opening"])
        t = np.asarray(t, dtype=float)
        return ReplayInputs(t, np.asarray(n, dtype=float), setp, tv, vv, dict(inputs.get("x0", {})), float(t[0]), float(t[-1]))
    if hasattr(inputs, "channels"):
        return ReplayInputs.from_log(inputs)
    raise BadInput(f"cannot use {type(inputs).__name__} as replay inputs")


def valve_arrays(replay: ReplayInputs | None) -> tuple[np.ndarray, np.ndarray]:
    """(t, opening) of the servo valve, checked to lie in 0..1; fully open without a log of it."""
    if replay is None or replay.t_valve is None:
        return np.array([0.0]), np.array([1.0])
    v = np.asarray(replay.valve, dtype=float)
    if np.any(v < -1e-9) or np.any(v > 1 + 1e-9):
        raise BadInput("servo_valve_opening outside 0..1")
    return np.asarray(replay.t_valve, dtype=float), np.clip(v, 0.0, 1.0)
