"""A cracked pinion tooth: the mesh over one pinion revolution, its steady state and condition indicators.

The paper's question -- does friction help or hinder the diagnosis of a gear defect? -- needs a mesh
stiffness that responds to a defect. Here each tooth pair's stiffness comes from the tooth geometry
by the potential-energy method (:mod:`gearlib.model.tooth_stiffness`), and one pinion tooth carries a root
crack that lowers its bending and shear stiffness. The mesh then repeats once per pinion revolution
(z_p mesh periods), and :mod:`gearlib.solvers.revolution` gives its exact periodic steady state.

Model choices (each stated in the book's chapter "A cracked tooth")
-------------------------------------------------------------------
* **Which periods the crack touches.** The cracked tooth is pinion tooth 0, entering contact at A at
  t = 0 (as in :func:`gearlib.model.tooth_stiffness.pe_mesh_stiffness`). In mesh period 0 it is pair 0 (it
  entered last) for the whole period; in period 1 it is pair 1 until it leaves at B, after
  (eps - 1) T. All other periods are healthy: three period classes, of which only two change with
  the crack.
* **Load sharing in proportion to stiffness.** Two pairs in contact act as parallel springs of one
  mesh deflection, so K_m = k_0 + k_1 and pair i carries N_i / N = k_i / K_m. The friction force and
  torques follow those shares (:func:`gearlib.model.friction.friction_factors` with ``shares``). Equal
  pairs give the paper's equal sharing, N_i = N / n.
* **Stiffness level.** The paper's k_pair = 1e7 N/m is that of a steel pair well under a millimetre
  wide; a 10 mm steel pair is some 15 times stiffer. By default (``scale_to_paper=True``) the
  potential-energy curve is scaled so that the healthy mesh's mean stiffness equals the paper's,
  eps k_pair. Every potential-energy term is proportional to the face width, so this is the same as
  choosing an effective face width (:attr:`CrackedMesh.effective_face_width`): the linear modes of the
  mean system stay those of the paper, and only the *shape* of the stiffness and the crack change.
  With ``scale_to_paper=False`` the steel tooth of :class:`ToothProperties` is used as it is.
* **Damping** follows the stiffness as in the paper, C_m = :func:`gearlib.model.mesh.mesh_damping_coefficient`
  (K_m); friction is the paper's, mu0 sgn(V_s) on the nominal sliding velocity.
"""

from __future__ import annotations

import math
from concurrent.futures import Executor
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.friction import friction_factors
from ..solvers.indicators import ConditionIndicators
from ..model.mesh import N_PAIRS, mean_mesh_stiffness, mesh_damping_coefficient, mesh_segments, period_average
from .parallel import map_points
from ..model.parameters import GearParameters
from ..model.system import Model, as_parameters
from ..solvers.revolution import PeriodClass, RevolutionMesh, RevolutionSteadyState, revolution_steady_states
from ..model.system import MeshCoefficients
from ..model.tooth_stiffness import Crack, ToothProperties, max_crack_depth, pair_stiffness, pair_stiffnesses, pe_mesh_stiffness

__all__ = [
    "CrackedMesh", "cracked_mesh", "CrackSweep", "crack_depth_sweep", "crack_indicators",
    "INDICATOR_NAMES",
]

#: The scalar condition indicators a sweep tabulates (fields of :class:`~gearlib.solvers.indicators.ConditionIndicators`).
INDICATOR_NAMES = ("rms", "peak", "crest_factor", "kurtosis", "fm4", "sideband_index")


