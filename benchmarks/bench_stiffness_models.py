"""Cost of the tooth-stiffness presets (issue 27) against the book's model, measured in the same run.

Run: ``.venv/bin/python benchmarks/bench_stiffness_models.py [--repeats N]``. Medians of N runs
(default 7). ``OPENBLAS_NUM_THREADS=1`` as the Makefile sets it. Results in ``benchmarks/README.md``.

* The unit (baseline): the book's preset, K_m(t) over one mesh period, 400 instants, with a crack of
  half its deepest on the tooth in contact (``pe_mesh_stiffness``).
* The same for every preset: the issue's target is <= 50 ms each.
* The whole comparison of the chapter "Which tooth model?" (4 presets x 5 crack levels, the path and
  the mesh) for each of its two pairs, and its figure.
"""

from __future__ import annotations

import argparse
import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import gearlib as gl  # noqa: E402
from bench_detection import _median  # noqa: E402  (the script's folder is on sys.path)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    n = ap.parse_args().repeats
    p = gl.GearParameters()
    t = np.linspace(0.0, gl.gear_geometry(p).mesh_period, 400)
    rows = []
    for name in gl.STIFFNESS_MODELS:
        tooth = gl.ToothProperties.from_model(name)
        crack = gl.Crack(depth=0.5 * gl.max_crack_depth(p, tooth))
        gl.pe_mesh_stiffness(t, p, tooth, crack)  # warm the geometry cache, as a chapter has
        rows.append((f"K_m over a mesh period with a crack, preset {name}",
                     _median(lambda: gl.pe_mesh_stiffness(t, p, tooth, crack), n)))
    for case in (gl.book_pair(), gl.wu2008_pair()):
        rows.append((f"stiffness_model_comparison, {case.label}",
                     _median(lambda: gl.stiffness_model_comparison(case), max(1, n // 2))))
    from gearlib.figures import stiffness_models_figure

    c = gl.stiffness_model_comparison()

    def figure() -> None:
        fig = stiffness_models_figure(c)
        fig.savefig(os.devnull, format="png")
        plt.close(fig)

    rows.append(("stiffness_models_figure, drawn to PNG", _median(figure, max(1, n // 2))))
    unit = rows[0][1]
    print("| case | median (ms) | in units of the book preset |")
    print("|---|---|---|")
    for label, sec in rows:
        print(f"| {label} | {1e3 * sec:.2f} | {sec / unit:.2f} |")


if __name__ == "__main__":
    main()
