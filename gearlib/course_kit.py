"""Every figure of the paper as the book regenerates it, one file per paper figure (for slides).

:data:`PAPER_FIGURE_SET` maps each figure of Hamad, Brethee & Ibrahim (2021) -- those of
:data:`gearlib.paper.PAPER_FIGURES` and the two drawings, Fig. 1 (the meshing) and Fig. 4 (the
model) -- to the chapter that regenerates it and to the figure function and study call that chapter
uses, with the chapter's inputs. :func:`write_paper_figures` writes them all; ``python -m gearlib
figures --out DIR`` is its command line.

Where a chapter shows two figures of the paper in one figure -- Figs. 3a/3b (the two panels of
``friction_force_torque_figure``), Figs. 7/8 and 9/10 (the panels without and with friction of
``time_response_figure`` and ``spectrum_figure``, stacked Y without, Y with, X without, X with) --
each file is that book figure reduced to the paper figure's panels (the others taken out, the
figure made shorter, the legend keeping the entries of the panels kept), with the tick and axis
labels the shared axes had left to the other panels. The figures are the book's: 3.5 in wide, text
of at least 12 pt (``gearlib.figures._style``), so they read on a slide too.

:data:`CHAPTER_FIGURE_SET` holds the chapters' own figures, those that are not the paper's (the
forensics chapter's bound, stability and fingerprint, the detection chapter's probability, spread,
smallest-crack and POD figures, ...), each drawn by the chapter's call with the chapter's inputs;
:func:`write_chapter_figures` writes them, ``python -m gearlib figures --chapter NAME`` (or
``--chapter all``) on the command line.

``layout="slides"`` (``--layout slides``) writes the same figures for a 16:9 slide instead of a
book column: 13.33 x 7.5 in (a 1920 x 1080 slide at 144 dpi), the panels side by side (four in a
2 x 2 grid), the same 12 pt text, which is then 24 px on a 1080p screen.

Output is deterministic: SVG ids are salted with a fixed string and no date is written into SVG or
PDF files, so two runs give byte-identical files.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import cached_property
from typing import Any
from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from .figures._style import figure_legend, styled
from .model.geometry import gear_geometry
from .model.parameters import GearParameters, takes_model
from .solvers.simulation import TimeResponse, simulate
from .studies.comparison import FrictionComparison, friction_comparison
from .studies.detection import DetectionSettings, DetectionStudy, detection_study
from .studies.forensics import FrictionBound, FrictionStability, StabilityBorder, friction_bound, \
    friction_stability, stability_border
from .studies.identification import identification_study
from .studies.modal_studies import MeanSystemResponse, bearing_stiffness_scan, mean_system_response
from .studies.reconstruction import Reconstruction, reconstruction_candidates, reconstruction_search
from .model.tooth_stiffness import max_crack_depth
from .figures.detection import detection_probability_figure, indicator_spread_figure, pod_curve_figure, \
    smallest_detectable_figure
from .figures.forensics import fingerprint_figure, friction_bound_figure, friction_stability_figure
from .figures.friction import friction_arms_figure, friction_power_figure, sliding_velocity_figure
from .figures.modes import modes_vs_bearing_stiffness_figure
from .figures.scorecard import damping_assumption_figure, identification_figure, paper_vs_ours_figure
from .figures.sweep import convergence_check_figure, floquet_multipliers_figure, order_plot_figure, \
    stability_chart_figure
from .figures.cracked_tooth import crack_indicator_figure, cracked_mesh_stiffness_figure, pair_stiffness_figure, \
    revolution_signal_figure, sideband_figure
from .figures.detection import processing_figure, real_gear_spectrum_figure
from .figures.response import periodic_check_figure, transient_figure
from .figures.stiffness_models import stiffness_models_figure
from .model.design import gear_pair_from_design
from .model.manufacturing import manufacturing_errors, no_errors
from .model.mesh import static_mesh_load
from .solvers.error_response import error_steady_state
from .solvers.periodic import SteadyState, floquet_multipliers, periodic_steady_state
from .solvers.revolution import revolution_steady_state
from .studies.comparison import damping_study
from .studies.cracked_tooth import CrackedMesh, crack_depth_sweep, cracked_mesh
from .studies.detection import noise_levels
from .studies.scorecard import score_rows
from .studies.stiffness_models import book_pair, stiffness_model_comparison
from .studies.sweep import resonance_speeds, speed_sweep, stability_map
from .figures.friction import friction_force_torque_figure
from .figures.geometry import meshing_schematic
from .figures.model import six_dof_schematic
from .figures.modes import frequency_response_figure
from .figures.response import harmonic_bars_figure, spectrum_figure, time_response_figure
from .figures.stiffness import mesh_stiffness_figure

__all__ = [
    "PaperFigure", "PAPER_FIGURE_SET", "ChapterFigure", "CHAPTER_FIGURE_SET", "FORMATS", "LAYOUTS", "PNG_DPI",
    "SLIDE_SIZE_IN", "draw_paper_figure", "draw_chapter_figure", "save_figure", "write_paper_figures",
    "write_chapter_figures", "KIT_CHAPTERS", "DETECTION_MU0", "YOUR_GEAR_PAIR",
]

#: Layouts of the course kit: the book's column, or a 16:9 slide.
LAYOUTS: tuple[str, ...] = ("book", "slides")
#: Size of a slide figure, inches: 16:9, a 1920 x 1080 slide at 144 dpi.
SLIDE_SIZE_IN = (13.333, 7.5)

#: File formats :func:`write_paper_figures` writes.
FORMATS: tuple[str, ...] = ("svg", "pdf", "png")
#: Resolution of the PNG files (slides), dots per inch.
PNG_DPI = 200
#: Fixed salt of the ids in SVG files (Matplotlib's default is random per run).
SVG_HASH_SALT = "gearlib-paper-figures"
#: Per-format savefig keywords: no dates, so that the files do not change from run to run.
_SAVE_KW: dict[str, dict[str, object]] = {
    "svg": {"metadata": {"Date": None}},
    "pdf": {"metadata": {"CreationDate": None}},
    "png": {"dpi": PNG_DPI},
}

#: The spectra chapter's time integration (book/spectra.ipynb): 40 ms from the static equilibrium,
#: FFT over the last 32 mesh periods, lines up to 10 x GMF.
SPECTRA_RUN = {"t_end": 0.04, "method": "LSODA", "rtol": 1e-8, "samples_per_period": 64}
SPECTRA_PERIODS = 32
SPECTRA_ORDERS = 10


class _Studies:
    """The studies the figures draw, for one parameter set, each solved once on first use."""

    def __init__(self, p: GearParameters) -> None:
        self.p = p

    @cached_property
    def comparison(self) -> FrictionComparison:
        """Without (mu0 = 0) and with friction: the exact steady states for the paper's model."""
        return friction_comparison(self.p)

    @cached_property
    def mean_system(self) -> MeanSystemResponse:
        return mean_system_response(self.p)

    @cached_property
    def runs(self) -> tuple[TimeResponse, TimeResponse]:
        """The spectra chapter's time integrations without and with friction."""
        return simulate(self.p.replace(mu0=0.0), **SPECTRA_RUN), simulate(self.p, **SPECTRA_RUN)

    # the chapters' own studies, with the chapters' inputs (the chapter named on each)
    @cached_property
    def bound(self) -> FrictionBound:  # book/forensics.ipynb
        mus = np.unique(np.append(np.geomspace(0.01, 0.99, 24), self.p.mu0))
        return friction_bound(self.p, mus)

    @cached_property
    def stability(self) -> tuple[FrictionStability, StabilityBorder]:  # book/forensics.ipynb
        mu_grid, arm_scales = np.linspace(0.02, 0.9, 12), np.geomspace(1, 500, 12)
        return friction_stability(self.p, mu_grid, arm_scales), stability_border(self.p)

    @cached_property
    def reconstructions(self) -> list[Reconstruction]:  # book/forensics.ipynb
        return reconstruction_search(self.p)

    @cached_property
    def detection(self) -> DetectionStudy:  # book/crack_detection.ipynb
        depths = np.linspace(0.2e-3, 0.95 * max_crack_depth(self.p), 18)
        return detection_study(self.p, depths, DETECTION_MU0, settings=DetectionSettings())

    @cached_property
    def steady(self) -> SteadyState:
        """The steady state of the parameters (with their friction), the chapters' ``ss``."""
        return periodic_steady_state(self.p)

    @cached_property
    def transient_run(self) -> TimeResponse:  # book/time_response.ipynb: 30 ms from equilibrium
        return simulate(self.p, t_end=0.03, method="LSODA", rtol=1e-8, samples_per_period=64)

    @cached_property
    def cracked_pair(self) -> tuple[CrackedMesh, CrackedMesh]:  # book/cracked_tooth.ipynb
        """The healthy mesh and the mesh with a crack of half the model's limit."""
        return cracked_mesh(self.p, 0.0), cracked_mesh(self.p, 0.5 * max_crack_depth(self.p))

    @cached_property
    def cracked_revolutions(self) -> tuple[Any, Any]:  # book/cracked_tooth.ipynb
        healthy, cracked = self.cracked_pair
        return revolution_steady_state(healthy.mesh), revolution_steady_state(cracked.mesh)

    @cached_property
    def example_signals(self) -> list[Any]:  # book/crack_detection.ipynb
        """The pinion's Y over one revolution: a 1 mm crack on a perfect gear, an as-made gear
        without and with it, and with a 1.8 mm crack (the processing figure's)."""
        p, settings = self.p, DetectionSettings()
        one_gear = manufacturing_errors(p, settings.grade, 1, seed=7)
        solve = dict(n_revolutions=1, outputs=("y_p",), samples_per_period=settings.samples_per_period)
        runs = [error_steady_state(cracked_mesh(p, 1.0e-3).mesh, no_errors(p), **solve),
                error_steady_state(cracked_mesh(p, 0.0).mesh, one_gear, **solve),
                error_steady_state(cracked_mesh(p, 1.0e-3).mesh, one_gear, **solve),
                error_steady_state(cracked_mesh(p, 1.8e-3).mesh, one_gear, **solve)]
        return [r.averages["y_p"][0] for r in runs]

    @property
    def detection_mu_index(self) -> int:
        """The index of the parameters' mu0 in :data:`DETECTION_MU0` (0.1 in the book)."""
        return int(np.argmin(np.abs(DETECTION_MU0 - self.p.mu0)))


