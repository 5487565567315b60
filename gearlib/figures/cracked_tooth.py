"""Figures of the chapter "A cracked tooth": the tooth-pair stiffness, the cracked mesh, the signal over
a revolution, its sidebands and the condition indicators against crack depth.

Each figure draws results computed elsewhere (:mod:`gearlib.studies.cracked_tooth`, :mod:`gearlib.solvers.revolution`,
:mod:`gearlib.model.tooth_stiffness`); nothing of the model is computed here.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from ..studies.cracked_tooth import CrackedMesh, CrackSweep
from ..model.geometry import gear_geometry
from ..solvers.revolution import RevolutionSteadyState
from ..model.iso6336 import iso6336_single_pair_stiffness
from ._style import (
    CASE_STYLES, COLORS, FIGURE_WIDTH_IN, LABELS, OKABE_ITO, figure_legend, legend_off_data, new_axes, new_figure,
    styled,
)

__all__ = [
    "pair_stiffness_figure", "cracked_mesh_stiffness_figure", "revolution_signal_figure",
    "sideband_figure", "crack_indicator_figure", "crack_difference_figure",
]

#: Colours of successive crack depths (Okabe-Ito; with the line styles readable in greyscale).
DEPTH_COLORS = (OKABE_ITO["vermillion"], OKABE_ITO["reddish_purple"], OKABE_ITO["black"], OKABE_ITO["orange"])
#: Line styles of successive crack depths.
DEPTH_STYLES = ("--", "-.", ":", (0, (5, 1)))
#: Acceleration labels of the degrees of freedom.
_ACC = {"y_p": LABELS["a_y"], "x_p": LABELS["a_x"]}


def _acc_label(dof: str) -> str:
    return _ACC.get(dof, f"{dof} (m/s$^2$)")


@styled
def pair_stiffness_figure(meshes: Sequence[CrackedMesh], n_points: int = 200) -> Figure:
    """Single-pair stiffness along the path of contact for a healthy and cracked pinion teeth.

    ``meshes`` share their parameters; the first is drawn healthy, every mesh's cracked tooth in
    turn. The ISO 6336-1 single-pair stiffness c' b of the same (scaled) tooth is the dashed line.
    The legend is under the plot.
    """
    if not meshes:
        raise ValueError("meshes must be a non-empty sequence of CrackedMesh (gearlib.studies.cracked_tooth.cracked_mesh)")
    p = meshes[0].mesh.params
    g = gear_geometry(p)
    rho = np.linspace(g.ac, g.ac + g.path_length, n_points)
    x_mm = (rho - g.ac) * 1e3
    fig, ax = new_figure(1, 1, figsize=(FIGURE_WIDTH_IN, 4.8))
    ax.plot(x_mm, meshes[0].pair_stiffness(rho) / 1e6, color=COLORS["without"], lw=2.2, label="healthy")
    for i, m in enumerate(m for m in meshes if m.crack.depth > 0):
        ax.plot(x_mm, m.pair_stiffness(rho, cracked=True) / 1e6, color=DEPTH_COLORS[i % len(DEPTH_COLORS)],
                ls=DEPTH_STYLES[i % len(DEPTH_STYLES)], lw=1.8, label=f"crack {m.crack.depth * 1e3:.2f} mm")
    iso = iso6336_single_pair_stiffness(p, meshes[0].tooth) * meshes[0].stiffness_scale
    ax.axhline(iso / 1e6, color=COLORS["paper"], ls="--", lw=1.2, label="ISO 6336-1 $c'b$")
    ax.axvline((g.pitch_arm_p - g.ac) * 1e3, color=COLORS["paper"], lw=0.8)
    ax.annotate("$P$", ((g.pitch_arm_p - g.ac) * 1e3, 0.0), xycoords=("data", "axes fraction"), xytext=(3, 3),
                textcoords="offset points")
    ax.set_xlabel(r"position from $A$ along $AB$ (mm)")
    ax.set_ylabel(r"pair stiffness $k$ (MN/m)")
    figure_legend(fig, ax.get_legend_handles_labels()[0])
    return fig


@styled
def cracked_mesh_stiffness_figure(healthy: CrackedMesh, cracked: CrackedMesh, n_periods: int = 4,
                                  samples_per_period: int = 200) -> Figure:
    """Mesh stiffness K_m over the first ``n_periods`` mesh periods of a revolution, healthy and cracked
    (the cracked tooth enters at t = 0), with the paper's constant-pair wave for reference."""
    from ..model.mesh import mesh_stiffness

    p = healthy.mesh.params
    T = healthy.mesh.time_base.mesh_period
    t = (np.arange(n_periods * samples_per_period) + 0.5) * T / samples_per_period
    fig, ax = new_figure(1, 1, figsize=(FIGURE_WIDTH_IN, 4.0))
    ax.plot(t / T, mesh_stiffness(t, p) / 1e6, color=COLORS["paper"], lw=1.2, ls=":", label=r"paper: $n\,k_{pair}$")
    ax.plot(t / T, healthy.mesh.coefficients(t).K_m / 1e6, color=COLORS["without"], lw=2.2, label="healthy")
    ax.plot(t / T, cracked.mesh.coefficients(t).K_m / 1e6, color=COLORS["with"], lw=1.6, ls="--",
            label=f"crack {cracked.crack.depth * 1e3:.2f} mm")
    ax.set_xlabel(LABELS["t_T"])
    ax.set_ylabel(r"mesh stiffness $K_m$ (MN/m)")
    figure_legend(fig, ax.get_legend_handles_labels()[0])
    return fig


