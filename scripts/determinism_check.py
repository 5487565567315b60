"""Re-execute chapters and diff their sanitised outputs against the stored ones.

The stored outputs of ``book/*.ipynb`` must not depend on the machine that wrote them. This script
runs each chapter afresh (nothing is written back) and compares every code cell's outputs after the
same sanitising nbval uses (``tests/book/nbval_sanitize.cfg`` and numbers to 5 significant digits,
``tests/book/nbval_numbers.py``). Cells tagged ``nbval-ignore-output`` are listed with their reason and
not compared. Exit status 1 if any compared output differs. Usage::

    python scripts/determinism_check.py [NOTEBOOK ...]      # default: book/*.ipynb

As a one-off diagnostic of BLAS dependence (never in CI), run it under another OpenBLAS kernel::

    OPENBLAS_CORETYPE=Haswell python scripts/determinism_check.py
"""

from __future__ import annotations

import copy
import difflib
import re
import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.book.nbval_numbers import round_numbers  # noqa: E402

IGNORE = "nbval-ignore-output"


def file_patterns() -> list[tuple[str, str]]:
    text = (ROOT / "tests" / "book" / "nbval_sanitize.cfg").read_text()
    return re.findall(r"^regex: (.*)$\n^replace: (.*)$", text, flags=re.MULTILINE)


def sanitise(text: str, patterns: list[tuple[str, str]]) -> str:
    for regex, replace in patterns:
        text = re.sub(regex, replace, text)
    return round_numbers(text)


def comparable(outputs: list, patterns: list[tuple[str, str]]) -> list[str]:
    """One text per output: stream text (merged by stream) or MIME type and sanitised data."""
    streams: dict[str, str] = {}
    out: list[str] = []
    for o in outputs:
        if o["output_type"] == "stream":
            streams[o["name"]] = streams.get(o["name"], "") + o["text"]
        elif "data" in o:
            for mime in sorted(o["data"]):
                value = o["data"][mime]
                value = value if isinstance(value, str) else repr(value)
                out.append(f"[{mime}] {sanitise(value, patterns)}")
        elif o["output_type"] == "error":
            out.append(f"[error] {o['ename']}: {o['evalue']}")
    return [f"[{name}] {sanitise(text, patterns)}" for name, text in sorted(streams.items())] + out


def check(path: Path, patterns: list[tuple[str, str]]) -> int:
    stored = nbformat.read(path, as_version=4)
    fresh = copy.deepcopy(stored)
    NotebookClient(fresh, timeout=600, record_timing=False,
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    n_diff = 0
    code = [(i, a, b) for i, (a, b) in enumerate(zip(stored.cells, fresh.cells)) if a.cell_type == "code"]
    for k, (i, a, b) in enumerate(code):
        if IGNORE in a.metadata.get("tags", []):
            reason = a.metadata.get("nbval-ignore-reason", "NO REASON GIVEN")
            print(f"  {path.name} code cell {k} (cell {i}): ignored -- {reason}")
            continue
        left, right = comparable(a.outputs, patterns), comparable(b.outputs, patterns)
        if left != right:
            n_diff += 1
            print(f"  {path.name} code cell {k} (cell {i}): DIFFERS")
            for line in difflib.unified_diff("\n".join(left).splitlines(), "\n".join(right).splitlines(),
                                             "stored", "fresh", lineterm="", n=0):
                print("    " + line[:300])
    return n_diff


def main(argv: list[str]) -> int:
    paths = [Path(a) for a in argv] or sorted((ROOT / "book").glob("*.ipynb"))
    patterns = file_patterns()
    total = 0
    for path in paths:
        print(f"{path}:", flush=True)
        total += check(path, patterns)
    print(f"{total} code cell(s) differ from the stored outputs in {len(paths)} notebook(s)")
    return 1 if total else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
