"""The flow valve's curve K_v(V) with dead zone and saturation (6.1-6.2 of the thesis).

From the K_v of the sweep's plateaus (`flows.plateau_flows`, merged per voltage by
`merge_voltages`), `fit_curve` finds in turn

- the saturated top group (`saturated_from`),
- the dead zone where the linear opening through the lowest rising plateaus meets zero
  (`opening_line`, bracketed by the levels),
- the saturation voltage between the last rising and the first saturated plateau
  (`saturation_point`),
- the monotone knots between them and their interpolation, linear or pchip, chosen by
  leave-one-out (`choose_interpolation`, evaluated by `models.curves.evaluate_curve`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.fitters.core.brackets import bracketed
from imm_ident.fitters.core.lmfit_stats import at_bound, stderr_note
from imm_ident.models.curves import evaluate_curve


@dataclass(frozen=True)
class PlateauLevels:
    """K_v per voltage level, plateaus at the same voltage merged, sorted by voltage."""

    voltage: np.ndarray  # [V]
    K_v: np.ndarray  # [m^3 s^-1 Pa^-0.5]
    K_v_stderr: np.ndarray


@dataclass
class CurveFit:
    dead_zone: float
    dead_zone_stderr: float | None
    dead_zone_note: str
    saturation: float
    saturation_stderr: float | None
    saturation_note: str | None
    saturated: bool
    x: np.ndarray  # knots [V], from dead zone to saturation
    y: np.ndarray
    y_stderr: np.ndarray
    interpolation: str
    lmfit_result: Any
    line_residual: Any  # residual function of the dead zone's line (lmfit Parameters -> array)
    warnings: list[str]
    cv_error: dict[str, float]


@dataclass(frozen=True)
class OpeningLine:
    """The line through the lowest rising plateaus and where it meets zero: the dead zone."""

    dead_zone: float  # [V]
    stderr: float | None  # the larger of the line's and the bracket's
    note: str  # the bracket's
    stderr_note: str | None  # why the line gives no error, when it does not
    lmfit_result: Any
    residual: Callable[[Any], np.ndarray]  # model - data in errors, of lmfit Parameters
    first_rising: int  # index of the lowest plateau on the line
    at_bound: bool


@dataclass(frozen=True)
class SaturationPoint:
    """Where the curve reaches the saturated flow K_sat (normalised K_v)."""

    voltage: float  # [V]
    stderr: float
    note: str
    K_sat: float
    K_sat_stderr: float


def merge_voltages(v: np.ndarray, k: np.ndarray, s: np.ndarray, tol: float = 0.02) -> PlateauLevels:
    """Weighted means of plateaus at the same voltage (within `tol` V), sorted by voltage."""
    order = np.argsort(v)
    v, k, s = v[order], k[order], s[order]
    gv, gk, gs = [], [], []
    i = 0
    while i < v.size:
        j = i
        while j + 1 < v.size and v[j + 1] - v[i] <= tol:
            j += 1
        w = 1.0 / s[i : j + 1] ** 2
        gv.append(float(np.mean(v[i : j + 1])))
        gk.append(float(np.sum(w * k[i : j + 1]) / np.sum(w)))
        spread = float(np.std(k[i : j + 1], ddof=1)) / math.sqrt(j + 1 - i) if j > i else 0.0
        gs.append(max(float(1.0 / math.sqrt(np.sum(w))), spread))
        i = j + 1
    return PlateauLevels(np.array(gv), np.array(gk), np.array(gs))


def piecewise(V: np.ndarray, knots_x: np.ndarray, knots_y: np.ndarray) -> np.ndarray:
    """K_v(V): zero below the first knot, linear between knots, held after the last."""
    return np.where(V <= knots_x[0], 0.0, np.interp(V, knots_x, knots_y))


def isotonic(y: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Weighted least-squares non-decreasing fit (pool adjacent violators)."""
    vals, wts, cnt = [], [], []
    for yi, wi in zip(y, w):
        vals.append(float(yi)); wts.append(float(wi)); cnt.append(1)
        while len(vals) > 1 and vals[-2] > vals[-1]:
            v2, w2, c2 = vals.pop(), wts.pop(), cnt.pop()
            vals[-1] = (vals[-1] * wts[-1] + v2 * w2) / (wts[-1] + w2)
            wts[-1] += w2
            cnt[-1] += c2
    return np.repeat(vals, cnt)


