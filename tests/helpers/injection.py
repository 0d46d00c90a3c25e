"""Synthetic injections for the process-fitter tests (checked in test_injection.py).

`injection_log` integrates (21) of the paper with (23)-(25) for a prescribed screw
velocity in filling and a prescribed melt pressure in packing (the machine controller
of a real press does the same: velocity control, switch-over, pressure control), then
derives the cylinder pressure from the force balance (1) with friction (2) and the
inertia term of (5), and passes everything through the sensor layer. It is independent
of the project's simulator on purpose: a fitter is tested against the paper's
equations, not against another piece of the same code base.
"""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import yaml
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from imm_ident.logs.model import Channel, Log
from imm_ident.models.antechamber import melt_pressure_derivative, polymer_bulk_modulus
from imm_ident.models.curves import curve_knots, evaluate_knots
from imm_ident.models.friction import cylinder_friction
from imm_ident.models.mold import mold_flow, r_no_packing
from imm_ident.sim.sensors import Sensor, SensorLayer, measure

ROOT = Path(__file__).resolve().parents[2]
TRUTH_PATH = ROOT / "examples" / "demo-servo-01.yaml"


def truth_profile() -> dict:
    return yaml.safe_load(TRUTH_PATH.read_text())


def _v(prof, *path):
    node = prof
    for k in path:
        node = node[k]
    return float(node["value"]) if isinstance(node, dict) else float(node)


