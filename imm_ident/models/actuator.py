"""Line, orifice, actuator and ram of the valve-controlled machine, 6.4-6.20 of the thesis.

[1] Tuning of injection molding machine, Ch. 6 (the thesis, seeds/000), 6.3.3-6.3.6.
    Its equation images are lost; docs/models-valve.md writes down the equations
    reconstructed from the prose that these functions implement.

Sign convention (logs.md, binding): the ram position x is 0 at the front end stop and
positive to the rear, so injecting moves it down and v = dx/dt < 0 while injecting.
The actuator (both cylinders together, side A) holds V_a = V_a0 - A_a x: it *grows*
while injecting (dV_a/dt = -A_a v > 0 for v < 0), and its pressure pushes the ram
forward, i.e. towards negative x. [1] counts the ram velocity positive forward; its
A_a V_ram is our -A_a v.

Pressures are absolute [Pa]; the leak and the force on the ram act against the
ambient (tank) pressure p0, which is why those functions take `p0`.
"""

from __future__ import annotations

import numpy as np


def line_pressure_derivative(q_in, q_out, beta, V_l):
    r"""Pressure rate in the hydraulic line, 6.4-6.6 of [1].

    .. math:: \frac{dP_{line}}{dt} = \frac{\beta}{V_l}\,(Q_{pump} - Q_2)

    The flow balance of the line's control volume (6.4), with a rigid line
    (dV_l/dt = 0, 6.5), solved for the pressure rate (6.6 is its integral).

    Parameters
    ----------
    q_in : flow from the flow valve into the line Q_pump [m^3/s]
    q_out : flow out of the line through the orifice Q_2 [m^3/s]
    beta : oil bulk modulus [Pa]
    V_l : line volume [m^3]

    Returns
    -------
    dP_line/dt [Pa/s]
    """
    return beta / V_l * (np.asarray(q_in, dtype=float) - np.asarray(q_out, dtype=float))  # 6.5 in [1]


def saturate_line_pressure(p, p_max, p_min=0.0):
    r"""Line pressure limited by the relief valve, 6.7 of [1].

    .. math:: P_{line} = \min(\max(P, P_{min}), P_{max})

    [1] models the relief valve in the pump as a saturation of the line pressure:
    "pressures below zero are equal to zero" (zero gauge: pass p_min = p0 with
    absolute pressures) and nothing above the relief setting. In the simulator this is
    a limited integrator: held at the bound while the flow would push it beyond.

    Parameters
    ----------
    p : unlimited line pressure [Pa]
    p_max : relief setting [Pa]
    p_min : lower bound [Pa]

    Returns
    -------
    P_line [Pa]
    """
    return np.minimum(np.maximum(np.asarray(p, dtype=float), p_min), p_max)  # 6.7 in [1]


def orifice_flow(p_line, p_a, C_v):
    r"""Flow through the connector restriction from the line into the actuator, 6.8-6.13 of [1].

    .. math:: Q_2 = C_v \operatorname{sgn}(P_{line} - P_a) \sqrt{|P_{line} - P_a|}

    Bernoulli across a sudden area change with a minor loss K (6.8-6.11), solved for
    the flow (6.12); C_v = A sqrt(2/(rho K)) is the lumped orifice coefficient (6.13).
    The flow reverses with the pressure difference.

    Parameters
    ----------
    p_line : line pressure [Pa]
    p_a : actuator pressure [Pa]
    C_v : orifice coefficient [m^3 s^-1 Pa^-0.5] (reduced nearly to zero in packing,
        6.1.4.2 of [1])

    Returns
    -------
    Q_2 : flow into the actuator [m^3/s]
    """
    dp = np.asarray(p_line, dtype=float) - np.asarray(p_a, dtype=float)
    return C_v * np.sign(dp) * np.sqrt(np.abs(dp))  # 6.13 in [1]


def actuator_volume(x, A_a, V_a0):
    r"""Oil volume of the actuator (side A of both cylinders), 6.14-6.16 of [1].

    .. math:: V_a = V_{a0} - A_a x

    Parameters
    ----------
    x : ram position [m], positive to the rear
    A_a : actuator area [m^2]
    V_a0 : actuator volume at x = 0 [m^3]

    Returns
    -------
    V_a [m^3]
    """
    return V_a0 - A_a * np.asarray(x, dtype=float)


