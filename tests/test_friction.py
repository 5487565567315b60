import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from gearlib import (
    GearParameters,
    contact_positions,
    friction_arms,
    friction_factors,
    friction_force,
    friction_power,
    friction_torques,
    gear_geometry,
    sliding_velocity,
)

from .figure_checks import line_of_action_frame, textbook_geometry


def pitch_time(p):
    """Instant in the first mesh period at which pair 0's sliding velocity vanishes (found numerically)."""
    T = gear_geometry(p).mesh_period
    return brentq(lambda t: sliding_velocity(t, p)[0], 0.0, (1 - 1e-9) * T, xtol=1e-20, rtol=1e-15)


def test_gear_arm_is_the_tangent_length_to_the_gear_base_circle(params):
    # Put the contact point on the line of action of a plane construction; the gear's arm is its
    # distance to the tangent point N2, i.e. sqrt(|X - O2|^2 - r_bg^2) (Pythagoras), and likewise for the
    # pinion. No N1N2 in sight.
    ref = textbook_geometry(params)
    f = line_of_action_frame(params)
    t = np.linspace(0, 3e-3, 101)
    rho_p, rho_g = friction_arms(t, params)
    X = f.N1[:, None, None] + rho_p[None] * f.u[:, None, None]
    dist_o2 = np.linalg.norm(X - f.O2[:, None, None], axis=0)
    dist_o1 = np.linalg.norm(X - f.O1[:, None, None], axis=0)
    np.testing.assert_allclose(rho_g, np.sqrt(dist_o2**2 - ref.r_bg**2), rtol=1e-9)
    np.testing.assert_allclose(rho_p, np.sqrt(dist_o1**2 - ref.r_bp**2), rtol=1e-9)
    # Pairs in contact lie between the tip circles: inside the gear's at A and the pinion's at B.
    _, in_contact = contact_positions(t, params)
    assert np.all(dist_o2[in_contact] <= ref.r_ag * (1 + 1e-12))
    assert np.all(dist_o1[in_contact] <= ref.r_ap * (1 + 1e-12))


def test_arm_wraps_every_base_pitch(params):
    g = gear_geometry(params)
    ref = textbook_geometry(params)
    T = g.mesh_period
    rho_p, _ = friction_arms(np.array([0.0, 0.5 * T, T - 1e-12 * T]), params)
    assert rho_p[0, 0] == pytest.approx(ref.ac, rel=1e-12)
    assert rho_p[0, 1] == pytest.approx(ref.ac + 0.5 * ref.base_pitch, rel=1e-12)
    assert rho_p[0, 2] == pytest.approx(ref.ac + ref.base_pitch, rel=1e-9)
    assert rho_p[1, 0] - rho_p[0, 0] == pytest.approx(ref.base_pitch, rel=1e-12)


def test_sliding_vanishes_at_the_pitch_point_and_changes_sign(params):
    # The zero of V_s sits where the contact point is at r_bp tan(alpha) from N1 (Table 1 inputs).
    tp = pitch_time(params)
    T = gear_geometry(params).mesh_period
    rho_p, _ = friction_arms(tp, params)
    assert rho_p[0] == pytest.approx(params.r_p * np.cos(np.radians(20)) * np.tan(np.radians(20)), rel=1e-12)
    vs = sliding_velocity(np.array([tp - 1e-3 * T, tp + 1e-3 * T]), params)[0]
    assert vs[0] < 0 < vs[1]  # approach, then recess


def _finite_difference_sliding(p, t, h=1e-8):
    """Sliding velocity from finite differences of the contact point's positions on each tooth.

    The contact point's position in each wheel's own (rotating) frame moves along that wheel's tooth
    profile; differencing it gives the point's velocity relative to the wheel. The pinion slides
    over the gear at v_p - v_g = v_rel,g - v_rel,p; V_s is minus its component along x (from the
    pinion's centre towards N1), gearlib's sign convention.
    """
    g = gear_geometry(p)
    f = line_of_action_frame(p)
    x_hat = (f.N1 - f.O1) / np.linalg.norm(f.N1 - f.O1)
    # The pinion turns so that its material point at N1 moves towards N2; the gear turns the other way.
    d = f.N1 - f.O1
    s_p = np.sign(d[0] * f.u[1] - d[1] * f.u[0])  # sense of (N1 - O1) x u
    wheels = ((f.O1, s_p * g.omega_p), (f.O2, -s_p * g.omega_g))

    def rot(a):
        c, s = np.cos(a), np.sin(a)
        return np.array([[c, -s], [s, c]])

    def contact(tt):
        return f.N1 + friction_arms(tt, p)[0][0] * f.u  # pair 0

    v_rel = []
    for O, w in wheels:
        body = [rot(-w * tt) @ (contact(tt) - O) for tt in (t - h, t + h)]
        v_rel.append(rot(w * t) @ ((body[1] - body[0]) / (2 * h)))
    v_rel_p, v_rel_g = v_rel
    # Contact is kept: no relative velocity along the common normal (the line of action).
    assert abs(np.dot(v_rel_p - v_rel_g, f.u)) < 1e-6
    return -np.dot(v_rel_g - v_rel_p, x_hat)


