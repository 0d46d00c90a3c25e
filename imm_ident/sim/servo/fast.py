"""The servo-pump simulation on the compiled kernel (`imm_ident.sim.servo_kernel`).

`pack_parameters` fills the kernel's parameter vector from the table of
`imm_ident.sim._servo_layout.PARAMETERS` with `kernel_values` (the machine's fields and
what the kernel needs derived from them); `run_fast` integrates with fixed ROS2 steps of
h (H_DEFAULT under a controller, H_REPLAY in a replay) and exact event location.
"""

from __future__ import annotations

import math
from dataclasses import fields
from typing import Any

import numpy as np

from imm_ident.errors import SimulationError
from imm_ident.models import oil
from imm_ident.sim.servo.inputs import valve_arrays
from imm_ident.sim.servo.machine import DP_REG, P_FLOOR, V_REG, ServoMachine
from imm_ident.sim.servo.output import SolverRun

# Step length of the fast solver: 0.5 ms under a controller (the datasets ask for 0.25 ms),
# 1 ms in a replay of logged inputs (validation); the finite-difference Jacobian is
# refreshed every JAC_EVERY steps under a controller and every JAC_AGE of simulated
# time in a replay (4 steps of 1 ms).
# docs/models-servo.md ("Speed and accuracy") gives the accuracy of both against a tight
# reference.
H_DEFAULT = 5.0e-4
H_REPLAY = 1.0e-3
JAC_AGE = 4.0e-3
JAC_EVERY = 8


def kernel_values(m: ServoMachine, *, dp_reg: float = DP_REG, v_reg: float = V_REG) -> dict[str, Any]:
    """The values the kernel's parameter table (`_servo_layout.PARAMETERS`) names: the
    machine's fields and what the kernel needs derived from them, SI."""
    from imm_ident.sim._servo_rhs import liquid_inverse_constants

    tait = m.melt_model == "tait"
    values: dict[str, Any] = {f.name: getattr(m, f.name) for f in fields(m)}
    values.update(
        rho_tank=float(m.oil_p(m.p0)[0]),  # tank at p_t = p0, eq. (7)
        melt_code={"none": 0.0, "polynomial": 1.0, "tait": 2.0}[m.melt_model],
        tait_b=m.tait[:9] if tait else np.zeros(9),
        tait_c1=m.tait[9] if tait else 0.0,
        mold_code=1.0 if m.mold is not None else 0.0,
        x_sf0_kernel=m.x_sf0 if math.isfinite(m.x_sf0) else 1.0e9,
        x_sfe_kernel=m.x_sfe if math.isfinite(m.x_sfe) else -1.0e9,
        dp_reg=dp_reg,
        v_reg=v_reg,
        p_floor=P_FLOOR,
        rho_upper_ci=float(oil.density(m.p_vap_u, m.rho0, *m.beta_ci, m.p0)),
        rho_upper_p=float(oil.density(m.p_vap_u, m.rho0, *m.beta_p, m.p0)),
        liquid_ci=liquid_inverse_constants(*m.beta_ci, m.p0),
        liquid_p=liquid_inverse_constants(*m.beta_p, m.p0),
        inv_n=1.0 / m.n,
        friction_exponent=0.5 * (m.n - 1.0),
    )
    return values


def pack_parameters(m: ServoMachine, *, dp_reg: float = DP_REG, v_reg: float = V_REG) -> tuple[np.ndarray, ...]:
    """(P, rx, ry, rm, ex, ey, em): the kernel's parameter vector and curve knots."""
    from imm_ident.sim._servo_layout import PARAMETERS

    P = PARAMETERS.pack(kernel_values(m, dp_reg=dp_reg, v_reg=v_reg))
    if m.r_no_x is not None:
        rx, ry, rm = m.r_no_x_knots
    else:
        rx, ry, rm = np.zeros(1), np.ones(1), np.full(1, np.nan)
    ex, ey, em = m.eta_hm_knots
    return P, rx, ry, rm, ex, ey, em



_SCALE = np.array([1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e5])  # x [m], v [m/s], masses [kg], p_ac [Pa]


def run_fast(m, replay, controller, y0, t0, n_out, dt_out, h, dp_reg, v_reg, jac_every) -> SolverRun:
    """`simulate` on the compiled kernel, from y0 at t0 over n_out samples of dt_out."""
    from imm_ident.sim import servo_kernel as k
    from imm_ident.sim.controller import replay_pack

    P, rx, ry, rm, ex, ey, em = pack_parameters(m, dp_reg=dp_reg, v_reg=v_reg)
    sub = max(1, int(math.ceil(dt_out / h - 1e-9)))
    hh = dt_out / sub
    if jac_every is None:
        # controller runs (the datasets, at any h) keep the step count they were made with
        jac_every = JAC_EVERY if controller is not None else max(1, int(round(JAC_AGE / hh)))
    sv_T, sv_V = valve_arrays(replay)
    if controller is not None:
        C, vp_x, vp_v, pk_t, pk_p = controller.pack()
        cap = n_out + 8
        np_T = np.zeros(cap)
        np_V = np.zeros(cap)
        np_cnt = 0
    else:
        C, vp_x, vp_v, pk_t, pk_p = replay_pack()
        np_T = np.asarray(replay.t_speed, dtype=float) + (m.t_dt if replay.speed_is_setpoint else 0.0)
        np_V = np.asarray(replay.speed, dtype=float)
        np_cnt = np_T.size
    ev_tol = np.array([1e-10, 1e-6, 1e-10, 1e-3, 1e-3, 1e-3])
    # at the stop from the start (released at once if the net force pulls it off)
    at_stop0 = bool(y0[0] <= m.x_stop + 1e-12)
    if at_stop0:
        y0[0], y0[1] = m.x_stop, 0.0
    # the kernel integrates the oil masses (see servo_kernel.rhs)
    y0 = y0.copy()
    y0[2] = float(m.oil_ci(y0[2])[0]) * 2.0 * (m.V_ci0 - m.A_ci * y0[0])
    y0[3] = float(m.oil_p(y0[3])[0]) * m.V_p
    status, t_fail, out, out_t, ev_t = k.run(
        P, rx, ry, rm, ex, ey, em, np_T, np_V, np_cnt, sv_T, sv_V, C, vp_x, vp_v, pk_t, pk_p,
        y0, t0, n_out, sub, hh, at_stop0, ev_tol, _SCALE, jac_every,
    )
    if status != 0:
        i = max(0, int(np.searchsorted(out_t, t_fail)) - 1)
        raise SimulationError(f"servo simulation failed at t = {t_fail:.6g} s, state (x_s, v_s, p_ci, p_p, p_ac) near {out[i, :5].tolist()}")
    events = {name: float(ev_t[i]) for i, name in enumerate(("end_stop", "release", "melt_contact", "fill_end", "switch_over", "separation")) if np.isfinite(ev_t[i])}
    if controller is None:
        # the set point as logged (undelayed) when it was the input; unknown otherwise
        out[:, k.O_ND] = np.interp(out_t, replay.t_speed, replay.speed) if replay.speed_is_setpoint else np.nan
    return SolverRun(t=out_t, out=out, events=events, h=hh)
