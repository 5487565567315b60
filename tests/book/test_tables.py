"""Every Markdown table of the book has, in every row, the cells its header was written with.

A ``|`` inside inline mathematics (``$|F_f|$``) splits a table cell in MyST's parser, so the values
after it silently drop out of the rendered table: the audit found a table whose two computed values
never appeared. The check reads the sources (chapters and pages) and the tables the chapters print."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SOURCES = sorted((ROOT / "book").glob("*.ipynb")) + sorted((ROOT / "book").glob("*.md"))
_CODE = re.compile(r"`[^`]*`")


def cells(row: str) -> int:
    """Cells of a table row as a GFM parser splits it: on every ``|`` not escaped (``\\|``) and not in
    a code span; the leading and trailing pipes are the row's edges."""
    text = _CODE.sub("x", row.strip())
    parts = re.split(r"(?<!\\)\|", text)
    return len(parts) - 2


def tables(markdown: str) -> list[list[str]]:
    out, current = [], []
    for line in markdown.splitlines():
        if line.strip().startswith("|"):
            current.append(line)
        elif current:
            out.append(current)
            current = []
    if current:
        out.append(current)
    return [t for t in out if len(t) >= 2 and re.match(r"^\|\s*:?-{3}", t[1].strip())]


def _markdowns(path: Path) -> list[str]:
    if path.suffix == ".md":
        return [path.read_text()]
    nb = json.loads(path.read_text())
    out = []
    for c in nb["cells"]:
        if c["cell_type"] == "markdown":
            out.append("".join(c["source"]))
        for o in c.get("outputs", []):
            md = o.get("data", {}).get("text/markdown")
            if md:
                out.append("".join(md))
    return out


@pytest.mark.parametrize("path", SOURCES, ids=[p.name for p in SOURCES])
def test_every_table_row_has_its_headers_cells(path):
    bad = []
    for md in _markdowns(path):
        for table in tables(md):
            n = cells(table[0])
            bad += [row for row in table[1:] if cells(row) != n]
    assert bad == [], f"{path.name}: rows whose cells differ from their header's: {bad}"


def test_the_check_sees_a_pipe_in_mathematics():
    assert cells("| friction force $|F_f| / N$ | 0.1 | 0.0 |") == 5
    assert cells(r"| friction force $\lvert F_f \rvert / N$ | 0.1 | 0.0 |") == 3
    assert cells(r"| a \| b | `x | y` |") == 2
