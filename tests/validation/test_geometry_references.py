"""The contact geometry against the textbook formulas of the path of contact (e.g. Maitra; Litvin &
Fuentes 2004): a plane construction of the tooth tips and base circles must give the same arms and
contact ratio.
"""

import numpy as np
import pytest
from ..figure_checks import (
    line_of_action_frame,
    textbook_geometry,
    tip_circle_crossing,
)


def test_textbook_reference_agrees_with_the_plane_construction(params):
    # The reference used by the figure tests (tests/figure_checks.py) against the construction above.
    ref = textbook_geometry(params)
    f = line_of_action_frame(params)
    assert ref.ac == pytest.approx(tip_circle_crossing(f.O2, ref.r_ag, f.N1, f.u)[0], rel=1e-12)
    assert ref.n1n2 == pytest.approx(np.linalg.norm(f.N2 - f.N1), rel=1e-12)
