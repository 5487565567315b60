"""Build the student edition of the book: the same chapters with the exercise solutions left out.

    python scripts/student_edition.py [--out _build/student]        (make book-student)

1. Every source file of ``_toc.yml`` is copied into ``OUT/src/`` with its solutions removed: each
   ``{solution}`` directive, and for the gated form everything from ``{solution-start}`` to
   ``{solution-end}`` -- the text after the start in its markdown cell, the code cells (with their
   stored outputs) in between, the text before the end. The exercise statements stay. The
   bibliography files of ``_config.yml`` are copied as they are.
2. ``OUT/src`` is built with Jupyter Book's Sphinx entry point into ``OUT/html`` from the project's
   own ``_config.yml`` -- there is no second configuration file -- with the few overrides of
   :func:`student_overrides`: the stored notebook outputs instead of a re-execution (the default
   build and nbval check them), no "Run this chapter live" banner (this edition has no JupyterLite
   copy; see ``book/_ext/live_links.py``), ``hide_solutions`` of sphinx-exercise as a second line of
   defence, and the paths of ``_config.yml`` that Sphinx reads relative to the source directory made
   absolute. As in ``make build-book``, any warning fails the build (-W -n --keep-going).

Since the solutions never reach Sphinx, they are in none of the pages, the search index or the
``_sources/`` copies (the download buttons give the student notebooks). The default book
(``_build/html``) is not touched. ``tests/book/test_student_edition.py`` checks the result.
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import sys
import time
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[1]

#: The opening line of a MyST directive fence: ```{name} argument  or  :::{name} argument.
_OPENING = re.compile(r"^[ \t]*(?P<fence>`{3,}|:{3,})\{(?P<name>[A-Za-z0-9_-]+)\}")
SOLUTION, START, END = "solution", "solution-start", "solution-end"


class SolutionSyntaxError(ValueError):
    """A solution directive that is not closed, or an end without a start."""


def _closing_line(lines: list[str], i: int, fence: str, where: str) -> int:
    """Index of the line that closes the fence opened on line ``i`` (same character, at least as long)."""
    char, n = fence[0], len(fence)
    for j in range(i + 1, len(lines)):
        s = lines[j].strip()
        if s and set(s) == {char} and len(s) >= n:
            return j
    raise SolutionSyntaxError(f"{where}: the fence opened on line {i + 1} ({lines[i].strip()!r}) is never closed")


def strip_markdown(text: str, in_solution: bool, where: str) -> tuple[str, bool, int]:
    """``text`` without its solutions; whether a gated solution is still open at its end; how many began.

    ``in_solution``: a ``{solution-start}`` of an earlier cell is still open.
    """
    lines = text.splitlines(keepends=True)
    out: list[str] = []
    started = 0
    i = 0
    while i < len(lines):
        m = _OPENING.match(lines[i])
        name = m["name"] if m else None
        if in_solution:
            if name in (SOLUTION, START):
                raise SolutionSyntaxError(f"{where}: {name} inside an open solution-start (line {i + 1})")
            if name == END:
                in_solution = False
                i = _closing_line(lines, i, m["fence"], where)  # type: ignore[index]
            i += 1
            continue
        if name == END:
            raise SolutionSyntaxError(f"{where}: solution-end without solution-start (line {i + 1})")
        if name in (SOLUTION, START):
            started += 1
            in_solution = name == START
            i = _closing_line(lines, i, m["fence"], where) + 1  # type: ignore[index]
            continue
        out.append(lines[i])
        i += 1
    stripped = re.sub(r"\n{3,}", "\n\n", "".join(out)).strip("\n")
    return (stripped + "\n" if stripped and text.endswith("\n") else stripped), in_solution, started


def strip_notebook(nb: dict[str, Any], where: str) -> tuple[dict[str, Any], int]:
    """A copy of notebook ``nb`` without solutions, and the number of solutions removed."""
    cells, in_solution, removed = [], False, 0
    for k, cell in enumerate(nb["cells"]):
        if cell["cell_type"] != "markdown":
            if not in_solution:
                cells.append(cell)
            continue
        source = "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]
        text, in_solution, n = strip_markdown(source, in_solution, f"{where}, cell {k}")
        removed += n
        if text.strip():
            cells.append({**cell, "source": text.splitlines(keepends=True)})
    if in_solution:
        raise SolutionSyntaxError(f"{where}: a solution-start is never ended")
    return {**nb, "cells": cells}, removed


def strip_file(src: Path, dst: Path) -> int:
    """Write ``src`` (a notebook, a MyST markdown file or a reST page of the API reference, which holds no
    exercises) without solutions to ``dst``; solutions removed."""
    where = str(src.relative_to(ROOT))
    if src.suffix == ".rst":
        text, removed = src.read_text(encoding="utf-8"), 0
    elif src.suffix == ".ipynb":
        nb, removed = strip_notebook(json.loads(src.read_text(encoding="utf-8")), where)
        text = json.dumps(nb, indent=1, ensure_ascii=False) + "\n"
    else:
        text, open_, removed = strip_markdown(src.read_text(encoding="utf-8"), False, where)
        if open_:
            raise SolutionSyntaxError(f"{where}: a solution-start is never ended")
    if re.search(r"\{solution(-start|-end)?\}", text):
        raise SolutionSyntaxError(f"{where}: a solution directive survived the stripping")
    dst.parent.mkdir(parents=True, exist_ok=True)
    dst.write_text(text, encoding="utf-8")
    return removed


def toc_files(toc: dict[str, Any]) -> list[str]:
    """The ``file:`` entries of a jb-book table of contents (root first), without suffix."""
    files = [toc["root"]]

    def walk(entries: list[dict[str, Any]]) -> None:
        for entry in entries:
            if "file" in entry:
                files.append(entry["file"])
            for key in ("chapters", "sections", "parts"):
                walk(entry.get(key, []))

    walk(toc.get("chapters", []) + toc.get("parts", []))
    return files


def source_of(name: str) -> Path:
    for suffix in (".ipynb", ".md", ".rst"):
        path = ROOT / f"{name}{suffix}"
        if path.exists():
            return path
    raise FileNotFoundError(f"_toc.yml lists {name}, but there is no {name}.ipynb, {name}.md or {name}.rst")


def stage_sources(src_dir: Path, config: dict[str, Any]) -> dict[str, int]:
    """Fill ``src_dir`` with the book's sources minus their solutions; file -> solutions removed."""
    if src_dir.exists():
        shutil.rmtree(src_dir)
    src_dir.mkdir(parents=True)
    shutil.copy2(ROOT / "_toc.yml", src_dir / "_toc.yml")
    removed = {}
    for name in toc_files(yaml.safe_load((ROOT / "_toc.yml").read_text(encoding="utf-8"))):
        src = source_of(name)
        removed[str(src.relative_to(ROOT))] = strip_file(src, src_dir / src.relative_to(ROOT))
    bibfiles = config.get("bibtex_bibfiles", [])
    for bib in [bibfiles] if isinstance(bibfiles, str) else bibfiles:
        (src_dir / bib).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / bib, src_dir / bib)
    return removed


