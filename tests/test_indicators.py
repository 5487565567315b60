"""Condition indicators on signals whose answers are known analytically."""

import math

import numpy as np
import pytest

from gearlib.solvers.indicators import ConditionIndicators, condition_indicators, difference_signal, kurtosis, order_amplitudes

Z = 58  # teeth of the watched gear
N = Z * 64  # samples per revolution
THETA = 2 * np.pi * np.arange(N) / N  # shaft angle of each sample


def test_pure_sinusoid():
    a = 2.5
    ci = condition_indicators(a * np.cos(7 * THETA), Z)
    assert ci.rms == pytest.approx(a / math.sqrt(2), rel=1e-12)
    assert ci.peak == pytest.approx(a, rel=1e-12)
    assert ci.peak_to_peak == pytest.approx(2 * a, rel=1e-12)
    assert ci.crest_factor == pytest.approx(math.sqrt(2), rel=1e-12)
    assert ci.kurtosis == pytest.approx(1.5, rel=1e-12)
    assert order_amplitudes(a * np.cos(7 * THETA + 0.3))[7] == pytest.approx(a, rel=1e-12)


def test_gaussian_signal_has_kurtosis_and_fm4_near_three():
    x = np.random.default_rng(1).standard_normal(1 << 14)
    ci = condition_indicators(x, Z)
    assert ci.kurtosis == pytest.approx(3.0, abs=0.15)
    assert ci.fm4 == pytest.approx(3.0, abs=0.15)


def test_pure_meshing_signal_has_no_difference_signal():
    # Mesh harmonics with first-order sidebands and shaft orders 1, 2: all regular components.
    x = (np.cos(Z * THETA) + 0.4 * np.cos(2 * Z * THETA + 1.0) + 0.1 * np.cos(3 * Z * THETA - 0.5)
         + 0.05 * np.cos((Z - 1) * THETA) + 0.02 * np.cos((2 * Z + 1) * THETA) + 0.3 * np.cos(THETA)
         + 0.2 * np.cos(2 * THETA + 0.7) + 0.8)
    ci = condition_indicators(x, Z)
    assert ci.difference_rms < 1e-12 * ci.rms
    assert ci.fm4 == 0.0  # documented: no difference signal, no NaN
    assert ci.kurtosis > 0.0


def test_once_per_revolution_impulse_raises_fm4_and_kurtosis():
    tone = np.cos(Z * THETA)
    impulse = np.zeros(N)
    impulse[100] = 5.0
    healthy, damaged = condition_indicators(tone, Z), condition_indicators(tone + impulse, Z)
    assert healthy.fm4 == 0.0 and healthy.kurtosis == pytest.approx(1.5, rel=1e-12)
    # The meshing tone dominates the raw signal: its kurtosis rises only a little ...
    assert healthy.kurtosis + 0.2 < damaged.kurtosis < 3.0
    # ... while the difference signal is nearly the impulse alone: its kurtosis is of the order of N.
    assert damaged.fm4 > 0.5 * N
    assert damaged.crest_factor > healthy.crest_factor


def test_amplitude_modulation_gives_sidebands_of_half_the_depth():
    m = 0.3
    x = (1 + m * np.cos(THETA + 0.4)) * (np.cos(Z * THETA) + 0.5 * np.cos(2 * Z * THETA + 1.1))
    ci = condition_indicators(x, Z, n_harmonics=2, n_sidebands=3)
    np.testing.assert_allclose(ci.harmonic_amplitudes, [1.0, 0.5], rtol=1e-12)
    np.testing.assert_allclose(ci.sideband_levels[:, 0, :], m / 2, rtol=1e-12)
    np.testing.assert_allclose(ci.sideband_levels[:, 1:, :], 0.0, atol=1e-12)
    assert ci.sideband_level(2, 1, "upper") == pytest.approx(m / 2, rel=1e-12)
    assert ci.sideband_level(1, 1) == pytest.approx(m / 2, rel=1e-12)
    assert ci.sideband_index == pytest.approx(m / 2, rel=1e-12)
    assert ci.sideband_level_factor == pytest.approx(m / np.std(x), rel=1e-12)
    assert ci.fm4 == 0.0  # first-order sidebands are regular components


def test_difference_signal_keeps_only_irregular_orders():
    extra = 0.2 * np.cos(10 * THETA + 0.3) + 0.1 * np.cos((Z + 2) * THETA)
    x = np.cos(Z * THETA) + 0.3 * np.cos((Z + 1) * THETA) + 0.5 * np.cos(THETA) + extra + 1.0
    np.testing.assert_allclose(difference_signal(x, Z), extra, atol=1e-13)
    # With no low shaft orders removed, order 1 stays.
    np.testing.assert_allclose(difference_signal(x, Z, low_shaft_orders=0), extra + 0.5 * np.cos(THETA), atol=1e-13)


def test_zero_signal_is_nan_free_except_levels():
    ci = condition_indicators(np.zeros(N), Z)
    assert isinstance(ci, ConditionIndicators)
    for name in ("rms", "peak", "crest_factor", "kurtosis", "fm4", "difference_rms", "sideband_index",
                 "sideband_level_factor"):
        assert getattr(ci, name) == 0.0, name
    assert np.all(np.isnan(ci.sideband_levels))  # no harmonic to be relative to
    assert kurtosis(np.full(16, 0.1)) == 0.0


def test_single_tooth_gear_has_only_regular_components():
    assert condition_indicators(np.cos(3 * THETA) + np.cos(5 * THETA), 1).fm4 == 0.0


@pytest.mark.parametrize(
    ("signal", "kwargs", "match"),
    [
        (np.ones(4), {}, "at least 8 samples"),
        (np.ones((8, 8)), {}, "1-D"),
        (np.append(np.ones(N - 1), np.nan), {}, "NaN"),
        (np.ones(N), {"n_teeth": 0}, "n_teeth"),
        (np.ones(N), {"n_teeth": 2.5}, "n_teeth"),
        (np.ones(128), {}, "Nyquist"),
        (np.ones(N), {"n_harmonics": 32}, "n_harmonics=32"),
        (np.ones(N), {"n_sidebands": 0}, "n_sidebands"),
        (np.ones(N), {"zero_tol": -1.0}, "zero_tol"),
        (np.ones(N), {"low_shaft_orders": -1}, "low_shaft_orders"),
    ],
)
def test_bad_input(signal, kwargs, match):
    kwargs = {"n_teeth": Z, **kwargs}
    with pytest.raises(ValueError, match=match):
        condition_indicators(signal, **kwargs)


def test_bad_sideband_query():
    ci = condition_indicators(np.cos(Z * THETA), Z)
    with pytest.raises(ValueError, match="harmonic"):
        ci.sideband_level(4, 1)
    with pytest.raises(ValueError, match="side"):
        ci.sideband_level(1, 1, "both")
