"""Shared look of the book's figures (one place for colours, sizes and axis labels).

One style for screens, projectors and phones. The book's pages show a figure at most 672 px wide on a
laptop and 352 px on a phone (the widgets' images 684 and 364 px), with 16 px body text. A figure
drawn at :data:`FIGURE_DPI` and at most :data:`FIGURE_WIDTH_IN` wide (after the tight crop of
Jupyter's inline backend) is never scaled down, so its smallest text, :data:`MIN_FONT_PT`, is
``12 / 72 * 100 = 16.7`` px on every screen. Multi-panel figures are one column of panels, legends
sit outside the data (above or below the axes), and the colours are the Okabe-Ito palette, safe for
colour-blind readers, with line styles or markers telling apart what must be told apart in greyscale.

The style is applied inside the figure functions only (:func:`styled`, and the figure makers below):
importing :mod:`gearlib.figures` changes nothing of a user's own plots.
"""

from __future__ import annotations

import functools
from typing import Any, Callable, TypeVar

from cycler import cycler

# No backend is forced here: Matplotlib picks a headless one where there is no display, and a
# notebook keeps its inline backend.
import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.layout_engine import ConstrainedLayoutEngine
from matplotlib.legend import Legend

__all__ = [
    "MIN_FONT_PT", "FIGURE_DPI", "FIGURE_WIDTH_IN", "PAD_IN", "OKABE_ITO", "COLORS", "CASE_STYLES", "LABELS",
    "STYLE", "styled", "new_axes", "new_figure", "fixed_margin_figure", "figure_legend", "legend_off_data",
]

#: Smallest font size of any text of any figure, pt (16.7 px at :data:`FIGURE_DPI`, more than the
#: pages' 16 px body text).
MIN_FONT_PT = 12
#: Resolution of the figures' PNGs (Jupyter's inline backend and the widgets), dots per inch.
FIGURE_DPI = 100
#: Largest width of a figure as the page gets it (cropped to its drawing), inches: 350 px at
#: :data:`FIGURE_DPI`, narrower than a phone's column (352 px), so no figure is ever scaled down.
FIGURE_WIDTH_IN = 3.5
#: Padding of the layout around the drawing, inches: a little more than what the tight crop
#: (``savefig.pad_inches``, 0.1 in) adds back, so that a figure :data:`FIGURE_WIDTH_IN` wide stays
#: that wide once cropped, whole pixels included.
PAD_IN = 0.11

#: The Okabe-Ito palette (Okabe & Ito 2008), distinguishable with every common colour-vision deficiency
#: (lowercase hex, as ``matplotlib.colors.to_hex`` gives them back).
OKABE_ITO = {
    "black": "#000000",
    "orange": "#e69f00",
    "sky_blue": "#56b4e9",
    "bluish_green": "#009e73",
    "yellow": "#f0e442",
    "blue": "#0072b2",
    "vermillion": "#d55e00",
    "reddish_purple": "#cc79a7",
}

#: Colours used consistently across chapters (Okabe-Ito; the paper's values in grey).
COLORS = {
    "without": OKABE_ITO["blue"],  # without friction
    "with": OKABE_ITO["vermillion"],  # with friction
    "pinion": OKABE_ITO["bluish_green"],
    "gear": OKABE_ITO["reddish_purple"],
    "paper": "#7f7f7f",
    "mode": OKABE_ITO["orange"],
}
#: Line styles of the two friction cases where both are drawn in one panel (tell them apart in greyscale).
CASE_STYLES = {"without": "-", "with": "--"}

#: Axis labels with units, in the paper's symbols (short: a y label must fit a panel about 2 in high).
LABELS = {
    "t_ms": "time $t$ (ms)",
    "t_T": "time $t/T_m$ (mesh periods)",
    "f_hz": "frequency $f$ (Hz)",
    "K_m": "mesh stiffness $K_m$ (N/m)",
    "a_y": r"$\ddot y_p$ (m/s$^2$)",
    "a_x": r"$\ddot x_p$ (m/s$^2$)",
}

#: Matplotlib settings of every figure of the book (applied by :func:`styled` and the figure makers).
STYLE: dict[str, Any] = {
    "font.size": MIN_FONT_PT,
    "axes.titlesize": MIN_FONT_PT,
    "axes.labelsize": MIN_FONT_PT,
    "xtick.labelsize": MIN_FONT_PT,
    "ytick.labelsize": MIN_FONT_PT,
    "legend.fontsize": MIN_FONT_PT,
    "legend.title_fontsize": MIN_FONT_PT,
    "figure.titlesize": MIN_FONT_PT,
    "figure.labelsize": MIN_FONT_PT,
    "figure.dpi": FIGURE_DPI,
    "savefig.dpi": "figure",
    "axes.prop_cycle": cycler(color=[OKABE_ITO[k] for k in ("blue", "vermillion", "bluish_green",
                                                             "reddish_purple", "orange", "sky_blue", "black")]),
    "axes.titlepad": 5.0,
    "legend.frameon": False,
    "legend.handlelength": 1.8,
    "legend.handletextpad": 0.5,
    "legend.columnspacing": 1.0,
    "legend.borderaxespad": 0.2,
    "legend.borderpad": 0.2,
    "legend.labelspacing": 0.3,
    "lines.linewidth": 1.6,
    "figure.constrained_layout.w_pad": PAD_IN,
    "figure.constrained_layout.h_pad": 0.05,
    "figure.constrained_layout.hspace": 0.02,
    "figure.constrained_layout.wspace": 0.02,
}

F = TypeVar("F", bound=Callable[..., Any])