@dataclass(frozen=True)
class _PeriodCoefficients:
    """The coefficients of a mesh period as functions of its local time; ``cracked_pair`` (0 or 1)
    names the pair that carries the cracked pinion tooth in that period, if any. (A frozen dataclass,
    not a closure, so that results holding it can be sent to another process.)"""

    p: GearParameters
    tooth: ToothProperties
    scale: float
    crack: Crack | None
    cracked_pair: int | None

    def pair_stiffness(self, tau: NDArray[np.float64]) -> NDArray[np.float64]:
        """The two pairs' stiffnesses at local times ``tau``, as the mesh uses them (scaled), N/m,
        shape (2, n_tau); 0 for a pair out of contact (the error loads of the revolution solver)."""
        return self._pairs(np.atleast_1d(np.asarray(tau, dtype=float)))[0]

    def _pairs(self, tau: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
        cracked = None if self.cracked_pair is None else (np.arange(N_PAIRS) == self.cracked_pair)[:, None]
        k, in_contact = pair_stiffnesses(tau, self.p, self.tooth, self.crack, cracked)
        return np.where(in_contact, self.scale * k, 0.0), in_contact

    def __call__(self, tau: NDArray[np.float64]) -> MeshCoefficients:
        p = self.p
        tau = np.atleast_1d(np.asarray(tau, dtype=float))
        k, in_contact = self._pairs(tau)
        k_mesh = k.sum(axis=0)
        shares = np.where(in_contact, k / k_mesh, 0.0)  # parallel springs: N_i / N = k_i / K_m
        ff = friction_factors(tau, p, shares=shares)
        return MeshCoefficients(K_m=k_mesh, C_m=mesh_damping_coefficient(k_mesh, p), mu=ff.mu, a_p=ff.arm_p,
                                a_g=ff.arm_g)


def _breakpoints(p: GearParameters) -> tuple[float, ...]:
    return tuple(s.t_start for s in mesh_segments(p)[1:])


@lru_cache(maxsize=32)
def _healthy(p: GearParameters, tooth: ToothProperties, scale_to_paper: bool) -> tuple[PeriodClass, float]:
    # One object per (parameters, tooth, scaling): sweeps reuse its cached propagators.
    # the healthy potential-energy mesh's time average, Gauss-Legendre on each smooth segment
    mean_pe = period_average(lambda t: pe_mesh_stiffness(t, p, tooth), p, gauss_points=16)
    scale = mean_mesh_stiffness(p) / mean_pe if scale_to_paper else 1.0
    return PeriodClass(_PeriodCoefficients(p, tooth, scale, None, None), _breakpoints(p), name="healthy"), scale


@dataclass(frozen=True)
class CrackedMesh:
    """The mesh of a pinion with one cracked tooth, over one revolution.

    Attributes
    ----------
    mesh : the :class:`~gearlib.solvers.revolution.RevolutionMesh` the solver takes.
    crack : the crack (depth 0: healthy), on pinion tooth 0.
    tooth : tooth material and geometry of the potential-energy model.
    stiffness_scale : factor applied to the potential-energy stiffness (1 for the steel tooth as given).
    """

    mesh: RevolutionMesh
    crack: Crack
    tooth: ToothProperties
    stiffness_scale: float

    @property
    def effective_face_width(self) -> float:
        """The face width, m, of the steel tooth whose stiffness the mesh uses (all terms are proportional to it)."""
        return self.tooth.face_width * self.stiffness_scale

    def pair_stiffness(self, rho_p: ArrayLike, cracked: bool = False) -> NDArray[np.float64]:
        """Stiffness of one pair at pinion arms ``rho_p`` (m), as the mesh uses it (scaled), N/m."""
        crack = self.crack if cracked and self.crack.depth > 0.0 else None
        return self.stiffness_scale * pair_stiffness(rho_p, self.mesh.params, self.tooth, crack)


def _checked_crack(p: GearParameters, depth: float, angle_deg: float, tooth: ToothProperties) -> Crack:
    crack = Crack(depth=float(depth), angle_deg=float(angle_deg))
    limit = max_crack_depth(p, tooth, angle_deg)
    if crack.depth > limit:
        raise ValueError(f"depth={depth!r} m is out of range: the crack model holds for 0 <= depth <= "
                         f"{limit:.4g} m (crack tip at the tooth's centre line, angle {angle_deg:g} deg)")
    return crack


def cracked_mesh(
    model: Model, depth: float = 0.0, *, angle_deg: float = 45.0, tooth: ToothProperties | None = None,
    scale_to_paper: bool = True,
) -> CrackedMesh:
    """The revolution mesh of ``p`` with a root crack of ``depth`` (m) at ``angle_deg`` on one pinion tooth.

    Raises ValueError for a depth outside [0, :func:`~gearlib.model.tooth_stiffness.max_crack_depth`] (the
    crack model's limit) or a bad angle (from :class:`~gearlib.model.tooth_stiffness.Crack`).

    Examples
    --------
    >>> from gearlib import GearParameters, cracked_mesh
    >>> cm = cracked_mesh(GearParameters(), 1e-3)
    >>> # mm of steel tooth that give the paper's mean stiffness
    >>> round(cm.effective_face_width * 1e3, 3)
    0.759
    """
    p = as_parameters(model)
    tooth = ToothProperties() if tooth is None else tooth
    crack = _checked_crack(p, depth, angle_deg, tooth)
    healthy, scale = _healthy(p, tooth, scale_to_paper)
    if crack.depth == 0.0:
        return CrackedMesh(RevolutionMesh(p, (0,) * p.z_p, (healthy,)), crack, tooth, scale)
    # Period 0: the cracked tooth entered last (pair 0); period 1: it is the leading pair (pair 1).
    classes = tuple(PeriodClass(_PeriodCoefficients(p, tooth, scale, crack, i), _breakpoints(p),
                                name=f"cracked tooth as pair {i}, q = {crack.depth:.4g} m") for i in range(N_PAIRS))
    return CrackedMesh(RevolutionMesh(p, (1, 2) + (0,) * (p.z_p - 2), (healthy,) + classes), crack, tooth, scale)


@dataclass(frozen=True)
class CrackSweep:
    """Condition indicators over crack depth, without and with friction.

    Attributes
    ----------
    params : base parameters.
    dof : the degree of freedom whose acceleration is watched (e.g. ``"y_p"``, the pinion's bearing
        along the line of action).
    depths : crack depths, m, shape (n_depths,).
    mu0 : friction coefficients, shape (n_mu,).
    indicators : per mu0 and depth, shape (n_mu, n_depths).
    states : the revolution steady states, same shape.
    """

    params: GearParameters
    dof: str
    depths: NDArray[np.float64]
    mu0: NDArray[np.float64]
    indicators: tuple[tuple[ConditionIndicators, ...], ...]
    states: tuple[tuple[RevolutionSteadyState, ...], ...]

    def values(self, name: str) -> NDArray[np.float64]:
        """One scalar indicator (:data:`INDICATOR_NAMES`) as an array of shape (n_mu, n_depths)."""
        if name not in INDICATOR_NAMES:
            raise ValueError(f"name={name!r} is invalid: one of {', '.join(INDICATOR_NAMES)}")
        return np.array([[getattr(ind, name) for ind in row] for row in self.indicators])

    def relative(self, name: str) -> NDArray[np.float64]:
        """An indicator divided by its value for the healthy gear (the first depth, which must be 0); a
        ValueError where that value is 0 (FM4 of the perfect gear)."""
        if self.depths[0] != 0.0:
            raise ValueError("relative values need the healthy gear (depth 0) as the first depth")
        v = self.values(name)
        if np.any(v[:, 0] == 0.0):
            raise ValueError(f"{name} of the healthy gear is 0 (on a noise-free perfect gear the difference "
                             f"signal vanishes): {name} relative to it is undefined; compare values, or find "
                             "the crack against healthy gears as made (gearlib.detection_study)")
        return v / v[:, :1]


def _crack_row(q: GearParameters, depths: list[float], angle_deg: float, tooth: ToothProperties | None,
               scale_to_paper: bool) -> tuple[RevolutionSteadyState, ...]:
    meshes = [cracked_mesh(q, x, angle_deg=angle_deg, tooth=tooth, scale_to_paper=scale_to_paper).mesh for x in depths]
    return revolution_steady_states(meshes)


def crack_depth_sweep(
    model: Model, depths: ArrayLike, mu0: ArrayLike | None = None, *, dof: str = "y_p",
    angle_deg: float = 45.0, tooth: ToothProperties | None = None, scale_to_paper: bool = True,
    executor: Executor | None = None,
) -> CrackSweep:
    """Steady states over one revolution and their condition indicators for each crack depth (m) and
    each friction coefficient (default: without friction and with ``p.mu0``).

    Serially, the healthy periods' propagators are computed once per friction coefficient and shared
    by all depths (:func:`gearlib.solvers.revolution.revolution_steady_states`). With an ``executor``
    (:mod:`gearlib.studies.parallel`) every (mu0, depth) point is one task that computes its own; the
    result is the same.
    """
    p = as_parameters(model)
    d = np.asarray(depths, dtype=float).ravel()
    if d.size == 0 or not np.all(np.isfinite(d)):
        raise ValueError(f"depths={depths!r} is invalid: a non-empty list of finite depths, m")
    mus = np.asarray((0.0, p.mu0) if mu0 is None else mu0, dtype=float).ravel()
    if mus.size == 0 or np.any(~np.isfinite(mus)) or np.any(mus < 0):
        raise ValueError(f"mu0={mu0!r} is invalid: non-negative friction coefficients")
    for x in d:  # a depth out of range fails here, before any task starts
        _checked_crack(p, float(x), angle_deg, ToothProperties() if tooth is None else tooth)
    rows_of = [p.replace(mu0=float(mu)) for mu in mus]
    if executor is None:
        tasks = [(q, d.tolist()) for q in rows_of]
    else:
        tasks = [(q, [float(x)]) for q in rows_of for x in d]
    n = len(tasks)
    solved = map_points(_crack_row, [t[0] for t in tasks], [t[1] for t in tasks], [angle_deg] * n, [tooth] * n,
                        [scale_to_paper] * n, executor=executor)
    flat = [s for row in solved for s in row]
    states = tuple(tuple(flat[i * d.size:(i + 1) * d.size]) for i in range(mus.size))
    indicators = tuple(tuple(s.indicators(dof) for s in row) for row in states)
    return CrackSweep(p, dof, d, mus, indicators, states)


def crack_indicators(model: Model, depth: float, *, dof: str = "y_p", angle_deg: float = 45.0,
                     tooth: ToothProperties | None = None, scale_to_paper: bool = True) -> ConditionIndicators:
    """Condition indicators of ``dof``'s steady acceleration over a revolution, for one crack depth (m)."""
    p = as_parameters(model)
    sweep = crack_depth_sweep(p, [depth], [p.mu0], dof=dof, angle_deg=angle_deg, tooth=tooth,
                              scale_to_paper=scale_to_paper)
    return sweep.indicators[0][0]


