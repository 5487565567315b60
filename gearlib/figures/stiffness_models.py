"""Figures and tables of the chapter "Which tooth model?": the tooth-stiffness presets side by side.

They draw a :class:`~gearlib.studies.stiffness_models.StiffnessModelComparison` (and detection studies
run with each preset); nothing is computed here but ratios of the results' own numbers.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure

from ..model.geometry import gear_geometry
from ..model.tooth_stiffness import STIFFNESS_MODELS
from ..studies.detection import DetectionStudy
from ..studies.stiffness_models import StiffnessModelComparison
from ._style import COLORS, FIGURE_WIDTH_IN, LABELS, OKABE_ITO, figure_legend, new_figure, styled
from ._tables import text_cell
from .detection import SIGNAL_SHORT

__all__ = ["stiffness_models_figure", "stiffness_model_presets_table", "stiffness_model_table",
           "detection_by_model_table"]

#: Colour and line style of each crack fraction after the healthy curve (Okabe-Ito, readable in grey).
_CRACK_STYLES = ((OKABE_ITO["bluish_green"], "--"), (OKABE_ITO["orange"], "-."), (OKABE_ITO["vermillion"], ":"),
                 (OKABE_ITO["reddish_purple"], (0, (5, 1))))


def _fraction_label(f: float) -> str:
    return "healthy" if f == 0.0 else f"crack {100 * f:.0f} %"


@styled
def stiffness_models_figure(comparison: StiffnessModelComparison) -> Figure:
    """Mesh stiffness K_m while the cracked pinion tooth passes, one panel per model, healthy and at each
    crack fraction (of that model's deepest crack); ISO 6336-1's mean mesh stiffness c_gamma b dotted.

    Each panel has its own stiffness axis (the crack's dip stays visible on the softer models); the ISO
    line is the common reference of their levels."""
    res = comparison.results
    fig, axes = new_figure(len(res), 1, figsize=(FIGURE_WIDTH_IN, 1.3 + 1.8 * len(res)), sharex=True, squeeze=False)
    T = gear_geometry(comparison.case.params).mesh_period
    x = comparison.t / T
    for ax, r in zip(axes[:, 0], res):
        for k, f in enumerate(comparison.crack_fractions):
            color, ls = (OKABE_ITO["black"], "-") if f == 0.0 else _CRACK_STYLES[(k - 1) % len(_CRACK_STYLES)]
            ax.plot(x, r.mesh[k] / 1e8, color=color, ls=ls, lw=2.0 if f == 0.0 else 1.5, label=_fraction_label(f))
        ax.axhline(comparison.iso.mesh_stiffness / 1e8, color=COLORS["paper"], ls=":", lw=1.2,
                   label=r"ISO 6336-1 $c_{\gamma\alpha} b$")
        ax.set_title(f"{r.model.label}\n({r.model.switches})", loc="left")
        ax.set_ylabel(r"$K_m$ ($10^8$ N/m)")
    axes[-1, 0].set_xlabel(LABELS["t_T"])
    figure_legend(fig, axes[0, 0].get_legend_handles_labels()[0], ncols=2)
    return fig


def stiffness_model_presets_table() -> str:
    """A Markdown table of :data:`~gearlib.model.tooth_stiffness.STIFFNESS_MODELS`: name (the key of
    ``ToothProperties.from_model``), who uses it, its two switches and its sources."""
    lines = ["| `from_model(...)` | model | clamp, fillet | follows |", "| --- | --- | --- | --- |"]
    for key, m in STIFFNESS_MODELS.items():
        lines.append(f"| `{key}` | {text_cell(m.label)} | {m.switches} | {text_cell(m.source)} |")
    return "\n".join(lines)


def stiffness_model_table(comparison: StiffnessModelComparison) -> str:
    """A Markdown table, a row per model: the healthy pair's maximum in single contact (10^8 N/m), its
    ratio to ISO's c' b, the healthy mesh's mean over ISO's c_gamma b, the fillet foundation's share at
    the pitch point, and the largest loss of pair stiffness along the path (%) at each crack fraction."""
    iso = comparison.iso
    cracks = [f for f in comparison.crack_fractions if f > 0.0]
    head = " | ".join(f"{100 * f:.0f} %" for f in cracks)
    lines = [f"| model | $\\hat k$ | $\\hat k / c'b$ | $\\bar K_m / c_{{\\gamma}} b$ | fillet | {head} |",
             "| --- | ---: | ---: | ---: | ---: |" + " ---: |" * len(cracks)]
    for r in comparison.results:
        loss = [100 * r.loss_range[comparison.crack_fractions.index(f), 1] for f in cracks]
        lines.append(
            f"| {text_cell(r.model.label)} | {r.max_single_pair / 1e8:.2f} | {r.max_single_pair / iso.single_pair:.2f} "
            f"| {r.mean_mesh / iso.mesh_stiffness:.2f} | {100 * r.fillet_share_at_pitch:.0f} % | "
            + " | ".join(f"{v:.0f}" for v in loss) + " |")
    return "\n".join(lines)


def detection_by_model_table(studies: Mapping[str, DetectionStudy], signals: Sequence[str] = ("y_p", "x_p")) -> str:
    """A Markdown table of the smallest detectable crack (mm, best indicator) per stiffness model (rows)
    and signal x mu0 (columns); "--": not found up to the deepest depth studied."""
    first = next(iter(studies.values()))
    mus = first.mu0
    cols = [f"{SIGNAL_SHORT[s]}, $\\mu_0$ = {m:g}" for s in signals for m in mus]
    lines = [f"| model | {' | '.join(cols)} |", "| --- |" + " ---: |" * len(cols)]
    for key, st in studies.items():
        if not np.array_equal(st.mu0, mus):
            raise ValueError("studies must share their mu0 (detection_study(..., mu0=...))")
        cells = []
        for s in signals:
            for v in st.best_indicator(s) * 1e3:
                cells.append("--" if np.isnan(v) else f"{v:.2f}")
        label = STIFFNESS_MODELS[key].label if key in STIFFNESS_MODELS else key
        lines.append(f"| {text_cell(label)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
