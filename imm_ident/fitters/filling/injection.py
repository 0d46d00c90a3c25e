"""Steps 1-3 of `fit filling` for each injection log: melt pressure, fill start, r_no.

[1] Froehlich, Kemmetmueller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (seeds/001).

- `prepare`: the melt pressure p_ac (melt sensor, else force balance (1), see
  `fitters.melt`) with the pressure before the melt contact taken as ambient (22), which
  removes a constant sensor offset; the fill start x_s,f0 of the log from the early rise
  (pure compression, (21) with q_no = 0 integrated back to p0: `compression_offset`); the
  flow into the mold q_no from (21) and the pointwise resistance r_no of (23).
- `packing_pressure`: the packing fit's melt pressure, the force balance (1) on the
  cylinder pressure combined with the melt sensor where the profile has friction.
- `fill_start`: the fill start of the mold from those of its logs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Sequence

import numpy as np

from imm_ident.errors import LogError
from imm_ident.fitters.core.stats import effective_samples_factor
from imm_ident.fitters.melt import (
    MeltSignals,
    ProcessConstants,
    _noise_sigma,
    _quantum,
    bulk_modulus,
    melt_signals,
    mold_inflow,
    mold_inflow_sigma,
)
from imm_ident.models.antechamber import melt_compliance

# the largest relative noise of q_no at which a sample enters ln r_no (see `prepare`)
MAX_REL_FLOW_SD = 0.25


@dataclass
class Prepared:
    """One injection log after steps 1-3: signals, fill start, pointwise resistance."""

    sig: MeltSignals
    i_move: int  # first sample of the injection stroke
    i_f0: int  # first sample after the melt contact
    x_f0: float  # fill start estimate of this log [m]
    x_f0_sd: float  # its spread [m]
    t_f0: float
    offset: float  # pressure offset removed [Pa]
    q: np.ndarray  # flow into the mold [m^3/s]
    ln_r: np.ndarray  # ln of the pointwise resistance (nan where undefined)
    sd_ln_r: np.ndarray  # its 1-sigma noise
    sd_q: np.ndarray | None = None  # 1-sigma noise of q [m^3/s]
    t_fe: float = math.nan  # fill end time of this log [s]
    i_fe: int = -1
    x_raw: np.ndarray | None = None  # the encoder's position on the grid, unsmoothed [m]
    p_pack: np.ndarray | None = None  # gauge melt pressure for the packing fit, unsmoothed [Pa]
    sigma_pack: float = math.nan  # noise of p_pack [Pa]
    pack_source: str = ""
    x_quantum: float = 0.0  # the encoder count [m] (0: none seen)
    offset_sd: float = 0.0  # standard error of `offset` [Pa]


def first_true(mask: np.ndarray, start: int = 0) -> int:
    """Index of the first True of `mask` at or after `start` (-1 if none)."""
    idx = np.flatnonzero(mask[start:])
    return int(idx[0] + start) if idx.size else -1


def compression_offset(p_gauge: np.ndarray, x_s: np.ndarray, c: ProcessConstants, steps: int = 24) -> np.ndarray:
    """Screw travel [m] that compresses the melt from p0 to `p_gauge` with q_no = 0.

    (21) of [1] with q_no = 0 is dp/dt = -K(p, x) v_s, i.e. dx/dp = -1/K with 1/K of
    `models.antechamber.melt_compliance`; integrated from p_gauge down to 0 (midpoint
    rule in p, x updated on the way), it gives x_s,f0 - x_s.
    """
    p_gauge = np.asarray(p_gauge, dtype=float)
    x = np.asarray(x_s, dtype=float).copy()
    h = p_gauge / steps
    for k in range(steps):
        p = p_gauge - k * h
        inv_k = melt_compliance(x, p + c.p0, bulk_modulus(p, c), c.x_s0, c.r_s)  # 1/K of (21)
        x_mid = x + 0.5 * h * inv_k
        pm = p - 0.5 * h  # midpoint rule in p
        x = x + h * melt_compliance(x_mid, pm + c.p0, bulk_modulus(pm, c), c.x_s0, c.r_s)
    return x - np.asarray(x_s, dtype=float)


def pressure_rise(p_raw: np.ndarray, i_move: int, sigma: float, dt: float, *, valid: np.ndarray | None = None,
                  hold: float = 0.01, persist: float = 0.03, z: float = 6.0) -> int:
    """First sample at or after `i_move` from which the melt pressure stays clearly above
    its level at the start of the stroke (-1 if it never does).

    By (22) of [1] the pressure is p0 until the screw touches the melt. A threshold
    relative to the peak (a share of it) is no contact detector: after a runner of low
    resistance the filling pressure can lie below 5 % of a packing test's peak, and the
    whole runner stretch was then taken for the baseline (its pressure for the sensor's
    zero, the gate for the contact). Here the reference is the median of the samples
    before the stroke (or its first `hold` [s] when there are none), and the rise the
    first sample whose forward mean over `hold` [s] exceeds it by `z` of that mean's
    noise (`sigma` [Pa] white) and stays above for `persist` [s]: a spike of a few
    samples (the stroke's acceleration in the force balance (1)) is not the contact.
    """
    p = np.asarray(p_raw, dtype=float)
    ok = np.ones(p.size, dtype=bool) if valid is None else np.asarray(valid, dtype=bool)
    m = max(3, int(round(hold / dt)))
    k = max(m, int(round(persist / dt)))
    before = p[max(0, i_move - 10 * m) : i_move]
    before = before[ok[max(0, i_move - 10 * m) : i_move]]
    ref = float(np.median(before)) if before.size >= 3 else float(np.median(p[i_move : i_move + m]))
    cs = np.concatenate([[0.0], np.cumsum(np.where(ok, p, ref))])
    fwd = (cs[m:] - cs[:-m]) / m  # fwd[i]: mean of p[i : i + m]
    above = (fwd > ref + z * sigma / math.sqrt(m)) & ok[: fwd.size]
    # persistent: above at every one of the next k samples
    run = np.convolve(above.astype(float), np.ones(k), "valid") >= k - 0.5
    i = first_true(run, i_move)
    return i


def prepare(log, c: ProcessConstants, *, window: float, needed_by: str = "filling") -> Prepared:
    """Steps 1-3 of the module docstring for one log."""
    from imm_ident.models.mold import filling_resistance_from_flow

    sig = melt_signals(log, c, window=window, needed_by=needed_by)
    v = sig.v_s
    vmax = float(np.max(-v[sig.valid])) if sig.valid.any() else 0.0
    if not vmax > 1e-3:
        raise LogError("no injection stroke: the screw never moves forward faster than 1 mm/s", path=log.path)
    i_move = first_true((-v > 0.3 * vmax) & sig.valid)
    p = sig.p_ac
    pmax = float(np.max(p[i_move:][sig.valid[i_move:]]))
    # the rise: where the pressure leaves the level it had when the stroke began; the
    # baseline before it is ambient by (22)
    i_rise = pressure_rise(sig.p_raw, i_move, max(sig.sigma_p, 1.0), sig.dt, valid=sig.valid)
    guard = max(2, int(round(0.5 * sig.window / sig.dt)))
    base_end = i_rise - guard
    # a controller's cycle export may start with the stroke: one sample at rest is a baseline
    if i_rise < 0 or base_end < 1:
        raise LogError("melt contact not found: the melt pressure does not rise during the injection stroke", path=log.path)
    # the stroke before the contact; the screw at rest before it when that is short
    base_start = i_move if base_end - i_move >= 5 else 0
    base = sig.p_raw[base_start:base_end]
    offset = float(np.median(base))
    sigma = max(sig.sigma_p, 1.0)
    # a median's standard error over the baseline's independent samples
    offset_sd = 1.2533 * sigma * math.sqrt(effective_samples_factor(base) / base.size) if base.size > 1 else sigma
    p_raw = sig.p_raw - offset
    p_s = sig.p_ac - offset
    sig = replace(sig, p_raw=p_raw, p_ac=p_s)
    # early rise: above the noise, and while the melt is only compressed (q_no from (21)
    # below 5 % of the screw's displacement flow; q_no grows like p^(1/n))
    q = mold_inflow(sig, c)
    with np.errstate(divide="ignore", invalid="ignore"):
        frac = q / (c.A_ac * np.abs(v))
    p_lo = max(5.0 * sigma, 0.003 * pmax)
    # the last baseline sample before the rise (a spike earlier on, from the start of
    # the stroke's acceleration in the force balance, is not the contact)
    below = np.flatnonzero(p_raw[i_move:i_rise] < p_lo / 2.0)
    i0 = i_move + (int(below[-1]) + 1 if below.size else 0)
    i_lo = first_true(p_raw > p_lo, i0)
    i_end = first_true((frac > 0.05) & (p_raw > p_lo) & (np.arange(frac.size) > i_lo + 2), i_lo)
    sel = np.arange(i0, i_end if i_end > 0 else i0 + 1)
    sel = sel[(p_raw[sel] >= p_lo) & (p_s[sel] < 0.5 * pmax)]
    if sel.size < 2:  # no clean compression stretch: the first samples above the noise
        sel = np.arange(i0, i0 + 4)
        sel = sel[(sel < p_raw.size) & (p_raw[sel] >= p_lo)]
        if sel.size == 0:
            sel = np.array([i0])
    est = sig.x_s[sel] + compression_offset(p_raw[sel], sig.x_s[sel], c)
    x_f0 = float(np.median(est))
    x_f0_sd = float(1.2533 * np.std(est) / math.sqrt(sel.size)) if sel.size > 1 else float("nan")
    i_f0 = first_true(sig.x_s <= x_f0, i_move)
    t_f0 = float(np.interp(-x_f0, -sig.x_s[i_move:], sig.t[i_move:])) if i_f0 > 0 else float(sig.t[i0])
    sd_q = mold_inflow_sigma(sig, c, sig.sigma_v, sig.sigma_dp)
    n = c.n if c.n is not None else 1.0  # flow-index runs without n: ln_r unused there
    r = filling_resistance_from_flow(q, p_s + c.p0, c.p0, n, c.A_no)
    with np.errstate(divide="ignore", invalid="ignore"):
        ln_r = np.log(r)
        sd = np.hypot(sigma / np.maximum(p_s, 1.0), n * sd_q / np.maximum(q, 1e-30))
    bad = ~np.isfinite(ln_r) | ~sig.valid | (q <= 0) | (p_s <= 3 * sigma)
    # ln q_no is linear in the flow's noise only while that is small against the flow: where
    # the screw creeps (a slow stroke stalling against the mold) q_no from (21) is mostly
    # noise, the samples with q <= 0 are dropped and the rest overstate the flow; with a
    # small n that is a small sd of ln r (inside the 0.3 cut of `build_curve`) but a bias
    # that the bins' medians take in (ln r -0.4 over the last 0.1 mm of a creeping stroke)
    bad |= sd_q > MAX_REL_FLOW_SD * q
    # the contact transient: a good part of the stroke still compresses the melt, and the
    # smoothed derivatives are biased within a window of the kink at the contact (a
    # compression share of 10-40 % left zoo-1-022's r_no,x 17 % low 2.5 mm below x_s,f0)
    bad |= (q < 0.9 * c.A_ac * np.abs(v)) & (sig.x_s > x_f0 - 3e-3)
    bad[: max(i_f0, 0) + int(round(2.0 * sig.window / sig.dt))] = True
    ln_r[bad] = np.nan
    sd[bad] = np.nan
    ch = log["screw_position"]
    x_raw = np.interp(sig.t, ch.t, ch.values)
    return Prepared(sig, i_move, i_f0, x_f0, x_f0_sd, t_f0, offset, q, ln_r, sd, sd_q,
                    x_raw=x_raw, p_pack=p_raw, sigma_pack=sig.sigma_p, pack_source=sig.source, x_quantum=_quantum(ch.values), offset_sd=offset_sd)


def packing_pressure(log, pr: Prepared, c_fb: ProcessConstants | None, *, window: float, max_rms: float = 3e5) -> str | None:
    """Put the force-balance melt pressure (1) into `pr.p_pack` when it is the better one.

    In packing the screw nearly stands still, so the force balance (1) with (5) is accurate
    (friction and inertia terms of a few bar), and the cylinder pressure transducer's noise
    times 2 A_ci / A_ac is about a fifth of a 2500-bar melt sensor's. The force balance
    also gives the level: the melt sensor is aligned to it by the median difference over
    the high-pressure part of the log, because its own zero, taken from the short stroke
    before the melt contact, is uncertain by a bar or two, and an error of that size in
    the packing pressure moves r_fz and t_fz1 by about 10 %. When the two disagree by more than `max_rms` [Pa] rms (25 ms averages, i.e. the
    friction in the profile does not fit this log) the melt sensor is kept; returns a
    warning then, else None.
    """
    if c_fb is None or pr.sig.source != "melt_pressure" or "cylinder_pressure" not in log:
        return None
    s2 = melt_signals(log, c_fb, window=window, prefer_melt_sensor=False)
    s = pr.sig
    p_fb = np.interp(s.t, s2.t, s2.p_raw)
    ok = np.interp(s.t, s2.t, s2.valid.astype(float)) > 0.5
    hi = ok & s.valid & (s.p_ac > 0.5 * float(np.max(s.p_ac[s.valid])))
    if hi.sum() < 50:
        return None
    d = s.p_raw - p_fb
    level = float(np.median(d[hi]))
    k = max(1, int(round(0.025 / s.dt)))
    dd = np.convolve(np.where(hi, d - level, 0.0), np.ones(k), "valid") / k
    cnt = np.convolve(hi.astype(float), np.ones(k), "valid") / k
    rms = float(np.sqrt(np.mean(dd[cnt > 0.999] ** 2))) if np.any(cnt > 0.999) else math.inf
    if not rms < max_rms:
        return f"{log.name}: force-balance melt pressure differs from the melt sensor by {rms / 1e5:.1f} bar rms in packing; the packing fit uses the melt sensor"
    # the two measurements' noise is independent: weighted by their inverse variances
    s_fb, s_m = _noise_sigma(p_fb[hi]), _noise_sigma(s.p_raw[hi])
    if not (s_fb > 0 and s_m > 0):
        return None
    w_fb = s_m**2 / (s_m**2 + s_fb**2)
    pr.p_pack = np.where(ok, w_fb * p_fb + (1.0 - w_fb) * (s.p_raw - level), s.p_raw - level)
    pr.sigma_pack = float(s_fb * s_m / math.hypot(s_fb, s_m))
    pr.pack_source = f"force balance (1) and melt sensor, weights {w_fb:.2f} : {1.0 - w_fb:.2f}"
    return None




@dataclass(frozen=True)
class FillStart:
    """The mold's fill start x_s,f0 from its logs."""

    x: float  # median of the logs' fill starts [m]
    stderr: float  # its standard error (nan: one log with one early-rise sample) [m]
    spread: float  # largest difference between the logs [m]

    @property
    def warning(self) -> str | None:
        """A warning when the logs disagree by more than 1 mm (different shot sizes)."""
        if self.spread > 1e-3:
            return f"fill start differs by {self.spread * 1e3:.2f} mm between the logs (different shot sizes?)"
        return None


def fill_start(preps: Sequence[Prepared]) -> FillStart:
    """Median of the logs' fill starts, with the standard error of their mean (one log:
    its own spread over the early-rise samples)."""
    x_f0s = np.array([pr.x_f0 for pr in preps])
    x_f0 = float(np.median(x_f0s))
    if len(preps) > 1:
        return FillStart(x_f0, float(np.std(x_f0s, ddof=1) / math.sqrt(len(preps))), float(np.ptp(x_f0s)))
    return FillStart(x_f0, preps[0].x_f0_sd, 0.0)
