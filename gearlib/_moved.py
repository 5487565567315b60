"""The module paths of gearlib 0.1, before the package was split into model, solvers and studies.

``import gearlib.periodic`` (and every other old path) still works for one release: it returns the
module at its new home and warns (DeprecationWarning) that the path will be removed in gearlib 0.3.
Code should import from the front door (``gearlib``, ``gearlib.figures``, ``gearlib.widgets``).
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import importlib.util
import sys
import types
import warnings
from collections.abc import Callable

__all__ = ["MOVED", "MOVED_NAMES", "install", "moved_attribute"]

#: Old module path -> new one.
MOVED: dict[str, str] = {
    f"gearlib.{old}": f"gearlib.{new}" for old, new in {
        "involute": "model.involute", "parameters": "model.parameters", "geometry": "model.geometry",
        "mesh": "model.mesh", "tooth_stiffness": "model.tooth_stiffness", "friction": "model.friction",
        "equations": "model.equations", "codegen": "model.codegen", "system": "model.system",
        "modal": "solvers.modal", "periodic": "solvers.periodic", "revolution": "solvers.revolution",
        "simulation": "solvers.simulation", "spectra": "solvers.spectra", "indicators": "solvers.indicators",
        "parallel": "studies.parallel", "sweep": "studies.sweep", "cracked_tooth": "studies.cracked_tooth",
        "identification": "studies.identification", "variants": "studies.variants",
        "scorecard": "studies.scorecard", "figures.paper_figures": "course_kit",
    }.items()
}


#: Old module path -> (the module that now holds them, names that 0.1 had there but its new home has not).
MOVED_NAMES: dict[str, tuple[str, tuple[str, ...]]] = {
    "gearlib.tooth_stiffness": ("gearlib.model.iso6336",
                                ("ISO6336Stiffness", "iso6336_stiffness", "iso6336_single_pair_stiffness")),
}


def moved_attribute(module: str, names: dict[str, str], since: str = "0.2") -> Callable[[str], object]:
    """A module ``__getattr__`` (PEP 562) for ``names`` that left ``module``: name -> its new module.
    Each access warns (DeprecationWarning) naming the new place and returns the object from there."""

    def __getattr__(attr: str) -> object:
        if attr in names:
            warnings.warn(f"{module}.{attr} moved to {names[attr]}.{attr} (gearlib {since}); the old path will be "
                          "removed in gearlib 0.3. Import from gearlib.", DeprecationWarning, stacklevel=2)
            return getattr(importlib.import_module(names[attr]), attr)
        raise AttributeError(f"module {module!r} has no attribute {attr!r}")

    return __getattr__


class _OldPath(types.ModuleType):
    """An old module path whose names went to two new homes: the module's own, and :data:`MOVED_NAMES`'."""

    def __init__(self, name: str, home: types.ModuleType) -> None:
        super().__init__(name, home.__doc__)
        self._home = home

    def __getattr__(self, attr: str) -> object:
        target, names = MOVED_NAMES[self.__name__]
        if attr in names:
            return moved_attribute(self.__name__, dict.fromkeys(names, target))(attr)
        return getattr(self._home, attr)

    def __dir__(self) -> list[str]:
        return sorted(set(dir(self._home)) | set(MOVED_NAMES[self.__name__][1]))


class _MovedModules(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def find_spec(self, fullname: str, path: object = None, target: object = None) -> importlib.machinery.ModuleSpec | None:
        if fullname in MOVED:
            return importlib.util.spec_from_loader(fullname, self)
        return None

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> types.ModuleType:
        new = MOVED[spec.name]
        warnings.warn(f"{spec.name} moved to {new} (gearlib 0.2); the old path will be removed in gearlib 0.3. "
                      "Import from gearlib, gearlib.figures or gearlib.widgets.", DeprecationWarning, stacklevel=2)
        home = importlib.import_module(new)
        return _OldPath(spec.name, home) if spec.name in MOVED_NAMES else home

    def exec_module(self, module: types.ModuleType) -> None:
        pass  # the module at its new home is already executed


def install() -> None:
    """Put the finder on ``sys.meta_path`` (once)."""
    if not any(isinstance(f, _MovedModules) for f in sys.meta_path):
        sys.meta_path.append(_MovedModules())
