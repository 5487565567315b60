"""Measure the layout of a built page in headless Chromium: shared by tests/book/test_book_layout.py.

One Playwright browser (Debian's Chromium, no browser download) opens a page of the built book
(``BOOK_HTML_DIR``, default ``_build/html``) at a given viewport with every request that is not a
``file://`` URL aborted, waits on conditions (MathJax typeset, widgets drawn, images decoded, fonts
loaded: no fixed sleeps), and reads in one JavaScript call

* the main column: the content box of ``article.bd-article`` (the theme's sidebars, header and
  secondary TOC are outside it and never count);
* the body text size: the computed font size of the article's paragraphs (by amount of text);
* every display equation, code block, table, figure image, widget view and other cell output: its
  content width, whether it scrolls or is clipped (by itself or by an ancestor with overflow
  hidden/auto) and how far it reaches past the column's right edge;
* any other element of the article that visibly sticks out of the column (a long word, an inline
  formula, ...), and whether the page as a whole scrolls sideways;
* every image's natural and rendered size (for the figure text-size check).

The rules that turn these numbers into failures are :func:`layout_offenders` and
:func:`figure_text_offenders`, in Python, so that they read as the requirement does.
"""

from __future__ import annotations

import base64
import io
import json
import os
import shutil
import urllib.parse
from functools import lru_cache
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
HTML_DIR = Path(os.environ.get("BOOK_HTML_DIR", ROOT / "_build" / "html"))

#: Viewport widths measured: a laptop and a phone (CSS px), and the viewport height.
WIDTHS = (1280, 400)
HEIGHT = 900
#: At or below this viewport width code blocks may scroll sideways (a phone).
PHONE_MAX_WIDTH = 600
#: Nothing may be wider than this many column widths.
MAX_WIDTH_RATIO = 1.25
#: Rounding slack of the measurements, CSS px.
TOLERANCE_PX = 1.0
#: Longest wait for one condition (MathJax, widgets, images), ms.
WAIT_MS = 30_000

CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--host-resolver-rules=MAP * ~NOTFOUND"]


def chromium_executable() -> str:
    for name in [os.environ.get("CHROMIUM"), "chromium", "chromium-browser", "google-chrome"]:
        if name and shutil.which(name):
            return shutil.which(name)
    raise FileNotFoundError("Chromium not found: install it (apt-get install -y chromium) or set CHROMIUM")


# --- waiting for the page ----------------------------------------------------------------------
JS_MATHJAX_READY = """() => {
  const wants = document.querySelector('script[src*="mathjax"], script[src*="MathJax"]');
  if (!wants) return true;                       // a page without formulas loads no MathJax
  return !!(window.MathJax && MathJax.startup && MathJax.startup.promise);
}"""

JS_TYPESET = """async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) await MathJax.startup.promise;
  return true;
}"""

# Every widget view drawn next to its <script>, and as many pictures in the Output widgets as the
# saved widget state holds, all decoded; every image of the article decoded.
JS_WIDGETS_AND_IMAGES_READY = """() => {
  const views = [...document.querySelectorAll('script[type="application/vnd.jupyter.widget-view+json"]')];
  if (!views.every(s => s.parentElement.querySelector('.jupyter-widgets'))) return false;
  let saved = 0;
  const st = document.querySelector('script[type="application/vnd.jupyter.widget-state+json"]');
  if (st) {
    try {
      for (const m of Object.values(JSON.parse(st.textContent).state || {}))
        if (m.model_name === 'OutputModel')
          for (const o of (m.state && m.state.outputs) || [])
            if (Object.keys(o.data || {}).some(k => k.startsWith('image/'))) saved++;
    } catch (e) { return false; }
  }
  if (document.querySelectorAll('.widget-output img, .jupyter-widgets-output-area img').length < saved) return false;
  return [...document.querySelectorAll('article img')].every(i => i.complete && i.naturalWidth > 0);
}"""

JS_SETTLE = """async () => {
  if (document.fonts && document.fonts.ready) await document.fonts.ready;
  await new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
  return true;
}"""

