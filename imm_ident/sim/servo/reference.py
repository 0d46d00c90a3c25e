"""The same servo-pump model from `imm_ident.models`, under scipy's solve_ivp.

The baseline and the reference of benchmarks/sim_servo.py, and the oracle of the
compiled kernel's right-hand side in the tests: `python_rhs` is eqs. (1)-(25) written
with the vectorised model functions, `run_scipy` integrates it (replay only) with the
events as terminal events and restarts.
"""

from __future__ import annotations

import math

import numpy as np

from imm_ident.errors import SimulationError
from imm_ident.models import antechamber, cylinder, pump
from imm_ident.models import friction as frictionm
from imm_ident.models import mold as moldm
from imm_ident.sim.servo.inputs import valve_arrays
from imm_ident.sim.servo.machine import DP_REG, P_FLOOR, V_REG, ServoMachine
from imm_ident.sim.servo.output import SolverRun


def python_rhs(t, y, m: ServoMachine, n_p, x_sv, at_stop, contact, filled, t_fe, r_fe, dp_reg=DP_REG, v_reg=V_REG):
    """(dy/dt, F_tot) of the state (x_s, v_s, p_ci, p_p, p_ac), written with `imm_ident.models`.

    The same equations and regularisations as the compiled kernel.
    """
    from imm_ident.models import mechanics

    x, v = float(y[0]), float(y[1])
    pci, pp, pac = (max(float(q), P_FLOOR) for q in y[2:5])
    rho_ci, beta_ci = m.oil_ci(pci)
    rho_p, beta_p = m.oil_p(pp)
    eta_vol = pump.volumetric_efficiency(pp, m.p0, m.eta_vol0, m.eta_voln, m.p_voln)  # eq. (8)
    rho_up = m.oil_p(pump.pump_upstream_pressure(n_p, pp, m.p0))[0]
    m_p = pump.pump_mass_flow(n_p, rho_up, m.V_th, eta_vol)  # eq. (7)
    m_sv = cylinder.valve_mass_flow(pp, pci, m.p0, x_sv, m.alpha_sv, m.A_sv, lambda q: m.oil_p(q)[0] if q == pp else m.oil_ci(q)[0], dp_reg=dp_reg)  # eq. (13a)
    dy = np.zeros(5)
    dy[3] = cylinder.supply_pressure_derivative(m_p, m_sv, rho_p, beta_p, m.V_p)  # eq. (14)
    dy[2] = cylinder.chamber_pressure_derivative(m_sv, rho_ci, beta_ci, x, v, m.V_ci0, m.A_ci)  # eq. (12)
    F_s = 0.0
    if m.melt_model != "none":
        q = 0.0
        if m.mold is not None:
            if filled:
                r = moldm.r_no_packing(t, t_fe, r_fe, m.r_fz, m.t_fz1, m.t_fz2)  # eq. (24)
            else:
                r = m.r_no_x_at(x)  # eq. (25)
            q = moldm.mold_flow(pac, m.p0, r, m.n, m.A_no)  # eq. (23)
        if contact:  # eq. (22): held while the screw does not touch the melt
            dy[4] = antechamber.melt_pressure_derivative(pac, x, v, q, m.melt_bulk_modulus(pac), m.x_s0, m.r_s, m.A_ac)
        # eqs. (3)-(4) with sgn(v)|v|^n regularised as v (v^2 + v_reg^2)^((n-1)/2)
        F_s = m.d_s_tilde * (m.l_0 - x) * m.A_ac * v * (v * v + v_reg * v_reg) ** (0.5 * (m.n - 1.0))
    F_fr = frictionm.cylinder_friction(v, m.d_v, m.d_q, m.d_c, m.v_t0) + F_s
    F = float(mechanics.total_force(pac, pci, F_fr, m.A_ac, m.A_ci, m.p0))  # eq. (1)
    if at_stop:
        dy[0] = dy[1] = 0.0
    else:
        dy[0] = v
        dy[1] = F / m.m_s  # eq. (5)
    return dy, F



