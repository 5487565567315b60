"""Figures of the chapter on the linear modes: modal table, frequency responses (the paper's Figs. 5
and 6) and the natural frequencies against the bearing stiffness.

Everything is computed by the studies :func:`gearlib.studies.mean_system_response` and
:func:`gearlib.studies.bearing_stiffness_scan` on the mean system (K_m = eps k_pair, no friction);
these functions only arrange and draw their results.
"""

from __future__ import annotations

from typing import Literal

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import LogFormatter, LogLocator, MaxNLocator, NullLocator
from matplotlib.transforms import blended_transform_factory
from numpy.typing import NDArray

from ..equations import DOF_NAMES
from ..geometry import gear_geometry
from ..modal import ModalAnalysis
from ..paper import PAPER
from ..studies import MeanSystemResponse, StiffnessScan
from ._style import COLORS, LABELS, new_axes

__all__ = ["modal_table", "frequency_response_figure", "modes_vs_bearing_stiffness_figure"]

Quantity = Literal["displacement", "velocity", "acceleration"]

_DOF_TEX = {
    "theta_p": r"$\theta_p$", "theta_g": r"$\theta_g$", "y_p": "$y_p$", "y_g": "$y_g$", "x_p": "$x_p$", "x_g": "$x_g$",
}
_DOF_COLORS = {
    "theta_p": COLORS["pinion"], "theta_g": COLORS["gear"], "y_p": COLORS["pinion"], "y_g": COLORS["gear"],
    "x_p": COLORS["without"], "x_g": COLORS["with"],
}
_UNITS = {  # (translation unit, rotation unit) per N of mesh force
    "displacement": ("m/N", "rad/N"),
    "velocity": ("m/(s N)", "rad/(s N)"),
    "acceleration": ("m/(s² N)", "rad/(s² N)"),
}


def _clean(x: float, digits: int) -> float:
    """Round and drop the sign of a negative zero (for printing)."""
    return round(x, digits) + 0.0


def modal_table(ma: ModalAnalysis) -> str:
    """The modes of a :class:`~gearlib.modal.ModalAnalysis` as a fixed-width text table.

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


def _mark_frequencies(ax: Axes, ma: ModalAnalysis, gmf_hz: float, f_max: float, labels: bool) -> None:
    tr = blended_transform_factory(ax.transData, ax.transAxes)
    for i, m in enumerate(ma.modes, start=1):
        if m.frequency_hz <= f_max:
            x_mode = m.dominant_dof.startswith("x")  # not excited by the mesh force without friction
            ax.axvline(m.frequency_hz, color=COLORS["mode"], lw=0.8 if x_mode else 1.2, ls=(0, (1, 4)) if x_mode else ":",
                       zorder=3)
            if labels:
                ax.text(m.frequency_hz, 1.01, str(i), transform=tr, ha="center", va="bottom", fontsize=8,
                        color=COLORS["mode"])
    for f in (PAPER["mode_1_hz"], PAPER["mode_5_hz"]):
        ax.axvline(f, color=COLORS["paper"], lw=1.2, ls="--", zorder=1)
    for k in (1, 2):
        if k * gmf_hz <= f_max:
            ax.axvline(k * gmf_hz, color="black", lw=1.0, ls="-.")
            if labels:
                ax.text(k * gmf_hz, 0.97, " GMF" if k == 1 else " 2xGMF", transform=tr, ha="left", va="top",
                        fontsize=8)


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

    ``study`` is :func:`gearlib.studies.mean_system_response`. Top: |y_p|, |y_g| per N; bottom (if
    ``rotations``): |theta_p|, |theta_g| per N, both on a log scale against the frequency (Hz).
    Marked: our natural frequencies (numbered; x modes sparsely dotted), the paper's two reported
    frequencies, GMF and 2xGMF. The x responses are zero in the mean system (no friction couples x to
    the mesh) and are not drawn. With ``show_table`` the modal table is printed beside the plots;
    ``legend=False`` leaves the legends out (the modes widget does, to redraw faster). ``fig``: an
    empty figure to draw into (a new one of ``figsize`` inches if None).
    """
    if quantity not in _UNITS:
        raise ValueError(f"quantity={quantity!r} is invalid: valid values are 'displacement', 'velocity', "
                         "'acceleration'")
    ma, fr = study.modal, study.response
    data = getattr(fr, quantity)
    fig, axes, tab = _frf_layout(fig, 2 if rotations else 1, show_table, figsize)
    unit_t, unit_r = _UNITS[quantity]
    panels = [(axes[0], ("y_p", "y_g"), unit_t)] + ([(axes[1], ("theta_p", "theta_g"), unit_r)] if rotations else [])
    gmf = gear_geometry(study.params).gmf_hz
    for ax, dofs, unit in panels:
        _frf_panel(ax, fr.frequency_hz, {d: data[DOF_NAMES.index(d)] for d in dofs}, f"|{quantity}| ({unit})")
        _mark_frequencies(ax, ma, gmf, float(fr.frequency_hz.max()), labels=ax is axes[0])
    if rotations:
        axes[0].tick_params(labelbottom=False)
        if legend:
            axes[0].legend(loc="lower right", fontsize=8, ncols=2)
    if legend:
        axes[-1].legend(handles=axes[-1].get_legend_handles_labels()[0] + _marker_proxies(), loc="lower right",
                        fontsize=8, ncols=2)
    axes[-1].set_xlabel(LABELS["f_hz"])
    p = study.params
    axes[0].set_title(f"{quantity.capitalize()} per N of harmonic mesh force (k_bx = {p.k_bx:.3g} N/m, "
                      f"k_by = {p.k_by:.3g} N/m)", fontsize=9, pad=12)
    if tab is not None:
        tab.set_axis_off()
        tab.text(0.0, 1.0, "Modes of the mean system\n\n" + modal_table(ma).replace(" (time constant", "\n  (tau"),
                 family="monospace", fontsize=8, ha="left", va="top", transform=tab.transAxes)
    return fig


