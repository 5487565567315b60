"""Figures of the chapter "Sliding friction": arms, sliding velocity, friction force/torques, power.

All curves are on the nominal motion over whole mesh periods, with a constant reference mesh load
(by default the static load N = T_g / r_bg, see :func:`gearlib.mesh.static_mesh_load`). The force and torque
curves are the paper's Figs. 3a and 3b.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import NDArray

from ..friction import (
    friction_arms,
    friction_coefficients,
    friction_force,
    friction_torques,
    sliding_velocity,
)
from ..geometry import gear_geometry
from ..mesh import contact_positions, mesh_segments, static_mesh_load, switching_times
from ..parameters import GearParameters
from ..system import friction_power
from ._style import COLORS, LABELS, new_axes, new_figure

__all__ = [
    "friction_arms_figure",
    "sliding_velocity_figure",
    "friction_force_torque_figure",
    "friction_power_figure",
    "friction_summary_figure",
]

PAIR_STYLES = ({"ls": "-", "lw": 2.0}, {"ls": "--", "lw": 2.0})
MM = 1e3


def _time(p: GearParameters, n_periods: float, n: int = 2001) -> tuple[NDArray[np.float64], float]:
    """Time grid over ``n_periods`` mesh periods that contains both sides of every switching instant."""
    if n_periods <= 0:
        raise ValueError(f"n_periods={n_periods!r} is invalid: must be > 0")
    T = gear_geometry(p).mesh_period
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

    :func:`gearlib.mesh.mesh_segments` splits the period at the ends of double contact and at the
    pitch-point crossings; a split where the number of pairs does not change is a pitch crossing.
    """
    segs = mesh_segments(p)
    return [s.t_start for prev, s in zip(segs[:-1], segs[1:]) if s.n_pairs == prev.n_pairs]


def _pitch_marks(ax: Axes, p: GearParameters, n_periods: float) -> None:
    """Vertical dotted lines where a pair passes the pitch point, and shading of double contact."""
    T = gear_geometry(p).mesh_period
    first = True
    for k in range(int(np.ceil(n_periods))):
        for s in mesh_segments(p):
            if s.n_pairs == 2 and k * T + s.t_start < n_periods * T:
                ax.axvspan(k + s.t_start / T, min(k + s.t_end / T, n_periods), color=COLORS["mode"], alpha=0.12,
                           lw=0, label="two pairs in contact" if first else None)
                first = False
        for i, t_pitch in enumerate(_pitch_times(p)):
            x = k + t_pitch / T
            if x <= n_periods:
                ax.axvline(x, color="k", ls=":", lw=0.9, label="pitch point $P$" if k == 0 and i == 0 else None)
    ax.set_xlim(0.0, n_periods)


def friction_arms_figure(p: GearParameters, n_periods: float = 1.0, ax: Axes | None = None) -> Figure:
    """Friction arms rho_p,i and rho_g,i of the two tracked pairs over ``n_periods`` mesh periods, mm.

    Solid where the pair is in contact; the thin grey continuation is the arm of a pair not in
    contact (defined, but without load). The pitch-point arm is dotted.
    """
    t, T = _time(p, n_periods)
    g = gear_geometry(p)
    rho_p, rho_g = friction_arms(t, p)
    _, in_contact = contact_positions(t, p)
    fig, ax = new_axes(ax, figsize=(7.0, 3.6))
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
    ax.axhline(g.pitch_arm_p * MM, color=COLORS["pinion"], ls=":", lw=1.0)
    ax.axhline((g.n1n2 - g.pitch_arm_p) * MM, color=COLORS["gear"], ls=":", lw=1.0)
    ax.text(0.65 * n_periods, g.pitch_arm_p * MM, "$\\rho_p$ at $P$", ha="center", va="bottom", fontsize=8,
            color=COLORS["pinion"])
    ax.text(0.65 * n_periods, (g.n1n2 - g.pitch_arm_p) * MM, "$\\rho_g$ at $P$", ha="center", va="top", fontsize=8,
            color=COLORS["gear"])
    _pitch_marks(ax, p, n_periods)
    ax.set_xlabel(LABELS["t_T"])
    ax.set_ylabel("friction arm $\\rho$ (mm)")
    ax.legend(fontsize=8, ncols=3, loc="upper center", bbox_to_anchor=(0.5, -0.22), frameon=False)
    return fig  # type: ignore[return-value]


def sliding_velocity_figure(p: GearParameters, n_periods: float = 1.0, fig: Figure | None = None) -> Figure:
    """Sliding velocity V_s,i (m/s, top) and the signed friction coefficient mu_i (bottom) of each pair."""
    t, T = _time(p, n_periods)
    vs = sliding_velocity(t, p)
    mu = friction_coefficients(t, p)
    _, in_contact = contact_positions(t, p)
    fig, (a1, a2) = new_figure(2, 1, figsize=(7.0, 5.0), sharex=True, fig=fig)
    x, vs, mu = _break_at_periods(t, T, vs, np.where(in_contact, mu, np.nan))
    x = x / T
    for i in range(vs.shape[0]):
        col = COLORS["without"] if i == 0 else COLORS["with"]
        a1.plot(x, vs[i], color=col, **PAIR_STYLES[i], label=f"$V_{{s,{i}}}$ (pair {i})")
        a2.plot(x, mu[i], color=col, **PAIR_STYLES[i], label=f"$\\mu$ of pair {i}")
    a1.axhline(0.0, color="k", lw=0.6)
    a2.axhline(0.0, color="k", lw=0.6)
    for a in (a1, a2):
        _pitch_marks(a, p, n_periods)
    a1.set_ylabel("sliding velocity $V_s$ (m/s)")
    a2.set_ylabel("friction coefficient $\\mu$ (-)")
    lim = max(p.mu0, 1e-3) * 1.3
    a2.set_ylim(-lim, lim)
    a2.set_xlabel(LABELS["t_T"])
    a1.legend(fontsize=8, loc="upper left")
    a2.legend(fontsize=8, loc="upper left")
    return fig


