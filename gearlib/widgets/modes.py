"""Widget of the chapter on the linear modes: bearing stiffness and damping -> FRF and modal table."""

from __future__ import annotations

from typing import Any

import ipywidgets as w
from matplotlib.figure import Figure

from ..figures._style import FIGURE_WIDTH_IN
from ..figures.modes import Quantity, frequency_response_figure, modal_table
from ..studies.modal_studies import mean_system_response
from ..model.parameters import GearParameters, takes_model
from ._base import FROM_LOG10, SLIDER_STYLE, log10_slider, parameter_widget, slider

__all__ = ["modes_widget"]


@takes_model(arg="base")
def modes_widget(base: GearParameters | None = None, quantity: Quantity = "acceleration") -> w.VBox:
    """Sliders for k_by, k_bx (log10 of N/m), zeta_mesh, zeta_bearing and a damping-form toggle.

    Every change redraws :func:`gearlib.figures.modes.frequency_response_figure` (``quantity`` of
    the response; the y panel only and no legend, so that a redraw stays within 0.3 s; the line styles
    are those of the chapter's figures) and the modal table of the same parameters, shown as text
    under the figure (beside it, a phone's column would leave the figure a few pixels wide).
    """
    base = GearParameters() if base is None else base
    controls: dict[str, w.ValueWidget] = {
        "k_by": log10_slider("k_by (N/m)", base.k_by, 7.0, 9.5),
        "k_bx": log10_slider("k_bx (N/m)", base.k_bx, 7.0, 9.5),
        "zeta_mesh": slider("mesh damping ratio ζ", base.zeta_mesh, 0.0, 0.5, 0.01),
        "zeta_bearing": slider("ζ bearings", base.zeta_bearing, 0.0, 0.3, 0.01),
        "damping_form": w.ToggleButtons(value=base.damping_form, options=["equivalent-mass", "as-printed"],
                                        description="C_m form", style=SLIDER_STYLE),
    }
    table = w.HTML()

    def draw(p: GearParameters) -> Figure:
        study = mean_system_response(p)
        table.value = "<b>Modes of the mean system</b><pre>" + modal_table(study.modal) + "</pre>"
        return frequency_response_figure(study, quantity, rotations=False, legend=False,
                                         figsize=(FIGURE_WIDTH_IN, 3.8))

    box = parameter_widget(controls, draw, base, to_parameter={"k_by": (FROM_LOG10, "N/m"), "k_bx": (FROM_LOG10, "N/m")})
    controls_row, status, out, note = box.children
    return w.VBox([controls_row, status, w.VBox([out, table]), note])
