"""Compiled core of the servo-pump simulator: the integration loop, events, controller.

The model is `imm_ident.sim._servo_rhs.rhs` (the paper's eqs. (1)-(25) in scalar form),
each step `imm_ident.sim._ros2.ros2_step` (fixed-step ROS2, a Rosenbrock-W method with a
finite-difference Jacobian refreshed every few steps and after every event), the vectors'
layouts `imm_ident.sim._servo_layout` (re-exported here). Events (end stop, release from
the stop, melt contact, fill end, switch-over, separation) are located inside a step by
the Illinois variant of regula falsi, each trial re-taking the step from its start with
a shorter length, so that the model switches exactly where the event function crosses
zero.

Nothing here is imported by `imm-ident --help`: numba compiles `simulate_kernel` (or loads
it from its cache, see `imm_ident.sim._compile`) only when a simulation runs, through
`run`, the one caller, which gives every argument one type (C-contiguous writeable float64
arrays) so that numba compiles the kernel for one signature only. The helpers (`@helper`)
are compiled into the functions that call them, each once for the plain types of its
arguments (a literal constant is typed as an int or a bool); `rhs` and `oil_pressures`
are compiled functions of their own (`@kernel`) because the tests call them from Python.
"""

from __future__ import annotations

import math

import numpy as np

from imm_ident.sim import _curve_kernel, _layout, _ros2, _servo_layout, _servo_rhs
from imm_ident.sim._compile import STALE, fresh_call, helper, kernel, source_stamp
from imm_ident.sim._curve_kernel import curve_at
from imm_ident.sim._ros2 import GAMMA, ros2_step  # noqa: F401 (GAMMA re-exported)
from imm_ident.sim._servo_layout import *  # noqa: F401,F403 (the vectors' index constants, re-exported)
from imm_ident.sim._servo_layout import (
    C_AMAX, C_KIP, C_KIV, C_KPLIM, C_KPP, C_KPV, C_NMAX, C_NMIN, C_ON, C_PLIMF, C_SWKIND, C_SWVAL, C_TAUMAX,
    EV_END_STOP, EV_FILL_END, EV_MELT_CONTACT, EV_RELEASE, EV_SEPARATION, EV_SWITCH,
    I_ACI, I_DCMOT, I_DVMOT, I_ETA0, I_ETAN, I_JP, I_MELT, I_MOLD, I_P0, I_PLIM, I_PVOLN, I_TDT, I_VREG, I_VTH,
    I_XSF0, I_XSFE, I_XSTOP, N_CTRL, N_EV, N_OUT, N_PAR,
    O_CTRLMODE, O_DNP, O_FILLED, O_MCI, O_MP, O_NP, O_ND, O_PAC, O_PCI, O_PP, O_STOP, O_V, O_X, O_XSV,
    SW_END_STOP, SW_MELT_PRESSURE, SW_NONE, SW_POSITION, SW_PRESSURE,
)
from imm_ident.sim._servo_rhs import liquid_inverse_constants, oil_pressure, oil_pressures, rhs  # noqa: F401

# The Jacobian is also refreshed when the screw speed has moved by more than JAC_DV of its
# magnitude (and of v_reg) since the last one: near v = 0 the friction's slope (d_c / v_t0
# of eq. (2), the |v|^(n-1) of the screw friction (3)-(4)) changes by orders of magnitude
# within a step's speed change, and a step with the slope of a few steps before is
# unstable there (a replay's packing phase chattered at +-0.1 m/s at h = 1 ms). Replays
# only: controller runs (the datasets) keep the steps they were made with.
JAC_DV = 0.5

# the helpers' sources `simulate_kernel` was compiled from (numba checks only this file)
SOURCE_STAMP = source_stamp(_curve_kernel, _layout, _ros2, _servo_layout, _servo_rhs)


@helper
def series_hint(tq, T, V, cnt, hint):
    """`series_at` with a starting index (inputs are read forward in time): (value, slope, index)."""
    if cnt == 0:
        return 0.0, 0.0, 0
    if tq <= T[0]:
        return V[0], 0.0, 0
    if tq >= T[cnt - 1]:
        return V[cnt - 1], 0.0, cnt - 1
    lo = min(max(hint, 0), cnt - 2)
    while lo > 0 and T[lo] > tq:
        lo -= 1
    while lo < cnt - 2 and T[lo + 1] <= tq:
        lo += 1
    sl = (V[lo + 1] - V[lo]) / (T[lo + 1] - T[lo])
    return V[lo] + sl * (tq - T[lo]), sl, lo


