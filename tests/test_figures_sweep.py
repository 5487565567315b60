"""Figures and widget of the chapter "Beyond the paper" (periodic check, multipliers, order plot, stability chart)."""

from __future__ import annotations

import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure

from matplotlib.collections import QuadMesh

from gearlib import GearParameters, gear_geometry, modal_analysis
from gearlib.figures.sweep import (
    ORDER_COLORS,
    floquet_multipliers_figure,
    order_plot_figure,
    convergence_check_figure,
    stability_chart_figure,
)
from gearlib.solvers.periodic import floquet_multipliers, periodic_steady_state
from gearlib.solvers.simulation import simulate
from gearlib.studies.sweep import StabilityMap, resonance_speeds, speed_sweep, stability_map
from gearlib.model.equations import DOF_NAMES
from gearlib.figures._style import COLORS
from gearlib.widgets import _base

from .figure_checks import assert_labelled, line, measured_mesh_period, number, vertical_spans, vlines, xy
from gearlib.widgets.sweep import sweep_widget

DEFAULT = GearParameters()
# Little damping: the principal parametric resonance of the highest mode near 4550 rpm is unstable.
LIGHT = DEFAULT.replace(zeta_mesh=0.0, zeta_bearing=0.002)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def steady():
    return periodic_steady_state(DEFAULT, samples_per_period=32)


@pytest.fixture(scope="module")
def sweep():
    return speed_sweep(DEFAULT, np.linspace(300.0, 3000.0, 12))


@pytest.fixture(scope="module")
def run():
    T = gear_geometry(DEFAULT).mesh_period
    return simulate(DEFAULT, t_end=8 * T, method="LSODA", rtol=1e-6, samples_per_period=32)


# --- Periodic orbit against the time integration ---------------------------------------------------
def test_convergence_check_figure(steady, run):
    fig = convergence_check_figure(steady, run, dof="x_p")
    assert_labelled(fig)
    assert len(fig.axes) == 2 and "m/s" in fig.axes[0].get_ylabel()


@pytest.mark.parametrize("dof", ["y_p", "x_p", "theta_g"])
def test_convergence_check_figure_data(steady, run, dof):
    fig = convergence_check_figure(steady, run, dof=dof)
    ax1, ax2 = fig.axes
    T = measured_mesh_period(DEFAULT)
    i = DOF_NAMES.index(dof)
    per = steady.t.size
    # Left: the orbit (line) and the run's last whole period (markers), over t / T in [0, 1).
    x, y = xy(line(ax1, "periodic orbit"))
    np.testing.assert_allclose(x, np.arange(per) / per, rtol=1e-9, atol=1e-15)
    np.testing.assert_array_equal(y, steady.acceleration[i])
    x2, y2 = xy(line(ax1, "time integration, period 8"))
    np.testing.assert_array_equal(x2, x)
    last = (run.t >= 7 * T * (1 - 1e-9)) & (run.t < 8 * T * (1 - 1e-9))
    np.testing.assert_array_equal(y2, run.acceleration[i][last])
    # Right: per period n of the run, the largest deviation from the orbit relative to each DOF's
    # peak, computed here from the samples' times.
    period = np.floor(run.t / T + 1e-9).astype(int)
    phase = np.round((run.t - period * T) / (T / per)).astype(int) % per
    peak = np.abs(steady.acceleration).max(axis=1)
    dev = np.array([[np.abs(run.acceleration[d][period == n] - steady.acceleration[d][phase[period == n]]).max()
                     / peak[d] for n in range(8)] for d in range(6)])
    n, dev_all = xy(line(ax2, "largest over the six DOFs"))
    np.testing.assert_array_equal(n, np.arange(1, 9))
    np.testing.assert_allclose(dev_all, dev.max(axis=0), rtol=1e-12)
    _, dev_i = xy([ln for ln in ax2.lines if ln.get_linestyle() == "-"][0])
    np.testing.assert_allclose(dev_i, dev[i], rtol=1e-12)
    # The transient dies out: over 7 periods the run closes in on the orbit by more than a factor of 10
    # (measured: 24; the slowest Floquet mode alone would give 1 / rho^7 = 4.7).
    assert dev_all[-1] < 0.1 * dev_all[0]
    # The dashed guide: C rho^n through the middle of the run, rho the spectral radius.
    (guide,) = [ln for ln in ax2.lines if ln.get_linestyle() == "--"]
    rho = np.abs(steady.floquet_multipliers).max()
    np.testing.assert_allclose(guide.get_ydata(), dev_all[4] * rho ** (np.arange(1, 9) - 5), rtol=1e-12)
    assert number(guide.get_label().split("=")[-1]) == pytest.approx(rho, abs=5e-4)


