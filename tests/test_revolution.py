"""The steady state over one pinion revolution: against the mesh-period solver, time integration,
refinement, and its settings."""

import dataclasses
import math

import numpy as np
import pytest

from gearlib import GearParameters, gear_geometry
from gearlib.model.mesh import mean_mesh_stiffness, mesh_damping_coefficient
from gearlib.solvers.periodic import ParametricInstabilityError, periodic_steady_state
from gearlib.solvers.period_maps import PropagatorCache
from gearlib.solvers.revolution import (
    PeriodClass,
    RevolutionMesh,
    coefficients_with_stiffness,
    paper_period_class,
    paper_revolution_mesh,
    revolution_steady_state,
    revolution_steady_states,
)
from gearlib.solvers.simulation import static_equilibrium
from gearlib.solvers.response import Response
from gearlib.model.system import MeshCoefficients, gear_system

P = GearParameters()
Z = P.z_p
UNSTABLE = GearParameters(n_p_rpm=1650.0, zeta_mesh=0.0, zeta_bearing=0.0, k_bx=1e8, k_by=1e8)


def weak_class(p: GearParameters, factor: float, start: float = 0.1, end: float = 0.5) -> PeriodClass:
    """The paper's period with the mesh stiffness times ``factor`` for start T <= tau < end T."""
    healthy = paper_period_class(p)
    T = gear_geometry(p).mesh_period

    def coefficients(tau):
        k = healthy.coefficients(tau).K_m * np.where((tau >= start * T) & (tau < end * T), factor, 1.0)
        return coefficients_with_stiffness(p, tau, k)

    return PeriodClass(coefficients, healthy.breakpoints + (start * T, end * T), name=f"weak {factor}")


def weak_mesh(p: GearParameters, factor: float = 0.8, periods: tuple[int, ...] = (20, 21)) -> RevolutionMesh:
    ids = tuple(1 if j in periods else 0 for j in range(p.z_p))
    return RevolutionMesh(p, ids, (paper_period_class(p), weak_class(p, factor)))


def meshing_orders(n_orders: int) -> np.ndarray:
    return np.arange(1, n_orders + 1) % Z == 0


# --- (a) the paper's mesh as a revolution ---------------------------------------------------------
@pytest.fixture(scope="module", params=[0.0, 0.1], ids=["no-friction", "friction"])
def paper_pair(request):
    p = P.replace(mu0=request.param)
    # The mesh-period solver refined (its default panels are good to ~1e-7 with friction).
    ss = periodic_steady_state(p, samples_per_period=64, max_hop_fraction=1 / 512, gauss_points=8)
    return ss, revolution_steady_state(paper_revolution_mesh(p))


def test_paper_mesh_harmonics_are_the_mesh_period_harmonics(paper_pair):
    ss, rev = paper_pair
    n_h = rev.n_orders // Z
    assert n_h == 10
    at_gmf = rev.shaft_harmonics[:, Z - 1::Z]
    scale = np.maximum(np.abs(ss.harmonics).max(axis=1, keepdims=True), 1e-300)
    np.testing.assert_allclose(at_gmf / scale, ss.harmonics[:, :n_h] / scale, rtol=0, atol=5e-9)
    for dof in ("y_p", "theta_g", "x_p"):
        np.testing.assert_allclose(rev.harmonic_amplitudes(dof, 5), ss.harmonic_amplitudes(dof, 5), rtol=5e-9,
                                   atol=1e-300)
    # Every other shaft order is absent (rounding only).
    other = np.abs(rev.shaft_harmonics[:, ~meshing_orders(rev.n_orders)])
    assert np.all(other <= 1e-12 * scale)


