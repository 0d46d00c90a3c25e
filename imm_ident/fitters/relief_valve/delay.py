"""The relief transient's delay (thesis 6.1.4.1) from each step's own onset and the stamps
of its command, and the transient's parameters with their errors (`transient_params`).

A command log holds each value from its stamp on, so a step happened somewhere between
its last stamp at the old level and its first at the new (`command_interval`);
`delay_from_onsets` takes the delay every step allows.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, NamedTuple, Sequence

import numpy as np

from imm_ident.fitters import segments as seg
from imm_ident.fitters.base import Estimate
from imm_ident.fitters.core.lmfit_stats import at_bound, correlation_warnings, correlations, stderr_note
from imm_ident.fitters.relief_valve.steady import ReliefLog
from imm_ident.fitters.relief_valve.transient import StepWindow, TransientFit

#: above this fraction of the Nyquist frequency a fitted natural frequency leaves the
#: delay known to about one sample period only: over relief valves of 50-500 Hz logged at
#: 250-2000 Hz (docs/fitters-valve.md) every delay outside its band came with a fitted
#: natural frequency above 0.62 of Nyquist (true ones above it, aliased), none below 0.6
ALIAS_LIMIT = 0.6


class StampInterval(NamedTuple):
    """When a command changed, as its log's stamps tell [s]: after `after`, at or before `by`."""

    after: float
    by: float


def command_interval(rl: ReliefLog, st: seg.Step) -> StampInterval:
    """When the relief command of step `st` changed, as its log can tell: after its last
    stamp at the old level and at or before its first stamp at the new one [s].

    A command log holds each value from its stamp on, so the step happened somewhere in
    between; a resampled or smoothed export widens the stretch by its intermediate samples.
    """
    t, v = rl.cmd_t, rl.cmd_v
    h = st.after.level - st.before.level
    f = (v - st.before.level) / h
    lo_i = int(np.searchsorted(t, st.before.t_start))
    hi_i = int(np.searchsorted(t, st.after.t_end, side="right"))
    mid = int(np.searchsorted(t, st.t_step))
    tol = max(0.05, 4.0 * seg.noise_sigma(v[lo_i:hi_i]) / abs(h))
    old = np.nonzero(np.abs(f[lo_i:mid]) <= tol)[0]
    new = np.nonzero(np.abs(f[mid:hi_i] - 1.0) <= tol)[0]
    if not old.size or not new.size:  # no clean level on a side: a sample period either way
        dt = float(np.median(np.diff(t)))
        return StampInterval(st.t_step - dt, st.t_step + dt)
    return StampInterval(float(t[lo_i + old[-1]]), float(t[mid + new[0]]))



def _log_prob_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """log(Phi(b) - Phi(a)) for a < b, accurate in both tails."""
    from scipy.special import log_ndtr

    flip = a > 0  # Phi(b) - Phi(a) = Phi(-a) - Phi(-b)
    lo, hi = np.where(flip, -b, a), np.where(flip, -a, b)
    lb, la = log_ndtr(hi), log_ndtr(lo)
    return lb + np.log1p(-np.exp(np.minimum(la - lb, -1e-300)))


@dataclass(frozen=True)
class DelayEstimate:
    """The relief transient's delay from the steps' own onsets and their command stamps."""

    value: float  # [s]
    stderr: float  # [s]
    wn: Any  # lmfit parameter of the onset fit
    zeta: Any
    widened: float  # factor the onsets' errors were widened by for agreeing with each other (1: not)


