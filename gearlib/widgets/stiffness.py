"""Widget of the chapter "Mesh stiffness": addendum, pair stiffness and speed -> the K_m(t) wave."""

from __future__ import annotations

import math

import ipywidgets as w
from matplotlib.figure import Figure

from ..figures._style import FIGURE_WIDTH_IN, fixed_margin_figure, styled
from ..figures.stiffness import mesh_stiffness_figure
from ..model.parameters import GearParameters, takes_model
from ..model.geometry import valid_addendum_range
from ._base import FROM_LOG10, FROM_MM, log10_slider, parameter_widget, slider

__all__ = ["stiffness_widget"]

#: The widget's figure, inches: as wide as the page's column allows at 100 dpi; fixed margins (the
#: constrained layout would cost a third of each redraw) with room for the top axis above and the
#: legend (three lines) under the time axis.
_FIGSIZE = (FIGURE_WIDTH_IN, 4.6)
_MARGINS = {"left_in": 0.98, "right_in": 0.14, "bottom_in": 1.42, "top_in": 0.62}


@takes_model(arg="base")
def stiffness_widget(base: GearParameters | None = None, n_periods: int = 3) -> w.VBox:
    """Sliders for the addendum ``h_a`` (mm), the pair stiffness ``k_pair`` (log10 of N/m) and ``n_p_rpm``.

    The addendum sets the contact ratio; its slider spans only the addenda the model accepts with
    ``base``'s other dimensions (1 < eps < 2, :func:`gearlib.model.geometry.valid_addendum_range`; here
    0.75-1.59 mm), so no position of it is refused.
    """
    base = GearParameters() if base is None else base
    lo, hi = valid_addendum_range(base)
    step_mm = 0.01
    # The model's own limits, rounded inwards to the step: every position of the slider is valid.
    lo_mm, hi_mm = math.ceil(lo * 1e3 / step_mm + 1e-9) * step_mm, math.floor(hi * 1e3 / step_mm - 1e-9) * step_mm
    controls = {
        "h_a": slider("addendum h_a (mm)", base.h_a * 1e3, lo_mm, hi_mm, step_mm, ".2f", range_kind="valid"),
        "k_pair": log10_slider("k_pair (N/m)", base.k_pair, 6.0, 9.0),
        "n_p_rpm": slider("speed n_p (rpm)", base.n_p_rpm, 200.0, 4000.0, 5.0, ".0f"),
    }

    @styled  # the axes are made here: their tick labels take the style's size
    def draw(p: GearParameters) -> Figure:
        fig = fixed_margin_figure(_FIGSIZE, **_MARGINS)
        return mesh_stiffness_figure(p, n_periods=n_periods, ax=fig.subplots())

    return parameter_widget(controls, draw, base, to_parameter={"h_a": (FROM_MM, ""), "k_pair": (FROM_LOG10, "N/m")})
