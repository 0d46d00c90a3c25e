r"""Melt in the antechamber: volume, melt models and pressure, eqs. (15)-(22).

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

Two interchangeable melt models give the bulk modulus beta_ac that eq. (21) needs:
the polynomial (20), `polymer_bulk_modulus`, or the two-domain Tait equation (17)-(19)
through eq. (6), `tait_bulk_modulus`. Pressures absolute [Pa]; the Tait equation is
used with the absolute pressure too (the difference to gauge, 1 bar, is below 0.2 % of
B(T) for polymer melts).
"""

from __future__ import annotations

import numpy as np


def antechamber_volume(x_s, p_ac, A_ac, x_s0, r_s):
    r"""Volume of melt in front of the screw, eq. (15) in [1].

    .. math:: V_{ac} = A_{ac}(x_{s0} + x_s + r_s p_{ac})

    Parameters
    ----------
    x_s : screw position [m]
    p_ac : melt pressure [Pa, absolute]
    A_ac : screw cross-section [m^2]
    x_s0 : dead length at x_s = 0 [m]
    r_s : screw stiffness [m/Pa]

    Returns
    -------
    V_ac [m^3]
    """
    return A_ac * (x_s0 + np.asarray(x_s, dtype=float) + r_s * np.asarray(p_ac, dtype=float))  # eq. (15)


def melt_compliance(x_s, p_ac, beta_ac, x_s0, r_s):
    r"""Compliance 1/K of the melt column in the antechamber, from eq. (21) in [1].

    .. math:: \frac{1}{K} = \frac{x_{s0} + x_s + r_s (p_{ac} + \beta_{ac})}{\beta_{ac}}

    so that eq. (21) reads dp_ac/dt = K (-v_s - q_no / A_ac).

    Parameters
    ----------
    x_s : screw position [m]
    p_ac : melt pressure [Pa, absolute]
    beta_ac : melt bulk modulus at p_ac [Pa] (eq. (20) or the Tait equation)
    x_s0 : dead length at x_s = 0 [m]
    r_s : screw stiffness [m/Pa]

    Returns
    -------
    1/K [m/Pa]
    """
    beta_ac = np.asarray(beta_ac, dtype=float)
    return (x_s0 + np.asarray(x_s, dtype=float) + r_s * (np.asarray(p_ac, dtype=float) + beta_ac)) / beta_ac  # eq. (21)


def polymer_bulk_modulus(p_ac, beta0, beta1, beta2):
    r"""Melt bulk modulus polynomial, eq. (20) in [1].

    .. math:: \beta_{ac} = \beta_0 + \beta_1 p_{ac} + \beta_2 p_{ac}^2

    Parameters
    ----------
    p_ac : melt pressure [Pa, absolute]
    beta0 [Pa], beta1 [1], beta2 [1/Pa] : polynomial coefficients

    Returns
    -------
    beta_ac [Pa]
    """
    p_ac = np.asarray(p_ac, dtype=float)
    return beta0 + beta1 * p_ac + beta2 * p_ac * p_ac  # eq. (20)


def _tait_terms(p, T, b1, b2, b3, b4, b5, b6, b7, b8, b9, c1):
    p = np.asarray(p, dtype=float)
    T = np.asarray(T, dtype=float)
    v0 = b1 + b2 * (T - b5)  # eq. (18a)
    B = b3 * np.exp(-b4 * (T - b5))  # eq. (18b)
    T_t = b5 + b6 * p  # transition temperature, below eq. (19)
    v_T = np.where(T <= T_t, b7 * np.exp(b8 * (T - b5) - b9 * p), 0.0)  # eq. (19)
    return p, v0, B, v_T


