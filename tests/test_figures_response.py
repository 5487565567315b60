"""Figures and widgets of the chapters "Time response" and "Spectra" build for default and edge inputs."""

import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.colors import to_hex
from matplotlib.figure import Figure

import gearlib.widgets._base as widget_base
import gearlib.widgets.response as widget_response
from gearlib import GearParameters, gear_geometry
from gearlib.equations import DOF_NAMES
from gearlib.figures._style import COLORS
from gearlib.figures.response import (
    harmonic_bars_figure,
    message_figure,
    periodic_check_figure,
    spectrum_figure,
    time_response_figure,
    transient_figure,
)
from gearlib.figures.response_views import SpectrumView, TimeResponseView
from gearlib.periodic import periodic_steady_state
from gearlib.simulation import simulate
from gearlib.widgets.response import spectra_widget, time_response_widget

SLOW = GearParameters(n_p_rpm=300.0)


@pytest.fixture(scope="module")
def steady():
    p = GearParameters()
    return periodic_steady_state(p.replace(mu0=0.0)), periodic_steady_state(p)


@pytest.fixture(scope="module")
def slow_steady():
    return periodic_steady_state(SLOW.replace(mu0=0.0)), periodic_steady_state(SLOW)


@pytest.fixture(scope="module")
def runs():
    """Short, loose runs (12 mesh periods): enough to exercise the figure code, not for accuracy."""
    p = GearParameters()
    t_end = 12.2 * gear_geometry(p).mesh_period
    kw = {"t_end": t_end, "method": "LSODA", "rtol": 1e-5, "samples_per_period": 16}
    return simulate(p.replace(mu0=0.0), **kw), simulate(p, **kw)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _ylabels(fig):
    return [ax.get_ylabel() for ax in fig.axes if ax.get_ylabel()]


def _acc_unit(label):
    return "m/s$^2$" in label or "m/s²" in label


def test_time_response_figure_from_steady_states(steady):
    fig = time_response_figure(*steady, n_periods=3)
    assert isinstance(fig, Figure)
    assert len(fig.axes) == 4
    assert _ylabels(fig) and all(_acc_unit(lab) for lab in _ylabels(fig))
    assert fig.axes[-1].get_xlabel() == "time $t$ (ms)"
    # Three mesh periods of the 128-sample orbit plus the closing sample.
    assert fig.axes[0].lines[0].get_xydata().shape == (3 * 128 + 1, 2)


def test_time_response_figure_from_runs_and_edges(runs, slow_steady, steady):
    assert len(time_response_figure(*runs, n_periods=2).axes) == 4
    fig = time_response_figure(*slow_steady, n_periods=1, paper=False, dofs=("y_p",))
    assert len(fig.axes) == 2
    # mu0 = 0 on both sides: the X rows hold zeros only.
    fig = time_response_figure(steady[0], steady[0])
    assert np.all(fig.axes[2].lines[0].get_ydata() == 0.0) and np.all(fig.axes[3].lines[0].get_ydata() == 0.0)


def test_time_response_figure_rejects_bad_input(steady):
    with pytest.raises(ValueError, match="n_periods"):
        time_response_figure(*steady, n_periods=0)
    with pytest.raises(ValueError, match="dofs"):
        time_response_figure(*steady, dofs=("z_p",))
    with pytest.raises(ValueError, match="without"):
        time_response_figure(None, steady[1])


def test_transient_and_check_figures(runs, steady):
    fig = transient_figure(runs[1], steady[1])
    assert len(fig.axes) == 2 and all(_acc_unit(lab) for lab in _ylabels(fig))
    assert len(transient_figure(runs[0]).axes) == 2
    fig = periodic_check_figure(runs[1], steady[1], n_periods=2)
    assert len(fig.axes) == 2
    with pytest.raises(ValueError, match="TimeResponse"):
        transient_figure(steady[1])
    with pytest.raises(ValueError, match="n_periods"):
        periodic_check_figure(runs[1], steady[1], n_periods=100)


def test_spectrum_figure(steady, runs, slow_steady):
    fig = spectrum_figure(*steady)
    assert len(fig.axes) == 4
    assert fig.axes[-1].get_xlabel() == "frequency $f$ (Hz)"
    assert all(_acc_unit(lab) for lab in _ylabels(fig))
    fig = spectrum_figure(*runs, exact=steady, n_periods=8)
    assert len(fig.axes) == 4
    fig = spectrum_figure(*slow_steady, orders=3, f_max_hz=500.0)
    assert fig.axes[0].get_xlim() == (0.0, 500.0)