# --- the builders: the chapters' calls --------------------------------------------------------------
def _meshing(s: _Studies) -> Figure:  # book/gear_pair.ipynb
    return meshing_schematic(s.p, t=0.25 * gear_geometry(s.p).mesh_period)


def _stiffness(s: _Studies) -> Figure:  # book/mesh_stiffness.ipynb
    return mesh_stiffness_figure(s.p, n_periods=3)


def _friction(s: _Studies) -> Figure:  # book/friction.ipynb
    return friction_force_torque_figure(s.p, n_periods=1)


def _model(s: _Studies) -> Figure:  # book/equations.ipynb
    return six_dof_schematic(p=s.p)


def _velocity(s: _Studies) -> Figure:  # book/linear_modes.ipynb
    return frequency_response_figure(s.mean_system, "velocity")


def _acceleration(s: _Studies) -> Figure:  # book/linear_modes.ipynb
    return frequency_response_figure(s.mean_system, "acceleration")


def _time_response(s: _Studies) -> Figure:  # book/time_response.ipynb
    c = s.comparison
    return time_response_figure(c.without, c.with_, n_periods=5)


def _spectra(s: _Studies) -> Figure:  # book/spectra.ipynb
    c = s.comparison
    exact = (c.without, c.with_) if c.method == "periodic" else None
    without, with_ = s.runs
    return spectrum_figure(without, with_, exact=exact,  # type: ignore[arg-type]
                           n_periods=SPECTRA_PERIODS, orders=SPECTRA_ORDERS)


