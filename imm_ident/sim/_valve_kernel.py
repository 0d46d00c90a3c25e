"""Compiled fixed-step integrator of the valve machine (thesis 6.1-6.20, 6.1.4).

The equations are those of `imm_ident.models.flow_valve`, `.actuator` and
`.relief_valve`, written out again here as scalar code so that numba compiles one loop
(a call per step into the vectorised numpy functions would cost microseconds each).
`tests/sim/test_valve.py` checks the two against each other.

Scheme, step h (docs/models-valve.md, "Integration"):
- ram: symplectic Euler (v first, then x with the new v) with the stick band of 6.18
  handled as modes: stuck (x, v frozen) until |F_drive| > F_c, the breakaway time found
  by linear interpolation of F_drive inside the step; sliding until |v| < D_v with a
  driving force friction can hold;
- pressures: the orifice 6.13 between the line and the actuator is the stiff part
  (its slope C_v / (2 sqrt|dP|) is unbounded at dP = 0). The pressure difference is
  advanced by backward Euler, which for the signed square root is a quadratic with a
  closed-form root; the pump flow (6.2), the ram's volume change and the leak (6.15)
  are explicit. Both chambers then get the same orifice flow, so oil is conserved to
  rounding (the linearised balance of 6.5 and 6.15);
- relief valve: the limited integrator of 6.7; when the line would pass the relief
  setting the step is solved again with the line held at it;
- relief transient: the exact zero-order-hold discretisation of the second-order
  system of 6.1.4.1 (its transition matrix Phi computed once by the caller).

numba compiles `integrate` (or loads it from its cache, see `imm_ident.sim._compile`) on
the first simulation, through `run`, the one caller, which gives every argument one type
so that numba compiles it for one signature only. The helpers (`@helper`) are compiled
into it, each once for the plain types of its arguments (the slot and event constants
are typed as ints). Nothing here allocates (the caller passes every array, work arrays
included).
"""

from __future__ import annotations

import math

import numpy as np

from imm_ident.sim import _curve_kernel, _layout
from imm_ident.sim._compile import STALE, fresh_call, helper, kernel, source_stamp
from imm_ident.sim._curve_kernel import curve_at
from imm_ident.sim._layout import Layout, Slot

# --- the parameter vector `par`: the table its index constants (P_SUP, ...) are made from,
# filled by `imm_ident.sim.valve.integration.pack_parameters`; a source is a field of
# `ValveMachine` or a value derived from it there
PARAMETERS = Layout(
    Slot("P_SUP", "supply_pressure_abs", "Pa", "constants.supply_pressure + p0 (absolute)"),
    Slot("V_L", "line_volume", "m^3", "constants.line_volume, 6.5"),
    Slot("A_A", "actuator_area", "m^2", "constants.actuator_area, 6.15, 6.17"),
    Slot("V_A0", "actuator_volume_at_zero", "m^3", "constants.actuator_volume_at_zero, 6.15"),
    Slot("M", "moving_mass", "kg", "constants.moving_mass, 6.19"),
    Slot("P0", "ambient_pressure", "Pa", "constants.ambient_pressure (absolute)"),
    Slot("BETA", "bulk_modulus", "Pa", "oil.bulk_modulus, 6.5, 6.15"),
    Slot("C_1", "leakage_coefficient", "m^3/(s Pa)", "flow_valve.leakage_coefficient, 6.15"),
    Slot("C_V", "orifice_coefficient", "m^3/(s Pa^0.5)", "flow_valve.orifice_coefficient, 6.13"),
    Slot("C_V_PACK", "orifice_coefficient_packing", "m^3/(s Pa^0.5)", "flow_valve.orifice_coefficient_packing, 6.1.4.2"),
    Slot("F_C", "coulomb_force", "N", "friction.coulomb_force, 6.18"),
    Slot("D_V", "breakaway_velocity", "m/s", "friction.breakaway_velocity, 6.18"),
    Slot("TAU", "delay", "s", "flow_valve.delay, 6.3"),
    Slot("TAU_R", "relief_delay", "s", "relief_valve.delay"),
    Slot("P_RMAX", "relief_pressure_max_abs", "Pa", "constants.relief_pressure_max + p0 (absolute), 6.7"),
    Slot("DZ", "dead_zone_voltage", "V", "flow_valve.dead_zone_voltage, 6.2"),
    Slot("SAT", "saturation_voltage", "V", "flow_valve.saturation_voltage, 6.2"),
    Slot("X_CONTACT", "x_contact", "m", "the solid mold's (or the front stop's) position, 6.1.4.2"),
    Slot("X_REAR", "x_rear", "m", "0.99 of the stroke V_a0 / A_a: the actuator keeps 1 % of its dead volume"),
    Slot("PHI00", "phi00", "1", "relief transient: exp(A h) of 6.1.4.1, entry (0, 0)"),
    Slot("PHI01", "phi01", "s", "entry (0, 1)"),
    Slot("PHI10", "phi10", "1/s", "entry (1, 0)"),
    Slot("PHI11", "phi11", "1", "entry (1, 1)"),
    Slot("P_FLOOR", "pressure_floor", "Pa", "floor of the actuator pressure (cavitation), absolute"),
)
PARAMETERS.define(globals(), "N_PAR")

