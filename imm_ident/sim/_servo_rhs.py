"""The servo-pump model in scalar form for the compiled kernel: oil, right-hand side.

The paper's model (seeds/001, eqs. (1)-(25)) written out for numba;
`imm_ident.sim.servo.reference.python_rhs` is the same model built from the vectorised
functions of `imm_ident.models`, and tests check that both agree at random states.
`rhs` and `oil_pressures` are compiled functions of their own (`@kernel`) because the
tests call them from Python; `simulate_kernel` (`imm_ident.sim.servo_kernel`) compiles
them into its own code.
"""

from __future__ import annotations

import math

from imm_ident.sim._compile import helper, kernel
from imm_ident.sim._curve_kernel import curve_at
from imm_ident.sim._servo_layout import (
    I_AAC, I_ACI, I_ALPHA, I_ANO, I_ASV, I_BA0, I_DC, I_DQ, I_DST, I_DV, I_ETA0, I_ETAN, I_INVN, I_KAPPA, I_L0,
    I_MELT, I_MOLD, I_MS, I_NEXP, I_P0, I_PFLOOR, I_PVL, I_PVOLN, I_PVU, I_RFZ, I_RHO0, I_RHOGL, I_RHOT, I_RS,
    I_TAC, I_TB1, I_TC1, I_TFZ1, I_TFZ2, I_VCI0, I_VP, I_VREG, I_VT0, I_VTH, I_XS0, I_DPREG, I_BC0, I_BP0,
    I_RHOU_C, I_RHOU_P, I_OC, I_OP,
)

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
                rno, _ = curve_at(rx, ry, rm, x, 0)  # r_no,x, eq. (25)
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
                b = P[I_BA0] + P[I_BA0 + 1] * pac + P[I_BA0 + 2] * pac * pac  # eq. (20)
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
