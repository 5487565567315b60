"""Tables and figures of the chapters "Scorecard" and "What the paper leaves out".

The tables are Markdown strings (for ``IPython.display.Markdown``): :func:`scorecard_table` renders
the rows of :func:`gearlib.scorecard.score_rows`, :func:`figure_table` the list
:data:`gearlib.scorecard.FIGURES` and :func:`variant_table` the results of
:func:`gearlib.variants.friction_variant_study`. The figures compare our numbers with the paper's
(:func:`paper_vs_ours_figure`), show what the paper's two frequencies say about the bearing stiffness
(:func:`identification_figure`), how two damping assumptions move the Y response
(:func:`damping_assumption_figure`), and one variant's steady state next to the paper's numbers
(:func:`variant_response_figure`, also the widget's figure).

The figures draw the results of studies (:func:`gearlib.identification.identification_study`,
:func:`gearlib.studies.damping_study`); nothing of the model is computed in this module.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ..equations import DOF_NAMES
from ..geometry import gear_geometry
from ..identification import IdentificationStudy
from ..periodic import SteadyState
from ..paper import PAPER
from ..scorecard import FIGURES, ScoreRow
from ..studies import DampingStudy
from ._style import COLORS, LABELS, new_axes, new_figure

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

#: Marker colour of each verdict.
VERDICT_COLORS = {"reproduced": "#2ca02c", "qualitative": "#ff7f0e", "not reproduced": "#d62728"}
_CHAPTER_TITLES = {
    "mesh_stiffness": "Mesh stiffness",
    "friction": "Sliding friction",
    "linear_modes": "Linear modes",
    "time_response": "Time response",
    "spectra": "Spectra",
}


# --- tables --------------------------------------------------------------------------------------
def _number(x: float | None) -> str:
    """A compact, rounded number for a table cell (4 significant digits, no exponent below 1e6)."""
    if x is None:
        return "--"
    if x == 0.0:
        return "0"
    if abs(x) >= 1e6 or abs(x) < 1e-3:
        return f"{x:.3g}"
    digits = max(0, 3 - int(math.floor(math.log10(abs(x)))))
    return f"{x:.{min(digits, 4)}f}"


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _check_rows(rows: Sequence[ScoreRow]) -> list[ScoreRow]:
    rows = list(rows)
    if not rows or not all(isinstance(r, ScoreRow) for r in rows):
        raise ValueError("rows must be a non-empty sequence of ScoreRow (from gearlib.scorecard.score_rows)")
    return rows


def scorecard_table(rows: Sequence[ScoreRow]) -> str:
    """A Markdown table, one line per :class:`~gearlib.scorecard.ScoreRow`.

    Columns: quantity, the paper's value, ours, ours / paper ("--" where the paper's value is 0),
    verdict, reason. Numbers are rounded to about four significant digits.
    """
    rows = _check_rows(rows)
    lines = [
        "| quantity | paper | ours | ours / paper | verdict | reason |",
        "| --- | ---: | ---: | ---: | --- | --- |",
    ]
    for r in rows:
        ratio = "--" if r.ratio is None else f"{r.ratio:.3f}"
        lines.append(f"| {_cell(r.quantity)} | {_number(r.paper)} | {_number(r.ours)} | {ratio} | "
                     f"**{r.verdict}** | {_cell(r.reason)} |")
    return "\n".join(lines)


def figure_table(figures: Sequence[dict[str, str]] | None = None, *, links: bool = True) -> str:
    """A Markdown table of the paper's figures: what each shows, the chapter that redraws it, shape.

    With ``links=True`` the chapter is a MyST ``{doc}`` link (render the output with the cell
    metadata ``mystnb: {markdown_format: myst}``); otherwise its title as plain text.
    """
    figures = FIGURES if figures is None else list(figures)
    keys = ("figure", "shows", "chapter", "shape", "reason")
    if not figures or not all(isinstance(f, dict) and all(k in f for k in keys) for f in figures):
        raise ValueError(f"figures must be a non-empty list of dicts with keys {', '.join(keys)}")
    lines = ["| paper figure | shows | chapter | shape | reason |", "| --- | --- | --- | --- | --- |"]
    for f in figures:
        title = _CHAPTER_TITLES.get(f["chapter"], f["chapter"])
        chapter = f"{{doc}}`{title} <{f['chapter']}>`" if links else title
        lines.append(f"| Fig. {_cell(f['figure'])} | {_cell(f['shows'])} | {chapter} | **{_cell(f['shape'])}** | "
                     f"{_cell(f['reason'])} |")
    return "\n".join(lines)


def variant_table(results: Sequence[Any]) -> str:
    """A Markdown table of :func:`gearlib.variants.friction_variant_study` results, paper first.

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
            f"| {_cell(r.name)} | {_cell(r.method)} | {r.without['y_peak']:.0f} → {r.with_['y_peak']:.0f} | "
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
    s = q.replace(" amplitude", " peak").replace(" without friction", ", w/o").replace(" with friction", ", with")
    return s.replace("xGMF", "×")


