"""Studies: the questions the chapters ask of the model, each solved once and returned as a result.

A study runs the solvers over a set of parameters and returns a frozen dataclass that holds its
grid and its results and answers the questions a reader asks of them. Figures draw a study's result;
they never solve (see the layer map in :mod:`gearlib`).

* :func:`friction_comparison`: one parameter set without (mu0 = 0) and with friction -- the paper's
  central comparison (its Figs. 7-11);
* :func:`mean_system_response`: the modes and the frequency response of the mean system (Figs. 5, 6);
* :func:`bearing_stiffness_scan`: the modes over a range of bearing stiffness;
* :func:`damping_study`: the friction comparison over the assumed mesh damping ratio.

Steady states (:class:`~gearlib.periodic.SteadyState`) and time integrations
(:class:`~gearlib.simulation.TimeResponse`) both follow the :class:`Response` protocol, so a study
or a figure treats them alike.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from concurrent.futures import Executor
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .modal import FrequencyResponse, ModalAnalysis, frequency_response, modal_analysis
from .parallel import map_points
from .parameters import GearParameters
from .periodic import ParametricInstabilityError, periodic_steady_state

__all__ = [
    "Response",
    "balance_load",
    "FrictionComparison",
    "friction_comparison",
    "MeanSystemResponse",
    "mean_system_response",
    "StiffnessScan",
    "positive_stiffnesses",
    "bearing_stiffness_scan",
    "DampingStudy",
    "damping_study",
    "DAMPING_FORMS",
]


@runtime_checkable
class Response(Protocol):
    """What a figure or a study needs of a response: a steady state or a time integration.

    ``n_periods`` selects the last whole mesh periods of a time integration; a periodic orbit ignores
    it for peaks and harmonics (they do not depend on it) and repeats itself for the series.
    """

    params: GearParameters
    #: True for exact Fourier coefficients (a periodic orbit), False for FFT bins of samples.
    exact: bool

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


def balance_load(p: GearParameters, reference: GearParameters) -> GearParameters:
    """``p`` with its load torque scaled with its motor torque as in ``reference``.

    Table 1's torques are the lossless static balance (T_g / T_p = z_g / z_p); a widget that moves the
    motor torque keeps that balance, so that the mean speed stays the nominal one.
    """
    return p.replace(T_g=reference.T_g * p.T_p / reference.T_p)


# --- with and without friction -------------------------------------------------------------------
@dataclass(frozen=True)
class FrictionComparison:
    """One parameter set solved without friction (mu0 = 0) and with its own mu0.

    Attributes
    ----------
    params : the parameters with friction (``without.params`` is the same with mu0 = 0).
    without, with_ : the two responses (steady states, or time integrations for the nonlinear
        variants).
    method : "periodic" (exact steady states) or "time integration".
    """

    params: GearParameters
    without: Response
    with_: Response
    method: str

    def peak(self, dof: str) -> tuple[float, float]:
        """Peak |a| of ``dof`` without and with friction, m/s^2."""
        return self.without.peak_of(dof), self.with_.peak_of(dof)

    def harmonics(self, dof: str, orders: int = 3) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Amplitudes at 1..orders x GMF of ``dof`` without and with friction, m/s^2."""
        return self.without.harmonic_amplitudes(dof, orders), self.with_.harmonic_amplitudes(dof, orders)

    def ratio(self, dof: str) -> float:
        """Peak with friction over peak without (inf where there is no response without friction)."""
        without, with_ = self.peak(dof)
        return with_ / without if without > 0.0 else math.inf


def friction_comparison(p: GearParameters, *, t_end: float = 0.04) -> FrictionComparison:
    """Solve ``p`` without (mu0 = 0) and with friction.

    Linear models use the exact periodic solver. The regularised sign and the actual sliding velocity
    make the model nonlinear: they are integrated in time (LSODA from equilibrium for ``t_end`` s, 64
    samples per mesh period, steady part the last 20 mesh periods).

    Raises :class:`~gearlib.periodic.ParametricInstabilityError` if either has no stable steady state.
    """
    if p.friction_is_piecewise_affine:
        return FrictionComparison(p, periodic_steady_state(p.replace(mu0=0.0)), periodic_steady_state(p), "periodic")
    from .simulation import simulate

    def run(q: GearParameters) -> Response:
        return simulate(q, t_end=t_end, method="LSODA", rtol=1e-7, samples_per_period=64)

    return FrictionComparison(p, run(p.replace(mu0=0.0)), run(p), "time integration")


# --- the mean system: modes and frequency response -----------------------------------------------
@dataclass(frozen=True)
class MeanSystemResponse:
    """Modes and frequency response of the mean (average-stiffness, friction-free) system."""

    modal: ModalAnalysis
    response: FrequencyResponse

    @property
    def params(self) -> GearParameters:
        return self.modal.params


