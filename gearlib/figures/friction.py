"""Figures of the chapter "Sliding friction": arms, sliding velocity, friction force/torques, power.

All curves are on the nominal motion over whole mesh periods, with a constant reference mesh load
(by default the static load N = T_g / r_bg, see :func:`gearlib.model.mesh.static_mesh_load`). The force and torque
curves are the paper's Figs. 3a and 3b.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from numpy.typing import NDArray

from ..model.friction import (
    friction_arms,
    friction_coefficients,
    friction_force,
    friction_torques,
    sliding_velocity,
)
from ..model.geometry import gear_geometry
from ..model.mesh import contact_positions, mesh_segments, static_mesh_load, switching_times
from ..model.parameters import GearParameters, takes_model
from ..model.system import as_system, friction_power
from ._style import COLORS, FIGURE_WIDTH_IN, LABELS, figure_legend, fixed_margin_figure, new_axes, new_figure, styled

__all__ = [
    "friction_arms_figure",
    "sliding_velocity_figure",
    "friction_force_torque_figure",
    "friction_power_figure",
    "friction_summary_figure",
]

PAIR_STYLES = ({"ls": "-", "lw": 2.0}, {"ls": "--", "lw": 2.0})
#: Colours of pair 0 and pair 1 where a panel shows one quantity of both pairs.
PAIR_COLORS = (COLORS["without"], COLORS["with"])
#: Legend texts of the marks of :func:`_pitch_marks`.
DOUBLE_LABEL, PITCH_LABEL = "double contact", "pitch point $P$"
MM = 1e3


def _time(p: GearParameters, n_periods: float, n: int = 2001) -> tuple[NDArray[np.float64], float]:
    """Time grid over ``n_periods`` mesh periods that contains both sides of every switching instant."""
    if n_periods <= 0:
        raise ValueError(f"n_periods={n_periods!r} is invalid: must be > 0")
    T = as_system(p).time_base.mesh_period
    t_end = n_periods * T
    # Stop just short of the end: at a whole period the arms wrap back to the start values.
    t = np.append(np.linspace(0.0, t_end, int(n * n_periods), endpoint=False), t_end * (1.0 - 1e-9))
    # Without this the jumps would be drawn as slopes one grid step wide.
    sw = switching_times(p, n_periods * T)[1:-1]
    eps = 1e-9 * T
    t = np.unique(np.concatenate([t, sw - eps, sw + eps]))
    return t, T


def _break_at_periods(t: NDArray[np.float64], T: float, *arrays: NDArray[np.float64]) -> list[NDArray[np.float64]]:
    """Insert NaN (a gap in the line) at every whole mesh period of ``t``.

    Per-pair curves must not be joined there: at t = k T_m the pair labels move on by one (the pair
    that entered last becomes the leading one) and the line would show a jump that is only a relabelling.
    """
    k = np.arange(1, int(np.ceil(t[-1] / T)))
    idx = np.searchsorted(t, k * T)
    return [np.insert(np.asarray(a, dtype=float), idx, np.nan, axis=-1) for a in (t, *arrays)]


def _pitch_times(p: GearParameters) -> list[float]:
    """Instants in the first mesh period at which a pair rolls through the pitch point, s.

    :func:`gearlib.model.mesh.mesh_segments` splits the period at the ends of double contact and at the
    pitch-point crossings; a split where the number of pairs does not change is a pitch crossing.
    """
    segs = mesh_segments(p)
    return [s.t_start for prev, s in zip(segs[:-1], segs[1:]) if s.n_pairs == prev.n_pairs]


def _pitch_marks(ax: Axes, p: GearParameters, n_periods: float) -> None:
    """Vertical dotted lines where a pair passes the pitch point, and shading of double contact."""
    T = as_system(p).time_base.mesh_period
    first = True
    for k in range(int(np.ceil(n_periods))):
        for s in mesh_segments(p):
            if s.n_pairs == 2 and k * T + s.t_start < n_periods * T:
                ax.axvspan(k + s.t_start / T, min(k + s.t_end / T, n_periods), color=COLORS["mode"], alpha=0.2,
                           lw=0, label=DOUBLE_LABEL if first else None)
                first = False
        for i, t_pitch in enumerate(_pitch_times(p)):
            x = k + t_pitch / T
            if x <= n_periods:
                ax.axvline(x, color="k", ls=":", lw=1.0, label=PITCH_LABEL if k == 0 and i == 0 else None)
    ax.set_xlim(0.0, n_periods)


def _mark_handles() -> list[Any]:
    """Legend entries of the marks of :func:`_pitch_marks` (the same look, drawn once)."""
    return [Patch(color=COLORS["mode"], alpha=0.2, lw=0, label=DOUBLE_LABEL),
            Line2D([], [], color="k", ls=":", lw=1.0, label=PITCH_LABEL)]


def _pair_handles() -> list[Any]:
    """Legend entries "pair 0" (solid) and "pair 1" (dashed), in the pair colours."""
    return [Line2D([], [], color=PAIR_COLORS[i], label=f"pair {i}", **PAIR_STYLES[i]) for i in range(2)]


@takes_model
@styled
def friction_arms_figure(p: GearParameters, n_periods: float = 1.0, ax: Axes | None = None) -> Figure:
    """Friction arms rho_p,i and rho_g,i of the two tracked pairs over ``n_periods`` mesh periods, mm.

    Solid where the pair is in contact; the thin grey continuation is the arm of a pair not in
    contact (defined, but without load). The pitch-point arm is dotted. The legend is under the axes.
    """
    t, T = _time(p, n_periods)
    g = gear_geometry(p)
    rho_p, rho_g = friction_arms(t, p)
    _, in_contact = contact_positions(t, p)
    fig, ax = new_axes(ax, figsize=(FIGURE_WIDTH_IN, 4.4))
    x, loaded_p, loaded_g, free_p, free_g = _break_at_periods(
        t, T,
        np.where(in_contact, rho_p * MM, np.nan), np.where(in_contact, rho_g * MM, np.nan),
        np.where(in_contact, np.nan, rho_p * MM), np.where(in_contact, np.nan, rho_g * MM),
    )
    x = x / T
    for i in range(rho_p.shape[0]):
        for loaded, free, col, name in ((loaded_p, free_p, COLORS["pinion"], "p"), (loaded_g, free_g, COLORS["gear"], "g")):
            ax.plot(x, loaded[i], color=col, **PAIR_STYLES[i], label=f"$\\rho_{{{name},{i}}}$ (pair {i})")
            ax.plot(x, free[i], color="0.75", lw=0.8, ls=PAIR_STYLES[i]["ls"])
    ax.axhline(g.pitch_arm_p * MM, color=COLORS["pinion"], ls=":", lw=1.2)
    ax.axhline((g.n1n2 - g.pitch_arm_p) * MM, color=COLORS["gear"], ls=":", lw=1.2)
    _pitch_marks(ax, p, n_periods)
    ax.set_xlabel(LABELS["t_T"])
    ax.set_ylabel("friction arm $\\rho$ (mm)")
    handles = ax.get_legend_handles_labels()[0][:4]
    figure_legend(fig, handles + _mark_handles(), ncols=2)
    return fig  # type: ignore[return-value]


@takes_model
@styled
def sliding_velocity_figure(p: GearParameters, n_periods: float = 1.0, fig: Figure | None = None) -> Figure:
    """Sliding velocity V_s,i (m/s, top) and the signed friction coefficient mu_i (bottom) of each pair."""
    t, T = _time(p, n_periods)
    vs = sliding_velocity(t, p)
    mu = friction_coefficients(t, p)
    _, in_contact = contact_positions(t, p)
    fig, (a1, a2) = new_figure(2, 1, figsize=(FIGURE_WIDTH_IN, 5.4), sharex=True, fig=fig)
    x, vs, mu = _break_at_periods(t, T, vs, np.where(in_contact, mu, np.nan))
    x = x / T
    for i in range(vs.shape[0]):
        a1.plot(x, vs[i], color=PAIR_COLORS[i], **PAIR_STYLES[i], label=f"$V_{{s,{i}}}$ (pair {i})")
        a2.plot(x, mu[i], color=PAIR_COLORS[i], **PAIR_STYLES[i], label=f"$\\mu$ of pair {i}")
    a1.axhline(0.0, color="k", lw=0.6)
    a2.axhline(0.0, color="k", lw=0.6)
    for a in (a1, a2):
        _pitch_marks(a, p, n_periods)
    a1.set_ylabel("sliding velocity\n$V_s$ (m/s)")
    a2.set_ylabel("friction\ncoefficient $\\mu$ (-)")
    lim = max(p.mu0, 1e-3) * 1.3
    a2.set_ylim(-lim, lim)
    a2.set_xlabel(LABELS["t_T"])
    figure_legend(fig, _pair_handles() + _mark_handles(), ncols=2)
    return fig


@takes_model
@styled
def friction_force_torque_figure(
    p: GearParameters, n_periods: float = 1.0, mesh_force: float | None = None, fig: Figure | None = None
) -> Figure:
    """Total friction force F_f (a, N) and friction torques T_fp, T_fg (b, N m) over mesh periods.

    The paper's Figs. 3a and 3b, for a constant mesh load ``mesh_force`` (default: the static load
    T_g / r_bg), shared equally by the pairs in contact. One legend for both panels, under them.
    """
    N = static_mesh_load(p) if mesh_force is None else float(mesh_force)
    t, T = _time(p, n_periods)
    ff = friction_force(t, N, p)
    t_fp, t_fg = friction_torques(t, N, p)
    fig, (a1, a2) = new_figure(2, 1, figsize=(FIGURE_WIDTH_IN, 5.6), sharex=True, fig=fig)
    x = t / T
    f_line, = a1.plot(x, ff, color=COLORS["with"], lw=2.0, label="$F_f$ on the pinion")
    p_line, = a2.plot(x, t_fp, color=COLORS["pinion"], lw=2.0, label="$T_{fp}$ (pinion)")
    g_line, = a2.plot(x, t_fg, color=COLORS["gear"], lw=2.0, ls="--", label="$T_{fg}$ (gear)")
    for a in (a1, a2):
        a.axhline(0.0, color="k", lw=0.6)
        _pitch_marks(a, p, n_periods)
    a1.set_title(f"(a) N = {N:.0f} N, $\\mu_0$ = {p.mu0:g}")
    a2.set_title("(b) friction torques")
    a1.set_ylabel("friction force\n$F_f$ (N)")
    a2.set_ylabel("friction torque\n(N m)")
    a2.set_xlabel(LABELS["t_T"])
    figure_legend(fig, [f_line, p_line, g_line] + _mark_handles(), ["$F_f$", "$T_{fp}$", "$T_{fg}$",
                                                                     DOUBLE_LABEL, PITCH_LABEL], ncols=2)
    return fig


@takes_model
@styled
def friction_power_figure(
    p: GearParameters, n_periods: float = 1.0, mesh_force: float | None = None, ax: Axes | None = None
) -> Figure:
    """Friction power on the nominal motion, W, for the derived sign of T_fg and for Eq. (14) as printed.

    ``mesh_force`` is a constant mesh force N, N (default: the static load T_g / r_bg).
    """
    if mesh_force is not None and not (math.isfinite(mesh_force) and mesh_force > 0):
        raise ValueError(f"mesh_force={mesh_force!r} must be a positive force in N")
    N = static_mesh_load(p) if mesh_force is None else float(mesh_force)
    t, T = _time(p, n_periods)
    fig, ax = new_axes(ax, figsize=(FIGURE_WIDTH_IN, 4.6))
    x = t / T
    derived = friction_power(t, N, p.replace(friction_torque_sign="dissipative"))
    printed = friction_power(t, N, p.replace(friction_torque_sign="as-printed"))
    ax.plot(x, derived, color=COLORS["with"], lw=2.0, label="derived sign: $P_f \\leq 0$")
    ax.plot(x, printed, color=COLORS["paper"], lw=1.6, ls="--", label="Eq. (14) as printed")
    ax.fill_between(x, 0.0, printed, where=printed > 0, color=COLORS["paper"], alpha=0.3, lw=0,
                    label="printed: power fed in")
    ax.axhline(0.0, color="k", lw=0.6)
    _pitch_marks(ax, p, n_periods)
    ax.set_xlabel(LABELS["t_T"])
    ax.set_ylabel("friction power $P_f$ (W)")
    ax.set_title(f"N = {N:.0f} N, $\\mu_0$ = {p.mu0:g}")
    handles = ax.get_legend_handles_labels()[0][:3]
    figure_legend(fig, handles + _mark_handles())
    return fig  # type: ignore[return-value]


#: The widget's figure, inches: two panels with fixed margins (no legend; the chapter's figures explain
#: the marks).
_SUMMARY_FIGSIZE = (FIGURE_WIDTH_IN, 4.8)
_SUMMARY_MARGINS = {"left_in": 1.14, "right_in": 0.22, "bottom_in": 0.62, "top_in": 0.36, "hspace": 0.1}


@takes_model
@styled
def friction_summary_figure(p: GearParameters, n_periods: float = 1.0, mesh_force: float | None = None) -> Figure:
    """Friction force (top, N) and friction power for ``p.friction_torque_sign`` (bottom, W): the widget's view.

    Kept light (two panels, no legend) so that a widget redraw stays fast.
    """
    N = static_mesh_load(p) if mesh_force is None else float(mesh_force)
    t, T = _time(p, n_periods, n=801)
    ff = friction_force(t, N, p)
    pf = friction_power(t, N, p)
    # Fixed margins instead of _style's constrained layout: its layout pass is a third of a redraw.
    fig = fixed_margin_figure(_SUMMARY_FIGSIZE, **_SUMMARY_MARGINS)
    a1, a2 = fig.subplots(2, 1, sharex=True)
    x = t / T
    a1.plot(x, ff, color=COLORS["with"], lw=2.0)
    dissipative = p.friction_torque_sign == "dissipative"
    a2.plot(x, pf, color=COLORS["with"] if dissipative else COLORS["paper"], lw=2.0, ls="-" if dissipative else "--")
    for a in (a1, a2):
        a.axhline(0.0, color="k", lw=0.6)
        _pitch_marks(a, p, n_periods)
    a1.set_ylabel("friction force\n$F_f$ (N)")
    a2.set_ylabel("friction power\n$P_f$ (W)")
    a2.set_xlabel(LABELS["t_T"])
    a1.set_title(f"$\\mu_0$ = {p.mu0:g}, $T_{{fg}}$ {p.friction_torque_sign}")
    return fig
