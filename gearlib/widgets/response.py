"""Widgets of the chapters "Time response" and "Spectra".

Both use the periodic solver (:func:`gearlib.solvers.periodic.periodic_steady_state`, about 7 ms per
parameter set), never the time integration. Each redraw solves the steady state twice: once
without friction (``mu0 = 0``) and once with the slider's ``mu0``.

The torque slider sets the pinion torque ``T_p``; the load torque follows it,
``T_g = T_p * (base.T_g / base.T_p)``, so the static torque balance of the base parameters
(36 N m x 32.5/40.1 = 29.2 N m in Table 1) is kept.

Some parameter sets have no stable periodic response (parametric resonance, e.g. little damping near
1650 rpm): the solver raises :class:`gearlib.solvers.periodic.ParametricInstabilityError`, and the widget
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
from ..model.parameters import GearParameters, takes_model
from ..solvers.periodic import ParametricInstabilityError, SteadyState
from ..studies.comparison import balance_load, friction_comparison
from ._base import parameter_widget, slider

__all__ = ["time_response_widget", "spectra_widget"]


def _controls(base: GearParameters) -> dict[str, w.ValueWidget]:
    return {
        "mu0": slider("μ0", base.mu0, 0.0, 0.3, 0.01),
        "n_p_rpm": slider("pinion speed (rpm)", base.n_p_rpm, 300.0, 3000.0, 5.0, ".0f"),
        "T_p": slider("T_p (N m)", base.T_p, 5.0, 100.0, 1.0, ".0f"),
        "zeta_mesh": slider("ζ mesh", base.zeta_mesh, 0.0, 0.3, 0.01),
    }


def _steady_pair_widget(
    draw_pair: Callable[[SteadyState, SteadyState], Figure], base: GearParameters | None
) -> w.VBox:
    """parameter_widget with the load following the motor torque (:func:`gearlib.studies.comparison.balance_load`)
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
    controls, status, out, note = box.children
    return w.VBox([controls, status, message, out, note])


@takes_model(arg="base")
def time_response_widget(base: GearParameters | None = None, n_periods: int = 3) -> w.VBox:
    """Sliders (mu0, speed, torque, mesh damping ratio) -> steady-state Y and X accelerations.

    Returns a VBox whose output area holds the figure of a
    :class:`gearlib.figures.response_views.TimeResponseView`, built once and updated on every change.
    """
    return _steady_pair_widget(TimeResponseView(n_periods).update, base)


@takes_model(arg="base")
def spectra_widget(base: GearParameters | None = None, orders: int = 6, bars: bool = False) -> w.VBox:
    """Sliders (mu0, speed, torque, mesh damping ratio) -> exact mesh-harmonic spectra, Y and X.

    Draws the lines at k GMF, k = 1..``orders``, of the two periodic solutions in a
    :class:`gearlib.figures.response_views.SpectrumView`, or with ``bars=True`` the harmonic bar chart
    next to the paper's (:func:`gearlib.figures.response.harmonic_bars_figure`, rebuilt per change).
    """
    if bars:
        return _steady_pair_widget(harmonic_bars_figure, base)
    return _steady_pair_widget(SpectrumView(orders).update, base)
