"""Proportional flow valve of the valve-controlled machine, 6.1-6.3 of the thesis.

[1] Tuning of injection molding machine, Ch. 6 (the thesis, seeds/000), 6.1.3.1 and
    6.3.2. The equation images of [1] are lost; docs/models-valve.md writes down the
    equations reconstructed from its prose that these functions implement.

Pressures are absolute [Pa] (only differences enter here).
"""

from __future__ import annotations

import numpy as np


def flow_coefficient(V, curve_x, curve_y, dead_zone, saturation, interpolation="linear"):
    r"""Flow coefficient of the valve at a command voltage, 6.1-6.2 of [1].

    .. math::

        K_v(V) = \begin{cases} 0 & V \le V_{dz} \\
                 k(V) & V_{dz} < V < V_{sat} \\
                 k(V_{sat}) & V \ge V_{sat} \end{cases}

    where k is the manufacturer's curve (C_q of 6.1 lumped with the orifice area and
    density, "Q_nom" of [1]): no flow through the dead zone (below 1.71 V on the
    thesis valve), constant once the valve is wide open (above 9.1 V).

    Parameters
    ----------
    V : flow-valve command voltage [V]
    curve_x : voltages of the curve's knots [V], strictly increasing
    curve_y : K_v at the knots [m^3 s^-1 Pa^-0.5]
    dead_zone : dead-zone voltage V_dz [V]
    saturation : saturation voltage V_sat [V]
    interpolation : 'linear' or 'pchip', as the profile curve says

    Returns
    -------
    K_v : flow coefficient [m^3 s^-1 Pa^-0.5], >= 0, same shape as V
    """
    from imm_ident.models.curves import evaluate_curve

    V = np.asarray(V, dtype=float)
    Vc = np.clip(V, dead_zone, saturation)  # constant above saturation, 6.2 in [1]
    k = np.asarray(evaluate_curve((curve_x, curve_y, interpolation), Vc), dtype=float)
    k = np.where(V <= dead_zone, 0.0, np.maximum(k, 0.0))  # dead zone, 6.2 in [1]
    return float(k) if k.ndim == 0 else k


def valve_flow(K_v, p_sup, p_line):
    r"""Volume flow through the flow valve from the pump into the line, 6.1-6.2 of [1].

    .. math:: Q = K_v(V) \sqrt{P_{sup} - P_{line}}

    Bernoulli through a restrictor (6.1) with the pressure differential across the
    valve, P_sup - P_line; the valve is a pump-side metering valve, so no reverse flow:
    the flow is zero when P_line >= P_sup.

    Parameters
    ----------
    K_v : flow coefficient [m^3 s^-1 Pa^-0.5] (from `flow_coefficient`)
    p_sup : supply pressure of the pump [Pa] (constant, 6.1.3.1)
    p_line : line pressure [Pa], same reference as p_sup

    Returns
    -------
    Q : volume flow into the line [m^3/s], >= 0
    """
    dp = np.asarray(p_sup, dtype=float) - np.asarray(p_line, dtype=float)
    return np.asarray(K_v, dtype=float) * np.sqrt(np.maximum(dp, 0.0))  # 6.2 in [1]


def delayed_command(t, t_cmd, V_cmd, delay):
    r"""Command seen at the actuator through the line delay, 6.3 of [1].

    .. math:: Q(t) = K_v(V(t - \tau)) \sqrt{P_{sup} - P_{line}(t)}

    The transmission lines are a pure dead time tau on the valve command (their
    own dynamics are neglected in 6.3.2 of [1]). Before the first sample the first
    command is held, after the last the last one.

    Parameters
    ----------
    t : times to evaluate [s]
    t_cmd : command sample times [s], increasing
    V_cmd : command samples [V]
    delay : line delay tau [s]

    Returns
    -------
    V : delayed command [V], linearly interpolated between samples
    """
    return np.interp(np.asarray(t, dtype=float) - delay, t_cmd, V_cmd)
