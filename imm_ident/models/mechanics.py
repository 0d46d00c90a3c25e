"""Force balance and momentum of the screw and the cylinder pistons, eqs. (1), (5).

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

Sign convention (binding for the project): x_s = 0 at the front end stop, positive to
the rear; injecting moves the screw forward, v_s < 0. The cylinder pressure pushes the
screw forward (negative force), the melt pushes it back.
"""

from __future__ import annotations

import numpy as np


def total_force(p_ac, p_ci, F_fr, A_ac, A_ci, p0):
    r"""Overall force on the screw and pistons, eq. (1) in [1].

    .. math:: F_{tot} = A_{ac}(p_{ac} - p_0) - 2 A_{ci}(p_{ci} - p_0) - F_{fr}

    The return chambers are on tank, p_t = p0, and add no force (Sec. 3.1).

    Parameters
    ----------
    p_ac : melt pressure in the antechamber [Pa, absolute]
    p_ci : pressure in the injection chamber(s) [Pa, absolute]
    F_fr : friction force F_fr,c + F_fr,s [N], with the sign of v_s (eqs. (2)-(4))
    A_ac : screw cross-section [m^2]
    A_ci : piston area of one of the two cylinders [m^2]
    p0 : ambient pressure [Pa]

    Returns
    -------
    F_tot : force [N], positive towards the rear (+x_s)
    """
    return A_ac * (np.asarray(p_ac, dtype=float) - p0) - 2.0 * A_ci * (np.asarray(p_ci, dtype=float) - p0) - F_fr  # eq. (1)


def screw_acceleration(F_tot, m_s, at_stop):
    r"""Screw acceleration with the mechanical end stop, eq. (5) in [1].

    .. math::
        m_s \dot v_s = \begin{cases} 0, & x_s = x_s^{stop},\ F_{tot} \le 0 \\
                                     F_{tot}, & \text{else} \end{cases}

    When the screw reaches the stop its kinetic energy is dissipated (v_s is set to
    0; the simulator does that at the event), and it stays there while the net force
    pushes it into the stop.

    Parameters
    ----------
    F_tot : overall force from eq. (1) [N]
    m_s : moving mass of screw, pistons and crosshead [kg]
    at_stop : True where x_s = x_s^stop [bool]

    Returns
    -------
    dv_s/dt : acceleration [m/s^2]
    """
    F_tot = np.asarray(F_tot, dtype=float)
    held = np.logical_and(at_stop, F_tot <= 0.0)
    return np.where(held, 0.0, F_tot / m_s)  # eq. (5)
