"""Cost of the steady state over one pinion revolution (gearlib.solvers.revolution) against the mesh-period one.

Run: ``.venv/bin/python benchmarks/bench_revolution.py [--repeats N]``. Times are medians of N runs
(default 20) in one process, after a warm-up that runs the SymPy derivation; ratios are to the
mesh-period solver (``periodic_steady_state``, default settings) in the same run. Each revolution
solve starts from an empty propagator cache unless the row says otherwise. The sweep rows solve 20
meshes whose two "cracked" classes (the two periods the weakened tooth is in contact) differ from
mesh to mesh (stiffness loss 2 % ... 40 % in part of the period); with a shared cache the healthy
class is computed once for all 20, without it once per mesh. The last column compares the mesh
harmonics 1-3 x GMF of y_p, theta_p and x_p with those of the mesh-period solver refined to
max_hop_fraction = 1/512 (relative to each DOF's largest harmonic).

Targets: one revolution steady state <= 0.1 s; 20 meshes differing in one or two classes <= 3 s.

Recorded 2026-12-15 on the project's 2-core x86_64 machine (Python 3.11.7, NumPy 2.4.6, SciPy 1.17.1,
OPENBLAS_NUM_THREADS=1), other processes running (load average 2-5), default settings
(16 panels x 6 Gauss points, 64 samples per mesh period, 580 shaft orders):

repeats = 40 (sweeps: 10), load average 5.0
| computation | median time (s) | ratio to mesh period | max rel. error of 1-3 x GMF |
|---|---|---|---|
| mesh period (periodic_steady_state) | 0.003885 | 1.0x | - |
| revolution, paper mesh (1 class) | 0.01079 | 2.8x | 1.0e-10 |
| revolution, cracked mesh (3 classes) | 0.0236 | 6.1x | - |
| revolution, cracked mesh, classes cached | 0.003098 | 0.8x | - |
| 20 cracked meshes, shared cache (total) | 0.4035 | 103.9x | - |
| 20 cracked meshes, no sharing (total) | 0.6788 | 174.7x | - |

A second run, once the book's cracked-tooth model (``gearlib.studies.cracked_tooth``: potential-energy
tooth-pair stiffness with a root crack, stiffness-proportional load sharing) was added, load average 0.7,
``--repeats 20``:

| computation | median time (s) | ratio to mesh period | max rel. error of 1-3 x GMF |
|---|---|---|---|
| mesh period (periodic_steady_state) | 0.002985 | 1.0x | - |
| revolution, paper mesh (1 class) | 0.008981 | 3.0x | 1.0e-10 |
| revolution, cracked mesh (3 classes) | 0.02316 | 7.8x | - |
| revolution, cracked mesh, classes cached | 0.003097 | 1.0x | - |
| 20 cracked meshes, shared cache (total) | 0.3597 | 120.5x | - |
| 20 cracked meshes, no sharing (total) | 0.4732 | 158.5x | - |
| cracked tooth, one new depth (mesh + solve) | 0.03802 | 12.7x | - |
| cracked tooth, 20-depth sweep with indicators (total) | 0.5563 | 186.3x | - |

The book's crack: one new depth in 0.04 s (target 0.1 s), the chapter's 20-depth sweep in 0.56 s
(target 3 s). Without ``OPENBLAS_NUM_THREADS=1`` and with other processes on both cores the same
sweep took 6.6 s: the small matrix products of the Magnus exponentials then wait for BLAS threads.

(``--repeats 40``; two runs a minute apart with ``--repeats 20`` gave 0.024 / 0.038 / 0.0077 s for
the three single solves and 1.08 / 0.53 s for the two sweeps: with the machine shared, single
numbers move by a factor of 2, and the shared-cache sweep is the faster one in repeated interleaved
runs, 0.37-0.43 s against 0.47-0.49 s.) Before ``GearSystem.state_matrices`` evaluated the
lambdified matrix for all points in one call (pointwise calls, ~10 us each), the same rows were
0.025, 0.056 and 0.87 s (shared sweep) in an earlier run (load average 3.4). Both targets are met
with a margin of 4x (one solve, 3 classes) and 7x (sweep). Where a 3-class solve goes: per new class
~7 ms (lambdified matrices ~1 ms, the batched expm of ~200 augmented 12 x 12 Magnus exponents ~3 ms,
the 580-order Fourier maps and running products the rest), and ~3 ms to assemble the revolution from
the class maps.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from gearlib import GearParameters, gear_geometry  # noqa: E402
from gearlib.solvers.periodic import periodic_steady_state  # noqa: E402
from gearlib.solvers.revolution import (  # noqa: E402
    PeriodClass,
    PropagatorCache,
    RevolutionMesh,
    coefficients_with_stiffness,
    paper_period_class,
    paper_revolution_mesh,
    revolution_steady_state,
    revolution_steady_states,
)

DOFS = ("y_p", "theta_p", "x_p")


def timed(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def weakened(p: GearParameters, loss: float, start: float, end: float, name: str) -> PeriodClass:
    """The paper's period with the stiffness reduced by ``loss`` for start T <= tau < end T."""
    healthy = paper_period_class(p)
    T = gear_geometry(p).mesh_period

    def coefficients(tau):
        k = healthy.coefficients(tau).K_m * np.where((tau >= start * T) & (tau < end * T), 1.0 - loss, 1.0)
        return coefficients_with_stiffness(p, tau, k)

    return PeriodClass(coefficients, healthy.breakpoints + (start * T, end * T), name=name)


