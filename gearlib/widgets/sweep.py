"""Widget of the chapter "Beyond the paper": speed range and friction coefficient -> the order plot.

The speed range is not a field of :class:`~gearlib.model.parameters.GearParameters`, so this builder wraps
``gearlib.widgets._base.parameter_widget`` (which owns ``mu0``) and redraws through the same
``draw`` when the range slider moves. Each redraw is one :func:`gearlib.studies.sweep.speed_sweep` of
``n_speeds`` periodic steady states (a few ms each) and the order plot.
"""

from __future__ import annotations

from typing import Any

import ipywidgets as w
import numpy as np
from matplotlib.figure import Figure

from ..figures._style import FIGURE_WIDTH_IN, fixed_margin_figure, styled
from ..figures.sweep import order_plot_figure
from ..model.parameters import GearParameters, takes_model
from ..studies.sweep import resonance_speeds, speed_sweep
from ._base import SLIDER_LAYOUT, SLIDER_STYLE, parameter_widget, slider

__all__ = ["sweep_widget"]


@takes_model(arg="base")
def sweep_widget(
    base: GearParameters | None = None,
    n_speeds: int = 80,
    speed_range: tuple[float, float] = (200.0, 3000.0),
    orders: int = 3,
) -> w.VBox:
    """Sliders for the sweep range (min/max pinion speed, rpm) and ``mu0`` -> order plot of Y and X.

    Returns a VBox (controls, status, figure output) holding the order plot of
    :func:`gearlib.figures.sweep.order_plot_figure` for ``base`` over ``speed_range``, with the
    resonance speeds k GMF = f_n and the base speed marked.
    """
    base = GearParameters() if base is None else base
    if not isinstance(n_speeds, int) or n_speeds < 1:
        raise ValueError(f"n_speeds={n_speeds!r} is invalid: must be an integer >= 1")
    lo, hi = (float(v) for v in speed_range)
    if not 0.0 < lo <= hi:
        raise ValueError(f"speed_range={speed_range!r} is invalid: need 0 < min <= max (rpm)")
    rng = w.FloatRangeSlider(value=(lo, hi), min=min(50.0, lo), max=max(6000.0, hi), step=50.0,
                             readout_format=".0f", description="speed range (rpm)", style=SLIDER_STYLE,
                             continuous_update=False, layout=w.Layout(**SLIDER_LAYOUT))
    mu0 = slider("μ0", base.mu0, 0.0, 0.3, 0.01)

    @styled
    def draw(p: GearParameters) -> Figure:
        a, b = rng.value
        speeds = np.linspace(a, b, n_speeds) if b > a else np.array([a])
        sweep = speed_sweep(p, speeds, orders=orders)
        # Room at the top for the legend (three lines) above the first panel.
        fig = fixed_margin_figure((FIGURE_WIDTH_IN, 5.6), left_in=1.02, right_in=0.2, bottom_in=0.6, top_in=0.82,
                                  hspace=0.08)
        return order_plot_figure(sweep, resonance_speeds(p, orders), operating_rpm=base.n_p_rpm, fig=fig)

    box = parameter_widget({"mu0": mu0}, draw, base)
    controls, status, out, note = box.children

    def nudge(*_: Any) -> None:
        # Re-run parameter_widget's redraw: it observes mu0 only, so announce an unchanged mu0 value.
        mu0.notify_change({"name": "value", "old": mu0.value, "new": mu0.value, "owner": mu0, "type": "change"})

    rng.observe(nudge, names="value")
    return w.VBox([w.VBox([rng, *controls.children], layout=w.Layout(width="auto")), status, out, note])