def test_convergence_check_figure_rejects_mismatched_runs(steady):
    T = gear_geometry(DEFAULT).mesh_period
    with pytest.raises(ValueError, match="samples_per_period"):
        convergence_check_figure(steady, simulate(DEFAULT, t_end=3 * T, method="LSODA", rtol=1e-5, samples_per_period=16))
    with pytest.raises(ValueError, match="whole number"):
        convergence_check_figure(steady, simulate(DEFAULT, t_end=3.5 * T, method="LSODA", rtol=1e-5,
                                               samples_per_period=32))
    with pytest.raises(ValueError, match="dof"):
        convergence_check_figure(steady, None, dof="z")  # type: ignore[arg-type]


# --- Floquet multipliers --------------------------------------------------------------------------
def test_multipliers_figure_from_steady_state_array_and_dict(steady):
    fig = floquet_multipliers_figure(steady)
    assert_labelled(fig)
    assert "Im" in fig.axes[0].get_ylabel() and "Re" in fig.axes[0].get_xlabel()
    assert_labelled(floquet_multipliers_figure(np.array([0.5 + 0.5j, -1.2])))  # outside the circle: axes grow
    assert fig.axes[0].get_xlim()[1] >= 1.0
    fig2, ax = plt.subplots()
    assert floquet_multipliers_figure({"a": steady, "b": [0.1j]}, ax=ax) is fig2
    assert len(ax.get_legend().get_texts()) == 3


def test_multipliers_figure_points(steady):
    ax = floquet_multipliers_figure(steady).axes[0]
    x, y = xy(ax.lines[0])
    np.testing.assert_allclose(np.hypot(x, y), 1.0, rtol=1e-12)  # the unit circle, closed
    assert (x[0], y[0]) == pytest.approx((x[-1], y[-1]))
    (pts,) = [ln for ln in ax.lines if ln.get_marker() == "o"]
    lam = steady.floquet_multipliers
    np.testing.assert_array_equal(pts.get_xdata(), lam.real)
    np.testing.assert_array_equal(pts.get_ydata(), lam.imag)
    # The same multipliers from the cheaper solver (other hop points: agree to the propagator accuracy);
    # they come in conjugate pairs.
    other = floquet_multipliers(DEFAULT)
    drawn = pts.get_xdata() + 1j * pts.get_ydata()
    assert max(np.min(np.abs(other - z)) for z in drawn) < 1e-8
    assert max(np.min(np.abs(drawn - np.conj(z))) for z in drawn) < 1e-10
    assert number(pts.get_label().split("=")[-1]) == pytest.approx(np.abs(lam).max(), abs=5e-5)
    # A given array is drawn as is; a multiplier outside the circle widens the axes to 1.1 |lambda|.
    ax = floquet_multipliers_figure(np.array([0.5 + 0.5j, -1.2])).axes[0]
    (pts,) = [ln for ln in ax.lines if ln.get_marker() == "o"]
    np.testing.assert_array_equal(pts.get_xdata(), [0.5, -1.2])
    np.testing.assert_array_equal(pts.get_ydata(), [0.5, 0.0])
    assert ax.get_xlim() == pytest.approx((-1.32, 1.32))


def test_multipliers_figure_rejects_empty():
    with pytest.raises(ValueError, match="multipliers"):
        floquet_multipliers_figure(np.array([]))


