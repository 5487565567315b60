"""Potential-energy tooth-pair stiffness with a root crack (gearlib.model.tooth_stiffness).

Sources of the checks (full references in the module docstring):

* ISO 6336-1:2006 method B: single stiffness c' of solid spur gears; coefficients C1..C9, C_M = 0.8,
  C_R = 1 and the rack factor C_B as implemented (and checked against ISO/TR 6336-30) in
  G. Reboucas' Drivetrain code (github.com/gfsReboucas/Drivetrain, Gear_Set.m).
* Tian (2004) / Wu, Zuo & Parey (2008): bending, shear and axial-compression integrals in Tian's
  angle variable; Chen & Shao (2011): the same with the uniform root crack.
* Yang & Lin (1987): Hertzian contact stiffness pi E b / (4 (1 - nu^2)).
* Involute geometry (e.g. ISO 21771): tooth thickness s(r) = 2 r (pi / (2 z) + inv(alpha) - inv(alpha_r)).
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from gearlib import GearParameters, gear_geometry
from gearlib.model.tooth_stiffness import (
    Crack,
    ToothProperties,
    max_crack_depth,
    pair_stiffness,
    pe_mesh_stiffness,
    tooth_compliances,
    tooth_geometry,
)

TOOTH = ToothProperties()
TERMS = ("hertz", "bending_p", "shear_p", "axial_p", "fillet_p", "bending_g", "shear_g", "axial_g", "fillet_g")


def _path(p: GearParameters, n: int = 101) -> np.ndarray:
    g = gear_geometry(p)
    return np.linspace(g.ac, g.ac + g.path_length, n)


def _standard_pair(z_p: int, z_g: int, module: float = 2e-3) -> GearParameters:
    """A standard pair (addendum = module) of the given tooth numbers; other fields as Table 1."""
    return GearParameters(z_p=z_p, z_g=z_g, r_p=z_p * module / 2, r_g=z_g * module / 2, h_a=module)


# --- independent check: ISO 6336-1 ---------------------------------------------------------------


# --- the PE terms against their published forms ---------------------------------------------------


def _tian_alpha_f(z: int, r: float, alpha: float, dedendum: float = 1.25) -> tuple[float, float, float]:
    """alpha_2, r_b and Tian's alpha where the involute meets the root circle (root above base)."""
    r_b, r_f = r * math.cos(alpha), r - dedendum * 2 * r / z
    alpha_2 = math.pi / (2 * z) + math.tan(alpha) - alpha
    return alpha_2, r_b, alpha_2 - math.sqrt((r_f / r_b) ** 2 - 1)


def test_cracked_pinion_terms_equal_the_uniform_crack_integrals(params):
    # Chen & Shao (2011) / Wu et al. (2008), crack through the face width: sections thicker than the
    # tip distance h_q = h_root - q sin(nu) have thickness h + h_q, i.e. the integrands become
    # 12 {...}^2 (a2 - a) cos a / (E L [sin a + (a2 - a) cos a + h_q/r_b]^3) (bending) and
    # 2.4 (1 + nu) cos^2 a1 (a2 - a) cos a / (E L [... + h_q/r_b]) (shear) from a_g, where the involute's
    # half thickness equals h_q, down to the root; above a_g the healthy ones. When the contact point
    # itself lies where h > h_q (low on the flank, deep crack), the whole loaded part is cracked.
    p = params
    E, L, nu = TOOTH.youngs_modulus, TOOTH.face_width, TOOTH.poisson_ratio
    a2, r_b, a_f = _tian_alpha_f(p.z_p, p.r_p, math.radians(p.alpha_deg))
    crack = Crack(depth=1.0e-3, angle_deg=45.0)
    h_root = r_b * (math.sin(a_f) + (a2 - a_f) * math.cos(a_f))
    hq = (h_root - crack.depth * math.sin(math.radians(crack.angle_deg))) / r_b
    rho = _path(p, 5)
    c = tooth_compliances(rho, p, TOOTH, crack)
    cases = set()

    def sec(a: float) -> float:
        return math.sin(a) + (a2 - a) * math.cos(a)

    a_h = brentq(lambda a: sec(a) - hq, -math.pi / 2, a_f)
    for i, r in enumerate(rho):
        a1 = r / r_b - a2

        def arm(a: float) -> float:
            return 1 + math.cos(a1) * ((a2 - a) * math.sin(a) - math.cos(a))

        a_g = max(a_h, -a1)
        cases.add(a_g > -a1)
        kb = (quad(lambda a: 3 * arm(a) ** 2 * (a2 - a) * math.cos(a) / (2 * E * L * sec(a) ** 3), -a1, a_g,
                   epsabs=0, epsrel=1e-12)[0]
              + quad(lambda a: 12 * arm(a) ** 2 * (a2 - a) * math.cos(a) / (E * L * (sec(a) + hq) ** 3), a_g, a_f,
                     epsabs=0, epsrel=1e-12)[0])
        ks = (quad(lambda a: 1.2 * (1 + nu) * math.cos(a1) ** 2 * (a2 - a) * math.cos(a) / (E * L * sec(a)), -a1, a_g,
                   epsabs=0, epsrel=1e-12)[0]
              + quad(lambda a: 2.4 * (1 + nu) * math.cos(a1) ** 2 * (a2 - a) * math.cos(a) / (E * L * (sec(a) + hq)),
                     a_g, a_f, epsabs=0, epsrel=1e-12)[0])
        assert c.bending_p[i] == pytest.approx(kb, rel=1e-9)
        assert c.shear_p[i] == pytest.approx(ks, rel=1e-9)
    assert cases == {True, False}  # both of Chen & Shao's cases occur along the path


