"""The student edition (``make book-student``) has the exercises and none of their solutions.

Checked on the built HTML, against the default book, whose rendered solutions are the reference:

* the default book has every solution of the sources;
* every exercise statement of the default book is in the student edition, page by page;
* no text of a solution is in any student page and no word that only the solutions use is in its
  search index; no solution directive or rendered solution is in any of its files (pages,
  JavaScript, ``_sources/`` copies); its notebook copies (the download buttons) have every code cell
  of the default copies except those of the solutions;
* the student edition has no live copy and links to none.

Both editions must be built from the same sources (``make test`` builds both). Paths:
``GEARLIB_STUDENT_HTML`` (default ``_build/student/html``) and ``GEARLIB_BOOK_HTML`` (default
``_build/html``), relative to the repository. A missing build fails the test, it never skips it.
"""

from __future__ import annotations

import json
import os
import re
from functools import lru_cache
from pathlib import Path

import pytest
from bs4 import BeautifulSoup

ROOT = Path(__file__).resolve().parents[2]


def _html_dir(variable: str, default: str) -> Path:
    path = Path(os.environ.get(variable, default))
    return path if path.is_absolute() else ROOT / path


STUDENT = _html_dir("GEARLIB_STUDENT_HTML", "_build/student/html")
DEFAULT = _html_dir("GEARLIB_BOOK_HTML", "_build/html")
#: Files whose text is checked: pages, scripts (the search index), the copies of the sources.
TEXT_SUFFIXES = {".html", ".js", ".ipynb", ".md", ".txt", ".json"}
#: A piece of a solution shorter than this is not specific enough to look for.
MIN_PIECE = 40
MIN_CODE_LINE = 25
_DIRECTIVE = re.compile(r"\{solution(?:-start|-end)?\}")


def _normal(text: str) -> str:
    return " ".join(text.split())


def _text(soup: BeautifulSoup) -> str:
    """The text of a page or element: its words, and its code blocks as written (no separator between
    the highlighting's spans)."""
    return _normal(soup.get_text(" ")) + "\n" + "\n".join(_normal(pre.get_text()) for pre in soup.select("pre"))


@lru_cache(maxsize=None)
def _soup(path: Path) -> BeautifulSoup:
    return BeautifulSoup(path.read_text(encoding="utf-8"), "html.parser")


def _pages(html: Path) -> dict[str, Path]:
    return {p.relative_to(html).as_posix(): p for p in sorted(html.glob("book/**/*.html"))}  # chapters and API pages


def _require(html: Path, how: str) -> None:
    assert (html / "index.html").is_file(), f"no built book in {html}: run `{how}` first"


@pytest.fixture(scope="module")
def student() -> Path:
    _require(STUDENT, "make book-student")
    return STUDENT


@pytest.fixture(scope="module")
def default() -> Path:
    _require(DEFAULT, "make build-book")
    return DEFAULT


@pytest.fixture(scope="module")
def solutions(default) -> dict[str, list]:
    """Page -> the solution elements of the default book."""
    return {name: _soup(p).select("div.solution") for name, p in _pages(default).items()}


@pytest.fixture(scope="module")
def rest_text(default) -> str:
    """All the default book's page text outside the solutions (what is not specific to them)."""
    texts = []
    for p in _pages(default).values():
        soup = BeautifulSoup(p.read_text(encoding="utf-8"), "html.parser")
        for div in soup.select("div.solution"):
            div.decompose()
        texts.append(_text(soup))
    return "\n".join(texts)


@pytest.fixture(scope="module")
def pieces(solutions, rest_text) -> tuple[list[str], list[str]]:
    """(prose, code lines) found only in solutions: paragraphs, list items, and lines of code and output."""
    prose, code = [], []
    for name, divs in solutions.items():
        for div in divs:
            found = 0
            for el in div.select("section p, section li"):
                text = _normal(el.get_text(" "))
                if len(text) >= MIN_PIECE and text not in rest_text:
                    prose.append(text)
                    found += 1
            for pre in div.select("pre"):
                for line in pre.get_text().splitlines():
                    line = line.strip()
                    if len(line) >= MIN_CODE_LINE and _normal(line) not in rest_text:
                        code.append(line)
                        found += 1
            assert found, f"{name}: nothing specific to look for in solution {div.get('id')}"
    return prose, code


def _source_solution_count() -> int:
    """Solution directives in the book's sources ({solution} and {solution-start} openings)."""
    n = 0
    for path in sorted((ROOT / "book").glob("*.ipynb")) + sorted((ROOT / "book").glob("*.md")):
        if path.suffix == ".ipynb":
            cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
            text = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
        else:
            text = path.read_text(encoding="utf-8")
        n += len(re.findall(r"^[ \t]*(?:`{3,}|:{3,})\{solution(?:-start)?\}", text, flags=re.M))
    return n


def _search_terms(html: Path) -> set[str]:
    text = (html / "searchindex.js").read_text(encoding="utf-8")
    index = json.loads(text[text.index("(") + 1: text.rindex(")")])
    return set(index["terms"]) | set(index.get("titleterms", {}))


def _stems(text: str) -> set[str]:
    from sphinx.search.en import SearchEnglish

    stem = SearchEnglish({}).stem
    return {stem(w) for w in re.findall(r"[A-Za-z]{4,}", text.lower())}


