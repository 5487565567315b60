"""The forensics figures and tables draw what the studies computed, and refuse anything else."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import gearlib as gl  # noqa: E402
import gearlib.figures as gf  # noqa: E402

P = gl.GearParameters()


@pytest.fixture(scope="module")
def bound():
    return gl.friction_bound(P, [0.02, 0.1, 0.5], samples_per_period=128)


def test_the_bound_figure_draws_the_bound_and_the_exact_ratio(bound):
    fig = gf.friction_bound_figure(bound)
    ax = fig.axes[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    np.testing.assert_allclose(lines["bound"].get_ydata(), bound.peak_ratio_bound)
    np.testing.assert_allclose(lines["exact steady state"].get_ydata(), bound.peak_ratio_actual)
    np.testing.assert_allclose(lines["paper: more than 2"].get_ydata(), [gl.FRICTION_PEAK_FACTOR] * 2)
    assert ax.get_xscale() == "log" and "mu_0" in ax.get_xlabel()


def test_the_stability_figure_draws_the_border_and_the_approach():
    s = gl.friction_stability(P, np.linspace(0.02, 0.9, 5), np.geomspace(1, 500, 5))
    b = gl.stability_border(P, fractions=(0.5, 0.9))
    fig = gf.friction_stability_figure(s, b)
    top, bottom = fig.axes[:2]
    border_line = next(ln for ln in top.get_lines() if "scale =" in ln.get_label())
    x, y = border_line.get_data()
    np.testing.assert_allclose(x * y, b.product, rtol=1e-12)
    approach = bottom.get_lines()[0]
    np.testing.assert_allclose(approach.get_xdata(), b.products / b.product)
    np.testing.assert_allclose(approach.get_ydata(), b.peak_ratio)
    with pytest.raises(ValueError, match="FrictionStability"):
        gf.friction_stability_figure(gl.stability_map(P, [1485.0], "mu0", [0.1]), b)  # type: ignore[arg-type]


def test_the_tables_quote_the_results():
    ours, pair = gl.reconstruct(P, "ours"), gl.reconstruct(P, "one pair only")
    ranked = gf.reconstruction_table([pair, ours])
    assert "| 1 | one pair only | periodic |" in ranked
    assert f"{ours.score:.2f} ({ours.friction_score:.2f}; {ours.frictionless_score:.2f})" in ranked
    unstable = gf.reconstruction_table([gl.reconstruct(P, "arms in mm")])
    assert "| no steady state | -- |" in unstable
    fp = gf.fingerprint_table([ours, pair]).splitlines()
    assert len(fp) == 2 + len(gl.FINGERPRINT)
    row = next(line for line in fp if line.startswith("| Y 2x / 1xGMF, without"))
    assert f"{ours.values['Y 2x / 1xGMF, without']:.3g}" in row
    rows = [r for r in gl.score_rows(P) if r.key.startswith(("y_", "x_"))]
    side = gf.reconstruction_scorecard_table(rows, gl.score_rows(pair.params, pair.summary), pair.hypothesis.name)
    assert len(side.splitlines()) == 2 + len(rows)
    with pytest.raises(ValueError, match="Reconstruction"):
        gf.reconstruction_table([])
    with pytest.raises(ValueError, match="bound must be a FrictionBound"):
        gf.friction_bound_figure(None)  # type: ignore[arg-type]
