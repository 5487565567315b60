"""Parameter studies the paper could not afford: speed sweeps and stability charts.

Both are loops over the exact periodic solver (:mod:`gearlib.solvers.periodic`), so each point costs a few
milliseconds instead of a long time integration through the transient.
"""

from __future__ import annotations

from concurrent.futures import Executor
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.equations import DOF_NAMES
from ..solvers.modal import modal_analysis
from .parallel import map_points
from ..model.parameters import GearParameters
from ..model.system import Model, as_parameters
from ..solvers.periodic import floquet_multipliers, is_stable, periodic_steady_state

__all__ = ["SpeedSweep", "StabilityMap", "speed_sweep", "stability_map", "resonance_speeds"]


@dataclass(frozen=True)
class SpeedSweep:
    """Harmonic amplitudes of the steady state over pinion speed.

    Attributes
    ----------
    params : base parameters (``n_p_rpm`` is overridden point by point).
    speeds_rpm : pinion speeds, rev/min.
    gmf_hz : mesh frequency at each speed, Hz.
    amplitudes : dict DOF name -> array (n_speeds, orders) of acceleration amplitudes at k GMF
        (rad/s^2 for angles, m/s^2 for translations).
    spectral_radius : largest Floquet multiplier modulus at each speed.
    stable : spectral_radius < 1 (see :func:`gearlib.solvers.periodic.is_stable`). Amplitudes at unstable speeds are those of the (unstable, never
        reached) periodic orbit and are shown as such, not as a response.
    mode_frequencies_hz : natural frequencies of the mean system, Hz (they do not depend on speed).
    """

    params: GearParameters
    speeds_rpm: NDArray[np.float64]
    gmf_hz: NDArray[np.float64]
    amplitudes: dict[str, NDArray[np.float64]]
    spectral_radius: NDArray[np.float64]
    stable: NDArray[np.bool_]
    mode_frequencies_hz: NDArray[np.float64]


def _validated_speeds(speeds_rpm: ArrayLike) -> NDArray[np.float64]:
    s = np.atleast_1d(np.asarray(speeds_rpm, dtype=float))
    if s.ndim != 1 or s.size == 0 or not np.all(np.isfinite(s)) or np.any(s <= 0):
        raise ValueError("speeds_rpm must be a 1-D array of positive finite speeds (rev/min)")
    return s


def _speed_point(p: GearParameters, n_p_rpm: float, orders: int,
                 dofs: tuple[str, ...]) -> tuple[dict[str, NDArray[np.float64]], float]:
    ss = periodic_steady_state(p.replace(n_p_rpm=n_p_rpm), samples_per_period=4, n_harmonics=orders,
                               check_stability=False)
    return {d: ss.harmonic_amplitudes(d, orders) for d in dofs}, ss.spectral_radius


def speed_sweep(
    model: Model, speeds_rpm: ArrayLike, *, orders: int = 3, dofs: tuple[str, ...] = ("y_p", "x_p"),
    executor: Executor | None = None,
) -> SpeedSweep:
    """Steady-state harmonic amplitudes at ``orders`` multiples of GMF for each pinion speed.

    ``executor``: any :class:`concurrent.futures.Executor` to run the speeds on (see
    :mod:`gearlib.studies.parallel`); serial by default, the same result either way.
    """
    p = as_parameters(model)
    speeds = _validated_speeds(speeds_rpm)
    for d in dofs:
        if d not in DOF_NAMES:
            raise ValueError(f"dofs: {d!r} is not one of {', '.join(DOF_NAMES)}")
    n = speeds.size
    points = map_points(_speed_point, [p] * n, speeds.tolist(), [orders] * n, [tuple(dofs)] * n, executor=executor)
    amps = {d: np.array([a[d] for a, _ in points]).reshape(n, orders) for d in dofs}
    rho = np.array([r for _, r in points], dtype=float)
    return SpeedSweep(
        params=p,
        speeds_rpm=speeds,
        gmf_hz=speeds / 60.0 * p.z_p,
        amplitudes=amps,
        spectral_radius=rho,
        stable=is_stable(rho),
        mode_frequencies_hz=modal_analysis(p).frequencies_hz(),
    )


def resonance_speeds(model: Model, orders: int = 3) -> dict[int, NDArray[np.float64]]:
    """Pinion speeds (rpm) at which k GMF meets a natural frequency: k z_p n / 60 = f_mode."""
    p = as_parameters(model)
    f = modal_analysis(p).frequencies_hz()
    return {k: 60.0 * f / (k * p.z_p) for k in range(1, orders + 1)}


@dataclass(frozen=True)
class StabilityMap:
    """Largest Floquet multiplier modulus over pinion speed and one more parameter.

    Attributes
    ----------
    params : base parameters.
    speeds_rpm : pinion speeds, rev/min (columns).
    name : the second parameter's field name.
    values : its values (rows).
    spectral_radius : array (len(values), len(speeds_rpm)); >= 1 means parametrically unstable.
    """

    params: GearParameters
    speeds_rpm: NDArray[np.float64]
    name: str
    values: NDArray[np.float64]
    spectral_radius: NDArray[np.float64]

    @property
    def unstable(self) -> NDArray[np.bool_]:
        return ~is_stable(self.spectral_radius)


def _stability_row(base: GearParameters, speeds_rpm: list[float]) -> list[float]:
    return [float(abs(floquet_multipliers(base.replace(n_p_rpm=n))[0])) for n in speeds_rpm]


def stability_map(model: Model, speeds_rpm: ArrayLike, name: str, values: ArrayLike, *,
                  executor: Executor | None = None) -> StabilityMap:
    """Spectral radius of the monodromy matrix over (``name`` value, speed).

    ``executor`` runs one row (one ``name`` value) per task (:mod:`gearlib.studies.parallel`).

    Raises
    ------
    ValueError
        Unknown field name or a value outside its valid range (the parameter object checks it).
    """
    p = as_parameters(model)
    speeds = _validated_speeds(speeds_rpm)
    vals = np.atleast_1d(np.asarray(values, dtype=float))
    if name not in p.as_dict():
        raise ValueError(f"name={name!r} is not a parameter of GearParameters")
    bases = [p.replace(**{name: float(v)}) for v in vals]  # validated here, before any task starts
    rows = map_points(_stability_row, bases, [speeds.tolist()] * len(bases), executor=executor)
    rho = np.array(rows, dtype=float).reshape(vals.size, speeds.size)
    return StabilityMap(p, speeds, name, vals, rho)
