"""Figures and the widget of the chapters on the equations of motion and the linear modes."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import ipywidgets as w  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from matplotlib.colors import to_hex  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

from gearlib import GearParameters, frequency_response  # noqa: E402
from gearlib.model.equations import DOF_NAMES  # noqa: E402
from gearlib.figures._style import COLORS  # noqa: E402
from gearlib.figures.friction import friction_power_figure  # noqa: E402
from gearlib.figures.model import six_dof_schematic  # noqa: E402
from gearlib.figures.modes import (  # noqa: E402
    frequency_response_figure,
    modal_table,
    modes_vs_bearing_stiffness_figure,
)
from gearlib.solvers.modal import modal_analysis  # noqa: E402
from gearlib.studies.modal_studies import bearing_stiffness_scan, mean_system_response  # noqa: E402
from gearlib.widgets.modes import modes_widget  # noqa: E402

from .figure_checks import line, measured_mesh_period, numbers, vlines, xy  # noqa: E402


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


@pytest.mark.parametrize("changes", [{}, {"z_g": 30, "r_g": 30 * 40.1e-3 / 58}, {"z_g": 58, "r_g": 40.1e-3}],
                         ids=["default", "small gear", "equal wheels"])
def test_schematic_is_drawn_to_the_ratio_of_the_radii(changes: dict) -> None:
    p = GearParameters(**changes)
    ax = six_dof_schematic(p=p).axes[0]
    wheels = sorted((c for c in ax.patches if isinstance(c, Circle) and c.get_radius() > 0.1),
                    key=lambda c: c.center[0])
    (o_p, r_p), (o_g, r_g) = [(np.array(c.center), c.get_radius()) for c in wheels]
    assert r_g / r_p == pytest.approx(p.r_g / p.r_p, rel=1e-12)  # base radii keep the pitch radii's ratio
    ink = [np.array(xy(ln)).ravel() for ln in ax.lines
           if ln.get_marker() == "o" and to_hex(ln.get_color()) == "#222222"]
    n1, n2 = sorted(ink, key=lambda q: q[1])
    (pitch,) = [np.array(xy(ln)).ravel() for ln in ax.lines if ln.get_marker() == "o"
                and to_hex(ln.get_color()) == COLORS["with"]]
    # N1, N2: tangent points, at the base radius from each centre, the line N1N2 perpendicular to both radii.
    assert np.linalg.norm(n1 - o_p) == pytest.approx(r_p) and np.linalg.norm(n2 - o_g) == pytest.approx(r_g)
    assert np.dot(n1 - o_p, n2 - n1) == pytest.approx(0.0, abs=1e-12)
    # The friction force acts at the pitch point: on the centre line, dividing N1N2 as r_p : r_g.
    d1, d2 = pitch - o_p, o_g - o_p
    assert d1[0] * d2[1] - d1[1] * d2[0] == pytest.approx(0.0, abs=1e-12)
    assert np.linalg.norm(pitch - n1) / np.linalg.norm(n2 - pitch) == pytest.approx(p.r_p / p.r_g, rel=1e-12)


def test_friction_power_figure_both_signs(params: GearParameters) -> None:
    fig = friction_power_figure(params, mesh_force=params.T_g / 0.0305)
    lines = fig.axes[0].get_lines()
    dissipative, printed = lines[0].get_ydata(), lines[1].get_ydata()
    assert dissipative.max() <= 1e-9 and printed.max() > 0.0
    assert fig.axes[0].get_ylabel().endswith("(W)")
    with pytest.raises(ValueError, match="mesh_force"):
        friction_power_figure(params, mesh_force=-1.0)


@pytest.mark.parametrize("changes", [{}, {"k_bx": 1e8, "k_by": 2e8, "zeta_bearing": 0.02}, {"k_fb": 0.0}],
                         ids=["default", "stiff", "k_fb=0"])
def test_modal_table_numbers(params: GearParameters, changes: dict) -> None:
    p = params.replace(**changes)
    ma = modal_analysis(p)
    lines = modal_table(ma).splitlines()
    rows = [ln.split() for ln in lines[1:1 + len(ma.modes)]]
    assert len(rows) == len(ma.modes) == 5
    for k, (row, mode) in enumerate(zip(rows, ma.modes), start=1):
        assert int(row[0]) == k
        assert float(row[1]) == pytest.approx(mode.frequency_hz, abs=0.05)  # printed to 0.1 Hz
        assert float(row[2]) == pytest.approx(mode.damping_ratio, abs=5e-4)
        assert row[3] == mode.dominant_dof
        assert float(row[4].rstrip("%")) == pytest.approx(100 * max(mode.energy_share), abs=0.5)
    # Independently: without friction the x motions are decoupled single-DOF oscillators, so their rows
    # hold sqrt(k_bx / m) / 2 pi and the bearing damping ratio, from the inputs alone.
    by_dof = {row[3]: row for row in rows}
    for dof, m in (("x_p", p.m_p), ("x_g", p.m_g)):
        assert float(by_dof[dof][1]) == pytest.approx(np.sqrt(p.k_bx / m) / (2 * np.pi), abs=0.05)
        assert float(by_dof[dof][2]) == pytest.approx(p.zeta_bearing, abs=5e-4)
    # The real roots: value (1/s) and time constant (ms).
    roots = lines[1 + len(ma.modes):]
    assert len(roots) == len(ma.real_roots)
    for text, lam in zip(roots, ma.real_roots):
        if p.k_fb == 0.0 and abs(lam) < 1e-6:
            assert "free rigid rotation" in text
            continue
        value, tau = numbers(text.replace("1/s", ""))[:2]
        assert value == pytest.approx(lam, abs=0.5)
        assert tau == pytest.approx(-1e3 / lam, rel=1e-3)


def test_modal_table_rows(params: GearParameters) -> None:
    ma = modal_analysis(params)
    text = modal_table(ma)
    assert len(text.splitlines()) == 1 + len(ma.modes) + len(ma.real_roots)
    assert f"{ma.modes[0].frequency_hz:.1f}" in text
    assert "-0.000" not in modal_table(modal_analysis(params.replace(zeta_mesh=0.0, zeta_bearing=0.0)))
    assert "free rigid rotation" in modal_table(modal_analysis(params.replace(k_fb=0.0)))


@pytest.mark.parametrize("quantity", ["displacement", "velocity", "acceleration"])
def test_frequency_response_figure_defaults(params: GearParameters, quantity: str) -> None:
    fig = frequency_response_figure(mean_system_response(params), quantity)
    top, bottom = fig.axes
    assert top.get_yscale() == "log" and "per" not in top.get_ylabel()
    assert "Hz" in bottom.get_xlabel() and "N)" in top.get_ylabel()
    assert len(top.get_lines()) >= 2


_PANELS = {"top": ("y_p", "y_g"), "bottom": ("theta_p", "theta_g")}
_TEX = {"y_p": "$y_p$", "y_g": "$y_g$", "theta_p": "$\\theta_p$", "theta_g": "$\\theta_g$"}


@pytest.mark.parametrize("quantity", ["displacement", "velocity", "acceleration"])
@pytest.mark.parametrize("changes", [{}, {"k_bx": 1e12, "k_by": 1e12}, {"damping_form": "as-printed"}],
                         ids=["default", "rigid bearings", "as-printed"])
def test_frequency_response_figure_lines_are_the_frf(params: GearParameters, quantity: str, changes: dict) -> None:
    p = params.replace(**changes)
    fig = frequency_response_figure(mean_system_response(p), quantity)
    ma = modal_analysis(p)
    for ax, dofs in zip(fig.axes, _PANELS.values()):
        for dof in dofs:
            f, y = xy(line(ax, _TEX[dof]))
            expected = np.abs(getattr(frequency_response(p, f), quantity)[DOF_NAMES.index(dof)])
            np.testing.assert_allclose(y, expected, rtol=1e-9)
        # The grid is 10-4000 Hz with the natural frequencies added, so that each peak is resolved.
        inside = [m.frequency_hz for m in ma.modes if m.frequency_hz < 4000.0]
        assert f[0] == 10.0 and f[-1] == 4000.0 and np.all(np.diff(f) > 0)
        assert all(np.min(np.abs(f - fm)) <= 1e-9 * fm for fm in inside)
        # Marks: our modes, the paper's two frequencies, GMF and 2 GMF (GMF from the measured mesh period).
        np.testing.assert_allclose(sorted(vlines(ax, color=COLORS["mode"])), sorted(inside), rtol=1e-9)
        assert sorted(vlines(ax, color=COLORS["paper"])) == [921.5, 1255.0]
        gmf = 1.0 / measured_mesh_period(p)
        np.testing.assert_allclose(sorted(vlines(ax, color="#000000")), [gmf, 2 * gmf], rtol=1e-9)


def test_frequency_response_figures_differ_by_i_omega(params: GearParameters) -> None:
    # Three figures, one relation: |a| = 2 pi f |v| = (2 pi f)^2 |x|, for every DOF drawn.
    f = np.linspace(50.0, 3500.0, 120)
    curves = {q: frequency_response_figure(mean_system_response(params, f), q)
              for q in ("displacement", "velocity", "acceleration")}
    for panel, dofs in enumerate(_PANELS.values()):
        for dof in dofs:
            x, disp = xy(line(curves["displacement"].axes[panel], _TEX[dof]))
            _, vel = xy(line(curves["velocity"].axes[panel], _TEX[dof]))
            _, acc = xy(line(curves["acceleration"].axes[panel], _TEX[dof]))
            np.testing.assert_array_equal(x, f)
            w = 2 * np.pi * f
            np.testing.assert_allclose(vel, w * disp, rtol=1e-9)
            np.testing.assert_allclose(acc, w * vel, rtol=1e-9)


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
    fig = frequency_response_figure(mean_system_response(params.replace(**changes)), "velocity", show_table=True)
    assert len(fig.axes) == 3  # two plots and the table
    assert "mode" in fig.axes[2].texts[0].get_text()


@pytest.mark.parametrize("changes", [{}, {"k_bx": 1e6, "k_by": 1e6}])
def test_frequency_response_figure_table_is_the_modal_table(params: GearParameters, changes: dict) -> None:
    # The table under the plots (a Matplotlib table: the text table is too wide for the column at 12 pt)
    # holds the rows of modal_table, field by field; the DOF names as math.
    p = params.replace(**changes)
    tab = frequency_response_figure(mean_system_response(p), "velocity", show_table=True).axes[2]
    (table,) = tab.tables
    cells = table.get_celld()
    n_rows = 1 + max(r for r, _ in cells)
    grid = [[cells[r, c].get_text().get_text() for c in range(5)] for r in range(n_rows)]
    assert grid[0] == ["mode", "f (Hz)", "$\\zeta$", "dominant", "share"]
    tex = {"theta_p": "$\\theta_p$", "theta_g": "$\\theta_g$", "y_p": "$y_p$", "y_g": "$y_g$", "x_p": "$x_p$", "x_g": "$x_g$"}
    rows = [ln.split() for ln in modal_table(modal_analysis(p)).splitlines()[1:6]]
    assert len(grid) == 1 + len(rows) == 6
    for fields, cells_row in zip(rows, grid[1:]):
        assert cells_row == fields[:3] + [tex[fields[3]], fields[4]]
    # The real roots under the table, with their values and time constants.
    roots = modal_table(modal_analysis(p)).splitlines()[6:]
    text = " ".join(t.get_text() for t in tab.texts)
    for line in roots:
        assert all(str(v) in text for v in line.split() if any(ch.isdigit() for ch in v))


def test_frequency_response_figure_bad_input(params: GearParameters) -> None:
    with pytest.raises(ValueError, match="quantity"):
        frequency_response_figure(mean_system_response(params), "jerk")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="frequency_hz"):
        mean_system_response(params, [-1.0, 10.0])


def test_modes_vs_bearing_stiffness_lines(params: GearParameters) -> None:
    k = np.array([3e8, 1e7, 1e9, 5e7])  # unsorted on purpose
    ax = modes_vs_bearing_stiffness_figure(bearing_stiffness_scan(params, k)).axes[0]
    k_sorted = np.sort(k)
    expected = np.array([modal_analysis(params.replace(k_bx=v, k_by=v)).frequencies_hz() for v in k_sorted]).T
    grey = [ln for ln in ax.lines if ln.get_color() == "0.75"]
    assert len(grey) == 5
    for ln, freqs in zip(grey, expected):
        x, y = xy(ln)
        np.testing.assert_array_equal(x, k_sorted)
        np.testing.assert_allclose(y, freqs, rtol=1e-9)
    # The points: one per mode and stiffness; those coloured as x_p follow sqrt(k / m_p) / 2 pi exactly
    # (x is decoupled without friction), those coloured as x_g sqrt(k / m_g) / 2 pi.
    # (Markers by dominant motion: circles for rotations, squares along y, triangles along x.)
    points = [(float(ln.get_xdata()[0]), float(ln.get_ydata()[0]), to_hex(ln.get_color()))
              for ln in ax.lines if ln.get_marker() in ("o", "s", "^")]
    assert len(points) == 5 * k.size
    np.testing.assert_allclose(sorted(f for _, f, _ in points), np.sort(expected.ravel()), rtol=1e-9)
    for colour, m in ((COLORS["without"], params.m_p), (COLORS["with"], params.m_g)):
        kx, fx = np.array(sorted((kv, f) for kv, f, c in points if c == colour)).T
        np.testing.assert_array_equal(kx, k_sorted)
        np.testing.assert_allclose(fx, np.sqrt(k_sorted / m) / (2 * np.pi), rtol=1e-9)
    assert sorted(ln.get_ydata()[0] for ln in ax.lines if ln.get_color() == COLORS["paper"]) == [921.5, 1255.0]
    assert sorted(vlines(ax, color="#000000")) == sorted([params.k_bx, params.k_by])


def test_modes_vs_bearing_stiffness(params: GearParameters) -> None:
    k = np.logspace(7, 9, 5)
    fig = modes_vs_bearing_stiffness_figure(bearing_stiffness_scan(params, k))
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and "N/m" in ax.get_xlabel() and "Hz" in ax.get_ylabel()
    # The x bearing mode of the pinion follows sqrt(k / m_p) exactly (x is decoupled without friction).
    xs = [m.frequency_hz for m in modal_analysis(params.replace(k_bx=1e9, k_by=1e9)).modes if m.dominant_dof == "x_p"]
    assert xs[0] == pytest.approx(np.sqrt(1e9 / params.m_p) / (2 * np.pi), rel=1e-6)
    assert modes_vs_bearing_stiffness_figure(bearing_stiffness_scan(params, [1e12])) is not None
    with pytest.raises(ValueError, match="k_bx"):
        bearing_stiffness_scan(params, [0.0, 1e8])
    with pytest.raises(ValueError, match="k_bx = k_by"):
        modes_vs_bearing_stiffness_figure(bearing_stiffness_scan(params, [1e7, 1e8], [1e8, 1e8]))


def test_modes_widget_redraws(monkeypatch: pytest.MonkeyPatch) -> None:
    import gearlib.widgets._base as base

    shown: list[Figure] = []
    monkeypatch.setattr(base, "show_figure", lambda fig: shown.append(fig))
    box = modes_widget()
    assert isinstance(box, w.VBox)
    controls = base.controls_of(box)
    out, table = box.children[2].children
    assert isinstance(out, w.Output) and isinstance(shown[-1], Figure)
    first = table.value
    assert "mode" in first
    controls[0].value = math.log10(3e7)  # k_by, a log10 slider
    assert len(shown) == 2 and table.value != first
    controls[4].value = "as-printed"
    assert len(shown) == 3
    assert "$k_{by}$ = 3e+07" in shown[-1].axes[0].get_title()


def test_frequency_response_figure_single_panel(params: GearParameters) -> None:
    fig = frequency_response_figure(mean_system_response(params), "acceleration", rotations=False, legend=False)
    (ax,) = fig.axes
    assert ax.get_legend() is None and "s²" in ax.get_ylabel() and "Hz" in ax.get_xlabel()


def test_frequency_response_figure_into_given_figure(params: GearParameters) -> None:
    fig = plt.figure(figsize=(6.0, 4.0))
    assert frequency_response_figure(mean_system_response(params), "displacement", fig=fig, rotations=False) is fig
    assert len(fig.axes) == 1 and "m/N" in fig.axes[0].get_ylabel()
