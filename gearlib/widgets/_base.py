"""The one mechanism all widget builders share."""

from __future__ import annotations

import io
import math
from html import escape
from typing import Any, Callable

import ipywidgets as w
import matplotlib.pyplot as plt
from IPython.display import Image, display
from matplotlib.figure import Figure

from ..model.parameters import GearParameters, takes_model


def show_figure(fig: Figure) -> None:
    """Display ``fig`` as one PNG (call inside the output area's ``with`` block).

    Rendered with ``savefig``, a single Agg draw: Jupyter's inline backend would add a tight
    bounding-box pass, a second draw that costs about as much again on every slider move. The
    widgets' figures have fixed margins or a layout engine, so nothing is cut off. The PNG is
    compressed at zlib level 1: about 9 % larger than at the default level 6, a third faster to
    encode (``benchmarks/README.md``).
    """
    buf = io.BytesIO()
    fig.savefig(buf, format="png", pil_kwargs={"compress_level": 1})
    display(Image(data=buf.getvalue(), format="png"))


#: Every slider spans the column (width auto: the widgets' flex column stretches it, less its 2 px
#: margins, which a width of 100 % would push past the column), at most 48 em of the widgets' 13 px
#: font so that a wide screen does not make it a ribbon, with a fixed description width: the track
#: keeps ~170 px on a phone's 368 px column and ~420 px on a desktop's 688 px one, so one step is a
#: few pixels, not a fraction of one.
SLIDER_LAYOUT = {"width": "auto", "max_width": "48em"}
SLIDER_STYLE = {"description_width": "11em"}
#: Under every widget: what to do when the sliders stop answering (the kernel was restarted).
RESTART_NOTE = ("<small>Each change recomputes in the running Python kernel. If moving a control changes "
                "nothing (after a kernel restart), run this cell again.</small>")


def slider(description: str, value: float, lo: float, hi: float, step: float, readout_format: str = ".2f",
           *, range_kind: str = "usual") -> w.FloatSlider:
    """A slider of the book's widgets: the layout above, updates on release.

    ``lo, hi`` is the usual range; a ``value`` outside it (a reader's own parameters) widens the range
    to hold it instead of being clamped to it (``range_kind="valid"``: the range is the model's valid
    range, and a value outside it is an error).
    """
    if not lo < hi or not step > 0:
        raise ValueError(f"slider {description!r}: need lo < hi and step > 0, got {lo}, {hi}, {step}")
    if range_kind == "valid" and not lo <= value <= hi:
        raise ValueError(f"{description} = {value!r} is out of range: the model holds for {lo:g} to {hi:g}")
    lo, hi = min(lo, value), max(hi, value)
    return w.FloatSlider(value=value, min=lo, max=hi, step=step, description=description,
                         readout_format=readout_format, style=SLIDER_STYLE, layout=w.Layout(**SLIDER_LAYOUT),
                         continuous_update=False)


def log10_slider(description: str, value: float, lo_exp: float, hi_exp: float, step: float = 0.05) -> w.FloatSlider:
    """A slider over log10 of a positive value (its description says so).

    Not a ``FloatLogSlider``: that one shows 6.31e6 but tells a screen reader its exponent, "6.8".
    Here the slider's value, its readout and what a screen reader announces are the same number, the
    exponent; :func:`parameter_widget` shows the value itself beside it (``to_parameter=FROM_LOG10``).
    """
    if not value > 0:
        raise ValueError(f"{description} = {value!r} is invalid: a log slider needs a positive value")
    return slider(f"log₁₀ {description}", math.log10(value), lo_exp, hi_exp, step, ".2f")


def FROM_LOG10(x: float) -> float:  # noqa: N802 - a constant-like transform, named for what it undoes
    return 10.0 ** x


def FROM_MM(x: float) -> float:  # noqa: N802
    return x * 1e-3


def controls_of(box: w.Box) -> list[w.ValueWidget]:
    """Every control (slider, toggle, dropdown) of a widget, in display order, from nested boxes."""
    out: list[w.ValueWidget] = []
    for child in box.children:
        if isinstance(child, w.Box):
            out += controls_of(child)
        elif isinstance(child, (w.FloatSlider, w.FloatRangeSlider, w.ToggleButtons, w.Dropdown)):
            out.append(child)
    return out


@takes_model(arg="base")
def parameter_widget(
    controls: dict[str, w.ValueWidget],
    draw: Callable[[GearParameters], Figure],
    base: GearParameters | None = None,
    *,
    to_parameter: dict[str, tuple[Callable[[float], float], str]] | None = None,
) -> w.VBox:
    """Build a widget: each control sets the parameter of its key; every change redraws ``draw(params)``.

    ``to_parameter`` maps a key to (function from the control's value to the parameter's SI value,
    unit), for controls in other units (mm, log10); the values of those with a unit are shown under
    the controls, in SI units (a log10 slider's value itself; "" for a plain change of unit).

    A bad combination (e.g. an addendum that gives a contact ratio above 2) shows the model's
    ``ValueError`` message in place of the figure (the old figure is cleared: it no longer belongs to
    the controls) instead of raising in the event loop; the next valid combination draws again.

    ``draw`` may build a new figure each time or return the same one, updated in place (the views of
    :mod:`gearlib.figures.response_views`). Figures made through pyplot are closed once shown, so a
    notebook does not keep one per slider move; others belong to their maker and are left open.
    """
    base = GearParameters() if base is None else base
    transforms = to_parameter or {}
    out = w.Output()
    status = w.HTML()
    values = w.HTML()

    def value_of(name: str) -> Any:
        v = controls[name].value
        return transforms[name][0](v) if name in transforms else v

    def redraw(*_: Any) -> None:
        try:
            p = base.replace(**{name: value_of(name) for name in controls})
        except ValueError as exc:
            status.value = f"<b>Invalid input:</b> {escape(str(exc))}"
            out.clear_output()
            return
        status.value = ""
        values.value = ", ".join(f"{name} = {getattr(p, name):.3g} {unit}"
                                 for name, (_, unit) in transforms.items() if unit)
        fig = draw(p)
        with out:
            out.clear_output(wait=True)
            show_figure(fig)
        plt.close(fig)

    for c in controls.values():
        c.continuous_update = False
        c.observe(redraw, names="value")
    redraw()
    rows = [w.VBox(list(controls.values()), layout=w.Layout(width="auto"))] + ([values] if transforms else [])
    return w.VBox([w.VBox(rows), status, out, w.HTML(RESTART_NOTE)])
