import math

import numpy as np
import pytest

from gearlib import GearParameters
from gearlib.modal import frequency_response, modal_analysis
from gearlib.system import gear_system


def test_five_vibration_modes_and_a_speed_root(params):
    ma = modal_analysis(params)
    assert len(ma.modes) == 5
    assert len(ma.real_roots) == 1 and ma.real_roots[0] < 0
    f = ma.frequencies_hz()
    assert np.all(np.diff(f) > 0)


def test_x_modes_have_closed_form(params):
    # Without friction the x motions decouple: f = sqrt(k_bx / m) / 2 pi.
    ma = modal_analysis(params)
    fx = {m.dominant_dof: m.frequency_hz for m in ma.modes if m.dominant_dof.startswith("x")}
    assert fx["x_p"] == pytest.approx(math.sqrt(params.k_bx / params.m_p) / (2 * math.pi), rel=1e-10)
    assert fx["x_g"] == pytest.approx(math.sqrt(params.k_bx / params.m_g) / (2 * math.pi), rel=1e-10)
    zx = [m.damping_ratio for m in ma.modes if m.dominant_dof.startswith("x")]
    np.testing.assert_allclose(zx, params.zeta_bearing, rtol=1e-10)


def test_undamped_eigenvalues_are_imaginary():
    p = GearParameters(zeta_mesh=0.0, zeta_bearing=0.0, k_fb=0.0)
    ma = modal_analysis(p)
    assert len(ma.modes) == 5
    for m in ma.modes:
        assert abs(m.eigenvalue.real) < 1e-9 * abs(m.eigenvalue)
    # the free rotation speed is a zero root
    assert len(ma.real_roots) == 1 and abs(ma.real_roots[0]) < 1e-6


def test_undamped_frequencies_solve_the_generalised_problem():
    # Independent check: det(K - w^2 M) = 0 on the y/theta block, built by hand.
    p = GearParameters(zeta_mesh=0.0, zeta_bearing=0.0, k_fb=0.0)
    sys_ = gear_system(p)
    g = sys_.geometry
    km = sys_.mean_coefficients()[0]
    w = np.array([g.r_bp, -g.r_bg, 1.0, -1.0])
    K = km * np.outer(w, w) + np.diag([0, 0, p.k_by, p.k_by])
    M = np.diag([g.I_p, g.I_g, p.m_p, p.m_g])
    lam = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    expected = np.sqrt(lam[1:]) / (2 * math.pi)  # the zero root is the rigid rotation
    got = sorted(m.frequency_hz for m in modal_analysis(p).modes if not m.dominant_dof.startswith("x"))
    np.testing.assert_allclose(got, expected, rtol=1e-9)


def test_frequency_response_peaks_near_modes(params):
    ma = modal_analysis(params)
    f = np.linspace(200, 3000, 2801)
    fr = frequency_response(params, f)
    np.testing.assert_allclose(fr.acceleration, 2j * math.pi * f * fr.velocity)
    mag = np.abs(fr.velocity[2])  # pinion y
    i = np.argmax(mag)
    assert min(abs(f[i] - m.frequency_hz) for m in ma.modes) < 150.0
    with pytest.raises(ValueError, match="frequency_hz"):
        frequency_response(params, [-1.0])
