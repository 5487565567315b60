"""gearlib.precomputed: natively it computes; recorded at build time, the browser loads the same result."""

import math
import pickle

import numpy as np
import pytest

import gearlib as gl
from gearlib import stored_results as pc

P = gl.GearParameters()


def _square(x, *, scale=1.0):
    return {"x": x, "y": np.array([x, x * x]) * scale}


def test_natively_it_computes_and_records_when_asked(tmp_path, monkeypatch):
    calls = []

    def fn(x):
        calls.append(x)
        return _square(x)

    assert pc.same_result(gl.precomputed("demo", fn, 3.0), _square(3.0)) and calls == [3.0]
    assert not list(tmp_path.iterdir())  # nothing written without the build's variable
    monkeypatch.setenv(pc.RECORD_ENV, str(tmp_path))
    gl.precomputed("demo", fn, 3.0)
    stored = pickle.loads((tmp_path / "demo.pickle").read_bytes())
    assert stored["tag"] == pc.call_tag(fn, (3.0,), {}) and pc.same_result(stored["result"], _square(3.0))
    assert calls == [3.0, 3.0]  # natively it never loads


def test_in_a_browser_the_same_call_loads_and_another_call_computes(tmp_path, monkeypatch):
    monkeypatch.setenv(pc.RECORD_ENV, str(tmp_path))
    gl.precomputed("demo", _square, 2.0, scale=3.0)
    monkeypatch.delenv(pc.RECORD_ENV)
    monkeypatch.setattr(pc, "_in_browser", lambda: True)
    original = pc.stored_result
    monkeypatch.setattr(pc, "stored_result", lambda key, tag: original(key, tag, tmp_path))
    # make the stored result recognisable: the same call returns it, not a recomputation
    stored = pickle.loads((tmp_path / "demo.pickle").read_bytes())
    stored["result"]["x"] = "from the build"
    (tmp_path / "demo.pickle").write_bytes(pickle.dumps(stored))
    assert gl.precomputed("demo", _square, 2.0, scale=3.0)["x"] == "from the build"
    # another argument, another tag: computed as natively
    assert gl.precomputed("demo", _square, 2.0, scale=4.0)["x"] == 2.0
    assert gl.precomputed("other", _square, 2.0, scale=3.0)["x"] == 2.0  # no file for that key


def test_the_forensics_search_comes_back_from_its_file_as_computed(tmp_path, monkeypatch):
    monkeypatch.setenv(pc.RECORD_ENV, str(tmp_path))
    names = ["ours", "Eq. 8 per pair (friction run only)", "arms in mm"]
    fresh = gl.precomputed("search", gl.reconstruction_search, P, names, pairs_of_best=1)
    found, loaded = pc.stored_result("search", pc.call_tag(gl.reconstruction_search, (P, names),
                                                            {"pairs_of_best": 1}), tmp_path)
    assert found and pc.same_result(loaded, fresh, rtol=0.0)
    assert [r.hypothesis.name for r in loaded] == [r.hypothesis.name for r in fresh]
    assert math.isinf(loaded[-1].score)  # the unstable one, inf and NaN survive the trip


def test_same_result_sees_a_difference():
    a = gl.reconstruct(P, "ours")
    b = gl.reconstruct(P.replace(zeta_mesh=0.11), "ours")
    assert pc.same_result(a, a) and not pc.same_result(a, b)
    assert pc.same_result(1.0, 1.0 + 1e-12) and not pc.same_result(1.0, 1.0 + 1e-6)
    assert pc.same_result(float("nan"), float("nan")) and not pc.same_result([1, 2], (1, 2))


def test_bad_keys_and_untaggable_arguments_are_refused():
    with pytest.raises(ValueError, match="key='Forensics search' is invalid"):
        gl.precomputed("Forensics search", _square, 1.0)
    with pytest.raises(ValueError, match="type object has no exact text"):
        gl.precomputed("odd", _square, object())


def test_the_tag_tells_calls_apart_that_print_alike():
    """Arrays are tagged by their bytes and floats exactly: two depth grids that numpy prints alike
    (8 digits) are two calls."""
    a = np.linspace(0.2e-3, 1.9e-3, 18)
    b = a.copy()
    b[3] += 1e-15
    assert repr(a) == repr(b)
    assert pc.call_tag(_square, (a,), {}) != pc.call_tag(_square, (b,), {})
    assert pc.call_tag(_square, (a,), {}) == pc.call_tag(_square, (a.copy(),), {})
    assert pc.call_tag(_square, (0.1,), {}) != pc.call_tag(_square, (0.1 + 2 ** -56,), {})
    assert pc.call_tag(_square, (P,), {}) != pc.call_tag(_square, (P.replace(mu0=0.2),), {})
