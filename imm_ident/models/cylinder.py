r"""Injection cylinder, servo valve and supply line, eqs. (12)-(14).

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

Project conventions: the two injection chambers are one effective chamber of volume
2 (V_ci0 - A_ci x_s) and area 2 A_ci (eq. (12)); the servo valve opens
A_sv,pc = x_sv * valve_area and A_sv,ct = 0 (fully open to the chamber side while
filling and packing), so that m_sv = m_sv,pc.
"""

from __future__ import annotations

import numpy as np


def signed_sqrt(dp, dp_reg=0.0):
    r"""sgn(dp) sqrt(|dp|), optionally regularised near dp = 0.

    .. math:: \operatorname{sgn}(\Delta p)\sqrt{|\Delta p|}
              \approx \Delta p\,(\Delta p^2 + \Delta p_{reg}^2)^{-1/4}

    The regularised form is smooth with a finite slope 1/sqrt(dp_reg) at 0 and
    differs from the exact one by less than 0.3 % for |dp| > 10 dp_reg. The simulator
    uses it so that its implicit steps see a bounded Jacobian (docs/models-servo.md).

    Parameters
    ----------
    dp : pressure drop [Pa]
    dp_reg : regularisation pressure [Pa], 0 for the exact form

    Returns
    -------
    [Pa^0.5]
    """
    dp = np.asarray(dp, dtype=float)
    if dp_reg == 0.0:
        return np.sign(dp) * np.sqrt(np.abs(dp))
    return dp / (dp * dp + dp_reg * dp_reg) ** 0.25


def orifice_mass_flow(p_in, p_out, rho_up, alpha, A, dp_reg=0.0):
    r"""Turbulent orifice mass flow, the common form of eqs. (13a) and (13b) in [1].

    .. math:: \dot m = \alpha \sqrt{2\varrho_{up}} A \sqrt{|p_{in} - p_{out}|}
              \operatorname{sgn}(p_{in} - p_{out})

    Parameters
    ----------
    p_in, p_out : pressures on either side [Pa, absolute]; positive flow from in to out
    rho_up : density of the upstream side [kg/m^3]
    alpha : contraction coefficient [1]
    A : opening area [m^2]
    dp_reg : regularisation of the square root [Pa], see `signed_sqrt`

    Returns
    -------
    m : mass flow [kg/s]
    """
    return alpha * np.sqrt(2.0 * rho_up) * A * signed_sqrt(np.asarray(p_in, dtype=float) - p_out, dp_reg)


def valve_mass_flow(p_p, p_ci, p_t, x_sv, alpha_sv, A_sv, rho_fn, A_sv_ct=0.0, dp_reg=0.0):
    r"""Net servo-valve mass flow into the injection chamber, eqs. (13a)-(13b) in [1].

    .. math::
        \dot m_{sv} &= \dot m_{sv,pc} - \dot m_{sv,ct} \\
        \dot m_{sv,pc} &= \alpha_{sv}\sqrt{2\varrho(p_{pc})}A_{sv,pc}(x_{sv})
            \sqrt{|p_p - p_{ci}|}\operatorname{sgn}(p_p - p_{ci}) \\
        \dot m_{sv,ct} &= \alpha_{sv}\sqrt{2\varrho(p_{ct})}A_{sv,ct}(x_{sv})
            \sqrt{|p_{ci} - p_t|}\operatorname{sgn}(p_{ci} - p_t)

    with the upstream density: p_pc = p_p for flow towards the chamber, p_ci otherwise;
    p_ct = p_ci for flow to tank, p_t otherwise.

    Parameters
    ----------
    p_p : pump pressure [Pa, absolute]
    p_ci : chamber pressure [Pa, absolute]
    p_t : tank pressure [Pa, absolute]
    x_sv : valve opening, 0 closed .. 1 fully open [1]
    alpha_sv : contraction coefficient [1]
    A_sv : supply-to-chamber opening area at x_sv = 1 [m^2]
    rho_fn : callable, pressure [Pa] -> oil density [kg/m^3]
    A_sv_ct : chamber-to-tank area at x_sv = 1 [m^2], 0 for the paper's setup
    dp_reg : regularisation of the square roots [Pa]

    Returns
    -------
    m_sv : net mass flow into the chamber [kg/s] (= m_sv,pc when A_sv_ct = 0)
    """
    p_p = np.asarray(p_p, dtype=float)
    p_ci = np.asarray(p_ci, dtype=float)
    p_pc = np.where(p_p >= p_ci, p_p, p_ci)  # upstream side, eq. (13a)
    m_pc = orifice_mass_flow(p_p, p_ci, rho_fn(p_pc), alpha_sv, x_sv * A_sv, dp_reg)  # eq. (13a)
    if A_sv_ct == 0.0:
        return m_pc
    p_ct = np.where(p_ci >= p_t, p_ci, p_t)
    m_ct = orifice_mass_flow(p_ci, p_t, rho_fn(p_ct), alpha_sv, x_sv * A_sv_ct, dp_reg)  # eq. (13b)
    return m_pc - m_ct


def chamber_volume(x_s, V_ci0, A_ci):
    """Volume of the effective injection chamber 2 (V_ci0 - A_ci x_s) [m^3] (eq. (12))."""
    return 2.0 * (V_ci0 - A_ci * np.asarray(x_s, dtype=float))


def chamber_pressure_derivative(m_sv, rho_ci, beta_ci, x_s, v_s, V_ci0, A_ci):
    r"""Pressure rate in the injection chamber(s), eq. (12) in [1].

    .. math:: \frac{\mathrm{d}p_{ci}}{\mathrm{d}t} = \frac{\beta_{ci}}{2(V_{ci0} - A_{ci}x_s)}
              \Big(\frac{\dot m_{sv}}{\varrho_{ci}} + 2A_{ci}v_s\Big)

    Parameters
    ----------
    m_sv : net valve mass flow into the chamber [kg/s]
    rho_ci : oil density in the chamber [kg/m^3]
    beta_ci : effective bulk modulus in the chamber [Pa]
    x_s : screw position [m]
    v_s : screw velocity [m/s]
    V_ci0 : volume of one chamber at x_s = 0 [m^3]
    A_ci : piston area of one cylinder [m^2]

    Returns
    -------
    dp_ci/dt [Pa/s]
    """
    return beta_ci / chamber_volume(x_s, V_ci0, A_ci) * (m_sv / rho_ci + 2.0 * A_ci * v_s)  # eq. (12)


def supply_pressure_derivative(m_p, m_sv_pc, rho_p, beta_p, V_p):
    r"""Pressure rate in the supply line between pump and valve, eq. (14) in [1].

    .. math:: \frac{\mathrm{d}p_p}{\mathrm{d}t} = \frac{\beta_p}{V_p\varrho_p}(\dot m_p - \dot m_{sv,pc})

    Parameters
    ----------
    m_p : pump mass flow into the line, eq. (7) [kg/s]
    m_sv_pc : valve mass flow out of the line towards the chamber [kg/s]
    rho_p : oil density in the line [kg/m^3]
    beta_p : effective bulk modulus of the line (hoses, Remark 2) [Pa]
    V_p : line volume [m^3]

    Returns
    -------
    dp_p/dt [Pa/s]
    """
    return beta_p / (V_p * rho_p) * (m_p - m_sv_pc)  # eq. (14)
