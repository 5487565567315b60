"""Every text of every figure is at least the smallest font size the style allows.

Part (a) of the figure text-size check (part (b), in tests/book/test_book_layout.py, measures each figure
image in the built pages). Every figure the book shows is built here as the book builds it: each
figure function with the chapter's inputs (a coarser speed grid for the order plot: its texts do not
depend on the grid) and each widget's first figure. The figure is rendered as the page gets it
(Jupyter's inline backend: ``savefig`` at the figure's dpi with ``bbox_inches="tight"``; the widgets:
``gearlib.widgets._base.show_figure``) and every Text artist actually drawn (titles, axis labels, tick
labels, legend texts, annotations, table cells, ...) is recorded with its font size in points.

The smallest size allowed is ``gearlib.figures._style.MIN_FONT_PT``; the browser check turns it into
CSS px with the image's dpi (``FIGURE_DPI``) and rendered width. Until the style exposes both names
the tests use the current values (tests/book/layout_probe.py) and ``test_style_exposes_...`` fails.

Every figure is also at most ``gearlib.figures._style.FIGURE_WIDTH_IN`` wide as the page gets it (the
PNG's width over its dpi, after the tight crop for the inline figures): then no page scales it down
and ``MIN_FONT_PT`` is what the reader sees.

Set FIGURE_TEXT_REPORT to a file name to append every figure's record as one JSON line.
"""

from __future__ import annotations

import inspect
import io
import json
import os
from functools import cache
from types import SimpleNamespace
from typing import Callable
from unittest import mock

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.text import Text  # noqa: E402

from gearlib import BEST_RECONSTRUCTION, GearParameters, gear_geometry, reconstruct, static_mesh_load  # noqa: E402

from .book.layout_probe import figure_text_constants  # noqa: E402

INLINE = {"bbox_inches": "tight"}  # what Jupyter's inline backend passes to print_figure
WIDGET: dict = {}  # gearlib.widgets._base.show_figure: a plain savefig


# --- the book's inputs, each built once --------------------------------------------------------
@cache
def book() -> SimpleNamespace:
    p = GearParameters()
    return SimpleNamespace(p=p, p0=p.replace(mu0=0.0), g=gear_geometry(p))


@cache
def steady() -> SimpleNamespace:
    from gearlib.solvers.periodic import periodic_steady_state

    b = book()
    return SimpleNamespace(ss=periodic_steady_state(b.p), ss0=periodic_steady_state(b.p0),
                           ss64=periodic_steady_state(b.p, samples_per_period=64))


@cache
def time_runs() -> SimpleNamespace:
    from gearlib.solvers.simulation import simulate

    b = book()
    kw = {"method": "LSODA", "rtol": 1e-8, "samples_per_period": 64}
    return SimpleNamespace(
        run=simulate(b.p, t_end=0.03, **kw),                                  # time_response chapter
        run0_40=simulate(b.p0, t_end=0.04, **kw), run_40=simulate(b.p, t_end=0.04, **kw),  # spectra
        run72=simulate(b.p, t_end=72 * b.g.mesh_period, method="LSODA", rtol=1e-9, samples_per_period=64),
    )


def _multipliers():
    from gearlib.figures.sweep import floquet_multipliers_figure
    from gearlib.solvers.periodic import floquet_multipliers

    b = book()
    lam = floquet_multipliers(b.p.replace(zeta_mesh=0.0, zeta_bearing=0.002, n_p_rpm=4550.0))
    return floquet_multipliers_figure({f"Table 1, {b.p.n_p_rpm:.0f} rpm": steady().ss,
                                       "$\\zeta_m$ = 0, $\\zeta_b$ = 0.002, 4550 rpm": lam})


def _order_plot():
    from gearlib.figures.sweep import order_plot_figure
    from gearlib.studies.sweep import resonance_speeds, speed_sweep

    p = book().p
    # the chapter sweeps 300 speeds over the same range (15 s); the texts are the same with 41
    sweep = speed_sweep(p, np.linspace(200.0, 3000.0, 41), orders=3)
    return order_plot_figure(sweep, resonance_speeds(p, orders=3), operating_rpm=p.n_p_rpm)