# --- Order plot -----------------------------------------------------------------------------------
def test_order_plot_default(sweep):
    fig = order_plot_figure(sweep, resonance_speeds(DEFAULT), operating_rpm=1485.0)
    assert_labelled(fig)
    assert len(fig.axes) == 2
    assert all(ax.get_yscale() == "log" for ax in fig.axes)
    assert "rev/min" in fig.axes[-1].get_xlabel()


def test_order_plot_lines_are_the_sweep(sweep):
    resonances = resonance_speeds(DEFAULT)
    fig = order_plot_figure(sweep, resonances, operating_rpm=1485.0)
    speeds = np.linspace(300.0, 3000.0, 12)
    # Two speeds solved here with the default (finer) steady-state settings.
    check = {3: periodic_steady_state(DEFAULT.replace(n_p_rpm=speeds[3])),
             9: periodic_steady_state(DEFAULT.replace(n_p_rpm=speeds[9]))}
    f_modes = modal_analysis(DEFAULT).frequencies_hz()
    for ax, dof in zip(fig.axes, ("y_p", "x_p")):
        for k in range(3):
            x, y = xy(line(ax, f"{k + 1} × GMF"))
            np.testing.assert_array_equal(x, speeds)
            np.testing.assert_array_equal(y, sweep.amplitudes[dof][:, k])
            for j, ss in check.items():
                assert y[j] == pytest.approx(ss.harmonic_amplitudes(dof, 3)[k], rel=1e-6)
        # Dotted resonance lines: at each, k times the measured mesh frequency is a natural frequency;
        # all of those inside the range are drawn.
        for k in (1, 2, 3):
            drawn = vlines(ax, color=ORDER_COLORS[k - 1], linestyle=":")
            for v in drawn:
                f = k / measured_mesh_period(DEFAULT.replace(n_p_rpm=v))
                assert np.min(np.abs(f_modes / f - 1)) < 1e-9
            inside = [v for v in resonances[k] if 300.0 - 54.0 <= v <= 3000.0 + 54.0]
            assert len(drawn) == len(inside)
        assert vlines(ax, color="#000000", linestyle="--") == [1485.0]


def test_order_plot_single_speed_and_no_x_response():
    one = speed_sweep(DEFAULT.replace(mu0=0.0), [1485.0], orders=2)
    fig = order_plot_figure(one, resonance_speeds(DEFAULT, 2), operating_rpm=1485.0)
    assert_labelled(fig)
    assert fig.axes[1].get_yscale() == "linear"  # x motion is zero without friction: a note, no log axis
    assert any("no response" in t.get_text() for t in fig.axes[1].texts)


