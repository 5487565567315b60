"""The detection study: thresholds from healthy gears, detection probabilities, smallest detectable cracks."""

from dataclasses import replace

import numpy as np
import pytest

import gearlib as gl
from gearlib.solvers.error_response import error_steady_state

P = gl.GearParameters()
SMALL = gl.DetectionSettings(n_realisations=40, n_revolutions=5)


@pytest.fixture(scope="module")
def study():
    return gl.detection_study(P, [0.3e-3, 1.2e-3, 2.0e-3], settings=SMALL)


def test_without_friction_x_carries_nothing_but_noise(study):
    # x is decoupled from the mesh without friction: the averages are exactly zero, cracked or not
    mesh = gl.cracked_mesh(P.replace(mu0=0.0), 2.0e-3).mesh
    es = error_steady_state(mesh, gl.manufacturing_errors(P, 6, 3), n_revolutions=2, outputs=("x_p", "x_g"))
    assert np.all(es.averages["x_p"] == 0.0) and np.all(es.averages["x_g"] == 0.0)
    # so no crack is found in X without friction: detection stays at chance for every depth
    i0 = list(study.mu0).index(0.0)
    for sig in ("x_p", "x_g"):
        k = study.signals.index(sig)
        assert np.all(study.probability_of_detection[i0, k] < 0.5)
        assert np.all(np.isnan(study.smallest_detectable[i0, k]))


def test_the_deepest_crack_is_found_in_y_and_the_shallowest_is_not(study):
    k, m = study.index("y_p", "fm4")
    pod = study.probability_of_detection[:, k, m]
    assert np.all(pod[:, -1] == 1.0) and np.all(pod[:, 0] < 0.5)
    assert np.all(study.smallest_detectable[:, k, m] == study.depths[-1]) or \
        np.all(study.smallest_detectable[:, k, m] <= study.depths[-1])
    # thresholds sit at the (1 - false alarm) quantile of the healthy gears
    assert np.all(np.abs(study.false_alarm_rate - SMALL.false_alarm) <= 1.0 / SMALL.n_realisations + 1e-12)


def test_less_noise_and_finer_gears_find_smaller_cracks():
    depths = np.linspace(0.6e-3, 2.0e-3, 8)

    def run(**kw):
        settings = gl.DetectionSettings(n_realisations=40, n_revolutions=5, **kw)
        return gl.detection_study(P, depths, [0.1], settings=settings, signals=("y_p",), indicators=("fm4",))
    noisy, quiet, fine = run(), run(snr_db=40.0), run(grade=2)
    assert quiet.noise_rms["y_p"] == pytest.approx(noisy.noise_rms["y_p"] / 10, rel=1e-12)
    # the same draws, scaled by 1/10: the smallest detectable crack is no deeper, and the deepest cracks
    # are always found (below detectability the share above the threshold is the false-alarm rate's
    # sampling noise, which is why the whole curve is not compared)
    assert quiet.smallest_detectable[0, 0, 0] <= noisy.smallest_detectable[0, 0, 0]
    assert np.all(quiet.probability_of_detection[0, 0, 0, -2:] == 1.0)
    # at 20 dB the gears' own errors, not the sensor, set the limit: a finer grade finds smaller cracks
    assert fine.smallest_detectable[0, 0, 0] < noisy.smallest_detectable[0, 0, 0]


def test_smallest_detectable_is_where_detection_stays_up():
    s = gl.DetectionSettings(n_realisations=20, detection=0.9)
    depths = np.array([1.0, 2.0, 3.0, 4.0]) * 1e-4
    healthy = np.zeros((1, 1, 1, 20))
    # depth 2 is detected by chance, depth 3 not, depths 3.. detected from 4 on
    pod_rows = [0.0, 1.0, 0.5, 1.0]
    cracked = np.array([[[[np.where(np.arange(20) < 20 * r, 1.0, -1.0) for r in pod_rows]]]])
    st = gl.DetectionStudy(P, s, depths, np.array([0.1]), ("y_p",), ("fm4",), {"y_p": 1.0}, healthy, cracked,
                           np.zeros((1, 1, 1)))
    np.testing.assert_allclose(st.probability_of_detection[0, 0, 0], pod_rows)
    assert st.smallest_detectable[0, 0, 0] == 4e-4
    assert st.best_indicator("y_p")[0] == 4e-4


