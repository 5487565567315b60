"""Figures of the chapter on the linear modes: modal table, frequency responses (the paper's Figs. 5
and 6) and the natural frequencies against the bearing stiffness.

Everything is computed by the studies :func:`gearlib.studies.modal_studies.mean_system_response` and
:func:`gearlib.studies.modal_studies.bearing_stiffness_scan` on the mean system (K_m = eps k_pair, no friction);
these functions only arrange and draw their results.
"""

from __future__ import annotations

from typing import Literal

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import AutoMinorLocator, MaxNLocator
from matplotlib.transforms import blended_transform_factory
from numpy.typing import NDArray

from ..model.equations import DOF_NAMES
from ..solvers.modal import ModalAnalysis
from ..paper import PAPER
from ..studies.modal_studies import MeanSystemResponse, StiffnessScan
from ._style import COLORS, FIGURE_DPI, FIGURE_WIDTH_IN, LABELS, figure_legend, log_axis, new_axes, styled

__all__ = ["modal_table", "frequency_response_figure", "modes_vs_bearing_stiffness_figure"]

Quantity = Literal["displacement", "velocity", "acceleration"]

_DOF_TEX = {
    "theta_p": r"$\theta_p$", "theta_g": r"$\theta_g$", "y_p": "$y_p$", "y_g": "$y_g$", "x_p": "$x_p$", "x_g": "$x_g$",
}
_DOF_COLORS = {
    "theta_p": COLORS["pinion"], "theta_g": COLORS["gear"], "y_p": COLORS["pinion"], "y_g": COLORS["gear"],
    "x_p": COLORS["without"], "x_g": COLORS["with"],
}
#: Point markers of the dominant DOFs (with the colours: two cues, readable in greyscale).
_DOF_MARKERS = {"theta_p": "o", "theta_g": "o", "y_p": "s", "y_g": "s", "x_p": "^", "x_g": "^"}
_UNITS = {  # (translation unit, rotation unit) per N of mesh force
    "displacement": ("m/N", "rad/N"),
    "velocity": ("m/(s N)", "rad/(s N)"),
    "acceleration": ("m/(s² N)", "rad/(s² N)"),
}


def _clean(x: float, digits: int) -> float:
    """Round and drop the sign of a negative zero (for printing)."""
    return round(x, digits) + 0.0


def modal_table(ma: ModalAnalysis) -> str:
    """The modes of a :class:`~gearlib.solvers.modal.ModalAnalysis` as a fixed-width text table.

    Columns: mode number, undamped natural frequency (Hz, 0.1 Hz), damping ratio (3 decimals),
    dominant DOF and its share of the mode's kinetic energy (%). A last line gives the real roots
    (1/s) and, for a negative root, its time constant; a root that is zero to rounding (no speed
    feedback, k_fb = 0) is reported as the free rigid rotation.
    """
    lines = [f"{'mode':>4}  {'f (Hz)':>9}  {'zeta':>6}  {'dominant':<8}  {'share':>6}"]
    for i, m in enumerate(ma.modes, start=1):
        share = 100.0 * max(m.energy_share)
        lines.append(
            f"{i:>4}  {_clean(m.frequency_hz, 1):>9.1f}  {_clean(m.damping_ratio, 3):>6.3f}  "
            f"{m.dominant_dof:<8}  {share:>5.0f}%"
        )
    scale = max([abs(m.eigenvalue) for m in ma.modes] + [abs(r) for r in ma.real_roots] + [1.0])
    for lam in ma.real_roots:
        if abs(lam) <= 1e-9 * scale:
            lines.append("real root 0 1/s (free rigid rotation)")
        elif lam < 0:
            lines.append(f"real root {lam:.0f} 1/s (time constant {1e3 / -lam:.4f} ms)")
        else:
            lines.append(f"real root {lam:.3g} 1/s (growing)")
    return "\n".join(lines)


#: Height of one row of mode numbers above the plot, points.
_ROW_PT = 14.0


