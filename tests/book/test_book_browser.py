"""Open every page of the built book in headless Chromium with the network blocked.

The book must read offline: formulas typeset by the local MathJax, every image present and
decodable, no error output or traceback, and every embedded widget drawn by the local
@jupyter-widgets/html-manager.  The DOM read is that of the layout check's page load at the laptop's
width (``tests/book/conftest.py``): run together, the two checks load each page once there. The test
needs the built book (``make test`` builds it first); it fails, it does not skip, when
``_build/html`` or Chromium is missing.

Environment variables:
    BOOK_HTML_DIR  the built HTML folder (default: <repo>/_build/html)
    CHROMIUM       the browser executable (default: chromium on PATH)
"""

from __future__ import annotations

import base64
import io
import json
import re
import urllib.parse
from pathlib import Path

import pytest
import yaml
from bs4 import BeautifulSoup
from PIL import Image

from tests.book import layout_probe as probe

ROOT = Path(__file__).resolve().parents[2]
HTML_DIR = probe.HTML_DIR  # BOOK_HTML_DIR, read in one place
def toc_pages() -> list[str]:
    """Docnames of every page listed in _toc.yml, in order."""
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    pages = [toc["root"]]

    def walk(entries):
        for entry in entries or []:
            if "file" in entry:
                pages.append(entry["file"])
            walk(entry.get("sections"))
            for part in entry.get("parts", []) if "parts" in entry else []:
                walk(part.get("chapters"))

    walk(toc.get("chapters"))
    for part in toc.get("parts", []):
        walk(part.get("chapters"))
    return [str(Path(p).with_suffix("")) for p in pages]


PAGES = toc_pages()


def page_path(docname: str) -> Path:
    return HTML_DIR / f"{docname}.html"


@pytest.fixture(scope="module", params=PAGES)
def rendered(request, browser) -> tuple[str, BeautifulSoup, BeautifulSoup]:
    """(docname, static HTML as built, DOM after the browser ran the page) for one page.

    The DOM is that of the layout check's page load at the laptop's width
    (``layout_probe.measurement``: loaded offline, typeset, widgets drawn and images decoded). A
    module-scoped fixture: pytest runs every check of one page before it opens the next."""
    from tests.book.conftest import page_measurement

    docname = request.param
    measured = page_measurement(browser, docname, max(probe.WIDTHS))  # fails if the page was not built
    source = BeautifulSoup(page_path(docname).read_text(encoding="utf-8"), "html.parser")
    return docname, source, BeautifulSoup(measured["dom"], "html.parser")


def main_content(soup: BeautifulSoup):
    """The article body (skips the navigation sidebar and the header)."""
    return soup.find("article") or soup.find(attrs={"role": "main"}) or soup


def test_book_is_built():
    assert HTML_DIR.is_dir(), f"{HTML_DIR} is missing: build the book first (make build-book)"
    missing = [d for d in PAGES if not page_path(d).is_file()]
    assert not missing, f"pages in _toc.yml without built HTML: {missing}"


def test_offline_assets_are_local():
    """The configured MathJax, RequireJS and html-manager are files inside the build."""
    offline = HTML_DIR / "_static" / "offline"
    for rel in ["mathjax/tex-mml-chtml.js", "requirejs/require.js", "html-manager/embed-amd.js"]:
        assert (offline / rel).is_file(), f"{offline / rel} missing: run scripts/vendor_assets.sh"


def test_no_remote_scripts_or_styles(rendered):
    """No page loads a script or stylesheet from the internet."""
    docname, source, _ = rendered
    remote_prefixes = ("http:", "https:", "//")
    remote = [t["src"] for t in source.find_all("script", src=True)
              if t["src"].startswith(remote_prefixes)]
    remote += [t["href"] for t in source.find_all("link", href=True)
               if t["href"].startswith(remote_prefixes)
               and {"stylesheet", "preload", "modulepreload"} & set(t.get("rel", []))]
    assert not remote, f"{docname} loads remote assets: {remote}"


