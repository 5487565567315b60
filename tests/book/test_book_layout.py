"""Every page of the built book fits its column at 1280 px and at 400 px, in headless Chromium.

For every page of ``_toc.yml`` at a laptop (1280 x 900) and a phone (400 x 900) viewport, with every
request that is not a ``file://`` URL aborted and once MathJax has typeset and the widgets are drawn:

* no display equation, code block, cell output, table, widget or figure is cut off by the column:
  it neither scrolls in its box nor is clipped by an ancestor (overflow hidden/auto), nor reaches
  past the column's edges; and nothing is wider than 1.25 columns. On the phone, code blocks (``pre``
  of cell inputs and outputs) may scroll in their own box;
* the text of every figure (static or in a widget) is shown at least as large as the page's body
  text: the smallest font size a figure may have (``gearlib.figures._style.MIN_FONT_PT``, checked
  for every figure by tests/test_figure_text.py) at the image's dpi, scaled by its rendered width /
  natural width.

The column is the content box of the theme's ``article.bd-article``: the sidebars (collapsed into
drawers on the phone), the header and the secondary TOC are not content. Each failure lists every
offender of the page at once. Needs the built book and Chromium; fails, never skips, without them.

Environment variables:
    BOOK_HTML_DIR  the built HTML folder (default: <repo>/_build/html)
    CHROMIUM       the browser executable (default: chromium on PATH)
    LAYOUT_REPORT  if set, a file to which every measurement is appended as one JSON line
"""

from __future__ import annotations

import pytest

from tests.book import layout_probe as probe
from tests.book.test_book_browser import PAGES

CASES = [(docname, width) for docname in PAGES for width in probe.WIDTHS]
IDS = [f"{docname.rsplit('/', 1)[-1]}-{width}px" for docname, width in CASES]


@pytest.mark.parametrize("measured", CASES, ids=IDS, indirect=True)
def test_page_fits_its_column(measured):
    """No equation, output, code block, table, widget or figure is cut off or wider than 1.25 columns."""
    offenders = probe.layout_offenders(measured)
    if offenders:
        pytest.fail(probe.layout_report(measured, offenders), pytrace=False)


@pytest.mark.parametrize("measured", CASES, ids=IDS, indirect=True)
def test_figure_text_at_least_body_text(measured):
    """The smallest text of every figure image, at its rendered size, is at least the body text size."""
    min_pt, dpi, source = probe.figure_text_constants()
    offenders = probe.figure_text_offenders(measured, min_pt, dpi)
    if offenders:
        pytest.fail(probe.figure_text_report(measured, offenders, min_pt, source), pytrace=False)


# --- a projector (1024 x 768) -------------------------------------------------------------------
WIDEST = [(c, i) for c, i in zip(CASES, IDS) if c[1] == max(probe.WIDTHS)]


@pytest.mark.parametrize("measured", [c for c, _ in WIDEST], ids=[i for _, i in WIDEST], indirect=True)
def test_every_figure_fits_a_projector_screen_or_opens_full_size(measured):
    """On a 1024 x 768 projector a figure and its caption fit one screen, or a click on the figure
    opens it full size (its image alone, which the browser fits to the screen)."""
    figures = measured["projector"]
    height = probe.PROJECTOR[1]
    bad = [f for f in figures if f["height"] > height and f["link"] != f["src"]]
    assert not bad, [(f["alt"], round(f["height"])) for f in bad]
    assert all(f["link"] == f["src"] for f in figures), "every figure opens full size"


def test_the_scorecard_is_compact_on_a_phone_until_asked(browser):
    """On a 400 px phone the scorecard's tables hide their reasons (one short card per row); the
    button shows them, and the page grows by them."""
    context, page, _ = probe.open_page(browser, "book/scorecard", 400)
    try:
        height = lambda: page.evaluate("() => document.querySelector('article.bd-article').scrollHeight")  # noqa: E731
        reasons = lambda: page.evaluate(  # noqa: E731
            "() => [...document.querySelectorAll('td[data-label=\"reason\"]')].filter(td => td.offsetParent).length")
        compact, shown = height(), reasons()
        button = page.locator("button.table-compact-toggle")
        assert button.count() == 1 and button.is_visible() and shown == 0
        button.click()
        assert reasons() > 20 and height() > 1.3 * compact and button.get_attribute("aria-pressed") == "true"
    finally:
        context.close()
    # on a laptop nothing is hidden and there is no button
    context, page, _ = probe.open_page(browser, "book/scorecard", 1280)
    try:
        assert not page.locator("button.table-compact-toggle").is_visible()
        assert page.evaluate("() => [...document.querySelectorAll('td[data-label=\"reason\"]')]"
                             ".every(td => td.offsetParent)")
    finally:
        context.close()


@pytest.mark.parametrize("measured", [c for c, _ in WIDEST], ids=[i for _, i in WIDEST], indirect=True)
def test_a_page_loads_without_a_script_error_or_a_missing_file(measured):
    """No script throws (a duplicate THEBE_JS_URL once did on every page, and the widget embedder on
    every widget, calling MathJax 2's Hub under MathJax 3) and every local file the page asks for
    exists (the widget icon fonts were once asked for where they are not), while the page loads,
    typesets and is measured at the laptop's width (the measurement's page load)."""
    assert measured["errors"] == [] and measured["missing"] == [], (measured["errors"], measured["missing"])
