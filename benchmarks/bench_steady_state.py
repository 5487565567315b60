"""Benchmark: exact periodic steady state vs time integration through the transient.

For the default parameters, with and without friction, the steady-state harmonics of the pinion's
accelerations (y_p, x_p, theta_p at 1-3 x GMF) are computed three ways:

* ``periodic``: gearlib.solvers.periodic.periodic_steady_state (Floquet / monodromy, one mesh period);
* ``LSODA`` and ``Radau``: gearlib.solvers.simulation.simulate over 0.5 s from the static equilibrium,
  restarted at every switching instant, harmonics from the last 20 mesh periods.

Each integrator runs at the loosest tolerance (from a ladder) whose harmonics agree with the exact
orbit sampled the same way to 1e-6 relative. Times are medians of repeated runs; ratios are to LSODA
measured in the same run; peak memory is from tracemalloc. At the end: a 500-speed sweep, and the
widget updates of chapters 7-8 with where their time goes (``--widget-only`` runs just that part).
Usage::

    .venv/bin/python benchmarks/bench_steady_state.py [--repeats N] [--t-end S] [--widget-only]
"""

from __future__ import annotations

import argparse
import contextlib
import io
import platform
import statistics
import time
import tracemalloc

import numpy as np

from gearlib import GearParameters, gear_geometry
from gearlib.solvers.periodic import periodic_steady_state
from gearlib.solvers.simulation import simulate
from gearlib.solvers.spectra import harmonic_amplitudes
from gearlib.studies.sweep import speed_sweep

DOFS = ("y_p", "x_p", "theta_p")
PER = 32  # samples per mesh period, for both the orbit and the runs
TOL_LADDER = (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11)


def orbit_harmonics(p: GearParameters) -> np.ndarray:
    ss = periodic_steady_state(p, samples_per_period=PER)
    g = gear_geometry(p)
    return np.array([harmonic_amplitudes(ss.acceleration[i], g.mesh_period / PER, g.gmf_hz) for i in (2, 4, 0)])


def run_harmonics(p: GearParameters, method: str, rtol: float, t_end: float) -> np.ndarray:
    run = simulate(p, t_end=t_end, method=method, rtol=rtol, samples_per_period=PER)
    g = gear_geometry(p)
    w = run.steady_window(20)
    return np.array([harmonic_amplitudes(run.acceleration[run.dof(d)][w], g.mesh_period / PER, g.gmf_hz)
                     for d in DOFS])


def rel_error(h: np.ndarray, ref: np.ndarray) -> float:
    scale = np.maximum(np.abs(ref), 1e-9 * np.abs(ref).max())
    mask = np.abs(ref) > 1e-9 * np.abs(ref).max()
    return float(np.max(np.abs(h - ref)[mask] / scale[mask])) if mask.any() else float(np.abs(h).max())


def timed(fn, repeats: int) -> tuple[float, float]:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    tracemalloc.start()
    fn()
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return statistics.median(times), peak / 2**20


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--t-end", type=float, default=0.5)
    ap.add_argument("--widget-only", action="store_true", help="only the widget-update timing")
    args = ap.parse_args()
    if args.widget_only:
        widget_timing()
        return
    print(f"# {platform.processor() or platform.machine()}, Python {platform.python_version()}, "
          f"numpy {np.__version__}; t_end = {args.t_end} s, repeats = {args.repeats}")
    rows = []
    for label, p in (("without friction", GearParameters(mu0=0.0)), ("with friction", GearParameters())):
        ref = orbit_harmonics(p)
        periodic_steady_state(p)  # warm-up: derivation and lambdify
        t_per, m_per = timed(lambda: periodic_steady_state(p), max(50, args.repeats))
        results = {"periodic": (t_per, m_per, rel_error(ref, ref), None)}
        for method in ("LSODA", "Radau"):
            chosen = None
            for rtol in TOL_LADDER:  # tolerance search on a shorter run (the transient is over by 0.04 s)
                if rel_error(run_harmonics(p, method, rtol, 0.06), ref) <= 1e-6:
                    chosen = rtol
                    break
            if chosen is None:
                results[method] = (float("nan"), float("nan"), float("nan"), None)
                continue
            err = rel_error(run_harmonics(p, method, chosen, args.t_end), ref)
            t_m, mem = timed(lambda: simulate(p, t_end=args.t_end, method=method, rtol=chosen,
                                              samples_per_period=PER), args.repeats)
            results[method] = (t_m, mem, err, chosen)
        t_lsoda = results["LSODA"][0]
        for name, (t_m, mem, err, rtol) in results.items():
            rows.append((label, name, rtol, t_m, t_lsoda / t_m, mem, err))
    print("| case | method | rtol | median time (s) | speed-up vs LSODA | peak memory (MiB) | max rel. error of harmonics |")
    print("|---|---|---|---|---|---|---|")
    for label, name, rtol, t_m, ratio, mem, err in rows:
        rt = "-" if rtol is None else f"{rtol:g}"
        print(f"| {label} | {name} | {rt} | {t_m:.4g} | {ratio:.1f}x | {mem:.1f} | {err:.1e} |")

    p = GearParameters()
    speeds = np.linspace(200.0, 3000.0, 500)
    t0 = time.perf_counter()
    sw = speed_sweep(p, speeds)
    t_sweep = time.perf_counter() - t0
    print(f"\n500-speed sweep (200-3000 rpm, with friction): {t_sweep:.2f} s "
          f"({1e3 * t_sweep / speeds.size:.1f} ms per speed; {int((~sw.stable).sum())} unstable speeds)")

    widget_timing()


