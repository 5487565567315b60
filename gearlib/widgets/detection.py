"""Widget of the chapter "Finding a cracked tooth": crack depth, mu0, SNR and accuracy grade -> how the
healthy and the cracked gears' indicators spread, and how many cracked gears pass the threshold."""

from __future__ import annotations

import math
from dataclasses import fields, replace
from typing import Any

import ipywidgets as w
import numpy as np

from ..figures.detection import INDICATOR_TITLES, IndicatorSpreadView
from ..model.manufacturing import ManufacturingErrors, iso1328_tolerances, manufacturing_errors
from ..model.parameters import GearParameters, takes_model
from ..model.tooth_stiffness import max_crack_depth
from ..solvers.diagnostics import DIAGNOSTIC_INDICATORS, diagnostic_indicators
from ..solvers.error_response import error_steady_state
from ..solvers.period_maps import PropagatorCache
from ..studies.cracked_tooth import cracked_mesh
from ..studies.detection import SIGNAL_LABELS, DetectionSettings, noise_levels, noise_stream
from ._base import RESTART_NOTE, show_figure, slider

__all__ = ["detection_widget"]

#: The grade whose errors are solved; any other grade scales them (the response is linear in them).
_BASE_GRADE = 5
#: The noise models of gearlib.studies.detection, as the dropdown names them.
_NOISE_LABELS = {"common": "one level for all (SNR)", "per-channel": "background per channel (SNR)",
                 "sensor-floor": "sensor floor"}


def _with_perfect_gear(errors: ManufacturingErrors) -> ManufacturingErrors:
    """The errors with one more realisation, all zero, last."""
    def pad(a: np.ndarray) -> np.ndarray:
        return np.concatenate((a, np.zeros((1, *a.shape[1:]))))
    return ManufacturingErrors(*(pad(getattr(errors, f.name)) for f in fields(ManufacturingErrors)))


