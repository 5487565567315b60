"""The front door: chapters and scripts import from gearlib, gearlib.figures and gearlib.widgets only,
and each of the three exports exactly what its modules define, lazily."""

import ast
import importlib
import json
import re
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

import gearlib
import gearlib.figures
import gearlib.widgets

ROOT = Path(__file__).resolve().parents[1]
DOORS = ("gearlib", "gearlib.figures", "gearlib.widgets")

#: Public names of the core's modules that the front door leaves out, with why.
NOT_EXPORTED = {
    "gearlib.model.codegen": "the derivation's code generator: a build tool (make derived), not a model name",
    "gearlib.model.geometry.PRINTED_CONTACT_RATIO": "the paper's number: exported from gearlib.paper",
    "gearlib.studies.scorecard.PAPER": "re-export of gearlib.paper.PAPER",
    "gearlib.studies.scorecard.FIGURES": "the scorecard's internal table of figure rows",
    "gearlib.studies.scorecard.structurally_zero_dofs": "a helper of the scorecard's verdicts",
    "gearlib.model.revolution_mesh.ONE_SIDED_OFFSET": "a numerical setting of the revolution solver",
    "gearlib.model.revolution_mesh.MIN_PIECE": "a numerical setting of the revolution mesh",
    "gearlib.solvers.response.DofAccess": "the results' mixin: the accessors are the results' methods",
    "gearlib.solvers.period_maps.ClassMaps": "a step of the revolution solvers (one class's period maps)",
    "gearlib.solvers.period_maps.SolverSettings": "the revolution solvers' quadrature settings, as one key",
    "gearlib.solvers.period_maps.class_maps": "a step of the revolution solvers",
    "gearlib.solvers.period_maps.check_settings": "a step of the revolution solvers",
    "gearlib.solvers.period_maps.magnus_propagators": "a step of the revolution solvers",
    "gearlib.solvers.period_maps.DEFAULT_MESH_HARMONICS": "a numerical setting of the revolution solver",
    "gearlib.solvers.modal.RESONANCE_TOLERANCE": "a numerical setting of the frequency response",
    "gearlib.solvers.modal.excited_states": "a step of the frequency response",
    "gearlib.studies.modal_studies.UNDAMPED_RATIO": "a numerical setting of the mean-system study",
    "gearlib.studies.modal_studies.positive_stiffnesses": "input validation of the bearing scans",
    "gearlib.studies.identification.EXACT_RESIDUAL": "a numerical setting of the identification",
}


def _module_all(name: str) -> tuple[str, ...]:
    return tuple(importlib.import_module(name).__all__)


@pytest.mark.parametrize("package", DOORS)
def test_every_exported_name_is_defined_where_the_table_says(package):
    door = importlib.import_module(package)
    for module, names in door.EXPORTS.items():
        mod = importlib.import_module(module if module.startswith(".") else f".{module}", package)
        for name in names:
            assert name in mod.__all__, f"{package}: {name} is not in {mod.__name__}.__all__"
            assert getattr(door, name) is getattr(mod, name)


def test_the_core_front_door_covers_every_public_name():
    exported = {(importlib.import_module(m, "gearlib").__name__, n) for m, ns in gearlib.EXPORTS.items() for n in ns}
    missing = []
    for folder in ("model", "solvers", "studies"):
        for f in sorted((ROOT / "gearlib" / folder).glob("*.py")):
            if f.name.startswith("_"):
                continue
            name = f"gearlib.{folder}.{f.stem}"
            if name in NOT_EXPORTED:
                continue
            for n in _module_all(name):
                if (name, n) not in exported and f"{name}.{n}" not in NOT_EXPORTED:
                    missing.append(f"{name}.{n}")
    assert missing == []


@pytest.mark.parametrize("package", ["gearlib.figures", "gearlib.widgets"])
def test_the_presentation_doors_export_every_module_whole(package):
    door = importlib.import_module(package)
    folder = ROOT / Path(*package.split("."))
    modules = {f.stem for f in folder.glob("*.py") if not f.name.startswith("_")}
    assert set(door.EXPORTS) == modules
    for m in modules:
        assert door.EXPORTS[m] == _module_all(f"{package}.{m}")


def test_an_unknown_name_is_an_attribute_error_that_names_the_package():
    with pytest.raises(AttributeError, match="gearlib.figures.*no_such_figure"):
        gearlib.figures.no_such_figure  # noqa: B018
    assert "periodic_steady_state" in dir(gearlib)