# the helpers' sources `integrate` was compiled from (numba checks only this file)
SOURCE_STAMP = source_stamp(_curve_kernel, _layout)

# --- indices into `ctl` (closed-loop controller, mode 1) -------------------------------
C_MODE, C_DT, C_KP, C_KI, C_VR_INJ, C_VF_PACK, C_T_START, C_V_IDLE = range(8)
N_CTL = 8

# --- state ------------------------------------------------------------------------------
S_X, S_V, S_PL, S_PA, S_PR, S_WR = range(6)

# --- output signals -----------------------------------------------------------------------
O_X, O_V, O_PL, O_PA, O_PR, O_VF, O_VR, O_QP, O_Q2, O_FF, O_STUCK, O_FIXED = range(12)
N_OUT = 12

# --- slots of `ptr` (integrate's search positions in the series and curves) --------------
PTR_F, PTR_R, PTR_P, PTR_PK, PTR_RD, H_PROF, H_FF, H_KV, H_RC = range(9)
N_PTR = 9

# --- event codes --------------------------------------------------------------------------
EV_BREAKAWAY, EV_STICK, EV_CONTACT, EV_END_STOP = 1, 2, 3, 4


def curve_arrays(knots):
    """(x, y, slopes) of `imm_ident.models.curves.curve_knots`, contiguous float64."""
    return tuple(np.ascontiguousarray(a, dtype=np.float64) for a in knots)


def series_slopes(t, v):
    """Segment slopes of a sampled series, for linear interpolation in the kernel."""
    s = np.zeros(t.size)
    if t.size > 1:
        s[:-1] = np.diff(v) / np.diff(t)
    return s


@helper
def _seek(tk, t, ptr, j):
    """Index i with tk[i] <= t < tk[i+1] (tk[0] < t < tk[-1]); ptr[j] only moves forward."""
    i = ptr[j]
    if tk[i] > t:
        i = 0
    while tk[i + 1] <= t:
        i += 1
    ptr[j] = i
    return i


@helper
def _linear(tk, vk, sk, t, ptr, j):
    """Sampled series at t, linear between samples, held outside (a logged input).

    sk[i] = (vk[i+1] - vk[i]) / (tk[i+1] - tk[i]), computed once by the caller.
    """
    n = tk.size
    if t <= tk[0]:
        return vk[0]
    if t >= tk[n - 1]:
        return vk[n - 1]
    i = _seek(tk, t, ptr, j)
    return vk[i] + (t - tk[i]) * sk[i]


@helper
def _held(tk, vk, t, ptr, j):
    """Sampled series at t, each sample held until the next (a controller's output)."""
    n = tk.size
    if t <= tk[0]:
        return vk[0]
    if t >= tk[n - 1]:
        return vk[n - 1]
    return vk[_seek(tk, t, ptr, j)]


@helper
def _event(ev_t, ev_code, n_ev, t, code):
    """Record an event (as many as the buffers hold; the count goes on)."""
    if n_ev < ev_t.size:
        ev_t[n_ev] = t
        ev_code[n_ev] = code
    return n_ev + 1


@helper
def _orifice_step(r, hk):
    """Root of d = r - hk sgn(d) sqrt|d| (backward Euler of the orifice, 6.13): sqrt|d|, sgn."""
    u = 0.5 * (-hk + math.sqrt(hk * hk + 4.0 * abs(r)))
    return u, (1.0 if r >= 0.0 else -1.0)


