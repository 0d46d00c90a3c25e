"""The valve-controlled machine's numbers: `ValveMachine`, built from a profile (the thesis, Ch. 6).

`ValveMachine.from_profile(profile)` reads the constants, `flow_valve`, `relief_valve`,
`friction` and `oil` sections and checks their physical ranges; the machine's algebraic
steady stroke and relief setting are here too. `ValveMachine.simulate` replays two
valve voltages (`imm_ident.sim.valve.integration`).

Pressures: the models run in absolute pressure (p = p_gauge + ambient_pressure). The
pressure *settings* of the profile -- `supply_pressure`, `relief_pressure_max` and the
relief calibration -- are what a gauge on the machine reads, so gauge; they are
converted once, in `integration.pack_parameters`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from imm_ident.errors import ProfileError
from imm_ident.models.oil import AMBIENT_PRESSURE
from imm_ident.sim._profile import curve, number
from imm_ident.sim.response import Response

#: who needs the values, in the 'missing' errors of `from_profile`
NEEDED_BY = "valve machine's model"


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
        v = lambda key, default=None: number(profile, key, NEEDED_BY, default)  # noqa: E731
        m = cls(
            supply_pressure=v("constants.supply_pressure"),
            line_volume=v("constants.line_volume"),
            actuator_area=v("constants.actuator_area"),
            actuator_volume_at_zero=v("constants.actuator_volume_at_zero"),
            moving_mass=v("constants.moving_mass"),
            relief_pressure_max=v("constants.relief_pressure_max"),
            ambient_pressure=v("constants.ambient_pressure", AMBIENT_PRESSURE),
            dead_zone_voltage=v("flow_valve.dead_zone_voltage"),
            saturation_voltage=v("flow_valve.saturation_voltage"),
            flow_coefficient=curve(profile, "flow_valve.flow_coefficient", NEEDED_BY, min_knots=2),
            delay=v("flow_valve.delay"),
            orifice_coefficient=v("flow_valve.orifice_coefficient"),
            orifice_coefficient_packing=v("flow_valve.orifice_coefficient_packing"),
            leakage_coefficient=v("flow_valve.leakage_coefficient"),
            relief_calibration=curve(profile, "relief_valve.calibration", NEEDED_BY, min_knots=2),
            relief_natural_frequency=v("relief_valve.natural_frequency"),
            relief_damping_ratio=v("relief_valve.damping_ratio"),
            relief_delay=v("relief_valve.delay"),
            coulomb_force=v("friction.coulomb_force"),
            breakaway_velocity=v("friction.breakaway_velocity"),
            bulk_modulus=v("oil.bulk_modulus"),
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
    def relief_setting(self, V) -> np.ndarray:
        """Steady relief pressure at a voltage, gauge [Pa] (6.1.4.1), capped at relief_pressure_max."""
        from imm_ident.models.relief_valve import relief_calibration

        rc = self.relief_calibration
        return np.minimum(relief_calibration(V, rc["x"], rc["y"], rc["interpolation"]), self.relief_pressure_max)

    # --- integration (imm_ident.sim.valve.integration) ------------------------------------
    def _par(self, h: float, x_contact: float) -> np.ndarray:
        from imm_ident.sim.valve.integration import pack_parameters

        return pack_parameters(self, h, x_contact)

    def _run(self, t_start: float, duration: float, **kw: Any):
        """`integration.run` of this machine: (t, out, events, state)."""
        from imm_ident.sim.valve.integration import run

        r = run(self, t_start, duration, **kw)
        return r.t, r.out, r.events, r.state

    def simulate(self, t: np.ndarray, flow_valve_voltage: np.ndarray, relief_valve_voltage: np.ndarray, **options: Any) -> Response:
        """Replay the two valve voltages (logged inputs) and return the machine's response;
        the options (x0, contact_position, fixed, resets, initial pressures, dt,
        sample_rate, t_end) as `imm_ident.sim.valve.integration.simulate` lists them."""
        from imm_ident.sim.valve.integration import simulate

        return simulate(self, t, flow_valve_voltage, relief_valve_voltage, **options)