# --- the measurement ---------------------------------------------------------------------------
JS_MEASURE = r"""(opts) => {
  const PX = opts.tolerance;
  const art = document.querySelector('article.bd-article') || document.querySelector('[role="main"]')
              || document.querySelector('main');
  const acs = getComputedStyle(art), ar = art.getBoundingClientRect();
  const col = {left: ar.left + parseFloat(acs.paddingLeft) + parseFloat(acs.borderLeftWidth),
               right: ar.right - parseFloat(acs.paddingRight) - parseFloat(acs.borderRightWidth)};
  col.width = col.right - col.left;
  const squash = s => (s || '').replace(/\s+/g, ' ').trim();
  const visible = el => {
    const r = el.getBoundingClientRect();
    if (r.width === 0 && r.height === 0) return false;
    const s = getComputedStyle(el);
    return s.visibility !== 'hidden' && s.display !== 'none';
  };
  const describe = el => el.tagName.toLowerCase() + (el.id ? '#' + el.id : '') +
      [...el.classList].slice(0, 3).map(c => '.' + c).join('');

  // body text: the font size that most of the article's paragraph text is set in
  const bySize = {};
  for (const p of art.querySelectorAll('p')) {
    if (p.closest('figcaption, .cell_output, .admonition-title, table, .jupyter-widgets')) continue;
    const n = squash(p.textContent).length;
    if (n < 20) continue;
    const s = parseFloat(getComputedStyle(p).fontSize);
    bySize[s] = (bySize[s] || 0) + n;
  }
  let bodyPx = parseFloat(getComputedStyle(art).fontSize);
  let most = -1;
  for (const [s, n] of Object.entries(bySize)) if (n > most) { most = n; bodyPx = parseFloat(s); }

  // the things the requirement names
  const items = [];
  const taken = new Set();
  const add = (el, kind) => { if (!taken.has(el) && visible(el)) { taken.add(el); items.push({el, kind}); } };
  art.querySelectorAll('mjx-container[display="true"]').forEach(e => add(e, 'equation'));
  art.querySelectorAll('div.math').forEach(e => { if (!e.querySelector('mjx-container')) add(e, 'equation (not typeset)'); });
  art.querySelectorAll('div.highlight > pre, pre.literal-block').forEach(e =>
      add(e, e.closest('.cell_input') ? 'code (input)' : e.closest('.cell_output') ? 'code (output)' : 'code'));
  art.querySelectorAll('table').forEach(e => { if (!e.closest('.jupyter-widgets')) add(e, 'table'); });
  art.querySelectorAll('img').forEach(e => add(e, e.closest('.jupyter-widgets') ? 'figure (widget)' : 'figure'));
  art.querySelectorAll('.jupyter-widgets').forEach(e => { if (!e.parentElement.closest('.jupyter-widgets')) add(e, 'widget'); });
  // inside a widget: every innermost part whose content is wider than its box (a label cut off
  // with an ellipsis, text of an HTML widget running under its neighbour, ...)
  items.filter(i => i.kind === 'widget').map(i => i.el).forEach(w => {
    const over = [...w.querySelectorAll('*')].filter(d => visible(d) && d.clientWidth > 0 &&
        d.scrollWidth > d.clientWidth + PX && squash(d.textContent) && !d.closest('.noUi-target'));
    over.filter(d => !over.some(o => o !== d && d.contains(o))).forEach(d => add(d, 'widget part'));
  });
  art.querySelectorAll('div.cell_output > *').forEach(e => {
    if (e.tagName === 'SCRIPT' || items.some(i => e.contains(i.el))) return;
    add(e, 'output');
  });

  const texOf = el => {
    try {
      const found = MathJax.startup.document.getMathItemsWithin(el.parentElement || el)
                      .find(m => m.typesetRoot === el);
      if (found) return found.math;
    } catch (e) { /* no MathJax */ }
    const mml = el.querySelector('mjx-assistive-mml');
    return mml ? mml.textContent : el.textContent;
  };
  const contextOf = el => {
    const bits = [];
    const fig = el.closest('figure');
    if (fig) { const n = fig.querySelector('.caption-number'); if (n) bits.push(squash(n.textContent)); }
    const m = el.closest('div.math');
    if (m) { const n = m.querySelector('.eqno'); if (n) bits.push('Eq. ' + squash(n.textContent).replace(/[^\d.()]/g, '')); }
    const cell = el.closest('div.cell');
    if (cell && !el.closest('.cell_input')) {
      const src = cell.querySelector('.cell_input pre');
      if (src) bits.push('output of `' + src.textContent.trim().split('\n')[0].slice(0, 50) + '`');
    }
    return bits.join(', ');
  };
  const snippetOf = it => {
    const el = it.el;
    if (it.kind.startsWith('equation')) return squash(texOf(el)).slice(0, 60);
    if (el.tagName === 'IMG') {
      const cap = el.closest('figure') && el.closest('figure').querySelector('.caption-text');
      if (cap) return squash(cap.textContent).slice(0, 60);
      const alt = squash(el.alt);
      return alt && !/\.(png|jpe?g|svg|gif)$/i.test(alt) ? alt.slice(0, 60) : '';
    }
    return squash(el.textContent).slice(0, 60);
  };

  const measure = it => {
    const el = it.el, r = el.getBoundingClientRect(), st = getComputedStyle(el);
    let w, scrollW = el.scrollWidth, clientW = el.clientWidth;
    if (el.tagName === 'IMG') { w = r.width; scrollW = r.width; clientW = r.width; }
    else if (it.kind === 'equation') {
      const m = el.querySelector('mjx-math');
      w = m ? m.getBoundingClientRect().width : Math.max(r.width, el.scrollWidth);
      scrollW = w;              // the formula itself (the hidden assistive MathML does not count)
    } else w = Math.max(r.width, el.scrollWidth);
    const overflowX = st.overflowX;
    const selfScroll = overflowX !== 'visible' && scrollW > clientW + PX;
    let right = selfScroll ? r.right : r.left + Math.max(r.width, w);
    let clippedBy = null;
    for (let a = el.parentElement; a && a !== art.parentElement; a = a.parentElement) {
      const ox = getComputedStyle(a).overflowX;
      if (ox === 'visible') continue;
      const aRight = a.getBoundingClientRect().left + a.clientLeft + a.clientWidth;
      if (right > aRight + PX) {
        clippedBy = {element: describe(a), overflow: ox, hidden_px: right - aRight};
        right = aRight;
        break;
      }
    }
    const out = {kind: it.kind, snippet: snippetOf(it), context: contextOf(el), element: describe(el),
                 width: w, box_width: r.width, scroll_width: scrollW, client_width: clientW,
                 overflow_x: overflowX, self_scroll: selfScroll, clipped_by: clippedBy,
                 past_right: right - col.right, past_left: col.left - r.left};
    if (it.kind.startsWith('code')) {
      const lines = el.textContent.split('\n');
      const longest = lines.reduce((a, b) => (b.length > a.length ? b : a), '');
      out.longest_line_chars = longest.length;
      out.longest_line = longest.trim().slice(0, 60);
    }
    if (el.tagName === 'IMG') {
      out.natural_width = el.naturalWidth; out.natural_height = el.naturalHeight;
      out.rendered_height = r.height;
      const src = el.getAttribute('src') || '';
      out.src = src.startsWith('data:') ? src : el.src;
    }
    return out;
  };
  const measured = items.map(measure);

  // anything else that visibly sticks out of the column: the outermost element whose box does
  // (an inline code span, an inline formula, a wide block), or a block whose text runs out of it
  const inItem = el => items.some(i => i.el === el || i.el.contains(el) || el.contains(i.el));
  const others = [];
  const sticksOut = r => r.right > col.right + PX || r.left < col.left - PX;
  const kindOf = el => el.tagName === 'CODE' || el.closest('code') ? 'inline code'
      : el.tagName === 'MJX-CONTAINER' || el.closest('mjx-container') ? 'inline math'
      : el.tagName === 'A' ? 'link' : 'other';
  const walker = document.createTreeWalker(art, NodeFilter.SHOW_ELEMENT, {
    acceptNode: el => {
      if (items.some(i => i.el === el || i.el.contains(el))) return NodeFilter.FILTER_REJECT;
      if (!visible(el)) return NodeFilter.FILTER_REJECT;
      const s = getComputedStyle(el);
      if (s.position === 'fixed') return NodeFilter.FILTER_REJECT;
      // an inline formula: measure the typeset formula (MathJax's hidden assistive MathML is wider)
      if (el.tagName === 'MJX-CONTAINER' || (el.matches('span.math') && el.querySelector('mjx-math'))) {
        const r = el.querySelector('mjx-math').getBoundingClientRect();
        if (sticksOut(r))
          others.push({kind: 'inline math', snippet: squash(texOf(el.tagName === 'MJX-CONTAINER' ? el : el.querySelector('mjx-container'))).slice(0, 60),
                       context: 'in "' + squash((el.closest('p, li, dd, dt, td, th, figcaption') || el).textContent).slice(0, 40) + '..."',
                       element: describe(el), width: r.width, box_width: r.width, self_scroll: false, clipped_by: null,
                       past_right: r.right - col.right, past_left: col.left - r.left});
        return NodeFilter.FILTER_REJECT;
      }
      const r = el.getBoundingClientRect();
      const boxOut = sticksOut(r);
      const textOut = !boxOut && s.overflowX === 'visible' && s.display !== 'inline' &&
          el.scrollWidth > el.clientWidth + PX && r.left + el.scrollWidth > col.right + PX;
      if ((boxOut || textOut) && !inItem(el)) {
        // a block whose text runs out because of a child that sticks out: report the child
        if (textOut && [...el.querySelectorAll('*')].some(d => visible(d) && sticksOut(d.getBoundingClientRect())))
          return NodeFilter.FILTER_ACCEPT;
        const w = Math.max(r.width, s.display === 'inline' ? 0 : el.scrollWidth);
        let right = Math.max(r.right, r.left + w), clippedBy = null;
        // inside a scrolling/hidden box (which itself fits, or it would have been reported first)
        for (let a = el.parentElement; a && a !== art; a = a.parentElement) {
          const ox = getComputedStyle(a).overflowX;
          if (ox === 'visible') continue;
          const aRight = a.getBoundingClientRect().left + a.clientLeft + a.clientWidth;
          if (right > aRight + PX) { clippedBy = {element: describe(a), overflow: ox, hidden_px: right - aRight}; right = aRight; }
          break;
        }
        const block = el.closest('p, li, dd, dt, td, th, h1, h2, h3, h4, figcaption') || el;
        others.push({kind: kindOf(el), snippet: squash(el.textContent).slice(0, 60),
                     context: block !== el ? 'in "' + squash(block.textContent).slice(0, 40) + '..."' : contextOf(el),
                     element: describe(el), width: w, box_width: r.width, self_scroll: false, clipped_by: clippedBy,
                     past_right: right - col.right, past_left: col.left - r.left});
        return NodeFilter.FILTER_REJECT;          // outermost only
      }
      return NodeFilter.FILTER_ACCEPT;
    }});
  while (walker.nextNode()) { /* the filter collects */ }

  const de = document.scrollingElement || document.documentElement;
  return {column: {left: col.left, right: col.right, width: col.width, element: describe(art),
                   article_width: ar.width},
          body_px: bodyPx, body_sizes: bySize, viewport: window.innerWidth,
          page_scroll_width: de.scrollWidth, items: measured.concat(others)};
}"""