def test_order_plot_shades_unstable_speeds_and_checks_dofs():
    sw = speed_sweep(LIGHT, [4450.0, 4550.0, 4650.0], dofs=("y_g",))
    assert not sw.stable.all()
    fig = order_plot_figure(sw)
    assert_labelled(fig)
    # The legend is the figure's, above the panels (off the data).
    legends = fig.legends + [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    assert "unstable orbit" in [t.get_text() for leg in legends for t in leg.get_texts()]
    # The shading spans exactly the speeds whose largest Floquet multiplier (solved here) is outside.
    speeds = np.array([4450.0, 4550.0, 4650.0])
    unstable = [np.abs(floquet_multipliers(LIGHT.replace(n_p_rpm=v))).max() >= 1.0 for v in speeds]
    assert any(unstable) and not all(unstable)
    (span,) = vertical_spans(fig.axes[0])
    assert span[0] == pytest.approx(speeds[unstable].min())
    assert span[1] == pytest.approx(speeds[unstable].max())
    np.testing.assert_array_equal(xy(fig.axes[0].lines[0])[1], sw.amplitudes["y_g"][:, 0])
    with pytest.raises(ValueError, match="dofs"):
        order_plot_figure(sw, dofs=["y_p"])


# --- Stability chart ------------------------------------------------------------------------------
def test_stability_chart_with_tongue():
    smap = stability_map(DEFAULT.replace(zeta_bearing=0.002), [4450.0, 4500.0, 4550.0, 4600.0], "zeta_mesh",
                         [0.0, 0.01])
    assert smap.unstable.any()
    fig = stability_chart_figure(smap, speed_lines={"GMF = 2 f": 4550.0, "outside": 100.0})
    assert_labelled(fig)
    assert "zeta" in fig.axes[0].get_ylabel() or "ζ" in fig.axes[0].get_ylabel()
    assert len(fig.axes) == 2  # chart + colour bar
    # The colours are the spectral radii, row = zeta_mesh, column = speed, each solved here.
    (mesh,) = [c for c in fig.axes[0].collections if isinstance(c, QuadMesh)]
    base = DEFAULT.replace(zeta_bearing=0.002)
    expected = np.array([[np.abs(floquet_multipliers(base.replace(zeta_mesh=z, n_p_rpm=v))).max()
                          for v in (4450.0, 4500.0, 4550.0, 4600.0)] for z in (0.0, 0.01)])
    np.testing.assert_allclose(np.asarray(mesh.get_array()).reshape(2, 4), expected, rtol=1e-9)
    assert mesh.norm.vcenter == 1.0  # white at the stability boundary
    assert vlines(fig.axes[0], color=COLORS["mode"]) == [4550.0]  # the line outside the range is left out
    # the map's own point (1485 rpm) is off this chart: no star
    assert not [ln for ln in fig.axes[0].get_lines() if ln.get_label() == "operating point"]


def test_stability_chart_marks_the_operating_point():
    p = DEFAULT.replace(mu0=0.15)
    smap = StabilityMap(p, np.array([1000.0, 2000.0]), "mu0", np.array([0.1, 0.2]), np.full((2, 2), 0.8))
    (star,) = [ln for ln in stability_chart_figure(smap).axes[0].get_lines() if ln.get_label() == "operating point"]
    assert (star.get_xdata()[0], star.get_ydata()[0]) == (p.n_p_rpm, 0.15)


def test_stability_chart_all_stable_and_single_row():
    smap = StabilityMap(DEFAULT, np.array([1000.0, 1500.0]), "mu0", np.array([0.1]), np.array([[0.8, 0.85]]))
    fig = stability_chart_figure(smap)
    assert_labelled(fig)
    assert any("stable everywhere" in t.get_text() for t in fig.axes[0].texts)
    with pytest.raises(ValueError, match="shape"):
        stability_chart_figure(StabilityMap(DEFAULT, np.array([1.0]), "mu0", np.array([0.1, 0.2]), np.ones((1, 1))))


# --- Widget ---------------------------------------------------------------------------------------
@pytest.fixture
def shown(monkeypatch):
    """Record what the widget displays (outside a kernel an Output widget records nothing itself)."""
    objects: list[object] = []
    monkeypatch.setattr(w.Output, "clear_output", lambda self, *a, **k: None)
    monkeypatch.setattr(_base, "show_figure", objects.append)
    return objects


def test_sweep_widget_starts_with_a_figure_and_redraws(shown):
    box = sweep_widget(n_speeds=6)
    assert isinstance(box, w.VBox)
    from gearlib.widgets._base import controls_of

    controls_box, status, out, note = box.children
    assert isinstance(out, w.Output)
    assert len(shown) == 1 and isinstance(shown[0], Figure)
    rng, mu0 = controls_of(box)
    rng.value = (1000.0, 2000.0)
    assert len(shown) == 2 and shown[1] is not shown[0]
    assert shown[1].axes[-1].get_xlim()[1] < 2100.0
    mu0.value = 0.0
    assert len(shown) == 3 and status.value == ""
    assert any("no response" in t.get_text() for t in shown[2].axes[1].texts)
    rng.value = (1500.0, 1500.0)  # one speed
    assert len(shown) == 4


def test_sweep_widget_rejects_bad_settings():
    with pytest.raises(ValueError, match="n_speeds"):
        sweep_widget(n_speeds=0)
    with pytest.raises(ValueError, match="speed_range"):
        sweep_widget(speed_range=(3000.0, 200.0))