@helper
def _event_values(t, y, P, rx, ry, rm, n_p, xsv, at_stop, contact, x_c, filled, t_fe, r_fe, C, ctrl_mode, g, tmp):
    """Event functions; an event fires where its g goes from > 0 to <= 0 (nan: inactive)."""
    p0 = P[I_P0]
    for k in range(N_EV):
        g[k] = np.nan
    if not at_stop:
        g[EV_END_STOP] = y[0] - P[I_XSTOP]
    else:
        g[EV_RELEASE] = -rhs(t, y, P, rx, ry, rm, n_p, xsv, at_stop, contact, filled, t_fe, r_fe, tmp)
    if P[I_MELT] > 0.0:
        if contact:
            # the screw retracts from a decompressed melt: contact lost
            g[EV_SEPARATION] = y[4] - p0
        else:
            g[EV_MELT_CONTACT] = y[0] - x_c
    if P[I_MOLD] > 0.0 and contact and not filled:
        ge = y[0] - P[I_XSFE]
        if P[I_PLIM] > 0.0:
            ge = min(ge, P[I_PLIM] - y[4])
        g[EV_FILL_END] = ge
    if C[C_ON] > 0.0 and ctrl_mode == 0:
        kind = C[C_SWKIND]
        if kind == SW_POSITION:
            g[EV_SWITCH] = y[0] - C[C_SWVAL]
        elif kind == SW_PRESSURE:
            pci, _ = oil_pressures(y, P)
            g[EV_SWITCH] = (C[C_SWVAL] + p0) - pci
        elif kind == SW_MELT_PRESSURE:
            g[EV_SWITCH] = (C[C_SWVAL] + p0) - y[4]


@helper
def _controller(t, y, P, ex, ey, em, C, vp_x, vp_v, pk_t, pk_p, ctrl_mode, t_sw, integ, n_act, n_prev, u_prev, Tc):
    """One controller tick: returns (n_d, new integrator, new speed reference).

    Filling (ctrl_mode 0): speed reference u_ref(x_s) from the stroke profile, rate
    limited by C_AMAX, feed-forward n = 2 A_ci u / (V_th eta_vol) plus PI on the speed
    error, limited by a proportional pressure limiter; packing (ctrl_mode 1): PI on the
    cylinder pressure to the profile p(t - t_sw). Then speed limits and a slew limit
    from the torque limit through eq. (10).
    """
    p0 = P[I_P0]
    x = y[0]
    u = -y[1]
    pci, pp = oil_pressures(y, P)
    r = (pp - p0) / (P[I_PVOLN] - p0)
    eta_vol = P[I_ETA0] - (P[I_ETA0] - P[I_ETAN]) * r * r
    u_ref = u_prev
    if ctrl_mode == 0:
        # staircase over stroke: segment i applies while vp_x[i] >= x > vp_x[i+1]
        target = vp_v[vp_v.size - 1]
        for i in range(vp_x.size):
            if x > vp_x[i]:
                target = vp_v[max(i - 1, 0)]
                break
        du = C[C_AMAX] * Tc
        if target > u_prev + du:
            u_ref = u_prev + du
        elif target < u_prev - du:
            u_ref = u_prev - du
        else:
            u_ref = target
        e = u_ref - u
        n_ff = 2.0 * P[I_ACI] * u_ref / (P[I_VTH] * eta_vol)
        n_cmd = n_ff + C[C_KPV] * e + integ
        n_lim = C[C_KPLIM] * (C[C_PLIMF] + p0 - pci)
        limited = n_lim < n_cmd
        if limited:
            n_cmd = n_lim
        new_integ = integ
        if not limited:
            new_integ = integ + C[C_KIV] * e * Tc
    else:
        pref, _, _ = series_hint(t - t_sw, pk_t, pk_p, pk_t.size, 0)
        pref += p0
        e = pref - pci
        n_cmd = C[C_KPP] * e + integ
        new_integ = integ + C[C_KIP] * e * Tc
    # speed limits (conditional integration: no wind-up while saturated)
    if n_cmd > C[C_NMAX]:
        n_cmd = C[C_NMAX]
        new_integ = integ
    elif n_cmd < C[C_NMIN]:
        n_cmd = C[C_NMIN]
        new_integ = integ
    # torque limit through eq. (10): |2 pi J dn/dt + tau_hm + tau_fr| <= tau_max
    dpp = pp - p0
    eta_hm, _ = curve_at(ex, ey, em, dpp, 0)
    tau_load = P[I_VTH] / (2.0 * math.pi) * dpp / eta_hm + math.copysign(P[I_DCMOT], n_act) * (n_act != 0.0) + P[I_DVMOT] * n_act
    a_up = (C[C_TAUMAX] - tau_load) / (2.0 * math.pi * P[I_JP])
    a_dn = (C[C_TAUMAX] + tau_load) / (2.0 * math.pi * P[I_JP])
    if a_up < 0.0:
        a_up = 0.0
    if a_dn < 0.0:
        a_dn = 0.0
    if n_cmd > n_prev + a_up * Tc:
        n_cmd = n_prev + a_up * Tc
        new_integ = integ
    elif n_cmd < n_prev - a_dn * Tc:
        n_cmd = n_prev - a_dn * Tc
        new_integ = integ
    return n_cmd, new_integ, u_ref


