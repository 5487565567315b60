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
from concurrent.futures import Executor
from dataclasses import dataclass
from typing import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.geometry import gear_geometry
from ..solvers.modal import modal_analysis
from ..paper import PAPER_FREQUENCIES_HZ
from ..model.parameters import GearParameters, takes_model
from ..model.system import Model, as_parameters
from .modal_studies import StiffnessScan, bearing_stiffness_scan, positive_stiffnesses

__all__ = [
    "BearingFit", "DEFAULT_FIT_MODES", "VALLEY_TOLERANCE", "EXACT_RESIDUAL", "highest_mode_bound_hz", "fit_bearing_stiffness",
    "eigenvalue_list_hz", "IdentificationStudy", "identification_study",
]


@takes_model
def highest_mode_bound_hz(p: GearParameters) -> float:
    """Lower bound on the highest undamped natural frequency, for any bearing stiffness, Hz.

    sqrt(eps k_pair / m_e) / 2 pi: the torsional mesh mode with rigid y bearings (interlacing).
    """
    g = gear_geometry(p)
    return math.sqrt(g.contact_ratio * p.k_pair / g.equivalent_mass) / (2 * math.pi)


@takes_model
def eigenvalue_list_hz(p: GearParameters) -> NDArray[np.float64]:
    """Natural frequencies |lambda| / 2 pi of all state-space eigenvalues, ascending, Hz.

    Each complex mode appears twice (lambda and its conjugate) and each real root once, as a
    state-space eigenvalue listing (e.g. MATLAB's ``damp``) shows them.
    """
    ma = modal_analysis(p)
    f = [m.frequency_hz for m in ma.modes for _ in (0, 1)] + [abs(r) / (2 * math.pi) for r in ma.real_roots]
    return np.sort(np.asarray(f))


#: The modes the default bearing stiffness is identified from: the paper's 1st mode (921.5 Hz) and its
#: "fifth mode" (1255 Hz) read as the 5th state-space eigenvalue, i.e. the 3rd mode. That the fit of
#: these gives the defaults ``GearParameters().k_bx, k_by`` (to two digits) is checked by the tests.
DEFAULT_FIT_MODES: tuple[int, int] = (1, 3)
#: An identification fit whose objective lies within this fraction of its least value is as good as
#: the least one: the stiffness ranges of :class:`BearingFit` span that valley.
VALLEY_TOLERANCE = 0.01
#: A fit whose residual norm is below this is exact (the targets are met); its minimiser is a point.
EXACT_RESIDUAL = 1e-6


@dataclass(frozen=True)
class BearingFit:
    """Result of :func:`fit_bearing_stiffness`.

    Attributes
    ----------
    k_bx, k_by : one minimiser, N/m. When ``unique`` is False it is an arbitrary point of a valley
        (which one depends on the solver's path, so on the machine): quote the ranges instead.
    mode_numbers : which modes (1-based, by frequency) were matched to ``targets_hz``.
    targets_hz, achieved_hz : the targets and what the fitted model gives, Hz.
    max_relative_error : max |achieved / target - 1| at the minimiser.
    residual_norm : the least value reached of the objective, sqrt(sum ln(achieved / target)^2).
    unique : whether the minimiser is determined: an exact fit, or an inexact one whose Jacobian has
        full rank (the objective curves up in every direction).
    k_bx_range, k_by_range : smallest and largest stiffness, N/m, at which the objective can stay
        within :data:`VALLEY_TOLERANCE` of its least value (``(k, k)`` for an exact fit).
    """

    k_bx: float
    k_by: float
    mode_numbers: tuple[int, int]
    targets_hz: tuple[float, float]
    achieved_hz: tuple[float, float]
    max_relative_error: float
    residual_norm: float
    unique: bool
    k_bx_range: tuple[float, float]
    k_by_range: tuple[float, float]