def test_paper_mesh_multipliers_peak_and_orbit(paper_pair):
    ss, rev = paper_pair
    assert rev.spectral_radius == pytest.approx(ss.spectral_radius**Z, rel=1e-8)
    # The leading multipliers of the revolution are the mesh period's to the power z_p (the others are
    # below the rounding of the product).
    np.testing.assert_allclose(np.abs(rev.floquet_multipliers[:4]), np.abs(ss.floquet_multipliers[:4]) ** Z,
                               rtol=1e-6)
    # The peak is a maximum over the march points: compare at the same panels, nodes and samples.
    same_points = periodic_steady_state(rev.params, samples_per_period=64, max_hop_fraction=1 / 16, gauss_points=6)
    # (to 1e-7: with friction, the mesh-period solver's default orbit is good to ~1e-7 only)
    np.testing.assert_allclose(rev.peak, same_points.peak, rtol=1e-7, atol=1e-300)
    assert rev.mean_mesh_force == pytest.approx(ss.mean_mesh_force, rel=1e-10)
    # Every mesh period of the revolution is the mesh-period orbit.
    a = rev.acceleration.reshape(6, Z, -1)
    scale = np.maximum(np.abs(ss.acceleration).max(axis=1), 1e-300)[:, None, None]
    np.testing.assert_allclose(a / scale, np.broadcast_to(ss.acceleration[:, None, :], a.shape) / scale, atol=5e-9)
    t, y = rev.steady_series("y_p", 2)
    t_ss, y_ss = ss.steady_series("y_p", 2)
    np.testing.assert_allclose(t, t_ss, rtol=1e-12)
    np.testing.assert_allclose(y, y_ss, atol=5e-9 * np.abs(y_ss).max())


def test_response_protocol(paper_pair):
    ss, rev = paper_pair
    assert isinstance(rev, Response) and rev.exact
    f, amp = rev.spectrum_lines("y_p", 3)
    shaft_hz = gear_geometry(rev.params).pinion_shaft_hz
    np.testing.assert_allclose(f, shaft_hz * np.arange(1, 3 * Z + 1))
    np.testing.assert_allclose(amp[Z - 1::Z], rev.harmonic_amplitudes("y_p", 3))
    t, a = rev.revolution_series("y_p", 2)
    assert t.size == 2 * rev.t.size + 1 and t[-1] == pytest.approx(2 * Z * gear_geometry(rev.params).mesh_period)
    np.testing.assert_array_equal(a[: rev.t.size], rev.revolution_signal("y_p"))
    assert rev.t.size == Z * rev.samples_per_period
    assert rev.sample_interval == pytest.approx(rev.t[1] - rev.t[0])


def test_x_response_vanishes_without_friction():
    rev = revolution_steady_state(weak_mesh(P.replace(mu0=0.0)))
    assert rev.peak_of("x_p") == 0.0 and rev.peak_of("x_g") == 0.0
    assert np.all(rev.shaft_order_amplitudes("x_p") == 0.0)


def test_healthy_mesh_has_no_difference_signal():
    ci = revolution_steady_state(paper_revolution_mesh(P)).indicators("y_p")
    assert ci.fm4 == 0.0 and ci.difference_rms < 1e-9 * ci.rms