def delay_from_onsets(wins: Sequence[StepWindow], intervals: Sequence[tuple[float, float]], wn: float, zeta: float, delay: float,
                      sigma: float) -> DelayEstimate | None:
    """The delay of 6.1.4.1 when each step's command time is known only to its log's stamps.

    The joint fit times every step at the middle between the command's last old and first
    new stamp; off by up to half a sample period per step, those errors smear the mean
    response, which the fit then takes for a slower second-order rise that starts earlier
    (natural frequency and delay trade off at the start of a step). Here each step gets
    its own onset o_k (command time + delay) in one fit with a common natural frequency and
    damping ratio; the delay is then what every step allows: o_k minus a command time in
    that step's stamp interval (s_lo, s_hi], with o_k's error sigma_k,

        L(d) = sum_k log[Phi((o_k - s_lo,k - d) / sigma_k) - Phi((o_k - s_hi,k - d) / sigma_k)],

    the value the middle of {d >= 0: L(d) >= max L - 1/2} and its error half that width
    (a flat top, when every step switched at the same phase of the log's clock, gives the
    whole stamp interval as the band); the part of the onsets' error that all steps share
    (through the common wn, zeta) is added, and so is one step's onset error (L assumes
    the switch times spread evenly over their intervals). Onsets that disagree beyond their errors (the
    best d further outside the steps' intervals than a chi-square of their errors allows)
    get their errors widened until they agree. None when fewer than two onsets have an
    error bar.
    """
    import lmfit
    from scipy.optimize import least_squares
    from scipy.sparse import lil_matrix

    from imm_ident.models.relief_valve import second_order_step

    n = len(wins)
    dt = float(np.median([np.median(np.diff(w[0])) for w in wins]))
    reach = max(5 * dt, 0.01)
    x0 = np.array([wn, zeta] + [ts + delay for _, _, ts, *_rest in wins])
    lb = np.array([1.0, 0.02] + [o - reach for o in x0[2:]])
    ub = np.array([math.pi / dt, 3.0] + [o + reach for o in x0[2:]])
    x0 = np.clip(x0, lb, ub)
    sizes = [w[0].size for w in wins]
    rows = np.cumsum([0] + sizes)
    # each onset moves its own step only: a sparse Jacobian, differenced in three groups
    sparsity = lil_matrix((rows[-1], n + 2), dtype=int)
    sparsity[:, :2] = 1
    for k in range(n):
        sparsity[rows[k]:rows[k + 1], 2 + k] = 1

    def res(x):
        return np.concatenate([(second_order_step(t, x[2 + k], a, b, x[0], x[1], 0.0) - p) / sigma
                               for k, (t, p, _, a, b, _) in enumerate(wins)])

    fit = least_squares(res, x0, bounds=(lb, ub), jac_sparsity=sparsity, loss="soft_l1", f_scale=3.0, x_scale="jac")
    J = fit.jac.toarray() if hasattr(fit.jac, "toarray") else np.asarray(fit.jac)
    try:
        redchi = float(np.sum(fit.fun**2)) / max(rows[-1] - (n + 2), 1)
        covar = np.linalg.inv(J.T @ J) * redchi
    except np.linalg.LinAlgError:
        covar = None
    var = np.diag(covar) if covar is not None else np.full(n + 2, np.nan)

    def parameter(name: str, i: int):
        par = lmfit.Parameter(name, value=float(fit.x[i]), min=float(lb[i]), max=float(ub[i]))
        par.stderr = float(np.sqrt(var[i])) if np.isfinite(var[i]) and var[i] > 0 else None
        return par

    o = fit.x[2:]
    se = np.sqrt(np.where(var[2:] > 0, var[2:], np.nan))
    ok = np.isfinite(se) & (se > 0)
    if ok.sum() < 2:
        return None
    lo = o[ok] - np.array([iv[1] for iv in intervals])[ok]  # d >= o_k - s_hi
    hi = o[ok] - np.array([iv[0] for iv in intervals])[ok]  # d <  o_k - s_lo
    sk = se[ok]
    # the shared part of the onsets' error: var of their mean beyond the independent part
    common = 0.0
    if covar is not None:
        idx = [2 + k for k in np.nonzero(ok)[0]]
        c = covar[np.ix_(idx, idx)]
        common = max(0.0, (float(c.sum()) - float(np.trace(c))) / len(idx) ** 2)
    widened = 1.0
    for _ in range(12):
        s = sk * widened
        span = float(np.max(hi - lo))
        grid = np.linspace(max(0.0, float(np.min(lo - 5 * s))), float(np.max(hi + 5 * s)) + 1e-12,
                           int(min(20000, max(2000, 40 * (np.max(hi + 5 * s) - np.min(lo - 5 * s)) / min(np.min(s), span + 1e-9)))))
        L = np.sum([_log_prob_between((lo_k - grid) / s_k, (hi_k - grid) / s_k) for lo_k, hi_k, s_k in zip(lo, hi, s)], axis=0)
        # consistent onsets: the best d lies outside a step's interval by no more than its
        # error allows (chi-square of those distances, 3 sigma of its spread above n)
        best = float(grid[int(np.argmax(L))])
        chi2 = float(np.sum((np.maximum(0.0, np.maximum(lo - best, best - hi)) / s) ** 2))
        if chi2 <= lo.size + 3.0 * math.sqrt(2.0 * lo.size):
            break
        widened *= max(1.2, math.sqrt(chi2 / lo.size))
    inside = grid[L >= L.max() - 0.5]
    value = 0.5 * (inside[0] + inside[-1])
    half = max(0.5 * (inside[-1] - inside[0]), float(grid[1] - grid[0]))
    # L takes the switch times as spread evenly over their stamp intervals; when they are
    # not (a controller switching in step with its logger puts them all at one end, but for
    # a few that a clock's rounding moves a stamp on), the best d can sit up to about one
    # step's onset error off: no band narrower than that
    floor = float(np.median(sk)) * widened
    return DelayEstimate(float(value), float(math.sqrt(half**2 + common + floor**2)), parameter("natural_frequency", 0),
                         parameter("damping_ratio", 1), widened)



