import math

import pytest

from gearlib import GearParameters, gear_geometry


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


def test_arms_and_pitch_point(params):
    g = gear_geometry(params)
    # AC + AB + FB = N1N2, and the pitch point lies between A and B.
    assert g.ac + g.path_length + g.fb == pytest.approx(g.n1n2, rel=1e-14)
    assert g.ac < g.pitch_arm_p < g.ac + g.path_length
    assert g.pitch_arm_p == pytest.approx(g.r_bp * math.tan(math.radians(20)), rel=1e-14)


def test_frequencies_and_speeds(params):
    g = gear_geometry(params)
    assert g.gmf_hz == pytest.approx(58 * 1485 / 60)  # 1435.5 Hz
    assert g.pinion_shaft_hz == pytest.approx(24.75)
    assert g.mesh_period == pytest.approx(1 / 1435.5)
    # Nominal kinematics: equal base-circle speeds, so the gear turns at 1832.3 rpm (Table 1: 1832.6).
    assert g.r_bp * g.omega_p == pytest.approx(g.r_bg * g.omega_g, rel=1e-14)
    assert g.n_g_rpm == pytest.approx(1832.26, abs=0.01)


def test_inertias_and_equivalent_mass(params):
    g = gear_geometry(params)
    assert g.I_p == pytest.approx(0.5 * 0.9 * 0.0401**2)
    assert g.I_g == pytest.approx(0.5 * 0.58 * 0.0325**2)
    # m_e is the mass of the torsional mesh mode: 1/m_e = r_bp^2/I_p + r_bg^2/I_g.
    assert 1 / g.equivalent_mass == pytest.approx(g.r_bp**2 / g.I_p + g.r_bg**2 / g.I_g)
    assert g.equivalent_mass == pytest.approx(0.20, abs=0.005)


def test_static_torque_balance_of_table_1():
    p = GearParameters()
    assert p.T_g == pytest.approx(p.T_p * p.r_g / p.r_p, rel=2e-3)