def test_spectrum_figure_lines_are_the_harmonics(steady):
    fig = spectrum_figure(*steady, orders=3)
    segs = fig.axes[0].collections[0].get_segments()
    gmf = gear_geometry(steady[0].params).gmf_hz
    np.testing.assert_allclose([s[0, 0] for s in segs], gmf * np.arange(1, 4))
    np.testing.assert_allclose([s[1, 1] for s in segs], steady[0].harmonic_amplitudes("y_p", 3))


def test_spectrum_figure_rejects_bad_input(steady):
    with pytest.raises(ValueError, match="orders"):
        spectrum_figure(*steady, orders=0)
    with pytest.raises(ValueError, match="f_max_hz"):
        spectrum_figure(*steady, f_max_hz=-1.0)
    with pytest.raises(ValueError, match="exact"):
        spectrum_figure(*steady, exact=(steady[0],))


def test_harmonic_bars_figure(steady, runs, slow_steady):
    fig = harmonic_bars_figure(*steady)
    assert len(fig.axes) == 2
    assert len(fig.axes[0].patches) == 4 * 3  # (ours, paper) x (without, with) x 3 orders
    heights = [r.get_height() for r in fig.axes[0].containers[0]]
    np.testing.assert_allclose(heights, steady[0].harmonic_amplitudes("y_p", 3))
    assert len(harmonic_bars_figure(*runs, n_periods=8, paper=False).axes[0].patches) == 2 * 3
    assert len(harmonic_bars_figure(*slow_steady, orders=5).axes) == 2
    with pytest.raises(ValueError, match="orders"):
        harmonic_bars_figure(*steady, orders=0)


def test_message_figure():
    fig = message_figure("no steady state")
    assert fig.axes[0].texts[0].get_text() == "no steady state"


# --- the widgets' views ------------------------------------------------------------------------------
def _pixels(fig):
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba()).copy()


@pytest.fixture(scope="module")
def other_steady():
    """A pair far from the defaults (slow, mu0 = 0 on both sides) to move a view away and back."""
    return periodic_steady_state(SLOW.replace(mu0=0.0)), periodic_steady_state(SLOW.replace(mu0=0.0))


@pytest.fixture(scope="module")
def view_sets(steady, other_steady):
    """Pairs that differ in speed (mesh period, GMF), in mu0 on either side and in load."""
    fast = GearParameters(n_p_rpm=2900.0, mu0=0.25, T_p=80.0, T_g=80.0 * GearParameters().T_g / 36.0)
    both_with = GearParameters(n_p_rpm=600.0, mu0=0.05)
    return [steady, other_steady,
            (periodic_steady_state(fast.replace(mu0=0.0)), periodic_steady_state(fast)),
            (periodic_steady_state(both_with.replace(mu0=0.2)), periodic_steady_state(both_with))]


@pytest.mark.parametrize("make_view", [TimeResponseView, SpectrumView,
                                       lambda: TimeResponseView(1, dofs=("x_p", "y_p"), paper=False)])
def test_updated_view_shows_what_a_fresh_view_shows(make_view, view_sets):
    # Pixel for pixel, from every set to every other: no data, colour, line style, title, legend
    # entry or axis limit of the earlier results survives an update.
    fresh = [_pixels(make_view().update(*pair)) for pair in view_sets]
    assert all(not np.array_equal(a, b) for i, a in enumerate(fresh) for b in fresh[i + 1:])
    for i, first in enumerate(view_sets):
        for j, second in enumerate(view_sets):
            if i != j:
                view = make_view()
                view.update(*first)
                assert view.update(*second) is view.fig
                np.testing.assert_array_equal(_pixels(view.fig), fresh[j], err_msg=f"set {i} -> set {j}")


def test_views_colour_by_friction_not_by_position(view_sets):
    # mu0 = 0 on both sides: both drawn as "without friction"; friction on both sides: both "with".
    for pair, colour in ((view_sets[1], COLORS["without"]), (view_sets[3], COLORS["with"])):
        fig = TimeResponseView().update(*pair)
        assert {to_hex(ln.get_color()) for ax in fig.axes for ln in ax.lines[:2]} == {colour}
        fig = SpectrumView().update(*pair)
        assert {to_hex(c.get_color()[0]) for ax in fig.axes for c in ax.collections} == {colour}


