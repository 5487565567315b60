"""The one mechanism all widget builders share."""

from __future__ import annotations

import io
from typing import Any, Callable

import ipywidgets as w
import matplotlib.pyplot as plt
from IPython.display import Image, display
from matplotlib.figure import Figure

from ..parameters import GearParameters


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


def parameter_widget(
    controls: dict[str, w.ValueWidget],
    draw: Callable[[GearParameters], Figure],
    base: GearParameters | None = None,
) -> w.VBox:
    """Build a widget: each control sets the parameter of its key; every change redraws ``draw(params)``.

    A bad combination (e.g. an addendum that gives a contact ratio above 2) shows the model's
    ``ValueError`` message in place of the figure instead of raising in the event loop.

    ``draw`` may build a new figure each time or return the same one, updated in place (the views of
    :mod:`gearlib.figures.response_views`). Figures made through pyplot are closed once shown, so a
    notebook does not keep one per slider move; others belong to their maker and are left open.
    """
    base = GearParameters() if base is None else base
    out = w.Output()
    status = w.HTML()

    def redraw(*_: Any) -> None:
        try:
            p = base.replace(**{name: c.value for name, c in controls.items()})
        except ValueError as exc:
            status.value = f"<b>Invalid input:</b> {exc}"
            return
        status.value = ""
        fig = draw(p)
        with out:
            out.clear_output(wait=True)
            show_figure(fig)
        plt.close(fig)

    for c in controls.values():
        c.continuous_update = False
        c.observe(redraw, names="value")
    redraw()
    return w.VBox([w.HBox(list(controls.values()), layout=w.Layout(flex_flow="row wrap")), status, out])
