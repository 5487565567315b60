"""Figures and the widget of the chapters on the equations of motion and the linear modes."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import ipywidgets as w  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from gearlib import GearParameters  # noqa: E402
from gearlib.figures.friction import friction_power_figure  # noqa: E402
from gearlib.figures.model import six_dof_schematic  # noqa: E402
from gearlib.figures.modes import (  # noqa: E402
    frequency_response_figure,
    modal_table,
    modes_vs_bearing_stiffness_figure,
)
from gearlib.modal import modal_analysis  # noqa: E402
from gearlib.widgets.modes import modes_widget  # noqa: E402


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def test_schematic_draws_all_coordinates(params: GearParameters) -> None:
    fig = six_dof_schematic()
    assert isinstance(fig, Figure)
    texts = " ".join(t.get_text() for t in fig.axes[0].texts)
    for name in ("x_p", "y_p", "x_g", "y_g", r"\theta_p", r"\theta_g", "K_m(t)", "C_m(t)", "k_{xp}", "k_{yg}",
                 "F_f"):
        assert name in texts, name
    _, ax = plt.subplots()
    assert six_dof_schematic(ax=ax, p=params.replace(k_by=1e12)) is ax.figure


def test_friction_power_figure_both_signs(params: GearParameters) -> None:
    fig = friction_power_figure(params, mesh_force=params.T_g / 0.0305)
    lines = fig.axes[0].get_lines()
    dissipative, printed = lines[0].get_ydata(), lines[1].get_ydata()
    assert dissipative.max() <= 1e-9 and printed.max() > 0.0
    assert fig.axes[0].get_ylabel().endswith("(W)")
    with pytest.raises(ValueError, match="mesh_force"):
        friction_power_figure(params, mesh_force=-1.0)


def test_modal_table_rows(params: GearParameters) -> None:
    ma = modal_analysis(params)
    text = modal_table(ma)
    assert len(text.splitlines()) == 1 + len(ma.modes) + len(ma.real_roots)
    assert f"{ma.modes[0].frequency_hz:.1f}" in text
    assert "-0.000" not in modal_table(modal_analysis(params.replace(zeta_mesh=0.0, zeta_bearing=0.0)))
    assert "free rigid rotation" in modal_table(modal_analysis(params.replace(k_fb=0.0)))


@pytest.mark.parametrize("quantity", ["displacement", "velocity", "acceleration"])
def test_frequency_response_figure_defaults(params: GearParameters, quantity: str) -> None:
    fig = frequency_response_figure(params, quantity)
    top, bottom = fig.axes
    assert top.get_yscale() == "log" and "per" not in top.get_ylabel()
    assert "Hz" in bottom.get_xlabel() and "N)" in top.get_ylabel()
    assert len(top.get_lines()) >= 2


@pytest.mark.parametrize(
    "changes",
    [
        {"zeta_mesh": 0.0, "zeta_bearing": 0.0},
        {"k_bx": 1e12, "k_by": 1e12},
        {"k_bx": 1e6, "k_by": 1e6},
        {"damping_form": "as-printed"},
    ],
)
def test_frequency_response_figure_edges(params: GearParameters, changes: dict) -> None:
    fig = frequency_response_figure(params.replace(**changes), "velocity", show_table=True)
    assert len(fig.axes) == 3  # two plots and the table
    assert "mode" in fig.axes[2].texts[0].get_text()


def test_frequency_response_figure_bad_input(params: GearParameters) -> None:
    with pytest.raises(ValueError, match="quantity"):
        frequency_response_figure(params, "jerk")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="frequency_hz"):
        frequency_response_figure(params, "velocity", frequency_hz=[-1.0, 10.0])


def test_modes_vs_bearing_stiffness(params: GearParameters) -> None:
    k = np.logspace(7, 9, 5)
    fig = modes_vs_bearing_stiffness_figure(params, k)
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and "N/m" in ax.get_xlabel() and "Hz" in ax.get_ylabel()
    # The x bearing mode of the pinion follows sqrt(k / m_p) exactly (x is decoupled without friction).
    xs = [m.frequency_hz for m in modal_analysis(params.replace(k_bx=1e9, k_by=1e9)).modes if m.dominant_dof == "x_p"]
    assert xs[0] == pytest.approx(np.sqrt(1e9 / params.m_p) / (2 * np.pi), rel=1e-6)
    assert modes_vs_bearing_stiffness_figure(params, [1e12]) is not None
    with pytest.raises(ValueError, match="k_values"):
        modes_vs_bearing_stiffness_figure(params, [0.0, 1e8])


def test_modes_widget_redraws(monkeypatch: pytest.MonkeyPatch) -> None:
    import gearlib.widgets._base as base

    shown: list[Figure] = []
    monkeypatch.setattr(base, "show_figure", lambda fig: shown.append(fig))
    box = modes_widget()
    assert isinstance(box, w.VBox)
    controls = box.children[0].children
    out, table = box.children[2].children
    assert isinstance(out, w.Output) and isinstance(shown[-1], Figure)
    first = table.value
    assert "mode" in first
    controls[0].value = 3e7  # k_by
    assert len(shown) == 2 and table.value != first
    controls[4].value = "as-printed"
    assert len(shown) == 3
    assert "k_by = 3e+07" in shown[-1].axes[0].get_title()


def test_frequency_response_figure_single_panel(params: GearParameters) -> None:
    fig = frequency_response_figure(params, "acceleration", rotations=False, legend=False)
    (ax,) = fig.axes
    assert ax.get_legend() is None and "s²" in ax.get_ylabel() and "Hz" in ax.get_xlabel()


def test_frequency_response_figure_into_given_figure(params: GearParameters) -> None:
    fig = plt.figure(figsize=(6.0, 4.0))
    assert frequency_response_figure(params, "displacement", fig=fig, rotations=False) is fig
    assert len(fig.axes) == 1 and "m/N" in fig.axes[0].get_ylabel()