def test_time_response_view_draws_the_periodic_orbit(steady):
    view = TimeResponseView(n_periods=2)
    fig = view.update(*steady)
    assert len(fig.axes) == 2 and fig.axes[-1].get_xlabel() == "time t (ms)"
    assert all(_acc_unit(ax.get_ylabel()) for ax in fig.axes)
    T_ms = 1e3 * gear_geometry(steady[0].params).mesh_period
    for row, dof in enumerate(("y_p", "x_p")):
        for col, res in enumerate(steady):
            t, a = fig.axes[row].lines[col].get_data()
            a_res = res.acceleration[DOF_NAMES.index(dof)]
            n = res.t.size
            assert t.size == 2 * n + 1 and t[-1] == pytest.approx(2 * T_ms)
            np.testing.assert_array_equal(a[:n], a_res)
            np.testing.assert_array_equal(a[n:2 * n], a_res)  # the second period repeats the first
        assert [to_hex(ln.get_color()) for ln in fig.axes[row].lines[:2]] == [COLORS["without"], COLORS["with"]]
        title = fig.axes[row].get_title()
        assert f"{steady[0].peak_of(dof):.0f}" in title and f"{steady[1].peak_of(dof):.0f}" in title
    # Every curve and every paper line fits inside its panel.
    for ax in fig.axes:
        lo, hi = ax.get_ylim()
        assert all(lo <= np.min(ln.get_ydata()) and np.max(ln.get_ydata()) <= hi for ln in ax.lines if ln.get_visible())


def test_time_response_view_of_time_integrations(runs):
    # A run shows its last n_periods mesh periods (16 samples each, plus the closing sample).
    fig = TimeResponseView(n_periods=2).update(*runs)
    for col, run in enumerate(runs):
        t, a = fig.axes[0].lines[col].get_data()
        assert t.size == 2 * 16 + 1
        np.testing.assert_array_equal(a, run.acceleration[DOF_NAMES.index("y_p")][-t.size:])


def test_time_response_view_paper_lines(steady):
    fig = TimeResponseView().update(*steady)
    bands = [ln for ln in fig.axes[0].lines[2:] if ln.get_visible()]
    # Y: the paper's 819 without friction (dashed) and its "more than twice", 1638, with friction (dotted).
    assert sorted(ln.get_ydata()[0] for ln in bands) == [-1638.0, -819.0, 819.0, 1638.0]
    assert sorted(ln.get_linestyle() for ln in bands) == ["--", "--", ":", ":"]
    # X without friction: the paper reports zero, so no line; with friction its 490.
    assert sorted(ln.get_ydata()[0] for ln in fig.axes[1].lines[2:] if ln.get_visible()) == [-490.0, 490.0]
    assert not any(ln.get_visible() for ln in TimeResponseView(paper=False).update(*steady).axes[0].lines[2:])
    legend = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert legend == ["without friction (μ₀ = 0)", "with friction (μ₀ = 0.1)", "paper's amplitude"]


def test_spectrum_view_lines_are_the_harmonics(steady, other_steady):
    view = SpectrumView(orders=4)
    fig = view.update(*steady)
    gmf = gear_geometry(steady[0].params).gmf_hz
    for row, dof in enumerate(("y_p", "x_p")):
        ax = fig.axes[row]
        tops = []
        for col, res in enumerate(steady):
            segs = ax.collections[col].get_segments()
            np.testing.assert_allclose([s[0, 0] for s in segs], gmf * (np.arange(1, 5) + (col - 0.5) * 0.12))
            np.testing.assert_array_equal([s[1, 1] for s in segs], res.harmonic_amplitudes(dof, 4))
            assert to_hex(ax.collections[col].get_color()[0]) == COLORS["with" if col else "without"]
            tops.append(res.harmonic_amplitudes(dof, 4).max())
        assert ax.get_ylim() == pytest.approx((0.0, 1.05 * max(tops)))
    assert fig.axes[0].get_xlim() == pytest.approx((0.0, 4.5 * gmf))
    # No friction on either side: the X lines are all zero and the panel keeps a unit scale.
    fig = view.update(*other_steady)
    assert all(s[1, 1] == 0.0 for c in fig.axes[1].collections for s in c.get_segments())
    assert fig.axes[1].get_ylim() == (0.0, 1.0)


