"""Proportional pressure relief valve of the valve-controlled machine, 6.1.4.1 of the thesis.

[1] Tuning of injection molding machine, Ch. 6 (the thesis, seeds/000), 6.1.4.1.
    The equation images of [1] are lost; docs/models-valve.md writes down what these
    functions implement.

The relief setting limits the line pressure (6.7 of [1]). Calibration pressures are
what a gauge on the line reads at steady state (gauge [Pa]).
"""

from __future__ import annotations

import numpy as np


def relief_calibration(V, knots_x, knots_y, interpolation="linear"):
    r"""Steady line pressure set by the relief valve at a command voltage, 6.1.4.1 of [1].

    [1] simplifies the measured pressure response over 0.844-9.91 V (1.07e6-1.75e7 Pa)
    into two continuous linear functions: with three knots (V_0, p_0), (V_1, p_1),
    (V_2, p_2),

    .. math::

        p(V) = \begin{cases} p_0 + \frac{p_1 - p_0}{V_1 - V_0}(V - V_0) & V \le V_1 \\
               p_1 + \frac{p_2 - p_1}{V_2 - V_1}(V - V_1) & V > V_1 \end{cases}

    held at the end values outside [V_0, V_2] (the valve's range). More knots give more
    lines; 'pchip' a smooth monotone curve.

    Parameters
    ----------
    V : relief-valve command voltage [V]
    knots_x : knot voltages [V], strictly increasing
    knots_y : steady pressures at the knots [Pa, gauge]
    interpolation : 'linear' (the thesis' lines) or 'pchip'

    Returns
    -------
    p_set : steady pressure [Pa, gauge], same shape as V
    """
    from imm_ident.models.curves import evaluate_curve

    return evaluate_curve((knots_x, knots_y, interpolation), V)


def relief_voltage(p_set, knots_x, knots_y):
    """Inverse of a linear `relief_calibration`: voltage for a wanted pressure, 6.1.4.1 of [1].

    The thesis' experimental controller uses the calibration this way (open loop).
    Pressures outside the calibrated range give the end voltages.

    Parameters
    ----------
    p_set : wanted steady pressure [Pa, gauge]
    knots_x : knot voltages [V]
    knots_y : steady pressures at the knots [Pa, gauge], strictly increasing

    Returns
    -------
    V : command voltage [V]
    """
    return np.interp(np.asarray(p_set, dtype=float), np.asarray(knots_y, float), np.asarray(knots_x, float))


def second_order_step(t, t_step, p_from, p_to, wn, zeta, delay):
    r"""Pressure transient after a step of the relief setting, 6.1.4.1 of [1].

    [1]: "the transient response of the pressure looked like an under-damped 2nd order
    system, with a time delay", modelled by the transfer function

    .. math:: \frac{P(s)}{P_{set}(s)} = \frac{\omega_n^2 e^{-s t_d}}{s^2 + 2\zeta\omega_n s + \omega_n^2}

    so that a step from p_from to p_to at t_step gives, with T = t - t_step - t_d >= 0,

    .. math:: p(t) = p_{to} - (p_{to} - p_{from})\, e^{-\zeta\omega_n T}
              \left(\cos\omega_d T + \frac{\zeta}{\sqrt{1-\zeta^2}}\sin\omega_d T\right),
              \quad \omega_d = \omega_n\sqrt{1-\zeta^2}

    (and the critically / over-damped forms for zeta >= 1); p = p_from before
    t_step + t_d.

    Parameters
    ----------
    t : time [s]
    t_step : time of the voltage step [s]
    p_from : pressure before the step [Pa]
    p_to : steady pressure after the step [Pa]
    wn : natural frequency omega_n [rad/s]
    zeta : damping ratio [1]
    delay : dead time t_d [s]

    Returns
    -------
    p : pressure [Pa], same shape as t
    """
    t = np.asarray(t, dtype=float)
    T = np.maximum(t - t_step - delay, 0.0)
    a = zeta * wn
    if zeta < 1.0:
        wd = wn * np.sqrt(1.0 - zeta * zeta)
        g = np.exp(-a * T) * (np.cos(wd * T) + zeta / np.sqrt(1.0 - zeta * zeta) * np.sin(wd * T))
    elif zeta == 1.0:
        g = np.exp(-wn * T) * (1.0 + wn * T)
    else:
        r = wn * np.sqrt(zeta * zeta - 1.0)
        s1, s2 = -a + r, -a - r
        g = (s1 * np.exp(s2 * T) - s2 * np.exp(s1 * T)) / (s1 - s2)
    return p_to - (p_to - p_from) * g