@pytest.mark.parametrize("n_p", [1485.0, 400.0])
def test_sliding_velocity_from_finite_differences_on_the_involutes(params, n_p):
    p = params.replace(n_p_rpm=n_p)
    T = gear_geometry(p).mesh_period
    t = np.linspace(0.01, 0.99, 15) * T
    expected = np.array([_finite_difference_sliding(p, tt) for tt in t])
    vs = sliding_velocity(t, p)[0]
    np.testing.assert_allclose(vs, expected, rtol=0, atol=1e-8 * np.abs(expected).max())  # FD error ~1e-10
    assert expected[0] < 0 < expected[-1]


def test_pairs_cancel_in_double_contact(params):
    # During double contact one pair approaches, the other recedes: equal load sharing makes F_f = 0,
    # while the torques add to mu0 N p_b / 2 on the pinion.
    g = gear_geometry(params)
    t = np.linspace(0.01, 0.7, 20) * g.mesh_period
    _, in_contact = contact_positions(t, params)
    assert np.all(in_contact.sum(axis=0) == 2)
    np.testing.assert_allclose(friction_force(t, 1000.0, params), 0.0, atol=1e-12)
    t_fp, _ = friction_torques(t, 1000.0, params)
    p_b = textbook_geometry(params).base_pitch  # pi m cos(alpha)
    np.testing.assert_allclose(t_fp, params.mu0 * 1000.0 * p_b / 2, rtol=1e-12)


def test_friction_force_flips_at_pitch_point(params):
    tp = pitch_time(params)  # the numerical zero of V_s
    T = gear_geometry(params).mesh_period
    f = friction_force(np.array([tp - 1e-3 * T, tp, tp + 1e-3 * T]), 1000.0, params)
    assert f[0] == pytest.approx(-100.0) and f[2] == pytest.approx(100.0) and f[1] == 0.0


@settings(max_examples=40, deadline=None)
@given(
    mu0=st.floats(0.0, 0.3),
    n=st.floats(100, 5000),
    h_a=st.floats(1.1e-3, 1.55e-3),
    load=st.floats(0.0, 1e4),
)
def test_friction_power_never_positive(mu0, n, h_a, load):
    p = GearParameters(mu0=mu0, n_p_rpm=n, h_a=h_a)
    T = gear_geometry(p).mesh_period
    t = np.linspace(0, 2 * T, 2001)
    power = friction_power(t, load, p)
    assert np.all(power <= 1e-12 * max(load, 1.0))
    # and it equals -mu0 N sum |V_s,i| / n exactly
    vs = np.nan_to_num(np.abs(sliding_velocity(t, p)))
    n_pairs = contact_positions(t, p)[1].sum(axis=0)
    np.testing.assert_allclose(power, -mu0 * load * vs.sum(axis=0) / n_pairs, rtol=1e-9, atol=1e-9)


def test_printed_sign_feeds_power_in(params):
    p = params.replace(friction_torque_sign="as-printed")
    t = np.linspace(0, gear_geometry(p).mesh_period, 1001)
    power = friction_power(t, 1000.0, p)
    assert power.max() > 0 and power.min() < 0


def test_factors_without_friction_are_zero(params):
    ff = friction_factors(np.linspace(0, 1e-3, 11), params.replace(mu0=0.0))
    assert not ff.mu.any() and not ff.arm_p.any() and not ff.arm_g.any()


def test_mean_friction_power_is_the_exact_period_average():
    from gearlib.model.mesh import pairs_in_contact, static_mesh_load
    from gearlib.model.system import friction_power, mean_friction_power

    p = GearParameters()
    T = gear_geometry(p).mesh_period
    t = (np.arange(400_000) + 0.5) * (T / 400_000)  # midpoint rule: error O(jumps / samples)
    for sign in ("dissipative", "as-printed"):
        q = p.replace(friction_torque_sign=sign)
        dense = friction_power(t, static_mesh_load(q), q)
        # a sampled mean misses each jump by at most |jump| / samples: four jumps per period
        bound = 4 * 2 * np.abs(dense).max() / t.size
        assert abs(mean_friction_power(q) - dense.mean()) < bound
    # derived sign: -mu0 sum_i N_i |V_s,i| averaged, N_i = N / n (equal sharing)
    n = pairs_in_contact(t, p)
    vs = np.nansum(np.abs(sliding_velocity(t, p)), axis=0)
    expected = -p.mu0 * np.mean(static_mesh_load(p) / n * vs)
    assert mean_friction_power(p) == pytest.approx(expected, rel=1e-4)
    assert mean_friction_power(p, mesh_force=0.0) == 0.0