def test_the_studys_quadrature_matches_the_solvers_defaults():
    mesh = gl.cracked_mesh(P, 1.0e-3).mesh
    err = gl.manufacturing_errors(P, 6, 4, seed=9)
    fine = error_steady_state(mesh, err, n_revolutions=2, samples_per_period=16)
    coarse = error_steady_state(mesh, err, n_revolutions=2, samples_per_period=16,
                                panels_per_period=SMALL.panels_per_period, gauss_points=SMALL.gauss_points)
    # 8 panels of 4 points: about 1e-6 of the signal (1.1e-6 at y_g), converging at the rule's order
    # (1e-7 at 16 panels); the noise a study adds is 1e-1 of it
    for name in fine.averages:
        a, b = fine.averages[name], coarse.averages[name]
        assert np.abs(a - b).max() < 2e-6 * np.abs(a).max()


def test_bad_settings_and_inputs_name_what_is_valid():
    with pytest.raises(ValueError, match="snr_db=100.0 is invalid"):
        gl.DetectionSettings(snr_db=100.0)
    with pytest.raises(ValueError, match="n_realisations=5 is invalid"):
        gl.DetectionSettings(n_realisations=5)
    with pytest.raises(ValueError, match="false_alarm=0.7 is invalid"):
        gl.DetectionSettings(false_alarm=0.7)
    with pytest.raises(ValueError, match="depths=.*increasing positive"):
        gl.detection_study(P, [1e-3, 0.5e-3], settings=SMALL)
    with pytest.raises(ValueError, match="depth=.*out of range"):
        gl.detection_study(P, [1e-3, 9e-3], settings=SMALL)
    with pytest.raises(ValueError, match="signals=.*invalid"):
        gl.detection_study(P, [1e-3], settings=SMALL, signals=("z_p",))


def test_a_number_reproduces_from_any_call_that_asks_for_it():
    # one noise stream per signal and role: asking for more signals or friction coefficients changes
    # nothing of what was asked before (the audit found Y's answer moving with the signals requested)
    s = gl.DetectionSettings(n_realisations=20)
    depths = [0.8e-3, 1.6e-3]
    alone = gl.detection_study(P, depths, [0.1], settings=s, signals=("y_p",), indicators=("fm4", "na4"))
    more = gl.detection_study(P, depths, [0.0, 0.1], settings=s, signals=("x_p", "transmission_error", "y_p"),
                              indicators=("fm4", "na4"))
    np.testing.assert_array_equal(alone.healthy[0, 0], more.healthy[1, 2])
    np.testing.assert_array_equal(alone.cracked[0, 0], more.cracked[1, 2])
    np.testing.assert_array_equal(alone.thresholds[0, 0], more.thresholds[1, 2])
    # the streams differ between signals and roles, and follow the seed
    draws = {(sig, role): gl.noise_stream(s.seed, sig, role).normal(size=4)
             for sig in gl.DETECTION_SIGNALS for role in gl.NOISE_ROLES}
    assert len({tuple(v) for v in draws.values()}) == len(draws)
    np.testing.assert_array_equal(gl.noise_stream(7, "y_p", "healthy").normal(size=3),
                                  gl.noise_stream(7, "y_p", "healthy").normal(size=3))
    with pytest.raises(ValueError, match="role='both' are invalid"):
        gl.noise_stream(1, "y_p", "both")


