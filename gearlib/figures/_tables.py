"""Cells of the book's Markdown tables: rounded numbers and escaped text (shared by the scorecard
and forensics tables)."""

from __future__ import annotations

import math


def number_cell(x: float | None) -> str:
    """A compact, rounded number for a table cell (4 significant digits, no exponent below 1e6)."""
    if x is None:
        return "--"
    if x == 0.0:
        return "0"
    if abs(x) >= 1e6 or abs(x) < 1e-3:
        return f"{x:.3g}"
    digits = max(0, 3 - int(math.floor(math.log10(abs(x)))))
    return f"{x:.{min(digits, 4)}f}"


def text_cell(text: str) -> str:
    """``text`` safe inside a Markdown table cell: pipes escaped, one line."""
    return str(text).replace("|", "\\|").replace("\n", " ")
