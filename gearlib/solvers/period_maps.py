"""The propagators of one period class of a revolution mesh, and the cache that sweeps share.

The step the revolution solvers (:mod:`gearlib.solvers.revolution`, :mod:`gearlib.solvers.error_response`)
have in common: a class's period split at its breakpoints into smooth pieces, each into equal quadrature
panels with Gauss-Legendre nodes, and the state carried from point to point by the fourth-order Magnus
propagator of the augmented system [[A, b], [0, 0]],

    Omega = h/2 (A1 + A2) + sqrt(3) h^2 / 12 [A2, A1],   A1,2 = A(t_mid -/+ h / (2 sqrt 3)),

in the similarity-scaled state of :meth:`GearSystem.state_scale`. :func:`class_maps` returns, once per
class, the maps from the period's initial state to its accelerations, state samples, mesh force and
Fourier integrals (:class:`ClassMaps`); :class:`PropagatorCache` keeps them between solves, keyed on
the parameters, the settings and the class (see *Sweeps* in :mod:`gearlib.solvers.revolution`).
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Callable, Hashable
from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import NDArray

from ..model.manufacturing import ErrorLoads, error_loads
from ..model.parameters import GearParameters
from ..model.revolution_mesh import ONE_SIDED_OFFSET, PeriodClass
from ..model.system import GearSystem, MeshCoefficients
from .periodic import _GAUSS, _PANEL_EDGE, _START, _UNIFORM, _march_points

__all__ = ["PropagatorCache", "ClassMaps", "SolverSettings", "class_maps", "check_settings", "magnus_propagators",
           "DEFAULT_MESH_HARMONICS"]

#: Default number of shaft orders integrated, per tooth of the pinion (10 mesh harmonics).
DEFAULT_MESH_HARMONICS = 10


@dataclass(frozen=True)
class ClassMaps:
    """What one period of a class does, as linear maps of the period's initial (scaled, augmented) state.

    Shapes: n_pts march points of the period (concatenated over the pieces; a piece's first point
    repeats the previous piece's last time, from the other side of the jump), n = 11 states, the
    augmented initial state w = (z_scaled, 1) has n + 1 entries.
    """

    times: NDArray[np.float64]        # (n_pts,) local times
    kinds: NDArray[np.int_]           # (n_pts,) _START, _GAUSS, _UNIFORM, _PANEL_EDGE
    piece_end: NDArray[np.bool_]      # (n_pts,) last point of a piece
    monodromy: NDArray[np.float64]    # (n+1, n+1) augmented, scaled
    acceleration: NDArray[np.float64]  # (n_pts, 6, n+1): SI accelerations at the points
    state: NDArray[np.float64]        # (n_uniform, n, n+1): SI state at the uniform samples
    mesh_force: NDArray[np.float64]   # (n_pts, n+1)
    mu: NDArray[np.float64]           # (n_pts,)
    fourier: NDArray[np.complex128]   # (n_orders, 6, n+1): sum_nodes w exp(-2 pi i m tau / T_rev) acceleration
    mean_force: NDArray[np.float64]   # (n+1,): sum_nodes w mesh_force

    @property
    def uniform(self) -> NDArray[np.int_]:
        return np.flatnonzero(self.kinds == _UNIFORM)

    @property
    def edges(self) -> NDArray[np.bool_]:
        """Points whose one-sided values belong to the peak (piece ends, panel edges)."""
        return (self.kinds == _START) | (self.kinds == _PANEL_EDGE) | self.piece_end


@dataclass(frozen=True)
class SolverSettings:
    panels_per_period: int
    gauss_points: int
    samples_per_period: int
    n_orders: int


class PropagatorCache:
    """Per-class propagators and maps shared between solves (see the module docstring, *Sweeps*).

    Keyed on (parameters, settings, class); holds at most ``maxsize`` classes, dropping the least
    recently used. ``hits`` and ``misses`` count look-ups.
    """

    def __init__(self, maxsize: int = 256) -> None:
        if not isinstance(maxsize, int) or isinstance(maxsize, bool) or maxsize < 1:
            raise ValueError(f"maxsize={maxsize!r} is invalid: must be an integer >= 1")
        self.maxsize = maxsize
        self.hits = 0
        self.misses = 0
        self._data: OrderedDict[Hashable, ClassMaps] = OrderedDict()

    def __len__(self) -> int:
        return len(self._data)

    def clear(self) -> None:
        self._data.clear()
        self.hits = self.misses = 0

    def get(self, key: Hashable, build: Callable[[], ClassMaps]) -> ClassMaps:
        if key in self._data:
            self.hits += 1
            self._data.move_to_end(key)
            return self._data[key]
        self.misses += 1
        value = build()
        self._data[key] = value
        if len(self._data) > self.maxsize:
            self._data.popitem(last=False)
        return value


def _march(T: float, edges: NDArray[np.float64], s: SolverSettings):
    return _march_points(T, zip(edges[:-1], edges[1:]), s.samples_per_period, s.gauss_points, 1.0 / s.panels_per_period)


def magnus_propagators(A1: NDArray[np.float64], A2: NDArray[np.float64], b: NDArray[np.float64],
                        h: NDArray[np.float64], B1: NDArray[np.float64] | None = None,
                        B2: NDArray[np.float64] | None = None) -> NDArray[np.float64]:
    """Fourth-order Magnus propagators of the augmented system [[A, b, B], [0, 0, 0]] over hops of length
    h, from A (and the input columns B, if any) at the two Gauss points of each hop (scaled matrices),
    shape (n_hops, n+1+n_u, n+1+n_u)."""
    from scipy.linalg import expm

    n = b.size
    n_u = 0 if B1 is None else B1.shape[-1]
    aug1 = np.zeros((h.size, n + 1 + n_u, n + 1 + n_u))
    aug1[:, :n, :n] = A1
    aug1[:, :n, n] = b
    aug2 = aug1.copy()
    aug2[:, :n, :n] = A2
    if B1 is not None and B2 is not None:
        aug1[:, :n, n + 1:] = B1
        aug2[:, :n, n + 1:] = B2
    comm = aug2 @ aug1 - aug1 @ aug2  # [A2, A1] of the augmented matrices: includes (A2 - A1) b
    omega = (0.5 * h)[:, None, None] * (aug1 + aug2) + (math.sqrt(3.0) / 12.0 * h**2)[:, None, None] * comm
    return expm(omega)


def _error_inputs(sys_: GearSystem, loads: ErrorLoads) -> NDArray[np.float64]:
    """Input columns of the error shapes, shape (n_tau, n, n_u): a transmission error e = sum_b u_b
    basis_b(tau) takes its load (:func:`gearlib.model.manufacturing.error_loads`) from the mesh force,
    and the friction loads that ride on that load with it (the derived load vectors, per newton and
    per unit factor)."""
    unit = sys_.mesh_excitation()
    vectors = sys_.friction_load_vectors()
    h = unit[None, None, :] + sum(getattr(loads, k)[:, :, None] * v[None, None, :] for k, v in
                                  (("mu", vectors["mu"]), ("arm_p", vectors["a_p"]), ("arm_g", vectors["a_g"])))
    # h: (n_u, n_tau, n); the input of shape b is -k_b(tau) h_b(tau)
    return -(loads.stiffness[:, :, None] * h).transpose(1, 2, 0)


def _pair_stiffness(cls: PeriodClass, tau: NDArray[np.float64]) -> NDArray[np.float64] | None:
    """The pairs' own stiffnesses of a class whose coefficient function gives them (a cracked mesh's),
    else None (the pairs in contact share K_m equally)."""
    own = getattr(cls.coefficients, "pair_stiffness", None)
    return None if own is None else np.asarray(own(tau), dtype=float)


def class_maps(sys_: GearSystem, cls: PeriodClass, s: SolverSettings, with_errors: bool = False) -> ClassMaps:
    """Propagators of one class's period and the maps from its initial state to every output; with
    ``with_errors``, the augmented state also carries the amplitudes of the error shapes of
    :func:`gearlib.model.manufacturing.error_basis` as inputs (w = (z_scaled, 1, u))."""
    T = sys_.mesh_period
    z_p = sys_.params.z_p
    edges = cls.edges(T)
    march = _march(T, edges, s)
    pts = march.points
    # Times at which the coefficients are evaluated: two Gauss points per hop, then every march point
    # moved just inside its piece (one-sided limits at the piece's ends).
    g = 0.5 / math.sqrt(3.0)
    hop_a = np.concatenate([q[:-1] for q in pts])
    hop_b = np.concatenate([q[1:] for q in pts])
    h = hop_b - hop_a
    mid = 0.5 * (hop_a + hop_b)
    delta = ONE_SIDED_OFFSET * T
    inside = np.concatenate([np.clip(q, a + delta, b - delta) for q, a, b in zip(pts, edges[:-1], edges[1:])])
    live = np.flatnonzero(h > 0.0)  # a sample on a panel edge makes an empty hop (identity)
    n_live = live.size
    tau = np.concatenate((mid[live] - g * h[live], mid[live] + g * h[live], inside))
    coeffs = cls.evaluate(tau)
    A_all = sys_.state_matrices(coeffs, reduced=True)
    A1, A2, A_pts = A_all[:n_live], A_all[n_live:2 * n_live], A_all[2 * n_live:]
    inside_coeffs = MeshCoefficients(*(getattr(coeffs, f.name)[2 * n_live:] for f in fields(MeshCoefficients)))
    rows = sys_.mesh_force_rows(inside_coeffs, reduced=True)

    scale = sys_.state_scale(reduced=True)
    b = sys_.forcing(reduced=True)
    n = b.size
    similarity = (1.0 / scale)[:, None] * scale[None, :]
    if with_errors:
        loads = error_loads(sys_.params, tau, coeffs.K_m, coeffs.mu, coeffs.a_p, coeffs.a_g,
                            _pair_stiffness(cls, tau))
        B_all = _error_inputs(sys_, loads)
        B1, B2, B_pts = B_all[:n_live], B_all[n_live:2 * n_live], B_all[2 * n_live:]
        n_a = n + 1 + B_all.shape[-1]
        P = np.broadcast_to(np.eye(n_a), (h.size, n_a, n_a)).copy()
        P[live] = magnus_propagators(A1 * similarity, A2 * similarity, b / scale, h[live],
                                      B1 / scale[None, :, None], B2 / scale[None, :, None])
    else:
        n_a = n + 1
        P = np.broadcast_to(np.eye(n_a), (h.size, n_a, n_a)).copy()
        P[live] = magnus_propagators(A1 * similarity, A2 * similarity, b / scale, h[live])

    n_pts = inside.size
    cum = np.empty((n_pts, n_a, n_a))
    C, row, hop = np.eye(n_a), 0, 0
    for q in pts:
        cum[row] = C
        row += 1
        for _ in range(q.size - 1):
            C = P[hop] @ C
            hop += 1
            cum[row] = C
            row += 1
    if not np.all(np.isfinite(cum)):
        raise RuntimeError("revolution solver produced non-finite propagators; check the mesh coefficients")

    n_pos = sys_.n_positions(reduced=True)
    X = scale[None, :, None] * cum[:, :n, :]  # SI state at each point from w
    acc = A_pts[:, n_pos:, :] @ X
    acc[:, :, n] += b[n_pos:]
    force = np.einsum("pj,pjm->pm", rows, X)
    if with_errors:
        acc[:, :, n + 1:] += B_pts[:, n_pos:, :]
        force[:, n + 1:] -= loads.stiffness[:, 2 * n_live:].T
    kinds = np.concatenate(march.kinds)
    weights = np.concatenate(march.weights)
    piece_end = np.zeros(n_pts, dtype=bool)
    piece_end[np.cumsum([q.size for q in pts]) - 1] = True

    times = np.concatenate(pts)
    quad = kinds == _GAUSS
    m = np.arange(1, s.n_orders + 1)
    phase = np.exp(-2j * math.pi * np.outer(m, times[quad]) / (z_p * T)) * weights[quad][None, :]
    fourier = (phase @ acc[quad].reshape(int(quad.sum()), -1)).reshape(s.n_orders, *acc.shape[1:])
    return ClassMaps(
        times=times,
        kinds=kinds,
        piece_end=piece_end,
        monodromy=cum[-1],
        acceleration=acc,
        state=X[kinds == _UNIFORM],
        mesh_force=force,
        mu=np.asarray(inside_coeffs.mu, dtype=float),
        fourier=fourier,
        mean_force=weights[quad] @ force[quad],
    )



def check_settings(p: GearParameters, s: SolverSettings) -> None:
    if p.k_fb <= 0.0:
        raise ValueError("k_fb=0: without the motor's speed feedback the rotation is free and no "
                         "periodic steady state exists; valid range for steady states is (0, inf)")
    for name, lo in (("panels_per_period", 1), ("gauss_points", 1), ("samples_per_period", 4), ("n_orders", 1)):
        val = getattr(s, name)
        if not isinstance(val, (int, np.integer)) or isinstance(val, bool) or val < lo:
            raise ValueError(f"{name}={val!r} is invalid: must be an integer >= {lo}")
