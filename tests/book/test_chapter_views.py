"""The chapter views (scripts/chapter_views.py): what JupyterLab and the live site show of each chapter.

Every view must read without Jupyter Book: no MyST markup left, every number of the prose taken from
the chapter's stored (nbval-checked) glue outputs, every figure attached, the bookkeeping gone and the
code still valid Python. That the numbering equals the built book's is checked against the HTML in
tests/book/test_book_browser.py.
"""

from __future__ import annotations

import ast
import base64
import importlib.util
import re
import sys
from functools import lru_cache
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[2]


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
    widths = cv.glued_widths(source)
    for cell in nb.cells:
        for key, bundle in cell.get("attachments", {}).items():
            assert bundle["image/png"] == images[key[:-4]]
            assert f'src="attachment:{key}"' in cell.source
            # a 2x PNG is shown at its output's width, half its pixels (the chapters draw "retina")
            png = base64.b64decode(bundle["image/png"])
            pixels = int.from_bytes(png[16:20], "big")
            assert widths[key[:-4]] == pixels // 2, key
            assert f'src="attachment:{key}" width="{pixels // 2}"' in cell.source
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
    assert cv.render_text(ctx, block) == (
        '<div class="alert alert-block alert-info">\n\n**Learning goals**\n\nYou can\n\n* do it\n\n</div>\n')
    fig = "```{glue:figure} f\n:name: fig-a\n\nThe $x$ caption.\n```"
    out = cv.render_text(ctx, fig)
    assert out.startswith('<p align="center"><img src="attachment:f.png" alt="Fig. 2.1: The x caption."/></p>')
    assert out.endswith("*Fig. 2.1.* The $x$ caption.")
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
    # a glued figure is displayed instead, so that a re-run shows the reader's own figure
    figure_cell = 'glue("fig_a", fig_a, display=False)\nglue("n", 3.0, display=False)\nif True:\n    glue("fig_b", fb, display=False)'
    assert cv.strip_bookkeeping(figure_cell, {"fig_a", "fig_b"}) == "display(fig_a)\nif True:\n    display(fb)"


@pytest.mark.parametrize("name", [p.stem for p in CHAPTERS])
def test_a_view_opens_with_how_to_use_it_and_no_stale_widget(name):
    nb = _view(name)
    assert nb.cells[1].cell_type == "markdown" and "Run All Cells" in nb.cells[1].source
    assert "Table 1" in nb.cells[1].source and "start over" in nb.cells[1].source
    setup = nb.cells[2]
    assert setup.cell_type == "code" and setup.metadata["jupyter"]["source_hidden"] and "font_manager" in setup.source
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            assert cv.WIDGET not in out.get("data", {}) and "VBox(" not in str(out.get("data", {}))


def test_every_glued_figure_is_displayed_again_where_it_was_glued():
    """A reader who changes ``p`` and re-runs sees each figure follow: the view displays every figure
    the chapter glued, right where it was glued."""
    for path in CHAPTERS:
        values, images = cv.glued_values(nbformat.read(path, as_version=4))
        code = "\n".join(c.source for c in _view(path.stem).cells if c.cell_type == "code")
        assert code.count("display(") >= len(images) > 0 or not images, path.stem


def test_alt_text_reads_math_out_and_carries_no_latex():
    assert cv._alt_text(r"Mesh stiffness $K_m(t)$ over $(2 - \varepsilon)\,T_m$ with $\mu_0 = 0.1$") == (
        "Mesh stiffness K_m(t) over (2 - ε) T_m with μ_0 = 0.1")
    for name in [p.stem for p in CHAPTERS]:
        for cell in _view(name).cells:
            for alt in re.findall(r'alt="([^"]*)"', cell.source):
                assert not re.search(r"[\\{}$]", alt), (name, alt)
