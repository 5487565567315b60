"""Figures and tables of the chapter "The gear pair": Table 1 and a drawn meshing schematic (Fig. 1).

Drawing frame (the one of :mod:`gearlib.model.geometry` and :mod:`gearlib.model.friction`): the line of action is
the y axis, from N1 (tangent point on the pinion's base circle, at the origin) to N2; x is
perpendicular to it, pointing from the pinion's centre towards N1. Then the pinion's centre is
O1 = (-r_bp, 0), the gear's O2 = (r_bg, N1N2), and a contact point with pinion arm rho_p sits at
(0, rho_p). Everything is drawn in millimetres.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Rectangle

from ..model.geometry import gear_geometry
from ..model.mesh import contact_positions
from ..model.friction import friction_arms
from ..paper import PAPER
from ..model.design import GearDesign
from ..model.parameters import GearParameters, takes_model
from ._style import COLORS, FIGURE_WIDTH_IN, figure_legend, new_axes, new_figure, styled

__all__ = ["parameter_table", "geometry_table", "design_table", "meshing_schematic"]

MM = 1e3  # m -> mm


def _row(*cells: str) -> str:
    return "| " + " | ".join(cells) + " |"


@takes_model
def parameter_table(p: GearParameters) -> str:
    """Table 1 of the paper as a Markdown table, from the parameter set ``p``.

    Two columns per wheel are not needed: each row gives the pinion's and the gear's value. The gear
    speed is the model's (base-radius kinematics); Table 1's printed value is shown next to it, as is
    the printed contact ratio next to the derived one (for the paper's pair only:
    :attr:`GearParameters.is_paper_case`).
    """

    g = gear_geometry(p)
    lines = [
        _row("Parameter", "Pinion (driving)", "Gear (driven)"),
        _row("---", "---", "---"),
        _row("Teeth number $z$", f"{p.z_p:d}", f"{p.z_g:d}"),
        _row("Pitch radius $r$ (mm)", f"{p.r_p * MM:.1f}", f"{p.r_g * MM:.1f}"),
        _row("Mass $m$ (kg)", f"{p.m_p:.2f}", f"{p.m_g:.2f}"),
        _row(
            "Rotation speed (rpm)",
            f"{p.n_p_rpm:.1f}",
            f"{g.n_g_rpm:.1f}" + (f" (Table 1: {PAPER['gear_speed_rpm']:.1f})" if p.is_paper_case else ""),
        ),
        _row("Pressure angle $\\alpha$ (°)", f"{p.alpha_deg:.0f}", f"{p.alpha_deg:.0f}"),
        _row("Addendum $h_a$ (mm)", f"{p.h_a * MM:.2f}", f"{p.h_a * MM:.2f}"),
        _row(
            "Contact ratio $\\varepsilon$",
            f"{g.contact_ratio:.4f}" + (f" (Table 1: {g.contact_ratio_printed:.4f})" if p.is_paper_case else ""),
            "same",
        ),
        _row("Motor torque $T_p$ (N m)", f"{p.T_p:.1f}", "-"),
        _row("Load torque $T_g$ (N m)", "-", f"{p.T_g:.1f}"),
    ]
    return "\n".join(lines)


def design_table(design: GearDesign) -> str:
    """A Markdown table of what :func:`gearlib.gear_pair_from_design` derived and what stays assumed:
    input, value (SI, or as named), and where it comes from."""
    p, m = design.params, design.module
    derived = [
        ("pitch radii $r_p$, $r_g$", f"{p.r_p * MM:.2f}, {p.r_g * MM:.2f} mm", "$z m / 2$"),
        ("addendum $h_a$", f"{p.h_a * MM:.2f} mm", f"{p.h_a / m:g} module"),
        ("masses $m_p$, $m_g$", f"{p.m_p:.3f}, {p.m_g:.3f} kg", "solid discs, $\\rho \\pi r^2 b$"),
        ("load torque $T_g$", f"{p.T_g:.1f} N m", "$T_p z_g / z_p$"),
        ("stiffness per pair $k_{pair}$", f"{p.k_pair:.3g} N/m",
         "ISO 6336-1 $c_{\\gamma\\alpha} b / \\varepsilon$" if design.stiffness == "iso6336"
         else "mean potential-energy mesh $/ \\varepsilon$"),
    ]
    lines = [_row("input", "value", "from"), _row("---", "---", "---")]
    lines += [_row(a, b, c) for a, b, c in derived]
    lines += [_row(f"`{k}`", f"{getattr(p, k):.3g}", text) for k, text in design.assumptions.items()]
    return "\n".join(lines)


@takes_model
def geometry_table(p: GearParameters) -> str:
    """Derived geometry and kinematics of ``p`` as a Markdown table (lengths in mm)."""
    g = gear_geometry(p)
    lines = [
        _row("Quantity", "Symbol", "Value"),
        _row("---", "---", "---"),
        _row("Pinion base radius", "$r_{bp}$", f"{g.r_bp * MM:.3f} mm"),
        _row("Gear base radius", "$r_{bg}$", f"{g.r_bg * MM:.3f} mm"),
        _row("Pinion tip radius", "$r_{ap}$", f"{g.r_ap * MM:.3f} mm"),
        _row("Gear tip radius", "$r_{ag}$", f"{g.r_ag * MM:.3f} mm"),
        _row("Base pitch", "$p_b$", f"{g.base_pitch * MM:.3f} mm"),
        _row("Tangent-point distance", "$N_1N_2$", f"{g.n1n2 * MM:.3f} mm"),
        _row("Pinion arm at start of contact", "$AC$", f"{g.ac * MM:.3f} mm"),
        _row("Gear arm at end of contact", "$FB$", f"{g.fb * MM:.3f} mm"),
        _row("Pinion arm at the pitch point", "$\\rho_{p}(P)$", f"{g.pitch_arm_p * MM:.3f} mm"),
        _row("Path of contact", "$AB$", f"{g.path_length * MM:.3f} mm"),
        _row("Contact ratio", "$\\varepsilon$", f"{g.contact_ratio:.4f}"),
        _row("Gear-mesh frequency", "$f_m$", f"{g.gmf_hz:.1f} Hz"),
        _row("Mesh period", "$T_m$", f"{g.mesh_period * MM:.4f} ms"),
    ]
    return "\n".join(lines)


def _circle(ax: Axes, centre: tuple[float, float], radius: float, color: str, ls: str, lw: float, label: str | None) -> None:
    ax.add_patch(Circle(centre, radius, fill=False, color=color, ls=ls, lw=lw, label=label))


def _draw(ax: Axes, p: GearParameters, t: float, *, detail: bool) -> None:
    g = gear_geometry(p)
    o1 = (-g.r_bp * MM, 0.0)
    o2 = (g.r_bg * MM, g.n1n2 * MM)
    cp, cg = COLORS["pinion"], COLORS["gear"]
    for centre, r, r_b, r_a, col, name in (
        (o1, p.r_p, g.r_bp, g.r_ap, cp, "pinion"),
        (o2, p.r_g, g.r_bg, g.r_ag, cg, "gear"),
    ):
        _circle(ax, centre, r_b * MM, col, "-", 1.2, f"{name} base circle")
        _circle(ax, centre, r * MM, col, "--", 1.0, f"{name} pitch circle")
        _circle(ax, centre, r_a * MM, col, ":", 1.4, f"{name} tip circle")
        ax.plot(*centre, marker="+", color=col, ms=10)
    # Centre line and radii to the tangent points.
    ax.plot([o1[0], o2[0]], [o1[1], o2[1]], color="0.6", lw=0.8, ls="-.")
    ax.plot([o1[0], 0.0], [o1[1], 0.0], color=cp, lw=0.8)
    ax.plot([o2[0], 0.0], [o2[1], g.n1n2 * MM], color=cg, lw=0.8)
    # Line of action N1-N2 and the path of contact A-B on it.
    ax.plot([0, 0], [0, g.n1n2 * MM], color="k", lw=1.0, label="line of action $N_1N_2$")
    y_a, y_b = g.ac * MM, (g.ac + g.path_length) * MM
    ax.plot([0, 0], [y_a, y_b], color="k", lw=3.5, solid_capstyle="butt", label="path of contact $AB$")
    dx = 0.6 if detail else 2.5
    points = {
        "$N_1$": (0.0, 0.0),
        "$N_2$": (0.0, g.n1n2 * MM),
        "$A$": (0.0, y_a),
        "$B$": (0.0, y_b),
        "$P$": (0.0, g.pitch_arm_p * MM),
    }
    for name, (x, y) in points.items():
        ax.plot(x, y, "o", color="k", ms=4 if detail else 3, zorder=5)
        side = -1 if name in ("$N_2$", "$B$") else 1
        if detail:  # the overview is too small for the point names: the close-up has them
            ax.annotate(name, (x, y), xytext=(x + side * dx, y), ha="left" if side > 0 else "right", va="center")
    if not detail:
        ax.annotate("$O_1$", o1, xytext=(o1[0] + 2, o1[1] - 9))
        ax.annotate("$O_2$", o2, xytext=(o2[0] + 2, o2[1] + 2))
        # The wheels named in their colours (the legend shows the circles' line styles).
        ax.text(o1[0], o1[1] - 0.5 * g.r_bp * MM, "pinion", color=cp, ha="center", va="center")
        ax.text(o2[0], o2[1] + 0.5 * g.r_bg * MM, "gear", color=cg, ha="center", va="center")
    # Contact points of the pairs in contact at time t, with their friction arms.
    rho_p, rho_g = friction_arms(np.asarray(t, dtype=float), p)
    _, in_contact = contact_positions(np.asarray(t, dtype=float), p)
    offset = 1.3
    k = 0
    for i in range(rho_p.shape[0]):
        if not bool(in_contact[i]):
            continue
        y_c = float(rho_p[i]) * MM
        ax.plot(0.0, y_c, "o", color=COLORS["with"], ms=7 if detail else 5, zorder=6,
                label="contact point" if k == 0 else None)
        k += 1
        if not detail:
            continue
        x_p, x_g = -offset * k, offset * k
        ax.annotate("", (x_p, 0.0), (x_p, y_c), arrowprops={"arrowstyle": "<->", "color": cp, "lw": 1.2})
        ax.annotate("", (x_g, y_c), (x_g, g.n1n2 * MM), arrowprops={"arrowstyle": "<->", "color": cg, "lw": 1.2})
        ax.plot([x_p, 0.0], [y_c, y_c], color="0.5", lw=0.5, ls=":")
        ax.plot([0.0, x_g], [y_c, y_c], color="0.5", lw=0.5, ls=":")
        ax.text(x_p - 0.15, 0.5 * y_c, f"$\\rho_{{p,{i}}}$", color=cp, ha="right", va="center")
        ax.text(x_g + 0.15, 0.5 * (y_c + g.n1n2 * MM), f"$\\rho_{{g,{i}}}$", color=cg, ha="left", va="center")
    ax.set_aspect("equal")
    ax.set_xlabel("$x$ (mm), across $N_1N_2$")
    ax.set_ylabel("$y$ (mm), along $N_1N_2$")


def _detail_limits(p: GearParameters) -> tuple[tuple[float, float], tuple[float, float]]:
    g = gear_geometry(p)
    h = g.n1n2 * MM
    return (-0.42 * h, 0.42 * h), (-0.08 * h, 1.08 * h)


def _legend_handles() -> list[Line2D]:
    """The circles by line style (the wheels are named in the drawing), the line of action, the path of
    contact and the contact points."""
    ink = "0.25"
    return [Line2D([], [], color=ink, ls="-", lw=1.2, label="base circle"),
            Line2D([], [], color=ink, ls="--", lw=1.0, label="pitch circle"),
            Line2D([], [], color=ink, ls=":", lw=1.4, label="tip circle"),
            Line2D([], [], color="k", lw=1.0, label="line of action"),
            Line2D([], [], color="k", lw=3.5, solid_capstyle="butt", label="path $AB$"),
            Line2D([], [], color=COLORS["with"], marker="o", ls="none", ms=7, label="contact point")]


@takes_model
@styled
def meshing_schematic(
    p: GearParameters,
    ax: Axes | Sequence[Axes] | None = None,
    t: float = 0.0,
) -> Figure:
    """Draw the meshing of the pair (in the spirit of the paper's Fig. 1) at time ``t`` (s).

    Both wheels' base, pitch and tip circles, the line of action N1-N2, the start A and end B of
    contact, the pitch point P, and for every pair in contact at ``t`` its contact point with the
    friction arms rho_p (from N1) and rho_g (from N2).

    Parameters
    ----------
    p : GearParameters
    ax : Axes, pair of Axes, or None
        None: a new figure with the whole wheels (top) and a close-up of the path of contact (below).
        One Axes: the close-up only. Two Axes: (whole wheels, close-up).
    t : float
        Time on the nominal motion, s; t = 0 is the instant a new pair enters contact at A.
    """
    if ax is None:
        fig, axes = new_figure(2, 1, figsize=(FIGURE_WIDTH_IN, 7.8), height_ratios=[1.0, 1.45])
        overview, detail = axes
    elif isinstance(ax, Axes):
        fig, detail = new_axes(ax)
        overview = None
    else:
        overview, detail = ax
        fig = detail.figure
    (x0, x1), (y0, y1) = _detail_limits(p)
    if overview is not None:
        _draw(overview, p, t, detail=False)
        overview.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec="0.3", lw=0.8, ls="--"))
        g = gear_geometry(p)
        overview.set_xlim(-(g.r_bp + g.r_ap) * MM * 1.03, (g.r_bg + g.r_ag) * MM * 1.03)
        overview.set_ylim(-g.r_ap * MM * 1.05, (g.n1n2 + g.r_ag) * MM * 1.05)
        overview.set_title("the two wheels")
    _draw(detail, p, t, detail=True)
    detail.set_xlim(x0, x1)
    detail.set_ylim(y0, y1)
    detail.set_title(f"close-up, $t$ = {t * 1e3:.3f} ms")
    figure_legend(fig, _legend_handles(), ncols=2)
    return fig  # type: ignore[return-value]
