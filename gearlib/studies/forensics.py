"""Why the paper's friction effect cannot come from friction: a bound, and where the model loses stability.

The paper reports friction (mu0 = 0.1) more than doubling the pinion's Y acceleration. In the model,
friction enters only as three loads proportional to the mesh force N (:mod:`gearlib.model.friction`):
the force F_f = mu N along x, and the torques T_fp = a_p N, T_fg = a_g N. The x equations do not feed
back into the mesh deflection, so the Y response can change only through the two torques, and those
are a few per cent of the mesh torques r_b N.

:func:`friction_bound` turns that into a number without solving the model with friction. Write the
response with friction as the frictionless one plus e(t). Then e is the periodic response of the
*frictionless* model (z' = A_0(t) z + b) to the friction loads u(t) = (mu, a_p, a_g)(t) N_1(t), with
N_1 = N_0 + dN the mesh force with friction. With g the frictionless model's periodic Green's function
(:mod:`gearlib.solvers.green`),

    |dN(t)|  <= int |g_N(t, tau)| |f(tau)| (|N_0(tau)| + ||dN||) dtau,
    |e_y(t)| <= int |g_y(t, tau)| |f(tau)| (|N_0(tau)| + ||dN||) dtau,

where |f| |g| stands for the sum over the three factors. Taking the maximum over t of the first line
gives ||dN|| <= L_0 / (1 - L) with the loop gain L = max_t int |g_N| |f| dtau (a small-gain bound,
valid while L < 1); the second line then bounds the change of the pinion's Y acceleration at every
instant. Everything in it comes from the frictionless model and the friction factors' size, which
is proportional to mu0: the bound grows linearly with mu0 at first and fails only where L reaches 1.

:func:`friction_stability` maps where the steady state with friction stops existing (a Floquet
multiplier leaves the unit circle) over mu0 and a scale on the friction arms
(:attr:`~gearlib.model.parameters.GearParameters.friction_arm_scale`); :func:`stability_border` finds
the border and follows the response towards it.
"""

from __future__ import annotations

import math
from concurrent.futures import Executor
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from ..model.friction import friction_factors
from ..model.mesh import pairs_in_contact
from ..model.parameters import GearParameters
from ..model.system import Model, as_parameters, gear_system
from ..solvers.green import PeriodicGreenKernel, periodic_green_kernel
from ..solvers.periodic import ParametricInstabilityError, floquet_multipliers, is_stable, periodic_steady_state
from ..solvers.response import dof_index
from .parallel import map_points

__all__ = ["FrictionLoads", "friction_loads", "FrictionBound", "friction_bound", "bound_reach", "FrictionStability",
           "friction_stability", "StabilityBorder", "stability_border", "BoundOverInputs", "bound_over_inputs"]


@dataclass(frozen=True)
class FrictionLoads:
    """How large the friction loads are next to the mesh loads, over one mesh period (per unit N).

    Attributes
    ----------
    params : the parameters (with their mu0).
    force_single, force_double : max |F_f| / N in single and in double contact (mu0 in single contact;
        in double contact the two pairs slide in opposite directions and, sharing the load equally,
        cancel).
    torque_p, torque_g : max |T_fp| / (r_bp N) and max |T_fg| / (r_bg N): the friction torques as a
        share of the mesh torques.
    """

    params: GearParameters
    force_single: float
    force_double: float
    torque_p: float
    torque_g: float


def friction_loads(model: Model, n: int = 4001) -> FrictionLoads:
    """The friction loads' size from the friction factors on ``n`` instants of a mesh period."""
    p = as_parameters(model)
    g = gear_system(p).geometry
    t = (np.arange(n) + 0.5) * g.mesh_period / n
    ff = friction_factors(t, p)
    double = pairs_in_contact(t, p) == 2
    mu = np.abs(ff.mu)
    return FrictionLoads(
        params=p,
        force_single=float(mu[~double].max()) if np.any(~double) else 0.0,
        force_double=float(mu[double].max()) if np.any(double) else 0.0,
        torque_p=float(np.abs(ff.arm_p).max() / g.r_bp),
        torque_g=float(np.abs(ff.arm_g).max() / g.r_bg),
    )