def paper_vs_ours_figure(rows: Sequence[ScoreRow], *, ax: Axes | None = None) -> Figure:
    """Our acceleration amplitudes against the paper's, log-log, with the verdict bands.

    The diagonal is perfect agreement; the dark band is +/- 10 % ("reproduced"), the light band a
    factor of 3 ("qualitative", which for a with-friction number also needs the friction effect in
    the paper's direction). Circles: without friction; squares: with friction. Colour: the verdict.
    """
    amp = amplitude_rows(rows)
    if not amp:
        raise ValueError("rows hold no amplitude row with nonzero paper and model values")
    fig, ax = new_axes(ax, figsize=(6.4, 5.4))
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
                ax.plot([r.paper for r in sel], [r.ours for r in sel], marker, color=color, ms=7, mec="k", mew=0.6,
                        label=f"{verdict_name}, {'with' if with_friction else 'without'} friction")
    for n, r in enumerate(amp):
        # Without-friction labels to the left (unless at the left edge), the others to the right; labels of
        # neighbouring points alternate above and below.
        left = "with friction" not in r.quantity and math.log10(r.paper / lo) > 0.8
        dy = 3 if n % 2 == 0 else -9
        ax.annotate(_short(r.quantity), (r.paper, r.ours), textcoords="offset points", xytext=(-6 if left else 6, dy),
                    ha="right" if left else "left", fontsize=7)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_aspect("equal")
    ax.set_xlabel("paper's value (m/s$^2$, unit assumed)")
    ax.set_ylabel("this model (m/s$^2$)")
    ax.set_title("Pinion acceleration amplitudes: ours against the paper's")
    ax.legend(loc="upper left", fontsize="x-small", framealpha=0.9)
    return fig


