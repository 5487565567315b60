"""The revolution steady state of a mesh with a weak tooth against solve_ivp over the same revolution.
"""

import numpy as np
from gearlib.model.system import gear_system

from tests.test_revolution import weak_pair  # noqa: F401 - shared with the unit tests


def test_weak_tooth_agrees_with_time_integration(weak_pair):
    """Three revolutions from the static equilibrium: the transient is down to rho_rev^2 ~ 1e-11."""
    mesh, rev, (states, accs) = weak_pair
    scale = gear_system(mesh.params).state_scale()
    np.testing.assert_allclose(states / scale, rev.state / scale, rtol=0, atol=2e-10)  # seen: 6e-11
    a_scale = np.abs(rev.acceleration).max(axis=1, keepdims=True)
    np.testing.assert_allclose(accs / a_scale, rev.acceleration / a_scale, rtol=0, atol=1e-9)  # seen: 2e-10