def _mark_frequencies(ax: Axes, ma: ModalAnalysis, gmf_hz: float, f_max: float, labels: bool,
                      width_in: float) -> int:
    """Mark our modes, the paper's two frequencies and GMF, 2 GMF; returns the rows of mode numbers.

    The numbers sit above the plot; a number that would touch its left neighbour (``width_in``: the
    plot's width, inches) goes one row up.
    """
    tr = blended_transform_factory(ax.transData, ax.transAxes)
    f_min = float(ax.get_xlim()[0])
    per_hz = width_in / max(f_max - f_min, 1e-12)  # inches per Hz
    ends: list[float] = []  # right edge (inches) of the last number in each row
    for i, m in enumerate(ma.modes, start=1):
        if m.frequency_hz <= f_max:
            x_mode = m.dominant_dof.startswith("x")  # not excited by the mesh force without friction
            ax.axvline(m.frequency_hz, color=COLORS["mode"], lw=1.0 if x_mode else 1.5,
                       ls=(0, (1, 4)) if x_mode else ":", zorder=3)
            if labels:
                half = 0.5 * len(str(i)) * 0.62 * 12.0 / 72.0 + 0.03  # half a number's width, inches
                x = (m.frequency_hz - f_min) * per_hz
                row = next((r for r, end in enumerate(ends) if x - half >= end), len(ends))
                if row == len(ends):
                    ends.append(-np.inf)
                ends[row] = x + half
                ax.annotate(str(i), (m.frequency_hz, 1.0), xycoords=tr, xytext=(0.0, 2.0 + _ROW_PT * row),
                            textcoords="offset points", ha="center", va="bottom", color="0.15")
    for f in (PAPER["mode_1_hz"], PAPER["mode_5_hz"]):
        ax.axvline(f, color=COLORS["paper"], lw=1.2, ls="--", zorder=1)
    for k in (1, 2):
        if k * gmf_hz <= f_max:
            ax.axvline(k * gmf_hz, color="black", lw=1.0, ls="-.")
            if labels:
                ax.text(k * gmf_hz, 0.02, " GMF" if k == 1 else " 2×GMF", transform=tr, ha="left", va="bottom")
    return len(ends)


@styled
def frequency_response_figure(
    study: MeanSystemResponse,
    quantity: Quantity = "velocity",
    *,
    fig: Figure | None = None,
    rotations: bool = True,
    legend: bool = True,
    show_table: bool = False,
    figsize: tuple[float, float] | None = None,
) -> Figure:
    """Response of the mean system to a harmonic unit mesh force (the paper's Fig. 5 or Fig. 6).

    ``study`` is :func:`gearlib.studies.modal_studies.mean_system_response`. Top: |y_p|, |y_g| per N; below it (if
    ``rotations``): |theta_p|, |theta_g| per N, both on a log scale against the frequency (Hz).
    Marked: our natural frequencies (numbered above the plot; x modes sparsely dotted), the paper's
    two reported frequencies, GMF and 2xGMF. The x responses are zero in the mean system (no friction
    couples x to the mesh) and are not drawn. With ``show_table`` the modal table is drawn under the
    plots; the legend (``legend=False`` leaves it out: the modes widget does, to redraw faster) is
    under everything. ``fig``: an empty figure to draw into (a new one of ``figsize`` inches if None:
    with constrained layout when there is a legend or a table, else with fixed margins, fast to
    redraw).
    """
    if quantity not in _UNITS:
        raise ValueError(f"quantity={quantity!r} is invalid: valid values are 'displacement', 'velocity', "
                         "'acceleration'")
    ma, fr = study.modal, study.response
    data = getattr(fr, quantity)
    fig, axes, tab = _frf_layout(fig, 2 if rotations else 1, show_table, legend, figsize)
    unit_t, unit_r = _UNITS[quantity]
    panels = [(axes[0], ("y_p", "y_g"), unit_t)] + ([(axes[1], ("theta_p", "theta_g"), unit_r)] if rotations else [])
    gmf = study.time_base.gmf_hz
    width_in = _plot_width_in(fig, axes[0])
    rows = 1
    for ax, dofs, unit in panels:
        _frf_panel(ax, fr.frequency_hz, {d: data[DOF_NAMES.index(d)] for d in dofs}, f"|{quantity}|\n({unit})")
        n = _mark_frequencies(ax, ma, gmf, float(fr.frequency_hz.max()), labels=ax is axes[0], width_in=width_in)
        rows = max(rows, n) if ax is axes[0] else rows
    if rotations:
        axes[0].tick_params(labelbottom=False)
    if legend:
        handles = [Line2D([], [], color=_DOF_COLORS["y_p"], lw=1.5, ls="-", label=r"pinion ($y_p$, $\theta_p$)"),
                   Line2D([], [], color=_DOF_COLORS["y_g"], lw=1.5, ls="--", label=r"gear ($y_g$, $\theta_g$)")]
        figure_legend(fig, handles + _marker_proxies())
    axes[-1].set_xlabel(LABELS["f_hz"])
    p = study.params
    # Two lines: one would be wider than the column at 12 pt.
    axes[0].set_title(f"$k_{{bx}}$ = {p.k_bx:.3g} N/m\n$k_{{by}}$ = {p.k_by:.3g} N/m", pad=4.0 + _ROW_PT * rows)
    if tab is not None:
        _modal_table_axes(tab, ma)
    return fig


