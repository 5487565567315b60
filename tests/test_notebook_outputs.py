"""What nbval may skip: only widget views and timings, each with its reason in the cell's metadata."""

from pathlib import Path

import nbformat
import pytest

BOOK = Path(__file__).resolve().parents[1] / "book"
NOTEBOOKS = sorted(BOOK.glob("*.ipynb"))
IGNORE = "nbval-ignore-output"


def _ignored_cells():
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        for i, cell in enumerate(nb.cells):
            if cell.cell_type == "code" and IGNORE in cell.metadata.get("tags", []):
                yield pytest.param(cell, id=f"{path.stem}-{i}")


def test_there_are_chapters_and_few_ignored_cells():
    assert len(NOTEBOOKS) >= 10
    assert len(list(_ignored_cells())) <= 12


@pytest.mark.parametrize("cell", list(_ignored_cells()))
def test_an_ignored_cell_is_a_widget_or_a_timing_and_says_so(cell):
    reason = cell.metadata.get("nbval-ignore-reason", "")
    mimes = {m for o in cell.outputs for m in o.get("data", {})}
    if reason.startswith("widget"):
        assert "application/vnd.jupyter.widget-view+json" in mimes
    else:
        assert reason.startswith("timing"), f"no accepted reason given: {reason!r}"
        assert "perf_counter" in cell.source or "timeit" in cell.source or "_seconds" in cell.source
        # a timing cell glues times only, so nothing else escapes the comparison
        names = [o["metadata"]["scrapbook"]["name"] for o in cell.outputs if "scrapbook" in o.get("metadata", {})]
        assert names and all(n.endswith(("_seconds", "_ms")) for n in names), names


def test_every_notebook_is_stored_with_outputs():
    # strict nbval passes vacuously on a notebook saved without outputs
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        code = [c for c in nb.cells if c.cell_type == "code" and c.source.strip()]
        assert sum(bool(c.outputs) for c in code) >= len(code) // 2, path.name
