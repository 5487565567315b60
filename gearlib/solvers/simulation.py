"""Time integration of the equations of motion with ``scipy.integrate.solve_ivp``.

This is the paper's computation (it used MATLAB's ode15s): start from the static equilibrium and
integrate through the transient. The right-hand side jumps at every switching instant, so the
integration is restarted there (:func:`gearlib.model.mesh.switching_times`); between two switches the
system is smooth and the Jacobian is the state matrix itself, which is passed to the stiff solvers.
The full state (all six coordinates and their rates, angles as deviations phi = theta - omega t)
is integrated, so the result holds every degree of freedom.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import ClassVar

import numpy as np
from numpy.typing import NDArray

from ..model.mesh import switching_times
from ..model.parameters import GearParameters
from .response import DofAccess
from ..model.system import GearSystem, Model, as_system

__all__ = ["TimeResponse", "SimulationError", "simulate", "static_equilibrium"]

_METHODS = ("Radau", "BDF", "LSODA", "RK45", "DOP853")


#: Whole mesh periods at the end of a run taken as its steady state when none is given.
STEADY_PERIODS = 20


class SimulationError(RuntimeError):
    """The integrator failed or the response grew without bound."""


@dataclass(frozen=True)
class TimeResponse(DofAccess):
    """Result of :func:`simulate`.

    Attributes
    ----------
    params : parameters it was computed from.
    t : sample times, s (uniform, ``samples_per_period`` per mesh period).
    displacement : (6, n_t) phi_p, phi_g (rad, deviation from the nominal rotation), y_p, y_g, x_p,
        x_g (m), in :data:`gearlib.model.equations.DOF_NAMES` order.
    velocity : (6, n_t) rates, rad/s and m/s.
    acceleration : (6, n_t) accelerations, rad/s^2 and m/s^2.
    mesh_force : (n_t,) N = K_m delta + C_m d(delta)/dt, N.
    friction_force : (n_t,) F_f on the pinion along x, N.
    method, rtol : integrator settings used.
    n_rhs : number of right-hand-side evaluations (cost measure).
    """

    params: GearParameters
    t: NDArray[np.float64]
    displacement: NDArray[np.float64]
    velocity: NDArray[np.float64]
    acceleration: NDArray[np.float64]
    mesh_force: NDArray[np.float64]
    friction_force: NDArray[np.float64]
    method: str
    rtol: float
    n_rhs: int

    #: Harmonics come from FFT bins of the steady window (see :class:`gearlib.solvers.response.Response`).
    exact: ClassVar[bool] = False

    def steady_series(self, dof: str, n_periods: int = 1) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Times (s, from the start of a mesh cycle) and accelerations of the last ``n_periods`` whole
        periods, closed by the first sample after them."""
        sl = self.steady_window(n_periods)
        t = self.t[sl.start:sl.stop + 1]
        T = self.time_base.mesh_period
        return t - T * math.floor(t[0] / T + 1e-9), self.acceleration[self.dof(dof), sl.start:sl.stop + 1]

    def peak_of(self, dof: str, n_periods: int = STEADY_PERIODS) -> float:
        """max |a| of a DOF's acceleration over the last ``n_periods`` whole mesh periods."""
        return float(np.max(np.abs(self.acceleration[self.dof(dof), self.steady_window(n_periods)])))

    def harmonic_amplitudes(self, dof: str, orders: int = 3, n_periods: int = STEADY_PERIODS) -> NDArray[np.float64]:
        """Amplitudes at 1..orders x GMF from the FFT of the last ``n_periods`` whole mesh periods."""
        from .spectra import harmonic_amplitudes

        gmf = self.time_base.gmf_hz
        signal = self.acceleration[self.dof(dof), self.steady_window(n_periods)]
        return harmonic_amplitudes(signal, self.t[1] - self.t[0], gmf, orders)

    def spectrum_lines(self, dof: str, orders: int, n_periods: int = STEADY_PERIODS) -> tuple[NDArray, NDArray]:
        """(frequency Hz, amplitude) of every FFT bin of the last ``n_periods`` whole mesh periods."""
        from .spectra import amplitude_spectrum

        spec = amplitude_spectrum(self.acceleration[self.dof(dof), self.steady_window(n_periods)], self.t[1] - self.t[0])
        return spec.frequency_hz, spec.amplitude

    def steady_window(self, n_periods: int) -> slice:
        """Slice of the last ``n_periods`` whole mesh periods of the samples."""
        per = round(len(self.t) and (1.0 / (self.t[1] - self.t[0])) / self.time_base.gmf_hz)
        n = n_periods * per
        if n > len(self.t) - 1:
            raise ValueError(f"n_periods={n_periods} is out of range: the run holds {(len(self.t) - 1) // per}")
        return slice(len(self.t) - 1 - n, len(self.t) - 1)


