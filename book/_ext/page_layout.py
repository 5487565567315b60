"""Sphinx extension: what a page needs to read on a phone and with a screen reader.

* Every image of a numbered figure gets its caption as alt text (myst-nb's glued figures otherwise
  carry the hashed file name), its math read out as text (:func:`plain_math`), not as LaTeX source.
* Tables with a column of explanations (the scorecard's "reason", "the paper says", "found here")
  read compactly on a phone: those columns are hidden and the numbers of a row share one line,
  behind a button that shows everything (``book/_static/book.css``); one card per row stays a few
  lines instead of a screen.
* Every figure's image is a link to itself, full size: on a projector (1024 x 768) a tall figure
  and its caption do not fit one screen; a click shows the figure alone, as large as the screen.
* Every table cell gets ``data-label`` with its column's heading, which ``book/_static/book.css``
  shows in front of the cell when a narrow screen stacks the table's rows as cards.
"""

from __future__ import annotations

import html
import re
from typing import Any

from docutils import nodes

from math_text import plain_math

_TABLE = re.compile(r"<table\b.*?</table>", re.S)
_HEAD = re.compile(r"<thead>(.*?)</thead>", re.S)
_TH = re.compile(r"<th\b[^>]*>(.*?)</th>", re.S)
_ROW = re.compile(r"(<tr\b[^>]*>)(.*?)(</tr>)", re.S)
_TD = re.compile(r"<td\b")
_TAGS = re.compile(r"<[^>]+>")


def caption_text(node: nodes.Node) -> str:
    """A caption's text with its math as :func:`plain_math` gives it."""
    parts = []
    for child in node.findall(lambda n: isinstance(n, (nodes.Text, nodes.math))):
        if isinstance(child, nodes.math):
            parts.append(plain_math(child.astext()))
        elif not any(isinstance(a, nodes.math) for a in _ancestors(child)):
            parts.append(child.astext())
    return " ".join("".join(parts).split())


def _ancestors(node: nodes.Node):
    while node.parent is not None:
        node = node.parent
        yield node


def figure_alt_text(app: Any, doctree: nodes.document, docname: str) -> None:
    for figure in doctree.findall(nodes.figure):
        caption = figure.next_node(nodes.caption)
        if caption is None:
            continue
        text = caption_text(caption)
        for image in figure.findall(nodes.image):
            image["alt"] = text[:400]


def _label_cells(table: str) -> str:
    head = _HEAD.search(table)
    if head is None:
        return table
    labels = [html.escape(" ".join(html.unescape(_TAGS.sub("", h)).split()), quote=True) for h in _TH.findall(head.group(1))]
    body_start = head.end()

    def row(m: re.Match[str]) -> str:
        cells = iter(labels)
        return m.group(1) + _TD.sub(lambda _: f'<td data-label="{next(cells, "")}"', m.group(2)) + m.group(3)

    return table[:body_start] + _ROW.sub(row, table[body_start:])


_FIGURE_IMG = re.compile(r'(<figure\b[^>]*>\s*)(<img\b[^>]*\bsrc="([^"]+)"[^>]*>)', re.S)
#: A figure shown smaller than its pixels (a 2x PNG) is already wrapped by Sphinx in a link to it.
_FIGURE_LINK = re.compile(r'(<figure\b[^>]*>\s*)<a class="reference internal image-reference" href="([^"]+)">')


def _full_size_link(m: re.Match[str]) -> str:
    return (f'{m.group(1)}<a class="figure-full-size" href="{m.group(3)}" '
            f'title="Open the figure full size">{m.group(2)}</a>')


def _mark_full_size_link(m: re.Match[str]) -> str:
    return (f'{m.group(1)}<a class="reference internal image-reference figure-full-size" href="{m.group(2)}" '
            f'title="Open the figure full size">')


#: Columns that explain rather than quantify: hidden in the compact (phone) view of a table.
EXPLANATION_COLUMNS = ("reason", "the paper says", "found here")
_COMPACT_TOGGLE = (
    '<button type="button" class="table-compact-toggle" aria-pressed="false" '
    "onclick=\"const a = this.closest('article'); const full = a.classList.toggle('tables-full'); "
    "this.setAttribute('aria-pressed', String(full)); "
    "this.textContent = full ? 'Show the tables compactly' : 'Show the reasons in the tables';\">"
    "Show the reasons in the tables</button>"
)


def _has_explanations(table: str) -> bool:
    head = _HEAD.search(table)
    return head is not None and any(
        " ".join(html.unescape(_TAGS.sub("", h)).split()).lower() in EXPLANATION_COLUMNS for h in _TH.findall(head.group(1)))


def table_labels(app: Any, pagename: str, templatename: str, context: dict, doctree: Any) -> None:
    if "body" in context:
        body = _TABLE.sub(lambda m: _label_cells(m.group(0)), context["body"])
        first = next((m for m in _TABLE.finditer(body) if _has_explanations(m.group(0))), None)
        if first is not None:  # one button for the page, before its first such table
            body = body[: first.start()] + _COMPACT_TOGGLE + body[first.start():]
        context["body"] = _FIGURE_IMG.sub(_full_size_link, _FIGURE_LINK.sub(_mark_full_size_link, body))


def drop_thebe(app: Any, pagename: str, templatename: str, context: dict, doctree: Any) -> None:
    """Leave out sphinx-thebe's scripts (Jupyter Book loads the extension even with thebe off, as
    here): its inline configuration reached every page twice, and the second ``const THEBE_JS_URL``
    threw "Identifier 'THEBE_JS_URL' has already been declared" on every page."""
    files = context.get("script_files")
    if files:
        context["script_files"] = [js for js in files if not _is_thebe(js)]


def _is_thebe(js: Any) -> bool:
    name = str(getattr(js, "filename", js) or "")
    body = str(getattr(js, "attributes", {}).get("body", ""))
    return "thebe" in name.split("/")[-1] or "THEBE_JS_URL" in body  # sphinx-thebe.js, its inline config


def setup(app: Any) -> dict[str, Any]:
    app.connect("doctree-resolved", figure_alt_text)
    app.connect("html-page-context", table_labels)
    app.connect("html-page-context", drop_thebe, priority=900)  # after sphinx-thebe has added them
    app.add_css_file("book.css")
    app.add_css_file("print.css", media="print")  # the print edition (scripts/print_edition.py)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
