"""gearlib.paper holds the paper's reported numbers and imports nothing heavy."""

import subprocess
import sys

from gearlib import paper
from gearlib.model.geometry import gear_geometry
from gearlib.model.parameters import GearParameters
from gearlib.studies.scorecard import FIGURES


def test_paper_module_imports_without_the_solvers():
    # (numpy comes with the gearlib package itself; the paper module must add no solver or plotting)
    code = ("import sys, gearlib.paper; print(sorted(m for m in ('scipy', 'sympy', 'matplotlib', "
            "'gearlib.solvers.modal', 'gearlib.solvers.periodic', 'gearlib.studies.scorecard') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_every_paper_figure_has_one_scorecard_entry():
    assert [f["figure"] for f in FIGURES] == list(paper.PAPER_FIGURES)
    assert all(f["shows"] == paper.PAPER_FIGURES[f["figure"]] for f in FIGURES)
    assert all(f["paper_says"] for f in FIGURES)


def test_printed_values_are_quoted_not_used():
    g = gear_geometry(GearParameters())
    assert g.contact_ratio_printed == paper.PRINTED_CONTACT_RATIO == paper.PAPER["contact_ratio"]
    assert abs(g.contact_ratio - paper.PRINTED_CONTACT_RATIO) > 1e-4  # ours is derived, not the print
    assert paper.PAPER["with_friction"]["y_p"]["peak"] == paper.FRICTION_PEAK_FACTOR * paper.PAPER[
        "without_friction"]["y_p"]["peak"]