def run_scipy(m, replay, y0, t0, n_out, dt_out, method, rtol, atol, dp_reg, v_reg) -> SolverRun:
    """`simulate` under solve_ivp(method), from y0 at t0 over n_out samples of dt_out."""
    from scipy.integrate import solve_ivp

    from imm_ident.sim import _servo_layout as k

    t_grid = t0 + dt_out * np.arange(n_out)
    t_end = t_grid[-1]
    tn = np.asarray(replay.t_speed, dtype=float) + (m.t_dt if replay.speed_is_setpoint else 0.0)
    vn = np.asarray(replay.speed, dtype=float)
    tv, vv = valve_arrays(replay)
    n_of = lambda t: float(np.interp(t, tn, vn))
    xsv_of = lambda t: float(np.interp(t, tv, vv))
    at_stop = bool(y0[0] <= m.x_stop + 1e-12)
    contact = m.melt_model != "none" and y0[0] <= m.x_sf0
    x_c = m.x_sf0
    filled = False
    t_fe, r_fe = math.inf, 0.0
    events: dict[str, float] = {}
    atol_v = np.array([1e-9, 1e-9, 10.0, 10.0, 10.0]) if atol is None else np.array([atol[k_] for k_ in ("x", "v", "p", "p", "p")])
    ys, stops, fills = [], [], []
    n_rec = 0
    t, y = t0, y0.copy()
    nfev = 0
    while t < t_end - 1e-12:
        st, fl, tfe, rfe, ct, xc = at_stop, filled, t_fe, r_fe, contact, x_c

        def f(tt, yy):
            return python_rhs(tt, yy, m, n_of(tt), xsv_of(tt), st, ct, fl, tfe, rfe, dp_reg, v_reg)[0]

        evs, names = [], []

        def ev_stop(tt, yy):
            return yy[0] - m.x_stop

        def ev_release(tt, yy):
            return -python_rhs(tt, yy, m, n_of(tt), xsv_of(tt), True, ct, fl, tfe, rfe, dp_reg, v_reg)[1]

        def ev_contact(tt, yy):
            return yy[0] - xc

        def ev_separation(tt, yy):
            return yy[4] - m.p0

        def ev_fill(tt, yy):
            g = yy[0] - m.x_sfe
            return min(g, m.pressure_limit - yy[4]) if m.pressure_limit > 0 else g

        for fn, name, active in (
            (ev_stop, "end_stop", not st),
            (ev_release, "release", st),
            (ev_contact, "melt_contact", m.melt_model != "none" and not ct),
            (ev_separation, "separation", m.melt_model != "none" and ct),
            (ev_fill, "fill_end", m.mold is not None and ct and not fl),
        ):
            if active:
                fn.terminal = True
                fn.direction = -1
                evs.append(fn)
                names.append(name)
        sol = solve_ivp(f, (t, t_end), y, method=method, rtol=rtol, atol=atol_v, events=evs or None, dense_output=True)
        nfev += sol.nfev
        if sol.status < 0:
            raise SimulationError(f"solve_ivp ({method}) failed at t = {sol.t[-1]:.6g} s: {sol.message}")
        t_new = float(sol.t[-1])
        last = n_out if t_new >= t_end - 1e-12 else int(np.searchsorted(t_grid, t_new, side="right"))
        idx = np.arange(n_rec, last)
        if idx.size:
            ys.append(sol.sol(t_grid[idx]).T)
            stops.extend([st] * idx.size)
            fills.extend([fl] * idx.size)
            n_rec = last
        y = sol.y[:, -1].copy()
        t = t_new
        if sol.status == 1:
            fired = [names[i] for i, te in enumerate(sol.t_events) if te.size]
            name = fired[0]
            events.setdefault(name, t)
            if name == "end_stop":
                y[0], y[1] = m.x_stop, 0.0
                at_stop = True
                if python_rhs(t, y, m, n_of(t), xsv_of(t), True, contact, filled, t_fe, r_fe, dp_reg, v_reg)[1] > 0:
                    at_stop = False
            elif name == "release":
                at_stop = False
            elif name == "melt_contact":
                contact = True
                y[4] = m.p0
            elif name == "separation":
                contact = False
                x_c = y[0]
                y[4] = m.p0
            elif name == "fill_end":
                filled = True
                t_fe = t
                r_fe = float(m.r_no_x_at(y[0]))
    Y = np.vstack(ys)[:n_out]
    out = np.zeros((n_out, k.N_OUT))
    out[:, :5] = Y
    tt = t_grid
    out[:, k.O_NP] = np.interp(tt, tn, vn)
    out[:, k.O_DNP] = _slope(tt, tn, vn)
    out[:, k.O_ND] = np.interp(tt, np.asarray(replay.t_speed), vn) if replay.speed_is_setpoint else np.nan
    out[:, k.O_XSV] = np.interp(tt, tv, vv)
    out[:, k.O_STOP] = np.asarray(stops[:n_out], dtype=float)
    out[:, k.O_FILLED] = np.asarray(fills[:n_out], dtype=float)
    if "fill_end" in events:
        out[:, k.O_FILLED] = tt >= events["fill_end"]
    return SolverRun(t=tt, out=out, events=events, nfev=nfev)


def _slope(t, T, V):
    """Slope of the piecewise-linear series (T, V) at t (0 outside)."""
    T = np.asarray(T, dtype=float)
    V = np.asarray(V, dtype=float)
    if T.size < 2:
        return np.zeros_like(t)
    i = np.clip(np.searchsorted(T, t, side="right") - 1, 0, T.size - 2)
    s = np.diff(V) / np.diff(T)
    return np.where((t < T[0]) | (t >= T[-1]), 0.0, s[i])
