r"""The Fisher information of an experiment, from the simulator's output sensitivities.

For the parameters theta (scaled: theta_j / s_j, `Parameter.scale`), an experiment whose
channels c are recorded at rate f_c with white noise of standard deviation sigma_c gives

.. math:: F = \sum_c \frac{f_c \Delta t}{\sigma_c^2} \sum_k S_c(t_k)^T S_c(t_k),
          \qquad S_c(t_k) = \partial y_c(t_k) / \partial \theta

on the simulator's output grid t_k (spacing Delta t). An experiment, planned or recorded
(`--have`), is replayed as the fitters and `validate --log` see it: its measured inputs
(the servo pump's speed, the valve machine's voltages) drive the simulator
(`imm_ident.replay.replay_log`) and every output channel the machine records is
compared. A candidate is first run under the machine controller, at the operating
point, to make the log it would record. The sensitivities are one-sided finite
differences of replays with each parameter moved by `STEP` of its scale (the kernels
locate their events exactly, so a difference is smooth through them).

Three terms come from how the parameters are read rather than from a replay:

- the servo pump's dead time: a replay takes the measured speed, which the dead time
  does not move; the pump fit reads it from the measured speed against the set point,
  n_p(t) = n_p^d(t - t_dt) (the paper's ideal speed loop, Sec. 3.2.2), so the pump
  speed channel adds dn_p^d/dt^2 / sigma^2 over the log;
- the flow valve's dead zone and saturation voltages: kinks of its curve (6.13) that
  move no plateau's flow until they cross a level, so their finite differences are zero;
  the fit brackets them between the sweep's levels (`bracket_information`);
- the packing parameters of (24), r_fz, t_fz1, t_fz2: they act through a flow into the
  mold of a few mm^3/s after the fill end, which in a replay would be read off the
  pressures to a precision no fit reaches. `fit filling` reads them from the screw
  position in packing with the measured melt pressure as input, a position offset per
  log, the end resistance r_no,t(t_fe) and a relative correction of the melt's
  compressibility as nuisance parameters (`fitters/filling/packing.py`); their
  information here is that fit's (`packing_information`).

A channel whose transducer may have a zero error (pressures, torque: the fitters read
each log's zeros) has that offset as a nuisance parameter; eliminating it (the Schur
complement of F) amounts to centring the channel's sensitivities over the log.

The channels and their noise are those of the drive's sensor presets
(`imm_ident.sim.presets`): sigma_c combines the noise with the quantisation step
(ADC span / 2^bits, or the resolution) as q / sqrt(12); a channel a sensor records as a
command (held, nearest) is an input, not an output.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

import numpy as np

from imm_ident import registry
from imm_ident.errors import BadInput, ProfileError, SimulationError
from imm_ident.plan.operating import OperatingPoint, with_values

#: relative step of the finite differences (of each parameter's scale)
STEP = 1.0e-3
#: channels whose zero error is a nuisance parameter of each log
OFFSET_CHANNELS = ("cylinder_pressure", "pump_pressure", "melt_pressure", "line_pressure", "motor_torque")
#: the parameters of (24), per mold, counted as `fit filling` reads them (module doc)
PACKING = ("r_fz", "t_fz1", "t_fz2")
#: the packing fit's window: until the melt pressure falls below this share of its value
#: at the fill end, at most PACKING_WINDOW [s] (fitters/filling/packing.py)
PACKING_DROP, PACKING_WINDOW = 0.1, 0.8


@dataclass(frozen=True)
class Channel:
    name: str
    sigma: float  # [SI]
    rate: float  # [Hz]


def channels(drive: str) -> dict[str, Channel]:
    """The output channels a machine of `drive` records, with their noise (module doc)."""
    layer = registry.load(registry.drive(drive).sensors)
    out = {}
    for name, s in layer.sensors.items():
        if s.hold or s.nearest or name in layer.drop:
            continue
        if s.bits and s.span:
            q = (s.span[1] - s.span[0]) / 2.0**s.bits
        else:
            q = s.resolution or 0.0
        sigma = math.sqrt(s.noise**2 + q * q / 12.0)
        if sigma > 0:
            out[name] = Channel(name, sigma, float(s.rate or layer.rate))
    return out


def information(y0: Mapping[str, np.ndarray], ys: Sequence[Mapping[str, np.ndarray] | None], steps: np.ndarray,
                chans: Mapping[str, Channel], weights: Mapping[str, float]) -> np.ndarray:
    """F of the scaled parameters from the nominal outputs `y0` and the moved ones `ys`
    (None: that parameter's run failed, no information counted from it); `weights` are
    the samples recorded per output sample, f_c Delta t, of each channel."""
    n = len(ys)
    F = np.zeros((n, n))
    for name, y in y0.items():
        ch = chans.get(name)
        if ch is None or name not in weights:
            continue
        cols = [j for j, yj in enumerate(ys) if yj is not None and name in yj and yj[name].shape == y.shape]
        if not cols:
            continue
        S = np.empty((y.size, len(cols)))
        for k, j in enumerate(cols):
            S[:, k] = (ys[j][name] - y) / steps[j]
        S[~np.isfinite(S)] = 0.0
        if name in OFFSET_CHANNELS:
            S -= S.mean(axis=0)
        # einsum's own loop: a tall-thin product that a threaded BLAS makes slower on a
        # busy machine, not faster
        F[np.ix_(cols, cols)] += weights[name] / ch.sigma**2 * np.einsum("ti,tj->ij", S, S)
    return F


def _outputs(resp: Any, names: Sequence[str]) -> dict[str, np.ndarray]:
    return {n: np.asarray(resp.signals[n], dtype=float) for n in names if n in resp.signals}


def _replayed(op: OperatingPoint, log: Any) -> list[int]:
    """Indices of the parameters whose information comes from the replay of `log`: not
    the dead time, not the packing parameters (module doc), and none that the log's
    experiment does not reach (a mold's in a dry run or another mold's injection, a
    polymer's in a dry run or with another polymer)."""
    exp, mold, poly = (log.metadata.get(k) for k in ("experiment", "mold", "polymer"))
    if exp in ("melt_cushion", "injection") and not poly:
        poly = next(iter(op.profile.get("polymers") or {}), None)
    out = []
    for j, p in enumerate(op.parameters):
        parts = p.key.split(".")
        if p.key in ("pump.dead_time", *BRACKETED) or (parts[0] == "molds" and parts[-1] in PACKING):
            continue
        if parts[0] == "molds" and (exp != "injection" or parts[1] != mold):
            continue
        if parts[0] == "polymers" and (exp not in ("melt_cushion", "injection") or parts[1] != poly):
            continue
        out.append(j)
    return out


def log_information(op: OperatingPoint, drive: str, log: Any, *, rates: Mapping[str, float] | None = None) -> np.ndarray:
    """F of one log (module doc); `rates` [Hz] of its channels, default the log's own."""
    from imm_ident.replay import replay_log

    chans = channels(drive)
    keys = [p.key for p in op.parameters]
    base = [p.value for p in op.parameters]
    ref = replay_log(op.profile, log)
    states, offsets = ref.meta["initial_states"], ref.meta["offsets"]
    names = [n for n in registry.drive(drive).outputs if n in log and n in chans]
    t = np.asarray(ref.t, dtype=float)
    dt = float(np.median(np.diff(t)))
    weights = {}
    for n in names:
        ch = log[n]
        rate = (rates or {}).get(n) or (len(ch.t) - 1) / max(float(ch.t[-1] - ch.t[0]), 1e-9)
        weights[n] = rate * dt
    y0 = _outputs(ref, names)
    idx = _replayed(op, log)
    ys: list[dict | None] = [None] * len(keys)
    for j in idx:
        moved = list(base)
        moved[j] = base[j] + STEP * op.parameters[j].scale
        try:
            ys[j] = _outputs(replay_log(with_values(op.profile, keys, moved), log, initial_state=states, offsets=offsets), names)
        except (SimulationError, BadInput, ProfileError, ArithmeticError, ValueError):
            ys[j] = None
    F = information(y0, ys, np.full(len(keys), STEP), chans, weights)
    if drive == "valve" and log.metadata.get("experiment") == "flow_valve_sweep":
        F += bracket_information(op, log)
    if drive == "servo_pump":
        F += dead_time_information(op, log, chans, rates)
        if log.metadata.get("experiment") == "injection" and log.metadata.get("mold"):
            F += packing_information(op, log.metadata["mold"], ref, chans, rates)
    return F


#: the kinks of the flow valve's curve (6.13): a sweep's levels bracket them
BRACKETED = ("flow_valve.dead_zone_voltage", "flow_valve.saturation_voltage")


def bracket_information(op: OperatingPoint, log: Any) -> np.ndarray:
    """The dead zone and saturation voltages as a sweep's levels bracket them: a kink of
    the valve's curve moves no plateau's flow until it crosses a level, so its finite
    difference is zero; the flow-valve fit gives it a standard error of at least the
    bracket's width / sqrt(12) (README, `fit`), the information 12 / width^2 here."""
    keys = [p.key for p in op.parameters]
    F = np.zeros((len(keys),) * 2)
    if "flow_valve_voltage" not in log:
        return F
    levels = np.unique(np.round(log["flow_valve_voltage"].values, 3))
    levels = levels[levels > 0]
    for key in BRACKETED:
        if key not in keys:
            continue
        j = keys.index(key)
        v = op.parameters[j].value
        below, above = levels[levels < v], levels[levels > v]
        if below.size and above.size:
            width = float(above[0] - below[-1])
            F[j, j] = 12.0 * (op.parameters[j].scale / width) ** 2
    return F


def dead_time_information(op: OperatingPoint, log: Any, chans: Mapping[str, Channel],
                          rates: Mapping[str, float] | None) -> np.ndarray:
    """The pump speed against its set point delayed by t_dt (module doc)."""
    F = np.zeros((len(op.parameters),) * 2)
    keys = [p.key for p in op.parameters]
    if "pump.dead_time" not in keys or "pump_speed_setpoint" not in log or "pump_speed" not in chans:
        return F
    j = keys.index("pump.dead_time")
    sp = log["pump_speed_setpoint"]
    t, n = sp.t, sp.values
    if t.size < 3:
        return F
    slope = np.gradient(n, t)  # dn_p/dt_dt = -dn_p^d/dt
    rate = (rates or {}).get("pump_speed") or (t.size - 1) / max(float(t[-1] - t[0]), 1e-9)
    dt = float(np.median(np.diff(t)))
    s = op.parameters[j].scale
    F[j, j] = rate * dt * float(np.sum((slope * s) ** 2)) / chans["pump_speed"].sigma ** 2
    return F


def packing_information(op: OperatingPoint, mold: str, ref: Any, chans: Mapping[str, Channel],
                        rates: Mapping[str, float] | None) -> np.ndarray:
    """r_fz, t_fz1, t_fz2 of `mold` as `fit filling` reads them: the screw position after
    the fill end, x_s(t) = x_s,fe - int (q_no / A_ac) dt - (1 + k) int dp / K, with the
    melt pressure as input (module doc); nuisance: the position offset, ln r_no,t(t_fe)
    and k, eliminated."""
    from imm_ident.models import antechamber
    from imm_ident.models.mold import mold_flow, r_no_packing
    from imm_ident.sim.servo import ServoMachine

    keys = [p.key for p in op.parameters]
    F = np.zeros((len(keys),) * 2)
    idx = [keys.index(f"molds.{mold}.{k}") if f"molds.{mold}.{k}" in keys else -1 for k in PACKING]
    t_fe = ref.events.get("fill_end")
    if t_fe is None or "melt_pressure" not in chans or all(i < 0 for i in idx):
        return F
    m = ServoMachine.from_profile(op.profile, mold=mold)
    t = np.asarray(ref.t, dtype=float)
    x = np.asarray(ref.signals["screw_position"], dtype=float)
    p = np.asarray(ref.signals["melt_pressure"], dtype=float)  # absolute
    i0 = int(np.searchsorted(t, t_fe))
    if i0 >= t.size - 8:
        return F
    p_fe = p[i0] - m.p0
    drop = np.nonzero(p[i0:] - m.p0 < PACKING_DROP * p_fe)[0]
    i1 = i0 + (int(drop[0]) if drop.size else t.size - i0)
    i1 = min(i1, int(np.searchsorted(t, t_fe + PACKING_WINDOW)))
    tw, pw, xw = t[i0:i1], p[i0:i1], x[i0:i1]
    if tw.size < 8:
        return F
    dt = np.diff(tw)
    r_fe = float(m.r_no_x_at(np.array([m.x_sfe]))[0]) if math.isfinite(m.x_sfe) else float(m.r_no_x_at(np.array([xw[0]]))[0])
    compliance = antechamber.melt_compliance(xw, pw, m.melt_bulk_modulus(pw), m.x_s0, m.r_s)
    x_comp = np.concatenate([[0.0], np.cumsum(0.5 * (compliance[1:] + compliance[:-1]) * np.diff(pw))])

    def position(r_fz, t1, t2, d_ln_r_fe, k):
        r = r_no_packing(tw, tw[0], r_fe * math.exp(d_ln_r_fe), r_fz, t1, t2)  # eq. (24)
        q = mold_flow(pw, m.p0, r, m.n, m.A_no)  # eq. (23)
        flow = np.concatenate([[0.0], np.cumsum(0.5 * (q[1:] + q[:-1]) * dt)])
        return xw[0] - flow / m.A_ac - (1.0 + k) * x_comp

    theta = [m.r_fz, m.t_fz1, m.t_fz2, 0.0, 0.0]
    scales = [op.parameters[i].scale if i >= 0 else abs(v) for i, v in zip(idx, theta[:3])] + [1.0, 1.0]
    y0 = position(*theta)
    S = np.zeros((tw.size, 5))
    for j in range(5):
        moved = list(theta)
        moved[j] += STEP * scales[j]
        S[:, j] = (position(*moved) - y0) / STEP
    S -= S.mean(axis=0)  # the position offset of each log
    # the packing fit's pressure: the melt sensor and the force balance (1) of the cylinder
    # transducer (2 A_ci / A_ac times its noise) weighted by their inverse variances
    # (fitters/filling/injection.py, packing_pressure)
    sig_p = chans["melt_pressure"].sigma
    if "cylinder_pressure" in chans:
        s_fb = chans["cylinder_pressure"].sigma * 2.0 * m.A_ci / m.A_ac
        sig_p = sig_p * s_fb / math.hypot(sig_p, s_fb)
    sig_x = chans["screw_position"].sigma if "screw_position" in chans else 0.0
    sigma = math.hypot(float(np.median(compliance)) * sig_p, sig_x)
    rate = (rates or {}).get("screw_position") or chans["screw_position"].rate
    G = rate * float(np.median(dt)) / sigma**2 * (S.T @ S)
    A, B, D = G[:3, :3], G[:3, 3:], G[3:, 3:]
    eff = A - B @ np.linalg.pinv(D) @ B.T  # the nuisance parameters eliminated
    for a, ia in enumerate(idx):
        for b, ib in enumerate(idx):
            if ia >= 0 and ib >= 0:
                F[ia, ib] = eff[a, b]
    return F


def candidate_log(drive: str, profile: dict, cand: Any):
    """The log a candidate would record (exact signals), run under the machine controller."""
    metadata = {"experiment": cand.experiment, "machine": str((profile.get("machine") or {}).get("id", ""))}
    return registry.load(registry.drive(drive).simulate)(profile, cand.experiment, mold=cand.mold, polymer=cand.polymer,
                                                         options=dict(cand.options), metadata=metadata)


def candidate_information(op: OperatingPoint, drive: str, cand: Any) -> np.ndarray:
    """F of one candidate: its log at the operating point, replayed (module doc), each
    channel at the rate the sensor presets record it."""
    log = candidate_log(drive, op.profile, cand)
    rates = {n: c.rate for n, c in channels(drive).items()}
    return log_information(op, drive, log, rates=rates)
