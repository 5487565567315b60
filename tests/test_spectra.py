import numpy as np
import pytest

from gearlib.spectra import amplitude_spectrum, harmonic_amplitudes, peak_amplitude


def test_known_signal_amplitudes():
    f0, fs, n_periods = 1435.5, 1435.5 * 64, 20
    t = np.arange(n_periods * 64) / fs
    x = 3.0 + 2.0 * np.cos(2 * np.pi * f0 * t + 0.3) + 0.5 * np.sin(2 * np.pi * 3 * f0 * t)
    np.testing.assert_allclose(harmonic_amplitudes(x, 1 / fs, f0, 3), [2.0, 0.0, 0.5], atol=1e-12)
    spec = amplitude_spectrum(x, 1 / fs)
    assert spec.amplitude[0] == pytest.approx(3.0)  # DC is not doubled
    assert spec.frequency_hz[n_periods] == pytest.approx(f0)
    assert peak_amplitude(x - 3.0) == pytest.approx(np.abs(x - 3.0).max())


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
