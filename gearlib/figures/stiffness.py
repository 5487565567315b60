"""Figures of the chapter "Mesh stiffness": the rectangular stiffness wave (the paper's Fig. 2)."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ..model.geometry import gear_geometry
from ..model.mesh import mean_mesh_stiffness, mesh_segments, mesh_stiffness, switching_times
from ..model.parameters import GearParameters, takes_model
from ._style import COLORS, FIGURE_WIDTH_IN, LABELS, figure_legend, new_axes, styled

__all__ = ["mesh_stiffness_figure"]


@takes_model
@styled
def mesh_stiffness_figure(p: GearParameters, n_periods: int = 3, ax: Axes | None = None) -> Figure:
    """Mesh stiffness K_m(t) over ``n_periods`` mesh periods (the paper's Fig. 2).

    Bottom axis: time in ms; top axis: time in mesh periods. Double-contact stretches are shaded,
    the first one annotated with its length (eps - 1) T_m, and the mean stiffness eps k_pair of the
    linear model is drawn dashed. The legend is the figure's, under the axes (a figure with fixed
    margins, as the widget's, keeps room for it at the bottom).
    """
    if n_periods < 1:
        raise ValueError(f"n_periods={n_periods!r} is invalid: must be an integer >= 1")
    g = gear_geometry(p)
    T = g.mesh_period
    fig, ax = new_axes(ax, figsize=(FIGURE_WIDTH_IN, 4.2))
    # Exact steps: K_m is constant between switching instants, so evaluate it at the midpoints.
    edges = switching_times(p, n_periods * T)
    k = mesh_stiffness(0.5 * (edges[:-1] + edges[1:]), p)
    ms = 1e3
    ax.stairs(k, edges * ms, color=COLORS["without"], lw=2.0, baseline=None, label="$K_m(t)$, equal load sharing")
    k_mean = mean_mesh_stiffness(p)
    ax.axhline(k_mean, color=COLORS["paper"], ls="--", lw=1.4, label=r"mean $\varepsilon\,k_{pair}$ (linear model)")
    first = True
    for n in range(n_periods):
        for s in mesh_segments(p):
            if s.n_pairs == 2:
                ax.axvspan((n * T + s.t_start) * ms, (n * T + s.t_end) * ms, color=COLORS["mode"], alpha=0.2,
                           lw=0, label="two pairs in contact" if first else None)
                first = False
    # Annotate the double- and single-contact stretches of the first period (left-aligned: at 12 pt
    # the texts are longer than a period).
    t_double = (g.contact_ratio - 1.0) * T
    y_arrow = 2.3 * p.k_pair
    ax.annotate("", (0.0, y_arrow), (t_double * ms, y_arrow), arrowprops={"arrowstyle": "<->", "lw": 1.0})
    ax.text(0.0, y_arrow * 1.02, f"$(\\varepsilon - 1)\\,T_m$ = {g.contact_ratio - 1.0:.3f} $T_m$",
            ha="left", va="bottom")
    # The single-contact stretch is a few pixels wide: a bracket, not a double arrow (its two heads
    # would overlap into a blob).
    ax.annotate("", (t_double * ms, 0.88 * p.k_pair), (T * ms, 0.88 * p.k_pair),
                arrowprops={"arrowstyle": "|-|,widthA=0.3,widthB=0.3", "lw": 1.0, "shrinkA": 0, "shrinkB": 0})
    ax.text(t_double * ms, 0.82 * p.k_pair, "$(2 - \\varepsilon)\\,T_m$: one pair", ha="left", va="top")
    ax.set_xlim(0.0, n_periods * T * ms)
    ax.set_ylim(0.0, 2.9 * p.k_pair)
    ticks = np.array([0.0, 1.0, 2.0]) * p.k_pair
    ax.set_yticks(ticks, labels=["0", f"{p.k_pair:.3g}", f"{2 * p.k_pair:.3g}"])  # no offset text
    ax.set_xlabel(LABELS["t_ms"])
    ax.set_ylabel(LABELS["K_m"])
    top = ax.secondary_xaxis("top", functions=(lambda x: x / (T * ms), lambda u: u * T * ms))
    top.set_xlabel(LABELS["t_T"])
    handles, _ = ax.get_legend_handles_labels()
    figure_legend(fig, handles)
    return fig  # type: ignore[return-value]
