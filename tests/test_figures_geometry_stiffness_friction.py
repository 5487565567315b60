"""Figures and widgets of the chapters "The gear pair", "Mesh stiffness" and "Sliding friction"."""

from __future__ import annotations

import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.patches import Circle, StepPatch

from gearlib import (
    GearParameters,
    contact_positions,
    friction_arms,
    friction_force,
    friction_power,
    friction_torques,
    gear_geometry,
    mesh_stiffness,
    pairs_in_contact,
    sliding_velocity,
)
from gearlib.figures._style import COLORS
from gearlib.model.mesh import static_mesh_load, switching_times
from gearlib.figures.friction import (
    friction_arms_figure,
    friction_force_torque_figure,
    friction_power_figure,
    friction_summary_figure,
    sliding_velocity_figure,
)
from gearlib.figures.geometry import geometry_table, meshing_schematic, parameter_table
from gearlib.figures.stiffness import mesh_stiffness_figure
from gearlib.widgets import _base

from .figure_checks import (
    assert_labelled,
    hlines,
    line,
    md_rows,
    number,
    numbers,
    stiffness_rises,
    textbook_geometry,
    vertical_spans,
    vlines,
    xy,
)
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


@pytest.mark.parametrize("p", [DEFAULT, NEAR_TWO, NEAR_ONE], ids=["default", "eps~2", "eps~1"])
@pytest.mark.parametrize("n_pairs", [2, 1])
def test_meshing_schematic_draws_the_geometry(p, n_pairs):
    # Every drawn point checked against the plane geometry of Table 1's inputs (mm): circles, the
    # centre distance, A on the gear's tip circle, B on the pinion's, P on the centre line.
    ref = textbook_geometry(p)
    # t = 0: a pair enters at A (double contact); eps / 2 of a period: the middle of single contact.
    t = (0.0 if n_pairs == 2 else 0.5 * ref.contact_ratio) * gear_geometry(p).mesh_period
    fig = meshing_schematic(p, t=t)
    for ax in fig.axes:
        circles = {c.get_label(): c for c in ax.patches if isinstance(c, Circle)}
        o1, o2 = np.array(circles["pinion base circle"].center), np.array(circles["gear base circle"].center)
        for wheel, r, r_b, r_a, centre in (("pinion", p.r_p, ref.r_bp, ref.r_ap, o1),
                                           ("gear", p.r_g, ref.r_bg, ref.r_ag, o2)):
            for kind, radius in (("base", r_b), ("pitch", r), ("tip", r_a)):
                c = circles[f"{wheel} {kind} circle"]
                assert c.get_radius() == pytest.approx(1e3 * radius, rel=1e-12)
                np.testing.assert_allclose(c.center, centre, rtol=0, atol=1e-12)
        assert np.linalg.norm(o2 - o1) == pytest.approx(1e3 * (p.r_p + p.r_g), rel=1e-12)
        points = [np.array(xy(ln)).ravel() for ln in ax.lines if ln.get_marker() == "o" and ln.get_color() == "k"]
        n1, n2, a, b, pitch = points
        assert np.linalg.norm(n1 - o1) == pytest.approx(1e3 * ref.r_bp, rel=1e-12)
        assert np.linalg.norm(n2 - o2) == pytest.approx(1e3 * ref.r_bg, rel=1e-12)
        assert np.linalg.norm(a - o2) == pytest.approx(1e3 * ref.r_ag, rel=1e-12)
        assert np.linalg.norm(b - o1) == pytest.approx(1e3 * ref.r_ap, rel=1e-12)
        assert np.linalg.norm(pitch - o1) == pytest.approx(1e3 * p.r_p, rel=1e-12)
        assert np.linalg.norm(pitch - o2) == pytest.approx(1e3 * p.r_g, rel=1e-12)
        # Contact points: the arms of the pairs in contact at t, measured from N1 along the line of action.
        contacts = [np.array(xy(ln)).ravel() for ln in ax.lines if ln.get_marker() == "o"
                    and ln.get_color() == COLORS["with"]]
        rho_p, in_contact = contact_positions(t, p)
        assert len(contacts) == int(pairs_in_contact(t, p)) == n_pairs
        np.testing.assert_allclose([np.linalg.norm(c - n1) for c in contacts], 1e3 * rho_p[in_contact], rtol=1e-12)