@kernel
def integrate(t0, h, n_steps, decim, par, kv_x, kv_y, kv_m, rc_x, rc_y, rc_m,
              in_t, in_vf, in_vr, in_sf, in_sr, ctl, prof_x, prof_v, ff_k, ff_v,
              pack_t, pack_vr, pack_s, y0, stuck0, fixed0, out, ev_t, ev_code, ptr, lin_prof, lin_ff, state, stamp):
    """Advance the machine n_steps of h from t0; fill `out` every `decim` steps.

    Curves come as (x, y, slopes) arrays (`curve_arrays`), sampled series as
    (t, values, segment slopes); in closed loop the controller writes its commands into
    in_vf / in_vr (held between its samples).

    Returns (status, i_step, n_events, state): status 0 ok, 1 non-finite state,
    2 ram beyond the rear (actuator volume gone); i_step where it stopped.
    `fixed0`: 0 free ram, 1 against the mold (reduced orifice), 2 at the front stop.
    Work arrays come from the caller (an allocation here would compile numpy's
    allocators with the kernel): ptr (N_PTR,) int64 zeros, the search positions of the
    series and curves; lin_prof, lin_ff: nan of prof_x's and ff_k's size (the slopes of
    a linear curve); state (6,), the state where it stopped. `stamp`: the caller's
    SOURCE_STAMP; a different one than this code was compiled with returns STALE at once
    (see `_compile.fresh_call`).
    """
    if stamp != SOURCE_STAMP:
        return STALE, 0, 0, state
    p_sup = par[P_SUP]
    inv_Cl = par[BETA] / par[V_L]
    A = par[A_A]
    p0 = par[P0]
    beta = par[BETA]
    F_c = par[F_C]
    D_v = par[D_V]
    m = par[M]
    closed_loop = ctl[C_MODE] > 0.5
    x = y0[S_X]
    v = y0[S_V]
    pl = y0[S_PL]
    pa = y0[S_PA]
    pr = y0[S_PR]
    wr = y0[S_WR]
    stuck = stuck0
    fixed = fixed0
    n_ev = 0
    vf_last = np.nan
    vr_last = np.nan
    kv = 0.0
    p_set = 0.0
    # closed loop: the controller's commands are kept as a zero-order-hold series so that
    # the line delay reads them like a logged input
    if closed_loop:
        n_ctl = in_t.size
        ctl_dt = ctl[C_DT]
    else:
        n_ctl = 0
        ctl_dt = 1.0
    k_ctl = 0
    integ = 0.0
    t_contact = -1.0
    fd_prev = -(pa - p0) * A
    vf_now = 0.0
    vr_now = 0.0
    qp = 0.0
    q2 = 0.0
    ff = 0.0
    status = 0
    i = 0
    for i in range(n_steps + 1):
        t = t0 + i * h
        # --- controller (mode 1): one sample every ctl_dt ----------------------------
        if closed_loop:
            while k_ctl < n_ctl and in_t[k_ctl] <= t + 1e-12:
                if in_t[k_ctl] < ctl[C_T_START]:
                    u_f = ctl[C_V_IDLE]
                    u_r = ctl[C_VR_INJ]
                elif fixed == 0:
                    vset, ptr[H_PROF] = curve_at(prof_x, prof_v, lin_prof, x, ptr[H_PROF])
                    dp = p_sup - pl
                    if dp < 1.0:
                        dp = 1.0
                    kneed = (A * abs(vset) + par[C_1] * (pa - p0)) / math.sqrt(dp)
                    u_ff, ptr[H_FF] = curve_at(ff_k, ff_v, lin_ff, kneed, ptr[H_FF])
                    e = v - vset  # > 0: slower than wanted (v less negative)
                    u_f = u_ff + ctl[C_KP] * e + ctl[C_KI] * integ
                    if u_f > 10.0:
                        u_f = 10.0
                    elif u_f < 0.0:
                        u_f = 0.0
                    else:
                        integ += e * ctl_dt  # conditional integration (anti-windup)
                    u_r = ctl[C_VR_INJ]
                else:
                    u_f = ctl[C_VF_PACK]
                    u_r = _linear(pack_t, pack_vr, pack_s, in_t[k_ctl] - t_contact, ptr, PTR_PK)
                in_vf[k_ctl] = u_f
                in_vr[k_ctl] = u_r
                k_ctl += 1
        # --- commands at the valves, through the line delay (6.3) ---------------------
        if closed_loop:
            vf_d = _held(in_t, in_vf, t - par[TAU], ptr, PTR_F)
            vr_d = _held(in_t, in_vr, t - par[TAU_R], ptr, PTR_RD)
        else:
            vf_d = _linear(in_t, in_vf, in_sf, t - par[TAU], ptr, PTR_F)
            vr_d = _linear(in_t, in_vr, in_sr, t - par[TAU_R], ptr, PTR_RD)
        if vf_d != vf_last:
            vf_last = vf_d
            if vf_d <= par[DZ]:
                kv = 0.0  # dead zone, 6.2
            else:
                vc = vf_d if vf_d < par[SAT] else par[SAT]
                kv, ptr[H_KV] = curve_at(kv_x, kv_y, kv_m, vc, ptr[H_KV])
                if kv < 0.0:
                    kv = 0.0
        if vr_d != vr_last:
            vr_last = vr_d
            p_set, ptr[H_RC] = curve_at(rc_x, rc_y, rc_m, vr_d, ptr[H_RC])
            p_set += p0  # calibration is gauge
        dps = p_sup - pl
        qp = kv * math.sqrt(dps) if dps > 0.0 else 0.0  # 6.2
        p_max = pr if pr < par[P_RMAX] else par[P_RMAX]
        if p_max < p0:
            p_max = p0
        fd = -(pa - p0) * A  # 6.17
        # --- output ----------------------------------------------------------------------
        if i % decim == 0:
            j = i // decim
            if not (math.isfinite(pl) and math.isfinite(pa) and math.isfinite(v) and math.isfinite(x)):
                status = 1
                break
            if closed_loop:
                vf_now = _held(in_t, in_vf, t, ptr, PTR_P)
                vr_now = _held(in_t, in_vr, t, ptr, PTR_R)
            else:
                vf_now = _linear(in_t, in_vf, in_sf, t, ptr, PTR_P)
                vr_now = _linear(in_t, in_vr, in_sr, t, ptr, PTR_R)
            out[j, O_X] = x
            out[j, O_V] = v
            out[j, O_PL] = pl
            out[j, O_PA] = pa
            out[j, O_PR] = p_max
            out[j, O_VF] = vf_now
            out[j, O_VR] = vr_now
            out[j, O_QP] = qp
            out[j, O_Q2] = q2
            out[j, O_FF] = ff
            out[j, O_STUCK] = 1.0 if (stuck or fixed != 0) else 0.0
            out[j, O_FIXED] = fixed
        if i == n_steps:
            break
        # --- ram, 6.17-6.20 with the stick band of 6.18 -------------------------------------
        v_old = v
        if fixed != 0:
            v = 0.0
            ff = 0.0  # the mold (or the stop) takes the force
        elif stuck:
            ff = fd
            if abs(fd) > F_c:
                # breakaway inside the last step: F_drive crossed F_c at t - (1 - th) h
                th = 0.0
                if abs(fd) != abs(fd_prev):
                    th = (F_c - abs(fd_prev)) / (abs(fd) - abs(fd_prev))
                    th = min(max(th, 0.0), 1.0)
                sg = 1.0 if fd > 0.0 else -1.0
                ff = sg * F_c
                v = (fd - ff) / m * (1.0 - th) * h
                stuck = False
                n_ev = _event(ev_t, ev_code, n_ev, t - (1.0 - th) * h, EV_BREAKAWAY)
            else:
                v = 0.0
        if fixed == 0 and not stuck:
            if abs(v) >= D_v:
                ff = F_c if v > 0.0 else -F_c  # 6.18
            elif abs(fd) > F_c:
                ff = F_c if fd > 0.0 else -F_c
            else:
                ff = fd
            a = (fd - ff) / m  # 6.19
            v_new = v + h * a
            if (abs(v_new) < D_v or v_new * v_old < 0.0) and abs(fd) <= F_c and v_old != 0.0:
                # into the stick band with a force friction holds: the ram stops (6.18)
                v_new = 0.0
                stuck = True
                ff = fd
                n_ev = _event(ev_t, ev_code, n_ev, t + h, EV_STICK)
            v = v_new
        x_new = x + h * v
        if fixed == 0 and x_new <= par[X_CONTACT]:
            # the ram meets the solid mold (or the front stop): fixed from here, 6.1.4.2
            th = 1.0
            if x != x_new:
                th = (x - par[X_CONTACT]) / (x - x_new)
            x_new = par[X_CONTACT]
            v = (x_new - x) / h  # volume change of this step, then at rest
            fixed = 1 if par[X_CONTACT] > 0.0 else 2
            t_contact = t + th * h
            n_ev = _event(ev_t, ev_code, n_ev, t_contact, EV_CONTACT if fixed == 1 else EV_END_STOP)
        x = x_new
        if x > par[X_REAR]:
            status = 2
            break
        # --- relief transient, exact ZOH of 6.1.4.1; the line is held at its new value ------
        e_r = pr - p_set
        pr_new = p_set + par[PHI00] * e_r + par[PHI01] * wr
        wr = par[PHI10] * e_r + par[PHI11] * wr
        pr = pr_new
        p_max = pr if pr < par[P_RMAX] else par[P_RMAX]
        if p_max < p0:
            p_max = p0
        # --- pressures: orifice 6.13 by backward Euler, 6.5 and 6.15 -----------------------
        inv_Ca = beta / (par[V_A0] - A * x)
        cv = par[C_V_PACK] if fixed == 1 else par[C_V]
        src_a = A * v - par[C_1] * (pa - p0)  # 6.15 (v < 0 grows the volume)
        hk = h * cv * (inv_Cl + inv_Ca)
        r = (pl - pa) + h * (qp * inv_Cl - src_a * inv_Ca)
        u, sg = _orifice_step(r, hk)
        q2 = cv * sg * u
        pl_new = pl + h * (qp - q2) * inv_Cl  # 6.5
        if pl_new > p_max or pl_new < p0:
            # the relief valve (or the zero-gauge floor) holds the line, 6.7
            pl_new = p_max if pl_new > p_max else p0
            r = (pl_new - pa) - h * src_a * inv_Ca
            u, sg = _orifice_step(r, h * cv * inv_Ca)
            q2 = cv * sg * u
        pa_new = pa + h * (q2 + src_a) * inv_Ca
        if pa_new < par[P_FLOOR]:
            pa_new = par[P_FLOOR]  # cavitating actuator: held at the vapour floor
        pl = pl_new
        pa = pa_new
        if fixed != 0:
            v = 0.0
        fd_prev = fd
    state[0] = x
    state[1] = v
    state[2] = pl
    state[3] = pa
    state[4] = pr
    state[5] = wr
    return status, i, n_ev, state


