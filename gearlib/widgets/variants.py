"""Widget of the chapter "What the paper leaves out": pick a friction-model variant, move mu0.

The dropdown lists the linear variants of :data:`gearlib.studies.variants.VARIANTS` (those whose friction is
piecewise affine in time, so the exact periodic solver applies: tens of milliseconds per solve). The
nonlinear variants ("tanh", "actual-velocity") need a time integration of several seconds and are
left out; the chapter runs them once. Each change solves the steady state twice, with mu0 = 0 and with
the slider's mu0, and redraws :func:`gearlib.figures.scorecard.variant_response_figure`.

The dropdown's value is a variant name, not a parameter, so this builder follows the pattern of
``gearlib.widgets._base.parameter_widget`` (Output + redraw on observe, errors shown as a
message, default figure drawn at creation) without using it.
"""

from __future__ import annotations

from typing import Any

import ipywidgets as w
import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from ..figures._style import FIGURE_WIDTH_IN, fixed_margin_figure, styled
from ..figures.response import message_figure
from ..figures.scorecard import variant_response_figure
from ..model.parameters import GearParameters, takes_model
from ..solvers.periodic import ParametricInstabilityError
from ..studies.comparison import friction_comparison
from ..studies.variants import VARIANTS
from ._base import RESTART_NOTE, SLIDER_LAYOUT, SLIDER_STYLE, show_figure, slider

__all__ = ["linear_variants", "variant_widget"]


@takes_model(arg="base")
def linear_variants(base: GearParameters | None = None) -> list[str]:
    """Names of the variants the periodic solver can handle (piecewise-affine friction)."""
    base = GearParameters() if base is None else base
    return [name for name, (_, changes) in VARIANTS.items() if base.replace(**changes).friction_is_piecewise_affine]


#: The widget's figure, inches: four panels in one column, fixed margins (no layout pass per redraw),
#: each gap high enough for a time axis' label, the legend (two lines) under the last panel.
_PANEL_IN, _GAP_IN = 1.45, 0.62
_MARGINS_IN = {"left_in": 1.14, "right_in": 0.22, "top_in": 0.35, "bottom_in": 1.05}
_FIGSIZE = (FIGURE_WIDTH_IN, _MARGINS_IN["top_in"] + 4 * _PANEL_IN + 3 * _GAP_IN + _MARGINS_IN["bottom_in"])


@takes_model(arg="base")
@styled
def variant_figure(name: str, mu0: float, base: GearParameters | None = None) -> Figure:
    """The widget's figure for one variant and one mu0 (raises ValueError for bad input).

    Its title is the variant's name; the widget shows the description above the figure.
    """
    base = GearParameters() if base is None else base
    if name not in VARIANTS:
        raise ValueError(f"variant={name!r} is invalid: valid names are {', '.join(VARIANTS)}")
    _, changes = VARIANTS[name]
    p = base.replace(**changes).replace(mu0=mu0)
    if not p.friction_is_piecewise_affine:
        raise ValueError(f"variant={name!r} is nonlinear (time integration only); choose a linear variant")
    comparison = friction_comparison(p)
    fig = fixed_margin_figure(_FIGSIZE, hspace=_GAP_IN / _PANEL_IN, **_MARGINS_IN)
    return variant_response_figure(comparison.without, comparison.with_, title=f"variant: {name}", fig=fig)


@takes_model(arg="base")
def variant_widget(base: GearParameters | None = None) -> w.VBox:
    """Dropdown (linear friction-model variants) and a mu0 slider -> Y/X steady state and harmonics.

    Returns a VBox ``[controls, status, output]``; the output holds the figure of the default variant
    ("derived", our model) at ``base.mu0``. Invalid input or a missing steady state shows a message.
    """
    base = GearParameters() if base is None else base
    names = linear_variants(base)
    dropdown = w.Dropdown(options=names, value=names[0], description="variant", style=SLIDER_STYLE,
                          layout=w.Layout(**SLIDER_LAYOUT))
    mu0 = slider("μ0", base.mu0, 0.0, 0.3, 0.01)
    description = w.HTML()
    status = w.HTML()
    out = w.Output()

    def redraw(*_: Any) -> None:
        description.value = f"<i>{VARIANTS[dropdown.value][0]}</i>"
        try:
            fig = variant_figure(dropdown.value, mu0.value, base)
        except ValueError as exc:
            status.value = f"<b>Invalid input:</b> {exc}"
            out.clear_output()
            return
        except ParametricInstabilityError as exc:
            status.value = f"<b>No steady state:</b> {exc}."
            fig = message_figure(f"No steady state for these parameters:\n{exc}.")
        else:
            status.value = ""
        with out:
            out.clear_output(wait=True)
            show_figure(fig)
        plt.close(fig)

    for c in (dropdown, mu0):
        c.observe(redraw, names="value")
    redraw()
    return w.VBox([w.VBox([dropdown, mu0, description], layout=w.Layout(width="auto")), status, out,
                   w.HTML(RESTART_NOTE)])
