import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gearlib import GearParameters, gear_geometry, mean_mesh_stiffness, mesh_damping, mesh_stiffness, pairs_in_contact
from gearlib.mesh import mesh_segments, switching_times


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
    assert frac_double == pytest.approx(g.contact_ratio - 1, abs=1e-4)
    assert k.mean() == pytest.approx(mean_mesh_stiffness(params), rel=1e-4)


def test_double_contact_at_start_of_period(params):
    T = gear_geometry(params).mesh_period
    assert pairs_in_contact(0.01 * T, params) == 2
    assert pairs_in_contact(0.99 * T, params) == 1


def test_damping_forms(params):
    g = gear_geometry(params)
    c_eq = mesh_damping(0.0, params)
    c_pr = mesh_damping(0.0, params.replace(damping_form="as-printed"))
    assert c_eq == pytest.approx(2 * 0.1 * np.sqrt(2e7 * g.equivalent_mass))
    assert c_pr == pytest.approx(2 * 0.1 * np.sqrt(2e7 * (g.I_p + g.I_g)))
    assert c_eq / c_pr == pytest.approx(14, rel=0.05)  # MODEL-NOTES: about 14 times less as printed


def test_segments_cover_the_period(params):
    segs = mesh_segments(params)
    T = gear_geometry(params).mesh_period
    assert segs[0].t_start == 0 and segs[-1].t_end == pytest.approx(T)
    for a, b in zip(segs[:-1], segs[1:]):
        assert a.t_end == b.t_start
    # double contact, single contact in the approach, single contact in the recess
    assert [s.n_pairs for s in segs] == [2, 1, 1]


def test_switching_times_include_pitch_crossings(params):
    g = gear_geometry(params)
    T = g.mesh_period
    ts = switching_times(params, 2 * T)
    t_pitch = (g.pitch_arm_p - g.ac) / (g.r_bp * g.omega_p)
    assert np.any(np.isclose(ts, t_pitch, rtol=0, atol=1e-15))
    assert np.any(np.isclose(ts, T + t_pitch, rtol=0, atol=1e-15))
    assert np.all(np.diff(ts) > 0)


@settings(max_examples=30, deadline=None)
@given(h_a=st.floats(1.1e-3, 1.55e-3), n=st.floats(200, 3000))
def test_mean_stiffness_for_any_valid_geometry(h_a, n):
    p = GearParameters(h_a=h_a, n_p_rpm=n)
    T = gear_geometry(p).mesh_period
    t = (np.arange(20_000) + 0.5) / 20_000 * T
    assert mesh_stiffness(t, p).mean() == pytest.approx(mean_mesh_stiffness(p), rel=2e-4)
