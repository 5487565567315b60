"""Widget of the chapter "Mesh stiffness": addendum, pair stiffness and speed -> the K_m(t) wave."""

from __future__ import annotations

import ipywidgets as w
import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from ..figures.stiffness import mesh_stiffness_figure
from ..parameters import GearParameters
from ._base import parameter_widget

__all__ = ["stiffness_widget"]

#: Fixed margins for the widget's figure: the constrained layout would cost a third of each redraw.
_MARGINS = {"left": 0.1, "right": 0.98, "bottom": 0.15, "top": 0.83}


def stiffness_widget(base: GearParameters | None = None, n_periods: int = 3) -> w.VBox:
    """Sliders for the addendum ``h_a`` (m), the pair stiffness ``k_pair`` (N/m) and ``n_p_rpm``.

    The addendum sets the contact ratio: outside 1 < eps < 2 (here below about h_a = 0.75 mm or above
    1.59 mm) the model refuses the input and the widget shows its message instead of a figure.
    """
    base = GearParameters() if base is None else base
    style = {"description_width": "initial"}
    controls = {
        "h_a": w.FloatSlider(value=base.h_a, min=0.7e-3, max=1.8e-3, step=0.01e-3, readout_format=".5f",
                             description="addendum h_a (m)", style=style),
        "k_pair": w.FloatLogSlider(value=base.k_pair, base=10, min=6, max=9, step=0.1, readout_format=".2e",
                                   description="k_pair (N/m)", style=style),
        "n_p_rpm": w.FloatSlider(value=base.n_p_rpm, min=200.0, max=4000.0, step=5.0, readout_format=".0f",
                                 description="pinion speed n_p (rpm)", style=style),
    }

    def draw(p: GearParameters) -> Figure:
        _, ax = plt.subplots(figsize=(7.0, 3.4), gridspec_kw=_MARGINS)
        return mesh_stiffness_figure(p, n_periods=n_periods, ax=ax)

    return parameter_widget(controls, draw, base)
