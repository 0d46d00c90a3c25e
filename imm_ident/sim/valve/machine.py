"""Simulator of the valve-controlled machine (the thesis, seeds/000, Ch. 6).

`ValveMachine.from_profile(profile)` reads the constants, `flow_valve`, `relief_valve`,
`friction` and `oil` sections; `ValveMachine.simulate(...)` replays the two valve
voltages as a log gives them; `run_experiment(profile, experiment, options=...)` makes
the experiments of logs.md (`flow_valve_sweep`, `relief_valve_steps`, and `injection`,
an injection + packing cycle under the machine controller documented in
docs/models-valve.md). `response_to_log` turns a `Response` into a `Log` (canonical
channels, SI, gauge pressures).

Pressures: the models run in absolute pressure (p = p_gauge + ambient_pressure). The
pressure *settings* of the profile -- `supply_pressure`, `relief_pressure_max` and the
relief calibration -- are what a gauge on the machine reads, so gauge; they are
converted once, here.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Any, Mapping, Sequence

import numpy as np

from imm_ident.errors import BadInput, ProfileError, SimulationError
from imm_ident.sim.response import Response

VALVE_EXPERIMENTS = ("flow_valve_sweep", "relief_valve_steps", "injection")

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

# what the machine's own log holds (logs.md), with SI units
LOG_CHANNELS = {
    "screw_position": "m",
    "screw_velocity": "m/s",
    "line_pressure": "Pa",
    "cylinder_pressure": "Pa",
    "flow_valve_voltage": "V",
    "relief_valve_voltage": "V",
}

_REQUIRED = {
    "constants": ("supply_pressure", "line_volume", "actuator_area", "actuator_volume_at_zero",
                  "moving_mass", "relief_pressure_max"),
    "flow_valve": ("dead_zone_voltage", "saturation_voltage", "flow_coefficient", "delay",
                   "orifice_coefficient", "orifice_coefficient_packing", "leakage_coefficient"),
    "relief_valve": ("calibration", "natural_frequency", "damping_ratio", "delay"),
    "friction": ("coulomb_force", "breakaway_velocity"),
    "oil": ("bulk_modulus",),
}


def _value(profile: Mapping, section: str, key: str, default: float | None = None) -> float:
    entry = (profile.get(section) or {}).get(key)
    if isinstance(entry, Mapping):
        entry = entry.get("value")
    if entry is None:
        if default is not None:
            return float(default)
        raise ProfileError(f"missing {section}.{key} (needed by the valve machine's model)")
    try:
        return float(entry)
    except (TypeError, ValueError):
        raise ProfileError(f"{section}.{key} is not a number: {entry!r}") from None


def _curve(profile: Mapping, section: str, key: str) -> dict:
    entry = (profile.get(section) or {}).get(key)
    if not isinstance(entry, Mapping) or "x" not in entry or "y" not in entry:
        raise ProfileError(f"missing {section}.{key} (a curve with x and y, needed by the valve machine's model)")
    x = np.asarray(entry["x"], dtype=float)
    y = np.asarray(entry["y"], dtype=float)
    if x.size != y.size or x.size < 2 or np.any(np.diff(x) <= 0):
        raise ProfileError(f"{section}.{key}: needs as many x as y, at least two knots, x strictly increasing")
    kind = str(entry.get("interpolation", "linear"))
    if kind not in ("linear", "pchip"):
        raise ProfileError(f"{section}.{key}.interpolation: '{kind}' is not linear or pchip")
    return {"x": x, "y": y, "interpolation": kind}


@dataclass(frozen=True)
class ValveMachine:
    """The valve-controlled machine of the thesis, all SI (pressures as noted).

    Attributes mirror the profile (profile.md, valve machine); `supply_pressure` and
    `relief_pressure_max` are gauge settings as in the profile.
    """

    supply_pressure: float  # P_sup, gauge [Pa]
    line_volume: float  # V_l [m^3]
    actuator_area: float  # A_a [m^2]
    actuator_volume_at_zero: float  # V_a0 [m^3]
    moving_mass: float  # m [kg]
    relief_pressure_max: float  # gauge [Pa]
    ambient_pressure: float  # p0 [Pa]
    dead_zone_voltage: float  # [V]
    saturation_voltage: float  # [V]
    flow_coefficient: dict  # curve V [V] -> K_v [m^3 s^-1 Pa^-0.5]
    delay: float  # tau of 6.3 [s]
    orifice_coefficient: float  # C_v [m^3 s^-1 Pa^-0.5]
    orifice_coefficient_packing: float  # reduced C_v, 6.1.4.2
    leakage_coefficient: float  # C_1 [m^3 s^-1 Pa^-1]
    relief_calibration: dict  # curve V [V] -> p gauge [Pa]
    relief_natural_frequency: float  # [rad/s]
    relief_damping_ratio: float  # [1]
    relief_delay: float  # [s]
    coulomb_force: float  # F_c [N]
    breakaway_velocity: float  # D_v [m/s]
    bulk_modulus: float  # beta [Pa]
    machine_id: str = "valve"
    # numerical floor of the actuator pressure (cavitation), absolute [Pa]
    pressure_floor: float = 0.0

    @classmethod
    def from_profile(cls, profile: Mapping[str, Any]) -> "ValveMachine":
        """Build from a profile dict (profile.md); a missing key is a `ProfileError` naming it."""
        drive = (profile.get("machine") or {}).get("drive")
        if drive not in (None, "valve"):
            raise ProfileError(f"machine.drive is '{drive}', the valve simulator needs 'valve'")
        for section, keys in _REQUIRED.items():
            if not isinstance(profile.get(section), Mapping):
                raise ProfileError(f"missing section '{section}' (needed by the valve machine's model)")
            for key in keys:
                if key not in profile[section]:
                    raise ProfileError(f"missing {section}.{key} (needed by the valve machine's model)")
        v = lambda s, k, d=None: _value(profile, s, k, d)  # noqa: E731
        m = cls(
            supply_pressure=v("constants", "supply_pressure"),
            line_volume=v("constants", "line_volume"),
            actuator_area=v("constants", "actuator_area"),
            actuator_volume_at_zero=v("constants", "actuator_volume_at_zero"),
            moving_mass=v("constants", "moving_mass"),
            relief_pressure_max=v("constants", "relief_pressure_max"),
            ambient_pressure=v("constants", "ambient_pressure", 101325.0),
            dead_zone_voltage=v("flow_valve", "dead_zone_voltage"),
            saturation_voltage=v("flow_valve", "saturation_voltage"),
            flow_coefficient=_curve(profile, "flow_valve", "flow_coefficient"),
            delay=v("flow_valve", "delay"),
            orifice_coefficient=v("flow_valve", "orifice_coefficient"),
            orifice_coefficient_packing=v("flow_valve", "orifice_coefficient_packing"),
            leakage_coefficient=v("flow_valve", "leakage_coefficient"),
            relief_calibration=_curve(profile, "relief_valve", "calibration"),
            relief_natural_frequency=v("relief_valve", "natural_frequency"),
            relief_damping_ratio=v("relief_valve", "damping_ratio"),
            relief_delay=v("relief_valve", "delay"),
            coulomb_force=v("friction", "coulomb_force"),
            breakaway_velocity=v("friction", "breakaway_velocity"),
            bulk_modulus=v("oil", "bulk_modulus"),
            machine_id=str((profile.get("machine") or {}).get("id", "valve")),
        )
        m.check()
        return m

    def check(self) -> None:
        """Physical ranges; a bad value is a `ProfileError` naming it."""
        positive = {
            "constants.supply_pressure": self.supply_pressure,
            "constants.line_volume": self.line_volume,
            "constants.actuator_area": self.actuator_area,
            "constants.actuator_volume_at_zero": self.actuator_volume_at_zero,
            "constants.moving_mass": self.moving_mass,
            "constants.relief_pressure_max": self.relief_pressure_max,
            "constants.ambient_pressure": self.ambient_pressure,
            "oil.bulk_modulus": self.bulk_modulus,
            "relief_valve.natural_frequency": self.relief_natural_frequency,
            "relief_valve.damping_ratio": self.relief_damping_ratio,
            "friction.breakaway_velocity": self.breakaway_velocity,
        }
        for key, val in positive.items():
            if not np.isfinite(val) or val <= 0:
                raise ProfileError(f"{key} must be positive, got {val}")
        nonneg = {
            "flow_valve.delay": self.delay,
            "relief_valve.delay": self.relief_delay,
            "flow_valve.orifice_coefficient_packing": self.orifice_coefficient_packing,
            "flow_valve.leakage_coefficient": self.leakage_coefficient,
            "friction.coulomb_force": self.coulomb_force,
        }
        for key, val in nonneg.items():
            if not np.isfinite(val) or val < 0:
                raise ProfileError(f"{key} must be >= 0, got {val}")
        if not self.orifice_coefficient > 0:
            raise ProfileError(f"flow_valve.orifice_coefficient must be positive, got {self.orifice_coefficient}")
        if not 0.0 <= self.dead_zone_voltage < self.saturation_voltage <= 10.0:
            raise ProfileError(
                f"flow_valve: need 0 <= dead_zone_voltage < saturation_voltage <= 10 V, "
                f"got {self.dead_zone_voltage} and {self.saturation_voltage}"
            )
        if np.any(np.asarray(self.flow_coefficient["y"]) < 0):
            raise ProfileError("flow_valve.flow_coefficient: K_v must be >= 0")

    # --- derived ---------------------------------------------------------------------------
    @property
    def stroke(self) -> float:
        """Largest position before the actuator volume V_a0 - A_a x vanishes [m]."""
        return self.actuator_volume_at_zero / self.actuator_area

    def steady_state(self, V: float, relief_pressure: float | None = None) -> dict[str, float]:
        """Algebraic steady stroke at a constant flow-valve voltage into open air [SI, gauge].

        Force balance with the ram sliding (6.19 with dv/dt = 0): P_a = F_c / A_a;
        leak C_1 P_a; the orifice drop (Q/C_v)^2 (6.13); the valve flow
        Q = K_v sqrt(P_sup - P_line) (6.2); the line never above the relief setting (6.7).
        Solved for Q by bisection. Returns Q, v (negative), line and cylinder pressures.
        """
        from imm_ident.models.flow_valve import flow_coefficient

        fc = self.flow_coefficient
        K = float(flow_coefficient(V, fc["x"], fc["y"], self.dead_zone_voltage, self.saturation_voltage, fc["interpolation"]))
        p_a = self.coulomb_force / self.actuator_area
        leak = self.leakage_coefficient * p_a
        p_cap = min(self.relief_pressure_max if relief_pressure is None else relief_pressure, self.supply_pressure)
        lo, hi = 0.0, K * np.sqrt(max(self.supply_pressure - p_a, 0.0))
        for _ in range(200):
            q = 0.5 * (lo + hi)
            p_l = p_a + (q / self.orifice_coefficient) ** 2
            q_valve = K * np.sqrt(max(self.supply_pressure - min(p_l, p_cap), 0.0))
            if q_valve > q:
                lo = q
            else:
                hi = q
        q = 0.5 * (lo + hi)
        v = -(q - leak) / self.actuator_area if q > leak else 0.0
        return {"Q": q, "v": v, "line_pressure": p_a + (q / self.orifice_coefficient) ** 2, "cylinder_pressure": p_a, "K_v": K}

    # --- integration -------------------------------------------------------------------------
    def _par(self, h: float, x_contact: float) -> np.ndarray:
        from imm_ident.sim import _valve_kernel as k

        p0 = self.ambient_pressure
        phi = _second_order_phi(self.relief_natural_frequency, self.relief_damping_ratio, h)
        values = {f.name: getattr(self, f.name) for f in fields(self)}
        values.update(
            supply_pressure_abs=self.supply_pressure + p0,
            relief_pressure_max_abs=self.relief_pressure_max + p0,
            x_contact=x_contact,
            x_rear=self.stroke * 0.99,  # beyond it the ram has left the cylinder
            phi00=phi[0, 0], phi01=phi[0, 1], phi10=phi[1, 0], phi11=phi[1, 1],
        )
        return k.PARAMETERS.pack(values)

    def _knots(self):
        from imm_ident.models.curves import curve_knots
        from imm_ident.sim._valve_kernel import curve_arrays

        fc, rc = self.flow_coefficient, self.relief_calibration
        kv = curve_arrays(curve_knots((fc["x"], fc["y"], fc["interpolation"])))
        rcal = curve_arrays(curve_knots((rc["x"], rc["y"], rc["interpolation"])))
        return kv, rcal

    def relief_setting(self, V) -> np.ndarray:
        """Steady relief pressure at a voltage, gauge [Pa] (6.1.4.1), capped at relief_pressure_max."""
        from imm_ident.models.relief_valve import relief_calibration

        rc = self.relief_calibration
        return np.minimum(relief_calibration(V, rc["x"], rc["y"], rc["interpolation"]), self.relief_pressure_max)

    def _run(
        self,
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
    ) -> tuple[np.ndarray, np.ndarray, list[tuple[str, float]], np.ndarray]:
        from imm_ident.sim import _valve_kernel as k

        n_steps = int(round(duration / dt))
        n_steps -= n_steps % decim
        kv, rcal = self._knots()
        z1 = np.zeros(1)
        closed = ctl is not None
        ctl = np.zeros(k.N_CTL) if ctl is None else ctl
        px, pv = prof if prof is not None else (z1, z1)
        fk, fv = ff if ff is not None else (z1, z1)
        pt, pr_ = pack if pack is not None else (z1, z1)
        sf = np.zeros(np.size(in_t)) if closed else k.series_slopes(in_t, in_vf)
        sr = np.zeros(np.size(in_t)) if closed else k.series_slopes(in_t, in_vr)
        status, i_stop, n_ev, state, out, ev_t, ev_c = k.run(
            t_start, dt, n_steps, decim, self._par(dt, x_contact), kv, rcal, in_t, in_vf, in_vr, sf, sr, ctl,
            (px, pv), (fk, fv), (pt, pr_), k.series_slopes(pt, pr_), y0, stuck, fixed,
        )
        if status != 0:
            p0 = self.ambient_pressure
            why = "a non-finite state" if status == 1 else "the ram past the rear of the actuator"
            raise SimulationError(
                f"valve simulation stopped at t = {t_start + i_stop * dt:.6f} s with {why}: "
                f"x = {state[0]:.6g} m, v = {state[1]:.6g} m/s, P_line = {state[2] - p0:.6g} Pa, "
                f"P_a = {state[3] - p0:.6g} Pa (gauge)"
            )
        t = t_start + np.arange(out.shape[0]) * dt * decim
        events = [(EVENT_NAMES[int(c)], float(tt)) for tt, c in zip(ev_t[: min(n_ev, ev_t.size)], ev_c)]
        return t, out, events, state

    def simulate(
        self,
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
        vf, vr = _check_inputs(t, vf, vr)
        t_end = float(t[-1] if t_end is None else t_end)
        x_contact = self._check_position(x0, contact_position, fixed)
        decim = _decimation(dt, sample_rate)
        for p in (line_pressure0, cylinder_pressure0):
            if p is not None and not (np.isfinite(p) and p > -self.ambient_pressure):
                raise BadInput(f"initial pressures must be finite and above vacuum, got {p} Pa gauge")
        bounds = [float(t[0])] + sorted(float(r) for r in resets if t[0] < r < t_end) + [t_end]
        ts, outs, events = [], [], []
        for k, (a, b) in enumerate(zip(bounds[:-1], bounds[1:])):
            y0 = self._initial_state(x0, line_pressure0 if k == 0 else 0.0, cylinder_pressure0 if k == 0 else 0.0, vr, t, a)
            tt, out, ev, _ = self._run(a, b - a, in_t=t, in_vf=vf, in_vr=vr, y0=y0, stuck=True,
                                       fixed=1 if fixed else 0, x_contact=x_contact, dt=dt, decim=decim)
            last = k == len(bounds) - 2
            ts.append(tt if last else tt[:-1])
            outs.append(out if last else out[:-1])
            events += ev
        return self._response(np.concatenate(ts), np.concatenate(outs), events, phases=(), meta={"resets": bounds[1:-1]})

    def _initial_state(self, x0, pl0, pa0, vr, t, t_at) -> np.ndarray:
        p0 = self.ambient_pressure
        pr0 = float(self.relief_setting(np.interp(t_at - self.relief_delay, t, vr))) + p0
        pl = p0 + (pl0 or 0.0)
        return np.array([x0, 0.0, min(pl, pr0), p0 + (pa0 or 0.0), pr0, 0.0])

    def _check_position(self, x0, contact_position, fixed) -> float:
        if not np.isfinite(x0) or x0 <= 0.0 or x0 >= 0.99 * self.stroke:
            raise BadInput(f"start position x0 = {x0} m is outside the stroke (0, {0.99 * self.stroke:.4g}) m")
        if contact_position is None:
            return 0.0
        if not 0.0 <= contact_position <= x0:
            raise BadInput(f"mold contact position {contact_position} m must lie between 0 and the start {x0} m")
        return float(contact_position) if not fixed else float(x0)

    def _response(self, t, out, events, *, phases, meta) -> Response:
        signals = {name: np.ascontiguousarray(out[:, i]) for i, name in enumerate(SIGNALS)}
        first: dict[str, float] = {}
        for name, tt in events:
            first.setdefault(name, tt)
        meta = dict(meta)
        meta.update(machine=self.machine_id, drive="valve", ambient_pressure=self.ambient_pressure,
                    event_list=events)
        return Response(t=t, signals=signals, events=first, phases=tuple(phases), meta=meta)


def _second_order_phi(wn: float, z: float, h: float) -> np.ndarray:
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


def _decimation(dt: float, sample_rate: float) -> int:
    if not dt > 0 or not sample_rate > 0:
        raise BadInput(f"dt and sample_rate must be positive (got {dt}, {sample_rate})")
    decim = int(round(1.0 / (sample_rate * dt)))
    if decim < 1 or abs(decim * dt * sample_rate - 1.0) > 1e-9:
        raise BadInput(f"the output period 1/{sample_rate} s must be a whole number of steps dt = {dt} s")
    return decim


#: measured commands may stray this far outside 0-10 V (ADC noise); they are clipped [V]
VOLTAGE_SLACK = 0.1


def _check_inputs(t, vf, vr) -> tuple[np.ndarray, np.ndarray]:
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


# ----------------------------------------------------------------------------------------
# experiments
# ----------------------------------------------------------------------------------------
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
    m._check_position(x0, None, False)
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
    m._check_position(x0, xc, False)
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
    decim = _decimation(dt, rate)
    y0 = m._initial_state(x0, 0.0, 0.0, np.array([ctl[k.C_VR_INJ]]), np.array([0.0]), 0.0)
    t, out, events, _ = m._run(0.0, T, in_t=in_t, in_vf=in_vf, in_vr=in_vr, y0=y0, stuck=True, fixed=0,
                               x_contact=xc, dt=dt, decim=decim, ctl=ctl, prof=(px, pv), ff=(ff_k, ff_v),
                               pack=(pt, np.ascontiguousarray(pack_vr)))
    t_sw = next((tt for name, tt in events if name == "mold_contact"), None)
    phases = [("idle", 0.0, t_start)]
    if t_sw is None:
        phases.append(("velocity", t_start, float(t[-1])))
    else:
        phases += [("velocity", t_start, t_sw), ("packing", t_sw, float(t[-1]))]
    resp = m._response(t, out, events, phases=phases, meta={"commands": {"t": in_t, "flow_valve_voltage": in_vf,
                                                                        "relief_valve_voltage": in_vr}})
    ev = dict(resp.events)
    if t_sw is not None:
        ev["switch_over"] = t_sw
    return replace(resp, events=ev)


# ----------------------------------------------------------------------------------------
# to a log
# ----------------------------------------------------------------------------------------
def response_to_log(resp: Response, metadata: Mapping[str, str]):
    """The machine's log of a valve-machine run: canonical channels, SI, gauge pressures.

    Parameters
    ----------
    resp : a `Response` of this module
    metadata : experiment words of logs.md (experiment, machine, mold, polymer)

    Returns
    -------
    imm_ident.logs.Log with the channels of `LOG_CHANNELS`
    """
    from imm_ident.logs.from_response import response_to_log as adapt

    return adapt(resp, LOG_CHANNELS, LOG_CHANNELS, pressures=("line_pressure", "cylinder_pressure"),
                 ambient_pressure=float(resp.meta.get("ambient_pressure", 101325.0)), source="sim", metadata=metadata)