def open_page(browser, docname: str, width: int, height: int = HEIGHT):
    """A fresh context and page at this viewport, the network blocked, the page loaded and settled.

    Returns (context, page, troubles): ``troubles`` lists the URLs blocked (``"blocked"``), the
    script errors (``"errors"``) and the local files asked for that do not exist (``"missing"``),
    while the page is open. The caller closes the context.
    """
    context = browser.new_context(viewport={"width": width, "height": height}, device_scale_factor=1)
    troubles: dict[str, list] = {"blocked": [], "errors": [], "missing": []}

    def router(route):
        if route.request.url.startswith("file:"):
            return route.continue_()
        troubles["blocked"].append(route.request.url)
        return route.abort()

    context.route("**/*", router)
    page = context.new_page()
    page.on("pageerror", lambda e: troubles["errors"].append(str(e)[:200]))
    page.on("requestfailed", lambda r: r.url.startswith("file:") and troubles["missing"].append(r.url.rsplit("/", 3)[-3:]))
    page.goto((HTML_DIR / f"{docname}.html").resolve().as_uri(), wait_until="load")
    page.wait_for_function(JS_MATHJAX_READY, timeout=WAIT_MS)
    page.evaluate(JS_TYPESET)
    page.wait_for_function(JS_WIDGETS_AND_IMAGES_READY, timeout=WAIT_MS, polling=100)
    page.evaluate(JS_SETTLE)
    return context, page, troubles


