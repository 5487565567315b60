"""Views of the widgets of "Time response" and "Spectra": figures built once, then updated in place.

A widget redraws on every slider move. Building a fresh two-panel Matplotlib figure each time costs
about half as much as rendering it; a view keeps its axes, labels and artists and replaces only what new
results change (the data, colours, titles, legend and axis limits). ``view.update(without, with_)``
returns the same figure every time, and it shows what a view built afresh for those results would
show (``tests/test_figures_response.py`` checks this pixel for pixel, from every one of several
parameter sets to every other).

Both cases share one panel per dof (the book's own figures, :func:`~gearlib.figures.response.time_response_figure`
and :func:`~gearlib.figures.response.spectrum_figure`, give each its own panel), told apart by colour and
line style; the labels that change on every update are plain Unicode, not mathtext, which is slow to
lay out. The figures are as wide as a phone's column allows at 100 dpi, with the legend under the panels.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..solvers.periodic import SteadyState
from ._style import CASE_STYLES, COLORS, FIGURE_WIDTH_IN, fixed_margin_figure, styled
from ._response_parts import (
    _PLAIN,
    MS,
    Result,
    _amplitude_label,
    _case,
    _case_title,
    _check_dofs,
    _check_orders,
    _check_periods,
    _check_result,
    _dof_label,
    _paper_band,
)

__all__ = ["TimeResponseView", "SpectrumView"]

#: Height of a panel and of the legend band under the time/frequency axis, inches.
_PANEL_IN, _LEGEND_IN = 1.7, 0.85


def _stacked_panels(n_rows: int, title_lines: int) -> tuple[Figure, list]:
    """One column of panels sharing the time/frequency axis, fixed margins, its own Agg canvas.

    ``title_lines``: lines of each panel's title (room is kept above every panel). The canvas is
    attached once so that every ``savefig`` reuses it and its renderer.
    """
    title_in = 0.08 + 0.2 * title_lines
    gap_in = 0.12 + title_in
    bottom_in = 0.52 + _LEGEND_IN
    height = title_in + n_rows * _PANEL_IN + (n_rows - 1) * gap_in + bottom_in
    fig = fixed_margin_figure((FIGURE_WIDTH_IN, height), left_in=1.04, right_in=0.14, bottom_in=bottom_in,
                              top_in=title_in, hspace=gap_in / _PANEL_IN)
    FigureCanvasAgg(fig)
    return fig, list(fig.subplots(n_rows, 1, sharex=True, squeeze=False)[:, 0])


def _legend(fig: Figure, ax, *args) -> None:
    """The legend of ``ax``, in the band at the bottom of the figure (off the data)."""
    ax.legend(*args, loc="lower center", bbox_to_anchor=(0.5, 0.0), bbox_transform=fig.transFigure)


class TimeResponseView:
    """Steady-state accelerations without and with friction, both in one panel per dof.

    Parameters
    ----------
    n_periods : int
        Mesh periods shown (>= 1).
    dofs : sequence of str
        Degrees of freedom, one panel each (names of :data:`gearlib.model.equations.DOF_NAMES`).
    paper : bool
        Draw the paper's reported peaks as grey lines at +/- the value (dotted where the paper gives
        only a lower bound).

    Each panel's title gives both peaks (m/s^2; rad/s^2 for a rotation), one line per case, next to
    the paper's values.
    """

    @styled
    def __init__(self, n_periods: int = 3, *, dofs: Sequence[str] = ("y_p", "x_p"), paper: bool = True) -> None:
        self.n_periods, self.dofs, self.paper = _check_periods(n_periods), _check_dofs(dofs), bool(paper)
        self.fig, self.axes = _stacked_panels(len(self.dofs), title_lines=2)
        pos, width = self.axes[0].get_position(), float(self.fig.get_size_inches()[0])
        self._title_x = (0.1 / width - pos.x0) / pos.width  # axes fraction of 0.1 in from the figure's edge
        self._curves: list[list[Line2D]] = []
        self._bands: list[list[tuple[Line2D, Line2D]]] = []  # per panel, per case: the +/- paper lines
        for ax, dof in zip(self.axes, self.dofs):
            self._curves.append([ax.plot([], [], lw=1.2)[0] for _ in range(2)])
            self._bands.append([(ax.axhline(0.0, color=COLORS["paper"], lw=1.0),
                                 ax.axhline(0.0, color=COLORS["paper"], lw=1.0)) for _ in range(2)])
            ax.set_ylabel(_dof_label(dof, plain=True))
        self.axes[-1].set_xlabel(_PLAIN["t_ms"])

    @styled
    def update(self, without: Result, with_: Result) -> Figure:
        """Show ``without`` (mu0 = 0) and ``with_`` (friction); returns the view's figure.

        Each is a :class:`~gearlib.solvers.periodic.SteadyState` (one period, repeated) or a
        :class:`~gearlib.solvers.simulation.TimeResponse` (its last ``n_periods`` mesh periods).
        """
        cases = (_check_result(without, "without"), _check_result(with_, "with_"))
        paper_handle = None
        for ax, dof, curves, bands in zip(self.axes, self.dofs, self._curves, self._bands):
            summary = []
            for res, curve, (upper, lower) in zip(cases, curves, bands):
                case = _case(res)
                t, a = res.steady_series(dof, self.n_periods)
                curve.set_data(t * MS, a)
                curve.set_color(COLORS[case])
                curve.set_linestyle(CASE_STYLES[case])
                band = _paper_band(case, dof) if self.paper and res.params.is_paper_case else None
                for sign, line in ((1.0, upper), (-1.0, lower)):
                    line.set_visible(band is not None)
                    if band is not None:
                        line.set_ydata([sign * band[0]] * 2)
                        line.set_linestyle(":" if band[1] else "--")
                paper_text = ""
                if band is not None:
                    if ax is self.axes[0] and paper_handle is None:  # the legend sits in the first panel
                        paper_handle = upper
                    paper_text = f" (paper {'> ' if band[1] else ''}{band[0]:.0f})"
                summary.append(f"peak {case}: {res.peak_of(dof, n_periods=self.n_periods):.0f}{paper_text}")
            # An explicit y turns off Matplotlib's automatic title placement (a tight-bbox pass per draw);
            # left-aligned from the figure's left edge, as the lines are longer than the panel is wide.
            ax.set_title("\n".join(summary), y=1.0, x=self._title_x, ha="left")
            ax.relim(visible_only=True)
        for ax in self.axes:  # after every relim: the panels share their time axis
            ax.autoscale_view()
        handles = list(self._curves[0]) + ([paper_handle] if paper_handle is not None else [])
        labels = [_case_title(res) for res in cases] + ["paper's amplitude"]
        _legend(self.fig, self.axes[0], handles, labels[:len(handles)])
        return self.fig


class SpectrumView:
    """Exact mesh-harmonic lines of two steady states, without and with friction, in one panel per dof.

    Parameters
    ----------
    orders : int
        Harmonics shown, k GMF for k = 1..``orders`` (>= 1); the frequency axis ends at
        ``orders + 0.5`` GMF.
    dofs : sequence of str
        Degrees of freedom, one panel each.

    The two cases' lines sit side by side, moved by -/+ 0.06 GMF so that both show.
    """

    @styled
    def __init__(self, orders: int = 6, *, dofs: Sequence[str] = ("y_p", "x_p")) -> None:
        self.orders, self.dofs = _check_orders(orders), _check_dofs(dofs)
        self.fig, self.axes = _stacked_panels(len(self.dofs), title_lines=0)
        self._lines: list[list[LineCollection]] = []
        for ax, dof in zip(self.axes, self.dofs):
            pair = [LineCollection([], lw=1.6) for _ in range(2)]
            for coll in pair:
                ax.add_collection(coll, autolim=False)  # limits are set from the amplitudes in update()
            self._lines.append(pair)
            ax.set_ylabel(_amplitude_label(dof))
        self.axes[-1].set_xlabel(_PLAIN["f_hz"])

    @styled
    def update(self, without: SteadyState, with_: SteadyState) -> Figure:
        """Show the harmonics of ``without`` (mu0 = 0) and ``with_``; returns the view's figure."""
        cases = (without, with_)
        for name, res in zip(("without", "with_"), cases):
            if not isinstance(res, SteadyState):
                raise ValueError(f"{name} must be a SteadyState (exact harmonics), got {type(res).__name__}")
        gmf = without.time_base.gmf_hz
        for ax, dof, pair in zip(self.axes, self.dofs, self._lines):
            top = 0.0
            for col, (res, coll) in enumerate(zip(cases, pair)):
                f, amp = res.spectrum_lines(dof, self.orders, n_periods=1)
                f = f + (col - 0.5) * 0.12 * gmf
                coll.set_segments([np.array([[fk, 0.0], [fk, ak]]) for fk, ak in zip(f, amp)])
                coll.set_color(COLORS[_case(res)])
                coll.set_label(_case_title(res))
                top = max(top, float(np.max(amp, initial=0.0)))
            # 5 % headroom, as autoscaling would give; an all-zero panel (X without friction) keeps a unit scale.
            ax.set_ylim(0.0, 1.05 * top if top > 0.0 else 1.0)
        self.axes[0].set_xlim(0.0, (self.orders + 0.5) * gmf)
        _legend(self.fig, self.axes[0])
        return self.fig
