"""Exact periodic steady state over one pinion revolution, for a mesh that differs from period to period.

A damaged pinion tooth (a crack, a spall) changes the mesh coefficients only while that tooth is in
contact, so the model z' = A(t) z + b is periodic with the pinion revolution T_rev = z_p T, not with
the mesh period T. This module computes the exact periodic steady state of that system by the
Floquet method of :mod:`gearlib.solvers.periodic`, over the revolution.

The mesh it solves is a :class:`~gearlib.model.revolution_mesh.RevolutionMesh` (see that module).

The solver
----------
Each class's period is split at its breakpoints into smooth pieces, each piece into equal quadrature
panels (at most T / ``panels_per_period`` long) with ``gauss_points`` Gauss-Legendre nodes; the state
is carried from point to point (piece ends, panel edges, Gauss nodes, uniform samples) by the
fourth-order Magnus propagator of the augmented system [[A, b], [0, 0]],

    Omega = h/2 (A1 + A2) + sqrt(3) h^2 / 12 [A2, A1],   A1,2 = A(t_mid -/+ h / (2 sqrt 3)),

in the similarity-scaled state of :meth:`GearSystem.state_scale` (as :mod:`gearlib.solvers.periodic` does).
These propagators, their running products and the maps from a period's initial state to the
accelerations, the mesh force and the Fourier integrals are computed once per class; healthy periods
share them. The monodromy matrix of the revolution is the product of the class monodromies over the
58 periods (powers for runs of equal classes); its eigenvalues are the Floquet multipliers of the
revolution (the mesh-period multipliers to the power z_p for a healthy mesh). The fixed point is
carried from period to period, and the accelerations of every period follow from its initial state
by the class maps. The Fourier coefficients at shaft orders m = 1..n_orders,

    c_m = (1 / T_rev) int_0^T_rev a(t) exp(-2 pi i m t / T_rev) dt,

are integrated by Gauss quadrature piece by piece (the accelerations jump at the breakpoints), so they
are exact Fourier coefficients, not FFT bins: shaft order m is the frequency m f_shaft, and order
k z_p is the k-th mesh harmonic.

Sweeps
------
A :class:`~gearlib.solvers.period_maps.PropagatorCache` passed to several calls (or :func:`revolution_steady_states`, which makes
one) keeps each class's propagators, keyed on the parameters, the settings and the class itself
(:class:`PeriodClass` compares equal when it holds the same function object, breakpoints and name).
A sweep over crack depths that reuses one healthy :class:`PeriodClass` object (such as
:func:`paper_period_class`'s, cached per parameter set) recomputes only the cracked classes.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, fields
from typing import TYPE_CHECKING, ClassVar

import numpy as np
from numpy.typing import NDArray

from .._moved import moved_attribute
from ..model.parameters import GearParameters
from ..model.revolution_mesh import (  # noqa: F401 - the mesh's names, re-exported beside its solver
    CoefficientFunction,
    PeriodClass,
    RevolutionMesh,
    coefficients_with_stiffness,
    paper_period_class,
    paper_revolution_mesh,
)
from ..model.system import GearSystem, Model, as_system, gear_system
from .period_maps import (
    DEFAULT_MESH_HARMONICS, ClassMaps, SolverSettings, check_settings, class_maps,
)
from . import period_maps
from .periodic import _UNIFORM, ParametricInstabilityError, is_stable
from .response import DofAccess

if TYPE_CHECKING:
    from .indicators import ConditionIndicators

__all__ = ["RevolutionSteadyState", "revolution_steady_state", "revolution_steady_states", "as_revolution_mesh"]

#: Names this module held until it was split (one concept a file), importable from here with a warning.
MOVED_OUT = {"PropagatorCache": "gearlib.solvers.period_maps", "ErrorSteadyState": "gearlib.solvers.error_response",
             "error_steady_state": "gearlib.solvers.error_response", "ERROR_OUTPUTS": "gearlib.solvers.error_response"}
__getattr__ = moved_attribute(__name__, MOVED_OUT)


# --- the result ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class RevolutionSteadyState(DofAccess):
    """Periodic steady state over one pinion revolution (the :class:`~gearlib.solvers.response.Response` protocol).

    Attributes
    ----------
    params : parameters it was computed from.
    mesh : the mesh it was computed for.
    t : uniform sample times over one revolution [0, T_rev), s (``samples_per_period`` per mesh period).
    state : reduced state at ``t``, shape (n_t, 11) (see :class:`gearlib.model.system.GearSystem`).
    acceleration : accelerations of the six DOFs at ``t``, shape (6, n_t); rad/s^2 for theta_p,
        theta_g, m/s^2 for y_p, y_g, x_p, x_g. At a sample on a jump, the value just after it.
    mesh_force : N at ``t``, N.
    friction_force : F_f at ``t``, N (on the pinion, along x).
    shaft_harmonics : complex Fourier coefficients c_m of the accelerations at shaft orders
        m = 1..n_orders, shape (6, n_orders); a(t) = a0 + sum 2 Re(c_m exp(i m 2 pi t / T_rev)).
        Order k z_p is the k-th mesh harmonic.
    peak : max |a| over the revolution per DOF (with the one-sided limits at the jumps), shape (6,).
    mean_mesh_force : time average of N over the revolution, N.
    floquet_multipliers : eigenvalues of the revolution's monodromy matrix, by decreasing modulus.
    samples_per_period : uniform samples per mesh period.

    Periods in :meth:`steady_series` are mesh periods counted from the revolution's start (as for the
    other responses); :meth:`revolution_series` counts revolutions.
    """

    params: GearParameters
    mesh: RevolutionMesh
    t: NDArray[np.float64]
    state: NDArray[np.float64]
    acceleration: NDArray[np.float64]
    mesh_force: NDArray[np.float64]
    friction_force: NDArray[np.float64]
    shaft_harmonics: NDArray[np.complex128]
    peak: NDArray[np.float64]
    mean_mesh_force: float
    floquet_multipliers: NDArray[np.complex128]
    samples_per_period: int

    #: The harmonics are exact Fourier coefficients, not FFT bins (see :class:`gearlib.solvers.response.Response`).
    exact: ClassVar[bool] = True

    @property
    def spectral_radius(self) -> float:
        """Largest Floquet multiplier modulus of the revolution (< 1 for a stable steady state)."""
        return float(np.abs(self.floquet_multipliers[0]))

    @property
    def stable(self) -> bool:
        """Whether the steady state attracts every transient (:func:`gearlib.solvers.periodic.is_stable`)."""
        return bool(is_stable(self.spectral_radius))

    @property
    def n_orders(self) -> int:
        """Number of shaft orders whose Fourier coefficients were integrated."""
        return self.shaft_harmonics.shape[1]

    @property
    def shaft_orders(self) -> NDArray[np.int_]:
        """The shaft orders 1..n_orders of :attr:`shaft_harmonics`."""
        return np.arange(1, self.n_orders + 1)

    @property
    def sample_interval(self) -> float:
        """Time between uniform samples, s."""
        return self.mesh.mesh_period / self.samples_per_period

    def shaft_order_amplitudes(self, dof: str) -> NDArray[np.float64]:
        """Single-sided amplitudes 2 |c_m| at shaft orders m = 1..n_orders of a DOF's acceleration."""
        return 2.0 * np.abs(self.shaft_harmonics[self.dof(dof)])

    def harmonic_amplitudes(self, dof: str, orders: int = 3, n_periods: int | None = None) -> NDArray[np.float64]:
        """Single-sided amplitudes at k GMF (shaft order k z_p), k = 1..orders, of a DOF's acceleration.

        ``n_periods`` is accepted for the :class:`~gearlib.solvers.response.Response` protocol and ignored.
        Raises ValueError if orders z_p exceeds :attr:`n_orders`.
        """
        z = self.params.z_p
        if not isinstance(orders, int) or orders < 1 or orders * z > self.n_orders:
            raise ValueError(f"orders={orders!r} is out of range: valid range is 1..{self.n_orders // z} "
                             f"(n_orders = {self.n_orders} shaft orders were integrated)")
        return self.shaft_order_amplitudes(dof)[z * np.arange(1, orders + 1) - 1]

    def spectrum_lines(self, dof: str, orders: int, n_periods: int | None = None) -> tuple[NDArray, NDArray]:
        """(frequency Hz, amplitude) of every shaft-order line up to ``orders`` x GMF (at most n_orders)."""
        f_shaft = self.time_base.pinion_shaft_hz
        m = self.shaft_orders[: min(orders * self.params.z_p, self.n_orders)]
        return m * f_shaft, self.shaft_order_amplitudes(dof)[m - 1]

    def peak_of(self, dof: str, n_periods: int | None = None) -> float:
        """max |a| of a DOF's acceleration over the revolution (with the one-sided limits at the jumps)."""
        return float(self.peak[self.dof(dof)])

    def steady_series(self, dof: str, n_periods: int = 1) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Times (s, from the revolution's start) and accelerations over the first ``n_periods`` mesh
        periods of the revolution (repeating it beyond z_p), closed by the next sample."""
        if not isinstance(n_periods, int) or n_periods < 1:
            raise ValueError(f"n_periods={n_periods!r} is invalid: must be an integer >= 1")
        return self._series(dof, n_periods * self.samples_per_period)

    def revolution_series(self, dof: str, n_revolutions: int = 1) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Times (s) and accelerations over ``n_revolutions`` whole revolutions, closed by the next sample."""
        if not isinstance(n_revolutions, int) or n_revolutions < 1:
            raise ValueError(f"n_revolutions={n_revolutions!r} is invalid: must be an integer >= 1")
        return self._series(dof, n_revolutions * self.t.size)

    def revolution_signal(self, dof: str) -> NDArray[np.float64]:
        """The acceleration sampled uniformly over exactly one revolution (no closing sample): the input
        of :func:`gearlib.solvers.indicators.condition_indicators`."""
        return self.acceleration[self.dof(dof)].copy()

    def indicators(self, dof: str, **kwargs: object) -> ConditionIndicators:
        """Condition indicators of a DOF's acceleration over the revolution
        (:func:`gearlib.solvers.indicators.condition_indicators`, keyword arguments passed on)."""
        from .indicators import condition_indicators

        return condition_indicators(self.revolution_signal(dof), self.params.z_p, **kwargs)  # type: ignore[arg-type]

    def _series(self, dof: str, n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        a = self.acceleration[self.dof(dof)]
        idx = np.arange(n + 1)
        return idx * self.sample_interval, a[idx % a.size]


# --- the solver ------------------------------------------------------------------------------------
def as_revolution_mesh(model: RevolutionMesh | Model) -> RevolutionMesh:
    """The mesh over a revolution of a model: a :class:`RevolutionMesh` as it is, a system or parameters
    as the paper's healthy mesh (:func:`paper_revolution_mesh`)."""
    if isinstance(model, RevolutionMesh):
        return model
    return paper_revolution_mesh(as_system(model).params)


def revolution_steady_state(
    model: RevolutionMesh | Model,
    *,
    panels_per_period: int = 16,
    gauss_points: int = 6,
    samples_per_period: int = 64,
    n_orders: int | None = None,
    check_stability: bool = True,
    cache: period_maps.PropagatorCache | None = None,
) -> RevolutionSteadyState:
    """The exact periodic steady state over one pinion revolution.

    Parameters
    ----------
    model : RevolutionMesh, GearSystem or GearParameters
        The coefficients period by period (:mod:`gearlib.model.revolution_mesh`); a system or
        parameters stand for the paper's healthy mesh (:func:`as_revolution_mesh`).
    panels_per_period : int
        Quadrature panels per mesh period: each smooth piece is cut into equal panels at most
        T / panels_per_period long. The state is carried across a panel in about gauss_points + 1
        hops (it stops at every Gauss node and uniform sample), each by one Magnus-4 step.
    gauss_points : int
        Gauss-Legendre nodes per panel (for the Fourier coefficients and the mean mesh force).
    samples_per_period : int
        Uniform samples per mesh period of the returned series (z_p times that per revolution).
    n_orders : int, optional
        Shaft orders 1..n_orders whose Fourier coefficients are integrated; default 10 z_p (ten mesh
        harmonics and everything between).
    check_stability : bool
        Raise :class:`~gearlib.solvers.periodic.ParametricInstabilityError` if a Floquet multiplier of the
        revolution has modulus >= 1.
    cache : PropagatorCache, optional
        Share the per-class propagators with other calls (sweeps).

    Raises
    ------
    ValueError
        ``k_fb = 0`` (no steady state), a bad setting, or a class's function returning bad coefficients.
    ParametricInstabilityError
        The periodic solution is unstable.

    Examples
    --------
    >>> from gearlib import GearParameters, cracked_mesh
    >>> mesh = cracked_mesh(GearParameters(), 1e-3).mesh
    >>> rev = revolution_steady_state(mesh)
    >>> round(rev.indicators("y_p").sideband_index, 1)
    1.1
    """
    mesh = as_revolution_mesh(model)
    p = mesh.params
    s = SolverSettings(panels_per_period, gauss_points, samples_per_period,
                  DEFAULT_MESH_HARMONICS * p.z_p if n_orders is None else n_orders)
    check_settings(p, s)
    s = SolverSettings(*(int(getattr(s, f.name)) for f in fields(SolverSettings)))
    sys_ = gear_system(p)
    cache = period_maps.PropagatorCache() if cache is None else cache
    used = sorted(set(mesh.period_class))
    maps = {k: cache.get((p, s, mesh.classes[k]), lambda k=k: class_maps(sys_, mesh.classes[k], s)) for k in used}

    n = sys_.forcing(reduced=True).size
    monodromy = np.eye(n + 1)
    for k, count in mesh.runs():
        monodromy = np.linalg.matrix_power(maps[k].monodromy, count) @ monodromy
    Phi, c = monodromy[:n, :n], monodromy[:n, n]
    multipliers = np.linalg.eigvals(Phi)
    multipliers = multipliers[np.argsort(-np.abs(multipliers))]
    if check_stability and not is_stable(np.abs(multipliers[0])):
        raise ParametricInstabilityError(
            f"parametric instability: largest Floquet multiplier of the revolution |lambda| = "
            f"{abs(multipliers[0]):.6f} >= 1; no stable periodic response for this mesh"
        )
    w = np.empty((p.z_p + 1, n + 1))
    w[0] = np.append(np.linalg.solve(np.eye(n) - Phi, c), 1.0)
    for j, k in enumerate(mesh.period_class):
        w[j + 1] = maps[k].monodromy @ w[j]
    if not np.all(np.isfinite(w)):
        raise RuntimeError("revolution solver produced non-finite states; check the mesh coefficients")
    return _assemble(sys_, mesh, s, maps, w[:-1], multipliers)


def _assemble(sys_: GearSystem, mesh: RevolutionMesh, s: SolverSettings, maps: Mapping[int, ClassMaps],
              w: NDArray[np.float64], multipliers: NDArray[np.complex128]) -> RevolutionSteadyState:
    """Outputs of every period from its initial state ``w[j]`` by its class's maps."""
    p = sys_.params
    z, spp = p.z_p, s.samples_per_period
    T = sys_.mesh_period
    ids = np.asarray(mesh.period_class)
    acc_u = np.empty((z, spp, 6))
    state_u = np.empty((z, spp, w.shape[1] - 1))
    force_u = np.empty((z, spp))
    fric_u = np.empty((z, spp))
    peak = np.zeros(6)
    harmonics = np.zeros((s.n_orders, 6), dtype=complex)
    mean_force = 0.0
    m = np.arange(1, s.n_orders + 1)
    for k, cm in maps.items():
        J = np.flatnonzero(ids == k)
        W = w[J]  # (P, n+1)
        uni = cm.uniform
        acc = np.einsum("pdm,jm->jpd", cm.acceleration, W)
        acc_u[J] = acc[:, uni]
        state_u[J] = np.einsum("pim,jm->jpi", cm.state, W)
        f = W @ cm.mesh_force.T  # (P, n_pts)
        force_u[J] = f[:, uni]
        fric_u[J] = f[:, uni] * cm.mu[uni][None, :]
        peak = np.maximum(peak, np.abs(acc[:, cm.edges | (cm.kinds == _UNIFORM)]).max(axis=(0, 1)))
        per_period = (cm.fourier.reshape(-1, W.shape[1]) @ W.T).reshape(s.n_orders, 6, J.size)
        harmonics += np.einsum("mdj,mj->md", per_period, np.exp(-2j * math.pi * np.outer(m, J) / z))
        mean_force += float(np.sum(W @ cm.mean_force))
    T_rev = z * T
    return RevolutionSteadyState(
        params=p,
        mesh=mesh,
        t=np.arange(z * spp) * (T / spp),
        state=state_u.reshape(z * spp, -1),
        acceleration=acc_u.reshape(z * spp, 6).T.copy(),
        mesh_force=force_u.ravel(),
        friction_force=fric_u.ravel(),
        shaft_harmonics=(harmonics / T_rev).T.copy(),
        peak=peak,
        mean_mesh_force=mean_force / T_rev,
        floquet_multipliers=multipliers,
        samples_per_period=spp,
    )


def revolution_steady_states(meshes: Iterable[RevolutionMesh], **settings: object) -> tuple[RevolutionSteadyState, ...]:
    """:func:`revolution_steady_state` of each mesh, sharing one :class:`~gearlib.solvers.period_maps.PropagatorCache`: classes that
    several meshes hold (the same :class:`PeriodClass` object) are computed once."""
    cache = settings.pop("cache", None)
    cache = period_maps.PropagatorCache() if cache is None else cache
    return tuple(revolution_steady_state(m, cache=cache, **settings) for m in meshes)  # type: ignore[arg-type]
