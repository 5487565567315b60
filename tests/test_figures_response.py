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
from gearlib.model.equations import DOF_NAMES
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
from gearlib.solvers.periodic import periodic_steady_state
from gearlib.solvers.simulation import simulate
from gearlib.widgets.response import spectra_widget, time_response_widget

from .figure_checks import bar_centres, bar_heights, dft_amplitudes, hlines, measured_mesh_period, number, xy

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


# The paper's reported peaks (Section 3.2): Y 819 without friction, "more than twice" that with it,
# X 490 with friction (zero without: no line).
PAPER_PEAKS = {("y_p", 0.0): 819.0, ("y_p", 0.1): 2 * 819.0, ("x_p", 0.1): 490.0}


def _phase_index(t, T, n):
    """Sample index within the period of a steady state of n samples per period at times t."""
    return np.round((t % T) / (T / n)).astype(int) % n


@pytest.mark.parametrize("n_periods", [1, 3])
def test_time_response_figure_from_steady_states(steady, n_periods):
    fig = time_response_figure(*steady, n_periods=n_periods)
    assert len(fig.axes) == 4
    assert _ylabels(fig) and all(_acc_unit(lab) for lab in _ylabels(fig))
    assert fig.axes[-1].get_xlabel() == "time $t$ (ms)"
    T = measured_mesh_period(steady[0].params)
    for row, dof in enumerate(("y_p", "x_p")):
        for col, res in enumerate(steady):
            ax = fig.axes[2 * row + col]
            t_ms, a = xy(ax.lines[0])
            n = res.t.size
            # n_periods repetitions of the orbit plus the closing sample, on the uniform grid j T / n.
            np.testing.assert_allclose(t_ms, 1e3 * np.arange(n_periods * n + 1) * T / n, rtol=1e-9, atol=1e-15)
            np.testing.assert_array_equal(a, res.acceleration[DOF_NAMES.index(dof)][np.arange(n_periods * n + 1) % n])
            # The legend's peak is the solver's (jumps included), at least the largest plotted sample.
            peak = number(ax.lines[0].get_label())
            assert peak == pytest.approx(res.peak_of(dof), abs=0.5)
            assert res.peak_of(dof) >= np.abs(a).max()
            band = PAPER_PEAKS.get((dof, res.params.mu0))
            assert sorted(hlines(ax, color=COLORS["paper"])) == ([] if band is None else [-band, band])
    # Friction drives X: zero without it, nonzero with it.
    assert not fig.axes[2].lines[0].get_ydata().any() and fig.axes[3].lines[0].get_ydata().any()


def test_time_response_figure_from_runs_and_edges(runs, slow_steady, steady):
    fig = time_response_figure(*runs, n_periods=2)
    assert len(fig.axes) == 4
    T = gear_geometry(runs[0].params).mesh_period
    for row, dof in enumerate(("y_p", "x_p")):
        for col, (run, ss) in enumerate(zip(runs, steady)):
            t_ms, a = xy(fig.axes[2 * row + col].lines[0])
            # The last two mesh periods of the run (16 samples each, and the closing one), shifted by
            # whole periods to start within the first.
            i = DOF_NAMES.index(dof)
            np.testing.assert_array_equal(a, run.acceleration[i][-33:])
            shift = run.t[-33:] - 1e-3 * t_ms
            np.testing.assert_allclose(shift / T, np.round(shift[0] / T), rtol=0, atol=1e-9)
            assert 0.0 <= t_ms[0] < 1e3 * T
            # After 12 periods the run has nearly settled on the periodic orbit (within 2 % of its peak).
            orbit = ss.acceleration[i][_phase_index(run.t[-33:], T, ss.t.size)]
            np.testing.assert_allclose(a, orbit, rtol=0, atol=0.02 * max(ss.peak_of(dof), 1e-9))
    fig = time_response_figure(*slow_steady, n_periods=1, paper=False, dofs=("y_p",))
    assert len(fig.axes) == 2
    assert not any(hlines(ax, color=COLORS["paper"]) for ax in fig.axes)
    np.testing.assert_array_equal(fig.axes[1].lines[0].get_ydata()[:-1], slow_steady[1].acceleration[2])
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
    for ax, dof in zip(fig.axes, ("y_p", "x_p")):
        t_ms, a = xy(ax.lines[0])
        np.testing.assert_allclose(t_ms, 1e3 * runs[1].t, rtol=1e-12)
        np.testing.assert_array_equal(a, runs[1].acceleration[DOF_NAMES.index(dof)])
        pk = steady[1].peak_of(dof)
        assert sorted(hlines(ax, color="#000000")) == [-pk, pk]
    assert len(transient_figure(runs[0]).axes) == 2
    assert not hlines(transient_figure(runs[0]).axes[0], color="#000000")
    with pytest.raises(ValueError, match="TimeResponse"):
        transient_figure(steady[1])
    with pytest.raises(ValueError, match="n_periods"):
        periodic_check_figure(runs[1], steady[1], n_periods=100)


