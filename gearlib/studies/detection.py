"""Can a cracked tooth be found? Detection against the spread of real healthy gears.

A condition indicator detects a crack only if its value on a cracked gear stands out from its values on
healthy gears, which differ from each other through their manufacturing errors and the measurement
noise. The study, for each friction coefficient:

1. draws R healthy gear pairs of an ISO 1328 accuracy grade (:func:`gearlib.model.manufacturing.manufacturing_errors`)
   and solves each one's steady state exactly (:func:`gearlib.solvers.error_response.error_steady_state`),
   as the time-synchronous average over ``n_revolutions`` pinion revolutions;
2. adds the measurement noise. White noise of standard deviation sigma on the raw record averages to
   white noise of sigma / sqrt(n_revolutions) on the average (the record is sampled synchronously),
   so it is drawn on the average directly. sigma is set by ``snr_db`` against the RMS of the
   vibration of the perfect, frictionless healthy gear: one sensor noise for every accelerometer
   (pinion and gear bearings, Y and X) and every mu0, and its own for the transmission error;
3. computes the indicators of :mod:`gearlib.solvers.diagnostics` on each (NA4 against the mean residual
   variance of the healthy averages) and sets each indicator's threshold at the (1 - false alarm)
   quantile of its healthy values (one-sided: an alarm is a value above it);
4. does the same for R other gear pairs with a crack of each depth on one pinion tooth; the
   probability of detection is the share above the threshold, and the smallest detectable depth the
   smallest depth from which it stays at or above ``detection``.

Common random numbers: the cracked gears of every depth share one draw of errors and of noise (so the
curves over depth are smooth), independent of the healthy gears' draws; every friction coefficient sees
the same draws. Each signal's noise in each role has a stream of its own (:func:`noise_stream`), so a
number does not depend on what else a call asks for.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.manufacturing import GRADES, manufacturing_errors
from ..model.parameters import GearParameters, takes_model
from ..model.system import Model, as_parameters
from ..model.geometry import gear_geometry
from ..solvers.diagnostics import DIAGNOSTIC_INDICATORS, diagnostic_indicators
from ..solvers.response import dof_index
from ..solvers.error_response import ErrorSteadyState, error_steady_state
from ..solvers.period_maps import PropagatorCache
from ..solvers.revolution import revolution_steady_state
from ..model.tooth_stiffness import ToothProperties
from .cracked_tooth import cracked_mesh
from .pod import PodCurve, fit_pod

__all__ = ["DETECTION_SIGNALS", "SIGNAL_LABELS", "DetectionSettings", "DetectionStudy", "detection_study",
           "detection_studies", "SOLVE_FIELDS",
           "noise_levels", "noise_stream", "NOISE_ROLES", "NOISE_MODELS", "SENSOR_FLOOR", "BASELINES"]

#: The signals watched: accelerations of the pinion's and the gear's bearings, and the transmission error.
DETECTION_SIGNALS = ("y_p", "x_p", "y_g", "x_g", "transmission_error")
#: What each signal is, for tables and figures.
SIGNAL_LABELS = {"y_p": "pinion bearing, Y", "x_p": "pinion bearing, X", "y_g": "gear bearing, Y",
                 "x_g": "gear bearing, X", "transmission_error": "transmission error"}


@dataclass(frozen=True)
class DetectionSettings:
    """What the diagnostician has and accepts.

    Attributes
    ----------
    grade : ISO 1328 accuracy grade of both wheels (0 finest .. 12).
    snr_db : signal-to-noise ratio of the raw record, dB (20 log10 of RMS ratios; see the module docstring).
    n_revolutions : pinion revolutions averaged.
    false_alarm : share of healthy gears allowed above the threshold, in (0, 0.5).
    detection : probability of detection that counts as "detectable", in (0.5, 1).
    n_realisations : healthy (and cracked) gear pairs drawn, >= 20.
    samples_per_period : samples per mesh period (the record's rate: that times the GMF; 16 x 1435 Hz =
        23 kHz, a common acquisition rate, up to 8 x GMF).
    panels_per_period, gauss_points : the solver's quadrature (:func:`~gearlib.solvers.error_response.error_steady_state`);
        coarser than its defaults, which they match to below 1e-6 of the signal (tested), far below
        the noise.
    seed : seed of the draws (errors and noise).
    noise_model : what limits the measurement (:data:`NOISE_MODELS`): ``"common"`` (one sigma for every
        accelerometer at ``snr_db`` against the perfect frictionless gear's pinion Y, and its own for the
        transmission error: the book's first study), ``"per-channel"`` (background vibration at
        ``snr_db`` against each channel's own healthy RMS at the study's mu0), or ``"sensor-floor"``
        (the sensors' own noise, the same absolute sigma on every accelerometer and the encoders'
        quantisation on the transmission error: :data:`SENSOR_FLOOR`; ``snr_db`` is not used).
    baseline : what a record is judged against (:data:`BASELINES`): ``"fleet"`` (thresholds from other
        healthy gears: the indicators as they are) or ``"same-gear"`` (condition monitoring: each gear
        against its own healthy history of ``baseline_records`` records, which differ by the noise
        alone; an indicator is then its departure from that history in the history's standard
        deviations, and the threshold a quantile of the healthy gears' departures).
    baseline_records : records of each gear's healthy history (same-gear baseline), >= 10.
    low_shaft_orders : the shaft orders 1..low_shaft_orders removed with the mesh harmonics from the
        residual and difference signals (:func:`~gearlib.solvers.diagnostics.diagnostic_indicators`), 0 to 10:
        what a diagnostician strips as the shafts' own vibration (eccentricity, misalignment).
    """

    grade: int = 6
    snr_db: float = 20.0
    n_revolutions: int = 10
    false_alarm: float = 0.05
    detection: float = 0.9
    n_realisations: int = 200
    samples_per_period: int = 16
    panels_per_period: int = 8
    gauss_points: int = 4
    seed: int = 2026
    noise_model: str = "common"
    baseline: str = "fleet"
    baseline_records: int = 40
    low_shaft_orders: int = 2

    def __post_init__(self) -> None:
        checks = (
            ("grade", self.grade in GRADES and isinstance(self.grade, int), "an integer from 0 to 12"),
            ("snr_db", isinstance(self.snr_db, (int, float)) and -20.0 <= self.snr_db <= 80.0, "-20 to 80 dB"),
            ("n_revolutions", isinstance(self.n_revolutions, int) and 1 <= self.n_revolutions <= 1000, "1 to 1000"),
            ("false_alarm", isinstance(self.false_alarm, float) and 0.0 < self.false_alarm < 0.5, "(0, 0.5)"),
            ("detection", isinstance(self.detection, float) and 0.5 < self.detection < 1.0, "(0.5, 1)"),
            ("n_realisations", isinstance(self.n_realisations, int) and 20 <= self.n_realisations <= 100000,
             "20 to 100000"),
            ("samples_per_period", isinstance(self.samples_per_period, int) and 8 <= self.samples_per_period <= 256,
             "8 to 256"),
            ("panels_per_period", isinstance(self.panels_per_period, int) and 1 <= self.panels_per_period <= 64,
             "1 to 64"),
            ("gauss_points", isinstance(self.gauss_points, int) and 1 <= self.gauss_points <= 12, "1 to 12"),
            ("seed", isinstance(self.seed, int) and self.seed >= 0, "an integer >= 0"),
            ("noise_model", self.noise_model in NOISE_MODELS, "one of " + ", ".join(NOISE_MODELS)),
            ("baseline", self.baseline in BASELINES, "one of " + ", ".join(BASELINES)),
            ("baseline_records", isinstance(self.baseline_records, int) and 10 <= self.baseline_records <= 1000,
             "10 to 1000"),
            ("low_shaft_orders", isinstance(self.low_shaft_orders, int) and 0 <= self.low_shaft_orders <= 10,
             "0 to 10"),
        )
        for name, ok, valid in checks:
            if isinstance(getattr(self, name), bool) or not ok:
                raise ValueError(f"{name}={getattr(self, name)!r} is invalid: valid range is {valid}")


@dataclass(frozen=True)
class DetectionStudy:
    """Thresholds, detection probabilities and smallest detectable cracks.

    Attributes
    ----------
    params, settings : what was studied.
    depths : crack depths, m, shape (n_d,), increasing.
    mu0 : friction coefficients, shape (n_mu,).
    signals, indicators : the names along those axes.
    noise_rms : signal -> sigma of the raw record's noise (m/s^2, m for the transmission error).
    healthy : indicator values of the healthy gears, shape (n_mu, n_sig, n_ind, R).
    cracked : of the cracked ones, shape (n_mu, n_sig, n_ind, n_d, R).
    thresholds : (1 - false alarm) quantiles of ``healthy``, shape (n_mu, n_sig, n_ind).
    tooth : the tooth-stiffness model of the gears (:class:`~gearlib.model.tooth_stiffness.ToothProperties`).
    validation : indicator values of R other healthy gears, drawn independently of ``healthy`` (errors
        and noise), shape (n_mu, n_sig, n_ind, R): where the false-alarm rate of a threshold set on
        ``healthy`` is measured (:meth:`false_alarm_check`). Empty if the study made none.
    noise_sigma : sigma of the raw record's noise per mu0 and signal, shape (n_mu, n_sig); ``noise_rms``
        holds the first mu0's (the same at every mu0 but for the per-channel model).
    """

    params: GearParameters
    settings: DetectionSettings
    depths: NDArray[np.float64]
    mu0: NDArray[np.float64]
    signals: tuple[str, ...]
    indicators: tuple[str, ...]
    noise_rms: dict[str, float]
    healthy: NDArray[np.float64]
    cracked: NDArray[np.float64]
    thresholds: NDArray[np.float64]
    tooth: ToothProperties = ToothProperties()
    validation: NDArray[np.float64] = field(default_factory=lambda: np.empty(0))
    noise_sigma: NDArray[np.float64] = field(default_factory=lambda: np.empty(0))

    @property
    def familywise_thresholds(self) -> NDArray[np.float64]:
        """Per-indicator thresholds that hold the false-alarm rate of *any* indicator of a signal (the
        maximum statistic over its indicators): each indicator's healthy values are ranked, the
        healthy gears' largest rank over the indicators sets one percentile level L such that a
        share ``false_alarm`` of them exceed it, and each threshold is that indicator's L-quantile.
        An alarm is any indicator above its threshold. Shape (n_mu, n_sig, n_ind)."""
        h = self.healthy
        R = h.shape[-1]
        ranks = (np.argsort(np.argsort(h, axis=-1), axis=-1) + 1) / R  # empirical CDF of each gear's value
        level = np.quantile(ranks.max(axis=-2), 1.0 - self.settings.false_alarm, axis=-1)  # (n_mu, n_sig)
        return np.stack([[np.quantile(h[i, k], level[i, k], axis=-1) for k in range(h.shape[1])]
                         for i in range(h.shape[0])])

    def _alarms(self, values: NDArray[np.float64], signal: str, indicator: str | None, mu_index: int) -> NDArray[np.bool_]:
        """Which of ``values`` (indicators first, then any axes) raise an alarm: one indicator against
        its own threshold, or (``indicator`` None) any indicator against the familywise thresholds."""
        k, m = self.index(signal, self.indicators[0] if indicator is None else indicator)
        if indicator is not None:
            return values[m] > self.thresholds[mu_index, k, m]
        t = self.familywise_thresholds[mu_index, k]
        return np.any(values > t.reshape((-1,) + (1,) * (values.ndim - 1)), axis=0)

    def hits(self, signal: str, indicator: str | None = None, mu_index: int = 0) -> NDArray[np.int_]:
        """Cracked gears found at each depth, shape (n_d,) (out of ``settings.n_realisations``); by one
        indicator, or by any of the study's indicators at the familywise thresholds (None)."""
        k, _ = self.index(signal, self.indicators[0])
        return self._alarms(self.cracked[mu_index, k], signal, indicator, mu_index).sum(axis=-1)

    def pod_curve(self, signal: str, indicator: str | None = None, mu_index: int = 0) -> PodCurve:
        """The hit/miss PoD curve of :meth:`hits` (MIL-HDBK-1823A; :func:`gearlib.studies.pod.fit_pod`):
        a90 and a90/95 of the signal at ``mu0[mu_index]``. Its false-call floor is the share of the
        healthy gears the same thresholds alarm on (what a crack too small to matter still scores)."""
        k, _ = self.index(signal, self.indicators[0])
        floor = float(self._alarms(self.healthy[mu_index, k], signal, indicator, mu_index).mean())
        n = np.full(self.depths.size, self.settings.n_realisations)
        return fit_pod(self.depths, self.hits(signal, indicator, mu_index), n, floor=min(floor, 0.5))

    def a90_95(self, signal: str, mu_index: int = 0) -> float:
        """The signal's a90/95 at ``mu0[mu_index]`` by any indicator at the familywise thresholds, m,
        where it can be quoted: NaN where the PoD fit does not exist or the bound lies beyond the
        deepest crack studied."""
        curve = self.pod_curve(signal, None, mu_index)
        return curve.a90_95 if curve.converged and curve.a90_95 <= self.depths[-1] else math.nan

    def false_alarm_check(self, signal: str, indicator: str | None = None,
                          mu_index: int = 0) -> tuple[float, tuple[float, float]]:
        """The false-alarm rate of the thresholds on the independent healthy gears (:attr:`validation`)
        and its exact (Clopper-Pearson) 95 % confidence interval: (rate, (low, high))."""
        if self.validation.size == 0:
            raise ValueError("this study has no independent healthy set: detection_study(..., validation=True)")
        from scipy.stats import binomtest

        k, _ = self.index(signal, self.indicators[0])
        alarms = self._alarms(self.validation[mu_index, k], signal, indicator, mu_index)
        n_alarms, n = int(alarms.sum()), int(alarms.size)
        ci = binomtest(n_alarms, n).proportion_ci(confidence_level=0.95, method="exact")
        return n_alarms / n, (float(ci.low), float(ci.high))

    @property
    def probability_of_detection(self) -> NDArray[np.float64]:
        """Share of cracked gears above the threshold, shape (n_mu, n_sig, n_ind, n_d)."""
        return np.mean(self.cracked > self.thresholds[..., None, None], axis=-1)

    @property
    def false_alarm_rate(self) -> NDArray[np.float64]:
        """Share of the healthy gears above the threshold (about the settings' false alarm), (n_mu, n_sig, n_ind)."""
        return np.mean(self.healthy > self.thresholds[..., None], axis=-1)

    @property
    def smallest_detectable(self) -> NDArray[np.float64]:
        """The smallest depth (m) from which the detection probability stays at or above the settings'
        ``detection``, shape (n_mu, n_sig, n_ind); NaN where no depth studied reaches it."""
        ok = self.probability_of_detection >= self.settings.detection
        # from depth i on, all are detected: the reversed cumulative AND
        stays = np.flip(np.logical_and.accumulate(np.flip(ok, axis=-1), axis=-1), axis=-1)
        first = np.argmax(stays, axis=-1)
        return np.where(stays.any(axis=-1), self.depths[first], np.nan)

    def index(self, signal: str, indicator: str) -> tuple[int, int]:
        """Positions of a signal and an indicator along their axes (ValueError naming the valid ones)."""
        if signal not in self.signals:
            raise ValueError(f"signal={signal!r} is invalid: one of {', '.join(self.signals)}")
        if indicator not in self.indicators:
            raise ValueError(f"indicator={indicator!r} is invalid: one of {', '.join(self.indicators)}")
        return self.signals.index(signal), self.indicators.index(indicator)

    def best_indicator(self, signal: str) -> NDArray[np.float64]:
        """Per mu0, the smallest detectable depth of ``signal`` by its best indicator, m (NaN: none)."""
        i, _ = self.index(signal, self.indicators[0])
        d = self.smallest_detectable[:, i, :]
        return np.where(np.all(np.isnan(d), axis=-1), np.nan, np.nanmin(np.where(np.isnan(d), np.inf, d), axis=-1))


#: The noise models of :class:`DetectionSettings` (see its ``noise_model``).
NOISE_MODELS = ("common", "per-channel", "sensor-floor")

#: The sensors' own noise of the ``"sensor-floor"`` model. Accelerometer: the broadband resolution of a
#: general-purpose ICP accelerometer, 0.00015 g rms over 1 Hz to 10 kHz (PCB Piezotronics 352C33 data
#: sheet), the same on every bearing. Transmission error: each shaft's angle read by an incremental
#: encoder of 5000 lines counted on both edges of both channels (20000 counts a revolution); uniform
#: quantisation of a step d has the standard deviation d / sqrt(12), and the two shafts' errors add.
SENSOR_FLOOR = {"acceleration_rms": 0.00015 * 9.80665, "encoder_counts": 20000}

#: What a noise draw is for: the healthy gears' records, the cracked gears', or the independent healthy
#: gears that check the false-alarm rate (one stream each).
NOISE_ROLES = ("healthy", "cracked", "validation", "baseline")
#: What a record is judged against (:attr:`DetectionSettings.baseline`).
BASELINES = ("fleet", "same-gear")


def noise_stream(seed: int, signal: str, role: str) -> np.random.Generator:
    """The random stream of the measurement noise of one signal in one role, seeded by (seed, signal,
    role) alone: a number of the study reproduces from any call that asks for it, whatever other
    signals, friction coefficients or depths that call requests."""
    if signal not in DETECTION_SIGNALS or role not in NOISE_ROLES:
        raise ValueError(f"signal={signal!r}, role={role!r} are invalid: one of {', '.join(DETECTION_SIGNALS)}; "
                         f"one of {', '.join(NOISE_ROLES)}")
    return np.random.default_rng([seed, 2, NOISE_ROLES.index(role), DETECTION_SIGNALS.index(signal)])


@takes_model
def noise_levels(p: GearParameters, settings: DetectionSettings, signals: tuple[str, ...],
                 tooth: ToothProperties | None = None) -> dict[str, float]:
    """sigma of the raw record's noise per signal (m/s^2; m for the transmission error), by the
    settings' ``noise_model``: ``"common"``, the standard deviation of the perfect, frictionless healthy
    gear's pinion Y acceleration (every accelerometer) or transmission error over 10^(snr / 20);
    ``"per-channel"``, each signal's own standard deviation on the perfect healthy gear at ``p.mu0``
    over 10^(snr / 20) (0 for a channel with no signal, such as X without friction);
    ``"sensor-floor"``, :data:`SENSOR_FLOOR`. ``tooth``: the tooth-stiffness model of the gear."""
    if settings.noise_model == "sensor-floor":
        g = gear_geometry(p)
        step = 2.0 * math.pi / SENSOR_FLOOR["encoder_counts"]
        te = math.hypot(g.r_bp * step, g.r_bg * step) / math.sqrt(12.0)
        return {s: te if s == "transmission_error" else SENSOR_FLOOR["acceleration_rms"] for s in signals}
    per_channel = settings.noise_model == "per-channel"
    state = revolution_steady_state(cracked_mesh(p if per_channel else p.replace(mu0=0.0), 0.0, tooth=tooth).mesh,
                                    samples_per_period=settings.samples_per_period)
    scale = 10.0 ** (settings.snr_db / 20.0)

    def std(name: str) -> float:
        return float(np.std(state.state[:, 0] if name == "transmission_error" else state.acceleration[dof_index(name)]))

    y = std("y_p")
    out = {}
    for s in signals:
        if per_channel:
            own = std(s)
            out[s] = own / scale if s == "transmission_error" or own > 1e-12 * y else 0.0
        else:
            out[s] = (std("transmission_error") if s == "transmission_error" else y) / scale
    return out


def _checked_depths(p: GearParameters, depths: ArrayLike, tooth: ToothProperties | None) -> NDArray[np.float64]:
    d = np.asarray(depths, dtype=float).ravel()
    if d.size == 0 or not np.all(np.isfinite(d)) or np.any(d <= 0.0) or np.any(np.diff(d) <= 0.0):
        raise ValueError(f"depths={depths!r} is invalid: increasing positive crack depths, m")
    cracked_mesh(p, float(d[-1]), tooth=tooth)  # the deepest must be within the crack model (ValueError naming the limit)
    return d


#: The settings that decide a study's solves (the gears drawn, the revolutions averaged, the quadrature);
#: the others decide only what is made of the same responses (noise, thresholds, baseline, orders removed).
SOLVE_FIELDS = ("grade", "n_revolutions", "n_realisations", "samples_per_period", "panels_per_period",
                "gauss_points", "seed")


def detection_study(model: Model, depths: ArrayLike, mu0: ArrayLike | None = None, *,
                    settings: DetectionSettings | None = None,
                    signals: tuple[str, ...] = DETECTION_SIGNALS,
                    indicators: tuple[str, ...] = DIAGNOSTIC_INDICATORS,
                    tooth: ToothProperties | None = None, validation: bool = True) -> DetectionStudy:
    """The detection study of the module docstring for crack ``depths`` (m) and friction coefficients
    ``mu0`` (default: none and the model's). ``tooth`` chooses the tooth-stiffness model (a preset of
    :data:`~gearlib.model.tooth_stiffness.STIFFNESS_MODELS` by :meth:`ToothProperties.from_model`;
    default the book's), scaled to the paper's mean mesh stiffness as in :func:`cracked_mesh`.
    ``validation`` adds R more healthy gears, drawn independently, on which the false-alarm rate of the
    thresholds is measured (:meth:`DetectionStudy.false_alarm_check`; one more solve per mu0).
    :func:`detection_studies` makes several studies of one solve."""
    return detection_studies(model, depths, mu0, settings=(DetectionSettings() if settings is None else settings,),
                             signals=signals, indicators=indicators, tooth=tooth, validation=validation)[0]


def detection_studies(model: Model, depths: ArrayLike, mu0: ArrayLike | None = None, *,
                      settings: Sequence[DetectionSettings],
                      signals: tuple[str, ...] = DETECTION_SIGNALS,
                      indicators: tuple[str, ...] = DIAGNOSTIC_INDICATORS,
                      tooth: ToothProperties | None = None, validation: bool = True,
                      cache: PropagatorCache | None = None) -> tuple[DetectionStudy, ...]:
    """:func:`detection_study` under each of ``settings`` from one set of solves: the gears' responses
    are solved once and each settings' noise, thresholds, baseline and orders removed applied to them.
    Each study is the one :func:`detection_study` gives for its settings, to the last digit (tested).
    The settings must agree in :data:`SOLVE_FIELDS` (a ValueError names the first that differs).
    ``cache``: the period maps, shared with other calls on the same mesh (other grades or averages)."""
    p = as_parameters(model)
    runs = tuple(settings)
    if not runs or not all(isinstance(x, DetectionSettings) for x in runs):
        raise ValueError(f"settings={settings!r} is invalid: one or more DetectionSettings")
    s = runs[0]
    for name in SOLVE_FIELDS:
        values = {getattr(x, name) for x in runs}
        if len(values) > 1:
            raise ValueError(f"settings disagree in {name} ({sorted(values)}): one solve serves only settings "
                             f"that share {', '.join(SOLVE_FIELDS)}")
    d = _checked_depths(p, depths, tooth)
    mus = np.asarray((0.0, p.mu0) if mu0 is None else mu0, dtype=float).ravel()
    if mus.size == 0 or np.any(~np.isfinite(mus)) or np.any(mus < 0.0) or np.any(mus > 1.0):
        raise ValueError(f"mu0={mu0!r} is invalid: friction coefficients in [0, 1]")
    sigs, inds = tuple(signals), tuple(indicators)
    if not sigs or any(x not in DETECTION_SIGNALS for x in sigs):
        raise ValueError(f"signals={signals!r} is invalid: names from {', '.join(DETECTION_SIGNALS)}")
    if not inds or any(x not in DIAGNOSTIC_INDICATORS for x in inds):
        raise ValueError(f"indicators={indicators!r} is invalid: names from {', '.join(DIAGNOSTIC_INDICATORS)}")
    R, N = s.n_realisations, s.n_revolutions
    fleet = any(x.baseline == "fleet" for x in runs)
    errors_c = manufacturing_errors(p, s.grade, R, seed=s.seed + 1)
    # the fleet's healthy and validation gears are others; same-gear's, the cracked gears before the crack
    errors_h = manufacturing_errors(p, s.grade, R, seed=s.seed) if fleet else None
    errors_v = manufacturing_errors(p, s.grade, R, seed=s.seed + 3) if fleet and validation else None
    n_samples = p.z_p * s.samples_per_period
    # One unit draw per signal and role, common to every mu0, depth and settings (common random numbers),
    # scaled by each one's noise level (only the per-channel model's levels move with mu0).
    unit = {(name, role): noise_stream(s.seed, name, role).normal(0.0, 1.0, size=(R, n_samples))
            for name in sigs for role in NOISE_ROLES if role != "baseline" and (role != "validation" or validation)}
    for K in sorted({x.baseline_records for x in runs if x.baseline == "same-gear"}):
        for name in sigs:  # each gear's healthy history: K records, differing by the noise
            unit[name, "baseline", K] = noise_stream(s.seed, name, "baseline").normal(
                0.0, 1.0, size=(R, K, n_samples))
    evaluations = [_Evaluation(p, x, sigs, inds, d.size, mus.size, validation, tooth) for x in runs]
    cache = PropagatorCache() if cache is None else cache
    for i, mu in enumerate(mus):
        q = p.replace(mu0=float(mu))
        solve = dict(n_revolutions=N, outputs=sigs, samples_per_period=s.samples_per_period, cache=cache,
                     panels_per_period=s.panels_per_period, gauss_points=s.gauss_points)
        healthy_mesh = cracked_mesh(q, 0.0, tooth=tooth).mesh
        solved: dict[str, ErrorSteadyState] = {}

        def response(kind: str) -> ErrorSteadyState:
            if kind not in solved:
                errors = {"fleet": errors_h, "validation": errors_v, "same-gear": errors_c}[kind]
                solved[kind] = error_steady_state(healthy_mesh, errors, **solve)
            return solved[kind]

        for e in evaluations:
            own = e.settings.baseline == "same-gear"
            h = response("same-gear" if own else "fleet")
            v = (h if own else response("validation")) if validation else None
            e.start(i, q, h, v, unit)
        for j, depth in enumerate(d):
            c = error_steady_state(cracked_mesh(q, float(depth), tooth=tooth).mesh, errors_c, **solve)
            for e in evaluations:
                e.add_cracked(i, j, c, unit)
    return tuple(e.study(p, d, mus) for e in evaluations)


class _Evaluation:
    """What one settings makes of a study's responses: its noise, references, baselines and values."""

    def __init__(self, p: GearParameters, settings: DetectionSettings, sigs: tuple[str, ...],
                 inds: tuple[str, ...], n_depths: int, n_mu: int, validation: bool,
                 tooth: ToothProperties | None) -> None:
        self.p, self.settings, self.sigs, self.inds, self.tooth = p, settings, sigs, inds, tooth
        R = settings.n_realisations
        self.healthy = np.empty((n_mu, len(sigs), len(inds), R))
        self.cracked = np.empty((n_mu, len(sigs), len(inds), n_depths, R))
        self.checks = np.empty((n_mu, len(sigs), len(inds), R)) if validation else np.empty(0)
        self.sigma = np.empty((n_mu, len(sigs)))
        self.fixed = None if settings.noise_model == "per-channel" else noise_levels(p, settings, sigs, tooth)
        self.history: dict[str, tuple[NDArray[np.float64], NDArray[np.float64]]] = {}
        self.reference: dict[str, float | NDArray[np.float64]] = {}
        self.noise: dict[str, float] = {}

    def _values(self, x: NDArray[np.float64], reference: float | NDArray[np.float64]) -> NDArray[np.float64]:
        low = self.settings.low_shaft_orders
        if isinstance(reference, float):  # the fleet's one reference variance
            v = diagnostic_indicators(x, self.p.z_p, reference_variance=reference, low_shaft_orders=low)
        else:  # each gear's own (same-gear baseline), broadcast over its records
            v = diagnostic_indicators(x, self.p.z_p, low_shaft_orders=low)
            v = replace(v, na4=v.na4 * (v.residual_variance / reference) ** 2)
        return np.array([v.value(ind) for ind in self.inds])

    def _judged(self, x: NDArray[np.float64], name: str) -> NDArray[np.float64]:
        """The fleet's values as they are; the same-gear baseline's as departures from each gear's history."""
        values = self._values(x, self.reference[name])
        if self.settings.baseline != "same-gear":
            return values
        mean, std = self.history[name]
        return (values - mean) / std

    def _noisy(self, averages: NDArray[np.float64], name: str, role: str,
               unit: dict[tuple, NDArray[np.float64]]) -> NDArray[np.float64]:
        return averages + (self.noise[name] / math.sqrt(self.settings.n_revolutions)) * unit[name, role]

    def start(self, i: int, q: GearParameters, h: ErrorSteadyState, v: ErrorSteadyState | None,
              unit: dict[tuple, NDArray[np.float64]]) -> None:
        """The healthy gears at mu0[i]: noise levels, references, thresholds' values, validation."""
        s = self.settings
        self.noise = self.fixed if self.fixed is not None else noise_levels(q, s, self.sigs, self.tooth)
        self.sigma[i] = [self.noise[name] for name in self.sigs]
        self.reference, self.history = {}, {}
        for k, name in enumerate(self.sigs):
            if self.noise[name] == 0.0 and not np.any(h.averages[name]):
                # no signal and no noise (X without friction, per-channel model): nothing to detect
                self.healthy[i, k] = self.cracked[i, k] = np.nan
                if v is not None:
                    self.checks[i, k] = np.nan
                continue
            x = self._noisy(h.averages[name], name, "healthy", unit)
            if s.baseline == "same-gear":
                records = h.averages[name][:, None, :] + (self.noise[name] / math.sqrt(s.n_revolutions)) \
                    * unit[name, "baseline", s.baseline_records]
                own = diagnostic_indicators(records, self.p.z_p, low_shaft_orders=s.low_shaft_orders
                                            ).residual_variance.mean(axis=-1)  # (R,)
                past = self._values(records, own[:, None])  # (n_ind, R, K)
                spread = past.std(axis=-1, ddof=1)
                self.history[name] = (past.mean(axis=-1), np.where(spread > 0.0, spread, np.inf))
                self.reference[name] = own
            else:
                # NA4's reference: the mean residual variance of the healthy averages
                self.reference[name] = float(np.mean(diagnostic_indicators(
                    x, self.p.z_p, low_shaft_orders=s.low_shaft_orders).residual_variance))
            self.healthy[i, k] = self._judged(x, name)
            if v is not None:
                self.checks[i, k] = self._judged(self._noisy(v.averages[name], name, "validation", unit), name)

    def add_cracked(self, i: int, j: int, c: ErrorSteadyState, unit: dict[tuple, NDArray[np.float64]]) -> None:
        for k, name in enumerate(self.sigs):
            if name in self.reference:
                self.cracked[i, k, :, j] = self._judged(self._noisy(c.averages[name], name, "cracked", unit), name)

    def study(self, p: GearParameters, d: NDArray[np.float64], mus: NDArray[np.float64]) -> DetectionStudy:
        thresholds = np.quantile(self.healthy, 1.0 - self.settings.false_alarm, axis=-1)
        noise_rms = {name: float(self.sigma[0, k]) for k, name in enumerate(self.sigs)}
        return DetectionStudy(p, self.settings, d, mus, self.sigs, self.inds, noise_rms, self.healthy,
                              self.cracked, thresholds, ToothProperties() if self.tooth is None else self.tooth,
                              self.checks, self.sigma)
