"""Manufacturing errors: ISO 1328 tolerances and random healthy gears (gearlib.model.manufacturing)."""

import math

import numpy as np
import pytest

import gearlib as gl

P = gl.GearParameters()


def test_iso1328_tolerances_by_hand():
    # d = 100 mm, m = 2 mm at grade 5: f_pt = 0.3 (2 + 0.4 * 10) + 4 = 5.8 um; F_p = 0.6 + 12.5 + 7 = 20.1 um
    tol = gl.iso1328_tolerances(0.1, 0.002, 5)
    assert tol.single_pitch == pytest.approx(5.8e-6, rel=1e-12)
    assert tol.cumulative_pitch == pytest.approx(20.1e-6, rel=1e-12)
    assert tol.runout == pytest.approx(0.8 * 20.1e-6, rel=1e-12)
    # each grade is sqrt(2) coarser
    assert gl.iso1328_tolerances(0.1, 0.002, 7).single_pitch == pytest.approx(2 * 5.8e-6, rel=1e-12)
    for bad in (-1, 13, 6.5, True):
        with pytest.raises(ValueError, match="grade=.*integer from 0 to 12"):
            gl.iso1328_tolerances(0.1, 0.002, bad)
    with pytest.raises(ValueError, match="module=0.0 is invalid"):
        gl.iso1328_tolerances(0.1, 0.0, 5)


def test_random_errors_are_sized_by_the_grade_and_close_round_the_wheel():
    R = 4000
    err = gl.manufacturing_errors(P, 6, R, seed=11)
    assert err.pinion_pitch.shape == (R, P.z_p) and err.gear_pitch.shape == (R, P.z_g)
    cos_a = math.cos(math.radians(P.alpha_deg))
    tol = gl.iso1328_tolerances(2 * P.r_p, 2 * P.r_p / P.z_p, 6)
    single = np.diff(err.pinion_pitch, axis=1, prepend=err.pinion_pitch[:, -1:])  # f(a) = F(a) - F(a - 1)
    # closed round the wheel: the single deviations sum to zero, F returns to where it started
    np.testing.assert_allclose(single.sum(axis=1), 0.0, atol=1e-18)
    # 3 sigma = f_pt along the reference circle, cos(alpha) of it along the line of action; the closure
    # takes one degree of freedom: var = sigma^2 (1 - 1/z)
    sigma = np.std(single) / math.sqrt(1 - 1 / P.z_p)
    assert sigma == pytest.approx(cos_a * tol.single_pitch / 3, rel=0.02)
    assert err.pinion_eccentricity.max() <= 0.5 * tol.runout and err.pinion_eccentricity.min() >= 0.0
    assert np.mean(err.pinion_eccentricity) == pytest.approx(0.25 * tol.runout, rel=0.03)
    # the same seed, the same gears
    again = gl.manufacturing_errors(P, 6, R, seed=11)
    np.testing.assert_array_equal(again.gear_pitch, err.gear_pitch)


def test_the_static_transmission_error_is_the_mean_over_the_pairs_in_contact():
    err = gl.no_errors(P)
    err = err.__class__(err.pinion_pitch.copy(), err.gear_pitch, err.pinion_eccentricity, err.gear_eccentricity,
                        err.pinion_phase, err.gear_phase)
    err.pinion_pitch[0, 5] = 2e-6  # one pinion tooth stands proud
    T = gl.gear_geometry(P).mesh_period
    eps = gl.gear_geometry(P).contact_ratio
    t = np.array([5.1, 5 + 0.5 * (eps - 1), 5 + 0.5 * (1 + (eps - 1)), 6 + 0.5 * (eps - 1), 7.5]) * T
    e = gl.static_transmission_error(t, P, err)[0]
    # tooth 5 enters in period 5: double contact with tooth 4 (half), then alone (all), then as the
    # leading pair of period 6 in double contact (half), then gone
    np.testing.assert_allclose(e, [1e-6, 1e-6, 2e-6, 1e-6, 0.0], atol=1e-18)


def test_an_eccentricity_turns_once_per_revolution_of_its_wheel():
    err = gl.no_errors(P)
    E = 3e-6
    ecc = err.__class__(err.pinion_pitch, err.gear_pitch, err.pinion_eccentricity, np.array([E]),
                        err.pinion_phase, np.array([0.3]))
    T = gl.gear_geometry(P).mesh_period
    t = np.linspace(0, 2 * P.z_g * T, 101)
    e = gl.static_transmission_error(t, P, ecc)[0]
    np.testing.assert_allclose(e, E * np.sin(2 * np.pi * t / (P.z_g * T) + 0.3), rtol=1e-12, atol=1e-20)


def test_a_pairs_own_error_acts_through_that_pair_and_its_friction_alone():
    """Equal load sharing, pair i carries k_i (delta - e_i): in double contact pair 0's pitch shape takes
    k_pair off the mesh and friction with pair 0's own coefficient and arms -- not the mesh's factors,
    under which the two pairs' opposite frictions would cancel. An eccentricity shifts both pairs alike."""
    from gearlib.model.manufacturing import error_basis, error_loads

    p = gl.GearParameters()
    g = gl.gear_geometry(p)
    tau = np.array([0.05, 0.95]) * g.mesh_period  # double contact, then single
    c = gl.gear_system(p).coefficients(tau)
    loads = error_loads(p, tau, c.K_m, c.mu, c.a_p, c.a_g)
    mu_i = gl.friction_coefficients(tau, p)
    rho_p, rho_g = gl.friction_arms(tau, p)
    assert mu_i[0, 0] == -mu_i[1, 0] != 0.0  # the two pairs slide opposite ways in double contact
    np.testing.assert_allclose(loads.stiffness[:2, 0], [p.k_pair, p.k_pair], rtol=1e-15)
    np.testing.assert_allclose(loads.mu[:2, 0], mu_i[:, 0], rtol=1e-15)
    np.testing.assert_allclose(loads.arm_p[:2, 0], mu_i[:, 0] * rho_p[:, 0], rtol=1e-15)
    np.testing.assert_allclose(loads.arm_g[:2, 0], mu_i[:, 0] * rho_g[:, 0], rtol=1e-15)
    assert c.mu[0] == pytest.approx(0.0, abs=1e-15)  # the mesh's own factor cancels there
    # in single contact pair 1 is out: its shape takes nothing
    assert loads.stiffness[1, 1] == 0.0 and loads.stiffness[0, 1] == p.k_pair
    # an eccentricity acts through K_m with the mesh's factors
    basis = error_basis(p, tau)
    np.testing.assert_allclose(loads.stiffness[2:], c.K_m[None, :] * basis[2:], rtol=1e-15)
    np.testing.assert_allclose(loads.mu[2:], np.broadcast_to(c.mu, (4, 2)), rtol=1e-15)
    # the pairs' own stiffnesses where they differ (a cracked tooth), and another sharing rule
    k_own = np.array([[0.7e7, 1.0e7], [1.0e7, 0.0]])
    cracked = error_loads(p, tau, k_own.sum(axis=0), c.mu, c.a_p, c.a_g, pair_stiffness=k_own)
    np.testing.assert_allclose(cracked.stiffness[:2], k_own, rtol=1e-15)
    full = p.replace(friction_load_sharing="full-load")
    other = error_loads(full, tau, c.K_m, c.mu, c.a_p, c.a_g)
    np.testing.assert_allclose(other.stiffness, c.K_m[None, :] * basis, rtol=1e-15)
