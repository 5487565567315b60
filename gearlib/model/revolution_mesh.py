"""The mesh over one pinion revolution, for a mesh that differs from period to period.

A damaged pinion tooth (a crack, a spall) changes the mesh coefficients only while that tooth is in
contact, so the model is periodic with the pinion revolution T_rev = z_p T, not with the mesh period
T. :mod:`gearlib.solvers.revolution` solves it; this module says what it solves.

The mesh over one revolution (:class:`RevolutionMesh`)
------------------------------------------------------
The revolution is cut into its z_p mesh periods; period j covers [j T, (j + 1) T). Each period
belongs to a *class* (:class:`PeriodClass`); periods of one class have identical coefficients as
functions of the local time tau = t - j T in [0, T). A class is

* a vectorised function ``coefficients(tau) -> MeshCoefficients`` (K_m, C_m, mu, a_p, a_g as arrays
  of tau's shape, or scalars, which are broadcast), and
* its ``breakpoints``: the local times in (0, T) where a coefficient may jump (a pair enters or
  leaves, the friction sign flips at the pitch point, a crack's stiffness loss starts or ends). The
  period's start tau = 0 is always a breakpoint and is not listed.

Between breakpoints the coefficients must be smooth (not necessarily affine): the propagators are of
fourth order in the hop length for smooth coefficients, exact for constant ones. The function is only
ever called at local times strictly inside a smooth piece (at least 1e-10 T from its ends; the
one-sided limits at a jump are taken there), in no particular order, and must be deterministic: its
results are cached per class (see *Sweeps* in :mod:`gearlib.solvers.revolution`). :func:`paper_revolution_mesh` builds the paper's
healthy mesh (one class, from :meth:`GearSystem.coefficients` and :func:`gearlib.model.mesh.mesh_segments`);
:func:`paper_period_class` is its one class and :func:`coefficients_with_stiffness` gives the
paper's damping and friction for any stiffness, which is what a damaged class usually needs::

    from gearlib import (PeriodClass, RevolutionMesh, gear_system,
                         coefficients_with_stiffness, paper_period_class,
                         revolution_steady_state)
    healthy = paper_period_class(p)
    T = gear_system(p).time_base.mesh_period

    def weak(tau):  # 20 % less stiffness in the first 40 % of the period
        k = healthy.coefficients(tau).K_m * np.where(tau < 0.4 * T, 0.8, 1.0)
        return coefficients_with_stiffness(p, tau, k)

    edges = healthy.breakpoints + (0.4 * T,)
    weak_class = PeriodClass(weak, edges, name="weak")
    kinds = (1, 1) + (0,) * (p.z_p - 2)
    mesh = RevolutionMesh(p, period_class=kinds,
                          classes=(healthy, weak_class))
    ss = revolution_steady_state(mesh)
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, fields
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .friction import friction_factors
from .mesh import mesh_damping_coefficient, mesh_segments
from .geometry import TimeBase
from .parameters import GearParameters, takes_model
from .system import MeshCoefficients, gear_system

__all__ = [
    "CoefficientFunction", "PeriodClass", "RevolutionMesh", "paper_period_class", "paper_revolution_mesh",
    "coefficients_with_stiffness", "ONE_SIDED_OFFSET", "MIN_PIECE",
]

#: A class's coefficients as functions of the local time tau (s, array) within the mesh period.
CoefficientFunction = Callable[[NDArray[np.float64]], MeshCoefficients]

#: One-sided limits at a piece's ends are evaluated this far (in mesh periods) inside the piece.
ONE_SIDED_OFFSET = 1e-10
#: Shortest smooth piece allowed, in mesh periods (breakpoints closer than this are rounding).
MIN_PIECE = 1e-9


# --- the mesh over one revolution ---------------------------------------------------
@dataclass(frozen=True)
class PeriodClass:
    """The coefficients of one kind of mesh period, as functions of the local time in [0, T).

    Attributes
    ----------
    coefficients : ``f(tau) -> MeshCoefficients`` for a 1-D array of local times tau (s); each field
        an array of tau's shape or a scalar. Called only strictly inside the smooth pieces; must be
        deterministic (results are cached with the class).
    breakpoints : local times in (0, T), s, where a coefficient may jump (stored sorted, without
        duplicates); tau = 0 is always one and is not listed.
    name : a label (for reports; part of the class's identity).

    Two classes are equal (and share cached propagators) when they hold the same function object,
    the same breakpoints and the same name; build a class once and reuse the object.
    """

    coefficients: CoefficientFunction
    breakpoints: tuple[float, ...] = ()
    name: str = ""

    def __post_init__(self) -> None:
        if not callable(self.coefficients):
            raise ValueError(f"coefficients={self.coefficients!r} is invalid: must be a function of the local time")
        try:
            bp = np.asarray(self.breakpoints, dtype=float).ravel()
        except (TypeError, ValueError):
            raise ValueError(f"breakpoints={self.breakpoints!r} is invalid: must be a sequence of times in s") from None
        if not np.all(np.isfinite(bp)):
            raise ValueError(f"breakpoints={self.breakpoints!r} is invalid: must be finite times in s")
        object.__setattr__(self, "breakpoints", tuple(float(b) for b in np.unique(bp)))

    def evaluate(self, tau: NDArray[np.float64], index: int | None = None) -> MeshCoefficients:
        """The class's coefficients at ``tau``, each field a finite float array of tau's shape
        (a ValueError naming the class, ``classes[index]`` if given, for anything else)."""
        label = f"classes[{index}]" if index is not None else f"class {self.name or self.coefficients!r}"
        c = self.coefficients(tau)
        if not isinstance(c, MeshCoefficients):
            raise ValueError(f"{label}.coefficients returned {type(c).__name__}: it must return MeshCoefficients")
        out = {}
        for f in fields(MeshCoefficients):
            try:
                v = np.broadcast_to(np.asarray(getattr(c, f.name), dtype=float), tau.shape)
            except ValueError:
                raise ValueError(f"{label}.coefficients returned {f.name} of shape {np.shape(getattr(c, f.name))}: "
                                 f"it must broadcast to the times' shape {tau.shape}") from None
            if not np.all(np.isfinite(v)):
                raise ValueError(f"{label}.coefficients returned non-finite {f.name}")
            out[f.name] = v
        return MeshCoefficients(**out)

    def edges(self, mesh_period: float) -> NDArray[np.float64]:
        """The piece boundaries 0, breakpoints..., T (s)."""
        return np.concatenate(([0.0], self.breakpoints, [mesh_period]))


@dataclass(frozen=True)
class RevolutionMesh:
    """The mesh coefficients over one pinion revolution, period by period.

    Attributes
    ----------
    params : the parameters (masses, bearings, speed, loads; z_p periods per revolution). The mesh
        coefficients come from the classes, not from the parameters' mesh model.
    period_class : class index of each of the z_p mesh periods of the revolution (period j covers
        [j T, (j + 1) T) from the revolution's start).
    classes : the period classes; ``classes[period_class[j]]`` gives period j's coefficients.

    Raises ValueError if ``period_class`` does not have z_p entries, refers to a missing class, or a
    breakpoint lies outside (0, T).
    """

    params: GearParameters
    period_class: tuple[int, ...]
    classes: tuple[PeriodClass, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "classes", tuple(self.classes))
        ids = tuple(int(i) for i in self.period_class)
        if any(int(i) != i for i in self.period_class):
            raise ValueError("period_class must hold integer class indices")
        object.__setattr__(self, "period_class", ids)
        z = self.params.z_p
        if len(ids) != z:
            raise ValueError(f"period_class has {len(ids)} entries: it must have one per mesh period, z_p = {z}")
        if not self.classes or not all(isinstance(c, PeriodClass) for c in self.classes):
            raise ValueError("classes must be a non-empty sequence of PeriodClass")
        if any(not 0 <= i < len(self.classes) for i in ids):
            raise ValueError(f"period_class refers to a missing class: valid indices are 0..{len(self.classes) - 1}")
        T = self.mesh_period
        for k, c in enumerate(self.classes):
            if c.breakpoints and not (c.breakpoints[0] > 0.0 and c.breakpoints[-1] < T):
                raise ValueError(f"classes[{k}].breakpoints={c.breakpoints!r} are out of range: valid range is "
                                 f"(0, T) with T = {T:.6g} s, the mesh period")
            if np.min(np.diff(c.edges(T))) < MIN_PIECE * T:
                raise ValueError(f"classes[{k}].breakpoints={c.breakpoints!r} are too close: pieces must be at least "
                                 f"{MIN_PIECE:g} T long (merge breakpoints that differ by rounding)")

    @property
    def time_base(self) -> TimeBase:
        """Mesh period, GMF and shaft frequencies."""
        return gear_system(self.params).time_base

    @property
    def mesh_period(self) -> float:
        """T, s."""
        return self.time_base.mesh_period

    @property
    def revolution_period(self) -> float:
        """T_rev = z_p T, s (one pinion revolution)."""
        return self.params.z_p * self.mesh_period

    def runs(self) -> tuple[tuple[int, int], ...]:
        """(class index, number of consecutive periods) of the revolution, in order."""
        out: list[tuple[int, int]] = []
        for c in self.period_class:
            if out and out[-1][0] == c:
                out[-1] = (c, out[-1][1] + 1)
            else:
                out.append((c, 1))
        return tuple(out)

    def coefficients(self, t: ArrayLike) -> MeshCoefficients:
        """Coefficients at absolute times ``t`` (s; the revolution repeats), arrays of t's shape.

        Right-continuous at the breakpoints only up to rounding of t; use interior times there.
        """
        t = np.asarray(t, dtype=float)
        flat = t.ravel()
        T = self.mesh_period
        n = np.floor(flat / T)
        local = flat - n * T
        period = np.mod(n.astype(np.int64), self.params.z_p)
        ids = np.asarray(self.period_class)[period]
        out = {f.name: np.empty(flat.shape) for f in fields(MeshCoefficients)}
        for k in np.unique(ids):
            sel = ids == k
            values = self.classes[k].evaluate(local[sel], k)
            for name in out:
                out[name][sel] = getattr(values, name)
        return MeshCoefficients(**{name: v.reshape(t.shape) for name, v in out.items()})

    def switching_times(self, t_end: float, t_start: float = 0.0) -> NDArray[np.float64]:
        """All period starts and breakpoints in (t_start, t_end), s, with both ends (for time integration)."""
        T = self.mesh_period
        k0, k1 = math.floor(t_start / T), math.ceil(t_end / T)
        grid = []
        for k in range(k0, k1 + 1):
            c = self.classes[self.period_class[k % self.params.z_p]]
            grid.extend(k * T + np.concatenate(([0.0], c.breakpoints)))
        g = np.asarray(grid)
        return np.concatenate(([t_start], np.sort(g[(g > t_start) & (g < t_end)]), [t_end]))

    def with_class(self, index: int, period_class: PeriodClass) -> RevolutionMesh:
        """The same mesh with ``classes[index]`` replaced (e.g. a deeper crack in a sweep)."""
        classes = list(self.classes)
        classes[index] = period_class
        return RevolutionMesh(self.params, self.period_class, tuple(classes))


@takes_model
def coefficients_with_stiffness(p: GearParameters, tau: ArrayLike, k_mesh: ArrayLike) -> MeshCoefficients:
    """The paper's coefficients with a given mesh stiffness: C_m from K_m, friction of the paper's model.

    ``tau`` are local times in the mesh period (s) and ``k_mesh`` the mesh stiffness there (N/m);
    C_m = :func:`gearlib.model.mesh.mesh_damping_coefficient` (K_m) and the friction factors are those of
    :func:`gearlib.model.friction.friction_factors` at tau (equal load sharing, nominal sliding velocity).
    """
    tau = np.asarray(tau, dtype=float)
    k = np.broadcast_to(np.asarray(k_mesh, dtype=float), tau.shape)
    ff = friction_factors(tau, p)
    return MeshCoefficients(K_m=k, C_m=mesh_damping_coefficient(k, p), mu=ff.mu, a_p=ff.arm_p, a_g=ff.arm_g)


@takes_model
@lru_cache(maxsize=64)
def paper_period_class(p: GearParameters) -> PeriodClass:
    """The paper's (healthy) mesh period as a class: :meth:`GearSystem.coefficients`, broken at
    :func:`gearlib.model.mesh.mesh_segments` (cached: one object per parameter set, so sweeps share it)."""
    _require_nominal_sliding(p)
    segments = mesh_segments(p)
    return PeriodClass(gear_system(p).coefficients, tuple(s.t_start for s in segments[1:]), name="healthy")


@takes_model
def paper_revolution_mesh(p: GearParameters) -> RevolutionMesh:
    """The paper's mesh as a revolution: every period of the one class :func:`paper_period_class`."""
    return RevolutionMesh(p, (0,) * p.z_p, (paper_period_class(p),))


def _require_nominal_sliding(p: GearParameters) -> None:
    if p.sliding_velocity_source != "nominal":
        raise ValueError(f"sliding_velocity_source={p.sliding_velocity_source!r}: the friction then depends on the "
                         "state and the model is nonlinear; the revolution solver needs 'nominal' (use "
                         "gearlib.solvers.simulation.simulate)")
