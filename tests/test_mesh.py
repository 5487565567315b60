import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from gearlib import (
    GearParameters,
    gear_geometry,
    mean_mesh_stiffness,
    mesh_damping,
    mesh_stiffness,
    pairs_in_contact,
    sliding_velocity,
)
from gearlib.model.mesh import mesh_segments, switching_times

from .figure_checks import textbook_geometry


def test_stiffness_is_periodic_and_doubles_in_double_contact(params):
    g = gear_geometry(params)
    T = g.mesh_period
    t = np.linspace(0, 5 * T, 50_001)[:-1]
    k = mesh_stiffness(t, params)
    assert set(np.unique(k)) == {1e7, 2e7}
    # Periodic with the mesh period (compare away from the switching instants).
    t_in = t[::997] + 1e-3 * T
    np.testing.assert_array_equal(mesh_stiffness(t_in, params), mesh_stiffness(t_in + 3 * T, params))
    # Double contact lasts (eps - 1) of each period, and the mean is eps k_pair.
    frac_double = np.mean(pairs_in_contact(t, params) == 2)
    eps = textbook_geometry(params).contact_ratio
    assert frac_double == pytest.approx(eps - 1, abs=1e-4)
    assert k.mean() == pytest.approx(eps * params.k_pair, rel=1e-4)
    assert mean_mesh_stiffness(params) == pytest.approx(eps * params.k_pair, rel=1e-12)


def test_double_contact_at_start_of_period(params):
    T = gear_geometry(params).mesh_period
    assert pairs_in_contact(0.01 * T, params) == 2
    assert pairs_in_contact(0.99 * T, params) == 1


def _torsional_damping_ratio(p):
    """Damping ratio of the torsional mesh mode of two free wheels joined by K_m and C_m at t = 0.

    Built here from the inertias and base radii alone (deflection r_bp theta_p + r_bg theta_g);
    the nonzero eigenvalue pair of the 4-state system is the mesh mode.
    """
    g = gear_geometry(p)
    r = np.array([g.r_bp, g.r_bg])
    minv = np.diag([1 / g.I_p, 1 / g.I_g])
    k, c = float(mesh_stiffness(0.0, p)), float(mesh_damping(0.0, p))
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-minv @ (k * np.outer(r, r)), -minv @ (c * np.outer(r, r))]])
    lam = np.linalg.eigvals(A)
    lam = lam[np.abs(lam) > 1e-6 * np.abs(lam).max()]
    return float(np.mean(-lam.real / np.abs(lam)))


@pytest.mark.parametrize("zeta", [0.02, 0.1, 0.3])
def test_mesh_damping_gives_the_torsional_mode_its_damping_ratio(params, zeta):
    # The equivalent-mass form is meant to damp the torsional mesh mode by exactly zeta_mesh.
    assert _torsional_damping_ratio(params.replace(zeta_mesh=zeta)) == pytest.approx(zeta, rel=1e-9)
    assert mesh_damping(0.0, params.replace(zeta_mesh=0.0)) == 0.0


def test_mesh_damping_follows_the_stiffness_wave(params):
    # C_m = 2 zeta sqrt(K_m m): sqrt(2) more damping while two pairs are in contact.
    T = gear_geometry(params).mesh_period
    c_double, c_single = mesh_damping(np.array([0.01, 0.99]) * T, params)
    assert c_double / c_single == pytest.approx(np.sqrt(2.0), rel=1e-12)


def test_eq8_per_pair_damping_rules_by_hand(params):
    """Eq. (8) read literally, n pairs each carrying a force: the summed damping with each pair's own
    k_pair ('pair': n 2 zeta sqrt(k_pair m_e)) and with the mesh stiffness n k_pair ('mesh':
    n 2 zeta sqrt(n k_pair m_e)), in single (n = 1) and double (n = 2) contact."""
    g = gear_geometry(params)
    T = g.mesh_period
    one = 2 * params.zeta_mesh * np.sqrt(params.k_pair * g.equivalent_mass)
    t = np.array([0.01, 0.99]) * T  # double, then single contact
    pair = params.replace(mesh_force_form="per-pair-sum")
    mesh = pair.replace(per_pair_damping="mesh")
    np.testing.assert_allclose(mesh_stiffness(t, pair), [4 * params.k_pair, params.k_pair], rtol=1e-15)
    np.testing.assert_allclose(mesh_damping(t, pair), [2 * one, one], rtol=1e-12)
    np.testing.assert_allclose(mesh_damping(t, mesh), [2 * np.sqrt(2) * one, one], rtol=1e-12)
    with pytest.raises(ValueError, match="per_pair_damping='mesh' applies only with mesh_force_form='per-pair-sum'"):
        params.replace(per_pair_damping="mesh")


def test_as_printed_damping(params):
    # Eq. (12) as printed, with Table 1's numbers by hand: I_p + I_g = 1.0299e-3 kg m^2, K_m = 2e7 N/m,
    # C_m = 2 x 0.1 x sqrt(2e7 x 1.0299e-3) = 28.70 N s/m.
    p = params.replace(damping_form="as-printed")
    assert mesh_damping(0.0, p) == pytest.approx(28.70, abs=0.01)
    # It damps the torsional mode about 14 times less than intended (MODEL-NOTES).
    assert _torsional_damping_ratio(params) / _torsional_damping_ratio(p) == pytest.approx(14, rel=0.05)


def test_segments_cover_the_period(params):
    segs = mesh_segments(params)
    T = gear_geometry(params).mesh_period
    assert segs[0].t_start == 0 and segs[-1].t_end == pytest.approx(T)
    # On each segment the number of pairs and the sign of every pair's sliding velocity are constant.
    for s in segs:
        t = np.linspace(s.t_start, s.t_end, 52)[1:-1]
        n = pairs_in_contact(t, params)
        assert np.all(n == s.n_pairs)
        vs = sliding_velocity(t, params)
        for i in range(2):
            signs = set(np.sign(vs[i][np.isfinite(vs[i])]))
            assert len(signs) <= 1
    # double contact, single contact in the approach, single contact in the recess
    assert [s.n_pairs for s in segs] == [2, 1, 1]


def test_switching_times_are_the_jumps_of_the_model(params):
    # Located numerically: the end of double contact (a step of K_m) and the pitch crossing (the zero of
    # pair 0's sliding velocity), then looked up in switching_times.
    T = gear_geometry(params).mesh_period
    ts = switching_times(params, 2 * T)
    t_pitch = brentq(lambda t: sliding_velocity(t, params)[0], 0.0, 0.999 * T, xtol=1e-20, rtol=1e-15)
    lo, hi = 0.0, T * 0.999  # two pairs at lo, one at hi
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if pairs_in_contact(mid, params) == 2 else (lo, mid)
    for t_event in (t_pitch, hi):
        for k in (0, 1):
            assert np.min(np.abs(ts - (t_event + k * T))) < 1e-9 * T
    assert ts[0] == 0.0 and ts[-1] == 2 * T
    assert ts.size == 2 + 2 * 3 - 1  # both ends, three switches per period, the one at T counted once
    assert np.all(np.diff(ts) > 0)


@settings(max_examples=30, deadline=None)
@given(h_a=st.floats(1.1e-3, 1.55e-3), n=st.floats(200, 3000))
def test_mean_stiffness_for_any_valid_geometry(h_a, n):
    p = GearParameters(h_a=h_a, n_p_rpm=n)
    T = gear_geometry(p).mesh_period
    t = (np.arange(20_000) + 0.5) / 20_000 * T
    assert mesh_stiffness(t, p).mean() == pytest.approx(mean_mesh_stiffness(p), rel=2e-4)
