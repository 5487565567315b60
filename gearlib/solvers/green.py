"""The periodic Green's function of the frictionless model: how a small periodic load reaches an output.

Without friction the model z' = A(t) z + b has a piecewise-constant, mesh-periodic A(t) (only K_m and
C_m vary, as rectangular waves). An extra load u(t) b_u of the same period -- a friction torque, say
-- adds a periodic response

    e(t) = int_0^T g(t, tau) u(tau) dtau,    g(t, tau) = C(t) Phi(t, tau) (I - Phi(tau + T, tau))^-1 b_u,

for tau < t < tau + T: the response at t to a unit impulse at tau repeated every period (Phi the state
transition matrix, C(t) the output row). :func:`periodic_green_kernel` samples g on the uniform grid
t_k = k T / n of the periodic solver's samples: G[i, j] = g(t_i, t_j), so that
sum_j G[i, j] u(t_j) T / n is the left-point rule of the integral (first order in T / n). The state is
carried from node to node by exact propagators (matrix exponentials, split at the switching
instants), all impulses at once.

The kernel is what :func:`gearlib.studies.forensics.friction_bound` uses to bound, without solving
the model with friction, how much friction can change the response.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.system import Model, as_system

__all__ = ["PeriodicGreenKernel", "periodic_green_kernel"]


@dataclass(frozen=True)
class PeriodicGreenKernel:
    """The periodic Green's function g(t_i, t_j) of a mesh-periodic system for named inputs and outputs.

    Attributes
    ----------
    t : nodes k T / n, s, shape (n,).
    weight : quadrature weight T / n of each node, s.
    kernels : ``kernels[output][input]``, shape (n, n): the output at t_i per unit load (per unit of
        the input's factor, e.g. per N m of a torque) applied as an impulse at t_j, per second.
    """

    t: NDArray[np.float64]
    weight: float
    kernels: Mapping[str, Mapping[str, NDArray[np.float64]]]

    def response(self, output: str, loads: Mapping[str, ArrayLike]) -> NDArray[np.float64]:
        """The periodic response of ``output`` at the nodes to periodic loads sampled at the nodes
        (``{input name: samples}``): sum over inputs of sum_j G[i, j] u(t_j) T / n."""
        total = np.zeros(self.t.size)
        for name, u in loads.items():
            total += self.kernels[output][name] @ np.asarray(u, dtype=float) * self.weight
        return total

    def gain(self, output: str, loads: Mapping[str, ArrayLike]) -> NDArray[np.float64]:
        """The worst-case response: sum over inputs of sum_j |G[i, j]| |u(t_j)| T / n, at each node.

        Any load v with |v(t)| <= |u(t)| for every t gives a response at most this large (up to the
        quadrature error)."""
        total = np.zeros(self.t.size)
        for name, u in loads.items():
            total += np.abs(self.kernels[output][name]) @ np.abs(np.asarray(u, dtype=float)) * self.weight
        return total


def _propagators(sys_, t: NDArray[np.float64]) -> NDArray[np.float64]:  # type: ignore[no-untyped-def]
    """Exact state transition matrices from each node to the next, shape (n, n_states, n_states)."""
    from scipy.linalg import expm

    T = sys_.mesh_period
    edges = np.append(t, T)
    starts = [s.segment.t_start for s in sys_.segments_reduced] + [T]
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        cuts = [a] + [c for c in starts if a < c < b] + [b]
        P = np.eye(sys_.segments_reduced[0].A_start.shape[0])
        for c0, c1 in zip(cuts[:-1], cuts[1:]):
            seg, _ = sys_.segment_at(0.5 * (c0 + c1))
            P = expm(seg.A_start * (c1 - c0)) @ P
        out.append(P)
    return np.array(out)


def periodic_green_kernel(
    model: Model,
    inputs: Mapping[str, ArrayLike],
    outputs: Mapping[str, ArrayLike],
    n: int = 512,
) -> PeriodicGreenKernel:
    """Sample the periodic Green's function of a model whose state matrix is piecewise constant.

    Parameters
    ----------
    model : GearSystem or GearParameters
        A model without friction (``mu0 = 0``): friction makes A(t) vary inside a segment.
    inputs : {name: vector}
        Constant input vectors b_u of the reduced state (11 entries): the load per unit of its factor.
    outputs : {name: rows}
        Output rows C(t_k) at the n nodes, shape (n, 11) (or one row, used at every node).
    n : int
        Nodes per mesh period (at least 8).

    Raises
    ------
    ValueError
        A state matrix that varies inside a segment, a bad ``n``, or inputs and outputs of the wrong size.
    """
    sys_ = as_system(model)
    if not isinstance(n, int) or n < 8:
        raise ValueError(f"n={n!r} is invalid: must be an integer >= 8 (nodes per mesh period)")
    if any(np.any(s.A_rate != 0.0) for s in sys_.segments_reduced):
        raise ValueError("the Green kernel needs a piecewise-constant state matrix: use the model without "
                         "friction (mu0 = 0)")
    m = sys_.segments_reduced[0].A_start.shape[0]
    T = sys_.mesh_period
    t = np.arange(n) * T / n
    B = {k: np.asarray(v, dtype=float).reshape(-1) for k, v in inputs.items()}
    C = {k: np.broadcast_to(np.asarray(v, dtype=float), (n, m)) for k, v in outputs.items()}
    if any(v.size != m for v in B.values()):
        raise ValueError(f"every input must be a vector of the reduced state ({m} entries)")
    P = _propagators(sys_, t)
    monodromy = np.eye(m)
    for Pk in P:
        monodromy = Pk @ monodromy
    kernels: dict[str, dict[str, NDArray[np.float64]]] = {o: {} for o in C}
    for name, b in B.items():
        # Pass 1: every impulse, at its node, carried to the end of the period: Phi(T, t_j) b.
        Z = np.zeros((m, n))
        for k in range(n):
            Z[:, k] += b
            Z = P[k] @ Z
        # The impulses of all earlier periods: the periodic state at t = 0.
        Z = np.linalg.solve(np.eye(m) - monodromy, Z)
        # Pass 2: the periodic response at every node; at its own node an impulse counts half (the
        # impulse at t_k changes only column k, so one product per output serves both sides).
        out = {o: np.empty((n, n)) for o in C}
        for k in range(n):
            for o in C:
                out[o][k] = C[o][k] @ Z
                out[o][k, k] += 0.5 * (C[o][k] @ b)
            Z[:, k] += b
            Z = P[k] @ Z
        for o in C:
            kernels[o][name] = out[o]
    return PeriodicGreenKernel(t=t, weight=T / n, kernels=kernels)