@styled
def revolution_signal_figure(healthy: RevolutionSteadyState, cracked: RevolutionSteadyState, dof: str = "y_p",
                             window: float = 6.0) -> Figure:
    """Where the crack shows in a DOF's steady acceleration. Top: healthy and cracked over the first
    ``window`` mesh periods of the revolution (over a whole revolution the 58 periods' lines merge
    into a band); middle: their difference over the same periods, the burst; bottom: the difference
    over the whole revolution, the burst ringing down once a revolution, the window marked. Shaded:
    the mesh periods the crack changes (those of the cracked mesh whose class is not the one most of
    its periods share)."""
    if not 0.0 < window <= healthy.params.z_p:
        raise ValueError(f"window={window!r} is invalid: mesh periods in (0, {healthy.params.z_p}]")
    t0, a0 = healthy.revolution_series(dof)
    t1, a1 = cracked.revolution_series(dof)
    T = healthy.time_base.mesh_period
    x0, x1 = t0 / T, t1 / T
    fig, (top, middle, bottom) = new_figure(3, 1, figsize=(FIGURE_WIDTH_IN, 7.6))
    kinds = list(cracked.mesh.period_class)
    usual = max(set(kinds), key=kinds.count)  # the healthy periods' class: most periods are healthy
    changed = [j for j, k in enumerate(kinds) if k != usual]
    for ax in (top, middle, bottom):
        for j in changed:
            ax.axvspan(j, j + 1, color=COLORS["paper"], alpha=0.18, lw=0)
    near = x1 <= window
    top.plot(x0[x0 <= window], a0[x0 <= window], color=COLORS["without"], lw=1.4, label="healthy")
    top.plot(x1[near], a1[near], color=COLORS["with"], lw=1.2, ls=CASE_STYLES["with"], label="cracked")
    top.set_ylabel(_acc_label(dof))
    legend_off_data(top, where="upper", ncols=2)
    difference = a1 - a0
    middle.plot(x1[near], difference[near], color="black", lw=1.2)
    for ax in (top, middle):
        ax.set_xlim(0.0, window)
        ax.set_xlabel(LABELS["t_T"])
    middle.set_ylabel("cracked $-$ healthy\n(m/s$^2$)")
    bottom.plot(x1, difference, color="black", lw=1.0)
    bottom.axvline(window, color=COLORS["paper"], ls=":", lw=1.2)
    bottom.set_xlim(0.0, x1[-1])
    bottom.set_ylabel("cracked $-$ healthy\n(m/s$^2$)")
    bottom.set_xlabel(LABELS["t_T"])
    return fig


