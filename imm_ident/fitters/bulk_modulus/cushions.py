"""The compression samples of a melt cushion test, in blocks (eq. (21) of [1] with q_no = 0).

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

The melt pressure is the `melt_pressure` channel when the log has one, else it comes from
the cylinder pressure by the force balance (1) with the fitted friction (2), the
screw-barrel friction (3)-(4) and the inertia of (5); its zero error is taken before the
melt contact (`cushion_zero`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from imm_ident.errors import FitFailed
from imm_ident.fitters.core import upstream
from imm_ident.fitters.core.access import ambient, constant, has_value, value
from imm_ident.fitters.core.offsets import runs
from imm_ident.fitters.core.servo_logs import Signals, prepare
from imm_ident.fitters.core.signals import grow
from imm_ident.fitters.core.upstream import Default

__all__ = ["CushionData", "cushion_samples", "cushion_zero", "melt_pressure_from_force"]


@dataclass
class CushionData:
    """One melt cushion log's compression samples, in blocks."""

    log: str
    t: np.ndarray
    p: np.ndarray  # melt pressure [Pa abs]
    dp: np.ndarray  # [Pa/s]
    x: np.ndarray  # [m]
    v: np.ndarray  # [m/s]
    block: np.ndarray
    dt: float
    sigma_p: float  # white noise of the melt pressure used [Pa]
    contact: float  # screw position where the melt pressure starts to rise [m]
    source: str  # "melt_pressure" or "force balance"

    @property
    def starts(self) -> np.ndarray:
        return np.flatnonzero(np.diff(self.block, prepend=-1))


def melt_pressure_from_force(sig: Signals, profile: dict[str, Any], polymer: str, warnings: list[str], used: list[Default] | None = None) -> np.ndarray:
    """Melt pressure [Pa gauge] from the force balance (1) with the inertia of (5).

    A friction parameter the friction fit left undetermined takes its sourced default
    (`core.upstream`, recorded in `used`)."""
    from imm_ident.models.friction import cylinder_friction, screw_friction

    A_ci = constant(profile, "cylinder_area", "bulk-modulus")
    m_s = constant(profile, "moving_mass", "bulk-modulus")
    D_s = constant(profile, "screw_diameter", "bulk-modulus")
    A_ac = math.pi / 4 * D_s**2
    used = [] if used is None else used
    fr = [upstream.value(profile, ("friction", k), needed_by="bulk-modulus", used=used) for k in ("d_v", "d_q", "d_c", "v_t0")]
    v = sig.smooth("screw_position", deriv=1)
    a = np.gradient(v, sig.dt)
    F = cylinder_friction(v, *fr)  # eq. (2)
    keys = [("polymers", polymer, "screw_friction"), ("polymers", polymer, "flow_index"), ("constants", "wetted_length")]
    if all(has_value(profile, k) for k in keys):
        d_s, n, L_w = (value(profile, k, needed_by="bulk-modulus") for k in keys)
        F = F + screw_friction(v, sig.smooth("screw_position"), d_s, L_w, A_ac, n)  # eqs. (3)-(4)
    else:
        warnings.append(f"polymers.{polymer}.screw_friction, flow_index or constants.wetted_length missing: the screw-barrel friction (3)-(4) is left out of the force balance")
    # eq. (1) with (5): m_s a = A_ac p_ac - 2 A_ci p_ci - F_fr  (gauge pressures)
    return (2.0 * A_ci * sig.smooth("cylinder_pressure") + F + m_s * a) / A_ac