def actuator_pressure_derivative(q_2, v, p_a, x, A_a, V_a0, beta, C_1, p0=0.0):
    r"""Pressure rate in the actuator, 6.14-6.16 of [1].

    Flow balance of the front cylinder (6.14): the inflow fills the volume change,
    compresses the oil and leaks past the seals,

    .. math:: Q_2 = \frac{dV_a}{dt} + \frac{V_a}{\beta}\frac{dP_a}{dt} + C_1 (P_a - p_0),
              \quad \frac{dV_a}{dt} = -A_a v,

    solved for the pressure rate (6.15; 6.16 is its integral):

    .. math:: \frac{dP_a}{dt} = \frac{\beta}{V_{a0} - A_a x}\,\bigl(Q_2 + A_a v - C_1 (P_a - p_0)\bigr)

    With v < 0 (injecting) the volume grows and the pressure falls unless fed.

    Parameters
    ----------
    q_2 : flow into the actuator through the orifice [m^3/s]
    v : ram velocity [m/s], negative while injecting
    p_a : actuator pressure [Pa]
    x : ram position [m]
    A_a : actuator area [m^2]
    V_a0 : actuator volume at x = 0 [m^3]
    beta : oil bulk modulus [Pa]
    C_1 : leakage coefficient [m^3 s^-1 Pa^-1], leak to tank
    p0 : tank (ambient) pressure the seals leak to [Pa]; 0 for gauge p_a

    Returns
    -------
    dP_a/dt [Pa/s]
    """
    V_a = actuator_volume(x, A_a, V_a0)
    leak = C_1 * (np.asarray(p_a, dtype=float) - p0)
    return beta / V_a * (np.asarray(q_2, dtype=float) + A_a * np.asarray(v, dtype=float) - leak)  # 6.15 in [1]


def driving_force(p_a, A_a, p0=0.0):
    r"""Hydraulic force on the ram, counted along x (negative: pushes forward), 6.17 of [1].

    .. math:: F_a = -(P_a - p_0) A_a

    Parameters
    ----------
    p_a : actuator pressure [Pa]
    A_a : actuator area [m^2]
    p0 : pressure on the other side of the piston [Pa]; 0 for gauge p_a

    Returns
    -------
    F_a [N]
    """
    return -(np.asarray(p_a, dtype=float) - p0) * A_a


def ram_acceleration(p_a, A_a, F_f, m, p0=0.0):
    r"""Ram acceleration from the force balance, 6.17 and 6.19 of [1].

    .. math:: m \frac{dv}{dt} = -(P_a - p_0) A_a - F_f

    [1]'s m a = P_a A_a - F_f with the velocity counted positive forward; here along x
    (positive to the rear). F_f is the friction with the sign of v (6.18), so it
    opposes the motion; integrating twice gives the ram position (6.20).

    Parameters
    ----------
    p_a : actuator pressure [Pa]
    A_a : actuator area [m^2]
    F_f : friction force [N], with the sign of the velocity
    m : moving mass [kg]
    p0 : pressure on the other side of the piston [Pa]; 0 for gauge p_a

    Returns
    -------
    dv/dt [m/s^2]
    """
    return (driving_force(p_a, A_a, p0) - np.asarray(F_f, dtype=float)) / m  # 6.19 in [1]


def ram_friction(v, F_drive, F_c, D_v):
    r"""Friction acting on the ram, stick and slip, 6.18 of [1].

    Sliding (|v| >= D_v): the Coulomb force of `imm_ident.models.friction.coulomb_friction`,
    sgn(v) F_c. Below the breakaway velocity the ram is taken as not moving (6.18:
    "for small velocities (less than D_v) the system can be assumed to have no
    movement"): friction holds the driving force up to F_c (static friction, no separate
    static value is given), so the ram stays still while |F_drive| <= F_c and breaks
    away with kinetic friction F_c once the driving force exceeds it (a Karnopp stick
    band of half-width D_v).

    .. math::

        F_f = \begin{cases} \operatorname{sgn}(v) F_c & |v| \ge D_v \\
              F_{drive} & |v| < D_v,\ |F_{drive}| \le F_c \\
              \operatorname{sgn}(F_{drive}) F_c & |v| < D_v,\ |F_{drive}| > F_c \end{cases}

    Parameters
    ----------
    v : ram velocity [m/s]
    F_drive : driving force along x [N] (`driving_force`)
    F_c : Coulomb friction force [N]
    D_v : breakaway velocity [m/s]

    Returns
    -------
    F_f : friction force [N], along x with the sign of the motion it opposes
    """
    v = np.asarray(v, dtype=float)
    F_drive = np.asarray(F_drive, dtype=float)
    slide = np.sign(v) * F_c  # 6.18 in [1]
    stick = np.clip(F_drive, -F_c, F_c)
    return np.where(np.abs(v) >= D_v, slide, stick)
