import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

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


def pitch_time(p):
    g = gear_geometry(p)
    return (g.pitch_arm_p - g.ac) / (g.r_bp * g.omega_p)


def test_arms_add_up_to_n1n2(params):
    t = np.linspace(0, 3e-3, 101)
    rho_p, rho_g = friction_arms(t, params)
    np.testing.assert_allclose(rho_p + rho_g, gear_geometry(params).n1n2, rtol=1e-14)


def test_arm_wraps_every_base_pitch(params):
    g = gear_geometry(params)
    T = g.mesh_period
    rho_p, _ = friction_arms(np.array([0.0, 0.5 * T, T - 1e-12 * T]), params)
    assert rho_p[0, 0] == pytest.approx(g.ac)
    assert rho_p[0, 1] == pytest.approx(g.ac + 0.5 * g.base_pitch)
    assert rho_p[0, 2] == pytest.approx(g.ac + g.base_pitch, rel=1e-9)


def test_sliding_vanishes_and_changes_sign_at_pitch_point(params):
    tp = pitch_time(params)
    T = gear_geometry(params).mesh_period
    vs = sliding_velocity(np.array([tp - 1e-3 * T, tp, tp + 1e-3 * T]), params)[0]
    assert vs[1] == pytest.approx(0.0, abs=1e-12)
    assert vs[0] < 0 < vs[2]  # approach, then recess


def test_sliding_velocity_is_linear_in_arm(params):
    # V_s = rho_p (omega_p + omega_g) - N1N2 omega_g: slope omega_p + omega_g along the path.
    g = gear_geometry(params)
    t = np.linspace(0.6, 0.9, 5) * g.mesh_period
    rho_p, _ = friction_arms(t, params)
    vs = sliding_velocity(t, params)[0]
    np.testing.assert_allclose(vs, (rho_p[0] - g.pitch_arm_p) * (g.omega_p + g.omega_g), rtol=1e-9)


def test_pairs_cancel_in_double_contact(params):
    # During double contact one pair approaches, the other recedes: equal load sharing makes F_f = 0,
    # while the torques add to mu0 N p_b / 2 on the pinion.
    g = gear_geometry(params)
    t = np.linspace(0.01, 0.7, 20) * g.mesh_period
    _, in_contact = contact_positions(t, params)
    assert np.all(in_contact.sum(axis=0) == 2)
    np.testing.assert_allclose(friction_force(t, 1000.0, params), 0.0, atol=1e-12)
    t_fp, _ = friction_torques(t, 1000.0, params)
    np.testing.assert_allclose(t_fp, params.mu0 * 1000.0 * g.base_pitch / 2, rtol=1e-12)


def test_friction_force_flips_at_pitch_point(params):
    tp = pitch_time(params)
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
