"""Cost of the forensics chapter's studies, in units of one friction comparison measured in the same run.

Run: ``.venv/bin/python benchmarks/bench_forensics.py [--repeats N]``. Each study is the chapter's call
(``book/forensics.ipynb``); the unit is :func:`gearlib.friction_comparison` of the defaults (two exact
steady states), so the ratios carry over to another machine better than the seconds. Medians of N
runs (default 3), caches cleared between runs (a study's cost includes building its models).
``OPENBLAS_NUM_THREADS=1`` as the Makefile sets it. Results are recorded in ``benchmarks/README.md``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import gearlib as gl  # noqa: E402
from gearlib.model.geometry import gear_geometry  # noqa: E402
from gearlib.model.system import gear_system  # noqa: E402


def _clear() -> None:
    from gearlib.studies import reconstruction

    # gear_system and gear_geometry are lru_caches inside the takes_model wrapper
    for cached in (gear_system.__wrapped__, gear_geometry.__wrapped__, reconstruction._run,
                   reconstruction._baseline_peak, reconstruction._fitted_bearings):
        cached.cache_clear()


def _time(fn, repeats: int) -> float:  # type: ignore[no-untyped-def]
    out = []
    for _ in range(repeats):
        _clear()
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return statistics.median(out)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)
    p = gl.GearParameters()
    mus = np.unique(np.append(np.geomspace(0.01, 0.99, 24), p.mu0))
    n_tried = len(gl.reconstruction_search(p))
    cases = {
        "friction_comparison (the unit)": lambda: gl.friction_comparison(p),
        "friction_bound, 25 mu0, 512 points": lambda: gl.friction_bound(p, mus),
        "bound_reach (ratio 2)": lambda: gl.bound_reach(p, 2.0),
        "friction_stability 12 x 12 (border per row) + stability_border": lambda: (
            gl.friction_stability(p, np.linspace(0.02, 0.9, 12), np.geomspace(1, 500, 12)),
            gl.stability_border(p)),
        "stability_map over speed, 6 mu0 x 12 speeds": lambda: gl.stability_map(
            p, np.linspace(300, 6000, 12), "mu0", np.linspace(0.02, 0.9, 6)),
        f"reconstruction_search ({n_tried} readings, each run or both)": lambda: gl.reconstruction_search(p),
        "reconstruction_search, bearings fitted per hypothesis": lambda: gl.reconstruction_search(
            p, fit_bearings=True),
    }
    gl.friction_comparison(p)  # imports and the generated model, outside the timings
    times = {name: _time(fn, args.repeats) for name, fn in cases.items()}
    unit = times["friction_comparison (the unit)"]
    print(f"repeats {args.repeats}, Python {sys.version.split()[0]}, NumPy {np.__version__}, "
          f"{os.cpu_count()} cores\n")
    print("| study | median (s) | in friction comparisons |")
    print("|---|---|---|")
    for name, t in times.items():
        print(f"| {name} | {t:.3g} | {t / unit:.0f} |")


if __name__ == "__main__":
    main()