def _harmonics(s: _Studies) -> Figure:  # book/spectra.ipynb
    c = s.comparison
    return harmonic_bars_figure(c.without, c.with_)


@dataclass(frozen=True)
class PaperFigure:
    """One figure of the paper: its number, a file-name slug, the chapter and the builder.

    ``rows`` select the panels of a book figure that shows more than this paper figure (the grid rows
    of its one column of axes); None keeps the whole figure.
    """

    number: str
    slug: str
    chapter: str
    builder: Callable[[_Studies], Figure]
    rows: tuple[int, ...] | None = None

    @property
    def stem(self) -> str:
        """File name without suffix: ``fig02_mesh_stiffness``, ``fig03a_friction_force``, ..."""
        m = re.fullmatch(r"(\d+)([a-z]?)", self.number)
        assert m is not None, self.number
        return f"fig{int(m[1]):02d}{m[2]}_{self.slug}"


#: Every figure of the paper the book regenerates, in the paper's order.
PAPER_FIGURE_SET: tuple[PaperFigure, ...] = (
    PaperFigure("1", "meshing_geometry", "gear_pair", _meshing),
    PaperFigure("2", "mesh_stiffness", "mesh_stiffness", _stiffness),
    PaperFigure("3a", "friction_force", "friction", _friction, rows=(0,)),
    PaperFigure("3b", "friction_torque", "friction", _friction, rows=(1,)),
    PaperFigure("4", "six_dof_model", "equations", _model),
    PaperFigure("5", "velocity_response", "linear_modes", _velocity),
    PaperFigure("6", "acceleration_response", "linear_modes", _acceleration),
    # time_response_figure and spectrum_figure stack Y without, Y with, X without, X with friction.
    PaperFigure("7", "time_response_without_friction", "time_response", _time_response, rows=(0, 2)),
    PaperFigure("8", "time_response_with_friction", "time_response", _time_response, rows=(1, 3)),
    PaperFigure("9", "spectra_without_friction", "spectra", _spectra, rows=(0, 2)),
    PaperFigure("10", "spectra_with_friction", "spectra", _spectra, rows=(1, 3)),
    PaperFigure("11", "harmonic_amplitudes", "spectra", _harmonics),
)
_BY_NUMBER = {f.number: f for f in PAPER_FIGURE_SET}


