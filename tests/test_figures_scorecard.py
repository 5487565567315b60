"""Tables, figures and the widget of the chapters "Scorecard" and "What the paper leaves out"."""

import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure

import gearlib.widgets.variants as widget_variants
from matplotlib.collections import QuadMesh
from matplotlib.colors import to_hex
from scipy.linalg import eig

from gearlib import GearParameters, modal_analysis
from gearlib.model.equations import DOF_NAMES
from gearlib.figures._style import COLORS
from gearlib.figures.scorecard import (
    VERDICT_COLORS,
    amplitude_rows,
    damping_assumption_figure,
    figure_table,
    identification_figure,
    paper_vs_ours_figure,
    scorecard_table,
    variant_response_figure,
    variant_table,
)
from gearlib.solvers.periodic import ParametricInstabilityError, periodic_steady_state
from gearlib.studies.identification import identification_study
from gearlib.studies.comparison import FrictionComparison, damping_study
from gearlib.studies.scorecard import BASES, FIGURES, ScoreRow, figure_verdicts, score_rows
from gearlib.studies.variants import VARIANTS, VariantResult, friction_variant_study
from gearlib.widgets.variants import linear_variants, variant_figure, variant_widget

from .figure_checks import bar_heights, hlines, line, md_rows, number, numbers, textbook_geometry, vlines, xy

DEFAULT = GearParameters()


@pytest.fixture(scope="module")
def rows():
    return score_rows()


@pytest.fixture(scope="module")
def ours():
    """Our steady-state numbers, computed here: (peaks, harmonics) without and with friction."""
    out = {}
    for case, mu0 in (("without", 0.0), ("with", DEFAULT.mu0)):
        ss = periodic_steady_state(DEFAULT.replace(mu0=mu0))
        out[case] = {d: (ss.peak_of(d), ss.harmonic_amplitudes(d, 3)) for d in ("y_p", "x_p")}
    return out


def _assert_printed(printed: float, value: float) -> None:
    """A number printed to about four significant digits (gearlib.figures._tables.number_cell) stands for ``value``."""
    if value == 0.0:
        assert printed == 0.0
    elif abs(value) >= 1e6 or abs(value) < 1e-3:
        assert printed == pytest.approx(value, rel=5e-3)
    else:
        assert abs(printed - value) <= max(5e-4 * abs(value), 5e-5), (printed, value)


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
    zero = ScoreRow("x_thing", "X thing", 0.0, 0.0, None, "reproduced", "a | b", "structural")
    assert "| -- |" in scorecard_table([zero]) and "a \\| b" in scorecard_table([zero])


def test_scorecard_table_numbers(rows, ours):
    cells = md_rows(scorecard_table(rows))
    assert [c[0] for c in cells] == [r.quantity for r in rows]
    for r, (_, paper, mine, ratio, verdict, _) in zip(rows, cells):
        _assert_printed(number(paper), r.paper)
        _assert_printed(number(mine), r.ours)
        if r.paper == 0.0:
            assert ratio == "--"
        else:
            assert number(ratio) == pytest.approx(r.ours / r.paper, abs=5e-4)
        assert verdict == f"**{r.verdict}**"
    # The table's numbers against values computed here, and the paper's as printed in it.
    by_name = {c[0]: (number(c[1]), number(c[2])) for c in cells}
    freqs = modal_analysis(DEFAULT).frequencies_hz()
    independent = {
        "contact ratio": (1.7822, textbook_geometry(DEFAULT).contact_ratio),
        "gear speed (rpm)": (1832.6, 1485.0 * 40.1 / 32.5),  # pitch circles rolling without slip
        "1st mode (Hz)": (921.5, freqs[0]),
        "5th mode (Hz)": (1255.0, freqs[-1]),
        "Y amplitude without friction": (819.0, ours["without"]["y_p"][0]),
        "X amplitude with friction": (490.0, ours["with"]["x_p"][0]),
        "X amplitude without friction": (0.0, 0.0),
    }
    for k in range(3):  # the paper's Fig. 11
        independent[f"Y {k + 1}xGMF without friction"] = ([326.0, 528.0, 24.0][k], ours["without"]["y_p"][1][k])
        independent[f"Y {k + 1}xGMF with friction"] = ([527.0, 1060.0, 937.0][k], ours["with"]["y_p"][1][k])
        independent[f"X {k + 1}xGMF with friction"] = ([357.0, 171.0, 51.0][k], ours["with"]["x_p"][1][k])
        independent[f"X {k + 1}xGMF without friction"] = (0.0, 0.0)
    for name, (paper, mine) in independent.items():
        _assert_printed(by_name[name][0], paper)
        _assert_printed(by_name[name][1], mine)
    ratio_row = next(c for c in cells if c[0].startswith("Y amplitude ratio"))
    _assert_printed(number(ratio_row[2]), ours["with"]["y_p"][0] / ours["without"]["y_p"][0])


