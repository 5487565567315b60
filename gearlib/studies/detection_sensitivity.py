"""How far the answer of the detection study reaches: a90/95 under each assumption varied one at a time.

The smallest detectable crack (:meth:`DetectionStudy.a90_95 <gearlib.studies.detection.DetectionStudy.a90_95>`:
by any indicator at the familywise thresholds, 90 % detection with 95 % confidence) rests on choices the
paper does not make and a diagnostician could make otherwise: what limits the measurement, how many
revolutions are averaged, how accurate the gears are, the false-alarm rate accepted, what a record is
judged against, the load, the tooth-stiffness model, the shaft orders removed. :func:`detection_sensitivity`
varies each one from the book's settings, the others held, and reports a90/95 of each signal at each
friction coefficient, with the false-alarm rate measured on independent healthy gears.

The variants that differ only in what is made of the responses (noise, thresholds, baseline, orders
removed) share one solve (:func:`~gearlib.studies.detection.detection_studies`); those on the same mesh
(other grades, other averages) share its period maps. A variant is the study
:func:`~gearlib.studies.detection.detection_study` gives for it, to the last digit (tested).
"""

from __future__ import annotations

from collections.abc import Sequence
from concurrent.futures import Executor
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.parameters import GearParameters
from ..model.system import Model, as_parameters
from ..model.tooth_stiffness import STIFFNESS_MODELS, ToothProperties
from ..solvers.period_maps import PropagatorCache
from .detection import SOLVE_FIELDS, DetectionSettings, detection_studies
from .parallel import map_points

__all__ = ["Assumption", "SENSITIVITY_ASSUMPTIONS", "SensitivityRow", "DetectionSensitivity",
           "detection_sensitivity"]


@dataclass(frozen=True)
class Assumption:
    """One assumption of the detection study, set to one value.

    Attributes
    ----------
    name : what is assumed ("noise model", "ISO grade", ...).
    value : its value, as a table shows it.
    settings : the :class:`~gearlib.studies.detection.DetectionSettings` fields it changes, as
        (field, value) pairs.
    load : factor on both torques T_p and T_g (1: the paper's).
    stiffness_model : key of :data:`~gearlib.model.tooth_stiffness.STIFFNESS_MODELS` of the teeth.
    """

    name: str
    value: str
    settings: tuple[tuple[str, object], ...] = ()
    load: float = 1.0
    stiffness_model: str = "book"

    def __post_init__(self) -> None:
        known = {f for f in DetectionSettings.__dataclass_fields__}
        bad = [k for k, _ in self.settings if k not in known]
        if bad:
            raise ValueError(f"settings field {bad[0]!r} is invalid: one of {', '.join(sorted(known))}")
        if not (isinstance(self.load, (int, float)) and 0.1 <= self.load <= 10.0):
            raise ValueError(f"load={self.load!r} is invalid: a factor on the torques from 0.1 to 10")
        if self.stiffness_model not in STIFFNESS_MODELS:
            raise ValueError(f"stiffness_model={self.stiffness_model!r} is invalid: one of "
                             + ", ".join(STIFFNESS_MODELS))

    def applied(self, base: DetectionSettings) -> DetectionSettings:
        """``base`` with this assumption's settings (a ValueError names a value out of range)."""
        return replace(base, **dict(self.settings))

    def parameters(self, p: GearParameters) -> GearParameters:
        """``p`` at this assumption's load (both torques scaled)."""
        return p if self.load == 1.0 else p.replace(T_p=self.load * p.T_p, T_g=self.load * p.T_g)

    def tooth(self) -> ToothProperties | None:
        """The teeth of this assumption's stiffness model (None: the book's, as the studies default)."""
        return None if self.stiffness_model == "book" else ToothProperties.from_model(self.stiffness_model)


