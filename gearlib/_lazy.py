"""Lazy front doors: a package exports names from its modules and imports a module on first use.

``import gearlib`` (and ``gearlib.figures``, ``gearlib.widgets``) then stays light: NumPy-free until
a name is used, SciPy only for a solver, Matplotlib only for a figure.
"""

from __future__ import annotations

import functools
import importlib
import sys
import warnings
from collections.abc import Callable, Mapping, Sequence
from typing import Any, TypeVar

__all__ = ["attach", "deprecated_alias"]

F = TypeVar("F", bound=Callable[..., Any])


def attach(package: str, exports: Mapping[str, Sequence[str]]) -> tuple[Callable[[str], Any], Callable[[], list[str]], list[str]]:
    """``__getattr__``, ``__dir__`` and ``__all__`` of a front door.

    ``exports`` maps a module (relative to ``package``: ``"mesh"`` or ``"..solvers.response"``) to
    the names it defines. A name exported by
    two modules is a ``ValueError`` here, so the front door can never hide one behind another.
    """
    where: dict[str, str] = {}
    for module, names in exports.items():
        for name in names:
            if name in where:
                raise ValueError(f"{package}: {name!r} is exported by both {where[name]} and {module}")
            where[name] = module

    def __getattr__(name: str) -> Any:
        if name in where:
            module = where[name]
            value = getattr(importlib.import_module(module if module.startswith(".") else f".{module}", package), name)
            setattr(sys.modules[package], name, value)  # the next lookup is a plain attribute
            return value
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return sorted(set(where) | set(vars(sys.modules[package])))

    return __getattr__, __dir__, sorted(where)


def deprecated_alias(new: F, old_name: str, removed_in: str = "0.3") -> F:
    """``new`` under its former name, warning (DeprecationWarning) at each call."""

    message = (f"{old_name} is deprecated and will be removed in gearlib {removed_in}; use "
               f"{new.__module__}.{new.__qualname__}")

    @functools.wraps(new)
    def alias(*args: Any, **kwargs: Any) -> Any:
        warnings.warn(message, DeprecationWarning, stacklevel=2)
        return new(*args, **kwargs)

    alias.__name__ = alias.__qualname__ = old_name.rsplit(".", 1)[-1]
    alias.__deprecated__ = message  # type: ignore[attr-defined]  # as PEP 702's @deprecated marks it
    return alias  # type: ignore[return-value]