#: A projector's screen (px): the laptop's page is resized to it after its measurement.
PROJECTOR = (1024, 768)
JS_FIGURES_ON_A_PROJECTOR = """() => [...document.querySelectorAll('article.bd-article figure')].map(f => {
  const img = f.querySelector('img');
  if (!img) return null;
  const r = f.getBoundingClientRect();
  const link = img.closest('a.figure-full-size');
  return {alt: (img.alt || '').slice(0, 60), height: r.height,
          link: link ? link.href : null, src: img.src, natural: [img.naturalWidth, img.naturalHeight]};
}).filter(x => x)"""


def measure_page(browser, docname: str, width: int) -> dict:
    """Everything :data:`JS_MEASURE` reads, for one page at one viewport width; at the widest of
    :data:`WIDTHS` also the page's DOM once typeset and drawn (``"dom"``) and the figures on a
    projector (``"projector"``: the page resized to :data:`PROJECTOR` and settled, not loaded
    again)."""
    context, page, troubles = open_page(browser, docname, width)
    try:
        result = page.evaluate(JS_MEASURE, {"tolerance": TOLERANCE_PX})
        if width == max(WIDTHS):
            result["dom"] = page.content()  # for the browser check (tests/book/test_book_browser.py)
            page.set_viewport_size({"width": PROJECTOR[0], "height": PROJECTOR[1]})
            page.evaluate(JS_SETTLE)
            result["projector"] = page.evaluate(JS_FIGURES_ON_A_PROJECTOR)
    finally:
        context.close()
    result["docname"], result["width"] = docname, width
    result.update(troubles)
    for item in result["items"]:
        if "src" in item:
            item["dpi"] = png_dpi(item.pop("src"))
    return result


