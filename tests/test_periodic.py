import numpy as np
import pytest

from gearlib import GearParameters, gear_geometry
from gearlib.solvers.periodic import ParametricInstabilityError, periodic_steady_state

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
