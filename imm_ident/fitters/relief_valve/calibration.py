"""The relief valve's calibration (thesis 6.1.4.1): steady pressure against the relief voltage.

Two continuous lines with a free breakpoint (three knots, the thesis' "two linear
continuous functions"), held at the end values outside the knots
(`models.relief_valve.relief_calibration`): `fit_calibration` fits them to the settled
plateaus, `calibrate` leaves out the plateaus the flow could not fill and gives the
knots their errors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import FitFailed
from imm_ident.fitters.core.lmfit_stats import at_bound, correlation_warnings, correlations, stderr_note
from imm_ident.fitters.relief_valve.steady import ReliefLog, ReliefPlateau
from imm_ident.models.relief_valve import relief_calibration


@dataclass(frozen=True)
class Calibration:
    """The fitted calibration over the plateaus it used."""

    x: list[float]  # knot voltages [V]
    y: list[float]  # knot pressures, gauge [Pa]
    y_stderr: list[float]  # with the zero's error of the logs (nan: none)
    result: Any  # the lmfit MinimizerResult (x0, xb, x1, y0, yb, y1)
    used: list[ReliefPlateau]
    V: np.ndarray  # the plateaus' voltages [V], pressures and their errors [Pa]
    P: np.ndarray
    sP: np.ndarray
    model: np.ndarray  # the calibration at V [Pa]
    correlations: dict[tuple[str, str], float]
    warnings: list[str]


def _linear_knots(V: np.ndarray, p: np.ndarray, w: np.ndarray, kx: Sequence[float]) -> tuple[np.ndarray, float]:
    """Knot pressures of the held two-line curve at fixed knot voltages: weighted LS, chi2."""
    x0, xb, x1 = kx
    Vc = np.clip(V, x0, x1)
    # hat functions of the three knots
    B = np.zeros((V.size, 3))
    left = Vc <= xb
    B[left, 0] = (xb - Vc[left]) / (xb - x0)
    B[left, 1] = (Vc[left] - x0) / (xb - x0)
    B[~left, 1] = (x1 - Vc[~left]) / (x1 - xb)
    B[~left, 2] = (Vc[~left] - xb) / (x1 - xb)
    y, *_ = np.linalg.lstsq(B * w[:, None], p * w, rcond=None)
    return y, float(np.sum(((B @ y - p) * w) ** 2))


def fit_calibration(V: np.ndarray, p: np.ndarray, sp: np.ndarray) -> Any:
    """Two continuous lines with a free breakpoint (6.1.4.1), ends held outside the knots.

    The outer knots sit at the lowest and highest plateau voltages unless the data show
    a held (flat) end, in which case that knot is free too (chosen by BIC). The knot
    voltages are first searched on a grid (the pressures are linear in them), then all
    six are polished together by robust (soft-L1) lmfit least squares.
    """
    import lmfit

    lo, hi = float(V.min()), float(V.max())
    w = 1.0 / sp
    grid_b = np.linspace(lo, hi, 82)[1:-1]
    best_b = min(grid_b, key=lambda xb: _linear_knots(V, p, w, (lo, xb, hi))[1])
    span = hi - lo
    cands = []
    for free_lo in (False, True):
        for free_hi in (False, True):
            g0 = np.linspace(lo, lo + 0.4 * span, 9) if free_lo else [lo]
            g1 = np.linspace(hi - 0.4 * span, hi, 9) if free_hi else [hi]
            gb = np.linspace(best_b - 0.1 * span, best_b + 0.1 * span, 5)
            best = None
            for x0 in g0:
                for x1 in g1:
                    for xb in gb:
                        if not x0 + 1e-3 < xb < x1 - 1e-3:
                            continue
                        # a free end must leave at least one plateau on the held part
                        if free_lo and not np.any(V < x0):
                            continue
                        if free_hi and not np.any(V > x1):
                            continue
                        y, c2 = _linear_knots(V, p, w, (x0, xb, x1))
                        if best is None or c2 < best[0]:
                            best = (c2, (x0, xb, x1), y)
            if best is None:
                continue
            k = 4 + int(free_lo) + int(free_hi)
            cands.append((best[0] + k * math.log(max(V.size, 2)), free_lo, free_hi, best[1], best[2]))
    _, free_lo, free_hi, kx, ky = min(cands, key=lambda c: c[0])
    pars = lmfit.Parameters()
    pars.add("x0", value=kx[0], vary=free_lo, min=lo - 1e-9, max=hi)
    pars.add("xb", value=kx[1], min=lo, max=hi)
    pars.add("x1", value=kx[2], vary=free_hi, min=lo, max=hi + 1e-9)
    for name, yv in zip(("y0", "yb", "y1"), ky):
        pars.add(name, value=float(yv))

    def res(pp):
        kk = [pp["x0"].value, pp["xb"].value, pp["x1"].value]
        if not kk[0] < kk[1] < kk[2]:
            return 1e6 * np.ones_like(p)
        return (relief_calibration(V, kk, [pp["y0"].value, pp["yb"].value, pp["y1"].value]) - p) / sp

    try:
        with np.errstate(invalid="ignore"):  # a singular covariance gives stderr None, said in the report
            return lmfit.minimize(res, pars, method="least_squares", loss="soft_l1", f_scale=3.0)
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise FitFailed(f"the relief calibration fit did not converge ({exc})") from None


def _knots(cal: Any, V: np.ndarray) -> tuple[list[float], list[float], np.ndarray]:
    kx = [cal.params[n].value for n in ("x0", "xb", "x1")]
    ky = [cal.params[n].value for n in ("y0", "yb", "y1")]
    return kx, ky, relief_calibration(V, kx, ky)


def calibrate(used: Sequence[ReliefPlateau], rls: Sequence[ReliefLog]) -> Calibration:
    """The calibration over the settled plateaus `used` of the logs `rls`.

    Plateaus that stay well below the fitted setting (5 errors and 2 %) are left out and
    the lines fitted again: the flow could not build the pressure. Every plateau of a
    log shares its zero's error, so the knots' errors include it (rms over the logs).
    """
    warnings: list[str] = []
    used = list(used)
    V = np.array([q.voltage for q in used])
    P = np.array([q.pressure for q in used])
    sP = np.array([max(q.stderr, 1e-4 * abs(q.pressure), 1.0) for q in used])
    cal = fit_calibration(V, P, sP)
    kx, ky, model = _knots(cal, V)
    # plateaus that stay well below the setting: the flow could not build the pressure
    short = (P < model - np.maximum(5 * sP, 0.02 * np.abs(model)))
    if short.any():
        warnings.append(f"{int(short.sum())} plateau(s) stay below the relief setting (flow too small to reach it) and are left out")
        V, P, sP = V[~short], P[~short], sP[~short]
        used = [q for q, s in zip(used, short) if not s]
        cal = fit_calibration(V, P, sP)
        kx, ky, model = _knots(cal, V)
    y_se = []
    for n in ("y0", "yb", "y1"):
        se, _ = stderr_note(cal.params[n])
        y_se.append(float("nan") if se is None else se)
    # every plateau of a log shares its zero's error: the knots move with it
    off_se = math.sqrt(float(np.mean([rl.offset_stderr**2 for rl in rls if any(q.log == rl.name for q in used)])))
    y_se = [math.hypot(v, off_se) for v in y_se]
    corr = correlations(cal)
    # the breakpoint's pressure follows its voltage along the lines: say that, not "hardly told apart"
    warnings.extend(
        f"the breakpoint's voltage and pressure are correlated ({corr[('xb', 'yb')]:+.3f}): it moves along the lines; "
        "both still have their own error bars" if w.startswith("parameters xb and yb") else w
        for w in correlation_warnings(corr)
    )
    if at_bound(cal.params["xb"]):
        warnings.append("the calibration breakpoint is at the end of the voltage range: the data show one line")
    return Calibration(kx, ky, y_se, cal, used, V, P, sP, model, corr, warnings)