def styled(func: F) -> F:
    """Run a figure function (or a view's method) with :data:`STYLE` in force, and only then.

    Every text the function creates -- tick labels, axis labels, legends, titles, annotations -- takes
    its size from :data:`STYLE`; the user's own rc settings are back when it returns.
    """

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        with plt.rc_context(STYLE):
            return func(*args, **kwargs)

    return wrapper  # type: ignore[return-value]


@styled
def new_axes(ax: Axes | None = None, *, figsize: tuple[float, float] = (FIGURE_WIDTH_IN, 2.6),
             **kw: Any) -> tuple[Figure, Axes]:
    """Return (figure, axes): the given axes and its figure, or a fresh single-axes figure."""
    if ax is not None:
        return ax.figure, ax  # type: ignore[return-value]
    fig, ax = plt.subplots(figsize=figsize, layout="constrained", dpi=FIGURE_DPI, **kw)
    return fig, ax


@styled
def new_figure(
    nrows: int, ncols: int, *, figsize: tuple[float, float], fig: Figure | None = None, **kw: Any
) -> tuple[Figure, Any]:
    """Return (figure, axes): a grid of axes in ``fig``, or in a fresh constrained-layout figure.

    ``figsize`` sizes the fresh figure only; a given ``fig`` keeps its size and layout. ``kw`` goes
    to ``subplots`` (``sharex``, ``squeeze``, ``height_ratios``, ...).
    """
    if fig is not None:
        return fig, fig.subplots(nrows, ncols, **kw)
    return plt.subplots(nrows, ncols, figsize=figsize, layout="constrained", dpi=FIGURE_DPI, **kw)


@styled
def fixed_margin_figure(
    figsize: tuple[float, float], *, dpi: float | None = FIGURE_DPI, **margins: float
) -> Figure:
    """A figure outside pyplot with fixed subplot margins (``Figure.subplots_adjust`` keywords).

    The widgets redraw on every slider move; Matplotlib's constrained layout would cost a large part
    of each redraw, and their panels and labels never change size, so fixed margins do the job.
    Margins given in inches (``left_in``, ``right_in``, ``bottom_in``, ``top_in``: the distance from
    that edge of the figure) are turned into figure fractions.
    """
    w, h = figsize
    for side, size, frac in (("left", w, False), ("right", w, True), ("bottom", h, False), ("top", h, True)):
        inches = margins.pop(f"{side}_in", None)
        if inches is not None:
            margins[side] = 1.0 - inches / size if frac else inches / size
    fig = Figure(figsize=figsize, dpi=dpi)
    fig.subplots_adjust(**margins)
    return fig


@styled
def figure_legend(fig: Figure, handles: list[Any], labels: list[str] | None = None, *, where: str = "lower",
                  ncols: int = 1, **kw: Any) -> Legend:
    """A legend of the whole figure, outside the panels: under them (``where="lower"``) or above.

    With constrained layout the panels make room for it; in a figure with fixed margins it sits at
    the figure's edge, in the margin the caller left for it. The entries are kept on the legend as
    ``gearlib_entries`` (handle, label) pairs (:mod:`gearlib.course_kit` filters them when
    it keeps some panels only).
    """
    if labels is None:
        labels = [h.get_label() for h in handles]
    leg = fig.legend(handles, labels, loc=f"outside {where} center", ncols=ncols, **kw)
    leg.gearlib_entries = list(zip(handles, labels))  # type: ignore[attr-defined]
    return leg


@styled
def legend_off_data(ax: Axes, handles: list[Any] | None = None, labels: list[str] | None = None, *,
                    where: str = "upper", ncols: int = 1, **kw: Any) -> Legend:
    """The legend of ``ax``'s entries, off the data: above the panels (``where="upper"``) or under them.

    In a figure with constrained layout (the figures of this package) it is the figure's legend,
    outside the panels (:func:`figure_legend`); otherwise (fixed margins, or a figure of the caller's)
    it is ``ax``'s legend, at the figure's top or bottom edge, in the margin left for it.
    """
    if handles is None:
        handles, labels = ax.get_legend_handles_labels()
    elif labels is None:
        labels = [h.get_label() for h in handles]
    fig = ax.figure
    if isinstance(fig.get_layout_engine(), ConstrainedLayoutEngine):
        return figure_legend(fig, handles, labels, where=where, ncols=ncols, **kw)  # type: ignore[arg-type]
    return ax.legend(handles, labels, loc=f"{where} center", bbox_to_anchor=(0.5, 1.0 if where == "upper" else 0.0),
                     bbox_transform=fig.transFigure, ncols=ncols, **kw)


def log_axis(ax: Axes, which: str, labels: str = "decades") -> None:
    """``ax``'s x or y axis (``which``) logarithmic, in the one style of every figure of the book.

    ``labels="decades"``: a label at each power of ten, as $10^k$; ``labels="1-2-5"``: plain numbers
    at 1, 2 and 5 times the powers of ten (for axes that span about a decade, such as natural
    frequencies in Hz). Minor ticks stay, unlabelled.
    """
    from matplotlib.ticker import FuncFormatter, LogFormatterSciNotation, LogLocator, NullFormatter

    if labels not in ("decades", "1-2-5") or which not in ("x", "y"):
        raise ValueError(f"which={which!r}, labels={labels!r}: valid are 'x' or 'y', and 'decades' or '1-2-5'")
    (ax.set_xscale if which == "x" else ax.set_yscale)("log")
    axis = ax.xaxis if which == "x" else ax.yaxis
    if labels == "decades":
        axis.set_major_locator(LogLocator(base=10.0, numticks=6))
        axis.set_major_formatter(LogFormatterSciNotation(base=10.0))
    else:
        axis.set_major_locator(LogLocator(base=10.0, subs=(1.0, 2.0, 5.0), numticks=12))
        axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    axis.set_minor_formatter(NullFormatter())
