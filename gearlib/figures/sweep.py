"""Figures of the chapter "Beyond the paper": periodic orbit check, Floquet multipliers, order plot,
stability chart.

Every function takes results of :mod:`gearlib.solvers.periodic`, :mod:`gearlib.solvers.simulation` or
:mod:`gearlib.studies.sweep` (and an optional ``ax``/``fig``) and returns the Figure; nothing is solved here.
"""

from __future__ import annotations

from typing import Mapping, Sequence, Union

import numpy as np
from matplotlib import colors as mcolors
from matplotlib.ticker import MaxNLocator
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from ..model.equations import DOF_NAMES
from ..solvers.periodic import SteadyState
from ..solvers.simulation import TimeResponse
from ..studies.sweep import SpeedSweep, StabilityMap
from .._lazy import deprecated_alias
from ._style import COLORS, FIGURE_WIDTH_IN, LABELS, OKABE_ITO, figure_legend, legend_off_data, log_axis, new_axes, new_figure, styled

__all__ = [
    "convergence_check_figure",
    "floquet_multipliers_figure",
    "order_plot_figure",
    "stability_chart_figure",
    "DOF_LABELS",
    "PARAMETER_LABELS",
]

#: Colour of the k-th mesh order (k = 1, 2, 3, ...): Okabe-Ito.
ORDER_COLORS = tuple(OKABE_ITO[k] for k in ("blue", "vermillion", "bluish_green", "reddish_purple", "orange", "sky_blue"))
#: Line style of the k-th mesh order's curve (the orders told apart in greyscale too).
ORDER_STYLES = ("-", "--", "-.", (0, (1, 1)), (0, (5, 1, 1, 1, 1, 1)), (0, (3, 3)))

#: Acceleration labels (with units) of each degree of freedom.
DOF_LABELS = {
    "theta_p": r"$\ddot\theta_p$ (rad/s$^2$)",
    "theta_g": r"$\ddot\theta_g$ (rad/s$^2$)",
    "y_p": r"$\ddot y_p$ (m/s$^2$)",
    "y_g": r"$\ddot y_g$ (m/s$^2$)",
    "x_p": r"$\ddot x_p$ (m/s$^2$)",
    "x_g": r"$\ddot x_g$ (m/s$^2$)",
}

#: Axis labels of the parameters a stability chart is usually drawn over.
PARAMETER_LABELS = {
    "zeta_mesh": r"mesh damping ratio $\zeta_m$ (-)",
    "zeta_bearing": r"bearing damping ratio $\zeta_b$ (-)",
    "mu0": r"friction coefficient $\mu_0$ (-)",
    "k_pair": r"pair stiffness $k_{pair}$ (N/m)",
    "k_bx": r"bearing stiffness $k_{bx}$ (N/m)",
    "k_by": r"bearing stiffness $k_{by}$ (N/m)",
    "T_p": r"pinion torque $T_p$ (N m)",
    "k_fb": r"motor feedback $k_{fb}$ (N m s/rad)",
}

RPM_LABEL = r"pinion speed $n_p$ (rev/min)"

Multipliers = Union[SteadyState, ArrayLike]


def _dof_check(dof: str) -> int:
    if dof not in DOF_NAMES:
        raise ValueError(f"dof={dof!r} is not one of {', '.join(DOF_NAMES)}")
    return DOF_NAMES.index(dof)


