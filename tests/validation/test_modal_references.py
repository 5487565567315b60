"""The modal analysis against closed forms and a hand-built receptance: the x modes of a pinion or gear
on its bearings (single-DOF oscillators, sqrt(k/m)) and (K - w^2 M + i w C)^-1 assembled by hand
from the mass, damping and stiffness matrices. Each test names its source and tolerance.
"""

import math

import numpy as np
import pytest
from gearlib.solvers.modal import frequency_response, modal_analysis

from tests.test_modal import _hand_built_receptance  # noqa: F401 - shared with the unit tests


def test_x_modes_have_closed_form(params):
    # Without friction the x motions decouple: f = sqrt(k_bx / m) / 2 pi.
    ma = modal_analysis(params)
    fx = {m.dominant_dof: m.frequency_hz for m in ma.modes if m.dominant_dof.startswith("x")}
    assert fx["x_p"] == pytest.approx(math.sqrt(params.k_bx / params.m_p) / (2 * math.pi), rel=1e-10)
    assert fx["x_g"] == pytest.approx(math.sqrt(params.k_bx / params.m_g) / (2 * math.pi), rel=1e-10)
    zx = [m.damping_ratio for m in ma.modes if m.dominant_dof.startswith("x")]
    np.testing.assert_allclose(zx, params.zeta_bearing, rtol=1e-10)


@pytest.mark.parametrize("changes", [{}, {"k_bx": 1e8, "k_by": 2e8, "zeta_mesh": 0.02}, {"damping_form": "as-printed"}])
def test_frequency_response_equals_hand_built_receptance(params, changes):
    p = params.replace(**changes)
    f = np.array([150.0, 921.5, 1435.5, 2871.0, 3900.0])
    fr = frequency_response(p, f)
    np.testing.assert_allclose(fr.velocity, _hand_built_receptance(p, f), rtol=1e-8, atol=0.0)