@dataclass(frozen=True)
class TransientParams:
    """The transient's estimates (natural_frequency, damping_ratio, delay) and what the fit says of them."""

    params: dict[str, Estimate]
    correlations: dict[tuple[str, str], float]
    warnings: list[str]


def transient_params(fit: TransientFit, rls: Sequence[ReliefLog]) -> TransientParams:
    """Natural frequency, damping ratio and delay (6.1.4.1) of the joint step fit over the
    free steps, the delay from the steps' own onsets (`delay_from_onsets`)."""
    tfit, wins, dt = fit.result, fit.wins, fit.dt
    params: dict[str, Estimate] = {}
    corr = correlations(tfit)
    warnings = correlation_warnings(corr)
    # the delay from each step's own onset and its command's stamps (delay_from_onsets)
    intervals = {(rl.name, st.t_step): command_interval(rl, st) for rl in rls for st in rl.steps}
    wn, z, d = (tfit.params[k].value for k in ("natural_frequency", "damping_ratio", "delay"))
    onsets = delay_from_onsets(wins, [intervals[(w.log, w.t_step)] for w in wins], wn, z, d, fit.sigma)
    final = dict(tfit.params)
    if onsets is not None:
        final["natural_frequency"], final["damping_ratio"] = onsets.wn, onsets.zeta
        if onsets.widened > 1.0:
            warnings.append(f"the steps' onsets disagree beyond their errors: the delay's error is widened "
                            f"{onsets.widened:.3g} times for them to agree")
    for n, unit in (("natural_frequency", "rad/s"), ("damping_ratio", "1"), ("delay", "s")):
        par = final[n]
        se, note = stderr_note(par)
        if n == "delay" and onsets is not None:
            se_d = onsets.stderr
            if onsets.wn.value * dt > ALIAS_LIMIT * math.pi:
                # a rise within a sample or two: its start is known to about a sample
                se_d = math.hypot(se_d, dt)
                warnings.append(f"the transient is barely resolved by the log's sampling (natural frequency "
                                f"{onsets.wn.value:.4g} rad/s, above {ALIAS_LIMIT:g} of the Nyquist frequency; it may "
                                "be an alias of a faster one): the delay is known to about one sample period")
            params[n] = Estimate(onsets.value, unit, se_d, None)
            continue
        if at_bound(par):
            warnings.append(f"{n} is at a bound of the fit")
            se, note = None, "at a bound"
        params[n] = Estimate(float(par.value), unit, se, note)
    return TransientParams(params, corr, warnings)