@styled
def convergence_check_figure(ss: SteadyState, run: TimeResponse, dof: str = "y_p", fig: Figure | None = None) -> Figure:
    """Periodic orbit against a time integration started from static equilibrium.

    Top: the run's last mesh period (markers) on the periodic orbit (line). Bottom: the largest
    deviation of each period of the run from the orbit, relative to each DOF's peak (largest over the
    six DOFs, and for ``dof``), with the Floquet prediction ``C rho^n`` (rho the spectral radius)
    through the middle of the run.

    The run must use the same samples per period as ``ss`` and end on a whole mesh period.
    """
    i = _dof_check(dof)
    per = ss.t.size
    T = ss.t[1] * per if per > 1 else None
    if T is None or run.t.size < 2 or not np.isclose(run.t[1] - run.t[0], ss.t[1]):
        raise ValueError("run: its sample step must equal the steady state's (same samples_per_period)")
    n_periods = (run.t.size - 1) // per
    if n_periods < 2 or not np.isclose(run.t[-1] / T, round(run.t[-1] / T), atol=1e-6):
        raise ValueError("run: t_end must be a whole number (>= 2) of mesh periods")
    a_all = run.acceleration[:, -1 - n_periods * per:-1].reshape(6, n_periods, per)
    a_run = a_all[i]
    peak = np.maximum(np.abs(ss.acceleration).max(axis=1), 1e-300)
    dev = np.abs(a_all - ss.acceleration[:, None, :]).max(axis=2) / peak[:, None]  # (6, n_periods)
    dev_all = dev.max(axis=0)

    fig, (ax1, ax2) = new_figure(2, 1, figsize=(FIGURE_WIDTH_IN, 6.8), fig=fig)
    ax1.plot(ss.t / T, ss.acceleration[i], color=COLORS["with"], lw=1.6, label="periodic orbit")
    ax1.plot(ss.t / T, a_run[-1], "o", ms=3.5, mfc="none", color="k", label=f"time integration, period {n_periods}")
    ax1.set_xlabel(LABELS["t_T"])
    ax1.set_ylabel(DOF_LABELS[dof])
    legend_off_data(ax1, where="upper")  # the top panel's legend above it, the bottom one's under it
    n = np.arange(1, n_periods + 1)
    log_axis(ax2, "y")
    ax2.plot(n, dev_all, ".", color="k", ms=4, label="largest over the six DOFs")
    ax2.plot(n, dev[i], "-", color=COLORS["with"], lw=0.9, alpha=0.7, label=DOF_LABELS[dof].split(" (")[0])
    rho = ss.spectral_radius
    j = n_periods // 2
    ref = dev_all[j] * rho ** (n - n[j])
    ax2.plot(n, ref, "--", color=COLORS["mode"], lw=1.2,
                 label=rf"$\propto |\lambda|_{{max}}^n$, $|\lambda|_{{max}}$ = {rho:.3f}")
    ax2.set_ylim(max(0.3 * float(dev_all.min()), 1e-16), 2.0 * float(dev_all.max()))
    ax2.set_xlabel("mesh period $n$ of the run (-)")
    ax2.set_ylabel("max deviation\n/ peak $|a|$ (-)")
    legend_off_data(ax2, where="lower")
    return fig


def _wrap(label: str, width: int = 26) -> str:
    """Break a long legend label into lines at ", " (never inside a $...$ formula)."""
    if len(label) <= width:
        return label
    parts, inside, start = [], False, 0
    for i, ch in enumerate(label):
        if ch == "$":
            inside = not inside
        elif not inside and label.startswith(", ", i):
            parts.append(label[start:i + 1])
            start = i + 2
    parts.append(label[start:])
    lines = [parts[0]]
    for part in parts[1:]:
        if len(lines[-1]) + 1 + len(part) <= width:
            lines[-1] += " " + part
        else:
            lines.append(part)
    return "\n".join(lines)


def _multiplier_sets(multipliers: Multipliers | Mapping[str, Multipliers]) -> dict[str, np.ndarray]:
    if isinstance(multipliers, Mapping):
        sets = dict(multipliers)
    else:
        sets = {"": multipliers}
    out = {}
    for label, m in sets.items():
        lam = np.atleast_1d(np.asarray(m.floquet_multipliers if isinstance(m, SteadyState) else m)).astype(complex)
        if lam.ndim != 1 or lam.size == 0 or not np.all(np.isfinite(lam)):
            raise ValueError("multipliers: expected a SteadyState or a non-empty 1-D array of finite complex numbers")
        out[label] = lam
    if not out:
        raise ValueError("multipliers: empty mapping")
    return out


