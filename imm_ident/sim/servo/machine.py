"""Simulator of the servo-pump injection unit (the paper, seeds/001, eqs. (1)-(25)).

    machine = ServoMachine.from_profile(profile, mold="A")
    r = simulate(machine, experiment="injection", controller=ServoController(...), t_end=5.0)
    r = simulate(machine, experiment="injection", inputs=log)      # replay a log's inputs
    log = response_to_log(r, {"experiment": "injection", "machine": "demo-servo-01", ...})
    r = run_experiment(profile, "dry_run", options={...})          # a ready-made experiment

State (x_s, v_s, p_ci, p_p, p_ac), pressures absolute. The pump speed is an input: in
replay, the measured speed (or the set point delayed by t_dt, the paper's ideal speed
loop); with a controller, its set points delayed by t_dt. The drive torque is eq. (10)
rearranged. Solvers: "fast" (compiled fixed-step ROS2 with exact event location,
`servo_kernel`), or "bdf"/"radau"/"lsoda" (scipy's solve_ivp over the same model written
with `imm_ident.models`, replay only: the baseline and the reference of the benchmark).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from functools import cached_property
from typing import Any, Mapping

import numpy as np

from imm_ident.errors import BadInput, ProfileError, SimulationError
from imm_ident.models import antechamber, cylinder, curves, mold as moldm, oil, pump
from imm_ident.models import friction as frictionm
from imm_ident.sim.response import Response

EXPERIMENTS = ("dry_run", "melt_cushion", "injection")

# Gas density at the lower vapour pressure: ideal gas law for air released from the
# oil at 40 degC oil temperature, rho = p / (R T), R = 287.05 J/(kg K) (specific gas
# constant of dry air), T = 313.15 K. Profiles have no key for it (docs/models-servo.md).
AIR_GAS_CONSTANT = 287.05
OIL_TEMPERATURE = 313.15

# Numerical regularisations of the simulator (docs/models-servo.md): the valve's square
# root below DP_REG, the screw friction's |v|^n below V_REG, a floor for pressures
# inside the right-hand side.
DP_REG = 1.0e3
V_REG = 1.0e-4
P_FLOOR = 1.0e-3
# Step length of the fast solver: 0.5 ms under a controller (the datasets ask for 0.25 ms),
# 1 ms in a replay of logged inputs (validation); the finite-difference Jacobian is
# refreshed every JAC_EVERY steps under a controller and every JAC_AGE of simulated
# time in a replay (4 steps of 1 ms).
# docs/models-servo.md ("Speed and accuracy") gives the accuracy of both against a tight
# reference.
H_DEFAULT = 5.0e-4
H_REPLAY = 1.0e-3
JAC_AGE = 4.0e-3
JAC_EVERY = 8


def _num(section: Mapping, key: str, where: str) -> float:
    try:
        item = section[key]
    except (KeyError, TypeError):
        raise ProfileError(f"missing '{where}.{key}' (needed by the servo-pump model)") from None
    value = item["value"] if isinstance(item, Mapping) else item
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ProfileError(f"'{where}.{key}' is not a number: {value!r}") from None


def _sec(profile: Mapping, *path: str) -> Mapping:
    node: Any = profile
    for i, p in enumerate(path):
        if not isinstance(node, Mapping) or p not in node:
            raise ProfileError(f"missing section '{'.'.join(path[: i + 1])}' (needed by the servo-pump model)")
        node = node[p]
    return node


@dataclass(frozen=True)
class ServoMachine:
    """Numeric parameters of one servo-pump machine (+ optional polymer and mold), SI.

    Names follow the paper's symbols; pressures absolute. Curves are profile curve
    mappings (`imm_ident.models.curves`).
    """

    A_ac: float
    A_ci: float
    V_ci0: float
    V_p: float
    V_th: float
    m_s: float
    x_stop: float
    x_s0: float
    l_0: float
    A_no: float
    alpha_sv: float
    A_sv: float
    p0: float
    d_v: float
    d_q: float
    d_c: float
    v_t0: float
    eta_vol0: float
    eta_voln: float
    p_voln: float
    eta_hm: Mapping
    J_p: float
    d_c_mot: float
    d_v_mot: float
    t_dt: float
    rho0: float
    beta_ci: tuple[float, float, float]
    beta_p: tuple[float, float, float]
    p_vap_u: float
    p_vap_l: float
    rho_gas_l: float
    kappa: float = 1.0
    # polymer (None: empty barrel)
    polymer: str | None = None
    melt_model: str = "none"  # none | polynomial | tait
    n: float = 1.0
    beta_ac: tuple[float, float, float] = (0.0, 0.0, 0.0)
    tait: tuple[float, ...] = ()
    T_ac: float = 0.0
    r_s: float = 0.0
    d_s_tilde: float = 0.0
    # mold (None: nozzle closed)
    mold: str | None = None
    x_sf0: float = math.inf
    x_sfe: float = -math.inf
    r_no_x: Mapping | None = None
    r_fz: float = 0.0
    t_fz1: float = 1.0
    t_fz2: float = 1.0
    pressure_limit: float = 0.0  # Remark 4, absolute; 0: fill end by position only
    meta: dict = field(default_factory=dict, compare=False)

    @classmethod
    def from_profile(cls, profile: Mapping, polymer: str | None = None, mold: str | None = None, *, melt_model: str | None = None) -> "ServoMachine":
        """Numeric parameters from a profile dict (profile.md), for one polymer and mold.

        `polymer` defaults to the mold's polymer. Without a polymer the barrel is empty
        (dry run: p_ac = p0, no screw friction). `melt_model` is 'polynomial' (eq. (20),
        default) or 'tait' (eqs. (17)-(19), needs the polymer's `tait` block).
        """
        c = _sec(profile, "constants")
        fr = _sec(profile, "friction")
        pu = _sec(profile, "pump")
        ol = _sec(profile, "oil")
        D = _num(c, "screw_diameter", "constants")
        p0 = _num(c, "ambient_pressure", "constants")
        eta_hm = _sec(profile, "pump", "eta_hm")
        try:
            curves.curve_knots(eta_hm)
        except (KeyError, ValueError) as exc:
            raise ProfileError(f"'pump.eta_hm' is not a usable curve: {exc}") from None
        pvl = _num(ol, "vapour_pressure_lower", "oil")
        kw: dict[str, Any] = dict(
            A_ac=math.pi * D * D / 4.0,
            A_ci=_num(c, "cylinder_area", "constants"),
            V_ci0=_num(c, "cylinder_volume_at_zero", "constants"),
            V_p=_num(c, "supply_line_volume", "constants"),
            V_th=_num(c, "pump_displacement", "constants"),
            m_s=_num(c, "moving_mass", "constants"),
            x_stop=_num(c, "end_stop_position", "constants"),
            x_s0=_num(c, "screw_dead_length", "constants"),
            l_0=_num(c, "wetted_length", "constants"),
            A_no=_num(c, "nozzle_area", "constants"),
            alpha_sv=_num(c, "valve_contraction", "constants"),
            A_sv=_num(c, "valve_area", "constants"),
            p0=p0,
            d_v=_num(fr, "d_v", "friction"),
            d_q=_num(fr, "d_q", "friction"),
            d_c=_num(fr, "d_c", "friction"),
            v_t0=_num(fr, "v_t0", "friction"),
            eta_vol0=_num(pu, "eta_vol0", "pump"),
            eta_voln=_num(pu, "eta_voln", "pump"),
            p_voln=_num(pu, "p_voln", "pump"),
            eta_hm=eta_hm,
            J_p=_num(pu, "inertia", "pump"),
            d_c_mot=_num(pu, "d_c_mot", "pump"),
            d_v_mot=_num(pu, "d_v_mot", "pump"),
            t_dt=_num(pu, "dead_time", "pump"),
            rho0=_num(ol, "density", "oil"),
            beta_ci=tuple(_num(_sec(profile, "oil", "cylinder"), k, "oil.cylinder") for k in ("beta0", "beta1", "beta2")),
            beta_p=tuple(_num(_sec(profile, "oil", "supply_line"), k, "oil.supply_line") for k in ("beta0", "beta1", "beta2")),
            p_vap_u=_num(ol, "vapour_pressure_upper", "oil"),
            p_vap_l=pvl,
            rho_gas_l=pvl / (AIR_GAS_CONSTANT * OIL_TEMPERATURE),
        )
        if mold is not None:
            molds = _sec(profile, "molds")
            if mold not in molds:
                raise ProfileError(f"no mold '{mold}' in 'molds' (has: {', '.join(sorted(molds))})")
            m = molds[mold]
            if polymer is None:
                polymer = m.get("polymer")
            r_no_x = _sec(profile, "molds", mold, "r_no_x")
            try:
                curves.curve_knots(r_no_x)
            except (KeyError, ValueError) as exc:
                raise ProfileError(f"'molds.{mold}.r_no_x' is not a usable curve: {exc}") from None
            where = f"molds.{mold}"
            kw.update(
                mold=mold,
                x_sf0=_num(m, "fill_start", where),
                x_sfe=_num(m, "fill_end", where) if "fill_end" in m else -math.inf,
                r_no_x=r_no_x,
                r_fz=_num(m, "r_fz", where),
                t_fz1=_num(m, "t_fz1", where),
                t_fz2=_num(m, "t_fz2", where),
                pressure_limit=(_num(m, "pressure_limit", where) + p0) if "pressure_limit" in m else 0.0,
            )
            if "fill_end" not in m and "pressure_limit" not in m:
                raise ProfileError(f"missing '{where}.fill_end' (or '{where}.pressure_limit', Remark 4)")
        if polymer is not None:
            polys = _sec(profile, "polymers")
            if polymer not in polys:
                raise ProfileError(f"no polymer '{polymer}' in 'polymers' (has: {', '.join(sorted(polys))})")
            pm = polys[polymer]
            where = f"polymers.{polymer}"
            model = melt_model or "polynomial"
            if model not in ("polynomial", "tait"):
                raise BadInput(f"melt model '{model}' is not 'polynomial' or 'tait'")
            kw.update(
                polymer=polymer,
                melt_model=model,
                n=_num(pm, "flow_index", where),
                r_s=_num(pm, "screw_stiffness", where),
                d_s_tilde=_num(pm, "screw_friction", where),
            )
            if model == "polynomial":
                bm = _sec(profile, "polymers", polymer, "bulk_modulus")
                kw["beta_ac"] = tuple(_num(bm, k, where + ".bulk_modulus") for k in ("beta0", "beta1", "beta2"))
            else:
                tt = _sec(profile, "polymers", polymer, "tait")
                kw["tait"] = tuple(_num(tt, k, where + ".tait") for k in ("b1", "b2", "b3", "b4", "b5", "b6", "b7", "b8", "b9", "c1"))
                kw["T_ac"] = _num(pm, "melt_temperature", where)
        machine_id = profile.get("machine", {}).get("id", "") if isinstance(profile.get("machine"), Mapping) else ""
        return cls(**kw, meta={"machine": machine_id})

    def with_cushion(self, x_sf0: float) -> "ServoMachine":
        """The same machine with the screw touching the melt at x_sf0 [m] (melt cushion)."""
        return replace(self, x_sf0=float(x_sf0))

    # ---- model pieces used by the post-processing and the Python right-hand side ----
    def oil_ci(self, p):
        return oil.oil_properties(p, self.rho0, *self.beta_ci, self.p0, self.p_vap_u, self.p_vap_l, self.rho_gas_l, self.kappa)

    def oil_p(self, p):
        return oil.oil_properties(p, self.rho0, *self.beta_p, self.p0, self.p_vap_u, self.p_vap_l, self.rho_gas_l, self.kappa)

    def melt_bulk_modulus(self, p_ac):
        if self.melt_model == "tait":
            return antechamber.tait_bulk_modulus(p_ac, self.T_ac, *self.tait)
        return antechamber.polymer_bulk_modulus(p_ac, *self.beta_ac)

    def r_no_x_at(self, x):
        return curves.evaluate_knots(self.r_no_x_knots, x)

    def eta_hm_at(self, dp):
        """eta_hm at the pump's pressure rise dp [Pa] (eq. (9))."""
        return curves.evaluate_knots(self.eta_hm_knots, dp)

    # knots of the profile curves, computed once per machine (a replay would otherwise
    # spend a tenth of its time on them)
    @cached_property
    def r_no_x_knots(self):
        return curves.curve_knots(self.r_no_x)

    @cached_property
    def eta_hm_knots(self):
        return curves.curve_knots(self.eta_hm)


def hydraulic_frequency(m: ServoMachine) -> float:
    """[rad/s] The highest natural frequency of the moving mass of eq. (5) between its
    springs: the oil of both cylinders' chambers at their smallest volume (eq. (12):
    beta0 (2 A_ci)^2 / (2 V_ci0)) and, with melt in the barrel, the melt at the smallest
    antechamber (eq. (21) at x_s = 0, p_ac = 0: A_ac beta0 / (x_s0 + r_s beta0))."""
    k = (2.0 * m.A_ci) ** 2 * m.beta_ci[0] / (2.0 * m.V_ci0)
    if m.melt_model != "none" and m.beta_ac[0] > 0.0:
        k += m.A_ac * m.beta_ac[0] / (m.x_s0 + m.r_s * m.beta_ac[0])
    return math.sqrt(k / m.m_s)


def kernel_values(m: ServoMachine, *, dp_reg: float = DP_REG, v_reg: float = V_REG) -> dict[str, Any]:
    """The values the kernel's parameter table (`_servo_layout.PARAMETERS`) names: the
    machine's fields and what the kernel needs derived from them, SI."""
    from imm_ident.sim._servo_rhs import liquid_inverse_constants

    tait = m.melt_model == "tait"
    values: dict[str, Any] = {f.name: getattr(m, f.name) for f in fields(m)}
    values.update(
        rho_tank=float(m.oil_p(m.p0)[0]),  # tank at p_t = p0, eq. (7)
        melt_code={"none": 0.0, "polynomial": 1.0, "tait": 2.0}[m.melt_model],
        tait_b=m.tait[:9] if tait else np.zeros(9),
        tait_c1=m.tait[9] if tait else 0.0,
        mold_code=1.0 if m.mold is not None else 0.0,
        x_sf0_kernel=m.x_sf0 if math.isfinite(m.x_sf0) else 1.0e9,
        x_sfe_kernel=m.x_sfe if math.isfinite(m.x_sfe) else -1.0e9,
        dp_reg=dp_reg,
        v_reg=v_reg,
        p_floor=P_FLOOR,
        rho_upper_ci=float(oil.density(m.p_vap_u, m.rho0, *m.beta_ci, m.p0)),
        rho_upper_p=float(oil.density(m.p_vap_u, m.rho0, *m.beta_p, m.p0)),
        liquid_ci=liquid_inverse_constants(*m.beta_ci, m.p0),
        liquid_p=liquid_inverse_constants(*m.beta_p, m.p0),
        inv_n=1.0 / m.n,
        friction_exponent=0.5 * (m.n - 1.0),
    )
    return values


def pack_parameters(m: ServoMachine, *, dp_reg: float = DP_REG, v_reg: float = V_REG) -> tuple[np.ndarray, ...]:
    """(P, rx, ry, rm, ex, ey, em): the kernel's parameter vector and curve knots."""
    from imm_ident.sim._servo_layout import PARAMETERS

    P = PARAMETERS.pack(kernel_values(m, dp_reg=dp_reg, v_reg=v_reg))
    if m.r_no_x is not None:
        rx, ry, rm = m.r_no_x_knots
    else:
        rx, ry, rm = np.zeros(1), np.ones(1), np.full(1, np.nan)
    ex, ey, em = m.eta_hm_knots
    return P, rx, ry, rm, ex, ey, em


# ---- the same model from imm_ident.models, for scipy (baseline and reference) -------------
def python_rhs(t, y, m: ServoMachine, n_p, x_sv, at_stop, contact, filled, t_fe, r_fe, dp_reg=DP_REG, v_reg=V_REG):
    """(dy/dt, F_tot) of the state (x_s, v_s, p_ci, p_p, p_ac), written with `imm_ident.models`.

    The same equations and regularisations as the compiled kernel.
    """
    from imm_ident.models import mechanics

    x, v = float(y[0]), float(y[1])
    pci, pp, pac = (max(float(q), P_FLOOR) for q in y[2:5])
    rho_ci, beta_ci = m.oil_ci(pci)
    rho_p, beta_p = m.oil_p(pp)
    eta_vol = pump.volumetric_efficiency(pp, m.p0, m.eta_vol0, m.eta_voln, m.p_voln)  # eq. (8)
    rho_up = m.oil_p(pump.pump_upstream_pressure(n_p, pp, m.p0))[0]
    m_p = pump.pump_mass_flow(n_p, rho_up, m.V_th, eta_vol)  # eq. (7)
    m_sv = cylinder.valve_mass_flow(pp, pci, m.p0, x_sv, m.alpha_sv, m.A_sv, lambda q: m.oil_p(q)[0] if q == pp else m.oil_ci(q)[0], dp_reg=dp_reg)  # eq. (13a)
    dy = np.zeros(5)
    dy[3] = cylinder.supply_pressure_derivative(m_p, m_sv, rho_p, beta_p, m.V_p)  # eq. (14)
    dy[2] = cylinder.chamber_pressure_derivative(m_sv, rho_ci, beta_ci, x, v, m.V_ci0, m.A_ci)  # eq. (12)
    F_s = 0.0
    if m.melt_model != "none":
        q = 0.0
        if m.mold is not None:
            if filled:
                r = moldm.r_no_packing(t, t_fe, r_fe, m.r_fz, m.t_fz1, m.t_fz2)  # eq. (24)
            else:
                r = m.r_no_x_at(x)  # eq. (25)
            q = moldm.mold_flow(pac, m.p0, r, m.n, m.A_no)  # eq. (23)
        if contact:  # eq. (22): held while the screw does not touch the melt
            dy[4] = antechamber.melt_pressure_derivative(pac, x, v, q, m.melt_bulk_modulus(pac), m.x_s0, m.r_s, m.A_ac)
        # eqs. (3)-(4) with sgn(v)|v|^n regularised as v (v^2 + v_reg^2)^((n-1)/2)
        F_s = m.d_s_tilde * (m.l_0 - x) * m.A_ac * v * (v * v + v_reg * v_reg) ** (0.5 * (m.n - 1.0))
    F_fr = frictionm.cylinder_friction(v, m.d_v, m.d_q, m.d_c, m.v_t0) + F_s
    F = float(mechanics.total_force(pac, pci, F_fr, m.A_ac, m.A_ci, m.p0))  # eq. (1)
    if at_stop:
        dy[0] = dy[1] = 0.0
    else:
        dy[0] = v
        dy[1] = F / m.m_s  # eq. (5)
    return dy, F


# ---- inputs ------------------------------------------------------------------------------
@dataclass(frozen=True)
class ReplayInputs:
    """Logged inputs: pump speed [rev/s] (measured, or set point to be delayed by t_dt),
    valve opening [1], and the initial state, on their own time bases [s]."""

    t_speed: np.ndarray
    speed: np.ndarray
    speed_is_setpoint: bool = False
    t_valve: np.ndarray | None = None
    valve: np.ndarray | None = None
    x0: dict = field(default_factory=dict)
    t_start: float | None = None
    t_stop: float | None = None

    @classmethod
    def from_log(cls, log, *, use: str = "measured") -> "ReplayInputs":
        """Inputs of a `Log` (gauge pressures): pump_speed (or pump_speed_setpoint with
        `use='setpoint'` or when the measured speed is absent), servo_valve_opening."""
        if use not in ("measured", "setpoint"):
            raise BadInput(f"replay input '{use}' is not 'measured' or 'setpoint'")
        name = "pump_speed" if (use == "measured" and "pump_speed" in log) else "pump_speed_setpoint"
        if name not in log:
            log.require("pump_speed", needed_by="servo-pump replay")
        ch = log[name]
        x0: dict[str, float] = {}
        for key in ("screw_position", "screw_velocity", "cylinder_pressure", "pump_pressure", "melt_pressure"):
            if key in log and len(log[key]):
                x0[key] = float(log[key].at(np.array([ch.t[0]]))[0])
        tv = vv = None
        if "servo_valve_opening" in log:
            tv, vv = log["servo_valve_opening"].t, log["servo_valve_opening"].values
        return cls(ch.t, ch.values, name == "pump_speed_setpoint", tv, vv, x0, float(ch.t[0]), float(ch.t[-1]))


def _initial_state(m: ServoMachine, x0: Mapping | None, default_x: float) -> np.ndarray:
    x0 = dict(x0 or {})
    y = np.array(
        [
            x0.get("screw_position", default_x),
            x0.get("screw_velocity", 0.0),
            x0.get("cylinder_pressure", 0.0) + m.p0,
            x0.get("pump_pressure", x0.get("cylinder_pressure", 0.0)) + m.p0,
            x0.get("melt_pressure", 0.0) + m.p0,
        ],
        dtype=float,
    )
    if not np.all(np.isfinite(y)):
        raise BadInput(f"initial state is not finite: {y.tolist()}")
    if m.x_stop - 1e-3 <= y[0] < m.x_stop:
        y[0] = m.x_stop  # a measured start a little in front of the stop: sensor noise
    if y[0] < m.x_stop - 1e-9:
        raise BadInput(f"initial screw position {y[0]:.6g} m lies in front of the end stop ({m.x_stop} m)")
    if y[0] >= m.V_ci0 / m.A_ci:
        raise BadInput(f"initial screw position {y[0]:.6g} m is beyond the cylinder stroke ({m.V_ci0 / m.A_ci:.4g} m)")
    if m.melt_model == "none" or y[0] > m.x_sf0:
        y[4] = m.p0  # decompressed melt, eq. (22)
    return y


# ---- the simulation ------------------------------------------------------------------
def simulate(
    machine: ServoMachine,
    *,
    experiment: str = "injection",
    inputs: Any = None,
    controller: Any = None,
    t_end: float | None = None,
    dt_out: float = 1.0e-3,
    x0: Mapping | None = None,
    solver: str = "fast",
    h: float | None = None,
    jac_every: int | None = None,
    rtol: float = 1e-6,
    atol: Mapping | None = None,
    dp_reg: float = DP_REG,
    v_reg: float = V_REG,
    metadata: Mapping | None = None,
) -> Response:
    """Simulate the servo-pump unit; returns a `Response` (SI, pressures absolute).

    Parameters
    ----------
    machine : ServoMachine (with polymer and mold as the experiment needs)
    experiment : 'dry_run' | 'melt_cushion' | 'injection' (recorded in the metadata; a
        dry run needs a machine without polymer, a melt cushion one without mold)
    inputs : replay: a `Log`, a `ReplayInputs`, or a dict {'pump_speed': (t, n)} and
        optionally {'pump_speed_setpoint': (t, n), 'servo_valve_opening': (t, x)}
    controller : a `ServoController` (controller mode); exactly one of inputs/controller
    t_end : end time [s] (replay default: the end of the inputs; controller default:
        switch-over is unknown in advance, so it is required)
    dt_out : output sample interval [s]
    x0 : initial state overrides: screw_position [m], screw_velocity [m/s],
        cylinder_pressure, pump_pressure, melt_pressure [Pa gauge]
    solver : 'fast' (compiled ROS2) or a solve_ivp method ('BDF', 'Radau', 'LSODA';
        replay only)
    h : step length of the fast solver [s] (rounded down to divide dt_out); default
        H_DEFAULT (0.5 ms) with a controller, H_REPLAY (1 ms) in a replay
    jac_every : the fast solver's finite-difference Jacobian is refreshed every this
        many steps (and after every event); default: JAC_EVERY (8) with a controller,
        every JAC_AGE (4 ms) of steps in a replay
    rtol, atol : tolerances of the scipy solvers
    """
    if experiment not in EXPERIMENTS:
        raise BadInput(f"experiment '{experiment}' is not one of {', '.join(EXPERIMENTS)}")
    if experiment == "dry_run" and machine.melt_model != "none":
        raise BadInput("a dry run has an empty barrel: build the machine without polymer")
    if experiment == "melt_cushion" and machine.mold is not None:
        raise BadInput("a melt cushion test has the nozzle closed: build the machine without mold")
    if experiment in ("melt_cushion", "injection") and machine.melt_model == "none":
        raise BadInput(f"a {experiment} experiment needs a polymer")
    if (inputs is None) == (controller is None):
        raise BadInput("give exactly one of inputs (replay) or controller")
    if h is None:
        h = H_DEFAULT if controller is not None else H_REPLAY
    if dt_out <= 0 or h <= 0:
        raise BadInput("dt_out and h must be > 0")
    replay = None
    if inputs is not None:
        replay = _as_replay(inputs)
    t0 = replay.t_start if replay is not None and replay.t_start is not None else 0.0
    if t_end is None:
        if replay is None:
            raise BadInput("t_end is required with a controller")
        t_end = replay.t_stop
    if not t_end > t0:
        raise BadInput(f"t_end {t_end} must be after the start {t0}")
    x_default = machine.x_sf0 + 0.005 if math.isfinite(machine.x_sf0) else 0.15
    x_default = min(x_default, 0.95 * machine.V_ci0 / machine.A_ci)
    init = dict(replay.x0) if replay is not None else {}
    init.update(x0 or {})
    y0 = _initial_state(machine, init, x_default)
    n_out = int(math.floor((t_end - t0) / dt_out + 1e-9)) + 1
    meta = {"experiment": experiment, "machine": machine.meta.get("machine", ""), "solver": solver, "p0": machine.p0}
    if machine.mold:
        meta["mold"] = machine.mold
    if machine.polymer:
        meta["polymer"] = machine.polymer
    meta.update(metadata or {})
    if solver == "fast":
        raw = _run_fast(machine, replay, controller, y0, t0, n_out, dt_out, h, dp_reg, v_reg, jac_every)
    else:
        if replay is None:
            raise BadInput(f"solver '{solver}' replays logged inputs only; use solver='fast' with a controller")
        raw = _run_scipy(machine, replay, y0, t0, n_out, dt_out, solver, rtol, atol, dp_reg, v_reg)
    return _response(machine, raw, meta, controller)


def _as_replay(inputs) -> ReplayInputs:
    if isinstance(inputs, ReplayInputs):
        return inputs
    if isinstance(inputs, Mapping):
        if "pump_speed" in inputs:
            t, n = inputs["pump_speed"]
            setp = False
        elif "pump_speed_setpoint" in inputs:
            t, n = inputs["pump_speed_setpoint"]
            setp = True
        else:
            raise BadInput("replay inputs need 'pump_speed' or 'pump_speed_setpoint'")
        tv = vv = None
        if "servo_valve_opening" in inputs:
            tv, vv = (np.asarray(a, dtype=float) for a in inputs["servo_valve_opening"])
        t = np.asarray(t, dtype=float)
        return ReplayInputs(t, np.asarray(n, dtype=float), setp, tv, vv, dict(inputs.get("x0", {})), float(t[0]), float(t[-1]))
    if hasattr(inputs, "channels"):
        return ReplayInputs.from_log(inputs)
    raise BadInput(f"cannot use {type(inputs).__name__} as replay inputs")


def _valve_arrays(replay: ReplayInputs | None) -> tuple[np.ndarray, np.ndarray]:
    if replay is None or replay.t_valve is None:
        return np.array([0.0]), np.array([1.0])
    v = np.asarray(replay.valve, dtype=float)
    if np.any(v < -1e-9) or np.any(v > 1 + 1e-9):
        raise BadInput("servo_valve_opening outside 0..1")
    return np.asarray(replay.t_valve, dtype=float), np.clip(v, 0.0, 1.0)


_SCALE = np.array([1.0e-3, 1.0e-3, 1.0e-3, 1.0e-3, 1.0e5])  # x [m], v [m/s], masses [kg], p_ac [Pa]


def _run_fast(m, replay, controller, y0, t0, n_out, dt_out, h, dp_reg, v_reg, jac_every):
    from imm_ident.sim import servo_kernel as k
    from imm_ident.sim.controller import replay_pack

    P, rx, ry, rm, ex, ey, em = pack_parameters(m, dp_reg=dp_reg, v_reg=v_reg)
    sub = max(1, int(math.ceil(dt_out / h - 1e-9)))
    hh = dt_out / sub
    if jac_every is None:
        # controller runs (the datasets, at any h) keep the step count they were made with
        jac_every = JAC_EVERY if controller is not None else max(1, int(round(JAC_AGE / hh)))
    sv_T, sv_V = _valve_arrays(replay)
    if controller is not None:
        C, vp_x, vp_v, pk_t, pk_p = controller.pack()
        cap = n_out + 8
        np_T = np.zeros(cap)
        np_V = np.zeros(cap)
        np_cnt = 0
    else:
        C, vp_x, vp_v, pk_t, pk_p = replay_pack()
        np_T = np.asarray(replay.t_speed, dtype=float) + (m.t_dt if replay.speed_is_setpoint else 0.0)
        np_V = np.asarray(replay.speed, dtype=float)
        np_cnt = np_T.size
    ev_tol = np.array([1e-10, 1e-6, 1e-10, 1e-3, 1e-3, 1e-3])
    # at the stop from the start (released at once if the net force pulls it off)
    at_stop0 = bool(y0[0] <= m.x_stop + 1e-12)
    if at_stop0:
        y0[0], y0[1] = m.x_stop, 0.0
    # the kernel integrates the oil masses (see servo_kernel.rhs)
    y0 = y0.copy()
    y0[2] = float(m.oil_ci(y0[2])[0]) * 2.0 * (m.V_ci0 - m.A_ci * y0[0])
    y0[3] = float(m.oil_p(y0[3])[0]) * m.V_p
    status, t_fail, out, out_t, ev_t = k.run(
        P, rx, ry, rm, ex, ey, em, np_T, np_V, np_cnt, sv_T, sv_V, C, vp_x, vp_v, pk_t, pk_p,
        y0, t0, n_out, sub, hh, at_stop0, ev_tol, _SCALE, jac_every,
    )
    if status != 0:
        i = max(0, int(np.searchsorted(out_t, t_fail)) - 1)
        raise SimulationError(f"servo simulation failed at t = {t_fail:.6g} s, state (x_s, v_s, p_ci, p_p, p_ac) near {out[i, :5].tolist()}")
    events = {name: float(ev_t[i]) for i, name in enumerate(("end_stop", "release", "melt_contact", "fill_end", "switch_over", "separation")) if np.isfinite(ev_t[i])}
    if controller is None:
        # the set point as logged (undelayed) when it was the input; unknown otherwise
        out[:, k.O_ND] = np.interp(out_t, replay.t_speed, replay.speed) if replay.speed_is_setpoint else np.nan
    return dict(t=out_t, out=out, events=events, h=hh)


def _run_scipy(m, replay, y0, t0, n_out, dt_out, method, rtol, atol, dp_reg, v_reg):
    from scipy.integrate import solve_ivp

    from imm_ident.sim import servo_kernel as k

    t_grid = t0 + dt_out * np.arange(n_out)
    t_end = t_grid[-1]
    tn = np.asarray(replay.t_speed, dtype=float) + (m.t_dt if replay.speed_is_setpoint else 0.0)
    vn = np.asarray(replay.speed, dtype=float)
    tv, vv = _valve_arrays(replay)
    n_of = lambda t: float(np.interp(t, tn, vn))
    xsv_of = lambda t: float(np.interp(t, tv, vv))
    at_stop = bool(y0[0] <= m.x_stop + 1e-12)
    contact = m.melt_model != "none" and y0[0] <= m.x_sf0
    x_c = m.x_sf0
    filled = False
    t_fe, r_fe = math.inf, 0.0
    events: dict[str, float] = {}
    atol_v = np.array([1e-9, 1e-9, 10.0, 10.0, 10.0]) if atol is None else np.array([atol[k_] for k_ in ("x", "v", "p", "p", "p")])
    ys, stops, fills = [], [], []
    n_rec = 0
    t, y = t0, y0.copy()
    nfev = 0
    while t < t_end - 1e-12:
        st, fl, tfe, rfe, ct, xc = at_stop, filled, t_fe, r_fe, contact, x_c

        def f(tt, yy):
            return python_rhs(tt, yy, m, n_of(tt), xsv_of(tt), st, ct, fl, tfe, rfe, dp_reg, v_reg)[0]

        evs, names = [], []

        def ev_stop(tt, yy):
            return yy[0] - m.x_stop

        def ev_release(tt, yy):
            return -python_rhs(tt, yy, m, n_of(tt), xsv_of(tt), True, ct, fl, tfe, rfe, dp_reg, v_reg)[1]

        def ev_contact(tt, yy):
            return yy[0] - xc

        def ev_separation(tt, yy):
            return yy[4] - m.p0

        def ev_fill(tt, yy):
            g = yy[0] - m.x_sfe
            return min(g, m.pressure_limit - yy[4]) if m.pressure_limit > 0 else g

        for fn, name, active in (
            (ev_stop, "end_stop", not st),
            (ev_release, "release", st),
            (ev_contact, "melt_contact", m.melt_model != "none" and not ct),
            (ev_separation, "separation", m.melt_model != "none" and ct),
            (ev_fill, "fill_end", m.mold is not None and ct and not fl),
        ):
            if active:
                fn.terminal = True
                fn.direction = -1
                evs.append(fn)
                names.append(name)
        sol = solve_ivp(f, (t, t_end), y, method=method, rtol=rtol, atol=atol_v, events=evs or None, dense_output=True)
        nfev += sol.nfev
        if sol.status < 0:
            raise SimulationError(f"solve_ivp ({method}) failed at t = {sol.t[-1]:.6g} s: {sol.message}")
        t_new = float(sol.t[-1])
        last = n_out if t_new >= t_end - 1e-12 else int(np.searchsorted(t_grid, t_new, side="right"))
        idx = np.arange(n_rec, last)
        if idx.size:
            ys.append(sol.sol(t_grid[idx]).T)
            stops.extend([st] * idx.size)
            fills.extend([fl] * idx.size)
            n_rec = last
        y = sol.y[:, -1].copy()
        t = t_new
        if sol.status == 1:
            fired = [names[i] for i, te in enumerate(sol.t_events) if te.size]
            name = fired[0]
            events.setdefault(name, t)
            if name == "end_stop":
                y[0], y[1] = m.x_stop, 0.0
                at_stop = True
                if python_rhs(t, y, m, n_of(t), xsv_of(t), True, contact, filled, t_fe, r_fe, dp_reg, v_reg)[1] > 0:
                    at_stop = False
            elif name == "release":
                at_stop = False
            elif name == "melt_contact":
                contact = True
                y[4] = m.p0
            elif name == "separation":
                contact = False
                x_c = y[0]
                y[4] = m.p0
            elif name == "fill_end":
                filled = True
                t_fe = t
                r_fe = float(m.r_no_x_at(y[0]))
    Y = np.vstack(ys)[:n_out]
    out = np.zeros((n_out, k.N_OUT))
    out[:, :5] = Y
    tt = t_grid
    out[:, k.O_NP] = np.interp(tt, tn, vn)
    out[:, k.O_DNP] = _slope(tt, tn, vn)
    out[:, k.O_ND] = np.interp(tt, np.asarray(replay.t_speed), vn) if replay.speed_is_setpoint else np.nan
    out[:, k.O_XSV] = np.interp(tt, tv, vv)
    out[:, k.O_STOP] = np.asarray(stops[:n_out], dtype=float)
    out[:, k.O_FILLED] = np.asarray(fills[:n_out], dtype=float)
    if "fill_end" in events:
        out[:, k.O_FILLED] = tt >= events["fill_end"]
    return dict(t=tt, out=out, events=events, nfev=nfev)


def _slope(t, T, V):
    """Slope of the piecewise-linear series (T, V) at t (0 outside)."""
    T = np.asarray(T, dtype=float)
    V = np.asarray(V, dtype=float)
    if T.size < 2:
        return np.zeros_like(t)
    i = np.clip(np.searchsorted(T, t, side="right") - 1, 0, T.size - 2)
    s = np.diff(V) / np.diff(T)
    return np.where((t < T[0]) | (t >= T[-1]), 0.0, s[i])


def _response(m: ServoMachine, raw: dict, meta: dict, controller) -> Response:
    from imm_ident.models import mechanics
    from imm_ident.sim import servo_kernel as k

    t = raw["t"]
    o = raw["out"]
    events = dict(raw["events"])
    x, v, pci, pp, pac = (o[:, i] for i in range(5))
    n_p = o[:, k.O_NP]
    dn = o[:, k.O_DNP]
    eta_hm = m.eta_hm_at(pp - m.p0)
    tau = pump.drive_torque(dn, n_p, pp, m.p0, m.V_th, eta_hm, m.J_p, m.d_c_mot, m.d_v_mot)  # eq. (10) rearranged
    q_no = np.zeros_like(t)
    r_no = np.full_like(t, np.nan)
    if m.mold is not None:
        t_fe = events.get("fill_end", math.inf)
        x_fe = float(np.interp(t_fe, t, x)) if math.isfinite(t_fe) else m.x_sfe
        r_no = moldm.filling_resistance(x, t, t_fe, x_fe, m.r_no_x_at, m.r_fz, m.t_fz1, m.t_fz2)  # eq. (25)
        q_no = moldm.mold_flow(pac, m.p0, r_no, m.n, m.A_no)  # eq. (23)
    F_fr = frictionm.cylinder_friction(v, m.d_v, m.d_q, m.d_c, m.v_t0)
    if m.melt_model != "none":
        F_fr = F_fr + frictionm.screw_friction(v, x, m.d_s_tilde, m.l_0, m.A_ac, m.n)
    F_tot = mechanics.total_force(pac, pci, F_fr, m.A_ac, m.A_ci, m.p0)
    n_d = o[:, k.O_ND]
    if controller is None and np.all(np.isnan(n_d)):
        n_d = n_p.copy()
    signals = {
        "screw_position": x,
        "screw_velocity": v,
        "cylinder_pressure": pci,
        "pump_pressure": pp,
        "melt_pressure": pac,
        "pump_speed": n_p,
        "pump_speed_setpoint": n_d,
        "motor_torque": tau,
        "servo_valve_opening": o[:, k.O_XSV],
        "q_no": q_no,
        "r_no": r_no,
        "friction_force": F_fr,
        "total_force": F_tot,
        "at_stop": o[:, k.O_STOP],
    }
    if m.melt_model == "tait":
        signals["melt_temperature"] = np.full_like(t, m.T_ac)
    phases = []
    t_a, t_b = float(t[0]), float(t[-1])
    if controller is not None:
        t_sw = events.get("switch_over", math.inf if controller.switch_over != "none" else t_a)
        if t_sw > t_a:
            phases.append(("velocity_control", t_a, min(t_sw, t_b)))
        if t_sw < t_b:
            phases.append(("pressure_control", max(t_sw, t_a), t_b))
    if m.melt_model != "none":
        t_c = events.get("melt_contact", t_a if x[0] <= m.x_sf0 else math.inf)
        t_f = events.get("fill_end", math.inf)
        if t_c > t_a:
            phases.append(("approach", t_a, min(t_c, t_b)))
        if m.mold is not None:
            if t_c < t_b:
                phases.append(("filling", t_c, min(t_f, t_b)))
            if t_f < t_b:
                phases.append(("packing", t_f, t_b))
        elif t_c < t_b:
            phases.append(("compression", t_c, t_b))
    meta = dict(meta)
    for key in ("h", "nfev"):
        if key in raw:
            meta[key] = raw[key]
    return Response(t=t, signals=signals, events=events, phases=tuple(phases), meta=meta)


def gauge(response: Response, name: str) -> np.ndarray:
    """A pressure signal of `response` as gauge pressure [Pa] (absolute minus p0)."""
    return np.asarray(response[name]) - float(response.meta.get("p0", 101325.0))


PRESSURES = ("cylinder_pressure", "pump_pressure", "melt_pressure")
LOG_CHANNELS = {
    "screw_position": "m",
    "screw_velocity": "m/s",
    "cylinder_pressure": "Pa",
    "pump_pressure": "Pa",
    "melt_pressure": "Pa",
    "pump_speed": "rev/s",
    "pump_speed_setpoint": "rev/s",
    "motor_torque": "N m",
    "servo_valve_opening": "1",
    "melt_temperature": "K",
}


def response_to_log(response: Response, metadata: Mapping | None = None, *, channels=None):
    """The canonical `Log` of a servo-pump response (logs.md): SI, pressures GAUGE.

    Parameters
    ----------
    response : from `simulate`
    metadata : experiment words (experiment, machine, mold, polymer); defaults from the
        response's meta
    channels : names to include (default: every canonical channel the response has;
        melt_pressure only if asked for or the polymer is in the barrel)
    """
    from imm_ident.logs.from_response import response_to_log as adapt

    names = list(channels) if channels is not None else [n for n in LOG_CHANNELS if n in response.signals]
    if channels is None and (metadata or {}).get("polymer") is None and not response.meta.get("polymer"):
        names = [n for n in names if n != "melt_pressure"]
    return adapt(response, names, LOG_CHANNELS, pressures=PRESSURES, ambient_pressure=float(response.meta.get("p0", 101325.0)),
                 source="imm_ident.sim.servo", metadata=metadata)


# ---- ready-made experiments ------------------------------------------------------------
def run_experiment(
    profile_dict: Mapping,
    experiment: str,
    *,
    mold: str | None = None,
    polymer: str | None = None,
    options: Mapping | None = None,
) -> Response:
    """Run one experiment of logs.md on the machine of a profile, with sane defaults.

    Parameters
    ----------
    profile_dict : a servo_pump profile (plain dict)
    experiment : 'dry_run' | 'melt_cushion' | 'injection'
    mold : mold id (injection; default: the first mold of the profile)
    polymer : polymer id (melt_cushion; injection defaults to the mold's polymer)
    options : overrides, see `imm_ident.sim.controller.EXPERIMENT_OPTIONS` and
        docs/models-servo.md: for every kind t_end (or duration) [s], dt_out, h, x_start [m],
        melt_model; controller fields (speed_profile, speed_positions, switch_over,
        switch_value, packing_times, packing_pressures, pressure_limit, ...);
        'speed' ('slow' | 'fast' | a speed [m/s]) for injection; 'cushion' (melt
        contact position [m]) and 'peak_pressure' [Pa gauge, cylinder] for melt_cushion.
    """
    from imm_ident.sim.controller import build_experiment

    machine, controller, kw = build_experiment(profile_dict, experiment, mold=mold, polymer=polymer, options=dict(options or {}))
    return simulate(machine, experiment=experiment, controller=controller, **kw)
