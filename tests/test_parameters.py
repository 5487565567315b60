import math

import pytest

from gearlib import PARAMETER_NAMES, GearParameters
from gearlib.model.parameters import parse_assignment

CHOICES = ("damping_form", "friction_torque_sign", "friction_load_sharing", "sliding_velocity_source")
NUMERIC = [n for n in PARAMETER_NAMES if n not in CHOICES]
# Fields that accept zero (closed lower bound).
ZERO_OK = {"k_fb", "zeta_mesh", "zeta_bearing", "mu0", "friction_sign_width", "friction_arm_scale"}


def test_defaults_are_table_1():
    p = GearParameters()
    assert (p.z_p, p.z_g, p.r_p, p.r_g, p.m_p, p.m_g) == (58, 47, 40.1e-3, 32.5e-3, 0.9, 0.58)
    assert (p.n_p_rpm, p.alpha_deg, p.h_a, p.T_p, p.T_g) == (1485.0, 20.0, 1.4e-3, 36.0, 29.2)
    assert (p.k_pair, p.mu0, p.k_fb) == (1e7, 0.1, 10.0)


def test_parameters_are_immutable_and_hashable():
    p = GearParameters()
    with pytest.raises(Exception):
        p.mu0 = 0.2  # type: ignore[misc]
    assert hash(p) == hash(GearParameters())


@pytest.mark.parametrize("name", NUMERIC)
@pytest.mark.parametrize("bad", [-1.0, 0.0, math.nan, math.inf, -math.inf, "1", None, True])
def test_bad_numeric_value_names_the_field(name, bad):
    if bad == 0.0 and name in ZERO_OK:
        GearParameters(**{name: bad})  # zero is valid here
        return
    with pytest.raises(ValueError, match=name):
        GearParameters(**{name: bad})


@pytest.mark.parametrize(
    "name, value",
    [("zeta_mesh", 1.0), ("zeta_bearing", 2.0), ("mu0", 1.0), ("alpha_deg", 60.0), ("z_p", 3),
     ("z_p", 58.5), ("n_p_rpm", 1e6)],
)
def test_out_of_range_values(name, value):
    with pytest.raises(ValueError, match=name):
        GearParameters(**{name: value})


@pytest.mark.parametrize("name", CHOICES)
@pytest.mark.parametrize("bad", ["", "other", 1, None])
def test_bad_choice(name, bad):
    with pytest.raises(ValueError, match=name):
        GearParameters(**{name: bad})


def test_range_message_is_given():
    with pytest.raises(ValueError, match=r"valid range is \[0, 1\)"):
        GearParameters(mu0=-0.1)


def test_contact_ratio_outside_two_pair_model_rejected():
    with pytest.raises(ValueError, match=r"contact ratio .* \(1, 2\)"):
        GearParameters(h_a=0.2e-3)  # a short addendum: contact ratio below 1


def test_interference_rejected():
    with pytest.raises(ValueError, match="h_a"):
        GearParameters(h_a=5e-3)


def test_unequal_modules_rejected():
    with pytest.raises(ValueError, match="r_g"):
        GearParameters(r_g=30e-3)


def test_parse_assignment():
    assert parse_assignment("mu0=0.2") == ("mu0", 0.2)
    assert parse_assignment("z_p=58") == ("z_p", 58)
    assert parse_assignment("damping_form=as-printed") == ("damping_form", "as-printed")
    for bad, word in [("nope=1", "nope"), ("mu0=abc", "mu0"), ("mu0", "NAME=VALUE")]:
        with pytest.raises(ValueError, match=word):
            parse_assignment(bad)
