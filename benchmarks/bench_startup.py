"""Start-up and per-call cost of gearlib: this checkout against a baseline revision, in one run.

Run: ``.venv/bin/python benchmarks/bench_startup.py [--baseline REV] [--repeats N]``. The baseline
(default ``065f0fd``, the code before the derivation was generated once) is checked out into a
temporary git worktree; both trees run with the same interpreter and packages, the tree chosen by
``PYTHONPATH``. Each command is a fresh process, timed wall-clock end to end; the table gives medians
of N runs (default 7), interleaved baseline/current so that a change of machine load hits both. The
steady state is timed inside one process: the median of 50 solves, each for a new parameter set
(``mu0`` nudged, so no cache is hit), with friction. The study rows time a 64-speed
``speed_sweep`` serially and on a 2-process pool (current tree only; pool start-up included).
``OPENBLAS_NUM_THREADS=1`` as the Makefile sets it. Results are recorded in ``benchmarks/README.md``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

COMMANDS = {
    "import gearlib": ["-c", "import gearlib"],
    "python -m gearlib scorecard --json": ["-m", "gearlib", "scorecard", "--json"],
    "python -m gearlib crack --depth 1e-3": ["-m", "gearlib", "crack", "--depth", "1e-3"],
}

STEADY_STATE = """
import statistics, time
from gearlib import GearParameters, periodic_steady_state
p = GearParameters()
periodic_steady_state(p)
ts = []
for i in range(50):
    q = p.replace(mu0=0.1 + 1e-7 * (i + 1))
    t0 = time.perf_counter(); periodic_steady_state(q); ts.append(time.perf_counter() - t0)
print(statistics.median(ts))
"""

STUDY = """
import sys, time
from concurrent.futures import ProcessPoolExecutor
import numpy as np
from gearlib import GearParameters, speed_sweep
speeds = np.linspace(600.0, 3000.0, 64)
p = GearParameters()
speed_sweep(p, speeds[:2])
t0 = time.perf_counter(); serial = speed_sweep(p, speeds); t_serial = time.perf_counter() - t0
t0 = time.perf_counter()
with ProcessPoolExecutor(2) as ex:
    pooled = speed_sweep(p, speeds, executor=ex)
t_pool = time.perf_counter() - t0
assert all(np.array_equal(serial.amplitudes[d], pooled.amplitudes[d]) for d in serial.amplitudes)
print(t_serial, t_pool)
"""


def _env(tree: Path) -> dict[str, str]:
    env = dict(os.environ, PYTHONPATH=str(tree), OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    return env


def _time_command(tree: Path, args: list[str]) -> float:
    t0 = time.perf_counter()
    subprocess.run([sys.executable, *args], env=_env(tree), cwd=tree, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def _output(tree: Path, code: str) -> list[float]:
    out = subprocess.run([sys.executable, "-c", code], env=_env(tree), cwd=tree, check=True,
                         capture_output=True, text=True).stdout
    return [float(x) for x in out.split()]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", default="065f0fd")
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        base = Path(tmp) / "baseline"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(base), args.baseline],
                       check=True, capture_output=True)
        try:
            trees = {"baseline": base, "current": ROOT}
            rows = []
            for label, cmd in COMMANDS.items():
                times: dict[str, list[float]] = {"baseline": [], "current": []}
                for _ in range(args.repeats):
                    for name, tree in trees.items():
                        times[name].append(_time_command(tree, cmd))
                rows.append((label, statistics.median(times["baseline"]), statistics.median(times["current"])))
            ss = {name: statistics.median(_output(tree, STEADY_STATE)[0] for _ in range(3))
                  for name, tree in trees.items()}
            rows.append(("steady state with friction (one solve, new parameters)", ss["baseline"], ss["current"]))
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(base)], check=False)
    t_serial, t_pool = _output(ROOT, STUDY)
    load = os.getloadavg()[0]
    print(f"baseline {args.baseline}, repeats {args.repeats}, load average {load:.1f}, "
          f"Python {sys.version.split()[0]}, {os.cpu_count()} cores\n")
    print("| quantity | baseline (s) | current (s) | speed-up |")
    print("|---|---|---|---|")
    for label, b, c in rows:
        print(f"| {label} | {b:.4g} | {c:.4g} | {b / c:.1f}x |")
    print(f"\n64-speed speed_sweep: serial {t_serial:.3f} s ({64 / t_serial:.0f} steady states/s), "
          f"2-process pool {t_pool:.3f} s ({64 / t_pool:.0f} steady states/s, pool start-up included)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
