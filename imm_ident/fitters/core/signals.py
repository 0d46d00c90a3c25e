"""Conditioning of sampled signals: smoothing and derivatives, despiking, windows.

Pure functions of arrays on a uniform time base, shared by the fitters: the
Savitzky-Golay window of a length in seconds (`odd_window`), zero-phase smoothing and
derivatives (`smooth`), single-sample outliers out (`despike`), masks grown by a margin
(`grow`), and which of two velocity signals is the less noisy (`velocity_noise`,
`quieter`).
"""

from __future__ import annotations

import numpy as np

__all__ = ["despike", "grow", "odd_window", "quieter", "smooth", "velocity_noise"]


def odd_window(rate: float, seconds: float, minimum: int = 5) -> int:
    """The odd number of samples (at least `minimum`) of a window of `seconds` at `rate` [Hz]."""
    n = max(minimum, int(round(rate * seconds)))
    return n if n % 2 else n + 1


def smooth(y: np.ndarray, window: int, deriv: int = 0, dt: float = 1.0) -> np.ndarray:
    """Savitzky-Golay smoothing / derivative (zero phase); quadratic polynomials."""
    from scipy.signal import savgol_filter

    if y.size < window:
        window = y.size if y.size % 2 else y.size - 1
    if window < 3:
        return np.gradient(y, dt) if deriv == 1 else (np.zeros_like(y) if deriv else y.copy())
    order = 3 if deriv >= 2 and window > 5 else 2
    # mirror at the ends (fast); the fitters leave the first and last windows out
    return savgol_filter(y, window, order, deriv=deriv, delta=dt, mode="mirror")


def despike(y: np.ndarray, size: int = 7, k: float = 8.0) -> tuple[np.ndarray, int]:
    """Single-sample outliers replaced from their neighbours (a Hampel filter that keeps
    the signal's own corners and peaks).

    A sample is a spike when it lies further than k robust sigmas (of the whole signal's
    deviation from its running median over `size` samples) from that median *and*
    outside, by as much, the range of what its neighbours say: the medians of the
    `size` // 2 samples before and after it, and the straight lines through the two
    samples on either side, extrapolated to it. The second test keeps what a slow
    logging rate makes sharp: at 250 Hz a pressure step of 40 bar over 50 ms moves 3 bar
    a sample and its overshoot peaks within two samples; both are that far from the
    running median, but they lie between their neighbours or on the lines through them.
    Replacing them (the running median alone) cut the corners and peaks of the
    compression steps against the end stop, at random with the noise, and biased
    eta_voln by -1 point. A spike is replaced by the mean of the two neighbour medians.
    Two adjacent spikes vouch for each other and are left to the robust fits. Returns
    the cleaned copy and the count.
    """
    from scipy.ndimage import median_filter

    y = np.asarray(y, dtype=float)
    if y.size < 3 * size:
        return y.copy(), 0
    med = median_filter(y, size=size, mode="nearest")
    d = y - med
    s = 1.4826 * float(np.median(np.abs(d)))
    if s <= 0:  # a quantized, mostly constant signal: nothing to tell spikes by
        return y.copy(), 0
    bad = np.abs(d) > k * s
    bad[:2] = bad[-2:] = False
    if not bad.any():
        return y.copy(), 0
    h = max(1, size // 2)
    i = np.flatnonzero(bad)
    pad = np.pad(y, h, mode="edge")
    win = np.lib.stride_tricks.sliding_window_view(pad, h)
    # medians of the h samples before and after each candidate (itself excluded)
    left = np.median(win[i], axis=1)
    right = np.median(win[i + h + 1], axis=1)
    near = np.stack([left, right, y[i - 1], y[i + 1], 2 * y[i - 1] - y[i - 2], 2 * y[i + 1] - y[i + 2]])
    outside = np.maximum(near.min(axis=0) - y[i], y[i] - near.max(axis=0))
    spike = outside > k * s
    out = y.copy()
    out[i[spike]] = 0.5 * (left[spike] + right[spike])
    return out, int(spike.sum())


def grow(mask: np.ndarray, n: int) -> np.ndarray:
    """True wherever a True of `mask` lies within n samples."""
    if n <= 0 or not mask.any():
        return mask.copy()
    k = np.ones(2 * n + 1)
    return np.convolve(mask.astype(float), k, mode="same") > 0.5


def velocity_noise(v: np.ndarray, dt: float) -> float:
    """Robust noise of a velocity signal [m/s]: the standard deviation (1.4826 times the
    median absolute value) of its deviation from itself smoothed over 0.1 s. Transients
    and stick-slip move a signal and its smoothed self alike, so they count little;
    differences of neighbouring samples (`segments.noise_sigma`) would count the jumps."""
    wide = odd_window(1.0 / dt, 0.1)
    return 1.4826 * float(np.median(np.abs(v - smooth(v, wide, 0, dt))))


def quieter(v_meas: np.ndarray, v_x: np.ndarray, dt: float) -> tuple[np.ndarray, bool]:
    """The less noisy (`velocity_noise`) of a logged velocity `v_meas` and the derivative
    of the position `v_x` [m/s], and whether it is the derivative."""
    if velocity_noise(v_x, dt) >= velocity_noise(v_meas, dt):
        return v_meas, False
    return v_x, True