def saturated_from(k: np.ndarray, se: np.ndarray, i1: int) -> int:
    """Index of the first saturated level, `k.size` for none: the largest top group (at
    least two levels above `i1`, the first with flow) that agrees on one K_sat (chi-square
    at 99 %) and stands more than 2 errors above the level below it."""
    from scipy.stats import chi2 as chi2_dist

    n = k.size
    for g in range(n - i1 - 2, 1, -1):
        grp = slice(n - g, n)
        w = 1 / se[grp] ** 2
        m = float(np.sum(w * k[grp]) / np.sum(w))
        c2 = float(np.sum(((k[grp] - m) / se[grp]) ** 2))
        if c2 <= chi2_dist.ppf(0.99, g - 1) and k[n - g - 1] < m - 2 * se[n - g - 1]:
            return n - g
    return n


def opening_line(V: np.ndarray, k: np.ndarray, se: np.ndarray, rising: np.ndarray, no_flow: np.ndarray) -> OpeningLine:
    """The dead zone (6.1): where the line through the lowest `rising` levels meets zero.

    The line takes the lowest rising levels that lie on one line (chi-square at 99 %, at
    least two), fitted by lmfit; the dead zone is bounded by the last level without flow
    (`no_flow`: their indices below the first with flow) and the first on the line, and
    its error is no smaller than that bracket's (`core.brackets`).
    """
    import lmfit
    from scipy.stats import chi2 as chi2_dist

    use = 2
    while use < rising.size:
        idx = rising[: use + 1]
        A = np.vstack([V[idx], np.ones(idx.size)]).T
        coef, *_ = np.linalg.lstsq(A / se[idx, None], k[idx] / se[idx], rcond=None)
        c2 = float(np.sum(((A @ coef - k[idx]) / se[idx]) ** 2))
        if c2 > chi2_dist.ppf(0.99, idx.size - 2):
            break
        use += 1
    idx = rising[:use]
    lp = lmfit.Parameters()
    slope0 = (k[idx[1]] - k[idx[0]]) / (V[idx[1]] - V[idx[0]])
    lp.add("slope", value=slope0, min=0.0)
    lp.add("dead_zone", value=V[idx[0]] - k[idx[0]] / max(slope0, 1e-12),
           min=float(V[no_flow[-1]]) if no_flow.size else -np.inf, max=float(V[idx[0]]))

    def line_residual(pp):  # model - data of the opening line, in errors
        return (pp["slope"].value * (V[idx] - pp["dead_zone"].value) - k[idx]) / se[idx]

    dz_res = lmfit.minimize(line_residual, lp, method="leastsq", scale_covar=False)
    par = dz_res.params["dead_zone"]
    dz = float(par.value)
    dz_se, dz_note = stderr_note(par)
    # the levels only bracket it: between the last level without flow (0 V, the valve shut
    # at rest, when the sweep has none) and the first with flow
    v_lo = float(V[no_flow[-1]]) if no_flow.size else 0.0
    dz_b = bracketed(dz, dz_se, v_lo, float(V[idx[0]]), what="the dead zone is", unit="V",
                     low_says="no flow" if no_flow.size else "the valve shut at rest; no level of the sweep is without flow",
                     high_says="flow", model="where the linear opening (6.1) through the lowest rising levels meets zero")
    return OpeningLine(dz, dz_b.stderr, dz_b.note, dz_note, dz_res, line_residual, int(idx[0]), at_bound(par))