#: The book's settings, then each assumption varied on its own (the book's values: common noise, 10
#: revolutions, grade 6, 5 % false alarms, fleet baseline, the paper's load, the book's teeth, shaft
#: orders 1-2 removed).
SENSITIVITY_ASSUMPTIONS: tuple[Assumption, ...] = (
    Assumption("the book's settings", "as above"),
    Assumption("noise model", "per channel", (("noise_model", "per-channel"),)),
    Assumption("noise model", "sensor floor", (("noise_model", "sensor-floor"),)),
    Assumption("revolutions averaged", "50", (("n_revolutions", 50),)),
    Assumption("revolutions averaged", "200", (("n_revolutions", 200),)),
    Assumption("ISO grade", "4", (("grade", 4),)),
    Assumption("ISO grade", "8", (("grade", 8),)),
    Assumption("false alarms", "1 %", (("false_alarm", 0.01),)),
    Assumption("baseline", "same gear", (("baseline", "same-gear"),)),
    Assumption("load", "half", load=0.5),
    Assumption("load", "double", load=2.0),
    *(Assumption("tooth stiffness", STIFFNESS_MODELS[k].label, stiffness_model=k)
      for k in STIFFNESS_MODELS if k != "book"),
    Assumption("shaft orders removed", "none", (("low_shaft_orders", 0),)),
    Assumption("shaft orders removed", "1-3", (("low_shaft_orders", 3),)),
)


@dataclass(frozen=True)
class SensitivityRow:
    """The answer under one assumption.

    Attributes
    ----------
    assumption : what was varied.
    a90_95 : a90/95 per signal and mu0, m, shape (n_sig, n_mu); NaN where none lies within the depths
        studied (no PoD fit, or a bound beyond the deepest crack).
    false_alarm : the false-alarm rate of the familywise thresholds on the independent healthy gears,
        shape (n_sig, n_mu) (NaN where the signal has nothing to detect).
    """

    assumption: Assumption
    a90_95: NDArray[np.float64]
    false_alarm: NDArray[np.float64]


@dataclass(frozen=True)
class DetectionSensitivity:
    """a90/95 of the detection study under each assumption varied one at a time.

    Attributes
    ----------
    params : the gear pair (at the paper's load; a row's load is its own).
    settings : the book's settings, from which each row departs.
    depths : crack depths studied, m.
    mu0 : friction coefficients, shape (n_mu,).
    signals : the signals, along the rows' first axis.
    rows : one per assumption, the book's settings first.
    """

    params: GearParameters
    settings: DetectionSettings
    depths: NDArray[np.float64]
    mu0: NDArray[np.float64]
    signals: tuple[str, ...]
    rows: tuple[SensitivityRow, ...]

    def _at(self, signal: str, mu0: float) -> tuple[int, int]:
        if signal not in self.signals:
            raise ValueError(f"signal={signal!r} is invalid: one of {', '.join(self.signals)}")
        at = np.flatnonzero(np.isclose(self.mu0, mu0))
        if at.size == 0:
            raise ValueError(f"mu0={mu0!r} is invalid: one of {', '.join(f'{m:g}' for m in self.mu0)}")
        return self.signals.index(signal), int(at[0])

    def a90_95(self, signal: str, mu0: float) -> NDArray[np.float64]:
        """a90/95 of ``signal`` at ``mu0`` in every row, m (NaN: none within the depths studied)."""
        k, i = self._at(signal, mu0)
        return np.array([r.a90_95[k, i] for r in self.rows])

    def found(self, signal: str, mu0: float) -> NDArray[np.bool_]:
        """Per row: does ``signal`` find a crack within the depths studied at ``mu0``?"""
        return np.isfinite(self.a90_95(signal, mu0))

    def smaller(self, signal: str, than: str, mu0: float) -> NDArray[np.bool_]:
        """Per row: does ``signal`` find a smaller crack than ``than`` at ``mu0`` (a crack found beats
        none found; neither found is not smaller)?"""
        a, b = (np.nan_to_num(self.a90_95(s, mu0), nan=np.inf) for s in (signal, than))
        return a < b

    def span_over_mu0(self, signal: str) -> NDArray[np.float64]:
        """Per row: how far ``signal``'s a90/95 moves over the friction coefficients, m (NaN where it
        finds no crack at some mu0)."""
        k, _ = self._at(signal, float(self.mu0[0]))
        a = np.array([r.a90_95[k] for r in self.rows])
        return a.max(axis=-1) - a.min(axis=-1)

    def labels(self, where: ArrayLike) -> list[str]:
        """The rows where ``where`` (a boolean per row) holds, as "name: value"."""
        w = np.asarray(where, dtype=bool)
        if w.shape != (len(self.rows),):
            raise ValueError(f"where must be one boolean per row ({len(self.rows)}), not shape {w.shape}")
        return [f"{r.assumption.name}: {r.assumption.value}" for r, ok in zip(self.rows, w) if ok]