@dataclass(frozen=True)
class FrictionBound:
    """The bound of :func:`friction_bound` over mu0, and the solver's answer beside it.

    Attributes
    ----------
    params : the base parameters (mu0 replaced point by point).
    dof : the DOF whose acceleration is bounded.
    mu0 : friction coefficients, shape (n,).
    loop_gain : L = max_t int |g_N| |f| dtau at each mu0 (the bound holds while L < 1).
    change_bound : bound on max_t |a_1(t) - a_0(t)|, m/s^2 (inf where L >= 1).
    peak_without : max |a_0| without friction, m/s^2.
    change_actual : max_t |a_1 - a_0| from the exact steady states, m/s^2 (NaN where unstable).
    peak_ratio_actual : peak with / without friction from the steady states (NaN where unstable).
    mesh_force_change_bound, mesh_force_change_actual : the same for max_t |N_1 - N_0|, N: the
        small-gain step L_0 / (1 - L), and the steady states' value.
    samples_per_period : the nodes of the Green kernel and of the steady states.
    """

    params: GearParameters
    dof: str
    mu0: NDArray[np.float64]
    loop_gain: NDArray[np.float64]
    change_bound: NDArray[np.float64]
    peak_without: float
    change_actual: NDArray[np.float64]
    peak_ratio_actual: NDArray[np.float64]
    mesh_force_change_bound: NDArray[np.float64]
    mesh_force_change_actual: NDArray[np.float64]
    samples_per_period: int

    @property
    def peak_ratio_bound(self) -> NDArray[np.float64]:
        """Upper bound on the peak ratio with / without friction: 1 + change_bound / peak_without."""
        return 1.0 + self.change_bound / self.peak_without

    def mu0_for_ratio(self, ratio: float) -> float:
        """Smallest mu0 of the grid whose bound admits a peak ratio of ``ratio`` (NaN if none does)."""
        hit = np.flatnonzero(self.peak_ratio_bound >= ratio)
        return float(self.mu0[hit[0]]) if hit.size else math.nan


def _kernel(p0: GearParameters, dof: str, n: int) -> PeriodicGreenKernel:
    """The frictionless model's Green kernel from the three friction loads to the DOF's acceleration
    and to the mesh force."""
    sys0 = gear_system(p0)
    t = np.arange(n) * sys0.mesh_period / n
    coeffs = sys0.coefficients(t)
    A = sys0.state_matrices(coeffs)
    accel_row = A[:, sys0.n_positions() + dof_index(dof), :]  # d/dt of the DOF's velocity
    rows = sys0.mesh_force_rows(coeffs)
    return periodic_green_kernel(sys0, sys0.friction_load_vectors(), {"acceleration": accel_row, "N": rows}, n)