def test_parameter_table_numbers():
    rows = {r[0]: r[1:] for r in md_rows(parameter_table(DEFAULT))}
    assert [number(c) for c in rows["Teeth number $z$"]] == [58, 47]
    assert [number(c) for c in rows["Pitch radius $r$ (mm)"]] == [40.1, 32.5]
    assert [number(c) for c in rows["Mass $m$ (kg)"]] == [0.9, 0.58]
    n_g, _, n_g_printed = numbers(rows["Rotation speed (rpm)"][1])  # "1832.3 (Table 1: 1832.6)"
    assert number(rows["Rotation speed (rpm)"][0]) == 1485.0 and n_g_printed == 1832.6
    assert n_g == pytest.approx(1485.0 * 40.1 / 32.5, abs=0.05)  # pitch circles roll without slip
    eps, _, eps_printed = numbers(rows["Contact ratio $\\varepsilon$"][0])
    assert eps == pytest.approx(textbook_geometry(DEFAULT).contact_ratio, abs=5e-5) and eps_printed == 1.7822
    assert number(rows["Addendum $h_a$ (mm)"][0]) == 1.4
    assert number(rows["Motor torque $T_p$ (N m)"][0]) == 36.0
    assert number(rows["Load torque $T_g$ (N m)"][1]) == 29.2


@pytest.mark.parametrize("p", [DEFAULT, NEAR_TWO, NEAR_ONE], ids=["default", "eps~2", "eps~1"])
def test_geometry_table_numbers(p):
    ref = textbook_geometry(p)
    values = {r[1]: number(r[2]) for r in md_rows(geometry_table(p))}
    mm = {"$r_{bp}$": ref.r_bp, "$r_{bg}$": ref.r_bg, "$r_{ap}$": ref.r_ap, "$r_{ag}$": ref.r_ag,
          "$p_b$": ref.base_pitch, "$N_1N_2$": ref.n1n2, "$AC$": ref.ac, "$FB$": ref.fb,
          "$\\rho_{p}(P)$": ref.pitch_arm_p, "$AB$": ref.path}
    for symbol, value in mm.items():
        assert values[symbol] == pytest.approx(1e3 * value, abs=5e-4), symbol  # printed to 1 um
    assert values["$\\varepsilon$"] == pytest.approx(ref.contact_ratio, abs=5e-5)
    T = gear_geometry(p).mesh_period
    assert values["$T_m$"] == pytest.approx(1e3 * T, abs=5e-5)
    assert values["$f_m$"] == pytest.approx(1.0 / T, abs=0.05)
    assert len(values) == len(mm) + 3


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


