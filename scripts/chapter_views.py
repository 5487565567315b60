"""Render the book's chapters as notebooks that read right in plain JupyterLab and in JupyterLite.

The chapters (``book/*.ipynb``) are written for Jupyter Book: numbers reach the prose through
``{glue:text}`` roles, figures through ``{glue:figure}`` blocks, and the text uses MyST directives
(admonitions, exercises, solutions), numbered equations and cross-references. JupyterLab shows all of
that as raw markup. This script turns each stored, executed chapter into a *view*: the same cells and
outputs, with the markdown rendered to what any Jupyter front end displays --

* ``{glue:text}`name:fmt``` -> the glued value, formatted (the value stored by the last execution);
* ``{glue:figure}`` -> the glued PNG as a cell attachment with its numbered caption;
* admonitions -> quoted blocks; exercises -> numbered headings; solutions -> collapsed headings;
* ``$$ ... $$ (label)`` -> ``\\tag{N.k}``; ``{eq}``, ``{numref}``, ``{doc}``, ``{ref}``, ``{cite}``
  -> the number, title or author-year text the built book shows; ``{py:obj}`` (a link into the API
  reference) -> the name as inline code;

and the ``glue`` bookkeeping (its calls and its outputs, which no front end renders) removed, so
that a reader who re-runs a view needs nothing but ``gearlib``. The chapter sources stay
the one source; views are build products (``make lab`` opens them, the live site serves them).
Usage::

    python scripts/chapter_views.py OUT_DIR            # every chapter of _toc.yml
"""

from __future__ import annotations

import ast
import copy
import html
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
from math_text import plain_math  # noqa: E402  (the book's pages read math out the same way)
RECORD = "application/papermill.record/"
COLLAPSED = "jp-MarkdownHeadingCollapsed"  # JupyterLab's cell metadata for a folded heading
_SPLIT = "\x00SPLIT\x00"  # marks where a rendered markdown cell is cut (before a solution heading)

_FENCE_OPEN = re.compile(r"^(`{3,})\{([\w:-]+)\}[ \t]*(.*)$")
_ROLE = re.compile(r"\{([\w:-]+)\}`([^`]*)`")
_EQUATION = re.compile(r"\$\$\n(.*?)\n\$\$[ \t]*\(([\w:-]+)\)", re.S)
_TARGET = re.compile(r"^\(([\w:-]+)\)=[ \t]*\n", re.M)


def chapters() -> list[Path]:
    """The numbered chapter notebooks, in the order of _toc.yml (chapter k is the k-th)."""
    files = re.findall(r"^\s*-\s*file:\s*(\S+)\s*$", (ROOT / "_toc.yml").read_text(), flags=re.M)
    return [ROOT / f"{f}.ipynb" for f in files if (ROOT / f"{f}.ipynb").exists()]


@dataclass
class Numbering:
    """What cross-references resolve to across the book: label -> text."""

    figures: dict[str, str] = field(default_factory=dict)
    equations: dict[str, str] = field(default_factory=dict)
    exercises: dict[str, str] = field(default_factory=dict)
    sections: dict[str, str] = field(default_factory=dict)
    titles: dict[str, str] = field(default_factory=dict)


def number_book(paths: list[Path]) -> Numbering:
    """Chapter k's figures are Fig. k.1, k.2, ..., its labelled equations (k.1), ... and its exercises
    Exercise k.1, ... in order of appearance, as Sphinx numbers them (numbered toc, numfig)."""
    out = Numbering()
    for k, path in enumerate(paths, start=1):
        nb = nbformat.read(path, as_version=4)
        text = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
        title = re.search(r"^# (.+)$", text, flags=re.M)
        out.titles[path.stem] = title.group(1).strip() if title else path.stem
        for i, label in enumerate(re.findall(r"^`{3,}\{glue:figure\}[^\n]*\n:name:\s*(\S+)", text, flags=re.M), 1):
            out.figures[label] = f"Fig. {k}.{i}"
        for i, label in enumerate(re.findall(r"\$\$[ \t]*\(([\w:-]+)\)", text), 1):
            out.equations[label] = f"({k}.{i})"
        for i, label in enumerate(re.findall(r"^`{3,}\{exercise\}[^\n]*\n:label:\s*(\S+)", text, flags=re.M), 1):
            out.exercises[label] = f"Exercise {k}.{i}"
        for label, heading in re.findall(r"^\(([\w:-]+)\)=[ \t]*\n#+ (.+)$", text, flags=re.M):
            out.sections[label] = heading.strip()
    return out