def test_tables_reject_bad_input():
    with pytest.raises(ValueError, match="rows"):
        scorecard_table([])
    with pytest.raises(ValueError, match="figures"):
        figure_table([{"figure": "1"}])
    with pytest.raises(ValueError, match="results"):
        variant_table([])


def test_scorecard_table_by_basis(rows):
    for basis in BASES:
        cells = md_rows(scorecard_table(rows, basis))
        assert [c[0] for c in cells] == [r.quantity for r in rows if r.basis == basis]
    with pytest.raises(ValueError, match="basis"):
        scorecard_table(rows, "guessed")


def test_figure_table_lists_every_figure(rows):
    verdicts = figure_verdicts(DEFAULT, rows)
    md = figure_table(verdicts)
    assert len(_table_lines(md)) == 2 + len(FIGURES)
    cells = md_rows(md)
    # The paper's result figures, in order (1 and 4 are drawings of the gear pair and the model).
    assert [c[0] for c in cells] == [f"Fig. {n}" for n in ("2", "3a", "3b", "5", "6", "7", "8", "9", "10", "11")]
    for c, f in zip(cells, verdicts):
        assert c[1] == f["paper_says"] and c[3] == f"**{f['shape']}**" and c[4] == f["reason"].replace("|", "\\|")
        assert c[2].endswith(f"<{f['chapter']}>`")
    assert "{doc}`Spectra <spectra>`" in md
    assert "{doc}" not in figure_table(verdicts, links=False)


class _FakeResponse:
    """Stands for a steady state with given peaks and harmonics (the Response protocol)."""

    exact = True

    def __init__(self, y_peak, x_peak, y, x):
        self.params, self.y_peak, self.x_peak, self.y, self.x = DEFAULT, y_peak, x_peak, y, x

    def peak_of(self, dof, n_periods=None):
        return self.y_peak if dof == "y_p" else self.x_peak

    def harmonic_amplitudes(self, dof, orders=3, n_periods=None):
        return np.array(self.y if dof == "y_p" else self.x)[:orders]


def _fake_result(name, y0, y1):
    side = _FakeResponse(y0, 0.0, [1.0, 2.0, 3.0], [0.0, 0.0, 0.0])
    other = _FakeResponse(y1, 5.0, [1.0, 2.0, 30.0], [400.0, 1.0, 1.0])
    return VariantResult(name, "a test", FrictionComparison(DEFAULT, side, other, "periodic"))