@takes_model
def fit_bearing_stiffness(
    p: GearParameters,
    targets_hz: tuple[float, float] = PAPER_FREQUENCIES_HZ,
    mode_numbers: tuple[int, int] = DEFAULT_FIT_MODES,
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

    Notes
    -----
    When the targets cannot be met, the least error is still determined but its minimiser may not
    be: over a range of one stiffness the two matched modes may not depend on it at all. The result
    then says so (``unique``) and gives the valley of stiffnesses within :data:`VALLEY_TOLERANCE` of
    the least error.
    """
    if len(mode_numbers) != 2 or not all(isinstance(m, int) and 1 <= m <= 5 for m in mode_numbers):
        raise ValueError(f"mode_numbers={mode_numbers!r} is invalid: two integers in 1..5")
    if not all(math.isfinite(t) and t > 0 for t in targets_hz):
        raise ValueError(f"targets_hz={targets_hz!r} is invalid: two positive frequencies in Hz")
    if not (0 < bounds[0] < bounds[1] and math.isfinite(bounds[1])):
        raise ValueError(f"bounds={bounds!r} is invalid: 0 < lower < upper, N/m")
    lo, hi = math.log10(bounds[0]), math.log10(bounds[1])
    idx = [m - 1 for m in mode_numbers]
    target = np.asarray(targets_hz, dtype=float)

    def stiffness(x: NDArray[np.float64]) -> tuple[float, float]:
        return (float(10 ** x[0]), float(10 ** x[0])) if equal else (float(10 ** x[0]), float(10 ** x[1]))

    def freqs(x: NDArray[np.float64]) -> NDArray[np.float64]:
        kx, ky = stiffness(x)
        return modal_analysis(p.replace(k_bx=kx, k_by=ky)).frequencies_hz()[idx]

    def residual(x: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.log(freqs(x) / target)

    x = _least_squares_from_a_grid(residual, 1 if equal else 2, lo, hi)
    kx, ky = stiffness(x)
    achieved = freqs(x)
    norm = float(np.linalg.norm(residual(x)))
    if norm < EXACT_RESIDUAL:
        unique, kx_range, ky_range = True, (kx, kx), (ky, ky)
    else:
        unique = _full_rank(residual, x, lo, hi)
        kx_range, ky_range = _valley_ranges(residual, x, lo, hi, norm**2 * (1.0 + VALLEY_TOLERANCE), equal)
    return BearingFit(
        k_bx=kx,
        k_by=ky,
        mode_numbers=(mode_numbers[0], mode_numbers[1]),
        targets_hz=(float(targets_hz[0]), float(targets_hz[1])),
        achieved_hz=(float(achieved[0]), float(achieved[1])),
        max_relative_error=float(np.max(np.abs(achieved / target - 1.0))),
        residual_norm=norm,
        unique=unique,
        k_bx_range=(float(kx_range[0]), float(kx_range[1])),
        k_by_range=(float(ky_range[0]), float(ky_range[1])),
    )


Residual = Callable[[NDArray[np.float64]], NDArray[np.float64]]


def _least_squares_from_a_grid(residual: Residual, n: int, lo: float, hi: float) -> NDArray[np.float64]:
    """The best of bounded least-squares runs started on a 4-point grid per unknown (log10 k)."""
    from scipy.optimize import least_squares

    grid = np.linspace(lo + 0.5, hi - 0.5, 4)
    starts = [[a] for a in grid] if n == 1 else [[a, b] for a in grid for b in grid]
    best = None
    for x0 in starts:
        # Tight tolerances: an exact fit then converges to round-off, so its digits do not depend on
        # the path the solver took.
        r = least_squares(residual, x0, bounds=([lo] * n, [hi] * n), xtol=1e-12, ftol=1e-12, gtol=1e-12)
        if best is None or r.cost < best.cost:
            best = r
    assert best is not None
    return np.asarray(best.x)


def _valley_ranges(residual: Residual, x: NDArray[np.float64], lo: float, hi: float, level: float,
                   equal: bool) -> tuple[tuple[float, float], tuple[float, float]]:
    """(k_bx, k_by) ranges, N/m, over which the objective can stay at or below ``level``."""
    cost = lambda z: float(np.sum(residual(z) ** 2))  # noqa: E731
    if equal:
        r = _valley_1d(lambda a: cost(np.array([a])), x[0], lo, hi, level)
        return (10 ** r[0], 10 ** r[1]), (10 ** r[0], 10 ** r[1])
    rx = _valley_1d(lambda a: _profile(cost, a, 0, lo, hi), x[0], lo, hi, level)
    ry = _valley_1d(lambda b: _profile(cost, b, 1, lo, hi), x[1], lo, hi, level)
    return (10 ** rx[0], 10 ** rx[1]), (10 ** ry[0], 10 ** ry[1])


def _full_rank(residual: Residual, x: NDArray[np.float64], lo: float, hi: float, step: float = 1e-3) -> bool:
    # Central differences in log10 k (one-sided at a bound); a stiffness the matched modes do not
    # depend on gives a zero column, exactly, since those modes are then the same numbers.
    cols = []
    for i in range(x.size):
        up, down = x.copy(), x.copy()
        up[i], down[i] = min(x[i] + step, hi), max(x[i] - step, lo)
        cols.append((residual(up) - residual(down)) / (up[i] - down[i]))
    s = np.linalg.svd(np.column_stack(cols), compute_uv=False)
    return bool(s[-1] > 1e-6 * max(s[0], 1e-300))


def _profile(cost: Callable[[NDArray[np.float64]], float], value: float, axis: int, lo: float, hi: float) -> float:
    """Least objective over the other stiffness with this one (log10 k) fixed."""
    from scipy.optimize import minimize_scalar

    def at(other: float) -> float:
        z = np.empty(2)
        z[axis], z[1 - axis] = value, other
        return cost(z)

    grid = np.linspace(lo, hi, 11)
    j = int(np.argmin([at(b) for b in grid]))
    a, b = grid[max(j - 1, 0)], grid[min(j + 1, grid.size - 1)]
    r = minimize_scalar(at, bounds=(a, b), method="bounded", options={"xatol": 1e-7})
    return float(min(r.fun, at(grid[j])))


def _valley_1d(f: Callable[[float], float], x0: float, lo: float, hi: float, level: float,
               step: float = 0.25) -> tuple[float, float]:
    """Interval around x0 (log10 k) where f stays at or below ``level``, edges to 1e-7 decades."""
    from scipy.optimize import brentq

    edges = []
    for direction, limit in ((-1.0, lo), (1.0, hi)):
        inside = x0
        while True:
            trial = inside + direction * step
            if (trial - limit) * direction >= 0:
                edges.append(limit if f(limit) <= level else brentq(lambda a: f(a) - level, inside, limit, xtol=1e-7))
                break
            if f(trial) > level:
                edges.append(brentq(lambda a: f(a) - level, inside, trial, xtol=1e-7))
                break
            inside = trial
    return edges[0], edges[1]


@dataclass(frozen=True)
class IdentificationStudy:
    """What the two reported frequencies say about the bearing stiffness (the figure of the gaps chapter).

    Attributes
    ----------
    params : base parameters.
    bound_hz : :func:`highest_mode_bound_hz` of ``params``.
    line : the modes over ``line.k_by`` at the fixed k_bx of ``params``.
    grid : stiffness values of a square (k_bx, k_by) grid, N/m.
    grid_highest_hz : highest natural frequency on the grid, ``[i_by, i_bx]``, Hz.
    """

    params: GearParameters
    bound_hz: float
    line: StiffnessScan
    grid: NDArray[np.float64]
    grid_highest_hz: NDArray[np.float64]

    def grid_minimum(self) -> tuple[float, float, float]:
        """(k_bx, k_by, frequency) of the lowest highest mode on the grid."""
        i, j = np.unravel_index(np.argmin(self.grid_highest_hz), self.grid_highest_hz.shape)
        return float(self.grid[j]), float(self.grid[i]), float(self.grid_highest_hz[i, j])


def identification_study(
    model: Model, k_by_values: ArrayLike | None = None, k_grid: ArrayLike | None = None, *,
    executor: Executor | None = None,
) -> IdentificationStudy:
    """Modes against k_by at ``p``'s k_bx (default 1e6-1e10 N/m, 121 values) and the highest mode
    over a square grid of both stiffnesses (default 1e6-1e10 N/m, 17 a side).

    ``executor``: see :mod:`gearlib.studies.parallel` (serial by default)."""
    p = as_parameters(model)
    k_by = np.sort(positive_stiffnesses(np.logspace(6, 10, 121) if k_by_values is None else k_by_values,
                                        "k_by_values", at_least=2))
    grid = np.sort(positive_stiffnesses(np.logspace(6, 10, 17) if k_grid is None else k_grid, "k_grid", at_least=2))
    line = bearing_stiffness_scan(p, np.full(k_by.size, p.k_bx), k_by, executor=executor)
    kx, ky = np.meshgrid(grid, grid)  # [i_by, i_bx]
    square = bearing_stiffness_scan(p, kx.ravel(), ky.ravel(), executor=executor)
    top = square.frequencies_hz()[:, -1].reshape(kx.shape)
    return IdentificationStudy(p, highest_mode_bound_hz(p), line, grid, top)
