"""The valve machine's simulation on the compiled kernel (`imm_ident.sim._valve_kernel`).

`pack_parameters` fills the kernel's parameter vector from its table
(`_valve_kernel.PARAMETERS`); `run` integrates one stretch with fixed steps and returns
a `ValveRun`; `simulate` replays two logged valve voltages, with the ram put back at the
pull-backs between strokes; `build_response` makes the `Response` (signals `SIGNALS`,
pressures absolute).
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Sequence

import numpy as np

from imm_ident.errors import BadInput, SimulationError
from imm_ident.sim.response import Response
from imm_ident.sim.valve.machine import ValveMachine

EVENT_NAMES = {1: "breakaway", 2: "stick", 3: "mold_contact", 4: "end_stop"}

# signal names of a Response, in kernel output order (_valve_kernel.O_*)
SIGNALS = (
    "screw_position",  # x [m]
    "screw_velocity",  # v [m/s]
    "line_pressure",  # P_line [Pa abs]
    "cylinder_pressure",  # P_a [Pa abs]
    "relief_pressure",  # line limit of 6.7: relief transient, capped [Pa abs]
    "flow_valve_voltage",  # command at the amplifier (before the line delay) [V]
    "relief_valve_voltage",  # [V]
    "valve_flow",  # Q_pump of 6.2 [m^3/s]
    "orifice_flow",  # Q_2 of 6.13 [m^3/s]
    "friction_force",  # F_f of 6.18 [N]
    "ram_at_rest",  # 1 while stuck or held by the mold
    "ram_fixed",  # 0 free, 1 against the mold, 2 at the front stop
)


def pack_parameters(m: ValveMachine, h: float, x_contact: float) -> np.ndarray:
    """The kernel's parameter vector for steps of h [s] and the mold at x_contact [m]."""
    from imm_ident.sim import _valve_kernel as k

    p0 = m.ambient_pressure
    phi = second_order_phi(m.relief_natural_frequency, m.relief_damping_ratio, h)
    values = {f.name: getattr(m, f.name) for f in fields(m)}
    values.update(
        supply_pressure_abs=m.supply_pressure + p0,
        relief_pressure_max_abs=m.relief_pressure_max + p0,
        x_contact=x_contact,
        x_rear=m.stroke * 0.99,  # beyond it the ram has left the cylinder
        phi00=phi[0, 0], phi01=phi[0, 1], phi10=phi[1, 0], phi11=phi[1, 1],
    )
    return k.PARAMETERS.pack(values)


def curve_knots(m: ValveMachine):
    """The kernel's arrays of the flow-coefficient and relief-calibration curves."""
    from imm_ident.models.curves import curve_knots as knots
    from imm_ident.sim._valve_kernel import curve_arrays

    fc, rc = m.flow_coefficient, m.relief_calibration
    return (curve_arrays(knots((fc["x"], fc["y"], fc["interpolation"]))),
            curve_arrays(knots((rc["x"], rc["y"], rc["interpolation"]))))


@dataclass(frozen=True)
class ValveRun:
    """One stretch of the kernel: output times t [s], out (len(t), N_OUT) columns
    `_valve_kernel.O_*` (the order of `SIGNALS`), the events (name, time [s]) in order,
    and the state (x, v, P_line, P_a, P_relief, relief rate) where it stopped."""

    t: np.ndarray
    out: np.ndarray
    events: list[tuple[str, float]]
    state: np.ndarray


