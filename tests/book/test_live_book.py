"""Every chapter of the live (JupyterLite) book, in headless Chromium, with only 127.0.0.1 reachable.

Each chapter is opened as a reader opens it from the book's link (``lite/notebooks/``), all its
cells are run by the in-browser kernel (Pyodide), and, where it has a widget, its slider is dragged:
no cell may raise, the widget's figure must change, and no request may leave the machine. Needs the built site
(``make lite``) and Chromium; fails, never skips, without them. Measured numbers are recorded by
``benchmarks/bench_live.py``, not asserted here.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from urllib.parse import urlparse

import pytest

from tests.book import live_driver as live

ROOT = Path(__file__).resolve().parents[2]
HTML_DIR = Path(os.environ.get("BOOK_HTML_DIR", ROOT / "_build" / "html"))
CHAPTERS = sorted(p.name for p in (ROOT / "book").glob("*.ipynb"))
#: Chapters that run the SymPy derivation in front of the reader (and so import sympy themselves).
DERIVING_CHAPTERS = {"equations.ipynb"}


@pytest.fixture(scope="module")
def site():
    assert (HTML_DIR / "lite" / "index.html").exists(), f"no live site in {HTML_DIR / 'lite'}: run `make lite`"
    httpd = live.serve(HTML_DIR)
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()


@pytest.fixture(scope="module")
def browser_page():
    from playwright.sync_api import sync_playwright

    off_site: list[str] = []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=live.CHROMIUM, args=live.CHROMIUM_ARGS)
        context = browser.new_context(viewport={"width": 1400, "height": 1000})

        def router(route):
            if urlparse(route.request.url).hostname != "127.0.0.1":
                off_site.append(route.request.url)
                return route.abort()
            return route.continue_()

        context.route("**/*", router)
        page = context.new_page()
        page.off_site = off_site
        yield page
        browser.close()


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_a_chapter_runs_live_and_its_slider_redraws(site, browser_page, chapter):
    slider = live.SLIDERS.get(chapter)
    result = live.run_notebook(browser_page, site, chapter, timeout_s=600, slider=slider, early=True)
    # Run All was clicked the moment the notebook appeared: it must not be lost
    assert result["errors"] == [] and result["never_ran"] == [], result
    _held_back_while_starting(result)
    # and before any cell ran, the chapter already showed every figure of the book's page
    source = (ROOT / "book" / chapter).read_text()
    assert result["figures_at_open"] == source.count("{glue:figure}"), result
    if slider:
        assert result["slider"]["changed"], result["slider"]
        assert result["slider"]["readout"][0] != result["slider"]["readout"][1]
    assert browser_page.off_site == [], browser_page.off_site
    # Only the chapter that derives loads SymPy: gearlib runs on its generated numeric model.
    loaded_sympy = [f for f in result["files"] if Path(f).name.startswith(("sympy-", "mpmath-"))]
    assert bool(loaded_sympy) == (chapter in DERIVING_CHAPTERS), (chapter, loaded_sympy)
    # A chapter downloads the stored results it loads (gearlib.precomputed), and no other.
    stored = {Path(f).stem for f in result["files"] if "/gearlib-stored/" in f and f.endswith(".pickle")}
    if _loads_stored_results(chapter):
        served = {p.stem for p in (HTML_DIR / "lite" / "static" / "gearlib-stored").glob("*.pickle")}
        assert stored and stored <= served, (chapter, stored)
    else:
        assert stored == set(), (chapter, stored)


def _loads_stored_results(chapter: str) -> bool:
    """Whether a chapter's code calls ``precomputed(...)`` (its keys are often made in the call)."""
    cells = json.loads((ROOT / "book" / chapter).read_text())["cells"]
    return any("precomputed(" in "".join(c["source"]) for c in cells if c["cell_type"] == "code")


def _held_back_while_starting(result):
    """A Run All clicked before the kernel was ready was held back and the page said why."""
    if result["kernel_when_clicked"] in ("idle", "busy"):
        assert result["queued"] == 0, result
    else:
        assert result["queued"] >= 1, result
        assert result["notice"] and "still starting" in result["notice"], result


@pytest.mark.parametrize("attempt", [1, 2, 3])
def test_run_all_clicked_at_once_is_never_lost(site, browser_page, attempt):
    """The chapter where an early Run All was lost most often, opened again and again: every time,
    Run All is clicked while the kernel starts, and every cell runs."""
    result = live.run_notebook(browser_page, site, "mesh_stiffness.ipynb", timeout_s=300, early=True)
    assert result["kernel_when_clicked"] not in ("idle", "busy"), result  # the race was really run
    assert result["errors"] == [] and result["never_ran"] == [], result
    _held_back_while_starting(result)


def test_every_chapter_with_a_widget_has_a_slider_to_drag():
    import nbformat

    with_widgets = {p.name for p in (ROOT / "book").glob("*.ipynb")
                    if "widget-view" in "".join(str(c.get("outputs", "")) for c in nbformat.read(p, 4).cells)}
    assert with_widgets == set(live.SLIDERS)


def test_a_students_edit_reaches_the_figures_and_the_widget_and_the_arrow_keys_move_a_slider(site, browser_page):
    """The spectra chapter live: after Run All with the book's p, change p to mu0 = 0.3 in its first
    cell and run all again. The figures the cells display are redrawn for it (not the stored ones),
    the widget starts from it, and a focused slider moves with the arrow keys and redraws."""
    page, chapter = browser_page, "spectra.ipynb"
    result = live.run_notebook(page, site, chapter, timeout_s=600)
    assert result["errors"] == [] and result["stderr"] == [], result  # no font-cache message either
    back = page.locator(".jp-OutputArea a", has_text="Back to this chapter in the book").first
    assert back.get_attribute("href").endswith("/book/spectra.html")
    before = live.displayed_figures(page)
    assert before, "Run All displays the chapter's figures"
    assert live.slider_readout(page, "μ0") == "0.10"
    live.edit_and_run_all(page, "p = GearParameters()", "p = GearParameters(mu0=0.3)")
    after = live.displayed_figures(page)
    # every figure is redrawn; those that show friction (all but the frictionless reference) change
    assert len(after) == len(before) and sum(a != b for a, b in zip(after, before)) >= len(before) // 2, "figures follow p"
    assert live.slider_readout(page, "μ0") == "0.30", "the widget starts from p"
    arrow = live.press_arrow(page, "μ0", "ArrowLeft")  # 0.3 is the top of the usual range
    assert arrow["readout"] == ["0.30", "0.29"] and arrow["figure_changed"], arrow
    assert float(arrow["aria_valuetext"]) == 0.29  # a screen reader hears the value shown
    assert page.off_site == []