def static_equilibrium(model: Model, full: bool = True) -> NDArray[np.float64]:
    """Equilibrium state of the mean system (K_m = eps k_pair, no friction).

    The mesh force there is T_g / r_bg, the motor runs at the constant speed offset that balances the
    torques, and the angles are referred to phi_g = 0.

    Returns the full 12-state (or the reduced 11-state with ``full=False``).
    """
    sys_ = as_system(model)
    if sys_.params.k_fb <= 0.0:
        raise ValueError("k_fb=0: without speed feedback there is no equilibrium; valid range (0, inf)")
    coeffs = sys_.mean_coefficients()
    A, b = sys_.state_matrix(coeffs, reduced=True), sys_.forcing(reduced=True)
    z = np.linalg.solve(A, -b)
    if not full:
        return z
    g = sys_.geometry
    n = sys_.n_positions(reduced=True)
    s, y_p, y_g, x_p, x_g = z[:n]
    return np.concatenate(([s / g.r_bp, 0.0, y_p, y_g, x_p, x_g], z[n:]))


def _interval_model(sys_: GearSystem, t_mid: float):  # type: ignore[no-untyped-def]
    """State matrix A(t, z) and mesh-force row on the smooth interval around ``t_mid``.

    Returns ``(matrix, mesh_row)`` where ``matrix(t, z) -> (A, mu)`` with mu = F_f / N. For the
    paper's friction model A is affine in t (precomputed segment matrices); for the regularised sign
    or the actual sliding velocity the friction factors are recomputed from t (and z) at every call.
    """
    p = sys_.params
    seg, local_mid = sys_.segment_at(t_mid, reduced=False)
    if p.friction_is_piecewise_affine:
        period_start = t_mid - local_mid
        A0 = seg.A_start - (period_start + seg.segment.t_start) * seg.A_rate  # A(t) = A0 + t Ar
        Ar, mu = seg.A_rate, seg.mu
        return (lambda t, z: (A0 + t * Ar, mu)), seg.mesh_row

    from ..model.friction import friction_factors

    mesh = sys_.coefficients(t_mid).scalars()  # K_m, C_m are constant on the interval
    g = sys_.geometry
    actual = p.sliding_velocity_source == "actual"

    def matrix(t: float, z: NDArray[np.float64]) -> tuple[NDArray[np.float64], float]:
        speeds = (g.omega_p + z[6], g.omega_g + z[7]) if actual else None
        ff = friction_factors(t, p, speeds)
        coeffs = replace(mesh, mu=float(ff.mu), a_p=float(ff.arm_p), a_g=float(ff.arm_g))
        return sys_.state_matrix(coeffs, reduced=False), coeffs.mu

    return matrix, seg.mesh_row


def simulate(
    model: Model,
    t_end: float = 0.05,
    *,
    method: str = "Radau",
    rtol: float = 1e-8,
    samples_per_period: int = 64,
    initial_state: NDArray[np.float64] | None = None,
    growth_limit: float = 1e6,
) -> TimeResponse:
    """Integrate the equations of motion from the static equilibrium over [0, t_end].

    Parameters
    ----------
    model : GearSystem or GearParameters
        The built model (:func:`~gearlib.model.system.gear_system`), or its parameters.
    t_end : float
        Simulated time, s; must cover at least one mesh period.
    method : {"Radau", "BDF", "LSODA", "RK45", "DOP853"}
        ``scipy.integrate.solve_ivp`` method (Radau, BDF and LSODA receive the exact Jacobian).
    rtol : float
        Relative tolerance; absolute tolerances are ``rtol`` times each state's typical size.
    samples_per_period : int
        Output samples per mesh period (the sampling rate is this times the GMF).
    initial_state : array, optional
        Full 12-state at t = 0; default :func:`static_equilibrium`.
    growth_limit : float
        Stop with :class:`SimulationError` if any state exceeds this many times its typical size.

    Raises
    ------
    ValueError
        Bad settings. :class:`SimulationError`: failed step or unbounded growth.
    """
    sys_ = as_system(model)
    p = sys_.params
    _check_settings(sys_, t_end, method, rtol, samples_per_period)
    z0 = static_equilibrium(sys_) if initial_state is None else np.asarray(initial_state, dtype=float).copy()
    n_states = 2 * sys_.n_positions(reduced=False)
    if z0.shape != (n_states,) or not np.all(np.isfinite(z0)):
        raise ValueError("initial_state must be 12 finite numbers (phi_p, phi_g, y_p, y_g, x_p, x_g, rates)")
    dt = sys_.mesh_period / samples_per_period
    t_samples = np.arange(int(math.floor(t_end / dt + 1e-9)) + 1) * dt
    record = _Record.empty(t_samples.size, n_states)
    z, n_rhs, k = z0, 0, 0  # state, cost, next sample to fill
    edges = switching_times(p, t_samples[-1])
    b_full, scale = sys_.forcing(reduced=False), sys_.state_scale(reduced=False)
    for t0, t1 in zip(edges[:-1], edges[1:]):
        if t1 - t0 <= 1e-12 * sys_.mesh_period:
            continue
        last = t1 == edges[-1]
        t_eval = t_samples[(t_samples >= t0) & ((t_samples <= t1) if last else (t_samples < t1))]
        z, nfev, k = _integrate_interval(sys_, (t0, t1), z, t_eval, record, k, method=method, rtol=rtol,
                                         growth_limit=growth_limit, b_full=b_full, scale=scale)
        n_rhs += nfev
    if k != t_samples.size:  # pragma: no cover - guards the sampling bookkeeping
        raise SimulationError(f"internal error: {k} of {t_samples.size} samples filled")
    return _time_response(sys_, t_samples, record, b_full, method, rtol, n_rhs)


