"""The cracked-tooth mesh over a revolution: stiffness, load sharing, steady state, indicators."""

import numpy as np
import pytest

from gearlib import GearParameters, gear_geometry
from gearlib.studies.cracked_tooth import INDICATOR_NAMES, crack_depth_sweep, crack_indicators, cracked_mesh
from gearlib.model.friction import friction_factors
from gearlib.model.mesh import mean_mesh_stiffness
from gearlib.solvers.revolution import revolution_steady_state
from gearlib.model.tooth_stiffness import ToothProperties, max_crack_depth, pair_stiffnesses

P = GearParameters()
G = gear_geometry(P)
T = G.mesh_period
Q_MAX = max_crack_depth(P, ToothProperties())


@pytest.fixture(scope="module")
def meshes():
    return cracked_mesh(P), cracked_mesh(P, 0.5 * Q_MAX)


def _periods(mesh, k, n=400):
    tau = (np.arange(n) + 0.5) * T / n
    return tau, mesh.mesh.coefficients(k * T + tau)


def test_zero_crack_is_the_healthy_mesh(meshes):
    healthy, _ = meshes
    assert healthy.mesh.period_class == (0,) * P.z_p and len(healthy.mesh.classes) == 1
    zero = cracked_mesh(P, 0.0)
    assert zero.mesh.classes[0] is healthy.mesh.classes[0]  # one object: sweeps share its propagators


def test_scaled_to_the_papers_mean_stiffness(meshes):
    healthy, _ = meshes
    tau, c = _periods(healthy, 0, 20000)
    assert c.K_m.mean() == pytest.approx(mean_mesh_stiffness(P), rel=1e-4)
    # the scale is an effective face width: every term is proportional to b
    assert healthy.effective_face_width == pytest.approx(healthy.tooth.face_width * healthy.stiffness_scale)
    steel = cracked_mesh(P, scale_to_paper=False)
    assert steel.stiffness_scale == 1.0 and steel.mesh.coefficients(tau).K_m.mean() > 10 * mean_mesh_stiffness(P)


def test_the_crack_only_softens_the_periods_of_the_cracked_tooth(meshes):
    healthy, cracked = meshes
    for k in range(P.z_p):
        _, h = _periods(healthy, k)
        _, c = _periods(cracked, k)
        if k in (0, 1):
            assert np.all(c.K_m <= h.K_m) and np.any(c.K_m < 0.99 * h.K_m)
        else:
            np.testing.assert_array_equal(c.K_m, h.K_m)
    # in period 1 the cracked tooth leads and leaves at B after (eps - 1) T: afterwards no change
    tau, c1 = _periods(cracked, 1)
    _, h1 = _periods(healthy, 1)
    after = tau > (G.contact_ratio - 1) * T * (1 + 1e-9)
    np.testing.assert_array_equal(c1.K_m[after], h1.K_m[after])


def test_load_shares_follow_the_stiffness(meshes):
    tau = np.linspace(0.01, 0.99, 97) * T
    k, in_contact = pair_stiffnesses(tau, P, ToothProperties())
    shares = np.where(in_contact, k / k.sum(axis=0), 0.0)
    np.testing.assert_allclose(shares.sum(axis=0), 1.0)
    # equal pairs would share equally: with shares 1/n the factors are the paper's
    n = in_contact.sum(axis=0)
    equal = friction_factors(tau, P, shares=np.where(in_contact, 1.0 / n, 0.0))
    paper = friction_factors(tau, P)
    np.testing.assert_allclose(equal.mu, paper.mu, atol=1e-15)
    np.testing.assert_allclose(equal.arm_p, paper.arm_p, atol=1e-15)
    # the stiffer pair carries more: in double contact the shares differ from 1/2
    double = n == 2
    assert np.any(np.abs(shares[0, double] - 0.5) > 0.01)
    with pytest.raises(ValueError, match="shares"):
        friction_factors(tau, P, shares=np.full((2, tau.size), 0.7))
    with pytest.raises(ValueError, match="shape"):
        friction_factors(tau, P, shares=np.ones(tau.size))


