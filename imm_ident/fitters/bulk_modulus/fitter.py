"""`imm-ident fit bulk-modulus`: polymer bulk modulus (20) and screw stiffness, or the oil's.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

Two sections, chosen by the logs given (the fit command writes one section per run):

- **melt_cushion logs -> `polymers.<id>`**: `bulk_modulus` (beta0, beta1, beta2 of
  (20), absolute pressure) and `screw_stiffness` r_s (15). With the nozzle closed,
  q_no = 0 and (21) reads

      -v_s = dp_ac/dt (x_s0 + x_s + r_s (p_ac + beta_ac(p_ac))) / beta_ac(p_ac).

  Summed over blocks of samples this is "screw travel = integral of g(p, x) dp", so the
  pressure enters through differences over a block, not through a noisy derivative.
  The melt pressure is the `melt_pressure` channel when the log has one, else it comes
  from the cylinder pressure by the force balance (1) with the fitted friction (2), the
  screw-barrel friction (3)-(4) and the inertia of (5). Cushions of different volume
  separate r_s from beta (one cushion alone cannot: r_s is then taken from the profile,
  or left out with a warning). x_s0 is construction data (`constants.screw_dead_length`);
  with two cushion volumes it is also fitted as a check, reported, not written.
- **dry_run logs (no melt cushion) -> `oil`**: the effective bulk moduli (Remark 2) of
  `cylinder` and `supply_line`, from the volume balance (7), (12), (14) of the phases
  where the pump compresses the oil against the end stop (and every other delivering
  stretch, the pump taking oil back included), with the pump's volumetric efficiency
  (8) from the profile (`fit pump`); the same samples and generalised least squares as
  `fit pump` (imm_ident.fitters.pump.fit_volume_balance).
  Against the end stop both volumes see nearly the same pressure, so only their sum is
  determined: the cylinder's modulus is taken from the profile (a steel chamber, close
  to the oil's own), the supply line's (flexible hoses) is fitted. Melt cushion logs,
  where the chamber volume differs, would separate them, see docs/fitters-servo.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput, FitFailed
from imm_ident.fitters.base import Estimate, FitResult, Segment
from imm_ident.fitters.core import upstream
from imm_ident.fitters.core.checks import better_than_constant, judge, lmfit_checks
from imm_ident.fitters.core.upstream import Default
from imm_ident.fitters.core.access import ambient, constant, has_value, value
from imm_ident.fitters.core.estimates import estimate, fit_metrics, param_report
from imm_ident.fitters.core.lmfit_stats import correlation_warnings
from imm_ident.fitters.core.offsets import runs
from imm_ident.fitters.core.servo_logs import prepare
from imm_ident.fitters.core.stats import effective_samples_factor

UNITS = {"beta0": "Pa", "beta1": "1", "beta2": "1/Pa"}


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


def melt_pressure_from_force(sig, profile: dict[str, Any], polymer: str, warnings: list[str], used: list[Default] | None = None) -> np.ndarray:
    """Melt pressure [Pa gauge] from the force balance (1) with the inertia of (5).

    A friction parameter the friction fit left undetermined takes its sourced default
    (`core.upstream`, recorded in `used`)."""
    from imm_ident.models.friction import cylinder_friction, screw_friction

    A_ci = constant(profile, "cylinder_area", "bulk-modulus")
    m_s = constant(profile, "moving_mass", "bulk-modulus")
    D_s = constant(profile, "screw_diameter", "bulk-modulus")
    A_ac = math.pi / 4 * D_s**2
    used = [] if used is None else used
    fr = [upstream.value(profile, ("friction", k), needed_by="bulk-modulus", provider="friction", used=used) for k in ("d_v", "d_q", "d_c", "v_t0")]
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
    # in contact: clearly above ambient; the block sums need runs without gaps
    ok = p_g > p_contact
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


class BulkModulusFitter:
    """Polymer bulk modulus (20) and screw stiffness from melt cushions; oil from dry runs."""

    subsystem = "bulk-modulus"
    experiments = ("melt_cushion", "dry_run")

    def __init__(self, *, polymer: str | None = None, t_block: float = 0.1) -> None:
        self.polymer = polymer
        self.t_block = t_block

    def fit(self, logs: Sequence[Any], profile: dict[str, Any]) -> FitResult:
        if not logs:
            raise BadInput("`imm-ident fit bulk-modulus` needs melt_cushion logs (polymer) or dry_run logs (oil)")
        for lg in logs:
            lg.require_experiment("melt_cushion", "dry_run")
        cushions = [lg for lg in logs if lg.experiment == "melt_cushion"]
        dry = [lg for lg in logs if lg.experiment == "dry_run"]
        if cushions:
            res = self._fit_polymer(cushions, profile)
            if dry:
                res = _with_warning(res, f"{len(dry)} dry_run log(s) not used: the oil section comes from a run with the dry runs alone (`imm-ident fit bulk-modulus DRY_RUNS`)")
            return res
        return self._fit_oil(dry, profile)

    def fit_sections(self, logs: Sequence[Any], profile: dict[str, Any]) -> list[FitResult]:
        """Both sections the logs allow (polymer from melt cushions, oil from dry runs)."""
        out = []
        cushions = [lg for lg in logs if lg.experiment == "melt_cushion"]
        dry = [lg for lg in logs if lg.experiment == "dry_run"]
        if cushions:
            out.append(self._fit_polymer(cushions, profile))
        if dry:
            out.append(self._fit_oil(dry, profile))
        return out

    # ----------------------------------------------------------------------------------
    def _fit_polymer(self, logs: Sequence[Any], profile: dict[str, Any]) -> FitResult:
        import lmfit

        from imm_ident.models.antechamber import polymer_bulk_modulus

        polymer = self.polymer or logs[0].polymer
        if not polymer:
            raise BadInput("melt cushion log has no polymer in its metadata; give --polymer", path=logs[0].path)
        for lg in logs:
            if lg.polymer and lg.polymer != polymer:
                raise BadInput(f"melt cushion logs of different polymers ({lg.polymer} and {polymer}); fit one polymer at a time", path=lg.path)
        warnings: list[str] = []
        used: list[Default] = []
        data = [cushion_samples(lg, profile, polymer, warnings, t_block=self.t_block, used=used) for lg in logs]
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
        errs, corr, atb = rep.stderr, rep.correlations, rep.at_bound
        vals = final.params.valuesdict()
        bm = {}
        for k in ("beta0", "beta1", "beta2"):
            e = estimate(vals[k], UNITS[k], errs[k], k in atb)
            bm[k] = e.to_profile("bulk_modulus")
        params: dict[str, Estimate] = {}
        if vary_rs:
            params["screw_stiffness"] = estimate(vals["r_s"], "m/Pa", errs["r_s"], "r_s" in atb)
        tr, md = _travel(data, final.params, g)
        metrics = fit_metrics(tr[keep], md[keep], len(names))  # screw travel per block [m]
        metrics["n_samples"] = int(sum(d.t.size for d in data))
        metrics["n_blocks"] = int(resid.size)
        p_lo = min(float(d.p.min()) for d in data)
        p_hi = max(float(d.p.max()) for d in data)
        _show_nested(metrics, "bulk_modulus", bm)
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
            chk = self._x_s0_check(residual, final.params, keep)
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
            plot_data={"kind": "polymer", "data": data, "values": vals, "g": g, "bulk_modulus": bm},
        ), checks)
        return upstream.marginalise(result, used, lambda prof: self._fit_polymer(logs, prof), profile)

    @staticmethod
    def _x_s0_check(residual, params, keep):
        import lmfit

        p = params.copy()
        p["x_s0"].set(vary=True)
        try:
            r = lmfit.minimize(residual, p, kws={"keep": keep}, method="leastsq")
        except Exception:  # noqa: BLE001 - a check only
            return None
        e = r.params["x_s0"].stderr
        return float(r.params["x_s0"].value), (float(e) if e is not None and np.isfinite(e) else None)

    # ----------------------------------------------------------------------------------
    def _fit_oil(self, logs: Sequence[Any], profile: dict[str, Any]) -> FitResult:
        from imm_ident.fitters.pump import ETA_PRIORS, fit_volume_balance, oil_poly, pooled_flow_samples, priors, supply_metrics

        warnings: list[str] = []
        eta0 = value(profile, "pump.eta_vol0", needed_by="bulk-modulus")
        etan = value(profile, "pump.eta_voln", needed_by="bulk-modulus")
        p_voln = value(profile, "pump.p_voln", needed_by="bulk-modulus")
        # one zero error per transducer, pooled over the dry runs (as the pump fit does)
        flows = pooled_flow_samples(logs, profile, "bulk-modulus")
        samples, pooled = flows.samples, flows.offsets
        warnings.extend(flows.warnings)
        p0 = ambient(profile)
        # the compression phases: the screw at rest against the stop, the pressure rising
        comp = [s for s in samples if s.t.size]
        A = constant(profile, "cylinder_area", "bulk-modulus")
        V0 = constant(profile, "cylinder_volume_at_zero", "bulk-modulus")
        x_stop = value(profile, "constants.end_stop_position", needed_by="bulk-modulus", default=0.0)

        def at_stop(s):
            return ((V0 - s.V_ci / 2.0) / A < x_stop + 1e-3) & (s.dp_ci > 1e6)

        hp = sum(int(np.sum(at_stop(s))) for s in comp)
        if hp < 20:
            raise FitFailed("bulk-modulus (oil): no compression against the end stop in these dry runs (pump delivering, screw at the stop, pressure rising)")
        cyl = oil_poly(profile, "cylinder")
        sup = oil_poly(profile, "supply_line")
        if cyl is None:
            raise BadInput("profile has no oil.cylinder bulk modulus: against the end stop only the sum of the cylinder's and the supply line's compliance is seen; give the cylinder's (a steel chamber: about the oil's own modulus)")
        # a fitted eta_vol is no exact value: against the end stop the pump's leakage and
        # the supply line's compliance trade off, and eta_voln's error belongs in beta1's
        # (issue 19: taken as exact, beta1 = 8.15 +/- 0.20 against 5.38 on zoo-1-006)
        prior = priors(profile, ETA_PRIORS)
        if prior:
            warnings.append("the profile's fitted " + " and ".join(f"pump.{k}" for k in prior) + " fitted again alongside the oil, each held to its value within its stderr")
        vb = fit_volume_balance(
            comp, profile, vary_eta=False, vary_oil=True, p_voln=p_voln, eta=(eta0, etan),
            oil={"cylinder": cyl, **({"supply_line": sup} if sup else {})}, needed_by="bulk-modulus", vary=("supply_line",), prior=prior,
        )
        final, resid = vb.result, vb.resid
        names = [n for n, p in final.params.items() if p.vary]
        rep = param_report(final, names, effective_samples_factor(resid))
        errs, corr, atb = rep.stderr, rep.correlations, rep.at_bound
        vals = final.params.valuesdict()
        sl = {}
        for k in ("beta0", "beta1", "beta2"):
            nm = f"supply_line_{k}"
            if nm in names:
                sl[k] = estimate(vals[nm], UNITS[k], errs[nm], nm in atb).to_profile("bulk_modulus")
            else:
                sl[k] = Estimate(vals[nm], UNITS[k], None, "not fitted: held at the profile's value or 0").to_profile("bulk_modulus")
        for k in atb:
            warnings.append(f"{k} is at a bound of the fit ({vals[k]:.4g})")
        warnings.extend(correlation_warnings(corr))
        warnings.append("oil.cylinder held at the profile's value (only the sum of both compliances is seen against the end stop)")
        p_hi = max(float(np.max(s.p_p)) for s in comp)
        if p_hi - p0 < 5e6:
            warnings.append(f"too little excitation: the pressure against the stop reaches only {(p_hi - p0) / 1e5:.0f} bar")
        segments = []
        for s in comp:
            for i0, i1 in runs(at_stop(s)):
                if i1 - i0 > 5:
                    segments.append(Segment(s.log, float(s.t[i0]), float(s.t[i1 - 1]), "compression against the end stop"))
        from imm_ident.fitters.pump import flow_metrics

        metrics = {
            **{k: v for k, v in flow_metrics(comp, vals, vb.model, vb.keep, len(names)).items() if k in ("rmse", "nrmse", "r2")},  # volume per block [m^3]
            "n_samples": int(sum(s.t.size for s in comp)),
            "n_blocks": int(resid.size),
            "p_max": p_hi,
        }
        metrics.update({f"{k}_offset": po.value for k, po in pooled.items()})
        metrics.update({f"{k}_offset_stderr": po.stderr for k, po in pooled.items()})
        # the supply line's pressure: the cylinder's plus the valve drop (13a) where small
        metrics.update(supply_metrics(comp))
        _show_nested(metrics, "supply_line", sl)
        return judge(FitResult(
            subsystem="bulk-modulus",
            section=("oil",),
            params={},
            extra={"supply_line": sl},
            method="volume balance (7), (8), (12), (14) summed over blocks, eta_vol from the profile; lmfit",
            metrics=metrics,
            correlations=corr,
            warnings=tuple(warnings),
            segments=tuple(segments),
            uses=("pump.eta_vol0", "pump.eta_voln", "pump.p_voln", "oil.cylinder", "constants.cylinder_area", "constants.cylinder_volume_at_zero", "constants.supply_line_volume", "constants.pump_displacement"),
            ok=True,
            plot_data={"kind": "oil", "samples": comp, "values": vals, "model": vb.model},
        ), vb.checks)

    # ----------------------------------------------------------------------------------
    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        from imm_ident.plotting import pyplot, save

        plt = pyplot()

        pdata = result.plot_data or {}
        if pdata.get("kind") == "polymer":
            from imm_ident.models.antechamber import polymer_bulk_modulus

            vals, data, g = pdata["values"], pdata["data"], pdata["g"]
            fig, (ax, axb) = plt.subplots(1, 2, figsize=(12, 5))
            for d in data:
                # p-x curve: measured, and integrated from the first sample with the model
                ax.plot(1e3 * d.x, (d.p - 101325.0) / 1e5, ".", ms=1.5, label=f"{d.log} ({d.source})")
                xm = d.x[0] + np.cumsum(-g(vals, d, vals["x_s0"]) * d.dp * d.dt)
                ax.plot(1e3 * xm, (d.p - 101325.0) / 1e5, "k", lw=0.8)
            ax.set_xlabel("screw position x_s [mm]")
            ax.set_ylabel("melt pressure [bar gauge]")
            ax.set_title("p-x curves (black: eq. (21) fitted)", fontsize=9)
            ax.legend(fontsize=7)
            pmax = max(float(d.p.max()) for d in data)
            pg = np.linspace(101325.0, pmax, 200)
            axb.plot((pg - 101325.0) / 1e5, polymer_bulk_modulus(pg, vals["beta0"], vals["beta1"], vals["beta2"]) / 1e9, "C0", lw=2, label="beta_ac(p), eq. (20) fitted")
            axb.set_xlabel("melt pressure [bar gauge]")
            axb.set_ylabel("bulk modulus [GPa]")
            axb.legend(fontsize=8)
            return [save(fig, outdir, f"bulk_modulus_{result.section[-1]}")]
        if pdata.get("kind") == "oil":
            from imm_ident.models.oil import bulk_modulus

            vals = pdata["values"]
            fig, (ax, axr) = plt.subplots(2, 1, figsize=(9, 6), height_ratios=[2, 1])
            pmax = max(float(np.max(s.p_p)) for s in pdata["samples"])
            pg = np.linspace(101325.0, pmax, 200)
            for cav in ("cylinder", "supply_line"):
                ax.plot((pg - 101325.0) / 1e5, bulk_modulus(pg, vals[f"{cav}_beta0"], vals[f"{cav}_beta1"], vals[f"{cav}_beta2"]) / 1e9, label=f"oil.{cav}")
            ax.set_xlabel("pressure [bar gauge]")
            ax.set_ylabel("effective bulk modulus [GPa]")
            ax.legend(fontsize=8)
            for s in pdata["samples"]:
                pump, cons = pdata["model"](vals, s)
                axr.plot(s.t, (pump - cons) / np.maximum(pump, 1e-9), ".", ms=1, label=s.log)
            axr.set_xlabel("time [s]")
            axr.set_ylabel("rel. flow residual")
            return [save(fig, outdir, "bulk_modulus_oil")]
        return []


def _travel(data, params, g) -> tuple[np.ndarray, np.ndarray]:
    """Measured and modelled screw travel per block [m] (eq. (21) integrated)."""
    p = params.valuesdict()
    tr, md = [], []
    for d in data:
        tr.append(-np.add.reduceat(d.v, d.starts) * d.dt)
        md.append(np.add.reduceat(g(p, d, p["x_s0"]) * d.dp, d.starts) * d.dt)
    return np.concatenate(tr), np.concatenate(md)


def _show_nested(metrics: dict[str, Any], name: str, entries: dict[str, dict[str, Any]]) -> None:
    """Nested parameters (written through FitResult.extra) shown in the report's metrics."""
    for k, e in entries.items():
        metrics[f"{name}.{k}"] = float(e["value"])
        if e.get("stderr") is not None:
            metrics[f"{name}.{k}.stderr"] = float(e["stderr"])


def _with_warning(res: FitResult, text: str) -> FitResult:
    from dataclasses import replace

    return replace(res, warnings=tuple(res.warnings) + (text,))
