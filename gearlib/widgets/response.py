"""Widgets of the chapters "Time response" and "Spectra".

Both use the periodic solver (:func:`gearlib.periodic.periodic_steady_state`, about 7 ms per
parameter set), never the time integration. Each redraw solves the steady state twice: once
without friction (``mu0 = 0``) and once with the slider's ``mu0``.

The torque slider sets the pinion torque ``T_p``; the load torque follows it,
``T_g = T_p * (base.T_g / base.T_p)``, so the static torque balance of the base parameters
(36 N m x 32.5/40.1 = 29.2 N m in Table 1) is kept.

Some parameter sets have no stable periodic response (parametric resonance, e.g. little damping near
1650 rpm): the solver raises :class:`gearlib.periodic.ParametricInstabilityError`, and the widget
shows that message in place of the figure.

The figures are views (:mod:`gearlib.figures.response_views`): built once per widget, their data
replaced on every change, which cuts the drawing time of an update by about a third
(``benchmarks/README.md``).
"""

from __future__ import annotations

from html import escape
from typing import Callable

import ipywidgets as w
from matplotlib.figure import Figure

from ..figures.response import harmonic_bars_figure, message_figure
from ..figures.response_views import SpectrumView, TimeResponseView
from ..parameters import GearParameters
from ..periodic import ParametricInstabilityError, SteadyState
from ..studies import balance_load, friction_comparison
from ._base import parameter_widget

__all__ = ["time_response_widget", "spectra_widget"]


def _controls(base: GearParameters) -> dict[str, w.ValueWidget]:
    style = {"description_width": "initial"}
    return {
        "mu0": w.FloatSlider(value=base.mu0, min=0.0, max=0.3, step=0.01, description="μ0", style=style,
                             readout_format=".2f"),
        "n_p_rpm": w.FloatSlider(value=base.n_p_rpm, min=300.0, max=3000.0, step=5.0,
                                 description="pinion speed (rpm)", style=style, readout_format=".0f"),
        "T_p": w.FloatSlider(value=base.T_p, min=5.0, max=100.0, step=1.0, description="T_p (N m)", style=style,
                             readout_format=".0f"),
        "zeta_mesh": w.FloatSlider(value=base.zeta_mesh, min=0.0, max=0.3, step=0.01, description="ζ mesh",
                                   style=style, readout_format=".2f"),
    }


def _steady_pair_widget(
    draw_pair: Callable[[SteadyState, SteadyState], Figure], base: GearParameters | None
) -> w.VBox:
    """parameter_widget with the load following the motor torque (:func:`gearlib.studies.balance_load`)
    and the instability message (HTML above the figure)."""
    base = GearParameters() if base is None else base
    message = w.HTML()

    def draw(p: GearParameters) -> Figure:
        try:
            comparison = friction_comparison(balance_load(p, base))
        except ParametricInstabilityError as exc:
            message.value = f"<b>No steady state:</b> {escape(str(exc))}."
            return message_figure(f"No steady state for these parameters:\n{exc}.")
        message.value = ""
        return draw_pair(comparison.without, comparison.with_)

    box = parameter_widget(_controls(base), draw, base)
    controls, status, out = box.children
    return w.VBox([controls, status, message, out])


def time_response_widget(base: GearParameters | None = None, n_periods: int = 3) -> w.VBox:
    """Sliders (mu0, speed, torque, mesh damping ratio) -> steady-state Y and X accelerations.

    Returns a VBox whose output area holds the figure of a
    :class:`gearlib.figures.response_views.TimeResponseView`, built once and updated on every change.
    """
    return _steady_pair_widget(TimeResponseView(n_periods).update, base)


def spectra_widget(base: GearParameters | None = None, orders: int = 6, bars: bool = False) -> w.VBox:
    """Sliders (mu0, speed, torque, mesh damping ratio) -> exact mesh-harmonic spectra, Y and X.

    Draws the lines at k GMF, k = 1..``orders``, of the two periodic solutions in a
    :class:`gearlib.figures.response_views.SpectrumView`, or with ``bars=True`` the harmonic bar chart
    next to the paper's (:func:`gearlib.figures.response.harmonic_bars_figure`, rebuilt per change).
    """
    if bars:
        return _steady_pair_widget(harmonic_bars_figure, base)
    return _steady_pair_widget(SpectrumView(orders).update, base)