def _stability_chart():
    from gearlib.figures.sweep import stability_chart_figure
    from gearlib.studies.sweep import resonance_speeds, stability_map

    p_map = book().p.replace(zeta_bearing=0.002)
    smap = stability_map(p_map, np.linspace(4000.0, 5000.0, 61), "zeta_mesh", np.linspace(0.0, 0.006, 13))
    n_principal = 2.0 * resonance_speeds(p_map.replace(zeta_mesh=0.0), orders=1)[1][-1]
    return stability_chart_figure(smap, speed_lines={r"$f_{mesh} = 2 f_n$": n_principal})


@cache
def cracked() -> SimpleNamespace:
    """The inputs of the chapter "A cracked tooth" (coarser where the texts do not depend on it)."""
    from gearlib.studies.cracked_tooth import crack_depth_sweep, cracked_mesh
    from gearlib.solvers.revolution import revolution_steady_state
    from gearlib.model.tooth_stiffness import max_crack_depth

    p = book().p
    q_max = max_crack_depth(p)
    meshes = [cracked_mesh(p, q) for q in np.array([0.0, 0.25, 0.5, 0.75]) * q_max]
    healthy, crack = meshes[0], meshes[2]
    return SimpleNamespace(meshes=meshes, healthy=healthy, cracked=crack,
                           ss_h=revolution_steady_state(healthy.mesh), ss_c=revolution_steady_state(crack.mesh),
                           sweep=crack_depth_sweep(p, [0.0, 0.5e-3, 1e-3]))


@cache
def detection() -> SimpleNamespace:
    """The detection chapter's inputs, on a small study (the texts do not depend on its size)."""
    from gearlib import DetectionSettings, cracked_mesh, detection_study, error_steady_state, manufacturing_errors
    from gearlib import no_errors

    p = book().p
    one = manufacturing_errors(p, 6, 1, seed=7)
    solve = dict(n_revolutions=1, outputs=("y_p",), samples_per_period=16)
    signals = [error_steady_state(cracked_mesh(p, q).mesh, e, **solve).averages["y_p"][0]
               for q, e in ((1e-3, no_errors(p)), (0.0, one), (1e-3, one))]
    study = detection_study(p, [0.5e-3, 1.0e-3, 1.5e-3, 2.0e-3], [0.0, 0.1, 0.3],
                            settings=DetectionSettings(n_realisations=20, n_revolutions=2))
    return SimpleNamespace(p=p, signals=signals, study=study)


@cache
def _stiffness_models():
    from gearlib import stiffness_model_comparison

    return stiffness_model_comparison()