def bibliography(path: Path = ROOT / "book" / "references.bib") -> dict[str, tuple[str, str]]:
    """key -> (authors as cited, year) from the BibTeX file (author-year style)."""
    out = {}
    for key, body in re.findall(r"@\w+\{([^,]+),(.*?)\n\}", path.read_text(), flags=re.S):
        author = re.search(r"author\s*=\s*[{\"](.+?)[}\"],?\s*\n", body, flags=re.S)
        year = re.search(r"year\s*=\s*[{\"]?(\d{4})", body)
        names = [a.strip() for a in (author.group(1) if author else key).replace("\n", " ").split(" and ")]
        surnames = [n.split(",")[0].strip().strip("{}") if "," in n else n.split()[-1].strip("{}") for n in names]
        cited = surnames[0] if len(surnames) == 1 else (
            f"{surnames[0]} and {surnames[1]}" if len(surnames) == 2 else f"{surnames[0]} et al.")
        out[key.strip()] = (cited, year.group(1) if year else "n.d.")
    return out


def glued_values(nb: nbformat.NotebookNode) -> tuple[dict[str, object], dict[str, str]]:
    """Values (from their stored text) and PNGs (base64) that the chapter glued, by name."""
    values, images = {}, {}
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            name = o.get("metadata", {}).get("scrapbook", {}).get("name")
            if name is None:
                continue
            data = o.get("data", {})
            if RECORD + "image/png" in data:
                images[name] = data[RECORD + "image/png"]
            elif RECORD + "text/plain" in data:
                text = data[RECORD + "text/plain"]
                try:
                    values[name] = ast.literal_eval(text)
                except (ValueError, SyntaxError):
                    values[name] = text
    return values, images


def glued_widths(nb: nbformat.NotebookNode) -> dict[str, int]:
    """The width (CSS px) each glued PNG is shown at, where its output says (a 2x "retina" PNG is
    shown at half its pixel width), by name."""
    widths = {}
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            meta = o.get("metadata", {})
            name = meta.get("scrapbook", {}).get("name")
            width = meta.get("image/png", {}).get("width")
            if name is not None and width is not None:
                widths[name] = int(width)
    return widths


@dataclass
class _Context:
    numbering: Numbering
    bib: dict[str, tuple[str, str]]
    values: dict[str, object]
    images: dict[str, str]
    chapter: str
    attachments: dict[str, dict[str, str]] = field(default_factory=dict)
    widths: dict[str, int] = field(default_factory=dict)


def _role(ctx: _Context, name: str, content: str) -> str:
    n = ctx.numbering
    if name == "glue:text":
        key, _, fmt = content.partition(":")
        if key not in ctx.values:
            raise KeyError(f"{ctx.chapter}: {{glue:text}}`{content}` has no stored value (re-execute the chapter)")
        return format(ctx.values[key], fmt)
    if name == "eq":
        return n.equations[content]
    if name == "numref":
        text, label = _explicit(content)
        number = n.figures.get(label) or n.exercises.get(label) or n.equations[label]
        return text.replace("%s", number.split(" ")[-1]) if text else number
    if name == "doc":
        text, target = _explicit(content)
        return f"[{text or n.titles.get(target, target)}]({target}.ipynb)"
    if name == "ref":
        text, label = _explicit(content)
        return text or n.sections.get(label, label)
    if name.startswith("py:"):  # a link into the API reference: in a notebook, the name as code
        text, target = _explicit(content)
        return f"`{text or target.lstrip('~')}`"
    if name in ("cite", "cite:p", "cite:t"):
        keys = [k.strip() for k in content.split(",")]
        if name == "cite:t":
            return "; ".join(f"{ctx.bib[k][0]} ({ctx.bib[k][1]})" for k in keys)
        return "(" + "; ".join(f"{ctx.bib[k][0]}, {ctx.bib[k][1]}" for k in keys) + ")"
    return f"{{{name}}}`{content}`"


