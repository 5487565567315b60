"""gearlib: the 6-DOF spur-gear model of Hamad, Brethee & Ibrahim (2021), corrected and tested.

The front door: everything a chapter or a script needs is a name of this package, of
:mod:`gearlib.figures` (the figures) or of :mod:`gearlib.widgets` (the widgets), imported on first
use, so ``import gearlib`` stays light. Every function that needs the model takes the parameters or
the model built from them once (``gear_system(p)``); every result carries its parameters and its time
base. The book's chapter "API reference" has a page per module.

Tasks
-----
Build a pair
    ``GearParameters`` (Table 1 by default), ``paper_parameters``, ``gear_pair_from_design`` (your own
    pair from teeth, module, face width, material, speed, torque), ``gear_system``, ``gear_geometry``.
Mesh and tooth stiffness
    ``mesh_stiffness``, ``mean_mesh_stiffness``, ``pair_stiffness``, ``pe_mesh_stiffness``,
    ``tooth_compliances``, ``ToothProperties``, ``STIFFNESS_MODELS``, ``iso6336_stiffness``,
    ``stiffness_model_comparison``.
Friction
    ``friction_arms``, ``sliding_velocity``, ``friction_factors``, ``friction_force``,
    ``friction_torques``, ``friction_power``.
Equations of motion
    ``derive_equations``, ``printed_equations``.
Modes
    ``modal_analysis``, ``frequency_response``, ``mean_system_response``, ``bearing_stiffness_scan``.
Steady state and time response
    ``periodic_steady_state``, ``floquet_multipliers``, ``is_stable``, ``simulate``,
    ``revolution_steady_state``, ``error_steady_state``.
Spectra
    ``amplitude_spectrum``, ``harmonic_amplitudes``, ``peak_amplitude``.
Friction studies
    ``friction_comparison``, ``damping_study``, ``friction_variant_study``, ``friction_bound``,
    ``friction_stability``, ``reconstruction_search``.
A cracked tooth
    ``Crack``, ``max_crack_depth``, ``cracked_mesh``, ``crack_depth_sweep``, ``crack_indicators``,
    ``condition_indicators``.
Detection
    ``manufacturing_errors``, ``diagnostic_indicators``, ``DetectionSettings``, ``detection_study``,
    ``fit_pod`` (a90 and a90/95 from hit/miss data), ``detection_sensitivity`` (a90/95 under each
    assumption varied one at a time).
Sweeps and executors
    ``speed_sweep``, ``stability_map``, ``identification_study``, ``map_points`` (every parameter
    study takes ``executor=``, any ``concurrent.futures.Executor``).
The paper's numbers
    ``PAPER``, ``scorecard``.
Figures and widgets
    :mod:`gearlib.figures` (one function per figure, ``harmonic_bars_figure``, ...) and
    :mod:`gearlib.widgets` (``spectra_widget``, ...).

Names are imported on first use: the solvers import SciPy when called, the derivation's numeric form
is generated code (``gearlib.model.codegen``), and SymPy is imported only by code that derives.
The model core needs NumPy, SciPy and SymPy; ``gearlib.figures`` adds Matplotlib and
``gearlib.widgets`` ipywidgets (the extras ``gearlib[figures]`` and ``gearlib[widgets]``).

The folders are the layers (``LAYERS``, enforced by ``tests/test_layers.py``): a module imports
only from its own folder or from a folder below it, and never in a cycle: ``paper`` (the paper's
reported numbers), ``stored_results`` (what the live copy loads instead of recomputing), ``model/`` (parameters, design, geometry, mesh, tooth stiffness, friction, the
SymPy derivation and its generated form, the built system), ``solvers/`` (modes, steady states,
time integration, spectra, indicators), ``studies/`` (the questions the chapters ask),
``figures/``, ``course_kit``, ``widgets/``, ``__main__`` (the command line).
"""

from __future__ import annotations

from ._lazy import attach
from ._moved import install as _install_moved_paths

__version__ = "0.2.0"

