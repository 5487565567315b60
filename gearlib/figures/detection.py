"""Figures of the chapter "Finding a cracked tooth": a real gear's spectrum, a diagnostician's processing,
detection probabilities and the smallest detectable crack against mu0.

Each figure draws results computed elsewhere (:mod:`gearlib.studies.detection`,
:func:`gearlib.solvers.error_response.error_steady_state`, :mod:`gearlib.solvers.diagnostics`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure
from numpy.typing import NDArray

from ..solvers.diagnostics import DIAGNOSTIC_INDICATORS, demodulate, difference_signals
from ..solvers.indicators import order_amplitudes
from ..studies.detection import SIGNAL_LABELS, DetectionStudy
from ..studies.detection_sensitivity import DetectionSensitivity
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.ticker import MaxNLocator

from ._style import COLORS, FIGURE_WIDTH_IN, OKABE_ITO, fixed_margin_figure, legend_off_data, new_figure, styled
from ._tables import text_cell

__all__ = ["real_gear_spectrum_figure", "processing_figure", "detection_probability_figure",
           "smallest_detectable_figure", "INDICATOR_TITLES", "detection_table", "IndicatorSpreadView", "pod_curve_figure", "pod_table",
           "a9095_table", "indicator_spread_figure", "sensitivity_table", "SPECTRUM_FLOOR_DB"]

#: Short names of the signals, for table columns.
SIGNAL_SHORT = {"y_p": "Y", "x_p": "X", "y_g": "gear Y", "x_g": "gear X", "transmission_error": "TE"}


#: How each indicator is written.
INDICATOR_TITLES = {"fm0": "FM0", "fm4": "FM4", "na4": "NA4", "energy_ratio": "energy ratio",
                    "sideband_level_factor": "sideband level factor"}
#: Colour, line and marker of each signal.
SIGNAL_STYLES = {
    "y_p": (OKABE_ITO["blue"], "-", "o"),
    "x_p": (OKABE_ITO["vermillion"], "--", "s"),
    "y_g": (OKABE_ITO["bluish_green"], "-.", "^"),
    "x_g": (OKABE_ITO["reddish_purple"], ":", "v"),
    "transmission_error": (OKABE_ITO["black"], (0, (5, 1)), "D"),
}


#: Lowest level of :func:`real_gear_spectrum_figure`, dB against the mesh line.
SPECTRUM_FLOOR_DB = -100.0


@styled
def real_gear_spectrum_figure(perfect: NDArray[np.float64], healthy: NDArray[np.float64],
                              cracked: NDArray[np.float64], n_teeth: int, shaft_hz: float,
                              width: int = 12) -> Figure:
    """Shaft-order amplitudes within ``width`` orders of the first mesh harmonic, of three averages over
    one revolution: the perfect gear with the crack, a healthy gear as made, and the same gear with the
    crack, each in dB against its own mesh line (order ``n_teeth``: 0 dB), as the text compares them;
    lines below :data:`SPECTRUM_FLOOR_DB` are drawn at it. The top axis gives the frequency in Hz."""
    orders = np.arange(n_teeth - width, n_teeth + width + 1)
    fig, axes = new_figure(1, 1, figsize=(FIGURE_WIDTH_IN, 3.9), squeeze=False)
    ax = axes[0, 0]
    for x, color, shift, label in ((perfect, COLORS["paper"], -0.25, "cracked, perfect"),
                                   (healthy, COLORS["without"], 0.0, "healthy, as made"),
                                   (cracked, COLORS["with"], 0.25, "cracked, as made")):
        amp = order_amplitudes(x)
        with np.errstate(divide="ignore"):  # a line of exactly 0 is -inf dB, drawn at the floor
            db = 20.0 * np.log10(amp[orders] / amp[n_teeth])
        ax.vlines(orders + shift, SPECTRUM_FLOOR_DB, np.maximum(db, SPECTRUM_FLOOR_DB), color=color, lw=1.8,
                  label=label)
    ax.set_ylim(SPECTRUM_FLOOR_DB, 5.0)
    ax.set_xlabel("shaft order")
    ax.set_ylabel("amplitude re the\nmesh line (dB)")
    top = ax.secondary_xaxis("top", functions=(lambda o: o * shaft_hz, lambda f: f / shaft_hz))
    top.set_xlabel("frequency (Hz)")
    legend_off_data(ax, where="lower", ncols=1)
    return fig


@styled
def processing_figure(healthy: NDArray[np.float64], cracked: NDArray[np.float64], n_teeth: int) -> Figure:
    """One revolution's average, healthy and cracked: the difference signal (FM4's), and the amplitude and
    phase of the first mesh harmonic (McFadden's demodulation); x in mesh periods (tooth by tooth)."""
    fig, axes = new_figure(3, 1, figsize=(FIGURE_WIDTH_IN, 6.6), sharex=True, squeeze=False)
    for x, color, ls, label in ((healthy, COLORS["without"], "-", "healthy"), (cracked, COLORS["with"], "--", "cracked")):
        x = np.asarray(x, dtype=float)
        teeth = np.arange(x.size) * n_teeth / x.size
        dem = demodulate(x, n_teeth)
        axes[0, 0].plot(teeth, difference_signals(x, n_teeth), color=color, ls=ls, lw=1.0, label=label)
        axes[1, 0].plot(teeth, dem.amplitude, color=color, ls=ls, lw=1.4)
        axes[2, 0].plot(teeth, dem.phase, color=color, ls=ls, lw=1.4)
    axes[0, 0].set_ylabel("difference\n(m/s$^2$)")
    axes[1, 0].set_ylabel("GMF amplitude\n(m/s$^2$)")
    axes[2, 0].set_ylabel("GMF phase\n(rad)")
    axes[2, 0].set_xlabel("mesh periods (teeth)")
    legend_off_data(axes[0, 0], where="upper", ncols=2)
    return fig


def _best(study: DetectionStudy, i_mu: int, signal: str) -> int:
    """Index of the indicator that finds the smallest crack in ``signal`` at mu0 index ``i_mu`` (its
    largest detection probability summed over depth where none finds one)."""
    k = study.signals.index(signal)
    d = study.smallest_detectable[i_mu, k]
    if np.all(np.isnan(d)):
        return int(np.argmax(study.probability_of_detection[i_mu, k].sum(axis=-1)))
    return int(np.nanargmin(d))


@styled
def detection_probability_figure(study: DetectionStudy, signals: Sequence[str] = ("y_p", "x_p"),
                                 mu_indices: Sequence[int] = (0, -1), reference: int = -1) -> Figure:
    """Probability of detection against crack depth, one panel per signal, a line per mu0 of
    ``mu_indices``, all by the indicator that does best at mu0 index ``reference`` (named in the
    panel's title). Dotted: the detection level of the settings; grey: the false-alarm rate."""
    n = len(signals)
    fig, axes = new_figure(n, 1, figsize=(FIGURE_WIDTH_IN, 1.6 + 2.2 * n), sharex=True, squeeze=False)
    styles = ((COLORS["without"], "-", "o"), (OKABE_ITO["orange"], "-.", "^"), (COLORS["with"], "--", "s"),
              ("black", ":", "v"))
    for ax, sig in zip(axes[:, 0], signals):
        k = study.signals.index(sig)
        m = _best(study, reference % study.mu0.size, sig)
        for j, i in enumerate(mu_indices):
            color, ls, marker = styles[j % len(styles)]
            ax.plot(study.depths * 1e3, study.probability_of_detection[i, k, m], color=color, ls=ls, marker=marker,
                    ms=3.5, label=f"$\\mu_0$ = {study.mu0[i]:g}")
        ax.axhline(study.settings.detection, color="black", ls=":", lw=1.0)
        ax.axhline(study.settings.false_alarm, color=COLORS["paper"], lw=1.0)
        ax.set_ylim(-0.03, 1.03)
        title = f"{SIGNAL_LABELS[sig]}, {INDICATOR_TITLES[study.indicators[m]]}"
        # which indicator is best depends on the study: a long pair goes on two lines, never past the panel
        ax.set_title(title if len(title) <= 28 else title.replace(", ", ",\n", 1))
        ax.set_ylabel("detection\nprobability")
    axes[-1, 0].set_xlabel("crack depth $q$ (mm)")
    legend_off_data(axes[0, 0], where="lower", ncols=min(2, len(mu_indices)))
    return fig


@styled
def pod_curve_figure(study: DetectionStudy, signals: Sequence[str] = ("y_p", "x_p"),
                     mu_indices: Sequence[int] = (0, -1)) -> Figure:
    """Hit/miss PoD curves (MIL-HDBK-1823A, :meth:`DetectionStudy.pod_curve`): one panel per signal, for
    each mu0 of ``mu_indices`` the share of cracked gears found at each depth by any indicator at the
    familywise thresholds (markers), the fitted curve (line) and its pointwise 95 % band (shaded), and
    a90/95 (vertical tick) where it lies within the depths studied."""
    n = len(signals)
    fig, axes = new_figure(n, 1, figsize=(FIGURE_WIDTH_IN, 1.6 + 2.2 * n), sharex=True, squeeze=False)
    styles = ((COLORS["without"], "-", "o"), (OKABE_ITO["orange"], "-.", "^"), (COLORS["with"], "--", "s"),
              ("black", ":", "v"))
    a = np.geomspace(study.depths[0], study.depths[-1], 200)
    R = study.settings.n_realisations
    for ax, sig in zip(axes[:, 0], signals):
        for j, i in enumerate(mu_indices):
            color, ls, marker = styles[j % len(styles)]
            ax.plot(study.depths * 1e3, study.hits(sig, None, i) / R, ls="none", marker=marker, ms=3.5, color=color,
                    label=f"$\\mu_0$ = {study.mu0[i]:g}")
            c = study.pod_curve(sig, None, i)
            if c.converged:
                lo, hi = c.band(a)
                ax.fill_between(a * 1e3, lo, hi, color=color, alpha=0.15, lw=0)
                ax.plot(a * 1e3, c.pod(a), color=color, ls=ls, lw=1.4)
                if np.isfinite(study.a90_95(sig, i)):
                    ax.axvline(c.a90_95 * 1e3, color=color, ls=ls, lw=1.0, ymax=0.3)
        ax.axhline(0.9, color="black", ls=":", lw=1.0)
        ax.set_ylim(-0.03, 1.03)
        ax.set_title(SIGNAL_LABELS[sig])
        ax.set_ylabel("detection\nprobability")
    axes[-1, 0].set_xlabel("crack depth $q$ (mm)")
    legend_off_data(axes[0, 0], where="lower", ncols=min(2, len(mu_indices)))
    return fig


def pod_table(study: DetectionStudy, signals: Sequence[str] = ("y_p", "x_p"),
              mu_indices: Sequence[int] | None = None) -> str:
    """A Markdown table, a row per signal and mu0: a90 and a90/95 (mm) by any indicator at the familywise
    thresholds, and the false-alarm rate measured on the independent healthy gears with its exact 95 %
    interval (%). "--": no a90/95 within the depths studied (no fit, or a bound beyond the deepest)."""
    rows = ["| signal | $\\mu_0$ | $a_{90}$ (mm) | $a_{90/95}$ (mm) | false alarms (%) |", "| --- | ---: | ---: | ---: | ---: |"]
    for sig in signals:
        for i in (range(study.mu0.size) if mu_indices is None else mu_indices):
            c = study.pod_curve(sig, None, i)
            a95 = study.a90_95(sig, i)
            rate, (lo, hi) = study.false_alarm_check(sig, None, i)
            a90 = f"{c.a90 * 1e3:.2f}" if np.isfinite(a95) else "--"
            rows.append(f"| {text_cell(SIGNAL_LABELS[sig])} | {study.mu0[i]:g} | {a90} | {_a9095_cell(a95)} | "
                        f"{100 * rate:.1f} ({100 * lo:.1f}-{100 * hi:.1f}) |")
    return "\n".join(rows)


def _a9095_cell(a: float) -> str:
    """An a90/95 (m) as a table cell: mm to 2 decimals, "--" where none lies within the depths studied."""
    return f"{a * 1e3:.2f}" if np.isfinite(a) else "--"


def a9095_table(studies: Mapping[str, DetectionStudy], signals: Sequence[str] = ("y_p", "x_p"),
                mu0: Sequence[float] | None = None) -> str:
    """A Markdown table of a90/95 (mm; by any indicator at the familywise thresholds), a row per study
    (labelled by its key) and a column per signal and friction coefficient ``mu0`` (default the first
    study's; each study must hold them). "--": none within the depths studied."""
    first = next(iter(studies.values()))
    mus = list(first.mu0 if mu0 is None else mu0)
    cols = [f"{SIGNAL_SHORT[sg]}, $\\mu_0$ = {m:g}" for sg in signals for m in mus]
    rows = [f"| | {' | '.join(cols)} |", "| --- |" + " ---: |" * len(cols)]
    for label, st in studies.items():
        at = [np.flatnonzero(np.isclose(st.mu0, m)) for m in mus]
        if any(a.size == 0 for a in at):
            raise ValueError(f"mu0={mus!r}: the study {label!r} has mu0 {st.mu0.tolist()}")
        cells = []
        for sg in signals:
            for i in (int(a[0]) for a in at):
                cells.append(_a9095_cell(st.a90_95(sg, i)))
        rows.append(f"| {text_cell(label)} | " + " | ".join(cells) + " |")
    return "\n".join(rows)


def sensitivity_table(sensitivity: DetectionSensitivity) -> str:
    """A Markdown table of a90/95 (mm) under each assumption of a
    :class:`~gearlib.studies.detection_sensitivity.DetectionSensitivity`: a row per assumption ("name:
    value"; the book's settings first, in bold), a column per signal and friction coefficient. "--":
    none within the depths studied."""
    sens = sensitivity
    if not isinstance(sens, DetectionSensitivity):
        raise ValueError("sensitivity must be a DetectionSensitivity (gearlib.detection_sensitivity)")
    cols = [f"{SIGNAL_SHORT[sg]}, $\\mu_0$ = {m:g}" for sg in sens.signals for m in sens.mu0]
    rows = [f"| assumption | {' | '.join(cols)} |", "| --- |" + " ---: |" * len(cols)]
    for n, r in enumerate(sens.rows):
        label = text_cell(f"{r.assumption.name}: {r.assumption.value}")
        cells = [_a9095_cell(a) for a in r.a90_95.ravel()]
        if n == 0:
            label, cells = f"**{label}**", [f"**{c}**" for c in cells]
        rows.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(rows)


@styled
def smallest_detectable_figure(study: DetectionStudy) -> Figure:
    """The smallest detectable crack against mu0, a line per signal (each by its best indicator). A signal
    that finds no crack up to the deepest studied is drawn as an open marker above the top line."""
    fig, axes = new_figure(1, 1, figsize=(FIGURE_WIDTH_IN, 4.6), squeeze=False)
    ax = axes[0, 0]
    top = study.depths[-1] * 1e3
    for sig in study.signals:
        color, ls, marker = SIGNAL_STYLES[sig]
        depth = study.best_indicator(sig) * 1e3
        ax.plot(study.mu0, depth, color=color, ls=ls, marker=marker, ms=5, label=SIGNAL_LABELS[sig])
        none = np.isnan(depth)
        if none.any():
            ax.plot(study.mu0[none], np.full(none.sum(), 1.06 * top), ls="none", marker=marker, ms=6,
                    markerfacecolor="white", color=color)
    ax.axhline(top, color=COLORS["paper"], lw=1.0)
    ax.text(study.mu0[0], 1.085 * top, "not found", fontsize=12, va="bottom")
    ax.set_ylim(0.0, 1.18 * top)
    ax.set_xlabel("friction coefficient $\\mu_0$")
    ax.set_ylabel("smallest detectable\ncrack $q$ (mm)")
    legend_off_data(ax, where="lower", ncols=1)
    return fig


def detection_table(study: DetectionStudy, mu_indices: tuple[int, int] = (0, -1)) -> str:
    """A Markdown table of the smallest detectable crack (mm): a row per signal, a column per indicator,
    each cell "without / with" for the two mu0 of ``mu_indices`` ("--": not found up to the deepest)."""
    a, b = mu_indices
    short = {"energy_ratio": "ER", "sideband_level_factor": "SLF"}
    head = " | ".join(short.get(n, INDICATOR_TITLES[n]) for n in study.indicators)
    lines = [f"| signal | {head} |", "| --- |" + " ---: |" * len(study.indicators)]
    d = study.smallest_detectable * 1e3
    for k, sig in enumerate(study.signals):
        cells = []
        for m in range(len(study.indicators)):
            pair = ["--" if np.isnan(v) else f"{v:.1f}" for v in (d[a, k, m], d[b, k, m])]
            cells.append(" / ".join(pair))
        lines.append(f"| {text_cell(SIGNAL_LABELS[sig])} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def indicator_spread_figure(study: DetectionStudy, indicator: str, depth: float, mu_index: int = 0,
                            signals: Sequence[str] = ("y_p", "x_p")) -> Figure:
    """The detection logic as a picture: the histograms of one indicator over the study's healthy and
    cracked gears (crack of ``depth``, m, one of the study's depths) at one friction coefficient, one
    panel per signal, with the threshold and the share detected (:class:`IndicatorSpreadView`)."""
    if not isinstance(study, DetectionStudy):
        raise ValueError("study must be a DetectionStudy (gearlib.detection_study)")
    hit = np.flatnonzero(np.isclose(study.depths, depth, rtol=1e-9, atol=0.0))
    if hit.size != 1:
        raise ValueError(f"depth={depth!r} m is not one of the study's depths: "
                         f"{', '.join(f'{d:.4g}' for d in study.depths)}")
    if not -study.mu0.size <= mu_index < study.mu0.size:
        raise ValueError(f"mu_index={mu_index!r} is out of range for {study.mu0.size} friction coefficients")
    healthy, cracked, thresholds = [], [], []
    for sig in signals:
        i, m = study.index(sig, indicator)
        healthy.append(study.healthy[mu_index, i, m])
        cracked.append(study.cracked[mu_index, i, m, hit[0]])
        thresholds.append(float(study.thresholds[mu_index, i, m]))
    view = IndicatorSpreadView([SIGNAL_LABELS[s] for s in signals])
    return view.update(healthy, cracked, thresholds, indicator)


class IndicatorSpreadView:
    """Histograms of an indicator over healthy and cracked gears, one panel per signal, with the threshold
    and the share detected in each title: a view the widget updates in place (one figure with fixed
    margins and its own canvas; no layout engine, no new figure per move; see
    :mod:`gearlib.figures.response_views`)."""

    _PANEL_IN, _GAP_IN, _TOP_IN, _BOTTOM_IN = 1.5, 0.8, 0.34, 0.9

    @styled
    def __init__(self, titles: Sequence[str], n_bins: int = 24) -> None:
        self.titles = tuple(titles)
        if not self.titles:
            raise ValueError("titles must name at least one panel")
        n = len(self.titles)
        height = self._TOP_IN + n * self._PANEL_IN + (n - 1) * self._GAP_IN + self._BOTTOM_IN
        self.fig = fixed_margin_figure((FIGURE_WIDTH_IN, height), left_in=0.78, right_in=0.14,
                                       bottom_in=self._BOTTOM_IN, top_in=self._TOP_IN,
                                       hspace=self._GAP_IN / self._PANEL_IN)
        FigureCanvasAgg(self.fig)
        self.axes = list(self.fig.subplots(n, 1, squeeze=False)[:, 0])
        edges = np.linspace(0.0, 1.0, n_bins + 1)
        self._bins = n_bins
        self._stairs, self._lines = [], []
        for ax in self.axes:
            pair = [ax.stairs(np.zeros(n_bins), edges, fill=True, color=color, alpha=0.55, label=label)
                    for color, label in ((COLORS["without"], "healthy"), (COLORS["with"], "cracked"))]
            self._stairs.append(pair)
            self._lines.append(ax.axvline(0.5, color="black", ls="--", lw=1.2, label="threshold"))
            ax.set_ylabel("gears")
            ax.yaxis.set_major_locator(MaxNLocator(integer=True, nbins=4))
        # in the band under the panels, off the data
        self.axes[0].legend(loc="lower center", bbox_to_anchor=(0.5, 0.0), bbox_transform=self.fig.transFigure,
                            ncols=3, fontsize=12, frameon=False, handlelength=1.2, columnspacing=0.8)

    @styled
    def update(self, healthy: Sequence[NDArray[np.float64]], cracked: Sequence[NDArray[np.float64]],
               thresholds: Sequence[float], indicator: str) -> Figure:
        """Show the indicator's values over healthy and cracked gears per panel; returns the figure."""
        if indicator not in DIAGNOSTIC_INDICATORS:
            raise ValueError(f"indicator={indicator!r} is invalid: one of {', '.join(DIAGNOSTIC_INDICATORS)}")
        if not len(healthy) == len(cracked) == len(thresholds) == len(self.axes):
            raise ValueError(f"one set of values and a threshold per panel ({len(self.axes)}) are needed")
        for ax, (sh, sc), line, h, c, thr, title in zip(self.axes, self._stairs, self._lines, healthy, cracked,
                                                      thresholds, self.titles):
            both = np.concatenate((np.asarray(h, dtype=float), np.asarray(c, dtype=float)))
            lo, hi = float(both.min()), float(both.max())
            edges = np.linspace(lo, hi if hi > lo else lo + 1.0, self._bins + 1)
            counts = [np.histogram(v, bins=edges)[0] for v in (h, c)]
            sh.set_data(counts[0], edges)
            sc.set_data(counts[1], edges)
            line.set_xdata([thr, thr])
            ax.set_xlim(edges[0], edges[-1])
            ax.set_ylim(0.0, 1.12 * max(1, max(int(k.max()) for k in counts)))
            pod = float(np.mean(np.asarray(c) > thr))
            ax.set_title(f"{title}: detected {pod:.0%}", y=1.0)
            ax.set_xlabel(INDICATOR_TITLES[indicator], labelpad=1)
        return self.fig
