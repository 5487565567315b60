import numpy as np
import pytest

from gearlib import GearParameters
from gearlib.periodic import periodic_steady_state
from gearlib.sweep import resonance_speeds, speed_sweep, stability_map


def test_sweep_matches_single_steady_states(params):
    speeds = [600.0, 1485.0, 2400.0]
    sw = speed_sweep(params, speeds)
    for i, n in enumerate(speeds):
        ss = periodic_steady_state(params.replace(n_p_rpm=n))
        np.testing.assert_allclose(sw.amplitudes["y_p"][i], ss.harmonic_amplitudes("y_p"), rtol=1e-6)
        np.testing.assert_allclose(sw.amplitudes["x_p"][i], ss.harmonic_amplitudes("x_p"), rtol=1e-6)
    assert sw.stable.all()
    np.testing.assert_allclose(sw.gmf_hz, np.array(speeds) * params.z_p / 60)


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
