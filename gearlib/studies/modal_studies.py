"""Studies of the mean (average-stiffness, friction-free) system: its modes and frequency response,
and the modes over a range of bearing stiffness (the paper's Figs. 5 and 6)."""

from __future__ import annotations

from concurrent.futures import Executor
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.parameters import GearParameters
from ..model.geometry import TimeBase
from ..model.system import GearSystem, as_parameters, as_system
from ..solvers.modal import FrequencyResponse, ModalAnalysis, frequency_response, modal_analysis
from .parallel import map_points

__all__ = ["MeanSystemResponse", "mean_system_response", "UNDAMPED_RATIO", "StiffnessScan",
           "positive_stiffnesses", "bearing_stiffness_scan"]


# --- the mean system: modes and frequency response -----------------------------------------------
@dataclass(frozen=True)
class MeanSystemResponse:
    """Modes and frequency response of the mean (average-stiffness, friction-free) system."""

    modal: ModalAnalysis
    response: FrequencyResponse

    @property
    def params(self) -> GearParameters:
        return self.modal.params

    @property
    def time_base(self) -> TimeBase:
        """Mesh period, GMF and shaft frequencies of the model."""
        return as_system(self.params).time_base


#: A mode with a damping ratio at or below this counts as undamped (its peak is unbounded).
UNDAMPED_RATIO = 1e-6


def mean_system_response(model: GearSystem | GearParameters, frequency_hz: ArrayLike | None = None) -> MeanSystemResponse:
    """The modes of ``p``'s mean system and its response to a harmonic unit mesh force.

    ``frequency_hz`` defaults to 10-4000 Hz with the damped natural frequencies added, so that the
    peaks are resolved; an undamped mode has no finite peak, so its frequency (and any grid point on
    it) is left out instead.
    """
    p = as_parameters(model)
    ma = modal_analysis(p)
    if frequency_hz is None:
        grid = np.linspace(10.0, 4000.0, 800)
        undamped = np.array([m.frequency_hz for m in ma.modes if m.damping_ratio <= UNDAMPED_RATIO])
        if undamped.size:
            grid = grid[np.all(np.abs(grid[:, None] / undamped[None, :] - 1.0) > UNDAMPED_RATIO, axis=1)]
        inside = [m.frequency_hz for m in ma.modes
                  if grid[0] < m.frequency_hz < grid[-1] and m.damping_ratio > UNDAMPED_RATIO]
        f = np.unique(np.concatenate([grid, inside]))
    else:
        f = np.asarray(frequency_hz, dtype=float)
    return MeanSystemResponse(ma, frequency_response(p, f))


# --- bearing stiffness ---------------------------------------------------------------------------
@dataclass(frozen=True)
class StiffnessScan:
    """Modes of the mean system over pairs of bearing stiffness (k_bx[i], k_by[i]).

    Attributes
    ----------
    params : base parameters (k_bx, k_by replaced point by point).
    k_bx, k_by : the stiffness pairs, N/m, shape (n,).
    analyses : one :class:`~gearlib.solvers.modal.ModalAnalysis` per pair.
    """

    params: GearParameters
    k_bx: NDArray[np.float64]
    k_by: NDArray[np.float64]
    analyses: tuple[ModalAnalysis, ...]

    def frequencies_hz(self) -> NDArray[np.float64]:
        """Natural frequencies, shape (n, n_modes), NaN where a pair has fewer modes, Hz."""
        n_modes = max(len(a.modes) for a in self.analyses)
        out = np.full((len(self.analyses), n_modes), np.nan)
        for j, a in enumerate(self.analyses):
            out[j, : len(a.modes)] = a.frequencies_hz()
        return out


def positive_stiffnesses(values: ArrayLike, name: str, at_least: int = 1) -> NDArray[np.float64]:
    """``values`` as a flat array of stiffnesses, N/m; ValueError naming ``name`` unless there are at
    least ``at_least`` of them, all positive and finite."""
    v = np.asarray(values, dtype=float).ravel()
    if v.size < at_least or not np.all(np.isfinite(v)) or np.any(v <= 0):
        raise ValueError(f"{name} must hold at least {at_least} positive, finite stiffness values in N/m")
    return v


def _modal_at(p: GearParameters, k_bx: float, k_by: float) -> ModalAnalysis:
    return modal_analysis(p.replace(k_bx=k_bx, k_by=k_by))


def bearing_stiffness_scan(model: GearSystem | GearParameters, k_bx: ArrayLike, k_by: ArrayLike | None = None, *,
                           executor: Executor | None = None) -> StiffnessScan:
    """One modal analysis per stiffness pair; ``k_by=None`` scans k_bx = k_by along ``k_bx``.

    ``executor``: see :mod:`gearlib.studies.parallel` (serial by default)."""
    p = as_parameters(model)
    kx = positive_stiffnesses(k_bx, "k_bx")
    ky = kx if k_by is None else positive_stiffnesses(k_by, "k_by")
    kx, ky = np.broadcast_arrays(kx, ky)
    analyses = tuple(map_points(_modal_at, [p] * kx.size, kx.tolist(), ky.tolist(), executor=executor))
    return StiffnessScan(p, kx.copy(), ky.copy(), analyses)