def _explicit(content: str) -> tuple[str, str]:
    """``text <target>`` -> (text, target); ``target`` -> ("", target)."""
    m = re.match(r"^(.*?)\s*<([^>]+)>$", content)
    return (m.group(1), m.group(2)) if m else ("", content)


def _directive(ctx: _Context, name: str, argument: str, options: dict[str, str], body: str) -> str:
    body = render_text(ctx, body)
    if name == "admonition":
        # JupyterLab styles Bootstrap's alert boxes; the blank lines let the markdown inside render.
        kind = "alert-info" if "goal" in argument.lower() else "alert-warning"
        return f'<div class="alert alert-block {kind}">\n\n**{argument}**\n\n{body}\n\n</div>\n'

    if name == "glue:figure":
        label = options.get("name", argument)
        if argument not in ctx.images:
            raise KeyError(f"{ctx.chapter}: {{glue:figure}} {argument} has no stored image (re-execute the chapter)")
        ctx.attachments[f"{argument}.png"] = {"image/png": ctx.images[argument]}
        number = ctx.numbering.figures.get(label, "Figure")
        alt = html.escape(f"{number}: {_alt_text(body) or argument}", quote=True)
        width = f' width="{ctx.widths[argument]}"' if argument in ctx.widths else ""
        return (f'<p align="center"><img src="attachment:{argument}.png"{width} alt="{alt}"/></p>\n\n'
                f"*{number}.* {body}")
    if name == "exercise":
        return f"#### {ctx.numbering.exercises.get(options.get('label', ''), 'Exercise')}\n\n{body}"
    if name in ("solution", "solution-start"):
        title = f"Solution to {ctx.numbering.exercises.get(argument, 'the exercise')}"
        return f"{_SPLIT}#### {title}\n\n{body}".rstrip()
    if name == "solution-end":
        return ""
    return body


def _alt_text(caption: str, limit: int = 160) -> str:
    """The caption as plain text (math read out as the book's pages do, no markup), cut at a word
    near ``limit`` characters."""
    with_math = re.sub(r"\$([^$]*)\$", lambda m: "\x01" + plain_math(m.group(1)) + "\x01", caption)
    # markup outside the math goes; inside it, _ and ^ are sub- and superscripts and stay
    parts = with_math.split("\x01")
    plain = " ".join("".join(p if i % 2 else re.sub(r"[*_`\[\]]", "", p) for i, p in enumerate(parts)).split())
    return plain if len(plain) <= limit else plain[:limit].rsplit(" ", 1)[0] + " ..."


def render_text(ctx: _Context, text: str) -> str:
    """One markdown source rendered: directives, numbered equations, targets, then roles."""
    lines, out, i = text.split("\n"), [], 0
    while i < len(lines):
        m = _FENCE_OPEN.match(lines[i])
        if not m:
            out.append(lines[i])
            i += 1
            continue
        fence, name, argument = m.group(1), m.group(2), m.group(3).strip()
        j = i + 1
        options = {}
        while j < len(lines) and re.match(r"^:[\w-]+:", lines[j]):
            key, _, value = lines[j][1:].partition(":")
            options[key] = value.strip()
            j += 1
        start = j
        while j < len(lines) and lines[j].strip() != fence:
            j += 1
        out.append(_directive(ctx, name, argument, options, "\n".join(lines[start:j]).strip("\n")))
        i = j + 1
    text = "\n".join(out)
    text = _EQUATION.sub(lambda m: f"$$\n{m.group(1)} \\tag{{{ctx.numbering.equations[m.group(2)][1:-1]}}}\n$$", text)
    text = _TARGET.sub("", text)
    return _ROLE.sub(lambda m: _role(ctx, m.group(1), m.group(2)), text)


