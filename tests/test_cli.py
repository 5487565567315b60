import json
import subprocess
import sys
from pathlib import Path

import pytest

from gearlib import BEST_RECONSTRUCTION, PARAMETER_NAMES, GearParameters, reconstruct
from gearlib.__main__ import main


def run(*args):
    return subprocess.run([sys.executable, "-m", "gearlib", *args], capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def data():
    out = run("scorecard", "--json")
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def test_json_schema(data):
    assert set(data) >= {"parameters", "geometry", "modes", "response", "paper"}
    assert list(data["parameters"]) == list(PARAMETER_NAMES)
    assert set(data["geometry"]) >= {"contact_ratio", "gmf_hz", "base_pitch_m", "mesh_period_s", "equivalent_mass_kg"}
    freqs = [m["frequency_hz"] for m in data["modes"]]
    assert freqs == sorted(freqs) and len(freqs) == 5
    assert all(set(m) == {"frequency_hz", "damping_ratio", "dominant_dof"} for m in data["modes"])
    for case in ("without_friction", "with_friction"):
        for dof in ("y_p", "x_p"):
            r = data["response"][case][dof]
            assert set(r) == {"peak", "harmonics"} and len(r["harmonics"]) == 3
    assert data["response"]["without_friction"]["x_p"]["peak"] == 0.0
    assert data["response"]["with_friction"]["x_p"]["peak"] > 0.0
    assert data["paper"]["mode_1_hz"] == 921.5


def test_set_changes_the_result(data):
    out = run("scorecard", "--json", "--set", "mu0=0.2", "--set", "k_by=5e7")
    assert out.returncode == 0, out.stderr
    other = json.loads(out.stdout)
    assert other["parameters"]["mu0"] == 0.2 and other["parameters"]["k_by"] == 5e7
    assert other["modes"] != data["modes"]


@pytest.mark.parametrize(
    "arg, word", [("nope=1", "nope"), ("mu0=abc", "mu0"), ("mu0=-1", "mu0"), ("z_p=nan", "z_p"),
                  ("damping_form=x", "damping_form")],
)
def test_bad_set_exits_2_with_one_line(arg, word):
    out = run("scorecard", "--set", arg)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and word in lines[0] and "Traceback" not in out.stderr


def test_table_output():
    out = run("scorecard")
    assert out.returncode == 0 and "contact ratio" in out.stdout and "921.5" in out.stdout
    # no label is cut, and the response rows carry the reconstruction's value and verdict
    for row in score_rows_default():
        assert row.quantity in out.stdout
    line = next(x for x in out.stdout.splitlines() if x.strip().startswith("Y 2xGMF with friction"))
    best = reconstruct(GearParameters(), BEST_RECONSTRUCTION)
    value = best.summary["with_friction"]["y_p"]["harmonics"][1]
    assert line.split()[-2:] == [f"{value:.4g}", "reproduced"]  # the reconstruction's value and verdict
    assert BEST_RECONSTRUCTION in out.stdout


def score_rows_default():
    from gearlib import score_rows

    return score_rows()


def test_the_json_rows_carry_the_best_reconstruction(data):
    best = reconstruct(GearParameters(), BEST_RECONSTRUCTION)
    rows = {r["key"]: r for r in data["scorecard"]}
    assert rows["y_2gmf_with"]["reconstruction"] == pytest.approx(best.summary["with_friction"]["y_p"]["harmonics"][1],
                                                                 rel=1e-12)
    assert rows["x_peak_with"]["reconstruction"] == pytest.approx(best.summary["with_friction"]["x_p"]["peak"], rel=1e-12)
    assert rows["y_peak_ratio"]["reconstruction_verdict"] == "reproduced"  # 2.2, more than the paper's 2
    assert all(("reconstruction" in r) == r["key"].startswith(("y_", "x_")) for r in data["scorecard"])
    recon = data["reconstruction"]
    assert recon["name"] == BEST_RECONSTRUCTION and recon["score"] == pytest.approx(best.score, rel=1e-12)
    assert set(recon["held_out_matched"]) <= set(recon["held_out"]) and recon["code_control"] > 2.0


# --- python -m gearlib figures -------------------------------------------------------------------
import re  # noqa: E402
import xml.etree.ElementTree as ET  # noqa: E402

from gearlib.paper import PAPER_FIGURES  # noqa: E402

FORMATS = ("svg", "pdf", "png")
#: The paper's figures the book regenerates: those of PAPER_FIGURES and the two drawings, Figs. 1 and 4.
FIGURE_NUMBERS = {*PAPER_FIGURES, "1", "4"}
def _cmd(*args):
    return [sys.executable, "-m", "gearlib", *args]


@pytest.fixture(scope="module")
def figure_runs(tmp_path_factory):
    """format -> (output directory, stdout) of ``python -m gearlib figures``; DIR does not exist before.

    The three runs start at once (each takes about 5 s of CPU).
    """
    root = tmp_path_factory.mktemp("figures")
    procs = {}
    for fmt in FORMATS:
        out = root / "nested" / fmt  # missing parents: the command creates them
        procs[fmt] = out, subprocess.Popen(_cmd("figures", "--out", str(out), "--format", fmt),
                                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    results = {}
    for fmt, (out, proc) in procs.items():
        stdout, stderr = proc.communicate(timeout=300)
        assert proc.returncode == 0, stderr
        results[fmt] = out, stdout
    return results


def _paper_order(number: str) -> tuple[int, str]:
    """Sort key of a figure number: 2 < 3a < 3b < 10."""
    return int(re.match(r"\d+", number)[0]), number


def _number(name: str) -> str:
    m = re.fullmatch(r"fig(\d{2})([a-z]?)_[a-z0-9_]+\.(svg|pdf|png)", name)
    assert m, name
    return f"{int(m[1])}{m[2]}"


@pytest.mark.parametrize("fmt", FORMATS)
def test_figures_writes_one_file_per_paper_figure(figure_runs, fmt):
    out, stdout = figure_runs[fmt]
    files = sorted(out.iterdir())
    assert all(f.suffix == f".{fmt}" for f in files)
    numbers = [_number(f.name) for f in files]
    assert len(numbers) == len(set(numbers)) == len(FIGURE_NUMBERS)
    assert set(numbers) == FIGURE_NUMBERS and set(PAPER_FIGURES) <= set(numbers)
    # The paths written are printed, one a line, in the paper's order.
    printed = stdout.split()
    assert sorted(printed) == sorted(str(f) for f in files)
    order = [_number(p.rsplit("/", 1)[-1]) for p in printed]
    assert order == sorted(order, key=_paper_order)


def test_figures_svg_files_are_svg(figure_runs):
    out, _ = figure_runs["svg"]
    for f in out.iterdir():
        assert ET.parse(f).getroot().tag == "{http://www.w3.org/2000/svg}svg", f.name


def test_figures_pdf_files_are_pdf(figure_runs):
    out, _ = figure_runs["pdf"]
    for f in out.iterdir():
        data = f.read_bytes()
        assert data.startswith(b"%PDF-") and b"%%EOF" in data[-32:], f.name


def test_figures_png_files_decode(figure_runs):
    from PIL import Image

    out, _ = figure_runs["png"]
    for f in out.iterdir():
        with Image.open(f) as im:
            assert im.format == "PNG"
            im.load()
            assert min(im.size) > 100, f.name


@pytest.mark.parametrize("fmt", FORMATS)
def test_figures_are_deterministic(figure_runs, fmt, tmp_path):
    # Drawn again in this process, seconds later: a date or a random SVG id would differ. Figures
    # 1-4 (clip paths, hatching, text) need no solver.
    from gearlib.course_kit import PAPER_FIGURE_SET, draw_paper_figure, save_figure
    import matplotlib.pyplot as plt

    out, _ = figure_runs[fmt]
    differ = []
    for entry in PAPER_FIGURE_SET:
        if entry.number in ("1", "2", "3a", "4"):
            fig = draw_paper_figure(entry.number)
            save_figure(fig, tmp_path / f"again.{fmt}", fmt)
            plt.close(fig)
            if (tmp_path / f"again.{fmt}").read_bytes() != (out / f"{entry.stem}.{fmt}").read_bytes():
                differ.append(entry.number)
    assert differ == []


def test_figures_bad_format_exits_2(tmp_path):
    out = run("figures", "--out", str(tmp_path / "x"), "--format", "jpg")
    assert out.returncode == 2 and "invalid choice" in out.stderr and "Traceback" not in out.stderr
    assert not (tmp_path / "x").exists()


def test_figures_needs_out(tmp_path):
    out = run("figures")
    assert out.returncode == 2 and "--out" in out.stderr


def test_figures_without_matplotlib_exits_2_with_one_line(tmp_path):
    # matplotlib made unimportable (as in tests/test_layers.py): the command line still imports,
    # and the figures command says in one line which extra is missing.
    code = (
        "import sys\n"
        "class Block:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        "        if name.split('.')[0] == 'matplotlib':\n"
        "            raise ImportError(f'blocked: {name}')\n"
        "sys.meta_path.insert(0, Block())\n"
        "from gearlib.__main__ import main\n"
        f"sys.exit(main(['figures', '--out', {str(tmp_path / 'x')!r}]))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "gearlib[figures]" in lines[0] and "Traceback" not in out.stderr
    assert not (tmp_path / "x").exists()


def test_figure_table_matches_the_paper_and_the_parser():
    from gearlib.__main__ import FIGURE_FORMATS
    from gearlib.course_kit import FORMATS as WRITTEN, PAPER_FIGURE_SET

    assert FIGURE_FORMATS == WRITTEN == FORMATS
    assert [f.number for f in PAPER_FIGURE_SET] == sorted(FIGURE_NUMBERS, key=_paper_order)
    assert len({f.stem for f in PAPER_FIGURE_SET}) == len(PAPER_FIGURE_SET)


def test_crack_command_reports_the_indicators(capsys):
    from gearlib.studies.cracked_tooth import crack_indicators

    assert main(["crack", "--depth", "1e-3", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    expected = crack_indicators(GearParameters(), 1e-3)
    assert data["cracked"]["fm4"] == pytest.approx(expected.fm4, rel=1e-9)
    assert data["cracked"]["sideband_index"] > 100 * data["healthy"]["sideband_index"]
    assert main(["crack", "--depth", "1e-3"]) == 0
    assert "sideband_index" in capsys.readouterr().out


def test_crack_command_takes_a_tooth_stiffness_preset(capsys):
    from gearlib import ToothProperties
    from gearlib.studies.cracked_tooth import crack_indicators

    assert main(["crack", "--depth", "1e-3", "--tooth-model", "tian2004", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["tooth_model"] == "tian2004"
    want = crack_indicators(GearParameters(), 1e-3, tooth=ToothProperties.from_model("tian2004"))
    assert data["cracked"]["fm4"] == pytest.approx(want.fm4, rel=1e-9)
    assert want.fm4 != pytest.approx(crack_indicators(GearParameters(), 1e-3).fm4, rel=1e-3)
    assert main(["crack", "--depth", "1e-3", "--tooth-model", "wu"]) == 2
    assert "name='wu' is invalid: one of 'book', 'tian2004', 'sainsot2004', 'root_no_fillet'" in capsys.readouterr().err


def test_crack_command_rejects_a_crack_the_model_cannot_hold(capsys):
    assert main(["crack", "--depth", "5e-3"]) == 2
    assert "depth" in capsys.readouterr().err


def test_every_kit_legend_entry_is_drawn_in_its_figure():
    """fig07 (without friction) once listed the "paper: lower bound" line only fig08 draws."""
    import matplotlib.pyplot as plt

    from gearlib.course_kit import draw_paper_figure

    for number, expected in (("7", ["paper's amplitude"]), ("8", ["paper's amplitude", "paper: lower bound"])):
        fig = draw_paper_figure(number)
        labels = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
        styles = {line.get_linestyle() for ax in fig.axes for line in ax.get_lines() if line.get_color() != "0.8"}
        plt.close(fig)
        assert labels == expected, number
        assert ("--" in styles) and ((":" in styles) == (number == "8")), (number, styles)


@pytest.mark.parametrize("number", ["3a", "7", "9", "11"])
def test_slide_layout_puts_the_panels_side_by_side_on_16_to_9(number):
    import matplotlib.pyplot as plt

    from gearlib.course_kit import SLIDE_SIZE_IN, _panels, draw_paper_figure

    book = draw_paper_figure(number)
    slide = draw_paper_figure(number, layout="slides")
    try:
        assert tuple(slide.get_size_inches()) == pytest.approx(SLIDE_SIZE_IN)
        assert SLIDE_SIZE_IN[0] / SLIDE_SIZE_IN[1] == pytest.approx(16 / 9, rel=1e-3)
        slide.canvas.draw()
        boxes = [ax.get_position() for ax in _panels(slide)]
        assert len(boxes) == len(_panels(book))
        if len(boxes) == 2:  # one row: the panels share their height, left to right
            assert boxes[0].y0 == pytest.approx(boxes[1].y0, abs=0.02) and boxes[0].x1 < boxes[1].x0
        # the same curves as the book's figure, and every panel labels its own time or frequency axis
        assert [len(ax.get_lines()) for ax in _panels(slide)] == [len(ax.get_lines()) for ax in _panels(book)]
        assert all(ax.get_xlabel() for ax in _panels(slide))
    finally:
        plt.close(book)
        plt.close(slide)


def test_figures_command_writes_slides_of_the_papers_and_of_chapters_figures(tmp_path):
    """``--layout slides``: the paper's 12 figures and, with ``--chapter``, each named chapter's own,
    landscape. (Each chapter figure's drawing is checked against its chapter's in
    tests/book/test_course_kit_figures.py; two chapters of quick figures do here.)"""
    out = run("figures", "--out", str(tmp_path / "s"), "--format", "png", "--layout", "slides",
              "--chapter", "friction", "--chapter", "time_response")
    assert out.returncode == 0, out.stderr
    from PIL import Image

    sizes = {p.name: Image.open(p).size for p in (tmp_path / "s").glob("*.png")}
    paper = {n: wh for n, wh in sizes.items() if n.startswith("fig")}
    assert len(paper) == 12
    wide = [n for n, (w, h) in paper.items() if w > 1.5 * h]
    assert len(wide) >= 10, paper  # all but the drawn model (equal aspect) are landscape
    chapters = sorted(n for n in sizes if not n.startswith("fig"))
    assert chapters == ["friction_friction_arms.png", "friction_friction_power.png", "friction_sliding_velocity.png",
                        "time_response_periodic_check.png", "time_response_transient.png"]
    for n in chapters:
        w, h = sizes[n]
        assert w > 1.5 * h, (n, w, h)  # a slide, landscape
    assert run("figures", "--out", str(tmp_path / "x"), "--layout", "poster").returncode == 2
    bad = run("figures", "--out", str(tmp_path / "x"), "--chapter", "nonsense")
    assert bad.returncode == 2 and "chapters=['nonsense'] is invalid" in bad.stderr
    assert "crack_detection" in bad.stderr and "Traceback" not in bad.stderr


def test_every_chapter_figure_is_in_the_course_kit():
    """Each figure function a chapter calls is drawn by one of the kit's figures of that chapter (the
    paper's or the chapter's own)."""
    import gearlib.figures
    from gearlib.course_kit import CHAPTER_FIGURE_SET, PAPER_FIGURE_SET

    book = Path(__file__).resolve().parents[1] / "book"
    figure_functions = {n for n in gearlib.figures.__all__ if n.endswith(("_figure", "_schematic"))}

    def drawn(entry) -> set[str]:
        names = set(entry.builder.__code__.co_names)
        return names & figure_functions

    kit: dict[str, set[str]] = {}
    for entry in (*PAPER_FIGURE_SET, *CHAPTER_FIGURE_SET):
        kit.setdefault(entry.chapter, set()).update(drawn(entry))
    missing = {}
    for nb in sorted(book.glob("*.ipynb")):
        cells = json.loads(nb.read_text())["cells"]
        code = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
        called = set(re.findall(r"\b(\w+)\(", code)) & figure_functions
        left = called - kit.get(nb.stem, set())
        if left:
            missing[nb.stem] = sorted(left)
    assert not missing, f"figures of the chapters that the course kit does not draw: {missing}"
