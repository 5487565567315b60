"""The steady state of a mesh excited by manufacturing errors (gearlib.solvers.error_response.error_steady_state)."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import gearlib as gl
from gearlib.model.manufacturing import error_amplitudes, error_basis, hunting_period, no_errors
from gearlib.model.system import MeshCoefficients
from gearlib.solvers.error_response import error_steady_state

P = gl.GearParameters()


def test_without_errors_it_is_the_revolution_steady_state():
    mesh = gl.cracked_mesh(P, 0.4e-3).mesh
    es = error_steady_state(mesh, no_errors(P, 2), n_revolutions=2, samples_per_period=16, records=True)
    rs = gl.revolution_steady_state(mesh, samples_per_period=16)
    for name in ("y_p", "x_g"):
        a = rs.acceleration[gl.DOF_NAMES.index(name)]
        np.testing.assert_allclose(es.averages[name], np.tile(a, (2, 1)), rtol=0, atol=1e-12 * np.abs(a).max())
        np.testing.assert_allclose(es.records[name][:, a.size:], np.tile(a, (2, 1)), rtol=0, atol=1e-12 * np.abs(a).max())
    np.testing.assert_allclose(es.averages["transmission_error"][0], rs.state[:, 0], rtol=1e-12)


def test_the_response_is_linear_in_the_errors():
    err = gl.manufacturing_errors(P, 7, 2, seed=3)
    base = error_steady_state(P, no_errors(P, 2), n_revolutions=3)
    one = error_steady_state(P, err, n_revolutions=3)
    two = error_steady_state(P, err.scaled(2.0), n_revolutions=3)
    for name in ("y_p", "x_p", "transmission_error"):
        d1 = one.averages[name] - base.averages[name]
        d2 = two.averages[name] - base.averages[name]
        np.testing.assert_allclose(d2, 2.0 * d1, rtol=0, atol=1e-9 * np.abs(d1).max())
        assert np.abs(d1).max() > 0.0


def _load_vector(sys_, mu, a_p, a_g):
    """The state's response per newton of a load on the mesh with friction factors (mu, a_p, a_g) riding
    on it, read off the model's matrices (A - A without mesh) v / (row . v), as the solver never does."""
    c = MeshCoefficients(1.0, 0.0, mu, a_p, a_g)
    A = sys_.state_matrix(c)
    bare = sys_.state_matrix(MeshCoefficients(0.0, 0.0, mu, a_p, a_g))
    row = sys_.mesh_force_row(c)
    return (A - bare) @ row / float(row @ row)


def _segment_rhs(p, errors, a, b):
    """z' = A(t) z + b - sum_i k_i e_i(t) g_i(t) on one segment (a, b) between switching instants: each
    pair i in contact carries its own load k_i (delta - e_i), e_i its pitch error (teeth j - i) plus both
    eccentricities, and its friction rides on that load with its own coefficient and arms, g_i the load
    vector of (mu_i, mu_i rho_p,i, mu_i rho_g,i). From the model's own matrices and the errors'
    definitions; A and g_i are affine in t on a segment, so two interior points give them exactly."""
    sys_ = gl.gear_system(p)
    forcing = sys_.forcing()
    t2 = a + (b - a) * np.array([1 / 3, 2 / 3])
    A_, g_ = [], []
    for tk in t2:
        A_.append(sys_.state_matrix(sys_.coefficients(tk).scalars()))
        mu_i = gl.friction_coefficients(np.array([tk]), p)[:, 0]
        rho_p, rho_g = (r[:, 0] for r in gl.friction_arms(np.array([tk]), p))
        g_.append([_load_vector(sys_, m, m * rp, m * rg) for m, rp, rg in zip(mu_i, rho_p, rho_g)])
    g_ = np.array(g_)  # (2 points, 2 pairs, n)
    A_rate, g_rate = (A_[1] - A_[0]) / (t2[1] - t2[0]), (g_[1] - g_[0]) / (t2[1] - t2[0])
    mid = 0.5 * (a + b)
    j = int(math.floor(mid / gl.gear_geometry(p).mesh_period))
    _, in_contact = gl.contact_positions(np.array([mid]), p)
    pitch = [errors.pinion_pitch[0, (j - i) % p.z_p] + errors.gear_pitch[0, (j - i) % p.z_g] for i in range(2)]
    w_p = gl.gear_geometry(p).omega_p
    w_g = w_p * p.z_p / p.z_g

    def rhs(t, z):
        ecc = (errors.pinion_eccentricity[0] * math.sin(w_p * t + errors.pinion_phase[0])
               + errors.gear_eccentricity[0] * math.sin(w_g * t + errors.gear_phase[0]))
        g = g_[0] + (t - t2[0]) * g_rate
        load = sum(p.k_pair * (pitch[i] + ecc) * g[i] for i in range(2) if in_contact[i, 0])
        return (A_[0] + (t - t2[0]) * A_rate) @ z + forcing - load
    return rhs