def _markdown_cells(source: str, attachments: dict[str, dict[str, str]]) -> list[nbformat.NotebookNode]:
    cells = []
    for k, part in enumerate(source.split(_SPLIT)):
        if k > 0 or part.strip():
            cell = nbformat.v4.new_markdown_cell(part.strip("\n"))
            if k > 0:  # a solution: its heading starts the part, folded until the reader opens it
                cell.metadata[COLLAPSED] = True
            cells.append(cell)
    if attachments and cells:
        cells[0]["attachments"] = attachments
    return cells


def _is_glue(node: ast.stmt) -> bool:
    return (isinstance(node, ast.Expr) and isinstance(node.value, ast.Call)
            and isinstance(node.value.func, ast.Name) and node.value.func.id == "glue")


def _glued_figure(node: ast.stmt, figures: set[str]) -> ast.expr | None:
    """The figure expression of ``glue("name", fig, ...)`` when ``name`` is a glued figure."""
    if _is_glue(node) and len(node.value.args) >= 2:
        name = node.value.args[0]
        if isinstance(name, ast.Constant) and name.value in figures:
            return node.value.args[1]
    return None


def _is_bookkeeping(node: ast.stmt) -> bool:
    """A ``glue(...)`` call, the import of ``glue``, or a loop/branch/with made only of those."""
    if _is_glue(node):
        return True
    if isinstance(node, ast.ImportFrom):
        return node.module == "myst_nb" and [a.name for a in node.names] == ["glue"]
    if isinstance(node, (ast.For, ast.While, ast.If, ast.With)) and not getattr(node, "orelse", []):
        return all(_is_bookkeeping(n) for n in node.body)
    return False


def strip_bookkeeping(source: str, figures: set[str] = frozenset()) -> str:
    """``source`` without its glue bookkeeping (the book's way of handing numbers to the prose).

    Lines are removed, not re-printed, so comments and layout of the physics stay as written. A glued
    figure (``figures``: the names of the chapter's glued figures) becomes ``display(fig)``, so that a
    reader who re-runs the chapter with other parameters sees the figure they made under the cell.
    """
    if "glue" not in source:
        return source
    lines = source.rstrip("\n").split("\n")
    drop: set[int] = set()
    shown: dict[int, str] = {}

    def visit(body: list[ast.stmt]) -> None:
        for node in body:
            figure = _glued_figure(node, figures)
            if figure is not None:
                drop.update(range(node.lineno - 1, node.end_lineno))
                indent = lines[node.lineno - 1][: node.col_offset]
                shown[node.lineno - 1] = f"{indent}display({ast.unparse(figure)})"
            elif _is_bookkeeping(node) and not any(_glued_figure(n, figures) is not None for n in ast.walk(node)):
                drop.update(range(node.lineno - 1, node.end_lineno))
            else:
                for child in ("body", "orelse", "finalbody"):
                    visit(getattr(node, child, []) or [])
                for handler in getattr(node, "handlers", []):
                    visit(handler.body)

    # IPython turns magics (%matplotlib inline) into Python, one line for one line.
    from IPython.core.inputtransformer2 import TransformerManager

    python = TransformerManager().transform_cell(source).rstrip("\n")
    if len(python.split("\n")) != len(lines):
        raise ValueError(f"cannot map the lines of this cell back after IPython's transform:\n{source}")
    visit(ast.parse(python).body)
    kept = [shown.get(i, line) for i, line in enumerate(lines) if i not in drop or i in shown]
    return "\n".join(kept).strip("\n")