# --- identification of the bearing stiffness -----------------------------------------------------
def identification_figure(study: IdentificationStudy, *, fig: Figure | None = None) -> Figure:
    """What the paper's two reported frequencies say about the bearing stiffness it does not give.

    ``study`` is :func:`gearlib.identification.identification_study`. Left: the five natural
    frequencies of the mean system against k_by at the fixed k_bx (log axes), with the paper's two
    frequencies, the interlacing bound on the highest mode and the book's k_by. Right: the highest
    natural frequency over the square (k_bx, k_by) grid, its smallest value marked: it never comes
    down to the paper's "fifth mode".
    """
    p, bound = study.params, study.bound_hz
    k_by, freqs = study.line.k_by, study.line.frequencies_hz()
    grid, top = study.grid, study.grid_highest_hz
    fig, (ax1, ax2) = new_figure(1, 2, figsize=(11.0, 4.4), fig=fig, width_ratios=(1.25, 1.0))
    mode_colors = ["#1f77b4", "#9467bd", "#2ca02c", "#8c564b", "#e377c2"]
    for j in range(freqs.shape[1]):
        ax1.plot(k_by, freqs[:, j], color=mode_colors[j % 5], lw=1.6, label=f"mode {j + 1}")
    ax1.axhline(PAPER["mode_1_hz"], color=COLORS["paper"], ls="--", lw=1.1,
                label=f"paper: 1st mode {PAPER['mode_1_hz']:.1f} Hz")
    ax1.axhline(PAPER["mode_5_hz"], color=COLORS["paper"], ls="-.", lw=1.1,
                label=f"paper: 'fifth mode' {PAPER['mode_5_hz']:.0f} Hz")
    ax1.axhline(bound, color="k", ls=":", lw=1.2, label=f"bound on mode 5: {bound:.0f} Hz")
    ax1.axvline(p.k_by, color=COLORS["with"], lw=0.9, ls="--", label=f"book's $k_{{by}}$ = {p.k_by:.2g} N/m")
    ax1.set_xscale("log")
    ax1.set_yscale("log")
    ax1.set_xlabel("bearing stiffness along the line of action $k_{by}$ (N/m)")
    ax1.set_ylabel("natural frequency (Hz)")
    ax1.set_title(f"Modes of the mean system, $k_{{bx}}$ = {p.k_bx:.2g} N/m")
    ax1.legend(loc="upper left", fontsize="x-small", framealpha=0.9)

    mesh = ax2.pcolormesh(grid, grid, top, shading="nearest", cmap="viridis")
    cbar = fig.colorbar(mesh, ax=ax2)
    cbar.set_label("highest natural frequency (Hz)")
    cs = ax2.contour(grid, grid, top, levels=[1.5 * bound, 2 * bound, 3 * bound], colors="w", linewidths=0.8)
    ax2.clabel(cs, fmt="%.0f Hz", fontsize=7)
    i, j = np.unravel_index(np.argmin(top), top.shape)
    ax2.plot(grid[j], grid[i], "o", mfc="none", mec="w", ms=9, mew=1.5)
    ax2.annotate(f"min {top[i, j]:.0f} Hz\n(paper: {PAPER['mode_5_hz']:.0f} Hz)", (grid[j], grid[i]), textcoords="offset points",
                 xytext=(8, 8), color="w", fontsize=8)
    ax2.plot(p.k_bx, p.k_by, "*", color=COLORS["with"], ms=11, mec="w", label="book's defaults")
    ax2.set_xscale("log")
    ax2.set_yscale("log")
    ax2.set_xlabel("$k_{bx}$ (N/m)")
    ax2.set_ylabel("$k_{by}$ (N/m)")
    ax2.set_title("Highest mode over bearing stiffness")
    ax2.legend(loc="lower right", fontsize="x-small")
    return fig


