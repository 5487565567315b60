"""The print edition (``make pdf``): every chapter a PDF on A4 with its text, figures and exercises.

Checked on the PDFs that ``scripts/print_edition.py`` wrote (``GEARLIB_PDF_DIR``, default
``_build/pdf``), against its manifest and the student edition's pages they came from:

* one PDF per printed page of ``_toc.yml`` (every page but the API reference), each with the page
  count the manifest records, and ``book.pdf`` with all their pages and a bookmark per chapter;
* every figure the page shows is an image in its PDF (a widget counts as its stored figure);
* every chapter's exercise statements are in its PDF and no solution is; nothing of the screen's
  navigation or buttons is printed;
* no text runs off a page: every piece of text starts inside the page, and none reaches into the right
  margin (the printing script also fails on an element wider than the text column).

A missing build fails the test, it never skips it.
"""

from __future__ import annotations

import json
import os
import re
import sys
from functools import lru_cache
from pathlib import Path

import pytest
from bs4 import BeautifulSoup

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))

from print_edition import printed_pages  # noqa: E402


def _dir(variable: str, default: str) -> Path:
    path = Path(os.environ.get(variable, default))
    return path if path.is_absolute() else ROOT / path


PDF_DIR = _dir("GEARLIB_PDF_DIR", "_build/pdf")
STUDENT = _dir("GEARLIB_STUDENT_HTML", "_build/student/html")
PAGES = printed_pages()
#: Elements of a page that are for the screen only (navigation, search, links back).
SCREEN_ONLY = (".prev-next-area", ".bd-sidebar-primary", ".skip-link", "#pst-back-to-top",
               ".bd-header-article", ".live-link", ".widget-note")
#: The right margin of print.css (13 mm), points; text starting inside it would run off the page.
RIGHT_MARGIN_PT = 13 / 25.4 * 72


@lru_cache(maxsize=1)
def manifest() -> dict:
    path = PDF_DIR / "manifest.json"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `make pdf` first")
    return json.loads(path.read_text())


def chapter(doc: str) -> dict:
    entries = [c for c in manifest()["chapters"] if c["doc"] == doc]
    assert len(entries) == 1, f"{doc}: {len(entries)} entries in the manifest"
    return entries[0]


@lru_cache(maxsize=None)
def reader(name: str):
    from pypdf import PdfReader

    return PdfReader(str(PDF_DIR / name))


def _words(text: str) -> str:
    return " ".join(re.sub(r"[^\w]+", " ", text).split()).lower()


@lru_cache(maxsize=None)
def pdf_text(name: str) -> str:
    return _words(" ".join(p.extract_text() for p in reader(name).pages))


def test_every_printed_page_has_its_pdf():
    assert [c["doc"] for c in manifest()["chapters"]] == PAGES
    assert len(PAGES) >= 15 and not any(p.startswith("book/api/") for p in PAGES)


@pytest.mark.parametrize("doc", PAGES)
def test_the_pdf_has_its_pages_and_figures(doc):
    c = chapter(doc)
    pdf = reader(c["pdf"])
    assert len(pdf.pages) == c["pages"] >= 1
    box = pdf.pages[0].mediabox
    assert abs(float(box.width) - 595.3) < 2 and abs(float(box.height) - 841.9) < 2, "not A4"
    images = sum(len(p.images) for p in pdf.pages)
    assert images >= c["figures"], f"{doc}: {c['figures']} figures on the page, {images} images in the PDF"
    soup = BeautifulSoup((STUDENT / f"{doc}.html").read_text(), "html.parser")
    shown = [img for img in soup.select(".bd-article img")]
    # the page's figures (the stored widget figures are drawn by its script, not in the HTML)
    assert c["figures"] >= len(shown), f"{doc}: the page has {len(shown)} <img>, the manifest {c['figures']}"


@pytest.mark.parametrize("doc", PAGES)
def test_exercises_without_solutions_and_no_screen_furniture(doc):
    c = chapter(doc)
    text = pdf_text(c["pdf"])
    soup = BeautifulSoup((STUDENT / f"{doc}.html").read_text(), "html.parser")
    for ex in soup.select(".exercise"):
        first = ex.select_one("section p") or ex.select_one("p:not(.admonition-title)")
        for math in first.select(".math"):  # typeset formulas are glyphs, not text, in the PDF
            math.replace_with(" ")
        statement = " ".join(_words(first.get_text(" ")).split()[:8])
        assert statement in text, f"{doc}: the exercise {statement!r} is not printed"
    assert "solution to" not in text
    # the screen's furniture: the text of each such element of the page is not on paper
    for selector in SCREEN_ONLY:
        for element in soup.select(selector):
            words = _words(element.get_text(" "))
            if len(words.split()) >= 3:
                assert words not in text, f"{doc}: {selector} ({words[:60]!r}) is printed"
    # the chapter's title and its last section are both on paper
    assert re.sub(r"^[\d ]+", "", _words(c["title"])) in text
    headings = [re.sub(r"^[\d ]+", "", _words(h.get_text())) for h in soup.select(".bd-article h2")]
    if headings:
        assert headings[-1][:40] in text, f"{doc}: the last section {headings[-1]!r} is not printed"


@pytest.mark.parametrize("doc", PAGES)
def test_no_text_runs_off_a_page(doc):
    pdf = reader(chapter(doc)["pdf"])
    off = []
    for k, page in enumerate(pdf.pages, start=1):
        width, height = float(page.mediabox.width), float(page.mediabox.height)

        def visit(text, cm, tm, font, size, k=k, width=width, height=height):
            if not text.strip() or abs(cm[0]) > 20 or abs(cm[3]) > 20:
                return  # a glyph stretched into a rule (MathJax's fraction bars and roots), not text
            x = cm[0] * tm[4] + cm[2] * tm[5] + cm[4]
            y = cm[1] * tm[4] + cm[3] * tm[5] + cm[5]
            if not (0 <= x <= width - RIGHT_MARGIN_PT and 0 <= y <= height):
                off.append(f"page {k}: {text.strip()[:40]!r} at ({x:.0f}, {y:.0f}) pt")

        page.extract_text(visitor_text=visit)
    assert not off, f"{doc}: text outside the page: {off[:5]}"


def test_the_book_is_the_chapters_in_order():
    book = reader("book.pdf")
    chapters = manifest()["chapters"]
    assert len(book.pages) == manifest()["book_pages"] == sum(c["pages"] for c in chapters)
    outline = [item.title for item in book.outline]
    assert outline == [c["title"] for c in chapters]
