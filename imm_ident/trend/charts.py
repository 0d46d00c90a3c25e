"""The charts of `imm-ident trend` on the scaled deviations z_i: EWMA and two-sided CUSUM
with limits calibrated by simulation, their alarms, and what the alarms point at
(the method: `imm_ident.trend`, docs/fleet.md)."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from imm_ident.trend.profiles import Track


#: default share of machines with no change that raise an alarm over their series
FALSE_ALARM_RATE = 0.05
#: EWMA weight of the newest deviation. The baseline's own error is common to every
#: deviation and does not average out, so long smoothing buys little; 0.4 follows a
#: ramp within a profile or two
LAMBDA = 0.4
#: CUSUM reference value: half of the shift (in combined standard errors) it is tuned
#: to, a shift of 2
K = 1.0
#: simulated series behind each pair of limits, and their seed
N_SIM = 200_000
SEED = 17


# ---------------------------------------------------------------------------------------
# the charts
# ---------------------------------------------------------------------------------------


def deviations(values, stderr, base_value: float, base_stderr: float) -> np.ndarray:
    """z_i = (x_i - x_b) / sqrt(s_i^2 + s_b^2): each profile's deviation from the
    baseline in combined standard errors."""
    values, stderr = np.asarray(values, float), np.asarray(stderr, float)
    return (values - base_value) / np.sqrt(stderr**2 + base_stderr**2)


def ewma(z, lam: float = LAMBDA) -> np.ndarray:
    """w_i = lam z_i + (1 - lam) w_(i-1), w_0 = 0, along the last axis."""
    z = np.asarray(z, float)
    w = np.empty_like(z)
    prev = np.zeros(z.shape[:-1])
    for i in range(z.shape[-1]):
        prev = lam * z[..., i] + (1.0 - lam) * prev
        w[..., i] = prev
    return w


def ewma_sd(stderr, base_stderr: float, lam: float = LAMBDA) -> np.ndarray:
    """The standard deviation of each w_i when nothing changes, from the covariance of
    the z_i that the errors give: cov(z_i, z_j) = (delta_ij s_i^2 + s_b^2) / (c_i c_j)."""
    s = np.asarray(stderr, float)
    n = s.size
    c = np.sqrt(s**2 + base_stderr**2)
    cov = (np.diag(s**2) + base_stderr**2) / np.outer(c, c)
    i, j = np.indices((n, n))
    weights = np.where(j <= i, lam * (1.0 - lam) ** (i - j), 0.0)  # w = weights @ z
    return np.sqrt(np.einsum("ij,jk,ik->i", weights, cov, weights))


def cusum(z, k: float = K) -> tuple[np.ndarray, np.ndarray]:
    """The two-sided CUSUM (C+, C-) of z along the last axis, both from 0."""
    z = np.asarray(z, float)
    hi, lo = np.empty_like(z), np.empty_like(z)
    h = np.zeros(z.shape[:-1])
    low = np.zeros(z.shape[:-1])
    for i in range(z.shape[-1]):
        h = np.maximum(0.0, h + z[..., i] - k)
        low = np.maximum(0.0, low - z[..., i] - k)
        hi[..., i], lo[..., i] = h, low
    return hi, lo


@functools.lru_cache(maxsize=64)
def limits(n: int, alpha: float, lam: float = LAMBDA, k: float = K) -> tuple[float, float]:
    """(L, h) such that a series of n deviations with no change crosses the EWMA limit
    with probability alpha/2 and the CUSUM limit with probability alpha/2 (simulated,
    equal errors: z_i = (u_i - u_b) / sqrt(2), u iid N(0, 1))."""
    rng = np.random.default_rng([SEED, n])
    sd = ewma_sd(np.ones(n), 1.0, lam)
    e_max, c_max = [], []
    chunk = max(1, min(N_SIM, 4_000_000 // max(n, 1)))
    for start in range(0, N_SIM, chunk):
        m = min(chunk, N_SIM - start)
        u = rng.standard_normal((m, n + 1))
        z = (u[:, 1:] - u[:, :1]) / math.sqrt(2.0)
        e_max.append(np.max(np.abs(ewma(z, lam)) / sd, axis=1))
        hi, lo = cusum(z, k)
        c_max.append(np.max(np.maximum(hi, lo), axis=1))
    q = 1.0 - alpha / 2.0
    return float(np.quantile(np.concatenate(e_max), q)), float(np.quantile(np.concatenate(c_max), q))


@dataclass(frozen=True)
class Alarm:
    """The first profile at which a parameter's chart crossed its limit."""

    machine: str
    parameter: str
    first_profile: str
    direction: str  # "up" or "down"
    size: float  # x_i - x_b at that profile [unit]
    z: float  # the deviation there, in combined standard errors
    unit: str
    created: str
    chart: str  # "EWMA", "CUSUM" or "EWMA+CUSUM"
    baseline_value: float

    def to_json(self) -> dict[str, Any]:
        return dict(self.__dict__)