def _synthetic(R=2000, seed=0, shift=(0.0, 0.5, 1.0, 2.0)):
    """A study of three correlated indicators on one signal, healthy and validation from one law."""
    rng = np.random.default_rng(seed)
    cov = [[1.0, 0.6, 0.2], [0.6, 1.0, 0.4], [0.2, 0.4, 1.0]]
    healthy = rng.multivariate_normal(np.zeros(3), cov, size=R).T[None, None]
    validation = rng.multivariate_normal(np.zeros(3), cov, size=R).T[None, None]
    cracked = np.stack([rng.multivariate_normal(np.full(3, d), cov, size=R).T for d in shift], axis=1)[None, None]
    s = gl.DetectionSettings(n_realisations=R, false_alarm=0.05)
    thresholds = np.quantile(healthy, 0.95, axis=-1)
    return gl.DetectionStudy(P, s, np.array([0.5, 1.0, 1.5, 2.0]) * 1e-3, np.array([0.1]), ("y_p",),
                             ("fm0", "fm4", "na4"), {"y_p": 1.0}, healthy, cracked, thresholds,
                             validation=validation)


def test_familywise_thresholds_hold_the_rate_of_any_alarm():
    st = _synthetic()
    fw = st.familywise_thresholds[0, 0]
    assert np.all(fw >= st.thresholds[0, 0])  # stricter than each indicator alone
    any_alarm = np.any(st.healthy[0, 0] > fw[:, None], axis=0).mean()
    assert any_alarm == pytest.approx(0.05, abs=2.0 / 2000)
    # one indicator at 5 % each lets 'some' alarm reach far more than 5 % (the audit's 16-21 %)
    assert np.any(st.healthy[0, 0] > st.thresholds[0, 0][:, None], axis=0).mean() > 0.08
    # on independent healthy gears the familywise rate is within its exact 95 % interval of 5 %
    rate, (lo, hi) = st.false_alarm_check("y_p")
    assert lo <= 0.05 <= hi and hi - lo < 0.03
    rate1, _ = st.false_alarm_check("y_p", "fm4")
    assert rate1 == np.mean(st.validation[0, 0, 1] > st.thresholds[0, 0, 1])


def test_hits_and_the_pod_curve_of_a_study():
    st = _synthetic(R=400)
    np.testing.assert_array_equal(st.hits("y_p", "na4"), (st.cracked[0, 0, 2] > st.thresholds[0, 0, 2]).sum(axis=-1))
    fw = st.familywise_thresholds[0, 0]
    np.testing.assert_array_equal(st.hits("y_p"), np.any(st.cracked[0, 0] > fw[:, None, None], axis=0).sum(axis=-1))
    c = st.pod_curve("y_p")
    floor = np.any(st.healthy[0, 0] > fw[:, None], axis=0).mean()
    ref = gl.fit_pod(st.depths, st.hits("y_p"), np.full(4, 400), floor=floor)
    assert c.floor == floor
    assert (c.a90, c.a90_95) == (ref.a90, ref.a90_95)
    assert c.converged and st.depths[0] < c.a90 < c.a90_95
    no_check = gl.DetectionStudy(*[getattr(st, f) for f in ("params", "settings", "depths", "mu0", "signals",
                                                            "indicators", "noise_rms", "healthy", "cracked",
                                                            "thresholds")])
    with pytest.raises(ValueError, match="no independent healthy set"):
        no_check.false_alarm_check("y_p")


def test_the_study_draws_its_validation_gears_independently():
    s = gl.DetectionSettings(n_realisations=20)
    st = gl.detection_study(P, [1.0e-3, 2.0e-3], [0.1], settings=s, signals=("y_p",), indicators=("fm4", "na4"))
    assert st.validation.shape == st.healthy.shape
    assert not np.allclose(st.validation, st.healthy)
    rate, (lo, hi) = st.false_alarm_check("y_p")
    assert 0.0 <= lo <= rate <= hi <= 1.0
    assert gl.detection_study(P, [1.0e-3], [0.1], settings=s, signals=("y_p",), indicators=("fm4",),
                              validation=False).validation.size == 0


