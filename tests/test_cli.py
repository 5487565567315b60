import json
import subprocess
import sys

import pytest

from gearlib import PARAMETER_NAMES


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
