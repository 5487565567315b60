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
    # a grid of 5 friction coefficients by 4 arm scales: a transposed result could not pass
    s = gl.friction_stability(P, np.linspace(0.02, 0.9, 5), np.geomspace(1, 500, 4))
    assert s.spectral_radius.shape == (5, 4) and s.border_scale.shape == (5,)
    b = gl.stability_border(P, fractions=(0.5, 0.9))
    fig = gf.friction_stability_figure(s, b)
    top, bottom = fig.axes[:2]
    border_line = next(ln for ln in top.get_lines() if "scale =" in ln.get_label())
    x, y = border_line.get_data()
    np.testing.assert_allclose(x * y, b.product, rtol=1e-12)
    found = next(ln for ln in top.get_lines() if "root-found" in ln.get_label())
    np.testing.assert_allclose(found.get_xdata(), s.border_scale[np.isfinite(s.border_scale)])
    np.testing.assert_allclose(found.get_xdata() * found.get_ydata(), b.product, rtol=1e-4)
    star = next(ln for ln in top.get_lines() if "operating point" in ln.get_label())
    assert (star.get_xdata()[0], star.get_ydata()[0]) == (P.friction_arm_scale, P.mu0)
    approach = bottom.get_lines()[0]
    np.testing.assert_allclose(approach.get_xdata(), b.products / b.product)
    np.testing.assert_allclose(approach.get_ydata(), b.peak_ratio)
    with pytest.raises(ValueError, match="FrictionStability"):
        gf.friction_stability_figure(gl.stability_map(P, [1485.0], "mu0", [0.1]), b)  # type: ignore[arg-type]


def test_the_tables_quote_the_results():
    ours, pair = gl.reconstruct(P, "ours"), gl.reconstruct(P, "one pair only")
    ranked = gf.reconstruction_table([pair, ours]).splitlines()
    header = [c.strip() for c in ranked[0].strip("|").split("|")]
    assert len(header) == 9 and all(len(line.strip("|").split("|")) == 9 for line in ranked)
    cells = dict(zip(header, (c.strip() for c in ranked[3].strip("|").split("|"))))  # ours, second
    assert cells["hypothesis"] == "ours" and cells["score"] == f"{ours.score:.3f}"
    assert cells["held out"] == f"{ours.held_out_score:.2f}" and cells["Y ratio"] == f"{ours.values['Y peak, with / without']:.2f}"
    assert cells[f"matched (of {len(gl.SCORED)})"] == str(len(ours.matched))
    assert cells["Y₀ / ours"] == "1.00" and cells["code at μ0 = 0"] == "1.00" and cells["X₀ / X"] == "0.00"
    unstable = gf.reconstruction_table([gl.reconstruct(P, "arms in mm")])
    assert "| 1 | arms in mm | -- | -- |" in unstable
    fp = gf.fingerprint_table([ours, pair], ["ours", "one pair"]).splitlines()
    assert len(fp) == 2 + len(gl.FINGERPRINT) and "| ours | one pair |" in fp[0]
    row = next(line for line in fp if line.startswith("| Y 2x / 1xGMF, without"))
    assert f"{ours.values['Y 2x / 1xGMF, without']:.3g}" in row
    assert sum("(held out)" in line for line in fp) == len(gl.HELD_OUT)
    rows = [r for r in gl.score_rows(P) if r.key.startswith(("y_", "x_"))]
    side = gf.reconstruction_scorecard_table(rows, gl.score_rows(pair.params, pair.summary), pair.hypothesis.name)
    assert len(side.splitlines()) == 2 + len(rows)
    with pytest.raises(ValueError, match="Reconstruction"):
        gf.reconstruction_table([])
    with pytest.raises(ValueError, match="bound must be a FrictionBound"):
        gf.friction_bound_figure(None)  # type: ignore[arg-type]


def test_the_fingerprint_figure_draws_each_number_where_it_is():
    ours, pair = gl.reconstruct(P, "ours"), gl.reconstruct(P, "Eq. 17 as printed (friction run only)")
    fig = gf.fingerprint_figure([ours, pair], ["ours", "Eq. 17"])
    ax = fig.axes[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    keys = list(gl.FINGERPRINT)
    np.testing.assert_allclose(lines["paper"].get_xdata(), [gl.FINGERPRINT[k] for k in keys])
    x = lines["Eq. 17"].get_xdata()
    np.testing.assert_allclose(x, [pair.values[k] if pair.values[k] > 0 else np.nan for k in keys])
    labels = {float(t.get_position()[1]): t.get_text() for t in ax.get_yticklabels()}
    # the first number is the top row, its marker on that row; the held-out rows say so
    assert labels[max(labels)] == gf.forensics.FINGERPRINT_SHORT[keys[0]] and sum(t.startswith("* ") for t in labels.values()) == len(gl.HELD_OUT)
    assert lines["paper"].get_ydata()[0] == max(labels)
    assert ax.get_xscale() == "log"
    with pytest.raises(ValueError, match="one label per result"):
        gf.fingerprint_figure([ours], ["a", "b"])