#: The detection chapter's friction coefficients (book/crack_detection.ipynb).
DETECTION_MU0 = np.array([0.0, 0.05, 0.1, 0.2, 0.3])


# --- the chapters' own figures -----------------------------------------------------------------------
def _friction_arms(s: _Studies) -> Figure:  # book/friction.ipynb
    return friction_arms_figure(s.p, n_periods=2)


def _sliding_velocity(s: _Studies) -> Figure:  # book/friction.ipynb
    return sliding_velocity_figure(s.p, n_periods=1)


def _friction_power(s: _Studies) -> Figure:  # book/friction.ipynb
    return friction_power_figure(s.p, n_periods=1)


def _bearing_scan(s: _Studies) -> Figure:  # book/linear_modes.ipynb
    return modes_vs_bearing_stiffness_figure(bearing_stiffness_scan(s.p, np.logspace(7, 9, 41)))


def _identification(s: _Studies) -> Figure:  # book/gaps.ipynb
    return identification_figure(identification_study(s.p))


def _bound(s: _Studies) -> Figure:  # book/forensics.ipynb
    return friction_bound_figure(s.bound)


def _stability(s: _Studies) -> Figure:  # book/forensics.ipynb
    return friction_stability_figure(*s.stability)


def _fingerprint(s: _Studies) -> Figure:  # book/forensics.ipynb
    results = s.reconstructions
    ours = next(r for r in results if r.hypothesis.name == "ours")
    top = reconstruction_candidates(results)[:3]
    return fingerprint_figure([ours, *top], ["ours"] + [f"reconstruction {k}" for k in (1, 2, 3)])


def _detection_probability(s: _Studies) -> Figure:  # book/crack_detection.ipynb
    i_mu = s.detection_mu_index
    return detection_probability_figure(s.detection, signals=("y_p", "x_p"), mu_indices=(0, i_mu, -1),
                                        reference=i_mu)


def _indicator_spread(s: _Studies) -> Figure:  # book/crack_detection.ipynb
    study, i_mu = s.detection, s.detection_mu_index
    smallest = study.smallest_detectable[i_mu, study.signals.index("y_p")]
    m_best = int(np.nanargmin(np.nan_to_num(smallest, nan=np.inf)))
    return indicator_spread_figure(study, study.indicators[m_best], smallest[m_best], mu_index=i_mu)


def _smallest_detectable(s: _Studies) -> Figure:  # book/crack_detection.ipynb
    return smallest_detectable_figure(s.detection)


def _pod_curves(s: _Studies) -> Figure:  # book/crack_detection.ipynb
    return pod_curve_figure(s.detection, mu_indices=(0, s.detection_mu_index, len(DETECTION_MU0) - 1))


def _convergence(s: _Studies) -> Figure:  # book/beyond.ipynb: 72 mesh periods from equilibrium
    run = simulate(s.p, t_end=72 * gear_geometry(s.p).mesh_period, method="LSODA", rtol=1e-9,
                   samples_per_period=64)
    return convergence_check_figure(periodic_steady_state(s.p, samples_per_period=64), run, dof="y_p")


def _multipliers(s: _Studies) -> Figure:  # book/beyond.ipynb: light damping, 4550 rpm
    n_unstable = 4550.0
    light = s.p.replace(zeta_mesh=0.0, zeta_bearing=0.002, n_p_rpm=n_unstable)
    return floquet_multipliers_figure({
        f"Table 1, {s.p.n_p_rpm:.0f} rpm": s.steady,
        f"$\\zeta_m$ = 0, $\\zeta_b$ = 0.002, {n_unstable:.0f} rpm": floquet_multipliers(light)})