# --- (b) a weak tooth against time integration ----------------------------------------------------
def _integrate(mesh: RevolutionMesh, n_revolutions: int, samples_per_period: int):
    """solve_ivp of z' = A(t) z + b (reduced state) from the static equilibrium, restarted at every
    switching instant; on each interval A is affine in t (the friction arms), so two interior
    evaluations of GearSystem.state_matrix give it exactly. Returns the states and accelerations at
    the uniform samples of the last revolution."""
    from scipy.integrate import solve_ivp

    p = mesh.params
    sys_ = gear_system(p)
    T, T_rev = sys_.mesh_period, mesh.revolution_period
    dt = T / samples_per_period
    n_last = Z * samples_per_period
    edges = mesh.switching_times(n_revolutions * T_rev)
    t_samples = (n_revolutions - 1) * T_rev + np.arange(n_last) * dt
    # A sample on a switching instant belongs to the interval after it (right limit, as the solver's).
    for e in edges:
        t_samples[np.abs(t_samples - e) < 1e-9 * T] = e
    b, scale = sys_.forcing(), sys_.state_scale()
    z = static_equilibrium(p, full=False)
    states, accs = np.empty((n_last, 11)), np.empty((n_last, 6))
    for t0, t1 in zip(edges[:-1], edges[1:]):
        if t1 - t0 < 1e-12 * T:
            continue
        ta, tb = t0 + (t1 - t0) / 3, t0 + 2 * (t1 - t0) / 3
        Aa, Ab = (sys_.state_matrix(mesh.coefficients(t).scalars()) for t in (ta, tb))
        rate = (Ab - Aa) / (tb - ta)

        def A(t, Aa=Aa, rate=rate, ta=ta):
            return Aa + (t - ta) * rate

        sel = np.flatnonzero((t_samples >= t0) & (t_samples < t1))
        t_eval = np.append(t_samples[sel], t1)
        sol = solve_ivp(lambda t, y: A(t) @ y + b, (t0, t1), z, method="DOP853", rtol=1e-12, atol=1e-12 * scale,
                        t_eval=t_eval)
        assert sol.success, sol.message
        z = sol.y[:, -1]
        for i, k in enumerate(sel):
            states[k] = sol.y[:, i]
            accs[k] = (A(t_samples[k]) @ sol.y[:, i] + b)[5:]
    return states, accs.T


@pytest.fixture(scope="module")
def weak_pair():
    mesh = weak_mesh(P)
    per = 16
    return mesh, revolution_steady_state(mesh, samples_per_period=per), _integrate(mesh, 3, per)


def test_weak_tooth_shows_sidebands(weak_pair):
    mesh, rev, _ = weak_pair
    assert rev.stable and 0 < rev.spectral_radius < 1
    amp = rev.shaft_order_amplitudes("y_p")
    gmf = rev.harmonic_amplitudes("y_p", 1)[0]
    # Sidebands around the mesh harmonics (the low shaft orders themselves are small in acceleration).
    for order in (Z - 3, Z - 2, Z - 1, Z + 1, Z + 2, Z + 3, 2 * Z - 1, 2 * Z + 1):
        assert amp[order - 1] > 1e-3 * gmf, order
    ci = rev.indicators("y_p")
    assert ci.fm4 > 3.0 and ci.difference_rms > 1e-3 * ci.rms
    assert ci.sideband_level(1, 1) > 1e-3


# --- (c) convergence, (d) fourth order ------------------------------------------------------------
def test_halving_the_panels_does_not_move_the_harmonics():
    mesh = weak_mesh(P)
    coarse, fine, finest = (revolution_steady_state(mesh, panels_per_period=n, n_orders=3 * Z) for n in (8, 16, 64))
    scale = np.abs(finest.shaft_harmonics).max(axis=1, keepdims=True)
    err_coarse = (np.abs(coarse.shaft_harmonics - finest.shaft_harmonics) / scale).max()
    err_fine = (np.abs(fine.shaft_harmonics - finest.shaft_harmonics) / scale).max()
    # Relative to each DOF's largest line: ~3e-10 with 8 panels, ~6e-11 with the default 16.
    assert err_fine < 2e-10 and err_coarse < 1e-9
    assert err_fine < 0.5 * err_coarse


def smooth_mesh(p: GearParameters) -> RevolutionMesh:
    """A stiffness that varies smoothly (not affinely) over the period, no breakpoints, no friction."""
    T, k0 = gear_geometry(p).mesh_period, mean_mesh_stiffness(p)

    def coefficients(tau):
        k = k0 * (1 + 0.3 * np.sin(2 * np.pi * tau / T) + 0.1 * np.cos(4 * np.pi * tau / T))
        return MeshCoefficients(K_m=k, C_m=mesh_damping_coefficient(k, p), mu=0.0, a_p=0.0, a_g=0.0)

    return RevolutionMesh(p, (0,) * p.z_p, (PeriodClass(coefficients, (), name="smooth"),))