def _plot_width_in(fig: Figure, ax: Axes) -> float:
    """The plot's width, inches: from its position, or (constrained layout, not laid out yet) an estimate."""
    if fig.get_layout_engine() is not None:
        return float(fig.get_size_inches()[0]) - 1.35
    return float(ax.get_position().width * fig.get_size_inches()[0])


#: Fixed margins of a fresh figure without legend or table (the modes widget's), inches.
_FRF_MARGINS = {"left": 1.2, "right": 0.3, "bottom": 0.58, "top": 1.0}


def _frf_layout(fig: Figure | None, n_rows: int, show_table: bool, legend: bool,
                figsize: tuple[float, float] | None) -> tuple[Figure, list[Axes], Axes | None]:
    """Rows of plots sharing x and, with ``show_table``, the table's axes under them.

    A fresh figure without legend or table has fixed margins: the modes widget redraws it and a layout
    engine would cost a good part of each redraw. Otherwise constrained layout.
    """
    rows = n_rows + (1 if show_table else 0)
    ratios = [1.0] * n_rows + ([1.15] if show_table else [])
    # With the table: a spacer column of no width on the left, so that the table (both columns) spans the
    # figure while the plots (second column) keep their margin for the y labels.
    cols = {"ncols": 2, "width_ratios": [1e-3, 1.0]} if show_table else {"ncols": 1}
    if fig is None:
        if figsize is None:
            figsize = (FIGURE_WIDTH_IN, 2.4 * n_rows + (2.4 if show_table else 0.0) + (1.9 if legend else 0.9))
        if legend or show_table:
            fig = plt.figure(figsize=figsize, layout="constrained", dpi=FIGURE_DPI)
            gs = fig.add_gridspec(rows, height_ratios=ratios, **cols)
        else:
            fig = plt.figure(figsize=figsize, dpi=FIGURE_DPI)
            w, h = figsize
            m = _FRF_MARGINS
            gs = fig.add_gridspec(rows, height_ratios=ratios, left=m["left"] / w, right=1.0 - m["right"] / w,
                                  bottom=m["bottom"] / h, top=1.0 - m["top"] / h, hspace=0.08, **cols)
    else:
        gs = fig.add_gridspec(rows, height_ratios=ratios, **cols)
    col = 1 if show_table else 0
    axes = [fig.add_subplot(gs[i, col]) for i in range(n_rows)]
    for ax in axes[1:]:
        ax.sharex(axes[0])
    return fig, axes, (fig.add_subplot(gs[n_rows, :]) if show_table else None)


def _modal_table_axes(tab: Axes, ma: ModalAnalysis) -> None:
    """The modes of :func:`modal_table` as a table (the text is too wide for the figure at 12 pt)."""
    tab.set_axis_off()
    tab.text(0.0, 1.0, "modes of the mean system", ha="left", va="top", transform=tab.transAxes)
    header = ["mode", "f (Hz)", r"$\zeta$", "dominant", "share"]
    cells = [[f"{i}", f"{_clean(m.frequency_hz, 1):.1f}", f"{_clean(m.damping_ratio, 3):.3f}",
              _DOF_TEX[m.dominant_dof], f"{100.0 * max(m.energy_share):.0f}%"] for i, m in enumerate(ma.modes, start=1)]
    table = tab.table(cellText=cells, colLabels=header, cellLoc="center", colLoc="center", edges="horizontal",
                      loc="upper left", bbox=(0.0, 0.22, 1.0, 0.68))
    table.auto_set_font_size(False)
    table.set_fontsize(12)
    table.auto_set_column_width(list(range(len(header))))  # columns as wide as their texts, not equal
    roots = [line.replace(" (time constant", ",\n  time constant").rstrip(")")
             for line in modal_table(ma).splitlines()[1 + len(ma.modes):]]
    tab.text(0.0, 0.18, "\n".join(roots), ha="left", va="top", transform=tab.transAxes)