def _orders(s: _Studies) -> Figure:  # book/beyond.ipynb
    sweep = speed_sweep(s.p, np.linspace(200.0, 3000.0, 300), orders=3)
    return order_plot_figure(sweep, resonance_speeds(s.p, orders=3), operating_rpm=s.p.n_p_rpm)


def _stability_chart(s: _Studies) -> Figure:  # book/beyond.ipynb
    p_map = s.p.replace(zeta_bearing=0.002)
    smap = stability_map(p_map, np.linspace(4000.0, 5000.0, 61), "zeta_mesh", np.linspace(0.0, 0.006, 13))
    n_principal = 2.0 * resonance_speeds(p_map.replace(zeta_mesh=0.0), orders=1)[1][-1]
    return stability_chart_figure(smap, speed_lines={r"$f_{mesh} = 2 f_n$": n_principal})


def _pair_stiffness(s: _Studies) -> Figure:  # book/cracked_tooth.ipynb
    q_max = max_crack_depth(s.p)
    return pair_stiffness_figure([cracked_mesh(s.p, q) for q in (0.0, 0.25 * q_max, 0.5 * q_max, 0.75 * q_max)])


def _cracked_mesh_stiffness(s: _Studies) -> Figure:  # book/cracked_tooth.ipynb
    return cracked_mesh_stiffness_figure(*s.cracked_pair)


def _revolution_signal(s: _Studies) -> Figure:  # book/cracked_tooth.ipynb
    return revolution_signal_figure(*s.cracked_revolutions)


def _sidebands(s: _Studies) -> Figure:  # book/cracked_tooth.ipynb
    return sideband_figure(*s.cracked_revolutions)


def _crack_indicators(s: _Studies) -> Figure:  # book/cracked_tooth.ipynb
    depths = np.linspace(0.0, 0.95 * max_crack_depth(s.p), 20)
    return crack_indicator_figure(crack_depth_sweep(s.p, depths, mu0=[0.0, s.p.mu0]))


def _real_gear_spectrum(s: _Studies) -> Figure:  # book/crack_detection.ipynb
    return real_gear_spectrum_figure(*s.example_signals[:3], s.p.z_p, gear_geometry(s.p).pinion_shaft_hz)


def _processing(s: _Studies) -> Figure:  # book/crack_detection.ipynb
    settings = DetectionSettings()
    sigma = noise_levels(s.p, settings, ("y_p",))["y_p"]
    rng = np.random.default_rng(11)
    on_average = sigma / np.sqrt(settings.n_revolutions)
    noisy = [x + rng.normal(0.0, on_average, x.size) for x in (s.example_signals[1], s.example_signals[3])]
    return processing_figure(*noisy, s.p.z_p)


def _friction_power_static(s: _Studies) -> Figure:  # book/equations.ipynb
    return friction_power_figure(s.p, n_periods=2.0, mesh_force=static_mesh_load(s.p))


def _damping(s: _Studies) -> Figure:  # book/gaps.ipynb
    return damping_assumption_figure(damping_study(s.p, np.linspace(0.02, 0.2, 10)))


def _paper_vs_ours(s: _Studies) -> Figure:  # book/scorecard.ipynb
    return paper_vs_ours_figure(score_rows(s.p))


def _stiffness_models(s: _Studies) -> Figure:  # book/stiffness_models.ipynb
    return stiffness_models_figure(stiffness_model_comparison(replace(book_pair(), params=s.p)))


def _transient(s: _Studies) -> Figure:  # book/time_response.ipynb
    return transient_figure(s.transient_run, s.steady)


def _periodic_check(s: _Studies) -> Figure:  # book/time_response.ipynb
    return periodic_check_figure(s.transient_run, s.steady, n_periods=2)


#: The pair of the chapter "Your gear pair" (book/your_gear_pair.ipynb), the arguments of
#: ``gear_pair_from_design``: the kit draws the chapter's own design, whatever its parameters.
YOUR_GEAR_PAIR: dict[str, Any] = {"z_pinion": 19, "z_gear": 48, "module": 3.2e-3, "face_width": 16e-3,
                                  "pinion_rpm": 1500, "pinion_torque": 100, "mu0": 0.1}


def _your_pair() -> Any:
    d = YOUR_GEAR_PAIR
    return gear_pair_from_design(d["z_pinion"], d["z_gear"], module=d["module"], face_width=d["face_width"],
                                 pinion_rpm=d["pinion_rpm"], pinion_torque=d["pinion_torque"], mu0=d["mu0"])


