import math

import numpy as np
import pytest
from scipy.linalg import eig

from gearlib import GearParameters, gear_geometry

from .figure_checks import (
    line_of_action_frame,
    measured_mesh_period,
    stiffness_rises,
    tip_circle_crossing,
)


def test_contact_ratio_from_textbook_formula(params):
    # Independent route: path of contact = sqrt(ra_p^2 - rb_p^2) + sqrt(ra_g^2 - rb_g^2) - a sin(alpha),
    # base pitch = pi m cos(alpha) with the module of the pinion.
    a = params.r_p + params.r_g
    al = math.radians(20)
    rb = lambda r: r * math.cos(al)  # noqa: E731
    path = (
        math.sqrt((params.r_p + params.h_a) ** 2 - rb(params.r_p) ** 2)
        + math.sqrt((params.r_g + params.h_a) ** 2 - rb(params.r_g) ** 2)
        - a * math.sin(al)
    )
    pb = math.pi * (2 * params.r_p / params.z_p) * math.cos(al)
    g = gear_geometry(params)
    assert g.contact_ratio == pytest.approx(path / pb, rel=1e-12)
    assert g.contact_ratio == pytest.approx(1.7814, abs=1e-4)  # hand calculation
    assert g.contact_ratio_printed == 1.7822


@pytest.mark.parametrize("h_a", [1.4e-3, 0.8e-3, 1.58e-3])
def test_arms_from_a_plane_construction(h_a):
    # Build the mesh in the plane: centres a = r_p + r_g apart, the line of action through the pitch
    # point at the pressure angle, the start A where it meets the gear's tip circle and the end B where
    # it meets the pinion's. AC, FB, AB and the pitch arm are then plain distances.
    p = GearParameters(h_a=h_a)
    g = gear_geometry(p)
    f = line_of_action_frame(p)
    s_a = tip_circle_crossing(f.O2, p.r_g + h_a, f.N1, f.u)[0]  # first crossing from N1: entry
    s_b = tip_circle_crossing(f.O1, p.r_p + h_a, f.N1, f.u)[1]  # beyond P: exit
    B = f.N1 + s_b * f.u
    assert g.ac == pytest.approx(s_a, rel=1e-12)
    assert g.fb == pytest.approx(np.linalg.norm(f.N2 - B), rel=1e-12)
    assert g.path_length == pytest.approx(s_b - s_a, rel=1e-12)
    assert g.n1n2 == pytest.approx(np.linalg.norm(f.N2 - f.N1), rel=1e-12)
    # The pitch point: on the centre line, at r_bp tan(alpha) from N1 (Table 1 inputs only).
    assert g.pitch_arm_p == pytest.approx(np.linalg.norm(f.P - f.N1), rel=1e-12)
    assert g.pitch_arm_p == pytest.approx(p.r_p * math.cos(math.radians(20)) * math.tan(math.radians(20)), rel=1e-12)
    assert s_a < g.pitch_arm_p < s_b
    # N1 and N2 are tangent points: at the base radii from the centres.
    assert np.linalg.norm(f.N1 - f.O1) == pytest.approx(g.r_bp, rel=1e-12)
    assert np.linalg.norm(f.N2 - f.O2) == pytest.approx(g.r_bg, rel=1e-12)


def test_mesh_frequency_is_the_measured_period_of_the_stiffness(params):
    g = gear_geometry(params)
    T_measured = measured_mesh_period(params)
    assert g.mesh_period == pytest.approx(T_measured, rel=1e-9)
    assert g.gmf_hz == pytest.approx(1.0 / T_measured, rel=1e-9)
    assert g.gmf_hz == pytest.approx(1435.5, abs=0.05)  # hand calculation from Table 1
    # One pinion revolution (Table 1: 1485 rpm) engages each of its 58 teeth once.
    t_rev = 60.0 / params.n_p_rpm
    assert g.pinion_shaft_hz == pytest.approx(1.0 / t_rev, rel=1e-12)
    rises = stiffness_rises(params, 0.5 * g.mesh_period, t_rev + 0.5 * g.mesh_period, n=60_000)
    assert rises.size == params.z_p


def test_gear_speed_and_mesh_frequency_of_the_gear(params):
    g = gear_geometry(params)
    # Base-radius kinematics: 1832.3 rpm; Table 1 prints 1832.6 (= 1485 z_p / z_g, the tooth ratio).
    assert g.n_g_rpm == pytest.approx(1832.26, abs=0.01)
    assert g.n_g_rpm == pytest.approx(1832.6, rel=3e-4)
    # Both wheels see the same mesh frequency, up to the rounding of Table 1's radii (0.02 %).
    assert params.z_g * g.gear_shaft_hz == pytest.approx(g.gmf_hz, rel=3e-4)
    # No slip at the pitch point: the pitch circles (radii 40.1 and 32.5 mm) have equal speeds.
    assert g.omega_g * params.r_g == pytest.approx(g.omega_p * params.r_p, rel=1e-12)


def test_inertias_and_equivalent_mass(params):
    g = gear_geometry(params)
    # Solid discs: I = integral of r^2 dm over the disc, by quadrature.
    for I, m, R in ((g.I_p, params.m_p, params.r_p), (g.I_g, params.m_g, params.r_g)):
        r = np.linspace(0.0, R, 20_001)
        dm = m / (math.pi * R**2) * 2 * math.pi * r  # mass per unit radius
        assert I == pytest.approx(np.trapezoid(r**2 * dm, r), rel=1e-7)
    # m_e is the mass of the torsional mesh mode: a mesh spring k between two free wheels (deflection
    # r_bp theta_p + r_bg theta_g) vibrates at sqrt(k / m_e).
    k = 1.0e7
    r = np.array([g.r_bp, g.r_bg])
    lam = eig(k * np.outer(r, r), np.diag([g.I_p, g.I_g]), right=False).real
    assert lam.max() == pytest.approx(k / g.equivalent_mass, rel=1e-9)
    assert g.equivalent_mass == pytest.approx(0.20, abs=0.005)  # hand calculation


def test_static_torque_balance_of_table_1():
    p = GearParameters()
    assert p.T_g == pytest.approx(p.T_p * p.r_g / p.r_p, rel=2e-3)


def test_valid_addendum_range_is_where_the_model_holds():
    from gearlib.model.geometry import contact_ratio_of, valid_addendum_range

    p = GearParameters()
    lo, hi = valid_addendum_range(p)
    assert lo < p.h_a < hi
    # the ends are where the contact ratio reaches 1 and 2 (neither wheel interferes here)
    assert contact_ratio_of(p.replace(h_a=lo * (1 + 1e-9))) == pytest.approx(1.0, abs=1e-6)
    assert contact_ratio_of(p.replace(h_a=hi * (1 - 1e-9))) == pytest.approx(2.0, abs=1e-6)
    for h in (lo * (1 - 1e-6), hi * (1 + 1e-6)):
        with pytest.raises(ValueError, match="contact ratio"):
            p.replace(h_a=h)
    # a wider pressure angle shortens the path per unit addendum: the range moves up
    wide = valid_addendum_range(p.replace(alpha_deg=25.0))
    assert wide[0] > lo