def _inline_cases() -> dict[str, tuple[Callable[[], Figure], list[str]]]:
    """name -> (build the figure as its chapter does, the figure functions it exercises)."""
    from gearlib import friction_bound, friction_stability, stability_border
    from gearlib.figures import cracked_tooth as ct
    from gearlib.figures import detection as dt
    from gearlib.figures import forensics as fo
    from gearlib.figures import friction as fr
    from gearlib.figures import geometry, model, modes, response, scorecard, stiffness
    from gearlib.figures import stiffness_models as sm
    from gearlib.figures import sweep as sw
    from gearlib.studies.identification import identification_study
    from gearlib.studies.scorecard import score_rows
    from gearlib.studies.comparison import damping_study
    from gearlib.studies.modal_studies import bearing_stiffness_scan, mean_system_response

    b = book()
    p = b.p
    return {
        "gear_pair: meshing_schematic": (lambda: geometry.meshing_schematic(p, t=0.25 * b.g.mesh_period),
                                         ["geometry.meshing_schematic"]),
        "mesh_stiffness: mesh_stiffness_figure": (lambda: stiffness.mesh_stiffness_figure(p, n_periods=3),
                                                  ["stiffness.mesh_stiffness_figure"]),
        "friction: friction_arms_figure": (lambda: fr.friction_arms_figure(p, n_periods=2),
                                           ["friction.friction_arms_figure"]),
        "friction: sliding_velocity_figure": (lambda: fr.sliding_velocity_figure(p, n_periods=1),
                                              ["friction.sliding_velocity_figure"]),
        "friction: friction_force_torque_figure": (lambda: fr.friction_force_torque_figure(p, n_periods=1),
                                                   ["friction.friction_force_torque_figure"]),
        "friction: friction_power_figure": (lambda: fr.friction_power_figure(p, n_periods=1),
                                            ["friction.friction_power_figure"]),
        "equations: six_dof_schematic": (lambda: model.six_dof_schematic(p=p), ["model.six_dof_schematic"]),
        "equations: friction_power_figure": (
            lambda: fr.friction_power_figure(p, n_periods=2.0, mesh_force=static_mesh_load(p)),
            ["friction.friction_power_figure"]),
        "linear_modes: frequency_response_figure velocity": (
            lambda: modes.frequency_response_figure(mean_system_response(p), "velocity"),
            ["modes.frequency_response_figure"]),
        "linear_modes: frequency_response_figure acceleration": (
            lambda: modes.frequency_response_figure(mean_system_response(p), "acceleration"),
            ["modes.frequency_response_figure"]),
        "linear_modes: modes_vs_bearing_stiffness_figure": (
            lambda: modes.modes_vs_bearing_stiffness_figure(bearing_stiffness_scan(p, np.logspace(7, 9, 41))),
            ["modes.modes_vs_bearing_stiffness_figure"]),
        "time_response: transient_figure": (lambda: response.transient_figure(time_runs().run, steady().ss),
                                            ["response.transient_figure"]),
        "time_response: periodic_check_figure": (
            lambda: response.periodic_check_figure(time_runs().run, steady().ss, n_periods=2),
            ["response.periodic_check_figure"]),
        "time_response: time_response_figure": (
            lambda: response.time_response_figure(steady().ss0, steady().ss, n_periods=5),
            ["response.time_response_figure"]),
        "spectra: spectrum_figure": (
            lambda: response.spectrum_figure(time_runs().run0_40, time_runs().run_40,
                                             exact=(steady().ss0, steady().ss), n_periods=32, orders=10),
            ["response.spectrum_figure"]),
        "spectra: harmonic_bars_figure": (lambda: response.harmonic_bars_figure(steady().ss0, steady().ss),
                                          ["response.harmonic_bars_figure"]),
        "widgets: message_figure": (
            lambda: response.message_figure("No steady state for these parameters:\nparametric instability."),
            ["response.message_figure"]),
        "beyond: convergence_check_figure": (
            lambda: sw.convergence_check_figure(steady().ss64, time_runs().run72, dof="y_p"),
            ["sweep.convergence_check_figure"]),
        "beyond: floquet_multipliers_figure": (_multipliers, ["sweep.floquet_multipliers_figure"]),
        "beyond: order_plot_figure": (_order_plot, ["sweep.order_plot_figure"]),
        "beyond: stability_chart_figure": (_stability_chart, ["sweep.stability_chart_figure"]),
        "scorecard: paper_vs_ours_figure": (lambda: scorecard.paper_vs_ours_figure(score_rows(p)),
                                            ["scorecard.paper_vs_ours_figure"]),
        "gaps: identification_figure": (lambda: scorecard.identification_figure(identification_study(p)),
                                        ["scorecard.identification_figure"]),
        "gaps: damping_assumption_figure": (
            lambda: scorecard.damping_assumption_figure(damping_study(p, np.linspace(0.02, 0.2, 10))),
            ["scorecard.damping_assumption_figure"]),
        "cracked_tooth: pair_stiffness_figure": (lambda: ct.pair_stiffness_figure(cracked().meshes),
                                                 ["cracked_tooth.pair_stiffness_figure"]),
        "cracked_tooth: cracked_mesh_stiffness_figure": (
            lambda: ct.cracked_mesh_stiffness_figure(cracked().healthy, cracked().cracked),
            ["cracked_tooth.cracked_mesh_stiffness_figure"]),
        "cracked_tooth: revolution_signal_figure": (
            lambda: ct.revolution_signal_figure(cracked().ss_h, cracked().ss_c),
            ["cracked_tooth.revolution_signal_figure"]),
        "cracked_tooth: sideband_figure": (lambda: ct.sideband_figure(cracked().ss_h, cracked().ss_c),
                                           ["cracked_tooth.sideband_figure"]),
        "cracked_tooth: crack_indicator_figure": (lambda: ct.crack_indicator_figure(cracked().sweep),
                                                  ["cracked_tooth.crack_indicator_figure"]),
        "crack_detection: real_gear_spectrum_figure": (
            lambda: dt.real_gear_spectrum_figure(*detection().signals, p.z_p, b.g.pinion_shaft_hz),
            ["detection.real_gear_spectrum_figure"]),
        "crack_detection: processing_figure": (
            lambda: dt.processing_figure(detection().signals[1], detection().signals[2], p.z_p),
            ["detection.processing_figure"]),
        "crack_detection: detection_probability_figure": (
            lambda: dt.detection_probability_figure(detection().study, mu_indices=(0, 1, 2), reference=1),
            ["detection.detection_probability_figure"]),
        "stiffness_models: stiffness_models_figure": (
            lambda: sm.stiffness_models_figure(_stiffness_models()), ["stiffness_models.stiffness_models_figure"]),
        "crack_detection: smallest_detectable_figure": (
            lambda: dt.smallest_detectable_figure(detection().study), ["detection.smallest_detectable_figure"]),
        "crack_detection: indicator_spread_figure": (
            lambda: dt.indicator_spread_figure(detection().study, "fm4", 1.5e-3, mu_index=1),
            ["detection.indicator_spread_figure"]),
        "crack_detection: pod_curve_figure": (
            lambda: dt.pod_curve_figure(detection().study, mu_indices=(0, 1, 2)), ["detection.pod_curve_figure"]),
        "forensics: friction_bound_figure": (
            lambda: fo.friction_bound_figure(friction_bound(p, np.geomspace(0.01, 0.9, 9), samples_per_period=128)),
            ["forensics.friction_bound_figure"]),
        "forensics: friction_stability_figure": (
            lambda: fo.friction_stability_figure(
                friction_stability(p, np.linspace(0.02, 0.9, 6), np.geomspace(1, 500, 6)),
                stability_border(p, fractions=(0.5, 0.9))),
            ["forensics.friction_stability_figure"]),
        "forensics: fingerprint_figure": (
            lambda: fo.fingerprint_figure(
                [reconstruct(p, "ours"), reconstruct(p, BEST_RECONSTRUCTION)], ["ours", "reconstruction 1"]),
            ["forensics.fingerprint_figure"]),
    }


