"""The figures of the valve-machine fitters (flow valve, relief valve, friction).

Each takes the fitter's result (its `plot_data`) and a folder, and returns the files it
wrote; drawn with the helpers of `imm_ident.plotting.figures`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from imm_ident.plotting.figures import data_model, mark_segments, new_figure, residuals, save

def flow_valve_figures(result, outdir: Path) -> list[Path]:
    """K_v(V) with dead zone/saturation; a sweep's time series with plateaus; orifice drop."""
    from imm_ident.fitters.flow_valve import piecewise

    pd = result.plot_data
    out = []
    curve = pd["curve"]
    Vm, Km, sKm = pd["Vm"], pd["Km"], pd["sKm"]
    vv = np.linspace(min(0.0, Vm.min()), max(Vm.max(), curve.saturation) + 0.3, 400)
    kk = piecewise(vv, curve.x, curve.y)
    band = np.interp(vv, curve.x, curve.y_stderr) * (vv > curve.x[0])
    fig, (a0, a1) = new_figure(2, title="flow valve K_v(V), 6.1-6.2")
    data_model(a0, Vm, Km, model_x=vv, model_y=kk, y_err=sKm, band=band, data_label="plateaus", model_label="fitted curve")
    for xv, lab in ((curve.dead_zone, "dead zone"), (curve.saturation, "saturation" if curve.saturated else "highest plateau")):
        a0.axvline(xv, color="C1", ls="--", lw=0.8)
        a0.text(xv, a0.get_ylim()[1] * 0.95, f" {lab} {xv:.3g} V", fontsize=7, va="top")
    a0.set_ylabel("K_v [m^3 s^-1 Pa^-0.5]", fontsize=8)
    residuals(a1, Vm, Km - piecewise(Vm, curve.x, curve.y), marker="o")
    a1.set_xlabel("flow-valve voltage [V]", fontsize=8)
    out.append(save(fig, outdir, "flow_valve_curve"))
    for sw in pd["sweeps"][:3]:
        fig, axes = new_figure(3, title=f"{sw.name}: plateaus and step delays used")
        axes[0].plot(sw.t, sw.V, lw=0.8)
        axes[0].set_ylabel("V [V]", fontsize=8)
        axes[1].plot(sw.t, sw.p_l / 1e5, lw=0.6, label="line")
        axes[1].plot(sw.t, sw.p_a / 1e5, lw=0.6, label="actuator")
        axes[1].set_ylabel("pressure [bar]", fontsize=8)
        axes[1].legend(fontsize=7)
        axes[2].plot(sw.t, sw.x * 1e3, lw=0.8)
        axes[2].set_ylabel("position [mm]", fontsize=8)
        axes[2].set_xlabel("time [s]", fontsize=8)
        for a in axes:
            mark_segments(a, [s for s in result.segments if s.label.startswith("plateau")], log=sw.name)
            mark_segments(a, [s for s in result.segments if s.label == "step delay"], log=sw.name, color="C1", alpha=0.5)
        out.append(save(fig, outdir, f"flow_valve_sweep_{len(out)}"))
    ores = pd.get("orifice")
    if ores is not None:
        flows = [f for f in pd["flows"] if f.moving and f.q_orifice > 0]
        q = np.array([f.q_orifice for f in flows])
        dp = np.array([f.dp_orifice for f in flows])
        cv = ores.params["orifice_coefficient"].value
        off = ores.params["dp_offset"].value
        qq = np.linspace(0, q.max() * 1.05, 200)
        fig, (a0, a1) = new_figure(2, title="orifice P_line - P_a against the flow, 6.13")
        data_model(a0, q, dp, model_x=qq, model_y=qq**2 / cv**2 + off, data_label="plateaus", model_label=f"C_v = {cv:.3g}", marker="o")
        a0.set_ylabel("P_line - P_a [Pa]", fontsize=8)
        residuals(a1, q, dp - (q**2 / cv**2 + off), marker="o")
        a1.set_xlabel("flow Q_2 [m^3/s]", fontsize=8)
        out.append(save(fig, outdir, "flow_valve_orifice"))
    return out


