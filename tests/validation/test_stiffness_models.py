"""The tooth-stiffness presets (gearlib.model.tooth_stiffness.STIFFNESS_MODELS) against their published
forms evaluated by hand, and against ISO 6336-1.

Sources and how they are used:

* Tian (2004), Wu, Zuo & Parey (2008): the bending, shear and axial energies in Tian's angle variable,
  1/k_b = int 3 {1 + cos a1 [(a2 - a) sin a - cos a]}^2 (a2 - a) cos a / (2 E L [sin a + (a2 - a) cos a]^3) da
  (and the shear and axial forms below), from the contact point a = -a1 to the clamped section; the
  uniform root crack thins every section thicker than h_q = h_root - q sin(nu) to h + h_q. Evaluated
  here by scipy.integrate.quad (rel 1e-12), written out from those forms, not from gearlib's code.
* The straight flank below the base circle (root clamp, root circle below it): closed form, the section
  constant, the moment linear in the height.
* Sainsot, Velex & Duverger (2004): the fillet-foundation formula with their Table 1 coefficients.
* Yang & Lin (1987): Hertz, pi E L / (4 (1 - nu^2)).
* ISO 6336-1:2006 method B: c' and c_gamma_alpha = c' (0.75 eps + 0.25).

No stiffness value printed in Tian (2004), Wu et al. (2008), Sainsot et al. (2004) or Chen & Shao (2011)
was reachable offline when these tests were written; none is used.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from gearlib import (
    STIFFNESS_MODELS, Crack, GearParameters, ToothProperties, book_pair, gear_geometry, iso6336_stiffness,
    max_crack_depth, pair_stiffness, stiffness_model_comparison, tooth_compliances, wu2008_pair,
)

WU = wu2008_pair()
BOOK = book_pair()
CASES = {"table1": BOOK, "wu2008": WU}

SAINSOT = {  # A..F of X* = A/th^2 + B h^2 + C h/th + D/th + E h + F (Sainsot et al. 2004, Table 1)
    "L": (-5.574e-5, -1.9986e-3, -2.3015e-4, 4.7702e-3, 0.0271, 6.8045),
    "M": (60.111e-5, 28.100e-3, -83.431e-4, -9.9256e-3, 0.1624, 0.9086),
    "P": (-50.952e-5, 185.50e-3, 0.0538e-4, 53.300e-3, 0.2895, 0.9236),
    "Q": (-6.2042e-5, 9.0889e-3, -4.0964e-4, 7.8297e-3, -0.1472, 0.6904),
}


def _hand_tooth(z, r, alpha, arm, tooth, q=0.0, nu_deg=45.0):
    """Bending, shear, axial and fillet compliances of one tooth loaded at ``arm``, written out from the
    published forms (see the module docstring), with a uniform root crack of depth ``q``."""
    E, L, nu = tooth.youngs_modulus, tooth.face_width, tooth.poisson_ratio
    G = E / (2 * (1 + nu))
    m = 2 * r / z
    r_b, r_f = r * math.cos(alpha), r - tooth.dedendum_coefficient * m
    a2 = math.pi / (2 * z) + math.tan(alpha) - alpha
    a1 = arm / r_b - a2

    def sec(a):  # half thickness / r_b at Tian's angle a
        return math.sin(a) + (a2 - a) * math.cos(a)

    root_clamp_above = tooth.clamp == "root" and r_f > r_b
    a_end = a2 - math.sqrt((r_f / r_b) ** 2 - 1) if root_clamp_above else a2
    flank = tooth.clamp == "root" and r_f <= r_b
    h_root = r_b * sec(a_end)
    hq = (h_root - q * math.sin(math.radians(nu_deg))) / r_b if q > 0 else math.inf

    def t_over_2rb(a):  # section thickness / (2 r_b), thinned by the crack where it is thicker than h_q
        return sec(a) if sec(a) <= hq else 0.5 * (sec(a) + hq)

    def arm_term(a):
        return 1 + math.cos(a1) * ((a2 - a) * math.sin(a) - math.cos(a))

    # split the integrals where the crack begins to thin the sections (a kink of the integrand)
    pts = [a for a in np.linspace(-a1, a_end, 2001)[1:-1] if (sec(a) - hq) * (sec(a + 1e-9) - hq) <= 0]
    opts = dict(epsabs=0, epsrel=1e-12, points=pts or None, limit=200)
    kb = quad(lambda a: 3 * arm_term(a) ** 2 * (a2 - a) * math.cos(a) / (2 * E * L * t_over_2rb(a) ** 3),
              -a1, a_end, **opts)[0]
    ks = quad(lambda a: 1.2 * (1 + nu) * (a2 - a) * math.cos(a) * math.cos(a1) ** 2 / (E * L * t_over_2rb(a)),
              -a1, a_end, **opts)[0]
    ka = quad(lambda a: (a2 - a) * math.cos(a) * math.sin(a1) ** 2 / (2 * E * L * sec(a)), -a1, a_end,
              epsabs=0, epsrel=1e-12)[0]
    if flank:  # straight flank of half thickness r_b sin(a2) from the root circle up to the base circle
        h = r_b * math.sin(a2)
        a3 = math.asin(h / r_f)
        length = r_b * math.cos(a2) - r_f * math.cos(a3)
        thin = (h + min(h, hq * r_b)) / (2 * h)  # the crack's section over the healthy one
        kb += ((1 - r_f / r_b * math.cos(a1) * math.cos(a3)) ** 3 - (1 - math.cos(a1) * math.cos(a2)) ** 3) / (
            2 * E * L * math.cos(a1) * math.sin(a2) ** 3) / thin**3
        ks += 1.2 * math.cos(a1) ** 2 * length / (G * L * 2 * h) / thin
        ka += math.sin(a1) ** 2 * length / (E * L * 2 * h)
    kf = 0.0
    if tooth.fillet_foundation:
        rho_f, h_f = tooth.root_fillet_coefficient, tooth.dedendum_coefficient
        th = (math.pi / 2 + 2 * (h_f - rho_f) * math.tan(alpha) + 2 * rho_f / math.cos(alpha)) / z
        hfi = 1 / tooth.bore_ratio
        X = {k: A / th**2 + B * hfi**2 + C * hfi / th + D / th + E_ * hfi + F
             for k, (A, B, C, D, E_, F) in SAINSOT.items()}
        u = (r_b / math.cos(a1) - r_f * math.cos(th)) / (2 * r_f * th)
        kf = math.cos(a1) ** 2 / (E * L) * (X["L"] * u**2 + X["M"] * u + X["P"] * (1 + X["Q"] * math.tan(a1) ** 2))
    return kb, ks, ka, kf


def _arms(p):
    g = gear_geometry(p)
    return np.array([g.ac + 0.02 * g.path_length, g.pitch_arm_p, g.ac + 0.6 * g.path_length,
                     g.ac + 0.97 * g.path_length])


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("model", STIFFNESS_MODELS)
@pytest.mark.parametrize("crack_fraction", [0.0, 0.5, 1.0])
def test_each_preset_equals_its_published_terms_evaluated_by_hand(case, model, crack_fraction):
    c = CASES[case]
    p = c.params
    tooth = ToothProperties.from_model(model, face_width=c.tooth.face_width)
    alpha = math.radians(p.alpha_deg)
    g = gear_geometry(p)
    q = crack_fraction * max_crack_depth(p, tooth)
    crack = Crack(depth=q) if q > 0 else None
    rho = _arms(p)
    got = tooth_compliances(rho, p, tooth, crack)
    k = pair_stiffness(rho, p, tooth, crack)
    hertz = 4 * (1 - tooth.poisson_ratio**2) / (math.pi * tooth.youngs_modulus * tooth.face_width)
    for i, arm in enumerate(rho):
        bp, sp, ap, fp = _hand_tooth(p.z_p, p.r_p, alpha, arm, tooth, q)
        bg, sg, ag, fg = _hand_tooth(p.z_g, p.r_g, alpha, g.n1n2 - arm, tooth)
        for name, want in (("bending_p", bp), ("shear_p", sp), ("axial_p", ap), ("fillet_p", fp),
                           ("bending_g", bg), ("shear_g", sg), ("axial_g", ag), ("fillet_g", fg)):
            assert getattr(got, name)[i] == pytest.approx(want, rel=1e-9, abs=0.0), (name, i)
        assert k[i] == pytest.approx(1 / (hertz + bp + sp + ap + fp + bg + sg + ag + fg), rel=1e-9)


@pytest.mark.parametrize("case", CASES)
def test_the_base_clamp_starts_the_crack_on_the_base_circle(case):
    # Tian (2004) / Wu et al. (2008): h_q = r_b sin(a2) - q sin(nu), so the deepest crack is
    # r_b sin(a2) / sin(nu). For Wu's 19-tooth pinion that is 3.94 mm at 45 deg (the full depth quoted
    # for Wu et al.'s gear in the review that asked for this comparison).
    p = CASES[case].params
    a2 = math.pi / (2 * p.z_p) + math.tan(math.radians(p.alpha_deg)) - math.radians(p.alpha_deg)
    r_b = p.r_p * math.cos(math.radians(p.alpha_deg))
    for nu in (30.0, 45.0, 70.0):
        full = max_crack_depth(p, ToothProperties.from_model("tian2004"), nu)
        assert full == pytest.approx(r_b * math.sin(a2) / math.sin(math.radians(nu)), rel=1e-14)
    if case == "wu2008":
        assert max_crack_depth(p, ToothProperties.from_model("tian2004")) == pytest.approx(3.94e-3, abs=0.005e-3)
        # root below base circle: the root clamp's straight flank keeps the base circle's half thickness
        assert max_crack_depth(p, ToothProperties()) == pytest.approx(full * math.sin(math.radians(70.0))
                                                                       / math.sin(math.radians(45.0)), rel=1e-14)


def test_removing_the_fillet_foundation_removes_exactly_its_share():
    # One switch, one term: the pair without the foundation has the compliance with it minus the two
    # fillet terms, at every contact point and with a crack.
    for c in CASES.values():
        p, b = c.params, c.tooth.face_width
        rho = _arms(p)
        for clamp_model, bare in (("book", "root_no_fillet"), ("sainsot2004", "tian2004")):
            with_f = ToothProperties.from_model(clamp_model, face_width=b)
            without = ToothProperties.from_model(bare, face_width=b)
            crack = Crack(depth=0.5 * max_crack_depth(p, with_f))
            full = tooth_compliances(rho, p, with_f, crack)
            got = tooth_compliances(rho, p, without, crack)
            np.testing.assert_allclose(got.total, full.total - full.fillet_p - full.fillet_g, rtol=1e-13)
            assert np.all(got.fillet_p == 0.0) and np.all(got.fillet_g == 0.0)


def test_moving_the_clamp_lengthens_or_shortens_the_beam_as_the_root_circle_lies():
    # Table 1's wheels (z = 58, 47) have their root circle above the base circle: clamping at the base
    # circle integrates further down, a longer beam, so bending is more compliant. Wu's 19-tooth pinion
    # has its root circle below the base circle: the base clamp drops the straight flank, a shorter beam,
    # stiffer. (Wu's 48-tooth gear, root above base, goes the way of Table 1.)
    for case, pinion_softer in (("table1", True), ("wu2008", False)):
        p = CASES[case].params
        rho = _arms(p)
        root = tooth_compliances(rho, p, ToothProperties.from_model("book"))
        base = tooth_compliances(rho, p, ToothProperties.from_model("sainsot2004"))
        assert np.all((base.bending_p > root.bending_p) == pinion_softer), case
        assert np.all(base.bending_g > root.bending_g), case
        np.testing.assert_array_equal(base.fillet_p, root.fillet_p)  # the body term does not depend on the clamp
        np.testing.assert_array_equal(base.hertz, root.hertz)


def test_presets_are_named_and_the_switches_are_checked():
    for name, m in STIFFNESS_MODELS.items():
        t = ToothProperties.from_model(name, face_width=16e-3)
        assert (t.clamp, t.fillet_foundation, t.face_width, t.model_name) == (m.clamp, m.fillet_foundation, 16e-3, name)
    assert ToothProperties().model_name == "book"
    with pytest.raises(ValueError, match=r"clamp='tip' is invalid: one of 'root', 'base'"):
        ToothProperties(clamp="tip")
    with pytest.raises(ValueError, match=r"fillet_foundation=1 is invalid: True or False"):
        ToothProperties(fillet_foundation=1)
    with pytest.raises(ValueError, match=r"name='wu' is invalid: one of 'book', 'tian2004'"):
        ToothProperties.from_model("wu")
    with pytest.raises(ValueError, match=r"clamp='root' is invalid here: the model 'tian2004' sets it"):
        ToothProperties.from_model("tian2004", clamp="root")


# --- against ISO 6336-1 -----------------------------------------------------------------------------


def test_iso_mesh_stiffness_is_c_prime_times_the_contact_ratio_rule():
    # ISO 6336-1:2006 method B: c_gamma_alpha = c' (0.75 eps_alpha + 0.25); Table 1: eps = 1.7814.
    for c in CASES.values():
        iso = iso6336_stiffness(c.params, c.tooth)
        eps = gear_geometry(c.params).contact_ratio
        assert iso.c_gamma == pytest.approx(iso.c_prime * (0.75 * eps + 0.25), rel=1e-14)
        assert iso.mesh_stiffness == pytest.approx(iso.c_gamma * 1e9 * c.tooth.face_width * 2.068 / 2.06, rel=1e-12)
    assert iso6336_stiffness(GearParameters()).contact_ratio == pytest.approx(1.7814, abs=1e-4)
    # Wu's pair: q' = C1 + C2/19 + C3/48 (ISO's wheel 1 is the smaller).
    assert iso6336_stiffness(WU.params, WU.tooth).q_prime == pytest.approx(0.04723 + 0.15551 / 19 + 0.25791 / 48,
                                                                           rel=1e-12)


@pytest.mark.parametrize("case", CASES)
def test_the_presets_against_iso(case):
    # ISO's c' is its theoretical c'_th times C_M = 0.8 (theory to measurement) and the rack factor. The
    # book's preset lies within ISO's own 20 % of c' and of c_gamma b on both pairs. Without the gear
    # body, the cantilever is stiffer than even ISO's uncorrected theory c'_th: the fillet foundation is
    # what brings a potential-energy model to measured stiffnesses (recorded in the chapter "Which tooth
    # model?", with each preset's ratios).
    c = stiffness_model_comparison(CASES[case])
    iso = c.iso
    book = c.result("book")
    assert book.max_single_pair == pytest.approx(iso.single_pair, rel=1 - iso.c_M)
    assert book.mean_mesh == pytest.approx(iso.mesh_stiffness, rel=1 - iso.c_M)
    for bare in ("tian2004", "root_no_fillet"):
        assert c.result(bare).max_single_pair > iso.theoretical_single_pair
        assert c.result(bare).mean_mesh > iso.mesh_stiffness / (iso.c_M * iso.c_B)
    # each preset's mean is the time average of its own mesh: between the single-pair minimum and the
    # double-contact maximum of the curve in the comparison's window
    for r in c.results:
        assert r.mesh[0].min() < r.mean_mesh < r.mesh[0].max()