# --- the default book keeps the solutions --------------------------------------------------------
def test_the_default_book_has_every_solution(solutions):
    n_html = sum(len(divs) for divs in solutions.values())
    n_src = _source_solution_count()
    assert n_src > 0 and n_html == n_src, f"{n_html} solutions in {DEFAULT}, {n_src} in the sources"
    for name, divs in solutions.items():
        for div in divs:
            assert len(_normal(div.select_one("section").get_text(" "))) > MIN_PIECE, (name, div.get("id"))


# --- the student edition -------------------------------------------------------------------------
def test_same_pages_and_every_exercise_statement(student, default):
    pages, reference = _pages(student), _pages(default)
    assert set(pages) == set(reference)
    n = 0
    for name, path in reference.items():
        want = [_normal(d.get_text(" ")) for d in _soup(path).select("div.exercise")]
        got = [_normal(d.get_text(" ")) for d in _soup(pages[name]).select("div.exercise")]
        assert got == want, name
        n += len(want)
    assert n == _source_solution_count()  # one solution per exercise in this book


def test_no_solution_in_the_pages(student, pieces):
    prose, code = pieces
    for name, path in _pages(student).items():
        soup = _soup(path)
        assert soup.select("div.solution") == [], name
        text = _text(soup)
        leaked = [p for p in prose + code if _normal(p) in text]
        assert leaked == [], f"{name}: {leaked[:3]}"


def test_no_solution_in_any_file(student, pieces):
    _, code = pieces
    # Code lines as they appear in a page, and JSON-escaped as in the search index.
    needles = {line for line in code} | {json.dumps(line)[1:-1] for line in code}
    checked = 0
    for path in sorted(student.rglob("*")):
        if not path.is_file() or path.suffix not in TEXT_SUFFIXES:
            continue
        text = path.read_text(encoding="utf-8", errors="replace")
        rel = path.relative_to(student).as_posix()
        assert not _DIRECTIVE.search(text), f"{rel}: a solution directive"
        assert 'class="solution' not in text, f"{rel}: a rendered solution"
        if path.suffix in (".html", ".js"):  # the notebook copies: test_sources_... below
            leaked = [n for n in needles if n in text]
            assert leaked == [], f"{rel}: {leaked[:3]}"
        checked += 1
    assert checked > 20


def _code(source: str | list[str]) -> str:
    text = "".join(source) if isinstance(source, list) else source
    return "\n".join(line.rstrip() for line in text.strip("\n").splitlines())


def _shown_code(cell: dict) -> bool:
    return cell["cell_type"] == "code" and "remove-cell" not in cell.get("metadata", {}).get("tags", [])


def test_sources_are_the_chapters_without_their_solution_cells(student, default, solutions):
    # The download buttons give _sources/book/*.ipynb: the student copy of a chapter must hold the
    # code cells of the default copy except those the default book shows inside a solution.
    n = 0
    for copy in sorted((default / "_sources" / "book").glob("*.ipynb")):
        page = f"book/{copy.stem}.html"
        in_solutions = {_code(pre.get_text()) for div in solutions.get(page, [])
                        for pre in div.select("div.cell_input pre")}
        cells = json.loads(copy.read_text(encoding="utf-8"))["cells"]
        # Hidden cells (remove-cell: the glue bookkeeping) are not on any page; one inside a solution
        # goes with it, so only the cells a reader sees are compared.
        want = [_code(c["source"]) for c in cells if _shown_code(c) and _code(c["source"]) not in in_solutions]
        mine = json.loads((student / "_sources" / "book" / copy.name).read_text(encoding="utf-8"))["cells"]
        got = [_code(c["source"]) for c in mine if _shown_code(c)]
        assert got == want, copy.name
        n += len(in_solutions)
    assert n > 0  # some solutions have code cells: the check removes something


def test_no_solution_word_in_the_search_index(student, default, solutions, rest_text):
    solution_text = " ".join(_normal(d.get_text(" ")) for divs in solutions.values() for d in divs)
    only_in_solutions = _stems(solution_text) - _stems(rest_text)
    indexed = only_in_solutions & _search_terms(default)
    assert len(indexed) >= 10, sorted(indexed)  # the default index has them: the check can see them
    assert indexed & _search_terms(student) == set()


def test_no_live_copy_and_no_link_to_one(student):
    # book/_ext/live_links.py with live_links = False: no banner, no link into lite/, and the widgets'
    # note in its static wording (prose that mentions the live version is the text's business).
    assert not (student / "lite").exists()
    notes = []
    for name, path in _pages(student).items():
        soup = _soup(path)
        assert soup.select("div.live-link") == [], name
        assert [a["href"] for a in soup.select("a[href]") if "lite/" in a["href"]] == [], name
        notes += [_normal(p.get_text(" ")) for p in soup.select("p.widget-note")]
    assert notes and all("live" not in n for n in notes), notes


def test_the_student_preface_does_not_send_readers_to_the_solutions(student, default):
    def text(root):
        return " ".join(_soup(_pages(root)["book/preface.html"]).get_text(" ").split())

    assert "opening its solution" in text(default) and "open the solution afterwards" in text(default)
    s = text(student)
    assert "opening its solution" not in s and "open the solution" not in s and "This is the student edition" in s
