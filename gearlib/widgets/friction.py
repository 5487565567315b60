"""Widget of the chapter "Sliding friction": mu0 and the sign of T_fg -> force, torques and power."""

from __future__ import annotations

import ipywidgets as w

from ..figures.friction import friction_summary_figure
from ..model.parameters import GearParameters, takes_model
from ._base import SLIDER_STYLE, parameter_widget, slider

__all__ = ["friction_widget"]


@takes_model(arg="base")
def friction_widget(base: GearParameters | None = None) -> w.VBox:
    """A slider for the friction coefficient ``mu0`` and a toggle for ``friction_torque_sign``.

    The figure is :func:`gearlib.figures.friction.friction_summary_figure` over one mesh period at
    the static mesh load T_g / r_bg.
    """
    base = GearParameters() if base is None else base
    controls = {
        "mu0": slider("friction coefficient μ0", base.mu0, 0.0, 0.3, 0.01),
        "friction_torque_sign": w.ToggleButtons(value=base.friction_torque_sign,
                                                options=["dissipative", "as-printed"],
                                                description="sign of T_fg", style=SLIDER_STYLE),
    }
    return parameter_widget(controls, friction_summary_figure, base)
