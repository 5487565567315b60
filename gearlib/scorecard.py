"""The numbers the paper reports, and ours for the same quantities.

:data:`PAPER` (re-exported from :mod:`gearlib.paper`, the one place the paper's reported values live)
is compared with our values, which :func:`scorecard` computes from the model at run time.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

from .geometry import gear_geometry
from .identification import eigenvalue_list_hz, highest_mode_bound_hz
from .modal import modal_analysis
from .paper import FRICTION_PEAK_FACTOR, PAPER, PAPER_FIGURES
from .parameters import GearParameters
from .studies import Response, friction_comparison

__all__ = ["PAPER", "FIGURES", "ScoreRow", "score_rows", "verdict", "scorecard"]

#: Every figure of the paper: which chapter regenerates it, and whether its shape matches.
FIGURES: list[dict[str, str]] = [
    {"figure": "2", "shows": PAPER_FIGURES["2"], "chapter": "mesh_stiffness",
     "shape": "matches", "reason": "rectangular wave, 2 k_pair for (eps - 1) of each period (tested)"},
    {"figure": "3a", "shows": PAPER_FIGURES["3a"], "chapter": "friction",
     "shape": "matches", "reason": "zero at the pitch point with a sign change (tested); zero in double "
     "contact under equal load sharing"},
    {"figure": "3b", "shows": PAPER_FIGURES["3b"], "chapter": "friction",
     "shape": "matches", "reason": "sign change at the pitch point (tested)"},
    {"figure": "5", "shows": PAPER_FIGURES["5"], "chapter": "linear_modes",
     "shape": "qualitative", "reason": "peaks at our modes; 921.5 Hz reproduced, the 5th mode is not "
     "(bound)"},
    {"figure": "6", "shows": PAPER_FIGURES["6"], "chapter": "linear_modes",
     "shape": "qualitative", "reason": "as Fig. 5"},
    {"figure": "7", "shows": PAPER_FIGURES["7"], "chapter": "time_response",
     "shape": "qualitative", "reason": "periodic at GMF, X exactly zero (tested); amplitude depends on the "
     "unreported damping"},
    {"figure": "8", "shows": PAPER_FIGURES["8"], "chapter": "time_response",
     "shape": "not reproduced", "reason": "friction barely changes Y in our model; X is nonzero but small"},
    {"figure": "9", "shows": PAPER_FIGURES["9"], "chapter": "spectra",
     "shape": "qualitative", "reason": "lines at k GMF only (mesh-periodic steady state); X zero"},
    {"figure": "10", "shows": PAPER_FIGURES["10"], "chapter": "spectra",
     "shape": "not reproduced", "reason": "harmonics in Y do not grow with friction"},
    {"figure": "11", "shows": PAPER_FIGURES["11"], "chapter": "spectra",
     "shape": "not reproduced", "reason": "see the harmonic rows of the scorecard"},
]


@dataclass(frozen=True)
class ScoreRow:
    """One reported number: the paper's value, ours, their ratio and a verdict with its reason.

    ``key`` is stable (``"mode_1_hz"``, ``"y_2gmf_with"``, ...): chapters look rows up by it;
    ``quantity`` is the text shown.
    """

    key: str
    quantity: str
    paper: float
    ours: float
    ratio: float | None
    verdict: str
    reason: str


def verdict(
    paper: float, ours: float, *, paper_base: float | None = None, ours_base: float | None = None,
    allow_qualitative: bool = True,
) -> str:
    """``reproduced`` within 10 %, ``qualitative`` (same direction and within a factor of 3) or
    ``not reproduced``.

    For a with-friction number, ``paper_base``/``ours_base`` are the frictionless values: the
    direction of the friction effect must then agree too. Frequencies have no "direction":
    ``allow_qualitative=False`` makes them either reproduced or not.
    """
    if paper == 0.0:
        return "reproduced" if abs(ours) <= 1e-9 else "not reproduced"
    ratio = ours / paper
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


def score_rows(p: GearParameters | None = None, responses: dict[str, Any] | None = None) -> list[ScoreRow]:
    """A row for every number the paper reports, computed from the model now (nothing stored)."""
    p = GearParameters() if p is None else p
    g = gear_geometry(p)
    modes = modal_analysis(p).frequencies_hz()
    eig = eigenvalue_list_hz(p)
    resp = _responses(p) if responses is None else responses
    rows: list[ScoreRow] = []

    def add(key: str, q: str, paper: float, ours: float, reason: str, **kw: Any) -> None:
        ratio = None if paper == 0.0 else ours / paper
        rows.append(ScoreRow(key, q, paper, ours, ratio, verdict(paper, ours, **kw), reason))

    add("contact_ratio", "contact ratio", PAPER["contact_ratio"], g.contact_ratio,
        "derived from Table 1's geometry; the printed value differs in the 4th digit")
    add("gear_speed_rpm", "gear speed (rpm)", PAPER["gear_speed_rpm"], g.n_g_rpm,
        "we take the speed ratio from the base radii (sliding vanishes exactly at the pitch point)")
    add("mode_1_hz", "1st mode (Hz)", PAPER["mode_1_hz"], float(modes[0]),
        "bearing stiffness identified from this number and the next (gearlib.identification)",
        allow_qualitative=False)
    add("mode_5_hz", "5th mode (Hz)", PAPER["mode_5_hz"], float(modes[-1]),
        f"no bearing stiffness can: the highest mode is at least {highest_mode_bound_hz(p):.0f} Hz "
        "(interlacing bound on the undamped model)", allow_qualitative=False)
    add("eigenvalue_5_hz", "5th state-space eigenvalue (Hz)", PAPER["mode_5_hz"], float(eig[4]),
        "the paper's 'fifth mode' read as the 5th entry of an eigenvalue list (each mode twice): our 3rd mode",
        allow_qualitative=False)
    y0, y1 = resp["without_friction"]["y_p"], resp["with_friction"]["y_p"]
    x0, x1 = resp["without_friction"]["x_p"], resp["with_friction"]["x_p"]
    amp_reason = ("amplitude set by the unreported damping ratio and bearing damping; unit assumed m/s^2")
    effect_reason = (f"friction changes our Y peak by {100 * (y1['peak'] / y0['peak'] - 1):+.1f} %: the pairs' "
                     "friction forces cancel in double contact; no tested variant gives the paper's effect")
    add("y_peak_without", "Y amplitude without friction", PAPER["without_friction"]["y_p"]["peak"], y0["peak"], amp_reason)
    add("y_peak_ratio", f"Y amplitude ratio, with / without friction (paper: more than {FRICTION_PEAK_FACTOR:g})", FRICTION_PEAK_FACTOR,
        y1["peak"] / y0["peak"],
        effect_reason, paper_base=1.0, ours_base=1.0)
    add("x_peak_without", "X amplitude without friction", 0.0, x0["peak"], "X is driven only by friction: exactly zero (tested)")
    add("x_peak_with", "X amplitude with friction", PAPER["with_friction"]["x_p"]["peak"], x1["peak"],
        "friction forces of the two pairs cancel in double contact, leaving a small X excitation",
        paper_base=0.0, ours_base=x0["peak"])
    for k in range(3):
        order = f"{k + 1}xGMF"
        add(f"y_{k + 1}gmf_without", f"Y {order} without friction", PAPER["without_friction"]["y_p"]["harmonics"][k],
            y0["harmonics"][k], amp_reason)
        add(f"y_{k + 1}gmf_with", f"Y {order} with friction", PAPER["with_friction"]["y_p"]["harmonics"][k], y1["harmonics"][k],
            effect_reason, paper_base=PAPER["without_friction"]["y_p"]["harmonics"][k],
            ours_base=y0["harmonics"][k])
        add(f"x_{k + 1}gmf_without", f"X {order} without friction", 0.0, x0["harmonics"][k], "X is driven only by friction (tested)")
        add(f"x_{k + 1}gmf_with", f"X {order} with friction", PAPER["with_friction"]["x_p"]["harmonics"][k], x1["harmonics"][k],
            "small X excitation: the two pairs' friction forces cancel in double contact",
            paper_base=0.0, ours_base=x0["harmonics"][k])
    return rows


def _responses(p: GearParameters) -> dict[str, Any]:
    """Pinion Y/X steady-state peaks and harmonics without (mu0 = 0) and with friction."""
    comparison = friction_comparison(p)
    return {"without_friction": _response(comparison.without), "with_friction": _response(comparison.with_)}


def _response(result: Response) -> dict[str, Any]:
    return {
        dof: {"peak": result.peak_of(dof), "harmonics": [float(a) for a in result.harmonic_amplitudes(dof, 3)]}
        for dof in ("y_p", "x_p")
    }


def scorecard(p: GearParameters | None = None) -> dict[str, Any]:
    """Everything ``python -m gearlib scorecard --json`` prints, as plain Python data.

    Keys: ``parameters`` (SI), ``geometry``, ``modes`` (vibration modes of the mean system, sorted
    by frequency), ``response`` (pinion accelerations in steady state, m/s^2, without and with
    friction; "without" sets mu0 = 0) and ``paper``.
    """
    p = GearParameters() if p is None else p
    g = gear_geometry(p)
    modal = modal_analysis(p)
    responses = _responses(p)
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
        "scorecard": [asdict(r) for r in score_rows(p, responses)],
        "figures": FIGURES,
    }
