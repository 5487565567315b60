"""The stiffness-model comparison (gearlib.studies.stiffness_models), its figure and tables, and the detection
study run with a stiffness preset. The presets' physics against their published forms is in
tests/validation/test_stiffness_models.py."""

import re

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import gearlib as gl  # noqa: E402
from gearlib.figures import (  # noqa: E402
    detection_by_model_table, stiffness_model_presets_table, stiffness_model_table, stiffness_models_figure,
)


@pytest.fixture(scope="module")
def comparison():
    return gl.stiffness_model_comparison(n_points=201, n_times=300)


def test_each_result_is_its_presets_own_mesh_and_pair_stiffness(comparison):
    p, g = comparison.case.params, gl.gear_geometry(comparison.case.params)
    assert [r.model.name for r in comparison.results] == list(gl.STIFFNESS_MODELS)
    for r in comparison.results:
        assert r.tooth == gl.ToothProperties.from_model(r.model.name)
        assert r.full_depth == gl.max_crack_depth(p, r.tooth)
        for k, f in enumerate(comparison.crack_fractions):
            crack = None if f == 0.0 else gl.Crack(depth=f * r.full_depth)
            np.testing.assert_array_equal(r.mesh[k], gl.pe_mesh_stiffness(comparison.t, p, r.tooth, crack))
            np.testing.assert_array_equal(r.cracked_pair[k], gl.pair_stiffness(comparison.rho_p, p, r.tooth, crack))
        np.testing.assert_array_equal(r.healthy_pair, r.cracked_pair[0])
        # the cracked tooth enters at t = 0 and leaves after eps mesh periods: outside, the mesh is healthy
        outside = (comparison.t < 0.0) | (comparison.t > g.contact_ratio * g.mesh_period)
        for k in range(1, len(comparison.crack_fractions)):
            np.testing.assert_array_equal(r.mesh[k][outside], r.mesh[0][outside])
            assert np.all(r.mesh[k][~outside] <= r.mesh[0][~outside])
        assert r.mean_mesh == pytest.approx(
            gl.period_average(lambda t: gl.pe_mesh_stiffness(t, p, r.tooth), p, gauss_points=16), rel=1e-14)
        # the single-contact maximum: at most the curve's maximum, and the pitch point is in single contact
        k_pitch = gl.pair_stiffness(np.array([g.pitch_arm_p]), p, r.tooth)[0]
        assert k_pitch <= r.max_single_pair <= r.healthy_pair.max()
        c = gl.tooth_compliances(np.array([g.pitch_arm_p]), p, r.tooth)
        assert r.fillet_share_at_pitch == pytest.approx(((c.fillet_p + c.fillet_g) / c.total)[0], rel=1e-14)
        assert (r.fillet_share_at_pitch > 0.3) == r.model.fillet_foundation


def test_loss_grows_with_the_crack_and_vanishes_without_it(comparison):
    for r in comparison.results:
        np.testing.assert_array_equal(r.loss[0], 0.0)
        np.testing.assert_allclose(r.loss, 1.0 - r.cracked_pair / r.healthy_pair, rtol=0, atol=0)
        assert np.all(np.diff(r.loss_range[:, 1]) > 0.0)
        assert np.all(r.loss_range[:, 0] <= r.loss_range[:, 1])
        # the largest loss is at the pinion's tip (end of contact): the crack thins the whole loaded beam
        assert np.argmax(r.loss[-1]) == r.loss.shape[1] - 1


def test_a_subset_of_models_and_fractions_and_bad_inputs():
    c = gl.stiffness_model_comparison(gl.wu2008_pair(), ["tian2004"], crack_fractions=(0.0, 1.0), n_points=11,
                                      n_times=11)
    assert [r.model.name for r in c.results] == ["tian2004"] and c.crack_fractions == (0.0, 1.0)
    assert c.results[0].tooth.face_width == 16e-3 and c.case.params.z_p == 19
    assert c.iso == gl.iso6336_stiffness(c.case.params, c.case.tooth)
    with pytest.raises(ValueError, match=r"name='book' is invalid: one of tian2004"):
        c.result("book")
    with pytest.raises(ValueError, match=r"models=\['wu'\] is invalid: names from book, tian2004"):
        gl.stiffness_model_comparison(models=["wu"])
    with pytest.raises(ValueError, match=r"crack_fractions=\(0.5, 1.2\) is invalid"):
        gl.stiffness_model_comparison(crack_fractions=(0.5, 1.2))
    with pytest.raises(ValueError, match=r"n_points=2"):
        gl.stiffness_model_comparison(n_points=2)
    # parameters instead of a case take the book's tooth
    assert gl.stiffness_model_comparison(gl.GearParameters(), ["book"], n_points=5, n_times=5).case.tooth == \
        gl.ToothProperties()