def view(path: Path, numbering: Numbering, bib: dict[str, tuple[str, str]]) -> nbformat.NotebookNode:
    """The view of one stored chapter (see the module docstring)."""
    nb = nbformat.read(path, as_version=4)
    values, images = glued_values(nb)
    out = copy.deepcopy(nb)
    out.cells = []
    for cell in nb.cells:
        tags = cell.metadata.get("tags", [])
        if "remove-cell" in tags and cell.cell_type != "code":
            continue
        if cell.cell_type == "markdown":
            ctx = _Context(numbering, bib, values, images, path.stem, widths=glued_widths(nb))
            out.cells.extend(_markdown_cells(render_text(ctx, cell.source), ctx.attachments))
            continue
        c = copy.deepcopy(cell)
        if c.cell_type == "code":
            c.source = strip_bookkeeping(c.source, set(images))
            c.outputs = [_widget_placeholder(o) if WIDGET in o.get("data", {}) else o for o in c.outputs
                         if not any(k.startswith(RECORD) for k in o.get("data", {}))]
            if not c.source.strip() and not c.outputs:
                continue
            # A removed cell may still define what later cells use: it stays, folded away.
            if {"remove-input", "hide-input", "remove-cell"} & set(tags):
                c.metadata.setdefault("jupyter", {})["source_hidden"] = True
        out.cells.append(c)
    out.cells[1:1] = _opening_cells(path.stem)  # after the title cell
    for i, cell in enumerate(out.cells):
        cell["id"] = f"{path.stem}-view-{i:03d}"
    return out


WIDGET = "application/vnd.jupyter.widget-view+json"
#: What a stored widget output becomes: the live widget appears only when its cell runs (the stored
#: one has no kernel behind it, and an untrusted copy would show its raw repr, "VBox(children=...").
WIDGET_PLACEHOLDER = ("*An interactive widget: run this cell (or Run ▸ Run All Cells) to get its "
                      "sliders and figure. After a kernel restart, run it again.*")


def _widget_placeholder(output: nbformat.NotebookNode) -> nbformat.NotebookNode:
    return nbformat.v4.new_output("display_data", data={"text/markdown": WIDGET_PLACEHOLDER,
                                                        "text/plain": WIDGET_PLACEHOLDER})


#: The hidden first code cell of every view: Matplotlib's one-time font-cache message (a warning on
#: stderr, shown as a red box as the first output of every live chapter) is not for the reader; in
#: the live version, a link back to the chapter's page of the book (its address is known only in the
#: browser: the live site is served beside the book, at .../lite/).
SETUP_SOURCE = ("# Setup of this copy of the chapter, nothing of the model: keep Matplotlib's one-time\n"
                "# \"building the font cache\" message out of the outputs; live, a link back to the book.\n"
                "import logging\n"
                "import sys\n\n"
                "logging.getLogger(\"matplotlib.font_manager\").setLevel(logging.ERROR)\n"
                "if sys.platform == \"emscripten\":  # in the browser (JupyterLite)\n"
                "    import js\n"
                "    from IPython.display import HTML, display\n\n"
                "    book = str(js.location.href).split(\"/lite/\")[0]\n"
                "    display(HTML(f'<a href=\"{book}/book/{CHAPTER}.html\">Back to this chapter in the book</a>'))")
#: The first markdown cell of every view: where its numbers come from, what to run, how to get back.
OPENING_NOTE = (
    '<div class="alert alert-block alert-success">\n\n'
    "**Using this copy of the chapter.** Run everything first: *Run ▸ Run All Cells*. "
    "The numbers and figures in the text were computed when the book was built, with the Table 1 "
    "defaults (`p = GearParameters()`); change a parameter in a code cell and run it, and your result "
    "appears under the cell (the text keeps the book's values). A cell uses what the cells above it "
    "defined: after a kernel restart, run those first (*Run ▸ Run All Above Selected Cell*). "
    "Your edits are kept (in this browser, or in `workspace/` with `make lab`). Live, the first cell "
    "links back to this chapter in the book (so does your browser's *Back* button), whose page has a "
    "link to start over from the original.\n\n</div>"
)


def _opening_cells(chapter: str) -> list[nbformat.NotebookNode]:
    setup = nbformat.v4.new_code_cell(SETUP_SOURCE.replace("{CHAPTER}", chapter))
    setup.metadata["jupyter"] = {"source_hidden": True}
    setup.metadata["tags"] = ["view-setup"]
    return [nbformat.v4.new_markdown_cell(OPENING_NOTE), setup]


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    dest = Path(argv[0])
    dest.mkdir(parents=True, exist_ok=True)
    paths = chapters()
    numbering, bib = number_book(paths), bibliography()
    for path in paths:
        nbformat.write(view(path, numbering, bib), dest / path.name)
        print(f"{path.name} -> {dest / path.name}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