@kernel
def simulate_kernel(
    P, rx, ry, rm, ex, ey, em,
    np_T, np_V, np_cnt, sv_T, sv_V,
    C, vp_x, vp_v, pk_t, pk_p,
    y0, t0, n_out, sub, h, at_stop0, out, out_t, ev_t, ev_tol, scale, jac_every,
    vec, gev, mat, jstate, perm, stamp,
):
    """Integrate from t0 over n_out - 1 output intervals of `sub` steps of h each.

    Returns (status, t_fail): status 0 ok, 1 non-finite state at t_fail.
    np_T/np_V hold the pump speed input (delay already applied); in controller mode
    (C[C_ON] = 1) the controller appends its set points there as it runs.
    Work arrays come from the caller (an allocation here would compile numpy's
    allocators with the kernel): vec (3, 5), gev (2, N_EV), mat (3, 5, 5), jstate (2,)
    zeros, perm (5,) int64. `stamp`: the caller's SOURCE_STAMP; a different one than this
    code was compiled with returns (STALE, t0) at once (see `_compile.fresh_call`).
    """
    if stamp != SOURCE_STAMP:
        return STALE, t0
    y = vec[0]
    for i in range(5):
        y[i] = y0[i]
    ytry = vec[1]
    tmp = vec[2]
    g0 = gev[0]
    gt = gev[1]
    work = mat[0]
    J = mat[1]
    W = mat[2]
    g_valid = False
    g_fresh = False
    hn = 0
    hs = 0
    n_since_jac = 0
    v_jac = y[1]
    ctrl_on = C[C_ON] > 0.0
    tdt = P[I_TDT]
    Tc = h * sub
    at_stop = bool(at_stop0)
    contact = P[I_MELT] > 0.0 and y[0] <= P[I_XSF0]
    x_c = P[I_XSF0]
    filled = False
    t_fe = np.inf
    r_fe = 0.0
    ctrl_mode = 0
    t_sw = np.inf
    integ = 0.0
    u_ref = 0.0
    cnt = np_cnt
    n_d = 0.0
    for k in range(N_EV):
        ev_t[k] = np.nan
    if ctrl_on and C[C_SWKIND] == SW_NONE:
        ctrl_mode = 1
        t_sw = t0
    t = t0
    if ctrl_on:
        # controller state at t0: set point history starts at the current speed (0)
        np_T[0] = t0 + tdt - Tc  # the set point before the start: 0, one tick earlier
        np_V[0] = 0.0
        cnt = 1
    for io in range(n_out):
        if ctrl_on:
            # controller tick on the output grid (the log's sample time); the inverter
            # follows the set point interpolated between ticks, delayed by t_dt (Sec. 3.2.2)
            n_act, _, hn = series_hint(t, np_T, np_V, cnt, hn)
            n_d, integ, u_ref = _controller(t, y, P, ex, ey, em, C, vp_x, vp_v, pk_t, pk_p, ctrl_mode, t_sw, integ, n_act, n_d, u_ref, Tc)
            if cnt < np_T.size:
                tk = t + tdt
                if tk <= np_T[cnt - 1]:
                    tk = np_T[cnt - 1] + 1e-12
                np_T[cnt] = tk
                np_V[cnt] = n_d
                cnt += 1
        # record
        n_p, dn, hn = series_hint(t, np_T, np_V, cnt, hn)
        xsv, _, hs = series_hint(t, sv_T, sv_V, sv_T.size, hs)
        out_t[io] = t
        out[io, O_X] = y[0]
        out[io, O_V] = y[1]
        pci, pp = oil_pressures(y, P)
        out[io, O_PCI] = pci
        out[io, O_PP] = pp
        out[io, O_MCI] = y[2]
        out[io, O_MP] = y[3]
        out[io, O_PAC] = y[4]
        out[io, O_NP] = n_p
        out[io, O_DNP] = dn
        out[io, O_ND] = n_d
        out[io, O_XSV] = xsv
        out[io, O_STOP] = 1.0 if at_stop else 0.0
        out[io, O_FILLED] = 1.0 if filled else 0.0
        out[io, O_CTRLMODE] = ctrl_mode
        if io == n_out - 1:
            break
        for js in range(sub):
            t_target = t0 + (io * sub + js + 1) * h
            guard = 0
            while t < t_target - 1e-13:
                guard += 1
                if guard > 60:
                    return 1, t
                hh = t_target - t
                na, _, hn = series_hint(t, np_T, np_V, cnt, hn)
                xa, _, hs = series_hint(t, sv_T, sv_V, sv_T.size, hs)
                if not g_valid:
                    for rep in range(2):
                        _event_values(t, y, P, rx, ry, rm, na, xa, at_stop, contact, x_c, filled, t_fe, r_fe, C, ctrl_mode, g0, tmp)
                        # held at the stop only while the net force pushes into it, eq. (5)
                        if at_stop and g0[EV_RELEASE] < 0.0:
                            at_stop = False
                        else:
                            break
                    g_valid = True
                # a full step, then (if an event function crosses zero) Illinois regula
                # falsi on the step length, each trial re-taking the step from (t, y)
                kev = -1
                thc = 1.0
                a = 0.0
                b = 1.0
                ga = 0.0
                gb = 0.0
                side = 0
                tc = t + hh
                for it in range(45):
                    tc = t + thc * hh
                    nc, _, _ = series_hint(tc, np_T, np_V, cnt, hn)
                    xc, _, _ = series_hint(tc, sv_T, sv_V, sv_T.size, hs)
                    if it == 0 and (n_since_jac >= jac_every or not g_fresh
                                    or (not ctrl_on and abs(y[1] - v_jac) > JAC_DV * max(abs(v_jac), P[I_VREG]))):
                        jstate[0] = 1.0
                        n_since_jac = 0
                        v_jac = y[1]
                    ros2_step(t, y, thc * hh, P, rx, ry, rm, na, nc, xa, xc, at_stop, contact, filled, t_fe, r_fe, ytry, work, J, W, perm, scale, jstate)
                    for i in range(5):
                        if not math.isfinite(ytry[i]):
                            return 1, t
                    _event_values(tc, ytry, P, rx, ry, rm, nc, xc, at_stop, contact, x_c, filled, t_fe, r_fe, C, ctrl_mode, gt, tmp)
                    if kev < 0:
                        th_best = 2.0
                        for k in range(N_EV):
                            if g0[k] == g0[k] and gt[k] == gt[k] and g0[k] > 0.0 and gt[k] <= 0.0:
                                th = g0[k] / (g0[k] - gt[k])
                                if th < th_best:
                                    th_best = th
                                    kev = k
                        if kev < 0:
                            break
                        ga = g0[kev]
                        gb = gt[kev]
                        thc = ga / (ga - gb)
                        continue
                    gc = gt[kev]
                    if abs(gc) <= ev_tol[kev] or (b - a) * hh < 1e-12:
                        break
                    if gc > 0.0:
                        a = thc
                        ga = gc
                        if side == 1:
                            gb *= 0.5
                        side = 1
                    else:
                        b = thc
                        gb = gc
                        if side == -1:
                            ga *= 0.5
                        side = -1
                    thc = (a * gb - b * ga) / (gb - ga)
                t = tc
                n_since_jac += 1
                g_fresh = True
                for i in range(5):
                    y[i] = ytry[i]
                for k in range(N_EV):
                    g0[k] = gt[k]
                if kev < 0:
                    continue
                g_valid = False
                g_fresh = False  # a new Jacobian after every event
                if math.isnan(ev_t[kev]):
                    ev_t[kev] = t
                # event actions
                switch = kev == EV_SWITCH
                if kev == EV_END_STOP:
                    y[0] = P[I_XSTOP]
                    y[1] = 0.0  # kinetic energy dissipated, eq. (5)
                    at_stop = True
                    if ctrl_on and ctrl_mode == 0 and C[C_SWKIND] == SW_END_STOP:
                        switch = True
                        ev_t[EV_SWITCH] = t
                elif kev == EV_RELEASE:
                    at_stop = False
                elif kev == EV_MELT_CONTACT:
                    contact = True
                    y[4] = P[I_P0]
                elif kev == EV_SEPARATION:
                    contact = False
                    x_c = y[0]
                    y[4] = P[I_P0]
                elif kev == EV_FILL_END:
                    filled = True
                    t_fe = t
                    r_fe, _ = curve_at(rx, ry, rm, y[0], 0)
                if switch:
                    # to packing; the pressure PI starts from the current set point:
                    # integrator = n_d - Kp e
                    ctrl_mode = 1
                    t_sw = t
                    pref, _, _ = series_hint(t - t_sw, pk_t, pk_p, pk_t.size, 0)
                    pci, _ = oil_pressures(y, P)
                    integ = n_d - C[C_KPP] * (pref + P[I_P0] - pci)
    return 0, t


