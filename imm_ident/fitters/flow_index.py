"""`imm-ident fit flow-index`: the polymer's flow behaviour index n from injections.

[1] Froehlich, Kemmetmueller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (seeds/001), Remark 5.

Remark 5 of [1]: on segments of the same stroke x_s with constant velocity and pressure,
(21) with (23) gives v_s ~ -(A_no / A_ac) ((p_ac - p0) / r_no,x(x_s))^(1/n); with
r_no,x independent of the speed, injections at different speeds give n. Here all the
matched segments of all the injections go into one fit, and the flow into the mold
q_no is taken from (21) (the compression term is small on such segments, but there is
no need to neglect it). In log form, (23) reads

    ln(p_ac - p0) = n ln(q_no / A_no) + ln r_no,x(x_k)

for every injection i at every position bin x_k: a linear model in n with one nuisance
ln r_no,x(x_k) per bin (per mold). The nuisances are eliminated by taking deviations
from the bin means (the fixed-effects form), n is fitted by lmfit, and its standard
error is corrected for the degrees of freedom the bin means took. Only bins that two or
more injections at different speeds reached take part; with one speed only, n cannot
be had, and the fit refuses (exit 1) rather than guess.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput, FitFailed, LogError
from imm_ident.fitters.base import Estimate, FitResult, Segment
from imm_ident.fitters.filling import prepare
from imm_ident.fitters.core import upstream
from imm_ident.fitters.core.checks import better_than_constant, judge, lmfit_checks
from imm_ident.fitters.core.lmfit_stats import at_bound, stderr
from imm_ident.fitters.melt import bulk_modulus, process_constants
from imm_ident.models.antechamber import melt_compliance


def zero_error(zd: np.ndarray, w: np.ndarray, gid: np.ndarray, n_bins: int, y: np.ndarray, log_of: Sequence[int], offset_sd: Sequence[float]) -> float:
    """The standard error of n from the logs' pressure zeros [1].

    Each log's zero comes from its short stroke before the melt contact (`filling.prepare`)
    and is uncertain by `offset_sd` [Pa]; it shifts all of that log's ln(p_ac - p0) by
    about offset_sd / p, which the fit of n cannot average out (one speed per log: a zero
    error of 1 bar at 130 bar against a 6-fold speed ratio is 0.005 in n). The shift of
    n, the slope of the weighted least squares on the bin-demeaned points, per log, added
    in quadrature.
    """
    log_of = np.asarray(log_of)
    sxx = float(np.sum(w**2 * zd**2))
    if sxx <= 0:
        return 0.0
    total = 0.0
    for k, sd in enumerate(offset_sd):
        m = log_of == k
        if not m.any() or not sd > 0:
            continue
        dy = np.where(m, sd / np.exp(y), 0.0)
        for j in range(n_bins):
            g = gid == j
            dy[g] -= np.average(dy[g], weights=w[g] ** 2)
        total += (float(np.sum(w**2 * zd * dy)) / sxx) ** 2
    return math.sqrt(total)


class FlowIndexFitter:
    """Flow behaviour index n of (3), (23) from injections at two or more speeds.

    Parameters
    ----------
    polymer : polymer id; default from the logs' metadata
    mold : ignored filter kept for the CLI's `--mold` (all molds of the logs are used,
        each with its own r_no,x bins)
    bin_width : width of the matched stroke bins [m]
    velocity_band : relative band around a stroke's plateau velocity taken as constant [1]
    compression_max : largest share of the screw's displacement flow that may go into
        compressing the melt on a segment (constant pressure, Remark 5) [1]
    min_speed_ratio : smallest ratio of flows between injections that counts as
        "different speeds" [1]
    window : smoothing window [s] of the derivatives
    """

    subsystem = "flow-index"
    experiments = ("injection",)

    def __init__(
        self,
        polymer: str | None = None,
        mold: str | None = None,
        bin_width: float = 5e-4,
        velocity_band: float = 0.05,
        compression_max: float = 0.1,
        min_speed_ratio: float = 1.2,
        window: float = 0.008,
    ) -> None:
        self.polymer = polymer
        self.mold = mold
        self.bin_width = bin_width
        self.velocity_band = velocity_band
        self.compression_max = compression_max
        self.min_speed_ratio = min_speed_ratio
        self.window = window

    def fit(self, logs: Sequence[Any], profile: dict[str, Any]) -> FitResult:
        import lmfit
        from scipy.signal import savgol_filter

        if not logs:
            raise BadInput("fit flow-index needs injection logs")
        for lg in logs:
            lg.require_experiment(*self.experiments)
            if lg.mold is None and self.mold is None:
                raise LogError("injection log has no 'mold' metadata (give --mold)", path=lg.path)
        polymer = self.polymer
        if polymer is None:
            pols = {lg.polymer for lg in logs} - {None}
            if len(pols) != 1:
                raise BadInput("give --polymer: the logs name " + (", ".join(sorted(pols)) if pols else "no polymer"))
            polymer = pols.pop()
        force_balance = any("melt_pressure" not in lg for lg in logs)
        c = process_constants(profile, polymer, force_balance=force_balance, need_flow_index=False, needed_by="flow-index")
        warnings = list(c.warnings)
        if force_balance and c.d_s_tilde is not None and c.n is None:
            warnings.append("the screw-barrel friction (3) needs n: left out of the force balance")
        # ---- matched segments --------------------------------------------------------------
        rows = []  # (mold, bin, log index, ln q/A_no, ln p, count, v_mean)
        segments: list[Segment] = []
        preps = []
        kept = []
        for k, lg in enumerate(logs):
            pr = prepare(lg, c, window=self.window, needed_by="flow-index")
            preps.append(pr)
            s = pr.sig
            v = -s.v_s
            start = pr.i_f0 + int(round(2 * s.window / s.dt))
            moving = np.zeros(s.t.size, dtype=bool)
            moving[start:] = True
            moving &= s.valid & (v > 0) & np.isfinite(pr.q) & (pr.q > 0) & (s.p_ac > 20 * max(s.sigma_p, 1.0))
            if not moving.any():
                continue
            fast = moving & (v > 0.5 * float(np.max(v[moving])))
            v_plateau = float(np.median(v[fast]))
            # the compression share of the displacement flow, (dp/dt)/K / |v_s| of (21), on a
            # heavily smoothed pressure: selecting on the noisy pointwise q_no would pick
            # samples by their noise and bias n
            w = max(7, int(round(0.025 / s.dt)) | 1)
            dp_slow = savgol_filter(s.p_raw, w, 2, deriv=1, delta=s.dt) if s.p_raw.size > w else s.dp_dt
            compliance = melt_compliance(s.x_s, s.p_ac + c.p0, bulk_modulus(s.p_ac, c), c.x_s0, c.r_s)  # 1/K of (21)
            share = np.abs(dp_slow) * compliance / np.maximum(v, 1e-9)
            keep = moving & (np.abs(v - v_plateau) < self.velocity_band * v_plateau) & (share < self.compression_max)
            idx = np.flatnonzero(keep)
            if idx.size < 3:
                continue
            segments.append(Segment(lg.name, float(s.t[idx[0]]), float(s.t[idx[-1]]), f"constant velocity {v_plateau * 1e3:.1f} mm/s"))
            kept.append((k, self.mold or lg.mold, idx, v_plateau))
        # bins at least 3.5 samples wide for the fastest stroke, so that each holds a few
        width = max([self.bin_width] + [3.5 * vp * preps[k].sig.dt for k, _, _, vp in kept])
        for k, mold, idx, v_plateau in kept:
            pr = preps[k]
            s = pr.sig
            bins = np.floor(s.x_s[idx] / width).astype(int)
            for b in np.unique(bins):
                sel = idx[bins == b]
                if sel.size < 3:
                    continue
                rows.append(
                    (mold, int(b), k, float(np.median(np.log(pr.q[sel] / c.A_no))), float(np.median(np.log(s.p_ac[sel]))), sel.size, v_plateau)
                )
        if not rows:
            raise FitFailed("no constant-velocity filling segments found in the logs")
        # ---- keep bins reached at two or more different speeds -------------------------
        groups: dict[tuple[str, int], list[int]] = {}
        for i, r in enumerate(rows):
            groups.setdefault((r[0], r[1]), []).append(i)
        use = []
        for key, members in groups.items():
            zs = [rows[i][3] for i in members]
            if len(members) >= 2 and max(zs) - min(zs) > math.log(self.min_speed_ratio):
                use.append(members)
        speeds = sorted({round(r[6] * 1e3, 1) for r in rows})
        if not use:
            raise FitFailed(
                "flow-index needs injections into the same mold at two or more different speeds over the same stroke "
                f"(Remark 5); these logs give only {', '.join(f'{v} mm/s' for v in speeds)} on matching strokes"
            )
        z = np.array([rows[i][3] for g in use for i in g])
        y = np.array([rows[i][4] for g in use for i in g])
        w = np.sqrt(np.array([rows[i][5] for g in use for i in g], dtype=float))
        gid = np.concatenate([[j] * len(g) for j, g in enumerate(use)])
        n_bins = len(use)

        def demean(a):
            out = a.copy()
            for j in range(n_bins):
                m = gid == j
                out[m] = a[m] - np.average(a[m], weights=w[m] ** 2)
            return out

        zd, yd = demean(z), demean(y)

        def resid(p):
            return (yd - p["flow_index"].value * zd) * w  # eq. (23) in log form, bin means removed

        pars = lmfit.Parameters()
        pars.add("flow_index", value=0.5, min=0.05, max=1.5)
        res = lmfit.minimize(resid, pars, method="least_squares")
        n = float(res.params["flow_index"].value)
        npts = z.size
        dof = npts - n_bins - 1
        par = res.params["flow_index"]
        se = stderr(par)
        note = None
        if dof < 1 or se is None:
            se, note = None, "too few matched segments for an error bar"
        else:
            se = se * math.sqrt(max(npts - 1, 1) / dof)  # the bin means used dof too
        if se is not None:
            se = math.hypot(se, zero_error(zd, w, gid, n_bins, y, [rows[i][2] for g in use for i in g], [pr.offset_sd for pr in preps]))
        if at_bound(par):
            se, note = None, "at a bound"
            warnings.append("flow_index at a bound of its range (0.05, 1.5)")
        if n_bins < 3:
            warnings.append(f"only {n_bins} matched stroke bin(s): n rests on little data")
        fitted = n * zd
        ss_res = float(np.sum((yd - fitted) ** 2))
        ss_tot = float(np.sum(yd**2))
        metrics = {
            "rmse": float(math.sqrt(ss_res / npts)),
            "nrmse": float(math.sqrt(ss_res / npts) / max(np.ptp(y), 1e-12)),
            "r2": float(1.0 - ss_res / ss_tot) if ss_tot > 0 else float("nan"),
            "n_samples": int(sum(rows[i][5] for g in use for i in g)),
            "n_bins": n_bins,
            "n_points": int(npts),
        }
        uses = list(c.uses) + sorted({ch for pr in preps for ch in pr.sig.channels})
        # the bin means are removed, so the model without n is the constant to beat
        checks = [better_than_constant(yd, fitted, what="ln(p_ac - p0) about the bin means"), *lmfit_checks(res, resid, what="ln(p_ac - p0) about the bin means", starts=[pars])]
        result = judge(FitResult(
            subsystem="flow-index",
            section=("polymers", polymer),
            params={"flow_index": Estimate(n, "1", se, note)},
            method=(
                f"Remark 5: ln(p_ac - p0) = n ln(q_no/A_no) + ln r_no,x(x_k) on {n_bins} matched {width * 1e3:.3g} mm stroke bins "
                f"of constant velocity ({', '.join(f'{v} mm/s' for v in speeds)}), q_no from (21), bin nuisances eliminated, lmfit"
            ),
            metrics=metrics,
            warnings=tuple(warnings),
            segments=tuple(segments),
            uses=tuple(dict.fromkeys(uses)),
            plot_data={"zd": zd, "yd": yd, "z": z, "y": y, "gid": gid, "n": n, "preps": preps, "logs": [lg.name for lg in logs]},
        ), checks)
        return upstream.marginalise(result, c.defaults, lambda prof: self.fit(logs, prof), profile)

    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        from imm_ident.plotting import pyplot, save

        plt = pyplot()

        d = result.plot_data
        if d is None:
            return []
        fig, axes = plt.subplots(3, 1, figsize=(8, 10), height_ratios=[2, 2, 1])
        ax = axes[0]
        for k, (pr, name) in enumerate(zip(d["preps"], d["logs"])):
            s = pr.sig
            ax.plot(s.x_s * 1e3, s.p_ac / 1e5, lw=0.8, color=f"C{k}", label=name)
        for seg in result.segments:
            k = d["logs"].index(seg.log)
            s = d["preps"][k].sig
            m = (s.t >= seg.t_start) & (s.t <= seg.t_end)
            ax.plot(s.x_s[m] * 1e3, s.p_ac[m] / 1e5, ".", ms=2, color=f"C{k}")
        ax.set_xlabel("screw position x_s [mm]")
        ax.set_ylabel("melt pressure p_ac [bar]")
        ax.set_title("constant-velocity segments used (dots)", fontsize=9)
        ax.invert_xaxis()
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        ax = axes[1]
        ax.plot(d["zd"], d["yd"], "o", ms=3, label="matched bins, bin means removed")
        zz = np.linspace(d["zd"].min(), d["zd"].max(), 10)
        ax.plot(zz, d["n"] * zz, "k", label=f"eq. (23): slope n = {d['n']:.4f}")
        ax.set_xlabel("ln(q_no / A_no) - bin mean")
        ax.set_ylabel("ln(p_ac - p0) - bin mean")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        ax = axes[2]
        ax.plot(d["zd"], d["yd"] - d["n"] * d["zd"], "o", ms=3)
        ax.axhline(0, color="k", lw=0.8)
        ax.set_xlabel("ln(q_no / A_no) - bin mean")
        ax.set_ylabel("residual")
        ax.grid(alpha=0.3)
        return [save(fig, outdir, "flow_index")]
