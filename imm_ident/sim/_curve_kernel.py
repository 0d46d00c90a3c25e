"""Profile curves in the compiled kernels: the one evaluation both simulators use.

The scalar twin of `imm_ident.models.curves.hermite_eval` (tests/sim/test_curve_kernel.py
checks that they agree): the knots of `curves.curve_knots` (x, y, and the pchip slopes,
or nan slopes for a linear curve), held at the end values outside the curve's range.
"""

from __future__ import annotations

import math

from imm_ident.sim._compile import helper


@helper
def curve_at(xk, yk, mk, x, lo):
    """(value, interval) of the curve (xk, yk, mk) at x.

    `lo` is a guess of the interval (xk[lo] <= x < xk[lo + 1], 0 <= lo <= n - 2), for
    example the one of the previous call: it is kept when x lies in it, else the interval
    is found by bisection. Outside the knots the curve is held at its end value (the
    interval returned is then `lo` unchanged).
    """
    n = xk.size
    if n == 1 or x <= xk[0]:
        return yk[0], lo
    if x >= xk[n - 1]:
        return yk[n - 1], lo
    if not (xk[lo] <= x < xk[lo + 1]):
        lo = 0
        hi = n - 1
        while hi - lo > 1:
            mid = (lo + hi) >> 1
            if xk[mid] <= x:
                lo = mid
            else:
                hi = mid
    h = xk[lo + 1] - xk[lo]
    s = (x - xk[lo]) / h
    if math.isnan(mk[0]):
        return yk[lo] + s * (yk[lo + 1] - yk[lo]), lo
    s2 = s * s
    s3 = s2 * s
    return ((2 * s3 - 3 * s2 + 1) * yk[lo] + (s3 - 2 * s2 + s) * h * mk[lo]
            + (-2 * s3 + 3 * s2) * yk[lo + 1] + (s3 - s2) * h * mk[lo + 1]), lo