def test_fourth_order_for_smooth_coefficients():
    mesh = smooth_mesh(P.replace(mu0=0.0))
    kw = {"samples_per_period": 4, "gauss_points": 2, "n_orders": 3 * Z}
    runs = [revolution_steady_state(mesh, panels_per_period=n, **kw) for n in (8, 16, 32, 256)]
    ref = runs[-1]
    errors = [np.abs(r.state - ref.state).max() for r in runs[:-1]]
    ratios = [errors[i] / errors[i + 1] for i in range(len(errors) - 1)]
    assert all(12 < r < 20 for r in ratios), ratios
    h_err = [np.abs(r.shaft_harmonics - ref.shaft_harmonics).max() for r in runs[:-1]]
    assert all(12 < h_err[i] / h_err[i + 1] < 20 for i in range(2)), h_err


# --- sweeps ---------------------------------------------------------------------------------------
def test_sweep_recomputes_only_the_changed_classes():
    factors = (0.9, 0.8, 0.7)
    healthy = paper_period_class(P)
    calls = []

    def counting(tau):
        calls.append(tau.size)
        return healthy.coefficients(tau)

    counted = PeriodClass(counting, healthy.breakpoints, name="counted healthy")
    ids = tuple(1 if j in (20, 21) else 0 for j in range(Z))
    meshes = [RevolutionMesh(P, ids, (counted, weak_class(P, f))) for f in factors]
    cache = PropagatorCache()
    swept = revolution_steady_states(meshes, cache=cache)
    assert len(calls) == 1  # the healthy class once for the whole sweep
    assert (cache.misses, cache.hits, len(cache)) == (4, 2, 4)
    alone = revolution_steady_state(meshes[1])
    np.testing.assert_array_equal(swept[1].shaft_harmonics, alone.shaft_harmonics)
    # Deeper weakening, larger first sideband.
    sb = [r.shaft_order_amplitudes("y_p")[Z] for r in swept]
    assert sb[0] < sb[1] < sb[2]
    # Replacing a class gives a new mesh; equal classes share the cache.
    assert meshes[0].with_class(1, meshes[2].classes[1]).classes == meshes[2].classes


def test_coefficients_are_evaluated_strictly_inside_the_pieces():
    healthy = paper_period_class(P)
    seen = []

    def recording(tau):
        seen.append(np.array(tau))
        return healthy.coefficients(tau)

    cls = PeriodClass(recording, healthy.breakpoints)
    revolution_steady_state(RevolutionMesh(P, (0,) * Z, (cls,)))
    tau = np.concatenate(seen)
    T = gear_geometry(P).mesh_period
    edges = cls.edges(T)
    assert tau.min() > 0 and tau.max() < T
    assert np.min(np.abs(tau[:, None] - edges[None, :])) >= 0.5e-10 * T


def test_instability_is_reported():
    mesh = paper_revolution_mesh(UNSTABLE)
    with pytest.raises(ParametricInstabilityError, match="Floquet multiplier"):
        revolution_steady_state(mesh)
    rev = revolution_steady_state(mesh, check_stability=False, n_orders=Z)
    assert rev.spectral_radius > 1.0 and not rev.stable
    rho = periodic_steady_state(UNSTABLE, check_stability=False).spectral_radius
    assert rev.spectral_radius == pytest.approx(rho**Z, rel=1e-6)


# --- (e) bad settings and bad meshes --------------------------------------------------------------
@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"panels_per_period": 0}, "panels_per_period"),
        ({"panels_per_period": 1.5}, "panels_per_period"),
        ({"gauss_points": 0}, "gauss_points"),
        ({"samples_per_period": 2}, "samples_per_period"),
        ({"samples_per_period": True}, "samples_per_period"),
        ({"n_orders": 0}, "n_orders"),
    ],
)
def test_bad_settings(kwargs, match):
    with pytest.raises(ValueError, match=match):
        revolution_steady_state(paper_revolution_mesh(P), **kwargs)