def test_pod_curve_figure_draws_the_hits_and_the_fitted_curve():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from gearlib.figures import pod_curve_figure, pod_table

    st = _synthetic(R=400, shift=(0.0, 1.0, 2.0, 3.5))
    fig = pod_curve_figure(st, signals=("y_p",), mu_indices=(0,))
    try:
        ax = fig.axes[0]
        points, curve = ax.get_lines()[:2]
        np.testing.assert_allclose(points.get_ydata(), st.hits("y_p") / 400, rtol=1e-15)
        np.testing.assert_allclose(points.get_xdata(), st.depths * 1e3, rtol=1e-15)
        c = st.pod_curve("y_p")
        np.testing.assert_allclose(curve.get_ydata(), c.pod(np.asarray(curve.get_xdata()) * 1e-3), rtol=1e-12)
    finally:
        plt.close(fig)
    rows = pod_table(st, signals=("y_p",)).splitlines()
    assert c.converged and c.a90_95 < st.depths[-1]
    assert rows[2].split("|")[3].strip() == f"{c.a90 * 1e3:.2f}"
    rate, (lo, hi) = st.false_alarm_check("y_p")
    assert rows[2].split("|")[5].strip() == f"{100 * rate:.1f} ({100 * lo:.1f}-{100 * hi:.1f})"


def test_the_noise_models_by_their_definitions():
    p = gl.GearParameters(mu0=0.2)
    sigs = ("y_p", "x_p", "transmission_error")
    floor = gl.noise_levels(p, gl.DetectionSettings(noise_model="sensor-floor"), sigs)
    g = gl.gear_geometry(p)
    step = 2 * np.pi / 20000
    assert floor["y_p"] == floor["x_p"] == pytest.approx(0.00015 * 9.80665, rel=1e-15)
    assert floor["transmission_error"] == pytest.approx(np.hypot(g.r_bp * step, g.r_bg * step) / np.sqrt(12), rel=1e-14)
    own = gl.noise_levels(p, gl.DetectionSettings(noise_model="per-channel", snr_db=20.0), sigs)
    ss = gl.revolution_steady_state(gl.cracked_mesh(p, 0.0).mesh, samples_per_period=16)
    for name in ("y_p", "x_p"):
        assert own[name] == pytest.approx(np.std(ss.acceleration[gl.dof_index(name)]) / 10.0, rel=1e-12)
    # X without friction has no signal: no noise either, and the study says "not found", no crash
    assert gl.noise_levels(p.replace(mu0=0.0), gl.DetectionSettings(noise_model="per-channel"), ("x_p",))["x_p"] == 0.0
    st = gl.detection_study(p, [1.0e-3, 2.0e-3], [0.0, 0.2], signals=("x_p",), indicators=("fm4", "na4"),
                            settings=gl.DetectionSettings(n_realisations=20, noise_model="per-channel"))
    assert np.all(np.isnan(st.healthy[0])) and np.all(st.hits("x_p", None, 0) == 0)
    assert not st.pod_curve("x_p", None, 0).converged
    assert np.all(np.isfinite(st.healthy[1])) and st.noise_sigma[1, 0] > 0.0 == st.noise_sigma[0, 0]
    with pytest.raises(ValueError, match="noise_model='loud' is invalid"):
        gl.DetectionSettings(noise_model="loud")


