"""Sphinx extension: the way from a chapter page to its live version.

Every chapter page gets, under its title, a link that opens the chapter in the in-browser
(JupyterLite) version of the book, served from ``lite/`` beside the pages; every cell with a widget
gets a one-line note that its sliders recompute only there or in ``make lab`` (on the static page
they move, but no Python runs behind them).

``live_links = False`` (a Sphinx setting, default True) is for a build without the JupyterLite copy
(the student edition, ``scripts/student_edition.py``): no link to it, and the widget note says only
that nothing is recomputed on the page.
"""

from __future__ import annotations

import re
from typing import Any

LIVE_ROOT = "lite"  # the JupyterLite site, relative to the HTML root
#: IndexedDB database of the live site's saved chapters (``contentsStorageName`` of its
#: jupyter-lite.json, written by scripts/build_lite.py from this constant).
CONTENTS_STORAGE_NAME = "gearlib book live"
_WIDGET_OUTPUT = re.compile(
    r'(<div class="cell_output docutils container">)'
    r'(?=(?:(?!<div class="cell[ "]).)*?application/vnd\.jupyter\.widget-view\+json)',  # within one cell
    re.S,
)


def live_url(pagename: str) -> str:
    """Relative URL of the live version of chapter ``pagename`` (e.g. ``book/spectra``)."""
    depth = pagename.count("/")
    notebook = pagename.rsplit("/", 1)[-1] + ".ipynb"
    return "../" * depth + f"{LIVE_ROOT}/notebooks/index.html?path={notebook}"


def _banner(pagename: str) -> str:
    url = live_url(pagename)
    notebook = pagename.rsplit("/", 1)[-1] + ".ipynb"
    start_over = (f"return gearlibStartOver(event, '{CONTENTS_STORAGE_NAME}', '{notebook}', this.href)")
    return (
        '<div class="admonition tip live-link"><p class="admonition-title">Run this chapter</p>'
        f'<p><a class="reference external" href="{url}">Run this chapter live in your browser</a>'
        " &mdash; no installation, nothing leaves your computer; the first start takes up to a minute or two "
        "(the page must be served over http: <code>make serve</code>). Your edits are kept in this browser; "
        f'<a class="reference external live-start-over" href="{url}" onclick="{start_over}">'
        "start over from the original</a> deletes them and opens the chapter as the book has it. "
        "Or open it in JupyterLab with <code>make lab</code>.</p></div>"
    )


_NOTE = ('<p class="widget-note"><em>On this static page the sliders move but nothing is recomputed: '
         "use the live version (link at the top of the page) or <code>make lab</code>.</em></p>")
_NOTE_STATIC = ('<p class="widget-note"><em>On this static page the sliders move but nothing is '
                "recomputed.</em></p>")


def add_live_links(app: Any, pagename: str, templatename: str, context: dict, doctree: Any) -> None:
    if doctree is None or not pagename.startswith("book/"):
        return
    source = app.env.doc2path(pagename)
    if not str(source).endswith(".ipynb"):
        return
    body = context.get("body", "")
    live = app.config.live_links
    end_of_title = body.find("</h1>")
    if live and end_of_title >= 0:
        body = body[: end_of_title + 5] + _banner(pagename) + body[end_of_title + 5:]
    note = _NOTE if live else _NOTE_STATIC
    context["body"] = _WIDGET_OUTPUT.sub(lambda m: note + m.group(1), body)


def setup(app: Any) -> dict:
    app.add_config_value("live_links", True, "html", types=[bool])
    app.connect("html-page-context", add_live_links)
    app.connect("builder-inited", lambda app: app.config.live_links and app.add_js_file("live.js"))
    return {"parallel_read_safe": True, "parallel_write_safe": True}
