"""Widget of the chapter "A cracked tooth": crack depth and mu0 -> the signal and its sidebands."""

from __future__ import annotations

from typing import Any

import ipywidgets as w
import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from ..cracked_tooth import cracked_mesh
from ..figures._style import COLORS, FIGURE_WIDTH_IN, LABELS, new_axes, styled
from ..figures.cracked_tooth import sideband_figure
from ..geometry import gear_geometry
from ..parameters import GearParameters
from ..revolution import RevolutionSteadyState, revolution_steady_states
from ..tooth_stiffness import ToothProperties, max_crack_depth
from ._base import RESTART_NOTE, show_figure, slider

__all__ = ["crack_widget", "crack_figure"]


@styled
def crack_figure(healthy: RevolutionSteadyState, cracked: RevolutionSteadyState, dof: str = "y_p") -> Figure:
    """The widget's figure: what the crack adds to the signal over a revolution, and its FM4 and
    sideband index next to the healthy gear's (from :meth:`RevolutionSteadyState.indicators`)."""
    t, a0 = healthy.revolution_series(dof)
    _, a1 = cracked.revolution_series(dof)
    T = gear_geometry(healthy.params).mesh_period
    ind = cracked.indicators(dof)
    fig, ax = new_axes(figsize=(FIGURE_WIDTH_IN, 3.4))
    ax.plot(t / T, a1 - a0, color=COLORS["with"], lw=1.0)
    ax.set_xlabel(LABELS["t_T"])
    ax.set_ylabel("$\\ddot y_p$: cracked $-$\nhealthy (m/s$^2$)")
    # Two lines: one would be wider than the column at 12 pt.
    ax.set_title(f"FM4 {ind.fm4:.1f}, RMS {ind.rms:.0f} m/s$^2$\nsideband index {ind.sideband_index:.2f} m/s$^2$")
    return fig


def crack_widget(base: GearParameters | None = None, tooth: ToothProperties | None = None) -> w.VBox:
    """Sliders for the crack depth (as a share of the crack model's limit) and ``mu0``; the figures are
    :func:`crack_figure` and :func:`gearlib.figures.cracked_tooth.sideband_figure` of the pinion's Y
    acceleration. Each move solves one revolution steady state (the healthy periods are cached)."""
    base = GearParameters() if base is None else base
    tooth = ToothProperties() if tooth is None else tooth
    limit = max_crack_depth(base, tooth)
    depth = slider("crack depth / limit", 0.5, 0.0, 0.95, 0.05, ".0%", range_kind="valid")
    mu0 = slider("friction coefficient μ0", base.mu0, 0.0, 0.3, 0.02)
    out, status = w.Output(), w.HTML()

    def redraw(*_: Any) -> None:
        p = base.replace(mu0=float(mu0.value))
        q = float(depth.value) * limit
        # one shared cache: the healthy periods' propagators serve both solves
        healthy, cracked = revolution_steady_states([cracked_mesh(p, 0.0, tooth=tooth).mesh,
                                                     cracked_mesh(p, q, tooth=tooth).mesh])
        status.value = f"crack depth q = {q * 1e3:.2f} mm of at most {limit * 1e3:.2f} mm"
        figs = (crack_figure(healthy, cracked), sideband_figure(healthy, cracked, harmonics=2))
        with out:
            out.clear_output(wait=True)
            for fig in figs:
                show_figure(fig)
        for fig in figs:
            plt.close(fig)

    for c in (depth, mu0):
        c.observe(redraw, names="value")
    redraw()
    return w.VBox([w.VBox([depth, mu0], layout=w.Layout(width="auto")), status, out, w.HTML(RESTART_NOTE)])

