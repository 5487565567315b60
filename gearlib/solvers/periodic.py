"""Exact periodic steady state of the linear time-periodic model (Floquet / monodromy method).

With the mesh position taken from the nominal rotation, z' = A(t) z + b with A(t + T) = A(t), T the
mesh period. Over one period the solution map is affine, z(T) = Phi z(0) + c, where Phi is the
monodromy matrix. The steady state is the fixed point z0 = (I - Phi)^-1 c; it exists and attracts
every transient if all Floquet multipliers (eigenvalues of Phi) lie inside the unit circle
(Vaishya & Singh 2001). The rigid-body rotation is not a problem: the reduced state of
:mod:`gearlib.model.equations` has no neutral mode, and the motor law damps the remaining speed mode.

The period is broken at the switching instants (start/end of double contact, pitch-point crossings).
Inside each smooth segment A(t) is affine in t, and the state is carried across short hops by the
fourth-order Magnus propagator exp(h A_mid + h^3/12 [A_rate, A_mid]) of the augmented matrix
[[A, b], [0, 0]] (exact for constant A; the commutator term captures the friction arms' drift).
Harmonic amplitudes are integrated segment by segment with Gauss-Legendre quadrature, so the jumps
of the acceleration at the switching instants cost no accuracy.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from typing import ClassVar

import numpy as np
from numpy.typing import NDArray

from ..model.parameters import GearParameters
from .response import DofAccess
from ..model.system import GearSystem, Model, as_system

__all__ = ["SteadyState", "ParametricInstabilityError", "periodic_steady_state", "floquet_multipliers", "is_stable"]

#: A multiplier this close to the unit circle counts as neutral, i.e. not asymptotically stable.
NEUTRAL_TOLERANCE = 1e-9


def is_stable(spectral_radius: float | NDArray[np.float64]) -> bool | NDArray[np.bool_]:
    """Asymptotic stability from the largest Floquet multiplier modulus (inside the unit circle)."""
    return np.asarray(spectral_radius) < 1.0 - NEUTRAL_TOLERANCE


class ParametricInstabilityError(RuntimeError):
    """A Floquet multiplier lies on or outside the unit circle: no stable periodic response exists."""


@dataclass(frozen=True)
class SteadyState(DofAccess):
    """Periodic steady-state response over one mesh period.

    Attributes
    ----------
    params : parameters it was computed from.
    t : uniform sample times over one period [0, T), s.
    state : reduced state at ``t``, shape (n_t, 11) (see :class:`gearlib.model.system.GearSystem`).
    acceleration : accelerations of the six DOFs at ``t``, shape (6, n_t); rad/s^2 for the angles
        (theta_p, theta_g), m/s^2 for y_p, y_g, x_p, x_g.
    mesh_force : N at ``t``, N.
    friction_force : F_f at ``t``, N (on the pinion, along x).
    harmonics : complex Fourier coefficients c_k of the accelerations, shape (6, n_harmonics), for
        k = 1..n_harmonics; a(t) = a0 + sum 2 Re(c_k exp(i k 2 pi t / T)).
    peak : max |a| over the period for each DOF (includes the one-sided limits at the switching
        instants), shape (6,).
    mean_mesh_force : time average of N over the period, N.
    floquet_multipliers : eigenvalues of the monodromy matrix, sorted by decreasing modulus.
    """

    params: GearParameters
    t: NDArray[np.float64]
    state: NDArray[np.float64]
    acceleration: NDArray[np.float64]
    mesh_force: NDArray[np.float64]
    friction_force: NDArray[np.float64]
    harmonics: NDArray[np.complex128]
    peak: NDArray[np.float64]
    mean_mesh_force: float
    floquet_multipliers: NDArray[np.complex128]

    @property
    def spectral_radius(self) -> float:
        """Largest Floquet multiplier modulus (< 1 for a stable steady state)."""
        return float(np.abs(self.floquet_multipliers[0]))

    #: The harmonics are exact Fourier coefficients, not FFT bins (see :class:`gearlib.solvers.response.Response`).
    exact: ClassVar[bool] = True

    def harmonic_amplitudes(self, dof: str, orders: int = 3, n_periods: int | None = None) -> NDArray[np.float64]:
        """Single-sided amplitudes 2 |c_k| at k GMF, k = 1..orders, of a DOF's acceleration.

        ``n_periods`` is accepted for the :class:`~gearlib.solvers.response.Response` protocol; a periodic
        orbit's harmonics do not depend on it.
        """
        return 2.0 * np.abs(self.harmonics[self.dof(dof), :orders])

    def peak_of(self, dof: str, n_periods: int | None = None) -> float:
        """max |a| of a DOF's acceleration over the period (with the one-sided limits at the jumps)."""
        return float(self.peak[self.dof(dof)])

    def steady_series(self, dof: str, n_periods: int = 1) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Times (s, from the start of a mesh cycle) and accelerations over ``n_periods`` periods, closed
        by the first sample of the next period."""
        i = self.dof(dof)
        T = self.time_base.mesh_period
        t = (self.t[None, :] + T * np.arange(n_periods)[:, None]).ravel()
        a = np.tile(self.acceleration[i], n_periods)
        return np.append(t, n_periods * T), np.append(a, self.acceleration[i, 0])

    def spectrum_lines(self, dof: str, orders: int, n_periods: int | None = None) -> tuple[NDArray, NDArray]:
        """(frequency Hz, amplitude) of the exact mesh harmonics 1..orders."""
        gmf = self.time_base.gmf_hz
        k = np.arange(1, min(orders, self.harmonics.shape[1]) + 1)
        return k * gmf, self.harmonic_amplitudes(dof, int(k[-1]))


@lru_cache(maxsize=64)
def _decoupled_blocks(pattern: bytes, n: int) -> tuple[NDArray[np.intp], ...]:
    """Index sets of the decoupled blocks of an n x n matrix, from its packed non-zero pattern (the
    pattern is structural, the same for every parameter set: found once, not at every solve)."""
    from scipy.sparse.csgraph import connected_components

    nonzero = np.unpackbits(np.frombuffer(pattern, dtype=np.uint8), count=n * n).reshape(n, n).astype(bool)
    _, labels = connected_components(nonzero | nonzero.T, directed=False)
    return tuple(np.flatnonzero(labels == label) for label in np.unique(labels))


def _hop_propagators(
    A_start: NDArray[np.float64], A_rate: NDArray[np.float64], b: NDArray[np.float64],
    t_start: float, pts: NDArray[np.float64],
) -> NDArray[np.float64]:
    """Augmented propagators [[Phi, c], [0, 1]] for the hops between consecutive points of one segment.

    Constant A (no friction-arm drift): exp(hA) and the forced part from one eigendecomposition,
    batched over h. Affine A: the Magnus-4 exponent h A_mid + h^3/12 [A_rate, A_mid] per hop.
    """
    n = A_start.shape[0]
    h = np.diff(pts)
    out = np.zeros((h.size, n + 1, n + 1))
    out[:, n, n] = 1.0
    if not A_rate.any():
        # Decoupled blocks (e.g. the x motion without friction) are propagated separately, so that a
        # motion that is not excited stays exactly zero.
        for idx in _decoupled_blocks(np.packbits(A_start != 0).tobytes(), n):
            lam, V = np.linalg.eig(A_start[np.ix_(idx, idx)])
            Vinv = np.linalg.inv(V)
            e = np.exp(h[:, None] * lam[None, :])
            phi = (e - 1.0) / lam[None, :]  # lam != 0: no zero root in the reduced state when k_fb > 0
            # V diag(e_h) V^-1 for every hop h, as one stacked matrix product
            out[:, idx[:, None], idx[None, :]] = np.real((V[None, :, :] * e[:, None, :]) @ Vinv)
            out[:, idx, n] = np.real((phi * (Vinv @ b[idx])[None, :]) @ V.T)
        return out
    from scipy.linalg import expm

    mids = 0.5 * (pts[:-1] + pts[1:]) - t_start
    A_mid = A_start[None] + mids[:, None, None] * A_rate[None]
    comm = np.einsum("ij,hjk->hik", A_rate, A_mid) - np.einsum("hij,jk->hik", A_mid, A_rate)
    omega = np.zeros_like(out)
    omega[:, :n, :n] = h[:, None, None] * A_mid + (h[:, None, None] ** 3 / 12.0) * comm
    # The forcing column of the augmented exponent carries the same commutator term: [A_rate, A_mid]
    # acting on [b; 0] is A_rate b (b is constant).
    omega[:, :n, n] = h[:, None] * b + (h[:, None] ** 3 / 12.0) * (A_rate @ b)[None, :]
    return expm(omega)


def _propagators(
    sys_: GearSystem, seg_points: list[NDArray[np.float64]]
) -> tuple[NDArray[np.float64], list[NDArray[np.float64]]]:
    """Hop propagators of every segment, in a similarity-scaled state (scale returned).

    The similarity scaling (:meth:`GearSystem.state_scale`) gives the matrix exponentials
    well-balanced entries at any speed.
    """
    scale = sys_.state_scale(reduced=True)
    S, Sinv = np.diag(scale), np.diag(1.0 / scale)
    props = [
        _hop_propagators(Sinv @ sm.A_start @ S, Sinv @ sm.A_rate @ S, sm.b / scale, sm.segment.t_start, pts)
        for sm, pts in zip(sys_.segments_reduced, seg_points)
    ]
    return scale, props


def _monodromy(
    props: list[NDArray[np.float64]],
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.complex128]]:
    """Monodromy matrix Phi, forced part c and Floquet multipliers (by decreasing modulus)."""
    n = props[0].shape[-1] - 1  # augmented propagators [[Phi, c], [0, 1]]
    monodromy = _ordered_product(np.concatenate(props))
    Phi, c = monodromy[:n, :n], monodromy[:n, n]
    multipliers = np.linalg.eigvals(Phi)
    return Phi, c, multipliers[np.argsort(-np.abs(multipliers))]


def _ordered_product(P: NDArray[np.float64]) -> NDArray[np.float64]:
    """P[-1] @ ... @ P[1] @ P[0] for a stack of square matrices, by pairwise stacked products
    (log2(n) NumPy calls instead of n)."""
    while P.shape[0] > 1:
        if P.shape[0] % 2:
            P = np.concatenate((P, np.eye(P.shape[-1])[None]))
        P = P[1::2] @ P[0::2]
    return P[0]


def _require_piecewise_affine(p: GearParameters) -> None:
    if not p.friction_is_piecewise_affine:
        raise ValueError(
            f"friction_sign_width={p.friction_sign_width!r}, sliding_velocity_source="
            f"{p.sliding_velocity_source!r}: the periodic solver needs the exact sign (width 0) on the "
            "nominal sliding velocity; use gearlib.solvers.simulation.simulate for these friction variants"
        )


def floquet_multipliers(model: Model, hop_fraction: float = 1.0 / 32.0) -> NDArray[np.complex128]:
    """Floquet multipliers of a model alone (cheaper than a full steady state), sorted by modulus.

    A model is asymptotically stable when all moduli are below 1.
    """
    sys_ = as_system(model)
    _require_piecewise_affine(sys_.params)
    if not 0.0 < hop_fraction <= 0.5:
        raise ValueError(f"hop_fraction={hop_fraction!r} is out of range: valid range is (0, 0.5]")
    T = sys_.mesh_period
    seg_points = [
        np.linspace(sm.segment.t_start, sm.segment.t_end,
                    max(1, math.ceil((sm.segment.t_end - sm.segment.t_start) / (hop_fraction * T) - 1e-9)) + 1)
        for sm in sys_.segments_reduced
    ]
    return _monodromy(_propagators(sys_, seg_points)[1])[2]


def periodic_steady_state(
    model: Model,
    *,
    samples_per_period: int = 128,
    n_harmonics: int = 10,
    gauss_points: int = 6,
    max_hop_fraction: float = 1.0 / 16.0,
    check_stability: bool = True,
) -> SteadyState:
    """Compute the exact periodic steady state for a parameter set.

    Parameters
    ----------
    model : GearSystem or GearParameters
        The built model (:func:`~gearlib.model.system.gear_system`), or its parameters.
    samples_per_period : int
        Uniform samples of the returned time series (for plots and the peak).
    n_harmonics : int
        Number of mesh harmonics whose Fourier coefficients are integrated.
    gauss_points : int
        Gauss-Legendre points per quadrature panel.
    max_hop_fraction : float
        Length of a quadrature panel as a fraction of the mesh period (hops are shorter: they stop at
        every Gauss node and uniform sample).
    check_stability : bool
        Raise :class:`ParametricInstabilityError` if a Floquet multiplier has modulus >= 1.

    Raises
    ------
    ValueError
        ``k_fb = 0`` (free rigid-body rotation: no steady state) or a bad numerical setting.
    ParametricInstabilityError
        The periodic solution is unstable (parametric resonance).

    Notes
    -----
    The steps: march points of every segment (``_march_points``), hop propagators and the
    monodromy matrix, the fixed point z* = (I - Phi)^-1 c, the orbit carried across the period from
    z* (``_orbit_states``), then accelerations, harmonics and peak (``_steady_state_of``).

    Examples
    --------
    >>> from gearlib import GearParameters, periodic_steady_state
    >>> ss = periodic_steady_state(GearParameters())
    >>> [round(a) for a in ss.harmonic_amplitudes("y_p")]  # 1-3 x GMF, m/s^2
    [798, 465, 168]
    """
    sys_ = as_system(model)
    _check_settings(sys_.params, samples_per_period, n_harmonics, gauss_points, max_hop_fraction)
    pieces = [(sm.segment.t_start, sm.segment.t_end) for sm in sys_.segments_reduced]
    march = _march_points(sys_.mesh_period, pieces, samples_per_period, gauss_points, max_hop_fraction)
    scale, props = _propagators(sys_, march.points)
    Phi, c, multipliers = _monodromy(props)
    if check_stability and not is_stable(np.abs(multipliers[0])):
        raise ParametricInstabilityError(
            f"parametric instability: largest Floquet multiplier |lambda| = {abs(multipliers[0]):.6f} >= 1; "
            "no stable periodic response for these parameters"
        )
    z = np.linalg.solve(np.eye(Phi.shape[0]) - Phi, c)
    Z = _orbit_states(z, props) * scale  # back to SI
    return _steady_state_of(sys_, march, Z, n_harmonics, multipliers)


def _check_settings(p: GearParameters, samples_per_period: int, n_harmonics: int, gauss_points: int,
                    max_hop_fraction: float) -> None:
    if p.k_fb <= 0.0:
        raise ValueError("k_fb=0: without the motor's speed feedback the rotation is free and no "
                         "periodic steady state exists; valid range for steady states is (0, inf)")
    _require_piecewise_affine(p)
    for name, val, lo in (("samples_per_period", samples_per_period, 4), ("n_harmonics", n_harmonics, 1),
                          ("gauss_points", gauss_points, 1)):
        if not isinstance(val, int) or val < lo:
            raise ValueError(f"{name}={val!r} is invalid: must be an integer >= {lo}")
    if not 0.0 < max_hop_fraction <= 0.5:
        raise ValueError(f"max_hop_fraction={max_hop_fraction!r} is out of range: valid range is (0, 0.5]")


# What a march point is for: a segment's start, a Gauss node, a uniform sample, a panel edge.
_START, _GAUSS, _UNIFORM, _PANEL_EDGE = 0, 1, 2, 3


@lru_cache(maxsize=16)
def _gauss_legendre(n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    return np.polynomial.legendre.leggauss(n)


@dataclass(frozen=True)
class _MarchPoints:
    """Per mesh segment: the sorted times the orbit is carried to, their quadrature weights and kinds."""

    points: list[NDArray[np.float64]]
    weights: list[NDArray[np.float64]]
    kinds: list[NDArray[np.int_]]


def _march_points(T: float, pieces: Iterable[tuple[float, float]], samples_per_period: int, gauss_points: int,
                  max_hop_fraction: float) -> _MarchPoints:
    """Each piece's start, the Gauss nodes of its panels, the uniform samples in it and its end.

    ``pieces`` are the (start, end) times, s, of the smooth pieces of a period of length T: the mesh
    segments here, a period class's pieces in :mod:`gearlib.solvers.revolution`.
    """
    gl_x, gl_w = _gauss_legendre(gauss_points)
    t_uniform = np.arange(samples_per_period) * (T / samples_per_period)
    out = _MarchPoints([], [], [])
    for a, bnd in pieces:
        a, bnd = float(a), float(bnd)
        n_panels = max(1, math.ceil((bnd - a) / (max_hop_fraction * T) - 1e-9))
        edges = np.linspace(a, bnd, n_panels + 1)
        half = 0.5 * np.diff(edges)
        nodes = (0.5 * (edges[:-1] + edges[1:]))[:, None] + half[:, None] * gl_x[None, :]
        weights = half[:, None] * gl_w[None, :]
        uni = t_uniform[(t_uniform >= a) & (t_uniform < bnd)]
        pts = np.concatenate(([a], nodes.ravel(), uni, edges[1:-1], [bnd]))
        w = np.concatenate(([0.0], weights.ravel(), np.zeros(uni.size + n_panels)))
        kind = np.concatenate(([_START], np.full(nodes.size, _GAUSS), np.full(uni.size, _UNIFORM),
                               np.full(n_panels, _PANEL_EDGE)))
        order = np.argsort(pts, kind="stable")
        out.points.append(pts[order])
        out.weights.append(w[order])
        out.kinds.append(kind[order].astype(int))
    return out


def _orbit_states(z: NDArray[np.float64], props: list[NDArray[np.float64]]) -> NDArray[np.float64]:
    """The (scaled) state at every march point, carried from the fixed point ``z`` by the hops.

    A segment's first point repeats the previous segment's last one (same state, other side of the
    jump), so each segment contributes len(pts) states from len(pts) - 1 hops.
    """
    n = z.size
    states = np.empty((sum(len(P_seg) for P_seg in props) + len(props), n + 1))
    zt, row = np.append(z, 1.0), 0
    for P_seg in props:
        states[row] = zt
        row += 1
        for P in P_seg:
            zt = P @ zt
            states[row] = zt
            row += 1
    if not np.all(np.isfinite(states)):
        raise RuntimeError("periodic solver produced non-finite states; check the parameters")
    return states[:, :n]


def _steady_state_of(sys_: GearSystem, march: _MarchPoints, Z: NDArray[np.float64], n_harmonics: int,
                     multipliers: NDArray[np.complex128]) -> SteadyState:
    """Accelerations, mesh force, harmonics (Gauss quadrature) and peak of the orbit Z at the march points."""
    T = sys_.mesh_period
    pts, wts, kind = (np.concatenate(x) for x in (march.points, march.weights, march.kinds))
    last = np.zeros(pts.size, dtype=bool)
    last[np.cumsum([q.size for q in march.points]) - 1] = True
    segs = sys_.segments_reduced
    seg_of = np.repeat(np.arange(len(segs)), [q.size for q in march.points])
    t_local = pts - np.array([sm.segment.t_start for sm in segs])[seg_of]
    A_pts = np.stack([sm.A_start for sm in segs])[seg_of] + t_local[:, None, None] * np.stack([sm.A_rate for sm in segs])[seg_of]
    n_pos = sys_.n_positions(reduced=True)
    acc = np.einsum("nij,nj->ni", A_pts[:, n_pos:, :], Z) + np.stack([sm.b[n_pos:] for sm in segs])[seg_of]
    force = np.einsum("nj,nj->n", np.stack([sm.mesh_row for sm in segs])[seg_of], Z)
    mu = np.array([sm.mu for sm in segs])[seg_of]

    quad = kind == _GAUSS
    k = np.arange(1, n_harmonics + 1)
    phase = np.exp(-2j * math.pi * np.outer(k, pts[quad]) / T)
    harmonics = (phase * wts[quad][None, :]) @ acc[quad] / T  # (n_harmonics, 6)
    # One-sided limits at the segments' ends and panel edges belong to the peak.
    edges = (kind == _START) | (kind == _PANEL_EDGE) | last
    uni = np.flatnonzero(kind == _UNIFORM)
    acc_uniform = acc[uni].T
    return SteadyState(
        params=sys_.params,
        t=pts[uni],
        state=Z[uni],
        acceleration=acc_uniform,
        mesh_force=force[uni],
        friction_force=mu[uni] * force[uni],
        harmonics=harmonics.T,
        peak=np.maximum(np.abs(acc[edges]).max(axis=0), np.abs(acc_uniform).max(axis=1)),
        mean_mesh_force=float(np.sum(wts[quad] * force[quad])) / T,
        floquet_multipliers=multipliers,
    )
