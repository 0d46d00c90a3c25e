"""From a solver's run to a `Response`, and from a `Response` to the machine's log.

`SolverRun` is what both solvers (`fast`, `reference`) hand over: the output grid, the
state and input columns of the kernel's layout (`_servo_layout.O_*`) and the events.
`build_response` adds what the machine's sensors and the experiment words need (drive torque
by eq. (10) rearranged, nozzle flow by eqs. (23)-(25), friction and total force,
phases); `response_to_log` writes the canonical channels through the one adapter,
`imm_ident.logs.from_response`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from imm_ident.models import friction as frictionm
from imm_ident.models import mold as moldm
from imm_ident.models import pump
from imm_ident.models.oil import AMBIENT_PRESSURE
from imm_ident.sim.response import Response
from imm_ident.sim.servo.machine import ServoMachine


@dataclass(frozen=True)
class SolverRun:
    """A solver's result on the output grid.

    t : output times [s]; out : (len(t), N_OUT) columns `_servo_layout.O_*` (state,
    inputs, stop and fill flags); events : first time [s] of each event by name; h : the
    fast solver's step [s]; nfev : the scipy solver's right-hand side evaluations.
    """

    t: np.ndarray
    out: np.ndarray
    events: dict[str, float] = field(default_factory=dict)
    h: float | None = None
    nfev: int | None = None


def build_response(m: ServoMachine, raw: SolverRun, meta: dict, controller) -> Response:
    """The `Response` of a run (SI, pressures absolute) of `m` under `controller` (None: a replay)."""
    from imm_ident.models import mechanics
    from imm_ident.sim import _servo_layout as k

    t = raw.t
    o = raw.out
    events = dict(raw.events)
    x, v, pci, pp, pac = (o[:, i] for i in range(5))
    n_p = o[:, k.O_NP]
    dn = o[:, k.O_DNP]
    eta_hm = m.eta_hm_at(pp - m.p0)
    tau = pump.drive_torque(dn, n_p, pp, m.p0, m.V_th, eta_hm, m.J_p, m.d_c_mot, m.d_v_mot)  # eq. (10) rearranged
    q_no = np.zeros_like(t)
    r_no = np.full_like(t, np.nan)
    if m.mold is not None:
        t_fe = events.get("fill_end", math.inf)
        x_fe = float(np.interp(t_fe, t, x)) if math.isfinite(t_fe) else m.x_sfe
        r_no = moldm.filling_resistance(x, t, t_fe, x_fe, m.r_no_x_at, m.r_fz, m.t_fz1, m.t_fz2)  # eq. (25)
        q_no = moldm.mold_flow(pac, m.p0, r_no, m.n, m.A_no)  # eq. (23)
    F_fr = frictionm.cylinder_friction(v, m.d_v, m.d_q, m.d_c, m.v_t0)
    if m.melt_model != "none":
        F_fr = F_fr + frictionm.screw_friction(v, x, m.d_s_tilde, m.l_0, m.A_ac, m.n)
    F_tot = mechanics.total_force(pac, pci, F_fr, m.A_ac, m.A_ci, m.p0)
    n_d = o[:, k.O_ND]
    if controller is None and np.all(np.isnan(n_d)):
        n_d = n_p.copy()
    signals = {
        "screw_position": x,
        "screw_velocity": v,
        "cylinder_pressure": pci,
        "pump_pressure": pp,
        "melt_pressure": pac,
        "pump_speed": n_p,
        "pump_speed_setpoint": n_d,
        "motor_torque": tau,
        "servo_valve_opening": o[:, k.O_XSV],
        "q_no": q_no,
        "r_no": r_no,
        "friction_force": F_fr,
        "total_force": F_tot,
        "at_stop": o[:, k.O_STOP],
    }
    if m.melt_model == "tait":
        signals["melt_temperature"] = np.full_like(t, m.T_ac)
    phases = []
    t_a, t_b = float(t[0]), float(t[-1])
    if controller is not None:
        t_sw = events.get("switch_over", math.inf if controller.switch_over != "none" else t_a)
        if t_sw > t_a:
            phases.append(("velocity_control", t_a, min(t_sw, t_b)))
        if t_sw < t_b:
            phases.append(("pressure_control", max(t_sw, t_a), t_b))
    if m.melt_model != "none":
        t_c = events.get("melt_contact", t_a if x[0] <= m.x_sf0 else math.inf)
        t_f = events.get("fill_end", math.inf)
        if t_c > t_a:
            phases.append(("approach", t_a, min(t_c, t_b)))
        if m.mold is not None:
            if t_c < t_b:
                phases.append(("filling", t_c, min(t_f, t_b)))
            if t_f < t_b:
                phases.append(("packing", t_f, t_b))
        elif t_c < t_b:
            phases.append(("compression", t_c, t_b))
    meta = dict(meta)
    for key in ("h", "nfev"):
        if getattr(raw, key) is not None:
            meta[key] = getattr(raw, key)
    return Response(t=t, signals=signals, events=events, phases=tuple(phases), meta=meta)


def gauge(response: Response, name: str) -> np.ndarray:
    """A pressure signal of `response` as gauge pressure [Pa] (absolute minus p0)."""
    return np.asarray(response[name]) - float(response.meta.get("p0", AMBIENT_PRESSURE))


PRESSURES = ("cylinder_pressure", "pump_pressure", "melt_pressure")
LOG_CHANNELS = {
    "screw_position": "m",
    "screw_velocity": "m/s",
    "cylinder_pressure": "Pa",
    "pump_pressure": "Pa",
    "melt_pressure": "Pa",
    "pump_speed": "rev/s",
    "pump_speed_setpoint": "rev/s",
    "motor_torque": "N m",
    "servo_valve_opening": "1",
    "melt_temperature": "K",
}


def response_to_log(response: Response, metadata: Mapping | None = None, *, channels=None):
    """The canonical `Log` of a servo-pump response (logs.md): SI, pressures GAUGE.

    Parameters
    ----------
    response : from `simulate`
    metadata : experiment words (experiment, machine, mold, polymer); defaults from the
        response's meta
    channels : names to include (default: every canonical channel the response has;
        melt_pressure only if asked for or the polymer is in the barrel)
    """
    from imm_ident.logs.from_response import response_to_log as adapt

    names = list(channels) if channels is not None else [n for n in LOG_CHANNELS if n in response.signals]
    if channels is None and (metadata or {}).get("polymer") is None and not response.meta.get("polymer"):
        names = [n for n in names if n != "melt_pressure"]
    return adapt(response, names, LOG_CHANNELS, pressures=PRESSURES, ambient_pressure=float(response.meta.get("p0", AMBIENT_PRESSURE)),
                 source="imm_ident.sim.servo", metadata=metadata)
