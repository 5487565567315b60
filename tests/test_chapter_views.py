"""The chapter views (scripts/chapter_views.py): what JupyterLab and the live site show of each chapter.

Every view must read without Jupyter Book: no MyST markup left, every number of the prose taken from
the chapter's stored (nbval-checked) glue outputs, every figure attached, the bookkeeping gone and the
code still valid Python. That the numbering equals the built book's is checked against the HTML in
tests/test_book_browser.py.
"""

from __future__ import annotations

import ast
import importlib.util
import re
import sys
from functools import lru_cache
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]


def _load():
    spec = importlib.util.spec_from_file_location("chapter_views", ROOT / "scripts" / "chapter_views.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["chapter_views"] = module  # dataclasses look their module up while the class is made
    spec.loader.exec_module(module)
    return module


cv = _load()
CHAPTERS = cv.chapters()
MARKUP = re.compile(r"\{[\w:-]+\}`|^`{3,}\{|^\(\w[\w-]*\)=|\{glue", re.M)


@lru_cache(maxsize=1)
def _context():
    return cv.number_book(CHAPTERS), cv.bibliography()


@lru_cache(maxsize=None)
def _view(name: str):
    numbering, bib = _context()
    return cv.view(ROOT / "book" / f"{name}.ipynb", numbering, bib)


@pytest.mark.parametrize("name", [p.stem for p in CHAPTERS])
def test_a_view_has_no_book_markup_and_valid_code(name):
    from IPython.core.inputtransformer2 import TransformerManager

    nb = _view(name)
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            assert not MARKUP.search(cell.source), cell.source[:300]
        else:
            assert not re.search(r"\bglue\(", cell.source) and "myst_nb" not in cell.source
            ast.parse(TransformerManager().transform_cell(cell.source))
            assert not any(k.startswith(cv.RECORD) for o in cell.outputs for k in o.get("data", {}))
    nbformat.validate(nb)


@pytest.mark.parametrize("name", [p.stem for p in CHAPTERS])
def test_every_glued_figure_and_number_reaches_the_view(name):
    source = nbformat.read(ROOT / "book" / f"{name}.ipynb", as_version=4)
    values, images = cv.glued_values(source)
    md = "\n".join(c.source for c in source.cells if c.cell_type == "markdown")
    figures = re.findall(r"^`{3,}\{glue:figure\}\s*(\S+)", md, flags=re.M)
    nb = _view(name)
    attached = {k for c in nb.cells for k in c.get("attachments", {})}
    assert attached == {f"{f}.png" for f in figures}
    for cell in nb.cells:
        for key, bundle in cell.get("attachments", {}).items():
            assert bundle["image/png"] == images[key[:-4]]
            assert f"(attachment:{key})" in cell.source
    # every role of the prose had a stored value (render would raise otherwise): check a formatted one
    roles = re.findall(r"\{glue:text\}`([\w]+):([^`]+)`", md)
    assert roles
    key, fmt = roles[0]
    text = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    assert format(values[key], fmt) in text


def test_rendering_of_roles_and_directives():
    numbering = cv.Numbering(figures={"fig-a": "Fig. 2.1"}, equations={"eq-a": "(2.3)"},
                             exercises={"ex-a": "Exercise 2.1"}, titles={"spectra": "Spectra"})
    bib = {"hamad2021": ("Hamad et al.", "2021")}
    ctx = cv._Context(numbering, bib, {"x": 921.4999, "n": 128.0}, {"f": "iVBORw0KGgo="}, "test")
    text = ("f = {glue:text}`x:.1f` Hz, {glue:text}`n:.0f` samples; see {numref}`fig-a`, {eq}`eq-a`, "
            "{doc}`spectra`, {cite}`hamad2021`, {cite:t}`hamad2021`.")
    assert cv.render_text(ctx, text) == ("f = 921.5 Hz, 128 samples; see Fig. 2.1, (2.3), [Spectra](spectra.ipynb), "
                                         "(Hamad et al., 2021), Hamad et al. (2021).")
    assert cv.render_text(ctx, "$$\na = b\n$$ (eq-a)") == "$$\na = b \\tag{2.3}\n$$"
    block = "```{admonition} Learning goals\n:class: tip\nYou can\n\n* do it\n```"
    assert cv.render_text(ctx, block) == "> **Learning goals**\n>\n> You can\n>\n> * do it"
    fig = "```{glue:figure} f\n:name: fig-a\n\nThe $x$ caption.\n```"
    out = cv.render_text(ctx, fig)
    assert out.startswith("![Fig. 2.1: The caption.](attachment:f.png)") and out.endswith("*Fig. 2.1.* The $x$ caption.")
    assert ctx.attachments == {"f.png": {"image/png": "iVBORw0KGgo="}}
    exercise = "```{exercise}\n:label: ex-a\n\nDo it.\n```\n\n```{solution-start} ex-a\n:class: dropdown\n```\nAnswer."
    cells = cv._markdown_cells(cv.render_text(ctx, exercise), {})
    assert [c.source for c in cells] == ["#### Exercise 2.1\n\nDo it.", "#### Solution to Exercise 2.1\nAnswer."]
    assert cells[1].metadata[cv.COLLAPSED] is True and cv.COLLAPSED not in cells[0].metadata
    with pytest.raises(KeyError, match="no stored value"):
        cv.render_text(ctx, "{glue:text}`missing:.1f`")


def test_bookkeeping_is_stripped_and_the_rest_kept_as_written():
    source = (
        "%matplotlib inline\n"
        "from myst_nb import glue\n"
        "x = 2  # a comment that stays\n"
        "glue(\"x\", float(x),\n"
        "     display=False)\n"
        "for k in range(3):\n"
        "    glue(f\"k{k}\", k, display=False)\n"
        "for k in range(2):\n"
        "    print(k)\n"
        "    glue(f\"p{k}\", k, display=False)\n"
        "print(\"%d\"\n"
        "      % x)"
    )
    assert cv.strip_bookkeeping(source) == (
        "%matplotlib inline\n"
        "x = 2  # a comment that stays\n"
        "for k in range(2):\n"
        "    print(k)\n"
        "print(\"%d\"\n"
        "      % x)"
    )
    assert cv.strip_bookkeeping("y = 1") == "y = 1"
