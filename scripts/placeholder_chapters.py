"""Write a placeholder notebook for every chapter in _toc.yml that does not exist yet.

A placeholder is a title cell and one trivial code cell (with its output stored, so nbval has
something to compare).  Existing files are never touched.  Usage: python scripts/placeholder_chapters.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import nbformat
import yaml

ROOT = Path(__file__).resolve().parents[1]


def toc_files() -> list[str]:
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]]
    for chapter in toc.get("chapters", []):
        files.append(chapter["file"])
    return files


def placeholder(name: str) -> nbformat.NotebookNode:
    title = name.replace("_", " ").capitalize()
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_markdown_cell(f"# {title}\n\nThis chapter is being written."),
        nbformat.v4.new_code_cell(
            "1 + 1",
            execution_count=1,
            outputs=[
                nbformat.v4.new_output(
                    "execute_result", data={"text/plain": "2"}, execution_count=1
                )
            ],
        ),
    ]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    return nb


def main() -> int:
    for entry in toc_files():
        base = ROOT / entry
        if base.suffix:
            candidates = [base]
        else:
            candidates = [base.with_suffix(s) for s in (".ipynb", ".md")]
        if any(c.exists() for c in candidates):
            continue
        target = base.with_suffix(".ipynb")
        nbformat.write(placeholder(target.stem), target)
        print(f"placeholder written: {target.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
