"""Figures and widgets of the chapters "The gear pair", "Mesh stiffness" and "Sliding friction"."""

from __future__ import annotations

import ipywidgets as w
import matplotlib.pyplot as plt
import pytest
from matplotlib.figure import Figure

from gearlib import GearParameters, gear_geometry
from gearlib.figures.friction import (
    friction_arms_figure,
    friction_force_torque_figure,
    friction_power_figure,
    friction_summary_figure,
    reference_mesh_load,
    sliding_velocity_figure,
)
from gearlib.figures.geometry import geometry_table, meshing_schematic, parameter_table
from gearlib.figures.stiffness import mesh_stiffness_figure
from gearlib.widgets import _base

from .figure_checks import assert_labelled
from gearlib.widgets.friction import friction_widget
from gearlib.widgets.stiffness import stiffness_widget

DEFAULT = GearParameters()
# Edge inputs: contact ratio just below 2 and just above 1; no friction and the printed torque sign (EDGE).
NEAR_TWO = DEFAULT.replace(h_a=1.59e-3)
NEAR_ONE = DEFAULT.replace(h_a=0.76e-3)
NO_FRICTION = DEFAULT.replace(mu0=0.0)
EDGE = NEAR_TWO.replace(mu0=0.0, friction_torque_sign="as-printed")


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def test_edge_inputs_are_edges():
    assert 1.99 < gear_geometry(NEAR_TWO).contact_ratio < 2.0
    assert 1.0 < gear_geometry(NEAR_ONE).contact_ratio < 1.05


# --- The gear pair --------------------------------------------------------------------------------
@pytest.mark.parametrize("p", [DEFAULT, NEAR_TWO, NEAR_ONE], ids=["default", "eps~2", "eps~1"])
def test_meshing_schematic_builds(p):
    fig = meshing_schematic(p)
    assert_labelled(fig)
    assert len(fig.axes) == 2


def test_meshing_schematic_on_given_axes_and_in_single_contact():
    fig, ax = plt.subplots()
    t_single = 0.9 * gear_geometry(DEFAULT).mesh_period  # one pair in contact
    assert meshing_schematic(DEFAULT, ax=ax, t=t_single) is fig
    assert_labelled(fig)


def test_parameter_tables_show_both_contact_ratios_and_speeds():
    text = parameter_table(DEFAULT)
    assert text.count("\n") >= 10 and text.startswith("| Parameter")
    assert "1.7814" in text and "1.7822" in text
    assert "1832.3" in text and "1832.6" in text
    geo = geometry_table(NEAR_TWO)
    assert f"{gear_geometry(NEAR_TWO).contact_ratio:.4f}" in geo


# --- Mesh stiffness -------------------------------------------------------------------------------
@pytest.mark.parametrize("p", [DEFAULT, NEAR_TWO, NEAR_ONE], ids=["default", "eps~2", "eps~1"])
def test_mesh_stiffness_figure_builds(p):
    fig = mesh_stiffness_figure(p)
    assert_labelled(fig)
    ax = fig.axes[0]
    assert "N/m" in ax.get_ylabel() and "ms" in ax.get_xlabel()


def test_mesh_stiffness_figure_rejects_bad_period_count():
    with pytest.raises(ValueError, match="n_periods"):
        mesh_stiffness_figure(DEFAULT, n_periods=0)


# --- Sliding friction -----------------------------------------------------------------------------
FRICTION_FIGURES = [friction_arms_figure, sliding_velocity_figure, friction_force_torque_figure,
                    friction_power_figure, friction_summary_figure]


@pytest.mark.parametrize("make", FRICTION_FIGURES, ids=lambda f: f.__name__)
@pytest.mark.parametrize("p", [DEFAULT, EDGE], ids=["default", "edge"])
def test_friction_figures_build(make, p):
    assert_labelled(make(p))


def test_friction_figures_near_contact_ratio_one():
    assert_labelled(friction_summary_figure(NEAR_ONE.replace(friction_torque_sign="as-printed")))
    assert_labelled(friction_force_torque_figure(NO_FRICTION))


def test_friction_figures_over_several_periods():
    assert_labelled(friction_arms_figure(DEFAULT, n_periods=2.5))
    assert_labelled(friction_force_torque_figure(DEFAULT, n_periods=2, mesh_force=500.0))
    with pytest.raises(ValueError, match="n_periods"):
        friction_power_figure(DEFAULT, n_periods=0)


def test_reference_load_is_static_load():
    assert reference_mesh_load(DEFAULT) == pytest.approx(DEFAULT.T_g / gear_geometry(DEFAULT).r_bg)


# --- Widgets --------------------------------------------------------------------------------------
@pytest.fixture
def shown(monkeypatch):
    """Capture what the widgets display: outside a kernel an Output widget records nothing itself.

    ``with out: show_figure(fig)`` is replaced by appending a display_data entry to ``out.outputs`` and
    recording the object, so a test sees exactly what a notebook would show.
    """
    stack: list[w.Output] = []
    objects: list[tuple[w.Output, object]] = []

    def enter(self):
        stack.append(self)
        return self

    def exit_(self, *exc):
        stack.pop()
        return False

    def clear_output(self, *args, **kwargs):
        self.outputs = ()

    def display(obj):
        out = stack[-1]
        objects.append((out, obj))
        out.outputs = out.outputs + (
            {"output_type": "display_data", "data": {"text/plain": repr(obj)}, "metadata": {"n": len(objects)}},
        )

    monkeypatch.setattr(w.Output, "__enter__", enter)
    monkeypatch.setattr(w.Output, "__exit__", exit_)
    monkeypatch.setattr(w.Output, "clear_output", clear_output)
    monkeypatch.setattr(_base, "show_figure", display)
    return objects


def _parts(box: w.VBox):
    controls_box, status, out = box.children
    return list(controls_box.children), status, out


@pytest.mark.parametrize("build", [stiffness_widget, friction_widget], ids=lambda f: f.__name__)
def test_widget_starts_with_a_figure_and_redraws(build, shown):
    box = build()
    assert isinstance(box, w.VBox)
    controls, status, out = _parts(box)
    assert len(out.outputs) == 1 and isinstance(shown[-1][1], Figure) and shown[-1][0] is out
    first = out.outputs
    first_fig = shown[-1][1]
    slider = controls[0]
    slider.value = slider.min + 0.5 * (slider.max - slider.min) if slider.value != slider.min else slider.max
    assert out.outputs != first and len(out.outputs) == 1
    assert isinstance(shown[-1][1], Figure) and shown[-1][1] is not first_fig
    assert status.value == ""


def test_stiffness_widget_reports_out_of_range_addendum(shown):
    box = stiffness_widget()
    controls, status, out = _parts(box)
    h_a = next(c for c in controls if "h_a" in c.description)
    before = len(shown)
    h_a.value = h_a.max  # contact ratio above 2
    assert "contact ratio" in status.value and "h_a" in status.value
    assert len(shown) == before  # the last valid figure stays
    h_a.value = 1.2e-3
    assert status.value == "" and len(shown) == before + 1


def test_friction_widget_toggles_torque_sign(shown):
    box = friction_widget()
    controls, status, out = _parts(box)
    toggle = next(c for c in controls if isinstance(c, w.ToggleButtons))
    toggle.value = "as-printed"
    fig = shown[-1][1]
    assert "as-printed" in fig.axes[0].get_title()
    mu0 = next(c for c in controls if isinstance(c, w.FloatSlider))
    mu0.value = 0.0
    assert status.value == "" and "μ0 = 0" in shown[-1][1].axes[0].get_title()
