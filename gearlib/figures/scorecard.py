"""Tables and figures of the chapters "Scorecard" and "What the paper leaves out".

The tables are Markdown strings (for ``IPython.display.Markdown``): :func:`scorecard_table` renders
the rows of :func:`gearlib.studies.scorecard.score_rows`, :func:`figure_table` the figure
verdicts of :func:`gearlib.studies.scorecard.figure_verdicts` and :func:`variant_table` the results of
:func:`gearlib.studies.variants.friction_variant_study`. The figures compare our numbers with the paper's
(:func:`paper_vs_ours_figure`), show what the paper's two frequencies say about the bearing stiffness
(:func:`identification_figure`), how two damping assumptions move the Y response
(:func:`damping_assumption_figure`), and one variant's steady state next to the paper's numbers
(:func:`variant_response_figure`, also the widget's figure).

The figures draw the results of studies (:func:`gearlib.studies.identification.identification_study`,
:func:`gearlib.studies.comparison.damping_study`); nothing of the model is computed in this module.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ..model.equations import DOF_NAMES
from ..studies.identification import IdentificationStudy
from ..solvers.periodic import SteadyState
from ..paper import PAPER
from ..studies.scorecard import BASES, ScoreRow
from ..studies.comparison import DampingStudy
from ._tables import number_cell, text_cell
from ._style import (
    CASE_STYLES,
    COLORS,
    FIGURE_WIDTH_IN,
    LABELS,
    OKABE_ITO,
    figure_legend,
    legend_off_data,
    log_axis,
    new_axes,
    new_figure,
    styled,
)

__all__ = [
    "scorecard_table",
    "figure_table",
    "variant_table",
    "amplitude_rows",
    "paper_vs_ours_figure",
    "identification_figure",
    "damping_assumption_figure",
    "variant_response_figure",
]

#: Marker colour of each verdict (Okabe-Ito; in greyscale the "not reproduced" markers are also hollow).
VERDICT_COLORS = {"reproduced": OKABE_ITO["bluish_green"], "qualitative": OKABE_ITO["orange"],
                  "not reproduced": OKABE_ITO["vermillion"]}
_CHAPTER_TITLES = {
    "mesh_stiffness": "Mesh stiffness",
    "friction": "Sliding friction",
    "linear_modes": "Linear modes",
    "time_response": "Time response",
    "spectra": "Spectra",
}


# --- tables --------------------------------------------------------------------------------------
def _check_rows(rows: Sequence[ScoreRow]) -> list[ScoreRow]:
    rows = list(rows)
    if not rows or not all(isinstance(r, ScoreRow) for r in rows):
        raise ValueError("rows must be a non-empty sequence of ScoreRow (from gearlib.studies.scorecard.score_rows)")
    return rows


def scorecard_table(rows: Sequence[ScoreRow], basis: str | None = None) -> str:
    """A Markdown table, one line per :class:`~gearlib.studies.scorecard.ScoreRow` (only those of ``basis``,
    one of :data:`gearlib.studies.scorecard.BASES`, when given).

    Columns: quantity, the paper's value, ours, ours / paper ("--" where the paper's value is 0),
    verdict, reason. Numbers are rounded to about four significant digits.
    """
    rows = _check_rows(rows)
    if basis is not None:
        if basis not in BASES:
            raise ValueError(f"basis={basis!r} is invalid: one of {', '.join(BASES)}")
        rows = [r for r in rows if r.basis == basis]
        if not rows:
            raise ValueError(f"no row has basis={basis!r}")
    lines = [
        "| quantity | paper | ours | ours / paper | verdict | reason |",
        "| --- | ---: | ---: | ---: | --- | --- |",
    ]
    for r in rows:
        ratio = "--" if r.ratio is None else f"{r.ratio:.3f}"
        lines.append(f"| {text_cell(r.quantity)} | {number_cell(r.paper)} | {number_cell(r.ours)} | {ratio} | "
                     f"**{r.verdict}** | {text_cell(r.reason)} |")
    return "\n".join(lines)


def figure_table(figures: Sequence[dict[str, Any]], *, links: bool = True) -> str:
    """A Markdown table of the paper's figures (:func:`gearlib.studies.scorecard.figure_verdicts`): what the paper
    says each shows, the chapter that redraws it, the computed verdict and what was found.

    With ``links=True`` the chapter is a MyST ``{doc}`` link (render the output with the cell
    metadata ``mystnb: {markdown_format: myst}``); otherwise its title as plain text.
    """
    figures = list(figures)
    keys = ("figure", "paper_says", "chapter", "shape", "reason")
    if not figures or not all(isinstance(f, dict) and all(k in f for k in keys) for f in figures):
        raise ValueError(f"figures must be a non-empty list of dicts with keys {', '.join(keys)} "
                         "(from gearlib.studies.scorecard.figure_verdicts)")
    lines = ["| paper figure | the paper says | chapter | verdict | found here |", "| --- | --- | --- | --- | --- |"]
    for f in figures:
        title = _CHAPTER_TITLES.get(f["chapter"], f["chapter"])
        chapter = f"{{doc}}`{title} <{f['chapter']}>`" if links else title
        lines.append(f"| Fig. {text_cell(f['figure'])} | {text_cell(f['paper_says'])} | {chapter} | **{text_cell(f['shape'])}** | "
                     f"{text_cell(f['reason'])} |")
    return "\n".join(lines)


def variant_table(results: Sequence[Any]) -> str:
    """A Markdown table of :func:`gearlib.studies.variants.friction_variant_study` results, paper first.

    Columns: variant, method, Y peak without -> with friction and their ratio, Y at 3 x GMF without ->
    with, X at GMF with friction, and whether the paper's pattern is reproduced.
    """
    results = list(results)
    if not results or not all(hasattr(r, "with_") and hasattr(r, "without") for r in results):
        raise ValueError("results must be a non-empty sequence of VariantResult (friction_variant_study)")
    y0, y1 = PAPER["without_friction"]["y_p"], PAPER["with_friction"]["y_p"]
    x1 = PAPER["with_friction"]["x_p"]
    lines = [
        "| variant | method | Y peak, without → with (m/s²) | ratio | Y 3×GMF, without → with | "
        "X 1×GMF, with | paper's pattern? |",
        "| --- | --- | ---: | ---: | ---: | ---: | --- |",
        f"| **paper** | MATLAB ode15s | {y0['peak']:.0f} → more than {y1['peak']:.0f} | > 2 | "
        f"{y0['harmonics'][2]:.0f} → {y1['harmonics'][2]:.0f} | {x1['harmonics'][0]:.0f} | -- |",
    ]
    for r in results:
        lines.append(
            f"| {text_cell(r.name)} | {text_cell(r.method)} | {r.without['y_peak']:.0f} → {r.with_['y_peak']:.0f} | "
            f"{r.y_peak_ratio:.3f} | {r.without['y'][2]:.0f} → {r.with_['y'][2]:.0f} | {r.with_['x'][0]:.1f} | "
            f"{'yes' if r.reproduces_pattern else 'no'} |"
        )
    return "\n".join(lines)


# --- paper versus ours ---------------------------------------------------------------------------
def amplitude_rows(rows: Sequence[ScoreRow]) -> list[ScoreRow]:
    """The acceleration-amplitude rows (peaks and harmonics) with a nonzero paper value and ours.

    Left out: geometry, frequencies, the with/without ratio and the rows where the paper reports
    zero (X without friction), which a logarithmic axis cannot show.
    """
    out = []
    for r in _check_rows(rows):
        amplitude = ("GMF" in r.quantity or "amplitude" in r.quantity) and "ratio" not in r.quantity
        if amplitude and r.paper > 0.0 and r.ours > 0.0:
            out.append(r)
    return out


def _short(q: str) -> str:
    """A point's name in the scatter, without the friction case (the marker shows it): "Y peak", or
    "Y2" for Y at 2 x GMF."""
    s = q.replace(" amplitude", " peak").replace(" without friction", "").replace(" with friction", "")
    return s.replace(" ", "").replace("xGMF", "") if "xGMF" in s else s


#: Candidate places of a point's name: offset (inches) from the point and the text's alignment.
_PLACES = [((0.07, 0.0), "left", "center"), ((-0.07, 0.0), "right", "center"), ((0.05, 0.05), "left", "bottom"),
           ((-0.05, 0.05), "right", "bottom"), ((0.05, -0.05), "left", "top"), ((-0.05, -0.05), "right", "top"),
           ((0.0, 0.08), "center", "bottom"), ((0.0, -0.08), "center", "top")]


def _place_names(points: list[tuple[float, float]], names: list[str], size_in: float) -> list[tuple]:
    """For each point (axes fractions) its name's place from :data:`_PLACES`, chosen greedily so that
    the names cover no point, no other name and stay inside the axes (``size_in`` inches square)."""
    char_w, height, dot = 0.092, 0.19, 0.07  # inches at 12 pt; half the marker size
    marks = [(x * size_in - dot, y * size_in - dot, x * size_in + dot, y * size_in + dot) for x, y in points]
    taken: list[tuple[float, float, float, float]] = []
    out = []
    for (x, y), name in zip(points, names):
        px, py, w = x * size_in, y * size_in, char_w * len(name)
        best, best_cost = _PLACES[0], np.inf
        for (dx, dy), ha, va in _PLACES:
            x0 = px + dx - (w if ha == "right" else w / 2 if ha == "center" else 0.0)
            y0 = py + dy - (height if va == "top" else height / 2 if va == "center" else 0.0)
            box = (x0, y0, x0 + w, y0 + height)
            cost = sum(_overlap(box, m) for m in marks) + sum(_overlap(box, t) for t in taken)
            cost += w * height - _overlap(box, (0.0, 0.0, size_in, size_in))  # outside the axes
            if cost < best_cost - 1e-9:
                best, best_cost, best_box = ((dx, dy), ha, va), cost, box
        taken.append(best_box)
        out.append(best)
    return out


def _overlap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> float:
    return max(0.0, min(a[2], b[2]) - max(a[0], b[0])) * max(0.0, min(a[3], b[3]) - max(a[1], b[1]))


@styled
def paper_vs_ours_figure(rows: Sequence[ScoreRow], *, ax: Axes | None = None) -> Figure:
    """Our acceleration amplitudes against the paper's, log-log, with the verdict bands.

    The diagonal is perfect agreement; the dark band is +/- 10 % ("reproduced"), the light band a
    factor of 3 ("qualitative", which for a with-friction number also needs the friction effect in
    the paper's direction). Circles: without friction; squares: with friction. Colour: the verdict
    (hollow: not reproduced). The legend is under the plot.
    """
    amp = amplitude_rows(rows)
    if not amp:
        raise ValueError("rows hold no amplitude row with nonzero paper and model values")
    fig, ax = new_axes(ax, figsize=(FIGURE_WIDTH_IN, 5.0))
    paper = np.array([r.paper for r in amp])
    ours = np.array([r.ours for r in amp])
    lo = 10 ** math.floor(math.log10(min(paper.min(), ours.min()) / 1.5))
    hi = 10 ** math.ceil(math.log10(max(paper.max(), ours.max()) * 1.5))
    line = np.array([lo, hi])
    ax.fill_between(line, line / 3.0, line * 3.0, color="0.93", lw=0, label="within a factor of 3")
    ax.fill_between(line, line / 1.1, line * 1.1, color="0.80", lw=0, label="within 10 %")
    ax.plot(line, line, color="k", lw=0.8, label="ours = paper")
    for verdict_name, color in VERDICT_COLORS.items():
        for with_friction, marker in ((False, "o"), (True, "s")):
            sel = [r for r in amp if r.verdict == verdict_name and ("with friction" in r.quantity) == with_friction]
            if sel:
                hollow = verdict_name == "not reproduced"
                ax.plot([r.paper for r in sel], [r.ours for r in sel], marker, color=color, ms=7,
                        mec=color if hollow else "k", mfc="white" if hollow else color, mew=1.6 if hollow else 0.6,
                        label=f"{verdict_name}, {'with' if with_friction else 'without'} friction")
    span = math.log10(hi / lo)
    fractions = [(math.log10(r.paper / lo) / span, math.log10(r.ours / lo) / span) for r in amp]
    names = [_short(r.quantity) for r in amp]
    for r, name, ((dx, dy), ha, va) in zip(amp, names, _place_names(fractions, names, size_in=2.45)):
        ax.annotate(name, (r.paper, r.ours), textcoords="offset points", xytext=(72 * dx, 72 * dy), ha=ha, va=va)
    log_axis(ax, "x")
    log_axis(ax, "y")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_aspect("equal")
    ax.xaxis.set_tick_params(pad=6)  # the two axes' first labels meet at the corner otherwise
    ax.set_xlabel("paper (m/s$^2$, unit assumed)")
    ax.set_ylabel("this model (m/s$^2$)")
    handles = [Line2D([], [], ls="none", marker="o", ms=7, color=c, mec="k" if v != "not reproduced" else c,
                      mfc="white" if v == "not reproduced" else c, mew=1.6 if v == "not reproduced" else 0.6, label=v)
               for v, c in VERDICT_COLORS.items()]
    handles += [Line2D([], [], color="k", lw=0.8, label="ours = paper"),
                Line2D([], [], ls="none", marker="o", ms=7, mfc="none", mec="k", label="no friction"),
                Line2D([], [], ls="none", marker="s", ms=7, mfc="none", mec="k", label="friction"),
                Patch(color="0.80", lw=0, label="within 10 %"),
                Patch(color="0.93", lw=0, label="within ×3")]
    figure_legend(fig, handles, ncols=2, title="Y2: Y at 2×GMF, ...")
    return fig


# --- identification of the bearing stiffness -----------------------------------------------------
#: Line styles of the five modes (with their colours: readable in greyscale).
_MODE_STYLES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1, 1, 1)))


@styled
def identification_figure(study: IdentificationStudy, *, fig: Figure | None = None) -> Figure:
    """What the paper's two reported frequencies say about the bearing stiffness it does not give.

    ``study`` is :func:`gearlib.studies.identification.identification_study`. Top: the five natural
    frequencies of the mean system against k_by at the fixed k_bx (log axes), with the paper's two
    frequencies, the interlacing bound on the highest mode and the book's k_by (legend above).
    Bottom: the highest natural frequency over the square (k_bx, k_by) grid, its smallest value
    marked: it never comes down to the paper's "fifth mode" (colour bar above it, legend under it).
    """
    p, bound = study.params, study.bound_hz
    k_by, freqs = study.line.k_by, study.line.frequencies_hz()
    grid, top = study.grid, study.grid_highest_hz
    fig, (ax1, ax2) = new_figure(2, 1, figsize=(FIGURE_WIDTH_IN, 9.4), fig=fig, height_ratios=(1.0, 1.15))
    mode_colors = [OKABE_ITO[k] for k in ("blue", "reddish_purple", "bluish_green", "orange", "black")]
    for j in range(freqs.shape[1]):
        ax1.plot(k_by, freqs[:, j], color=mode_colors[j % 5], ls=_MODE_STYLES[j % 5], lw=1.6, label=f"mode {j + 1}")
    ax1.axhline(PAPER["mode_1_hz"], color=COLORS["paper"], ls="--", lw=1.1,
                label=f"paper: {PAPER['mode_1_hz']:.1f} Hz")
    ax1.axhline(PAPER["mode_5_hz"], color=COLORS["paper"], ls="-.", lw=1.1,
                label=f"paper: {PAPER['mode_5_hz']:.0f} Hz")
    ax1.axhline(bound, color="k", ls=":", lw=1.2, label=f"bound: {bound:.0f} Hz")
    ax1.axvline(p.k_by, color=COLORS["with"], lw=1.2, ls="--", label="book's $k_{by}$")
    log_axis(ax1, "x")
    log_axis(ax1, "y", "1-2-5")
    ax1.set_xlabel("bearing stiffness $k_{by}$ (N/m)")
    ax1.set_ylabel("natural frequency (Hz)")
    ax1.set_title(f"$k_{{bx}}$ = {p.k_bx:.2g} N/m")
    legend_off_data(ax1, where="upper", ncols=2)

    mesh = ax2.pcolormesh(grid, grid, top, shading="nearest", cmap="viridis")
    cbar = fig.colorbar(mesh, ax=ax2, location="top", aspect=30)
    cbar.set_label("highest natural frequency (Hz)")
    cs = ax2.contour(grid, grid, top, levels=[1.5 * bound, 2 * bound, 3 * bound], colors="w", linewidths=0.8)
    ax2.clabel(cs, fmt="%.0f Hz", fontsize=12)
    i, j = np.unravel_index(np.argmin(top), top.shape)
    ax2.plot(grid[j], grid[i], "o", mfc="none", mec="w", ms=9, mew=1.5)
    ax2.annotate(f"min {top[i, j]:.0f} Hz\n(paper: {PAPER['mode_5_hz']:.0f} Hz)", (grid[j], grid[i]), textcoords="offset points",
                 xytext=(8, 8), color="w")
    ax2.plot(p.k_bx, p.k_by, "*", color=COLORS["with"], ms=12, mec="w", label="book's $k_{bx}$, $k_{by}$")
    log_axis(ax2, "x")
    log_axis(ax2, "y")
    ax2.set_xlabel("$k_{bx}$ (N/m)")
    ax2.set_ylabel("$k_{by}$ (N/m)")
    legend_off_data(ax2, where="lower")
    return fig


# --- damping assumptions -------------------------------------------------------------------------
@styled
def damping_assumption_figure(study: DampingStudy, *, fig: Figure | None = None) -> Figure:
    """The Y response against the assumed mesh damping ratio, for each damping form, with the paper's.

    ``study`` is :func:`gearlib.studies.comparison.damping_study`. Top: peak Y acceleration; bottom: Y amplitude
    at 3 x GMF; solid without friction (mu0 = 0), dashed with the study's mu0. Grey: the paper's
    values (dotted: its "more than twice" lower bound). Points without a stable steady state are left
    out (gaps in the lines). The legend is under the panels.
    """
    p, zetas = study.params, study.zetas
    fig, (ax1, ax2) = new_figure(2, 1, figsize=(FIGURE_WIDTH_IN, 7.0), fig=fig, sharex=True)
    form_colors = {"equivalent-mass": COLORS["pinion"], "as-printed": COLORS["gear"]}
    form_markers = {"equivalent-mass": "o", "as-printed": "s"}
    for form in study.forms:
        peaks, thirds = study.peaks(form), study.harmonic(form, 3)
        for k, (ls, case) in enumerate((("-", "without"), ("--", "with"))):
            label = f"{form}, {case} friction"
            style = {"color": form_colors[form], "marker": form_markers[form], "ms": 4.5, "label": label}
            ax1.plot(zetas, peaks[k], ls, **style)
            ax2.plot(zetas, thirds[k], ls, **style)
    w0, w1 = PAPER["without_friction"]["y_p"], PAPER["with_friction"]["y_p"]
    ax1.axhline(w0["peak"], color=COLORS["paper"], ls="-", lw=1.0, label=f"paper, without: {w0['peak']:.0f}")
    ax1.axhline(w1["peak"], color=COLORS["paper"], ls=":", lw=1.2, label=f"paper, with: more than {w1['peak']:.0f}")
    ax2.axhline(w0["harmonics"][2], color=COLORS["paper"], ls="-", lw=1.0,
                label=f"paper, without: {w0['harmonics'][2]:.0f}")
    ax2.axhline(w1["harmonics"][2], color=COLORS["paper"], ls="--", lw=1.0,
                label=f"paper, with: {w1['harmonics'][2]:.0f}")
    ax2.axvline(p.zeta_mesh, color="0.6", lw=0.8)
    ax1.axvline(p.zeta_mesh, color="0.6", lw=0.8)
    ax1.set_ylabel("peak of\n" + LABELS["a_y"])
    ax2.set_ylabel("$\\ddot y_p$ at 3×GMF\n(m/s$^2$)")
    ax2.set_xlabel(r"mesh damping ratio $\zeta$ (-)")
    for ax in (ax1, ax2):
        ax.set_ylim(bottom=0.0)
    ax1.set_title("peak")
    ax2.set_title("third mesh harmonic")
    handles = [Line2D([], [], color=form_colors[f], marker=form_markers[f], ms=4.5, label=f) for f in study.forms]
    handles += [Line2D([], [], color="k", ls="-", label="without friction"),
                Line2D([], [], color="k", ls="--", label=f"with friction, $\\mu_0$ = {p.mu0:g}"),
                Line2D([], [], color=COLORS["paper"], ls="-", label="paper")]
    figure_legend(fig, handles)
    return fig


# --- one variant's steady state ------------------------------------------------------------------
@styled
def variant_response_figure(
    without: SteadyState,
    with_: SteadyState,
    *,
    title: str | None = None,
    fig: Figure | None = None,
) -> Figure:
    """One variant without and with friction: Y and X over a mesh period, and 1-3 x GMF vs the paper.

    One column of panels: the steady-state pinion acceleration Y over one mesh period, its amplitudes
    at 1, 2, 3 x GMF, ours (filled) and the paper's (hatched), then the same for X. The two cases are
    told apart by colour and line style; each time panel notes both peaks; the legend is under the
    panels. A ``fig`` without axes may be passed (the widget passes one with fixed margins).
    """
    if not isinstance(without, SteadyState) or not isinstance(with_, SteadyState):
        raise ValueError("variant_response_figure needs two SteadyState results (without, with friction)")
    T = without.time_base.mesh_period
    fig, axes = new_figure(4, 1, figsize=(FIGURE_WIDTH_IN, 8.6), fig=fig)
    k = np.arange(1, 4)
    width = 0.22
    for row, dof in enumerate(("y_p", "x_p")):
        i = DOF_NAMES.index(dof)
        ax, bx = axes[2 * row], axes[2 * row + 1]
        notes, top = [], 0.0
        for res, case in ((without, "without"), (with_, "with")):
            t = np.append(res.t, T) / T
            a = np.append(res.acceleration[i], res.acceleration[i, 0])
            mu = res.params.mu0
            ax.plot(t, a, color=COLORS[case], ls=CASE_STYLES[case], lw=1.4, label=f"μ₀ = {mu:g}: peak {res.peak[i]:.0f}")
            notes.append(f"peak {res.peak[i]:.0f} (μ₀ = {mu:g})")
            top = max(top, float(np.max(np.abs(a), initial=0.0)))
        ax.axhline(0.0, color="0.8", lw=0.6, zorder=0)
        top = top if top > 0.0 else 1.0
        ax.set_ylim(-1.1 * top, 2.1 * top)  # the top band holds the notes, free of data
        ax.text(0.02, 0.96, "\n".join(notes), transform=ax.transAxes, ha="left", va="top")
        ax.set_ylabel(LABELS["a_y"] if dof == "y_p" else LABELS["a_x"])
        ax.set_xlim(0.0, 1.0)
        ax.set_xlabel(LABELS["t_T"])
        short = "Y" if dof == "y_p" else "X"
        bars = [
            (f"ours, μ₀ = {without.params.mu0:g}", without.harmonic_amplitudes(dof, 3), {"color": COLORS["without"]}),
            (f"ours, μ₀ = {with_.params.mu0:g}", with_.harmonic_amplitudes(dof, 3), {"color": COLORS["with"]}),
            ("paper, without", np.asarray(PAPER["without_friction"][dof]["harmonics"]),
             {"facecolor": "white", "edgecolor": COLORS["without"], "hatch": "///"}),
            ("paper, with", np.asarray(PAPER["with_friction"][dof]["harmonics"]),
             {"facecolor": "white", "edgecolor": COLORS["with"], "hatch": "///"}),
        ]
        for b, (label, vals, style) in enumerate(bars):
            bx.bar(k - 0.33 + width * b, vals, width, label=label, **style)
        bx.set_xticks(k, [f"{kk}×GMF" for kk in k])
        bx.set_ylabel(f"{short} amplitude\n(m/s$^2$)")
        bx.set_ylim(bottom=0.0)
    axes[0].set_title(title or "steady state, one mesh period")
    handles = [Line2D([], [], color=COLORS["without"], ls=CASE_STYLES["without"], lw=1.4,
                      label=f"ours, μ₀ = {without.params.mu0:g}"),
               Line2D([], [], color=COLORS["with"], ls=CASE_STYLES["with"], lw=1.4, label=f"ours, μ₀ = {with_.params.mu0:g}"),
               Patch(facecolor="white", edgecolor=COLORS["without"], hatch="///", label="paper, without"),
               Patch(facecolor="white", edgecolor=COLORS["with"], hatch="///", label="paper, with")]
    legend_off_data(axes[-1], handles, where="lower", ncols=2)
    return fig
