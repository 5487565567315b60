"""The numbers the paper reports, and ours for the same quantities.

:data:`PAPER` (re-exported from :mod:`gearlib.paper`, the one place the paper's reported values live)
is compared with our values, which :func:`scorecard` computes from the model at run time.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Callable

from functools import lru_cache

import numpy as np

from ..model.equations import DOF_NAMES, REDUCED_POSITION_NAMES
from ..model.geometry import gear_geometry
from .identification import DEFAULT_FIT_MODES, eigenvalue_list_hz, fit_bearing_stiffness, highest_mode_bound_hz
from ..solvers.modal import modal_analysis
from ..paper import FRICTION_PEAK_FACTOR, PAPER, PAPER_FIGURES
from ..model.parameters import FRICTION_ONLY_FIELDS, GearParameters, takes_model
from ..solvers.response import Response
from .comparison import FrictionComparison, friction_comparison
from ..model.system import gear_system

__all__ = ["PAPER", "FIGURES", "FIGURE_VERDICTS", "figure_verdicts", "BASES", "ScoreRow", "score_rows", "verdict", "scorecard", "fitted_modes",
           "structurally_zero_dofs"]

#: How a row's number is obtained, the order of the scorecard's sections:
#: ``independent`` a prediction of the model from the paper's inputs (and ours where it gives none);
#: ``fitted`` a number an input was identified from, so it agrees by construction;
#: ``structural`` zero because of the model's structure, for any parameter values (no excitation
#: reaches that motion); ``geometry`` a number of Table 1's geometry and kinematics alone, no dynamics.
BASES = ("independent", "fitted", "structural", "geometry")

#: Every figure of the paper with a computed result: what it shows, which chapter regenerates it, what
#: the paper says about it (paraphrased from its Section 3), and how its verdict is computed -- a shape
#: check of the model's inputs (``check``) or the score rows that hold the numbers the paper quotes
#: from the figure (``rows``). :func:`figure_verdicts` computes the verdicts.
FIGURES: list[dict[str, Any]] = [
    {"figure": "2", "shows": PAPER_FIGURES["2"], "chapter": "mesh_stiffness", "check": "stiffness_wave",
     "paper_says": "a rectangular wave: 1e7 N/m with one pair in contact, doubled while two pairs mesh"},
    {"figure": "3a", "shows": PAPER_FIGURES["3a"], "chapter": "friction", "check": "force_sign",
     "paper_says": "the total friction force vanishes at the pitch point, where the teeth roll without sliding"},
    {"figure": "3b", "shows": PAPER_FIGURES["3b"], "chapter": "friction", "check": "torque_sign",
     "paper_says": "the total friction torque vanishes at the pitch point with the force"},
    {"figure": "5", "shows": PAPER_FIGURES["5"], "chapter": "linear_modes", "rows": ("mode_1_hz",),
     "paper_says": "velocity response with the first mode at 921.5 Hz, 37 times the shaft frequency"},
    {"figure": "6", "shows": PAPER_FIGURES["6"], "chapter": "linear_modes", "rows": ("mode_1_hz",),
     "paper_says": "acceleration response with the same first mode at 921.5 Hz"},
    {"figure": "7", "shows": PAPER_FIGURES["7"], "chapter": "time_response", "rows": ("y_peak_without", "x_peak_without"),
     "paper_says": "without friction: Y vibrates with an amplitude of about 819, X stays at zero"},
    {"figure": "8", "shows": PAPER_FIGURES["8"], "chapter": "time_response", "rows": ("y_peak_ratio", "x_peak_with"),
     "paper_says": "with friction: the Y amplitude more than doubles and X grows from zero to 490"},
    {"figure": "9", "shows": PAPER_FIGURES["9"], "chapter": "spectra", "rows": ("y_1gmf_without", "x_1gmf_without"),
     "paper_says": "without friction: a GMF line of about 326 in Y, none in X"},
    {"figure": "10", "shows": PAPER_FIGURES["10"], "chapter": "spectra", "rows": ("y_1gmf_with", "x_1gmf_with"),
     "paper_says": "with friction: the GMF line grows to 527 in Y and to 357 in X"},
    {"figure": "11", "shows": PAPER_FIGURES["11"], "chapter": "spectra",
     "rows": ("y_2gmf_without", "y_2gmf_with", "y_3gmf_without", "y_3gmf_with", "x_2gmf_with", "x_3gmf_with"),
     "paper_says": "friction doubles the 2xGMF line in Y (528 to 1060) and multiplies 3xGMF by 39 (24 to 937)"},
]

#: Figure verdicts, best first: the shape (or every number quoted from it) agrees; agrees only because
#: an input was fitted to it; of the right size and direction; not reproduced.
FIGURE_VERDICTS = ("matches", "by construction", "qualitative", "not reproduced")

@dataclass(frozen=True)
class ScoreRow:
    """One reported number: the paper's value, ours, their ratio and a verdict with its reason.

    ``key`` is stable (``"mode_1_hz"``, ``"y_2gmf_with"``, ...): chapters look rows up by it;
    ``quantity`` is the text shown. ``basis`` (one of :data:`BASES`) says how the number is obtained,
    computed from the model and the parameters (:func:`fitted_modes`, :func:`structurally_zero_dofs`),
    so that only ``independent`` rows count as reproductions.
    """

    key: str
    quantity: str
    paper: float
    ours: float
    ratio: float | None
    verdict: str
    reason: str
    basis: str


def verdict(
    paper: float, ours: float, *, paper_base: float | None = None, ours_base: float | None = None,
    allow_qualitative: bool = True, lower_bound: bool = False,
) -> str:
    """``reproduced`` within 10 %, ``qualitative`` (same direction and within a factor of 3) or
    ``not reproduced``.

    ``lower_bound``: the paper gives only a lower bound ("more than"): any value at least ``paper``
    is reproduced.

    For a with-friction number, ``paper_base``/``ours_base`` are the frictionless values: the
    direction of the friction effect must then agree too. Frequencies have no "direction":
    ``allow_qualitative=False`` makes them either reproduced or not.
    """
    if paper == 0.0:
        return "reproduced" if abs(ours) <= 1e-9 else "not reproduced"
    ratio = ours / paper
    if lower_bound and ratio >= 1.0:
        return "reproduced"
    if paper_base is not None and ours_base is not None:
        same_direction = math.copysign(1.0, paper - paper_base) == math.copysign(1.0, ours - ours_base) and (
            abs(ours - ours_base) > 1e-6 * max(abs(ours), 1e-300)
        )
        if not same_direction:
            return "not reproduced"
    if abs(ratio - 1.0) <= 0.10:
        return "reproduced"
    if allow_qualitative and 1.0 / 3.0 <= ratio <= 3.0:
        return "qualitative"
    return "not reproduced"


@lru_cache(maxsize=16)
def _bearing_fit(p: GearParameters) -> tuple[float, float, tuple[int, int]]:
    fit = fit_bearing_stiffness(p)
    return fit.k_bx, fit.k_by, fit.mode_numbers


#: Fields the fit cannot see: the bearing stiffness it solves for, and friction, which the mean
#: (modal) system leaves out by definition (:meth:`gearlib.model.system.GearSystem.mean_coefficients`).
_NOT_IN_THE_FIT = ("k_bx", "k_by", "mu0", *sorted(FRICTION_ONLY_FIELDS))


@takes_model
def fitted_modes(p: GearParameters) -> tuple[int, ...]:
    """Mode numbers (1-based, by frequency) that ``p``'s bearing stiffness was identified from.

    Those of :func:`gearlib.studies.identification.fit_bearing_stiffness` (the paper's two frequencies) when
    ``p.k_bx`` and ``p.k_by`` are that fit to two significant digits (as the defaults are); none
    when the bearing stiffness was set otherwise. For the defaults' base that the fit gives the
    defaults is a fact checked once by the tests (``DEFAULT_FIT_MODES``), not refitted on every call;
    any other base is fitted here.
    """
    defaults = GearParameters()
    base = p.replace(**{name: getattr(defaults, name) for name in _NOT_IN_THE_FIT})
    if base == defaults:
        k_bx, k_by, modes = defaults.k_bx, defaults.k_by, DEFAULT_FIT_MODES
    else:
        k_bx, k_by, modes = _bearing_fit(base)
    same = all(abs(float(f"{k:.2g}") / v - 1.0) < 1e-12 for k, v in ((k_bx, p.k_bx), (k_by, p.k_by)))
    return modes if same else ()


@takes_model
def structurally_zero_dofs(p: GearParameters) -> tuple[str, ...]:
    """Degrees of freedom that no excitation reaches when friction is off, for any parameter values.

    Read from the sparsity of the derived equations: a state the forcing and the mesh-varying matrices
    of every segment never couple to (a graph search on their non-zero pattern) stays exactly zero.
    """
    from scipy.sparse.csgraph import breadth_first_order

    sys_ = gear_system(p.replace(mu0=0.0))
    pattern = sum((sm.A_start != 0) | (sm.A_rate != 0) for sm in sys_.segments_reduced) > 0
    # State j drives state i where A[i, j] != 0: the graph's edges j -> i are pattern's transpose.
    reached = {int(i) for start in np.flatnonzero(sys_.forcing(reduced=True))
               for i in breadth_first_order(pattern.T.astype(float), start, directed=True,
                                            return_predecessors=False)}
    n_pos = len(REDUCED_POSITION_NAMES)
    return tuple(dof for k, dof in enumerate(DOF_NAMES)
                 if n_pos + k not in reached and (dof not in REDUCED_POSITION_NAMES
                                                  or REDUCED_POSITION_NAMES.index(dof) not in reached))


@takes_model
def score_rows(p: GearParameters | None = None, responses: dict[str, Any] | None = None, *,
               response_only: bool = False) -> list[ScoreRow]:
    """A row for every number the paper reports, computed from the model now (nothing stored);
    with ``response_only``, the rows of the response alone (no geometry, no modes)."""
    p = GearParameters() if p is None else p
    zero_dofs = structurally_zero_dofs(p)
    resp = _summary(friction_comparison(p)) if responses is None else responses
    rows: list[ScoreRow] = []

    def add(key: str, q: str, paper: float, ours: float, reason: str, basis: str = "independent", **kw: Any) -> None:
        ratio = None if paper == 0.0 else ours / paper
        rows.append(ScoreRow(key, q, paper, ours, ratio, verdict(paper, ours, **kw), reason, basis))

    if not response_only:
        _geometry_and_mode_rows(p, add)
    _response_rows(resp, zero_dofs, add)
    return rows


def _geometry_and_mode_rows(p: GearParameters, add: Callable[..., None]) -> None:
    g = gear_geometry(p)
    modes = modal_analysis(p).frequencies_hz()
    eig = eigenvalue_list_hz(p)
    fitted = fitted_modes(p)

    def mode_basis(mode_number: int) -> str:
        return "fitted" if mode_number in fitted else "independent"

    fit_reason = "the bearing stiffness was identified from this number (gearlib.studies.identification)"
    add("contact_ratio", "contact ratio", PAPER["contact_ratio"], g.contact_ratio,
        "derived from Table 1's geometry; the printed value differs in the 4th digit", "geometry")
    add("gear_speed_rpm", "gear speed (rpm)", PAPER["gear_speed_rpm"], g.n_g_rpm,
        "we take the speed ratio from the base radii (sliding vanishes exactly at the pitch point)", "geometry")
    add("mode_1_hz", "1st mode (Hz)", PAPER["mode_1_hz"], float(modes[0]),
        fit_reason if 1 in fitted else "1st mode of the mean system", mode_basis(1), allow_qualitative=False)
    add("mode_5_hz", "5th mode (Hz)", PAPER["mode_5_hz"], float(modes[-1]),
        f"no bearing stiffness can: the highest mode is at least {highest_mode_bound_hz(p):.0f} Hz "
        "(interlacing bound on the undamped model)", mode_basis(5), allow_qualitative=False)
    # Each mode appears twice in a state-space eigenvalue list: its 5th entry is the 3rd mode.
    add("eigenvalue_5_hz", "5th state-space eigenvalue (Hz)", PAPER["mode_5_hz"], float(eig[4]),
        "the paper's 'fifth mode' read as the 5th entry of an eigenvalue list (each mode twice): our 3rd mode"
        + ("; " + fit_reason if 3 in fitted else ""), mode_basis(3), allow_qualitative=False)


def _response_rows(resp: dict[str, Any], zero_dofs: tuple[str, ...], add: Callable[..., None]) -> None:
    def response_basis(dof: str, friction: bool) -> str:
        return "structural" if not friction and dof in zero_dofs else "independent"

    y0, y1 = resp["without_friction"]["y_p"], resp["with_friction"]["y_p"]
    x0, x1 = resp["without_friction"]["x_p"], resp["with_friction"]["x_p"]
    amp_reason = ("amplitude set by the unreported damping ratio and bearing damping; unit assumed m/s^2")
    effect_reason = (f"friction changes our Y peak by {100 * (y1['peak'] / y0['peak'] - 1):+.1f} %: the pairs' "
                     "friction forces cancel in double contact; only a change of code in the friction run gives the "
                     "paper's effect (forensics chapter)")
    x_zero_reason = ("X is driven only by friction: no excitation reaches it without (structural zero)"
                     if "x_p" in zero_dofs else "X without friction")
    add("y_peak_without", "Y amplitude without friction", PAPER["without_friction"]["y_p"]["peak"], y0["peak"],
        amp_reason, response_basis("y_p", False))
    add("y_peak_ratio", f"Y amplitude ratio, with / without friction (paper: more than {FRICTION_PEAK_FACTOR:g})",
        FRICTION_PEAK_FACTOR, y1["peak"] / y0["peak"], effect_reason, paper_base=1.0, ours_base=1.0,
        lower_bound=True)
    add("x_peak_without", "X amplitude without friction", 0.0, x0["peak"], x_zero_reason, response_basis("x_p", False))
    add("x_peak_with", "X amplitude with friction", PAPER["with_friction"]["x_p"]["peak"], x1["peak"],
        "friction forces of the two pairs cancel in double contact, leaving a small X excitation",
        paper_base=0.0, ours_base=x0["peak"])
    for k in range(3):
        order = f"{k + 1}xGMF"
        add(f"y_{k + 1}gmf_without", f"Y {order} without friction", PAPER["without_friction"]["y_p"]["harmonics"][k],
            y0["harmonics"][k], amp_reason, response_basis("y_p", False))
        add(f"y_{k + 1}gmf_with", f"Y {order} with friction", PAPER["with_friction"]["y_p"]["harmonics"][k],
            y1["harmonics"][k], effect_reason, paper_base=PAPER["without_friction"]["y_p"]["harmonics"][k],
            ours_base=y0["harmonics"][k])
        add(f"x_{k + 1}gmf_without", f"X {order} without friction", 0.0, x0["harmonics"][k], x_zero_reason,
            response_basis("x_p", False))
        add(f"x_{k + 1}gmf_with", f"X {order} with friction", PAPER["with_friction"]["x_p"]["harmonics"][k],
            x1["harmonics"][k], "small X excitation: the two pairs' friction forces cancel in double contact",
            paper_base=0.0, ours_base=x0["harmonics"][k])


def _shape_check(name: str, p: GearParameters) -> tuple[bool, str]:
    """The computed shape checks of the paper's input figures (2, 3a, 3b): (passes, what was found)."""
    from ..model.friction import friction_factors
    from ..model.mesh import mesh_stiffness, pairs_in_contact, pitch_point_times, static_mesh_load

    g = gear_geometry(p)
    t = (np.arange(20000) + 0.5) * g.mesh_period / 20000
    if name == "stiffness_wave":
        levels = np.unique(mesh_stiffness(t, p))
        double = float(np.mean(pairs_in_contact(t, p) == 2))
        ok = np.allclose(levels, [p.k_pair, 2 * p.k_pair]) and abs(double - (g.contact_ratio - 1)) < 1e-3
        return ok, (f"levels {', '.join(f'{k:.3g}' for k in levels)} N/m; two pairs for {double:.3f} of each "
                    f"period (eps - 1 = {g.contact_ratio - 1:.3f})")
    # The pitch-point crossing of the pair in single contact.
    t_p = next(x for x in pitch_point_times(p) if pairs_in_contact(x, p) == 1)
    dt = 1e-4 * g.mesh_period
    ff = friction_factors(np.array([t_p - dt, t_p + dt]), p)
    # The factors are per newton of mesh force (mu = F_f / N, a_p = T_fp / N): quoted at the static
    # mesh load, as a force in N and a torque in N m.
    load = static_mesh_load(p)
    values = load * (ff.mu if name == "force_sign" else ff.arm_p)
    ok = bool(np.sign(values[0]) == -np.sign(values[1]) != 0)
    what, unit = ("friction force F_f", "N") if name == "force_sign" else ("pinion's friction torque T_fp", "N m")
    return ok, (f"the {what} changes sign at the pitch point ({values[0]:+.3g} {unit} before, "
                f"{values[1]:+.3g} {unit} after, at the static mesh load {load:.0f} N)")


@takes_model
def figure_verdicts(p: GearParameters | None = None, rows: list[ScoreRow] | None = None) -> list[dict[str, Any]]:
    """Each entry of :data:`FIGURES` with its computed ``shape`` verdict (one of :data:`FIGURE_VERDICTS`)
    and the ``reason`` found.

    A shape check passes or fails (``matches`` / ``not reproduced``). A figure judged by its rows takes
    the worst verdict of its *independent* rows (``reproduced`` reads ``matches``); a figure whose rows
    are all fitted or structural agrees ``by construction``.
    """
    p = GearParameters() if p is None else p
    by_key = {r.key: r for r in (score_rows(p) if rows is None else rows)}
    order = ("reproduced", "qualitative", "not reproduced")
    out = []
    for f in FIGURES:
        if "check" in f:
            ok, found = _shape_check(f["check"], p)
            shape = "matches" if ok else "not reproduced"
        else:
            linked = [by_key[k] for k in f["rows"]]
            independent = [r for r in linked if r.basis == "independent"]
            found = "; ".join(f"{r.quantity}: paper {r.paper:.4g}, ours {r.ours:.4g} ({r.basis}, {r.verdict})"
                              for r in linked)
            if not independent:
                shape = "by construction"
            else:
                worst = max(independent, key=lambda r: order.index(r.verdict)).verdict
                shape = "matches" if worst == "reproduced" else worst
        out.append({**f, "shape": shape, "reason": found})
    return out


def _summary(comparison: FrictionComparison) -> dict[str, Any]:
    """Pinion Y/X steady-state peaks and harmonics without (mu0 = 0) and with friction."""
    return {"without_friction": _response(comparison.without), "with_friction": _response(comparison.with_)}


def _response(result: Response) -> dict[str, Any]:
    return {
        dof: {"peak": result.peak_of(dof), "harmonics": [float(a) for a in result.harmonic_amplitudes(dof, 3)]}
        for dof in ("y_p", "x_p")
    }


@takes_model
def scorecard(p: GearParameters | None = None) -> dict[str, Any]:
    """Everything ``python -m gearlib scorecard --json`` prints, as plain Python data.

    Keys: ``parameters`` (SI), ``geometry``, ``modes`` (vibration modes of the mean system, sorted
    by frequency), ``response`` (pinion accelerations in steady state, m/s^2, without and with
    friction; "without" sets mu0 = 0), ``paper``, ``scorecard`` (the rows of :func:`score_rows`; the
    response rows also carry ``reconstruction`` and ``reconstruction_verdict``, the value and verdict of
    the forensics chapter's best reconstruction), ``reconstruction`` (its name, score, matched and
    held-out numbers, controls) and ``figures``.
    """
    p = GearParameters() if p is None else p
    g = gear_geometry(p)
    modal = modal_analysis(p)
    responses = _summary(friction_comparison(p))
    rows = score_rows(p, responses)
    reconstruction, recon_rows = _best_reconstruction_rows(p)
    table = []
    for r in rows:
        d = asdict(r)
        if r.key in recon_rows:
            d["reconstruction"], d["reconstruction_verdict"] = recon_rows[r.key].ours, recon_rows[r.key].verdict
        table.append(d)
    return {
        "parameters": asdict(p),
        "geometry": {
            "contact_ratio": g.contact_ratio,
            "contact_ratio_printed": g.contact_ratio_printed,
            "gmf_hz": g.gmf_hz,
            "base_pitch_m": g.base_pitch,
            "mesh_period_s": g.mesh_period,
            "equivalent_mass_kg": g.equivalent_mass,
            "gear_speed_rpm": g.n_g_rpm,
        },
        "modes": [
            {"frequency_hz": m.frequency_hz, "damping_ratio": m.damping_ratio, "dominant_dof": m.dominant_dof}
            for m in modal.modes
        ],
        "response": responses,
        "paper": PAPER,
        "scorecard": table,
        "reconstruction": reconstruction,
        "figures": figure_verdicts(p, rows),
    }


#: The score rows that carry the best reconstruction's value beside ours: the response's.
RECONSTRUCTION_ROWS = ("y_", "x_")


def _best_reconstruction_rows(p: GearParameters) -> tuple[dict[str, Any], dict[str, ScoreRow]]:
    """The best reconstruction of the forensics chapter on ``p`` (its name, scores and controls) and
    its response rows, by key (none if it has no steady state)."""
    from .reconstruction import BEST_RECONSTRUCTION, HELD_OUT, SCORED, reconstruct

    best = reconstruct(p, BEST_RECONSTRUCTION)
    summary: dict[str, Any] = {"name": BEST_RECONSTRUCTION, "stable": best.stable}
    if not best.stable:
        return {**summary, "note": best.note}, {}
    summary.update({
        "score": best.score, "matched": list(best.matched), "scored": list(SCORED),
        "held_out_matched": list(best.held_out_matched), "held_out": list(HELD_OUT),
        "y_peak_ratio": best.values["Y peak, with / without"], "code_control": best.code_control,
        "x_code_control": best.x_code_control,
    })
    rows = {r.key: r for r in score_rows(best.params, best.summary, response_only=True)}
    return summary, rows
