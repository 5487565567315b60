"""The paper's central comparison: one parameter set without (mu0 = 0) and with friction.

* :func:`friction_comparison`: the two responses (the paper's Figs. 7-11);
* :func:`damping_study`: the friction comparison over the assumed mesh damping ratio.

Steady states and time integrations both follow :class:`~gearlib.solvers.response.Response`, so a
comparison treats them alike.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from concurrent.futures import Executor
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.parameters import GearParameters, takes_model
from ..model.system import GearSystem, as_parameters
from ..solvers.periodic import ParametricInstabilityError, periodic_steady_state
from ..solvers.response import Response
from .parallel import map_points

__all__ = ["balance_load", "FrictionComparison", "friction_comparison", "steady_response", "DampingStudy", "damping_study",
           "DAMPING_FORMS", "SMOOTH_PANELS"]


@takes_model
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
    method : "periodic" (exact steady states over a mesh period), "periodic (smooth)" (exact steady
        states over a revolution, for a smooth friction law) or "time integration".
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


#: Quadrature panels per mesh period of the revolution solver for a regularised sign: tanh(V_s / w)
#: turns within a few per cent of the period; 64 panels give the harmonics to 1e-10 of 128 (tested).
SMOOTH_PANELS = 64


def steady_response(model: GearSystem | GearParameters, *, t_end: float = 0.04) -> tuple[Response, str]:
    """The steady state of one model (or parameter set), by the method its friction law allows, and
    that method's name.

    Linear models use an exact periodic solver: the mesh-period solver where the friction factors are
    piecewise affine (the exact sign; ``"periodic"``), the revolution solver with
    :data:`SMOOTH_PANELS` panels per period where the sign is regularised on the nominal sliding
    velocity (smooth, but still linear time-periodic; ``"periodic (smooth)"``). The actual sliding
    velocity makes the model nonlinear: it is integrated in time (LSODA from equilibrium for ``t_end``
    s, 64 samples per mesh period, steady part the last 20 mesh periods; ``"time integration"``).

    Raises :class:`~gearlib.solvers.periodic.ParametricInstabilityError` if it has no stable steady state.
    """
    p = as_parameters(model)
    if p.friction_is_piecewise_affine:
        return periodic_steady_state(p), "periodic"
    if p.sliding_velocity_source == "nominal":
        from ..model.revolution_mesh import paper_revolution_mesh
        from ..solvers.revolution import revolution_steady_state

        return revolution_steady_state(paper_revolution_mesh(p), panels_per_period=SMOOTH_PANELS), "periodic (smooth)"
    from ..solvers.simulation import simulate

    return simulate(p, t_end=t_end, method="LSODA", rtol=1e-7, samples_per_period=64), "time integration"


def friction_comparison(model: GearSystem | GearParameters, *, t_end: float = 0.04) -> FrictionComparison:
    """Solve a model (or parameter set) without (mu0 = 0) and with friction, each by
    :func:`steady_response` with the method of the friction law *with* friction (so that both cases
    are solved alike).

    Raises :class:`~gearlib.solvers.periodic.ParametricInstabilityError` if either has no stable steady state.

    Examples
    --------
    >>> from gearlib import GearParameters, friction_comparison
    >>> c = friction_comparison(GearParameters(mu0=0.1))
    >>> round(c.ratio("y_p"), 3)  # Y peak with friction over without
    0.998
    """
    p = as_parameters(model)
    with_, method = steady_response(p, t_end=t_end)
    # mu0 = 0 keeps the friction law's fields, hence the method: both cases solved the same way.
    without, _ = steady_response(p.replace(mu0=0.0), t_end=t_end)
    return FrictionComparison(p, without, with_, method)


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
    model: GearSystem | GearParameters, zetas: ArrayLike | None = None, forms: Sequence[str] = DAMPING_FORMS, *,
    executor: Executor | None = None,
) -> DampingStudy:
    """:func:`friction_comparison` at each mesh damping ratio (default 0.02-0.2) and damping form.

    ``executor``: see :mod:`gearlib.studies.parallel` (serial by default)."""
    p = as_parameters(model)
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