@pytest.mark.parametrize("n_periods", [1, 3])
@pytest.mark.parametrize("p", [DEFAULT, NEAR_TWO, NEAR_ONE], ids=["default", "eps~2", "eps~1"])
def test_mesh_stiffness_figure_steps_are_the_stiffness(p, n_periods):
    fig = mesh_stiffness_figure(p, n_periods=n_periods)
    ax = fig.axes[0]
    (stairs,) = [pa for pa in ax.patches if isinstance(pa, StepPatch)]
    values, edges_ms = stairs.get_data()[:2]
    T = gear_geometry(p).mesh_period
    assert edges_ms[0] == 0.0 and edges_ms[-1] == pytest.approx(1e3 * n_periods * T, rel=1e-12)
    # Inside every step, at several points, the plotted value is K_m(t).
    frac = np.array([0.02, 0.3, 0.5, 0.7, 0.98])
    t = 1e-3 * (edges_ms[:-1, None] + frac[None, :] * np.diff(edges_ms)[:, None])
    np.testing.assert_array_equal(np.repeat(values[:, None], frac.size, axis=1), mesh_stiffness(t, p))
    # The drawn wave steps up exactly where K_m(t) does (located by bisection on K_m itself).
    rises = stiffness_rises(p, 1e-6 * T, n_periods * T * (1 - 1e-6))
    np.testing.assert_allclose(1e-3 * edges_ms[1:-1][np.diff(values) > 0], rises, rtol=1e-12)
    # Dashed mean: the time average of the drawn wave, eps k_pair with the textbook contact ratio.
    eps = textbook_geometry(p).contact_ratio
    (mean,) = hlines(ax, linestyle="--")
    assert mean == pytest.approx(np.sum(values * np.diff(edges_ms)) / edges_ms[-1], rel=1e-12)
    assert mean == pytest.approx(eps * p.k_pair, rel=1e-12)
    # Shading: exactly the stretches with two pairs, (eps - 1) T_m per period.
    spans = [s for s in vertical_spans(ax) if s[0] < edges_ms[-1]]
    double = values == 2 * p.k_pair
    np.testing.assert_allclose([s[0] for s in spans], edges_ms[:-1][double], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose([s[1] for s in spans], edges_ms[1:][double], rtol=1e-12)
    assert sum(s[1] - s[0] for s in spans) == pytest.approx(1e3 * n_periods * (eps - 1) * T, rel=1e-9)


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


def _away_from_switches(p, t, n_periods):
    """Points not within 1e-12 T of a switching instant (at a jump either side is a right answer)."""
    T = gear_geometry(p).mesh_period
    sw = switching_times(p, (n_periods + 1) * T)
    return np.min(np.abs(t[:, None] - sw[None, :]), axis=1) > 1e-12 * T


def _plotted_time(p, x):
    return x * gear_geometry(p).mesh_period


@pytest.mark.parametrize("n_periods", [1.0, 2.5])
@pytest.mark.parametrize("p", [DEFAULT, NEAR_TWO, NEAR_ONE], ids=["default", "eps~2", "eps~1"])
def test_friction_arms_figure_lines_are_the_arms(p, n_periods):
    ref = textbook_geometry(p)
    ax = friction_arms_figure(p, n_periods=n_periods).axes[0]
    for i in range(2):
        x, loaded_p = xy(line(ax, f"$\\rho_{{p,{i}}}$ (pair {i})"))
        _, loaded_g = xy(line(ax, f"$\\rho_{{g,{i}}}$ (pair {i})"))
        gaps = np.isnan(x)  # the breaks at whole mesh periods
        assert gaps.sum() == int(np.ceil(n_periods)) - 1
        t = _plotted_time(p, x[~gaps])
        rho_p, in_contact = contact_positions(t, p)
        ok = _away_from_switches(p, t, n_periods)
        lp, lg = loaded_p[~gaps], loaded_g[~gaps]
        np.testing.assert_array_equal(np.isnan(lp[ok]), ~in_contact[i][ok])
        np.testing.assert_allclose(lp[ok], np.where(in_contact[i], 1e3 * rho_p[i], np.nan)[ok], rtol=1e-9)
        # The gear's arm is the rest of N1N2 = (r_p + r_g) sin(alpha); loaded arms lie on the path A-B.
        np.testing.assert_allclose(lg[ok], 1e3 * ref.n1n2 - lp[ok], rtol=1e-9)
        loaded = lp[np.isfinite(lp)]
        assert loaded.min() >= 1e3 * ref.ac * (1 - 1e-9) and loaded.max() <= 1e3 * (ref.ac + ref.path) * (1 + 1e-9)
    # Dotted: the arms at the pitch point, r_bp tan(alpha) and r_bg tan(alpha).
    np.testing.assert_allclose(sorted(hlines(ax, linestyle=":")), 1e3 * np.sort([ref.pitch_arm_p, ref.pitch_arm_g]),
                               rtol=1e-12)


@pytest.mark.parametrize("n_periods", [1.0, 2.5])
@pytest.mark.parametrize("p", [DEFAULT, EDGE, NEAR_ONE], ids=["default", "edge", "eps~1"])
def test_sliding_velocity_figure_lines(p, n_periods):
    fig = sliding_velocity_figure(p, n_periods=n_periods)
    a1, a2 = fig.axes
    ref = textbook_geometry(p)
    T = gear_geometry(p).mesh_period
    for i in range(2):
        x, vs = xy(line(a1, f"$V_{{s,{i}}}$ (pair {i})"))
        x2, mu = xy(line(a2, f"$\\mu$ of pair {i}"))
        np.testing.assert_array_equal(x, x2)
        keep = np.isfinite(x)
        t = _plotted_time(p, x[keep])
        ok = _away_from_switches(p, t, n_periods)
        np.testing.assert_allclose(vs[keep][ok], sliding_velocity(t, p)[i][ok], rtol=1e-9, atol=1e-12)
        # mu = mu0 sgn(V_s) where the pair is in contact, nothing where it is not.
        np.testing.assert_array_equal(np.isnan(mu), np.isnan(vs))
        np.testing.assert_allclose(mu[np.isfinite(vs)], p.mu0 * np.sign(vs[np.isfinite(vs)]), rtol=0, atol=0)
    # The dotted pitch marks sit where the plotted V_s of pair 0 crosses zero (V_s is linear in t there,
    # so interpolating the plotted samples is exact), and there the arm is r_bp tan(alpha).
    x, vs = xy(line(a1, "$V_{s,0}$ (pair 0)"))
    j = np.flatnonzero((vs[:-1] < 0) & (vs[1:] > 0))
    zeros = x[j] - vs[j] * (x[j + 1] - x[j]) / (vs[j + 1] - vs[j])
    marks = vlines(a1, linestyle=":")
    np.testing.assert_allclose(sorted(marks), zeros, rtol=0, atol=1e-9)
    rho_p, _ = friction_arms(zeros * T, p)
    np.testing.assert_allclose(rho_p[0], ref.pitch_arm_p, rtol=1e-9)


@pytest.mark.parametrize("p, n_periods, mesh_force", [(DEFAULT, 1.0, None), (DEFAULT, 2, 500.0), (NEAR_ONE, 1.0, None),
                                                      (EDGE, 1.5, None)], ids=["default", "500N", "eps~1", "edge"])
def test_friction_force_torque_figure_lines(p, n_periods, mesh_force):
    fig = friction_force_torque_figure(p, n_periods=n_periods, mesh_force=mesh_force)
    a1, a2 = fig.axes
    ref = textbook_geometry(p)
    N = ref.static_load if mesh_force is None else mesh_force  # default: T_g / (r_g cos alpha)
    x, ff = xy(line(a1, "$F_f$ on the pinion"))
    t = _plotted_time(p, x)
    ok = _away_from_switches(p, t, n_periods)
    np.testing.assert_allclose(ff[ok], friction_force(t, N, p)[ok], rtol=1e-9, atol=1e-9)
    t_fp, t_fg = friction_torques(t, N, p)
    for label, expected in (("$T_{fp}$ (pinion)", t_fp), ("$T_{fg}$ (gear)", t_fg)):
        x2, y = xy(line(a2, label))
        np.testing.assert_array_equal(x2, x)
        np.testing.assert_allclose(y[ok], expected[ok], rtol=1e-9, atol=1e-12)
    # Independently: zero in double contact (the pairs cancel), mu0 N with the sign of (rho_p - pitch arm)
    # in single contact, and a pinion torque of mu0 N p_b / 2 in double contact.
    n = pairs_in_contact(t, p)
    rho_p, _ = friction_arms(t, p)
    single = (n == 1) & ok
    np.testing.assert_allclose(ff[(n == 2) & ok], 0.0, atol=1e-9)
    np.testing.assert_allclose(ff[single], p.mu0 * N * np.sign(rho_p[0] - ref.pitch_arm_p)[single], rtol=1e-12)
    _, y = xy(line(a2, "$T_{fp}$ (pinion)"))
    np.testing.assert_allclose(y[(n == 2) & ok], p.mu0 * N * ref.base_pitch / 2, rtol=1e-9, atol=1e-12)
    assert f"N = {N:.0f} N" in a1.get_title()


@pytest.mark.parametrize("p, mesh_force", [(DEFAULT, None), (NEAR_TWO, 800.0), (NEAR_ONE, None)],
                         ids=["default", "eps~2", "eps~1"])
def test_friction_power_figure_lines(p, mesh_force):
    ax = friction_power_figure(p, mesh_force=mesh_force).axes[0]
    N = textbook_geometry(p).static_load if mesh_force is None else mesh_force
    x, derived = xy(ax.lines[0])
    _, printed = xy(line(ax, "Eq. (14) as printed"))
    t = _plotted_time(p, x)
    ok = _away_from_switches(p, t, 1)
    np.testing.assert_allclose(derived[ok], friction_power(t, N, p.replace(friction_torque_sign="dissipative"))[ok],
                               rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(printed[ok], friction_power(t, N, p.replace(friction_torque_sign="as-printed"))[ok],
                               rtol=1e-9, atol=1e-9)
    # The derived sign dissipates mu0 N |V_s| per unit of load share: P = -mu0 N sum_i |V_s,i| / n.
    vs = np.abs(np.nan_to_num(sliding_velocity(t, p)))
    n = pairs_in_contact(t, p)
    np.testing.assert_allclose(derived[ok], (-p.mu0 * N * vs.sum(axis=0) / n)[ok], rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("p", [DEFAULT, EDGE, NEAR_ONE.replace(friction_torque_sign="as-printed")],
                         ids=["default", "edge", "eps~1 printed"])
def test_friction_summary_figure_lines(p):
    a1, a2 = friction_summary_figure(p, n_periods=1.5, mesh_force=700.0).axes
    x, ff = xy(a1.lines[0])
    x2, pf = xy(a2.lines[0])
    np.testing.assert_array_equal(x, x2)
    t = _plotted_time(p, x)
    ok = _away_from_switches(p, t, 1.5)
    np.testing.assert_allclose(ff[ok], friction_force(t, 700.0, p)[ok], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(pf[ok], friction_power(t, 700.0, p)[ok], rtol=1e-9, atol=1e-9)
    assert x[-1] == pytest.approx(1.5, rel=1e-8)


def test_friction_figures_near_contact_ratio_one():
    assert_labelled(friction_summary_figure(NEAR_ONE.replace(friction_torque_sign="as-printed")))
    assert_labelled(friction_force_torque_figure(NO_FRICTION))


def test_friction_figures_over_several_periods():
    assert_labelled(friction_arms_figure(DEFAULT, n_periods=2.5))
    assert_labelled(friction_force_torque_figure(DEFAULT, n_periods=2, mesh_force=500.0))
    with pytest.raises(ValueError, match="n_periods"):
        friction_power_figure(DEFAULT, n_periods=0)


def test_reference_load_is_static_load():
    # The static mesh load T_g / r_bg from Table 1: 29.2 N m / (32.5 mm cos 20 deg) = 956.1 N.
    assert static_mesh_load(DEFAULT) == pytest.approx(956.1, abs=0.05)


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
    _, status, out, _note = box.children
    return _base.controls_of(box), status, out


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


def test_stiffness_widget_addendum_slider_spans_the_valid_range_in_mm(shown):
    from gearlib.model.geometry import contact_ratio_of, valid_addendum_range

    box = stiffness_widget()
    controls, status, out = _parts(box)
    h_a = next(c for c in controls if "h_a" in c.description)
    lo, hi = valid_addendum_range(GearParameters())
    assert h_a.value == pytest.approx(1.4) and h_a.step == 0.01  # mm
    assert lo * 1e3 <= h_a.min < lo * 1e3 + 0.01 and hi * 1e3 - 0.01 < h_a.max <= hi * 1e3
    for end in (h_a.min, h_a.max):  # both ends draw: no position of the slider is refused
        before = len(shown)
        h_a.value = end
        assert status.value == "" and len(shown) == before + 1
        assert 1.0 < contact_ratio_of(GearParameters(h_a=end * 1e-3)) < 2.0
    # the log10 slider of k_pair: its value is the exponent, the SI value is written beside it
    k = next(c for c in controls if "k_pair" in c.description)
    assert k.description.startswith("log₁₀") and k.value == pytest.approx(7.0)
    k.value = 6.8
    assert box.children[0].children[1].value == "k_pair = 6.31e+06 N/m"


def test_friction_widget_toggles_torque_sign(shown):
    box = friction_widget()
    controls, status, out = _parts(box)
    toggle = next(c for c in controls if isinstance(c, w.ToggleButtons))
    toggle.value = "as-printed"
    fig = shown[-1][1]
    assert "as-printed" in fig.axes[0].get_title()
    mu0 = next(c for c in controls if isinstance(c, w.FloatSlider))
    mu0.value = 0.0
    assert status.value == "" and "$\\mu_0$ = 0," in shown[-1][1].axes[0].get_title()  # the title's mu0, as math