def test_hertz_term_is_yang_and_lin_constant(params):
    c = tooth_compliances(_path(params), params, TOOTH)
    k_h = math.pi * TOOTH.youngs_modulus * TOOTH.face_width / (4 * (1 - TOOTH.poisson_ratio**2))
    np.testing.assert_allclose(1 / c.hertz, k_h, rtol=1e-14)


def test_root_circle_above_base_circle_from_z_42_and_root_thickness_is_the_involutes():
    # r_f > r_b  <=>  z (1 - cos 20 deg) > 2 h_fP / m = 2.5  <=>  z >= 42 (the brief's "z > ~41").
    for z, above in ((41, False), (42, True)):
        p = _standard_pair(z, z)
        assert tooth_geometry(p, TOOTH).pinion.root_above_base is above
    # Table 1: both wheels; the root half thickness is the involute's at r_f (ISO 21771 thickness).
    p = GearParameters()
    alpha = math.radians(p.alpha_deg)
    for w, z, r in ((tooth_geometry(p, TOOTH).pinion, 58, p.r_p), (tooth_geometry(p, TOOTH).gear, 47, p.r_g)):
        assert w.root_above_base
        r_f = r - 1.25 * 2 * r / z
        alpha_r = math.acos(r * math.cos(alpha) / r_f)
        half_angle = math.pi / (2 * z) + (math.tan(alpha) - alpha) - (math.tan(alpha_r) - alpha_r)
        assert w.root_half_thickness == pytest.approx(r_f * math.sin(half_angle), rel=1e-12)


# --- limit cases of the crack ---------------------------------------------------------------------


def test_zero_crack_gives_exactly_the_healthy_curve(params):
    rho = _path(params)
    np.testing.assert_array_equal(pair_stiffness(rho, params, TOOTH, Crack(0.0)), pair_stiffness(rho, params, TOOTH))
    np.testing.assert_array_equal(pe_mesh_stiffness(np.linspace(0, 1e-3, 50), params, TOOTH, Crack(0.0)),
                                  pe_mesh_stiffness(np.linspace(0, 1e-3, 50), params, TOOTH))


def test_crack_lowers_the_stiffness_everywhere_and_more_the_deeper_it_is(params):
    # Thinner sections can only add compliance (t = h + min(h, h_q) <= 2 h), and the root sections are
    # in every position's integral, so the drop is strict at every position.
    rho = _path(params)
    q_max = max_crack_depth(params, TOOTH)
    k = np.array([pair_stiffness(rho, params, TOOTH, Crack(q)) for q in np.linspace(0, q_max, 9)])
    assert np.all(np.diff(k, axis=0) < 0)
    # Deeper cracks act over more of the path: the loss grows towards the pinion's tip, where the
    # bending arm is longest (Chen & Shao 2011, Fig. of the cracked mesh stiffness).
    loss = 1 - k[-1] / k[0]
    assert loss[-1] > loss[0]


def test_crack_is_a_pinion_tooth_property(params):
    # Only the cracked tooth's bending and shear change (Chen & Shao 2011); the gear tooth, the
    # contact, the axial compression and the fillet foundation are untouched.
    rho = _path(params)
    healthy = tooth_compliances(rho, params, TOOTH)
    cracked = tooth_compliances(rho, params, TOOTH, Crack(0.5 * max_crack_depth(params, TOOTH)))
    for name in TERMS:
        if name in ("bending_p", "shear_p"):
            assert np.all(getattr(cracked, name) > getattr(healthy, name))
        else:
            np.testing.assert_array_equal(getattr(cracked, name), getattr(healthy, name))