def test_variant_table_rows():
    results = [_fake_result("derived", 100.0, 101.0), _fake_result("single-pair", 100.0, 250.0)]
    md = variant_table(results)
    lines = _table_lines(md)
    assert len(lines) == 2 + 1 + 2  # header, separator, paper, two variants
    assert "paper" in lines[2] and "single-pair" in lines[4]
    assert "| 2.500 |" in lines[4] and lines[4].endswith("| yes |")
    cells = md_rows(md)
    # The paper's row: Y 819 -> more than 1638, Y 3 x GMF 24 -> 937, X 1 x GMF 357 (Section 3.2, Fig. 11).
    assert numbers(cells[0][2]) == [819.0, 1638.0] and numbers(cells[0][4]) == [24.0, 937.0]
    assert number(cells[0][5]) == 357.0
    for r, c in zip(results, cells[1:]):
        assert c[0] == r.name and c[1] == r.method
        assert numbers(c[2]) == [round(r.without["y_peak"]), round(r.with_["y_peak"])]
        assert number(c[3]) == pytest.approx(r.y_peak_ratio, abs=5e-4)
        assert numbers(c[4]) == [round(r.without["y"][2]), round(r.with_["y"][2])]
        assert number(c[5]) == pytest.approx(r.with_["x"][0], abs=0.05)


def test_variant_study_feeds_the_table(ours):
    """One real (linear, fast) variant through the study and the table, against steady states solved here."""
    md = variant_table(friction_variant_study(names=("derived",)))
    assert "| derived | periodic |" in md
    (_, _, peaks, ratio, third, x_first, pattern) = md_rows(md)[1]
    y0, y1 = ours["without"]["y_p"], ours["with"]["y_p"]
    assert numbers(peaks) == pytest.approx([y0[0], y1[0]], abs=0.5)
    assert number(ratio) == pytest.approx(y1[0] / y0[0], abs=5e-4)
    assert numbers(third) == pytest.approx([y0[1][2], y1[1][2]], abs=0.5)
    assert number(x_first) == pytest.approx(ours["with"]["x_p"][1][0], abs=0.05)
    assert pattern == "no"  # friction barely changes Y in our model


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


def test_paper_vs_ours_points(rows, ours):
    ax = paper_vs_ours_figure(rows).axes[0]
    points = [(x, y, ln.get_marker(), to_hex(ln.get_color()))
              for ln in ax.lines if ln.get_marker() in ("o", "s") for x, y in zip(*xy(ln))]
    # Expected, from the paper's numbers and the steady states solved here: every amplitude with a
    # nonzero value on both sides (X without friction is zero: not on a log axis). Circles without
    # friction, squares with it.
    expected = [(819.0, ours["without"]["y_p"][0], "o"), (490.0, ours["with"]["x_p"][0], "s")]
    for k in range(3):
        expected += [([326.0, 528.0, 24.0][k], ours["without"]["y_p"][1][k], "o"),
                     ([527.0, 1060.0, 937.0][k], ours["with"]["y_p"][1][k], "s"),
                     ([357.0, 171.0, 51.0][k], ours["with"]["x_p"][1][k], "s")]
    assert len(points) == len(expected) == 11
    got = sorted(points)
    for (x, y, marker, colour), (px, py, pm) in zip(got, sorted(expected)):
        assert x == px and y == pytest.approx(py, rel=1e-9) and marker == pm
        row = next(r for r in rows if r.paper == x and r.ours == pytest.approx(y, rel=1e-9))
        assert colour == VERDICT_COLORS[row.verdict]
    # The diagonal ours = paper, and the +/- 10 % band around it.
    diagonal = line(ax, "ours = paper")
    np.testing.assert_array_equal(*xy(diagonal))
    band = next(c for c in ax.collections if c.get_label() == "within 10 %")
    verts = band.get_paths()[0].vertices
    x_lo, x_hi = xy(diagonal)[0]
    assert verts[:, 1].max() == pytest.approx(1.1 * x_hi) and verts[:, 1].min() == pytest.approx(x_lo / 1.1)