def _frf_panel(ax: Axes, f: NDArray[np.float64], curves: dict[str, NDArray[np.complex128]], ylabel: str) -> None:
    """|response| of each DOF on a log scale, four decades below the largest value."""
    for dof, values in curves.items():
        ax.semilogy(f, np.abs(values), color=_DOF_COLORS[dof], lw=1.5, ls="-" if dof.endswith("_p") else "--",
                    label=_DOF_TEX[dof])
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    log_axis(ax, "y")
    ax.xaxis.set_major_locator(MaxNLocator(3, steps=[1, 2, 5, 10]))  # at 12 pt, four labels would touch
    ax.xaxis.set_minor_locator(AutoMinorLocator(2))
    ax.set_xlim(float(f.min()), float(f.max()))
    top = max(float(np.abs(v).max()) for v in curves.values())
    if top > 0:  # the low-frequency tail is not of interest
        ax.set_ylim(top * 1e-4, top * 3.0)


def _marker_proxies() -> list[Line2D]:
    return [
        Line2D([], [], color=COLORS["mode"], ls=":", lw=1.5, label="our modes"),
        Line2D([], [], color=COLORS["mode"], ls=(0, (1, 4)), lw=1.0, label="our $x$ modes (not excited)"),
        Line2D([], [], color=COLORS["paper"], ls="--",
               label=f"paper: {PAPER['mode_1_hz']:g}, {PAPER['mode_5_hz']:g} Hz"),
        Line2D([], [], color="black", ls="-.", lw=1.0, label="GMF, 2×GMF"),
    ]


@styled
def modes_vs_bearing_stiffness_figure(scan: StiffnessScan, *, ax: Axes | None = None) -> Figure:
    """Natural frequencies of the mean system against the bearing stiffness k_b = k_bx = k_by.

    ``scan`` is :func:`gearlib.studies.modal_studies.bearing_stiffness_scan` along k_bx = k_by. Each mode is drawn
    as a point coloured by its dominant DOF (open: a rotation), the modes of the same rank joined by a
    thin line. The paper's two reported frequencies are horizontal grey lines; the base parameters' own
    k_bx and k_by are dotted vertical lines. The legend (dominant DOF) is under the axes.
    """
    if not np.array_equal(scan.k_bx, scan.k_by):
        raise ValueError("scan must run along k_bx = k_by (bearing_stiffness_scan(p, k_values))")
    order = np.argsort(scan.k_bx)
    k = scan.k_bx[order]
    analyses = [scan.analyses[j] for j in order]
    freq = scan.frequencies_hz()[order].T
    n_modes = freq.shape[0]
    p = scan.params
    fig, ax = new_axes(ax, figsize=(FIGURE_WIDTH_IN, 4.6))
    for i in range(n_modes):
        ax.plot(k, freq[i], color="0.75", lw=0.8, zorder=1)
    seen: dict[str, Line2D] = {}
    for j, a in enumerate(analyses):
        for m in a.modes:
            label = None if m.dominant_dof in seen else _DOF_TEX[m.dominant_dof]
            colour = _DOF_COLORS[m.dominant_dof]
            (pt,) = ax.plot(k[j], m.frequency_hz, _DOF_MARKERS[m.dominant_dof], ms=4.5, color=colour,
                            mfc="none" if m.dominant_dof.startswith("theta") else colour, label=label, zorder=3)
            seen.setdefault(m.dominant_dof, pt)
    for f in (PAPER["mode_1_hz"], PAPER["mode_5_hz"]):
        ax.axhline(f, color=COLORS["paper"], ls="--", lw=1.2, label=None if f != PAPER["mode_1_hz"] else "paper")
    tr = blended_transform_factory(ax.transData, ax.transAxes)
    for value, name, ha in ((p.k_bx, "$k_{bx}$", "right"), (p.k_by, "$k_{by}$", "left")):
        ax.axvline(value, color="black", lw=0.8, ls=":")
        ax.text(value, 0.01, f" {name} " if ha == "left" else f"{name} ", transform=tr, ha=ha, va="bottom")
    log_axis(ax, "x")
    log_axis(ax, "y", "1-2-5")  # frequencies span about a decade: plain numbers at 1, 2, 5 x 10^n
    ax.set_xlabel("bearing stiffness\n$k_{bx} = k_{by}$ (N/m)")
    ax.set_ylabel("natural frequency (Hz)")
    ax.grid(alpha=0.3, which="both")
    order_dofs = [d for d in ("theta_p", "theta_g", "y_p", "y_g", "x_p", "x_g") if d in seen]
    handles = [seen[d] for d in order_dofs] + [ax.get_legend_handles_labels()[0][-1]]
    figure_legend(fig, handles, [_DOF_TEX[d] for d in order_dofs] + ["paper"], ncols=3,
                  title="dominant motion of the mode")
    return fig
