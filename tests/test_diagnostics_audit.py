"""The gaps a hand audit of the diagnostics, manufacturing and detection code found: each test states the
wrong step it would catch, and checks against a reference computed here independently (sums over
samples, SciPy's statistics, the formulas' definitions), not against the code under test."""

import math

import numpy as np
import pytest
from scipy import stats

import gearlib as gl
from gearlib.solvers import diagnostics as dg
from gearlib.solvers import indicators as ind

Z = 20          # an even tooth count, as the demodulation band's edge needs
N = 256         # samples per revolution: the Nyquist order 128 is not a mesh harmonic of 20
THETA = 2 * np.pi * np.arange(N) / N


def _tone(order, amplitude=1.0, phase=0.0):
    return amplitude * np.cos(order * THETA + phase)


def test_a_line_at_the_nyquist_order_is_weighted_once():
    # (-1)^n has mean square 1 and peak amplitude 1; weighting the Nyquist line like the others (twice)
    # would double its power in the residual variance and its amplitude in FM0's sum.
    x = _tone(N // 2) + _tone(Z)  # the Nyquist line and the first mesh harmonic
    d = dg.diagnostic_indicators(x, Z)
    assert d.residual_variance == pytest.approx(np.mean(_tone(N // 2) ** 2), rel=1e-12)
    assert np.mean(_tone(N // 2) ** 2) == pytest.approx(1.0, rel=1e-12)
    # with 16 teeth the Nyquist order 128 is the 8th mesh harmonic: removed from the residual
    x16 = _tone(N // 2) + _tone(50, 0.1)  # order 50 is no mesh harmonic of 16
    assert dg.diagnostic_indicators(x16, 16).residual_variance == pytest.approx(0.1**2 / 2, rel=1e-12)
    # and FM0's sum of mesh amplitudes counts it once: ptp / (1 + 1)
    x_mesh = _tone(N // 2) + _tone(16)
    assert dg.diagnostic_indicators(x_mesh, 16).fm0 == pytest.approx(np.ptp(x_mesh) / 2.0, rel=1e-12)


def test_fm0_of_several_mesh_harmonics_with_sidebands():
    # FM0 = peak-to-peak / sum of the mesh-harmonic amplitudes (Stewart 1977): with two harmonics and
    # sidebands, a sum over the wrong lines (sidebands included, or the first harmonic only) differs.
    x = _tone(Z, 1.0) + _tone(2 * Z, 0.6, 0.7) + _tone(3 * Z, 0.3, 1.9) + _tone(Z + 1, 0.2) + _tone(Z - 1, 0.15)
    assert dg.diagnostic_indicators(x, Z).fm0 == pytest.approx(np.ptp(x) / (1.0 + 0.6 + 0.3), rel=1e-12)


def test_energy_ratio_uses_the_difference_signal_not_the_residual():
    # With sidebands the residual (which keeps them) and the difference signal (which drops them) differ:
    # ER = RMS(difference) / RMS(regular) = (0.05 / sqrt 2) / (sqrt(1 + 0.5^2) / sqrt 2).
    x = _tone(Z) + _tone(2 * Z, 0.5) + _tone(Z + 1, 0.3) + _tone(Z - 1, 0.2) + _tone(7, 0.05)
    want = 0.05 / math.sqrt(1.0 + 0.25)
    assert dg.diagnostic_indicators(x, Z).energy_ratio == pytest.approx(want, rel=1e-12)
    residual_based = math.sqrt(0.3**2 + 0.2**2 + 0.05**2) / math.sqrt(1.25)
    assert abs(want - residual_based) > 0.1


def test_the_indicators_residual_is_residual_signal():
    rng = np.random.default_rng(4)
    x = _tone(Z) + _tone(2 * Z, 0.4) + _tone(1, 0.8) + _tone(2, 0.3) + 0.2 * rng.normal(size=(3, N)) + 5.0
    d = dg.diagnostic_indicators(x, Z)
    r = dg.residual_signal(x, Z)
    np.testing.assert_allclose(d.residual_variance, np.mean(r**2, axis=-1), rtol=1e-12)
    # NA4 without a reference is the residual's kurtosis about zero = about its mean (the residual has none)
    np.testing.assert_allclose(d.na4, stats.kurtosis(r, axis=-1, fisher=False), rtol=1e-10)
    np.testing.assert_allclose(np.mean(r, axis=-1), 0.0, atol=1e-12)


@pytest.mark.parametrize("z", [20, 21])
def test_the_demodulation_band_edges(z):
    # The band of harmonic k holds the orders within z / 2 of k z: for odd z, k z - (z-1)/2 .. k z + (z-1)/2;
    # for even z, k z - z/2 .. k z + z/2 - 1 (the order k z + z/2 belongs to the next band, so that
    # adjacent bands neither overlap nor leave a gap).
    centre = 2 * z
    lo = centre - z // 2
    hi = centre + (z - 1) // 2
    for order, inside in ((lo, True), (hi, True), (lo - 1, False), (hi + 1, False)):
        amp = dg.demodulate(_tone(order, 0.7), z, harmonic=2).amplitude
        np.testing.assert_allclose(amp, 0.7 if inside else 0.0, atol=1e-12, err_msg=f"order {order}")
    # the bands of harmonics 1, 2, 3 tile the orders between them
    covered = []
    for k in (1, 2, 3):
        for order in range(k * z - z, k * z + z):
            if np.mean(dg.demodulate(_tone(order), z, harmonic=k).amplitude) > 0.5:
                covered.append(order)
    assert sorted(covered) == list(range(z - z // 2, 3 * z + (z - 1) // 2 + 1))


def test_kurtosis_about_the_mean_in_both_modules():
    # A kurtosis taken about zero instead of the mean changes with an offset; both implementations must
    # equal SciPy's Pearson kurtosis for a signal with a large mean.
    rng = np.random.default_rng(1)
    x = rng.standard_t(5, size=2000) + 40.0
    want = stats.kurtosis(x, fisher=False)
    assert ind.kurtosis(x) == pytest.approx(want, rel=1e-10)
    assert float(dg.moment_kurtosis(x)) == pytest.approx(want, rel=1e-10)
    assert ind.condition_indicators(x[: 58 * 16], 58).kurtosis == pytest.approx(
        stats.kurtosis(x[: 58 * 16], fisher=False), rel=1e-10)


def test_iso_grade_steps_scale_every_tolerance_by_root_two():
    # ISO 1328: one grade multiplies f_pt, F_p (and F_r = 0.8 F_p) by sqrt 2; grade 5 is the formulas'.
    d, m = 2 * 40.1e-3, 2 * 40.1e-3 / 58
    g5 = gl.iso1328_tolerances(d, m, 5)
    assert g5.single_pitch == pytest.approx(1e-6 * (0.3 * (1e3 * m + 0.4 * math.sqrt(1e3 * d)) + 4.0), rel=1e-12)
    assert g5.cumulative_pitch == pytest.approx(1e-6 * (0.3 * 1e3 * m + 1.25 * math.sqrt(1e3 * d) + 7.0), rel=1e-12)
    for grade in range(0, 12):
        a, b = gl.iso1328_tolerances(d, m, grade), gl.iso1328_tolerances(d, m, grade + 1)
        for field in ("single_pitch", "cumulative_pitch", "runout"):
            assert getattr(b, field) / getattr(a, field) == pytest.approx(math.sqrt(2.0), rel=1e-12)
        assert b.runout == pytest.approx(0.8 * b.cumulative_pitch, rel=1e-12)


def test_eccentricity_phases_are_uniform_and_amplitudes_within_half_the_runout():
    p = gl.GearParameters()
    e = gl.manufacturing_errors(p, grade=6, n_realisations=4000, seed=3)
    for phase in (e.pinion_phase, e.gear_phase):
        assert np.all((phase >= 0.0) & (phase < 2 * np.pi))
        assert stats.kstest(phase / (2 * np.pi), "uniform").pvalue > 1e-3
    tol = gl.iso1328_tolerances(2 * p.r_p, 2 * p.r_p / p.z_p, 6)
    assert e.pinion_eccentricity.max() <= 0.5 * tol.runout
    assert stats.kstest(e.pinion_eccentricity / (0.5 * tol.runout), "uniform").pvalue > 1e-3
    # the pinion's and the gear's phases are drawn independently
    assert abs(stats.pearsonr(e.pinion_phase, e.gear_phase).statistic) < 0.1


@pytest.mark.parametrize(("z_p", "z_g", "want"), [(58, 47, 58 * 47), (40, 60, 120), (30, 45, 90), (24, 24, 24)])
def test_the_hunting_period_for_pairs_with_common_factors(z_p, z_g, want):
    m = 2e-3
    p = gl.GearParameters(z_p=z_p, z_g=z_g, r_p=z_p * m / 2, r_g=z_g * m / 2, h_a=m)
    assert gl.hunting_period(p) == want == math.lcm(z_p, z_g)


def test_noise_levels_are_the_standard_deviation_of_the_perfect_frictionless_gear():
    # sigma = std about the mean (not the RMS about zero) of the perfect frictionless healthy gear's pinion
    # Y acceleration (every accelerometer) or transmission error, over 10^(snr/20).
    p = gl.GearParameters(mu0=0.2)
    s = gl.DetectionSettings(snr_db=26.0)
    got = gl.noise_levels(p, s, ("y_p", "x_g", "transmission_error"))
    ss = gl.revolution_steady_state(gl.cracked_mesh(p.replace(mu0=0.0), 0.0).mesh,
                                    samples_per_period=s.samples_per_period)
    y = ss.acceleration[gl.dof_index("y_p")]
    te = ss.state[:, 0]
    assert got["y_p"] == pytest.approx(np.sqrt(np.mean((y - y.mean()) ** 2)) / 10 ** (26 / 20), rel=1e-12)
    assert got["x_g"] == got["y_p"]
    assert got["transmission_error"] == pytest.approx(np.std(te) / 10 ** (26 / 20), rel=1e-12)
    # about the mean: the transmission error has a large static mean that an RMS would count
    assert abs(te.mean()) > np.std(te)


def test_cracked_gears_na4_uses_the_healthy_reference():
    # NA4's denominator is the healthy gears' mean residual variance; a cracked gear judged against its
    # own variance would saturate like FM4. Rebuild one cracked value from its parts.
    p = gl.GearParameters()
    s = gl.DetectionSettings(n_realisations=20)
    depth = 1.5e-3
    st = gl.detection_study(p, [depth], [0.1], settings=s, signals=("y_p",), indicators=("na4",))
    q = p.replace(mu0=0.1)
    solve = dict(n_revolutions=s.n_revolutions, outputs=("y_p",), samples_per_period=s.samples_per_period,
                 panels_per_period=s.panels_per_period, gauss_points=s.gauss_points)
    sigma = gl.noise_levels(p, s, ("y_p",))["y_p"] / math.sqrt(s.n_revolutions)
    shape = (s.n_realisations, p.z_p * s.samples_per_period)
    h = gl.error_steady_state(gl.cracked_mesh(q, 0.0).mesh, gl.manufacturing_errors(p, s.grade, 20, seed=s.seed),
                              **solve).averages["y_p"]
    h = h + gl.noise_stream(s.seed, "y_p", "healthy").normal(0.0, sigma, size=shape)
    c = gl.error_steady_state(gl.cracked_mesh(q, depth).mesh, gl.manufacturing_errors(p, s.grade, 20, seed=s.seed + 1),
                              **solve).averages["y_p"]
    c = c + gl.noise_stream(s.seed, "y_p", "cracked").normal(0.0, sigma, size=shape)
    reference = np.mean(np.mean(dg.residual_signal(h, p.z_p) ** 2, axis=-1))
    r = dg.residual_signal(c, p.z_p)
    want = np.mean(r**4, axis=-1) / reference**2
    np.testing.assert_allclose(st.cracked[0, 0, 0, 0], want, rtol=1e-9)
    own = np.mean(r**4, axis=-1) / np.mean(r**2, axis=-1) ** 2
    assert not np.allclose(st.cracked[0, 0, 0, 0], own, rtol=1e-3)