@takes_model(arg="base")
def detection_widget(base: GearParameters | None = None, n_realisations: int = 60) -> w.VBox:
    """Sliders for the crack depth (mm), ``mu0``, the SNR (dB) and the ISO 1328 grade, the noise model
    (:data:`gearlib.studies.detection.NOISE_MODELS`; the SNR does not apply to the sensor floor) and the
    indicator; the figure is :class:`gearlib.figures.detection.IndicatorSpreadView` of the pinion's Y
    and X, updated in place.

    A depth or mu0 solves the errors of ``n_realisations`` gear pairs of grade 5 once (the healthy
    gears once per mu0); another grade scales their response, which is linear in the errors, by
    sqrt(2) per grade, and another SNR scales the noise: those moves only recompute the indicators.
    """
    base = GearParameters() if base is None else base
    settings = DetectionSettings(n_realisations=max(20, int(n_realisations)))
    limit = max_crack_depth(base)
    depth = slider("crack depth q (mm)", 1.6, 0.1, round(0.95 * limit * 1e3, 1), 0.1, ".1f", range_kind="valid")
    mu0 = slider("friction coefficient μ0", base.mu0, 0.0, 0.3, 0.05)
    snr = slider("SNR (dB)", settings.snr_db, 0.0, 60.0, 5.0, ".0f")
    grade = w.IntSlider(value=settings.grade, min=2, max=10, step=1, description="ISO 1328 grade",
                        continuous_update=False, style={"description_width": "initial"})
    indicator = w.Dropdown(options=[(INDICATOR_TITLES[n], n) for n in DIAGNOSTIC_INDICATORS], value="na4",
                           description="indicator")
    noise_model = w.Dropdown(options=[(label, n) for n, label in _NOISE_LABELS.items()], value=settings.noise_model,
                             description="noise", style={"description_width": "initial"})
    out, status = w.Output(), w.HTML()
    signals = ("y_p", "x_p")
    errors_h = _with_perfect_gear(manufacturing_errors(base, _BASE_GRADE, settings.n_realisations, seed=settings.seed))
    errors_c = _with_perfect_gear(manufacturing_errors(base, _BASE_GRADE, settings.n_realisations,
                                                       seed=settings.seed + 1))
    solved: dict[tuple[float, float], Any] = {}
    caches: dict[float, PropagatorCache] = {}
    unit_noise: dict[tuple[str, float], dict[str, float]] = {}

    def noise_sigma(model: str, m: float) -> dict[str, float]:
        """sigma on the record per signal: the model's level at 0 dB (cached per model and mu0), then the SNR."""
        key = (model, m if model == "per-channel" else 0.0)
        if key not in unit_noise:
            unit_noise[key] = noise_levels(base.replace(mu0=m), replace(settings, noise_model=model, snr_db=0.0), signals)
        factor = 1.0 if model == "sensor-floor" else 10.0 ** (-float(snr.value) / 20.0)
        return {s: unit_noise[key][s] * factor for s in signals}
    view = IndicatorSpreadView([SIGNAL_LABELS[s] for s in signals])
    fine = dict(n_revolutions=settings.n_revolutions, outputs=signals, samples_per_period=settings.samples_per_period,
                panels_per_period=settings.panels_per_period, gauss_points=settings.gauss_points)

    def averages(m: float, q: float) -> Any:
        key = (m, q)
        if key not in solved:
            p = base.replace(mu0=m)
            cache = caches.setdefault(m, PropagatorCache())
            errors = errors_h if q == 0.0 else errors_c
            solved[key] = error_steady_state(cracked_mesh(p, q).mesh, errors, cache=cache, **fine).averages
        return solved[key]

    def redraw(*_: Any) -> None:
        m, q = float(mu0.value), float(depth.value) * 1e-3
        scale = math.sqrt(2.0) ** (int(grade.value) - _BASE_GRADE)
        snr.disabled = noise_model.value == "sensor-floor"
        on_record = noise_sigma(str(noise_model.value), m)
        sigma = {s: on_record[s] / math.sqrt(settings.n_revolutions) for s in signals}
        name = str(indicator.value)
        spread = {"healthy": [], "cracked": []}
        thresholds = []
        for s in signals:
            values = {}
            for case, qq in (("healthy", 0.0), ("cracked", q)):
                a = averages(m, qq)[s]
                perfect, real = a[-1], a[:-1]
                noise = noise_stream(settings.seed, s, case).normal(0.0, sigma[s], size=real.shape)
                tsa = perfect + scale * (real - perfect) + noise
                values[case] = diagnostic_indicators(tsa, base.z_p)
            reference = float(np.mean(values["healthy"].residual_variance))
            for case in values:
                spread[case].append(values[case].with_reference(reference).value(name))
            thresholds.append(float(np.quantile(spread["healthy"][-1], 1.0 - settings.false_alarm)))
        tol = iso1328_tolerances(2 * base.r_p, 2 * base.r_p / base.z_p, int(grade.value))
        status.value = (f"crack q = {q * 1e3:.1f} mm; grade {grade.value}: single pitch tolerance "
                        f"{tol.single_pitch * 1e6:.1f} µm; noise ({_NOISE_LABELS[str(noise_model.value)]}) σ on the "
                        f"record: Y {on_record['y_p']:.3g}, X {on_record['x_p']:.3g} m/s²; threshold at "
                        f"{1 - settings.false_alarm:.0%} of healthy gears")
        fig = view.update(spread["healthy"], spread["cracked"], thresholds, name)
        with out:
            out.clear_output(wait=True)
            show_figure(fig)

    for c in (depth, mu0, snr, grade, indicator, noise_model):
        c.observe(redraw, names="value")
    redraw()
    controls = w.VBox([depth, mu0, snr, grade, noise_model, indicator], layout=w.Layout(width="auto"))
    return w.VBox([controls, status, out, w.HTML(RESTART_NOTE)])