def test_bad_meshes():
    healthy = paper_period_class(P)
    T = gear_geometry(P).mesh_period
    with pytest.raises(ValueError, match="one per mesh period"):
        RevolutionMesh(P, (0,) * (Z - 1), (healthy,))
    with pytest.raises(ValueError, match="missing class"):
        RevolutionMesh(P, (0,) * (Z - 1) + (1,), (healthy,))
    with pytest.raises(ValueError, match="out of range"):
        RevolutionMesh(P, (0,) * Z, (PeriodClass(healthy.coefficients, (0.5 * T, 1.5 * T)),))
    with pytest.raises(ValueError, match="too close"):
        RevolutionMesh(P, (0,) * Z, (PeriodClass(healthy.coefficients, (0.5 * T, 0.5 * T * (1 + 1e-12))),))
    with pytest.raises(ValueError, match="too close"):
        RevolutionMesh(P, (0,) * Z, (PeriodClass(healthy.coefficients, (1e-12 * T,)),))
    with pytest.raises(ValueError, match="breakpoints"):
        PeriodClass(healthy.coefficients, (math.nan,))
    with pytest.raises(ValueError, match="function"):
        PeriodClass(None)
    with pytest.raises(ValueError, match="k_fb"):
        revolution_steady_state(paper_revolution_mesh(P.replace(k_fb=0.0)))
    with pytest.raises(ValueError, match="sliding_velocity_source"):
        paper_period_class(P.replace(sliding_velocity_source="actual"))

    def wrong_type(tau):
        return (1.0, 2.0)

    def wrong_shape(tau):
        return dataclasses.replace(healthy.coefficients(tau), K_m=np.ones(3))

    def not_finite(tau):
        return dataclasses.replace(healthy.coefficients(tau), C_m=np.full(tau.shape, np.nan))

    for fn, match in ((wrong_type, "MeshCoefficients"), (wrong_shape, "K_m of shape"), (not_finite, "non-finite C_m")):
        with pytest.raises(ValueError, match=match):
            revolution_steady_state(RevolutionMesh(P, (0,) * Z, (PeriodClass(fn),)))


def test_bad_queries(paper_pair):
    _, rev = paper_pair
    with pytest.raises(ValueError, match="orders"):
        rev.harmonic_amplitudes("y_p", 11)
    with pytest.raises(ValueError, match="n_periods"):
        rev.steady_series("y_p", 0)
    with pytest.raises(ValueError, match="n_revolutions"):
        rev.revolution_series("y_p", 0)


def test_batched_state_matrices_are_the_pointwise_ones():
    sys_ = gear_system(P)
    tau = np.linspace(0.01, 0.99, 40) * sys_.mesh_period
    coeffs = sys_.coefficients(tau)
    pointwise = [MeshCoefficients(*(np.asarray(getattr(coeffs, f.name))[i] for f in dataclasses.fields(coeffs)))
                 for i in range(tau.size)]
    np.testing.assert_array_equal(sys_.state_matrices(coeffs), np.stack([sys_.state_matrix(c) for c in pointwise]))
    np.testing.assert_array_equal(sys_.state_matrices(coeffs, reduced=False),
                                  np.stack([sys_.state_matrix(c, reduced=False) for c in pointwise]))
    np.testing.assert_array_equal(sys_.mesh_force_rows(coeffs), np.stack([sys_.mesh_force_row(c) for c in pointwise]))
    # The pointwise fallback (a function whose code builds no `array`) gives the same.
    from gearlib.model.system import _numeric_functions

    fn = _numeric_functions().A_reduced
    np.testing.assert_array_equal(sys_._evaluate_many(lambda *a: fn(*a), coeffs), sys_.state_matrices(coeffs))
