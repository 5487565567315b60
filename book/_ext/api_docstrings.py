"""Sphinx extension: gearlib's docstrings as the API reference reads them.

The docstrings write their formulas in plain text (``|a|`` for an absolute value, ``x_p`` for a
subscript), readable in ``help()`` and in an editor. reStructuredText reads ``|a|`` as a substitution;
before autodoc parses a docstring, every ``|`` outside inline literals and roles is escaped, so the
page shows the formula as written.
"""

from __future__ import annotations

import re
from typing import Any

#: Inline literals (``...``) and roles (:func:`...`), left as they are.
_PROTECTED = re.compile(r"``.*?``|:[a-z:]+:`[^`]*`|`[^`]*`_?")


def escape_line(line: str) -> str:
    """``line`` with every ``|`` outside literals and roles escaped."""
    out, last = [], 0
    for m in _PROTECTED.finditer(line):
        out.append(line[last:m.start()].replace("|", "\\|"))
        out.append(m.group())
        last = m.end()
    out.append(line[last:].replace("|", "\\|"))
    return "".join(out)


def _process(app: Any, what: str, name: str, obj: Any, options: Any, lines: list[str]) -> None:
    lines[:] = [escape_line(line) for line in lines]


def _front_door_names() -> dict[str, str]:
    """Front-door name -> the module that defines it (gearlib, gearlib.figures, gearlib.widgets)."""
    import importlib

    out: dict[str, str] = {}
    for door in ("gearlib", "gearlib.figures", "gearlib.widgets"):
        pkg = importlib.import_module(door)
        for module, names in pkg.EXPORTS.items():
            full = f"{door}{module}" if module.startswith(".") else f"{door}.{module}"
            for n in names:
                out.setdefault(n, full)
    return out


def _resolve_front_door(app: Any, env: Any, node: Any, contnode: Any) -> Any:
    """A Python cross-reference to a front-door name (``gearlib.cracked_mesh``, ``GearSystem.coefficients``
    or an unqualified ``cracked_mesh``) resolves to where the name is documented, its defining module."""
    if node.get("refdomain") != "py":
        return None
    target = node.get("reftarget", "")
    for door in ("gearlib.figures.", "gearlib.widgets.", "gearlib."):
        if target.startswith(door) and target[len(door):].split(".")[0] in _NAMES:
            target = target[len(door):]
            break
    head = target.split(".")[0]
    if head not in _NAMES:
        return None
    full = f"{_NAMES[head]}.{target}"
    domain = env.get_domain("py")
    return domain.resolve_xref(env, node.get("refdoc"), app.builder, node.get("reftype"), full, node, contnode)


_NAMES: dict[str, str] = {}


def _init_names(app: Any) -> None:
    _NAMES.update(_front_door_names())


def setup(app: Any) -> dict:
    app.connect("autodoc-process-docstring", _process)
    app.connect("builder-inited", _init_names)
    app.connect("missing-reference", _resolve_front_door)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