_MEASURED: dict[tuple[str, int], dict] = {}


def measurement(browser, docname: str, width: int) -> dict:
    """:func:`measure_page`, taken once a page and width per process and shared by every check that
    reads it. With ``LAYOUT_REPORT`` set, each measurement (without its DOM) is appended to that
    file as one JSON line."""
    key = (docname, width)
    if key not in _MEASURED:
        _MEASURED[key] = measure_page(browser, docname, width)
        report = os.environ.get("LAYOUT_REPORT")
        if report:
            with open(report, "a", encoding="utf-8") as fh:
                fh.write(json.dumps({k: v for k, v in _MEASURED[key].items() if k != "dom"}) + "\n")
    return _MEASURED[key]


# --- images ------------------------------------------------------------------------------------
@lru_cache(maxsize=512)
def png_dpi(src: str) -> float | None:
    """The resolution a PNG records (its pHYs chunk; Matplotlib writes the savefig dpi), or None."""
    from PIL import Image

    try:
        if src.startswith("data:"):
            header, _, payload = src.partition(",")
            data = base64.b64decode(payload) if ";base64" in header else urllib.parse.unquote_to_bytes(payload)
            img = Image.open(io.BytesIO(data))
        else:
            parsed = urllib.parse.urlparse(src)
            if parsed.scheme not in ("", "file"):
                return None
            img = Image.open(urllib.parse.unquote(parsed.path))
        dpi = img.info.get("dpi")
    except Exception:  # noqa: BLE001 - an unreadable image is test_book_browser's business
        return None
    return round(float(dpi[0]), 1) if dpi else None


# --- the rules ---------------------------------------------------------------------------------
def _where(item: dict) -> str:
    bits = [b for b in (item.get("context"), f'"{item.get("snippet", "")}"') if b]
    return " ".join(bits)


def layout_offenders(m: dict) -> list[str]:
    """One line per element that breaks the layout rules at this width (empty: the page fits).

    Everywhere: nothing is cut off by the column (scrolls in its box, clipped by an ancestor with
    overflow hidden/auto, or reaches past the column's edges) and nothing is wider than
    :data:`MAX_WIDTH_RATIO` columns. On a phone (<= :data:`PHONE_MAX_WIDTH` px) code blocks may
    scroll in their own box (and be as wide as they are), but still not stick out of the column.
    """
    col = m["column"]["width"]
    phone = m["width"] <= PHONE_MAX_WIDTH
    lines = []
    for it in m["items"]:
        code_may_scroll = phone and it["kind"].startswith("code")
        problems = []
        if it["self_scroll"] and not code_may_scroll:
            verb = "is cut off in its box" if it["overflow_x"] in ("hidden", "clip") else "scrolls in its box"
            problems.append(f"{verb} ({it['scroll_width']:.0f} px content in "
                            f"{it['client_width']:.0f} px, overflow-x: {it['overflow_x']})")
        clip = it.get("clipped_by")
        if clip and not (code_may_scroll and clip["overflow"] in ("auto", "scroll")):
            verb = "scrolls inside" if clip["overflow"] in ("auto", "scroll") else "is cut off by"
            problems.append(f"{verb} {clip['element']} (overflow-x: {clip['overflow']}, "
                            f"{clip['hidden_px']:.0f} px out of view)")
        if it["past_right"] > TOLERANCE_PX:
            problems.append(f"reaches {it['past_right']:.0f} px past the column's right edge")
        if it["past_left"] > TOLERANCE_PX:
            problems.append(f"starts {it['past_left']:.0f} px left of the column")
        ratio = it["width"] / col
        if ratio > MAX_WIDTH_RATIO and not code_may_scroll:
            problems.append(f"wider than {MAX_WIDTH_RATIO} columns")
        if problems:
            extra = ""
            if "longest_line_chars" in it:
                extra = f" [longest line {it['longest_line_chars']} chars: \"{it['longest_line']}\"]"
            lines.append(f"[{it['kind']}] {_where(it)}{extra}: {it['width']:.0f} px / {col:.0f} px "
                         f"= {ratio:.2f} columns; " + "; ".join(problems))
    return lines