def run(
    m: ValveMachine,
    t_start: float,
    duration: float,
    *,
    in_t: np.ndarray,
    in_vf: np.ndarray,
    in_vr: np.ndarray,
    y0: np.ndarray,
    stuck: bool,
    fixed: int,
    x_contact: float,
    dt: float,
    decim: int,
    ctl: np.ndarray | None = None,
    prof: tuple[np.ndarray, np.ndarray] | None = None,
    ff: tuple[np.ndarray, np.ndarray] | None = None,
    pack: tuple[np.ndarray, np.ndarray] | None = None,
) -> ValveRun:
    """Integrate `m` from t_start for `duration` [s] in steps of dt, output every decim steps."""
    from imm_ident.sim import _valve_kernel as k

    n_steps = int(round(duration / dt))
    n_steps -= n_steps % decim
    kv, rcal = curve_knots(m)
    z1 = np.zeros(1)
    closed = ctl is not None
    ctl = np.zeros(k.N_CTL) if ctl is None else ctl
    px, pv = prof if prof is not None else (z1, z1)
    fk, fv = ff if ff is not None else (z1, z1)
    pt, pr_ = pack if pack is not None else (z1, z1)
    sf = np.zeros(np.size(in_t)) if closed else k.series_slopes(in_t, in_vf)
    sr = np.zeros(np.size(in_t)) if closed else k.series_slopes(in_t, in_vr)
    status, i_stop, n_ev, state, out, ev_t, ev_c = k.run(
        t_start, dt, n_steps, decim, pack_parameters(m, dt, x_contact), kv, rcal, in_t, in_vf, in_vr, sf, sr, ctl,
        (px, pv), (fk, fv), (pt, pr_), k.series_slopes(pt, pr_), y0, stuck, fixed,
    )
    if status != 0:
        p0 = m.ambient_pressure
        why = "a non-finite state" if status == 1 else "the ram past the rear of the actuator"
        raise SimulationError(
            f"valve simulation stopped at t = {t_start + i_stop * dt:.6f} s with {why}: "
            f"x = {state[0]:.6g} m, v = {state[1]:.6g} m/s, P_line = {state[2] - p0:.6g} Pa, "
            f"P_a = {state[3] - p0:.6g} Pa (gauge)"
        )
    t = t_start + np.arange(out.shape[0]) * dt * decim
    events = [(EVENT_NAMES[int(c)], float(tt)) for tt, c in zip(ev_t[: min(n_ev, ev_t.size)], ev_c)]
    return ValveRun(t, out, events, state)


def simulate(
    m: ValveMachine,
    t: np.ndarray,
    flow_valve_voltage: np.ndarray,
    relief_valve_voltage: np.ndarray,
    *,
    x0: float,
    contact_position: float | None = None,
    fixed: bool = False,
    resets: Sequence[float] = (),
    line_pressure0: float | None = None,
    cylinder_pressure0: float | None = None,
    dt: float = 1e-4,
    sample_rate: float = 1000.0,
    t_end: float | None = None,
) -> Response:
    """Replay the two valve voltages (logged inputs) and return the machine's response.

    Parameters
    ----------
    m : the machine
    t : sample times of the voltages [s], increasing; the run covers t[0]..t_end
    flow_valve_voltage : flow-valve command [V], 0-10 (measured values up to 0.1 V
        outside are clipped), linearly interpolated
    relief_valve_voltage : relief-valve command [V], 0-10, likewise
    x0 : ram position at the start (and after each reset) [m], 0 < x0 < stroke
    contact_position : position of the solid mold [m]: reaching it fixes the ram and
        reduces the orifice (packing, 6.1.4); None: open air down to the front stop
    fixed : the ram is against the mold from the start (relief-valve steps)
    resets : times [s] at which the ram is put back to x0 at rest with both chambers
        at ambient (the pull-back between strokes, not modelled)
    line_pressure0, cylinder_pressure0 : initial pressures, gauge [Pa]; default 0
    dt : integration step [s]
    sample_rate : output rate [Hz]; dt must divide its period
    t_end : end of the run [s]; default t[-1]

    Returns
    -------
    Response with the signals of `SIGNALS` (pressures absolute), events and phases.
    """
    t = np.asarray(t, dtype=float)
    vf = np.asarray(flow_valve_voltage, dtype=float)
    vr = np.asarray(relief_valve_voltage, dtype=float)
    vf, vr = check_inputs(t, vf, vr)
    t_end = float(t[-1] if t_end is None else t_end)
    x_contact = check_position(m, x0, contact_position, fixed)
    decim = decimation(dt, sample_rate)
    for p in (line_pressure0, cylinder_pressure0):
        if p is not None and not (np.isfinite(p) and p > -m.ambient_pressure):
            raise BadInput(f"initial pressures must be finite and above vacuum, got {p} Pa gauge")
    bounds = [float(t[0])] + sorted(float(r) for r in resets if t[0] < r < t_end) + [t_end]
    ts, outs, events = [], [], []
    for k, (a, b) in enumerate(zip(bounds[:-1], bounds[1:])):
        y0 = initial_state(m, x0, line_pressure0 if k == 0 else 0.0, cylinder_pressure0 if k == 0 else 0.0, vr, t, a)
        r = run(m, a, b - a, in_t=t, in_vf=vf, in_vr=vr, y0=y0, stuck=True,
                fixed=1 if fixed else 0, x_contact=x_contact, dt=dt, decim=decim)
        last = k == len(bounds) - 2
        ts.append(r.t if last else r.t[:-1])
        outs.append(r.out if last else r.out[:-1])
        events += r.events
    return build_response(m, np.concatenate(ts), np.concatenate(outs), events, phases=(), meta={"resets": bounds[1:-1]})


