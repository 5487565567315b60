"""The generated numeric model (gearlib.model._derived) is the SymPy derivation, and is used only while it is.

See gearlib.model.codegen: the derivation runs once, its lambdified functions are printed into a module,
and later starts load that module. These tests re-derive and compare, so the cache cannot drift.
"""

import importlib
import shutil
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

from gearlib.model import codegen
from gearlib.model.equations import derive_equations


@pytest.fixture(scope="module")
def sm():
    return derive_equations()


@pytest.fixture(scope="module")
def shipped():
    return importlib.import_module(codegen.SHIPPED_MODULE)


def _random_points(sm, n, seed):
    rng = np.random.default_rng(seed)
    symbols = list(sm.parameters) + list(sm.coefficients)
    # Signs vary too: sigma, mu and the friction arms take both signs in the model.
    return symbols, [rng.uniform(0.5, 2.0, len(symbols)) * rng.choice([-1.0, 1.0], len(symbols)) for _ in range(n)]


def test_shipped_module_is_generated_from_the_current_derivation(shipped):
    assert shipped.DERIVATION_KEY == codegen.derivation_key(), (
        "gearlib/model/_derived.py was generated from another derivation: run `make derived`")


def test_shipped_module_takes_the_derivations_symbols_in_order(sm, shipped):
    assert shipped.PARAMETER_NAMES == tuple(s.name for s in sm.parameters)
    assert shipped.COEFFICIENT_NAMES == tuple(s.name for s in sm.coefficients)
    assert shipped.N_REDUCED_POSITIONS == sm.P.shape[0] == 5 and shipped.N_POSITIONS == len(sm.coordinates) == 6


@pytest.mark.parametrize("name", sorted(codegen.TARGETS))
def test_every_cached_function_equals_the_fresh_derivation(sm, shipped, name):
    """At random points (both signs): the cached function against the expression evaluated exactly
    by SymPy, and against a fresh lambdify of it (no common-subexpression elimination)."""
    expr = getattr(sm, codegen.TARGETS[name])
    symbols, points = _random_points(sm, 4, seed=sorted(codegen.TARGETS).index(name))
    fresh = sp.lambdify(symbols, expr, modules="numpy")
    cached = getattr(shipped, name)
    for values in points:
        exact = np.array(sp.Matrix([expr] if isinstance(expr, sp.Expr) else expr).subs(dict(zip(symbols, values))).evalf(30), dtype=float)
        ours = np.asarray(cached(*values), dtype=float).reshape(exact.shape)
        np.testing.assert_allclose(ours, exact, rtol=1e-12, atol=1e-12 * np.abs(exact).max())
        np.testing.assert_allclose(ours, np.asarray(fresh(*values), dtype=float).reshape(exact.shape),
                                   rtol=1e-13, atol=1e-13 * np.abs(exact).max())


def test_the_solvers_run_on_the_cache_without_sympy():
    code = (
        "import sys\n"
        "from gearlib import GearParameters, periodic_steady_state, modal_analysis\n"
        "from gearlib.model.system import _numeric_functions\n"
        "import gearlib.model._derived as d\n"
        "periodic_steady_state(GearParameters()); modal_analysis(GearParameters())\n"
        "assert _numeric_functions().A_reduced is d.A_reduced\n"
        "assert 'sympy' not in sys.modules, 'SymPy was imported'\n"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def _generate_counting(monkeypatch):
    calls = []
    real = codegen.generate_source

    def counting(key=None):
        calls.append(key)
        return real(key)

    monkeypatch.setattr(codegen, "generate_source", counting)
    return calls


def test_a_stale_shipped_module_is_rebuilt_into_the_cache_not_used(tmp_path, monkeypatch, shipped, sm):
    monkeypatch.setenv("GEARLIB_CACHE_DIR", str(tmp_path))
    calls = _generate_counting(monkeypatch)
    other = "f" * 64  # the key of a derivation the shipped module was not made from
    module = codegen.numeric_model(other)
    assert module is not shipped and module.DERIVATION_KEY == other and calls == [other]
    assert [p.name for p in tmp_path.iterdir()] == [f"derived_{other[:32]}.py"]
    symbols, points = _random_points(sm, 1, seed=7)
    np.testing.assert_array_equal(module.A_full(*points[0]), shipped.A_full(*points[0]))
    # The next start loads the file written for that key: no second derivation.
    again = codegen.numeric_model(other)
    assert again.DERIVATION_KEY == other and calls == [other]


def test_a_cache_file_made_for_another_derivation_is_never_used(tmp_path, monkeypatch):
    monkeypatch.setenv("GEARLIB_CACHE_DIR", str(tmp_path))
    key = "e" * 64
    (tmp_path / f"derived_{key[:32]}.py").write_text("DERIVATION_KEY = 'something else'\n")
    calls = _generate_counting(monkeypatch)
    assert codegen.numeric_model(key).DERIVATION_KEY == key and calls == [key]


def test_an_unwritable_cache_still_gives_the_derived_model(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("GEARLIB_CACHE_DIR", str(blocker / "sub"))  # cannot be created
    assert codegen.numeric_model("d" * 64).DERIVATION_KEY == "d" * 64


def test_the_key_follows_the_derivations_source(tmp_path, monkeypatch):
    for name in codegen._KEY_SOURCES:
        shutil.copy(codegen._HERE / name, tmp_path / name)
    monkeypatch.setattr(codegen, "_HERE", tmp_path)
    key = codegen.derivation_key()
    assert key == codegen.derivation_key()
    with open(tmp_path / "equations.py", "a") as f:
        f.write("\n# a change to the derivation\n")
    assert codegen.derivation_key() != key