# first compilation on this project's 2-core machine: benchmarks/sim_compile.py, README
COMPILE_SECONDS = 20.0


def run(P, rx, ry, rm, ex, ey, em, np_T, np_V, np_cnt, sv_T, sv_V, C, vp_x, vp_v, pk_t, pk_p,
        y0, t0, n_out, sub, h, at_stop0, ev_tol, scale, jac_every):
    """`simulate_kernel` with its outputs and work arrays: (status, t_fail, out, out_t, ev_t).

    Every array goes in C-contiguous, writeable and float64 and every scalar as one type
    (a strided or read-only array, a log's channel, or an int where a float belongs would
    compile the whole kernel a second time); np_T, np_V are written in controller mode.
    The first compilation in an environment is announced on stderr.
    """
    f64 = lambda a: np.require(a, dtype=np.float64, requirements="CW")  # noqa: E731
    out = np.zeros((int(n_out), N_OUT))
    out_t = np.zeros(int(n_out))
    ev_t = np.zeros(N_EV)
    args = (
        f64(P), f64(rx), f64(ry), f64(rm), f64(ex), f64(ey), f64(em),
        f64(np_T), f64(np_V), int(np_cnt), f64(sv_T), f64(sv_V),
        f64(C), f64(vp_x), f64(vp_v), f64(pk_t), f64(pk_p),
        f64(y0), float(t0), int(n_out), int(sub), float(h), bool(at_stop0), out, out_t, ev_t, f64(ev_tol), f64(scale), int(jac_every),
        np.zeros((3, 5)), np.zeros((2, N_EV)), np.zeros((3, 5, 5)), np.zeros(2), np.zeros(5, dtype=np.int64), SOURCE_STAMP,
    )
    status, t_fail = fresh_call(simulate_kernel, "servo simulator's kernels", COMPILE_SECONDS, lambda: simulate_kernel(*args))
    return status, t_fail, out, out_t, ev_t


def warm() -> None:
    """Compile `simulate_kernel` (first run in an environment) or load it from numba's cache.

    One output row of a machine with all parameters zero: nothing is integrated and the
    result is thrown away; the call has the argument types of every simulation (`run`).
    """
    one = np.zeros(1)
    run(np.zeros(N_PAR), one, one, one, one, one, one, one, one, 0, one, one, np.zeros(N_CTRL), one, one, one, one,
        np.zeros(5), 0.0, 1, 1, 1e-3, False, np.ones(N_EV), np.ones(5), 1)
