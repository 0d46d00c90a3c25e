"""The valve machine's experiments of logs.md, made on the simulator.

`run_experiment(profile, experiment, options=...)`: `flow_valve_sweep` (plateaus of the
flow-valve voltage into open air), `relief_valve_steps` (relief-valve voltage steps with
the ram against the mold) and `injection` (an injection + packing cycle under the machine
controller documented in docs/models-valve.md).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any, Mapping

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.sim.response import Response
from imm_ident.sim.valve.integration import build_response, check_position, decimation, initial_state, run
from imm_ident.sim.valve.machine import ValveMachine

VALVE_EXPERIMENTS = ("flow_valve_sweep", "relief_valve_steps", "injection")

DEFAULTS: dict[str, dict[str, Any]] = {
    "flow_valve_sweep": {
        # below the dead zone (1.71 V), through the curve, above saturation (9.1 V)
        "voltages": [0.5, 1.0, 1.5, 1.8, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0, 8.6, 9.1, 9.5, 10.0],
        "x_start": 0.14,  # [m] ram at the rear
        "x_end": 0.015,  # [m] the plateau ends before the ram gets here
        "rest_time": 0.3,  # [s] flow valve at 0 V before each plateau
        "plateau_time": 1.5,  # [s] longest plateau
        "min_plateau_time": 0.6,  # [s] shortest plateau (steady after ~0.2 s)
        "stop_time": 0.3,  # [s] flow valve at 0 V after each plateau, then the pull-back
        "relief_voltage": 10.0,  # [V] relief at its top setting: it never limits
    },
    "relief_valve_steps": {
        "flow_voltage": 5.0,  # [V] the thesis ran 2 V and 5 V
        # 0.844 .. 9.91 V in steps of about 100 psi (6.1.4.1)
        "voltages": [round(float(v), 3) for v in np.linspace(0.844, 9.91, 25)],
        "step_time": 1.0,  # [s]
        "x_start": 0.03,  # [m] ram against the solid mold
    },
    "injection": {
        "x_start": 0.14,  # [m]
        "contact_position": 0.03,  # [m] the mold is full (solid) here: switch-over to packing
        # velocity profile over stroke (position [m] -> velocity [m/s], negative = injecting)
        "velocity_profile": {"x": [0.03, 0.06, 0.09, 0.14], "y": [-0.03, -0.05, -0.07, -0.07]},
        # packing pressure over time since switch-over [s] -> gauge [Pa]
        "packing_profile": {"t": [0.0, 1.0, 1.05, 2.0, 2.05, 4.0], "p": [8.0e6, 8.0e6, 6.0e6, 6.0e6, 4.0e6, 4.0e6]},
        "packing_flow_voltage": 5.0,  # [V]
        "start_time": 0.1,  # [s] valves idle before
        "duration": 5.0,  # [s]
        "control_period": 1e-3,  # [s] controller sample time
        "kp": 40.0,  # [V/(m/s)] velocity PI on the flow-valve voltage
        "ki": 200.0,  # [V/m]
        "relief_voltage": 10.0,  # [V] during the velocity phase
    },
}


def run_experiment(profile: Mapping[str, Any], experiment: str, *, options: Mapping[str, Any] | None = None) -> Response:
    """Simulate one experiment of logs.md on the valve machine of `profile`.

    Parameters
    ----------
    profile : profile dict (profile.md) with machine.drive = valve
    experiment : 'flow_valve_sweep', 'relief_valve_steps' or 'injection' (an injection +
        packing cycle under the machine controller of docs/models-valve.md)
    options : overrides of `DEFAULTS[experiment]`, plus `dt` [s] (1e-4), `sample_rate`
        [Hz] (1000) and `duration` [s] (the whole run; spread over the plateaus or steps)

    Returns
    -------
    Response (pressures absolute); `meta` holds the experiment, the options used, and
    per plateau / step its voltage and times.
    """
    if experiment not in VALVE_EXPERIMENTS:
        raise BadInput(f"experiment '{experiment}' is not one the valve machine runs ({', '.join(VALVE_EXPERIMENTS)})")
    machine = ValveMachine.from_profile(profile)
    opts = dict(DEFAULTS[experiment])
    unknown = set(options or {}) - set(opts) - {"dt", "sample_rate", "duration"}
    if unknown:
        raise BadInput(f"unknown option(s) for {experiment}: {', '.join(sorted(unknown))}")
    opts.update(options or {})
    dt = float(opts.pop("dt", 1e-4))
    rate = float(opts.pop("sample_rate", 1000.0))
    duration = opts.pop("duration", None)
    if duration is not None and not float(duration) > 0:
        raise BadInput(f"duration must be positive, got {duration} s")
    run = {"flow_valve_sweep": _flow_valve_sweep, "relief_valve_steps": _relief_valve_steps, "injection": _injection}[experiment]
    resp = run(machine, opts, dt=dt, rate=rate, duration=None if duration is None else float(duration))
    meta = dict(resp.meta)
    meta.update(experiment=experiment, options={**opts, "dt": dt, "sample_rate": rate})
    return replace(resp, meta=meta)


def _voltages(opts, key) -> np.ndarray:
    v = np.asarray(opts[key], dtype=float).ravel()
    if v.size == 0 or np.any(~np.isfinite(v)) or np.any(v < 0) or np.any(v > 10):
        raise BadInput(f"{key}: voltages must lie in 0-10 V, got {[float(x) for x in v]}")
    return v


def _positive(opts, *keys) -> None:
    for key in keys:
        val = float(opts[key])
        if not np.isfinite(val) or val <= 0:
            raise BadInput(f"{key} must be positive, got {opts[key]}")


def _flow_valve_sweep(m: ValveMachine, opts, *, dt, rate, duration) -> Response:
    volts = _voltages(opts, "voltages")
    _positive(opts, "x_start", "rest_time", "plateau_time", "min_plateau_time", "stop_time")
    vr = float(_voltages(opts, "relief_voltage")[0])
    x0, x1 = float(opts["x_start"]), float(opts["x_end"])
    if not 0.0 <= x1 < x0:
        raise BadInput(f"x_end = {x1} m must lie between 0 and x_start = {x0} m (a negative stroke otherwise)")
    check_position(m, x0, None, False)
    rest, stop = float(opts["rest_time"]), float(opts["stop_time"])
    t_long, t_short = float(opts["plateau_time"]), float(opts["min_plateau_time"])
    if duration is not None:
        scale = duration / sum(rest + t_long + stop for _ in volts)
        rest, stop, t_long, t_short = rest * scale, stop * scale, t_long * scale, min(t_short, t_long * scale)
    period = 1.0 / rate
    snap = lambda s: max(period, round(s / period) * period)  # noqa: E731
    # each plateau as long as the stroke allows at the algebraic steady speed (with margin)
    t_pl = []
    for V in volts:
        v_ss = abs(m.steady_state(V)["v"])
        travel = 0.8 * (x0 - x1)
        t_pl.append(snap(min(t_long, max(t_short, travel / v_ss - 0.1)) if v_ss > 0 else t_long))
    t_knots, v_knots, resets, phases, plateaus = [], [], [], [], []
    t = 0.0
    eps = 1e-6
    for V, tp in zip(volts, t_pl):
        ts, te = t + snap(rest), t + snap(rest) + tp
        t_knots += [t, ts - eps, ts, te - eps, te]
        v_knots += [0.0, 0.0, V, V, 0.0]
        phases += [("rest", t, ts), (f"plateau {V:.2f} V", ts, te), ("stop", te, te + snap(stop))]
        plateaus.append({"voltage": float(V), "t_start": ts, "t_end": te})
        t = te + snap(stop)
        resets.append(t)
    t_knots.append(t)
    v_knots.append(0.0)
    t_in = np.array(t_knots)
    vf_in = np.array(v_knots)
    resp = m.simulate(t_in, vf_in, np.full_like(t_in, vr), x0=x0, resets=resets[:-1], dt=dt, sample_rate=rate)
    meta = dict(resp.meta)
    meta["plateaus"] = plateaus
    return replace(resp, phases=tuple(phases), meta=meta)


def _relief_valve_steps(m: ValveMachine, opts, *, dt, rate, duration) -> Response:
    volts = _voltages(opts, "voltages")
    vf = float(_voltages(opts, "flow_voltage")[0])
    _positive(opts, "step_time", "x_start")
    step = float(opts["step_time"]) if duration is None else duration / (volts.size + 1)
    period = 1.0 / rate
    step = max(period, round(step / period) * period)
    eps = 1e-6
    # a first step at the first voltage to fill the line, then one per voltage
    starts = step * np.arange(1, volts.size + 1)
    t_knots = [0.0]
    vr_knots = [volts[0]]
    for ts, V in zip(starts, volts):
        t_knots += [ts - eps, ts]
        vr_knots += [vr_knots[-1], V]
    t_end = float(starts[-1] + step)
    t_knots.append(t_end)
    vr_knots.append(volts[-1])
    t_in = np.array(t_knots)
    resp = m.simulate(t_in, np.full_like(t_in, vf), np.array(vr_knots), x0=float(opts["x_start"]), fixed=True,
                      dt=dt, sample_rate=rate, t_end=t_end)
    steps = [{"voltage": float(V), "t_start": float(ts), "t_end": float(ts + step),
              "pressure_setting": float(m.relief_setting(V))} for ts, V in zip(starts, volts)]
    phases = [("fill", 0.0, float(starts[0]))] + [(f"step {s['voltage']:.3f} V", s["t_start"], s["t_end"]) for s in steps]
    meta = dict(resp.meta)
    meta["steps"] = steps
    return replace(resp, phases=tuple(phases), meta=meta)


def _injection(m: ValveMachine, opts, *, dt, rate, duration) -> Response:
    """Injection + packing under the machine controller (docs/models-valve.md)."""
    from imm_ident.models.flow_valve import flow_coefficient
    from imm_ident.models.relief_valve import relief_voltage
    from imm_ident.sim import _valve_kernel as k

    x0, xc = float(opts["x_start"]), float(opts["contact_position"])
    if not 0.0 <= xc < x0:
        raise BadInput(f"contact_position = {xc} m must lie between 0 and x_start = {x0} m (a negative stroke otherwise)")
    check_position(m, x0, xc, False)
    _positive(opts, "control_period")
    T = float(opts["duration"]) if duration is None else duration
    t_start = float(opts["start_time"])
    if not 0.0 <= t_start < T:
        raise BadInput(f"start_time {t_start} s must lie in [0, duration {T} s)")
    prof = opts["velocity_profile"]
    px = np.asarray(prof["x"], dtype=float)
    pv = np.asarray(prof["y"], dtype=float)
    if px.size < 1 or px.size != pv.size or np.any(np.diff(px) <= 0) or np.any(pv >= 0):
        raise BadInput("velocity_profile: x increasing, y negative (injecting) velocities [m/s]")
    pk = opts["packing_profile"]
    pt = np.asarray(pk["t"], dtype=float)
    pp = np.asarray(pk["p"], dtype=float)
    if pt.size < 1 or pt.size != pp.size or np.any(np.diff(pt) <= 0) or np.any(pp < 0):
        raise BadInput("packing_profile: t increasing [s], p >= 0 gauge [Pa]")
    rc = m.relief_calibration
    p_top = float(m.relief_setting(10.0))
    if np.any(pp > p_top):
        raise BadInput(f"packing_profile asks {pp.max():.4g} Pa, above the relief valve's top setting {p_top:.4g} Pa")
    pack_vr = relief_voltage(pp, rc["x"], rc["y"])  # open-loop inverse calibration (6.1.4.1)
    # feed-forward: K_v -> voltage, the inverse of the flow-valve curve over the open range
    fc = m.flow_coefficient
    vg = np.linspace(m.dead_zone_voltage, m.saturation_voltage, 400)
    kg = flow_coefficient(vg, fc["x"], fc["y"], m.dead_zone_voltage, m.saturation_voltage, fc["interpolation"])
    keep = np.concatenate([[True], np.diff(kg) > 0])
    ff_k, ff_v = np.ascontiguousarray(kg[keep]), np.ascontiguousarray(vg[keep])
    cdt = float(opts["control_period"])
    n_ctl = int(np.floor(T / cdt + 1e-9)) + 1
    in_t = np.arange(n_ctl) * cdt
    in_vf = np.zeros(n_ctl)
    in_vr = np.zeros(n_ctl)
    ctl = np.zeros(k.N_CTL)
    ctl[k.C_MODE] = 1.0
    ctl[k.C_DT] = cdt
    ctl[k.C_KP] = float(opts["kp"])
    ctl[k.C_KI] = float(opts["ki"])
    ctl[k.C_VR_INJ] = float(_voltages(opts, "relief_voltage")[0])
    ctl[k.C_VF_PACK] = float(_voltages(opts, "packing_flow_voltage")[0])
    ctl[k.C_T_START] = t_start
    ctl[k.C_V_IDLE] = 0.0
    decim = decimation(dt, rate)
    y0 = initial_state(m, x0, 0.0, 0.0, np.array([ctl[k.C_VR_INJ]]), np.array([0.0]), 0.0)
    r = run(m, 0.0, T, in_t=in_t, in_vf=in_vf, in_vr=in_vr, y0=y0, stuck=True, fixed=0,
            x_contact=xc, dt=dt, decim=decim, ctl=ctl, prof=(px, pv), ff=(ff_k, ff_v),
            pack=(pt, np.ascontiguousarray(pack_vr)))
    t, events = r.t, r.events
    t_sw = next((tt for name, tt in events if name == "mold_contact"), None)
    phases = [("idle", 0.0, t_start)]
    if t_sw is None:
        phases.append(("velocity", t_start, float(t[-1])))
    else:
        phases += [("velocity", t_start, t_sw), ("packing", t_sw, float(t[-1]))]
    resp = build_response(m, t, r.out, events, phases=phases, meta={"commands": {"t": in_t, "flow_valve_voltage": in_vf,
                                                                        "relief_valve_voltage": in_vr}})
    ev = dict(resp.events)
    if t_sw is not None:
        ev["switch_over"] = t_sw
    return replace(resp, events=ev)