def crossings(z, ewma_limit, h: float, lam: float = LAMBDA, k: float = K):
    """Where the charts of z (along the last axis; leading axes are other series) cross
    their limits: (EWMA, CUSUM up, CUSUM down), boolean arrays shaped like z, with the
    EWMA and the CUSUMs themselves."""
    w = ewma(z, lam)
    hi, lo = cusum(z, k)
    return np.abs(w) > ewma_limit, hi > h, lo > h, w, hi, lo


def chart(track: Track, alpha: float) -> Track:
    """Fill in the charts, limits and the first alarm of one series."""
    t = track
    t.z = deviations(t.values, t.stderr, t.base_value, t.base_stderr)
    t.L, t.h = limits(t.z.size, alpha)
    t.ewma_limit = t.L * ewma_sd(t.stderr, t.base_stderr)
    e_out, c_up, c_down, t.ewma, t.cusum_hi, t.cusum_lo = crossings(t.z, t.ewma_limit, t.h)
    hits = np.flatnonzero(e_out | c_up | c_down)
    if hits.size:
        i = int(hits[0])
        charts = [name for name, out in (("EWMA", e_out[i]), ("CUSUM", c_up[i] or c_down[i])) if out]
        up = t.ewma[i] > 0 if e_out[i] else bool(c_up[i])
        d = t.profiles[i]
        t.alarm = Alarm(t.machine, t.name, str(d.path), "up" if up else "down", float(t.values[i] - t.base_value),
                        float(t.z[i]), t.unit, d.created, "+".join(charts), t.base_value)
    return t


# ---------------------------------------------------------------------------------------
# what the alarms point at
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Symptom:
    """A pattern of changes and the wear it points at."""

    pattern: str
    parameters: tuple[str, ...]  # profile keys (a curve: any of its knots)
    direction: str | None  # "up", "down", or None for a shift either way
    cause: str


SYMPTOMS = (
    Symptom("volumetric efficiency down", ("pump.eta_vol0", "pump.eta_voln"), "down", "pump wear or internal leakage"),
    Symptom("leakage up", ("flow_valve.leakage_coefficient",), "up", "internal leakage (piston seals)"),
    Symptom("viscous or Coulomb friction up", ("friction.d_v", "friction.d_q", "friction.d_c", "friction.coulomb_force"), "up",
            "seals or guides"),
    Symptom("relief calibration shifted", ("relief_valve.calibration",), None, "relief valve"),
    Symptom("dead time up", ("pump.dead_time", "flow_valve.delay"), "up", "drive"),
)


def _base_key(parameter: str) -> str:
    return parameter.split("[", 1)[0]


def symptoms(alarms: Sequence[Alarm]) -> tuple[list[dict[str, Any]], list[Alarm]]:
    """The patterns the alarms match ({pattern, cause, parameters}), and the alarms that
    match none."""
    seen, matched = [], set()
    for s in SYMPTOMS:
        hit = [a for a in alarms if _base_key(a.parameter) in s.parameters and s.direction in (None, a.direction)]
        if hit:
            seen.append({"pattern": s.pattern, "cause": s.cause, "parameters": sorted({a.parameter for a in hit})})
            matched.update(id(a) for a in hit)
    return seen, [a for a in alarms if id(a) not in matched]