def cushion_samples(log: Any, profile: dict[str, Any], polymer: str, warnings: list[str], *, t_block: float = 0.1, p_contact: float = 2e6, used: list[Default] | None = None) -> CushionData:
    """Samples of one melt cushion log with the melt compressed (p_ac > p_contact gauge)."""
    from imm_ident.fitters.segments import noise_sigma

    p0 = ambient(profile)
    has_melt = "melt_pressure" in log
    req = ["screw_position"] + (["melt_pressure"] if has_melt else ["cylinder_pressure"])
    sig = prepare(log, req, ["screw_velocity"], "bulk-modulus", t_a=0.01)
    if has_melt:
        p_g = sig.smooth("melt_pressure")
        sigma_p = noise_sigma(sig.raw["melt_pressure"])
        source = "melt_pressure"
    else:
        p_g = melt_pressure_from_force(sig, profile, polymer, warnings, used)
        sigma_p = noise_sigma(sig.raw["cylinder_pressure"]) * 2 * constant(profile, "cylinder_area", "bulk-modulus") / (math.pi / 4 * constant(profile, "screw_diameter", "bulk-modulus") ** 2)
        source = "force balance (1)"
    zero = cushion_zero(p_g, sigma_p, sig.dt, skip=sig.window_a)
    if zero is not None:
        p_g = p_g - zero
        if abs(zero) > max(3.0 * sigma_p, 1e5):
            warnings.append(f"{log.name}: melt pressure ({source}) {zero / 1e5:+.2f} bar before the melt contact taken as a sensor offset and removed")
    dp = np.gradient(p_g, sig.dt)
    x = sig.smooth("screw_position")
    v = np.gradient(x, sig.dt)
    # in contact: clearly above ambient over the whole smoothing window, so that no
    # smoothed sample reaches back over the pressure's kink at the melt contact (or at
    # the lift-off): smoothing spreads the kink over the window (50 ms at 100 Hz) and
    # moves pressure rise out of the first block that the screw's travel still shows,
    # which biased beta0 low by up to a quarter on slow logs. The block sums need runs
    # without gaps
    ok = ~grow(~(p_g > p_contact), sig.window_a // 2)
    ok[: sig.window_a] = False
    ok[-sig.window_a :] = False
    nb = max(2, int(round(t_block / sig.dt)))
    block = np.full(sig.t.size, -1)
    k = 0
    pieces = runs(ok)
    for i0, i1 in pieces:
        if i1 - i0 < nb // 2:
            ok[i0:i1] = False
            continue
        nblk = max(1, (i1 - i0) // nb)
        block[i0:i1] = k + np.minimum((np.arange(i0, i1) - i0) // nb, nblk - 1)
        k += nblk
    if not ok.any():
        raise FitFailed(f"bulk-modulus: the melt pressure never exceeds {p_contact / 1e5:.0f} bar in this melt cushion log", path=log.path)
    # contact: the position where the melt pressure first rises
    i_c = int(np.argmax(ok))
    return CushionData(log.name, sig.t[ok], p_g[ok] + p0, dp[ok], x[ok], v[ok], block[ok], sig.dt, max(sigma_p, 1.0), float(x[i_c]), source)


def cushion_zero(p_g: np.ndarray, sigma_p: float, dt: float, *, skip: int = 0, limit: float = 1e7, min_samples: int = 8) -> float | None:
    """The melt pressure's zero error [Pa] from the samples before the melt contact, where
    the melt is at ambient pressure (22); None when the log has no such stretch.

    A melt sensor's zero error is a percent or two of its range, tens of bar: taken as
    pressure it shifts beta(p) of (20) and, above the 20 bar contact threshold, puts the
    approach to the melt among the compression samples. The contact is where the
    pressure leaves its level at the start of the log (`filling.pressure_rise`); a start
    further than `limit` [Pa] or a tenth of the peak from zero is not at ambient (a log
    cut inside the compression) and gives None.
    """
    from imm_ident.fitters.filling import pressure_rise

    p = np.asarray(p_g, float)[skip:]
    if p.size < 2 * min_samples:
        return None
    i_rise = pressure_rise(p, 0, max(sigma_p, 1.0), dt)
    if i_rise < min_samples:
        return None
    base = p[: i_rise - max(1, int(round(0.01 / dt)))]
    if base.size < min_samples:
        return None
    zero = float(np.median(base))
    if abs(zero) > min(limit, 0.1 * float(np.max(p))):
        return None
    return zero
