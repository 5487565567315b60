"""What the response figures and the widgets' views share: checks of their arguments, labels, the
paper's values as bands, the panel grid (one home for both :mod:`gearlib.figures.response` and
:mod:`gearlib.figures.response_views`)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from numpy.typing import NDArray

from ..model.equations import DOF_NAMES
from ..paper import PAPER
from ..solvers.response import Response
from ._style import COLORS, FIGURE_WIDTH_IN, LABELS, new_figure

Result = Response  # a SteadyState or a TimeResponse (gearlib.solvers.response.Response)
MS = 1e3  # s -> ms
_DOF_LABEL = {"y_p": LABELS["a_y"], "x_p": LABELS["a_x"]}
_DOF_SHORT = {"y_p": "Y", "x_p": "X"}
#: Acceleration symbols of the degrees of freedom (mathtext).
_DOF_MATH = {"theta_p": r"$\ddot\theta_p$", "theta_g": r"$\ddot\theta_g$", "y_p": r"$\ddot y_p$", "y_g": r"$\ddot y_g$",
             "x_p": r"$\ddot x_p$", "x_g": r"$\ddot x_g$"}
# Plain-Unicode labels for the widgets' views (response_views): mathtext costs a
# noticeable part of every redraw.
_PLAIN = {"t_ms": "time t (ms)", "f_hz": "frequency f (Hz)",
          "y_p": "ÿₚ (m/s²)", "x_p": "ẍₚ (m/s²)"}


# --- small helpers (presentation only) ----------------------------------------------------------
def _check_result(result: object, name: str) -> Result:
    if not isinstance(result, Response):
        raise ValueError(f"{name} must be a SteadyState or a TimeResponse, got {type(result).__name__}")
    return result


def _check_dofs(dofs: Sequence[str]) -> tuple[str, ...]:
    dofs = tuple(dofs)
    bad = [d for d in dofs if d not in DOF_NAMES]
    if not dofs or bad:
        raise ValueError(f"dofs={dofs!r} is invalid: valid names are {', '.join(DOF_NAMES)}")
    return dofs


def _check_periods(n_periods: int) -> int:
    if not isinstance(n_periods, (int, np.integer)) or isinstance(n_periods, bool) or n_periods < 1:
        raise ValueError(f"n_periods={n_periods!r} is invalid: must be an integer >= 1")
    return int(n_periods)


def _check_orders(orders: int) -> int:
    if not isinstance(orders, (int, np.integer)) or isinstance(orders, bool) or orders < 1:
        raise ValueError(f"orders={orders!r} is invalid: must be an integer >= 1")
    return int(orders)


def _acceleration_unit(dof: str) -> str:
    return "rad/s²" if dof.startswith("theta") else "m/s²"


def _amplitude_label(dof: str) -> str:
    """Two lines (a y label must fit a panel about 1.7 in high at 12 pt)."""
    unit = "rad/s$^2$" if dof.startswith("theta") else "m/s$^2$"
    return f"amplitude of\n{_DOF_MATH.get(dof, dof)} ({unit})"


def _dof_label(dof: str, plain: bool = False) -> str:
    unit = _acceleration_unit(dof)
    if plain:
        return _PLAIN.get(dof, f"acceleration of {dof} ({unit})")
    return _DOF_LABEL.get(dof, f"{_DOF_MATH.get(dof, dof)} ({'rad' if dof.startswith('theta') else 'm'}/s$^2$)")


def _case(result: Result) -> str:
    """Colour key and title of a result: "without" for mu0 = 0, else "with"."""
    return "without" if result.params.mu0 == 0.0 else "with"


def _case_title(result: Result) -> str:
    mu0 = result.params.mu0
    # Plain Unicode, not mathtext: these strings change with the widget's slider and mathtext parsing is
    # slow.
    return "without friction (μ₀ = 0)" if mu0 == 0.0 else f"with friction (μ₀ = {mu0:g})"


def _paper_case(results: Sequence[Result]) -> bool:
    """Whether the paper's numbers belong beside these results: all of them of Table 1's pair."""
    return all(r.params.is_paper_case for r in results)


def _paper_value(case: str, dof: str) -> dict | None:
    return PAPER[f"{case}_friction"].get(dof)


# --- time domain ---------------------------------------------------------------------------------
#: Height of one panel of the stacked figures, inches.
_PANEL_IN = 1.75


def _panel_grid(
    fig: Figure | None, n_rows: int, ncols: int = 1, *, row_height: float = _PANEL_IN, extra: float = 1.3,
    **share: Any
) -> tuple[Figure, NDArray[Any]]:
    """A column of axes, one per DOF: a fresh figure, or subplots of the given one."""
    return new_figure(n_rows, ncols, figsize=(FIGURE_WIDTH_IN, row_height * n_rows + extra), fig=fig, squeeze=False,
                      **share)


def _case_grid(fig: Figure | None, n_rows: int) -> tuple[Figure, NDArray[Any]]:
    """(dof, case) panels stacked in one column -- Y without, Y with, X without, X with friction -- all
    sharing the time/frequency axis, the two cases of a dof sharing their vertical scale.

    Returned as an (n_rows, 2) array: ``axes[row, col]`` is dof ``row`` in case ``col``; ``fig.axes``
    lists them in that order.
    """
    fig, axes = _panel_grid(fig, 2 * n_rows, row_height=_PANEL_IN + 0.3, extra=1.2, sharex=True)
    axes = axes[:, 0].reshape(n_rows, 2)
    for pair in axes:
        pair[1].sharey(pair[0])
    return fig, axes


def _paper_band(case: str, dof: str) -> tuple[float, bool] | None:
    """The paper's peak for a case and dof, and whether it is only a lower bound; None if not reported.

    The paper gives Y with friction only as "more than twice" the value without.
    """
    ref = _paper_value(case, dof)
    if ref is None or ref["peak"] <= 0.0:
        return None
    return float(ref["peak"]), case == "with" and dof == "y_p"


def _paper_handles(drawn: dict[bool, list[Axes]]) -> list[Line2D]:
    """Legend entries of the paper's amplitude lines that were drawn (``drawn``: "lower bound" flag,
    as :func:`_paper_band` gives it -> the panels that drew such a line): a kind not drawn is not
    listed, and each entry names its panels (``gearlib_axes``), so that a figure cut down to some
    panels (:mod:`gearlib.course_kit`) keeps only the entries it still draws."""
    kinds = ((False, "--", 1.0, "paper's amplitude"), (True, ":", 1.2, "paper: lower bound"))
    handles = []
    for bound, ls, lw, label in kinds:
        if drawn.get(bound):
            h = Line2D([], [], color=COLORS["paper"], ls=ls, lw=lw, label=label)
            h.gearlib_axes = list(drawn[bound])  # type: ignore[attr-defined]
            handles.append(h)
    return handles


def _headroom(axes: Sequence[Axes], top: float) -> None:
    """Symmetric limits +/- ``top`` with a band free of data at the top for the panels' notes."""
    for ax in axes:
        ax.set_ylim(-1.1 * top, 1.55 * top)
