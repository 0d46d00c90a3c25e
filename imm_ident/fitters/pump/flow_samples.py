"""The samples of the volume balance of pump, supply line and cylinder, log by log.

A dry run or melt cushion log with the pump delivering (or taking oil back) becomes
`FlowSamples`: pump speed, the supply line's and the cylinder's pressure with their
transducers' zero errors removed (pooled over the logs, `pooled_flow_samples`), their
rates, the screw's volume flow and the cylinder's oil volume, on the intervals between
samples and numbered in blocks that the fit sums over (`volume_balance`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from imm_ident.fitters.core.access import ambient, constant, value
from imm_ident.fitters.core.offsets import PooledOffset, ZeroReading, offset_warnings, pool_offsets, runs
from imm_ident.fitters.core.servo_logs import Signals, prepare, zero_flow_reading
from imm_ident.fitters.core.signals import grow, odd_window, smooth
from imm_ident.fitters.pump.inputs import oil_poly, valve_drop_coefficient

__all__ = ["FLOW_CHANNELS", "PRESSURES", "FlowSamples", "PooledFlowSamples", "flow_samples", "flow_signals", "pooled_flow_samples", "supply_metrics", "zero_readings"]


@dataclass
class FlowSamples:
    """Samples of the volume balance of pump, supply line and cylinder (one log).

    `block` numbers consecutive stretches of `t_block` seconds inside the runs where the
    pump delivers or takes oil back; the fit compares the balance summed over each block,
    which turns the pressure derivatives into pressure differences over the block (their
    noise no longer grows with the sample rate). `p_p` is the supply line's pressure the
    balance uses: the cylinder pressure plus the valve drop (13a) when `supply` says so
    (the cylinder transducer is the quieter one), else the pump pressure transducer.
    """

    log: str
    t: np.ndarray
    n: np.ndarray  # pump speed [rev/s], negative when the pump takes oil back
    p_p: np.ndarray  # supply line pressure [Pa abs], offset removed
    p_ci: np.ndarray  # cylinder pressure [Pa abs], offset removed
    dp_p: np.ndarray  # [Pa/s]
    dp_ci: np.ndarray  # [Pa/s]
    q_screw: np.ndarray  # -2 A_ci v_s [m^3/s]
    V_ci: np.ndarray  # 2 (V_ci0 - A_ci x_s) [m^3]
    block: np.ndarray  # block number of each sample
    dt: float
    sigma_p: tuple[float, float]  # white noise of cylinder pressure and of p_p as used [Pa]
    kind: str
    offsets: dict[str, float | None]
    supply: str = "pump_pressure"  # where p_p comes from
    drop_ratio: float | None = None  # measured valve drop / drop of (13a) with the constants
    from_ci: np.ndarray | None = None  # per sample: p_p from the cylinder transducer
    # the supply line's pressure [Pa gauge, offset removed] over the whole log, not
    # smoothed, as the balance takes it: (t, p) for the torque fit
    supply_series: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def starts(self) -> np.ndarray:
        return np.flatnonzero(np.diff(self.block, prepend=-1))

    @property
    def correlated(self) -> bool:
        """p_p comes from the cylinder transducer (somewhere in this log)."""
        return self.supply != "pump_pressure"

    def end_noise(self, Cc: np.ndarray, Cp: np.ndarray) -> np.ndarray:
        """Volume noise [m^3] of the compressions at each sample from the pressure noise:
        one transducer for both volumes where p_p comes from the cylinder's."""
        one = Cc * self.sigma_p[0] + Cp * self.sigma_p[0]
        two = np.hypot(Cc * self.sigma_p[0], Cp * self.sigma_p[1])
        return two if self.from_ci is None else np.where(self.from_ci, one, two)

    def block_runs(self, keep: np.ndarray | None = None) -> list[np.ndarray]:
        """Blocks (indices) in runs of contiguous blocks: the end of one is the start of
        the next, so they share the pressure noise at their common end."""
        st = self.starts
        kb = np.ones(st.size, bool) if keep is None else np.asarray(keep, bool)
        gap = np.ones(st.size, bool)
        if st.size > 1:
            gap[1:] = np.diff(self.t)[st[1:] - 1] > 1.5 * self.dt
        out, cur = [], []
        for k in range(st.size):
            if (gap[k] or not kb[k]) and cur:
                out.append(np.array(cur))
                cur = []
            if kb[k]:
                cur.append(k)
        if cur:
            out.append(np.array(cur))
        return out