def _your_pair_harmonics(s: _Studies) -> Figure:  # book/your_gear_pair.ipynb
    design = _your_pair()
    return harmonic_bars_figure(periodic_steady_state(design.params.replace(mu0=0.0)),
                                periodic_steady_state(design.params))


def _your_pair_stiffness(s: _Studies) -> Figure:  # book/your_gear_pair.ipynb
    design = _your_pair()
    q_max = max_crack_depth(design.params, design.tooth)
    return pair_stiffness_figure([cracked_mesh(design.params, q, tooth=design.tooth)
                                  for q in (0.0, 0.25 * q_max, 0.5 * q_max, 0.75 * q_max)])


@dataclass(frozen=True)
class ChapterFigure:
    """One of a chapter's own figures (not the paper's): its chapter, a file-name slug, the builder."""

    chapter: str
    slug: str
    builder: Callable[[_Studies], Figure]

    @property
    def stem(self) -> str:
        """File name without suffix: ``forensics_friction_bound``, ..."""
        return f"{self.chapter}_{self.slug}"


#: The chapters' own figures, chapter by chapter in the book's order: with :data:`PAPER_FIGURE_SET`,
#: every figure of every chapter (``tests/test_cli.py`` checks each figure a chapter calls against
#: the two sets, ``tests/book/test_course_kit_figures.py`` each drawing against the chapter's). The
#: widgets' figures are not here: they are these figures at other slider values.
CHAPTER_FIGURE_SET: tuple[ChapterFigure, ...] = (
    ChapterFigure("friction", "friction_arms", _friction_arms),
    ChapterFigure("friction", "sliding_velocity", _sliding_velocity),
    ChapterFigure("friction", "friction_power", _friction_power),
    ChapterFigure("equations", "friction_power_static_load", _friction_power_static),
    ChapterFigure("linear_modes", "modes_vs_bearing_stiffness", _bearing_scan),
    ChapterFigure("time_response", "transient", _transient),
    ChapterFigure("time_response", "periodic_check", _periodic_check),
    ChapterFigure("beyond", "convergence_check", _convergence),
    ChapterFigure("beyond", "floquet_multipliers", _multipliers),
    ChapterFigure("beyond", "order_plot", _orders),
    ChapterFigure("beyond", "stability_chart", _stability_chart),
    ChapterFigure("gaps", "identification", _identification),
    ChapterFigure("gaps", "damping_assumption", _damping),
    ChapterFigure("scorecard", "paper_vs_ours", _paper_vs_ours),
    ChapterFigure("your_gear_pair", "harmonic_amplitudes", _your_pair_harmonics),
    ChapterFigure("your_gear_pair", "pair_stiffness", _your_pair_stiffness),
    ChapterFigure("cracked_tooth", "pair_stiffness", _pair_stiffness),
    ChapterFigure("cracked_tooth", "cracked_mesh_stiffness", _cracked_mesh_stiffness),
    ChapterFigure("cracked_tooth", "revolution_signal", _revolution_signal),
    ChapterFigure("cracked_tooth", "sidebands", _sidebands),
    ChapterFigure("cracked_tooth", "crack_indicators", _crack_indicators),
    ChapterFigure("stiffness_models", "stiffness_models", _stiffness_models),
    ChapterFigure("crack_detection", "real_gear_spectrum", _real_gear_spectrum),
    ChapterFigure("crack_detection", "processing", _processing),
    ChapterFigure("crack_detection", "detection_probability", _detection_probability),
    ChapterFigure("crack_detection", "indicator_spread", _indicator_spread),
    ChapterFigure("crack_detection", "smallest_detectable", _smallest_detectable),
    ChapterFigure("crack_detection", "pod_curves", _pod_curves),
    ChapterFigure("forensics", "friction_bound", _bound),
    ChapterFigure("forensics", "friction_stability", _stability),
    ChapterFigure("forensics", "fingerprint", _fingerprint),
)
#: The chapters :data:`CHAPTER_FIGURE_SET` draws figures of, in the book's order.
KIT_CHAPTERS: tuple[str, ...] = tuple(dict.fromkeys(f.chapter for f in CHAPTER_FIGURE_SET))


#: Height of a figure that does not scale with its panels (legend, axis labels), inches.
_FIXED_HEIGHT_IN = 1.2


