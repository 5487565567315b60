"""The one headless browser and the page measurements shared by the checks of the built pages.

``tests/book/test_book_browser.py`` (what the page shows once its scripts ran) and
``tests/book/test_book_layout.py`` (how it is laid out) read the same page load: each page is opened
once at each width of :data:`layout_probe.WIDTHS` a test session, and the browser check reads the DOM
of the laptop-width load (``layout_probe.measurement``). Run together (``make test``), every page is
loaded twice in all, not three times.
"""

from __future__ import annotations

import pytest

from tests.book import layout_probe as probe


@pytest.fixture(scope="session")
def browser():
    """Debian's Chromium through Playwright (no browser download); fails, never skips, without it."""
    from playwright.sync_api import sync_playwright

    assert probe.HTML_DIR.is_dir(), f"{probe.HTML_DIR} is missing: build the book first (make build-book)"
    try:
        executable = probe.chromium_executable()
    except FileNotFoundError as exc:
        pytest.fail(str(exc))
    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=executable, args=probe.CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.fixture
def measured(browser, request):
    """The measurement of one page (``request.param``: docname, width), taken once a session."""
    docname, width = request.param
    return page_measurement(browser, docname, width)


def page_measurement(browser, docname: str, width: int) -> dict:
    """:func:`layout_probe.measurement`, a page that never finishes drawing reported as a failure."""
    from playwright.sync_api import Error as PlaywrightError

    path = probe.HTML_DIR / f"{docname}.html"
    assert path.is_file(), f"{path} is missing: the page in _toc.yml was not built"
    try:
        return probe.measurement(browser, docname, width)
    except PlaywrightError as exc:  # a wait on MathJax, the widgets or the images timed out
        pytest.fail(f"{docname} at {width} px did not finish drawing: {exc}", pytrace=False)
