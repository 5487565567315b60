"""Cost of the detection chapter's sensitivity table (issue 28), against baselines measured in the same run.

Run: ``.venv/bin/python benchmarks/bench_detection_sensitivity.py``. ``OPENBLAS_NUM_THREADS=1`` as the
Makefile sets it, unless the environment sets it otherwise (run once with ``OPENBLAS_NUM_THREADS=2`` to
see what a threaded BLAS costs on a 2-core machine). Results are recorded in ``benchmarks/README.md``.

* The table: ``detection_sensitivity`` over its 16 assumptions (Y and X, mu0 = 0, 0.1, 0.3, 18 depths,
  200 gears), the chapter's call.
* Its baseline: the same 16 rows as 16 separate ``detection_study`` calls (no shared solve, no shared
  period maps).
* The error steady state of 200 gears averaged over 200 revolutions (whole revolutions marched, one
  hunting period at most), against the same average taken of the period-by-period record.
"""

from __future__ import annotations

import os
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import gearlib as gl  # noqa: E402
from gearlib.studies.detection_sensitivity import SENSITIVITY_ASSUMPTIONS  # noqa: E402


def _timed(fn):  # type: ignore[no-untyped-def]
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def main() -> None:
    p = gl.GearParameters()
    depths = np.linspace(0.2e-3, 0.95 * gl.max_crack_depth(p), 18)
    mus = (0.0, 0.1, 0.3)
    gl.detection_study(p, depths[:2], [0.0], signals=("y_p",), settings=gl.DetectionSettings(n_realisations=20))

    def one_by_one():  # type: ignore[no-untyped-def]
        out = []
        for a in SENSITIVITY_ASSUMPTIONS:
            st = gl.detection_study(a.parameters(p), depths, mus, settings=a.applied(gl.DetectionSettings()),
                                    signals=("y_p", "x_p"), tooth=a.tooth())
            out.append([[st.a90_95(s, i) for i in range(3)] for s in ("y_p", "x_p")])
        return np.array(out)

    t_table, sens = _timed(lambda: gl.detection_sensitivity(p, depths, mus))
    t_rows, rows = _timed(one_by_one)
    same = np.array_equal(np.array([r.a90_95 for r in sens.rows]), rows, equal_nan=True)

    err = gl.manufacturing_errors(p, 6, 200, seed=1)
    mesh = gl.cracked_mesh(p, 1.0e-3).mesh
    solve = dict(n_revolutions=200, samples_per_period=16, panels_per_period=8, gauss_points=4,
                 outputs=("y_p", "x_p"))
    gl.error_steady_state(mesh, err, **{**solve, "n_revolutions": 1})
    t_avg, fast = _timed(lambda: gl.error_steady_state(mesh, err, **solve))
    t_rec, slow = _timed(lambda: gl.error_steady_state(mesh, err, records=True, **solve))
    agree = max(float(np.abs(fast.averages[k] - slow.averages[k]).max() / np.abs(slow.averages[k]).max())
                for k in fast.averages)

    print(f"Python {sys.version.split()[0]}, NumPy {np.__version__}, {os.cpu_count()} cores, "
          f"OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}\n")
    print("| case | time (s) | against its baseline |")
    print("|---|---|---|")
    print(f"| 16 rows as 16 detection_study calls (baseline) | {t_rows:.1f} | 1 |")
    print(f"| detection_sensitivity, the same 16 rows | {t_table:.1f} | {t_table / t_rows:.2f} |")
    print(f"| error_steady_state, 200 gears, 200 revolutions, period by period (baseline) | {t_rec:.2f} | 1 |")
    print(f"| the same, whole revolutions and one hunting period | {t_avg:.2f} | {t_avg / t_rec:.2f} |")
    print(f"\nthe table's rows equal the separate studies': {same}; the two averages agree to {agree:.1e}")


if __name__ == "__main__":
    main()