@pytest.mark.parametrize("depth", [-1e-4, 1.01 * Q_MAX])
def test_bad_crack_depths_are_refused(depth):
    with pytest.raises(ValueError, match="depth"):
        cracked_mesh(P, depth)


def test_halving_the_panels_does_not_move_the_indicators(meshes):
    _, cracked = meshes
    coarse = revolution_steady_state(cracked.mesh).indicators("y_p")
    fine = revolution_steady_state(cracked.mesh, panels_per_period=32).indicators("y_p")
    for name in INDICATOR_NAMES:
        assert getattr(fine, name) == pytest.approx(getattr(coarse, name), rel=1e-6)


def test_indicators_over_depth():
    sweep = crack_depth_sweep(P, np.linspace(0.0, 0.9 * Q_MAX, 6))
    sbi = sweep.values("sideband_index")
    fm4 = sweep.values("fm4")
    # healthy: the mesh repeats every mesh period, so there are no sidebands and no difference signal
    assert np.all(sbi[:, 0] < 1e-9 * sweep.values("rms")[:, 0]) and np.all(fm4[:, 0] == 0.0)
    # the sidebands grow with the depth, with and without friction; a burst once per turn is peaky
    assert np.all(np.diff(sbi, axis=1) > 0)
    assert np.all(fm4[:, 1:] > 3.0)
    assert sweep.relative("rms").shape == sbi.shape
    with pytest.raises(ValueError, match="name"):
        sweep.values("nope")
    one = crack_indicators(P, 0.9 * Q_MAX)
    assert one.sideband_index == pytest.approx(sbi[1, -1], rel=1e-9)
    with pytest.raises(ValueError, match="mu0"):
        crack_depth_sweep(P, [0.0], mu0=[-0.1])


def test_the_signal_figure_zooms_on_the_burst_and_shades_the_cracked_periods():
    import gearlib as gl
    from gearlib.figures.cracked_tooth import revolution_signal_figure

    p = gl.GearParameters()
    ss_h = gl.revolution_steady_state(gl.cracked_mesh(p, 0.0).mesh, samples_per_period=16)
    ss_c = gl.revolution_steady_state(gl.cracked_mesh(p, 1.0e-3).mesh, samples_per_period=16)
    fig = revolution_signal_figure(ss_h, ss_c, window=4.0)
    top, middle, bottom = fig.axes[:3]
    assert top.get_xlim() == middle.get_xlim() == (0.0, 4.0)
    t, a = ss_c.revolution_series("y_p")
    x = t / ss_c.time_base.mesh_period
    cracked_line = next(ln for ln in top.get_lines() if ln.get_label() == "cracked")
    np.testing.assert_array_equal(cracked_line.get_ydata(), a[x <= 4.0])
    # the two periods in which the cracked tooth carries load, in both panels
    for ax in (top, middle, bottom):
        # the span's left edge in data x (a Rectangle or, in older Matplotlib, a Polygon)
        spans = sorted(round(pt.get_patch_transform().transform(pt.get_path().vertices)[:, 0].min())
                       for pt in ax.patches)
        assert spans == [0, 1]
    difference = a - ss_h.revolution_series("y_p")[1]
    np.testing.assert_allclose(bottom.get_lines()[0].get_ydata(), difference, rtol=0, atol=1e-12)
    np.testing.assert_allclose(middle.get_lines()[0].get_ydata(), difference[x <= 4.0], rtol=0, atol=1e-12)
    # the burst: the difference is largest while the cracked tooth meshes and rings down after
    assert np.abs(difference[x < 2]).max() > 10 * np.abs(difference[(x > 20) & (x < 57)]).max()
    with pytest.raises(ValueError, match="window"):
        revolution_signal_figure(ss_h, ss_c, window=0.0)
