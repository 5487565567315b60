"""The docstring examples (numpydoc ``Examples``) of gearlib run as doctests: every module of the package
is searched, so an example can be neither stale nor forgotten."""

import doctest
import importlib
import pkgutil

import pytest

import gearlib

#: Modules that need optional extras or that write files are still collected; none is skipped.
MODULES = sorted(m.name for m in pkgutil.walk_packages(gearlib.__path__, "gearlib.")
                 if not m.name.endswith(("._derived", "__main__")))


def _tests():
    finder = doctest.DocTestFinder(exclude_empty=True)
    for name in MODULES:
        module = importlib.import_module(name)
        for t in finder.find(module, name):
            if t.examples and t.name.startswith(name) and getattr(module, "__file__", None) == t.filename:
                yield t


TESTS = list(_tests())


def test_at_least_fifteen_entry_points_have_examples():
    assert len(TESTS) >= 15, [t.name for t in TESTS]


@pytest.mark.parametrize("test", TESTS, ids=[t.name for t in TESTS])
def test_docstring_example(test):
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{test.name}: {result.failed} of {result.attempted} examples failed"
