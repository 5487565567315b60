"""Write the print edition of the book: one PDF a chapter and the whole book in one, for handouts.

    python scripts/print_edition.py [--html _build/student/html] [--out _build/pdf]        (make pdf)

The pages are the student edition's (``make book-student``: no exercise solutions, no live links),
printed by headless Chromium with the book's print stylesheet (``book/_static/print.css``, loaded
with ``media="print"``): no navigation, buttons or live links, a widget shown as the figure it stored,
figures kept with their captions, code wrapped at the page. Every page of ``_toc.yml`` but the API
reference is printed, in the book's order, on A4.

Before a page is printed, its layout under print media is checked at the printable width: an element
that runs past the right edge of the text column fails the run with its page and text (no silent
clipping). ``OUT/manifest.json`` records, per chapter, its PDF, page count and the figures the page
shows (images), which ``tests/book/test_print_edition.py`` checks against the PDFs; ``OUT/book.pdf``
is the chapters in one file, with a bookmark per chapter (pypdf).

Offline: only ``file://`` requests are served; anything else is refused and reported.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import time
from pathlib import Path
from typing import Any

import yaml

from student_edition import toc_files  # the pages the student edition builds, root first

ROOT = Path(__file__).resolve().parents[1]
#: A4 less the @page margins of print.css (13 mm each side), CSS pixels at 96 per inch.
PRINT_WIDTH_PX = round((210 - 26) / 25.4 * 96)
#: How long a page may take to typeset its formulas and draw its widgets, ms.
READY_TIMEOUT_MS = 60_000

_READY = """() => {
  const mj = window.MathJax;
  const typeset = !document.querySelector('.math, span.math, div.math') ||
      (mj && mj.startup && mj.startup.document && document.querySelector('mjx-container'));
  const views = document.querySelectorAll('script[type="application/vnd.jupyter.widget-view+json"]');
  let drawn = 0;
  views.forEach(v => { if (v.parentElement && v.parentElement.querySelector('.jupyter-widgets')) drawn++; });
  return Boolean(typeset) && drawn === views.length;
}"""

#: Elements of the text column that run past its right edge (1 px of rounding allowed).
_OVERFLOW = """(limit) => {
  const article = document.querySelector('.bd-article') || document.body;
  const right = article.getBoundingClientRect().left + limit + 1;
  const out = [];
  for (const el of article.querySelectorAll('p, li, pre, table, img, mjx-container, figure, dt, dd, h1, h2, h3, blockquote')) {
    if (!el.getClientRects().length) continue;  // not printed
    const r = el.getBoundingClientRect();
    if (r.right > right) out.push(`${el.tagName.toLowerCase()} ${Math.round(r.right - right + 1)} px: ` +
                                  (el.textContent || el.getAttribute('alt') || '').trim().slice(0, 80));
  }
  return out;
}"""

_FIGURES = """() => Array.from(document.querySelectorAll('.bd-article img'))
  .filter(img => img.getClientRects().length && img.naturalWidth > 0).length"""


def printed_pages(toc_path: Path = ROOT / "_toc.yml") -> list[str]:
    """The documents of the print edition, in the book's order: every page of the student edition but
    the API reference."""
    return [p for p in toc_files(yaml.safe_load(toc_path.read_text())) if not p.startswith("book/api/")]


def _chromium() -> str:
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None:
        sys.exit("print_edition: Chromium not found (apt-get install -y chromium)")
    return path


def print_book(html: Path, out: Path) -> dict[str, Any]:
    from playwright.sync_api import sync_playwright
    from pypdf import PdfReader, PdfWriter

    out.mkdir(parents=True, exist_ok=True)
    manifest: dict[str, Any] = {"print_width_px": PRINT_WIDTH_PX, "chapters": []}
    problems: list[str] = []
    refused: list[str] = []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=_chromium(), args=["--no-sandbox", "--disable-gpu"])
        context = browser.new_context(viewport={"width": PRINT_WIDTH_PX, "height": 1100})

        def route(r: Any) -> None:
            if r.request.url.startswith("file://"):
                r.continue_()
            else:
                refused.append(r.request.url)
                r.abort()

        context.route("**/*", route)
        for doc in printed_pages():
            page_file = html / f"{doc}.html"
            if not page_file.is_file():
                problems.append(f"{doc}: {page_file} not built (make book-student)")
                continue
            t0 = time.perf_counter()
            page = context.new_page()
            page.goto(page_file.resolve().as_uri(), wait_until="load")
            page.wait_for_function(_READY, timeout=READY_TIMEOUT_MS)
            page.evaluate("() => window.MathJax && MathJax.startup && MathJax.startup.promise")
            page.emulate_media(media="print")
            page.wait_for_timeout(200)  # the print stylesheet's re-layout
            over = page.evaluate(_OVERFLOW, PRINT_WIDTH_PX)
            problems += [f"{doc}: {o}" for o in over]
            figures = page.evaluate(_FIGURES)
            title = page.title().split("—")[0].split(" | ")[0].strip()
            pdf = out / f"{Path(doc).name}.pdf"
            page.pdf(path=str(pdf), prefer_css_page_size=True, print_background=True)
            page.close()
            n_pages = len(PdfReader(str(pdf)).pages)
            manifest["chapters"].append({"doc": doc, "title": title, "pdf": pdf.name, "pages": n_pages,
                                         "figures": figures})
            print(f"{doc}: {n_pages} pages, {figures} figures, {time.perf_counter() - t0:.1f} s")
        browser.close()
    if refused:
        problems.append(f"{len(refused)} requests off the local files refused, e.g. {refused[:3]}")
    writer = PdfWriter()
    for ch in manifest["chapters"]:
        start = len(writer.pages)
        writer.append(str(out / ch["pdf"]))
        writer.add_outline_item(title=ch["title"], page_number=start)
    writer.add_metadata({"/Title": "Frictional effects on spur gear dynamics: an executable reproduction"})
    with open(out / "book.pdf", "wb") as f:
        writer.write(f)
    manifest["book_pages"] = len(writer.pages)
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    if problems:
        sys.exit("print_edition: the print layout has problems:\n  " + "\n  ".join(problems))
    return manifest


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--html", type=Path, default=ROOT / "_build" / "student" / "html")
    ap.add_argument("--out", type=Path, default=ROOT / "_build" / "pdf")
    args = ap.parse_args(argv)
    m = print_book(args.html, args.out)
    print(f"print edition: {len(m['chapters'])} chapters, {m['book_pages']} pages: {args.out / 'book.pdf'}")


if __name__ == "__main__":
    main()
