"""Melt pressure, screw motion and flow into the mold, as the process fitters see them.

Shared by the process fitters (`filling`, `flow-index`) and by any fitter that needs
the melt pressure of an injection or melt-cushion log:

- the melt pressure p_ac from the melt sensor when the log has one, else from the
  cylinder pressure by the force balance (1) of the paper, with the fitted cylinder
  friction (2), the screw-barrel friction (3)-(4) and the inertia term of (5);
- the screw velocity from `screw_velocity`, or from the position when it is absent;
- the volume flow into the mold q_no from (21) solved for it, with the polymer bulk
  modulus (20) and the screw stiffness of (15).

Everything is put on one uniform time grid and smoothed by Savitzky-Golay filters whose
window is given in seconds, so that logs at 1 kHz and at 250 Hz are treated alike.
Pressures in `MeltSignals` are gauge, as in logs; the models get absolute pressures.

[1] Froehlich, Kemmetmueller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (seeds/001).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.fitters.core import upstream
from imm_ident.fitters.core.access import ambient, constant, has_value, value
from imm_ident.logs.model import Log


@dataclass(frozen=True)
class ProcessConstants:
    """The profile values the process model needs, in SI (absolute pressures)."""

    A_ac: float  # screw cross-section [m^2], A_ac = D_s^2 pi / 4 (Sec. 3.3.1 of [1])
    A_no: float  # nozzle area [m^2]
    x_s0: float  # screw dead length [m] (15)
    p0: float  # ambient pressure [Pa]
    beta: tuple[float, float, float]  # polymer bulk modulus beta0 [Pa], beta1 [1], beta2 [1/Pa] (20)
    r_s: float  # screw stiffness [m/Pa] (15)
    n: float | None = None  # flow behaviour index [1] (23), None when not known yet
    # force balance (1), only when the log has no melt sensor
    A_ci: float | None = None
    m_s: float | None = None
    x_stop: float = 0.0
    friction: tuple[float, float, float, float] | None = None  # d_v, d_q, d_c, v_t0 (2)
    l_0: float | None = None
    d_s_tilde: float | None = None  # (4); None: screw-barrel friction left out
    defaults: tuple[Any, ...] = ()  # `core.upstream.Default`s used for values the profile lacks
    uses: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()


def process_constants(
    profile: dict[str, Any],
    polymer: str,
    *,
    force_balance: bool,
    need_flow_index: bool,
    needed_by: str,
) -> ProcessConstants:
    """Collect what the process model needs from the profile (`core.access`: a missing value
    is a ProfileError naming the key and the command that provides it).

    Parameters
    ----------
    profile : the plain profile mapping (profile.md)
    polymer : polymer id (``polymers.<id>``)
    force_balance : True when a log lacks the melt sensor, so that p_ac comes from (1)
    need_flow_index : True when n is required (filling); False lets n be None
    needed_by : the subsystem name for the messages
    """

    def con(name: str) -> float:
        return constant(profile, name, needed_by)

    def pol(name: str) -> float:
        return value(profile, ("polymers", polymer, name), needed_by=needed_by)

    uses = ["constants.screw_diameter", "constants.nozzle_area", "constants.screw_dead_length"]
    D_s = con("screw_diameter")
    A_no = con("nozzle_area")
    x_s0 = con("screw_dead_length")
    p0 = ambient(profile)  # logs.md: AMBIENT_PRESSURE unless the profile says otherwise
    if has_value(profile, "constants.ambient_pressure"):
        uses.append("constants.ambient_pressure")
    beta = tuple(value(profile, ("polymers", polymer, "bulk_modulus", k), needed_by=needed_by) for k in ("beta0", "beta1", "beta2"))
    r_s = pol("screw_stiffness")
    uses += [f"polymers.{polymer}.bulk_modulus", f"polymers.{polymer}.screw_stiffness"]
    n = None
    poly = profile.get("polymers", {}).get(polymer, {})
    if need_flow_index or (force_balance and "flow_index" in poly):
        n = pol("flow_index")
        uses.append(f"polymers.{polymer}.flow_index")
    warnings: list[str] = []
    kw: dict[str, Any] = {}
    if force_balance:
        kw["A_ci"] = con("cylinder_area")
        kw["m_s"] = con("moving_mass")
        uses += ["constants.cylinder_area", "constants.moving_mass"]
        if "end_stop_position" in profile.get("constants", {}):
            kw["x_stop"] = con("end_stop_position")
        # a friction value the friction fit left undetermined (v_t0): its sourced default
        used: list[upstream.Default] = []

        def friction(k: str) -> float:
            if f"friction.{k}" in upstream.defaults():
                return upstream.value(profile, ("friction", k), needed_by=needed_by, used=used)
            return value(profile, ("friction", k), needed_by=needed_by)

        kw["friction"] = tuple(friction(k) for k in ("d_v", "d_q", "d_c", "v_t0"))
        kw["defaults"] = tuple(used)
        warnings.extend(upstream.warning(d, needed_by) for d in used)
        uses.append("friction")
        if "screw_friction" in poly:
            kw["d_s_tilde"] = pol("screw_friction")
            kw["l_0"] = con("wetted_length")
            uses += [f"polymers.{polymer}.screw_friction", "constants.wetted_length"]
        else:
            warnings.append(
                f"polymers.{polymer}.screw_friction not in the profile: the screw-barrel friction (3)-(4) is left out of the force balance"
            )
    if not all(math.isfinite(v) for v in (D_s, A_no, x_s0, p0, r_s, *beta)):
        raise BadInput(f"profile: a process constant is not finite (needed by fit {needed_by})")
    return ProcessConstants(
        A_ac=math.pi * D_s**2 / 4.0,
        A_no=A_no,
        x_s0=x_s0,
        p0=p0,
        beta=beta,  # type: ignore[arg-type]
        r_s=r_s,
        n=n,
        uses=tuple(uses),
        warnings=tuple(warnings),
        **kw,
    )


@dataclass(frozen=True)
class MeltSignals:
    """One log on a uniform grid: screw motion and melt pressure (gauge) [SI]."""

    log: str
    t: np.ndarray  # [s]
    x_s: np.ndarray  # screw position [m]
    v_s: np.ndarray  # screw velocity [m/s], negative while injecting
    a_s: np.ndarray  # screw acceleration [m/s^2]
    p_ac: np.ndarray  # melt pressure, gauge, smoothed [Pa]
    dp_dt: np.ndarray  # its time derivative [Pa/s]
    p_raw: np.ndarray  # melt pressure, gauge, unsmoothed [Pa]
    source: str  # "melt_pressure" or "force balance (1)"
    valid: np.ndarray  # False where p_ac cannot be had (at the end stop)
    sigma_p: float  # noise of p_raw [Pa] (robust estimate)
    sigma_v: float  # noise of v_s after smoothing [m/s]
    sigma_dp: float  # noise of dp_dt after smoothing [Pa/s]
    window: float  # smoothing window [s]
    channels: tuple[str, ...] = ()
    notes: tuple[str, ...] = field(default_factory=tuple)

    @property
    def dt(self) -> float:
        return float(self.t[1] - self.t[0])


def _odd_window(seconds: float, dt: float, minimum: int) -> int:
    w = max(int(round(seconds / dt)), minimum)
    return w if w % 2 == 1 else w + 1


def _noise_sigma(y: np.ndarray) -> float:
    """Robust white-noise level from second differences (MAD), [unit of y]."""
    if y.size < 5:
        return 0.0
    d2 = np.diff(y, 2)
    return float(1.4826 * np.median(np.abs(d2 - np.median(d2))) / math.sqrt(6.0))


def _quantum(y: np.ndarray) -> float:
    """Smallest non-zero step between samples (an encoder count), 0 if none."""
    d = np.abs(np.diff(y))
    d = d[d > 0]
    return float(d.min()) if d.size else 0.0


def melt_signals(
    log: Log,
    constants: ProcessConstants,
    *,
    window: float = 0.008,
    needed_by: str = "filling",
    prefer_melt_sensor: bool = True,
) -> MeltSignals:
    """Screw motion and melt pressure of one log on a uniform grid.

    Parameters
    ----------
    log : an injection (or melt cushion) log with `screw_position` and `melt_pressure`
        or `cylinder_pressure`
    constants : from `process_constants` (with the force-balance values when the log has
        no melt sensor)
    window : Savitzky-Golay window [s] for velocity, acceleration and dp/dt; at least
        7 samples are used whatever the rate
    needed_by : subsystem name for the messages
    prefer_melt_sensor : use `melt_pressure` when present (False forces the force balance)

    Returns
    -------
    MeltSignals
    """
    from scipy.signal import savgol_coeffs, savgol_filter

    log.require("screw_position", needed_by=needed_by)
    use_sensor = prefer_melt_sensor and "melt_pressure" in log
    if not use_sensor:
        if "cylinder_pressure" not in log:
            log.require("melt_pressure", needed_by=needed_by)  # names the melt sensor first
        if constants.friction is None or constants.A_ci is None or constants.m_s is None:
            raise BadInput(f"log has no melt_pressure: the force balance (1) needs the friction and cylinder constants (fit {needed_by})", path=log.path)
    pname = "melt_pressure" if use_sensor else "cylinder_pressure"
    names = ["screw_position", pname] + (["screw_velocity"] if "screw_velocity" in log else [])
    rate = max(log[n].rate for n in ("screw_position", pname))
    if not math.isfinite(rate) or rate <= 0:
        raise BadInput(f"channel {pname} or screw_position has fewer than two samples", path=log.path)
    df = log.resample(rate=rate, channels=names)
    df = df.dropna()
    if len(df) < 20:
        raise BadInput(f"too few common samples of {', '.join(names)} ({len(df)})", path=log.path)
    t = df.index.to_numpy(dtype=float)
    dt = float(np.median(np.diff(t)))
    w = _odd_window(window, dt, 7)
    w_p = _odd_window(window / 2.0, dt, 5)  # pressure: half the window, steep rises matter
    x_raw = df["screw_position"].to_numpy(dtype=float)
    x_s = savgol_filter(x_raw, w, 3)
    if "screw_velocity" in df:
        v_raw = df["screw_velocity"].to_numpy(dtype=float)
        v_s = savgol_filter(v_raw, w, 3)
        a_s = savgol_filter(v_raw, w, 3, deriv=1, delta=dt)
        sigma_v = _noise_sigma(v_raw) * float(np.linalg.norm(savgol_coeffs(w, 3)))
    else:
        v_s = savgol_filter(x_raw, w, 3, deriv=1, delta=dt)
        # white noise plus the quantum of an encoder (uniform, q / sqrt(12))
        sig_x = max(_noise_sigma(x_raw), _quantum(x_raw) / math.sqrt(12.0))
        sigma_v = sig_x * float(np.linalg.norm(savgol_coeffs(w, 3, deriv=1, delta=dt)))
        a_s = savgol_filter(x_raw, _odd_window(2 * window, dt, 9), 3, deriv=2, delta=dt)
    valid = np.ones(t.size, dtype=bool)
    notes: list[str] = []
    if use_sensor:
        p_raw = df["melt_pressure"].to_numpy(dtype=float)
        source = "melt_pressure"
    else:
        p_raw = _force_balance(df["cylinder_pressure"].to_numpy(dtype=float), x_s, v_s, a_s, constants)
        source = "force balance (1)"
        # at the end stop the stop's reaction force enters (5): no melt pressure there
        valid = x_s > constants.x_stop + 2e-4
    p_ac = savgol_filter(p_raw, w_p, 2)
    dp_dt = savgol_filter(p_raw, w_p, 2, deriv=1, delta=dt)
    sigma_p = _noise_sigma(p_raw)
    sigma_dp = sigma_p * float(np.linalg.norm(savgol_coeffs(w_p, 2, deriv=1, delta=dt)))
    return MeltSignals(
        log=log.name,
        t=t,
        x_s=x_s,
        v_s=v_s,
        a_s=a_s,
        p_ac=p_ac,
        dp_dt=dp_dt,
        p_raw=p_raw,
        source=source,
        valid=valid,
        sigma_p=sigma_p,
        sigma_v=sigma_v,
        sigma_dp=sigma_dp,
        window=w * dt,
        channels=tuple(names),
        notes=tuple(notes),
    )


def _force_balance(p_ci_gauge: np.ndarray, x_s, v_s, a_s, c: ProcessConstants) -> np.ndarray:
    """Melt pressure (gauge) [Pa] from the cylinder pressure by (1) and (5) of [1].

    m_s dv_s/dt = A_ac (p_ac - p0) - 2 A_ci (p_ci - p0) - F_fr, solved for p_ac, with
    F_fr = F_fr,c (2) + F_fr,s (3)-(4).
    """
    from imm_ident.models.friction import cylinder_friction, screw_friction
    from imm_ident.models.mechanics import total_force

    d_v, d_q, d_c, v_t0 = c.friction  # type: ignore[misc]
    F_fr = cylinder_friction(v_s, d_v, d_q, d_c, v_t0)  # eq. (2)
    if c.d_s_tilde is not None and c.n is not None:
        F_fr = F_fr + screw_friction(v_s, x_s, c.d_s_tilde, c.l_0, c.A_ac, c.n)  # eqs. (3)-(4)
    p_ci = p_ci_gauge + c.p0
    # eq. (1) at p_ac = p0 is the force without the melt; the melt supplies the rest of (5)
    F_rest = total_force(c.p0, p_ci, F_fr, c.A_ac, c.A_ci, c.p0)
    return (c.m_s * a_s - F_rest) / c.A_ac  # type: ignore[operator]


def bulk_modulus(p_gauge: np.ndarray, c: ProcessConstants) -> np.ndarray:
    """Polymer bulk modulus (20) of [1] at the gauge pressure `p_gauge` [Pa] -> [Pa]."""
    from imm_ident.models.antechamber import polymer_bulk_modulus

    return polymer_bulk_modulus(np.asarray(p_gauge) + c.p0, *c.beta)


def mold_inflow(sig: MeltSignals, c: ProcessConstants) -> np.ndarray:
    """Volume flow into the mold q_no [m^3/s] from (21) of [1] solved for q_no.

    (21) is affine in q_no, dp/dt = K (-v_s - q_no / A_ac), so the model function evaluated
    at q_no = 0 and q_no = 1 gives K and hence q_no = A_ac (-v_s - dp/dt / K).
    """
    from imm_ident.models.antechamber import melt_pressure_derivative

    p_abs = sig.p_ac + c.p0
    beta = bulk_modulus(sig.p_ac, c)
    f0 = melt_pressure_derivative(p_abs, sig.x_s, sig.v_s, 0.0, beta, c.x_s0, c.r_s, c.A_ac)
    f1 = melt_pressure_derivative(p_abs, sig.x_s, sig.v_s, 1.0, beta, c.x_s0, c.r_s, c.A_ac)
    slope = np.asarray(f0, dtype=float) - np.asarray(f1, dtype=float)  # = K / A_ac per unit q_no
    with np.errstate(divide="ignore", invalid="ignore"):
        return (np.asarray(f0, dtype=float) - sig.dp_dt) / slope


def mold_inflow_sigma(sig: MeltSignals, c: ProcessConstants, sigma_v: float, sigma_dp: float) -> np.ndarray:
    """1-sigma noise of `mold_inflow` [m^3/s] from the velocity and dp/dt noise levels."""
    from imm_ident.models.antechamber import melt_compliance

    compliance = melt_compliance(sig.x_s, sig.p_ac + c.p0, bulk_modulus(sig.p_ac, c), c.x_s0, c.r_s)  # 1/K of (21) [m/Pa]
    return c.A_ac * np.hypot(sigma_v, compliance * sigma_dp)