def _widget_cases() -> dict[str, tuple[Callable[[], object], list[str]]]:
    """name -> (build the widget as its chapter does, the figure functions the figures it shows first
    exercise: one figure, or two for the crack widget)."""
    from gearlib.widgets.cracked_tooth import crack_widget
    from gearlib.widgets.detection import detection_widget
    from gearlib.widgets.friction import friction_widget
    from gearlib.widgets.modes import modes_widget
    from gearlib.widgets.response import spectra_widget, time_response_widget
    from gearlib.widgets.stiffness import stiffness_widget
    from gearlib.widgets.sweep import sweep_widget
    from gearlib.widgets.variants import variant_widget

    return {
        "mesh_stiffness: stiffness_widget": (stiffness_widget, ["stiffness.mesh_stiffness_figure"]),
        "friction: friction_widget": (friction_widget, ["friction.friction_summary_figure"]),
        "linear_modes: modes_widget": (modes_widget, ["modes.frequency_response_figure"]),
        "time_response: time_response_widget": (time_response_widget, ["response_views.TimeResponseView"]),
        "spectra: spectra_widget": (spectra_widget, ["response_views.SpectrumView"]),
        "beyond: sweep_widget": (sweep_widget, ["sweep.order_plot_figure"]),
        "gaps: variant_widget": (variant_widget, ["scorecard.variant_response_figure"]),
        "cracked_tooth: crack_widget": (crack_widget, ["cracked_tooth.crack_difference_figure", "cracked_tooth.sideband_figure"]),
        "crack_detection: detection_widget": (detection_widget, ["detection.IndicatorSpreadView"]),
    }