def test_formulas_typeset(rendered):
    """Every math element of the page is typeset by MathJax, without input errors."""
    docname, source, dom = rendered
    n_math = len(main_content(source).select(".math"))
    dom_math = main_content(dom).select(".math")
    untypeset = [m.get_text()[:80] for m in dom_math if m.find("mjx-container") is None]
    if n_math:
        assert dom.find("mjx-container") is not None, (
            f"{docname}: {n_math} formulas but no <mjx-container>: MathJax did not load offline"
        )
    assert not untypeset, f"{docname}: formulas left as raw TeX: {untypeset[:5]}"
    errors = [e.get_text()[:80] for e in dom.find_all("mjx-merror")]
    assert not errors, f"{docname}: MathJax input errors: {errors[:5]}"


def _decode_image(src: str, page: Path) -> Image.Image | None:
    """Open the image an <img src> points at; None for SVG (checked for an <svg> root)."""
    if src.startswith("data:"):
        header, _, payload = src.partition(",")
        data = base64.b64decode(payload) if ";base64" in header else urllib.parse.unquote_to_bytes(payload)
        if "svg" in header:
            assert b"<svg" in data, "SVG data URI without an <svg> element"
            return None
        return Image.open(io.BytesIO(data))
    parsed = urllib.parse.urlparse(src)
    assert parsed.scheme in ("", "file"), f"remote image {src}"
    target = (page.parent / urllib.parse.unquote(parsed.path)).resolve()
    assert target.is_file(), f"image file {target} does not exist"
    if target.suffix.lower() == ".svg":
        assert b"<svg" in target.read_bytes(), f"{target} is not an SVG"
        return None
    return Image.open(target)


def test_images_present_and_loadable(rendered):
    """Every image in the rendered page (figures and widget outputs) decodes to a real picture."""
    docname, source, dom = rendered
    n_source = len(main_content(source).find_all("img"))
    imgs = main_content(dom).find_all("img")
    assert len(imgs) >= n_source, f"{docname}: {n_source} images built, {len(imgs)} in the DOM"
    bad = []
    for img in imgs:
        src = img.get("src", "")
        try:
            assert src, "empty src"
            picture = _decode_image(src, page_path(docname))
            if picture is not None:
                picture.load()
                assert picture.width > 1 and picture.height > 1, "empty picture"
        except Exception as exc:  # noqa: BLE001 - report every broken image at once
            bad.append(f"{src[:60]}...: {exc}")
    assert not bad, f"{docname}: broken images: {bad}"


def test_every_figure_has_its_caption_as_alt_text(rendered):
    """A numbered figure's image tells a screen reader what it shows (book/_ext/page_layout.py)."""
    docname, source, _ = rendered
    def words(text: str) -> list[str]:
        # Words of two or more letters: the math of an alt text is read out as text (K_m, ÿ_p), that of
        # the caption is typeset; their single-letter symbols and subscripts are left out of both.
        return [w for w in re.sub(r"[^a-z0-9]+", " ", text.lower()).split() if len(w) > 1]

    missing = []
    for figure in main_content(source).find_all("figure"):
        text = figure.find("figcaption").get_text(" ") if figure.find("figcaption") else ""
        caption = words(re.sub(r"\\\(.*?\\\)", " ", text))  # the caption's math (\( ... \)) is not words
        for img in figure.find_all("img"):
            alt = img.get("alt", "")
            lead = words(alt)[:4]
            # the caption's first words (after "Fig. k.n"), math and citations reduced to their words
            said = any(caption[i:i + len(lead)] == lead for i in range(min(6, len(caption))))
            if not alt or alt.endswith((".png", ".svg")) or not lead or not said:
                missing.append(alt[:60] or img.get("src", "")[:60])
    assert not missing, f"{docname}: figures without a real alt text: {missing}"


