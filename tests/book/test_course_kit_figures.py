"""The course kit draws the chapters' figures: each figure of ``gearlib.course_kit.CHAPTER_FIGURE_SET``,
rendered as the chapters' inline backend renders it (a 2x PNG, cropped), is the figure the chapter
shows (its stored output in ``book/``, which nbval holds to a fresh run). Not run on the oldest
stack: another Matplotlib draws other pixels."""

from __future__ import annotations

import base64
import io
import json
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
CHAPTERS = ROOT / "book"
RECORD = "application/papermill.record/image/png"

#: The name each chapter glues the kit's figure under (chapter stem -> glue name).
GLUED = {
    "friction_friction_arms": "fr_fig_arms", "friction_sliding_velocity": "fr_fig_sliding",
    "friction_friction_power": "fr_fig_power", "equations_friction_power_static_load": "eom_fig_friction_power",
    "linear_modes_modes_vs_bearing_stiffness": "modes_fig_stiffness",
    "time_response_transient": "tr_fig_transient", "time_response_periodic_check": "tr_fig_check",
    "beyond_convergence_check": "bt_fig_check", "beyond_floquet_multipliers": "bt_fig_multipliers",
    "beyond_order_plot": "bt_fig_orders", "beyond_stability_chart": "bt_fig_stability",
    "gaps_identification": "gp_fig_ident", "gaps_damping_assumption": "gp_fig_damping",
    "scorecard_paper_vs_ours": "sc_fig_scatter", "your_gear_pair_harmonic_amplitudes": "own_fig_bars",
    "your_gear_pair_pair_stiffness": "own_fig_crack", "cracked_tooth_pair_stiffness": "ct_fig_pair",
    "cracked_tooth_cracked_mesh_stiffness": "ct_fig_mesh", "cracked_tooth_revolution_signal": "ct_fig_signal",
    "cracked_tooth_sidebands": "ct_fig_sidebands", "cracked_tooth_crack_indicators": "ct_fig_indicators",
    "stiffness_models_stiffness_models": "sm_fig", "crack_detection_real_gear_spectrum": "dt_fig_spectrum",
    "crack_detection_processing": "dt_fig_processing", "crack_detection_detection_probability": "dt_fig_pod",
    "crack_detection_indicator_spread": "dt_fig_spread", "crack_detection_smallest_detectable": "dt_fig_answer",
    "crack_detection_pod_curves": "dt_fig_pod_curves", "forensics_friction_bound": "fo_fig_bound",
    "forensics_friction_stability": "fo_fig_stability", "forensics_fingerprint": "fo_fig_fingerprint",
}


def _glued(chapter: str) -> dict[str, bytes]:
    path = CHAPTERS / f"{chapter}.ipynb"
    out = {}
    for cell in json.loads(path.read_text())["cells"]:
        for o in cell.get("outputs", []):
            name = o.get("metadata", {}).get("scrapbook", {}).get("name")
            if name and RECORD in o.get("data", {}):
                out[name] = base64.b64decode(o["data"][RECORD])
    return out


def _pixels(png: bytes) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=np.int16)


def test_every_chapter_figure_of_the_kit_is_compared():
    from gearlib.course_kit import CHAPTER_FIGURE_SET

    assert sorted(GLUED) == sorted(f.stem for f in CHAPTER_FIGURE_SET)


@pytest.fixture(scope="module")
def studies():
    from gearlib import GearParameters
    from gearlib.course_kit import _Studies

    return _Studies(GearParameters())


@pytest.mark.parametrize("stem", sorted(GLUED))
def test_the_kit_draws_the_figure_the_chapter_shows_and_its_slide(stem, studies):
    """The kit's figure is the chapter's (the same pixels); laid out for a slide it keeps the same
    panels with the same curves, side by side on 16:9, each axis labelled. One drawing serves both:
    the slide is the book figure re-laid."""
    import matplotlib.pyplot as plt
    from IPython.core.pylabtools import print_figure

    from gearlib.course_kit import CHAPTER_FIGURE_SET, SLIDE_SIZE_IN, _panels, _slide_layout

    entry = next(f for f in CHAPTER_FIGURE_SET if f.stem == stem)
    stored = _glued(entry.chapter)[GLUED[stem]]
    fig = entry.builder(studies)
    try:
        drawn = print_figure(fig, "retina", bbox_inches="tight", base64=False)
        curves = [len(ax.get_lines()) for ax in _panels(fig)]
        _slide_layout(fig)
        fig.canvas.draw()
        assert tuple(fig.get_size_inches()) == pytest.approx(SLIDE_SIZE_IN)
        panels = _panels(fig)
        assert [len(ax.get_lines()) for ax in panels] == curves
        assert all(ax.get_xlabel() for ax in panels), stem
        boxes = [ax.get_position() for ax in panels]
        assert all(b.width > 0.1 and b.height > 0.1 for b in boxes), (stem, boxes)  # none squeezed away
    finally:
        plt.close(fig)
    a, b = _pixels(stored), _pixels(drawn)
    assert a.shape == b.shape, f"{stem}: {b.shape} drawn, {a.shape} in the chapter"
    # the same drawing: at most a few dozen anti-aliased pixels apart (none on the same machine and
    # stack; 20 instead of 24 friction coefficients in the bound moves 0.035 % of its pixels)
    differ = np.mean(np.abs(a - b).max(axis=2) > 24)
    assert differ < 1e-4, f"{stem}: {100 * differ:.3f} % of the pixels differ from the chapter's figure"
