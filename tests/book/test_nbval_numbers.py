"""The nbval number sanitizer rounds to significant digits and leaves names alone."""

import pytest

from tests.book.nbval_numbers import canonical_number, round_numbers


@pytest.mark.parametrize(
    ("a", "b", "equal"),
    [
        ("0.00035735", "0.000357350004", True),
        ("0.00035735", "0.0003574", False),  # a cut after 4 decimals called these equal
        ("17814054.6633", "17814054.1", True),
        ("17814054.6633", "17824054.6633", False),
        ("1.0", "1", True),
        ("-0.0", "0.0", True),
        ("921.49999999", "921.5", True),
        ("1.5e-07", "1.5000001e-07", True),
        ("1.5e-07", "1.6e-07", False),
    ],
)
def test_numbers_compare_to_five_significant_digits(a, b, equal):
    assert (canonical_number(a) == canonical_number(b)) is equal


def test_names_versions_and_text_are_untouched():
    text = "mode_5_hz k_bx x1 q0 version 3.11.2 Fig. 11 <Figure size 750x560 with 2 Axes>"
    assert round_numbers(text) == text
    assert round_numbers("f = 921.50000004 Hz, k = 3.6064e+07 N/m") == "f = 921.5 Hz, k = 3.6064e+07 N/m"


def test_nbval_applies_the_rounding():
    from nbval.plugin import IPyNbFile

    from tests.book import nbval_numbers

    class Config:
        pass

    nbval_numbers.pytest_configure(Config())
    nbval_numbers.pytest_configure(Config())  # idempotent

    class File:
        sanitize_patterns: dict = {}

        def get_sanitize_files(self):
            return []

    f = File()
    IPyNbFile.setup_sanitize_files(f)
    assert list(f.sanitize_patterns) == [nbval_numbers.NUMBER.pattern]
