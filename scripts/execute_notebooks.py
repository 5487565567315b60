"""Re-execute chapter notebooks in place, storing their outputs and widget state, without timings.

``jupyter execute --inplace`` writes each cell's execution timestamps into its metadata, so every
re-run rewrote every cell of every chapter; here they are neither recorded nor kept, and the stored
notebooks change only where an output does. Usage::

    python scripts/execute_notebooks.py book/*.ipynb
"""

from __future__ import annotations

import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient


def execute(path: Path, timeout: int = 600) -> None:
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
    NotebookClient(nb, timeout=timeout, record_timing=False,
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    nbformat.write(nb, path)


def main(paths: list[str]) -> None:
    if not paths:
        sys.exit("usage: python scripts/execute_notebooks.py NOTEBOOK [NOTEBOOK ...]")
    for p in paths:
        print(f"executing {p}", flush=True)
        execute(Path(p))


if __name__ == "__main__":
    main(sys.argv[1:])