@styled
def _keep_panels(fig: Figure, rows: tuple[int, ...]) -> None:
    """Keep the grid ``rows`` of ``fig``'s one column of axes, in a column of their own.

    The other axes are taken out and the figure made as much shorter; the kept ones get the tick and
    axis labels that sharing had left to the bottom axes, and the figure's legend (made by
    :func:`gearlib.figures._style.figure_legend`) only the entries of the kept panels.
    """
    grid = {}
    for ax in fig.axes:
        spec = ax.get_subplotspec()
        if spec is not None and ax.get_label() != "<colorbar>":
            grid[spec.rowspan.start] = ax
    n_rows = 1 + max(grid)
    bottom_label = grid[n_rows - 1].get_xlabel()
    kept = [grid[r] for r in sorted(rows)]
    for r, ax in grid.items():
        if r not in rows:
            ax.remove()
    gs = fig.add_gridspec(len(kept), 1)
    for i, ax in enumerate(kept):
        ax.set_subplotspec(gs[i, 0])
        last = i == len(kept) - 1
        ax.tick_params(labelleft=True, labelbottom=last)
        if last and not ax.get_xlabel():
            ax.set_xlabel(bottom_label)
    for leg in list(fig.legends):
        entries = getattr(leg, "gearlib_entries", None)
        if entries is None:
            continue
        keep = [(h, lab) for h, lab in entries if _drawn_in(h, kept)]
        ncols = getattr(leg, "_ncols", 1)
        leg.remove()
        if keep:
            figure_legend(fig, [h for h, _ in keep], [lab for _, lab in keep], ncols=ncols)
    w, h = fig.get_size_inches()
    fig.set_size_inches(w, _FIXED_HEIGHT_IN + (h - _FIXED_HEIGHT_IN) * len(kept) / n_rows)


def _drawn_in(handle: Any, kept: list[Any]) -> bool:
    """Whether a legend entry still shows in the ``kept`` axes: an artist of one of them, or a proxy
    that names the panels it stands for (``gearlib_axes``); a proxy naming none stays."""
    axes = getattr(handle, "gearlib_axes", None)
    if axes is None:
        axes = [handle.axes] if getattr(handle, "axes", None) is not None else None
    return axes is None or any(a in kept for a in axes)


def _panels(fig: Figure) -> list[Any]:
    """The figure's grid axes (not colorbars, secondary axes or insets), top to bottom."""
    grid = [ax for ax in fig.axes if ax.get_subplotspec() is not None and ax.get_label() != "<colorbar>"]
    return sorted(grid, key=lambda ax: (ax.get_subplotspec().rowspan.start, ax.get_subplotspec().colspan.start))


