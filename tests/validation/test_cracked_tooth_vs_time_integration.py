"""The cracked-tooth revolution steady state against solve_ivp through the cracked periods with the
exact (non-affine) coefficients.
"""

import numpy as np
from scipy.integrate import solve_ivp
from gearlib.solvers.revolution import revolution_steady_state
from gearlib.model.system import gear_system

from tests.test_cracked_tooth import P, T, meshes  # noqa: F401 - shared with the unit tests


def test_revolution_agrees_with_direct_integration_through_the_cracked_periods(meshes):
    """From the steady state at t = 0, solve_ivp with the exact (non-affine) coefficients over the two
    cracked periods and one healthy one must land on the solver's state at t = 3 T."""
    _, cracked = meshes
    per = 32
    rev = revolution_steady_state(cracked.mesh, samples_per_period=per)
    sys_ = gear_system(P)
    b, scale = sys_.forcing(), sys_.state_scale()
    z = rev.state[0].copy()
    edges = cracked.mesh.switching_times(3 * T)
    for t0, t1 in zip(edges[:-1], edges[1:]):
        if t1 - t0 < 1e-12 * T:
            continue

        def rhs(t, y):
            return sys_.state_matrix(cracked.mesh.coefficients(np.array([t])).scalars()) @ y + b

        sol = solve_ivp(rhs, (t0, t1), z, method="DOP853", rtol=1e-11, atol=1e-11 * scale)
        assert sol.success, sol.message
        z = sol.y[:, -1]
    np.testing.assert_allclose(z / scale, rev.state[3 * per] / scale, rtol=0, atol=1e-8)