def friction_bound(model: Model, mu0: ArrayLike | None = None, *, dof: str = "y_p",
                   samples_per_period: int = 512) -> FrictionBound:
    """Bound how much Coulomb friction can change a DOF's acceleration, from the frictionless model.

    ``mu0`` defaults to 0.01-0.9 (24 values, log-spaced) and the model's own mu0; the friction factors at each mu0 are those of
    the model's friction settings (load sharing, arm scale, signs). The exact steady states with
    friction are computed beside the bound, so that a figure can draw both and a test can hold one
    against the other.
    """
    p = as_parameters(model)
    dof_index(dof)
    mus = np.unique(np.append(np.geomspace(0.01, 0.9, 24), [p.mu0] if p.mu0 > 0 else [])) if mu0 is None \
        else np.asarray(mu0, dtype=float).ravel()
    if mus.size < 1 or not np.all(np.isfinite(mus)) or np.any(mus <= 0):
        raise ValueError("mu0 must hold positive, finite friction coefficients")
    p0 = p.replace(mu0=0.0)
    kernel = _kernel(p0, dof, samples_per_period)
    ss0 = periodic_steady_state(p0, samples_per_period=samples_per_period)
    N0 = np.abs(ss0.mesh_force)
    a0 = ss0.acceleration_of(dof)
    loop, bound, actual, ratio, dN_bound, dN_actual = [], [], [], [], [], []
    for mu in mus:
        q = p.replace(mu0=float(mu))
        ff = friction_factors(kernel.t, q)
        f = {"mu": ff.mu, "a_p": ff.arm_p, "a_g": ff.arm_g}
        L = float(kernel.gain("N", f).max())
        L0 = float(kernel.gain("N", {k: v * N0 for k, v in f.items()}).max())
        loop.append(L)
        dN = L0 / (1.0 - L) if L < 1.0 else math.inf
        dN_bound.append(dN)
        bound.append(float(kernel.gain("acceleration", {k: v * (N0 + dN) for k, v in f.items()}).max())
                     if L < 1.0 else math.inf)
        try:
            ss1 = periodic_steady_state(q, samples_per_period=samples_per_period)
            actual.append(float(np.abs(ss1.acceleration_of(dof) - a0).max()))
            ratio.append(ss1.peak_of(dof) / ss0.peak_of(dof))
            dN_actual.append(float(np.abs(ss1.mesh_force - ss0.mesh_force).max()))
        except ParametricInstabilityError:
            actual.append(math.nan)
            ratio.append(math.nan)
            dN_actual.append(math.nan)
    return FrictionBound(p, dof, mus, np.array(loop), np.array(bound), ss0.peak_of(dof), np.array(actual),
                         np.array(ratio), np.array(dN_bound), np.array(dN_actual), samples_per_period)


def bound_reach(model: Model, ratio: float, *, samples_per_period: int = 256, rtol: float = 1e-3) -> float:
    """The friction coefficient at which :func:`friction_bound` first admits a Y peak ratio of ``ratio``.

    Y sees friction only through the torques, mu0 times the arms, while the mu0 of
    :class:`~gearlib.model.parameters.GearParameters` stays below 1: beyond it the bound is evaluated at
    the model's mu0 with the arms scaled, and the answer is the product mu0 x arm scale -- the mu0 the
    torques would need (the x force, which never reaches Y, is not scaled with it). Bisection to
    ``rtol``. Raises ValueError if ``ratio`` <= 1, mu0 = 0, or no product up to 10 reaches it.
    """
    p = as_parameters(model)
    if not (math.isfinite(ratio) and ratio > 1.0):
        raise ValueError(f"ratio={ratio!r} is invalid: a peak ratio > 1")
    if p.mu0 <= 0.0:
        raise ValueError("mu0=0: the model has no friction whose arms could be scaled; valid range (0, 1)")

    def admitted(product: float) -> float:
        q = p.replace(friction_arm_scale=product / p.mu0)
        return float(friction_bound(q, [p.mu0], samples_per_period=samples_per_period).peak_ratio_bound[0])

    lo, hi = 0.0, 10.0
    if admitted(hi) < ratio:
        raise ValueError(f"the bound admits a ratio of {ratio} at no mu0 x arm scale up to {hi:g}")
    while hi - lo > rtol * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if admitted(mid) < ratio else (lo, mid)
    return hi


@dataclass(frozen=True)
class FrictionStability:
    """Largest Floquet multiplier modulus over mu0 and a scale on both friction arms.

    (Over mu0 and the speed, :func:`gearlib.studies.sweep.stability_map` with ``name="mu0"`` does it.)

    Attributes
    ----------
    params : base parameters.
    mu0 : friction coefficients, shape (n_mu,).
    arm_scale : values of :attr:`~gearlib.model.parameters.GearParameters.friction_arm_scale` (the
        factor on both friction torque arms; 1: the geometry's), shape (n_s,).
    spectral_radius : shape (n_mu, n_s); >= 1 where no stable steady state exists.
    border_scale : for each mu0, the arm scale at which the largest multiplier reaches 1, found by a
        root-find between the grid's columns (NaN where the row does not cross 1), shape (n_mu,).
    """

    params: GearParameters
    mu0: NDArray[np.float64]
    arm_scale: NDArray[np.float64]
    spectral_radius: NDArray[np.float64]
    border_scale: NDArray[np.float64] | None = None

    @property
    def unstable(self) -> NDArray[np.bool_]:
        return ~is_stable(self.spectral_radius)