def test_no_error_output(rendered):
    """No traceback, no error or stderr cell output in the page."""
    docname, _, dom = rendered
    body = main_content(dom)
    text = body.get_text(" ")
    assert "Traceback" not in text, f"{docname}: a traceback is shown in the page"
    errors = body.select(".output.traceback, .output.error, .output.stderr")
    assert not errors, (
        f"{docname}: error/stderr output cells: {[e.get_text()[:120] for e in errors[:3]]}"
    )
    # sphinx renders problems it could not resolve as visible "system-message" boxes
    assert not body.select(".system-message"), f"{docname}: Sphinx system message in the page"


def test_widgets_rendered(rendered):
    """Every embedded widget view is drawn by the local html-manager."""
    docname, source, dom = rendered
    views = source.find_all("script", type="application/vnd.jupyter.widget-view+json")
    if not views:
        return
    assert source.find("script", type="application/vnd.jupyter.widget-state+json"), (
        f"{docname}: widget views but no saved widget state"
    )
    dom_views = dom.find_all("script", type="application/vnd.jupyter.widget-view+json")
    not_drawn = []
    for view in dom_views:
        container = view.parent
        drawn = container.select(".jupyter-widgets, [class*='widget-']")
        if not drawn:
            not_drawn.append(view.get_text()[:80])
    assert dom_views, f"{docname}: widget views vanished from the DOM"
    assert not not_drawn, f"{docname}: {len(not_drawn)} of {len(dom_views)} widgets not drawn offline"
    failed = [e.get_text()[:80] for e in dom.select(".jupyter-widgets .widget-error, .jupyter-widgets-error-widget")]
    assert not failed, f"{docname}: widgets failed to render: {failed}"
    # The default figure saved in each Output widget must be drawn inside the widget area.
    state = json.loads(source.find("script", type="application/vnd.jupyter.widget-state+json").string)
    n_saved = sum(
        1
        for model in state.get("state", {}).values()
        if model.get("model_name") == "OutputModel"
        for out in model.get("state", {}).get("outputs", [])
        if any(k.startswith("image/") for k in out.get("data", {}))
    )
    n_drawn = len(dom.select(".widget-output img, .jupyter-widgets-output-area img"))
    assert n_drawn >= n_saved, (
        f"{docname}: {n_saved} figures saved in widget outputs, {n_drawn} drawn in the page"
    )


def test_chapter_views_number_figures_equations_and_exercises_as_the_book_does():
    """The views (scripts/chapter_views.py) number what they render; the built pages are the reference."""
    import importlib.util
    import re
    import sys

    spec = importlib.util.spec_from_file_location("chapter_views", ROOT / "scripts" / "chapter_views.py")
    cv = importlib.util.module_from_spec(spec)
    sys.modules["chapter_views"] = cv
    spec.loader.exec_module(cv)
    numbering = cv.number_book(cv.chapters())
    found = {"figures": {}, "equations": {}, "exercises": {}}
    for path in cv.chapters():
        html = (HTML_DIR / "book" / f"{path.stem}.html").read_text()
        for label, number in re.findall(r'<figure[^>]*id="([\w-]+)"[^>]*>.*?caption-number">(Fig\. [\d.]+)', html, re.S):
            found["figures"][label] = number
        for number, label in re.findall(r'class="eqno">\(([\d.]+)\)<a class="headerlink" href="#equation-([\w-]+)"',
                                        html):
            found["equations"][label] = f"({number})"
        for label, number in re.findall(
                r'id="([\w-]+)"[^>]*>\s*<p class="admonition-title">\s*<span class="caption-number">(Exercise [\d.]+)', html):
            found["exercises"][label] = number.strip()
    assert found["figures"] == numbering.figures and len(numbering.figures) >= 20
    assert found["equations"] == numbering.equations and len(numbering.equations) >= 40
    assert found["exercises"] == numbering.exercises and len(numbering.exercises) >= 20


def test_no_alt_text_carries_latex(rendered):
    """Math in an alt text is read out as text (book/_ext/page_layout.plain_math), never LaTeX source."""
    docname, source, _ = rendered
    raw = [img.get("alt", "")[:80] for img in main_content(source).find_all("img")
           if re.search(r"[\\{}$]", img.get("alt", ""))]
    assert raw == []
