"""What every response of the solvers offers: the :class:`Response` protocol and its accessors.

A steady state over a mesh period (:class:`~gearlib.solvers.periodic.SteadyState`), one over a pinion
revolution (:class:`~gearlib.solvers.revolution.RevolutionSteadyState`) and a time integration
(:class:`~gearlib.solvers.simulation.TimeResponse`) all follow :class:`Response`, so a study or a
figure treats them alike. :class:`DofAccess` gives each the same accessors by DOF name and its time
base (mesh period, GMF, shaft frequencies), so nothing downstream re-derives the geometry.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from ..model.equations import DOF_NAMES
from ..model.geometry import TimeBase
from ..model.parameters import GearParameters
from ..model.system import gear_system

__all__ = ["Response", "DofAccess", "dof_index"]


def dof_index(name: str) -> int:
    """Row of a DOF in :data:`~gearlib.model.equations.DOF_NAMES`; ValueError naming the valid names."""
    try:
        return DOF_NAMES.index(name)
    except ValueError:
        raise ValueError(f"dof={name!r} is not a degree of freedom: valid names are {', '.join(DOF_NAMES)}") from None


class DofAccess:
    """Accessors shared by the solvers' results (a mixin: the result has ``params`` and ``acceleration``).

    ``acceleration`` has one row per DOF in :data:`~gearlib.model.equations.DOF_NAMES` order.
    """

    params: GearParameters
    acceleration: NDArray[np.float64]

    @property
    def time_base(self) -> TimeBase:
        """Mesh period, GMF and shaft frequencies of the model it was computed for."""
        return gear_system(self.params).time_base

    def dof(self, name: str) -> int:
        """Row of DOF ``name`` in the result's arrays (ValueError for an unknown name)."""
        return dof_index(name)

    def acceleration_of(self, name: str) -> NDArray[np.float64]:
        """Acceleration samples of DOF ``name`` at the result's times ``t`` (m/s^2, rad/s^2 for angles)."""
        return self.acceleration[dof_index(name)]


@runtime_checkable
class Response(Protocol):
    """What a figure or a study needs of a response: a steady state or a time integration.

    ``n_periods`` selects the last whole mesh periods of a time integration; a periodic orbit ignores
    it for peaks and harmonics (they do not depend on it) and repeats itself for the series.
    """

    params: GearParameters
    time_base: TimeBase
    #: True for exact Fourier coefficients (a periodic orbit), False for FFT bins of samples.
    exact: bool

    def dof(self, name: str) -> int:
        """Row of DOF ``name`` in the result's arrays."""
        ...

    def acceleration_of(self, name: str) -> NDArray[np.float64]:
        """Acceleration samples of DOF ``name``."""
        ...

    def steady_series(self, dof: str, n_periods: int = 1) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Times (s, from the start of a mesh cycle) and accelerations of the steady part."""
        ...

    def peak_of(self, dof: str, n_periods: int = ...) -> float:
        """max |a| of a DOF's acceleration in the steady part, m/s^2 (rad/s^2 for angles)."""
        ...

    def harmonic_amplitudes(self, dof: str, orders: int = 3, n_periods: int = ...) -> NDArray[np.float64]:
        """Single-sided amplitudes at 1..orders x GMF."""
        ...

    def spectrum_lines(self, dof: str, orders: int, n_periods: int = ...) -> tuple[NDArray, NDArray]:
        """(frequency Hz, amplitude) of the lines a spectrum figure draws."""
        ...
