"""A pytest plugin for nbval: compare every number in a notebook output to 5 significant digits.

nbval's sanitize file holds plain regex replacements, which cannot round. nbval 0.11 applies each
entry of ``IPyNbFile.sanitize_patterns`` with ``re.sub`` (pattern, replacement), and ``re.sub``
accepts a function as the replacement, so after the file's patterns are read one more entry is added:
every number becomes its value to :data:`SIGNIFICANT` digits in one canonical form. Then
``0.00035735`` and ``0.000357350004`` compare equal, while ``0.00035735`` and ``0.0003574`` do not
(a plain cut after four decimals made both ``0.0003``). Load with ``-p tests.book.nbval_numbers``.

Only digits the mathematics does not determine should differ between machines; a number that is
round-off noise (a residual of 1e-16) must not be printed as such: print a bound it satisfies.
"""

from __future__ import annotations

import re

#: Significant digits compared.
SIGNIFICANT = 5

#: A decimal number that is not part of a name, a version string or a longer number.
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?(?![\w.])")


def canonical_number(token: str) -> str:
    """``token``'s value to :data:`SIGNIFICANT` significant digits (``-0`` is ``0``)."""
    value = float(token)
    text = f"{value:.{SIGNIFICANT}g}"
    return "0" if float(text) == 0.0 else text


def round_numbers(text: str) -> str:
    """Every number in ``text`` replaced by :func:`canonical_number`."""
    return NUMBER.sub(lambda m: canonical_number(m.group()), text)


def pytest_configure(config) -> None:  # noqa: ANN001 (pytest's Config)
    from nbval.plugin import IPyNbFile

    read_file_patterns = IPyNbFile.setup_sanitize_files
    if getattr(read_file_patterns, "_rounds_numbers", False):
        return

    def setup_sanitize_files(self) -> None:  # noqa: ANN001
        read_file_patterns(self)
        self.sanitize_patterns[NUMBER.pattern] = lambda m: canonical_number(m.group())

    setup_sanitize_files._rounds_numbers = True  # type: ignore[attr-defined]
    IPyNbFile.setup_sanitize_files = setup_sanitize_files