def initial_state(m: ValveMachine, x0, pl0, pa0, vr, t, t_at) -> np.ndarray:
    """The state at t_at: ram at x0 at rest, pressures pl0, pa0 gauge (0 for None), the
    relief at its setting for the voltage vr(t) then (through its delay)."""
    p0 = m.ambient_pressure
    pr0 = float(m.relief_setting(np.interp(t_at - m.relief_delay, t, vr))) + p0
    pl = p0 + (pl0 or 0.0)
    return np.array([x0, 0.0, min(pl, pr0), p0 + (pa0 or 0.0), pr0, 0.0])

def check_position(m: ValveMachine, x0, contact_position, fixed) -> float:
    """The mold's position [m] for the kernel (0: none), after checking x0 lies in the stroke."""
    if not np.isfinite(x0) or x0 <= 0.0 or x0 >= 0.99 * m.stroke:
        raise BadInput(f"start position x0 = {x0} m is outside the stroke (0, {0.99 * m.stroke:.4g}) m")
    if contact_position is None:
        return 0.0
    if not 0.0 <= contact_position <= x0:
        raise BadInput(f"mold contact position {contact_position} m must lie between 0 and the start {x0} m")
    return float(contact_position) if not fixed else float(x0)

def build_response(m: ValveMachine, t, out, events, *, phases, meta) -> Response:
    """The `Response` of a run: the kernel's columns as `SIGNALS`, the first time of each event."""
    signals = {name: np.ascontiguousarray(out[:, i]) for i, name in enumerate(SIGNALS)}
    first: dict[str, float] = {}
    for name, tt in events:
        first.setdefault(name, tt)
    meta = dict(meta)
    meta.update(machine=m.machine_id, drive="valve", ambient_pressure=m.ambient_pressure,
                event_list=events)
    return Response(t=t, signals=signals, events=first, phases=tuple(phases), meta=meta)


def second_order_phi(wn: float, z: float, h: float) -> np.ndarray:
    """exp(A h) of e'' + 2 z wn e' + wn^2 e = 0, A = [[0, 1], [-wn^2, -2 z wn]] (6.1.4.1).

    With the eigenvalues s1, s2 of A: exp(A h) = (s1 e^{s2 h} - s2 e^{s1 h}) / (s1 - s2) I
    + (e^{s1 h} - e^{s2 h}) / (s1 - s2) A (Sylvester), in complex arithmetic, which also
    covers the under-damped case; the critically damped case is its limit.
    """
    A = np.array([[0.0, 1.0], [-wn * wn, -2.0 * z * wn]])
    if abs(z - 1.0) < 1e-9:
        e = np.exp(-wn * h)
        return e * (np.eye(2) + h * (A + wn * np.eye(2)))
    r = np.sqrt(complex(z * z - 1.0))
    s1, s2 = wn * (-z + r), wn * (-z - r)
    e1, e2 = np.exp(s1 * h), np.exp(s2 * h)
    c0 = (s1 * e2 - s2 * e1) / (s1 - s2)
    c1 = (e1 - e2) / (s1 - s2)
    return np.real(c0 * np.eye(2) + c1 * A)


def decimation(dt: float, sample_rate: float) -> int:
    if not dt > 0 or not sample_rate > 0:
        raise BadInput(f"dt and sample_rate must be positive (got {dt}, {sample_rate})")
    decim = int(round(1.0 / (sample_rate * dt)))
    if decim < 1 or abs(decim * dt * sample_rate - 1.0) > 1e-9:
        raise BadInput(f"the output period 1/{sample_rate} s must be a whole number of steps dt = {dt} s")
    return decim


#: measured commands may stray this far outside 0-10 V (ADC noise); they are clipped [V]
VOLTAGE_SLACK = 0.1


def check_inputs(t, vf, vr) -> tuple[np.ndarray, np.ndarray]:
    """Shapes, increasing time, voltages in 0-10 V (within `VOLTAGE_SLACK`, then clipped)."""
    if t.ndim != 1 or t.size < 1 or vf.shape != t.shape or vr.shape != t.shape:
        raise BadInput("the valve voltages need one sample per time stamp")
    if not np.all(np.isfinite(t)) or (t.size > 1 and np.any(np.diff(t) <= 0)):
        raise BadInput("the time stamps of the valve voltages must be finite and strictly increasing")
    out = []
    for name, v in (("flow_valve_voltage", vf), ("relief_valve_voltage", vr)):
        bad = ~np.isfinite(v) | (v < -VOLTAGE_SLACK) | (v > 10.0 + VOLTAGE_SLACK)
        if np.any(bad):
            i = int(np.argmax(bad))
            raise BadInput(f"{name} = {v[i]} V at t = {t[i]} s is outside 0-10 V")
        out.append(np.ascontiguousarray(np.clip(v, 0.0, 10.0)))
    return out[0], out[1]