def friction_force_torque_figure(
    p: GearParameters, n_periods: float = 1.0, mesh_force: float | None = None, fig: Figure | None = None
) -> Figure:
    """Total friction force F_f (a, N) and friction torques T_fp, T_fg (b, N m) over mesh periods.

    The paper's Figs. 3a and 3b, for a constant mesh load ``mesh_force`` (default: the static load
    T_g / r_bg), shared equally by the pairs in contact.
    """
    N = static_mesh_load(p) if mesh_force is None else float(mesh_force)
    t, T = _time(p, n_periods)
    ff = friction_force(t, N, p)
    t_fp, t_fg = friction_torques(t, N, p)
    fig, (a1, a2) = new_figure(2, 1, figsize=(7.0, 5.2), sharex=True, fig=fig)
    x = t / T
    a1.plot(x, ff, color=COLORS["with"], lw=2.0, label="$F_f$ on the pinion")
    a2.plot(x, t_fp, color=COLORS["pinion"], lw=2.0, label="$T_{fp}$ (pinion)")
    a2.plot(x, t_fg, color=COLORS["gear"], lw=2.0, ls="--", label="$T_{fg}$ (gear)")
    for a in (a1, a2):
        a.axhline(0.0, color="k", lw=0.6)
        _pitch_marks(a, p, n_periods)
    a1.set_title(f"(a) friction force, mesh load N = {N:.0f} N, μ0 = {p.mu0:g}", fontsize=10)
    a2.set_title("(b) friction torques", fontsize=10)
    a1.set_ylabel("friction force $F_f$ (N)")
    a2.set_ylabel("friction torque (N m)")
    a2.set_xlabel(LABELS["t_T"])
    a1.legend(fontsize=8, loc="upper left")
    a2.legend(fontsize=8, loc="upper left")
    return fig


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
    fig, ax = new_axes(ax, figsize=(7.0, 3.4))
    x = t / T
    derived = friction_power(t, N, p.replace(friction_torque_sign="dissipative"))
    printed = friction_power(t, N, p.replace(friction_torque_sign="as-printed"))
    ax.plot(x, derived, color=COLORS["with"], lw=2.0, label="derived sign (dissipative): $P_f \\leq 0$")
    ax.plot(x, printed, color=COLORS["paper"], lw=1.6, ls="--", label="Eq. (14) as printed")
    ax.fill_between(x, 0.0, printed, where=printed > 0, color=COLORS["paper"], alpha=0.25, lw=0,
                    label="printed sign: friction feeds power in")
    ax.axhline(0.0, color="k", lw=0.6)
    _pitch_marks(ax, p, n_periods)
    ax.set_xlabel(LABELS["t_T"])
    ax.set_ylabel("friction power $P_f$ (W)")
    ax.set_title(f"mesh load N = {N:.0f} N, μ0 = {p.mu0:g}", fontsize=10)
    ax.legend(fontsize=8, loc="lower left")
    return fig  # type: ignore[return-value]


def friction_summary_figure(p: GearParameters, n_periods: float = 1.0, mesh_force: float | None = None) -> Figure:
    """Friction force (top, N) and friction power for ``p.friction_torque_sign`` (bottom, W): the widget's view.

    Kept light (two panels, no legend) so that a widget redraw stays fast.
    """
    N = static_mesh_load(p) if mesh_force is None else float(mesh_force)
    t, T = _time(p, n_periods, n=801)
    ff = friction_force(t, N, p)
    pf = friction_power(t, N, p)
    # Fixed margins instead of _style's constrained layout: its layout pass is a third of a redraw.
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.0, 4.6), sharex=True,
                                 gridspec_kw={"left": 0.12, "right": 0.98, "bottom": 0.11, "top": 0.93,
                                              "hspace": 0.08})
    x = t / T
    a1.plot(x, ff, color=COLORS["with"], lw=2.0)
    a2.plot(x, pf, color=COLORS["with"] if p.friction_torque_sign == "dissipative" else COLORS["paper"], lw=2.0)
    for a in (a1, a2):
        a.axhline(0.0, color="k", lw=0.6)
        _pitch_marks(a, p, n_periods)
    a1.set_ylabel("friction force $F_f$ (N)")
    a2.set_ylabel("friction power $P_f$ (W)")
    a2.set_xlabel(LABELS["t_T"])
    a1.set_title(f"mesh load N = {N:.0f} N, μ0 = {p.mu0:g}, sign of T_fg: {p.friction_torque_sign}", fontsize=10)
    return fig
