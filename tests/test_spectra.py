import numpy as np
import pytest

from gearlib.solvers.spectra import amplitude_spectrum, harmonic_amplitudes, peak_amplitude


def test_known_signal_amplitudes():
    f0, fs, n_periods = 1435.5, 1435.5 * 64, 20
    t = np.arange(n_periods * 64) / fs
    x = 3.0 + 2.0 * np.cos(2 * np.pi * f0 * t + 0.3) + 0.5 * np.sin(2 * np.pi * 3 * f0 * t)
    np.testing.assert_allclose(harmonic_amplitudes(x, 1 / fs, f0, 3), [2.0, 0.0, 0.5], atol=1e-12)
    spec = amplitude_spectrum(x, 1 / fs)
    assert spec.amplitude[0] == pytest.approx(3.0)  # DC is not doubled
    assert spec.frequency_hz[n_periods] == pytest.approx(f0)
    # 64 samples per period hit the crest of a cosine exactly: the peak of 2 cos is 2.
    assert peak_amplitude(2.0 * np.cos(2 * np.pi * f0 * t)) == pytest.approx(2.0, rel=1e-15)
    assert peak_amplitude([0.5, -7.0, 3.0]) == 7.0  # the largest magnitude, negative or not


def test_line_off_a_bin_leaks_and_whole_periods_do_not():
    # 10.5 periods of a unit cosine: no bin holds the line, its energy spreads (Parseval still holds).
    n = 256
    t = np.arange(n) / n
    spec = amplitude_spectrum(np.cos(2 * np.pi * 10.5 * t), 1.0 / n)
    assert spec.amplitude.max() < 0.7
    spec = amplitude_spectrum(np.cos(2 * np.pi * 10 * t), 1.0 / n)
    assert spec.amplitude[10] == pytest.approx(1.0, rel=1e-12)
    assert np.delete(spec.amplitude, 10).max() < 1e-12
    # Parseval for a real signal: mean square = DC^2 + sum of (amplitude^2 / 2) over the other bins.
    x = np.random.default_rng(0).normal(size=n)
    a = amplitude_spectrum(x, 1.0).amplitude
    assert np.mean(x**2) == pytest.approx(a[0] ** 2 + np.sum(a[1:-1] ** 2) / 2 + a[-1] ** 2, rel=1e-12)


def test_nyquist_bin_not_doubled():
    x = np.cos(np.pi * np.arange(16))  # alternating +1, -1: amplitude 1 at Nyquist
    assert amplitude_spectrum(x, 1.0).amplitude[-1] == pytest.approx(1.0)


def test_partial_period_is_rejected():
    t = np.arange(100) / 1000.0
    with pytest.raises(ValueError, match="whole number"):
        harmonic_amplitudes(np.sin(2 * np.pi * 33.0 * t), 1e-3, 33.0)


@pytest.mark.parametrize("bad", [[1.0], [1.0, np.nan, 2.0], np.ones((2, 2))])
def test_bad_signals(bad):
    with pytest.raises(ValueError):
        amplitude_spectrum(bad, 1e-3)


def test_bad_dt():
    with pytest.raises(ValueError, match="dt"):
        amplitude_spectrum(np.ones(8), 0.0)
