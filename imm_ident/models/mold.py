r"""Flow into the mold and the filling resistance, eqs. (23)-(25) and Remark 4.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).
"""

from __future__ import annotations

import numpy as np

# exp() argument bound in eq. (24): r_no,t beyond e^600 is "solid" for any pressure
_EXP_MAX = 600.0


def mold_flow(p_ac, p0, r_no, n, A_no):
    r"""Volume flow through the nozzle into the mold (Ostwald-de Waele), eq. (23) in [1].

    .. math:: q_{no} = A_{no}\Big(\frac{p_{ac} - p_0}{r_{no}}\Big)^{1/n}

    taken sign-preserving, sgn(p_ac - p0)|.|^(1/n), so that it is smooth through
    p_ac = p0 (it is never used below p0 in practice).

    Parameters
    ----------
    p_ac : melt pressure [Pa, absolute]
    p0 : ambient pressure (the empty mold) [Pa]
    r_no : filling resistance [Pa s^n m^-n]
    n : flow behaviour index [1]
    A_no : nozzle cross-section [m^2]

    Returns
    -------
    q_no [m^3/s]
    """
    ratio = (np.asarray(p_ac, dtype=float) - p0) / r_no
    return A_no * np.sign(ratio) * np.abs(ratio) ** (1.0 / n)  # eq. (23)


def filling_resistance_from_flow(q_no, p_ac, p0, n, A_no):
    r"""Filling resistance from a measured flow and pressure, eq. (23) in [1] inverted.

    .. math:: r_{no} = \frac{p_{ac} - p_0}{(q_{no} / A_{no})^n}

    Parameters
    ----------
    q_no : volume flow into the mold [m^3/s], > 0
    p_ac : melt pressure [Pa, absolute]
    p0 : ambient pressure [Pa]
    n : flow behaviour index [1]
    A_no : nozzle cross-section [m^2]

    Returns
    -------
    r_no [Pa s^n m^-n] (nan where q_no <= 0)
    """
    q = np.asarray(q_no, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(q > 0.0, (np.asarray(p_ac, dtype=float) - p0) / (np.maximum(q, 0.0) / A_no) ** n, np.nan)


def r_no_packing(t, t_fe, r_fe, r_fz, t_fz1, t_fz2):
    r"""Filling resistance in the packing phase, eq. (24) in [1].

    .. math:: r_{no,t}(t) = \Big(r_{no,x}(x_{s,fe}) + r_{fz}\big(1 - e^{-(t - t_{fe})/t_{fz1}}\big)\Big)
              e^{(t - t_{fe})/t_{fz2}}

    Parameters
    ----------
    t : time [s], >= t_fe
    t_fe : time the fill end was reached [s]
    r_fe : r_no,x(x_s,fe), the filling resistance at the fill end [Pa s^n m^-n]
    r_fz : freezing resistance [Pa s^n m^-n]
    t_fz1, t_fz2 : time constants [s]

    Returns
    -------
    r_no_t [Pa s^n m^-n] (the growth exponent is bounded at 600)
    """
    dt = np.asarray(t, dtype=float) - t_fe
    return (r_fe + r_fz * (1.0 - np.exp(-dt / t_fz1))) * np.exp(np.minimum(dt / t_fz2, _EXP_MAX))  # eq. (24)


def fill_end_position(x_sf0, V_mo, A_ac):
    r"""Screw position at the fill end from the mold volume (below eq. (23) in [1]).

    .. math:: x_{s,fe} = x_{s,f0} - V_{mo}/A_{ac}

    Parameters
    ----------
    x_sf0 : position of melt contact, start of filling [m]
    V_mo : mold volume [m^3]
    A_ac : screw cross-section [m^2]

    Returns
    -------
    x_s,fe [m]
    """
    return x_sf0 - V_mo / A_ac


def filling_resistance(x_s, t, t_fe, x_sfe, r_no_x, r_fz, t_fz1, t_fz2):
    r"""The whole resistance model, eq. (25) in [1], with the fill end latched.

    .. math:: r_{no} = \begin{cases} r_{no,x}(x_s), & \text{before the fill end} \\
              r_{no,t}(t), & \text{after (eq. (24))} \end{cases}

    The paper switches on x_s > x_s,fe; the fill end is an event (by position, or by
    the pressure limit of Remark 4), and once the mold is full it stays full, so the
    switch is taken on t >= t_fe here.

    Parameters
    ----------
    x_s : screw position [m]
    t : time [s]
    t_fe : fill-end time [s]; nan or inf while not reached
    x_sfe : screw position at the fill end [m] (r_no,t starts from r_no,x there)
    r_no_x : callable, position [m] -> resistance [Pa s^n m^-n] (e.g. a profile curve
        through `imm_ident.models.curves.evaluate_curve`)
    r_fz, t_fz1, t_fz2 : packing parameters of eq. (24)

    Returns
    -------
    r_no [Pa s^n m^-n]
    """
    r_x = r_no_x(np.asarray(x_s, dtype=float))
    if not np.isfinite(t_fe):
        return r_x
    t = np.asarray(t, dtype=float)
    r_fe = r_no_x(x_sfe)
    return np.where(t >= t_fe, r_no_packing(np.maximum(t, t_fe), t_fe, r_fe, r_fz, t_fz1, t_fz2), r_x)  # eq. (25)
