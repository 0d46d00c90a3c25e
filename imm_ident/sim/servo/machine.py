"""The servo-pump machine's numbers: `ServoMachine`, built from a profile (the paper, seeds/001).

    machine = ServoMachine.from_profile(profile, mold="A")   # SI, pressures absolute

The parameters of eqs. (1)-(25) under the paper's symbols, with the polymer in the
barrel and the mold at the nozzle the experiment has, and the pieces of the model the
simulator's Python paths evaluate from `imm_ident.models` (oil properties, the melt's
bulk modulus, the profile curves). Also the simulator's numerical regularisations,
which the compiled and the Python right-hand side share.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any, Mapping

from imm_ident.errors import BadInput, ProfileError
from imm_ident.models import antechamber, curves, oil
from imm_ident.sim._profile import curve, number, section

#: who needs the values, in the 'missing' errors of `from_profile`
NEEDED_BY = "servo-pump model"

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
        num = lambda key: number(profile, key, NEEDED_BY)  # noqa: E731
        D = num("constants.screw_diameter")
        p0 = num("constants.ambient_pressure")
        pvl = num("oil.vapour_pressure_lower")
        kw: dict[str, Any] = dict(
            A_ac=math.pi * D * D / 4.0,
            A_ci=num("constants.cylinder_area"),
            V_ci0=num("constants.cylinder_volume_at_zero"),
            V_p=num("constants.supply_line_volume"),
            V_th=num("constants.pump_displacement"),
            m_s=num("constants.moving_mass"),
            x_stop=num("constants.end_stop_position"),
            x_s0=num("constants.screw_dead_length"),
            l_0=num("constants.wetted_length"),
            A_no=num("constants.nozzle_area"),
            alpha_sv=num("constants.valve_contraction"),
            A_sv=num("constants.valve_area"),
            p0=p0,
            d_v=num("friction.d_v"),
            d_q=num("friction.d_q"),
            d_c=num("friction.d_c"),
            v_t0=num("friction.v_t0"),
            eta_vol0=num("pump.eta_vol0"),
            eta_voln=num("pump.eta_voln"),
            p_voln=num("pump.p_voln"),
            eta_hm=curve(profile, "pump.eta_hm", NEEDED_BY),
            J_p=num("pump.inertia"),
            d_c_mot=num("pump.d_c_mot"),
            d_v_mot=num("pump.d_v_mot"),
            t_dt=num("pump.dead_time"),
            rho0=num("oil.density"),
            beta_ci=tuple(num(f"oil.cylinder.{k}") for k in ("beta0", "beta1", "beta2")),
            beta_p=tuple(num(f"oil.supply_line.{k}") for k in ("beta0", "beta1", "beta2")),
            p_vap_u=num("oil.vapour_pressure_upper"),
            p_vap_l=pvl,
            rho_gas_l=pvl / (AIR_GAS_CONSTANT * OIL_TEMPERATURE),
        )
        if mold is not None:
            molds = section(profile, "molds", NEEDED_BY)
            if mold not in molds:
                raise ProfileError(f"no mold '{mold}' in 'molds' (has: {', '.join(sorted(molds))})")
            m = molds[mold]
            if polymer is None:
                polymer = m.get("polymer")
            where = f"molds.{mold}"
            kw.update(
                mold=mold,
                x_sf0=num(f"{where}.fill_start"),
                x_sfe=num(f"{where}.fill_end") if "fill_end" in m else -math.inf,
                r_no_x=curve(profile, f"{where}.r_no_x", NEEDED_BY),
                r_fz=num(f"{where}.r_fz"),
                t_fz1=num(f"{where}.t_fz1"),
                t_fz2=num(f"{where}.t_fz2"),
                pressure_limit=(num(f"{where}.pressure_limit") + p0) if "pressure_limit" in m else 0.0,
            )
            if "fill_end" not in m and "pressure_limit" not in m:
                raise ProfileError(f"missing {where}.fill_end (or {where}.pressure_limit, Remark 4; needed by the {NEEDED_BY})")
        if polymer is not None:
            polys = section(profile, "polymers", NEEDED_BY)
            if polymer not in polys:
                raise ProfileError(f"no polymer '{polymer}' in 'polymers' (has: {', '.join(sorted(polys))})")
            where = f"polymers.{polymer}"
            model = melt_model or "polynomial"
            if model not in ("polynomial", "tait"):
                raise BadInput(f"melt model '{model}' is not 'polynomial' or 'tait'")
            kw.update(
                polymer=polymer,
                melt_model=model,
                n=num(f"{where}.flow_index"),
                r_s=num(f"{where}.screw_stiffness"),
                d_s_tilde=num(f"{where}.screw_friction"),
            )
            if model == "polynomial":
                kw["beta_ac"] = tuple(num(f"{where}.bulk_modulus.{k}") for k in ("beta0", "beta1", "beta2"))
            else:
                kw["tait"] = tuple(num(f"{where}.tait.{k}") for k in ("b1", "b2", "b3", "b4", "b5", "b6", "b7", "b8", "b9", "c1"))
                kw["T_ac"] = num(f"{where}.melt_temperature")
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
        k += m.A_ac / float(antechamber.melt_compliance(0.0, 0.0, m.beta_ac[0], m.x_s0, m.r_s))
    return math.sqrt(k / m.m_s)