@styled
def floquet_multipliers_figure(
    multipliers: Multipliers | Mapping[str, Multipliers], ax: Axes | None = None
) -> Figure:
    """Floquet multipliers in the complex plane with the unit circle (stability boundary).

    ``multipliers``: a :class:`~gearlib.solvers.periodic.SteadyState`, an array of multipliers, or a dict
    label -> either of them (several parameter sets in one plot). The legend is above the plot, each
    set's label over its largest multiplier's modulus.
    """
    sets = _multiplier_sets(multipliers)
    fig, ax = new_axes(ax, figsize=(FIGURE_WIDTH_IN, 4.25))
    phi = np.linspace(0.0, 2.0 * np.pi, 361)
    ax.plot(np.cos(phi), np.sin(phi), color=COLORS["paper"], lw=1.0, label="unit circle $|\\lambda| = 1$")
    markers = ("o", "x", "s", "^", "D")
    palette = (COLORS["with"], COLORS["without"], COLORS["pinion"], COLORS["gear"], COLORS["mode"])
    r_max = 1.0
    for j, (label, lam) in enumerate(sets.items()):
        rho = float(np.abs(lam).max())
        r_max = max(r_max, rho)
        text = (f"{_wrap(label)}\n" if label else "") + rf"$|\lambda|_{{max}}$ = {rho:.4f}"
        ax.plot(lam.real, lam.imag, markers[j % len(markers)], color=palette[j % len(palette)],
                mfc="none" if j % 2 == 0 else None, ms=6, ls="none", label=text)
    lim = 1.1 * r_max
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.axhline(0.0, color="0.8", lw=0.6, zorder=0)
    ax.axvline(0.0, color="0.8", lw=0.6, zorder=0)
    ax.set_xlabel(r"Re $\lambda$ (-)")
    ax.set_ylabel(r"Im $\lambda$ (-)")
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(MaxNLocator(5, steps=[1, 2, 5, 10]))
    legend_off_data(ax, where="upper")
    return fig


def _spans(mask: np.ndarray) -> list[tuple[int, int]]:
    """Index ranges [start, stop] of the runs of True in a boolean array."""
    edges = np.diff(np.concatenate(([0], mask.astype(int), [0])))
    return list(zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1))


@styled
def order_plot_figure(
    sweep: SpeedSweep,
    resonances: Mapping[int, ArrayLike] | None = None,
    *,
    operating_rpm: float | None = None,
    dofs: Sequence[str] | None = None,
    fig: Figure | None = None,
) -> Figure:
    """Order plot: acceleration amplitude at k GMF over pinion speed, one panel per DOF (log scale).

    ``resonances``: {k: speeds (rpm)} as from :func:`gearlib.studies.sweep.resonance_speeds`; drawn as
    vertical dotted lines in the colour of order k (only those inside the speed range). The legend is
    above the panels (a ``fig`` with fixed margins must leave it room at the top).
    ``operating_rpm``: a speed to mark (e.g. the paper's 1485 rpm). Speeds where the periodic orbit is
    unstable (``sweep.stable`` False) are shaded. A DOF with no response at all (e.g. the x motion
    without friction) shows a note instead of lines.
    """
    dofs = list(sweep.amplitudes) if dofs is None else list(dofs)
    if not dofs:
        raise ValueError("dofs: no degree of freedom to draw")
    for d in dofs:
        if d not in sweep.amplitudes:
            raise ValueError(f"dofs: {d!r} is not in the sweep (it holds {', '.join(sweep.amplitudes)})")
    n = len(dofs)
    fig, axes = new_figure(n, 1, figsize=(FIGURE_WIDTH_IN, 1.9 + 2.3 * n), fig=fig, sharex=True, squeeze=False)
    axes = axes[:, 0]
    s = sweep.speeds_rpm
    lo, hi = float(s.min()), float(s.max())
    pad = 0.02 * (hi - lo) if hi > lo else max(1.0, 0.05 * lo)
    single = s.size == 1
    unstable_spans = _spans(~np.asarray(sweep.stable, dtype=bool))
    for ax, d in zip(axes, dofs):
        amp = sweep.amplitudes[d]
        for k in range(amp.shape[1]):
            a = np.where(amp[:, k] > 0, amp[:, k], np.nan)
            ax.plot(s, a, "o" if single else ORDER_STYLES[k % len(ORDER_STYLES)],
                    color=ORDER_COLORS[k % len(ORDER_COLORS)], lw=1.5, ms=5, label=f"{k + 1} × GMF")
        if not np.any(amp > 0):
            ax.text(0.5, 0.5, "no response in this direction", transform=ax.transAxes, ha="center", va="center",
                    color=COLORS["paper"])
        else:
            log_axis(ax, "y")
        for j, (i0, i1) in enumerate(unstable_spans):
            ax.axvspan(s[i0] - (pad if single else 0.0), s[i1] + (pad if single else 0.0), color="0.85", zorder=0,
                       label="unstable orbit" if j == 0 else None)
        if resonances:
            for k, speeds in resonances.items():
                for j, v in enumerate(np.atleast_1d(np.asarray(speeds, dtype=float))):
                    if lo - pad <= v <= hi + pad:
                        ax.axvline(v, color=ORDER_COLORS[(k - 1) % len(ORDER_COLORS)], ls=":", lw=1.0, alpha=0.8)
        if operating_rpm is not None:
            ax.axvline(operating_rpm, color="k", ls="--", lw=1.2, label=f"{operating_rpm:.0f} rpm")
        ax.set_ylabel("amplitude of\n" + DOF_LABELS.get(d, d))
    legend_off_data(axes[0], where="upper", ncols=2)
    axes[-1].set_xlabel(RPM_LABEL)
    axes[-1].set_xlim(lo - pad, hi + pad)
    return fig


