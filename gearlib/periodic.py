"""Exact periodic steady state of the linear time-periodic model (Floquet / monodromy method).

With the mesh position taken from the nominal rotation, z' = A(t) z + b with A(t + T) = A(t), T the
mesh period. Over one period the solution map is affine, z(T) = Phi z(0) + c, where Phi is the
monodromy matrix. The steady state is the fixed point z0 = (I - Phi)^-1 c; it exists and attracts
every transient if all Floquet multipliers (eigenvalues of Phi) lie inside the unit circle
(Vaishya & Singh 2001). The rigid-body rotation is not a problem: the reduced state of
:mod:`gearlib.equations` has no neutral mode, and the motor law damps the remaining speed mode.

The period is broken at the switching instants (start/end of double contact, pitch-point crossings).
Inside each smooth segment A(t) is affine in t, and the state is carried across short hops by the
fourth-order Magnus propagator exp(h A_mid + h^3/12 [A_rate, A_mid]) of the augmented matrix
[[A, b], [0, 0]] (exact for constant A; the commutator term captures the friction arms' drift).
Harmonic amplitudes are integrated segment by segment with Gauss-Legendre quadrature, so the jumps
of the acceleration at the switching instants cost no accuracy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .equations import DOF_NAMES
from .parameters import GearParameters
from .system import gear_system

__all__ = ["SteadyState", "ParametricInstabilityError", "periodic_steady_state"]

N_REDUCED = 11


class ParametricInstabilityError(RuntimeError):
    """A Floquet multiplier lies on or outside the unit circle: no stable periodic response exists."""


@dataclass(frozen=True)
class SteadyState:
    """Periodic steady-state response over one mesh period.

    Attributes
    ----------
    params : parameters it was computed from.
    t : uniform sample times over one period [0, T), s.
    state : reduced state at ``t``, shape (n_t, 11) (see :class:`gearlib.system.GearSystem`).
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

    def harmonic_amplitudes(self, dof: str, orders: int = 3) -> NDArray[np.float64]:
        """Single-sided amplitudes 2 |c_k| at k GMF, k = 1..orders, of a DOF's acceleration."""
        return 2.0 * np.abs(self.harmonics[DOF_NAMES.index(dof), :orders])

    def peak_of(self, dof: str) -> float:
        """max |a| of a DOF's acceleration over the period."""
        return float(self.peak[DOF_NAMES.index(dof)])