def test_identification_figure_data():
    k_by = np.logspace(6, 10, 9)[::-1]  # unsorted on purpose
    grid = np.logspace(6, 10, 4)
    fig = identification_figure(identification_study(DEFAULT, k_by_values=k_by, k_grid=grid))
    ax1, ax2 = fig.axes[:2]
    expected = np.array([modal_analysis(DEFAULT.replace(k_by=float(k))).frequencies_hz() for k in np.sort(k_by)])
    for j in range(5):
        x, y = xy(line(ax1, f"mode {j + 1}"))
        np.testing.assert_array_equal(x, np.sort(k_by))
        np.testing.assert_allclose(y, expected[:, j], rtol=1e-9)
    # The bound: the torsional mesh mode with rigid y bearings, from a 2-DOF eigenproblem of the solid
    # discs with mesh stiffness eps k_pair (Table 1 inputs only): 1503 Hz.
    ref = textbook_geometry(DEFAULT)
    r = np.array([ref.r_bp, ref.r_bg])
    inertia = np.diag([0.5 * DEFAULT.m_p * DEFAULT.r_p**2, 0.5 * DEFAULT.m_g * DEFAULT.r_g**2])
    w2 = eig(ref.contact_ratio * DEFAULT.k_pair * np.outer(r, r), inertia, right=False).real.max()
    (bound,) = [ln.get_ydata()[0] for ln in ax1.lines if ln.get_label().startswith("bound")]
    assert bound == pytest.approx(np.sqrt(w2) / (2 * np.pi), rel=1e-9)
    assert bound == pytest.approx(1503, abs=1)
    assert sorted(hlines(ax1, color=COLORS["paper"])) == [921.5, 1255.0]
    assert vlines(ax1, color=COLORS["with"]) == [DEFAULT.k_by]
    # Right: the highest mode over the (k_bx, k_by) grid, rows k_by, columns k_bx; never below the bound.
    (mesh,) = [c for c in ax2.collections if isinstance(c, QuadMesh)]
    top = np.asarray(mesh.get_array()).reshape(4, 4)
    expected_top = np.array([[modal_analysis(DEFAULT.replace(k_bx=float(kx), k_by=float(ky))).frequencies_hz()[-1]
                              for kx in grid] for ky in grid])
    np.testing.assert_allclose(top, expected_top, rtol=1e-9)
    assert top.min() >= bound
    i, j = np.unravel_index(np.argmin(top), top.shape)
    (marker,) = [ln for ln in ax2.lines if ln.get_marker() == "o"]
    assert (marker.get_xdata()[0], marker.get_ydata()[0]) == (grid[j], grid[i])
    (star,) = [ln for ln in ax2.lines if ln.get_marker() == "*"]
    assert (star.get_xdata()[0], star.get_ydata()[0]) == (DEFAULT.k_bx, DEFAULT.k_by)


def test_identification_figure_small_grid():
    fig = identification_figure(identification_study(DEFAULT, np.logspace(6, 10, 9), np.logspace(6, 10, 4)))
    assert isinstance(fig, Figure)
    ax1 = fig.axes[0]
    assert "N/m" in ax1.get_xlabel() and "Hz" in ax1.get_ylabel()
    assert len([line for line in ax1.lines if len(line.get_xdata()) == 9]) == 5  # five modes
    with pytest.raises(ValueError, match="k_by_values"):
        identification_study(DEFAULT, k_by_values=[1e7])
    with pytest.raises(ValueError, match="k_grid"):
        identification_study(DEFAULT, k_grid=[-1.0, 1e7])


def test_damping_assumption_figure_small_sweep():
    fig = damping_assumption_figure(damping_study(DEFAULT, [0.05, 0.1], forms=("as-printed",)))
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    assert all("m/s$^2$" in ax.get_ylabel() for ax in fig.axes)
    with pytest.raises(ValueError, match="forms"):
        damping_study(DEFAULT, [0.1], forms=("bogus",))
    with pytest.raises(ValueError, match="zetas"):
        damping_study(DEFAULT, [0.0])


