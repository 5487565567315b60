"""The friction bound, the Green kernel it rests on, and the friction-stability border."""

import numpy as np
import pytest

import gearlib as gl

P = gl.GearParameters()
P0 = P.replace(mu0=0.0)
N_NODES = 256


def _kernel(q0, n=N_NODES):
    """The Green kernel of a frictionless model (its friction torque sign sets the gear's load)."""
    sys0 = gl.gear_system(q0)
    t = np.arange(n) * sys0.mesh_period / n
    coeffs = sys0.coefficients(t)
    acc = sys0.state_matrices(coeffs)[:, sys0.n_positions() + gl.DOF_NAMES.index("y_p"), :]
    return gl.periodic_green_kernel(sys0, sys0.friction_load_vectors(),
                                    {"acceleration": acc, "N": sys0.mesh_force_rows(coeffs)}, n)


@pytest.fixture(scope="module")
def kernel():
    return _kernel(P0)


def test_the_x_force_reaches_neither_the_mesh_force_nor_y(kernel):
    # Without friction the x equations stand alone: F_f drives x and nothing else.
    scale = np.abs(kernel.kernels["N"]["a_p"]).max()
    assert np.abs(kernel.kernels["N"]["mu"]).max() <= 1e-12 * scale
    assert np.abs(kernel.kernels["acceleration"]["mu"]).max() <= 1e-12 * np.abs(kernel.kernels["acceleration"]["a_p"]).max()


@pytest.mark.parametrize("q", [P, P.replace(mu0=0.3), P.replace(friction_torque_sign="as-printed"),
                               P.replace(friction_load_sharing="full-load", friction_arm_scale=3.0)])
def test_the_kernel_applied_to_the_friction_loads_is_the_change_friction_makes(q):
    """The response of the frictionless model to u = (mu, a_p, a_g) N_1, with N_1 the solver's mesh
    force with friction, is the solver's change of the Y acceleration (the left-point rule: O(1/n))."""
    n = 2 * N_NODES
    kernel = _kernel(q.replace(mu0=0.0), n)
    ss0 = gl.periodic_steady_state(q.replace(mu0=0.0), samples_per_period=n)
    ss1 = gl.periodic_steady_state(q, samples_per_period=n)
    ff = gl.friction_factors(kernel.t, q)
    loads = {"mu": ff.mu * ss1.mesh_force, "a_p": ff.arm_p * ss1.mesh_force, "a_g": ff.arm_g * ss1.mesh_force}
    change = ss1.acceleration_of("y_p") - ss0.acceleration_of("y_p")
    predicted = kernel.response("acceleration", loads)
    assert np.abs(predicted - change).max() <= 0.05 * np.abs(change).max()
    dN = kernel.response("N", loads)
    assert np.abs(dN - (ss1.mesh_force - ss0.mesh_force)).max() <= 0.05 * np.abs(ss1.mesh_force - ss0.mesh_force).max()


def test_the_kernel_converges_with_the_nodes():
    """Left-point rule: halving the step halves the error against the solver's change."""
    errors = []
    q = P.replace(mu0=0.3)
    for n in (64, 128, 256):
        b = gl.friction_bound(q, [0.3], samples_per_period=n)
        sys0 = gl.gear_system(P0)
        t = np.arange(n) * sys0.mesh_period / n
        coeffs = sys0.coefficients(t)
        acc = sys0.state_matrices(coeffs)[:, sys0.n_positions() + 2, :]
        k = gl.periodic_green_kernel(sys0, sys0.friction_load_vectors(), {"acceleration": acc}, n)
        ss0, ss1 = (gl.periodic_steady_state(x, samples_per_period=n) for x in (P0, q))
        ff = gl.friction_factors(t, q)
        pred = k.response("acceleration", {"mu": ff.mu * ss1.mesh_force, "a_p": ff.arm_p * ss1.mesh_force,
                                           "a_g": ff.arm_g * ss1.mesh_force})
        errors.append(np.abs(pred - (ss1.acceleration_of("y_p") - ss0.acceleration_of("y_p"))).max())
        assert b.change_actual[0] <= b.change_bound[0]
    assert errors[1] < 0.7 * errors[0] and errors[2] < 0.7 * errors[1]


def test_the_kernel_needs_the_frictionless_model():
    with pytest.raises(ValueError, match="piecewise-constant.*mu0 = 0"):
        gl.periodic_green_kernel(P, {"a_p": np.zeros(11)}, {"y": np.zeros(11)}, 16)
    with pytest.raises(ValueError, match="n=4 is invalid"):
        gl.periodic_green_kernel(P0, {"a_p": np.zeros(11)}, {"y": np.zeros(11)}, 4)


@pytest.mark.parametrize("q", [P, P.replace(friction_torque_sign="as-printed"),
                               P.replace(friction_load_sharing="full-load"), P.replace(friction_arm_scale=5.0),
                               P.replace(damping_form="as-printed"),
                               P.replace(k_bx=0.1 * P.k_bx, k_by=0.1 * P.k_by, zeta_mesh=0.02)])
