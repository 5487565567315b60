"""Figures of the chapter on the equations of motion: the 6-DOF model drawn, and the friction power.

:func:`six_dof_schematic` draws the lumped model of the paper's Fig. 4 (after Mohammed & Rantatalo
2016) in the sign conventions of :mod:`gearlib.model.friction` and :mod:`gearlib.model.equations`: the line of
action is the y axis (from N1 to N2, drawn upwards), x is perpendicular to it (from the pinion's
centre towards N1), each wheel's angle is positive in its own sense of rotation (the pinion
counter-clockwise, the gear clockwise, so that both move the contact point towards +y).
The wheels are drawn to scale from the default geometry; springs and dampers are symbolic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Arc, Circle, FancyArrowPatch, Polygon
from numpy.typing import ArrayLike

from ..model.geometry import gear_geometry
from ..model.parameters import GearParameters, takes_model
from ._style import COLORS, FIGURE_WIDTH_IN, new_axes, styled

__all__ = ["six_dof_schematic"]

_INK = "#222222"


def _unit(p0: np.ndarray, p1: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    d = p1 - p0
    length = float(np.hypot(*d))
    u = d / length
    return u, np.array([-u[1], u[0]]), length


def _spring(ax: Axes, p0: ArrayLike, p1: ArrayLike, *, width: float, coils: int = 5, lw: float = 1.2) -> None:
    """Zig-zag spring from p0 to p1 (straight leads of 20 % at each end)."""
    a, b = np.asarray(p0, float), np.asarray(p1, float)
    u, n, length = _unit(a, b)
    lead = 0.2 * length
    s = np.linspace(lead, length - lead, 2 * coils + 1)
    offs = np.zeros_like(s)
    offs[1:-1:2], offs[2:-1:2] = width / 2, -width / 2
    pts = [a] + [a + si * u + oi * n for si, oi in zip(s, offs)] + [b]
    xy = np.array(pts)
    ax.plot(xy[:, 0], xy[:, 1], color=_INK, lw=lw, solid_joinstyle="miter", zorder=4)


def _damper(ax: Axes, p0: ArrayLike, p1: ArrayLike, *, width: float, lw: float = 1.2) -> None:
    """Dashpot from p0 to p1: a cup fixed to p1 and a piston rod from p0."""
    a, b = np.asarray(p0, float), np.asarray(p1, float)
    u, n, length = _unit(a, b)
    cup_open, cup_close = a + 0.40 * length * u, a + 0.75 * length * u
    h = width / 2
    cup = np.array([cup_open + h * n, cup_close + h * n, cup_close - h * n, cup_open - h * n])
    ax.plot(cup[:, 0], cup[:, 1], color=_INK, lw=lw, zorder=4)
    ax.plot(*np.array([cup_close, b]).T, color=_INK, lw=lw, zorder=4)
    piston = a + 0.55 * length * u
    ax.plot(*np.array([a, piston]).T, color=_INK, lw=lw, zorder=4)
    ax.plot(*np.array([piston + 0.8 * h * n, piston - 0.8 * h * n]).T, color=_INK, lw=2 * lw, zorder=4)


def _spring_damper(ax: Axes, p0: ArrayLike, p1: ArrayLike, *, gap: float, width: float,
                   k_label: str, c_label: str, fontsize: float | None = None, label_at: float = 0.5) -> None:
    """A spring and a dashpot in parallel between p0 and p1, labelled on their outer sides.

    Each label is aligned away from its element (right-aligned left of a vertical one, above or below a
    horizontal one), so that it never covers the drawing, whatever its length at 12 pt.
    """
    a, b = np.asarray(p0, float), np.asarray(p1, float)
    u, n, length = _unit(a, b)
    for side, draw, label in ((+1, _spring, k_label), (-1, _damper, c_label)):
        off = side * gap * n
        ax.plot(*np.array([a, a + off]).T, color=_INK, lw=1.2, zorder=4)
        ax.plot(*np.array([b, b + off]).T, color=_INK, lw=1.2, zorder=4)
        draw(ax, a + off, b + off, width=width)
        out = side * n  # from the element outwards
        at = a + label_at * length * u + off + 0.9 * width * out
        if abs(out[0]) > abs(out[1]):
            ha, va = ("left" if out[0] > 0 else "right"), "center"
        else:
            ha, va = "center", ("bottom" if out[1] > 0 else "top")
        ax.text(*at, label, ha=ha, va=va, fontsize=fontsize, color=_INK, zorder=6)


def _ground(ax: Axes, centre: ArrayLike, normal: ArrayLike, *, size: float) -> None:
    """A hatched ground block whose face (through ``centre``) faces along ``normal``."""
    c, nrm = np.asarray(centre, float), np.asarray(normal, float)
    nrm = nrm / np.hypot(*nrm)
    tang = np.array([-nrm[1], nrm[0]])
    depth = 0.18 * size
    quad = np.array([c + tang * size / 2, c - tang * size / 2, c - tang * size / 2 - nrm * depth,
                     c + tang * size / 2 - nrm * depth])
    ax.add_patch(Polygon(quad, closed=True, facecolor="none", edgecolor=_INK, hatch="////", lw=0, zorder=3))
    ax.plot(*np.array([c + tang * size / 2, c - tang * size / 2]).T, color=_INK, lw=1.6, zorder=4)


def _arrow(ax: Axes, start: ArrayLike, end: ArrayLike, *, color: str = _INK, lw: float = 1.5, **kw: object) -> None:
    ax.add_patch(FancyArrowPatch(tuple(start), tuple(end), arrowstyle="-|>", mutation_scale=12,
                                 color=color, lw=lw, zorder=7, shrinkA=0, shrinkB=0, **kw))


def _rotation_arrow(ax: Axes, centre: np.ndarray, radius: float, start_deg: float, span_deg: float,
                    label: str, *, color: str, label_radius: float) -> None:
    """Curved arrow on a circle; positive span is counter-clockwise."""
    lo, hi = sorted((start_deg, start_deg + span_deg))
    ax.add_patch(Arc(tuple(centre), 2 * radius, 2 * radius, theta1=lo, theta2=hi, color=color, lw=1.6, zorder=7))
    end = math.radians(start_deg + span_deg)
    tip = centre + radius * np.array([math.cos(end), math.sin(end)])
    sgn = 1.0 if span_deg > 0 else -1.0
    tangent = sgn * np.array([-math.sin(end), math.cos(end)])
    _arrow(ax, tip - 0.25 * radius * tangent, tip + 0.02 * radius * tangent, color=color)
    mid = math.radians(start_deg + 0.5 * span_deg)
    ax.text(*(centre + label_radius * np.array([math.cos(mid), math.sin(mid)])), label, color=color, ha="center", va="center", zorder=8)


#: Drawn length of a bearing's spring-damper.
_REACH = 0.75


@dataclass(frozen=True)
class _Drawing:
    """Points of the schematic, in drawing units (the pinion's base radius is 1)."""

    O_p: np.ndarray
    O_g: np.ndarray
    rp: float
    rg: float
    n1: np.ndarray
    n2: np.ndarray
    contact: np.ndarray

    @classmethod
    def of(cls, radius_ratio: float, pitch_fraction: float, length: float = 3.0) -> _Drawing:
        """Base radii 1 and ``radius_ratio``; N1N2 drawn ``length`` long (longer than it is), with the
        pitch point P at ``pitch_fraction`` of it from N1."""
        n1, n2 = np.array([0.0, -0.5 * length]), np.array([0.0, 0.5 * length])
        return cls(O_p=n1 + np.array([-1.0, 0.0]), O_g=n2 + np.array([radius_ratio, 0.0]), rp=1.0, rg=radius_ratio,
                   n1=n1, n2=n2, contact=n1 + np.array([0.0, length * pitch_fraction]))


def _draw_wheels(ax: Axes, d: _Drawing) -> None:
    """The two wheels, their centres and names (beside the wheels, where the drawing leaves room)."""
    O_p, O_g, rp, rg = d.O_p, d.O_g, d.rp, d.rg
    for O, r, col in ((O_p, rp, COLORS["pinion"]), (O_g, rg, COLORS["gear"])):
        ax.add_patch(Circle(tuple(O), r, facecolor=col, alpha=0.15, edgecolor=col, lw=1.5, zorder=1))
        ax.add_patch(Circle(tuple(O), 0.05, color=_INK, zorder=8))
    ax.text(O_p[0] - 0.55, d.n1[1] + 1.9, "pinion\n$m_p,\\ I_p$", ha="center", va="center",
            color=COLORS["pinion"], zorder=8)
    ax.text(O_g[0] + 0.95, d.n2[1] - 2.2, "gear\n$m_g,\\ I_g$", ha="center", va="center",
            color=COLORS["gear"], zorder=8)


def _draw_line_of_action(ax: Axes, d: _Drawing) -> None:
    """The line of action N1N2, tangent to both base circles, and the base radii."""
    O_p, O_g, n1, n2 = d.O_p, d.O_g, d.n1, d.n2
    ax.plot([0, 0], [n1[1] - 0.35, n2[1] + 0.35], color=COLORS["paper"], lw=0.9, ls="-.", zorder=2)
    ax.plot(*np.array([O_p, n1]).T, color=COLORS["pinion"], lw=0.9, zorder=2)
    ax.plot(*np.array([O_g, n2]).T, color=COLORS["gear"], lw=0.9, zorder=2)
    ax.text(*(n1 + np.array([-0.3, 0.04])), "$r_{bp}$", ha="center", va="bottom")
    ax.text(*(0.5 * (O_g + n2) + np.array([-0.08, 0.04])), "$r_{bg}$", ha="center", va="bottom")
    for pt, lab, dx in ((n1, "$N_1$", 0.08), (n2, "$N_2$", -0.08)):
        ax.plot(*pt, "o", color=_INK, ms=3.5, zorder=8)
        ax.text(pt[0] + dx, pt[1], lab, ha="left" if dx > 0 else "right", va="center", zorder=8)


def _draw_mesh_and_friction(ax: Axes, d: _Drawing) -> None:
    """The mesh spring and damper, the mesh force on each wheel and the friction force on the pinion."""
    n1, n2, contact = d.n1, d.n2, d.contact
    # Mesh spring and damper along the line of action, labelled between the wheels.
    below_p = (contact[1] - 0.45 - n1[1]) / (n2[1] - n1[1])
    _spring_damper(ax, n1, n2, gap=0.13, width=0.12, k_label="$K_m(t)$", c_label="$C_m(t)$", label_at=below_p)
    # Mesh force: on the pinion towards -y, on the gear towards +y.
    _arrow(ax, n1, n1 + np.array([0.0, -0.45]), color=COLORS["without"], lw=2.0)
    ax.text(n1[0] + 0.08, n1[1] - 0.4, "$N$", color=COLORS["without"], ha="left", va="center")
    _arrow(ax, n2, n2 + np.array([0.0, 0.45]), color=COLORS["without"], lw=2.0)
    ax.text(n2[0] - 0.08, n2[1] + 0.4, "$N$", color=COLORS["without"], ha="right", va="center")
    # Friction force on the pinion at the contact point, along +x for mu > 0 (mu = mu0 sgn V_s).
    ax.plot(*contact, "o", color=COLORS["with"], ms=5, zorder=9)
    _arrow(ax, contact, contact + np.array([0.75, 0.0]), color=COLORS["with"], lw=2.2)
    ax.text(contact[0] + 0.8, contact[1], "$F_f = \\mu N$", color=COLORS["with"], ha="left", va="center", zorder=9)
    ax.text(contact[0] - 0.24, contact[1], "$P$", ha="right", va="center", zorder=9)


def _draw_bearings(ax: Axes, d: _Drawing) -> None:
    """Bearings: x to the side walls, y to the floor (pinion) and the ceiling (gear)."""
    O_p, O_g, rp, rg = d.O_p, d.O_g, d.rp, d.rg
    reach = _REACH
    for O, r, side, name in ((O_p, rp, -1.0, "p"), (O_g, rg, +1.0, "g")):
        wall_x = O + np.array([side * (r + reach), 0.0])
        edge_x = O + np.array([side * r, 0.0])
        _spring_damper(ax, wall_x, edge_x, gap=0.13, width=0.12, k_label=f"$k_{{x{name}}}$",
                       c_label=f"$c_{{x{name}}}$")
        _ground(ax, wall_x, (-side, 0.0), size=0.6)
        wall_y = O + np.array([0.0, side * (r + reach)])
        edge_y = O + np.array([0.0, side * r])
        _spring_damper(ax, wall_y, edge_y, gap=0.13, width=0.12, k_label=f"$k_{{y{name}}}$",
                       c_label=f"$c_{{y{name}}}$")
        _ground(ax, wall_y, (0.0, -side), size=0.6)


def _draw_coordinates(ax: Axes, d: _Drawing) -> None:
    """Coordinates: translations of the centres, rotations about them."""
    O_p, O_g = d.O_p, d.O_g
    arm = 0.42
    for O, name, col in ((O_p, "p", COLORS["pinion"]), (O_g, "g", COLORS["gear"])):
        _arrow(ax, O, O + np.array([arm, 0.0]), color=col)
        ax.text(O[0] + arm + 0.03, O[1] - 0.05, f"$x_{name}$", color=col, ha="left", va="top")
        _arrow(ax, O, O + np.array([0.0, arm]), color=col)
        ax.text(O[0] + 0.06, O[1] + arm + 0.02, f"$y_{name}$", color=col, ha="left", va="bottom")
    # The label inside the arc at 12 pt would cross it: it goes between the arc and the rim.
    _rotation_arrow(ax, O_p, 0.5, 200.0, 60.0, "$\\theta_p,\\ T_p$", color=COLORS["pinion"], label_radius=0.8)
    _rotation_arrow(ax, O_g, 0.55, 300.0, -60.0, "$\\theta_g,\\ T_g$", color=COLORS["gear"], label_radius=0.32)


@takes_model
@styled
def six_dof_schematic(ax: Axes | None = None, p: GearParameters | None = None) -> Figure:
    """Draw the 6-DOF spur-gear model (the paper's Fig. 4) with the book's sign conventions.

    Two wheels (pinion left, driving; gear right, driven) on spring-damper bearings in x and y, the
    mesh spring K_m(t) and damper C_m(t) along the line of action N1N2, the friction force F_f on the
    pinion along x at the contact point, the mesh force N, the torques and the six coordinates
    theta_p, theta_g, x_p, y_p, x_g, y_g. A schematic: the base circles keep the ratio r_bg / r_bp of
    ``p`` (default parameters if None) but the line of action is drawn longer than it is. No title and
    no legend: the chapter's caption states the conventions.
    """
    p = GearParameters() if p is None else p
    g = gear_geometry(p)
    fig, ax = new_axes(ax, figsize=(FIGURE_WIDTH_IN, 4.3))
    d = _Drawing.of(g.r_bg / g.r_bp, g.r_bp / (g.r_bp + g.r_bg))
    for draw in (_draw_wheels, _draw_line_of_action, _draw_mesh_and_friction, _draw_bearings, _draw_coordinates):
        draw(ax, d)
    O_p, O_g, rp, rg, reach = d.O_p, d.O_g, d.rp, d.rg, _REACH
    ax.set_aspect("equal")
    # Room beyond the side walls for their hatched blocks (depth 0.18 of their size, 0.11 here).
    ax.set_xlim(O_p[0] - rp - reach - 0.3, O_g[0] + rg + reach + 0.3)
    ax.set_ylim(O_p[1] - rp - reach - 0.15, O_g[1] + rg + reach + 0.15)
    ax.set_axis_off()
    return fig