def _mesh_task(p: GearParameters, depths: NDArray[np.float64], mus: NDArray[np.float64],
               signals: tuple[str, ...], assumption: Assumption,
               groups: tuple[tuple[DetectionSettings, ...], ...]) -> list[list[tuple[NDArray, NDArray]]]:
    """The studies of one mesh (the load and teeth of ``assumption``), a group of settings per solve,
    sharing the period maps: per group, per settings, (a90/95, measured false alarms) of shape
    (n_sig, n_mu) each."""
    p, tooth = assumption.parameters(p), assumption.tooth()
    cache = PropagatorCache()
    out = []
    for group in groups:
        studies = detection_studies(p, depths, mus, settings=group, signals=signals, tooth=tooth, cache=cache)
        rows = []
        for st in studies:
            a = np.array([[st.a90_95(s, i) for i in range(mus.size)] for s in signals])
            fa = np.array([[np.nan if np.all(np.isnan(st.validation[i, k])) else st.false_alarm_check(s, None, i)[0]
                            for i in range(mus.size)] for k, s in enumerate(signals)])
            rows.append((a, fa))
        out.append(rows)
    return out


def detection_sensitivity(model: Model, depths: ArrayLike, mu0: ArrayLike = (0.0, 0.1, 0.3), *,
                          assumptions: Sequence[Assumption] = SENSITIVITY_ASSUMPTIONS,
                          settings: DetectionSettings | None = None,
                          signals: tuple[str, ...] = ("y_p", "x_p"),
                          executor: Executor | None = None) -> DetectionSensitivity:
    """a90/95 of ``signals`` at each ``mu0`` under each of ``assumptions`` (the module docstring), for
    crack ``depths`` (m) within every stiffness model's limit. ``settings``: the book's settings the
    assumptions depart from (default :class:`~gearlib.studies.detection.DetectionSettings`).
    ``executor``: runs the meshes (load and tooth) in parallel (:func:`~gearlib.studies.parallel.map_points`).

    Raises
    ------
    ValueError
        No assumptions, or a bad depth, mu0, signal or settings value (named).
    """
    p = as_parameters(model)
    base = DetectionSettings() if settings is None else settings
    rows_in = tuple(assumptions)
    if not rows_in or not all(isinstance(a, Assumption) for a in rows_in):
        raise ValueError(f"assumptions={assumptions!r} is invalid: one or more Assumption")
    d = np.asarray(depths, dtype=float).ravel()
    mus = np.asarray(mu0, dtype=float).ravel()
    variant = [a.applied(base) for a in rows_in]
    # meshes (load, teeth) -> solves (SOLVE_FIELDS) -> the rows that share them
    meshes: dict[tuple[float, str], dict[tuple, list[int]]] = {}
    for n, (a, s) in enumerate(zip(rows_in, variant)):
        key = tuple(getattr(s, f) for f in SOLVE_FIELDS)
        meshes.setdefault((a.load, a.stiffness_model), {}).setdefault(key, []).append(n)
    tasks = [tuple(solves.values()) for solves in meshes.values()]
    results = map_points(
        _mesh_task, [p] * len(tasks), [d] * len(tasks), [mus] * len(tasks), [tuple(signals)] * len(tasks),
        [rows_in[solves[0][0]] for solves in tasks],  # any row of the mesh gives its load and teeth
        [tuple(tuple(variant[n] for n in group) for group in solves) for solves in tasks],
        executor=executor)
    found: dict[int, tuple[NDArray, NDArray]] = {}
    for solves, result in zip(tasks, results):
        for group, values in zip(solves, result):
            found.update(zip(group, values))
    rows = tuple(SensitivityRow(a, *found[n]) for n, a in enumerate(rows_in))
    return DetectionSensitivity(p, base, d, mus, tuple(signals), rows)
