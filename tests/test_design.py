"""Your own gear pair from its design data (gearlib.model.design), the paper's case, and the plausibility
ranges that catch unit slips."""

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import gearlib as gl  # noqa: E402

WU = dict(z_p=19, z_g=48, module=3.2e-3, face_width=16e-3, pinion_rpm=1500.0, pinion_torque=100.0, mu0=0.1)


def test_every_geometric_and_inertial_input_is_derived_by_hand():
    d = gl.gear_pair_from_design(**WU)
    p = d.params
    assert (p.z_p, p.z_g, p.n_p_rpm, p.alpha_deg, p.T_p, p.mu0) == (19, 48, 1500.0, 20.0, 100.0, 0.1)
    assert p.r_p == pytest.approx(19 * 3.2e-3 / 2, rel=1e-15) and p.r_g == pytest.approx(48 * 3.2e-3 / 2, rel=1e-15)
    assert p.h_a == pytest.approx(3.2e-3, rel=1e-15)
    # solid steel discs of the pitch radius and the face width
    assert p.m_p == pytest.approx(7850 * math.pi * 0.0304**2 * 0.016, rel=1e-12)
    assert p.m_g == pytest.approx(7850 * math.pi * 0.0768**2 * 0.016, rel=1e-12)
    # the lossless static balance: T_g / T_p = z_g / z_p
    assert p.T_g == pytest.approx(100.0 * 48 / 19, rel=1e-15)
    # the model's mean mesh stiffness eps k_pair is ISO's c_gamma b
    iso = gl.iso6336_stiffness(p, d.tooth)
    assert gl.mean_mesh_stiffness(p) == pytest.approx(iso.mesh_stiffness, rel=1e-12)
    assert d.mean_mesh_stiffness == pytest.approx(iso.mesh_stiffness, rel=1e-15)
    assert (d.tooth.face_width, d.tooth.youngs_modulus, d.tooth.poisson_ratio) == (16e-3, 2.068e11, 0.3)
    assert not p.is_paper_case and gl.paper_parameters().is_paper_case


def test_potential_energy_stiffness_sets_the_mean_of_the_pe_mesh():
    d = gl.gear_pair_from_design(**WU, stiffness="potential-energy")
    pe_mean = gl.period_average(lambda t: gl.pe_mesh_stiffness(t, d.params, d.tooth), d.params, gauss_points=16)
    assert gl.mean_mesh_stiffness(d.params) == pytest.approx(pe_mean, rel=1e-12)
    # so the cracked mesh, scaled to the model's mean, keeps the steel tooth as it is
    assert gl.cracked_mesh(d.params, 1e-3, tooth=d.tooth).stiffness_scale == pytest.approx(1.0, rel=1e-12)


def test_the_assumptions_are_listed_with_their_source_and_yours_replace_them():
    d = gl.gear_pair_from_design(**WU)
    assert set(d.assumptions) == set(gl.ASSUMED_INPUTS) and all(d.assumptions[k] == gl.ASSUMED_INPUTS[k]
                                                                for k in d.assumptions)
    mine = gl.gear_pair_from_design(**WU, k_bx=2e8, k_by=2e8)
    assert (mine.params.k_bx, mine.params.k_by) == (2e8, 2e8)
    assert mine.assumptions["k_bx"] == "given" and mine.assumptions["zeta_mesh"] == gl.ASSUMED_INPUTS["zeta_mesh"]
    with pytest.raises(ValueError, match=r"k_pair=.*derived from the design data"):
        gl.gear_pair_from_design(**WU, k_pair=1e7)
    with pytest.raises(ValueError, match=r"unknown parameter 'bearing'"):
        gl.gear_pair_from_design(**WU, bearing=1e8)
    with pytest.raises(TypeError):
        gl.gear_pair_from_design(19, 48, 3.2e-3, 16e-3, pinion_rpm=1500, pinion_torque=100)  # mu0 is required


def test_your_pair_gives_modes_spectra_and_crack_stiffness_in_a_few_lines():
    d = gl.gear_pair_from_design(**WU)
    modes = gl.modal_analysis(d.params).frequencies_hz()
    assert modes.size == 5 and np.all(np.diff(modes) > 0)
    ss = gl.periodic_steady_state(d.params)
    assert ss.time_base.gmf_hz == pytest.approx(19 * 1500 / 60, rel=1e-14)
    assert np.all(ss.harmonic_amplitudes("y_p") > 0)
    k = gl.pair_stiffness(np.array([gl.gear_geometry(d.params).pitch_arm_p]), d.params, d.tooth,
                          gl.Crack(depth=1e-3))
    assert 0 < k[0] < gl.pair_stiffness(np.array([gl.gear_geometry(d.params).pitch_arm_p]), d.params, d.tooth)[0]


@pytest.mark.parametrize(("field", "value", "unit"), [
    ("module", 3.2, r"\[0.0001, 0.1\] m \(SI units: 3.2e-3 for 3.2 mm\)"),
    ("face_width", 16.0, r"\[0.001, 1\] m"),
    ("pinion_rpm", -1.0, r"\[1e-06, 100000\] rev/min"),
    ("pinion_torque", 1e8, r"\[1e-06, 1e\+06\] N m \(SI units: 100 for 100 N m, not 1e5 \(N mm\)\)"),
])
def test_unit_slips_fail_naming_the_unit_expected(field, value, unit):
    with pytest.raises(ValueError, match=rf"{field}={value!r} is out of range: valid range is {unit}"):
        gl.gear_pair_from_design(**{**WU, field: value})


def test_material_and_tooth_unit_slips():
    with pytest.raises(ValueError, match=r"youngs_modulus=206.8 is out of range.*Pa.*not 206.8 \(GPa\)"):
        gl.Material(youngs_modulus=206.8, poisson_ratio=0.3, density=7850)
    with pytest.raises(ValueError, match=r"density=7.85 is out of range.*kg/m\^3"):
        gl.Material(youngs_modulus=2.068e11, poisson_ratio=0.3, density=7.85)
    with pytest.raises(ValueError, match=r"face_width=16 is out of range: valid range is \[0.0001, 1\] m"):
        gl.ToothProperties(face_width=16)
    with pytest.raises(ValueError, match=r"youngs_modulus=206.8 is out of range"):
        gl.ToothProperties(youngs_modulus=206.8)


def test_figures_draw_the_papers_numbers_only_for_the_papers_pair():
    from gearlib.figures import harmonic_bars_figure

    def n_bars(p):
        a, b = gl.periodic_steady_state(p.replace(mu0=0.0)), gl.periodic_steady_state(p)
        fig = harmonic_bars_figure(a, b)
        labels = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
        plt.close(fig)
        return labels

    assert any("paper" in s for s in n_bars(gl.paper_parameters()))
    assert not any("paper" in s for s in n_bars(gl.gear_pair_from_design(**WU).params))
    # the book's assumptions may differ: still the paper's pair
    assert gl.paper_parameters().replace(k_by=1e8, mu0=0.3).is_paper_case
    assert not gl.paper_parameters().replace(n_p_rpm=1000.0).is_paper_case