# first compilation on this project's 2-core machine: benchmarks/sim_compile.py, README
COMPILE_SECONDS = 9.0


def run(t0, h, n_steps, decim, par, kv, rc, in_t, in_vf, in_vr, sf, sr, ctl, prof, ff, pack, pack_s, y0, stuck0, fixed0):
    """`integrate` with its outputs and work arrays: (status, i_step, n_events, state, out, ev_t, ev_code).

    kv, rc: `curve_arrays` of the flow and relief curves; prof, ff, pack: (x, y) pairs.
    Every array goes in C-contiguous, writeable and float64 (int64 where the kernel
    counts) and every scalar as one type: a strided or read-only array (a log's channel)
    would compile the kernel a second time. In closed loop the kernel writes its commands
    into in_vf, in_vr, which must then be such arrays already (they are not copied).
    The first compilation in an environment is announced on stderr.
    """
    f64 = lambda a: np.require(a, dtype=np.float64, requirements="CW")  # noqa: E731
    n_out = int(n_steps) // int(decim) + 1
    out = np.zeros((n_out, N_OUT))
    ev_t = np.zeros(4096)
    ev_code = np.zeros(4096, dtype=np.int64)
    px, pv = (f64(a) for a in prof)
    fk, fv = (f64(a) for a in ff)
    args = (
        float(t0), float(h), int(n_steps), int(decim), f64(par), *(f64(a) for a in kv), *(f64(a) for a in rc),
        f64(in_t), f64(in_vf), f64(in_vr), f64(sf), f64(sr), f64(ctl), px, pv, fk, fv,
        *(f64(a) for a in pack), f64(pack_s), f64(y0), bool(stuck0), int(fixed0), out, ev_t, ev_code,
        np.zeros(N_PTR, dtype=np.int64), np.full(px.size, np.nan), np.full(fk.size, np.nan), np.zeros(6), SOURCE_STAMP,
    )
    status, i_step, n_ev, state = fresh_call(integrate, "valve simulator's kernel", COMPILE_SECONDS, lambda: integrate(*args))
    return status, i_step, n_ev, state, out, ev_t, ev_code


def warm() -> None:
    """Compile `integrate` (first run in an environment) or load it from numba's cache.

    No step of a machine with all parameters zero: the result is thrown away; the call
    has the argument types of every simulation (`run`).
    """
    one = np.zeros(1)
    curve = (one, one, one)
    run(0.0, 1e-4, 0, 1, np.zeros(N_PAR), curve, curve, one, one, one, one, one, np.zeros(N_CTL),
        (one, one), (one, one), (one, one), one, np.zeros(6), True, 0)