@styled
def stability_chart_figure(
    smap: StabilityMap,
    ax: Axes | None = None,
    *,
    speed_lines: Mapping[str, float] | None = None,
    value_label: str | None = None,
) -> Figure:
    """Colour map of the spectral radius over speed and a second parameter, with the contour |lambda| = 1.

    The colour scale is centred on 1 (blue: stable, red: parametrically unstable; a diverging scale
    also readable in greyscale, light at the boundary), its bar above the chart. ``speed_lines``:
    {label: speed (rpm)} drawn as dashed vertical lines (e.g. the parametric resonance speeds
    GMF = 2 f_n / j). The legend is under the chart. The map's own operating point (its parameters'
    speed and value of the second parameter) is marked with a star where it lies on the chart.
    """
    rho = np.asarray(smap.spectral_radius, dtype=float)
    if rho.shape != (smap.values.size, smap.speeds_rpm.size) or rho.size == 0:
        raise ValueError("smap: spectral_radius must have shape (len(values), len(speeds_rpm))")
    fig, ax = new_axes(ax, figsize=(FIGURE_WIDTH_IN, 4.6))
    lo = min(float(rho.min()), 1.0 - 1e-3)
    hi = max(float(rho.max()), 1.0 + 1e-3)
    norm = mcolors.TwoSlopeNorm(vmin=lo, vcenter=1.0, vmax=hi)
    mesh = ax.pcolormesh(smap.speeds_rpm, smap.values, rho, cmap="RdBu_r", norm=norm, shading="nearest")
    cb = fig.colorbar(mesh, ax=ax, location="top", aspect=30)
    cb.set_label(r"spectral radius $|\lambda|_{max}$ (-)")
    # The bar's scale is stretched on either side of 1: ticks at its ends and at 1 only.
    cb.set_ticks([lo, 1.0, hi], labels=[f"{lo:.3g}", "1", f"{hi:.4g}"])
    unstable = smap.unstable
    if unstable.any() and min(rho.shape) >= 2:
        ax.contour(smap.speeds_rpm, smap.values, rho, levels=[1.0], colors="k", linewidths=1.4)
        ax.plot([], [], color="k", lw=1.4, label=r"$|\lambda|_{max} = 1$")
    if not unstable.any():
        ax.text(0.02, 0.95, "stable everywhere on this grid", transform=ax.transAxes, ha="left", va="top",
                bbox={"fc": "white", "alpha": 0.8, "lw": 0})
    if speed_lines:
        s_lo, s_hi = float(smap.speeds_rpm.min()), float(smap.speeds_rpm.max())
        for label, v in speed_lines.items():
            if s_lo <= v <= s_hi:
                ax.axvline(v, color=COLORS["mode"], ls="--", lw=1.2)
                ax.plot([], [], color=COLORS["mode"], ls="--", lw=1.2, label=label)  # in the legend
    here = (smap.params.n_p_rpm, getattr(smap.params, smap.name))
    if (smap.speeds_rpm.min() <= here[0] <= smap.speeds_rpm.max()
            and smap.values.min() <= here[1] <= smap.values.max()):
        ax.plot(*here, ls="none", marker="*", ms=13, color=OKABE_ITO["black"], markerfacecolor="white",
                markeredgewidth=1.4, zorder=5, clip_on=False, label="operating point")
    ax.set_xlabel(RPM_LABEL)
    # The symbol on a line of its own: the whole label is longer than the chart is high.
    ax.set_ylabel((value_label or PARAMETER_LABELS.get(smap.name, smap.name)).replace(" $", "\n$", 1))
    ax.xaxis.set_major_locator(MaxNLocator(4))
    ax.yaxis.set_major_locator(MaxNLocator(4))
    handles = ax.get_legend_handles_labels()[0]
    if handles:
        figure_legend(fig, handles)
    return fig


#: Former name of :func:`convergence_check_figure` (it shared its name with
#: :func:`gearlib.figures.response.periodic_check_figure`; removed in gearlib 0.3).
periodic_check_figure = deprecated_alias(convergence_check_figure, "gearlib.figures.sweep.periodic_check_figure")