@styled
def _slide_layout(fig: Figure) -> None:
    """Re-lay ``fig`` for a 16:9 slide: its panels side by side (2 x 2 for four), every panel with its
    own tick and axis labels, the figure :data:`SLIDE_SIZE_IN`, laid out by the constrained engine."""
    panels = _panels(fig)
    n = len(panels)
    rows, cols = (2, 2) if n == 4 else (1, max(n, 1))
    labels = [(ax.get_xlabel() or next((a.get_xlabel() for a in panels if a.get_xlabel()), "")) for ax in panels]
    gs = fig.add_gridspec(rows, cols)
    for i, (ax, xlabel) in enumerate(zip(panels, labels)):
        ax.set_subplotspec(gs[i // cols, i % cols])
        ax.tick_params(labelleft=True, labelbottom=True)
        ax.set_xlabel(xlabel)
    fig.set_size_inches(*SLIDE_SIZE_IN)
    fig.set_layout_engine("constrained")


def _draw(entry: PaperFigure, studies: _Studies, layout: str = "book") -> Figure:
    fig = entry.builder(studies)
    if entry.rows is not None:
        _keep_panels(fig, entry.rows)
    if layout == "slides":
        _slide_layout(fig)
    return fig


def _check_layout(layout: str) -> None:
    if layout not in LAYOUTS:
        raise ValueError(f"layout={layout!r} is invalid: valid layouts are {', '.join(LAYOUTS)}")


@takes_model(arg="params")
def draw_paper_figure(number: str, params: GearParameters | None = None, layout: str = "book") -> Figure:
    """The book's version of the paper's figure ``number`` ("1", "2", "3a", ... "11"), laid out for
    the book's column or a slide (``layout``, one of :data:`LAYOUTS`)."""
    if number not in _BY_NUMBER:
        raise ValueError(f"number={number!r} is invalid: the paper's figures are {', '.join(_BY_NUMBER)}")
    _check_layout(layout)
    return _draw(_BY_NUMBER[number], _Studies(GearParameters() if params is None else params), layout)


@takes_model(arg="params")
def write_paper_figures(out_dir: str | Path, fmt: str = "svg", params: GearParameters | None = None,
                        layout: str = "book") -> list[Path]:
    """Write every figure of :data:`PAPER_FIGURE_SET` into ``out_dir`` (created if missing) as ``fmt``.

    Files are named ``fig<NN><letter>_<slug>.<fmt>``; returns their paths in the paper's order.
    ``params`` defaults to ``GearParameters()``, the book's inputs; ``layout`` is ``"book"`` (the
    chapters' figures) or ``"slides"`` (16:9, panels side by side). Every figure is saved by
    :func:`save_figure` (cropped to its drawing, as the book's pages show them) and then closed.
    """
    if fmt not in FORMATS:
        raise ValueError(f"fmt={fmt!r} is invalid: valid formats are {', '.join(FORMATS)}")
    _check_layout(layout)
    studies = _Studies(GearParameters() if params is None else params)
    return _save_all(out_dir, fmt, [(e.stem, lambda e=e: _draw(e, studies, layout)) for e in PAPER_FIGURE_SET])


def _save_all(out_dir: str | Path, fmt: str, drawings: list[tuple[str, Callable[[], Figure]]]) -> list[Path]:
    """Draw each ``(stem, draw)`` in turn, save it as ``<stem>.<fmt>`` in ``out_dir`` and close it."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for stem, draw in drawings:
        fig = draw()
        path = out / f"{stem}.{fmt}"
        try:
            save_figure(fig, path, fmt)
        finally:
            plt.close(fig)
        paths.append(path)
    return paths


def _chapter_entries(chapters: Sequence[str] | None) -> list[ChapterFigure]:
    if chapters is None:
        return list(CHAPTER_FIGURE_SET)
    unknown = [c for c in chapters if c not in KIT_CHAPTERS]
    if unknown:
        raise ValueError(f"chapters={unknown!r} is invalid: the chapters with figures of their own here are "
                         f"{', '.join(KIT_CHAPTERS)}")
    return [f for f in CHAPTER_FIGURE_SET if f.chapter in chapters]


@takes_model(arg="params")
def draw_chapter_figure(stem: str, params: GearParameters | None = None, layout: str = "book") -> Figure:
    """The chapter figure ``stem`` (a :attr:`ChapterFigure.stem`, e.g. ``"forensics_friction_bound"``),
    laid out for the book's column or a slide (``layout``, one of :data:`LAYOUTS`)."""
    by_stem = {f.stem: f for f in CHAPTER_FIGURE_SET}
    if stem not in by_stem:
        raise ValueError(f"stem={stem!r} is invalid: the chapter figures are {', '.join(by_stem)}")
    _check_layout(layout)
    return _draw_chapter(by_stem[stem], _Studies(GearParameters() if params is None else params), layout)


@takes_model(arg="params")
def write_chapter_figures(out_dir: str | Path, fmt: str = "svg", params: GearParameters | None = None,
                          layout: str = "book", chapters: Sequence[str] | None = None) -> list[Path]:
    """Write the chapters' own figures (:data:`CHAPTER_FIGURE_SET`, or those of ``chapters``, names of
    :data:`KIT_CHAPTERS`) into ``out_dir`` as ``fmt``, named ``<chapter>_<slug>.<fmt>``, as
    :func:`write_paper_figures` writes the paper's; returns their paths in the book's order. The
    forensics and detection figures solve their chapters' studies (about a minute together)."""
    if fmt not in FORMATS:
        raise ValueError(f"fmt={fmt!r} is invalid: valid formats are {', '.join(FORMATS)}")
    _check_layout(layout)
    entries = _chapter_entries(chapters)
    studies = _Studies(GearParameters() if params is None else params)
    return _save_all(out_dir, fmt, [(e.stem, lambda e=e: _draw_chapter(e, studies, layout)) for e in entries])


def _draw_chapter(entry: ChapterFigure, studies: _Studies, layout: str) -> Figure:
    fig = entry.builder(studies)
    if layout == "slides":
        _slide_layout(fig)
    return fig


def save_figure(fig: Figure, path: str | Path, fmt: str) -> None:
    """Save ``fig`` as ``fmt`` the way :func:`write_paper_figures` does: cropped, without dates, ids salted."""
    if fmt not in FORMATS:
        raise ValueError(f"fmt={fmt!r} is invalid: valid formats are {', '.join(FORMATS)}")
    with matplotlib.rc_context({"svg.hashsalt": SVG_HASH_SALT}):
        fig.savefig(path, format=fmt, bbox_inches="tight", **_SAVE_KW[fmt])  # type: ignore[arg-type]
