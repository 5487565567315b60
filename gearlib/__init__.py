"""gearlib: the 6-DOF spur-gear model of Hamad, Brethee & Ibrahim (2021), corrected and tested.

The light modules (parameters, geometry, mesh, friction) import with NumPy only; the solvers import
SciPy on first use and evaluate the SymPy derivation from its generated numeric form
(:mod:`gearlib.codegen`, :mod:`gearlib._derived`), so ``import gearlib`` stays fast and SymPy is
imported only by code that derives. The model core
needs NumPy, SciPy and SymPy; ``gearlib.figures`` adds Matplotlib and ``gearlib.widgets`` ipywidgets
(the extras ``gearlib[figures]`` and ``gearlib[widgets]``).

Layer map (:data:`LAYERS`, enforced by ``tests/test_layers.py``): a module imports only from its own
layer's lower neighbours and from layers below it, never from a layer above.

====  ==========================================================  =====================================
 0    ``paper``, ``involute``, ``equations``, ``codegen``,         the paper's numbers; formulas; the SymPy derivation and its
      ``_derived``, ``spectra``, ``indicators``, ``parallel``      generated numeric form; FFT; condition indicators; executors
 1    ``parameters``                                               the one input of every solver
 2    ``geometry``                                                 derived geometry and kinematics
 3    ``mesh``, ``tooth_stiffness``                                contact positions, stiffness, damping; a tooth's stiffness
 4    ``friction``                                                 arms, sliding velocity, friction factors
 5    ``system``                                                   the derivation as numeric matrices
 6    ``modal``, ``periodic``, ``simulation``, ``sweep``,          solvers: modes, steady state, time, speed,
      ``revolution``                                               steady state over a pinion revolution
 7    ``studies``, ``cracked_tooth``                               friction comparison, scans; the Response protocol; a crack
 8    ``identification``, ``variants``, ``scorecard``              studies of the paper's numbers
 P1   ``figures.*``                                                draw results (any core layer, never widgets)
 P2   ``widgets.*``                                                controls -> a study -> a figure
 P3   ``__main__``                                                 the command line (the top consumer: scorecard, figures)
====  ==========================================================  =====================================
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

#: The layers of the package, lowest first (see the module docstring); within a layer, modules may
#: import one another only as long as there is no cycle.
LAYERS: tuple[tuple[str, ...], ...] = (
    ("paper", "involute", "equations", "codegen", "_derived", "spectra", "indicators", "parallel"),
    ("parameters",),
    ("geometry",),
    ("mesh", "tooth_stiffness"),
    ("friction",),
    ("system",),
    ("modal", "periodic", "simulation", "sweep", "revolution"),
    ("studies", "cracked_tooth"),
    ("identification", "variants", "scorecard"),
    ("figures",),
    ("widgets",),
    ("__main__",),
)

_LAZY = {
    "derive_equations": "equations",
    "DOF_NAMES": "equations",
    "gear_system": "system",
    "friction_power": "system",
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
    "friction_factors", "friction_force", "friction_torques", *_LAZY,
]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
    raise AttributeError(f"module 'gearlib' has no attribute {name!r}")