def widget_timing() -> None:
    """Compute + redraw of the widgets of chapters 7-8, each slider move timed end to end.

    An update solves two steady states, updates the view's figure and renders its PNG
    (gearlib.widgets._base.show_figure). The baseline, in the same run, builds a fresh view (a new
    figure) on every move, as the widgets did before they kept one. Outside a kernel ``display``
    would print the image's repr, so it is replaced by a no-op; the PNG is still rendered and encoded.
    Then the time-response update is split into its parts (medians of 15).
    """
    import matplotlib

    matplotlib.use("Agg")
    import gearlib.widgets._base as widget_base
    from gearlib.figures.response_views import SpectrumView, TimeResponseView
    from gearlib.widgets import response as widget_response

    widget_base.display = lambda *_: None
    p = GearParameters()
    mu0_values = [0.05, 0.15, 0.1, 0.2, 0.12, 0.08, 0.18, 0.03, 0.25]

    def slider_median(make_widget) -> float:
        times = []
        with contextlib.redirect_stdout(io.StringIO()):  # clear_output's terminal codes outside a kernel
            slider = make_widget().children[0].children[0]
            assert slider.description == "μ0", slider.description
            for v in mu0_values:
                t0 = time.perf_counter()
                slider.value = v
                times.append(time.perf_counter() - t0)
        return statistics.median(times)

    rows = [
        ("time response", lambda: widget_response.time_response_widget(),
         lambda: widget_response._steady_pair_widget(lambda a, b: TimeResponseView().update(a, b), None)),
        ("spectra", lambda: widget_response.spectra_widget(),
         lambda: widget_response._steady_pair_widget(lambda a, b: SpectrumView().update(a, b), None)),
    ]
    print(f"\nwidget updates (mu0 slider, median of {len(mu0_values)} moves)")
    print("| widget | view updated in place (ms) | fresh view per move (ms) | ratio |")
    print("|---|---|---|---|")
    for name, view_widget, rebuild_widget in rows:
        t_view, t_rebuild = slider_median(view_widget), slider_median(rebuild_widget)
        print(f"| {name} | {1e3 * t_view:.0f} | {1e3 * t_rebuild:.0f} | {t_rebuild / t_view:.2f}x |")

    pair = periodic_steady_state(p.replace(mu0=0.0)), periodic_steady_state(p)
    view = TimeResponseView()
    view.update(*pair)
    bare = TimeResponseView()  # the same figure without any text: what the text costs to draw
    bare.update(*pair)
    bare.axes[0].get_legend().remove()
    for ax in bare.axes:
        ax.tick_params(labelleft=False, labelbottom=False)
        ax.set_title("")
        ax.set_ylabel("")
        ax.set_xlabel("")

    def png(level: int) -> None:
        view.fig.savefig(io.BytesIO(), format="png", pil_kwargs={"compress_level": level})

    parts = [
        ("two steady states", lambda: (periodic_steady_state(p.replace(mu0=0.0)), periodic_steady_state(p))),
        ("view.update", lambda: view.update(*pair)),
        ("Agg draw", view.fig.canvas.draw),
        ("Agg draw, no text items", bare.fig.canvas.draw),
        ("savefig PNG, zlib level 1 (draw + encode)", lambda: png(1)),
        ("savefig PNG, zlib level 6 (draw + encode)", lambda: png(6)),
    ]
    print("\ntime-response update, its parts (median of 15)")
    print("| part | ms |")
    print("|---|---|")
    for name, fn in parts:
        print(f"| {name} | {1e3 * timed(fn, 15)[0]:.1f} |")


if __name__ == "__main__":
    main()