#: A mode with a damping ratio at or below this counts as undamped (its peak is unbounded).
UNDAMPED_RATIO = 1e-6


def mean_system_response(p: GearParameters, frequency_hz: ArrayLike | None = None) -> MeanSystemResponse:
    """The modes of ``p``'s mean system and its response to a harmonic unit mesh force.

    ``frequency_hz`` defaults to 10-4000 Hz with the damped natural frequencies added, so that the
    peaks are resolved; an undamped mode has no finite peak, so its frequency (and any grid point on
    it) is left out instead.
    """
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
    analyses : one :class:`~gearlib.modal.ModalAnalysis` per pair.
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


def bearing_stiffness_scan(p: GearParameters, k_bx: ArrayLike, k_by: ArrayLike | None = None, *,
                           executor: Executor | None = None) -> StiffnessScan:
    """One modal analysis per stiffness pair; ``k_by=None`` scans k_bx = k_by along ``k_bx``.

    ``executor``: see :mod:`gearlib.parallel` (serial by default)."""
    kx = positive_stiffnesses(k_bx, "k_bx")
    ky = kx if k_by is None else positive_stiffnesses(k_by, "k_by")
    kx, ky = np.broadcast_arrays(kx, ky)
    analyses = tuple(map_points(_modal_at, [p] * kx.size, kx.tolist(), ky.tolist(), executor=executor))
    return StiffnessScan(p, kx.copy(), ky.copy(), analyses)


# --- damping -------------------------------------------------------------------------------------
#: The two forms of the mesh damping (see :attr:`GearParameters.damping_form`).
DAMPING_FORMS = ("equivalent-mass", "as-printed")


@dataclass(frozen=True)
class DampingStudy:
    """The friction comparison over the mesh damping ratio, for each damping form.

    Attributes
    ----------
    params : base parameters (zeta_mesh and damping_form replaced).
    zetas : mesh damping ratios, shape (n,).
    forms : damping forms.
    comparisons : ``comparisons[form][i]`` at ``zetas[i]``; None where a steady state is unstable.
    """

    params: GearParameters
    zetas: NDArray[np.float64]
    forms: tuple[str, ...]
    comparisons: dict[str, tuple[FrictionComparison | None, ...]]

    def peaks(self, form: str, dof: str = "y_p") -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Peak |a| without and with friction over ``zetas`` (NaN where unstable), m/s^2."""
        pairs = [c.peak(dof) if c is not None else (math.nan, math.nan) for c in self.comparisons[form]]
        arr = np.array(pairs, dtype=float).reshape(-1, 2)
        return arr[:, 0], arr[:, 1]

    def harmonic(self, form: str, order: int, dof: str = "y_p") -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Amplitude at ``order`` x GMF without and with friction over ``zetas`` (NaN where unstable)."""
        pairs = []
        for c in self.comparisons[form]:
            if c is None:
                pairs.append((math.nan, math.nan))
            else:
                a0, a1 = c.harmonics(dof, order)
                pairs.append((a0[order - 1], a1[order - 1]))
        arr = np.array(pairs, dtype=float).reshape(-1, 2)
        return arr[:, 0], arr[:, 1]


def _comparison_or_none(q: GearParameters) -> FrictionComparison | None:
    try:
        return friction_comparison(q)
    except ParametricInstabilityError:
        return None


def damping_study(
    p: GearParameters, zetas: ArrayLike | None = None, forms: Sequence[str] = DAMPING_FORMS, *,
    executor: Executor | None = None,
) -> DampingStudy:
    """:func:`friction_comparison` at each mesh damping ratio (default 0.02-0.2) and damping form.

    ``executor``: see :mod:`gearlib.parallel` (serial by default)."""
    z = np.linspace(0.02, 0.2, 10) if zetas is None else np.asarray(zetas, dtype=float).ravel()
    if z.size < 1 or not np.all(np.isfinite(z)) or np.any(z <= 0):
        raise ValueError("zetas must hold positive, finite damping ratios")
    forms = tuple(forms)
    if not forms or any(f not in DAMPING_FORMS for f in forms):
        raise ValueError(f"forms={forms!r} is invalid: valid values are {', '.join(DAMPING_FORMS)}")
    cases = [p.replace(zeta_mesh=float(v), damping_form=f) for f in forms for v in z]
    solved = map_points(_comparison_or_none, cases, executor=executor)
    comparisons = {f: tuple(solved[i * z.size:(i + 1) * z.size]) for i, f in enumerate(forms)}
    return DampingStudy(p, z, forms, comparisons)