def test_crack_changes_the_mesh_stiffness_only_while_the_cracked_tooth_is_in_contact(params):
    # The cracked tooth enters at A at t = 0 and leaves at B after AB / (r_bp omega_p) = eps T; it is
    # back z_p mesh periods later. Offsets keep the samples off the switching instants.
    g = gear_geometry(params)
    T = g.mesh_period
    t = (np.arange(0, 2 * params.z_p * 40) + 0.37) * T / 40
    crack = Crack(0.75 * max_crack_depth(params, TOOTH))
    healthy = pe_mesh_stiffness(t, params, TOOTH)
    cracked = pe_mesh_stiffness(t, params, TOOTH, crack)
    loaded = np.mod(t, params.z_p * T) < g.contact_ratio * T
    assert np.all(cracked[loaded] < healthy[loaded])
    np.testing.assert_array_equal(cracked[~loaded], healthy[~loaded])
    # Healthy: periodic with the mesh period, and between one and two pairs' stiffness.
    np.testing.assert_allclose(healthy[: 40 * 5], healthy[40 : 40 * 6], rtol=1e-9)
    k_pair = pair_stiffness(_path(params), params, TOOTH)
    assert k_pair.min() <= healthy.min() and healthy.max() <= 2 * k_pair.max()


def test_deepest_allowed_crack_reaches_the_centreline(params):
    # Tip on the centreline: q = h_root / sin(angle) (2.15 mm at 45 deg for Table 1's pinion).
    w = tooth_geometry(params, TOOTH).pinion
    q_max = max_crack_depth(params, TOOTH, 45.0)
    assert q_max == pytest.approx(w.root_half_thickness / math.sin(math.radians(45.0)), rel=1e-12)
    assert q_max == pytest.approx(2.152e-3, abs=1e-6)
    k = pair_stiffness(_path(params), params, TOOTH, Crack(q_max))
    assert np.all(np.isfinite(k)) and np.all(k > 0)
    with pytest.raises(ValueError, match=r"depth=.*valid range is \[0, 0\.00215218\] m"):
        pair_stiffness(_path(params), params, TOOTH, Crack(1.001 * q_max))


# --- scaling and sanity ---------------------------------------------------------------------------


def test_every_term_is_proportional_to_face_width(params):
    rho = _path(params)
    crack = Crack(1e-3)
    narrow = tooth_compliances(rho, params, TOOTH, crack)
    wide = tooth_compliances(rho, params, ToothProperties(face_width=3 * TOOTH.face_width), crack)
    for name in TERMS:
        np.testing.assert_allclose(getattr(wide, name), getattr(narrow, name) / 3, rtol=1e-12)
    # ... so a face width can be chosen to reproduce the paper's k_pair at the pitch point.
    k_pitch = pair_stiffness(gear_geometry(params).pitch_arm_p, params, TOOTH)
    b = TOOTH.face_width * params.k_pair / k_pitch
    assert pair_stiffness(gear_geometry(params).pitch_arm_p, params, ToothProperties(face_width=b)) == pytest.approx(
        params.k_pair, rel=1e-12)


def test_curve_is_positive_finite_and_follows_rho_p_shape(params):
    rho = _path(params, 201)
    for crack in (None, Crack(max_crack_depth(params, TOOTH))):
        k = pair_stiffness(rho, params, TOOTH, crack)
        assert k.shape == rho.shape
        assert np.all(np.isfinite(k)) and np.all(k > 0)
    grid = rho[:6].reshape(2, 3)
    assert pair_stiffness(grid, params, TOOTH).shape == (2, 3)
    assert np.ndim(pair_stiffness(float(rho[3]), params, TOOTH)) == 0


# --- bad inputs -----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("face_width", 0.0),
        ("face_width", "10 mm"),
        ("youngs_modulus", -2e11),
        ("poisson_ratio", 0.5),
        ("poisson_ratio", -0.1),
        ("dedendum_coefficient", 0.0),
        ("root_fillet_coefficient", -0.1),
        ("bore_ratio", 0.9),
        ("bore_ratio", float("nan")),
    ],
)
def test_bad_tooth_properties_name_the_field_and_range(field, value):
    with pytest.raises(ValueError, match=rf"{field}=.*(valid range|must be)"):
        ToothProperties(**{field: value})


@pytest.mark.parametrize(
    ("field", "value"), [("depth", -1e-4), ("depth", float("inf")), ("angle_deg", 0.0), ("angle_deg", 95.0)]
)
def test_bad_crack_names_the_field_and_range(field, value):
    with pytest.raises(ValueError, match=rf"{field}=.*valid range"):
        Crack(**{field: value})


def test_geometry_that_the_model_cannot_take_is_rejected(params):
    with pytest.raises(ValueError, match=r"dedendum_coefficient=0\.9.*addendum"):
        tooth_geometry(params, ToothProperties(dedendum_coefficient=0.9))  # 1.24 mm < h_a = 1.4 mm
    with pytest.raises(ValueError, match=r"root_fillet_coefficient=0\.6.*valid range is \[0, 0\.47"):
        tooth_geometry(params, ToothProperties(root_fillet_coefficient=0.6))
    g = gear_geometry(params)
    with pytest.raises(ValueError, match=r"rho_p=.*path of contact"):
        pair_stiffness([g.ac, g.ac - 1e-4], params, TOOTH)
    with pytest.raises(ValueError, match=r"rho_p=nan"):
        pair_stiffness(float("nan"), params, TOOTH)