#: The layers, lowest first: top-level folders and modules of the package (see the docstring).
LAYERS: tuple[tuple[str, ...], ...] = (
    ("paper", "_lazy", "_moved", "stored_results", "_precomputed"),
    ("model",),
    ("solvers",),
    ("studies",),
    ("figures",),
    ("course_kit",),
    ("widgets",),
    ("__main__",),
)

#: module (relative to gearlib) -> the names the front door exports from it.
EXPORTS: dict[str, tuple[str, ...]] = {
    ".stored_results": ("precomputed",),
    ".paper": ("PAPER", "PAPER_FIGURES", "PRINTED_CONTACT_RATIO", "PAPER_FREQUENCIES_HZ", "FRICTION_PEAK_FACTOR"),
    # the model
    ".model.parameters": ("GearParameters", "PARAMETER_NAMES", "TABLE_1_FIELDS", "FRICTION_ONLY_FIELDS",
                          "parse_assignment", "parameters_of", "takes_model"),
    ".model.design": ("Material", "STEEL", "GearDesign", "gear_pair_from_design", "paper_parameters", "ASSUMED_INPUTS",
                      "STIFFNESS_REFERENCES"),
    ".model.involute": ("contact_path",),
    ".model.geometry": ("Geometry", "TimeBase", "gear_geometry", "contact_path_of", "contact_ratio_of",
                        "valid_addendum_range"),
    ".model.mesh": ("MeshSegment", "contact_positions", "pairs_in_contact", "mesh_stiffness", "mesh_damping",
                    "mean_mesh_stiffness", "static_mesh_load", "mesh_damping_coefficient", "mesh_segments",
                    "switching_times", "period_average", "pitch_point_times", "zero_sliding_arm"),
    ".model.tooth_stiffness": ("ToothProperties", "StiffnessModel", "STIFFNESS_MODELS", "CLAMPS", "Crack", "ToothGeometry", "PairToothGeometry", "ToothCompliances",
                               "tooth_geometry", "max_crack_depth", "pair_stiffnesses", "cracked_pairs",
                               "tooth_compliances", "pair_stiffness", "pe_mesh_stiffness"),
    ".model.iso6336": ("ISO6336Stiffness", "iso6336_stiffness", "iso6336_single_pair_stiffness"),
    ".model.friction": ("FrictionFactors", "friction_arms", "sliding_velocity", "friction_coefficients",
                        "friction_factors", "friction_force", "friction_torques", "gear_torque_sign"),
    ".model.equations": ("SymbolicModel", "derive_equations", "printed_equations", "DOF_NAMES",
                         "REDUCED_POSITION_NAMES", "latex_lines", "matrix_entries_latex", "dot_notation",
                         "model_symbols", "FreeBodies", "free_bodies", "SecondOrderForm", "second_order_form",
                         "ReducedPositions", "reduced_positions", "FirstOrderForm", "first_order_form"),
    ".model.system": ("GearSystem", "SegmentMatrices", "MeshCoefficients", "Model", "gear_system", "as_system",
                      "as_parameters", "bearing_damping", "model_constants", "parameter_values", "friction_power",
                      "mean_friction_power"),
    ".model.revolution_mesh": ("CoefficientFunction", "PeriodClass", "RevolutionMesh", "paper_period_class",
                               "paper_revolution_mesh", "coefficients_with_stiffness"),
    ".model.manufacturing": ("ErrorLoads", "error_loads", "IsoTolerances", "iso1328_tolerances", "ManufacturingErrors", "manufacturing_errors",
                             "no_errors", "ERROR_BASIS_NAMES", "error_basis", "error_amplitudes",
                             "static_transmission_error", "hunting_period", "GRADES"),
    # the solvers
    ".solvers.response": ("Response", "dof_index"),
    ".solvers.modal": ("Mode", "ModalAnalysis", "FrequencyResponse", "modal_analysis", "frequency_response"),
    ".solvers.periodic": ("SteadyState", "ParametricInstabilityError", "periodic_steady_state",
                          "floquet_multipliers", "is_stable"),
    ".solvers.period_maps": ("PropagatorCache",),
    ".solvers.revolution": ("RevolutionSteadyState", "revolution_steady_state", "revolution_steady_states",
                            "as_revolution_mesh"),
    ".solvers.error_response": ("ErrorSteadyState", "error_steady_state", "ERROR_OUTPUTS"),
    ".solvers.simulation": ("TimeResponse", "SimulationError", "simulate", "static_equilibrium"),
    ".solvers.spectra": ("Spectrum", "amplitude_spectrum", "harmonic_amplitudes", "peak_amplitude"),
    ".solvers.green": ("PeriodicGreenKernel", "periodic_green_kernel"),
    ".solvers.indicators": ("ConditionIndicators", "condition_indicators", "difference_signal",
                            "order_amplitudes", "kurtosis", "regular_orders"),
    ".solvers.diagnostics": ("time_synchronous_average", "residual_signal", "difference_signals", "regular_signal",
                             "Demodulation", "demodulate", "DiagnosticIndicators", "diagnostic_indicators",
                             "DIAGNOSTIC_INDICATORS", "moment_kurtosis"),
    # the studies
    ".studies.parallel": ("map_points",),
    ".studies.comparison": ("balance_load", "FrictionComparison", "friction_comparison", "steady_response", "DampingStudy",
                            "damping_study", "DAMPING_FORMS", "SMOOTH_PANELS"),
    ".studies.modal_studies": ("MeanSystemResponse", "mean_system_response", "StiffnessScan",
                               "bearing_stiffness_scan"),
    ".studies.sweep": ("SpeedSweep", "StabilityMap", "speed_sweep", "stability_map", "resonance_speeds"),
    ".studies.identification": ("BearingFit", "DEFAULT_FIT_MODES", "VALLEY_TOLERANCE", "highest_mode_bound_hz",
                                "fit_bearing_stiffness", "eigenvalue_list_hz", "IdentificationStudy",
                                "identification_study"),
    ".studies.variants": ("VARIANTS", "VariantResult", "friction_variant_study"),
    ".studies.scorecard": ("FIGURE_VERDICTS", "figure_verdicts", "BASES", "ScoreRow", "score_rows", "verdict",
                           "scorecard", "fitted_modes"),
    ".studies.forensics": ("FrictionLoads", "friction_loads", "FrictionBound", "friction_bound", "bound_reach",
                           "FrictionStability", "friction_stability", "StabilityBorder", "stability_border",
                           "BoundOverInputs", "bound_over_inputs"),
    ".studies.reconstruction": ("Hypothesis", "HYPOTHESES", "READINGS", "RUNS", "HELD_OUT",
                                "SCORED", "QUANTITIES", "FINGERPRINT", "MATCH_FACTOR", "Reconstruction",
                                "reconstruct", "reconstruction_search", "fingerprint", "response_summary", "printed_x_acceleration",
                                "BEST_RECONSTRUCTION", "X_CONTROL_LIMIT", "reconstruction_candidates",
                                "best_reconstruction"),
    ".studies.cracked_tooth": ("CrackedMesh", "cracked_mesh", "CrackSweep", "crack_depth_sweep", "crack_indicators",
                               "INDICATOR_NAMES"),
    ".studies.stiffness_models": ("CRACK_FRACTIONS", "PairCase", "book_pair", "wu2008_pair",
                                  "StiffnessModelResult", "StiffnessModelComparison", "stiffness_model_comparison"),
    ".studies.pod": ("PodCurve", "fit_pod", "Z_95"),
    ".studies.detection": ("DETECTION_SIGNALS", "SIGNAL_LABELS", "DetectionSettings", "DetectionStudy",
                           "detection_study", "detection_studies", "SOLVE_FIELDS", "noise_levels", "noise_stream", "NOISE_ROLES", "NOISE_MODELS", "BASELINES",
                           "SENSOR_FLOOR"),
    ".studies.detection_sensitivity": ("Assumption", "SENSITIVITY_ASSUMPTIONS", "SensitivityRow",
                                       "DetectionSensitivity", "detection_sensitivity"),
}

__getattr__, __dir__, __all__ = attach(__name__, {k.lstrip("."): v for k, v in EXPORTS.items()})
_install_moved_paths()