@pytest.mark.parametrize("p, zetas, forms", [
    (DEFAULT, [0.05, 0.1], ("as-printed",)),
    # Stiff, lightly damped bearings at 1650 rpm: parametrically unstable below some mesh damping, so
    # the curves have gaps there.
    (GearParameters(k_bx=1e8, k_by=1e8, zeta_bearing=0.001, n_p_rpm=1650.0), [0.001, 0.03, 0.1],
     ("equivalent-mass", "as-printed")),
], ids=["default", "gaps"])
def test_damping_assumption_figure_lines(p, zetas, forms):
    ax1, ax2 = damping_assumption_figure(damping_study(p, zetas, forms=forms)).axes
    n_gaps = 0
    for form in forms:
        for mu0, case in ((0.0, "without"), (p.mu0, "with")):
            peak, third = [], []
            for z in zetas:
                try:
                    ss = periodic_steady_state(p.replace(zeta_mesh=z, damping_form=form, mu0=mu0))
                except ParametricInstabilityError:
                    peak.append(np.nan), third.append(np.nan)
                    continue
                peak.append(ss.peak_of("y_p")), third.append(ss.harmonic_amplitudes("y_p", 3)[2])
            for ax, values in ((ax1, peak), (ax2, third)):
                x, y = xy(line(ax, f"{form}, {case} friction"))
                np.testing.assert_array_equal(x, zetas)
                np.testing.assert_allclose(y, values, rtol=1e-9)  # NaN where no stable steady state
            n_gaps += int(np.isnan(peak).sum())
    assert (n_gaps > 0) == (p is not DEFAULT)  # NaN exactly where the solver finds no steady state
    # The paper: Y peak 819 without friction, more than 1638 with it; Y at 3 x GMF 24 and 937.
    assert sorted(hlines(ax1, color=COLORS["paper"])) == [819.0, 1638.0]
    assert sorted(hlines(ax2, color=COLORS["paper"])) == [24.0, 937.0]
    assert vlines(ax1, color="#999999") == [p.zeta_mesh]


def test_variant_response_figure_data():
    p = DEFAULT.replace(friction_load_sharing="single-pair")
    without, with_ = periodic_steady_state(p.replace(mu0=0.0)), periodic_steady_state(p)
    fig = variant_response_figure(without, with_)
    paper = {"y_p": ([326.0, 528.0, 24.0], [527.0, 1060.0, 937.0]), "x_p": ([0.0, 0.0, 0.0], [357.0, 171.0, 51.0])}
    for row, dof in enumerate(("y_p", "x_p")):
        ax, bx = fig.axes[2 * row], fig.axes[2 * row + 1]
        for ln, res in zip(ax.lines[:2], (without, with_)):
            x, y = xy(ln)
            n = res.t.size
            np.testing.assert_allclose(x, np.arange(n + 1) / n, rtol=1e-9, atol=1e-15)  # one period, closed
            a = res.acceleration[DOF_NAMES.index(dof)]
            np.testing.assert_array_equal(y, np.append(a, a[0]))
            assert number(ln.get_label().split("peak")[1]) == pytest.approx(res.peak_of(dof), abs=0.5)
        heights = [bar_heights(c) for c in bx.containers]
        np.testing.assert_array_equal(heights[0], without.harmonic_amplitudes(dof, 3))
        np.testing.assert_array_equal(heights[1], with_.harmonic_amplitudes(dof, 3))
        np.testing.assert_array_equal(heights[2], paper[dof][0])
        np.testing.assert_array_equal(heights[3], paper[dof][1])
    # This variant does move X: a larger first harmonic than equal load sharing.
    assert with_.harmonic_amplitudes("x_p", 1)[0] > periodic_steady_state(DEFAULT).harmonic_amplitudes("x_p", 1)[0]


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
    from gearlib.widgets._base import controls_of

    dropdown, slider = controls_of(box)
    assert dropdown.value == "derived" and "tanh" not in dropdown.options
    dropdown.value = "single-pair"
    assert len(shown) == 2 and "single-pair" in shown[-1].axes[0].get_title()
    slider.value = 0.0
    assert len(shown) == 3
    status = box.children[1]
    assert status.value == ""