def test_the_indicator_spread_figure_shows_the_studys_own_values():
    import matplotlib

    matplotlib.use("Agg")
    from gearlib.figures import indicator_spread_figure

    st = _synthetic(R=400)
    fig = indicator_spread_figure(st, "fm4", 1.5e-3, signals=("y_p",))
    ax = fig.axes[0]
    healthy, cracked = (p for p in ax.patches[:2])
    i, m = st.index("y_p", "fm4")
    # the stairs hold the counts of the study's healthy and cracked (third depth) values
    h_counts = np.asarray(healthy.get_data().values)
    c_counts = np.asarray(cracked.get_data().values)
    assert h_counts.sum() == 400 and c_counts.sum() == 400
    threshold = next(ln for ln in ax.get_lines() if ln.get_label() == "threshold")
    assert threshold.get_xdata()[0] == pytest.approx(st.thresholds[0, i, m], rel=1e-15)
    pod = float(np.mean(st.cracked[0, i, m, 2] > st.thresholds[0, i, m]))
    assert f"detected {pod:.0%}" in ax.get_title()
    with pytest.raises(ValueError, match="depth=0.0011 m is not one of the study's depths"):
        indicator_spread_figure(st, "fm4", 1.1e-3, signals=("y_p",))


def test_the_detection_widget_takes_the_noise_model():
    from gearlib.widgets.detection import _NOISE_LABELS, detection_widget

    assert set(_NOISE_LABELS) == set(gl.NOISE_MODELS)
    box = detection_widget(n_realisations=20)
    controls = box.children[0].children
    noise = next(c for c in controls if getattr(c, "description", "") == "noise")
    snr = next(c for c in controls if "SNR" in getattr(c, "description", ""))
    status = box.children[1]
    assert not snr.disabled and "one level for all" in status.value
    noise.value = "sensor-floor"
    floor = gl.SENSOR_FLOOR["acceleration_rms"]
    assert snr.disabled and f"Y {floor:.3g}, X {floor:.3g}" in status.value  # the same on every accelerometer
    noise.value = "per-channel"
    own = gl.noise_levels(P, gl.DetectionSettings(noise_model="per-channel"), ("y_p", "x_p"))
    assert not snr.disabled and f"X {own['x_p']:.3g}" in status.value


def test_the_same_gear_baseline_judges_each_gear_against_its_own_history():
    """Gear r's healthy value is its record's departure from its own healthy history (K records that
    differ by the noise alone), in the history's standard deviations; its cracked value likewise. Built
    here by hand for one gear from the solver, the errors and the noise streams."""
    from gearlib.model.manufacturing import manufacturing_errors
    from gearlib.solvers.diagnostics import diagnostic_indicators

    s = gl.DetectionSettings(n_realisations=20, baseline="same-gear", baseline_records=12, seed=5)
    q = 1.5e-3
    st = gl.detection_study(P, [q], [0.1], settings=s, signals=("y_p",), indicators=("fm4", "na4"),
                            validation=False)
    errors = manufacturing_errors(P, s.grade, 20, seed=s.seed + 1)  # the cracked gears' own
    solve = dict(n_revolutions=s.n_revolutions, outputs=("y_p",), samples_per_period=s.samples_per_period,
                 panels_per_period=s.panels_per_period, gauss_points=s.gauss_points)
    own = error_steady_state(gl.cracked_mesh(P, 0.0).mesh, errors, **solve).averages["y_p"][0]
    cracked = error_steady_state(gl.cracked_mesh(P, q).mesh, errors, **solve).averages["y_p"][0]
    sigma = gl.noise_levels(P, s, ("y_p",))["y_p"] / np.sqrt(s.n_revolutions)
    n = own.size
    history = own + sigma * gl.noise_stream(s.seed, "y_p", "baseline").normal(size=(20, 12, n))[0]
    record = own + sigma * gl.noise_stream(s.seed, "y_p", "healthy").normal(size=(20, n))[0]
    crack = cracked + sigma * gl.noise_stream(s.seed, "y_p", "cracked").normal(size=(20, n))[0]
    ref = diagnostic_indicators(history, P.z_p).residual_variance.mean()
    past = diagnostic_indicators(history, P.z_p, reference_variance=ref)
    for m, name in enumerate(("fm4", "na4")):
        mean, std = past.value(name).mean(), past.value(name).std(ddof=1)
        for values, x in ((st.healthy[0, 0, m, 0], record), (st.cracked[0, 0, m, 0, 0], crack)):
            v = diagnostic_indicators(x, P.z_p, reference_variance=ref).value(name)
            assert values == pytest.approx((v - mean) / std, rel=1e-9)
    with pytest.raises(ValueError, match="baseline='own' is invalid"):
        gl.DetectionSettings(baseline="own")


