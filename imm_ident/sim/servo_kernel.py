"""Compiled core of the servo-pump simulator: right-hand side, ROS2 steps, events, controller.

The right-hand side is the paper's model (seeds/001, eqs. (1)-(25)) in scalar form for
numba; `imm_ident.sim.servo.python_rhs` is the same model built from the vectorised
functions of `imm_ident.models`, and tests check that both agree at random states.

Integration: fixed-step, linearly implicit two-stage Rosenbrock-W method ROS2 of
Verwer, Spee, Blom and Hundsdorfer (SIAM J. Sci. Comput. 20, 1999), L-stable and of
order two for any approximation of the Jacobian (here finite differences, refreshed
every step). Events (end stop, release from the stop, melt contact, fill end,
switch-over) are located inside a step by the Illinois variant of regula falsi, each
trial re-taking the step from its start with a shorter length, so that the model
switches exactly where the event function crosses zero.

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

from imm_ident.sim._compile import announced, helper, kernel

# ---- parameter vector layout (filled by imm_ident.sim.servo.pack_parameters) --------
I_AAC, I_ACI, I_VCI0, I_VP, I_VTH, I_MS, I_XSTOP, I_XS0, I_L0, I_ANO, I_ALPHA, I_ASV, I_P0 = range(13)
I_DV, I_DQ, I_DC, I_VT0 = range(13, 17)
I_ETA0, I_ETAN, I_PVOLN, I_JP, I_DCMOT, I_DVMOT, I_TDT = range(17, 24)
I_RHO0, I_BC0, I_BC1, I_BC2, I_BP0, I_BP1, I_BP2, I_PVU, I_PVL, I_RHOGL, I_KAPPA, I_RHOT = range(24, 36)
I_MELT, I_N, I_BA0, I_BA1, I_BA2, I_RS, I_DST, I_TAC = range(36, 44)
I_TB1 = 44  # b1..b9 at 44..52, c1 at 53
I_TC1 = 53
I_MOLD, I_XSF0, I_XSFE, I_PLIM, I_RFZ, I_TFZ1, I_TFZ2 = range(54, 61)
I_DPREG, I_VREG, I_PFLOOR, I_RHOU_C, I_RHOU_P = range(61, 66)
# constants of the closed-form liquid inverse (beta1^2 > 4 beta0 beta2): s, r1, A1, D0 per oil
I_OC, I_OP = 66, 70
I_INVN, I_NEXP = 74, 75
N_PAR = 76

# ---- controller vector layout (imm_ident.sim.controller.ServoController.pack) ---------
C_ON, C_KPV, C_KIV, C_KPP, C_KIP, C_NMAX, C_NMIN, C_TAUMAX, C_SWKIND, C_SWVAL, C_PLIMF, C_AMAX, C_KPLIM = range(13)
N_CTRL = 13
SW_POSITION, SW_PRESSURE, SW_END_STOP, SW_MELT_PRESSURE, SW_NONE = 0, 1, 2, 3, 4

# ---- event codes ---------------------------------------------------------------------
EV_END_STOP, EV_RELEASE, EV_MELT_CONTACT, EV_FILL_END, EV_SWITCH, EV_SEPARATION = range(6)
N_EV = 6

# ---- output columns ------------------------------------------------------------------
O_X, O_V, O_PCI, O_PP, O_PAC, O_NP, O_DNP, O_ND, O_XSV, O_STOP, O_FILLED, O_CTRLMODE, O_MCI, O_MP = range(14)
N_OUT = 14

GAMMA = 1.0 + 1.0 / math.sqrt(2.0)  # ROS2
# The Jacobian is also refreshed when the screw speed has moved by more than JAC_DV of its
# magnitude (and of v_reg) since the last one: near v = 0 the friction's slope (d_c / v_t0
# of eq. (2), the |v|^(n-1) of the screw friction (3)-(4)) changes by orders of magnitude
# within a step's speed change, and a step with the slope of a few steps before is
# unstable there (a replay's packing phase chattered at +-0.1 m/s at h = 1 ms). Replays
# only: controller runs (the datasets) keep the steps they were made with.
JAC_DV = 0.5


def liquid_inverse_constants(b0, b1, b2, p0):
    """(s, r1, A1, D0) of the closed-form liquid inverse (oil.liquid_pressure_from_density)
    when beta1^2 > 4 beta0 beta2 and beta2 != 0; zeros otherwise (the general branches)."""
    disc = b1 * b1 - 4.0 * b0 * b2
    if b2 == 0.0 or disc <= 0.0:
        return 0.0, 0.0, 0.0, 0.0
    s = math.sqrt(disc) if b1 >= 0.0 else -math.sqrt(disc)
    r1 = 2.0 * b0 / (b1 + s)
    return s, r1, p0 + r1, b1 + s - 2.0 * b2 * r1


@helper
def oil_pressure(rho, P, ib, iu, ic):
    """Pressure of the three-region oil at density rho; twin of oil.pressure_from_density.

    The oil's parameters are read from P: beta0..beta2 at ib..ib+2, the density at the
    upper vapour pressure at iu, and at ic..ic+3 cs, cr1, cA1, cD0, the constants of the
    liquid inverse when beta1^2 > 4 beta0 beta2 (cs = 0 otherwise), computed once in
    `liquid_inverse_constants`.
    """
    rho0 = P[I_RHO0]
    b0 = P[ib]
    b1 = P[ib + 1]
    b2 = P[ib + 2]
    p0 = P[I_P0]
    pvu = P[I_PVU]
    pvl = P[I_PVL]
    rhogl = P[I_RHOGL]
    kappa = P[I_KAPPA]
    rho_u = P[iu]
    cs = P[ic]
    cr1 = P[ic + 1]
    cA1 = P[ic + 2]
    cD0 = P[ic + 3]
    if rho >= rho_u:
        F = math.log(rho / rho0)
        if cs != 0.0:
            Em1 = math.expm1(cs * F)
            return (Em1 * cA1 * (b1 + cs) + p0 * cD0) / (cD0 - 2.0 * b2 * Em1 * cA1)
        if b2 == 0.0:
            if b1 == 0.0:
                return p0 + b0 * F
            return p0 + (b0 + b1 * p0) * math.expm1(b1 * F) / b1
        disc = b1 * b1 - 4.0 * b0 * b2  # > 0 (with b2 != 0) is the cs branch above
        if disc < 0.0:
            q = math.sqrt(-disc)
            return (q * math.tan(0.5 * q * F + math.atan((2.0 * b2 * p0 + b1) / q)) - b1) / (2.0 * b2)
        return (2.0 / (2.0 / (2.0 * b2 * p0 + b1) - F) - b1) / (2.0 * b2)
    if rho <= rhogl:
        return pvl * (rho / rhogl) ** kappa
    lo = pvl
    hi = pvu
    x = pvl + (rho - rhogl) / (rho_u - rhogl) * (pvu - pvl)
    for _ in range(60):
        # (r, beta) of the oil at x, as imm_ident.models.oil.oil_properties: the
        # liquid's ln(rho/rho0) = int_p0^x dp/beta(p), eq. (6), as
        # oil.compressibility_integral, blended with the gas in the mixture region
        if b2 == 0.0:
            if b1 == 0.0:
                F = (x - p0) / b0
            else:
                F = math.log1p(b1 * (x - p0) / (b0 + b1 * p0)) / b1
        elif cs != 0.0:
            F = (math.log1p((x - p0) / (p0 + cr1)) - math.log1p(2.0 * b2 * (x - p0) / (2.0 * b2 * p0 + b1 + cs))) / cs
        else:
            disc = b1 * b1 - 4.0 * b0 * b2
            if disc < 0.0:
                q = math.sqrt(-disc)
                F = 2.0 / q * (math.atan((2.0 * b2 * x + b1) / q) - math.atan((2.0 * b2 * p0 + b1) / q))
            else:
                F = 2.0 / (2.0 * b2 * p0 + b1) - 2.0 / (2.0 * b2 * x + b1)
        rho_L = rho0 * math.exp(F)
        beta_L = b0 + b1 * x + b2 * x * x
        if x >= pvu:
            r = rho_L
            beta = beta_L
        else:
            rho_G = rhogl * (x / pvl) ** (1.0 / kappa)
            if x <= pvl:
                r = rho_G
                beta = kappa * x
            else:
                w = pvu - pvl
                sw = (pvu - x) / w
                a = sw * sw * (3.0 - 2.0 * sw)
                da = -6.0 * sw * (1.0 - sw) / w
                r = (1.0 - a) * rho_L + a * rho_G
                drho = (1.0 - a) * rho_L / beta_L + a * rho_G / (kappa * x) + da * (rho_G - rho_L)
                beta = r / drho
        if r < rho:
            lo = x
        else:
            hi = x
        if abs(r - rho) <= 1e-14 * rho or hi - lo < 1e-9 * hi:
            break
        xn = x - (r - rho) * beta / r
        if xn > lo and xn < hi:
            x = xn
        else:
            x = 0.5 * (lo + hi)
    return x


@kernel
def oil_pressures(y, P):
    """(p_ci, p_p) [Pa] from the oil masses y[2], y[3] and the chamber volume at y[0]."""
    Vc = 2.0 * (P[I_VCI0] - P[I_ACI] * y[0])
    pf = P[I_PFLOOR]
    pci = oil_pressure(max(y[2], 0.0) / Vc, P, I_BC0, I_RHOU_C, I_OC)
    pp = oil_pressure(max(y[3], 0.0) / P[I_VP], P, I_BP0, I_RHOU_P, I_OP)
    return max(pci, pf), max(pp, pf)


@helper
def hermite(xk, yk, mk, x):
    """Profile curve at x (held at the ends); twin of imm_ident.models.curves.hermite_eval."""
    n = xk.size
    if n == 1 or x <= xk[0]:
        return yk[0]
    if x >= xk[n - 1]:
        return yk[n - 1]
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if xk[mid] <= x:
            lo = mid
        else:
            hi = mid
    h = xk[lo + 1] - xk[lo]
    s = (x - xk[lo]) / h
    if math.isnan(mk[0]):
        return yk[lo] + s * (yk[lo + 1] - yk[lo])
    s2 = s * s
    s3 = s2 * s
    return (2 * s3 - 3 * s2 + 1) * yk[lo] + (s3 - 2 * s2 + s) * h * mk[lo] + (-2 * s3 + 3 * s2) * yk[lo + 1] + (s3 - s2) * h * mk[lo + 1]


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


@kernel
def rhs(t, y, P, rx, ry, rm, n_p, x_sv, at_stop, contact, filled, t_fe, r_fe, dy):
    """dy/dt of the state (x_s, v_s, m_ci, m_p, p_ac); returns F_tot [N] of eq. (1).

    m_ci, m_p are the oil masses in the chamber and the supply line [kg]: eqs. (12) and
    (14) are their mass balances divided by d(rho V)/dp, so integrating the masses is the
    same model, conserves oil exactly and cannot give a negative pressure.

    `contact`: the screw touches the melt (eq. (22): p_ac is held while it does not).
    """
    pf = P[I_PFLOOR]
    x = y[0]
    v = y[1]
    pac = max(y[4], pf)
    p0 = P[I_P0]
    Vc = 2.0 * (P[I_VCI0] - P[I_ACI] * x)
    rho_ci = max(y[2], 0.0) / Vc
    rho_p = max(y[3], 0.0) / P[I_VP]
    pci, pp = oil_pressures(y, P)
    # pump, eqs. (7)-(8), upstream density: tank when delivering
    r = (pp - p0) / (P[I_PVOLN] - p0)
    eta_vol = P[I_ETA0] - (P[I_ETA0] - P[I_ETAN]) * r * r
    rho_up = P[I_RHOT] if n_p >= 0.0 else rho_p
    m_p = rho_up * P[I_VTH] * n_p * eta_vol
    # servo valve, eq. (13a), regularised root, upstream density
    dp = pp - pci
    rho_v = rho_p if dp >= 0.0 else rho_ci
    dpr = P[I_DPREG]
    sq = dp / math.sqrt(math.sqrt(dp * dp + dpr * dpr)) if dpr > 0.0 else math.copysign(math.sqrt(abs(dp)), dp)
    m_sv = P[I_ALPHA] * math.sqrt(2.0 * rho_v) * x_sv * P[I_ASV] * sq
    dy[3] = m_p - m_sv  # eq. (14) as the supply line's mass balance
    dy[2] = m_sv  # eq. (12) as the chamber's mass balance
    # melt and mold
    F_s = 0.0
    dy[4] = 0.0
    if P[I_MELT] > 0.0:
        q = 0.0
        if P[I_MOLD] > 0.0:
            if filled:
                dt = t - t_fe
                e = dt / P[I_TFZ2]
                if e > 600.0:
                    e = 600.0
                rno = (r_fe + P[I_RFZ] * (1.0 - math.exp(-dt / P[I_TFZ1]))) * math.exp(e)  # eq. (24)
            else:
                rno = hermite(rx, ry, rm, x)  # r_no,x, eq. (25)
            z = (pac - p0) / rno
            q = P[I_ANO] * math.copysign(abs(z) ** P[I_INVN], z)  # eq. (23)
        if contact:
            if P[I_MELT] == 2.0:
                # Tait (17)-(19) through (6): beta = -v / (dv/dp); twin of antechamber.tait_bulk_modulus
                T = P[I_TAC]
                b1 = P[I_TB1]
                b2 = P[I_TB1 + 1]
                b3 = P[I_TB1 + 2]
                b4 = P[I_TB1 + 3]
                b5 = P[I_TB1 + 4]
                b6 = P[I_TB1 + 5]
                b7 = P[I_TB1 + 6]
                b8 = P[I_TB1 + 7]
                b9 = P[I_TB1 + 8]
                c1 = P[I_TC1]
                v0 = b1 + b2 * (T - b5)
                B = b3 * math.exp(-b4 * (T - b5))
                vT = 0.0
                if T <= b5 + b6 * pac:
                    vT = b7 * math.exp(b8 * (T - b5) - b9 * pac)
                vs = v0 * (1.0 - c1 * math.log1p(pac / B)) + vT
                dv = -v0 * c1 / (B + pac) - b9 * vT
                b = -vs / dv
            else:
                b = P[I_BA0] + P[I_BA1] * pac + P[I_BA2] * pac * pac  # eq. (20)
            dy[4] = b / (P[I_XS0] + x + P[I_RS] * (pac + b)) * (-v - q / P[I_AAC])  # eqs. (21)-(22)
        vr = P[I_VREG]
        F_s = P[I_DST] * (P[I_L0] - x) * P[I_AAC] * v * (v * v + vr * vr) ** P[I_NEXP]  # eqs. (3)-(4), regularised
    F_c = P[I_DV] * v + P[I_DQ] * v * abs(v) + P[I_DC] * math.tanh(v / P[I_VT0])  # eq. (2)
    F = P[I_AAC] * (pac - p0) - 2.0 * P[I_ACI] * (pci - p0) - (F_c + F_s)  # eq. (1)
    if at_stop:
        dy[0] = 0.0
        dy[1] = 0.0
    else:
        dy[0] = v
        dy[1] = F / P[I_MS]  # eq. (5)
    return F


@helper
def _lusolve(LU, perm, b, out):
    n = LU.shape[0]
    for i in range(n):
        out[i] = b[perm[i]]
    for i in range(n):
        s = out[i]
        for j in range(i):
            s -= LU[i, j] * out[j]
        out[i] = s
    for i in range(n - 1, -1, -1):
        s = out[i]
        for j in range(i + 1, n):
            s -= LU[i, j] * out[j]
        out[i] = s / LU[i, i]


@helper
def ros2_step(t, y, h, P, rx, ry, rm, n0, n1, xsv0, xsv1, at_stop, contact, filled, t_fe, r_fe, ynew, work, J, W, perm, scale, jstate):
    """One ROS2 step of length h from (t, y) into ynew; n0/n1 and xsv0/xsv1 are the inputs at t and t+h.

    The finite-difference Jacobian J is recomputed when jstate[0] > 0 (the caller asks
    for it every few steps and after every event) and kept otherwise: ROS2 is a W-method,
    of order two with any approximation of the Jacobian. W = I - gamma h J is factorised
    again only when J or h changed (jstate[1] holds the h of the factors). All
    right-hand side evaluations go through one call site, which keeps the code small.
    """
    f0 = work[0]
    f1 = work[1]
    yp = work[2]
    k1 = work[3]
    k2 = work[4]
    new_jac = jstate[0] > 0.0
    n_eval = 7 if new_jac else 2
    for e in range(n_eval):
        for i in range(5):
            yp[i] = y[i]
        te = t
        ne = n0
        xe = xsv0
        d = 0.0
        stage2 = e == n_eval - 1
        if not stage2 and e >= 1:
            d = 1.5e-8 * max(abs(y[e - 1]), scale[e - 1])
            yp[e - 1] = y[e - 1] + d
        elif stage2:
            # W k1 = f(t, y); stage 2: W k2 = f(t + h, y + h k1) - 2 k1
            if new_jac or jstate[1] != h:
                for i in range(5):
                    for j in range(5):
                        W[i, j] = -GAMMA * h * J[i, j]
                    W[i, i] += 1.0
                # LU with partial pivoting, in place (n from the shape: no unrolled copy of
                # the loops, which only slowed the compilation)
                n = W.shape[0]
                for kk in range(n):
                    perm[kk] = kk
                for kk in range(n):
                    piv = kk
                    amax = abs(W[kk, kk])
                    for i in range(kk + 1, n):
                        if abs(W[i, kk]) > amax:
                            amax = abs(W[i, kk])
                            piv = i
                    if piv != kk:
                        for j in range(n):
                            tmp = W[kk, j]
                            W[kk, j] = W[piv, j]
                            W[piv, j] = tmp
                        tp = perm[kk]
                        perm[kk] = perm[piv]
                        perm[piv] = tp
                    akk = W[kk, kk]
                    for i in range(kk + 1, n):
                        W[i, kk] /= akk
                        f = W[i, kk]
                        if f != 0.0:
                            for j in range(kk + 1, n):
                                W[i, j] -= f * W[kk, j]
                jstate[1] = h
            _lusolve(W, perm, f0, k1)
            for i in range(5):
                yp[i] = y[i] + h * k1[i]
            te = t + h
            ne = n1
            xe = xsv1
        rhs(te, yp, P, rx, ry, rm, ne, xe, at_stop, contact, filled, t_fe, r_fe, f1)
        if e == 0:
            for i in range(5):
                f0[i] = f1[i]
        elif not stage2:
            j = e - 1
            for i in range(5):
                J[i, j] = (f1[i] - f0[i]) / d
    jstate[0] = 0.0
    for i in range(5):
        f1[i] -= 2.0 * k1[i]
    _lusolve(W, perm, f1, k2)
    for i in range(5):
        ynew[i] = y[i] + h * (1.5 * k1[i] + 0.5 * k2[i])
    if at_stop:
        ynew[0] = y[0]
        ynew[1] = 0.0
    for i in range(2, 5):
        if ynew[i] < 0.0:
            ynew[i] = 0.0  # an empty volume (m = 0) or p_ac = 0; never reached in practice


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
    eta_hm = hermite(ex, ey, em, dpp)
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
    vec, gev, mat, jstate, perm,
):
    """Integrate from t0 over n_out - 1 output intervals of `sub` steps of h each.

    Returns (status, t_fail): status 0 ok, 1 non-finite state at t_fail.
    np_T/np_V hold the pump speed input (delay already applied); in controller mode
    (C[C_ON] = 1) the controller appends its set points there as it runs.
    Work arrays come from the caller (an allocation here would compile numpy's
    allocators with the kernel): vec (3, 5), gev (2, N_EV), mat (3, 5, 5), jstate (2,)
    zeros, perm (5,) int64.
    """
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
                    r_fe = hermite(rx, ry, rm, y[0])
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
    with announced(simulate_kernel, "servo simulator's kernels", COMPILE_SECONDS):
        status, t_fail = simulate_kernel(
            f64(P), f64(rx), f64(ry), f64(rm), f64(ex), f64(ey), f64(em),
            f64(np_T), f64(np_V), int(np_cnt), f64(sv_T), f64(sv_V),
            f64(C), f64(vp_x), f64(vp_v), f64(pk_t), f64(pk_p),
            f64(y0), float(t0), int(n_out), int(sub), float(h), bool(at_stop0), out, out_t, ev_t, f64(ev_tol), f64(scale), int(jac_every),
            np.zeros((3, 5)), np.zeros((2, N_EV)), np.zeros((3, 5, 5)), np.zeros(2), np.zeros(5, dtype=np.int64),
        )
    return status, t_fail, out, out_t, ev_t


def warm() -> None:
    """Compile `simulate_kernel` (first run in an environment) or load it from numba's cache.

    One output row of a machine with all parameters zero: nothing is integrated and the
    result is thrown away; the call has the argument types of every simulation (`run`).
    """
    one = np.zeros(1)
    run(np.zeros(N_PAR), one, one, one, one, one, one, one, one, 0, one, one, np.zeros(N_CTRL), one, one, one, one,
        np.zeros(5), 0.0, 1, 1, 1e-3, False, np.ones(N_EV), np.ones(5), 1)
