import numpy as np
import pytest

from gearlib import GearParameters, gear_geometry
from gearlib.solvers.periodic import ParametricInstabilityError, periodic_steady_state
from gearlib.solvers.simulation import simulate
from gearlib.solvers.spectra import harmonic_amplitudes

# Principal parametric resonance of the torsional mode with all damping but the motor law removed
# (bearing stiffness pinned: the unstable speed depends on it).
UNSTABLE = GearParameters(n_p_rpm=1650.0, zeta_mesh=0.0, zeta_bearing=0.0, k_bx=1e8, k_by=1e8)


@pytest.mark.parametrize("mu0", [0.0, 0.1])
def test_refinement_does_not_move_harmonics(params, mu0):
    p = params.replace(mu0=mu0)
    a = periodic_steady_state(p)
    b = periodic_steady_state(p, max_hop_fraction=1 / 512, gauss_points=8)
    for dof in ("y_p", "theta_p", "y_g"):
        # Default panels (T/16, 6 Gauss points) agree to ~6e-11 (with the commutator term of the
        # forcing column; without it the friction arms' drift left ~1e-7).
        np.testing.assert_allclose(a.harmonic_amplitudes(dof, 5), b.harmonic_amplitudes(dof, 5), rtol=1e-9)


def test_mean_torque_balance(params):
    # In steady state the gear's mean acceleration is zero: r_bg <N> = T_g without friction.
    ss = periodic_steady_state(params.replace(mu0=0.0))
    g = gear_geometry(params)
    assert ss.mean_mesh_force == pytest.approx(params.T_g / g.r_bg, rel=1e-10)


def test_x_response_vanishes_without_friction(params):
    ss = periodic_steady_state(params.replace(mu0=0.0))
    assert ss.peak_of("x_p") == 0.0 and ss.peak_of("x_g") == 0.0
    assert periodic_steady_state(params).peak_of("x_p") > 0.0


def test_multipliers_inside_unit_circle(params):
    ss = periodic_steady_state(params)
    assert ss.floquet_multipliers.size == 11
    assert 0 < ss.spectral_radius < 1


def test_instability_is_reported():
    with pytest.raises(ParametricInstabilityError, match="Floquet multiplier"):
        periodic_steady_state(UNSTABLE)
    ss = periodic_steady_state(UNSTABLE, check_stability=False)
    assert ss.spectral_radius > 1.0


def test_free_rotation_has_no_steady_state(params):
    with pytest.raises(ValueError, match="k_fb"):
        periodic_steady_state(params.replace(k_fb=0.0))


def test_bad_settings(params):
    with pytest.raises(ValueError, match="samples_per_period"):
        periodic_steady_state(params, samples_per_period=2)
    with pytest.raises(ValueError, match="max_hop_fraction"):
        periodic_steady_state(params, max_hop_fraction=0.0)


@pytest.mark.parametrize(
    "p",
    [
        GearParameters(),
        GearParameters(mu0=0.0),
        GearParameters(n_p_rpm=900.0, mu0=0.2, k_bx=5e7, k_by=3e7),
    ],
    ids=["default", "no-friction", "slow-soft"],
)
def test_agrees_with_time_integration(p):
    """The periodic orbit equals the solve_ivp steady state sample by sample."""
    per = 32
    T = gear_geometry(p).mesh_period
    run = simulate(p, t_end=120 * T, method="LSODA", rtol=1e-11, samples_per_period=per)
    ss = periodic_steady_state(p, samples_per_period=per)
    last = run.acceleration[:, -per - 1:-1]
    scale = np.abs(ss.acceleration).max(axis=1, keepdims=True)
    np.testing.assert_allclose(last / np.maximum(scale, 1e-300), ss.acceleration / np.maximum(scale, 1e-300),
                               atol=2e-6)
    np.testing.assert_allclose(run.mesh_force[-per - 1:-1], ss.mesh_force, rtol=1e-6)
    # Harmonics of the same samples (20 periods of the run, one of the orbit): equal to 1e-6.
    dt, gmf = T / per, gear_geometry(p).gmf_hz
    w = run.steady_window(20)
    for dof in ("y_p", "x_p", "theta_g"):
        i = run.dof(dof)
        h_run = harmonic_amplitudes(run.acceleration[i][w], dt, gmf, 3)
        h_orbit = harmonic_amplitudes(ss.acceleration[i], dt, gmf, 3)
        np.testing.assert_allclose(h_run, h_orbit, rtol=1e-6, atol=1e-9 * max(h_orbit.max(), 1.0))