FLOW_CHANNELS = (["screw_position", "cylinder_pressure", "pump_pressure", "pump_speed"], ["screw_velocity", "servo_valve_opening"])
PRESSURES = ("cylinder_pressure", "pump_pressure")


def flow_signals(log: Any, needed_by: str) -> Signals:
    """One log prepared for `flow_samples` (light smoothing: the block sums average)."""
    return prepare(log, *FLOW_CHANNELS, needed_by, t_a=0.005)


def zero_readings(sig: Signals, profile: dict[str, Any]) -> dict[str, ZeroReading | None]:
    """The zero readings of both pressure transducers in one prepared log (dry runs)."""
    x_stop = value(profile, "constants.end_stop_position", needed_by="pump", default=0.0)
    return {ch: zero_flow_reading(sig, ch, x_stop) for ch in PRESSURES}


@dataclass(frozen=True)
class PooledFlowSamples:
    """`flow_samples` of several logs (in their order), the transducers' zero errors
    pooled over them (by channel), and what the pooling warns of."""

    samples: list[FlowSamples]
    offsets: dict[str, PooledOffset]
    warnings: list[str]


def pooled_flow_samples(logs: Sequence[Any], profile: dict[str, Any], needed_by: str, **kw: Any) -> PooledFlowSamples:
    """`flow_samples` of several logs with each transducer's zero error pooled over them.

    One sensor, one zero error (`core.offsets.pool_offsets`): the zero readings of all dry
    runs are pooled, and every log (melt cushions, which never show one, included) is
    corrected with the pool's value, unless the readings disagree (then each dry run
    keeps its own and a warning says so).
    """
    sigs = [flow_signals(lg, needed_by) for lg in logs]
    reads = [zero_readings(sg, profile) for sg in sigs]
    pooled: dict[str, PooledOffset] = {}
    warnings: list[str] = []
    for ch in PRESSURES:
        po = pool_offsets([r[ch] for r in reads])
        if po is None:
            warnings.append(f"no zero-flow stretch to take the {ch} offset from; assumed zero")
            continue
        pooled[ch] = po
        warnings.extend(offset_warnings(ch, po, [r[ch] for r in reads]))
    samples = []
    for k, (lg, sg) in enumerate(zip(logs, sigs)):
        offs = {ch: po.per_log[k] for ch, po in pooled.items()}
        samples.append(flow_samples(lg, profile, needed_by, offsets=offs, sig=sg, **kw))
    return PooledFlowSamples(samples, pooled, warnings)


def supply_metrics(samples: Sequence[FlowSamples]) -> dict[str, float]:
    """How the volume balance took the supply line's pressure: the share of logs where it
    is the cylinder's plus the valve drop (13a), and the measured drop against (13a)."""
    out = {"flow_supply_pressure_from_cylinder": float(np.mean([s.correlated for s in samples]))}
    ratios = [s.drop_ratio for s in samples if s.drop_ratio is not None]
    if ratios:
        out["valve_drop_ratio"] = float(np.median(ratios))
    return out