def _magnus_hops(
    A_mid: NDArray[np.float64], A_rate: NDArray[np.float64], b: NDArray[np.float64], h: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Augmented Magnus-4 propagators for a batch of hops (shape (n, 12, 12))."""
    from scipy.linalg import expm

    n = A_mid.shape[-1]
    comm = A_rate @ A_mid - A_mid @ A_rate
    omega = np.zeros((len(h), n + 1, n + 1))
    omega[:, :n, :n] = h[:, None, None] * A_mid + (h[:, None, None] ** 3 / 12.0) * comm
    omega[:, :n, n] = h[:, None] * b
    return expm(omega)


def periodic_steady_state(
    p: GearParameters,
    *,
    samples_per_period: int = 128,
    n_harmonics: int = 10,
    gauss_points: int = 4,
    max_hop_fraction: float = 1.0 / 64.0,
    check_stability: bool = True,
) -> SteadyState:
    """Compute the exact periodic steady state for a parameter set.

    Parameters
    ----------
    p : GearParameters
    samples_per_period : int
        Uniform samples of the returned time series (for plots and the peak).
    n_harmonics : int
        Number of mesh harmonics whose Fourier coefficients are integrated.
    gauss_points : int
        Gauss-Legendre points per quadrature panel.
    max_hop_fraction : float
        Longest Magnus hop as a fraction of the mesh period.
    check_stability : bool
        Raise :class:`ParametricInstabilityError` if a Floquet multiplier has modulus >= 1.

    Raises
    ------
    ValueError
        ``k_fb = 0`` (free rigid-body rotation: no steady state) or a bad numerical setting.
    ParametricInstabilityError
        The periodic solution is unstable (parametric resonance).
    """
    if p.k_fb <= 0.0:
        raise ValueError("k_fb=0: without the motor's speed feedback the rotation is free and no "
                         "periodic steady state exists; valid range for steady states is (0, inf)")
    for name, val, lo in (("samples_per_period", samples_per_period, 4), ("n_harmonics", n_harmonics, 1),
                          ("gauss_points", gauss_points, 1)):
        if not isinstance(val, int) or val < lo:
            raise ValueError(f"{name}={val!r} is invalid: must be an integer >= {lo}")
    if not 0.0 < max_hop_fraction <= 0.5:
        raise ValueError(f"max_hop_fraction={max_hop_fraction!r} is out of range: valid range is (0, 0.5]")

    sys_ = gear_system(p)
    T = sys_.mesh_period
    gl_x, gl_w = np.polynomial.legendre.leggauss(gauss_points)
    t_uniform = np.arange(samples_per_period) * (T / samples_per_period)

    # March points of every segment: its start, Gauss nodes of each panel, uniform samples, its end.
    seg_points, seg_weights, seg_kind = [], [], []
    for sm in sys_.segments_reduced:
        a, bnd = sm.segment.t_start, sm.segment.t_end
        n_panels = max(1, math.ceil((bnd - a) / (max_hop_fraction * T) - 1e-9))
        edges = np.linspace(a, bnd, n_panels + 1)
        half = 0.5 * np.diff(edges)
        nodes = (0.5 * (edges[:-1] + edges[1:]))[:, None] + half[:, None] * gl_x[None, :]
        weights = half[:, None] * gl_w[None, :]
        uni = t_uniform[(t_uniform >= a) & (t_uniform < bnd)]
        pts = np.concatenate(([a], nodes.ravel(), uni, edges[1:-1], [bnd]))
        w = np.concatenate(([0.0], weights.ravel(), np.zeros(uni.size + n_panels)))
        kind = np.concatenate(([0], np.ones(nodes.size), 2 * np.ones(uni.size), 3 * np.ones(n_panels)))
        order = np.argsort(pts, kind="stable")
        seg_points.append(pts[order])
        seg_weights.append(w[order])
        seg_kind.append(kind[order].astype(int))

    # Similarity scaling: positions in units of the static deflection, rates in units of it times the
    # mesh angular frequency, so that the matrix exponentials see well-balanced entries.
    g = sys_.geometry
    L = p.T_g / g.r_bg / (g.contact_ratio * p.k_pair)
    W = 2.0 * math.pi * g.gmf_hz
    scale = np.array([L] * 5 + [L * W / g.r_bp, L * W / g.r_bg] + [L * W] * 4)
    S, Sinv = np.diag(scale), np.diag(1.0 / scale)

    props = []
    for sm, pts in zip(sys_.segments_reduced, seg_points):
        h = np.diff(pts)
        mids = 0.5 * (pts[:-1] + pts[1:])
        A_mid = np.stack([Sinv @ sm.A(m) @ S for m in mids])
        props.append(_magnus_hops(A_mid, Sinv @ sm.A_rate @ S, sm.b / scale, h))

    monodromy = np.eye(N_REDUCED + 1)
    for P_seg in props:
        for P in P_seg:
            monodromy = P @ monodromy
    Phi, c = monodromy[:N_REDUCED, :N_REDUCED], monodromy[:N_REDUCED, N_REDUCED]
    multipliers = np.linalg.eigvals(Phi)
    multipliers = multipliers[np.argsort(-np.abs(multipliers))]
    if check_stability and np.abs(multipliers[0]) >= 1.0 - 1e-9:
        raise ParametricInstabilityError(
            f"parametric instability: largest Floquet multiplier |lambda| = {abs(multipliers[0]):.6f} >= 1; "
            "no stable periodic response for these parameters"
        )
    z = np.linalg.solve(np.eye(N_REDUCED) - Phi, c)

    acc_q, t_q, w_q = [], [], []
    samples: dict[int, NDArray[np.float64]] = {}
    acc_s: dict[int, NDArray[np.float64]] = {}
    force_s: dict[int, float] = {}
    fric_s: dict[int, float] = {}
    edge_peaks = np.zeros(6)
    force_integral = 0.0
    zt = np.append(z, 1.0)
    for sm, pts, wts, kind, P_seg in zip(sys_.segments_reduced, seg_points, seg_weights, seg_kind, props):
        states = [zt]
        for P in P_seg:
            states.append(P @ states[-1])
        Z = np.stack(states)[:, :N_REDUCED] * scale  # back to SI
        A_pts = sm.A_start[None] + (pts - sm.segment.t_start)[:, None, None] * sm.A_rate[None]
        acc = np.einsum("nij,nj->ni", A_pts, Z)[:, 5:] + sm.b[5:]
        force = Z @ sm.mesh_row
        quad = kind == 1
        acc_q.append(acc[quad])
        t_q.append(pts[quad])
        w_q.append(wts[quad])
        force_integral += float(np.sum(wts[quad] * force[quad]))
        # One-sided limits at the segment's ends and panel edges belong to the peak.
        edges = (kind == 0) | (kind == 3) | (np.arange(pts.size) == pts.size - 1)
        edge_peaks = np.maximum(edge_peaks, np.abs(acc[edges]).max(axis=0))
        for idx in np.flatnonzero(kind == 2):
            key = int(round(pts[idx] / (T / samples_per_period)))
            samples[key], acc_s[key] = Z[idx], acc[idx]
            force_s[key], fric_s[key] = float(force[idx]), sm.mu * float(force[idx])
        zt = states[-1]

    if not np.all(np.isfinite(zt)):
        raise RuntimeError("periodic solver produced non-finite states; check the parameters")
    acc_q_arr, t_q_arr, w_q_arr = np.concatenate(acc_q), np.concatenate(t_q), np.concatenate(w_q)
    k = np.arange(1, n_harmonics + 1)
    phase = np.exp(-2j * math.pi * np.outer(k, t_q_arr) / T)
    harmonics = (phase * w_q_arr[None, :]) @ acc_q_arr / T  # (n_harmonics, 6)

    keys = sorted(samples)
    acc_uniform = np.stack([acc_s[i] for i in keys]).T
    return SteadyState(
        params=p,
        t=t_uniform[keys],
        state=np.stack([samples[i] for i in keys]),
        acceleration=acc_uniform,
        mesh_force=np.array([force_s[i] for i in keys]),
        friction_force=np.array([fric_s[i] for i in keys]),
        harmonics=harmonics.T,
        peak=np.maximum(edge_peaks, np.abs(acc_uniform).max(axis=1)),
        mean_mesh_force=force_integral / T,
        floquet_multipliers=multipliers,
    )