def injection_log(
    prof: dict,
    mold: str = "A",
    v_inj: float = 0.10,
    *,
    x_start_extra: float = 0.005,
    x_switch: float | None = None,
    p_hold: float | None = None,
    t_pack: float = 0.5,
    fine_rate: float = 10000.0,
    rate: float = 1000.0,
    noise: float = 1.0,
    melt_sensor: bool = True,
    velocity: bool = True,
    seed: int = 1,
    t_ramp: float = 0.02,
) -> Log:
    """One injection into `mold` at screw speed `v_inj` [m/s], as a measured log."""
    c = prof["constants"]
    A_ac = np.pi * _v(c, "screw_diameter") ** 2 / 4
    A_no, x_s0, p0 = _v(c, "nozzle_area"), _v(c, "screw_dead_length"), _v(c, "ambient_pressure")
    A_ci, m_s = _v(c, "cylinder_area"), _v(c, "moving_mass")
    pol = prof["polymers"]["PP"]
    n = _v(pol, "flow_index")
    b = [_v(pol["bulk_modulus"], k) for k in ("beta0", "beta1", "beta2")]
    r_s = _v(pol, "screw_stiffness")
    m = prof["molds"][mold]
    x_f0, x_fe = _v(m, "fill_start"), _v(m, "fill_end")
    r_fz, t1, t2 = _v(m, "r_fz"), _v(m, "t_fz1"), _v(m, "t_fz2")
    curve = m["r_no_x"]
    knots = curve_knots(curve)
    r_x = lambda x: evaluate_knots(knots, x)  # noqa: E731
    r_fe = float(r_x(x_fe))
    if x_switch is None:
        x_switch = x_fe + 0.0004
    x0 = x_f0 + x_start_extra
    t0 = 0.05

    def s_int(t):  # integral of the smoothstep velocity ramp
        tau = np.clip((t - t0) / t_ramp, 0.0, 1.0)
        full = np.maximum(t - t0 - t_ramp, 0.0)
        return t_ramp * (tau**3 - tau**4 / 2) + full

    def vel(t):
        tau = np.clip((t - t0) / t_ramp, 0.0, 1.0)
        return -v_inj * (3 * tau**2 - 2 * tau**3)

    def pos(t):
        return x0 - v_inj * s_int(t)

    t_c = brentq(lambda t: pos(t) - x_f0, t0, 10.0)
    t_sw = brentq(lambda t: pos(t) - x_switch, t_c, 20.0)

    def dp_fill(t, y):
        p = y[0]
        x = pos(t)
        q = mold_flow(max(p, p0), p0, r_x(x), n, A_no)
        beta = polymer_bulk_modulus(p, *b)
        return [float(melt_pressure_derivative(p, x, vel(t), q, beta, x_s0, r_s, A_ac))]

    t_fill = np.arange(np.ceil(t_c * fine_rate), np.floor(t_sw * fine_rate) + 1) / fine_rate
    t_fill = t_fill[(t_fill >= t_c) & (t_fill <= t_sw)]
    sol = solve_ivp(dp_fill, (t_c, t_sw), [p0], method="LSODA", t_eval=t_fill, rtol=1e-8, atol=1.0, max_step=2e-4)
    p_sw = float(sol.y[0, -1])
    if p_hold is None:
        p_hold = 1.1 * (p_sw - p0) + p0
    tau_p = 0.02

    def p_set(t):
        return p_hold + (p_sw - p_hold) * np.exp(-(t - t_sw) / tau_p)

    def dp_set(t):
        return -(p_sw - p_hold) / tau_p * np.exp(-(t - t_sw) / tau_p)

    t_fe_box = [np.inf]

    def dx_pack(t, y, after):
        x = y[0]
        p = p_set(t)
        r = r_no_packing(t, t_fe_box[0], r_fe, r_fz, t1, t2) if after else r_x(x)
        q = mold_flow(p, p0, r, n, A_no)
        beta = polymer_bulk_modulus(p, *b)
        # (21) solved for v_s with dp/dt prescribed
        return [-(q / A_ac + dp_set(t) * (x_s0 + x + r_s * (p + beta)) / beta)]

    t_end = t_sw + t_pack
    t_all = [np.arange(0, np.floor(t_c * fine_rate) + 1) / fine_rate, t_fill]
    x_all = [pos(t_all[0]), pos(t_fill)]
    p_all = [np.full(t_all[0].size, p0), sol.y[0]]
    v_all = [vel(t_all[0]), vel(t_fill)]
    start = t_sw
    x_now = float(pos(t_sw))
    after = False
    while start < t_end - 1e-9:
        ev = lambda t, y, after: y[0] - x_fe  # noqa: E731
        ev.terminal = True
        ev.direction = -1
        grid = np.arange(np.floor(start * fine_rate) + 1, np.floor(t_end * fine_rate) + 1) / fine_rate
        grid = grid[(grid > start) & (grid <= t_end)]
        s = solve_ivp(dx_pack, (start, t_end), [x_now], args=(after,), t_eval=grid, events=None if after else ev, rtol=1e-9, atol=1e-10, max_step=1e-3)
        tt = s.t
        t_all.append(tt)
        x_all.append(s.y[0])
        p_all.append(p_set(tt))
        v_all.append(np.asarray(dx_pack(tt, [s.y[0]], after)[0], dtype=float))
        if after or s.status != 1:
            break
        start = float(s.t_events[0][0])
        x_now = x_fe
        t_fe_box[0] = start
        after = True
    if not np.isfinite(t_fe_box[0]):  # fill end reached in filling is not used by these tests
        raise AssertionError("the synthetic injection did not reach the fill end")
    t = np.concatenate(t_all)
    order = np.argsort(t)
    t, idx = np.unique(t[order], return_index=True)
    x = np.concatenate(x_all)[order][idx]
    p = np.concatenate(p_all)[order][idx]
    v = np.concatenate(v_all)[order][idx]
    a = np.gradient(v, t)
    fr = prof["friction"]
    F_fr = cylinder_friction(v, *(_v(fr, k) for k in ("d_v", "d_q", "d_c", "v_t0")))
    p_ci_g = ((p - p0) * A_ac - F_fr - m_s * a) / (2 * A_ci)  # eq. (1) with (5) solved for p_ci
    chans = {
        "screw_position": x,
        "screw_velocity": v,
        "melt_pressure": p - p0,
        "cylinder_pressure": p_ci_g,
    }
    log = Log(
        path=None,
        format="memory",
        metadata={"experiment": "injection", "machine": "demo-servo-01", "mold": mold, "polymer": "PP"},
        channels={k: Channel(k, t, val) for k, val in chans.items()},
    )
    drop = tuple(k for k, keep in (("melt_pressure", melt_sensor), ("screw_velocity", velocity)) if not keep)
    layer = SensorLayer(
        sensors={
            "screw_position": Sensor(noise=0.5e-6 * noise, resolution=1e-6),
            "screw_velocity": Sensor(noise=5e-4 * noise),
            "melt_pressure": Sensor(noise=5e4 * noise, span=(0.0, 2.5e8), bits=16),
            "cylinder_pressure": Sensor(noise=1e4 * noise, span=(0.0, 2.5e7), bits=16),
        },
        rate=rate,
        jitter=0.02 / rate,
        drop=drop,
    )
    out = measure(log, layer, seed=seed)
    out.metadata["t_fe"] = repr(t_fe_box[0])
    return out


def with_profile_gaps(prof: dict, *drop: str) -> dict:
    """A copy of the profile without the given dotted keys."""
    out = copy.deepcopy(prof)
    for key in drop:
        node = out
        *head, last = key.split(".")
        for k in head:
            node = node[k]
        node.pop(last)
    return out
