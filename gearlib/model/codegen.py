"""The SymPy derivation turned into Python source once, and loaded from that source afterwards.

:func:`gearlib.model.equations.derive_equations` is the one source of the equations of motion, but it
takes about two seconds (five times that in a browser) and needs SymPy. So its numeric form is
*generated*: every matrix the solvers need is printed by SymPy's ``lambdify`` (NumPy printer, common
subexpressions eliminated) into a plain Python module, :mod:`gearlib.model._derived`, that imports NumPy
only. Later starts load that module in milliseconds.

The cache can never drift from the derivation:

* its key (:func:`derivation_key`) is the SHA-256 of the source of the derivation
  (``equations.py``) and of this generator; the module stores the key it was made from;
* :func:`numeric_model` uses the shipped module only if its key equals the key of the code that is
  installed now. Otherwise it looks for a module generated for the current key in the user's cache
  folder (``$XDG_CACHE_HOME/gearlib`` or ``~/.cache/gearlib``, or ``$GEARLIB_CACHE_DIR``), and if
  there is none it derives, generates, writes that file (when the folder is writable) and loads it;
* ``tests/test_derived_cache.py`` re-derives and checks every generated function against a fresh
  ``lambdify`` of the fresh derivation at random points (to round-off), and that the shipped module
  is current, so CI fails until ``python -m gearlib.model.codegen`` (``make derived``) has rewritten it.

The SymPy version that printed the module is recorded (``SYMPY_VERSION``) but is not part of the key:
the printed code is NumPy arithmetic whose values do not depend on which SymPy printed it, and the
tests compare it with a fresh derivation under each supported SymPy (pinned and oldest stack).
"""

from __future__ import annotations

import hashlib
import importlib
import importlib.util
import os
import sys
import tempfile
import types
from pathlib import Path

__all__ = ["TARGETS", "derivation_key", "generate_source", "numeric_model", "cache_dir", "write_shipped_module"]

#: Generated function name -> attribute of :class:`gearlib.model.equations.SymbolicModel` it evaluates.
TARGETS: dict[str, str] = {
    "A_reduced": "A_reduced",
    "b_reduced": "b_reduced",
    "A_full": "A_full",
    "b_full": "b_full",
    "mesh_row_reduced": "mesh_force_row_reduced",
    "mesh_row_full": "mesh_force_row_full",
    "excitation_reduced": "excitation_reduced",
    "mass_matrix": "M",
    "friction_power_factor": "friction_power_factor",
}

_HERE = Path(__file__).resolve().parent
#: The files whose text decides what the generated module holds.
_KEY_SOURCES = ("equations.py", "codegen.py")
SHIPPED_MODULE = "gearlib.model._derived"
SHIPPED_PATH = _HERE / "_derived.py"


def derivation_key() -> str:
    """SHA-256 of the derivation's source and of this generator (line endings normalised)."""
    h = hashlib.sha256()
    for name in _KEY_SOURCES:
        h.update(name.encode())
        h.update((_HERE / name).read_bytes().replace(b"\r\n", b"\n"))
    return h.hexdigest()


def generate_source(key: str | None = None) -> str:
    """Run the derivation and print its numeric functions as the text of a Python module."""
    import inspect

    import numpy as np
    import sympy as sp

    from .equations import derive_equations

    sm = derive_equations()
    args = list(sm.parameters) + list(sm.coefficients)
    names = [s.name for s in args]
    if not all(n.isidentifier() for n in names):  # lambdify would rename them: the key order breaks
        raise RuntimeError(f"symbol names are not Python identifiers: {names}")
    functions, used = [], set()
    for fname, attr in TARGETS.items():
        fn = sp.lambdify(args, getattr(sm, attr), modules="numpy", cse=True)
        text = inspect.getsource(fn).replace("def _lambdifygenerated(", f"def {fname}(", 1)
        functions.append(text.rstrip() + "\n")
        used |= {n for n in fn.__code__.co_names if hasattr(np, n)}
    header = [
        '"""Numeric functions of the equations of motion, generated from the SymPy derivation.',
        "",
        "Do not edit: ``python -m gearlib.model.codegen`` (``make derived``) rewrites this file from",
        ":func:`gearlib.model.equations.derive_equations`; :mod:`gearlib.model.codegen` says when it is used.",
        '"""',
        "# fmt: off",
        "# ruff: noqa",
        f"from numpy import {', '.join(sorted(used))}",
        "",
        f"DERIVATION_KEY = {key or derivation_key()!r}",
        f"SYMPY_VERSION = {sp.__version__!r}",
        f"PARAMETER_NAMES = {tuple(s.name for s in sm.parameters)!r}",
        f"COEFFICIENT_NAMES = {tuple(s.name for s in sm.coefficients)!r}",
        f"N_REDUCED_POSITIONS = {int(sm.P.shape[0])}",
        f"N_POSITIONS = {len(sm.coordinates)}",
        "",
    ]
    return "\n".join(header) + "\n\n" + "\n\n".join(functions)


def cache_dir() -> Path:
    """Folder of modules generated on this machine for a derivation other than the shipped one."""
    explicit = os.environ.get("GEARLIB_CACHE_DIR")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "gearlib"


def _module_from_file(path: Path, name: str) -> types.ModuleType:
    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _module_from_source(source: str, name: str) -> types.ModuleType:
    module = types.ModuleType(name)
    exec(compile(source, f"<{name}>", "exec"), module.__dict__)  # noqa: S102 - our own generated code
    return module


def _write_atomic(path: Path, text: str) -> bool:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
        return True
    except OSError:
        return False


def numeric_model(key: str | None = None) -> types.ModuleType:
    """The generated module for the derivation installed now (see the module docstring).

    ``key`` overrides :func:`derivation_key` (for tests). Never returns a module made from another
    derivation: each candidate's stored ``DERIVATION_KEY`` is compared with the current key.
    """
    key = derivation_key() if key is None else key
    try:
        shipped = importlib.import_module(SHIPPED_MODULE)
    except ImportError:
        shipped = None
    if shipped is not None and getattr(shipped, "DERIVATION_KEY", None) == key:
        return shipped
    cached = cache_dir() / f"derived_{key[:32]}.py"
    if cached.is_file():
        module = _module_from_file(cached, f"gearlib._derived_{key[:12]}")
        if getattr(module, "DERIVATION_KEY", None) == key:
            return module
    source = generate_source(key)
    _write_atomic(cached, source)
    return _module_from_source(source, f"gearlib._derived_{key[:12]}")


def write_shipped_module(path: Path = SHIPPED_PATH) -> Path:
    """Regenerate the module shipped with the package (``gearlib/model/_derived.py``)."""
    path.write_text(generate_source(), encoding="utf-8")
    return path


if __name__ == "__main__":
    out = write_shipped_module()
    print(f"wrote {out} (derivation key {derivation_key()[:16]}...)", file=sys.stderr)
