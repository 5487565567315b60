"""Figure functions: one per figure of the paper (and of the book), grouped by chapter topic.

The front door of the figures: every figure function is a name of this package
(``from gearlib.figures import spectrum_figure``), imported with its module on first use.

Every function takes a result (or parameters) and an optional Matplotlib ``Axes``/``Figure`` and
returns the ``Figure``. They draw; they never solve (a study or a solver computes what they draw).
The widgets' views (:class:`TimeResponseView`, :class:`SpectrumView`) are the exception to "one
call, one figure": built once, they update their figure in place on every slider move.
"""

try:
    import matplotlib  # noqa: F401
except ImportError as exc:  # pragma: no cover - exercised in a subprocess by the tests
    raise ImportError(
        "gearlib.figures needs matplotlib, which the model core does not: pip install 'gearlib[figures]'"
    ) from exc

from .._lazy import attach

#: module -> the names the figures' front door exports from it (each module's ``__all__``, tested).
EXPORTS: dict[str, tuple[str, ...]] = {
    "cracked_tooth": ("pair_stiffness_figure", "cracked_mesh_stiffness_figure", "revolution_signal_figure", "sideband_figure", "crack_indicator_figure", "crack_difference_figure"),
    "detection": ("real_gear_spectrum_figure", "processing_figure", "detection_probability_figure",
                  "smallest_detectable_figure", "INDICATOR_TITLES", "detection_table", "IndicatorSpreadView",
                  "pod_curve_figure", "pod_table", "a9095_table", "indicator_spread_figure", "sensitivity_table", "SPECTRUM_FLOOR_DB"),
    "forensics": ("friction_bound_figure", "friction_stability_figure", "reconstruction_table", "fingerprint_table",
                  "fingerprint_figure",
                  "reconstruction_scorecard_table"),
    "friction": ("friction_arms_figure", "sliding_velocity_figure", "friction_force_torque_figure", "friction_power_figure", "friction_summary_figure"),
    "geometry": ("parameter_table", "geometry_table", "design_table", "meshing_schematic"),
    "model": ("six_dof_schematic",),
    "modes": ("modal_table", "frequency_response_figure", "modes_vs_bearing_stiffness_figure"),
    "response": ("time_response_figure", "transient_figure", "periodic_check_figure", "spectrum_figure", "harmonic_bars_figure", "message_figure"),
    "response_views": ("TimeResponseView", "SpectrumView"),
    "scorecard": ("scorecard_table", "figure_table", "variant_table", "amplitude_rows", "paper_vs_ours_figure", "identification_figure", "damping_assumption_figure", "variant_response_figure"),
    "stiffness": ("mesh_stiffness_figure",),
    "stiffness_models": ("stiffness_models_figure", "stiffness_model_presets_table", "stiffness_model_table", "detection_by_model_table"),
    "sweep": ("convergence_check_figure", "floquet_multipliers_figure", "order_plot_figure", "stability_chart_figure", "DOF_LABELS", "PARAMETER_LABELS"),
}

__getattr__, __dir__, __all__ = attach(__name__, EXPORTS)
