"""Math of a caption read out as text, for alt texts: the book's pages (``page_layout``) and the
chapter views (``scripts/chapter_views.py``) use this one function. Plain Python, no Sphinx: the
views are built and tested where Sphinx is not installed."""

from __future__ import annotations

import re

__all__ = ["plain_math"]


#: LaTeX commands of the book's captions and how a screen reader should get them.
_SYMBOLS = {
    "varepsilon": "ε", "epsilon": "ε", "mu": "μ", "theta": "θ", "omega": "ω", "zeta": "ζ", "rho": "ρ",
    "alpha": "α", "delta": "δ", "Delta": "Δ", "lambda": "λ", "pi": "π", "sigma": "σ", "phi": "φ",
    "times": "×", "cdot": "·", "le": "≤", "leq": "≤", "ge": "≥", "geq": "≥", "approx": "≈", "pm": "±",
    "infty": "∞", "to": "→", "sim": "~", "propto": "∝",
}
_ACCENTS = {"ddot": "\u0308", "dot": "\u0307", "hat": "\u0302", "bar": "\u0304", "tilde": "\u0303"}


def plain_math(tex: str) -> str:
    r"""LaTeX math as plain text: Greek letters and operators as Unicode characters, accents combined,
    ``\frac{a}{b}`` as a/b, ``\mathrm{x}`` as x, spacing commands as spaces, braces and ``$`` dropped;
    sub- and superscripts keep their ``_`` and ``^`` (K_m, 10^7)."""
    s = tex.strip().strip("$")
    s = re.sub(r"\\frac\{([^{}]*)\}\{([^{}]*)\}", r"(\1)/(\2)", s)
    s = re.sub(r"\\(?:mathrm|text|mathit|mathbf|operatorname)\{([^{}]*)\}", r"\1", s)
    for name, mark in _ACCENTS.items():
        s = re.sub(rf"\\{name}\{{?\s*([A-Za-z])\}}?", lambda m, mark=mark: m.group(1) + mark, s)
    s = re.sub(r"\\([A-Za-z]+)", lambda m: _SYMBOLS.get(m.group(1), m.group(1)), s)
    s = re.sub(r"\\[,;:! ]", " ", s).replace("\\", "")
    s = s.replace("{", "").replace("}", "")
    return " ".join(s.split())