def saturation_point(V: np.ndarray, k: np.ndarray, s: np.ndarray, se: np.ndarray, rising: np.ndarray, kr: np.ndarray, j: int) -> SaturationPoint:
    """Where the approach to wide open reaches K_sat, the saturated levels' mean (from `j` on).

    Between the last rising level and K_sat the curve takes the slope that changes the
    slope least (half the last rising segment's), kept between the last rising and the
    first saturated level; the error propagates the three K_v values' errors (`s`) and
    adds the spread between the straight extrapolation and the first saturated level,
    never below the bracket of the two levels. `kr` are the rising levels made monotone.
    """
    n = k.size
    grp = slice(j, n)
    w = 1 / se[grp] ** 2
    k_sat = float(np.sum(w * k[grp]) / np.sum(w))
    k_sat_se = float(1 / math.sqrt(np.sum(1 / s[grp] ** 2)))
    vl, kl = float(V[rising[-1]]), float(kr[-1])
    vp, kp = float(V[rising[-2]]), float(kr[-2])
    s_prev = (kl - kp) / (vl - vp)
    rise = max(k_sat - kl, 0.0)
    v_first = float(V[j])
    if s_prev > 0 and rise > 0:
        v_ext = min(vl + rise / s_prev, v_first)
        sat = min(vl + rise / (0.5 * s_prev), v_first)
        # propagate the errors of the three K values, then add the model spread
        dk = np.array([kl, kp, k_sat])
        sd = np.array([s[rising[-1]], s[rising[-2]], k_sat_se])

        def vs(a):  # unclipped, so that a value at the first saturated plateau keeps an error
            sp = (a[0] - a[1]) / (vl - vp)
            return vl + max(a[2] - a[0], 0.0) / max(0.5 * sp, 1e-12)

        grad = []
        for q in range(3):
            h = max(sd[q], 1e-9)
            e = np.zeros(3)
            e[q] = h
            grad.append((vs(dk + e) - vs(dk - e)) / (2 * h))
        prop = float(np.sqrt(np.sum((np.array(grad) * sd) ** 2)))
        sat_se = math.sqrt(prop**2 + ((v_first - v_ext) / math.sqrt(12)) ** 2)
    else:
        sat = vl
        sat_se = (v_first - vl) / math.sqrt(12)
    sat_b = bracketed(sat, sat_se, vl, v_first, what="the saturation is", unit="V", low_says="K_v still rising",
                      high_says="saturated", model="where the approach to wide open of least slope change reaches K_sat")
    return SaturationPoint(float(sat), sat_b.stderr, sat_b.note, k_sat, k_sat_se)


def choose_interpolation(V: np.ndarray, k: np.ndarray, se: np.ndarray, rising: np.ndarray, interpolation: str = "auto") -> tuple[str, dict[str, float]]:
    """`interpolation`, or for 'auto' pchip when its leave-one-out error over the inner
    rising levels is below 0.8 of the linear one, else linear; and both errors (sums of
    squared errors in standard errors; 0 with fewer than 4 rising levels)."""
    cv = {"linear": 0.0, "pchip": 0.0}
    if rising.size >= 4:
        for drop in rising[1:-1]:
            keep = [ii for ii in rising if ii != drop]
            for kind in cv:
                pred = evaluate_curve((V[keep], k[keep], kind), V[drop])
                cv[kind] += float(((pred - k[drop]) / se[drop]) ** 2)
    if interpolation == "auto":
        interpolation = "pchip" if cv["pchip"] < 0.8 * cv["linear"] else "linear"
    return interpolation, cv


