"""Shared look of the book's figures (one place for colours, sizes and axis labels)."""

from __future__ import annotations

from typing import Any

# No backend is forced here: Matplotlib picks a headless one where there is no display, and a
# notebook keeps its inline backend.
import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.figure import Figure

#: Colours used consistently across chapters.
COLORS = {
    "without": "#1f77b4",  # without friction
    "with": "#d62728",  # with friction
    "pinion": "#2ca02c",
    "gear": "#9467bd",
    "paper": "#7f7f7f",
    "mode": "#ff7f0e",
}
#: Axis labels with units, in the paper's symbols.
LABELS = {
    "t_ms": "time $t$ (ms)",
    "t_T": "time $t/T_m$ (mesh periods)",
    "f_hz": "frequency $f$ (Hz)",
    "K_m": "mesh stiffness $K_m$ (N/m)",
    "a_y": r"pinion acceleration $\ddot y_p$ (m/s$^2$)",
    "a_x": r"pinion acceleration $\ddot x_p$ (m/s$^2$)",
}


def new_axes(ax: Axes | None = None, *, figsize: tuple[float, float] = (7.0, 3.2), **kw: Any) -> tuple[Figure, Axes]:
    """Return (figure, axes): the given axes and its figure, or a fresh single-axes figure."""
    if ax is not None:
        return ax.figure, ax  # type: ignore[return-value]
    fig, ax = plt.subplots(figsize=figsize, layout="constrained", **kw)
    return fig, ax


def new_figure(
    nrows: int, ncols: int, *, figsize: tuple[float, float], fig: Figure | None = None, **kw: Any
) -> tuple[Figure, Any]:
    """Return (figure, axes): a grid of axes in ``fig``, or in a fresh constrained-layout figure.

    ``figsize`` sizes the fresh figure only; a given ``fig`` keeps its size and layout. ``kw`` goes
    to ``subplots`` (``sharex``, ``squeeze``, ``width_ratios``, ...).
    """
    if fig is not None:
        return fig, fig.subplots(nrows, ncols, **kw)
    return plt.subplots(nrows, ncols, figsize=figsize, layout="constrained", **kw)


def fixed_margin_figure(
    figsize: tuple[float, float], *, dpi: float | None = None, **margins: float
) -> Figure:
    """A figure outside pyplot with fixed subplot margins (``Figure.subplots_adjust`` keywords).

    The widgets redraw on every slider move; Matplotlib's constrained layout would cost a large part
    of each redraw, and their panels and labels never change size, so fixed margins do the job.
    """
    fig = Figure(figsize=figsize, dpi=dpi)
    fig.subplots_adjust(**margins)
    return fig