@pytest.mark.parametrize("case", [0, 1], ids=["without", "with"])
def test_periodic_check_figure_lines(runs, steady, case):
    run, ss = runs[case], steady[case]
    fig = periodic_check_figure(run, ss, n_periods=2)
    assert len(fig.axes) == 2
    T = gear_geometry(run.params).mesh_period
    for ax, dof in zip(fig.axes, ("y_p", "x_p")):
        i = DOF_NAMES.index(dof)
        t_ms, a = xy(ax.lines[0])
        np.testing.assert_allclose(t_ms, 1e3 * run.t[-33:], rtol=1e-12)
        np.testing.assert_array_equal(a, run.acceleration[i][-33:])
        # Markers: the orbit's samples (128 per period) at their own times, over the same window.
        tm_ms, am = xy(ax.lines[1])
        tm = 1e-3 * tm_ms
        assert tm[0] >= run.t[-33] - 1e-12 and tm[-1] <= run.t[-1] + 1e-12
        assert tm.size in (2 * ss.t.size, 2 * ss.t.size + 1)
        np.testing.assert_allclose(np.diff(tm), T / ss.t.size, rtol=1e-6)
        np.testing.assert_array_equal(am, ss.acceleration[i][_phase_index(tm, T, ss.t.size)])
        # Where the grids meet, line and markers agree to 2 % of the peak: the run has settled.
        common = np.isin(np.round(tm / (T / 128)), np.round(run.t[-33:] / (T / 128)))
        assert common.sum() >= 32
        np.testing.assert_allclose(am[common], np.interp(tm[common], run.t[-33:], a), rtol=0,
                                   atol=0.02 * max(ss.peak_of(dof), 1e-9))


def test_spectrum_figure(steady, runs, slow_steady):
    fig = spectrum_figure(*steady)
    assert len(fig.axes) == 4
    assert fig.axes[-1].get_xlabel() == "frequency $f$ (Hz)"
    assert all(_acc_unit(lab) for lab in _ylabels(fig))
    fig = spectrum_figure(*slow_steady, orders=3, f_max_hz=500.0)
    assert fig.axes[0].get_xlim() == (0.0, 500.0)
    gmf = 1.0 / measured_mesh_period(SLOW)  # 290 Hz: only the first line is below 500 Hz
    for ax, res, dof in zip(fig.axes, slow_steady * 2, ("y_p", "y_p", "x_p", "x_p")):
        segs = ax.collections[0].get_segments()
        assert [s[0, 0] for s in segs] == pytest.approx([gmf], rel=1e-9)
        assert segs[0][1, 1] == res.harmonic_amplitudes(dof, 1)[0]


@pytest.mark.parametrize("orders", [3, 10])
def test_spectrum_figure_lines_are_the_harmonics(steady, orders):
    fig = spectrum_figure(*steady, orders=orders)
    gmf = 1.0 / measured_mesh_period(steady[0].params)
    for ax, res, dof in zip(fig.axes, steady * 2, ("y_p", "y_p", "x_p", "x_p")):
        segs = ax.collections[0].get_segments()
        np.testing.assert_allclose([s[0, 0] for s in segs], gmf * np.arange(1, orders + 1), rtol=1e-9)
        assert all(s[0, 1] == 0.0 for s in segs)
        np.testing.assert_array_equal([s[1, 1] for s in segs], res.harmonic_amplitudes(dof, orders))
        # The exact lines against a plain DFT of the plotted orbit's 128 samples: the jumps of the
        # acceleration at the switching instants alias at O(1/128) (measured up to 4.4 %).
        i = DOF_NAMES.index(dof)
        np.testing.assert_allclose([s[1, 1] for s in segs][:3], dft_amplitudes(res.acceleration[i], np.arange(1, 4)),
                                   rtol=0.06, atol=1e-9)