def relief_valve_figures(result, outdir: Path) -> list[Path]:
    """Calibration lines over the plateaus; the step responses against the fitted transient."""
    from imm_ident.models.relief_valve import relief_calibration, second_order_step

    pd = result.plot_data
    cal = result.curves["calibration"]
    V, P, sP = pd["V"], pd["P"], pd["sP"]
    vv = np.linspace(V.min() - 0.2, V.max() + 0.2, 300)
    out = []
    fig, (a0, a1) = new_figure(2, title="relief valve calibration, 6.1.4.1")
    data_model(a0, V, P, model_x=vv, model_y=relief_calibration(vv, cal.x, cal.y), y_err=sP, data_label="steady plateaus", model_label="two lines", marker="o")
    a0.plot(cal.x, cal.y, "s", color="C3", ms=5)
    a0.set_ylabel("pressure [Pa]", fontsize=8)
    residuals(a1, V, P - relief_calibration(V, cal.x, cal.y), marker="o")
    a1.set_xlabel("relief-valve voltage [V]", fontsize=8)
    out.append(save(fig, outdir, "relief_valve_calibration"))
    if "natural_frequency" in result.params:  # left out when no step rose freely
        wn, z, d = (result.params[k].value for k in ("natural_frequency", "damping_ratio", "delay"))
        fig, (a0, a1) = new_figure(2, title=f"relief transients: wn={wn:.3g} rad/s, zeta={z:.3g}, delay={d:.3g} s")
        for t, p, ts, a, b, _ in pd["wins"]:
            g = (p - a) / (b - a)
            mdl = (second_order_step(t, ts, a, b, wn, z, d) - a) / (b - a)
            a0.plot(t - ts, g, ".", ms=1, color="C0", alpha=0.4)
            a0.plot(t - ts, mdl, "-", lw=0.6, color="C3", alpha=0.6)
            a1.plot(t - ts, g - mdl, ".", ms=1, color="C0", alpha=0.4)
        a0.set_ylabel("normalised pressure [1]", fontsize=8)
        a0.grid(alpha=0.3)
        a1.axhline(0, color="k", lw=0.6)
        a1.set_ylabel("residual [1]", fontsize=8)
        a1.set_xlabel("time since step [s]", fontsize=8)
        out.append(save(fig, outdir, "relief_valve_transient"))
    for rl in pd["rls"][:2]:
        fig, axes = new_figure(2, height_ratios=[1, 2], title=f"{rl.name}: plateaus used")
        axes[0].plot(rl.t, rl.Vr, lw=0.8)
        axes[0].set_ylabel("V_r [V]", fontsize=8)
        axes[1].plot(rl.t, rl.p / 1e5, lw=0.6)
        axes[1].set_ylabel(f"{rl.channel} [bar]", fontsize=8)
        axes[1].set_xlabel("time [s]", fontsize=8)
        for a in axes:
            mark_segments(a, [s for s in result.segments if s.label.startswith("steady")], log=rl.name)
        out.append(save(fig, outdir, f"relief_valve_log_{len(out)}"))
    return out


def friction_valve_figures(result, outdir: Path) -> list[Path]:
    """F_c per stroke against speed (steady and stick-slip), with the fitted constant."""
    pd = result.plot_data
    rows = pd["rows"]
    sp = np.array([r["speed"] for r in rows])
    F = np.array([r["F"] for r in rows])
    se = np.array([r["se"] for r in rows])
    stick = np.array([r["stick"] >= 0.1 for r in rows])
    fig, (a0, a1) = new_figure(2, sharex=True, title="Coulomb friction per stroke, 6.18")
    a0.errorbar(sp[~stick], F[~stick], yerr=se[~stick], fmt="o", ms=4, label="steady strokes")
    if stick.any():
        a0.plot(sp[stick], F[stick], "x", color="C1", label="stick-slip (not used)")
    a0.axhline(pd["Fc"], color="C3", label=f"F_c = {pd['Fc']:.4g} N")
    a0.axhspan(pd["Fc"] - pd["Fc_se"], pd["Fc"] + pd["Fc_se"], color="C3", alpha=0.2)
    if "breakaway_velocity" in result.params:  # left out when no stroke bounds it
        Dv = result.params["breakaway_velocity"].value
        a0.axvline(Dv, color="C2", ls="--", lw=0.8, label=f"D_v = {Dv:.3g} m/s")
    a0.set_ylabel("P_a A_a + m a [N]", fontsize=8)
    a0.legend(fontsize=7)
    a0.grid(alpha=0.3)
    residuals(a1, sp, F - pd["Fc"], marker="o")
    a1.set_xlabel("ram speed [m/s]", fontsize=8)
    return [save(fig, outdir, "friction_valve")]