def _radius(p: GearParameters) -> float:
    return float(np.abs(floquet_multipliers(p)[0]))


def friction_stability(model: Model, mu0: ArrayLike, arm_scale: ArrayLike, *,
                       executor: Executor | None = None) -> FrictionStability:
    """Spectral radius of the monodromy matrix over (mu0, arm scale). ``executor``: see
    :mod:`gearlib.studies.parallel`."""
    p = as_parameters(model)
    mus = np.asarray(mu0, dtype=float).ravel()
    scales = np.asarray(arm_scale, dtype=float).ravel()
    if mus.size < 1 or scales.size < 1:
        raise ValueError("mu0 and arm_scale must each hold at least one value")
    points = [p.replace(mu0=float(m), friction_arm_scale=float(v)) for m in mus for v in scales]  # validated here
    rho = np.array(map_points(_radius, points, executor=executor), dtype=float).reshape(mus.size, scales.size)
    rows = [(p.replace(mu0=float(m)), scales, r) for m, r in zip(mus, rho)]
    border = np.array(map_points(_row_border, *zip(*rows), executor=executor) if rows else [], dtype=float)
    return FrictionStability(p, mus, scales, rho, border)


def _row_border(q: GearParameters, scales: NDArray[np.float64], rho: NDArray[np.float64]) -> float:
    """The arm scale where one row of the map first crosses a multiplier of 1 (log-space root-find
    between the two grid columns that bracket it; NaN if the row stays on one side)."""
    above = np.flatnonzero(rho >= 1.0)
    if above.size == 0 or above[0] == 0:
        return math.nan
    lo, hi = math.log(scales[above[0] - 1]), math.log(scales[above[0]])
    f = lambda x: _radius(q.replace(friction_arm_scale=math.exp(x))) - 1.0  # noqa: E731
    return float(math.exp(brentq(f, lo, hi, xtol=1e-6)))


@dataclass(frozen=True)
class StabilityBorder:
    """Where friction on the arms makes the steady state unstable, and the Y response on the way there.

    Only the friction torques reach the mesh deflection (the x equations do not feed back), and they
    are the product of mu0 and the arms: stability depends on mu0 times the arm scale alone.

    Attributes
    ----------
    params : base parameters (their mu0 is the one scaled).
    product : smallest mu0 x arm scale without a stable steady state (bisection to ``rtol``).
    products : mu0 x arm scale of the approach, shape (n,).
    peak_ratio : the DOF's peak with / without friction along the approach, shape (n,).
    dof : the DOF.
    gmf_ratio : the DOF's 1 x GMF line with / without friction along the approach, shape (n,).
    largest_multiplier : the largest Floquet multiplier modulus along the approach, shape (n,).
    """

    params: GearParameters
    product: float
    products: NDArray[np.float64]
    peak_ratio: NDArray[np.float64]
    dof: str
    gmf_ratio: NDArray[np.float64] | None = None
    largest_multiplier: NDArray[np.float64] | None = None


def _scaled(p: GearParameters, product: float) -> GearParameters:
    return p.replace(friction_arm_scale=product / p.mu0)