def test_spectrum_figure_of_runs_is_their_dft(runs, steady):
    fig = spectrum_figure(*runs, exact=steady, n_periods=8)
    assert len(fig.axes) == 4
    gmf = 1.0 / measured_mesh_period(runs[0].params)
    for ax, run, ss, dof in zip(fig.axes, runs * 2, steady * 2, ("y_p", "y_p", "x_p", "x_p")):
        window = run.acceleration[DOF_NAMES.index(dof)][-129:-1]  # the last 8 whole periods, 128 samples
        bins = np.arange(65)  # up to Nyquist, 8 GMF (below the default f_max of 10.5 GMF)
        segs = ax.collections[0].get_segments()
        np.testing.assert_allclose([s[0, 0] for s in segs], bins * gmf / 8, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose([s[1, 1] for s in segs], dft_amplitudes(window, bins), rtol=1e-9, atol=1e-9)
        # The exact markers: harmonics 1..10 of the periodic solution (all below f_max = 10.5 GMF).
        x, y = xy([ln for ln in ax.lines if ln.get_marker() == "o"][0])
        np.testing.assert_allclose(x, gmf * np.arange(1, 11), rtol=1e-9)
        np.testing.assert_array_equal(y, ss.harmonic_amplitudes(dof, 10))
        # The run has nearly settled: its lines at k GMF are those of the orbit sampled on the same grid
        # (16 samples a period alias the jumps by some 10 %, so the exact lines are not the reference).
        T = 1.0 / gmf
        orbit = ss.acceleration[DOF_NAMES.index(dof)][_phase_index(run.t[-129:-1], T, ss.t.size)]
        at_gmf = 8 * np.arange(1, 4)
        np.testing.assert_allclose(dft_amplitudes(window, at_gmf), dft_amplitudes(orbit, at_gmf),
                                   rtol=0, atol=0.02 * max(ss.peak_of(dof), 1e-9))


def test_spectrum_figure_rejects_bad_input(steady):
    with pytest.raises(ValueError, match="orders"):
        spectrum_figure(*steady, orders=0)
    with pytest.raises(ValueError, match="f_max_hz"):
        spectrum_figure(*steady, f_max_hz=-1.0)
    with pytest.raises(ValueError, match="exact"):
        spectrum_figure(*steady, exact=(steady[0],))


# The paper's Fig. 11 (1, 2, 3 x GMF): Y without and with friction, X with friction (X without: zero).
PAPER_BARS = {("y_p", "without"): [326.0, 528.0, 24.0], ("y_p", "with"): [527.0, 1060.0, 937.0],
              ("x_p", "without"): [0.0, 0.0, 0.0], ("x_p", "with"): [357.0, 171.0, 51.0]}


def test_harmonic_bars_figure(steady, runs, slow_steady):
    fig = harmonic_bars_figure(*steady)
    assert len(fig.axes) == 2
    for ax, dof in zip(fig.axes, ("y_p", "x_p")):
        assert len(ax.patches) == 4 * 3  # (ours, paper) x (without, with) x 3 orders
        ours0, ours1, paper0, paper1 = ax.containers
        np.testing.assert_array_equal(bar_heights(ours0), steady[0].harmonic_amplitudes(dof, 3))
        np.testing.assert_array_equal(bar_heights(ours1), steady[1].harmonic_amplitudes(dof, 3))
        np.testing.assert_array_equal(bar_heights(paper0), PAPER_BARS[dof, "without"])
        np.testing.assert_array_equal(bar_heights(paper1), PAPER_BARS[dof, "with"])
        # Each group of four bars is centred on its order k.
        centres = np.array([bar_centres(c) for c in ax.containers])
        np.testing.assert_allclose(centres.mean(axis=0), [1, 2, 3], rtol=1e-12)
        # Bar labels print the heights.
        labels = [t.get_text() for t in ax.texts]
        assert labels[:3] == [f"{v:.0f}" for v in steady[0].harmonic_amplitudes(dof, 3)]
    # From time integrations: the DFT of the last 8 periods at bins 8, 16, 24 (k GMF).
    fig = harmonic_bars_figure(*runs, n_periods=8, paper=False)
    for ax, dof in zip(fig.axes, ("y_p", "x_p")):
        assert len(ax.patches) == 2 * 3
        for c, run in zip(ax.containers, runs):
            window = run.acceleration[DOF_NAMES.index(dof)][-129:-1]
            np.testing.assert_allclose(bar_heights(c), dft_amplitudes(window, [8, 16, 24]), rtol=1e-9, atol=1e-9)
    # Another speed is not the paper's pair: by default no paper bars.
    assert all(len(ax.containers) == 2 for ax in harmonic_bars_figure(*slow_steady).axes)
    # Five orders: the paper reports three, so its bars 4 and 5 are empty (zero height, no label).
    fig = harmonic_bars_figure(*slow_steady, orders=5, paper=True)
    assert len(fig.axes) == 2
    for ax, dof in zip(fig.axes, ("y_p", "x_p")):
        np.testing.assert_array_equal(bar_heights(ax.containers[1]), slow_steady[1].harmonic_amplitudes(dof, 5))
        np.testing.assert_array_equal(bar_heights(ax.containers[3]), PAPER_BARS[dof, "with"] + [0.0, 0.0])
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
    real = widget_response.friction_comparison

    def spy(p, **kw):
        comparison = real(p, **kw)
        params.extend([comparison.without.params, comparison.with_.params])
        return comparison

    monkeypatch.setattr(widget_response, "friction_comparison", spy)
    return params


def _slider(box, description_start):
    from gearlib.widgets._base import controls_of

    controls = controls_of(box)
    return next(c for c in controls if c.description.startswith(description_start))


@pytest.mark.parametrize("builder", [time_response_widget, spectra_widget])
def test_widget_draws_and_redraws(builder, shown, solved):
    box = builder()
    assert isinstance(box, w.VBox)
    assert isinstance(box.children[-2], w.Output) and "run this cell again" in box.children[-1].value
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