#: Figure functions whose figures no page shows, with the reason.
NOT_IN_THE_BOOK = {
    "paper_figures.draw_paper_figure": "files for slides: the book's figures (measured above), cropped",
}

INLINE_CASES = list(_inline_cases())
WIDGET_CASES = list(_widget_cases())


# --- reading the texts of a figure -------------------------------------------------------------
def _roles(fig: Figure) -> dict[int, str]:
    """id(Text) -> what it is (title, x label, tick label, legend, ...), for the messages."""
    roles: dict[int, str] = {}

    def put(texts, role):
        for t in texts:
            roles.setdefault(id(t), role)

    if getattr(fig, "_suptitle", None) is not None:
        put([fig._suptitle], "suptitle")
    for lg in fig.legends:
        put(lg.get_texts(), "legend")
        put([lg.get_title()], "legend title")
    for ax in fig.axes:
        put([ax.title, getattr(ax, "_left_title", ax.title), getattr(ax, "_right_title", ax.title)], "title")
        put([ax.xaxis.label], "x label")
        put([ax.yaxis.label], "y label")
        put([ax.xaxis.get_offset_text(), ax.yaxis.get_offset_text()], "axis offset")
        for axis, name in ((ax.xaxis, "x"), (ax.yaxis, "y")):
            for tick in axis.get_major_ticks() + axis.get_minor_ticks():
                put([tick.label1, tick.label2], f"{name} tick label")
        lg = ax.get_legend()
        if lg is not None:
            put(lg.get_texts(), "legend")
            put([lg.get_title()], "legend title")
        for child in ax.get_children():
            if child.__class__.__name__ == "Table":
                put([c.get_text() for c in child.get_celld().values()], "table cell")
        put(ax.texts, "text/annotation")
    put(fig.texts, "figure text")
    return roles


def figure_texts(fig: Figure, **savefig_kw) -> dict:
    """Render ``fig`` as the page gets it and record every Text artist that was drawn."""
    drawn: dict[int, Text] = {}
    real_draw = Text.draw

    def spy(self, renderer, *args, **kwargs):
        if self.get_visible() and self.get_text().strip():
            drawn[id(self)] = self
        return real_draw(self, renderer, *args, **kwargs)

    buf = io.BytesIO()
    with mock.patch.object(Text, "draw", spy):
        fig.savefig(buf, format="png", **savefig_kw)
    from PIL import Image

    natural = Image.open(io.BytesIO(buf.getvalue())).size
    roles = _roles(fig)
    texts = sorted(((float(t.get_fontsize()), roles.get(id(t), type(t).__name__), t.get_text().replace("\n", " "))
                    for t in drawn.values()), key=lambda x: x[0])
    width_in, height_in = (float(v) for v in fig.get_size_inches())
    return {"figsize_in": [width_in, height_in], "dpi": float(fig.dpi), "natural_px": list(natural),
            "n_texts": len(texts), "min_pt": texts[0][0] if texts else None,
            "smallest": texts[0][1:] if texts else None, "texts": texts}


def figure_width_limit() -> float:
    """The widest a figure may be as the page gets it, inches (``FIGURE_WIDTH_IN``; 3.5 until it exists)."""
    from gearlib.figures import _style

    return float(getattr(_style, "FIGURE_WIDTH_IN", 3.5))


