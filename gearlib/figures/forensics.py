"""Figures and tables of the forensics chapter: the friction bound, the stability border, the ranked
reconstructions, and the scorecard beside the best of them.

Each draws results of :mod:`gearlib.studies.forensics` and :mod:`gearlib.studies.reconstruction`;
nothing is solved here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from ..paper import FRICTION_PEAK_FACTOR
from ..studies.forensics import FrictionBound, FrictionStability, StabilityBorder
from ..studies.reconstruction import FINGERPRINT, HELD_OUT, MATCH_FACTOR, SCORED, Reconstruction
from ..studies.scorecard import ScoreRow
from ._style import COLORS, FIGURE_WIDTH_IN, OKABE_ITO, figure_legend, log_axis, new_figure, styled
from ._tables import number_cell, text_cell

__all__ = ["friction_bound_figure", "friction_stability_figure", "reconstruction_table", "fingerprint_table",
           "fingerprint_figure", "reconstruction_scorecard_table"]


@styled
def friction_bound_figure(bound: FrictionBound, fig: Figure | None = None) -> Figure:
    """The largest peak ratio with / without friction the bound admits over mu0, the solver's ratio,
    and the paper's "more than two times"."""
    if not isinstance(bound, FrictionBound):
        raise ValueError("bound must be a FrictionBound (gearlib.friction_bound)")
    fig, ax = new_figure(1, 1, figsize=(FIGURE_WIDTH_IN, 4.2), fig=fig)
    finite = np.isfinite(bound.change_bound)
    ax.fill_between(bound.mu0[finite], 2.0 - bound.peak_ratio_bound[finite], bound.peak_ratio_bound[finite],
                    color=COLORS["with"], alpha=0.18, lw=0, label="what the bound allows")
    ax.plot(bound.mu0, bound.peak_ratio_bound, color=COLORS["with"], lw=1.6, label="bound")
    ax.plot(bound.mu0, bound.peak_ratio_actual, color=COLORS["without"], lw=2.0, ls="--", label="exact steady state")
    ax.axhline(FRICTION_PEAK_FACTOR, color=COLORS["paper"], lw=1.6, ls=":", label="paper: more than 2")
    ax.axvline(0.1, color=OKABE_ITO["black"], lw=0.8, ls="-.")
    ax.annotate(r"$\mu_0 = 0.1$", (0.1, 2.35), ha="center", va="bottom", backgroundcolor="white")
    log_axis(ax, "x")
    ax.set_xlabel(r"friction coefficient $\mu_0$")
    ax.set_ylabel(r"$\ddot y_p$ peak, with / without")
    ax.set_ylim(0.0, 2.6)
    figure_legend(fig, ax.get_legend_handles_labels()[0])
    return fig


@styled
def friction_stability_figure(stability: FrictionStability, border: StabilityBorder,
                              fig: Figure | None = None) -> Figure:
    """Top: where a stable steady state exists over mu0 and the arm scale, bounded by the border as
    computed row by row (markers; the unstable side shaded) and the line mu0 x scale = const of the
    bisection. Bottom: the Y peak and its 1 x GMF line with / without friction on the way to the
    border."""
    if not isinstance(stability, FrictionStability):
        raise ValueError("stability must be a FrictionStability (gearlib.friction_stability)")
    if not isinstance(border, StabilityBorder):
        raise ValueError("border must be a StabilityBorder (gearlib.stability_border)")
    if stability.border_scale is None:
        raise ValueError("stability carries no border_scale: compute it with gearlib.friction_stability")
    fig, (top, bottom) = new_figure(2, 1, figsize=(FIGURE_WIDTH_IN, 7.0), fig=fig)
    s_max = float(stability.arm_scale.max())
    found = np.isfinite(stability.border_scale)
    top.fill_betweenx(stability.mu0[found], stability.border_scale[found], s_max, color=COLORS["with"],
                      alpha=0.3, lw=0)
    top.plot(stability.border_scale[found], stability.mu0[found], ls="none", marker="o", ms=4,
             color=COLORS["with"], label="border, root-found per row")
    s = np.geomspace(stability.arm_scale.min(), s_max, 200)
    top.plot(s, border.product / s, color=OKABE_ITO["black"], lw=1.2, ls="--",
             label=rf"$\mu_0 \times$ scale = {border.product:.2f}")
    # where the book's pair sits on the map: its mu0 with the arms as derived (scale as set)
    here = (stability.params.friction_arm_scale, stability.params.mu0)
    if stability.arm_scale.min() <= here[0] <= s_max and stability.mu0.min() <= here[1] <= stability.mu0.max():
        top.plot(*here, ls="none", marker="*", ms=13, color=OKABE_ITO["black"], markerfacecolor="white",
                 markeredgewidth=1.4, zorder=5, clip_on=False,
                 label=rf"operating point ($\mu_0$ = {here[1]:g}, scale {here[0]:g})")
    top.set_xlim(stability.arm_scale.min(), s_max)
    top.set_ylim(stability.mu0.min(), stability.mu0.max())
    log_axis(top, "x")
    top.set_xlabel("friction arm scale (× the arms)")
    top.set_ylabel(r"$\mu_0$")
    top.text(0.97, 0.92, "unstable", transform=top.transAxes, ha="right", va="top")
    top.text(0.3, 0.3, "stable", transform=top.transAxes, ha="left", va="bottom")  # clear of the star
    x = border.products / border.product
    bottom.plot(x, border.peak_ratio, color=COLORS["with"], lw=1.8, marker="o", label="Y peak")
    if border.gmf_ratio is not None:
        bottom.plot(x, border.gmf_ratio, color=COLORS["without"], lw=1.6, ls="--", marker="s", ms=4,
                    label=r"Y at 1$\times$GMF")
    bottom.axhline(FRICTION_PEAK_FACTOR, color=COLORS["paper"], lw=1.6, ls=":", label="paper: more than 2")
    bottom.set_xlabel(r"$\mu_0 \times$ scale / border")
    bottom.set_ylabel(r"$\ddot y_p$, with / without")
    bottom.set_ylim(0.0, 2.6)
    handles = top.get_legend_handles_labels()[0] + bottom.get_legend_handles_labels()[0]
    figure_legend(fig, handles)
    return fig


