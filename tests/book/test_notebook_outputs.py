"""What nbval may skip: only widget views and timings, each with its reason in the cell's metadata."""

import json
import math
from pathlib import Path

import nbformat
import pytest

BOOK = Path(__file__).resolve().parents[2] / "book"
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
    ignored = [(p.id.rsplit("-", 1)[0], p.values[0]) for p in _ignored_cells()]
    widgets = [name for name, c in ignored if c.metadata.get("nbval-ignore-reason", "").startswith("widget")]
    # at most one widget per chapter, and the timings few
    assert len(widgets) == len(set(widgets)), widgets
    assert len(ignored) - len(widgets) <= 4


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


def test_glue_bookkeeping_is_hidden_from_the_page():
    # Numbers and figures reach the prose through myst-nb's glue; the calls are plumbing, so they sit
    # in cells the book removes (remove-cell), after the visible cells that compute what they glue.
    shown = []
    for path in NOTEBOOKS:
        nb = nbformat.read(path, as_version=4)
        for i, cell in enumerate(nb.cells):
            if cell.cell_type == "code" and "glue" in cell.source:
                if "remove-cell" not in cell.metadata.get("tags", []):
                    shown.append(f"{path.stem} cell {i}: {cell.source.splitlines()[0]}")
    assert not shown, "glue calls visible on the page:\n" + "\n".join(shown)


def _glued_numbers(nb):
    """Name -> stored value of every number a chapter glues (myst-nb keeps them as text/plain)."""
    out = {}
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            name = o.get("metadata", {}).get("scrapbook", {}).get("name")
            text = o.get("data", {}).get("application/papermill.record/text/plain")
            if name and text is not None:
                try:
                    out[name] = float(text)
                except ValueError:
                    pass
    return out


def test_a_quantity_quoted_in_several_chapters_has_one_value():
    # Chapters glue a quantity they share (gmf_hz, mode_5_hz, mean_mesh_force, ...) under one name,
    # computed the same way; a second computation of "the same" number that disagrees fails here.
    seen = {}
    for path in NOTEBOOKS:
        for name, value in _glued_numbers(nbformat.read(path, as_version=4)).items():
            seen.setdefault(name, []).append((path.stem, value))
    shared = {n: v for n, v in seen.items() if len(v) > 1}
    assert len(shared) >= 25, sorted(shared)
    differ = {n: v for n, v in shared.items() if not all(math.isclose(x, v[0][1], rel_tol=1e-5, abs_tol=1e-12)
                                                         for _, x in v)}
    assert not differ, differ


def _glued_images(path):
    import base64
    import io

    import numpy as np
    from PIL import Image

    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            png = out.get("data", {}).get("application/papermill.record/image/png")
            if png:
                pixels = np.asarray(Image.open(io.BytesIO(base64.b64decode(png))).convert("RGB"))
                yield out["metadata"]["scrapbook"]["name"], pixels


#: Two renderings of one Matplotlib figure differ in a few anti-aliased pixels (0.06 % seen); two
#: different plots differ in far more than this fraction of their pixels.
SAME_IMAGE_FRACTION = 0.01


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_no_two_glued_figures_of_a_chapter_are_the_same_image(path):
    """A figure glued under two names (a reused ``fig``) shows one plot under two captions."""
    images = list(_glued_images(path))
    same = [(a, b) for i, (a, x) in enumerate(images) for b, y in images[i + 1:]
            if x.shape == y.shape and (x != y).any(axis=-1).mean() < SAME_IMAGE_FRACTION]
    assert same == []


@pytest.mark.parametrize("chapter", sorted((Path(__file__).resolve().parents[2] / "book").glob("*.ipynb")),
                         ids=lambda p: p.name)
def test_no_chapter_shows_a_warning_or_an_error_stream(chapter):
    """A reader never sees a RuntimeWarning or a traceback on the page (and a stored path would differ
    on another machine): no stored output is a stderr stream."""
    cells = json.loads(chapter.read_text())["cells"]
    shown = ["".join(o.get("text", ""))[:120] for c in cells if c["cell_type"] == "code"
             for o in c.get("outputs", []) if o.get("output_type") == "stream" and o.get("name") == "stderr"]
    assert shown == []