def layout_report(m: dict, lines: list[str]) -> str:
    col = m["column"]
    head = (f"{m['docname']} at {m['width']} px: column {col['width']:.0f} px ({col['element']} content box), "
            f"body text {m['body_px']:g} px")
    if m["page_scroll_width"] > m["viewport"] + TOLERANCE_PX:
        head += f"; the page scrolls sideways ({m['page_scroll_width']} px wide in a {m['viewport']} px viewport)"
    return head + f"; {len(lines)} offender(s):\n  " + "\n  ".join(lines)


def figure_text_offenders(m: dict, min_font_pt: float, default_dpi: float) -> list[str]:
    """One line per figure image whose smallest text is shown smaller than the body text.

    The smallest text any figure may have is ``min_font_pt`` (tests/test_figure_text.py checks every
    figure against it). A PNG drawn at ``dpi`` shows ``pt`` as ``pt / 72 * dpi`` image pixels, and
    the page scales the image by rendered width / natural width.
    """
    body = m["body_px"]
    lines = []
    for it in m["items"]:
        if not it["kind"].startswith("figure") or not it.get("natural_width"):
            continue
        dpi = it.get("dpi") or default_dpi
        scale = it["width"] / it["natural_width"]
        px = min_font_pt / 72.0 * dpi * scale
        if px < body - 0.05:
            need_pt = body * 72.0 / (dpi * scale)
            natural_in = it["natural_width"] / dpi
            lines.append(
                f"[{it['kind']}] {_where(it)}: {it['natural_width']} px natural ({natural_in:.2f} in at {dpi:g} dpi), "
                f"shown {it['width']:.0f} px (scale {scale:.3f}): {min_font_pt:g} pt text -> {px:.1f} px "
                f"< {body:g} px body text; needs >= {need_pt:.1f} pt at this size")
    return lines


def figure_text_report(m: dict, lines: list[str], min_font_pt: float, source: str) -> str:
    return (f"{m['docname']} at {m['width']} px: body text {m['body_px']:g} px, column {m['column']['width']:.0f} px, "
            f"smallest figure text {min_font_pt:g} pt ({source}); {len(lines)} figure(s) with text "
            f"smaller than the body text:\n  " + "\n  ".join(lines))


# --- the figure text constants -----------------------------------------------------------------
#: Until ``gearlib.figures._style`` exposes ``MIN_FONT_PT`` and ``FIGURE_DPI``: the current values
#: as read from the code. The smallest size any figure asks for is 6.5 pt (the bar labels of
#: ``harmonic_bars_figure``; then 6.94 pt, Matplotlib's "x-small" legends, and 7 pt); the book's
#: figures are PNGs of Jupyter's inline backend, which keeps Matplotlib's default figure.dpi of 100
#: (matplotlib-inline >= 0.1.3 sets no rc of its own) and saves at the figure's dpi with
#: bbox_inches="tight". (Two widget views draw at 80 dpi; the browser check reads each PNG's dpi.)
FALLBACK_MIN_FONT_PT = 6.5
FALLBACK_FIGURE_DPI = 100.0


def figure_text_constants() -> tuple[float, float, str]:
    """(smallest figure font size in pt, figure dpi, where they come from)."""
    from gearlib.figures import _style

    pt = getattr(_style, "MIN_FONT_PT", None)
    dpi = getattr(_style, "FIGURE_DPI", None)
    source = ("gearlib.figures._style" if pt is not None and dpi is not None
              else "fallback: gearlib.figures._style has no MIN_FONT_PT/FIGURE_DPI yet")
    return (float(pt) if pt is not None else FALLBACK_MIN_FONT_PT,
            float(dpi) if dpi is not None else FALLBACK_FIGURE_DPI, source)
