"""The servo-pump machine's controller, as the dataset machine runs it (docs/models-servo.md).

A real injection molding machine runs its injection with a cascade: the machine
controller computes a pump speed set point n_p^d every cycle, the inverter's speed loop
follows it (ideal, delayed by t_dt, the paper's Sec. 3.2.2). This controller does what
such machines do:

- velocity phase (filling, dry-run strokes): screw speed reference over the stroke
  (a staircase of speeds at given positions), rate limited (screw acceleration limit);
  feed-forward n = 2 A_ci u / (V_th eta_vol) plus a PI on the speed error, and an
  injection pressure limiter (proportional, on the cylinder pressure) that takes over
  when it asks for less speed;
- switch-over to the pressure phase by screw position, by cylinder (hydraulic) pressure,
  by melt pressure, or by reaching the end stop (dry runs);
- pressure phase (packing, holding against the stop): PI on the cylinder pressure to a
  profile over time since the switch-over (linear between knots, held after);
- pump speed limits and a set-point slew limit from the drive torque limit through
  eq. (10): 2 pi J_p |dn/dt| <= tau_max -+ (tau_p,hm + tau_fr).

The controller samples at the output interval dt_out (1 kHz by default), the rate its
set points are logged at.
Speeds u are positive when injecting (u = -v_s); pressures in this module are GAUGE.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

from imm_ident.errors import BadInput

SWITCH_KINDS = ("position", "pressure", "end_stop", "melt_pressure", "none")


@dataclass(frozen=True)
class ServoController:
    """Configuration of the machine controller; all SI, pressures gauge, speeds > 0 injecting.

    Parameters
    ----------
    speed_positions : stroke positions [m], descending; speed_profile[i] applies from
        speed_positions[i] down to speed_positions[i+1] (the last one until switch-over)
    speed_profile : injection speeds u = -v_s [m/s], one per position
    switch_over : 'position' | 'pressure' | 'end_stop' | 'melt_pressure' | 'none'
        ('none': pressure phase from the start)
    switch_value : switch-over position [m] or pressure [Pa gauge]
    packing_times : times after switch-over [s], increasing (pressure profile knots)
    packing_pressures : cylinder pressure set points [Pa gauge] at those times
    pressure_limit : injection (hydraulic) pressure limit of the velocity phase [Pa gauge]
    kp_speed : [rev/s per m/s], ki_speed : [rev/s per m] (velocity PI)
    kp_pressure : [rev/s per Pa], ki_pressure : [rev/s per Pa s] (pressure PI)
    kp_limit : [rev/s per Pa] (pressure limiter)
    speed_max, speed_min : pump speed limits [rev/s] (speed_min < 0 lets the pump reverse)
    torque_max : drive torque limit [N m]
    accel_max : screw speed reference rate limit [m/s^2]
    """

    speed_positions: tuple[float, ...] = (0.15,)
    speed_profile: tuple[float, ...] = (0.05,)
    switch_over: str = "end_stop"
    switch_value: float = 0.0
    packing_times: tuple[float, ...] = (0.0,)
    packing_pressures: tuple[float, ...] = (3.0e6,)
    pressure_limit: float = 1.9e7
    kp_speed: float = 20.0
    ki_speed: float = 1000.0
    kp_pressure: float = 3.0e-6
    ki_pressure: float = 2.0e-4
    kp_limit: float = 2.0e-5
    speed_max: float = 55.0
    speed_min: float = -20.0
    torque_max: float = 180.0
    accel_max: float = 3.0
    name: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        if self.switch_over not in SWITCH_KINDS:
            raise BadInput(f"controller switch_over '{self.switch_over}' is not one of {', '.join(SWITCH_KINDS)}")
        if len(self.speed_positions) != len(self.speed_profile) or not self.speed_profile:
            raise BadInput("controller needs one speed per speed position (and at least one)")
        if np.any(np.diff(self.speed_positions) >= 0):
            raise BadInput("controller speed_positions must be strictly descending (the screw moves forward)")
        if min(self.speed_profile) < 0:
            raise BadInput("controller injection speeds must be >= 0 (u = -v_s)")
        if len(self.packing_times) != len(self.packing_pressures) or not self.packing_times:
            raise BadInput("controller needs one packing pressure per packing time (and at least one)")
        if np.any(np.diff(self.packing_times) <= 0):
            raise BadInput("controller packing_times must be strictly increasing")
        if self.speed_max <= 0 or self.speed_min > 0 or self.torque_max <= 0:
            raise BadInput("controller limits need speed_max > 0 >= speed_min and torque_max > 0")

    @property
    def packing_duration(self) -> float:
        """Time from switch-over to the last packing knot [s]."""
        return float(self.packing_times[-1])

    def pack(self):
        """Arrays for the compiled kernel: (C, vp_x, vp_v, pk_t, pk_p)."""
        from imm_ident.sim._servo_layout import CONTROLLER

        values = {f.name: getattr(self, f.name) for f in fields(self)}
        values.update(on=1.0, switch_kind=SWITCH_KINDS.index(self.switch_over))
        C = CONTROLLER.pack(values)
        return (
            C,
            np.asarray(self.speed_positions, dtype=float),
            np.asarray(self.speed_profile, dtype=float),
            np.asarray(self.packing_times, dtype=float),
            np.asarray(self.packing_pressures, dtype=float),
        )


def replay_pack():
    """Controller arrays that switch the controller off (replay of logged inputs)."""
    from imm_ident.sim import servo_kernel as k

    one = np.zeros(1)
    return np.zeros(k.N_CTRL), one, one, one, one


# ---- ready-made experiments (logs.md): defaults of the dataset machine -------------------
# Speeds [m/s], positions [m], pressures [Pa gauge, cylinder], times [s].
DRY_RUN = dict(
    x_start=0.15,
    speed_positions=(0.15, 0.12, 0.09, 0.06, 0.03),
    speed_profile=(0.02, 0.05, 0.10, 0.15, 0.05),
    packing_times=(0.0, 0.5, 1.0, 1.5),
    packing_pressures=(3.0e6, 3.0e6, 6.0e6, 6.0e6),
)
MELT_CUSHION = dict(cushion=0.03, approach_speed=0.01, contact_pressure=5.0e5, peak_pressure=1.5e7, ramp_time=2.0, hold_time=0.5)
INJECTION = dict(speed="slow", slow=0.03, fast=0.14, packing_times=(0.0, 2.0, 2.05, 3.5), packing_pressures=(6.0e6, 6.0e6, 4.0e6, 4.0e6))
EXPERIMENT_OPTIONS = {
    "common": ("t_end", "duration", "dt_out", "h", "x_start", "melt_model", "speed_positions", "speed_profile", "switch_over",
               "switch_value", "packing_times", "packing_pressures", "pressure_limit", "kp_speed", "ki_speed",
               "kp_pressure", "ki_pressure", "kp_limit", "speed_max", "speed_min", "torque_max", "accel_max"),
    "dry_run": (),
    "melt_cushion": ("cushion", "approach_speed", "contact_pressure", "peak_pressure", "ramp_time", "hold_time"),
    "injection": ("speed", "switch_margin"),
}
_CTRL_FIELDS = ("speed_positions", "speed_profile", "switch_over", "switch_value", "packing_times", "packing_pressures",
                "pressure_limit", "kp_speed", "ki_speed", "kp_pressure", "ki_pressure", "kp_limit", "speed_max",
                "speed_min", "torque_max", "accel_max")


def build_experiment(profile, experiment, *, mold=None, polymer=None, options=None):
    """(machine, controller, simulate keywords) for one experiment kind with its defaults.

    See `imm_ident.sim.servo.run_experiment` and docs/models-servo.md for the options.
    """
    from imm_ident.sim.servo import EXPERIMENTS, ServoMachine

    if experiment not in EXPERIMENTS:
        raise BadInput(f"experiment '{experiment}' is not one of {', '.join(EXPERIMENTS)}")
    opts = dict(options or {})
    allowed = set(EXPERIMENT_OPTIONS["common"]) | set(EXPERIMENT_OPTIONS[experiment])
    unknown = sorted(set(opts) - allowed)
    if unknown:
        raise BadInput(f"unknown option '{unknown[0]}' for experiment {experiment} (allowed: {', '.join(sorted(allowed))})")
    sim_kw = {k: opts.pop(k) for k in ("dt_out", "h") if k in opts}
    t_end = opts.pop("t_end", None)
    duration = opts.pop("duration", None)  # the CLI's --duration: the same as t_end (runs start at 0)
    if t_end is None and duration is not None:
        t_end = duration
    melt_model = opts.pop("melt_model", None)
    ctrl = {k: opts.pop(k) for k in _CTRL_FIELDS if k in opts}
    for k in ("speed_positions", "speed_profile", "packing_times", "packing_pressures"):
        if k in ctrl:
            ctrl[k] = tuple(float(v) for v in np.atleast_1d(ctrl[k]))
    if experiment == "dry_run":
        machine = ServoMachine.from_profile(profile)
        x_start = float(opts.pop("x_start", DRY_RUN["x_start"]))
        pos = ctrl.pop("speed_positions", None)
        if pos is None:
            pos = tuple(p for p in DRY_RUN["speed_positions"] if p <= x_start + 1e-12) or (x_start,)
            pos = (x_start,) + tuple(p for p in pos if p < x_start - 1e-12)
            spd = ctrl.pop("speed_profile", DRY_RUN["speed_profile"][-len(pos):])
        else:
            spd = ctrl.pop("speed_profile", tuple(DRY_RUN["speed_profile"][: len(pos)]))
        c = ServoController(
            speed_positions=tuple(pos), speed_profile=tuple(spd), switch_over=ctrl.pop("switch_over", "end_stop"),
            packing_times=ctrl.pop("packing_times", DRY_RUN["packing_times"]),
            packing_pressures=ctrl.pop("packing_pressures", DRY_RUN["packing_pressures"]), **ctrl,
        )
        if t_end is None:
            t_end = _stroke_time(c, x_start, machine.x_stop) + c.packing_duration + 0.3
    elif experiment == "melt_cushion":
        if polymer is None:
            polys = profile.get("polymers") or {}
            polymer = next(iter(polys), None)
            if polymer is None:
                raise BadInput("a melt cushion test needs a polymer in the profile")
        machine = ServoMachine.from_profile(profile, polymer=polymer, melt_model=melt_model)
        o = {**MELT_CUSHION, **{k: opts.pop(k) for k in list(opts) if k in MELT_CUSHION}}
        machine = machine.with_cushion(float(o["cushion"]))
        x_start = float(opts.pop("x_start", machine.x_sf0 + 0.003))
        pk, ramp, hold = float(o["peak_pressure"]), float(o["ramp_time"]), float(o["hold_time"])
        p_c = float(o["contact_pressure"])
        c = ServoController(
            speed_positions=ctrl.pop("speed_positions", (x_start,)),
            speed_profile=ctrl.pop("speed_profile", (float(o["approach_speed"]),)),
            switch_over=ctrl.pop("switch_over", "pressure"), switch_value=ctrl.pop("switch_value", p_c),
            packing_times=ctrl.pop("packing_times", (0.0, ramp, ramp + hold, 2 * ramp + hold, 2 * ramp + 2 * hold)),
            packing_pressures=ctrl.pop("packing_pressures", (p_c, pk, pk, 2.0e5, 2.0e5)), **ctrl,
        )
        if t_end is None:
            t_end = 0.003 / c.speed_profile[0] + 0.3 + c.packing_duration
    else:
        if mold is None:
            molds = profile.get("molds") or {}
            mold = next(iter(molds), None)
            if mold is None:
                raise BadInput("an injection needs a mold in the profile")
        machine = ServoMachine.from_profile(profile, polymer=polymer, mold=mold, melt_model=melt_model)
        o = {**INJECTION, **{k: opts.pop(k) for k in list(opts) if k in ("speed", "switch_margin")}}
        speed = o["speed"]
        if isinstance(speed, str):
            if speed not in ("slow", "fast"):
                raise BadInput(f"injection speed '{speed}' is not 'slow', 'fast' or a number [m/s]")
            speed = INJECTION[speed]
        speed = float(speed)
        if speed <= 0:
            raise BadInput(f"injection speed must be > 0, got {speed}")
        x_start = float(opts.pop("x_start", machine.x_sf0 + 0.005))
        margin = float(o.get("switch_margin", 0.001))
        if np.isfinite(machine.x_sfe):
            sw_kind, sw_value = "position", machine.x_sfe + margin
        else:  # fill end by the pressure limit only (Remark 4): switch over there
            sw_kind, sw_value = "melt_pressure", machine.pressure_limit - machine.p0
        c = ServoController(
            speed_positions=ctrl.pop("speed_positions", (x_start,)), speed_profile=ctrl.pop("speed_profile", (speed,)),
            switch_over=ctrl.pop("switch_over", sw_kind), switch_value=ctrl.pop("switch_value", sw_value),
            packing_times=ctrl.pop("packing_times", INJECTION["packing_times"]),
            packing_pressures=ctrl.pop("packing_pressures", INJECTION["packing_pressures"]), **ctrl,
        )
        if t_end is None:
            x_sw = c.switch_value if c.switch_over == "position" else (machine.x_sfe if np.isfinite(machine.x_sfe) else machine.x_sf0 - 0.03)
            t_end = _stroke_time(c, x_start, x_sw) + 0.1 + c.packing_duration
    if opts:
        raise BadInput(f"option '{next(iter(opts))}' does not apply to experiment {experiment}")
    x0 = {"screw_position": x_start}
    return machine, c, dict(t_end=float(t_end), x0=x0, **sim_kw)


def _stroke_time(c: ServoController, x_start: float, x_end: float) -> float:
    """Time [s] the speed profile needs from x_start to x_end (plus acceleration ramps)."""
    pos = list(c.speed_positions) + [x_end]
    t = 0.0
    for i, u in enumerate(c.speed_profile):
        a, b = min(pos[i], x_start), max(pos[i + 1], x_end)
        if a > b:
            t += (a - b) / max(u, 1e-6) + u / c.accel_max
    return t
