"""One step of the servo-pump kernel's integrator: ROS2 with a reused Jacobian.

The fixed-step, linearly implicit two-stage Rosenbrock-W method ROS2 of Verwer, Spee,
Blom and Hundsdorfer (SIAM J. Sci. Comput. 20, 1999), L-stable and of order two for any
approximation of the Jacobian (here finite differences, refreshed when the caller asks).
"""

from __future__ import annotations

import math

from imm_ident.sim._compile import helper
from imm_ident.sim._servo_rhs import rhs

GAMMA = 1.0 + 1.0 / math.sqrt(2.0)  # ROS2

@helper
def _lusolve(LU, perm, b, out):
    n = LU.shape[0]
    for i in range(n):
        out[i] = b[perm[i]]
    for i in range(n):
        s = out[i]
        for j in range(i):
            s -= LU[i, j] * out[j]
        out[i] = s
    for i in range(n - 1, -1, -1):
        s = out[i]
        for j in range(i + 1, n):
            s -= LU[i, j] * out[j]
        out[i] = s / LU[i, i]


@helper
def ros2_step(t, y, h, P, rx, ry, rm, n0, n1, xsv0, xsv1, at_stop, contact, filled, t_fe, r_fe, ynew, work, J, W, perm, scale, jstate):
    """One ROS2 step of length h from (t, y) into ynew; n0/n1 and xsv0/xsv1 are the inputs at t and t+h.

    The finite-difference Jacobian J is recomputed when jstate[0] > 0 (the caller asks
    for it every few steps and after every event) and kept otherwise: ROS2 is a W-method,
    of order two with any approximation of the Jacobian. W = I - gamma h J is factorised
    again only when J or h changed (jstate[1] holds the h of the factors). All
    right-hand side evaluations go through one call site, which keeps the code small.
    """
    f0 = work[0]
    f1 = work[1]
    yp = work[2]
    k1 = work[3]
    k2 = work[4]
    new_jac = jstate[0] > 0.0
    n_eval = 7 if new_jac else 2
    for e in range(n_eval):
        for i in range(5):
            yp[i] = y[i]
        te = t
        ne = n0
        xe = xsv0
        d = 0.0
        stage2 = e == n_eval - 1
        if not stage2 and e >= 1:
            d = 1.5e-8 * max(abs(y[e - 1]), scale[e - 1])
            yp[e - 1] = y[e - 1] + d
        elif stage2:
            # W k1 = f(t, y); stage 2: W k2 = f(t + h, y + h k1) - 2 k1
            if new_jac or jstate[1] != h:
                for i in range(5):
                    for j in range(5):
                        W[i, j] = -GAMMA * h * J[i, j]
                    W[i, i] += 1.0
                # LU with partial pivoting, in place (n from the shape: no unrolled copy of
                # the loops, which only slowed the compilation)
                n = W.shape[0]
                for kk in range(n):
                    perm[kk] = kk
                for kk in range(n):
                    piv = kk
                    amax = abs(W[kk, kk])
                    for i in range(kk + 1, n):
                        if abs(W[i, kk]) > amax:
                            amax = abs(W[i, kk])
                            piv = i
                    if piv != kk:
                        for j in range(n):
                            tmp = W[kk, j]
                            W[kk, j] = W[piv, j]
                            W[piv, j] = tmp
                        tp = perm[kk]
                        perm[kk] = perm[piv]
                        perm[piv] = tp
                    akk = W[kk, kk]
                    for i in range(kk + 1, n):
                        W[i, kk] /= akk
                        f = W[i, kk]
                        if f != 0.0:
                            for j in range(kk + 1, n):
                                W[i, j] -= f * W[kk, j]
                jstate[1] = h
            _lusolve(W, perm, f0, k1)
            for i in range(5):
                yp[i] = y[i] + h * k1[i]
            te = t + h
            ne = n1
            xe = xsv1
        rhs(te, yp, P, rx, ry, rm, ne, xe, at_stop, contact, filled, t_fe, r_fe, f1)
        if e == 0:
            for i in range(5):
                f0[i] = f1[i]
        elif not stage2:
            j = e - 1
            for i in range(5):
                J[i, j] = (f1[i] - f0[i]) / d
    jstate[0] = 0.0
    for i in range(5):
        f1[i] -= 2.0 * k1[i]
    _lusolve(W, perm, f1, k2)
    for i in range(5):
        ynew[i] = y[i] + h * (1.5 * k1[i] + 0.5 * k2[i])
    if at_stop:
        ynew[0] = y[0]
        ynew[1] = 0.0
    for i in range(2, 5):
        if ynew[i] < 0.0:
            ynew[i] = 0.0  # an empty volume (m = 0) or p_ac = 0; never reached in practice
