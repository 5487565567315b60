"""Widget of the chapter "A cracked tooth": crack depth and mu0 -> the signal and its sidebands."""

from __future__ import annotations

from typing import Any

import ipywidgets as w
import matplotlib.pyplot as plt

from ..studies.cracked_tooth import cracked_mesh
from .._lazy import deprecated_alias
from ..figures.cracked_tooth import crack_difference_figure, sideband_figure
from ..model.parameters import GearParameters, takes_model
from ..solvers.revolution import revolution_steady_states
from ..model.tooth_stiffness import ToothProperties, max_crack_depth
from ._base import RESTART_NOTE, show_figure, slider

__all__ = ["crack_widget"]


@takes_model(arg="base")
def crack_widget(base: GearParameters | None = None, tooth: ToothProperties | None = None) -> w.VBox:
    """Sliders for the crack depth (as a share of the crack model's limit) and ``mu0``; the figures are
    :func:`gearlib.figures.cracked_tooth.crack_difference_figure` and
    :func:`gearlib.figures.cracked_tooth.sideband_figure` of the pinion's Y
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
        figs = (crack_difference_figure(healthy, cracked), sideband_figure(healthy, cracked, harmonics=2))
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


#: Former name of :func:`gearlib.figures.cracked_tooth.crack_difference_figure` (a figure belongs to
#: the figures; removed in gearlib 0.3).
crack_figure = deprecated_alias(crack_difference_figure, "gearlib.widgets.cracked_tooth.crack_figure")