def _frf_layout(fig: Figure | None, n_rows: int, show_table: bool,
                figsize: tuple[float, float] | None) -> tuple[Figure, list[Axes], Axes | None]:
    """Rows of plots sharing x, and the table's axes beside them (fixed margins: the widget redraws it)."""
    if fig is None:
        # A fixed layout (not "constrained"): this figure is redrawn by the modes widget and must be fast.
        if figsize is None:
            figsize = ((10.5 if show_table else 7.5), (5.6 if n_rows == 2 else 3.4))
        fig = plt.figure(figsize=figsize)
    h = fig.get_size_inches()[1]
    margins = dict(bottom=0.5 / h, top=1.0 - 0.45 / h, hspace=0.08)
    if show_table:
        gs = fig.add_gridspec(n_rows, 2, width_ratios=(2.4, 1.0), left=0.08, right=0.99, wspace=0.05, **margins)
    else:
        gs = fig.add_gridspec(n_rows, 1, left=0.11, right=0.98, **margins)
    axes = [fig.add_subplot(gs[i, 0]) for i in range(n_rows)]
    for ax in axes[1:]:
        ax.sharex(axes[0])
    return fig, axes, (fig.add_subplot(gs[:, 1]) if show_table else None)


def _frf_panel(ax: Axes, f: NDArray[np.float64], curves: dict[str, NDArray[np.complex128]], ylabel: str) -> None:
    """|response| of each DOF on a log scale, four decades below the largest value."""
    for dof, values in curves.items():
        ax.semilogy(f, np.abs(values), color=_DOF_COLORS[dof], lw=1.5, ls="-" if dof.endswith("_p") else "--",
                    label=_DOF_TEX[dof])
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.yaxis.set_minor_locator(NullLocator())  # fewer ticks and no mathtext labels: faster redraws
    ax.yaxis.set_major_formatter(LogFormatter())
    ax.yaxis.set_major_locator(LogLocator(numticks=6))
    ax.xaxis.set_major_locator(MaxNLocator(5, steps=[1, 2, 5, 10]))
    ax.set_xlim(float(f.min()), float(f.max()))
    top = max(float(np.abs(v).max()) for v in curves.values())
    if top > 0:  # the low-frequency tail is not of interest
        ax.set_ylim(top * 1e-4, top * 3.0)


def _marker_proxies() -> list[Line2D]:
    return [
        Line2D([], [], color=COLORS["mode"], ls=":", label="our modes (mean system)"),
        Line2D([], [], color=COLORS["mode"], ls=(0, (1, 4)), lw=0.8, label="our x modes (not excited)"),
        Line2D([], [], color=COLORS["paper"], ls="--",
               label=f"paper: {PAPER['mode_1_hz']:g} Hz, {PAPER['mode_5_hz']:g} Hz"),
        Line2D([], [], color="black", ls="-.", label="GMF, 2xGMF"),
    ]


def modes_vs_bearing_stiffness_figure(scan: StiffnessScan, *, ax: Axes | None = None) -> Figure:
    """Natural frequencies of the mean system against the bearing stiffness k_b = k_bx = k_by.

    ``scan`` is :func:`gearlib.studies.bearing_stiffness_scan` along k_bx = k_by. Each mode is drawn
    as a point coloured by its dominant DOF, the modes of the same rank joined by a thin line. The
    paper's two reported frequencies are horizontal lines; the base parameters' own k_bx and k_by are
    dotted vertical lines.
    """
    if not np.array_equal(scan.k_bx, scan.k_by):
        raise ValueError("scan must run along k_bx = k_by (bearing_stiffness_scan(p, k_values))")
    order = np.argsort(scan.k_bx)
    k = scan.k_bx[order]
    analyses = [scan.analyses[j] for j in order]
    freq = scan.frequencies_hz()[order].T
    n_modes = freq.shape[0]
    p = scan.params
    fig, ax = new_axes(ax, figsize=(7.5, 4.2))
    for i in range(n_modes):
        ax.plot(k, freq[i], color="0.75", lw=0.8, zorder=1)
    seen: set[str] = set()
    for j, a in enumerate(analyses):
        for m in a.modes:
            label = None if m.dominant_dof in seen else f"dominant {_DOF_TEX[m.dominant_dof]}"
            seen.add(m.dominant_dof)
            ax.plot(k[j], m.frequency_hz, "o", ms=3.5, color=_DOF_COLORS[m.dominant_dof],
                    mfc="none" if m.dominant_dof.startswith("theta") else _DOF_COLORS[m.dominant_dof],
                    label=label, zorder=3)
    for f, name, ls in ((PAPER["mode_1_hz"], "paper, mode 1", "--"), (PAPER["mode_5_hz"], "paper, mode 5", "-.")):
        ax.axhline(f, color=COLORS["paper"], ls=ls, lw=1.2, label=f"{name}: {f:g} Hz")
    tr = blended_transform_factory(ax.transData, ax.transAxes)
    for value, name in ((p.k_bx, "$k_{bx}$"), (p.k_by, "$k_{by}$")):
        ax.axvline(value, color="black", lw=0.8, ls=":")
        ax.text(value, 0.01, f" {name}", transform=tr, fontsize=8, ha="left", va="bottom")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"bearing stiffness $k_{bx} = k_{by}$ (N/m)")
    ax.set_ylabel("natural frequency (Hz)")
    ax.set_title("Natural frequencies of the mean system against the bearing stiffness", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper left", fontsize=8)
    return fig

