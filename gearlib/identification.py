"""What the paper's two reported frequencies imply about the bearing stiffness it never gives.

The paper reports a 1st mode at 921.5 Hz and a "fifth mode" at 1255 Hz. Two readings of "fifth":

* the 5th vibration mode of the model (the highest of its five). No bearing stiffness can place it at
  1255 Hz: by Rayleigh's interlacing theorem the highest undamped frequency of the y/theta subsystem
  is at least that of the subsystem with both y bearings rigid (two constraints), which is the
  torsional mesh mode sqrt(eps k_pair / m_e) / 2 pi = 1503 Hz for Table 1 -- whatever k_bx, k_by are
  (:func:`highest_mode_bound_hz`). With the damping of the default model the minimum over six decades
  of bearing stiffness is higher still (tested);
* the 5th entry of a state-space eigenvalue list, where each complex mode appears twice (as MATLAB's
  ``damp`` prints it): that entry is the 3rd mode. Then the two numbers fit exactly, with separate
  x and y stiffnesses (:func:`fit_bearing_stiffness`), and that fit gives the book's defaults.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .geometry import gear_geometry
from .modal import modal_analysis
from .parameters import GearParameters

__all__ = ["BearingFit", "highest_mode_bound_hz", "fit_bearing_stiffness", "eigenvalue_list_hz"]


def highest_mode_bound_hz(p: GearParameters) -> float:
    """Lower bound on the highest undamped natural frequency, for any bearing stiffness, Hz.

    sqrt(eps k_pair / m_e) / 2 pi: the torsional mesh mode with rigid y bearings (interlacing).
    """
    g = gear_geometry(p)
    return math.sqrt(g.contact_ratio * p.k_pair / g.equivalent_mass) / (2 * math.pi)


def eigenvalue_list_hz(p: GearParameters) -> NDArray[np.float64]:
    """Natural frequencies |lambda| / 2 pi of all state-space eigenvalues, ascending, Hz.

    Each complex mode appears twice (lambda and its conjugate) and each real root once, as a
    state-space eigenvalue listing (e.g. MATLAB's ``damp``) shows them.
    """
    ma = modal_analysis(p)
    f = [m.frequency_hz for m in ma.modes for _ in (0, 1)] + [abs(r) / (2 * math.pi) for r in ma.real_roots]
    return np.sort(np.asarray(f))


@dataclass(frozen=True)
class BearingFit:
    """Result of :func:`fit_bearing_stiffness`.

    Attributes
    ----------
    k_bx, k_by : fitted bearing stiffnesses, N/m.
    mode_numbers : which modes (1-based, by frequency) were matched to ``targets_hz``.
    targets_hz, achieved_hz : the targets and what the fitted model gives, Hz.
    max_relative_error : max |achieved / target - 1|.
    """

    k_bx: float
    k_by: float
    mode_numbers: tuple[int, int]
    targets_hz: tuple[float, float]
    achieved_hz: tuple[float, float]
    max_relative_error: float


def fit_bearing_stiffness(
    p: GearParameters,
    targets_hz: tuple[float, float] = (921.5, 1255.0),
    mode_numbers: tuple[int, int] = (1, 3),
    *,
    equal: bool = False,
    bounds: tuple[float, float] = (1e6, 1e11),
) -> BearingFit:
    """Bearing stiffness that puts two modes at two target frequencies (least squares in log space).

    Parameters
    ----------
    p : base parameters (everything but k_bx, k_by is kept).
    targets_hz : the two target frequencies, Hz.
    mode_numbers : 1-based mode numbers (sorted by frequency) to match, each in 1..5.
    equal : fit one stiffness for x and y (k_bx = k_by) instead of two.
    bounds : search range of each stiffness, N/m.
    """
    from scipy.optimize import least_squares

    if len(mode_numbers) != 2 or not all(isinstance(m, int) and 1 <= m <= 5 for m in mode_numbers):
        raise ValueError(f"mode_numbers={mode_numbers!r} is invalid: two integers in 1..5")
    if not all(math.isfinite(t) and t > 0 for t in targets_hz):
        raise ValueError(f"targets_hz={targets_hz!r} is invalid: two positive frequencies in Hz")
    lo, hi = math.log10(bounds[0]), math.log10(bounds[1])
    idx = [m - 1 for m in mode_numbers]

    def freqs(x: NDArray[np.float64]) -> NDArray[np.float64]:
        kx, ky = (10 ** x[0], 10 ** x[0]) if equal else (10 ** x[0], 10 ** x[1])
        return modal_analysis(p.replace(k_bx=float(kx), k_by=float(ky))).frequencies_hz()[idx]

    def residual(x: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.log(freqs(x) / np.asarray(targets_hz))

    grid = np.linspace(lo + 0.5, hi - 0.5, 4)
    starts = [[a] for a in grid] if equal else [[a, b] for a in grid for b in grid]
    best = None
    for x0 in starts:
        r = least_squares(residual, x0, bounds=([lo] * len(x0), [hi] * len(x0)))
        if best is None or r.cost < best.cost:
            best = r
    assert best is not None
    x = best.x
    kx, ky = (10 ** x[0], 10 ** x[0]) if equal else (10 ** x[0], 10 ** x[1])
    achieved = freqs(x)
    return BearingFit(
        k_bx=float(kx),
        k_by=float(ky),
        mode_numbers=(mode_numbers[0], mode_numbers[1]),
        targets_hz=(float(targets_hz[0]), float(targets_hz[1])),
        achieved_hz=(float(achieved[0]), float(achieved[1])),
        max_relative_error=float(np.max(np.abs(achieved / np.asarray(targets_hz) - 1.0))),
    )