def student_overrides(config: dict[str, Any], src_dir: Path) -> dict[str, Any]:
    """Sphinx settings on top of ``_config.yml`` for the student edition."""
    static = config.get("sphinx", {}).get("config", {}).get("html_static_path", [])
    return {
        "nb_execution_mode": "off",  # the stored outputs (execute.execute_notebooks: off)
        "hide_solutions": True,  # sphinx-exercise; nothing left to hide after stripping
        "live_links": False,  # book/_ext/live_links.py: this edition has no live copy
        # Relative to the source directory for Sphinx: the project's own folders.
        "html_static_path": [str(ROOT / p) for p in static],
        # What `jupyter-book build` sets itself (cli/main.py), with -n.
        "external_toc_path": (src_dir / "_toc.yml").as_posix(),
        "latex_individualpages": False,
        "nitpicky": True,
    }


def build(out: Path) -> int:
    from jupyter_book.sphinx import build_sphinx

    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    src_dir, html = out / "src", out / "html"
    removed = stage_sources(src_dir, config)
    print(f"student sources in {src_dir}: {sum(removed.values())} solutions removed "
          f"({', '.join(f'{Path(k).stem} {v}' for k, v in removed.items() if v)})", flush=True)
    if html.exists():
        shutil.rmtree(html)
    result = build_sphinx(
        src_dir, html, use_external_toc=True, noconfig=True, path_config=str(ROOT / "_config.yml"),
        confoverrides=student_overrides(config, src_dir), freshenv=True, warningiserror=True, keep_going=True,
        tags=["student"],  # the preface's {only} student / not student passages
    )
    if isinstance(result, Exception) or result:
        print(f"student edition: the build failed{f': {result}' if isinstance(result, Exception) else ''}. It "
              "uses the chapters' stored outputs: a missing glue key means a chapter changed since it was last "
              "run (make notebooks).", file=sys.stderr)
        return 1
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default="_build/student", type=Path, help="output folder (default: _build/student)")
    args = ap.parse_args(argv)
    start = time.perf_counter()
    status = build(args.out if args.out.is_absolute() else ROOT / args.out)
    if status == 0:
        print(f"student edition: {args.out / 'html' / 'index.html'} ({time.perf_counter() - start:.0f} s)")
    return status


if __name__ == "__main__":
    sys.exit(main())
