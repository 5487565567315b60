import numpy as np
import pytest

from gearlib import GearParameters, modal_analysis
from gearlib.solvers.periodic import floquet_multipliers, periodic_steady_state
from gearlib.studies.sweep import resonance_speeds, speed_sweep, stability_map

from .figure_checks import measured_mesh_period


def test_sweep_matches_single_steady_states(params):
    speeds = [600.0, 1485.0, 2400.0]
    sw = speed_sweep(params, speeds)
    for i, n in enumerate(speeds):
        ss = periodic_steady_state(params.replace(n_p_rpm=n))
        np.testing.assert_allclose(sw.amplitudes["y_p"][i], ss.harmonic_amplitudes("y_p"), rtol=1e-6)
        np.testing.assert_allclose(sw.amplitudes["x_p"][i], ss.harmonic_amplitudes("x_p"), rtol=1e-6)
    assert sw.stable.all()
    # The mesh frequency at each speed: one over the measured period of the stiffness wave.
    measured = [1.0 / measured_mesh_period(params.replace(n_p_rpm=n)) for n in speeds]
    np.testing.assert_allclose(sw.gmf_hz, measured, rtol=1e-9)
    assert sw.params is params
    np.testing.assert_allclose(sw.speeds_rpm, speeds, rtol=0)
    np.testing.assert_allclose(sw.spectral_radius, [abs(floquet_multipliers(params.replace(n_p_rpm=n))[0])
                                                    for n in speeds], rtol=1e-6)
    np.testing.assert_allclose(sw.mode_frequencies_hz, modal_analysis(params).frequencies_hz(), rtol=1e-12)


def test_resonance_speeds_put_a_mesh_order_on_a_mode(params):
    # At a resonance speed, k times the (measured) mesh frequency is a natural frequency.
    f_modes = modal_analysis(params).frequencies_hz()
    for k, speeds in resonance_speeds(params, orders=3).items():
        assert len(speeds) == len(f_modes)
        for n, f in zip(speeds, f_modes):
            assert k / measured_mesh_period(params.replace(n_p_rpm=float(n))) == pytest.approx(f, rel=1e-9)


def test_first_harmonic_peaks_near_a_resonance_speed(params):
    p = params.replace(mu0=0.0)
    speeds = np.linspace(500, 3000, 126)
    sw = speed_sweep(p, speeds, orders=1)
    n_peak = speeds[np.argmax(sw.amplitudes["y_p"][:, 0])]
    candidates = resonance_speeds(p, orders=1)[1]
    assert np.min(np.abs(candidates - n_peak)) < 0.08 * n_peak


def test_stability_map_finds_the_parametric_instability():
    # Without mesh damping and with light bearing damping, GMF near twice a natural frequency pumps
    # the mode (principal parametric resonance).
    base = GearParameters(zeta_mesh=0.0, zeta_bearing=0.002, k_bx=1e8, k_by=1e8)
    sm = stability_map(base, [1485.0, 1650.0], "mu0", [0.0])
    assert not sm.unstable[0, 0] and sm.unstable[0, 1]
    for j, n in enumerate([1485.0, 1650.0]):
        rho = np.abs(floquet_multipliers(base.replace(mu0=0.0, n_p_rpm=n))).max()
        assert sm.spectral_radius[0, j] == pytest.approx(rho, rel=1e-9)
    # damping removes it
    damped = stability_map(base, [1650.0], "zeta_mesh", [0.05])
    assert not damped.unstable.any()


def test_bad_inputs(params):
    with pytest.raises(ValueError, match="speeds_rpm"):
        speed_sweep(params, [-1.0])
    with pytest.raises(ValueError, match="dofs"):
        speed_sweep(params, [1000.0], dofs=("z",))
    with pytest.raises(ValueError, match="name"):
        stability_map(params, [1000.0], "nope", [1.0])
    with pytest.raises(ValueError, match="mu0"):
        stability_map(params, [1000.0], "mu0", [2.0])
