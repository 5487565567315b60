"""Figures of the chapters "Time response" and "Spectra" (the paper's Figs. 7-11).

Every function takes results of the solvers -- a :class:`gearlib.solvers.simulation.TimeResponse` from
:func:`gearlib.solvers.simulation.simulate` or a :class:`gearlib.solvers.periodic.SteadyState` from
:func:`gearlib.solvers.periodic.periodic_steady_state` -- and returns a Matplotlib ``Figure``. A steady
state is one mesh period long; it is repeated to show several periods. From a time response, the
steady-state part is its last whole mesh periods (:meth:`TimeResponse.steady_window`).

Accelerations are in m/s^2 (the paper gives no unit; see the chapter "Time response").
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ..model.equations import DOF_NAMES
from ..solvers.periodic import SteadyState
from ..solvers.simulation import TimeResponse
from matplotlib.lines import Line2D

from ._response_parts import (
    MS,
    Result,
    _amplitude_label,
    _case,
    _case_grid,
    _case_title,
    _check_dofs,
    _check_orders,
    _check_periods,
    _check_result,
    _dof_label,
    _headroom,
    _panel_grid,
    _paper_band,
    _paper_handles,
    _paper_case,
    _paper_value,
)
from ._style import COLORS, FIGURE_WIDTH_IN, LABELS, figure_legend, new_axes, new_figure, styled

__all__ = [
    "time_response_figure",
    "transient_figure",
    "periodic_check_figure",
    "spectrum_figure",
    "harmonic_bars_figure",
    "message_figure",
]


@styled
def time_response_figure(
    without: Result,
    with_: Result,
    n_periods: int = 5,
    *,
    dofs: Sequence[str] = ("y_p", "x_p"),
    paper: bool | None = None,
    fig: Figure | None = None,
) -> Figure:
    """Paper Figs. 7 and 8: steady-state pinion accelerations without and with friction.

    One column of panels over ``n_periods`` mesh periods: for each dof, without friction and then
    with it, the two sharing their vertical scale. Each panel notes the peak (and the paper's). With
    ``paper=True`` the paper's reported amplitudes are drawn as grey lines at +/- the value (dotted for
    Y with friction, where the paper gives only a lower bound, "more than twice"); the default, None,
    draws them when both results are of the paper's pair (:attr:`GearParameters.is_paper_case`). The widgets draw
    both cases in one panel instead: :class:`gearlib.figures.response_views.TimeResponseView`.
    """
    cases = (_check_result(without, "without"), _check_result(with_, "with_"))
    paper = _paper_case(cases) if paper is None else paper
    n_periods, dofs = _check_periods(n_periods), _check_dofs(dofs)
    fig, axes = _case_grid(fig, len(dofs))
    drawn: dict[bool, list[Axes]] = {}
    for row, dof in enumerate(dofs):
        top = 0.0
        for col, res in enumerate(cases):
            case = _case(res)
            ax = axes[row, col]
            t, a = res.steady_series(dof, n_periods)
            peak = res.peak_of(dof, n_periods=n_periods)
            ax.plot(t * MS, a, color=COLORS[case], lw=1.2, label=f"this model: peak {peak:.0f}")
            top = max(top, peak, float(np.max(np.abs(a), initial=0.0)))
            band = _paper_band(case, dof) if paper else None
            note = f"peak {peak:.0f}"
            if band is not None:
                value, bound = band
                drawn.setdefault(bound, []).append(ax)
                top = max(top, value)
                for sign in (1.0, -1.0):
                    ax.axhline(sign * value, color=COLORS["paper"], ls=":" if bound else "--", lw=1.2 if bound else 1.0,
                               label=f"paper: {'more than ' if bound else ''}{value:.0f}" if sign > 0 else None)
                note += f" (paper {'> ' if bound else ''}{value:.0f})"
            ax.axhline(0.0, color="0.8", lw=0.6, zorder=0)
            ax.text(0.02, 0.96, note, transform=ax.transAxes, ha="left", va="top")
            ax.set_title(_case_title(res))
            ax.set_ylabel(_dof_label(dof))
        _headroom(axes[row], top if top > 0.0 else 1.0)
    axes[-1, -1].set_xlabel(LABELS["t_ms"])
    if drawn:
        figure_legend(fig, _paper_handles(drawn))
    return fig


@styled
def transient_figure(
    run: TimeResponse,
    steady: SteadyState | None = None,
    *,
    dofs: Sequence[str] = ("y_p", "x_p"),
    fig: Figure | None = None,
) -> Figure:
    """The whole time integration from the static equilibrium: the transient dies out.

    With ``steady`` (the periodic solution of the same parameters) its peak is drawn at +/- the
    value, the band the response settles into. The legend is under the panels.
    """
    if not isinstance(run, TimeResponse):
        raise ValueError(f"run must be a TimeResponse, got {type(run).__name__}")
    if steady is not None and not isinstance(steady, SteadyState):
        raise ValueError(f"steady must be a SteadyState or None, got {type(steady).__name__}")
    dofs = _check_dofs(dofs)
    fig, axes = _panel_grid(fig, len(dofs), sharex=True)
    for row, dof in enumerate(dofs):
        ax = axes[row, 0]
        ax.plot(run.t * MS, run.acceleration[DOF_NAMES.index(dof)], color=COLORS[_case(run)], lw=0.8,
                label=f"time integration ({run.method})")
        if steady is not None:
            pk = steady.peak_of(dof)
            for sign in (1.0, -1.0):
                ax.axhline(sign * pk, color="k", ls="--", lw=1.0,
                           label="steady-state peak" if sign > 0 else None)
        ax.set_ylabel(_dof_label(dof))
    axes[0, 0].set_title(_case_title(run))
    axes[-1, 0].set_xlabel(LABELS["t_ms"])
    axes[-1, 0].set_xlim(0.0, run.t[-1] * MS)
    figure_legend(fig, axes[0, 0].get_legend_handles_labels()[0])
    return fig


@styled
def periodic_check_figure(
    run: TimeResponse,
    steady: SteadyState,
    n_periods: int = 2,
    *,
    dofs: Sequence[str] = ("y_p", "x_p"),
    fig: Figure | None = None,
) -> Figure:
    """Last ``n_periods`` of a time integration (line) with the periodic solution on top (markers).

    Both are drawn in the run's absolute time; the periodic solution is repeated period after period.
    """
    if not isinstance(run, TimeResponse) or not isinstance(steady, SteadyState):
        raise ValueError("periodic_check_figure needs a TimeResponse and a SteadyState")
    n_periods, dofs = _check_periods(n_periods), _check_dofs(dofs)
    T = run.time_base.mesh_period
    sl = run.steady_window(n_periods)
    t_run = run.t[sl.start:sl.stop + 1]
    k0 = math.floor(t_run[0] / T + 1e-9)
    k1 = math.ceil(t_run[-1] / T - 1e-9)
    fig, axes = _panel_grid(fig, len(dofs), sharex=True)
    for row, dof in enumerate(dofs):
        ax = axes[row, 0]
        i = DOF_NAMES.index(dof)
        ax.plot(t_run * MS, run.acceleration[i, sl.start:sl.stop + 1], color=COLORS[_case(run)], lw=1.4,
                label=f"time integration ({run.method})")
        t_ss = (steady.t[None, :] + T * np.arange(k0, k1 + 1)[:, None]).ravel()
        a_ss = np.tile(steady.acceleration[i], k1 - k0 + 1)
        keep = (t_ss >= t_run[0] - 1e-12) & (t_ss <= t_run[-1] + 1e-12)
        ax.plot(t_ss[keep] * MS, a_ss[keep], "o", ms=3.2, mfc="none", mec="k", mew=0.8,
                label="periodic solver")
        ax.set_ylabel(_dof_label(dof))
    axes[0, 0].set_title(_case_title(run))
    axes[-1, 0].set_xlabel(LABELS["t_ms"])
    figure_legend(fig, axes[0, 0].get_legend_handles_labels()[0])
    return fig


# --- frequency domain ----------------------------------------------------------------------------
@styled
def spectrum_figure(
    without: Result,
    with_: Result,
    *,
    exact: tuple[SteadyState, SteadyState] | None = None,
    n_periods: int = 20,
    orders: int = 10,
    f_max_hz: float | None = None,
    dofs: Sequence[str] = ("y_p", "x_p"),
    fig: Figure | None = None,
) -> Figure:
    """Paper Figs. 9 and 10: single-sided amplitude spectra of the steady-state pinion accelerations.

    A :class:`TimeResponse` is transformed over its last ``n_periods`` mesh periods (no window
    function); a :class:`SteadyState` gives its exact harmonic lines at k GMF, k = 1..``orders``.
    ``exact`` (periodic solutions without and with friction) adds the exact amplitudes as markers on
    top of FFT spectra. The frequency axis ends at ``f_max_hz`` (default ``orders + 0.5`` GMF).
    One column of panels: for each dof, without and then with friction. The widgets draw both cases
    in one panel instead: :class:`gearlib.figures.response_views.SpectrumView`.
    """
    cases = (_check_result(without, "without"), _check_result(with_, "with_"))
    n_periods, dofs, orders = _check_periods(n_periods), _check_dofs(dofs), _check_orders(orders)
    if exact is not None and (len(exact) != 2 or not all(isinstance(s, SteadyState) for s in exact)):
        raise ValueError("exact must be a pair (SteadyState without friction, SteadyState with friction)")
    gmf = cases[0].time_base.gmf_hz
    f_max = (orders + 0.5) * gmf if f_max_hz is None else float(f_max_hz)
    if not (math.isfinite(f_max) and f_max > 0):
        raise ValueError(f"f_max_hz={f_max_hz!r} is out of range: valid range is (0, inf) Hz")
    fig, axes = _case_grid(fig, len(dofs))
    handles: dict[str, Any] = {}
    for col, res in enumerate(cases):
        case = _case(res)
        for row, dof in enumerate(dofs):
            ax = axes[row, col]
            f, amp = res.spectrum_lines(dof, orders, n_periods=n_periods)
            keep = f <= f_max
            label = (f"FFT, last {n_periods} mesh periods" if not res.exact else "periodic solver, exact lines")
            ax.vlines(f[keep], 0.0, amp[keep], color=COLORS[case], lw=1.6, label=label)
            handles.setdefault(label, Line2D([], [], color="0.3", lw=1.6, label=label))
            if exact is not None:
                fe, ae = exact[col].spectrum_lines(dof, orders, n_periods=n_periods)
                ke = fe <= f_max
                ax.plot(fe[ke], ae[ke], "o", ms=5, mfc="none", mec="k", mew=0.9, label="periodic solver (exact)")
                handles.setdefault("exact", Line2D([], [], ls="none", marker="o", ms=5, mfc="none", mec="k", mew=0.9,
                                                   label="periodic solver (exact)"))
            ax.set_title(_case_title(res))
            ax.set_ylabel(_amplitude_label(dof))
    for ax in axes[:, 0]:
        ax.set_ylim(bottom=0.0)  # after all lines are drawn: the shared top keeps the pair's largest line
    axes[-1, -1].set_xlabel(LABELS["f_hz"])
    axes[0, 0].set_xlim(0.0, f_max)
    figure_legend(fig, list(handles.values()))
    return fig


@styled
def harmonic_bars_figure(
    without: Result,
    with_: Result,
    *,
    orders: int = 3,
    paper: bool | None = None,
    n_periods: int = 20,
    dofs: Sequence[str] = ("y_p", "x_p"),
    fig: Figure | None = None,
) -> Figure:
    """Paper Fig. 11: amplitudes at 1, 2, 3 x GMF of the pinion's Y (top) and X (bottom) acceleration.

    Bars for this model without and with friction (exact harmonics from a :class:`SteadyState`, or
    the FFT of a :class:`TimeResponse`'s steady window) and, with ``paper=True``, the paper's values
    (hatched, for the orders it reports); the default, None, draws them when both results are of the
    paper's pair (:attr:`GearParameters.is_paper_case`). The legend is under the panels.
    """
    cases = (_check_result(without, "without"), _check_result(with_, "with_"))
    paper = _paper_case(cases) if paper is None else paper
    dofs, orders = _check_dofs(dofs), _check_orders(orders)
    gmf = cases[0].time_base.gmf_hz
    fig, axes = new_figure(len(dofs), 1, figsize=(FIGURE_WIDTH_IN, 2.7 * len(dofs) + (1.6 if paper else 1.0)),
                           fig=fig, squeeze=False)
    axes = axes[:, 0]
    k = np.arange(1, orders + 1)
    n_bars = 4 if paper else 2
    width = 0.9 / n_bars  # as wide as they go: the rotated labels need the room
    for ax, dof in zip(axes, dofs):
        bars = []
        for res in cases:
            case = _case(res)
            bars.append((f"ours, $\\mu_0$ = {res.params.mu0:g}", res.harmonic_amplitudes(dof, orders, n_periods=n_periods),
                         {"color": COLORS[case]}))
        if paper:
            for case in ("without", "with"):
                ref = _paper_value(case, dof)
                vals = np.full(orders, np.nan)
                if ref is not None:
                    n = min(orders, len(ref["harmonics"]))
                    vals[:n] = ref["harmonics"][:n]
                bars.append((f"paper, {case} friction", vals, {"facecolor": "white", "edgecolor": COLORS[case],
                                                               "hatch": "///", "linewidth": 1.0}))
        for b, (label, vals, style) in enumerate(bars):
            x = k - 0.45 + width * (b + 0.5)
            rects = ax.bar(x, np.nan_to_num(vals), width, label=label, **style)
            ax.bar_label(rects, labels=["" if np.isnan(v) else f"{v:.0f}" for v in vals], padding=2, rotation=90)
        ax.set_xticks(k, [f"{kk}×GMF" for kk in k])
        ax.set_ylabel(_amplitude_label(dof))
        ax.margins(y=0.42)  # room for the rotated bar labels
        ax.set_ylim(bottom=0.0)
    axes[-1].set_xlabel(f"GMF = {gmf:.0f} Hz")
    figure_legend(fig, axes[0].get_legend_handles_labels()[0], ncols=2 if not paper else 1)
    return fig


# --- a figure that says why there is no figure ---------------------------------------------------
@styled
def message_figure(message: str, *, ax: Axes | None = None) -> Figure:
    """A small text-only figure (used by the widgets when no steady state exists)."""
    fig, ax = new_axes(ax, figsize=(FIGURE_WIDTH_IN, 1.6))
    ax.set_axis_off()
    ax.text(0.5, 0.5, message, ha="center", va="center", wrap=True, color=COLORS["with"], transform=ax.transAxes)
    return fig
