import math

import numpy as np
import pytest

from gearlib import GearParameters
from gearlib.solvers.modal import frequency_response, modal_analysis
from gearlib.model.system import gear_system


def test_five_vibration_modes_and_a_speed_root(params):
    ma = modal_analysis(params)
    assert len(ma.modes) == 5
    assert len(ma.real_roots) == 1 and ma.real_roots[0] < 0
    f = ma.frequencies_hz()
    assert np.all(np.diff(f) > 0)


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
    km = sys_.mean_coefficients().K_m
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


def _hand_built_receptance(p: GearParameters, f_hz: np.ndarray) -> np.ndarray:
    """Velocity per N of mesh force from (K - w^2 M + i w C)^-1, assembled here from the free bodies
    in the six absolute coordinates (not from the reduced first-order form the library solves)."""
    from gearlib.model.mesh import mean_mesh_stiffness, mesh_damping_coefficient
    from gearlib.model.system import bearing_damping

    g = gear_system(p).geometry
    km = mean_mesh_stiffness(p)
    cm = float(mesh_damping_coefficient(km, p))
    cb = bearing_damping(p)
    w_mesh = np.array([g.r_bp, -g.r_bg, 1.0, -1.0, 0.0, 0.0])  # d(delta)/dq
    M = np.diag([g.I_p, g.I_g, p.m_p, p.m_g, p.m_p, p.m_g])
    K = km * np.outer(w_mesh, w_mesh) + np.diag([0.0, 0.0, p.k_by, p.k_by, p.k_bx, p.k_bx])
    C = cm * np.outer(w_mesh, w_mesh) + np.diag([p.k_fb, 0.0, cb["c_yp"], cb["c_yg"], cb["c_xp"], cb["c_xg"]])
    # Without friction x does not couple to the mesh: solve the theta/y block, x stays at rest.
    b = slice(0, 4)
    out = np.zeros((6, len(f_hz)), dtype=complex)
    for i, w in enumerate(2 * math.pi * np.asarray(f_hz)):
        D = K[b, b] - w**2 * M[b, b] + 1j * w * C[b, b]
        out[b, i] = 1j * w * np.linalg.solve(D, -w_mesh[b])  # a unit mesh force pushes delta back
    return out


def test_frequency_response_on_an_undamped_resonance_is_an_error():
    p = GearParameters(zeta_mesh=0.0, zeta_bearing=0.0, k_fb=0.0)  # k_fb > 0 would damp the rotation
    excited = [m for m in modal_analysis(p).modes if not m.dominant_dof.startswith("x")]
    for m in excited:
        with pytest.raises(ValueError, match="undamped natural frequency") as info:
            frequency_response(p, [100.0, m.frequency_hz])
        assert "zeta_mesh" in str(info.value)
    # just off the resonance the response is finite and large
    f_top = excited[-1].frequency_hz
    near = frequency_response(p, [f_top * (1 + 1e-6)])
    assert np.all(np.isfinite(near.velocity)) and np.abs(near.velocity[2, 0]) > 1e3 * np.abs(
        frequency_response(p, [0.5 * f_top]).velocity[2, 0])


def test_unexcited_undamped_modes_leave_the_response_defined():
    # zeta_bearing = 0 leaves the x modes undamped, but the mesh force does not reach them: at their
    # natural frequency the response is finite and the x motions are exactly zero.
    p = GearParameters(zeta_bearing=0.0)
    fx = [m.frequency_hz for m in modal_analysis(p).modes if m.dominant_dof.startswith("x")]
    assert len(fx) == 2
    fr = frequency_response(p, fx)
    assert np.all(np.isfinite(fr.velocity))
    assert np.all(fr.velocity[4:] == 0)
    np.testing.assert_allclose(fr.velocity, _hand_built_receptance(p, np.array(fx)), rtol=1e-8)
