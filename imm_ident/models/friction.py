"""Friction of the injection unit.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).
[2] Tuning of injection molding machine, Ch. 6 (the thesis, seeds/000).
"""

from __future__ import annotations

import numpy as np


def cylinder_friction(v_s, d_v, d_q, d_c, v_t0):
    r"""Static friction force in the hydraulic cylinder, eq. (2) in [1].

    .. math:: F_{fr,c} = d_v v_s + d_q v_s |v_s| + d_c \tanh(v_s / v_{t0})

    Parameters
    ----------
    v_s : screw velocity [m/s], negative while injecting
    d_v : viscous friction coefficient [N s/m]
    d_q : quadratic friction coefficient [N s^2/m^2]
    d_c : Coulomb friction coefficient [N]
    v_t0 : reference velocity of the Coulomb term [m/s]

    Returns
    -------
    F_fr_c : friction force [N], with the sign of v_s (it opposes the motion in eq. (1))
    """
    v_s = np.asarray(v_s, dtype=float)
    return d_v * v_s + d_q * v_s * np.abs(v_s) + d_c * np.tanh(v_s / v_t0)  # eq. (2) in [1]


def screw_friction(v_s, x_s, d_s_tilde, l_0, A_ac, n):
    r"""Friction between screw and barrel from the melt film, eqs. (3)-(4) in [1].

    .. math:: F_{fr,s} = d_s \operatorname{sgn}(v_s) |v_s|^n, \quad d_s = \tilde d_s (l_0 - x_s) A_{ac}

    Parameters
    ----------
    v_s : screw velocity [m/s]
    x_s : screw position [m]
    d_s_tilde : friction parameter \tilde d_s [N s^n m^-(n+3)]
    l_0 : wetted screw length at x_s = 0 [m]
    A_ac : screw cross-section [m^2]
    n : flow behaviour index [1]

    Returns
    -------
    F_fr_s : friction force [N], with the sign of v_s
    """
    v_s = np.asarray(v_s, dtype=float)
    d_s = d_s_tilde * (l_0 - np.asarray(x_s, dtype=float)) * A_ac  # eq. (4) in [1]
    return d_s * np.sign(v_s) * np.abs(v_s) ** n  # eq. (3) in [1]


def breakaway_velocity(v_ram, D_v):
    """Ram velocity as the thesis' friction block sees it: zero below D_v, 6.18 in [2].

    Parameters
    ----------
    v_ram : ram velocity [m/s]
    D_v : breakaway velocity [m/s]
    """
    v_ram = np.asarray(v_ram, dtype=float)
    return np.where(np.abs(v_ram) < D_v, 0.0, v_ram)


def coulomb_friction(v_ram, F_c, D_v):
    r"""Coulomb friction with a breakaway velocity, 6.18 in [2].

    .. math:: F_f = \operatorname{sgn}(V_{ram}) F_c, \quad V_{ram} = 0 \text{ for } |V_{ram}| < D_v

    Below the breakaway velocity the ram is taken as not moving and the friction term
    is zero: the simulator holds the ram there until the driving force exceeds F_c
    (static friction, the stick phase of 6.18).

    Parameters
    ----------
    v_ram : ram velocity [m/s]
    F_c : Coulomb friction force [N]
    D_v : breakaway velocity [m/s]

    Returns
    -------
    F_f : friction force [N], with the sign of v_ram
    """
    return np.sign(breakaway_velocity(v_ram, D_v)) * F_c  # 6.18 in [2]