@styled
def sideband_figure(healthy: RevolutionSteadyState, cracked: RevolutionSteadyState, dof: str = "y_p",
                    harmonics: int = 3, width: int = 8) -> Figure:
    """Shaft-order amplitudes within ``width`` orders of the first ``harmonics`` mesh harmonics, healthy
    and cracked (stems), one panel per harmonic, stacked; each harmonic's frequency in its title, the
    order's in Hz under the axis."""
    z = healthy.params.z_p
    tb = healthy.time_base
    fig, axes = new_figure(harmonics, 1, figsize=(FIGURE_WIDTH_IN, 1.0 + 1.85 * harmonics), sharex=True, sharey=True,
                           squeeze=False)
    for k, ax in zip(range(1, harmonics + 1), axes[:, 0]):
        orders = np.arange(k * z - width, k * z + width + 1)
        for res, color, shift, label in ((healthy, COLORS["without"], -0.15, "healthy"),
                                         (cracked, COLORS["with"], 0.15, "cracked")):
            amp = res.shaft_order_amplitudes(dof)[orders - 1]
            ax.vlines(orders - k * z + shift, 0, amp, color=color, lw=2.0, label=label)
        ax.set_yscale("symlog", linthresh=1.0)
        ax.set_title(f"{k}$\\times$GMF = {k * tb.gmf_hz:.0f} Hz")
        ax.set_ylabel("amplitude\n(m/s$^2$)")
    axes[-1, 0].set_xlabel(f"shaft order from $k\\times$GMF\n(1 order = {tb.pinion_shaft_hz:.2f} Hz)")
    legend_off_data(axes[0, 0], where="upper", ncols=2)
    return fig


@styled
def crack_indicator_figure(sweep: CrackSweep, names: Sequence[str] = ("rms", "kurtosis", "fm4", "sideband_index")) -> Figure:
    """Condition indicators against crack depth, one panel each (stacked), a line per friction coefficient."""
    titles = {"rms": "RMS (m/s$^2$)", "peak": "peak (m/s$^2$)", "crest_factor": "crest factor",
              "kurtosis": "kurtosis", "fm4": "FM4", "sideband_index": "sideband index (m/s$^2$)"}
    n = len(names)
    fig, axes = new_figure(n, 1, figsize=(FIGURE_WIDTH_IN, 1.2 + 1.75 * n), sharex=True, squeeze=False)
    styles = ((COLORS["without"], "-", "o"), (COLORS["with"], "--", "s"), ("black", ":", "^"))
    for ax, name in zip(axes[:, 0], names):
        values = sweep.values(name)
        for row, mu, (color, ls, marker) in zip(values, sweep.mu0, styles):
            ax.plot(sweep.depths * 1e3, row, color=color, ls=ls, marker=marker, ms=4, label=f"$\\mu_0$ = {mu:g}")
        ax.set_title(titles[name])
    axes[-1, 0].set_xlabel("crack depth $q$ (mm)")
    legend_off_data(axes[0, 0], where="upper", ncols=3)
    return fig


@styled
def crack_difference_figure(healthy: RevolutionSteadyState, cracked: RevolutionSteadyState, dof: str = "y_p") -> Figure:
    """What the crack adds to the signal over a revolution, and its FM4 and
    sideband index next to the healthy gear's (from :meth:`RevolutionSteadyState.indicators`)."""
    t, a0 = healthy.revolution_series(dof)
    _, a1 = cracked.revolution_series(dof)
    T = healthy.time_base.mesh_period
    ind = cracked.indicators(dof)
    fig, ax = new_axes(figsize=(FIGURE_WIDTH_IN, 3.4))
    ax.plot(t / T, a1 - a0, color=COLORS["with"], lw=1.0)
    ax.set_xlabel(LABELS["t_T"])
    ax.set_ylabel("$\\ddot y_p$: cracked $-$\nhealthy (m/s$^2$)")
    # Two lines: one would be wider than the column at 12 pt.
    ax.set_title(f"FM4 {ind.fm4:.1f}, RMS {ind.rms:.0f} m/s$^2$\nsideband index {ind.sideband_index:.2f} m/s$^2$")
    return fig