def test_views_reject_bad_input(steady, runs):
    with pytest.raises(ValueError, match="n_periods"):
        TimeResponseView(n_periods=0)
    with pytest.raises(ValueError, match="dofs"):
        TimeResponseView(dofs=("z_p",))
    with pytest.raises(ValueError, match="without"):
        TimeResponseView().update(None, steady[1])
    with pytest.raises(ValueError, match="orders"):
        SpectrumView(orders=0)
    with pytest.raises(ValueError, match="SteadyState"):
        SpectrumView().update(runs[0], steady[1])


# --- widgets ----------------------------------------------------------------------------------------
@pytest.fixture
def shown(monkeypatch):
    """Record what the widgets display (outside a kernel an Output widget captures nothing)."""
    objs = []
    monkeypatch.setattr(widget_base, "show_figure", objs.append)
    return objs


@pytest.fixture
def solved(monkeypatch):
    """Record the parameter sets the widgets solve for."""
    params = []
    real = widget_response.periodic_steady_state

    def spy(p, **kw):
        params.append(p)
        return real(p, **kw)

    monkeypatch.setattr(widget_response, "periodic_steady_state", spy)
    return params


def _slider(box, description_start):
    controls = box.children[0].children
    return next(c for c in controls if c.description.startswith(description_start))


@pytest.mark.parametrize("builder", [time_response_widget, spectra_widget])
def test_widget_draws_and_redraws(builder, shown, solved):
    box = builder()
    assert isinstance(box, w.VBox)
    assert isinstance(box.children[-1], w.Output)
    assert len(shown) == 1 and isinstance(shown[0], Figure)
    assert [p.mu0 for p in solved] == [0.0, 0.1]  # without, with
    legend_labels = [t.get_text() for t in shown[0].axes[0].get_legend().get_texts()]
    assert "with friction (μ₀ = 0.1)" in " ".join(legend_labels)
    _slider(box, "μ0").value = 0.2
    # The widget's view: the same figure, updated in place for the new mu0.
    assert len(shown) == 2 and shown[1] is shown[0]
    legend_labels = [t.get_text() for t in shown[1].axes[0].get_legend().get_texts()]
    assert "with friction (μ₀ = 0.2)" in " ".join(legend_labels)
    assert solved[-1].mu0 == 0.2 and solved[-2].mu0 == 0.0


def test_torque_slider_keeps_the_static_balance(shown, solved):
    box = time_response_widget()
    _slider(box, "T_p").value = 72.0
    p = solved[-1]
    assert p.T_p == 72.0 and p.T_g == pytest.approx(2 * GearParameters().T_g)


def test_spectra_widget_bars(shown):
    box = spectra_widget(bars=True)
    assert isinstance(shown[-1], Figure) and len(shown[-1].axes) == 2
    assert isinstance(box, w.VBox)


@pytest.mark.parametrize("builder", [time_response_widget, spectra_widget])
def test_widget_reports_parametric_instability(builder, shown):
    # Stiff bearings and little damping near 1650 rpm: a Floquet multiplier outside the unit circle
    # (parametric resonance). The bearing stiffness is pinned so that the test does not depend on the
    # defaults; with zeta_bearing = 0 exactly, the undamped, unexcited x motion already sits on the
    # unit circle, hence the small bearing damping.
    box = builder(base=GearParameters(k_bx=1e8, k_by=1e8, zeta_bearing=0.001))
    message = box.children[2]
    assert message.value == ""
    _slider(box, "pinion speed").value = 1650.0
    _slider(box, "ζ mesh").value = 0.0  # no exception escapes the observer
    assert "No steady state" in message.value and "Floquet multiplier" in message.value
    assert shown[-1].axes[0].texts[0].get_text().startswith("No steady state")
    _slider(box, "ζ mesh").value = 0.1  # back to a stable set: the widget's own figure, no message
    assert message.value == "" and shown[-1] is shown[0]
    if builder is time_response_widget:  # ... showing the steady state of the current sliders
        p = GearParameters(k_bx=1e8, k_by=1e8, zeta_bearing=0.001, n_p_rpm=1650.0, zeta_mesh=0.1)
        assert f"{periodic_steady_state(p).peak_of('y_p'):.0f}" in shown[-1].axes[0].get_title()
