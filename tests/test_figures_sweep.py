"""Figures and widget of the chapter "Beyond the paper" (periodic check, multipliers, order plot, stability chart)."""

from __future__ import annotations

import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure

from gearlib import GearParameters, gear_geometry
from gearlib.figures.sweep import (
    floquet_multipliers_figure,
    order_plot_figure,
    periodic_check_figure,
    stability_chart_figure,
)
from gearlib.periodic import periodic_steady_state
from gearlib.simulation import simulate
from gearlib.sweep import StabilityMap, resonance_speeds, speed_sweep, stability_map
from gearlib.widgets import _base

from .figure_checks import assert_labelled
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


# --- Periodic orbit against the time integration ---------------------------------------------------
def test_periodic_check_figure(steady):
    T = gear_geometry(DEFAULT).mesh_period
    run = simulate(DEFAULT, t_end=8 * T, method="LSODA", rtol=1e-6, samples_per_period=32)
    fig = periodic_check_figure(steady, run, dof="x_p")
    assert_labelled(fig)
    assert len(fig.axes) == 2 and "m/s" in fig.axes[0].get_ylabel()


def test_periodic_check_figure_rejects_mismatched_runs(steady):
    T = gear_geometry(DEFAULT).mesh_period
    with pytest.raises(ValueError, match="samples_per_period"):
        periodic_check_figure(steady, simulate(DEFAULT, t_end=3 * T, method="LSODA", rtol=1e-5, samples_per_period=16))
    with pytest.raises(ValueError, match="whole number"):
        periodic_check_figure(steady, simulate(DEFAULT, t_end=3.5 * T, method="LSODA", rtol=1e-5,
                                               samples_per_period=32))
    with pytest.raises(ValueError, match="dof"):
        periodic_check_figure(steady, None, dof="z")  # type: ignore[arg-type]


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
    assert "unstable orbit" in [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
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
    controls_box, status, out = box.children
    assert isinstance(out, w.Output)
    assert len(shown) == 1 and isinstance(shown[0], Figure)
    rng, mu0 = controls_box.children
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