def _check(name: str, record: dict) -> None:
    min_pt, dpi, source = figure_text_constants()
    record = {"figure": name, "min_font_pt": min_pt, "width_in": record["natural_px"][0] / record["dpi"], **record}
    report = os.environ.get("FIGURE_TEXT_REPORT")
    if report:
        with open(report, "a", encoding="utf-8") as fh:
            fh.write(json.dumps(record) + "\n")
    assert record["n_texts"] > 0, f"{name}: no text drawn"
    small = [t for t in record["texts"] if t[0] < min_pt - 1e-6]
    if small:
        w, h = record["figsize_in"]
        lines = "\n  ".join(f"{size:.2f} pt  {role}: {text[:60]!r}" for size, role, text in small)
        pytest.fail(
            f"{name} ({w:g} x {h:g} in at {record['dpi']:g} dpi, PNG {record['natural_px'][0]} px wide): "
            f"{len(small)} of {record['n_texts']} texts smaller than {min_pt:g} pt ({source}):\n  {lines}",
            pytrace=False)
    # One pixel of slack: the PNG's width is the cropped width rounded to whole pixels.
    limit = figure_width_limit()
    if record["natural_px"][0] > limit * record["dpi"] + 1.0:
        w, h = record["figsize_in"]
        pytest.fail(f"{name} ({w:g} x {h:g} in at {record['dpi']:g} dpi): {record['natural_px'][0]} px wide as the "
                    f"page gets it = {record['width_in']:.3f} in, wider than FIGURE_WIDTH_IN = {limit:g} in",
                    pytrace=False)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


# --- the tests ---------------------------------------------------------------------------------
def test_style_exposes_the_figure_text_constants():
    """The style module states the smallest figure font size, the dpi and the largest width of the book's figures."""
    from gearlib.figures import _style

    missing = [n for n in ("MIN_FONT_PT", "FIGURE_DPI", "FIGURE_WIDTH_IN") if not hasattr(_style, n)]
    if missing:
        pt, dpi, _ = figure_text_constants()
        pytest.fail(f"gearlib.figures._style does not define {', '.join(missing)}; meanwhile the figure text "
                    f"tests use the current values: MIN_FONT_PT = {pt:g} pt, FIGURE_DPI = {dpi:g}", pytrace=False)


@pytest.mark.parametrize("name", INLINE_CASES)
def test_figure_text_at_least_the_smallest_size(name):
    build, _ = _inline_cases()[name]
    _check(name, figure_texts(build(), **INLINE))


@pytest.mark.parametrize("name", WIDGET_CASES)
def test_widget_figure_text_at_least_the_smallest_size(name, monkeypatch):
    import gearlib.widgets._base as base
    import gearlib.widgets.cracked_tooth as cracked_widget
    import gearlib.widgets.detection as detection_widget
    import gearlib.widgets.variants as variants

    records: list[dict] = []

    def show(fig):  # measure the figure the widget would display, as show_figure renders it
        records.append(figure_texts(fig, **WIDGET))

    monkeypatch.setattr(base, "show_figure", show)
    monkeypatch.setattr(variants, "show_figure", show)
    monkeypatch.setattr(cracked_widget, "show_figure", show)
    monkeypatch.setattr(detection_widget, "show_figure", show)
    build, _ = _widget_cases()[name]
    build()
    assert records, f"{name}: the widget showed no figure"
    for i, record in enumerate(records):  # what the widget shows on creation: one figure (two for the crack)
        _check(name if i == 0 else f"{name} (figure {i + 1})", record)


def test_every_figure_function_is_measured():
    """A new figure function of gearlib.figures is measured here too (add it to the cases)."""
    import importlib
    import pkgutil

    import gearlib.figures as figures

    covered = {f for cases in (_inline_cases(), _widget_cases()) for _, funcs in cases.values() for f in funcs}
    covered |= set(NOT_IN_THE_BOOK)
    public = set()
    for info in pkgutil.iter_modules(figures.__path__):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"gearlib.figures.{info.name}")
        for name, obj in vars(module).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
                continue
            if hasattr(obj, "__deprecated__"):  # a former name, kept for one release
                continue
            if inspect.isfunction(obj) and obj.__annotations__.get("return") in ("Figure", Figure):
                public.add(f"{info.name}.{name}")
            elif inspect.isclass(obj) and name.endswith("View"):
                public.add(f"{info.name}.{name}")
    assert public - covered == set(), f"figure functions not measured: {sorted(public - covered)}"