def tait_specific_volume(p, T, b1, b2, b3, b4, b5, b6, b7, b8, b9, c1):
    r"""Specific volume of the melt, two-domain Tait equation (17)-(19) of [1].

    .. math::
        v_{ac} &= v_0(T)\Big(1 - c_1\ln\big(1 + \frac{p}{B(T)}\big)\Big) + v_T(p, T) \\
        v_0 &= b_1 + b_2(T - b_5), \quad B = b_3 e^{-b_4(T - b_5)} \\
        v_T &= b_7 e^{b_8(T - b_5) - b_9 p} \text{ for } T \le T_t = b_5 + b_6 p, \text{ else } 0

    Parameters
    ----------
    p : melt pressure [Pa]
    T : melt temperature [K]
    b1 [m^3/kg], b2 [m^3 kg^-1 K^-1], b3 [Pa], b4 [1/K], b5 [K], b6 [K/Pa],
    b7 [m^3/kg], b8 [1/K], b9 [1/Pa], c1 [1] : Tait constants (one domain set: the
        melt domain of the polymer's data sheet)

    Returns
    -------
    v_ac : specific volume [m^3/kg]
    """
    p, v0, B, v_T = _tait_terms(p, T, b1, b2, b3, b4, b5, b6, b7, b8, b9, c1)
    return v0 * (1.0 - c1 * np.log1p(p / B)) + v_T  # eq. (17)


def tait_bulk_modulus(p, T, b1, b2, b3, b4, b5, b6, b7, b8, b9, c1):
    r"""Bulk modulus of the Tait melt, from eq. (6) of [1] with rho = 1/v from (17).

    .. math:: \beta = \frac{\varrho}{\partial\varrho/\partial p} = -\frac{v}{\partial v/\partial p},
              \quad \frac{\partial v}{\partial p} = -\frac{v_0 c_1}{B + p} - b_9 v_T

    Parameters
    ----------
    as `tait_specific_volume`

    Returns
    -------
    beta_ac [Pa]
    """
    p, v0, B, v_T = _tait_terms(p, T, b1, b2, b3, b4, b5, b6, b7, b8, b9, c1)
    v = v0 * (1.0 - c1 * np.log1p(p / B)) + v_T  # eq. (17)
    dv_dp = -v0 * c1 / (B + p) - b9 * v_T
    return -v / dv_dp  # eq. (6)


def melt_pressure_derivative(p_ac, x_s, v_s, q_no, beta_ac, x_s0, r_s, A_ac, x_sf0=None):
    r"""Melt pressure rate in the antechamber, eqs. (21)-(22) of [1].

    .. math::
        \frac{\mathrm{d}p_{ac}}{\mathrm{d}t} = \begin{cases} 0, & x_s > x_{s,f0} \\
        \dfrac{\beta_{ac}}{x_{s0} + x_s + r_s(p_{ac} + \beta_{ac})}
        \Big(-v_s - \dfrac{q_{no}}{A_{ac}}\Big), & \text{else} \end{cases}

    (21) is the mass balance (16) with the volume (15) and eq. (6); (22) holds the
    decompressed melt at p0 until the screw touches it at x_s,f0.

    Parameters
    ----------
    p_ac : melt pressure [Pa, absolute]
    x_s : screw position [m]
    v_s : screw velocity [m/s]
    q_no : volume flow into the mold [m^3/s] (0 with the nozzle closed)
    beta_ac : melt bulk modulus at p_ac, eq. (20) or Tait [Pa]
    x_s0 : dead length [m]
    r_s : screw stiffness [m/Pa]
    A_ac : screw cross-section [m^2]
    x_sf0 : position where the screw touches the melt [m]; None: always in contact

    Returns
    -------
    dp_ac/dt [Pa/s]
    """
    p_ac = np.asarray(p_ac, dtype=float)
    x_s = np.asarray(x_s, dtype=float)
    rate = beta_ac / (x_s0 + x_s + r_s * (p_ac + beta_ac)) * (-np.asarray(v_s, dtype=float) - q_no / A_ac)  # eq. (21)
    if x_sf0 is None:
        return rate
    return np.where(x_s > x_sf0, 0.0, rate)  # eq. (22)
