"""gearlib: the 6-DOF spur-gear model of Hamad, Brethee & Ibrahim (2021), corrected and tested.

The light modules (parameters, geometry, mesh, friction) import with NumPy only; the solvers import
SciPy and run the SymPy derivation on first use, so ``import gearlib`` stays fast.
"""

from __future__ import annotations

import importlib
from typing import Any

from .friction import (
    FrictionFactors,
    friction_arms,
    friction_coefficients,
    friction_factors,
    friction_force,
    friction_power,
    friction_torques,
    sliding_velocity,
)
from .geometry import Geometry, gear_geometry
from .mesh import (
    contact_positions,
    mean_mesh_stiffness,
    mesh_damping,
    mesh_stiffness,
    pairs_in_contact,
    static_mesh_load,
    switching_times,
)
from .parameters import PARAMETER_NAMES, GearParameters

__version__ = "0.1.0"

_LAZY = {
    "derive_equations": "equations",
    "DOF_NAMES": "equations",
    "gear_system": "system",
    "modal_analysis": "modal",
    "frequency_response": "modal",
    "periodic_steady_state": "periodic",
    "ParametricInstabilityError": "periodic",
    "simulate": "simulation",
    "static_equilibrium": "simulation",
    "SimulationError": "simulation",
    "amplitude_spectrum": "spectra",
    "harmonic_amplitudes": "spectra",
    "peak_amplitude": "spectra",
    "scorecard": "scorecard",
    "friction_comparison": "studies",
    "mean_system_response": "studies",
    "bearing_stiffness_scan": "studies",
    "damping_study": "studies",
    "PAPER": "paper",
}

__all__ = [
    "GearParameters", "PARAMETER_NAMES", "Geometry", "gear_geometry",
    "contact_positions", "pairs_in_contact", "mesh_stiffness", "mesh_damping", "mean_mesh_stiffness", "static_mesh_load",
    "switching_times", "FrictionFactors", "friction_arms", "sliding_velocity", "friction_coefficients",
    "friction_factors", "friction_force", "friction_torques", "friction_power", *_LAZY,
]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
    raise AttributeError(f"module 'gearlib' has no attribute {name!r}")