def test_against_a_time_integration():
    """Two revolutions from the error-free steady state (what is left of the start after one is below
    rho ~ 3e-6 of the errors' response), the second against the solver's record, segment by segment
    between the switching instants (DOP853, rtol 1e-10)."""
    p = P
    err = gl.manufacturing_errors(p, 8, 1, seed=5)
    spp = 8
    es = error_steady_state(p, err, n_revolutions=2, samples_per_period=spp, outputs=("y_p", "x_p"), records=True)
    assert es.spectral_radius < 1e-5
    T_rev = gl.gear_geometry(p).mesh_period * p.z_p
    edges = gl.switching_times(p, 2 * T_rev)
    n_rev = p.z_p * spp
    t_eval = np.arange(n_rev, 2 * n_rev) * (T_rev / n_rev)
    z = gl.periodic_steady_state(p).state[0]
    acc = []
    for a, b in zip(edges[:-1], edges[1:]):
        rhs = _segment_rhs(p, err, a, b)
        inside = t_eval[(t_eval >= a) & (t_eval < b)]
        sol = solve_ivp(rhs, (a, b), z, method="DOP853", rtol=1e-10, atol=1e-14,
                        t_eval=np.append(inside, b) if inside.size else [b])
        for k, tk in enumerate(inside):
            acc.append(rhs(tk, sol.y[:, k])[5:])  # the acceleration rows, on this segment's side of a jump
        z = sol.y[:, -1]
    acc = np.array(acc).T
    for name in ("y_p", "x_p"):
        record = es.records[name][0, n_rev:]
        run = acc[gl.DOF_NAMES.index(name)]
        assert np.sqrt(np.mean((record - run) ** 2)) < 1e-6 * np.sqrt(np.mean(run**2))


def test_errors_of_another_gear_and_bad_outputs_are_refused():
    err = gl.manufacturing_errors(P.replace(z_g=46, r_g=P.r_g * 46 / 47), 6, 1)
    with pytest.raises(ValueError, match="z_g = 47"):
        error_steady_state(P, err)
    with pytest.raises(ValueError, match="outputs=.*invalid"):
        error_steady_state(P, no_errors(P), outputs=("jerk",))
    with pytest.raises(ValueError, match="n_revolutions=0 is invalid"):
        error_steady_state(P, no_errors(P), n_revolutions=0)


def test_the_hunting_period_and_the_basis_rebuild_the_error():
    err = gl.manufacturing_errors(P, 6, 3, seed=2)
    H = hunting_period(P)
    assert H == 58 * 47
    T = gl.gear_geometry(P).mesh_period
    rng = np.random.default_rng(0)
    j = rng.integers(-3 * H, 3 * H, size=40)
    tau = rng.uniform(0.0, T, size=40)
    amp = error_amplitudes(P, err, j)  # (40, 6, R)
    basis = error_basis(P, tau)  # (6, 40)
    rebuilt = np.einsum("jbr,bj->rj", amp, basis)
    direct = gl.static_transmission_error(j * T + tau, P, err)
    np.testing.assert_allclose(rebuilt, direct, rtol=1e-9, atol=1e-15)
    # periodic with the hunting period, not with a revolution of either wheel
    np.testing.assert_allclose(error_amplitudes(P, err, j + H), amp, rtol=0, atol=1e-9 * np.abs(amp).max())
    assert np.abs(error_amplitudes(P, err, j + P.z_p) - amp).max() > 1e-7


def test_an_average_past_the_hunting_period_is_the_mean_of_the_records():
    # The shortcut (one hunting period marched, revolutions weighted by how often they recur) must equal
    # the plain mean of the N revolutions actually marched, for N not a multiple of the hunting period.
    err = gl.manufacturing_errors(P, 8, 2, seed=5)
    n_hunt = gl.hunting_period(P) // P.z_p
    N = 2 * n_hunt + 7
    es = error_steady_state(P, err, n_revolutions=N, samples_per_period=8, records=True,
                            panels_per_period=4, gauss_points=3, outputs=("y_p", "transmission_error"))
    short = error_steady_state(P, err, n_revolutions=N, samples_per_period=8, panels_per_period=4,
                               gauss_points=3, outputs=("y_p", "transmission_error"))
    spr = P.z_p * 8
    for name in ("y_p", "transmission_error"):
        mean = es.records[name].reshape(2, N, spr).mean(axis=1)
        np.testing.assert_allclose(short.averages[name], mean, rtol=0, atol=1e-10 * np.abs(mean).max())
        np.testing.assert_allclose(es.averages[name], mean, rtol=0, atol=1e-10 * np.abs(mean).max())
        # and it is not the average of the first hunting period alone
        first = es.records[name][:, :n_hunt * spr].reshape(2, n_hunt, spr).mean(axis=1)
        assert np.abs(first - mean).max() > 1e-6 * np.abs(mean).max()


def test_the_fixed_point_over_the_hunting_period_is_periodic():
    # Light damping: a march from rest would need more than a hunting period, so the solver takes
    # the fixed point of the hunting period's map instead (warm_up_revolutions 0). The steady state
    # it returns must repeat after one hunting period, and every revolution of it must be its own.
    q = P.replace(zeta_mesh=0.001, zeta_bearing=0.001)  # rho ~ 0.77: L revolutions > a hunting period
    err = gl.manufacturing_errors(q, 8, 2, seed=5)
    n_hunt = gl.hunting_period(q) // q.z_p
    kw = dict(samples_per_period=8, panels_per_period=4, gauss_points=3, outputs=("y_p", "transmission_error"))
    es = error_steady_state(q, err, n_revolutions=n_hunt + 2, records=True, **kw)
    assert es.warm_up_revolutions == 0 and 0.7 < es.spectral_radius < 1.0  # the fixed-point branch
    spr = q.z_p * 8
    for name in ("y_p", "transmission_error"):
        rec = es.records[name]
        scale = np.abs(rec).max()
        np.testing.assert_allclose(rec[:, n_hunt * spr:], rec[:, :2 * spr], rtol=0, atol=1e-9 * scale)
        assert np.abs(rec[:, spr:2 * spr] - rec[:, :spr]).max() > 1e-4 * scale  # revolutions differ
        # the averaging shortcut on the same branch equals the records' mean
        short = error_steady_state(q, err, n_revolutions=n_hunt + 2, **kw)
        mean = rec.reshape(2, n_hunt + 2, spr).mean(axis=1)
        np.testing.assert_allclose(short.averages[name], mean, rtol=0, atol=1e-9 * scale)
