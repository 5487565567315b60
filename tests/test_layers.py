"""Dependencies by layer: the core imports without plotting libraries, and no module imports in a cycle."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "gearlib"

# Makes matplotlib and ipywidgets unimportable, then runs the code.
_WITHOUT_PLOTTING = """
import sys
class Block:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("matplotlib", "ipywidgets"):
            raise ImportError(f"blocked: {name}")
        return None
sys.meta_path.insert(0, Block())
"""


def _run(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", _WITHOUT_PLOTTING + code], capture_output=True, text=True)


def test_core_and_studies_run_without_matplotlib_and_ipywidgets():
    out = _run(
        "from gearlib import GearParameters, friction_comparison, modal_analysis, friction_power\n"
        "from gearlib.studies.scorecard import score_rows\n"
        "p = GearParameters()\n"
        "print(len(modal_analysis(p).modes), round(friction_comparison(p).ratio('y_p'), 3), len(score_rows(p)))\n"
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split()[0] == "5"


@pytest.mark.parametrize(("module", "extra"), [("gearlib.figures.response", "figures"), ("gearlib.widgets.modes", "widgets")])
def test_presentation_layers_name_their_extra_when_it_is_missing(module, extra):
    out = _run(f"import {module}\n")
    assert out.returncode != 0
    assert f"gearlib[{extra}]" in out.stderr


def _imports() -> dict[str, set[str]]:
    """Module -> gearlib modules it imports (relative imports, also those inside functions)."""
    modules = {}
    for f in PACKAGE.rglob("*.py"):
        parts = f.relative_to(PACKAGE.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        modules[name] = f
    edges = {m: set() for m in modules}
    for m, f in modules.items():
        package = m if f.name == "__init__.py" else m.rsplit(".", 1)[0]
        for node in ast.walk(ast.parse(f.read_text())):
            if isinstance(node, ast.ImportFrom) and node.level > 0:
                base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
                for t in [target] + [f"{target}.{a.name}" for a in node.names]:
                    if t in modules and t != m:
                        edges[m].add(t)
    return edges


def test_no_import_cycles():
    edges = _imports()

    def reachable(start: str) -> set[str]:
        seen, todo = set(), [start]
        while todo:
            for n in edges[todo.pop()]:
                if n not in seen:
                    seen.add(n)
                    todo.append(n)
        return seen

    # The package __init__ re-exports (and lazily loads) everything; leave it out.
    edges = {m: {t for t in ts if t != "gearlib"} for m, ts in edges.items()}
    cycles = [(a, b) for a in edges for b in edges[a] if a != "gearlib" and a in reachable(b)]
    assert cycles == []


def _layer_of_module(module: str, layer_of: dict[str, int]) -> int:
    """A module's layer is its top-level folder (or top-level module) under gearlib."""
    return layer_of[module.removeprefix("gearlib.").split(".")[0]]


def test_the_folders_are_the_layer_map():
    """Every top-level folder and module of the package is one entry of gearlib.LAYERS, and back."""
    import gearlib

    on_disk = {f.stem for f in PACKAGE.glob("*.py") if f.name != "__init__.py"}
    on_disk |= {d.name for d in PACKAGE.iterdir() if (d / "__init__.py").is_file()}
    assert on_disk == {name for layer in gearlib.LAYERS for name in layer}


def test_the_core_never_imports_the_presentation_layers():
    edges = _imports()
    presentation = ("gearlib.figures", "gearlib.widgets", "gearlib.course_kit", "gearlib.__main__")
    core = [m for m in edges if not m.startswith(presentation)]
    offenders = {m: sorted(t for t in edges[m] if t.startswith(presentation)) for m in core}
    assert {m: t for m, t in offenders.items() if t} == {}
    figures = [m for m in edges if m.startswith("gearlib.figures")]
    assert {m: sorted(t for t in edges[m] if t.startswith(("gearlib.widgets", "gearlib.course_kit"))) for m in figures
            if any(t.startswith(("gearlib.widgets", "gearlib.course_kit")) for t in edges[m])} == {}


def test_every_import_goes_down_the_layer_map():
    """A module imports from its own folder or a lower one: never up (e.g. no solver imports a study)."""
    import gearlib

    layer_of = {name: i for i, layer in enumerate(gearlib.LAYERS) for name in layer}
    edges = _imports()
    modules = [m for m in edges if m != "gearlib"]
    upward = sorted((m, t) for m in modules for t in edges[m]
                    if t != "gearlib" and _layer_of_module(t, layer_of) > _layer_of_module(m, layer_of))
    assert upward == []


def test_the_layer_test_sees_an_upward_import():
    """The import graph is read from the source: a solver importing a study would be an upward edge."""
    import gearlib

    layer_of = {name: i for i, layer in enumerate(gearlib.LAYERS) for name in layer}
    assert _layer_of_module("gearlib.studies.sweep", layer_of) > _layer_of_module("gearlib.solvers.periodic", layer_of)
    edges = _imports()
    assert "gearlib.model.system" in edges["gearlib.solvers.periodic"]
    assert "gearlib.solvers.periodic" in edges["gearlib.studies.sweep"]