def _check_settings(sys_: GearSystem, t_end: float, method: str, rtol: float, samples_per_period: int) -> None:
    T = sys_.mesh_period
    if method not in _METHODS:
        raise ValueError(f"method={method!r} is invalid: valid values are {', '.join(_METHODS)}")
    if not (math.isfinite(t_end) and t_end >= T):
        raise ValueError(f"t_end={t_end!r} is out of range: valid range is [{T:.3g} s (one mesh period), inf)")
    if not (1e-14 <= rtol <= 1e-2):
        raise ValueError(f"rtol={rtol!r} is out of range: valid range is [1e-14, 1e-2]")
    if not isinstance(samples_per_period, int) or samples_per_period < 4:
        raise ValueError(f"samples_per_period={samples_per_period!r} is invalid: must be an integer >= 4")


@dataclass(frozen=True)
class _Record:
    """What is kept at every output sample: the state, the state matrix, the mesh-force row and mu."""

    states: NDArray[np.float64]
    matrices: NDArray[np.float64]
    mesh_rows: NDArray[np.float64]
    mus: NDArray[np.float64]

    @classmethod
    def empty(cls, n_samples: int, n_states: int) -> _Record:
        return cls(np.empty((n_samples, n_states)), np.empty((n_samples, n_states, n_states)),
                   np.empty((n_samples, n_states)), np.empty(n_samples))


def _integrate_interval(
    sys_: GearSystem, span: tuple[float, float], z: NDArray[np.float64], t_eval: NDArray[np.float64],
    record: _Record, k: int, *, method: str, rtol: float, growth_limit: float, b_full: NDArray[np.float64],
    scale: NDArray[np.float64],
) -> tuple[NDArray[np.float64], int, int]:
    """solve_ivp over one smooth interval between switching instants; fills ``record`` from sample ``k``.

    ``b_full`` is the constant forcing and ``scale`` the typical size of each state (for the absolute
    tolerances and the growth check). Returns the state at the interval's end, the number of
    right-hand-side calls and the next sample.
    """
    from scipy.integrate import solve_ivp

    t0, t1 = span
    matrix, mesh_row = _interval_model(sys_, 0.5 * (t0 + t1))
    m = t_eval.size
    t_out = t_eval if (m and t_eval[-1] == t1) else np.append(t_eval, t1)
    kwargs = {"jac": lambda t, y: matrix(t, y)[0]} if method in ("Radau", "BDF", "LSODA") else {}
    sol = solve_ivp(lambda t, y: matrix(t, y)[0] @ y + b_full, span, z, method=method, rtol=rtol,
                    atol=rtol * scale, t_eval=t_out, **kwargs)
    if not sol.success:
        raise SimulationError(f"{method} failed on [{t0:.6g}, {t1:.6g}] s: {sol.message}")
    z = sol.y[:, -1]
    if not np.all(np.isfinite(z)) or np.any(np.abs(z) > growth_limit * scale):
        raise SimulationError(
            f"response grew beyond {growth_limit:g} times its static size by t = {t1:.6g} s "
            "(unstable parameters?)"
        )
    for i in range(m):
        record.matrices[k + i], record.mus[k + i] = matrix(t_eval[i], sol.y[:, i])
    record.states[k:k + m] = sol.y[:, :m].T
    record.mesh_rows[k:k + m] = mesh_row
    return z, sol.nfev, k + m


def _time_response(sys_: GearSystem, t: NDArray[np.float64], record: _Record, b_full: NDArray[np.float64],
                   method: str, rtol: float, n_rhs: int) -> TimeResponse:
    rates = np.einsum("nij,nj->ni", record.matrices, record.states) + b_full
    force = np.einsum("nj,nj->n", record.mesh_rows, record.states)
    n = sys_.n_positions(reduced=False)
    return TimeResponse(
        params=sys_.params,
        t=t,
        displacement=record.states[:, :n].T,
        velocity=record.states[:, n:].T,
        acceleration=rates[:, n:].T,
        mesh_force=force,
        friction_force=record.mus * force,
        method=method,
        rtol=rtol,
        n_rhs=n_rhs,
    )
