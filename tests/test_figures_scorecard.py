"""Tables, figures and the widget of the chapters "Scorecard" and "What the paper leaves out"."""

import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure

import gearlib.widgets.variants as widget_variants
from gearlib import GearParameters
from gearlib.figures.scorecard import (
    amplitude_rows,
    damping_assumption_figure,
    figure_table,
    identification_figure,
    paper_vs_ours_figure,
    scorecard_table,
    variant_response_figure,
    variant_table,
)
from gearlib.periodic import periodic_steady_state
from gearlib.scorecard import FIGURES, ScoreRow, score_rows
from gearlib.variants import VARIANTS, VariantResult, friction_variant_study
from gearlib.widgets.variants import linear_variants, variant_figure, variant_widget


@pytest.fixture(scope="module")
def rows():
    return score_rows()


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _table_lines(md):
    return [line for line in md.splitlines() if line.startswith("|")]


def test_scorecard_table_has_a_line_per_row(rows):
    md = scorecard_table(rows)
    lines = _table_lines(md)
    assert len(lines) == 2 + len(rows)  # header, separator, one per row
    assert all(line.count("|") - line.count("\\|") == 7 for line in lines)
    for r, line in zip(rows, lines[2:]):
        assert r.quantity in line and r.verdict in line
    # A row the paper reports as zero has no ratio.
    zero = ScoreRow("X thing", 0.0, 0.0, None, "reproduced", "a | b")
    assert "| -- |" in scorecard_table([zero]) and "a \\| b" in scorecard_table([zero])


def test_tables_reject_bad_input():
    with pytest.raises(ValueError, match="rows"):
        scorecard_table([])
    with pytest.raises(ValueError, match="figures"):
        figure_table([{"figure": "1"}])
    with pytest.raises(ValueError, match="results"):
        variant_table([])


def test_figure_table_lists_every_figure():
    md = figure_table()
    assert len(_table_lines(md)) == 2 + len(FIGURES)
    assert "{doc}`Spectra <spectra>`" in md
    assert "{doc}" not in figure_table(links=False)


def _fake_result(name, y0, y1):
    side = {"y_peak": y0, "x_peak": 0.0, "y": [1.0, 2.0, 3.0], "x": [0.0, 0.0, 0.0]}
    other = {"y_peak": y1, "x_peak": 5.0, "y": [1.0, 2.0, 30.0], "x": [400.0, 1.0, 1.0]}
    return VariantResult(name, "a test", side, other, y1 / y0, True, "periodic")


def test_variant_table_rows():
    results = [_fake_result("derived", 100.0, 101.0), _fake_result("single-pair", 100.0, 250.0)]
    md = variant_table(results)
    lines = _table_lines(md)
    assert len(lines) == 2 + 1 + 2  # header, separator, paper, two variants
    assert "paper" in lines[2] and "single-pair" in lines[4]
    assert "| 2.500 |" in lines[4] and lines[4].endswith("| yes |")


def test_variant_study_feeds_the_table():
    """One real (linear, fast) variant through the study and the table."""
    md = variant_table(friction_variant_study(names=("derived",)))
    assert "| derived | periodic |" in md


def test_paper_vs_ours_figure(rows):
    amp = amplitude_rows(rows)
    assert amp and all(r.paper > 0 and r.ours > 0 and "ratio" not in r.quantity for r in amp)
    fig = paper_vs_ours_figure(rows)
    assert isinstance(fig, Figure)
    ax = fig.axes[0]
    assert ax.get_xscale() == "log" and "m/s$^2$" in ax.get_xlabel() and "m/s$^2$" in ax.get_ylabel()
    n_points = sum(len(line.get_xdata()) for line in ax.lines if line.get_marker() in ("o", "s"))
    assert n_points == len(amp)
    with pytest.raises(ValueError, match="amplitude"):
        paper_vs_ours_figure([r for r in rows if "Hz" in r.quantity])


def test_identification_figure_small_grid():
    fig = identification_figure(k_by_values=np.logspace(6, 10, 9), k_grid=np.logspace(6, 10, 4))
    assert isinstance(fig, Figure)
    ax1 = fig.axes[0]
    assert "N/m" in ax1.get_xlabel() and "Hz" in ax1.get_ylabel()
    assert len([line for line in ax1.lines if len(line.get_xdata()) == 9]) == 5  # five modes
    with pytest.raises(ValueError, match="k_by_values"):
        identification_figure(k_by_values=[1e7])
    with pytest.raises(ValueError, match="k_grid"):
        identification_figure(k_grid=[-1.0, 1e7])


def test_damping_assumption_figure_small_sweep():
    fig = damping_assumption_figure(zeta_values=[0.05, 0.1], forms=("as-printed",))
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    assert all("m/s$^2$" in ax.get_ylabel() for ax in fig.axes)
    with pytest.raises(ValueError, match="forms"):
        damping_assumption_figure(zeta_values=[0.1], forms=("bogus",))
    with pytest.raises(ValueError, match="zeta_values"):
        damping_assumption_figure(zeta_values=[0.0])


def test_variant_response_figure_and_edges():
    p = GearParameters()
    fig = variant_response_figure(periodic_steady_state(p.replace(mu0=0.0)), periodic_steady_state(p))
    assert isinstance(fig, Figure) and len(fig.axes) == 4
    assert fig.axes[2].get_xlabel() == "time $t/T_m$ (mesh periods)"
    with pytest.raises(ValueError, match="SteadyState"):
        variant_response_figure(None, None)
    with pytest.raises(ValueError, match="variant"):
        variant_figure("bogus", 0.1)
    with pytest.raises(ValueError, match="nonlinear"):
        variant_figure("tanh", 0.1)


# --- widget ------------------------------------------------------------------------------------------
@pytest.fixture
def shown(monkeypatch):
    """Record what the widget displays (outside a kernel an Output widget captures nothing)."""
    objs = []
    monkeypatch.setattr(widget_variants, "show_figure", objs.append)
    return objs


def test_linear_variants_are_the_piecewise_affine_ones():
    names = linear_variants()
    assert "derived" in names and "tanh" not in names and "actual-velocity" not in names
    assert all(GearParameters(**VARIANTS[n][1]).friction_is_piecewise_affine for n in names)


def test_widget_draws_and_redraws(shown):
    box = variant_widget()
    assert isinstance(box, w.VBox)
    assert len(shown) == 1 and isinstance(shown[0], Figure)
    dropdown, slider = box.children[0].children[:2]
    assert dropdown.value == "derived" and "tanh" not in dropdown.options
    dropdown.value = "single-pair"
    assert len(shown) == 2 and "single-pair" in shown[-1].axes[0].get_title()
    slider.value = 0.0
    assert len(shown) == 3
    status = box.children[1]
    assert status.value == ""