def test_the_bound_holds_against_the_solver(q):
    b = gl.friction_bound(q, [0.02, 0.1, 0.3, 0.6], samples_per_period=128)
    assert np.all(np.isfinite(b.change_bound))
    assert np.all(b.change_actual <= b.change_bound)
    assert np.all(np.diff(b.change_bound) > 0)  # more friction, a larger bound
    assert np.all(b.peak_ratio_actual <= b.peak_ratio_bound)
    assert np.all(b.mesh_force_change_actual <= b.mesh_force_change_bound)


@pytest.mark.parametrize("q", [P, P.replace(friction_torque_sign="as-printed", damping_form="as-printed")])
def test_no_coulomb_coefficient_doubles_the_y_peak_of_the_book_model(q):
    """The claim of the forensics chapter: for every mu0 in [0, 1) the bound stays below the paper's
    'more than two times' (computed, not assumed: the bound is what the model allows), for the model
    as corrected and with the printed Eqs. (12) and (14)."""
    b = gl.friction_bound(q, np.linspace(0.05, 0.95, 7), samples_per_period=128)
    assert np.all(b.loop_gain < 1.0)
    assert np.all(b.peak_ratio_bound < gl.FRICTION_PEAK_FACTOR)
    assert np.isnan(b.mu0_for_ratio(gl.FRICTION_PEAK_FACTOR))


def test_friction_loads_cancel_in_double_contact_under_equal_sharing():
    loads = gl.friction_loads(P)
    g = gl.gear_geometry(P)
    assert loads.force_single == pytest.approx(P.mu0, rel=1e-12)
    assert loads.force_double == pytest.approx(0.0, abs=1e-15)
    # the largest pinion arm in single contact is at the end of single contact, AC + p_b
    assert loads.torque_p == pytest.approx(P.mu0 * (g.ac + g.base_pitch) / g.r_bp, rel=1e-3)
    single = gl.friction_loads(P.replace(friction_load_sharing="single-pair"))
    assert single.force_double == pytest.approx(P.mu0, rel=1e-12)


def test_stability_depends_on_mu0_times_the_arm_scale_only():
    s = gl.friction_stability(P, [0.1, 0.5], [50.0, 10.0])
    assert s.spectral_radius[0, 0] == pytest.approx(s.spectral_radius[1, 1], rel=1e-9)
    border = gl.stability_border(P, fractions=(0.5, 0.99))
    rho = lambda x: float(np.abs(gl.floquet_multipliers(P.replace(friction_arm_scale=x / P.mu0))[0]))  # noqa: E731
    assert rho(0.999 * border.product) < 1.0 <= rho(1.001 * border.product)
    assert np.all(border.peak_ratio < gl.FRICTION_PEAK_FACTOR)


def test_bad_input_names_the_parameter():
    with pytest.raises(ValueError, match="mu0 must hold positive"):
        gl.friction_bound(P, [0.0])
    with pytest.raises(ValueError, match="arm_scale must"):
        gl.friction_stability(P, [0.1], [])
    with pytest.raises(ValueError, match="friction_arm_scale=-1.0"):
        gl.friction_stability(P, [0.1], [-1.0])
    with pytest.raises(ValueError, match="mu0=0"):
        gl.stability_border(P0)
    with pytest.raises(ValueError, match="dof='z'"):
        gl.friction_bound(P, [0.1], dof="z")


def test_no_choice_of_the_omitted_inputs_lets_friction_double_y():
    b = gl.bound_over_inputs(P, [0.1, 1.0, 30.0], [0.02, 0.2], samples_per_period=128)
    assert b.peak_ratio_bound.shape == (3, 2)
    assert np.all(np.isfinite(b.peak_ratio_bound)) and b.largest < gl.FRICTION_PEAK_FACTOR
    # each grid point is the bound of its own parameters
    q = P.replace(k_bx=30.0 * P.k_bx, k_by=30.0 * P.k_by, zeta_mesh=0.02)
    assert b.peak_ratio_bound[2, 0] == pytest.approx(gl.friction_bound(q, [P.mu0], samples_per_period=128)
                                                     .peak_ratio_bound[0], rel=1e-12)
    with pytest.raises(ValueError, match="bearing_scale"):
        gl.bound_over_inputs(P, [0.0], [0.1])


