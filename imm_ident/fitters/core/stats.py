"""Statistics the fitters share."""

from __future__ import annotations

import numpy as np


def effective_samples_factor(resid: np.ndarray, max_lag: int = 200) -> float:
    """1 + 2 sum rho_k of the residuals: how many samples make one independent one.

    Smoothing makes neighbouring residuals correlated; the standard errors of a fit to
    such samples are scaled by the square root of this factor.
    """
    r = np.asarray(resid, float) - float(np.mean(resid))
    if r.size < 10:
        return 1.0
    nfft = 1 << int(np.ceil(np.log2(2 * r.size)))
    f = np.fft.rfft(r, nfft)
    acf = np.fft.irfft(f * np.conj(f), nfft)[: min(max_lag, r.size // 4)]
    if acf[0] <= 0:
        return 1.0
    rho = acf[1:] / acf[0]
    below = np.flatnonzero(rho < 0.05)
    s = float(np.sum(rho[: below[0]])) if below.size else float(np.sum(rho))
    return max(1.0, 1.0 + 2.0 * s)


def group_weights(resid: np.ndarray, group: np.ndarray, n_params: int) -> tuple[np.ndarray, float]:
    """Per-sample least-squares weights [1/unit^2] for residuals in groups, and tau^2.

    A group is a stretch of samples with a common level error of its own (a plateau of a
    dry run: the pressure loop's slow ripple, a zero that drifts): its mean is known to
    w_g = s_g^2 f_g / n_g (f_g its `effective_samples_factor`) plus a spread tau^2 between
    groups that no sample count averages away. tau^2 is the DerSimonian-Laird moment
    estimate from the groups' mean residuals, Q = sum m_g^2 / w_g against its
    G - n_params degrees of freedom (0 when Q is within them or the groups are too few).
    Each sample of group g gets 1 / (n_g (w_g + tau^2)): within a group its share
    1 / (s_g^2 f_g) when tau^2 = 0, and a long group counts as one measurement of its
    level when tau^2 dominates, instead of deciding the fit by its sample count.
    """
    r = np.asarray(resid, float)
    ids, inv = np.unique(group, return_inverse=True)
    n = np.bincount(inv, minlength=ids.size).astype(float)
    m = np.bincount(inv, weights=r, minlength=ids.size) / n
    s2 = np.bincount(inv, weights=(r - m[inv]) ** 2, minlength=ids.size) / np.maximum(n - 1.0, 1.0)
    s2[n < 10] = float(np.var(r))  # too few samples for a scatter of their own
    f = np.array([effective_samples_factor(r[inv == k]) for k in range(ids.size)])
    w = np.maximum(s2 * f / n, 1e-300)
    tau2 = 0.0
    dof = ids.size - n_params
    if dof > 0:
        q = float(np.sum(m**2 / w))
        s1, s2w = float(np.sum(1.0 / w)), float(np.sum(1.0 / w**2))
        den = s1 - s2w / s1 if s1 > 0 else 0.0
        tau2 = max(0.0, (q - dof) / den) if den > 0 else 0.0
    return 1.0 / (n * (w + tau2))[inv], tau2
