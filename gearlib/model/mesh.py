"""Tooth pairs in contact, mesh stiffness and mesh damping (equal load sharing).

The mesh position follows the *nominal* rotation: the contact points advance along the line of action
at the base-circle speed r_bp omega_p, and a new pair enters at A every mesh period. With a contact
ratio eps in (1, 2) there are two pairs in contact for the first (eps - 1) of each mesh period and one
pair for the rest. Each pair carries the same stiffness ``k_pair`` and, with equal load sharing, the
same share of the load (Vaishya & Singh 2001).

All functions are vectorised over time ``t`` (s) and return NumPy arrays.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .geometry import gear_geometry
from .parameters import GearParameters, takes_model

__all__ = [
    "MeshSegment",
    "contact_positions",
    "pairs_in_contact",
    "mesh_stiffness",
    "mesh_damping",
    "mean_mesh_stiffness",
    "static_mesh_load",
    "mesh_damping_coefficient",
    "mesh_segments",
    "switching_times",
    "period_average",
    "pitch_point_times",
    "zero_sliding_arm",
]

#: Number of tooth pairs tracked: pair 0 entered last, pair 1 one base pitch ahead of it.
N_PAIRS = 2


@takes_model
def contact_positions(t: ArrayLike, p: GearParameters) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Pinion arms of the tooth pairs and whether each pair is in contact.

    rho_p,i(t) = AC + mod(r_bp omega_p t, p_b) + i p_b for i = 0, 1 (the corrected Eq. 4: the arm wraps
    every base pitch).

    Parameters
    ----------
    t : array_like
        Time, s.
    p : GearParameters

    Returns
    -------
    rho_p : ndarray, shape ``(2, *t.shape)``
        Distance from N1 to the contact point of pair i, m (defined also when not in contact).
    in_contact : ndarray of bool, shape ``(2, *t.shape)``
        True where pair i is on the path of contact A-B.
    """
    g = gear_geometry(p)
    t = np.asarray(t, dtype=float)
    u = np.mod(g.r_bp * g.omega_p * t, g.base_pitch)
    i = np.arange(N_PAIRS).reshape((N_PAIRS,) + (1,) * t.ndim)
    rho_p = g.ac + u + i * g.base_pitch
    # A relative tolerance keeps the pair that sits exactly at B from flickering in and out.
    in_contact = rho_p <= g.ac + g.path_length * (1.0 + 1e-12)
    return rho_p, in_contact


@takes_model
def pairs_in_contact(t: ArrayLike, p: GearParameters) -> NDArray[np.int_]:
    """Number of tooth pairs in contact (1 or 2) at time ``t`` (s)."""
    return contact_positions(t, p)[1].sum(axis=0)


@takes_model
def mesh_stiffness(t: ArrayLike, p: GearParameters) -> NDArray[np.float64]:
    """Mesh stiffness K_m(t) = n(t) k_pair, N/m (the rectangular wave of the paper's Fig. 2); n(t)^2 k_pair
    for ``mesh_force_form="per-pair-sum"`` (every pair carrying K_m delta: Eq. 8 read literally).

    Examples
    --------
    Two pairs in contact for the first (eps - 1) T of the mesh period, one after (equal load sharing):

    >>> from gearlib import GearParameters, mesh_stiffness
    >>> mesh_stiffness([0.0, 0.6e-3], GearParameters()).tolist()
    [20000000.0, 10000000.0]
    """
    n = pairs_in_contact(t, p)
    return (n * n if p.mesh_force_form == "per-pair-sum" else n) * p.k_pair


@takes_model
def static_mesh_load(p: GearParameters) -> float:
    """The mesh force of static equilibrium, N = T_g / r_bg, N (the load torque through the gear's base
    radius; the reference load of the friction figures)."""
    return p.T_g / gear_geometry(p).r_bg


@takes_model
def mean_mesh_stiffness(p: GearParameters) -> float:
    """Time average of K_m over a mesh period, eps k_pair, N/m (the linear model's stiffness);
    (3 eps - 2) k_pair for ``mesh_force_form="per-pair-sum"`` (k_pair for 2 - eps, 4 k_pair for eps - 1)."""
    eps = gear_geometry(p).contact_ratio
    return (3.0 * eps - 2.0 if p.mesh_force_form == "per-pair-sum" else eps) * p.k_pair


@takes_model
def mesh_damping_coefficient(k_mesh: ArrayLike, p: GearParameters) -> NDArray[np.float64]:
    """Mesh damping C_m for a given mesh stiffness, N s/m.

    ``damping_form="equivalent-mass"``: C_m = 2 zeta sqrt(K_m m_e), the critical damping of the
    torsional mesh mode scaled by zeta. ``"as-printed"``: Eq. (12), C_m = 2 zeta sqrt(K_m (I_p + I_g)),
    which mixes units (kg m^2 for kg) and gives about 14 times less damping here.

    With ``mesh_force_form="per-pair-sum"`` ``k_mesh`` is the summed stiffness n^2 k_pair, and
    ``per_pair_damping`` says how the n pairs' damping adds up: ``"pair"``, n times the damping of
    k_pair, which is the formula above at n^2 k_pair; ``"mesh"``, n times that of the mesh stiffness
    n k_pair, sqrt(n) = (k_mesh / k_pair)^(1/4) times more.
    """
    g = gear_geometry(p)
    mass = g.equivalent_mass if p.damping_form == "equivalent-mass" else g.I_p + g.I_g
    k = np.asarray(k_mesh, dtype=float)
    c = 2.0 * p.zeta_mesh * np.sqrt(k * mass)
    if p.mesh_force_form == "per-pair-sum" and p.per_pair_damping == "mesh":
        c = c * (k / p.k_pair) ** 0.25
    return c


