"""A reader sees every name a visible code cell uses defined in a visible cell (or imported there):
the cells the book hides (``remove-cell``: glue for the text) may read the chapter's names, never
define one that a shown cell then needs."""

from __future__ import annotations

import ast
import builtins
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CHAPTERS = sorted((ROOT / "book").glob("*.ipynb"))
HIDDEN = {"remove-cell", "remove-input"}


def _defined_and_used(source: str) -> tuple[set[str], set[str]]:
    from IPython.core.inputtransformer2 import TransformerManager

    tree = ast.parse(TransformerManager().transform_cell(source))  # magics as the kernel reads them
    defined: set[str] = set()
    used: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Name):
            (used if isinstance(node.ctx, ast.Load) else defined).add(node.id)
        elif isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            defined.add(node.name)
            defined.update(a.arg for a in node.args.args + node.args.kwonlyargs) if isinstance(
                node, ast.FunctionDef) else None
        elif isinstance(node, ast.Lambda):
            defined.update(a.arg for a in node.args.args + node.args.kwonlyargs)
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            defined.update((a.asname or a.name).split(".")[0] for a in node.names)
        elif isinstance(node, ast.arg):
            defined.add(node.arg)
    return defined, used


@pytest.mark.parametrize("chapter", CHAPTERS, ids=lambda p: p.name)
def test_no_shown_cell_needs_a_name_only_a_hidden_cell_defines(chapter):
    cells = [c for c in json.loads(chapter.read_text())["cells"] if c["cell_type"] == "code"]
    shown_defined = set(dir(builtins)) | {"display", "get_ipython"}
    hidden_defined: set[str] = set()
    offenders = []
    for c in cells:
        defined, used = _defined_and_used("".join(c["source"]))
        hidden = bool(HIDDEN & set(c["metadata"].get("tags", [])))
        if hidden:
            hidden_defined |= defined - shown_defined
            continue
        needs = (used - defined - shown_defined) & hidden_defined
        offenders += [(n, "".join(c["source"])[:60]) for n in sorted(needs)]
        shown_defined |= defined
    assert offenders == []
