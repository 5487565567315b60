"""The numeric model: the SymPy derivation turned into fast NumPy functions for one parameter set.

:func:`gear_system` builds a :class:`GearSystem` once per parameter set (cached): the geometry, the
mesh segments of one period and, on each segment, the state matrix in the form

    A(t) = A_start + (t - t_start) A_rate,

which is exact because the only coefficients that vary inside a segment, the friction torque arms,
are affine in time (the contact point moves at a constant speed). Every solver works from this.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from functools import cached_property, lru_cache, partial
from typing import Any, Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .friction import friction_factors, gear_torque_sign
from .geometry import Geometry, TimeBase, gear_geometry
from .mesh import (
    MeshSegment,
    mean_mesh_stiffness,
    mesh_damping_coefficient,
    mesh_segments,
    mesh_stiffness,
    period_average,
    static_mesh_load,
)
from .parameters import GearParameters, takes_model

__all__ = [
    "GearSystem", "SegmentMatrices", "MeshCoefficients", "gear_system", "bearing_damping", "model_constants",
    "parameter_values", "friction_power", "mean_friction_power", "as_system", "as_parameters", "Model",
]


@takes_model
def bearing_damping(p: GearParameters) -> dict[str, float]:
    """Bearing damping c = 2 zeta_bearing sqrt(k_b m) per wheel and direction, N s/m."""
    z = p.zeta_bearing
    return {
        "c_xp": 2 * z * math.sqrt(p.k_bx * p.m_p),
        "c_yp": 2 * z * math.sqrt(p.k_by * p.m_p),
        "c_xg": 2 * z * math.sqrt(p.k_bx * p.m_g),
        "c_yg": 2 * z * math.sqrt(p.k_by * p.m_g),
    }


@takes_model
def model_constants(p: GearParameters) -> dict[str, float]:
    """Value of every constant symbol of the derivation, by the symbol's name (SI units).

    The lambdified functions take these in the order of :attr:`SymbolicModel.parameters`; the order
    is read from the symbols (:func:`parameter_values`), so it cannot drift from the derivation.
    """
    g = gear_geometry(p)
    return {
        "I_p": g.I_p, "I_g": g.I_g, "m_p": p.m_p, "m_g": p.m_g, "r_bp": g.r_bp, "r_bg": g.r_bg,
        "k_xp": p.k_bx, "k_yp": p.k_by, "k_xg": p.k_bx, "k_yg": p.k_by,
        **bearing_damping(p),
        "T_p0": p.T_p, "T_g": p.T_g, "k_fb": p.k_fb, "omega_p": g.omega_p, "sigma": gear_torque_sign(p),
        "chi": 1.0 if p.friction_direction == "along-line" else 0.0,
    }


@takes_model
def parameter_values(p: GearParameters) -> tuple[float, ...]:
    """Numeric values of :attr:`SymbolicModel.parameters`, in the same order (from the symbols' names)."""
    constants = model_constants(p)
    return tuple(constants[name] for name in _numeric_functions().parameter_names)


@dataclass(frozen=True)
class MeshCoefficients:
    """The time-varying coefficients of the equations of motion, by name (scalars or arrays over t).

    The field names are the names of :attr:`SymbolicModel.coefficients`; :meth:`arguments` orders the
    values as the derivation does.

    Attributes
    ----------
    K_m : mesh stiffness, N/m.
    C_m : mesh damping, N s/m.
    mu : friction force per unit mesh force, F_f / N.
    a_p, a_g : friction torque arms per unit mesh force, T_fp / N and T_fg / N, m.
    """

    K_m: Any
    C_m: Any
    mu: Any
    a_p: Any
    a_g: Any

    def arguments(self) -> tuple[Any, ...]:
        """The values in the order of :attr:`SymbolicModel.coefficients`."""
        return tuple(getattr(self, name) for name in _numeric_functions().coefficient_names)

    def scalars(self) -> MeshCoefficients:
        """The same coefficients as Python floats (for a single instant: scalars or one-element arrays)."""
        return MeshCoefficients(*(float(np.asarray(getattr(self, f.name)).item()) for f in fields(self)))


#: No mesh and no friction: the argument for numeric functions that do not depend on the coefficients.
_NO_COEFFICIENTS = MeshCoefficients(0.0, 0.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class _NumericFunctions:
    parameter_names: tuple[str, ...]
    coefficient_names: tuple[str, ...]
    n_reduced_positions: int
    n_positions: int
    A_reduced: Callable[..., NDArray[np.float64]]
    b_reduced: Callable[..., NDArray[np.float64]]
    A_full: Callable[..., NDArray[np.float64]]
    b_full: Callable[..., NDArray[np.float64]]
    mesh_row_reduced: Callable[..., NDArray[np.float64]]
    mesh_row_full: Callable[..., NDArray[np.float64]]
    excitation_reduced: Callable[..., NDArray[np.float64]]
    mass_matrix: Callable[..., NDArray[np.float64]]
    friction_power_factor: Callable[..., NDArray[np.float64]]


@lru_cache(maxsize=1)
def _numeric_functions() -> _NumericFunctions:
    # The derivation's numeric form, generated once and loaded from source (gearlib.model.codegen): no
    # SymPy at run time unless the derivation changed since the shipped module was generated.
    from .codegen import TARGETS, numeric_model

    derived = numeric_model()
    return _NumericFunctions(
        parameter_names=tuple(derived.PARAMETER_NAMES),
        coefficient_names=tuple(derived.COEFFICIENT_NAMES),
        n_reduced_positions=int(derived.N_REDUCED_POSITIONS),
        n_positions=int(derived.N_POSITIONS),
        **{name: getattr(derived, name) for name in TARGETS},
    )


@dataclass(frozen=True)
class SegmentMatrices:
    """State matrices on one mesh segment: A(t) = A_start + (t - t_start) A_rate, b constant.

    ``t`` is the time within the mesh period, s. ``mesh_row`` gives the mesh force N = mesh_row . z
    (constant on a segment: K_m and C_m are). ``mu`` is F_f / N.
    """

    segment: MeshSegment
    A_start: NDArray[np.float64]
    A_rate: NDArray[np.float64]
    b: NDArray[np.float64]
    mesh_row: NDArray[np.float64]
    mu: float

    def A(self, t_local: float) -> NDArray[np.float64]:
        return self.A_start + (t_local - self.segment.t_start) * self.A_rate


@dataclass(frozen=True)
class GearSystem:
    """Numeric model of one parameter set. Build it with :func:`gear_system`.

    Attributes
    ----------
    params : the parameters.
    geometry : derived geometry.
    segments_reduced, segments_full : per-segment state matrices for the reduced (11) and the full
        (12) state, each built on first use (the modal analysis needs neither). Reduced state z = (s, y_p, y_g, x_p, x_g, dphi_p, dphi_g, dy_p, dy_g, dx_p, dx_g),
        full state z = (phi_p, phi_g, y_p, y_g, x_p, x_g, and their rates); phi = theta - omega t.
    """

    params: GearParameters
    geometry: Geometry

    # segments_reduced and segments_full are set below the module's _segment_matrices: cached
    # properties that are that function itself (a partial), so no wrapper sits between the solver
    # that asks and the matrices it gets.

    @property
    def mesh_period(self) -> float:
        return self.geometry.mesh_period

    @property
    def time_base(self) -> TimeBase:
        """Mesh period, GMF and shaft frequencies of this model."""
        return self.geometry.time_base

    def state_scale(self, reduced: bool = True) -> NDArray[np.float64]:
        """Typical size of each state component (for tolerances and for balancing matrices).

        Positions: the static mesh deflection L = (T_g / r_bg) / (eps k_pair), angles L / r_b; rates:
        those times the angular frequency sqrt(eps k_pair / m_e) of the torsional mesh mode.
        """
        p, g = self.params, self.geometry
        k_mean = mean_mesh_stiffness(p)
        L = static_mesh_load(p) / k_mean
        W = math.sqrt(k_mean / g.equivalent_mass)
        angles = [L] if reduced else [L / g.r_bp, L / g.r_bg]
        return np.array(angles + [L] * 4 + [L * W / g.r_bp, L * W / g.r_bg] + [L * W] * 4)

    def coefficients(self, t: ArrayLike) -> MeshCoefficients:
        """Time-varying coefficients at time ``t`` (s)."""
        k = mesh_stiffness(t, self.params).astype(float)
        ff = friction_factors(t, self.params)
        return MeshCoefficients(K_m=k, C_m=mesh_damping_coefficient(k, self.params), mu=ff.mu, a_p=ff.arm_p,
                                a_g=ff.arm_g)

    def mean_coefficients(self) -> MeshCoefficients:
        """Coefficients of the linear mean system: K_m = eps k_pair, matching C_m, no friction."""
        k = mean_mesh_stiffness(self.params)
        return MeshCoefficients(K_m=k, C_m=float(mesh_damping_coefficient(k, self.params)), mu=0.0, a_p=0.0, a_g=0.0)

    def n_positions(self, reduced: bool = True) -> int:
        """Number of position coordinates of the state (the rest are velocities): 5 reduced, 6 full."""
        fns = _numeric_functions()
        return fns.n_reduced_positions if reduced else fns.n_positions

    @cached_property
    def _constants(self) -> tuple[float, ...]:
        # Looked up by name once per system, not at every evaluation (time integration's hot path).
        return parameter_values(self.params)

    def _evaluate(self, fn: Callable[..., NDArray[np.float64]], coefficients: MeshCoefficients) -> NDArray[np.float64]:
        return np.asarray(fn(*self._constants, *coefficients.arguments()), dtype=float)

    def state_matrix(self, coefficients: MeshCoefficients, reduced: bool = True) -> NDArray[np.float64]:
        """The state matrix A of z' = A z + b for scalar mesh coefficients (one instant), from the
        derivation's generated numeric form; ``reduced`` in the reduced positions (the angle deviation)."""
        fns = _numeric_functions()
        return self._evaluate(fns.A_reduced if reduced else fns.A_full, coefficients)

    def state_matrices(self, coefficients: MeshCoefficients, reduced: bool = True) -> NDArray[np.float64]:
        """State matrices at many instants, shape (n, n_states, n_states).

        The fields of ``coefficients`` are broadcast to one shape and flattened to n points. The
        derivation's lambdified A is run once on the arrays, its matrix assembled as a stack
        (``_batched_function``); if that does not reproduce a pointwise :meth:`GearSystem.state_matrix` call
        at the first point, A is evaluated point by point instead.
        """
        fns = _numeric_functions()
        return self._evaluate_many(fns.A_reduced if reduced else fns.A_full, coefficients)

    def mesh_force_rows(self, coefficients: MeshCoefficients, reduced: bool = True) -> NDArray[np.float64]:
        """Mesh-force rows (N = row . z) at many instants, shape (n, n_states); see :meth:`state_matrices`."""
        fns = _numeric_functions()
        rows = self._evaluate_many(fns.mesh_row_reduced if reduced else fns.mesh_row_full, coefficients)
        return rows.reshape(rows.shape[0], -1)

    def _evaluate_many(self, fn: Callable[..., NDArray[np.float64]],
                       coefficients: MeshCoefficients) -> NDArray[np.float64]:
        values = (np.asarray(a, dtype=float) for a in coefficients.arguments())
        args = [a.ravel() for a in np.broadcast_arrays(*values)]
        constants = self._constants
        batched = None if fn in _BATCH_FAILED else _batched_function(fn)
        if batched is not None and args[0].size > 1:
            try:
                out = batched(*constants, *args)
            except (TypeError, ValueError):
                out = None
            first = np.asarray(fn(*constants, *(float(a[0]) for a in args)), dtype=float)
            same_shape = out is not None and out.shape == (args[0].size, *first.shape)
            if same_shape and np.allclose(out[0], first, rtol=1e-13, atol=0.0):
                return out
            _BATCH_FAILED.add(fn)
        return np.array([fn(*constants, *point) for point in zip(*(a.tolist() for a in args))], dtype=float)

    def forcing(self, reduced: bool = True) -> NDArray[np.float64]:
        fns = _numeric_functions()
        return self._evaluate(fns.b_reduced if reduced else fns.b_full, _NO_COEFFICIENTS).ravel()

    def mesh_force_row(self, coefficients: MeshCoefficients, reduced: bool = True) -> NDArray[np.float64]:
        fns = _numeric_functions()
        return self._evaluate(fns.mesh_row_reduced if reduced else fns.mesh_row_full, coefficients).ravel()

    def friction_load_vectors(self) -> dict[str, NDArray[np.float64]]:
        """The loads of friction in the reduced first-order form, per newton of mesh force and per unit
        of each friction factor: ``{"mu": ..., "a_p": ..., "a_g": ...}``.

        The friction terms of the derived equations are (mu, a_p, a_g) times N, so A with a factor set to
        1 minus A without friction is the load vector times the mesh-force row; the vector is read off
        from that difference (nothing typed in twice).
        """
        base = self.mean_coefficients()
        A0 = self.state_matrix(base)
        row = self.mesh_force_row(base)
        v = row / float(row @ row)  # any state with row . v = 1
        out = {}
        for name in ("mu", "a_p", "a_g"):
            unit = MeshCoefficients(**{**{f.name: getattr(base, f.name) for f in fields(MeshCoefficients)}, name: 1.0})
            out[name] = (self.state_matrix(unit) - A0) @ v
        return out

    def mesh_excitation(self) -> NDArray[np.float64]:
        """Input vector of a unit mesh force in the reduced first-order form, per N."""
        return self._evaluate(_numeric_functions().excitation_reduced, _NO_COEFFICIENTS).ravel()

    def mass_matrix(self) -> NDArray[np.float64]:
        """Mass matrix M of M q'' + C q' + K q = f (kg, kg m^2), in :data:`~gearlib.model.equations.DOF_NAMES` order."""
        return self._evaluate(_numeric_functions().mass_matrix, _NO_COEFFICIENTS)

    def segment_at(self, t: float, reduced: bool = True) -> tuple[SegmentMatrices, float]:
        """Segment matrices and time within the mesh period for an absolute time ``t`` (s).

        Use a time strictly inside a segment (e.g. an interval's midpoint) to pick the segment.
        """
        T = self.mesh_period
        local = t - math.floor(t / T) * T
        segs = self.segments_reduced if reduced else self.segments_full
        for s in segs:
            if local < s.segment.t_end:
                return s, local
        return segs[-1], local


#: Lambdified functions whose batched evaluation did not reproduce the pointwise one (never batched again).
_BATCH_FAILED: set[Callable[..., Any]] = set()


def _stacked_array(rows: Any, *args: Any, **kwargs: Any) -> NDArray[np.float64]:
    """``array`` for a lambdified matrix whose entries are scalars or arrays of one shape (n,): the
    entries broadcast into a stack of shape (n, n_rows, n_cols)."""
    n = next((np.shape(e)[0] for row in rows for e in row if np.ndim(e)), 1)
    out = np.empty((n, len(rows), len(rows[0])))
    for i, row in enumerate(rows):
        for j, e in enumerate(row):
            out[:, i, j] = e
    return out


@lru_cache(maxsize=None)
def _batched_function(fn: Callable[..., Any]) -> Callable[..., NDArray[np.float64]] | None:
    """The lambdified function's own code with ``array`` building a stack of matrices, so that it
    evaluates many points in one call (the derivation's code unchanged; None if that does not apply).

    :meth:`GearSystem._evaluate_many` checks the first point against a pointwise call and falls back
    to the pointwise loop if they differ.
    """
    import types

    code = getattr(fn, "__code__", None)
    if code is None or "array" not in code.co_names:
        return None
    namespace = dict(fn.__globals__)
    namespace["array"] = _stacked_array
    return types.FunctionType(fn.__code__, namespace, fn.__name__, fn.__defaults__, fn.__closure__)


def _segment_matrices(sys_: GearSystem, reduced: bool) -> tuple[SegmentMatrices, ...]:
    # The coefficients are affine in t inside a segment; sampling two interior points recovers A(t)
    # exactly and avoids evaluating at the switching instants themselves (one-sided limits). All
    # segments' points go through one batched evaluation of the derivation's matrices.
    segments = mesh_segments(sys_.params)
    t = np.array([[s.t_start + (s.t_end - s.t_start) / 3.0, s.t_start + 2.0 * (s.t_end - s.t_start) / 3.0]
                  for s in segments])
    coefficients = sys_.coefficients(t.ravel())
    A = sys_.state_matrices(coefficients, reduced)
    rows = sys_.mesh_force_rows(coefficients, reduced)
    b = sys_.forcing(reduced)
    mu = np.asarray(coefficients.mu, dtype=float)
    out = []
    for i, seg in enumerate(segments):
        (t1, t2), A1, A2 = t[i], A[2 * i], A[2 * i + 1]
        rate = (A2 - A1) / (t2 - t1)
        out.append(SegmentMatrices(segment=seg, A_start=A1 - (t1 - seg.t_start) * rate, A_rate=rate, b=b,
                                   mesh_row=rows[2 * i], mu=float(mu[2 * i])))
    return tuple(out)


def _segments_property(reduced: bool, doc: str) -> cached_property[tuple[SegmentMatrices, ...]]:
    prop: cached_property[tuple[SegmentMatrices, ...]] = cached_property(partial(_segment_matrices, reduced=reduced))
    prop.__doc__ = doc
    return prop


GearSystem.segments_reduced = _segments_property(True, "Segment matrices of the reduced 11-state (the periodic solver's).")
GearSystem.segments_reduced.__set_name__(GearSystem, "segments_reduced")
GearSystem.segments_full = _segments_property(False, "Segment matrices of the full 12-state (only time integration "
                                                     "needs them).")
GearSystem.segments_full.__set_name__(GearSystem, "segments_full")


@takes_model
@lru_cache(maxsize=64)
def gear_system(p: GearParameters) -> GearSystem:
    """Build (once per parameter set) the numeric model used by every solver.

    Examples
    --------
    >>> from gearlib import GearParameters, gear_system
    >>> model = gear_system(GearParameters())
    >>> model.time_base.gmf_hz, round(model.mesh_period * 1e3, 4)
    (1435.5, 0.6966)
    """
    return GearSystem(p, gear_geometry(p))


#: What every solver and study takes as its model: the built system, or its parameters (built on the way).
Model = GearSystem | GearParameters


def as_system(model: Model) -> GearSystem:
    """The built :class:`GearSystem` of a model given as a system or as parameters.

    The one place where a solver's first argument is read: a :class:`GearSystem` is used as it is,
    :class:`GearParameters` are built once (cached) by :func:`gear_system`. Anything else is a
    ``TypeError`` that names what is accepted.
    """
    if isinstance(model, GearSystem):
        return model
    if isinstance(model, GearParameters):
        return gear_system(model)
    raise TypeError(f"model must be a GearSystem (gearlib.gear_system(p)) or GearParameters, not "
                    f"{type(model).__name__}")


def as_parameters(model: Model) -> GearParameters:
    """The parameters of a model given as a system or as parameters (see :func:`as_system`)."""
    return model if isinstance(model, GearParameters) else as_system(model).params


@takes_model
def friction_power(t: ArrayLike, mesh_force: ArrayLike, p: GearParameters) -> NDArray[np.float64]:
    """Power of the friction loads on the nominal rotation, W (<= 0 for the dissipative sign).

    Computed from the equations of motion as derived (:attr:`SymbolicModel.friction_power_factor`:
    the friction terms times the nominal rates), with the friction factors at ``t`` (s) and the mesh
    force ``mesh_force`` (N), so it tests the signs the model actually uses. The first call runs the
    SymPy derivation (about a second).
    """
    ff = friction_factors(t, p)
    n = np.asarray(mesh_force, dtype=float)
    zero = np.zeros_like(ff.arm_p)
    coefficients = MeshCoefficients(K_m=zero, C_m=zero, mu=ff.mu, a_p=ff.arm_p, a_g=ff.arm_g)
    factor = gear_system(p)._evaluate(_numeric_functions().friction_power_factor, coefficients)
    return np.broadcast_to(factor, np.broadcast(ff.arm_p, n).shape) * n


@takes_model
def mean_friction_power(p: GearParameters, mesh_force: float | None = None) -> float:
    """Time average of :func:`friction_power` over a mesh period at a constant mesh force, W.

    Exact: on each mesh segment the friction factors, hence the power, are affine in time, so two
    Gauss-Legendre points per segment integrate it without error (a sampled mean is off by the jumps at
    the switching instants). ``mesh_force`` defaults to the static load T_g / r_bg, N.
    """
    n = static_mesh_load(p) if mesh_force is None else float(mesh_force)
    return period_average(lambda t: friction_power(t, n, p), p, gauss_points=2)