def fit_curve(V: np.ndarray, K: np.ndarray, sK: np.ndarray, *, interpolation: str = "auto", rel_floor: float = 5e-4) -> CurveFit:
    """Dead zone, saturation and the monotone curve between them, from plateau K_v (6.1-6.2).

    - Plateaus without flow (K_v within 3 errors of zero) lie in the dead zone.
    - The dead zone ends where the line through the lowest rising plateaus meets zero:
      past the spool's overlap the opening grows linearly (a corner at V_dz). The line is
      fitted by lmfit over the lowest rising plateaus that lie on one line (chi-square
      test, at least two) (`opening_line`).
    - The saturated plateaus are the largest top group (at least two) that agree on one
      K_sat (chi-square test, errors with a relative floor `rel_floor` for what the
      flow balance leaves out) (`saturated_from`). The approach to wide open is gradual:
      between the last rising plateau and K_sat the curve takes the slope that changes
      the slope least (half the last rising segment's, the minimum of the squared slope
      changes), kept between the last rising and the first saturated plateau. Its error
      includes the spread between the straight extrapolation and the first saturated
      plateau (`saturation_point`).
    - In between, knots at the plateaus, made monotone (weighted isotonic regression);
      linear or pchip interpolation chosen by leave-one-out over the inner plateaus
      (`choose_interpolation`).

    Parameters
    ----------
    V : plateau voltages, increasing [V]
    K, sK : their K_v and its standard error [m^3 s^-1 Pa^-0.5]
    interpolation : 'auto', 'linear' or 'pchip'
    rel_floor : relative error floor of the K_v [1]
    """
    warnings: list[str] = []
    scale = float(np.max(K)) if np.max(K) > 0 else 1.0
    k, s = K / scale, np.maximum(sK / scale, 1e-9)
    se = np.sqrt(s**2 + (rel_floor * np.abs(k)) ** 2)
    n = V.size
    nz = k > np.maximum(3 * se, 1e-4)
    if nz.sum() < 2:
        raise BadInput("fewer than two plateaus with flow through the valve: the sweep does not open the valve")
    i1 = int(np.argmax(nz))
    j = saturated_from(k, se, i1)  # first saturated index; n = none
    saturated = j < n
    rising = np.arange(i1, j)
    if rising.size < 2:
        raise BadInput("fewer than two rising plateaus between dead zone and saturation: the sweep has too few voltages")
    line = opening_line(V, k, se, rising, np.nonzero(~nz[:i1])[0])
    if line.at_bound:
        warnings.append("dead_zone_voltage is at a bound (the last zero-flow plateau or the first rising one)")
    dz = line.dead_zone
    # --- knots between: monotone ------------------------------------------------------
    kr = isotonic(k[rising], 1 / se[rising] ** 2)
    kx = [dz] + [float(V[i]) for i in rising]
    ky = [0.0] + [float(v) for v in kr]
    # the knots' errors with the relative floor the fit itself takes for the flow balance
    ky_se = [0.0] + [float(se[i]) for i in rising]
    sat_se, sat_note = None, None
    if saturated:
        sp = saturation_point(V, k, s, se, rising, kr, j)
        sat, sat_se, sat_note = sp.voltage, sp.stderr, sp.note
        if sat > kx[-1] + 1e-9:
            kx.append(sat)
            ky.append(sp.K_sat)
            ky_se.append(sp.K_sat_stderr)
        else:
            ky[-1] = max(ky[-1], sp.K_sat)
    else:
        sat = float(V[-1])
    if nz.sum() < 4:
        warnings.append(f"only {int(nz.sum())} plateaus with flow: the curve between dead zone and saturation rests on few points")
    interpolation, cv = choose_interpolation(V, k, se, rising, interpolation)
    return CurveFit(
        dead_zone=dz,
        dead_zone_stderr=line.stderr,
        dead_zone_note=line.note,
        saturation=float(sat),
        saturation_stderr=sat_se,
        saturation_note=sat_note,
        saturated=saturated,
        x=np.array(kx),
        y=np.maximum.accumulate(np.array(ky)) * scale,
        y_stderr=np.array(ky_se) * scale,
        interpolation=interpolation,
        lmfit_result=line.lmfit_result,
        line_residual=line.residual,
        warnings=warnings + ([f"dead_zone_voltage: {line.stderr_note}"] if line.stderr_note else []),
        cv_error=cv,
    )