def flow_samples(
    log: Any,
    profile: dict[str, Any],
    needed_by: str,
    *,
    offsets: dict[str, float],
    n_min: float = 1.0,
    t_block: float = 0.1,
    sig: Signals | None = None,
) -> FlowSamples:
    """The volume-balance samples of one dry run or melt cushion log (pump running).

    `offsets` [Pa]: the pressure transducers' zero errors (pooled over the logs by
    `pooled_flow_samples`; a transducer missing there is taken as zero). `sig` passes the
    log already prepared by `flow_signals`.
    """
    from imm_ident.fitters.segments import noise_sigma
    from imm_ident.models.oil import bulk_modulus

    A = constant(profile, "cylinder_area", needed_by)
    V0 = constant(profile, "cylinder_volume_at_zero", needed_by)
    constant(profile, "supply_line_volume", needed_by)
    constant(profile, "pump_displacement", needed_by)
    p0 = ambient(profile)
    sig = flow_signals(log, needed_by) if sig is None else sig
    offs: dict[str, float | None] = {ch: offsets.get(ch) for ch in PRESSURES}
    # light smoothing only: the block sums below do the averaging
    p_ci = sig.smooth("cylinder_pressure") - (offs["cylinder_pressure"] or 0.0) + p0
    p_pm = sig.smooth("pump_pressure") - (offs["pump_pressure"] or 0.0) + p0
    n = sig.smooth("pump_speed")
    # the screw volume from the position (an encoder): summed over a block it is a
    # position difference, with less noise than a summed velocity signal
    x = sig.smooth("screw_position")
    v = np.gradient(x, sig.dt)
    w50 = odd_window(1.0 / sig.dt, 0.05)
    v_slow = smooth(v, w50, 0, sig.dt)
    n_slow = smooth(n, w50, 0, sig.dt)
    # the pump delivers with the screw not moving back (a pull-back fills the return
    # chamber, which the model leaves out), or it takes oil back from a chamber under
    # pressure (the melt of a cushion pushing the screw back is in the model); no cavitation
    forward = (n_slow > n_min) & (v_slow < 5e-4) & ~grow(v_slow > 1e-3, w50)
    back = (n_slow < -n_min) & (p_ci > p0 + 5e5)
    ok = (forward | back) & (p_ci > p0 - 0.5e5) & (p_pm > p0 - 0.5e5)
    h = sig.window_a
    ok[:h] = False
    ok[-h:] = False
    s_ci, s_pm = noise_sigma(sig.raw["cylinder_pressure"]), noise_sigma(sig.raw["pump_pressure"])
    # the supply line's pressure: the cylinder's plus the drop across the open valve
    # (13a) for the valve flow of the cylinder balance (12), when the profile gives the
    # valve and the cylinder's modulus; its transducer is the quieter one
    k_sv = valve_drop_coefficient(profile)
    cyl = oil_poly(profile, "cylinder")
    p_p, supply, ratio = p_pm, "pump_pressure", None
    if k_sv is not None and cyl is not None:
        Vc = 2.0 * (V0 - A * x)
        q_sv = -2.0 * A * v + Vc / bulk_modulus(p_ci, *cyl) * np.gradient(smooth(p_ci, odd_window(1.0 / sig.dt, 0.01), 0, sig.dt), sig.dt)
        x_sv = np.clip(sig.raw["servo_valve_opening"], 0.05, 1.0) if "servo_valve_opening" in sig.raw else 1.0
        drop = k_sv * q_sv * np.abs(q_sv) / x_sv**2
        # the measured difference confirms the drop where it is clear
        hi = ok & (np.abs(drop) > 5.0 * s_pm)
        if int(hi.sum()) > 100:
            ratio = float(np.dot(drop[hi], (p_pm - p_ci)[hi]) / np.dot(drop[hi], drop[hi]))
        # where the drop is large (fast strokes, the oscillations against the stop) its
        # estimate is less sure than the pump transducer: the measured pump pressure there
        use = np.abs(drop) < max(2.0 * s_pm, 0.2e5)
        p_p, supply, from_ci = np.where(use, p_ci + drop, p_pm), "cylinder_pressure + valve drop (13a)", use
        # the same unsmoothed, for the torque fit (which smooths its signals itself)
        raw_p = np.where(use, sig.raw["cylinder_pressure"] - (offs["cylinder_pressure"] or 0.0) + drop, sig.raw["pump_pressure"] - (offs["pump_pressure"] or 0.0))
    else:
        from_ci = np.zeros(p_ci.size, bool)
        raw_p = sig.raw["pump_pressure"] - (offs["pump_pressure"] or 0.0)
    # on the intervals between samples: differences of pressure and position are exact
    # over an interval, speed and pressures are taken at its middle (trapezoid rule)
    mid = lambda y: 0.5 * (y[:-1] + y[1:])  # noqa: E731
    dp_ci = np.diff(p_ci) / sig.dt
    dp_p = np.diff(p_p) / sig.dt
    v = np.diff(x) / sig.dt
    p_ci, p_p, n, x = mid(p_ci), mid(p_p), mid(n), mid(x)
    from_ci = from_ci[:-1] & from_ci[1:]
    t_mid = mid(sig.t)
    ok = ok[:-1] & ok[1:]
    nb = max(2, int(round(t_block / sig.dt)))
    block = np.full(ok.size, -1)
    k = 0
    for i0, i1 in runs(ok):
        if i1 - i0 < max(2, nb // 4):
            ok[i0:i1] = False
            continue
        idx = np.arange(i0, i1)
        nblk = max(1, (i1 - i0) // nb)
        block[i0:i1] = k + np.minimum((idx - i0) // nb, nblk - 1)
        k += nblk
    return FlowSamples(
        log.name,
        t_mid[ok],
        n[ok],
        p_p[ok],
        p_ci[ok],
        dp_p[ok],
        dp_ci[ok],
        -2.0 * A * v[ok],
        2.0 * (V0 - A * x[ok]),
        block[ok],
        sig.dt,
        (s_ci, s_pm),
        str(log.experiment),
        offs,
        supply,
        ratio,
        from_ci[ok],
        (sig.t, raw_p),
    )
