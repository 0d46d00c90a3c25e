"""Small synthetic injections for the unit tests of `imm_ident.fitters.filling`.

`make_trace` builds a `Prepared` log straight from the paper's equations (no log file, no
smoothing): the melt pressure is prescribed (a pressure-controlled filling, then a
packing program), the screw position follows from (21) solved for v_s,

    dx_s/dt = -(q_no / A_ac + dp_ac/dt / K),   q_no = A_no ((p_ac - p0) / r_no)^(1/n)  (23)

with r_no = r_no,x(x_s) before the fill end and (24) after it (25), integrated by
`solve_ivp` to 1e-9. The fitters then see the position through a 1 um encoder, the
pressure with white noise, and the pointwise ln r_no with white noise of a known level.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from imm_ident.fitters.filling import Prepared
from imm_ident.fitters.melt import MeltSignals, ProcessConstants
from imm_ident.models.antechamber import melt_compliance, polymer_bulk_modulus
from imm_ident.models.curves import curve_knots, evaluate_knots
from imm_ident.models.mold import mold_flow, r_no_packing
from imm_ident.models.oil import AMBIENT_PRESSURE

# the bundled servo machine's screw and polymer (examples/demo-servo-01.yaml)
CONSTANTS = ProcessConstants(A_ac=math.pi * 0.04**2 / 4.0, A_no=1.2566e-5, x_s0=0.008, p0=AMBIENT_PRESSURE,
                             beta=(1e9, 10.0, -5e-9), r_s=5e-12, n=0.35)
# the last 4 mm of its mold A: r_no,x rises steeply towards the fill end at 23.2 mm
X_FE = 0.0232
CURVE = {"x": [0.0232, 0.024, 0.026, 0.03], "y": [1.2e8, 6e7, 3.6e7, 3.3e7], "interpolation": "pchip"}
PACKING = {"r_fz": 1e8, "t_fz1": 0.05, "t_fz2": 0.1}


@dataclass(frozen=True)
class Trace:
    prep: Prepared
    t_fe: float  # true fill end time [s]


def _ramp(t: np.ndarray, levels: list[tuple[float, float]], width: float = 0.02) -> tuple[np.ndarray, np.ndarray]:
    """Pressure [Pa] through (time, level) corners with cosine ramps of `width` [s] from
    each corner to the next level, and its time derivative [Pa/s]."""
    p = np.full_like(t, levels[0][1], dtype=float)
    dp = np.zeros_like(t, dtype=float)
    for (_, a), (tb, b) in zip(levels[:-1], levels[1:]):
        u = np.clip((t - tb) / width, 0.0, 1.0)
        p += (b - a) * 0.5 * (1.0 - np.cos(math.pi * u))
        dp += np.where((u > 0) & (u < 1), (b - a) * 0.5 * math.pi / width * np.sin(math.pi * u), 0.0)
    return p, dp


def make_trace(*, x_start: float = 0.0272, p_fill: float = 6e7, packing: list[tuple[float, float]] | None = None,
               t_pack: float = 0.6, rate: float = 1000.0, sigma_p: float = 3e4, quantum: float = 1e-6,
               sd_ln_r: float = 0.02, seed: int = 1, c: ProcessConstants = CONSTANTS, curve: dict = CURVE,
               r_fz: float = PACKING["r_fz"], t_fz1: float = PACKING["t_fz1"], t_fz2: float = PACKING["t_fz2"]) -> Trace:
    """One synthetic injection: filling at `p_fill` [Pa gauge] (ramped up from half of it)
    from `x_start` [m] to the fill end X_FE, then the `packing` program, (time after the
    fill end [s], gauge pressure [Pa]) corners, for `t_pack` [s]."""
    packing = packing if packing is not None else [(0.0, p_fill), (0.12, 1.3 * p_fill), (0.3, 0.7 * p_fill)]
    fill_levels = [(0.0, 0.5 * p_fill), (0.0, p_fill)]
    knots = curve_knots(curve)

    def r_x(x):
        return evaluate_knots(knots, np.clip(x, X_FE, curve["x"][-1]))

    r_fe = float(r_x(X_FE))

    def inv_k(x, p):
        return melt_compliance(x, p + c.p0, polymer_bulk_modulus(p + c.p0, *c.beta), c.x_s0, c.r_s)

    def filling(t, y):
        p, dp = _ramp(np.array([t]), fill_levels, 0.05)
        r = r_x(y)
        q = mold_flow(p + c.p0, c.p0, r, c.n, c.A_no)
        return -(q / c.A_ac + dp * inv_k(y, p))

    def at_fill_end(t, y):
        return y[0] - X_FE

    at_fill_end.terminal = True
    fill = solve_ivp(filling, (0.0, 5.0), [x_start], events=at_fill_end, dense_output=True, rtol=1e-9, atol=1e-12, max_step=5e-3)
    t_fe = float(fill.t_events[0][0])

    def pack(t, y):
        p, dp = _ramp(np.array([t - t_fe]), packing)
        r = r_no_packing(t, t_fe, r_fe, r_fz, t_fz1, t_fz2)
        q = mold_flow(p + c.p0, c.p0, r, c.n, c.A_no)
        return -(q / c.A_ac + dp * inv_k(y, p))

    sol = solve_ivp(pack, (t_fe, t_fe + t_pack), [X_FE], dense_output=True, rtol=1e-9, atol=1e-12, max_step=5e-3)
    t = np.arange(0.0, t_fe + t_pack, 1.0 / rate)
    before = t < t_fe
    x = np.where(before, fill.sol(np.minimum(t, t_fe))[0], sol.sol(np.maximum(t, t_fe))[0])
    p_f, dp_f = _ramp(t, fill_levels, 0.05)
    p_p, dp_p = _ramp(t - t_fe, packing)
    p = np.where(before, p_f, p_p)
    dp = np.where(before, dp_f, dp_p)
    r = np.where(before, r_x(x), r_no_packing(t, t_fe, r_fe, r_fz, t_fz1, t_fz2))
    q = mold_flow(p + c.p0, c.p0, r, c.n, c.A_no)
    rng = np.random.default_rng(seed)
    p_meas = p + rng.normal(0.0, sigma_p, t.size)
    x_meas = np.round(x / quantum) * quantum if quantum > 0 else x
    ln_r = np.log(r) + rng.normal(0.0, sd_ln_r, t.size)
    sd = np.full(t.size, sd_ln_r)
    v = np.gradient(x, t)
    sig = MeltSignals(log=f"synthetic-{seed}", t=t, x_s=x, v_s=v, a_s=np.gradient(v, t), p_ac=p, dp_dt=dp, p_raw=p_meas,
                      source="melt_pressure", valid=np.ones(t.size, dtype=bool), sigma_p=sigma_p, sigma_v=1e-5, sigma_dp=1e5,
                      window=0.008)
    prep = Prepared(sig, i_move=0, i_f0=0, x_f0=x_start, x_f0_sd=math.nan, t_f0=0.0, offset=0.0, q=q, ln_r=ln_r, sd_ln_r=sd,
                    sd_q=np.zeros(t.size), x_raw=x_meas, p_pack=p_meas, sigma_pack=sigma_p, pack_source="melt_pressure",
                    x_quantum=quantum)
    return Trace(prep, t_fe)
