"""Amplitude spectra of sampled responses (the paper's FFT figures).

The spectrum is single-sided and amplitude-correct: a sinusoid A cos(2 pi f t + phi) whose frequency
falls on a bin shows as a line of height A. No window is applied, so the record must span a whole
number of periods of every component of interest; for a steady state of the mesh-periodic model a
whole number of mesh periods is exact, which :func:`harmonic_amplitudes` checks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["Spectrum", "amplitude_spectrum", "harmonic_amplitudes", "peak_amplitude"]


@dataclass(frozen=True)
class Spectrum:
    """Single-sided amplitude spectrum.

    Attributes
    ----------
    frequency_hz : bin frequencies, Hz.
    amplitude : amplitude of each bin, in the unit of the signal.
    """

    frequency_hz: NDArray[np.float64]
    amplitude: NDArray[np.float64]


def _validated(signal: ArrayLike, dt: float) -> NDArray[np.float64]:
    x = np.asarray(signal, dtype=float)
    if x.ndim != 1 or x.size < 2:
        raise ValueError(f"signal must be a 1-D array of at least 2 samples, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ValueError("signal contains NaN or inf")
    if not (math.isfinite(dt) and dt > 0):
        raise ValueError(f"dt={dt!r} is out of range: valid range is (0, inf) s")
    return x


def amplitude_spectrum(signal: ArrayLike, dt: float) -> Spectrum:
    """Single-sided amplitude spectrum of a real signal sampled every ``dt`` seconds."""
    x = _validated(signal, dt)
    n = x.size
    amp = np.abs(np.fft.rfft(x)) / n
    amp[1:] *= 2.0
    if n % 2 == 0:
        amp[-1] /= 2.0  # the Nyquist bin has no mirror image
    return Spectrum(np.fft.rfftfreq(n, dt), amp)


def harmonic_amplitudes(
    signal: ArrayLike, dt: float, fundamental_hz: float, orders: int = 3
) -> NDArray[np.float64]:
    """Amplitudes at k * fundamental, k = 1..orders, of a record spanning whole fundamental periods.

    Raises
    ------
    ValueError
        If the record does not span a whole number of periods (the lines would leak), or a harmonic
        lies above the Nyquist frequency.
    """
    x = _validated(signal, dt)
    periods = x.size * dt * fundamental_hz
    n_periods = round(periods)
    if n_periods < 1 or abs(periods - n_periods) > 1e-6 * max(1.0, periods):
        raise ValueError(
            f"record of {x.size} samples x {dt:g} s spans {periods:.6f} periods of {fundamental_hz:g} Hz; "
            "it must span a whole number (>= 1)"
        )
    if orders * fundamental_hz >= 0.5 / dt:
        raise ValueError(f"orders={orders}: {orders} x {fundamental_hz:g} Hz is above the Nyquist frequency")
    spec = amplitude_spectrum(x, dt)
    return spec.amplitude[n_periods * np.arange(1, orders + 1)]


def peak_amplitude(signal: ArrayLike) -> float:
    """Peak amplitude max |x| of a record (the time-domain "amplitude" of the paper)."""
    x = np.asarray(signal, dtype=float)
    if x.size == 0 or not np.all(np.isfinite(x)):
        raise ValueError("signal must be a non-empty array of finite numbers")
    return float(np.max(np.abs(x)))