def cracked_mesh(p: GearParameters, loss: float) -> RevolutionMesh:
    """Two consecutive periods with new classes: the weak tooth entering (late in the period) and leaving."""
    ids = tuple(1 if j == 20 else 2 if j == 21 else 0 for j in range(p.z_p))
    return RevolutionMesh(p, ids, (paper_period_class(p), weakened(p, loss, 0.45, 0.95, f"enter {loss}"),
                                   weakened(p, loss, 0.05, 0.6, f"leave {loss}")))


def gmf_error(p: GearParameters, rev) -> float:
    ref = periodic_steady_state(p, max_hop_fraction=1 / 512, gauss_points=8)
    errs = []
    for dof in DOFS:
        h_ref = ref.harmonic_amplitudes(dof, 3)
        if h_ref.max() > 0:
            errs.append(np.abs(rev.harmonic_amplitudes(dof, 3) - h_ref).max() / h_ref.max())
    return max(errs)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeats", type=int, default=20)
    args = ap.parse_args()
    p = GearParameters()
    losses = np.linspace(0.02, 0.40, 20)
    paper = paper_revolution_mesh(p)
    weak = cracked_mesh(p, 0.2)
    periodic_steady_state(p)
    revolution_steady_state(weak)  # warm-up: derivation, lambdify, expm

    t_per = timed(lambda: periodic_steady_state(p), max(50, args.repeats))
    rows = [("mesh period (periodic_steady_state)", t_per, "-")]
    t = timed(lambda: revolution_steady_state(paper), args.repeats)
    rows.append(("revolution, paper mesh (1 class)", t, f"{gmf_error(p, revolution_steady_state(paper)):.1e}"))
    rows.append(("revolution, cracked mesh (3 classes)", timed(lambda: revolution_steady_state(weak), args.repeats),
                 "-"))
    warm = PropagatorCache()
    revolution_steady_state(weak, cache=warm)
    rows.append(("revolution, cracked mesh, classes cached", timed(lambda: revolution_steady_state(weak, cache=warm),
                                                                   args.repeats), "-"))
    n_sweep = max(3, args.repeats // 4)
    meshes = [cracked_mesh(p, float(x)) for x in losses]
    rows.append(("20 cracked meshes, shared cache (total)", timed(lambda: revolution_steady_states(meshes), n_sweep),
                 "-"))
    rows.append(("20 cracked meshes, no sharing (total)",
                 timed(lambda: [revolution_steady_state(m) for m in meshes], n_sweep), "-"))
    # The book's cracked tooth (gearlib.studies.cracked_tooth): potential-energy stiffness, a root crack; one
    # new depth (its two cracked classes built and solved; the healthy class cached), and the 20-depth
    # sweep of the chapter at one friction coefficient, indicators included.
    from gearlib.studies.cracked_tooth import crack_depth_sweep
    from gearlib.studies.cracked_tooth import cracked_mesh as tooth_crack
    from gearlib.model.tooth_stiffness import ToothProperties, max_crack_depth

    q_max = max_crack_depth(p, ToothProperties())
    revolution_steady_state(tooth_crack(p, 0.3 * q_max).mesh)
    depths = iter(np.linspace(0.01, 0.95, 10_000) * q_max)
    rows.append(("cracked tooth, one new depth (mesh + solve)",
                 timed(lambda: revolution_steady_state(tooth_crack(p, float(next(depths))).mesh), args.repeats), "-"))
    rows.append(("cracked tooth, 20-depth sweep with indicators (total)",
                 timed(lambda: crack_depth_sweep(p, np.linspace(0.0, 0.95 * q_max, 20), [p.mu0]), n_sweep), "-"))
    print(f"repeats = {args.repeats} (sweeps: {n_sweep}), load average {os.getloadavg()[0]:.1f}")
    print("| computation | median time (s) | ratio to mesh period | max rel. error of 1-3 x GMF |")
    print("|---|---|---|---|")
    for name, t, err in rows:
        print(f"| {name} | {t:.4g} | {t / t_per:.1f}x | {err} |")


if __name__ == "__main__":
    main()
