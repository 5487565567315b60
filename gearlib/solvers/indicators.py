"""Condition indicators of a gear vibration signal over one revolution (NumPy only).

The input is a signal sampled uniformly over exactly one period of rotation of the shaft whose gear is
watched: a time-synchronous average, or the exact steady state over one pinion revolution of
:mod:`gearlib.solvers.revolution` (:meth:`~gearlib.solvers.revolution.RevolutionSteadyState.revolution_signal`).
Such a record is periodic, so its discrete Fourier transform has a line exactly at every shaft order
m (m cycles per revolution) and the mesh harmonics sit at the orders k z (z teeth); no window is
applied and nothing leaks.

The indicators, after the definitions collected by Lebold, McClintic, Campbell, Byington & Maynard
(2000), "Review of vibration analysis methods for gearbox diagnostics and prognostics", Proc. 54th
Meeting of the Society for Machinery Failure Prevention Technology, pp. 623-634:

* RMS, peak and crest factor (peak / RMS) of the signal;
* kurtosis, the normalised fourth moment about the mean,
  N sum (x_i - xbar)^4 / (sum (x_i - xbar)^2)^2 (3 for a Gaussian signal, 1.5 for a sinusoid);
* FM4 (Stewart 1977): the kurtosis of the *difference signal*, the signal with its regular meshing
  components removed: the mesh frequency and its harmonics together with their first-order
  sidebands, and the shaft frequency and its low harmonics (here the shaft orders
  1..``low_shaft_orders``, default 1 and 2). Damage on one or a few teeth leaves a peaky
  difference signal and FM4 well above 3; with no damage it stays near 3 for a noisy signal. A
  signal that holds *only* regular components has no difference signal (it is zero up to rounding):
  then FM4 is reported as 0.0 (not NaN), and :attr:`ConditionIndicators.difference_rms` shows it;
* sideband levels: the amplitude at k z +/- n (n = 1..n_sidebands) relative to the k-th mesh
  harmonic, and, after Lebold et al., the sideband index (the mean of the two first-order sidebands
  of the first mesh harmonic) and the sideband level factor (their sum divided by the standard
  deviation of the signal).

The construction of the difference signal is also that of MathWorks' ``tsadifference`` (the regular
signal and its first-order sidebands removed from the time-synchronous average).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["ConditionIndicators", "condition_indicators", "difference_signal", "order_amplitudes", "kurtosis",
           "regular_orders"]

#: Fewest samples of a record (a few per revolution are needed for any line).
MIN_SAMPLES = 8


@dataclass(frozen=True)
class ConditionIndicators:
    """Condition indicators of one revolution of a signal (see the module docstring).

    Attributes
    ----------
    n_samples : samples in the revolution.
    n_teeth : teeth of the watched gear (the mesh harmonic k is shaft order k n_teeth).
    rms : sqrt(mean(x^2)), in the signal's unit.
    peak : max |x|.
    peak_to_peak : max x - min x.
    crest_factor : peak / rms (0.0 for an all-zero signal).
    kurtosis : normalised fourth moment about the mean (0.0 for a constant signal).
    difference_rms : RMS of the difference signal (the signal without its regular components).
    fm4 : kurtosis of the difference signal; 0.0 when the difference signal is zero up to rounding
        (difference_rms <= zero_tol x the signal's standard deviation).
    harmonic_amplitudes : amplitudes at the mesh harmonics k n_teeth, k = 1..n_harmonics, shape (n_harmonics,).
    sideband_amplitudes : amplitudes at k n_teeth -/+ n, shape (n_harmonics, n_sidebands, 2); [k-1, n-1, 0]
        is the lower sideband k n_teeth - n, [k-1, n-1, 1] the upper k n_teeth + n.
    sideband_levels : sideband_amplitudes relative to the harmonic they surround (NaN where that
        harmonic is zero up to rounding: there is no level relative to nothing).
    sideband_index : mean of the two first-order sidebands of the first mesh harmonic.
    sideband_level_factor : their sum over the signal's standard deviation (0.0 for a constant signal).
    """

    n_samples: int
    n_teeth: int
    rms: float
    peak: float
    peak_to_peak: float
    crest_factor: float
    kurtosis: float
    difference_rms: float
    fm4: float
    harmonic_amplitudes: NDArray[np.float64]
    sideband_amplitudes: NDArray[np.float64]
    sideband_levels: NDArray[np.float64]
    sideband_index: float
    sideband_level_factor: float

    def sideband_level(self, harmonic: int, n: int, side: str = "mean") -> float:
        """Level of sideband ``n`` of mesh harmonic ``harmonic`` relative to it: "lower", "upper" or their "mean"."""
        k, j = harmonic - 1, n - 1
        if not 0 <= k < self.sideband_levels.shape[0] or not 0 <= j < self.sideband_levels.shape[1]:
            raise ValueError(f"harmonic={harmonic!r}, n={n!r} are out of range: valid are harmonic "
                             f"1..{self.sideband_levels.shape[0]}, n 1..{self.sideband_levels.shape[1]}")
        lo, up = self.sideband_levels[k, j]
        if side == "lower":
            return float(lo)
        if side == "upper":
            return float(up)
        if side == "mean":
            return float(0.5 * (lo + up))
        raise ValueError(f"side={side!r} is invalid: valid values are lower, upper, mean")


def _validated(signal: ArrayLike) -> NDArray[np.float64]:
    x = np.asarray(signal, dtype=float)
    if x.ndim != 1 or x.size < MIN_SAMPLES:
        raise ValueError(f"signal must be a 1-D array of at least {MIN_SAMPLES} samples over one revolution, "
                         f"got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ValueError("signal contains NaN or inf")
    return x


def _validated_count(name: str, value: object, lo: int) -> int:
    if not isinstance(value, (int, np.integer)) or isinstance(value, bool) or value < lo:
        raise ValueError(f"{name}={value!r} is invalid: must be an integer >= {lo}")
    return int(value)


def order_amplitudes(signal: ArrayLike) -> NDArray[np.float64]:
    """Single-sided amplitudes at shaft orders 0, 1, ..., N // 2 of one revolution of N samples.

    Order m is m cycles per revolution; a component A cos(m theta + phi) shows as A (order 0: the mean;
    the Nyquist order N / 2 of an even N has no mirror image and is not doubled).
    """
    x = _validated(signal)
    amp = np.abs(np.fft.rfft(x)) / x.size
    amp[1:] *= 2.0
    if x.size % 2 == 0:
        amp[-1] /= 2.0
    return amp


def kurtosis(signal: ArrayLike) -> float:
    """Normalised fourth moment about the mean, N sum (x - xbar)^4 / (sum (x - xbar)^2)^2.

    0.0 for a constant signal (a spread below 1e-12 of max |x|, i.e. rounding only).
    """
    x = np.asarray(signal, dtype=float)
    d = x - x.mean()
    m2 = float(np.mean(d * d))
    if x.size == 0 or m2 <= (1e-12 * float(np.max(np.abs(x)))) ** 2:
        return 0.0
    return float(np.mean(d**4)) / m2**2


def regular_orders(n_samples: int, n_teeth: int, low_shaft_orders: int) -> NDArray[np.int_]:
    """Shaft orders of the regular meshing components up to the Nyquist order: every mesh harmonic
    with its first-order sidebands, and the shaft orders 1..low_shaft_orders."""
    top = n_samples // 2
    gmf = np.arange(n_teeth, top + 1, n_teeth)
    orders = np.concatenate((gmf - 1, gmf, gmf + 1, np.arange(1, low_shaft_orders + 1)))
    return np.unique(orders[(orders >= 1) & (orders <= top)])


def difference_signal(signal: ArrayLike, n_teeth: int, *, low_shaft_orders: int = 2) -> NDArray[np.float64]:
    """The signal minus its mean and its regular meshing components (FM4's difference signal).

    The FFT lines at every mesh harmonic k n_teeth up to the Nyquist order, at their first-order
    sidebands k n_teeth +/- 1 and at the shaft orders 1..low_shaft_orders are set to zero.
    """
    x = _validated(signal)
    z = _validated_count("n_teeth", n_teeth, 1)
    low = _validated_count("low_shaft_orders", low_shaft_orders, 0)
    spectrum = np.fft.rfft(x)
    spectrum[0] = 0.0
    spectrum[regular_orders(x.size, z, low)] = 0.0
    return np.fft.irfft(spectrum, n=x.size)


def condition_indicators(
    signal: ArrayLike,
    n_teeth: int,
    *,
    n_harmonics: int = 3,
    n_sidebands: int = 3,
    low_shaft_orders: int = 2,
    zero_tol: float = 1e-9,
) -> ConditionIndicators:
    """Condition indicators of one revolution of a signal (see the module docstring).

    Parameters
    ----------
    signal : array_like
        N >= 8 samples uniformly over exactly one revolution (no closing sample).
    n_teeth : int
        Teeth of the gear on the revolving shaft (>= 1); mesh harmonic k is shaft order k n_teeth.
    n_harmonics : int
        Mesh harmonics whose sidebands are measured (>= 1).
    n_sidebands : int
        Sidebands measured on each side of a harmonic (>= 1).
    low_shaft_orders : int
        Shaft orders 1..low_shaft_orders removed from the difference signal with the meshing lines.
    zero_tol : float
        A difference signal with an RMS at most this times the signal's standard deviation counts
        as zero (FM4 = 0.0); likewise a mesh harmonic at most this times the largest one has no
        relative sideband level (NaN).

    Raises
    ------
    ValueError
        Too short or non-finite signal, n_teeth < 1, a bad count, or a sideband of the measured
        harmonics at or above the Nyquist order N / 2.

    Examples
    --------
    A pure mesh tone has the kurtosis of a sine, 1.5:

    >>> import numpy as np
    >>> from gearlib import condition_indicators
    >>> x = np.sin(2 * np.pi * 58 * np.arange(58 * 16) / (58 * 16))
    >>> round(condition_indicators(x, 58).kurtosis, 3)
    1.5
    """
    x = _validated(signal)
    z = _validated_count("n_teeth", n_teeth, 1)
    n_h = _validated_count("n_harmonics", n_harmonics, 1)
    n_sb = _validated_count("n_sidebands", n_sidebands, 1)
    low = _validated_count("low_shaft_orders", low_shaft_orders, 0)
    if not (math.isfinite(zero_tol) and 0.0 <= zero_tol < 1.0):
        raise ValueError(f"zero_tol={zero_tol!r} is out of range: valid range is [0, 1)")
    top = n_h * z + n_sb
    if 2 * top >= x.size:
        raise ValueError(
            f"n_harmonics={n_h}, n_sidebands={n_sb}: shaft order {top} (harmonic {n_h} x {z} teeth + {n_sb}) is at "
            f"or above the Nyquist order {x.size // 2} of {x.size} samples; use more samples or fewer harmonics"
        )
    amp = order_amplitudes(x)
    rms = float(np.sqrt(np.mean(x * x)))
    peak = float(np.max(np.abs(x)))
    std = float(np.std(x))
    d = difference_signal(x, z, low_shaft_orders=low)
    d_rms = float(np.sqrt(np.mean(d * d)))
    fm4 = kurtosis(d) if d_rms > zero_tol * std else 0.0

    k = np.arange(1, n_h + 1) * z
    n = np.arange(1, n_sb + 1)
    harmonics = amp[k]
    sidebands = np.stack((amp[k[:, None] - n[None, :]], amp[k[:, None] + n[None, :]]), axis=-1)
    present = harmonics > zero_tol * harmonics.max()
    with np.errstate(divide="ignore", invalid="ignore"):
        levels = np.where(present[:, None, None], sidebands / np.where(present, harmonics, 1.0)[:, None, None], np.nan)
    first = sidebands[0, 0]
    return ConditionIndicators(
        n_samples=x.size,
        n_teeth=z,
        rms=rms,
        peak=peak,
        peak_to_peak=float(np.ptp(x)),
        crest_factor=peak / rms if rms > 0.0 else 0.0,
        kurtosis=kurtosis(x),
        difference_rms=d_rms,
        fm4=fm4,
        harmonic_amplitudes=harmonics,
        sideband_amplitudes=sidebands,
        sideband_levels=levels,
        sideband_index=float(0.5 * first.sum()),
        sideband_level_factor=float(first.sum()) / std if std > 0.0 else 0.0,
    )