# --- damping assumptions -------------------------------------------------------------------------
def damping_assumption_figure(study: DampingStudy, *, fig: Figure | None = None) -> Figure:
    """The Y response against the assumed mesh damping ratio, for each damping form, with the paper's.

    ``study`` is :func:`gearlib.studies.damping_study`. Left: peak Y acceleration; right: Y amplitude
    at 3 x GMF; solid without friction (mu0 = 0), dashed with the study's mu0. Grey: the paper's
    values (dotted: its "more than twice" lower bound). Points without a stable steady state are left
    out (gaps in the lines).
    """
    p, zetas = study.params, study.zetas
    fig, (ax1, ax2) = new_figure(1, 2, figsize=(10.0, 3.8), fig=fig)
    form_colors = {"equivalent-mass": COLORS["pinion"], "as-printed": COLORS["gear"]}
    for form in study.forms:
        peaks, thirds = study.peaks(form), study.harmonic(form, 3)
        for k, (ls, case) in enumerate((("-", "without"), ("--", "with"))):
            label = f"{form}, {case} friction"
            ax1.plot(zetas, peaks[k], ls, color=form_colors[form], marker="o", ms=3.5, label=label)
            ax2.plot(zetas, thirds[k], ls, color=form_colors[form], marker="o", ms=3.5, label=label)
    w0, w1 = PAPER["without_friction"]["y_p"], PAPER["with_friction"]["y_p"]
    ax1.axhline(w0["peak"], color=COLORS["paper"], ls="-", lw=1.0, label=f"paper, without: {w0['peak']:.0f}")
    ax1.axhline(w1["peak"], color=COLORS["paper"], ls=":", lw=1.2, label=f"paper, with: more than {w1['peak']:.0f}")
    ax2.axhline(w0["harmonics"][2], color=COLORS["paper"], ls="-", lw=1.0,
                label=f"paper, without: {w0['harmonics'][2]:.0f}")
    ax2.axhline(w1["harmonics"][2], color=COLORS["paper"], ls="--", lw=1.0,
                label=f"paper, with: {w1['harmonics'][2]:.0f}")
    ax2.axvline(p.zeta_mesh, color="0.6", lw=0.8)
    ax1.axvline(p.zeta_mesh, color="0.6", lw=0.8)
    ax1.set_ylabel("peak of " + LABELS["a_y"])
    ax2.set_ylabel("Y acceleration at 3×GMF (m/s$^2$)")
    for ax in (ax1, ax2):
        ax.set_xlabel(r"mesh damping ratio $\zeta$ (-)")
        ax.set_ylim(bottom=0.0)
    ax1.set_title("Peak Y acceleration")
    ax2.set_title("Third mesh harmonic of Y")
    ax1.legend(loc="lower right", fontsize="x-small", framealpha=0.9)
    return fig


# --- one variant's steady state ------------------------------------------------------------------
def variant_response_figure(
    without: SteadyState,
    with_: SteadyState,
    *,
    title: str | None = None,
    fig: Figure | None = None,
) -> Figure:
    """One variant without and with friction: Y and X over a mesh period, and 1-3 x GMF vs the paper.

    Left column: the steady-state pinion acceleration over one mesh period (Y top, X bottom).
    Right column: amplitudes at 1, 2, 3 x GMF, ours (filled) and the paper's (hatched).
    A ``fig`` without axes may be passed (the widget passes one with fixed margins).
    """
    if not isinstance(without, SteadyState) or not isinstance(with_, SteadyState):
        raise ValueError("variant_response_figure needs two SteadyState results (without, with friction)")
    g = gear_geometry(without.params)
    fig, axes = new_figure(2, 2, figsize=(10.0, 5.4), fig=fig, width_ratios=(1.4, 1.0))
    k = np.arange(1, 4)
    width = 0.2
    for row, dof in enumerate(("y_p", "x_p")):
        i = DOF_NAMES.index(dof)
        ax = axes[row, 0]
        for res, case in ((without, "without"), (with_, "with")):
            t = np.append(res.t, g.mesh_period) / g.mesh_period
            a = np.append(res.acceleration[i], res.acceleration[i, 0])
            mu = res.params.mu0
            ax.plot(t, a, color=COLORS[case], lw=1.3, label=f"μ₀ = {mu:g}: peak {res.peak[i]:.0f}")
        ax.axhline(0.0, color="0.8", lw=0.6, zorder=0)
        ax.set_ylabel(LABELS["a_y"] if dof == "y_p" else LABELS["a_x"])
        ax.set_xlim(0.0, 1.0)
        ax.legend(loc="upper right", fontsize="x-small", framealpha=0.85)
        bx = axes[row, 1]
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
            bx.bar(k - 0.3 + width * b, vals, width, label=label, **style)
        bx.set_xticks(k, [f"{kk}×GMF" for kk in k])
        bx.set_ylabel(f"{short} amplitude (m/s$^2$)")
        bx.set_ylim(bottom=0.0)
    axes[1, 0].set_xlabel(LABELS["t_T"])
    axes[1, 1].legend(loc="upper right", fontsize="x-small", framealpha=0.85)
    axes[0, 0].set_title(title or "Steady state over one mesh period")
    axes[0, 1].set_title("Mesh harmonics, ours and the paper's")
    return fig
