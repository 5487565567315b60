"""One convention: every public function that needs the model takes GearParameters or the built GearSystem
(gearlib.model.parameters.takes_model), and gives the same answer for both."""

import dataclasses
import inspect

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import gearlib as gl  # noqa: E402
import gearlib.figures as glf  # noqa: E402
import gearlib.widgets as glw  # noqa: E402

MODEL_ARGS = ("p", "params", "base")


def _front_door():
    for ns in (gl, glf, glw):
        for name in ns.__all__:
            obj = getattr(ns, name)
            if inspect.isfunction(obj):
                yield f"{ns.__name__}.{name}", obj


def _model_argument(fn):
    sig = inspect.signature(fn)
    for a in MODEL_ARGS:
        if a in sig.parameters:
            ann = str(sig.parameters[a].annotation)
            if a == "p" or "GearParameters" in ann:
                return a
    return None


FUNCTIONS = [(n, f) for n, f in _front_door() if _model_argument(f)]


def test_there_are_many_such_functions():
    assert len(FUNCTIONS) >= 60


@pytest.mark.parametrize(("name", "fn"), FUNCTIONS, ids=[n for n, _ in FUNCTIONS])
def test_every_public_function_that_needs_the_model_takes_either_form(name, fn):
    assert getattr(fn, "takes_model", False), f"{name} takes only GearParameters: decorate it with takes_model"


def _same(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        np.testing.assert_array_equal(a, b)
    elif dataclasses.is_dataclass(a) and not isinstance(a, type):
        for f in dataclasses.fields(a):
            _same(getattr(a, f.name), getattr(b, f.name))
    elif isinstance(a, (tuple, list)):
        assert len(a) == len(b)
        for x, y in zip(a, b):
            _same(x, y)
    elif isinstance(a, dict):
        assert a.keys() == b.keys()
        for k in a:
            _same(a[k], b[k])
    elif isinstance(a, matplotlib.figure.Figure):
        plt.close(a), plt.close(b)
    else:
        assert a == b or (a != a and b != b)


#: Values of the other required arguments, by name.
OTHER = {"t": np.linspace(0.0, 1.0e-3, 7), "tau": np.linspace(0.0, 5.0e-4, 5), "rho_p": None,
         "mesh_force": 1000.0, "k_mesh": np.full(5, 2e7), "t_end": 2e-3, "periods": np.arange(3)}


def _callable_plainly(fn, arg):
    sig = inspect.signature(fn)
    for n, prm in sig.parameters.items():
        if n == arg or prm.default is not inspect.Parameter.empty or prm.kind in (prm.VAR_POSITIONAL, prm.VAR_KEYWORD):
            continue
        if n not in OTHER:
            return False
    return True


PLAIN = [(n, f) for n, f in FUNCTIONS if _callable_plainly(f, _model_argument(f)) and not n.startswith("gearlib.widgets")]


@pytest.mark.parametrize(("name", "fn"), PLAIN, ids=[n for n, _ in PLAIN])
def test_the_same_answer_for_the_parameters_and_the_built_system(name, fn):
    p = gl.GearParameters()
    arg = _model_argument(fn)
    g = gl.gear_geometry(p)
    kwargs = {}
    for n, prm in inspect.signature(fn).parameters.items():
        if n in OTHER and prm.default is inspect.Parameter.empty:
            kwargs[n] = np.linspace(g.ac, g.ac + g.path_length, 5) if n == "rho_p" else OTHER[n]
    _same(fn(**{arg: p}, **kwargs), fn(**{arg: gl.gear_system(p)}, **kwargs))


def test_plain_calls_cover_the_model_layer():
    assert sum(n.startswith("gearlib.") and "figures" not in n for n, _ in PLAIN) >= 25


def test_a_positional_system_and_a_bad_model_named_by_its_argument():
    p = gl.GearParameters(mu0=0.2)
    s = gl.gear_system(p)
    np.testing.assert_array_equal(gl.friction_force(np.linspace(0, 1e-3, 9), 1e3, s),
                                  gl.friction_force(np.linspace(0, 1e-3, 9), 1e3, p))
    assert gl.gear_geometry(s) is gl.gear_geometry(s.params)  # the geometry computed once per parameter set
    with pytest.raises(TypeError, match=r"p must be GearParameters or a GearSystem .* not str"):
        gl.mesh_stiffness(0.0, "Table 1")
    with pytest.raises(TypeError, match=r"base must be GearParameters or a GearSystem"):
        glw.friction_widget(base=3)
    assert gl.parameters_of(s) is s.params and gl.parameters_of(s) == p