def test_figure_draws_each_models_mesh_and_isos_line(comparison):
    fig = stiffness_models_figure(comparison)
    try:
        axes = fig.axes
        assert len(axes) == len(comparison.results)
        T = gl.gear_geometry(comparison.case.params).mesh_period
        for ax, r in zip(axes, comparison.results):
            lines = ax.get_lines()
            assert len(lines) == len(comparison.crack_fractions) + 1
            for line, k_mesh in zip(lines, r.mesh):
                np.testing.assert_allclose(line.get_xdata(), comparison.t / T, rtol=1e-15)
                np.testing.assert_allclose(line.get_ydata(), k_mesh / 1e8, rtol=1e-15)
            assert lines[-1].get_ydata()[0] == pytest.approx(comparison.iso.mesh_stiffness / 1e8, rel=1e-15)
            assert r.model.label in ax.get_title(loc="left") and r.model.switches in ax.get_title(loc="left")
    finally:
        plt.close(fig)


def _rows(table: str) -> list[list[str]]:
    # a cell boundary is a | not escaped; "\|" stays inside its cell
    return [[c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]] for line in table.splitlines()]


def test_tables_have_the_columns_they_were_written_with_and_the_results_numbers(comparison):
    rows = _rows(stiffness_model_table(comparison))
    assert all(len(r) == len(rows[0]) for r in rows) and len(rows) == 2 + len(comparison.results)
    for row, r in zip(rows[2:], comparison.results):
        assert row[0] == r.model.label
        assert float(row[1]) == pytest.approx(r.max_single_pair / 1e8, abs=0.005)
        assert float(row[2]) == pytest.approx(r.max_single_pair / comparison.iso.single_pair, abs=0.005)
        assert float(row[3]) == pytest.approx(r.mean_mesh / comparison.iso.mesh_stiffness, abs=0.005)
        assert [float(x) for x in row[5:]] == pytest.approx(100 * r.loss_range[1:, 1], abs=0.5)
    presets = _rows(stiffness_model_presets_table())
    assert all(len(r) == 4 for r in presets) and [r[0] for r in presets[2:]] == [f"`{k}`" for k in gl.STIFFNESS_MODELS]


@pytest.fixture(scope="module")
def small_studies():
    p = gl.GearParameters()
    s = gl.DetectionSettings(n_realisations=20)
    return {name: gl.detection_study(p, [0.6e-3, 1.8e-3], [0.0, 0.1], settings=s, signals=("y_p", "x_p"),
                                     indicators=("fm4", "na4"), tooth=gl.ToothProperties.from_model(name))
            for name in ("book", "tian2004")}


def test_detection_study_uses_the_stiffness_model_it_is_given(small_studies):
    p = gl.GearParameters()
    book, tian = small_studies["book"], small_studies["tian2004"]
    assert book.tooth == gl.ToothProperties() and tian.tooth.model_name == "tian2004"
    # the noise is set from the preset's own perfect healthy gear
    s = gl.DetectionSettings(n_realisations=20)
    assert tian.noise_rms == gl.noise_levels(p, s, ("y_p", "x_p"), gl.ToothProperties.from_model("tian2004"))
    assert tian.noise_rms["y_p"] != book.noise_rms["y_p"]
    # same draws of errors and noise, another tooth model: other indicator values
    assert not np.allclose(tian.cracked, book.cracked)
    # the default is the book's preset, value for value
    default = gl.detection_study(p, [0.6e-3, 1.8e-3], [0.0, 0.1], settings=s, signals=("y_p", "x_p"),
                                 indicators=("fm4", "na4"))
    np.testing.assert_array_equal(default.cracked, book.cracked)


def test_detection_by_model_table_reads_each_studys_best_indicator(small_studies):
    rows = _rows(detection_by_model_table(small_studies))
    assert all(len(r) == 1 + 2 * 2 for r in rows)
    for row, (name, st) in zip(rows[2:], small_studies.items()):
        assert row[0] == gl.STIFFNESS_MODELS[name].label
        want = [v for s in ("y_p", "x_p") for v in st.best_indicator(s) * 1e3]
        for cell, v in zip(row[1:], want):
            assert (cell == "--") if np.isnan(v) else float(cell) == pytest.approx(v, abs=0.005)
    with pytest.raises(ValueError, match="share their mu0"):
        other = gl.detection_study(gl.GearParameters(), [0.6e-3, 1.8e-3], [0.1],
                                   settings=gl.DetectionSettings(n_realisations=20), signals=("y_p", "x_p"),
                                   indicators=("fm4",))
        detection_by_model_table({**small_studies, "other": other})