def test_import_gearlib_is_light():
    code = ("import sys, gearlib; from gearlib import GearParameters; GearParameters(); "
            "print(sorted(m for m in ('scipy', 'sympy', 'matplotlib', 'ipywidgets', 'gearlib.solvers.periodic') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_an_old_module_path_warns_and_is_the_module_at_its_new_home():
    sys.modules.pop("gearlib.periodic", None)
    with pytest.warns(DeprecationWarning, match="gearlib.periodic moved to gearlib.solvers.periodic"):
        old = importlib.import_module("gearlib.periodic")
    assert old is importlib.import_module("gearlib.solvers.periodic")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        from gearlib.studies import friction_comparison  # the old module's names, found in the new package
    assert friction_comparison is gearlib.friction_comparison


@pytest.mark.parametrize("old", sorted(__import__("gearlib._moved", fromlist=["MOVED"]).MOVED))
def test_every_old_module_path_warns_naming_its_new_home_and_keeps_its_names(old):
    from gearlib._moved import MOVED, MOVED_NAMES

    new = MOVED[old]
    sys.modules.pop(old, None)
    with pytest.warns(DeprecationWarning, match=f"{old} moved to {new} "):
        module = importlib.import_module(old)
    home = importlib.import_module(new)
    for name in getattr(home, "__all__", ()):
        assert getattr(module, name) is getattr(home, name), (old, name)
    if old in MOVED_NAMES:  # names 0.1 had there that went elsewhere: each warns naming its new module
        target, names = MOVED_NAMES[old]
        for name in names:
            with pytest.warns(DeprecationWarning, match=f"{old}.{name} moved to {target}.{name} "):
                got = getattr(module, name)
            assert got is getattr(importlib.import_module(target), name)
        with pytest.raises(AttributeError):
            module.no_such_name  # noqa: B018
    else:
        assert module is home


def test_old_iso_names_import_from_the_old_tooth_stiffness_path():
    sys.modules.pop("gearlib.tooth_stiffness", None)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        from gearlib.tooth_stiffness import ISO6336Stiffness, iso6336_single_pair_stiffness, iso6336_stiffness
    messages = [str(w.message) for w in caught if w.category is DeprecationWarning]
    assert messages[0].startswith("gearlib.tooth_stiffness moved to gearlib.model.tooth_stiffness ")
    assert [m.split(" (")[0] for m in messages[1:]] == [
        f"gearlib.tooth_stiffness.{n} moved to gearlib.model.iso6336.{n}"
        for n in ("ISO6336Stiffness", "iso6336_single_pair_stiffness", "iso6336_stiffness")]
    assert (ISO6336Stiffness, iso6336_stiffness, iso6336_single_pair_stiffness) == (
        gearlib.ISO6336Stiffness, gearlib.iso6336_stiffness, gearlib.iso6336_single_pair_stiffness)


def test_names_split_out_of_the_revolution_solver_import_from_its_path_with_a_warning():
    from gearlib.solvers import revolution

    for name, target in revolution.MOVED_OUT.items():
        with pytest.warns(DeprecationWarning, match=f"gearlib.solvers.revolution.{name} moved to {target}.{name} "):
            got = getattr(revolution, name)
        assert got is getattr(importlib.import_module(target), name) is getattr(gearlib, name)
    with pytest.raises(AttributeError, match="has no attribute 'no_such'"):
        revolution.no_such  # noqa: B018


def test_the_task_index_names_only_what_the_front_doors_export():
    doc = gearlib.__doc__
    index = doc[doc.index("Tasks\n-----"):doc.index("Names are imported on first use")]
    names = set(re.findall(r"``([A-Za-z_][A-Za-z0-9_]*)``", index))
    doors = set(gearlib.__all__) | set(gearlib.figures.__all__) | set(gearlib.widgets.__all__)
    assert len(names) >= 50 and names - doors - {"executor"} == set()


def test_the_api_reference_has_a_page_per_module_of_the_front_doors():
    import yaml

    doors = {"gearlib": gearlib, "gearlib.figures": gearlib.figures, "gearlib.widgets": gearlib.widgets}
    modules = set(doors)
    for name, door in doors.items():
        modules |= {f"{name}{m}" if m.startswith(".") else f"{name}.{m}" for m in door.EXPORTS}
    pages = {}
    for page in (ROOT / "book" / "api").glob("*.rst"):
        found = re.findall(r"^\.\. automodule:: (\S+)$", page.read_text(), re.M)
        assert len(found) == 1, page
        pages[found[0]] = page
    assert set(pages) == modules
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    api = next(c for c in toc["chapters"] if c["file"] == "book/api/index")
    assert sorted(s["file"] for s in api["sections"]) == sorted(f"book/api/{p.stem}" for p in pages.values())


def test_the_version_is_in_one_place():
    import tomllib
    from importlib.metadata import version

    project = tomllib.loads((Path(gearlib.__file__).parents[1] / "pyproject.toml").read_text())["project"]
    assert "version" not in project and "version" in project["dynamic"]
    assert version("gearlib") == gearlib.__version__


def _gearlib_imports(source: str) -> list[str]:
    source = "\n".join("pass" if line.startswith(("%", "!")) else line for line in source.splitlines())
    modules = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "gearlib":
            modules.append(node.module)
        elif isinstance(node, ast.Import):
            modules += [a.name for a in node.names if a.name.split(".")[0] == "gearlib"]
    return modules


def _chapter_sources():
    for nb in sorted((ROOT / "book").glob("*.ipynb")):
        cells = json.loads(nb.read_text())["cells"]
        for i, cell in enumerate(cells):
            if cell["cell_type"] == "code":
                yield f"{nb.name}[{i}]", "".join(cell["source"])
            else:  # code in the text: exercises' solutions
                for k, block in enumerate(re.findall(r"```python\n(.*?)```", "".join(cell["source"]), flags=re.S)):
                    yield f"{nb.name}[{i}] block {k}", block
    readme = (ROOT / "README.md").read_text()
    for k, block in enumerate(re.findall(r"```python\n(.*?)```", readme, flags=re.S)):
        yield f"README.md block {k}", block


def test_chapters_and_the_readme_import_from_the_three_public_modules_only():
    offenders = {where: [m for m in _gearlib_imports(src) if m not in DOORS] for where, src in _chapter_sources()}
    assert {k: v for k, v in offenders.items() if v} == {}
    assert sum(1 for _ in _chapter_sources()) > 100  # the cells were found


def test_the_import_check_sees_a_submodule_import():
    assert _gearlib_imports("from gearlib.solvers.periodic import periodic_steady_state\nimport gearlib.model") == [
        "gearlib.solvers.periodic", "gearlib.model"]


def test_a_former_figure_name_warns_and_draws_the_same():
    from gearlib.figures import sweep

    assert sweep.periodic_check_figure.__wrapped__ is gearlib.figures.convergence_check_figure
    with pytest.raises(DeprecationWarning, match="convergence_check_figure"):
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            sweep.periodic_check_figure(None, None)
