"""The polymer's bulk modulus (20) of [1] and the screw stiffness r_s (15) from melt cushions.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

With the nozzle closed, q_no = 0 and (21) reads

    -v_s = dp_ac/dt (x_s0 + x_s + r_s (p_ac + beta_ac(p_ac))) / beta_ac(p_ac).

Summed over blocks of samples this is "screw travel = integral of g(p, x) dp", so the
pressure enters through differences over a block, not through a noisy derivative.
Cushions of different volume separate r_s from beta (one cushion alone cannot: r_s is
then taken from the profile, or left out with a warning). x_s0 is construction data
(`constants.screw_dead_length`); with two cushion volumes it is also fitted as a check,
reported, not written.
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.fitters.base import Estimate, FitResult, Segment
from imm_ident.fitters.bulk_modulus.cushions import CushionData, cushion_samples
from imm_ident.fitters.bulk_modulus.plots import PolymerFigure
from imm_ident.fitters.core import upstream
from imm_ident.fitters.core.access import ambient, constant, has_value
from imm_ident.fitters.core.checks import better_than_constant, judge, lmfit_checks
from imm_ident.fitters.core.estimates import fit_metrics, param_report, show_nested
from imm_ident.fitters.core.lmfit_stats import correlation_warnings
from imm_ident.fitters.core.offsets import runs
from imm_ident.fitters.core.stats import effective_samples_factor
from imm_ident.fitters.core.upstream import Default

__all__ = ["UNITS", "fit_polymer"]

UNITS = {"beta0": "Pa", "beta1": "1", "beta2": "1/Pa"}


def fit_polymer(logs: Sequence[Any], profile: dict[str, Any], *, polymer: str | None = None, t_block: float = 0.1) -> FitResult:
    """`polymers.<polymer>`: bulk_modulus (20) and screw_stiffness from melt cushion `logs`
    (`polymer` from the logs' metadata when not given; blocks of `t_block` seconds)."""
    import lmfit

    from imm_ident.models.antechamber import polymer_bulk_modulus

    given = polymer
    polymer = polymer or logs[0].polymer
    if not polymer:
        raise BadInput("melt cushion log has no polymer in its metadata; give --polymer", path=logs[0].path)
    for lg in logs:
        if lg.polymer and lg.polymer != polymer:
            raise BadInput(f"melt cushion logs of different polymers ({lg.polymer} and {polymer}); fit one polymer at a time", path=lg.path)
    warnings: list[str] = []
    used: list[Default] = []
    data = [cushion_samples(lg, profile, polymer, warnings, t_block=t_block, used=used) for lg in logs]
    warnings.extend(upstream.warning(d, "bulk-modulus") for d in used)
    uses = ["screw_position", "melt_pressure or cylinder_pressure (force balance)"]
    if any(d.source != "melt_pressure" for d in data):
        uses += ["friction", f"polymers.{polymer}.screw_friction", "constants.cylinder_area", "constants.moving_mass"]
    uses.append("constants.screw_dead_length")
    x_s0_given = has_value(profile, "constants.screw_dead_length")
    # not given: a start only, a quarter of the screw diameter (the bundled 40 mm screw's 10 mm)
    x_s0 = constant(profile, "screw_dead_length", "bulk-modulus") if x_s0_given else 0.25 * constant(profile, "screw_diameter", "bulk-modulus")
    contacts = sorted(d.contact for d in data)
    volumes = [contacts[0]]
    for c in contacts[1:]:
        if (c + x_s0) > 1.2 * (volumes[-1] + x_s0):
            volumes.append(c)
    two = len(volumes) >= 2
    rs_prof = (profile.get("polymers") or {}).get(polymer, {}).get("screw_stiffness")
    rs_given = isinstance(rs_prof, dict) and "value" in rs_prof
    vary_rs = two
    if not two:
        warnings.append(
            "one cushion volume only: the screw stiffness r_s cannot be told from the bulk modulus"
            + ("; r_s kept at the profile's value" if rs_given else "; r_s = 0 assumed, its compliance goes into beta (not written)")
        )
    if not x_s0_given and not two:
        raise BadInput("profile has no constants.screw_dead_length (construction data; needed by `imm-ident fit bulk-modulus` with fewer than two cushion volumes)")

    def g(pars, d, xs0):
        # dp_ac/dt for v_s = -1 m/s from (21), inverted: screw travel per pressure
        from imm_ident.models.antechamber import melt_pressure_derivative

        beta = polymer_bulk_modulus(d.p, pars["beta0"], pars["beta1"], pars["beta2"])  # eq. (20)
        return 1.0 / melt_pressure_derivative(d.p, d.x, -1.0, 0.0, beta, xs0, pars["r_s"], 1.0)  # eq. (21)

    sig_blocks = []
    for d in data:
        # endpoint noise of the pressure difference through g ~ L / beta
        L = x_s0 + d.x[d.starts]
        sig_blocks.append(np.sqrt(2.0) * d.sigma_p * L / 1.5e9 + 2e-6)
    sig_all = np.concatenate(sig_blocks)

    def residual(pars, keep=None):
        p = pars.valuesdict()
        xs0 = p["x_s0"]
        out = []
        for d in data:
            travel = -np.add.reduceat(d.v, d.starts) * d.dt
            model = np.add.reduceat(g(p, d, xs0) * d.dp, d.starts) * d.dt
            out.append(travel - model)
        r = np.concatenate(out) / sig_all
        return r if keep is None else r[keep]

    pars = lmfit.Parameters()
    pars.add("beta0", value=1.5e9, min=1e8, max=1e10)
    pars.add("beta1", value=8.0, min=-5.0, max=40.0)
    pars.add("beta2", value=0.0, min=-1e-7, max=1e-7)
    pars.add("r_s", value=float(rs_prof["value"]) if rs_given else (3e-12 if vary_rs else 0.0), min=0.0, max=1e-9, vary=vary_rs)
    pars.add("x_s0", value=x_s0, min=0.0, max=0.2, vary=not x_s0_given)
    best, best_c = None, np.inf
    starts = []
    for b0 in (7e8, 1.5e9, 3e9):  # melt moduli of machine-ranges.md section 7: a material's, not a machine's
        st = pars.copy()
        st["beta0"].set(value=b0)
        starts.append(st)
        r = lmfit.minimize(residual, st, method="least_squares", loss="soft_l1", f_scale=2.0)
        c = float(np.sum(np.sqrt(1.0 + residual(r.params) ** 2 / 4.0)))
        if c < best_c:
            best, best_c = r, c
    z = residual(best.params)
    s_ = max(1.0, 1.4826 * float(np.median(np.abs(z - np.median(z)))))
    keep = np.abs(z - np.median(z)) < 5.0 * s_
    final = lmfit.minimize(residual, best.params, kws={"keep": keep}, method="leastsq")
    resid = residual(final.params, keep)
    names = [n for n, p in final.params.items() if p.vary]
    infl = effective_samples_factor(resid)
    rep = param_report(final, names, infl)
    corr, atb = rep.correlations, rep.at_bound
    vals = final.params.valuesdict()
    bm = {}
    for k in ("beta0", "beta1", "beta2"):
        bm[k] = rep.estimate(k, vals[k], UNITS[k]).to_profile("bulk_modulus")
    params: dict[str, Estimate] = {}
    if vary_rs:
        params["screw_stiffness"] = rep.estimate("r_s", vals["r_s"], "m/Pa")
    tr, md = _travel(data, final.params, g)
    metrics = fit_metrics(tr[keep], md[keep], len(names))  # screw travel per block [m]
    metrics["n_samples"] = int(sum(d.t.size for d in data))
    metrics["n_blocks"] = int(resid.size)
    p_lo = min(float(d.p.min()) for d in data)
    p_hi = max(float(d.p.max()) for d in data)
    show_nested(metrics, "bulk_modulus", bm)
    metrics["p_min"] = p_lo
    metrics["p_max"] = p_hi
    # beta(p) with its pointwise error over the pressures reached
    pg = np.linspace(p_lo, p_hi, 5)
    cov = getattr(final, "covar", None)
    if cov is not None:
        idx = [names.index(k) for k in ("beta0", "beta1", "beta2") if k in names]
        J = np.column_stack([np.ones_like(pg), pg, pg**2])
        C = cov[np.ix_(idx, idx)] * infl
        metrics["beta_rel_stderr_max"] = float(np.max(np.sqrt(np.einsum("ij,jk,ik->i", J, C, J)) / polymer_bulk_modulus(pg, vals["beta0"], vals["beta1"], vals["beta2"])))
    if two:
        metrics["n_cushion_volumes"] = len(volumes)
        metrics["cushion_length_min"] = float(volumes[0] + x_s0)  # melt column at contact [m]
        metrics["cushion_length_max"] = float(volumes[-1] + x_s0)
    if two and x_s0_given:
        chk = _x_s0_check(residual, final.params, keep)
        if chk is not None:
            metrics["x_s0_fitted"] = chk[0]
            metrics["x_s0_fitted_stderr"] = chk[1]
            if chk[1] and abs(chk[0] - x_s0) > 3 * chk[1]:
                warnings.append(f"the cushions suggest x_s0 = {1e3 * chk[0]:.2f} +/- {1e3 * chk[1]:.2f} mm against constants.screw_dead_length = {1e3 * x_s0:.2f} mm")
    elif not x_s0_given:
        metrics["x_s0_fitted"] = vals["x_s0"]
        warnings.append(f"constants.screw_dead_length not given: fitted x_s0 = {1e3 * vals['x_s0']:.2f} mm (not written: constants are construction data)")
    for k in atb:
        warnings.append(f"{k} is at a bound of the fit ({vals[k]:.4g})")
    warnings.extend(correlation_warnings(corr))
    if (p_hi - p_lo) < 3e7:
        warnings.append(f"too little excitation: the melt pressure spans only {(p_hi - p_lo) / 1e5:.0f} bar")
    if int(keep.sum()) < 8:
        warnings.append(f"too few segments: {int(keep.sum())} blocks of compression")
    segments = []
    for d in data:
        for i0, i1 in runs(np.diff(d.t, prepend=d.t[0]) < 2 * d.dt):
            segments.append(Segment(d.log, float(d.t[i0]), float(d.t[i1 - 1]), f"melt compressed ({d.source}), contact at {1e3 * d.contact:.1f} mm"))
    checks = [better_than_constant(tr[keep], md[keep], what="screw travel per block"),
              *lmfit_checks(final, lambda q: residual(q, keep), what="screw travel per block", starts=starts, inflate=infl)]
    result = judge(FitResult(
        subsystem="bulk-modulus",
        section=("polymers", polymer),
        params=params,
        extra={"bulk_modulus": bm},
        method="eq. (21) with q_no = 0, summed over blocks (screw travel = integral g(p, x) dp), beta of eq. (20); lmfit least_squares (soft_l1, 3 starts) then leastsq without outliers",
        metrics=metrics,
        correlations=corr,
        warnings=tuple(warnings),
        segments=tuple(segments),
        uses=tuple(uses),
        ok=bool(np.all(np.isfinite([vals[k] for k in ("beta0", "beta1", "beta2")]))),
        plot_data=PolymerFigure(data, vals, g, ambient(profile)),
    ), checks)
    return upstream.marginalise(result, used, lambda prof: fit_polymer(logs, prof, polymer=given, t_block=t_block), profile)


def _x_s0_check(residual: Any, params: Any, keep: np.ndarray) -> tuple[float, float | None] | None:
    """x_s0 [m] fitted alongside as a check, with its stderr; None when that fit fails."""
    import lmfit

    p = params.copy()
    p["x_s0"].set(vary=True)
    try:
        r = lmfit.minimize(residual, p, kws={"keep": keep}, method="leastsq")
    except Exception:  # noqa: BLE001 - a check only
        return None
    e = r.params["x_s0"].stderr
    return float(r.params["x_s0"].value), (float(e) if e is not None and np.isfinite(e) else None)



def _travel(data: Sequence[CushionData], params: Any, g: Any) -> tuple[np.ndarray, np.ndarray]:
    """Measured and modelled screw travel per block [m] (eq. (21) integrated)."""
    p = params.valuesdict()
    tr, md = [], []
    for d in data:
        tr.append(-np.add.reduceat(d.v, d.starts) * d.dt)
        md.append(np.add.reduceat(g(p, d, p["x_s0"]) * d.dp, d.starts) * d.dt)
    return np.concatenate(tr), np.concatenate(md)
