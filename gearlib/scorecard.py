"""The numbers the paper reports, and ours for the same quantities.

:data:`PAPER` is the one place the paper's reported values live (Hamad, Brethee & Ibrahim 2021,
Sections 3.1-3.2 and Table 1). :func:`scorecard` computes our values from the model at run time.
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

from .geometry import gear_geometry
from .modal import modal_analysis
from .parameters import GearParameters
from .periodic import periodic_steady_state

__all__ = ["PAPER", "scorecard"]

#: Values reported by the paper. Amplitudes carry no unit in the paper (their size suggests m/s^2).
PAPER: dict[str, Any] = {
    "contact_ratio": 1.7822,
    "gear_speed_rpm": 1832.6,
    "mode_1_hz": 921.5,
    "mode_5_hz": 1255.0,
    "without_friction": {
        "y_p": {"peak": 819.0, "harmonics": [326.0, 528.0, 24.0]},
        "x_p": {"peak": 0.0, "harmonics": [0.0, 0.0, 0.0]},
    },
    "with_friction": {
        # "more than two times" the frictionless Y amplitude: 2 x 819 is a lower bound.
        "y_p": {"peak": 2 * 819.0, "harmonics": [527.0, 1060.0, 937.0]},
        "x_p": {"peak": 490.0, "harmonics": [357.0, 171.0, 51.0]},
    },
}


def _response(p: GearParameters) -> dict[str, Any]:
    ss = periodic_steady_state(p)
    return {
        dof: {"peak": ss.peak_of(dof), "harmonics": [float(a) for a in ss.harmonic_amplitudes(dof, 3)]}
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
        "response": {
            "without_friction": _response(p.replace(mu0=0.0)),
            "with_friction": _response(p),
        },
        "paper": PAPER,
    }