def test_the_removed_low_orders_reach_the_indicators():
    """low_shaft_orders is passed to the indicators: the study's FM4 of a healthy gear is that of
    diagnostic_indicators with the same orders removed, and differs from the default's."""
    s0 = gl.DetectionSettings(n_realisations=20, low_shaft_orders=0)
    a = gl.detection_study(P, [1.0e-3], [0.1], settings=s0, signals=("transmission_error",),
                           indicators=("fm4",), validation=False)
    b = gl.detection_study(P, [1.0e-3], [0.1], settings=replace(s0, low_shaft_orders=2),
                           signals=("transmission_error",), indicators=("fm4",), validation=False)
    assert not np.allclose(a.healthy, b.healthy)
    # by hand for the first healthy gear: its record, its FM4 with no low orders removed
    from gearlib.model.manufacturing import manufacturing_errors
    from gearlib.solvers.diagnostics import diagnostic_indicators

    errors = manufacturing_errors(P, s0.grade, 20, seed=s0.seed)
    avg = error_steady_state(gl.cracked_mesh(P, 0.0).mesh, errors, n_revolutions=s0.n_revolutions,
                             outputs=("transmission_error",), samples_per_period=s0.samples_per_period,
                             panels_per_period=s0.panels_per_period,
                             gauss_points=s0.gauss_points).averages["transmission_error"][0]
    sigma = gl.noise_levels(P, s0, ("transmission_error",))["transmission_error"] / np.sqrt(s0.n_revolutions)
    record = avg + sigma * gl.noise_stream(s0.seed, "transmission_error", "healthy").normal(size=(20, avg.size))[0]
    fm4 = diagnostic_indicators(record, P.z_p, low_shaft_orders=0).fm4
    assert a.healthy[0, 0, 0, 0] == pytest.approx(float(fm4), rel=1e-9)
    with pytest.raises(ValueError, match="low_shaft_orders=11 is invalid"):
        gl.DetectionSettings(low_shaft_orders=11)


def test_the_real_gear_spectrum_is_in_db_against_each_signals_mesh_line():
    from matplotlib.collections import LineCollection

    from gearlib.figures.detection import SPECTRUM_FLOOR_DB, real_gear_spectrum_figure

    z, n = 58, 58 * 16
    t = np.arange(n) / n
    mesh = 3.0 * np.cos(2 * np.pi * z * t)
    signals = [mesh + 0.03 * np.cos(2 * np.pi * (z + 1) * t),  # a sideband 40 dB down
               2.0 * mesh + 0.2 * np.cos(2 * np.pi * (z - 2) * t),  # 2 x 3 = 6 against 0.2: -29.5 dB
               mesh]  # nothing but the mesh line: every other line at the floor
    fig = real_gear_spectrum_figure(*signals, z, 24.75, width=3)
    bars = [c for c in fig.axes[0].collections if isinstance(c, LineCollection)]
    tops = [{round(seg[0][0] - shift): seg[1][1] for seg in c.get_segments()}
            for c, shift in zip(bars, (-0.25, 0.0, 0.25))]
    assert tops[0][z] == pytest.approx(0.0, abs=1e-9) and tops[0][z + 1] == pytest.approx(-40.0, abs=1e-6)
    assert tops[1][z - 2] == pytest.approx(20 * np.log10(0.2 / 6.0), abs=1e-6)
    assert tops[2][z] == pytest.approx(0.0, abs=1e-9)
    assert tops[2][z + 3] == SPECTRUM_FLOOR_DB
    assert "dB" in fig.axes[0].get_ylabel()