def stability_border(model: Model, *, fractions: ArrayLike = (0.1, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95, 0.99),
                     dof: str = "y_p", rtol: float = 1e-4) -> StabilityBorder:
    """Bisect mu0 x arm scale (the arm scale at the model's mu0) for the loss of stability, then solve
    the steady state at ``fractions`` of that product.

    Raises ValueError for mu0 = 0 (no friction to scale) or if no scale up to 1000 loses stability.
    """
    p = as_parameters(model)
    dof_index(dof)
    if p.mu0 <= 0.0:
        raise ValueError("mu0=0: the model has no friction whose arms could be scaled; valid range (0, 1)")
    lo, hi = 0.0, 1e3 * p.mu0
    if _radius(_scaled(p, hi)) < 1.0:
        raise ValueError("no arm scale up to 1000 makes the steady state unstable")
    while hi - lo > rtol * hi:
        mid = 0.5 * (lo + hi)
        if _radius(_scaled(p, mid)) < 1.0:
            lo = mid
        else:
            hi = mid
    base = periodic_steady_state(p.replace(mu0=0.0))
    products = hi * np.asarray(fractions, dtype=float).ravel()
    if np.any(products <= 0) or np.any(products >= hi):
        raise ValueError("fractions must lie in (0, 1): the steady state exists only below the border")
    states = [periodic_steady_state(_scaled(p, float(x))) for x in products]
    ratios = np.array([s.peak_of(dof) / base.peak_of(dof) for s in states])
    gmf = np.array([s.harmonic_amplitudes(dof, 1)[0] / base.harmonic_amplitudes(dof, 1)[0] for s in states])
    rho = np.array([_radius(_scaled(p, float(x))) for x in products])
    return StabilityBorder(p, hi, products, ratios, dof, gmf, rho)


@dataclass(frozen=True)
class BoundOverInputs:
    """The friction bound at one mu0 over the inputs the paper omits: the bearing stiffness (both
    directions scaled together) and the mesh damping ratio.

    Attributes
    ----------
    params : base parameters.
    bearing_scale : factors on (k_bx, k_by), shape (n_k,).
    zeta_mesh : mesh damping ratios, shape (n_z,).
    peak_ratio_bound : the bound on the Y peak ratio, shape (n_k, n_z); NaN where the model without
        friction has no stable steady state, inf where the loop gain reaches 1.
    """

    params: GearParameters
    bearing_scale: NDArray[np.float64]
    zeta_mesh: NDArray[np.float64]
    peak_ratio_bound: NDArray[np.float64]

    @property
    def largest(self) -> float:
        """The largest finite bound over the grid."""
        finite = self.peak_ratio_bound[np.isfinite(self.peak_ratio_bound)]
        return float(finite.max()) if finite.size else math.nan


def _bound_at(q: GearParameters, samples_per_period: int) -> float:
    try:
        return float(friction_bound(q, [q.mu0], samples_per_period=samples_per_period).peak_ratio_bound[0])
    except ParametricInstabilityError:
        return math.nan


def bound_over_inputs(model: Model, bearing_scale: ArrayLike, zeta_mesh: ArrayLike, *,
                      samples_per_period: int = 256, executor: Executor | None = None) -> BoundOverInputs:
    """:func:`friction_bound` at the model's mu0 for every bearing-stiffness factor and mesh damping
    ratio: can any choice of the inputs the paper omits let friction double the response?
    ``executor``: see :mod:`gearlib.studies.parallel`."""
    p = as_parameters(model)
    if p.mu0 <= 0.0:
        raise ValueError("mu0=0: there is no friction to bound; valid range (0, 1)")
    ks = np.asarray(bearing_scale, dtype=float).ravel()
    zs = np.asarray(zeta_mesh, dtype=float).ravel()
    if ks.size < 1 or zs.size < 1 or np.any(~np.isfinite(ks)) or np.any(ks <= 0):
        raise ValueError("bearing_scale must hold positive, finite factors and zeta_mesh at least one ratio")
    points = [p.replace(k_bx=p.k_bx * k, k_by=p.k_by * k, zeta_mesh=float(z)) for k in ks for z in zs]
    ratios = map_points(_bound_at, points, [samples_per_period] * len(points), executor=executor)
    return BoundOverInputs(p, ks, zs, np.array(ratios, dtype=float).reshape(ks.size, zs.size))
