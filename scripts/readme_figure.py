"""Regenerate the figure shown in README.md (docs/readme-figure.png) from gearlib."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

from gearlib import GearParameters  # noqa: E402
from gearlib.figures.response import harmonic_bars_figure  # noqa: E402
from gearlib.solvers.periodic import periodic_steady_state  # noqa: E402

p = GearParameters()
fig = harmonic_bars_figure(periodic_steady_state(p.replace(mu0=0.0)), periodic_steady_state(p))
out = Path(__file__).resolve().parent.parent / "docs" / "readme-figure.png"
fig.savefig(out, dpi=90, metadata={"Software": None})
print(out)
