"""What might the paper have computed? Readings of its model, each in one run or both, scored.

Each *reading* is a way the paper's MATLAB code could differ from the model as derived: an equation
read as printed, a unit slip, a different load sharing, another plotted quantity, a start-up transient
instead of the steady state. Each is a field of :class:`~gearlib.model.parameters.GearParameters` or
a choice of what is read off the response -- never a copy of the model.

The paper's headline is a difference between two runs, without and with friction (mu0 = 0.1), and
a model written in steps may have computed them with two codes: the friction run needs each pair's
normal force, which the frictionless code never had. So a :class:`Hypothesis` says which run a
reading changes (``run``): both, the friction run only, or the frictionless run only. A reading that
changes only friction terms (:data:`~gearlib.model.parameters.FRICTION_ONLY_FIELDS`) has one variant: without friction it does
nothing. A plotted velocity is tried in both runs only: one run in m/s and the other in m/s^2 would
make every ratio carry a unit.

Each hypothesis is scored against the paper's *fingerprint*: numbers that do not depend on the
unreported unit of its amplitudes (ratios), in two groups --

* the friction effect: the Y peak ratio with / without friction (the paper: more than 2), the Y
  harmonics' ratios with / without, and X next to Y with friction;
* the frictionless shape: Y's 2x and 3x GMF and its peak next to 1x GMF without friction.

:data:`HELD_OUT` numbers are set aside before the search runs: no score uses them, and the winner's
prediction of them is reported (:attr:`Reconstruction.held_out_matched`), a check against a search
that tries many readings fitting a few numbers by chance.

The score is the root-mean-square of log10(ours / paper) over the scored numbers (0: the paper's
numbers; 1: a factor of ten off on average); for the Y peak ratio, which the paper gives only as a
lower bound, only a shortfall counts. Three controls say where an effect comes from
(:class:`Reconstruction`): the frictionless run's Y peak over ours (the model changed before friction
enters), the friction run's code at mu0 = 0 over the frictionless run (the effect needs no friction:
it is the change of code), and X without friction over X with it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from concurrent.futures import Executor
from dataclasses import dataclass, field, replace
from functools import lru_cache
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..model.parameters import FRICTION_ONLY_FIELDS, GearParameters
from ..model.system import Model, as_parameters, gear_system, model_constants
from ..paper import FRICTION_PEAK_FACTOR, PAPER
from ..solvers.periodic import ParametricInstabilityError, SteadyState
from ..solvers.revolution import RevolutionSteadyState
from ..solvers.response import Response, dof_index
from ..solvers.simulation import SimulationError, TimeResponse, simulate
from ..solvers.spectra import harmonic_amplitudes
from .comparison import steady_response
from .parallel import map_points

__all__ = ["Hypothesis", "HYPOTHESES", "READINGS", "RUNS", "QUANTITIES", "FINGERPRINT",
           "HELD_OUT", "SCORED", "MATCH_FACTOR", "Reconstruction", "reconstruct", "reconstruction_search",
           "fingerprint", "response_summary", "BEST_RECONSTRUCTION", "printed_x_acceleration", "X_CONTROL_LIMIT",
           "reconstruction_candidates", "best_reconstruction"]

#: A fingerprint number counts as matched within this factor of the paper's (the Y peak ratio, a lower
#: bound, only when it reaches it).
MATCH_FACTOR = 1.5

#: The winner of :func:`reconstruction_search` on the defaults, :func:`best_reconstruction` (a fact the
#: tests check by running the search, so that the scorecard can show it without searching again).
BEST_RECONSTRUCTION = "Eq. 17 as printed (friction run only) + Eq. 8 per pair, full C_m (friction run only)"

#: The paper shows no X response without friction (its Figs. 7 and 9); a hypothesis whose frictionless X
#: peak is more than this share of its X peak with friction (:attr:`Reconstruction.x_control`) explains
#: the paper's X by something other than friction.
X_CONTROL_LIMIT = 1.0 / MATCH_FACTOR

#: What may be read off the response as "the pinion's Y (X)". ``"Eq. 17 as printed"``: the pinion's
#: accelerations, X from Eq. (17) as printed (:func:`printed_x_acceleration`).
QUANTITIES = ("acceleration", "velocity", "gear acceleration", "relative acceleration", "Eq. 17 as printed")

#: Which run a hypothesis changes: ``"both"``, ``"with friction"`` (the friction run only: its code
#: differs, the frictionless run is ours) or ``"without friction"`` (the frictionless run only).
RUNS = ("both", "with friction", "without friction")
_CASES = ("without_friction", "with_friction")
_RUN_CASES = {"both": _CASES, "with friction": ("with_friction",), "without friction": ("without_friction",)}
_RUN_SUFFIX = {"both": "", "with friction": " (friction run only)", "without friction": " (frictionless run only)"}

_ORDERS = 3
#: Start-up transient: time integrated from rest (undeflected, at nominal speed) for this long, s.
STARTUP_SECONDS = 0.05


@dataclass(frozen=True)
class Hypothesis:
    """One way the paper's computation may have differed from the model as derived.

    Attributes
    ----------
    name, description : the hypothesis.
    changes : parameter changes.
    change_fn : further changes that depend on the base parameters (a module-level function, so that
        a hypothesis can be sent to a process pool), e.g. the arms' 1 / cos(alpha).
    quantity : what is read off as the pinion's motion (one of :data:`QUANTITIES`).
    start : ``"steady"`` (the periodic steady state, or the last 20 mesh periods of a run from static
        equilibrium) or ``"rest"`` (a run from rest, peaks and spectrum over the whole record).
    run : which run the changes apply to (one of :data:`RUNS`); the other run is the model as derived.
    parts : for two readings at once (:func:`reconstruction_search`'s pairs), the two, each with its
        own run; the fields above are then unused.
    """

    name: str
    description: str
    changes: dict[str, Any] = field(default_factory=dict)
    change_fn: Callable[[GearParameters], dict[str, Any]] | None = None
    quantity: str = "acceleration"
    start: str = "steady"
    run: str = "both"
    parts: tuple["Hypothesis", ...] = ()

    @property
    def readings(self) -> tuple["Hypothesis", ...]:
        """The single readings this hypothesis is made of (itself, or its parts)."""
        return self.parts or (self,)

    def _covering(self, case: str) -> tuple["Hypothesis", ...]:
        if case not in _CASES:
            raise ValueError(f"case={case!r} is invalid: valid values are {', '.join(map(repr, _CASES))}")
        return tuple(r for r in self.readings if case in _RUN_CASES[r.run])

    def changes_in(self, p: GearParameters, case: str) -> dict[str, Any]:
        """The parameter changes of the run ``case`` (``"without_friction"`` or ``"with_friction"``)."""
        out: dict[str, Any] = {}
        for r in self._covering(case):
            out.update(r.changes)
            out.update(r.change_fn(p) if r.change_fn else {})
        return out

    def parameters(self, p: GearParameters, case: str = "with_friction") -> GearParameters:
        """``p`` with the changes of the run ``case`` (by default the friction run)."""
        return p.replace(**self.changes_in(p, case))

    def quantity_in(self, case: str) -> str:
        """What is read off in the run ``case``."""
        return next((r.quantity for r in self._covering(case) if r.quantity != "acceleration"), "acceleration")

    def start_in(self, case: str) -> str:
        """How the run ``case`` starts."""
        return "rest" if any(r.start == "rest" for r in self._covering(case)) else "steady"

    @property
    def changed_fields(self) -> frozenset[str]:
        """The parameters its readings change, in either run."""
        return frozenset(k for r in self.readings
                         for k in (set(r.changes) | set(r.change_fn(GearParameters()) if r.change_fn else ())))

    @property
    def reading_names(self) -> tuple[str, ...]:
        """The names of the readings without their run (``"Eq. 8 per pair"`` for each run of it)."""
        return tuple(r.name[: len(r.name) - len(_RUN_SUFFIX[r.run])] for r in self.readings)


def _arms_with_pitch_radii(p: GearParameters) -> dict[str, Any]:
    return {"friction_arm_scale": 1.0 / math.cos(math.radians(p.alpha_deg))}


def _h(name: str, description: str, changes: dict[str, Any] | None = None, **kw: Any) -> Hypothesis:
    return Hypothesis(name, description, dict(changes or {}), **kw)


#: The readings, by name, each applied to both runs.
READINGS: dict[str, Hypothesis] = {h.name: h for h in (
    _h("ours", "the model as derived: equal load sharing, dissipative signs, equivalent-mass damping"),
    _h("Eq. 14 as printed", "the gear's friction torque with the sign printed in Eq. (14)",
       {"friction_torque_sign": "as-printed"}),
    _h("Eq. 12 as printed", "mesh damping 2 zeta sqrt(K_m (I_p + I_g)), Eq. (12) in SI numbers",
       {"damping_form": "as-printed"}),
    _h("Eq. 8 per pair", "Eq. (8) read literally: each pair carries K_m delta + C_m d(delta)/dt, summed; each "
       "pair's damping from its own stiffness (gearlib's per_pair_damping='pair')",
       {"mesh_force_form": "per-pair-sum"}),
    _h("Eq. 8 per pair, full C_m", "Eq. (8) read literally, each pair carrying the whole C_m of the mesh "
       "stiffness: sqrt(n) times the damping of 'Eq. 8 per pair'",
       {"mesh_force_form": "per-pair-sum", "per_pair_damping": "mesh"}),
    _h("no load sharing", "each pair's friction on the whole mesh force (Eq. 9 with N for N_i)",
       {"friction_load_sharing": "full-load"}),
    _h("one pair only", "friction of the pair that entered last only, on the whole mesh force",
       {"friction_load_sharing": "single-pair"}),
    _h("rpm in V_s", "the pinion's speed in rpm in Eq. (6): friction never changes sign",
       {"sliding_pinion_speed_scale": 60.0 / (2.0 * math.pi)}),
    _h("pitch radius in the arms", "arms measured with pitch instead of base radii: both 1/cos(alpha) longer",
       change_fn=_arms_with_pitch_radii),
    _h("arms in mm", "friction torque arms in mm where metres were meant (1000 x the torques)",
       {"friction_arm_scale": 1000.0}),
    _h("friction along the line of action", "the friction force in the y equations instead of x (torques kept)",
       {"friction_direction": "along-line"}),
    _h("regularised sign", "sgn(V_s) smoothed to tanh(V_s / 0.05 m/s) (smooth, still linear time-periodic)",
       {"friction_sign_width": 0.05}),
    _h("actual sliding velocity", "sgn(V_s) from the vibrating speeds (nonlinear; time integration)",
       {"sliding_velocity_source": "actual"}),
    _h("velocity plotted", "the velocity plotted instead of the acceleration", quantity="velocity"),
    _h("gear plotted", "the gear's motion plotted instead of the pinion's", quantity="gear acceleration"),
    _h("relative motion plotted", "pinion minus gear plotted", quantity="relative acceleration"),
    _h("Eq. 17 as printed", "the pinion's X from Eq. (17) as printed: bearing terms of y_p, so X has no "
       "restoring force of its own", quantity="Eq. 17 as printed"),
    _h("start-up transient", f"a run from rest over {STARTUP_SECONDS:g} s, transient included", start="rest"),
)}


def _has_run_variants(h: Hypothesis) -> bool:
    """Whether the reading can apply to one run only and differ from applying it to both: it changes
    the frictionless run, and is read in the unit both runs share (not the velocity)."""
    if h.name == "ours" or h.quantity == "velocity":
        return False
    return bool(h.changed_fields - FRICTION_ONLY_FIELDS) or h.quantity != "acceleration" or h.start != "steady"


def _in_run(h: Hypothesis, run: str) -> Hypothesis:
    where = {"with friction": "in the friction run only", "without friction": "in the frictionless run only"}[run]
    return replace(h, name=h.name + _RUN_SUFFIX[run], description=f"{h.description}; {where}", run=run)


#: Every single hypothesis of the search, by name: each reading of :data:`READINGS` in both runs, and
#: in one run only where that differs (``"... (friction run only)"``, ``"... (frictionless run only)"``).
HYPOTHESES: dict[str, Hypothesis] = {
    h.name: h for reading in READINGS.values()
    for h in ((reading, _in_run(reading, "with friction"), _in_run(reading, "without friction"))
              if _has_run_variants(reading) else (reading,))
}


def _paper_summary() -> dict[str, Any]:
    return {case: {dof: {"peak": PAPER[case][dof]["peak"], "harmonics": list(PAPER[case][dof]["harmonics"])}
                   for dof in ("y_p", "x_p")} for case in ("without_friction", "with_friction")}


def fingerprint(summary: dict[str, Any]) -> dict[str, float]:
    """The unit-free numbers of a with/without summary (:func:`response_summary`, or the paper's)."""
    y0, y1 = summary["without_friction"]["y_p"], summary["with_friction"]["y_p"]
    x1 = summary["with_friction"]["x_p"]
    out = {"Y peak, with / without": y1["peak"] / y0["peak"]}
    for k in range(_ORDERS):
        out[f"Y {k + 1}xGMF, with / without"] = y1["harmonics"][k] / y0["harmonics"][k]
    out["X peak with / Y peak without"] = x1["peak"] / y0["peak"]
    for k in range(_ORDERS):
        out[f"X / Y {k + 1}xGMF, with"] = x1["harmonics"][k] / y1["harmonics"][k]
    out["Y 2x / 1xGMF, without"] = y0["harmonics"][1] / y0["harmonics"][0]
    out["Y 3x / 1xGMF, without"] = y0["harmonics"][2] / y0["harmonics"][0]
    out["Y peak / 1xGMF, without"] = y0["peak"] / y0["harmonics"][0]
    return out


#: The paper's fingerprint (its Y peak ratio is the lower bound FRICTION_PEAK_FACTOR).
FINGERPRINT: dict[str, float] = fingerprint(_paper_summary())
_FRICTIONLESS = ("Y 2x / 1xGMF, without", "Y 3x / 1xGMF, without", "Y peak / 1xGMF, without")
_LOWER_BOUND = "Y peak, with / without"

#: Fingerprint numbers no score uses, set aside before the search with run-specific readings ran: X's
#: falling harmonics next to Y, and Y's third harmonic without friction (a level the readings that
#: leave the frictionless run alone cannot move). The winner's prediction of them is the held-out test.
HELD_OUT: tuple[str, ...] = ("X / Y 2xGMF, with", "X / Y 3xGMF, with", "Y 3x / 1xGMF, without")
#: The fingerprint numbers the scores use.
SCORED: tuple[str, ...] = tuple(k for k in FINGERPRINT if k not in HELD_OUT)


def _log_errors(values: dict[str, float]) -> dict[str, float]:
    errors = {}
    for key, paper in FINGERPRINT.items():
        ours = values[key]
        if not (math.isfinite(ours) and ours > 0.0):
            errors[key] = math.inf
        elif key == _LOWER_BOUND:
            errors[key] = max(0.0, math.log10(FRICTION_PEAK_FACTOR / ours))
        else:
            errors[key] = abs(math.log10(ours / paper))
    return errors


def _rms(values: Sequence[float]) -> float:
    return float(math.sqrt(sum(v * v for v in values) / len(values)))


def _dof(quantity: str, axis: str) -> tuple[str, str | None]:
    """The DOF a quantity reads, and the DOF subtracted from it (relative motion)."""
    pinion, gear = f"{axis}_p", f"{axis}_g"
    if quantity == "gear acceleration":
        return gear, None
    if quantity == "relative acceleration":
        return pinion, gear
    return pinion, None


def printed_x_acceleration(r: Response) -> tuple[NDArray[np.float64], NDArray[np.complex128] | None]:
    """The pinion's X acceleration that Eq. (17) *as printed* gives, from a response of the derived model.

    The printed equation carries y_p in its bearing terms: m_p x_p'' = F_f - c_xp y_p' - k_xp y_p. x_p
    feeds back into nothing (the other five equations do not contain it), so the other coordinates
    are the derived model's, and the printed X acceleration is ours plus
    (c_xp (x_p' - y_p') + k_xp (x_p - y_p)) / m_p. With no restoring force of its own, x_p itself
    drifts (its acceleration has a mean); the acceleration stays periodic.

    Returns the samples at ``r.t`` (m/s^2) and, for an exact steady state (mesh period or revolution), the exact complex Fourier
    coefficients c_k, k = 1.. (else None).
    """
    c = model_constants(r.params)
    k_x, c_x, m = c["k_xp"], c["c_xp"], c["m_p"]
    iy, ix = dof_index("y_p"), dof_index("x_p")
    if isinstance(r, (SteadyState, RevolutionSteadyState)):
        n_pos = gear_system(r.params).n_positions()  # reduced positions: s, y_p, y_g, x_p, x_g
        pos = lambda i: r.state[:, i - 1]  # noqa: E731 (reduced position of DOF i >= 2)
        vel = lambda i: r.state[:, n_pos + i]  # noqa: E731
        samples = r.acceleration[ix] + (c_x * (vel(ix) - vel(iy)) + k_x * (pos(ix) - pos(iy))) / m
        harmonics = _mesh_harmonics(r)
        k = np.arange(1, harmonics.shape[1] + 1)
        iw = 2j * math.pi * k * r.time_base.gmf_hz
        d = harmonics[ix] - harmonics[iy]  # of the accelerations: positions d / (i w)^2
        return samples, harmonics[ix] + (c_x * d / iw + k_x * d / iw**2) / m
    assert isinstance(r, TimeResponse)
    samples = r.acceleration[ix] + (c_x * (r.velocity[ix] - r.velocity[iy])
                                    + k_x * (r.displacement[ix] - r.displacement[iy])) / m
    return samples, None


def _mesh_harmonics(r: SteadyState | RevolutionSteadyState) -> NDArray[np.complex128]:
    """Exact Fourier coefficients of the six accelerations at k x GMF, k = 1.., shape (6, n_k): a mesh-period
    steady state's own, or a revolution steady state's at the shaft orders k z_p."""
    if isinstance(r, SteadyState):
        return r.harmonics
    z = r.params.z_p
    k = np.arange(1, r.n_orders // z + 1)
    return r.shaft_harmonics[:, k * z - 1]


def _peak_and_harmonics(r: Response, quantity: str, axis: str, whole_record: bool) -> dict[str, Any]:
    """Peak and 1-3 x GMF amplitudes of what ``quantity`` reads off a response (SI units); of a time
    integration's last 20 mesh periods, or of its whole record."""
    i, j = (dof_index(d) if d else None for d in _dof(quantity, axis))
    gmf = r.time_base.gmf_hz
    k = np.arange(1, _ORDERS + 1)
    printed = quantity == "Eq. 17 as printed" and axis == "x"
    if printed:
        samples, coefficients = printed_x_acceleration(r)
        if coefficients is not None:
            return {"peak": float(np.max(np.abs(samples))), "harmonics": (2.0 * np.abs(coefficients[:_ORDERS])).tolist()}
    elif quantity == "Eq. 17 as printed":  # Y: the pinion's acceleration
        quantity = "acceleration"
    if isinstance(r, (SteadyState, RevolutionSteadyState)):
        harmonics = _mesh_harmonics(r)
        c = harmonics[i, :_ORDERS] - (harmonics[j, :_ORDERS] if j is not None else 0.0)
        if quantity == "velocity":
            c = c / (2j * math.pi * k * gmf)
            samples = r.state[:, gear_system(r.params).n_positions() + i]
        else:
            samples = r.acceleration[i] - (r.acceleration[j] if j is not None else 0.0)
        peak = float(np.max(np.abs(samples))) if quantity != "acceleration" or j is not None else r.peak_of(_dof(quantity, axis)[0])
        return {"peak": peak, "harmonics": (2.0 * np.abs(c)).tolist()}
    assert isinstance(r, TimeResponse)
    series = samples if printed else r.velocity[i] if quantity == "velocity" \
        else r.acceleration[i] - (r.acceleration[j] if j is not None else 0.0)
    window = slice(None) if whole_record else r.steady_window(20)
    x = series[window]
    per = round((1.0 / (r.t[1] - r.t[0])) / gmf)
    x = x[: (x.size // per) * per]
    return {"peak": float(np.max(np.abs(x))),
            "harmonics": harmonic_amplitudes(x, float(r.t[1] - r.t[0]), gmf, _ORDERS).tolist()}


def response_summary(without: Response, with_: Response, quantity: str = "acceleration",
                     whole_record: bool = False, *, quantity_without: str | None = None) -> dict[str, Any]:
    """The with/without summary the scorecard reads: peaks and 1-3 x GMF of Y and X (of a time
    integration's whole record with ``whole_record``, else of its last 20 mesh periods).

    ``quantity`` is read off both runs, or off the friction run only where ``quantity_without`` names
    what the frictionless run reads (a hypothesis that changes one run only).
    """
    quantity_without = quantity if quantity_without is None else quantity_without
    for name, value in (("quantity", quantity), ("quantity_without", quantity_without)):
        if value not in QUANTITIES:
            raise ValueError(f"{name}={value!r} is invalid: valid values are {', '.join(QUANTITIES)}")
    return {case: {f"{axis}_p": _peak_and_harmonics(r, q, axis, whole_record) for axis in ("y", "x")}
            for case, r, q in (("without_friction", without, quantity_without), ("with_friction", with_, quantity))}


@dataclass(frozen=True)
class Reconstruction:
    """One hypothesis, solved and scored.

    Attributes
    ----------
    hypothesis : what was assumed.
    params : the friction run's parameters (the hypothesis' changes of that run, and the base mu0).
    params_without : the frictionless run's parameters (mu0 = 0).
    stable : False if either run has no stable steady state (or its run blew up); the scores are
        then inf.
    method : "periodic", "periodic (smooth)", "time integration" or "run from rest" (of the friction
        run; the frictionless run is solved alike, or exactly where it is ours).
    summary : peaks and 1-3 x GMF of Y and X without and with friction, in the units of the quantity.
    values : the fingerprint of ``summary``.
    errors : |log10(ours / paper)| per fingerprint number (held-out numbers included).
    control : the frictionless run's Y peak (the pinion's acceleration, whatever is plotted) over that
        of ``"ours"``: 1 where the hypothesis leaves the model alone before friction enters.
    code_control : the friction run's *code* at mu0 = 0, read as the friction run is, over the
        frictionless run (Y peaks): 1 where the two runs differ only by friction; near the Y peak
        ratio, the effect needs no friction -- the change of code makes it.
    x_control : X peak without friction over X peak with it (0, as in the paper and ours: the X
        response needs friction; near 1, it does not come from friction).
    x_code_control : the friction run's code at mu0 = 0 over the friction run (X peaks): near 1, the
        friction run's X would be there without friction.
    bearings : the bearing stiffnesses (k_bx, k_by), N/m, fitted to the paper's two frequencies on the
        frictionless run's model and used in both runs (None: the base parameters' bearings).
    note : why it is unstable, if it is.
    """

    hypothesis: Hypothesis
    params: GearParameters
    stable: bool
    method: str
    summary: dict[str, Any] | None
    values: dict[str, float]
    errors: dict[str, float]
    control: float
    x_control: float = math.nan
    note: str = ""
    params_without: GearParameters | None = None
    code_control: float = math.nan
    x_code_control: float = math.nan
    bearings: tuple[float, float] | None = None

    def _within(self, keys: Sequence[str]) -> tuple[str, ...]:
        return tuple(k for k in keys
                     if (self.errors[k] == 0.0 if k == _LOWER_BOUND else self.errors[k] <= math.log10(MATCH_FACTOR)))

    @property
    def matched(self) -> tuple[str, ...]:
        """The scored fingerprint numbers within :data:`MATCH_FACTOR` of the paper's (the Y peak ratio:
        at least the paper's lower bound)."""
        return self._within(SCORED)

    @property
    def held_out_matched(self) -> tuple[str, ...]:
        """The :data:`HELD_OUT` numbers it predicts within :data:`MATCH_FACTOR`."""
        return self._within(HELD_OUT)

    @property
    def friction_score(self) -> float:
        """RMS log10 error of the scored friction-effect numbers."""
        return _rms([self.errors[k] for k in SCORED if k not in _FRICTIONLESS]) if self.stable else math.inf

    @property
    def frictionless_score(self) -> float:
        """RMS log10 error of the scored frictionless-shape numbers."""
        return _rms([self.errors[k] for k in SCORED if k in _FRICTIONLESS]) if self.stable else math.inf

    @property
    def score(self) -> float:
        """RMS log10 error over the scored fingerprint (:data:`SCORED`)."""
        return _rms([self.errors[k] for k in SCORED]) if self.stable else math.inf

    @property
    def held_out_score(self) -> float:
        """RMS log10 error over the held-out numbers (:data:`HELD_OUT`)."""
        return _rms([self.errors[k] for k in HELD_OUT]) if self.stable else math.inf

    @property
    def x_from_friction(self) -> bool:
        """True if its X response needs friction, as the paper's does: X with friction, and without it
        at most :data:`X_CONTROL_LIMIT` of that."""
        return self.stable and math.isfinite(self.x_control) and self.x_control <= X_CONTROL_LIMIT


def _run_from_rest(q: GearParameters) -> TimeResponse:
    z0 = np.zeros(2 * gear_system(q).n_positions(reduced=False))
    return simulate(q, t_end=STARTUP_SECONDS, method="LSODA", rtol=1e-7, samples_per_period=64, initial_state=z0)


@lru_cache(maxsize=256)
def _run(q: GearParameters, start: str) -> tuple[Response, str]:
    # Cached: readings of what is plotted share their runs with the model they read, and every pair
    # repeats the runs of its parts (responses are not changed by their readers).
    return (_run_from_rest(q), "run from rest") if start == "rest" else steady_response(q)


@lru_cache(maxsize=16)
def _baseline_peak(p: GearParameters) -> float:
    """Our frictionless Y peak, the controls' reference: solved once per base, not per hypothesis."""
    return steady_response(p.replace(mu0=0.0))[0].peak_of("y_p")


@lru_cache(maxsize=32)
def _fitted_bearings(q0: GearParameters) -> tuple[float, float]:
    """k_bx, k_by that put the frictionless model's modes at the paper's two frequencies
    (:func:`gearlib.studies.identification.fit_bearing_stiffness`, its default modes)."""
    from .identification import fit_bearing_stiffness

    fit = fit_bearing_stiffness(q0)
    return fit.k_bx, fit.k_by


def _modal_model(q: GearParameters) -> GearParameters:
    """The parts of ``q`` the linear modal analysis sees (friction off, its fields at the defaults), so
    that readings sharing them share one bearing fit."""
    d = GearParameters()
    return q.replace(mu0=0.0, **{f: getattr(d, f) for f in FRICTION_ONLY_FIELDS})


def reconstruct(model: Model, hypothesis: Hypothesis | str, *, fit_bearings: bool = False) -> Reconstruction:
    """Solve and score one hypothesis on the model's parameters (their mu0 is the friction run's).

    ``fit_bearings``: refit the bearing stiffnesses, which the paper omits, to its two reported
    frequencies on the hypothesis' frictionless model (modal frequencies only, never the response
    numbers being explained), and use them in both runs.
    """
    p = as_parameters(model)
    h = _named(hypothesis) if isinstance(hypothesis, str) else hypothesis
    for r in h.readings:
        if r.quantity not in QUANTITIES or r.start not in ("steady", "rest") or r.run not in RUNS:
            raise ValueError(f"hypothesis {r.name!r}: quantity must be one of {', '.join(QUANTITIES)}, start "
                             f"'steady' or 'rest', and run one of {', '.join(RUNS)}")
    q_with = h.parameters(p, "with_friction")
    q_without = h.parameters(p, "without_friction").replace(mu0=0.0)
    bearings = None
    if fit_bearings:
        bearings = _fitted_bearings(_modal_model(q_without))
        q_with, q_without = (q.replace(k_bx=bearings[0], k_by=bearings[1]) for q in (q_with, q_without))
    start_with, start_without = h.start_in("with_friction"), h.start_in("without_friction")
    try:
        with_, method = _run(q_with, start_with)
        code_at_zero = _run(q_with.replace(mu0=0.0), start_with)[0]
        same = q_without == q_with.replace(mu0=0.0) and start_without == start_with
        without = code_at_zero if same else _run(q_without, start_without)[0]
    except (ParametricInstabilityError, SimulationError) as exc:
        inf = {k: math.inf for k in FINGERPRINT}
        return Reconstruction(h, q_with, False, "none", None, inf, inf, math.nan, note=str(exc).split(";")[0],
                              params_without=q_without, bearings=bearings)
    read = {"without_friction": (without, start_without), "with_friction": (with_, start_with)}
    summary = {case: {f"{axis}_p": _peak_and_harmonics(r, h.quantity_in(case), axis, start == "rest")
                      for axis in ("y", "x")} for case, (r, start) in read.items()}
    at_zero = {f"{axis}_p": _peak_and_harmonics(code_at_zero, h.quantity_in("with_friction"), axis,
                                                start_with == "rest")["peak"] for axis in ("y", "x")}
    values = fingerprint(summary)
    y_without = _peak_and_harmonics(without, "acceleration", "y", start_without == "rest")["peak"]
    x_without, x_with = (summary[case]["x_p"]["peak"] for case in _CASES)
    y_run_without = summary["without_friction"]["y_p"]["peak"]
    return Reconstruction(
        h, q_with, True, method, summary, values, _log_errors(values),
        control=y_without / _baseline_peak(p),
        x_control=x_without / x_with if x_with > 0.0 else math.nan,
        params_without=q_without,
        code_control=at_zero["y_p"] / y_run_without if y_run_without > 0.0 else math.nan,
        x_code_control=at_zero["x_p"] / x_with if x_with > 0.0 else math.nan,
        bearings=bearings,
    )


def reconstruction_candidates(results: Sequence[Reconstruction]) -> list[Reconstruction]:
    """``results`` other than ``"ours"`` whose X response needs friction (:attr:`Reconstruction.x_from_friction`),
    best score first: a better score bought with an X the paper's frictionless figures do not show
    does not count."""
    return sorted((r for r in results if r.hypothesis.name != "ours" and r.x_from_friction),
                  key=lambda r: (r.score, r.hypothesis.name))


def best_reconstruction(results: Sequence[Reconstruction]) -> Reconstruction:
    """The first of :func:`reconstruction_candidates`."""
    candidates = reconstruction_candidates(results)
    if not candidates:
        raise ValueError("results hold no stable hypothesis other than 'ours' whose X needs friction")
    return candidates[0]


def _fields_in(h: Hypothesis, case: str) -> frozenset[str]:
    return frozenset().union(*(r.changed_fields for r in h._covering(case)))


def _combined(a: Hypothesis, b: Hypothesis) -> Hypothesis | None:
    """Both hypotheses at once, each in its own run; None where they cannot combine: the same reading
    twice, two plotted quantities in one run, or one parameter set twice in one run."""
    if set(a.reading_names) & set(b.reading_names):
        return None
    for case in _CASES:
        if a.quantity_in(case) != "acceleration" and b.quantity_in(case) != "acceleration":
            return None
        if _fields_in(a, case) & _fields_in(b, case):
            return None
    return Hypothesis(f"{a.name} + {b.name}", f"{a.description}; {b.description}", parts=a.readings + b.readings)


def _named(name: str) -> Hypothesis:
    """A hypothesis of :data:`HYPOTHESES` by name, or a pair of them, ``"a + b"``."""
    if name in HYPOTHESES:
        return HYPOTHESES[name]
    parts = name.split(" + ")
    combined = _combined(HYPOTHESES[parts[0]], HYPOTHESES[parts[1]]) \
        if len(parts) == 2 and all(x in HYPOTHESES for x in parts) else None
    if combined is None:
        raise ValueError(f"hypothesis {name!r} is unknown: valid names are those of gearlib.HYPOTHESES "
                         f"({len(HYPOTHESES)}, e.g. {', '.join(list(HYPOTHESES)[:4])}), or two of them joined "
                         "by ' + ' that can combine")
    return combined


def reconstruction_search(model: Model | None = None, names: Sequence[str] | None = None, *,
                          pairs_of_best: int = 4, fit_bearings: bool = False,
                          executor: Executor | None = None) -> list[Reconstruction]:
    """Every hypothesis (default :data:`HYPOTHESES`: each reading in both runs and in one run only),
    then each of the ``pairs_of_best`` best single hypotheses other than ``"ours"`` paired with every
    stable single hypothesis it can combine with, ranked by score (best first).

    ``fit_bearings``: see :func:`reconstruct`. ``executor``: see :mod:`gearlib.studies.parallel`.
    """
    p = GearParameters() if model is None else as_parameters(model)
    if not (isinstance(pairs_of_best, int) and pairs_of_best >= 0):
        raise ValueError(f"pairs_of_best={pairs_of_best!r} is invalid: a whole number >= 0")
    chosen = [_named(n) for n in (HYPOTHESES if names is None else names)]
    fit = [fit_bearings] * len(chosen)
    singles = map_points(_reconstruct_point, [p] * len(chosen), chosen, fit, executor=executor)
    ranked = [r.hypothesis for r in sorted((r for r in singles if r.hypothesis.name != "ours" and r.stable),
                                           key=lambda r: (r.score, r.hypothesis.name))]
    pairs, seen = [], set()
    for i, a in enumerate(ranked[:pairs_of_best]):
        for b in ranked:
            key = frozenset((a.name, b.name))
            if b is not a and key not in seen and (c := _combined(a, b) if ranked.index(b) > i else _combined(b, a)):
                seen.add(key)
                pairs.append(c)
    combos = map_points(_reconstruct_point, [p] * len(pairs), pairs, [fit_bearings] * len(pairs), executor=executor)
    return sorted(list(singles) + list(combos), key=lambda r: (r.score, r.hypothesis.name))


def _reconstruct_point(p: GearParameters, h: Hypothesis, fit_bearings: bool) -> Reconstruction:
    return reconstruct(p, h, fit_bearings=fit_bearings)
