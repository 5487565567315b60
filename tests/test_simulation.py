import numpy as np
import pytest

from gearlib import GearParameters, gear_geometry
from gearlib.solvers.simulation import SimulationError, simulate, static_equilibrium
from gearlib.solvers.spectra import harmonic_amplitudes
from gearlib.model.system import bearing_damping, gear_system

from .test_periodic import UNSTABLE


def test_static_equilibrium_carries_the_load(params):
    z = static_equilibrium(params, full=False)
    sys_ = gear_system(params)
    coeffs = sys_.mean_coefficients()
    g = sys_.geometry
    assert sys_.mesh_force_row(coeffs) @ z == pytest.approx(params.T_g / g.r_bg, rel=1e-12)
    # bearings carry the mesh force: y_p = -N / k_by, y_g = +N / k_by
    assert z[1] == pytest.approx(-params.T_g / g.r_bg / params.k_by, rel=1e-12)
    assert z[2] == pytest.approx(params.T_g / g.r_bg / params.k_by, rel=1e-12)
    # the motor settles at the speed offset that balances T_p against T_g r_bp / r_bg
    assert z[5] == pytest.approx((params.T_p - params.T_g * g.r_bp / g.r_bg) / params.k_fb, rel=1e-9)


def test_no_x_motion_without_friction(params):
    run = simulate(params.replace(mu0=0.0), t_end=0.004)
    assert not run.displacement[4:].any() and not run.acceleration[4:].any()
    assert not run.friction_force.any()


def test_friction_drives_x(params):
    run = simulate(params, t_end=0.004)
    i, j = run.dof("x_p"), run.dof("x_g")
    assert np.abs(run.acceleration[i]).max() > 1.0
    # Off the line of action only friction acts: m x'' + c x' + k x = +F_f (pinion), -F_f (gear).
    c = bearing_damping(params)
    lhs_p = params.m_p * run.acceleration[i] + c["c_xp"] * run.velocity[i] + params.k_bx * run.displacement[i]
    lhs_g = params.m_g * run.acceleration[j] + c["c_xg"] * run.velocity[j] + params.k_bx * run.displacement[j]
    np.testing.assert_allclose(lhs_p, run.friction_force, atol=1e-9 * np.abs(run.friction_force).max())
    np.testing.assert_allclose(lhs_g, -run.friction_force, atol=1e-9 * np.abs(run.friction_force).max())


@pytest.mark.parametrize("mu0", [0.0, 0.1])
def test_tighter_tolerance_changes_harmonics_little(params, mu0):
    p = params.replace(mu0=mu0)
    T = gear_geometry(p).mesh_period
    gmf = gear_geometry(p).gmf_hz
    res = []
    for rtol in (1e-8, 1e-11):
        run = simulate(p, t_end=50 * T, method="LSODA", rtol=rtol, samples_per_period=32)
        w = run.steady_window(10)
        dt = run.t[1] - run.t[0]
        res.append([harmonic_amplitudes(run.acceleration[run.dof(d)][w], dt, gmf) for d in ("y_p", "x_p")])
    for a, b in zip(*res):
        np.testing.assert_allclose(a, b, rtol=1e-5, atol=1e-9 * max(np.abs(b).max(), 1.0))


def test_methods_agree(params):
    T = gear_geometry(params).mesh_period
    a = simulate(params, t_end=5 * T, method="Radau", rtol=1e-9)
    b = simulate(params, t_end=5 * T, method="DOP853", rtol=1e-9)
    np.testing.assert_allclose(a.mesh_force, b.mesh_force, rtol=1e-6)


def test_instability_is_reported():
    T = gear_geometry(UNSTABLE).mesh_period
    with pytest.raises(SimulationError, match="grew"):
        simulate(UNSTABLE, t_end=3000 * T, method="DOP853", rtol=1e-6, growth_limit=100.0)


def test_bad_settings(params):
    with pytest.raises(ValueError, match="t_end"):
        simulate(params, t_end=1e-6)
    with pytest.raises(ValueError, match="method"):
        simulate(params, method="Euler")
    with pytest.raises(ValueError, match="rtol"):
        simulate(params, rtol=0.5)
    with pytest.raises(ValueError, match="k_fb"):
        static_equilibrium(GearParameters(k_fb=0.0))
