"""The exact periodic steady state (Floquet) against an independent time integration
(scipy.integrate.solve_ivp) that has settled on the same orbit.
"""

import numpy as np
import pytest
from gearlib import GearParameters, gear_geometry
from gearlib.solvers.periodic import periodic_steady_state
from gearlib.solvers.simulation import simulate
from gearlib.solvers.spectra import harmonic_amplitudes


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
