r"""Servo pump: mass flow, efficiencies, torques and speed dynamics, eqs. (7)-(11).

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

Sign convention (binding for the project): the pump speed n_p [rev/s] is POSITIVE when
the pump delivers oil into the supply line, and the drive torque tau_el is positive
when it drives the pump in that direction. The paper's n_p and tau_el are the negatives
of these, so eq. (7) loses its minus sign and eq. (10) reads
2 pi J_p dn_p/dt = tau_el - tau_p,hm - tau_fr with tau_p,hm, tau_fr as below (each
positive when it opposes delivering).
"""

from __future__ import annotations

import numpy as np


def volumetric_efficiency(p_p, p_t, eta_vol0, eta_voln, p_voln):
    r"""Volumetric efficiency of the pump, eq. (8) in [1].

    .. math:: \eta_{vol} = \eta_{vol0} - (\eta_{vol0} - \eta_{voln})
              \Big(\frac{p_p - p_t}{p_{voln} - p_t}\Big)^2

    Parameters
    ----------
    p_p : pump (supply line) pressure [Pa, absolute]
    p_t : tank pressure [Pa, absolute] (= p0)
    eta_vol0 : efficiency at p_p = p_t [1]
    eta_voln : efficiency at p_p = p_voln [1]
    p_voln : pressure of eta_voln [Pa, absolute]

    Returns
    -------
    eta_vol [1]
    """
    r = (np.asarray(p_p, dtype=float) - p_t) / (p_voln - p_t)
    return eta_vol0 - (eta_vol0 - eta_voln) * r * r  # eq. (8)


def pump_mass_flow(n_p, rho, V_th, eta_vol):
    r"""Mass flow delivered into the supply line, eq. (7) in [1], project sign.

    .. math:: \dot m_p = \varrho_p V_{th} n_p \eta_{vol}

    (the paper writes -rho V n eta with its opposite sign of n_p). The density is that
    of the upstream side: rho(p_t) when delivering (n_p >= 0), rho(p_p) otherwise; see
    `pump_upstream_pressure`.

    Parameters
    ----------
    n_p : pump speed [rev/s], positive delivering
    rho : oil density upstream [kg/m^3]
    V_th : displacement [m^3/rev]
    eta_vol : volumetric efficiency, eq. (8) [1]

    Returns
    -------
    m_p : mass flow into the supply line [kg/s]
    """
    return rho * V_th * np.asarray(n_p, dtype=float) * eta_vol  # eq. (7), project sign


def pump_upstream_pressure(n_p, p_p, p_t):
    """Pressure whose density eq. (7) uses: p_t when delivering, p_p when reversing [Pa]."""
    return np.where(np.asarray(n_p, dtype=float) >= 0.0, p_t, p_p)


def hydromechanic_torque(p_p, p_t, V_th, eta_hm):
    r"""Hydromechanic load torque of the pump, eq. (9) in [1], project sign.

    .. math:: \tau_{p,hm} = \frac{V_{th}}{2\pi}\frac{p_p - p_t}{\eta_{hm}}

    positive when it opposes delivering (the paper's tau_p,hm is its negative).

    Parameters
    ----------
    p_p : pump pressure [Pa, absolute]
    p_t : tank pressure [Pa, absolute]
    V_th : displacement [m^3/rev]
    eta_hm : hydromechanic efficiency at p_p - p_t [1] (the profile's eta_hm curve)

    Returns
    -------
    tau_p_hm : torque [N m]
    """
    return V_th / (2.0 * np.pi) * (np.asarray(p_p, dtype=float) - p_t) / eta_hm  # eq. (9)


def friction_torque(n_p, d_c_mot, d_v_mot):
    r"""Friction torque of motor and pump, eq. (11) in [1].

    .. math:: \tau_{fr} = \operatorname{sgn}(n_p) d_{c,mot} + n_p d_{v,mot}

    Parameters
    ----------
    n_p : pump speed [rev/s]
    d_c_mot : Coulomb friction torque [N m]
    d_v_mot : viscous friction coefficient [N m s] (per rev/s of n_p)

    Returns
    -------
    tau_fr : torque [N m], with the sign of n_p
    """
    n_p = np.asarray(n_p, dtype=float)
    return np.sign(n_p) * d_c_mot + n_p * d_v_mot  # eq. (11)


def speed_derivative(tau_el, tau_hm, tau_fr, J_p):
    r"""Pump acceleration from the balance of angular momentum, eq. (10) in [1].

    .. math:: \frac{\mathrm{d}n_p}{\mathrm{d}t} = \frac{1}{2\pi J_p}
              (\tau_{el} - \tau_{p,hm} - \tau_{fr})

    Parameters
    ----------
    tau_el : electric drive torque [N m]
    tau_hm : hydromechanic torque, eq. (9) [N m]
    tau_fr : friction torque, eq. (11) [N m]
    J_p : inertia of motor and pump [kg m^2]

    Returns
    -------
    dn_p/dt [rev/s^2]
    """
    return (np.asarray(tau_el, dtype=float) - tau_hm - tau_fr) / (2.0 * np.pi * J_p)  # eq. (10)


def drive_torque(dn_dt, n_p, p_p, p_t, V_th, eta_hm, J_p, d_c_mot, d_v_mot):
    r"""Electric drive torque estimated from eq. (10) rearranged (the paper's dry-run check).

    .. math:: \tau_{el} = 2\pi J_p \frac{\mathrm{d}n_p}{\mathrm{d}t} + \tau_{p,hm} + \tau_{fr}

    Parameters
    ----------
    dn_dt : pump acceleration [rev/s^2] (from the speed signal, numerically)
    n_p : pump speed [rev/s]
    p_p : pump pressure [Pa, absolute]
    p_t : tank pressure [Pa, absolute]
    V_th : displacement [m^3/rev]
    eta_hm : hydromechanic efficiency [1]
    J_p : inertia [kg m^2]
    d_c_mot : Coulomb friction torque [N m]
    d_v_mot : viscous friction coefficient [N m s]

    Returns
    -------
    tau_el : drive torque [N m], positive driving delivery
    """
    tau_hm = hydromechanic_torque(p_p, p_t, V_th, eta_hm)
    tau_fr = friction_torque(n_p, d_c_mot, d_v_mot)
    return 2.0 * np.pi * J_p * np.asarray(dn_dt, dtype=float) + tau_hm + tau_fr  # eq. (10) rearranged
