"""Widget of the chapter "Sliding friction": mu0 and the sign of T_fg -> force, torques and power."""

from __future__ import annotations

import ipywidgets as w

from ..figures.friction import friction_summary_figure
from ..parameters import GearParameters
from ._base import parameter_widget

__all__ = ["friction_widget"]


def friction_widget(base: GearParameters | None = None) -> w.VBox:
    """A slider for the friction coefficient ``mu0`` and a toggle for ``friction_torque_sign``.

    The figure is :func:`gearlib.figures.friction.friction_summary_figure` over one mesh period at
    the static mesh load T_g / r_bg.
    """
    base = GearParameters() if base is None else base
    style = {"description_width": "initial"}
    controls = {
        "mu0": w.FloatSlider(value=base.mu0, min=0.0, max=0.3, step=0.01, readout_format=".2f",
                             description="friction coefficient mu0", style=style),
        "friction_torque_sign": w.ToggleButtons(value=base.friction_torque_sign,
                                                options=["dissipative", "as-printed"],
                                                description="sign of T_fg", style=style),
    }
    return parameter_widget(controls, friction_summary_figure, base)
