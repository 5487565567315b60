import math

import numpy as np
import pytest

from gearlib import GearParameters
from gearlib.studies.identification import VALLEY_TOLERANCE, eigenvalue_list_hz, fit_bearing_stiffness, highest_mode_bound_hz
from gearlib.solvers.modal import modal_analysis
from gearlib.paper import PAPER


def test_bound_holds_for_any_bearing_stiffness():
    # Undamped model: interlacing says the highest mode is at least the rigid-bearing torsional mode.
    p = GearParameters(zeta_mesh=0.0, zeta_bearing=0.0, k_fb=0.0)
    bound = highest_mode_bound_hz(p)
    assert bound == pytest.approx(1503.1, abs=0.1)
    ks = np.logspace(6, 11, 11)
    tops = [modal_analysis(p.replace(k_bx=kx, k_by=ky)).frequencies_hz()[-1] for kx in ks for ky in ks]
    assert min(tops) >= bound * (1 - 1e-9)
    # the damped default model too: no stiffness brings the 5th mode down to the paper's 1255 Hz
    d = GearParameters()
    tops = [modal_analysis(d.replace(k_bx=kx, k_by=ky)).frequencies_hz()[-1] for kx in ks[::2] for ky in ks[::2]]
    assert min(tops) > PAPER["mode_5_hz"] * 1.3


def test_fifth_mode_cannot_be_fitted_and_its_minimiser_is_a_valley():
    p = GearParameters()
    fit = fit_bearing_stiffness(p, mode_numbers=(1, 5))
    assert fit.max_relative_error > 0.3
    # The least error is a result; the minimiser is not: over a range of k_bx modes 1 and 5 do not
    # depend on k_bx at all, so the valley is flat and its width is a property of the model.
    assert not fit.unique
    lo, hi = fit.k_bx_range
    assert lo <= fit.k_bx <= hi and hi / lo > 2.0
    inner = np.geomspace(lo, hi, 7)[2:5]
    f = [modal_analysis(p.replace(k_bx=float(k), k_by=fit.k_by)).frequencies_hz()[[0, 4]] for k in inner]
    np.testing.assert_allclose(f, [f[0]] * 3, rtol=1e-9)
    # Just outside the valley no k_by brings the error back within the tolerance.
    cost_min = fit.residual_norm**2
    for k_out in (lo / 1.3, hi * 1.3):
        costs = [np.sum(np.log(modal_analysis(p.replace(k_bx=k_out, k_by=float(ky))).frequencies_hz()[[0, 4]]
                               / np.array(fit.targets_hz)) ** 2) for ky in np.geomspace(1e6, 1e11, 201)]
        assert min(costs) > cost_min * (1 + VALLEY_TOLERANCE)
    assert fit.k_by_range[0] < fit.k_by < fit.k_by_range[1]


def test_a_curved_minimum_is_unique_with_a_narrow_valley():
    fit = fit_bearing_stiffness(GearParameters(), equal=True)
    assert fit.unique
    lo, hi = fit.k_bx_range
    assert lo < fit.k_bx < hi and hi / lo < 1.1
    # at the edges the error has grown by the tolerance (quadratic minimum: symmetric in log k)
    assert np.log(fit.k_bx / lo) == pytest.approx(np.log(hi / fit.k_bx), rel=0.05)


def test_fifth_eigenvalue_reading_fits_exactly_and_gives_the_defaults():
    p = GearParameters()
    fit = fit_bearing_stiffness(p, (PAPER["mode_1_hz"], PAPER["mode_5_hz"]), (1, 3))
    assert fit.max_relative_error < 1e-9
    assert fit.unique and fit.k_bx_range == (fit.k_bx, fit.k_bx) and fit.k_by_range == (fit.k_by, fit.k_by)
    # The defaults are this fit rounded to two significant digits.
    assert p.k_bx == pytest.approx(float(f"{fit.k_bx:.1e}")) and p.k_by == pytest.approx(float(f"{fit.k_by:.1e}"))
    f = eigenvalue_list_hz(p)
    assert f[0] == pytest.approx(PAPER["mode_1_hz"], rel=0.01)
    assert f[4] == pytest.approx(PAPER["mode_5_hz"], rel=0.01)  # the 5th entry is the 3rd mode


def test_equal_stiffness_cannot_fit_both():
    fit = fit_bearing_stiffness(GearParameters(), equal=True)
    assert fit.k_bx == fit.k_by and fit.max_relative_error > 0.05


def test_bad_inputs():
    with pytest.raises(ValueError, match="mode_numbers"):
        fit_bearing_stiffness(GearParameters(), mode_numbers=(0, 6))
    with pytest.raises(ValueError, match="targets_hz"):
        fit_bearing_stiffness(GearParameters(), targets_hz=(math.nan, 1.0))
    with pytest.raises(ValueError, match="bounds"):
        fit_bearing_stiffness(GearParameters(), bounds=(1e9, 1e7))