def _score(x: float, digits: int = 2) -> str:
    # inf: a number the paper reports is exactly zero here (e.g. no X at all), infinitely far off in log10
    return "∞" if x == math.inf else "--" if not math.isfinite(x) else f"{x:.{digits}f}"


def _control(x: float) -> str:
    return "--" if not math.isfinite(x) else f"{x:.2f}"


def reconstruction_table(results: Sequence[Reconstruction], limit: int | None = None) -> str:
    """A Markdown table of the ranked reconstructions, one number a cell: the score (3 decimals, enough
    to tell the ranks apart), the held-out numbers' score, how many scored numbers match, the Y peak
    ratio with / without friction, and the three controls
    (:class:`~gearlib.studies.reconstruction.Reconstruction`): the frictionless Y peak over ours, the
    friction run's code at mu0 = 0 over the frictionless run, X without friction over X with. (The
    score's friction and frictionless parts are
    :attr:`~gearlib.studies.reconstruction.Reconstruction.friction_score` and
    :attr:`~gearlib.studies.reconstruction.Reconstruction.frictionless_score`.) A hypothesis without
    a steady state shows "--" (its reason is :attr:`~gearlib.studies.reconstruction.Reconstruction.note`)."""
    if not results or not all(isinstance(r, Reconstruction) for r in results):
        raise ValueError("results must be a non-empty sequence of Reconstruction (gearlib.reconstruction_search)")
    lines = [f"| # | hypothesis | score | held out | matched (of {len(SCORED)}) | Y ratio | Y₀ / ours "
             "| code at μ0 = 0 | X₀ / X |",
             "| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for k, r in enumerate(results[:limit], start=1):
        if r.stable:
            cells = [_score(r.score, 3), _score(r.held_out_score), str(len(r.matched)),
                     _score(r.values["Y peak, with / without"]), _control(r.control), _control(r.code_control),
                     _control(r.x_control)]
        else:
            cells = ["--"] * 7
        lines.append(f"| {k} | {text_cell(r.hypothesis.name)} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def fingerprint_table(results: Sequence[Reconstruction], labels: Sequence[str] | None = None) -> str:
    """A Markdown table of the paper's fingerprint next to each reconstruction's (one column each, headed
    by ``labels`` or the hypothesis names), each number marked ✓ when it matches
    (:attr:`~gearlib.studies.reconstruction.Reconstruction.matched`, or for a held-out number
    :attr:`~gearlib.studies.reconstruction.Reconstruction.held_out_matched`); held-out rows say so."""
    if not results or not all(isinstance(r, Reconstruction) and r.stable for r in results):
        raise ValueError("results must be stable reconstructions (gearlib.reconstruct)")
    heads = [r.hypothesis.name for r in results] if labels is None else list(labels)
    if len(heads) != len(results):
        raise ValueError(f"labels must hold one label per result ({len(results)}), not {len(heads)}")
    lines = ["| number | paper | " + " | ".join(text_cell(h) for h in heads) + " |",
             "| --- | ---: | " + " | ".join("---:" for _ in results) + " |"]
    for key, paper in FINGERPRINT.items():
        cells = []
        for r in results:
            mark = " ✓" if key in r.matched or key in r.held_out_matched else ""
            cells.append(f"{r.values[key]:.3g}{mark}")
        shown = f"> {paper:.3g}" if key == "Y peak, with / without" else f"{paper:.3g}"
        name = f"{key} (held out)" if key in HELD_OUT else key
        lines.append(f"| {text_cell(name)} | {shown} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


#: Short row labels of the fingerprint figure (its caption spells them out): "ratio" is with / without
#: friction, "X/Y" X next to Y with friction, a subscript 0 the frictionless run.
FINGERPRINT_SHORT: dict[str, str] = {
    "Y peak, with / without": "Y peak ratio", "Y 1xGMF, with / without": "Y 1× ratio",
    "Y 2xGMF, with / without": "Y 2× ratio", "Y 3xGMF, with / without": "Y 3× ratio",
    "X peak with / Y peak without": "X peak / Y₀ peak", "X / Y 1xGMF, with": "X/Y 1×", "X / Y 2xGMF, with": "X/Y 2×",
    "X / Y 3xGMF, with": "X/Y 3×", "Y 2x / 1xGMF, without": "Y₀ 2×/1×", "Y 3x / 1xGMF, without": "Y₀ 3×/1×",
    "Y peak / 1xGMF, without": "Y₀ peak/1×",
}

_FINGERPRINT_MARKERS = ("o", "s", "^", "D", "v")
_FINGERPRINT_COLORS = (COLORS["without"], COLORS["with"], COLORS["pinion"], COLORS["gear"], COLORS["mode"])


@styled
def fingerprint_figure(results: Sequence[Reconstruction], labels: Sequence[str], fig: Figure | None = None) -> Figure:
    """Each fingerprint number (one row, log scale): the paper's (a bar, with the band of
    :data:`~gearlib.studies.reconstruction.MATCH_FACTOR` around it), and each of ``results`` as a marker
    labelled ``labels`` (e.g. ours and the best three reconstructions). Rows are labelled by
    ``FINGERPRINT_SHORT`` of this module; held-out rows are marked "*"."""
    if not results or not all(isinstance(r, Reconstruction) and r.stable for r in results):
        raise ValueError("results must be stable reconstructions (gearlib.reconstruct)")
    if len(labels) != len(results) or len(results) > len(_FINGERPRINT_MARKERS):
        raise ValueError(f"labels must hold one label per result, and at most {len(_FINGERPRINT_MARKERS)} results")
    keys = list(FINGERPRINT)
    fig, ax = new_figure(1, 1, figsize=(FIGURE_WIDTH_IN, 6.2), fig=fig)
    rows = np.arange(len(keys))[::-1]
    paper = np.array([FINGERPRINT[k] for k in keys])
    ax.barh(rows, (MATCH_FACTOR - 1 / MATCH_FACTOR) * paper, left=paper / MATCH_FACTOR, height=0.8,
            color=COLORS["paper"], alpha=0.25, lw=0, label=f"paper, ×/÷ {MATCH_FACTOR:g}")
    ax.plot(paper, rows, ls="none", marker="|", ms=14, mew=2.2, color=COLORS["paper"], label="paper")
    offsets = np.linspace(-0.28, 0.28, len(results))
    for r, label, off, marker, color in zip(results, labels, offsets, _FINGERPRINT_MARKERS, _FINGERPRINT_COLORS):
        values = np.array([r.values[k] for k in keys])
        shown = np.where(values > 0, values, np.nan)  # a zero has no place on a log axis
        ax.plot(shown, rows + off, ls="none", marker=marker, ms=4.5, color=color, label=label)
    ax.set_yticks(rows, [("* " if k in HELD_OUT else "") + FINGERPRINT_SHORT[k] for k in keys])
    ax.set_ylim(-0.7, len(keys) - 0.3)
    log_axis(ax, "x")
    shown_all = np.array([r.values[k] for r in results for k in keys] + list(paper / MATCH_FACTOR)
                         + list(paper * MATCH_FACTOR))
    shown_all = shown_all[np.isfinite(shown_all) & (shown_all > 0)]
    # whole decades: the end labels sit on the panel's edges, where the layout makes room for them
    ax.set_xlim(10.0 ** math.floor(math.log10(shown_all.min())), 10.0 ** math.ceil(math.log10(shown_all.max())))
    ax.set_xlabel("fingerprint value (ratio)")
    figure_legend(fig, ax.get_legend_handles_labels()[0])
    return fig


def reconstruction_scorecard_table(ours: Sequence[ScoreRow], reconstruction: Sequence[ScoreRow], name: str) -> str:
    """The response rows of the scorecard, ours and the reconstruction ``name`` side by side, each with its
    own verdict (rows are matched by key; both lists come from :func:`gearlib.score_rows`)."""
    theirs = {r.key: r for r in reconstruction}
    if not ours or any(r.key not in theirs for r in ours):
        raise ValueError("ours and reconstruction must be score rows of the same quantities (gearlib.score_rows)")
    lines = [f"| quantity | paper | ours | verdict | {text_cell(name)} | verdict |",
             "| --- | ---: | ---: | --- | ---: | --- |"]
    for r in ours:
        t = theirs[r.key]
        lines.append(f"| {text_cell(r.quantity)} | {number_cell(r.paper)} | {number_cell(r.ours)} | **{r.verdict}** | "
                     f"{number_cell(t.ours)} | **{t.verdict}** |")
    return "\n".join(lines)

