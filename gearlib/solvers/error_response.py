"""The steady state of a mesh excited by manufacturing errors: the hunting period, R gear pairs at once.

The errors of a pair as made (:mod:`gearlib.model.manufacturing`) repeat with the hunting period, the
mesh's classes with the pinion revolution (:mod:`gearlib.model.revolution_mesh`). Each class's period is
propagated once with the error shapes as inputs (:func:`gearlib.solvers.period_maps.class_maps`); the
periods are then a march of the states of all realisations at once, and the time-synchronous average
is taken of the period states before the outputs are formed.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import NDArray

from ..model.manufacturing import ManufacturingErrors, error_amplitudes, hunting_period
from ..model.parameters import GearParameters
from ..model.revolution_mesh import RevolutionMesh
from ..model.system import Model, gear_system
from .period_maps import ClassMaps, PropagatorCache, SolverSettings, check_settings, class_maps
from .periodic import ParametricInstabilityError, is_stable
from .revolution import as_revolution_mesh

__all__ = ["ErrorSteadyState", "error_steady_state", "ERROR_OUTPUTS"]


#: Outputs of :func:`error_steady_state`: the six accelerations and the transmission error.
ERROR_OUTPUTS = ("theta_p", "theta_g", "y_p", "y_g", "x_p", "x_g", "transmission_error")


@dataclass(frozen=True)
class ErrorSteadyState:
    """The steady state of a mesh excited by manufacturing errors, as a pinion-synchronous record.

    Attributes
    ----------
    params, mesh : what was solved (the mesh's classes repeat every pinion revolution).
    warm_up_revolutions : revolutions marched from rest before t = 0 (their transient is below
        rho^L <= 1e-16 at t = 0), or 0 where the fixed point over the hunting period was solved.
    errors : the R realisations of the errors.
    n_revolutions : pinion revolutions averaged (or recorded).
    samples_per_period : uniform samples per mesh period (z_p times that per revolution).
    averages : output name -> its time-synchronous average over ``n_revolutions`` consecutive
        revolutions of the steady state, shape (R, z_p samples_per_period); accelerations in m/s^2
        (rad/s^2 for the angles), the transmission error r_bp phi_p - r_bg phi_g in m.
    records : output name -> the whole record over those revolutions, shape (R, n_revolutions z_p
        samples_per_period), if asked for (``records=True``), else empty.
    spectral_radius : largest Floquet multiplier modulus of the revolution.
    """

    params: GearParameters
    mesh: RevolutionMesh
    errors: ManufacturingErrors
    n_revolutions: int
    samples_per_period: int
    averages: Mapping[str, NDArray[np.float64]]
    records: Mapping[str, NDArray[np.float64]]
    spectral_radius: float
    warm_up_revolutions: int

    @property
    def samples_per_revolution(self) -> int:
        return self.params.z_p * self.samples_per_period


def _output_maps(maps: ClassMaps, n_pos: int, outputs: tuple[str, ...]) -> NDArray[np.float64]:
    """(n_uniform, n_out, n_a): the outputs at the uniform samples from the period's augmented state."""
    uni = maps.uniform
    rows = []
    for name in outputs:
        if name == "transmission_error":
            rows.append(maps.state[:, 0, :])  # reduced position 0: s = r_bp phi_p - r_bg phi_g
        else:
            rows.append(maps.acceleration[uni, ERROR_OUTPUTS.index(name), :])
    return np.stack(rows, axis=1)


def _outputs(out_maps: Mapping[int, NDArray[np.float64]], kinds: NDArray[np.int_], aug: NDArray[np.float64],
             n_out: int, spp: int) -> NDArray[np.float64]:
    """The outputs over consecutive periods from each period's augmented state ``aug`` (n_periods, n_a, R),
    shape (n_out, R, n_periods spp)."""
    n_periods, n_a, R = aug.shape
    out = np.empty((n_out, R, n_periods, spp))
    for k, M in out_maps.items():
        J = np.flatnonzero(kinds == k)
        # (spp n_out, n_a) @ (n_a, |J| R): one product per class
        vals = (M.reshape(-1, n_a) @ aug[J].transpose(1, 0, 2).reshape(n_a, -1)).reshape(spp, n_out, J.size, R)
        out[:, :, J, :] = vals.transpose(1, 3, 2, 0)
    return out.reshape(n_out, R, n_periods * spp)


def _revolution_step(Phi: Mapping[int, NDArray[np.float64]], c: Mapping[int, NDArray[np.float64]],
                     G: Mapping[int, NDArray[np.float64]], classes: NDArray[np.int_]):
    """The map of a whole revolution, w -> Psi w + d + B u, for the period classes of one revolution
    (``classes``, in order) and its error amplitudes u stacked as (z 6, R): Psi the product of the
    periods' monodromies (the revolution's monodromy), and d, B what each period's forcing c_k + G_k u_j
    becomes at the revolution's end (the later periods' monodromies applied to it). Returns (Psi, step)."""
    n = next(iter(Phi.values())).shape[0]
    A = np.eye(n)
    d = np.zeros(n)
    blocks = [np.empty(0)] * len(classes)
    for jj in range(len(classes) - 1, -1, -1):
        k = int(classes[jj])
        blocks[jj] = A @ G[k]
        d += A @ c[k]
        A = A @ Phi[k]
    Psi, B = A, np.concatenate(blocks, axis=1)  # (n, n), (n, z 6)

    def step(w: NDArray[np.float64], u: NDArray[np.float64]) -> NDArray[np.float64]:
        # einsum, not @: a threaded BLAS wakes its threads for each of these small products, and on a
        # 2-core machine that cost 20 times the product itself (benchmarks/README.md)
        return np.einsum("ij,jr->ir", Psi, w) + d[:, None] + np.einsum("ij,jr->ir", B, u)

    return Psi, step


def error_steady_state(
    model: RevolutionMesh | Model,
    errors: ManufacturingErrors,
    *,
    n_revolutions: int = 10,
    outputs: Iterable[str] = ("y_p", "x_p", "y_g", "x_g", "transmission_error"),
    records: bool = False,
    panels_per_period: int = 16,
    gauss_points: int = 6,
    samples_per_period: int = 32,
    cache: PropagatorCache | None = None,
) -> ErrorSteadyState:
    """The exact steady state of a mesh excited by the manufacturing errors of R gear pairs at once.

    The errors repeat with the hunting period (:func:`gearlib.model.manufacturing.hunting_period`, z_p
    z_g mesh periods when the teeth numbers have no common factor), the mesh's classes with the
    pinion revolution; the steady state is periodic with the hunting period. Each class's period is
    propagated once with the error shapes as inputs (:func:`gearlib.solvers.period_maps.class_maps`); the periods are then a march
    of the 11 states of all realisations at once. The periodic fixed point at t = 0 is reached by a
    march from rest over the L revolutions before it, L the smallest with rho^L <= 1e-16 (rho the
    revolution's largest Floquet multiplier: what is left of the start is below round-off); where L
    revolutions would exceed the hunting period, it solves (I - Phi_H) z_0 = z_H(0) over the hunting
    period instead.

    The time-synchronous average over ``n_revolutions`` pinion revolutions is linear in the states, so
    it is taken of each period's augmented state before the outputs are formed (exact, and
    ``n_revolutions`` times cheaper than averaging a record). Revolutions are counted from t = 0 of the
    steady state; past the hunting period they repeat.

    Raises
    ------
    ValueError
        A bad setting or output name, or errors of another tooth count.
    ParametricInstabilityError
        The periodic solution is unstable.
    """
    mesh = as_revolution_mesh(model)
    p = mesh.params
    outs = tuple(outputs)
    bad = [o for o in outs if o not in ERROR_OUTPUTS]
    if not outs or bad:
        raise ValueError(f"outputs={outs!r} is invalid: names from {', '.join(ERROR_OUTPUTS)}")
    if not isinstance(n_revolutions, (int, np.integer)) or isinstance(n_revolutions, bool) or n_revolutions < 1:
        raise ValueError(f"n_revolutions={n_revolutions!r} is invalid: an integer >= 1")
    if not isinstance(errors, ManufacturingErrors) or errors.pinion_pitch.shape[1] != p.z_p \
            or errors.gear_pitch.shape[1] != p.z_g:
        raise ValueError(f"errors must be ManufacturingErrors of a pinion with z_p = {p.z_p} and a gear with "
                         f"z_g = {p.z_g} teeth (gearlib.manufacturing_errors)")
    s = SolverSettings(panels_per_period, gauss_points, samples_per_period, 1)
    check_settings(p, s)
    s = SolverSettings(*(int(getattr(s, f.name)) for f in fields(SolverSettings)))
    sys_ = gear_system(p)
    cache = PropagatorCache() if cache is None else cache
    used = sorted(set(mesh.period_class))
    maps = {k: cache.get((p, s, mesh.classes[k], "errors"),
                         lambda k=k: class_maps(sys_, mesh.classes[k], s, with_errors=True)) for k in used}
    n = sys_.forcing(reduced=True).size
    z, H = p.z_p, hunting_period(p)
    R = errors.n_realisations
    Phi = {k: m.monodromy[:n, :n] for k, m in maps.items()}
    c = {k: m.monodromy[:n, n] for k, m in maps.items()}
    G = {k: m.monodromy[:n, n + 1:] for k, m in maps.items()}

    classes = np.asarray(mesh.period_class)
    revolution, step = _revolution_step(Phi, c, G, classes[:z])
    rho = float(np.abs(np.linalg.eigvals(revolution)).max())
    if not is_stable(rho):
        raise ParametricInstabilityError(f"parametric instability: largest Floquet multiplier of the revolution "
                                         f"|lambda| = {rho:.6f} >= 1; no stable periodic response for this mesh")
    N = int(n_revolutions)
    # The fixed point at t = 0. A transient shrinks by rho per revolution, so a march from rest over
    # the L revolutions before t = 0 (the errors wrap with the hunting period) leaves rho^L of it:
    # below round-off once rho^L <= 1e-16. Where that would take longer than a hunting period, the
    # hunting period's monodromy gives the fixed point instead.
    L = math.ceil(math.log(1e-16) / math.log(rho)) if rho > 0.0 else 1
    start = -L * z if L * z < H else 0
    # Past the hunting period the revolutions repeat, so an average over more of them is a weighted
    # average over one hunting period's: only M revolutions are marched (all N for the records).
    M = N if records else min(N, H // z)
    weights = np.bincount(np.arange(N) % (H // z), minlength=M)[:M] / N
    # the periods marched: the warm-up and the window, or (fixed point) the hunting period and the window
    periods = np.arange(start, M * z if start < 0 else max(M * z, H))
    u_all = error_amplitudes(p, errors, periods)  # (n_periods, 6, R)
    first = -start

    def revolution_inputs(r: int) -> NDArray[np.float64]:
        """The error amplitudes of revolution r (0: the one from t = 0) as one (z 6, R) block."""
        i = first + r * z
        return u_all[i:i + z].reshape(-1, R)

    w = np.zeros((n, R))
    if start == 0:  # march the hunting period once, then solve for the fixed point
        for r in range(H // z):
            w = step(w, revolution_inputs(r))
        w = np.linalg.solve(np.eye(n) - np.linalg.matrix_power(revolution, H // z), w)
    else:
        for r in range(-L, 0):
            w = step(w, revolution_inputs(r))

    n_pos = sys_.n_positions(reduced=True)
    out_maps = {k: _output_maps(m, n_pos, outs) for k, m in maps.items()}
    spp = s.samples_per_period

    def period_step(k: int, w: NDArray[np.float64], u: NDArray[np.float64]) -> NDArray[np.float64]:
        return Phi[k] @ w + c[k][:, None] + G[k] @ u

    window = slice(first, first + M * z)
    mean_u = np.tensordot(weights, u_all[window].reshape(M, z, -1, R), axes=1)  # (z, 6, R)
    rec = None
    if records:  # every period's state, for the record
        kind = classes[periods % z]
        states = np.empty((M * z, n, R))  # the state at the start of each period of the window
        for j in range(M * z):
            states[j] = w
            w = period_step(kind[first + j], w, u_all[first + j])
        mean_states = np.tensordot(weights, states.reshape(M, z, n, R), axes=1)
        aug = np.concatenate((states, np.ones((M * z, 1, R)), u_all[window]), axis=1)
        rec = _outputs(out_maps, kind[window], aug, len(outs), spp)
    else:
        # The average of the states at a revolution's period starts obeys the period recursion itself,
        # forced by the averaged errors: so the revolutions are marched whole (one product each) and
        # one mean revolution period by period.
        start_mean = np.zeros((n, R))
        for r in range(M):
            start_mean += weights[r] * w
            w = step(w, revolution_inputs(r))
        mean_states = np.empty((z, n, R))
        m = start_mean
        for jj in range(z):
            mean_states[jj] = m
            m = period_step(classes[jj], m, mean_u[jj])
    # the augmented state (z, 1, u) of each period, averaged over the revolutions
    mean_w = np.concatenate((mean_states, np.ones((z, 1, R)), mean_u), axis=1)
    avg = _outputs(out_maps, classes, mean_w, len(outs), spp)
    return ErrorSteadyState(p, mesh, errors, N, spp, dict(zip(outs, avg)),
                            dict(zip(outs, rec)) if rec is not None else {}, rho, first // z)