def test_the_bounds_pieces_by_hand():
    """Loop gain, small-gain step and bound evaluated here from the kernel's entries (explicit sums over
    the three loads and the nodes), against friction_bound at 1e-12: a dropped term, a missing absolute
    value or another small-gain step fails here, where the loose 'actual <= bound' would not see it."""
    n, mu = 128, 0.3
    q = P.replace(mu0=mu)
    b = gl.friction_bound(q, [mu], samples_per_period=n)
    k = _kernel(P0, n)
    w = gl.gear_geometry(P).mesh_period / n
    N0 = np.abs(gl.periodic_steady_state(P0, samples_per_period=n).mesh_force)
    ff = gl.friction_factors(k.t, q)
    loads = {"mu": ff.mu, "a_p": ff.arm_p, "a_g": ff.arm_g}

    def worst(output, weight):
        return max(sum(abs(k.kernels[output][name][i, j]) * abs(f[j]) * weight[j] * w
                       for name, f in loads.items() for j in range(n)) for i in range(n))

    ones = np.ones(n)
    L, L0 = worst("N", ones), worst("N", N0)
    dN = L0 / (1.0 - L)
    bound = worst("acceleration", N0 + dN)
    assert b.loop_gain[0] == pytest.approx(L, rel=1e-12)
    assert b.mesh_force_change_bound[0] == pytest.approx(dN, rel=1e-12)
    assert b.change_bound[0] == pytest.approx(bound, rel=1e-12)
    ss0 = gl.periodic_steady_state(P0, samples_per_period=n)
    assert b.peak_ratio_bound[0] == pytest.approx(1.0 + bound / ss0.peak_of("y_p"), rel=1e-12)


def test_the_green_kernel_converges_at_first_order():
    """Left-point rule: each halving of the step halves the error against the solver's change (ratio
    0.5 within 0.1, from 22 % at 64 nodes to 3 % at 512), so the error is the rule's and goes to zero:
    a wrong kernel, whose error would stall, cannot hide inside a few per cent at one n. (Richardson's
    extrapolation does not apply: where the switching instants fall between the nodes changes with n.)"""
    q = P.replace(mu0=0.3)
    errors = []
    for n in (64, 128, 256, 512):
        k = _kernel(P0, n)
        ss0, ss1 = (gl.periodic_steady_state(x, samples_per_period=n) for x in (P0, q))
        ff = gl.friction_factors(k.t, q)
        pred = k.response("acceleration", {"mu": ff.mu * ss1.mesh_force, "a_p": ff.arm_p * ss1.mesh_force,
                                           "a_g": ff.arm_g * ss1.mesh_force})
        change = ss1.acceleration_of("y_p") - ss0.acceleration_of("y_p")
        errors.append(np.abs(pred - change).max() / np.abs(change).max())
    ratios = np.array(errors[1:]) / np.array(errors[:-1])
    np.testing.assert_allclose(ratios, 0.5, atol=0.1)
    assert errors[-1] < 0.04


def test_the_gears_friction_torque_by_hand():
    """The largest |T_fg| / (r_bg N): in single contact, at the smallest pinion arm AC + (B - A) - p_b,
    where the gear's arm N1N2 - rho_p is longest (in double contact the two pairs' torques nearly cancel)."""
    loads = gl.friction_loads(P)
    g = gl.gear_geometry(P)
    gear_arm = g.n1n2 - (g.ac + g.path_length - g.base_pitch)
    assert loads.torque_g == pytest.approx(P.mu0 * gear_arm / g.r_bg, rel=1e-3)
    # the pinion's arm in its place would be 23 % longer: a swap of the arms fails above
    assert (g.ac + g.base_pitch) / gear_arm > 1.2


def test_the_stability_map_is_not_transposed():
    mus, scales = [0.1, 0.5, 0.9], [1.0, 30.0]
    s = gl.friction_stability(P, mus, scales)
    assert s.spectral_radius.shape == (3, 2)
    for i, m in enumerate(mus):
        for j, v in enumerate(scales):
            q = P.replace(mu0=m, friction_arm_scale=v)
            assert s.spectral_radius[i, j] == pytest.approx(np.abs(gl.floquet_multipliers(q)[0]), rel=1e-12)
    # rows that cross 1 carry their border, on the constant product mu0 x scale
    border = gl.stability_border(P, fractions=(0.5,))
    crossing = np.isfinite(s.border_scale)
    assert crossing.tolist() == [False, True, True]
    np.testing.assert_allclose(np.asarray(mus)[crossing] * s.border_scale[crossing], border.product, rtol=1e-4)


def test_the_bound_reach_is_where_the_bound_first_admits_the_ratio():
    product = gl.bound_reach(P, 2.0)
    assert 1.0 < product < 3.0  # beyond the Coulomb range mu0 < 1 of the parameters
    at = lambda x: gl.friction_bound(P.replace(friction_arm_scale=x / P.mu0), [P.mu0],  # noqa: E731
                                     samples_per_period=256).peak_ratio_bound[0]
    assert at(product) >= 2.0 > at(0.99 * product)
    with pytest.raises(ValueError, match="ratio=1.0 is invalid"):
        gl.bound_reach(P, 1.0)
    with pytest.raises(ValueError, match="mu0=0"):
        gl.bound_reach(P0, 2.0)
