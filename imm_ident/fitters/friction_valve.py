"""`imm-ident fit friction` on a valve machine: Coulomb force F_c and breakaway velocity D_v (6.18).

From the strokes of flow-valve sweeps (logs.md, `flow_valve_sweep`): at steady velocity
the force balance of the ram (6.17-6.19, `imm_ident.models.actuator.ram_acceleration`)

    m dv/dt = -P_a A_a - F_f,   F_f = sgn(v) F_c  (6.18, viscous friction neglected)

leaves F_c = P_a A_a + m dv/dt (the ram moves forward, v < 0, with P_a gauge). Each
plateau of the flow-valve voltage that moves the ram steadily gives one estimate; the
mass term corrects what acceleration is left in its window. The breakaway velocity D_v
shows where steady sliding gives way to stick-slip: plateaus whose mean speed is below
D_v move in jerks (the ram sticks while |v| < D_v, 6.18), those above it slide steadily.

`imm_ident.fitters.friction.FrictionFitter` dispatches here when `machine.drive` is
`valve`; `ValveFrictionFitter` is the same fitter as a class of its own.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.fitters import segments as seg
from imm_ident.fitters.base import Estimate, FitResult, Segment
from imm_ident.fitters.core.brackets import bracketed
from imm_ident.fitters.core import access
from imm_ident.fitters.core.checks import finite, judge, unbiased
from imm_ident.fitters.core.valve_logs import ZERO_LIMIT, check_logs
from imm_ident.fitters.flow_valve.flows import plateau_flows
from imm_ident.fitters.flow_valve.sweep import LineConstants, SweepData, load_sweep
from imm_ident.fitters.friction import quieter, velocity_noise

CHANNELS = ("flow_valve_voltage", "screw_position", "line_pressure", "cylinder_pressure")


def stick_fraction(v: np.ndarray, v_mean: float) -> float:
    """Share of samples at which the ram stands (|v| below 30 % of the mean speed)."""
    return float(np.mean(np.abs(v) < 0.3 * abs(v_mean))) if v.size else 0.0


def stick_entries(t: np.ndarray, v: np.ndarray, speed: float) -> tuple[list[float], float]:
    """Speeds at which a sliding ram sticks (|v| jumps to zero, 6.18), and the velocity noise.

    A stick is a run of at least two samples with |v| below 3 noise sigmas (and below
    15 % of the plateau's mean speed); the speed it sticks at is the line through the
    four samples before the run, taken at the run's first sample.
    """
    sigma = seg.noise_sigma(v)
    low = np.abs(v) < max(3 * sigma, 1e-9)
    low &= np.abs(v) < 0.15 * speed if speed > 0 else low
    edges = np.diff(np.concatenate([[0], low.astype(int), [0]]))
    out = []
    for a, b in zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0]):
        if b - a < 2 or a < 5:
            continue
        pre = slice(a - 4, a)
        if np.any(low[pre]):
            continue
        c = np.polyfit(t[pre] - t[a], v[pre], 1)
        vs = abs(float(np.polyval(c, -0.5 * (t[a] - t[a - 1]))))
        if vs > 3 * sigma:
            out.append(vs)
    return out, sigma


def robust_level(F: np.ndarray, se: np.ndarray) -> tuple[float, float]:
    """The strokes' common level: their median, with the larger of the scatter's standard
    error and the strokes' own errors combined (6.18 holds one F_c for every stroke)."""
    Fc = float(np.median(F))
    scatter = 1.4826 * float(np.median(np.abs(F - Fc)))
    return Fc, max(1.2533 * scatter / math.sqrt(F.size), float(1.0 / math.sqrt(np.sum(1.0 / se**2))))


#: a log resolves the stick events when its velocity noise is below this share of the
#: speed they stick at: the detection threshold (3 noise sigmas, `stick_entries`) then
#: stays below 1.5 D_v
RESOLVING_NOISE = 0.5


def stick_velocity(sw: SweepData) -> tuple[np.ndarray, bool]:
    """The ram velocity to find sticks in [m/s]: the quieter (`friction.quieter`) of the
    logged screw_velocity and the derivative of screw_position over 3 ms (short enough to
    keep a stick of a few ms), and whether it is the derivative."""
    v_x = seg.local_slope(sw.t, sw.x, 0.003)
    if sw.v_meas is None:
        return v_x, True
    return quieter(sw.v_meas, v_x, float(np.median(np.diff(sw.t))))


def breakaway_velocity(sweeps: Sequence[SweepData], rows: Sequence[dict], warnings: list[str]) -> Estimate | None:
    """D_v of 6.18 from the speeds at which the ram sticks in the stick-slip plateaus of
    `rows` (the strokes), or bracketed when the logs do not resolve the sticks.

    Each log's stick speeds count when its velocity noise (`friction.velocity_noise`) is
    below `RESOLVING_NOISE` times their median; a log too noisy is named in `warnings`.
    The bracket is 0 (the ram at rest) to the slowest stroke that slides without sticking
    and is faster than every stroke that jerks (`jerky`): a stroke slower than D_v cannot
    slide steadily (6.18), but a jerking one says nothing of D_v (the oil column's spring
    makes the ram jerk above D_v too). None, with a warning, when no stroke bounds it.
    """
    sticky = [r for r in rows if r["stick"] >= 0.1]
    entries: list[float] = []
    for sw in sweeps:
        own_rows = [r for r in sticky if r["log"] == sw.name]
        if not own_rows:
            continue
        v_sig, derived = stick_velocity(sw)
        noise = velocity_noise(v_sig, float(np.median(np.diff(sw.t))))
        own: list[float] = []
        for r in own_rows:
            w = (sw.t >= r["w"][0]) & (sw.t <= r["w"][1])
            own += stick_entries(sw.t[w], v_sig[w], r["speed"])[0]
        if own and noise < RESOLVING_NOISE * float(np.median(own)):
            entries += own
        elif own:
            source = "derivative of screw_position" if derived else "screw_velocity"
            warnings.append(f"{sw.name}: the velocity ({source}) is too noisy to resolve the breakaway velocity "
                            f"({noise:.2g} m/s against sticks at {float(np.median(own)):.2g} m/s); its {len(own)} stick events are left out")
    if len(entries) >= 5:
        ent = np.array(entries)
        Dv = float(np.median(ent))
        return Estimate(Dv, "m/s", float(1.2533 * 1.4826 * np.median(np.abs(ent - Dv)) / math.sqrt(ent.size)), None)
    # the sticks do not place D_v: only a stroke sliding steadily bounds it from above
    jerks = [r["speed"] for r in rows if jerky(r, sweeps)]
    sliding = [r["speed"] for r in rows if r["speed"] > max(jerks, default=0.0) and not jerky(r, sweeps)]
    if not sliding:
        warnings.append("breakaway_velocity is not excited by these logs and no stroke slides steadily above the jerking ones "
                        "to bound it: left out")
        return None
    v_steady = min(sliding)
    if entries:
        ent = np.array(entries)
        value = min(float(np.median(ent)), v_steady)
        se = float(1.2533 * 1.4826 * np.median(np.abs(ent - np.median(ent))) / math.sqrt(ent.size)) if ent.size > 1 else None
        model = f"the median speed of the {ent.size} stick events resolved (too few to place it)"
    else:
        value, se, model = 0.5 * v_steady, None, "the bracket's middle: no stick event resolved"
    b = bracketed(value, se, 0.0, v_steady, what="the breakaway velocity is", unit="m/s", low_says="the ram at rest",
                  high_says="the slowest stroke sliding steadily above every jerking one", model=model)
    warnings.append(f"breakaway_velocity is not excited by these logs: only bracketed between 0 and {v_steady:.4g} m/s "
                    f"(the slowest stroke sliding steadily); written as {b.value:.4g} +/- {b.stderr:.2g} m/s")
    return Estimate(b.value, "m/s", b.stderr, b.note)


#: a stroke jerks when the scatter of its velocity about the window's trend, beyond the
#: log's noise, exceeds this share of its mean speed: a ram in stick-slip swings between
#: rest and above D_v (scatter about half its mean speed and more on the zoo's machines,
#: at 250 Hz-2 kHz), a sliding one by its noise only (under 0.1)
JERK_SCATTER = 0.2


def jerky(row: dict, sweeps: Sequence[SweepData]) -> bool:
    """Whether the stroke `row` moves in stick-slip: sticks in 10 % of its samples or
    more, or its velocity scatters by more than `JERK_SCATTER` of its speed (sticks
    shorter than the samples show only as scatter)."""
    if row["stick"] >= 0.1:
        return True
    sw = next(s for s in sweeps if s.name == row["log"])
    v, _ = stick_velocity(sw)
    w = (sw.t >= row["w"][0]) & (sw.t <= row["w"][1])
    if w.sum() < 5:
        return False
    tt, vv = sw.t[w], v[w]
    res = vv - np.polyval(np.polyfit(tt - tt[0], vv, 1), tt - tt[0])
    noise = velocity_noise(v, float(np.median(np.diff(sw.t))))
    return math.sqrt(max(float(np.var(res)) - noise**2, 0.0)) > JERK_SCATTER * row["speed"]


def fit_valve_friction(logs: Sequence[Any], profile: dict, *, min_plateau: float = 0.3, rest_level: float = 0.5) -> FitResult:
    """Coulomb force and breakaway velocity of the valve machine's ram (6.18) from sweeps.

    Parameters
    ----------
    logs : flow_valve_sweep logs (channels flow_valve_voltage, screw_position,
        line_pressure, cylinder_pressure)
    profile : the profile mapping; needs constants.actuator_area, constants.moving_mass,
        constants.supply_pressure, constants.line_volume, constants.actuator_volume_at_zero
        and oil.bulk_modulus (the plateau windows come from the flow balance)
    """
    who = "fit friction (valve machine)"
    check_logs(logs, "flow_valve_sweep", CHANNELS, who)
    consts = LineConstants.read(profile, "friction")
    A_a = consts.A_a
    m = access.constant(profile, "moving_mass", "friction")
    delay = access.value(profile, "flow_valve.delay", needed_by="friction", default=0.0)
    warnings: list[str] = []
    rows = []
    sweeps = [load_sweep(lg, p_limit=ZERO_LIMIT * consts.p_sup, rest_level=rest_level, min_plateau=min_plateau) for lg in logs]
    for sw in sweeps:
        warnings.extend(f"{sw.name}: {n}" for n in sw.notes)
        flows = plateau_flows(sw, consts, C_1=0.0, delay=delay)
        v_fine = seg.local_slope(sw.t, sw.x, 0.005)
        for f in flows:
            if not f.moving:
                continue
            w = (sw.t >= f.w_start) & (sw.t <= f.w_end)
            tt = sw.t[w]
            vv = sw.v[w]
            acc = float(np.polyfit(tt - tt[0], vv, 1)[0]) if tt.size > 3 else 0.0
            pa = sw.p_a[w]
            F = float(np.median(pa)) * A_a + m * acc  # 6.19 with v < 0: -P_a A_a - F_f = m a, F_f = -F_c
            n = pa.size
            se = 1.2533 * 1.4826 * float(np.median(np.abs(pa - np.median(pa)))) * A_a / math.sqrt(n)
            sf = stick_fraction(v_fine[w], f.velocity)
            rows.append({"log": sw.name, "voltage": f.voltage, "speed": abs(f.velocity), "F": F, "se": max(se, 1e-3), "stick": sf, "w": (f.w_start, f.w_end), "n": n})
    if not rows:
        raise BadInput(f"{logs[0].name}: no plateau of flow_valve_voltage moves the ram; no stroke to take the friction from")
    steady = [r for r in rows if r["stick"] < 0.1]
    sticky = [r for r in rows if r["stick"] >= 0.1]
    if len(steady) < 2:
        raise BadInput(f"{logs[0].name}: fewer than two strokes at steady velocity; F_c needs them")
    F = np.array([r["F"] for r in steady])
    se = np.array([r["se"] for r in steady])
    speed = np.array([r["speed"] for r in steady])
    # robust mean over the strokes (median, then the scatter as the error), per log: each
    # log carries its own transducer zero, so its strokes share that error
    Fc, Fc_se = robust_level(F, se)
    names = list(dict.fromkeys(r["log"] for r in steady))
    if len(names) > 1:
        per = {nm: robust_level(F[[r["log"] == nm for r in steady]], se[[r["log"] == nm for r in steady]]) for nm in names}
        lv = np.array([v for v, _ in per.values()])
        lse = np.array([e for _, e in per.values()])
        w = 1.0 / lse**2
        mean = float(np.sum(w * lv) / np.sum(w))
        chi2 = float(np.sum(((lv - mean) / lse) ** 2))
        from scipy.stats import chi2 as chi2_dist

        if chi2 > chi2_dist.ppf(0.99, lv.size - 1):
            # the logs' zeros disagree beyond their noise (a zero error not read right, a
            # clipped rest): no log is preferred, the level is the logs' mean and its error
            # their spread, and the logs are named
            Fc = float(np.mean(lv))
            Fc_se = max(float(np.std(lv, ddof=1)) / math.sqrt(lv.size), float(np.sqrt(np.mean(lse**2))))
            warnings.append("the logs' Coulomb forces disagree beyond their noise (a transducer zero of one of them is off): "
                            + ", ".join(f"{nm} {v:.5g} +/- {e:.2g} N" for nm, (v, e) in per.items())
                            + "; F_c is their mean, its error their spread")
        else:
            Fc, Fc_se = mean, float(1.0 / math.sqrt(np.sum(w)))
    if F.size < 3:
        warnings.append(f"only {F.size} steady strokes: too few segments for F_c")
    # viscous friction is neglected by 6.18; say so when the strokes show it
    if F.size >= 3 and np.ptp(speed) > 0:
        slope, icpt = np.polyfit(speed, F, 1)
        pred = np.polyval([slope, icpt], speed)
        s_res = float(np.sqrt(np.sum((F - pred) ** 2) / max(F.size - 2, 1)))
        s_slope = s_res / math.sqrt(float(np.sum((speed - speed.mean()) ** 2)))
        if abs(slope) > 3 * s_slope and abs(slope) * speed.max() > 0.05 * abs(Fc):
            warnings.append(f"the friction force changes with speed ({slope:.3g} N s/m): viscous friction, neglected by 6.18, is visible")
    # breakaway velocity: the speed at which the sliding ram sticks (6.18)
    Dv_est = breakaway_velocity(sweeps, rows, warnings)
    resid = F - Fc
    rmse = float(np.sqrt(np.mean(resid**2)))
    ss = float(np.sum((F - F.mean()) ** 2))
    metrics = {
        "rmse": rmse,
        "nrmse": rmse / abs(Fc) if Fc else float("nan"),
        "r2": 1.0 - float(np.sum(resid**2)) / ss if ss > 0 else 0.0,
        "n_samples": int(sum(r["n"] for r in steady)),
        "n_strokes": len(steady),
        "n_stick_slip": len(sticky),
    }
    for sw in sweeps:
        if sw.offsets.get("cylinder_pressure"):
            metrics["offset_cylinder_pressure" + ("" if len(sweeps) == 1 else f" ({sw.name})")] = sw.offsets["cylinder_pressure"]
    segs = tuple(Segment(r["log"], r["w"][0], r["w"][1], f"stroke {r['voltage']:.3g} V{' (stick-slip)' if r in sticky else ''}") for r in rows)
    # F_c is one constant, the median over the strokes: the strokes' mean far from it (a
    # quarter of their scatter, and significant) says they fall into groups, not about one level
    checks = [finite({"coulomb_force": Fc}, what="Coulomb force"), unbiased(resid, what="Coulomb force per stroke about the median")]
    return judge(FitResult(
        subsystem="friction",
        section=("friction",),
        params={"coulomb_force": Estimate(Fc, "N", Fc_se), **({"breakaway_velocity": Dv_est} if Dv_est is not None else {})},
        method="F_c = P_a A_a + m dv/dt over the steady part of each stroke (6.17-6.19), median over strokes; "
        "D_v = median speed at which the ram sticks in stick-slip plateaus (6.18)",
        metrics=metrics,
        warnings=tuple(dict.fromkeys(warnings)),
        segments=segs,
        uses=("constants.actuator_area", "constants.moving_mass", "constants.supply_pressure", "constants.line_volume",
              "constants.actuator_volume_at_zero", "oil.bulk_modulus", "flow_valve.delay (optional)", *CHANNELS),
        ok=True,
        plot_data={"valve": True, "rows": rows, "Fc": Fc, "Fc_se": Fc_se, "sweeps": sweeps},
    ), checks)


class ValveFrictionFitter:
    """Coulomb friction and breakaway velocity of the valve machine (6.18), as a fitter class."""

    subsystem = "friction"
    experiments = ("flow_valve_sweep",)

    def __init__(self, *, min_plateau: float = 0.3, rest_level: float = 0.5) -> None:
        self.min_plateau = min_plateau
        self.rest_level = rest_level

    def fit(self, logs: Sequence[Any], profile: dict) -> FitResult:
        return fit_valve_friction(logs, profile, min_plateau=self.min_plateau, rest_level=self.rest_level)

    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        return plot_valve_friction(result, outdir)


def plot_valve_friction(result: FitResult, outdir: Path) -> list[Path]:
    """The standard figure of the valve friction fit (PNG paths)."""
    from imm_ident import plotting

    return plotting.friction_valve_figures(result, Path(outdir))
