"""The studies: the questions the chapters ask of the model, each solved once and returned as a result.

A study runs the solvers over a set of parameters and returns a frozen dataclass that holds its
grid and its results and answers the questions a reader asks of them. Figures draw a study's result;
they never solve.

``comparison`` (with and without friction; over the damping ratio), ``modal_studies`` (the mean
system; bearing stiffness), ``sweep`` (speed, stability maps), ``identification`` (the omitted
bearing stiffness), ``variants`` (readings of the friction model), ``scorecard`` (the paper's
numbers against ours), ``cracked_tooth`` (a root crack), ``parallel`` (executors).

The names of the former module ``gearlib.studies`` (gearlib 0.1) are still found here.
"""

from .._lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "comparison": ("balance_load", "FrictionComparison", "friction_comparison", "DampingStudy", "damping_study",
                   "DAMPING_FORMS"),
    "modal_studies": ("MeanSystemResponse", "mean_system_response", "UNDAMPED_RATIO", "StiffnessScan",
                      "positive_stiffnesses", "bearing_stiffness_scan"),
    "..solvers.response": ("Response",),
})
