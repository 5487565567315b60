"""Figures of the chapter "Mesh stiffness": the rectangular stiffness wave (the paper's Fig. 2)."""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ..geometry import gear_geometry
from ..mesh import mean_mesh_stiffness, mesh_segments, mesh_stiffness, switching_times
from ..parameters import GearParameters
from ._style import COLORS, LABELS, new_axes

__all__ = ["mesh_stiffness_figure"]


def mesh_stiffness_figure(p: GearParameters, n_periods: int = 3, ax: Axes | None = None) -> Figure:
    """Mesh stiffness K_m(t) over ``n_periods`` mesh periods (the paper's Fig. 2).

    Bottom axis: time in ms; top axis: time in mesh periods. Double-contact stretches are shaded,
    the first one annotated with its length (eps - 1) T_m, and the mean stiffness eps k_pair of the
    linear model is drawn dashed.
    """
    if n_periods < 1:
        raise ValueError(f"n_periods={n_periods!r} is invalid: must be an integer >= 1")
    g = gear_geometry(p)
    T = g.mesh_period
    fig, ax = new_axes(ax)
    # Exact steps: K_m is constant between switching instants, so evaluate it at the midpoints.
    edges = switching_times(p, n_periods * T)
    k = mesh_stiffness(0.5 * (edges[:-1] + edges[1:]), p)
    ms = 1e3
    ax.stairs(k, edges * ms, color=COLORS["without"], lw=2.0, baseline=None, label="$K_m(t)$, equal load sharing")
    k_mean = mean_mesh_stiffness(p)
    ax.axhline(k_mean, color=COLORS["paper"], ls="--", lw=1.2,
               label=f"mean ε·k_pair = {k_mean:.3g} N/m (linear model)")
    first = True
    for n in range(n_periods):
        for s in mesh_segments(p):
            if s.n_pairs == 2:
                ax.axvspan((n * T + s.t_start) * ms, (n * T + s.t_end) * ms, color=COLORS["mode"], alpha=0.15,
                           lw=0, label="two pairs in contact" if first else None)
                first = False
    # Annotate the double-contact fraction of the first period.
    t_double = (g.contact_ratio - 1.0) * T
    y_arrow = 2.15 * p.k_pair
    ax.annotate("", (0.0, y_arrow), (t_double * ms, y_arrow), arrowprops={"arrowstyle": "<->", "lw": 1.0})
    ax.text(0.5 * t_double * ms, y_arrow * 1.01, f"(ε − 1) T_m = {g.contact_ratio - 1.0:.3f} T_m",
            ha="center", va="bottom", fontsize=9)
    ax.annotate("", (t_double * ms, 0.88 * p.k_pair), (T * ms, 0.88 * p.k_pair),
                arrowprops={"arrowstyle": "<->", "lw": 1.0})
    ax.text(0.5 * (t_double + T) * ms, 0.85 * p.k_pair, "(2 − ε) T_m\n(one pair)", ha="center",
            va="top", fontsize=9)
    ax.set_xlim(0.0, n_periods * T * ms)
    ax.set_ylim(0.0, 2.6 * p.k_pair)
    ticks = np.array([0.0, 1.0, 2.0]) * p.k_pair
    ax.set_yticks(ticks, labels=["0", f"{p.k_pair:.3g}", f"{2 * p.k_pair:.3g}"])  # no offset text
    ax.set_xlabel(LABELS["t_ms"])
    ax.set_ylabel(LABELS["K_m"])
    top = ax.secondary_xaxis("top", functions=(lambda x: x / (T * ms), lambda u: u * T * ms))
    top.set_xlabel(LABELS["t_T"])
    ax.legend(loc="lower right", fontsize=8, ncols=2)
    return fig  # type: ignore[return-value]
