"""`imm-ident fit filling`: the fitter, steps 1-6 of the package's docstring in order.

`FillingFitter.fit` prepares the logs (`injection.prepare`), takes the fill start (`injection.fill_start`)
and the fill end (`fill_end.locate_fill_end`), builds r_no,x (`curve.build_curve`), fits
(24) on the packing phase (`packing.fit_packing`) and puts the result together.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput, LogError, ProfileError
from imm_ident.fitters.base import CurveEstimate, Estimate, FitResult, Segment
from imm_ident.fitters.core import upstream
from imm_ident.fitters.core.access import has_value, value
from imm_ident.fitters.core.checks import better_than_constant, judge, unbiased
from imm_ident.fitters.filling.curve import ResistanceCurve, build_curve
from imm_ident.fitters.filling.fill_end import FillEnd, locate_fill_end, set_fill_end
from imm_ident.fitters.filling.injection import FillStart, Prepared, fill_start, packing_pressure, prepare
from imm_ident.fitters.filling.packing import R_UNIT, PackingFit, fit_packing
from imm_ident.fitters.filling.plot import FillingPlotData, plot_filling
from imm_ident.fitters.melt import ProcessConstants, process_constants


class FillingFitter:
    """Mold model of (23)-(25): fill start and end, r_no,x(x), r_fz, t_fz1, t_fz2.

    Parameters
    ----------
    polymer : polymer id; default from the logs' metadata (or the mold's section)
    mold : mold id; default from the logs' metadata
    mold_volume : V_mo [m^3]; when given, x_s,fe = x_s,f0 - V_mo / A_ac (Sec. 3.3.2)
    pressure_limit : gauge melt pressure [Pa] of Remark 4; when given (or when the mold's
        section has `pressure_limit`), x_s,fe is where p_ac first exceeds it
    window : smoothing window [s] of the derivatives
    tol : relative accuracy [1] the r_no,x knots are chosen for
    """

    subsystem = "filling"
    experiments = ("injection",)

    def __init__(
        self,
        polymer: str | None = None,
        mold: str | None = None,
        mold_volume: float | None = None,
        pressure_limit: float | None = None,
        window: float = 0.008,
        tol: float = 0.01,
    ) -> None:
        self.polymer = polymer
        self.mold = mold
        self.mold_volume = mold_volume
        self.pressure_limit = pressure_limit
        self.window = window
        self.tol = tol

    # ----------------------------------------------------------------------------------
    def _ids(self, logs: Sequence[Any], profile: dict[str, Any]) -> tuple[str, str]:
        for lg in logs:
            lg.require_experiment(*self.experiments)
        molds = {lg.mold for lg in logs}
        mold = self.mold
        if mold is None:
            if None in molds:
                bad = next(lg for lg in logs if lg.mold is None)
                raise LogError("injection log has no 'mold' metadata (give --mold)", path=bad.path)
            if len(molds) > 1:
                raise BadInput(f"logs are of different molds ({', '.join(sorted(molds))}); fit filling takes one mold at a time")
            mold = molds.pop()
        polymer = self.polymer
        if polymer is None:
            pols = {lg.polymer for lg in logs} - {None}
            if len(pols) > 1:
                raise BadInput(f"logs are of different polymers ({', '.join(sorted(pols))})")
            polymer = pols.pop() if pols else profile.get("molds", {}).get(mold, {}).get("polymer")
            if polymer is None:
                raise LogError("injection log has no 'polymer' metadata (give --polymer)", path=logs[0].path)
        return mold, polymer

    def fit(self, logs: Sequence[Any], profile: dict[str, Any]) -> FitResult:
        if not logs:
            raise BadInput("fit filling needs at least one injection log")
        mold, polymer = self._ids(logs, profile)
        force_balance = any("melt_pressure" not in lg for lg in logs)
        c = process_constants(profile, polymer, force_balance=force_balance, need_flow_index=True, needed_by="filling")
        warnings = list(c.warnings)
        preps = [prepare(lg, c, window=self.window) for lg in logs]
        uses = list(c.uses) + sorted({ch for pr in preps for ch in pr.sig.channels})
        # the packing fit's pressure: the force balance (1) where the profile allows it
        c_fb = c if force_balance else None
        if c_fb is None and any("cylinder_pressure" in lg for lg in logs):
            try:
                c_fb = process_constants(profile, polymer, force_balance=True, need_flow_index=True, needed_by="filling")
            except ProfileError:
                warnings.append("packing fit on the melt sensor alone: the profile has no friction for the force balance (1) (run `imm-ident fit friction`), so r_fz, t_fz1, t_fz2 are poorly determined")
        for lg, pr in zip(logs, preps):
            w = packing_pressure(lg, pr, c_fb, window=self.window) if not force_balance else None
            if w:
                warnings.append(w)
        if any(pr.pack_source.startswith("force balance (1) and") for pr in preps):
            uses += [u for u in c_fb.uses if u not in uses] + ["cylinder_pressure"]
        for lg, pr in zip(logs, preps):
            if abs(pr.offset) > max(3.0 * pr.sig.sigma_p, 1e5):
                warnings.append(f"{lg.name}: melt pressure {pr.offset / 1e5:+.2f} bar before the melt contact taken as a sensor offset and removed")
        start = fill_start(preps)
        if start.warning:
            warnings.append(start.warning)
        p_limit = self.pressure_limit
        if p_limit is None and has_value(profile, ("molds", mold, "pressure_limit")):
            p_limit = value(profile, ("molds", mold, "pressure_limit"), needed_by="filling")
        end = locate_fill_end(preps, c, start, mold_volume=self.mold_volume, pressure_limit=p_limit, tol=self.tol)
        set_fill_end(preps, end.x)
        curve, pack, end = self._curve_and_packing(preps, c, start, end)
        warnings.extend(pack.warnings)
        return self._result(logs, profile, mold, polymer, c, c_fb, preps, start, end, p_limit, curve, pack, warnings, uses)

    def _curve_and_packing(self, preps: Sequence[Prepared], c: ProcessConstants, start: FillStart,
                           end: FillEnd) -> tuple[ResistanceCurve, PackingFit, FillEnd]:
        """Steps 5 and 6: r_no,x, then (24) with r_no,t(t_fe) = r_no,x(x_s,fe) from the
        packing, whose fit refines a fill end from the chi-square profile."""
        curve = build_curve(preps, end.x, start.x, tol=self.tol)
        if end.profiled:
            # the packing parameters move by tens of percent with the fill end a few um
            # away (a few ms of t_fe at the creeping end of a slow filling): the fill end
            # is freed within 20 um, from three starts 10 um apart, the best chi-square kept
            pack = None
            for dx in (-1e-5, 0.0, 1e-5):
                pk = fit_packing(preps, curve.mapping, c, end.x + dx, free_fill_end=True, span=2e-5, compliance_terms=2, judge_fit=True)
                if pk.ok and (pack is None or pk.chisqr < pack.chisqr):
                    pack = pk
            if pack is None:
                pack = pk
            elif pack.x_fe_at_edge:
                # the freed fill end ran to the edge of its 20 um: the chi-square profile's
                # minimum stands, and the packing parameters are fitted from it
                pack = fit_packing(preps, curve.mapping, c, end.x, compliance_terms=2, judge_fit=True)
            sd_fe = end.stderr
            if sd_fe is not None and pack.inflate is not None:
                sd_fe *= math.sqrt(pack.inflate)  # the profile's chi-square, from correlated residuals too
            x_fe = end.x
            if pack.ok and pack.x_fe is not None:
                x_fe = pack.x_fe
                if pack.x_fe_stderr is not None:
                    sd_fe = math.hypot(pack.x_fe_stderr, sd_fe) if sd_fe is not None else pack.x_fe_stderr
                set_fill_end(preps, x_fe)
                curve = build_curve(preps, x_fe, start.x, tol=self.tol)
            end = replace(end, x=x_fe, stderr=sd_fe)
        else:
            pack = fit_packing(preps, curve.mapping, c, end.x, compliance_terms=2, judge_fit=True)
        if pack.ok and abs(curve.x[0] - end.x) < 1e-9 and pack.values is not None:
            # the end knot of r_no,x is the resistance the packing phase starts from (25)
            curve = curve.with_end_knot(math.log(pack.values["r_fe"]), pack.d_ln_r_fe_stderr)
        return curve, pack, end

    def _result(self, logs, profile, mold, polymer, c, c_fb, preps, start, end, p_limit, curve, pack, warnings, uses) -> FitResult:
        """The fit result: parameters, the r_no,x curve, metrics, segments, checks."""
        from imm_ident.models.curves import evaluate_curve

        kx, ky, ks = curve.x, curve.ln_r, curve.sd
        xa, ya = curve.sample_x, curve.sample_ln_r
        curve_est = CurveEstimate(
            x=tuple(kx),
            y=tuple(np.exp(ky)),
            x_unit="m",
            y_unit=R_UNIT,
            y_stderr=tuple(np.exp(ky) * ks),
            interpolation="pchip",
        )
        ln_model = np.log(evaluate_curve(curve.mapping, xa))
        res = ya - ln_model
        ss_tot = float(np.sum((ya - ya.mean()) ** 2))
        metrics = {
            "rmse": float(np.sqrt(np.mean(res**2))),
            "nrmse": float(np.sqrt(np.mean(res**2)) / max(np.ptp(ya), 1e-12)),
            "r2": float(1.0 - np.sum(res**2) / ss_tot) if ss_tot > 0 else float("nan"),
            "n_samples": int(xa.size + pack.n),
            "n_knots": int(kx.size),
            "packing_rmse_x": pack.rmse,
        }
        sd_f0 = start.stderr if start.stderr is not None and math.isfinite(start.stderr) else None
        sd_fe = end.stderr if end.stderr is not None and math.isfinite(end.stderr) else None
        params = {
            "fill_start": Estimate(start.x, "m", sd_f0, None if sd_f0 is not None else "one early-rise sample only"),
            "fill_end": Estimate(end.x, "m", sd_fe, end.note if end.note else (None if sd_fe is not None else "no error bar from the change-point scan")),
            **pack.params,
        }
        if p_limit is not None and self.mold_volume is None:
            params["pressure_limit"] = Estimate(float(p_limit), "Pa", None, "given (Remark 4)")
        segments = []
        for lg, pr in zip(logs, preps):
            s = pr.sig
            segments.append(Segment(lg.name, pr.t_f0, pr.t_fe, "filling"))
            segments.append(Segment(lg.name, pr.t_fe, min(pr.t_fe + pack.post_len, float(s.t[-1])), "packing"))
        method = (
            f"p_ac from {', '.join(sorted({pr.sig.source for pr in preps}))}; q_no from (21); r_no from (23); "
            f"fill end by {end.method}; r_no,x pchip on {kx.size} adaptive knots; "
            f"(24) by lmfit on the packing positions (21) with p_ac from {', '.join(sorted({pr.pack_source for pr in preps}))}, "
            f"the melt's compressibility corrected by {100 * pack.k_comp:+.2f} % (and {100 * pack.k_comp1:+.2f} % per 50 MPa)"
        )
        plot_data = FillingPlotData(preps=preps, logs=[lg.name for lg in logs], curve=curve, x_fe=end.x, x_f0=start.x, pack=pack, n=c.n)
        checks = [better_than_constant(ya, ln_model, what="ln r_no over the filling stroke"), unbiased(res, what="ln r_no over the filling stroke"),
                  *pack.checks]
        result = judge(FitResult(
            subsystem="filling",
            section=("molds", mold),
            params=params,
            curves={"r_no_x": curve_est},
            extra={"polymer": polymer},
            method=method,
            metrics=metrics,
            correlations=pack.correlations,
            warnings=tuple(warnings),
            segments=tuple(segments),
            uses=tuple(dict.fromkeys(uses)),
            ok=bool(pack.ok),
            plot_data=plot_data,
            problems=(pack.problem,) if pack.problem is not None else (),
        ), checks)
        used = tuple(dict.fromkeys((*c.defaults, *(c_fb.defaults if c_fb is not None else ()))))
        return upstream.marginalise(result, used, lambda prof: self.fit(logs, prof), profile)

    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        """filling.png: r_no,x with bins, knots and residuals; the packing fit; p_ac(t)."""
        return plot_filling(result, outdir)