@takes_model
def mesh_damping(t: ArrayLike, p: GearParameters) -> NDArray[np.float64]:
    """Mesh damping C_m(t), N s/m, following the stiffness wave."""
    return mesh_damping_coefficient(mesh_stiffness(t, p), p)


@takes_model
def zero_sliding_arm(p: GearParameters) -> float:
    """The pinion arm where the sliding velocity vanishes and friction changes sign, m: the pitch point
    r_p sin(alpha); elsewhere if ``sliding_pinion_speed_scale`` is not 1 (kappa rho omega_p = rho_g omega_g)."""
    g = gear_geometry(p)
    kappa = p.sliding_pinion_speed_scale
    return g.pitch_arm_p if kappa == 1.0 else g.n1n2 * g.omega_g / (kappa * g.omega_p + g.omega_g)


def _pitch_phases(p: GearParameters) -> list[float]:
    """Phases u in [0, p_b) at which a pair in contact passes the zero of its sliding velocity (the
    pitch point, rho_p = r_p sin alpha, unless :func:`zero_sliding_arm` moves it)."""
    g = gear_geometry(p)
    double_end = g.path_length - g.base_pitch  # (eps - 1) p_b: pair 1 leaves at B
    phases = []
    for i in range(N_PAIRS):
        u_pitch = zero_sliding_arm(p) - g.ac - i * g.base_pitch
        if 0.0 <= u_pitch < g.base_pitch and (i == 0 or u_pitch <= double_end):
            phases.append(u_pitch)
    return phases


@takes_model
def pitch_point_times(p: GearParameters) -> NDArray[np.float64]:
    """Times in the first mesh period [0, T), s, at which a pair in contact passes the pitch point
    (where its sliding velocity, hence its friction, changes sign)."""
    g = gear_geometry(p)
    return np.asarray(_pitch_phases(p)) / (g.r_bp * g.omega_p)


def _switch_phases(p: GearParameters) -> NDArray[np.float64]:
    """Phases u in [0, p_b) along the line of action where a coefficient of the model jumps."""
    g = gear_geometry(p)
    return np.unique(np.asarray([0.0, g.path_length - g.base_pitch] + _pitch_phases(p)))


@dataclass(frozen=True)
class MeshSegment:
    """A stretch of a mesh period on which the mesh stiffness and friction signs are constant.

    Attributes
    ----------
    t_start, t_end : float
        Limits within the first mesh period [0, T), s.
    n_pairs : int
        Pairs in contact.
    """

    t_start: float
    t_end: float
    n_pairs: int

    @property
    def midpoint(self) -> float:
        return 0.5 * (self.t_start + self.t_end)


@takes_model
@lru_cache(maxsize=256)
def mesh_segments(p: GearParameters) -> tuple[MeshSegment, ...]:
    """Split the first mesh period at every switching instant (computed once per parameter set)."""
    g = gear_geometry(p)
    speed = g.r_bp * g.omega_p
    edges = np.append(_switch_phases(p) / speed, g.mesh_period)
    segs = []
    for a, b in zip(edges[:-1], edges[1:]):
        if b - a > 1e-12 * g.mesh_period:
            segs.append(MeshSegment(float(a), float(b), int(pairs_in_contact(0.5 * (a + b), p))))
    return tuple(segs)


@takes_model
def switching_times(p: GearParameters, t_end: float, t_start: float = 0.0) -> NDArray[np.float64]:
    """All switching instants in [t_start, t_end], s, including both ends.

    Switching instants are the start and the end of double contact and the pitch-point crossings;
    a time integrator must restart at each of them because the right-hand side jumps there.
    """
    g = gear_geometry(p)
    T = g.mesh_period
    local = np.array([s.t_start for s in mesh_segments(p)])
    k0, k1 = math.floor(t_start / T), math.ceil(t_end / T)
    grid = (np.arange(k0, k1 + 1)[:, None] * T + local[None, :]).ravel()
    inner = grid[(grid > t_start) & (grid < t_end)]
    return np.concatenate(([t_start], inner, [t_end]))


@takes_model
def period_average(fn: Callable[[NDArray[np.float64]], ArrayLike], p: GearParameters, gauss_points: int) -> float:
    """Time average over one mesh period of ``fn(t)`` (vectorised over t, s) that is smooth on each mesh
    segment: ``gauss_points`` Gauss-Legendre points per segment (exact for a polynomial of degree
    2 gauss_points - 1 on each), so the jumps at the switching instants cost no accuracy."""
    x, w = np.polynomial.legendre.leggauss(gauss_points)
    total = 0.0
    for seg in mesh_segments(p):
        half = 0.5 * (seg.t_end - seg.t_start)
        total += half * float(np.dot(w, np.asarray(fn(seg.midpoint + half * x), dtype=float)))
    return total / gear_geometry(p).mesh_period
