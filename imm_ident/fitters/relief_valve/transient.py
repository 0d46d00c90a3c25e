"""The relief valve's transient (thesis 6.1.4.1): a second-order step response with dead time.

Each relief-voltage step with a steady level before and after gives a window of the
pressure (`step_windows`); natural frequency, damping ratio and delay are fitted jointly
over the steps (`fit_transient`), from starts found on the mean normalised response
(`initial_transient`). Steps that do not follow a free second-order response (a rise the
flow cannot fill, `fill_rate_fn`; a step unlike the others, `odd_steps`) are left out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, NamedTuple, Sequence

import numpy as np

from imm_ident.fitters import segments as seg
from imm_ident.fitters.core import access
from imm_ident.fitters.relief_valve.steady import ReliefLog
from imm_ident.models.relief_valve import second_order_step
from imm_ident.fitters.core.multistart import best_of


class StepWindow(NamedTuple):
    """The pressure over the plateau after one relief-voltage step."""

    t: np.ndarray  # [s]
    p: np.ndarray  # gauge [Pa]
    t_step: float  # the command's step [s]
    p_from: float  # steady pressure before the step [Pa]
    p_to: float  # and after it
    log: str


@dataclass(frozen=True)
class SecondOrder:
    """A second-order step response with dead time (6.1.4.1)."""

    natural_frequency: float  # [rad/s]
    damping_ratio: float  # [1]
    delay: float  # [s]


@dataclass
class TransientFit:
    """The joint fit over the steps that rise freely (`wins`; empty: no transient)."""

    result: Any  # lmfit MinimizerResult of the last joint fit (natural_frequency, damping_ratio, delay)
    residual: Callable[[Any], np.ndarray]  # model - data over `wins` [Pa], of lmfit Parameters
    wins: list[StepWindow]
    sigma: float  # the pressure's noise [Pa]
    dt: float  # the finest sample period of the logs [s]
    warnings: list[str] = field(default_factory=list)


def step_windows(rls: Sequence[ReliefLog], steady: dict[tuple[str, float], float], horizon: float) -> list[StepWindow]:
    """Per step: the pressure over the plateau after it (up to `horizon` s), with the steady
    levels before and after (`steady`, keyed by log and plateau end)."""
    wins = []
    for rl in rls:
        for st in rl.steps:
            a = steady.get((rl.name, st.before.t_end))
            b = steady.get((rl.name, st.after.t_end))
            if a is None or b is None or abs(b - a) < 1.0:
                continue
            m = (rl.t >= st.t_step - 0.05) & (rl.t <= min(st.t_step + horizon, st.after.t_end))
            if m.sum() < 10:
                continue
            wins.append(StepWindow(rl.t[m], rl.p[m], st.t_step, a, b, rl.name))
    return wins


def initial_transient(wins: Sequence[StepWindow], dt: float) -> SecondOrder:
    """Starting values from the mean normalised step response, over a grid of starts."""
    import lmfit

    T = np.arange(0.0, min(w[0][-1] - w[2] for w in wins), dt)
    acc = np.zeros_like(T)
    wsum = 0.0
    for t, p, ts, a, b, _ in wins:
        g = (np.interp(ts + T, t, p) - a) / (b - a)
        acc += (b - a) ** 2 * g
        wsum += (b - a) ** 2
    g = acc / wsum
    wmax = min(math.pi / dt, 2000.0)
    grid = [(wn, z, d) for wn in np.geomspace(3.0, wmax, 18) for z in (0.15, 0.3, 0.5, 0.75, 1.2)
            for d in np.linspace(0.0, min(0.2, T[-1] / 3), 11)]
    sse = [float(np.sum((second_order_step(T, 0.0, 0.0, 1.0, wn, z, d) - g) ** 2)) for wn, z, d in grid]
    order = np.argsort(sse)

    def run(i):
        wn, z, d = grid[int(i)]
        pars = lmfit.Parameters()
        pars.add("wn", value=wn, min=0.5, max=math.pi / dt)
        pars.add("z", value=z, min=0.02, max=3.0)
        pars.add("d", value=d, min=0.0, max=max(T[-1] / 2, dt))
        return lmfit.minimize(lambda pp: second_order_step(T, 0.0, 0.0, 1.0, pp["wn"].value, pp["z"].value, pp["d"].value) - g, pars, method="leastsq")

    best, _ = best_of(order[:3], run)
    return SecondOrder(best.params["wn"].value, best.params["z"].value, best.params["d"].value)


def odd_steps(wins: Sequence[StepWindow], wn: float, zeta: float, delay: float, sigma: float) -> np.ndarray:
    """Steps whose own second-order fit is far from the others' (robust, needs 5 steps).

    Each step is fitted alone from the joint values; a step whose natural frequency or
    damping ratio differs from the median of all steps by more than 20 % (and 5 robust
    spreads) follows some other law -- a rise limited by the flow, a disturbance.
    """
    from scipy.optimize import least_squares

    n = len(wins)
    if n < 5:
        return np.zeros(n, dtype=bool)
    est = np.zeros((n, 2))
    for i, (t, p, ts, a, b, _) in enumerate(wins):
        r = least_squares(
            lambda q: (second_order_step(t, ts, a, b, q[0], q[1], q[2]) - p) / sigma,
            [wn, zeta, delay], bounds=([0.5, 0.02, 0.0], [np.inf, 3.0, np.inf]), loss="soft_l1", f_scale=3.0, max_nfev=60,
        )
        est[i] = r.x[:2]
    bad = np.zeros(n, dtype=bool)
    for j in range(2):
        med = float(np.median(est[:, j]))
        mad = 1.4826 * float(np.median(np.abs(est[:, j] - med)))
        bad |= np.abs(est[:, j] - med) > max(0.2 * abs(med), 5 * mad)
    return bad


def max_unit_rate(wn: float, zeta: float) -> float:
    """Largest slope [1/s] of the unit second-order step response (6.1.4.1), numerically."""
    T = np.linspace(0.0, 20.0 / max(wn * min(zeta, 1.0), 1e-6), 4001)
    g = second_order_step(T, 0.0, 0.0, 1.0, wn, zeta, 0.0)
    return float(np.max(np.diff(g) / np.diff(T)))


def fill_rate_fn(rl: ReliefLog, profile: dict) -> Callable[[float], float] | None:
    """p -> fastest line-pressure rise the flow valve can feed [Pa/s] (6.2, 6.5), or None.

    Needs the flow valve's curve and the constants in the profile and the flow-valve
    voltage in the log (its median over the steps); the ram is fixed, so all the flow
    compresses the line: dP/dt = K_v(V) sqrt(P_sup - p) beta / V_l.
    """
    from imm_ident.models.flow_valve import flow_coefficient, valve_flow

    curve = (profile.get("flow_valve") or {}).get("flow_coefficient")
    keys = ("flow_valve.dead_zone_voltage", "flow_valve.saturation_voltage", "constants.supply_pressure",
            "constants.line_volume", "oil.bulk_modulus")
    if rl.Vf is None or not isinstance(curve, dict) or not all(access.has_value(profile, k) for k in keys):
        return None
    dz, sat, p_sup, V_l, beta = (access.value(profile, k, needed_by="relief-valve") for k in keys)
    V = float(np.median(rl.Vf[rl.t > rl.t[-1] * 0.1]))
    K = float(flow_coefficient(V, curve["x"], curve["y"], dz, sat, curve.get("interpolation", "linear")))
    return lambda p: float(valve_flow(K, p_sup, p)) * beta / V_l


def _joint_residual(wins: Sequence[StepWindow]) -> Callable[[Any], np.ndarray]:
    def tres(pp):
        wn, z, d = pp["natural_frequency"].value, pp["damping_ratio"].value, pp["delay"].value
        return np.concatenate([second_order_step(t, ts, a, b, wn, z, d) - p for t, p, ts, a, b, _ in wins])

    return tres


def fit_transient(wins: Sequence[StepWindow], rls: Sequence[ReliefLog], profile: dict, *, horizon: float) -> TransientFit:
    """Natural frequency, damping ratio and delay fitted jointly over the steps (6.1.4.1).

    Robust (soft-L1) least squares from `initial_transient`'s start, over 10 time
    constants of the envelope after the delay. A rise the flow cannot follow (a small flow
    fills the line slower than the relief valve would let the pressure rise, thesis
    6.1.4.1: 2 V cannot build 3.4e6 Pa fast) is no second-order response: such up-steps
    are left out, and so are steps whose rms is far above the others' and steps unlike the
    others (`odd_steps`); then the joint fit is repeated (4 rounds at most). Fewer than two
    free steps leave `wins` empty.
    """
    import lmfit

    warnings: list[str] = []
    dt = min(float(np.median(np.diff(rl.t))) for rl in rls)
    start = initial_transient(wins, dt)
    wn0, z0, d0 = start.natural_frequency, start.damping_ratio, start.delay
    # keep what the transient needs: 10 time constants of its envelope after the delay
    keep_t = min(horizon, d0 + 10.0 / max(z0 * wn0, 1e-3) + 0.05)
    wins = [StepWindow(t[t <= ts + keep_t], p[t <= ts + keep_t], ts, a, b, nm) for t, p, ts, a, b, nm in wins]
    tp = lmfit.Parameters()
    tp.add("natural_frequency", value=wn0, min=1.0, max=2 * math.pi / (2 * dt))
    tp.add("damping_ratio", value=z0, min=0.02, max=3.0)
    tp.add("delay", value=d0, min=0.0, max=horizon / 2)
    sigma_p = max(float(np.median([seg.noise_sigma(rl.p) for rl in rls])), 1.0)
    fill = {rl.name: fill_rate_fn(rl, profile) for rl in rls}
    n_all = len(wins)
    for _ in range(4):
        tfit = lmfit.minimize(_joint_residual(wins), tp, method="least_squares", loss="soft_l1", f_scale=3 * sigma_p)
        wn, z, d = (tfit.params[k].value for k in ("natural_frequency", "damping_ratio", "delay"))
        rms = np.array([np.sqrt(np.mean((second_order_step(t, ts, a, b, wn, z, d) - p) ** 2)) for t, p, ts, a, b, _ in wins])
        bad = rms > np.maximum(3 * np.median(rms), 2 * sigma_p)
        bad |= odd_steps(wins, wn, z, d, sigma_p)
        g = max_unit_rate(wn, z)
        for i, (t, p, ts, a, b, nm) in enumerate(wins):
            f = fill[nm]
            if f is not None and b > a and (b - a) * g > 0.7 * f(a):
                bad[i] = True
        if not bad.any():
            break
        keep = [w for w, bb in zip(wins, bad) if not bb]
        if len(keep) < 2:
            wins = keep
            break
        wins = keep
        tp = tfit.params
    if len(wins) < 2:  # one step alone does not determine the transient
        wins = []
    if len(wins) < n_all:
        warnings.append(
            f"{n_all - len(wins)} step(s) do not follow a free second-order response (the flow cannot fill the "
            "line as fast) and are left out of the transient fit"
        )
    free_logs = {w.log for w in wins}
    for rl in rls:
        if rl.steps and rl.name not in free_logs:
            warnings.append(f"{rl.name}: no step rises freely (the flow valve feeds too little to fill the line as "
                            "fast as the relief valve lets the pressure rise): left out of the transient fit")
    return TransientFit(tfit, _joint_residual(wins), wins, sigma_p, dt, warnings)
