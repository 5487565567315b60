"""The reconstruction search: hypotheses scored against the paper's unit-free fingerprint."""

import math

import numpy as np
import pytest

import gearlib as gl
from gearlib.studies import reconstruction as rc

P = gl.GearParameters()


@pytest.fixture(scope="module")
def search():
    return gl.reconstruction_search(P)


def test_the_papers_own_numbers_score_zero():
    summary = rc._paper_summary()
    values = gl.fingerprint(summary)
    assert values == gl.FINGERPRINT
    errors = rc._log_errors(values)
    assert all(e == 0.0 for e in errors.values())
    # the Y peak ratio is a lower bound: more is no error, less is
    assert rc._log_errors({**values, "Y peak, with / without": 3.0})["Y peak, with / without"] == 0.0
    assert rc._log_errors({**values, "Y peak, with / without": 1.0})["Y peak, with / without"] == pytest.approx(
        math.log10(2.0))


def test_the_fingerprint_is_unit_free():
    """Scaling every amplitude (another unit) leaves the fingerprint alone."""
    summary = rc._paper_summary()
    scaled = {c: {d: {"peak": 7.0 * v["peak"], "harmonics": [7.0 * h for h in v["harmonics"]]}
                  for d, v in case.items()} for c, case in summary.items()}
    assert gl.fingerprint(scaled) == pytest.approx(gl.fingerprint(summary), rel=1e-12)


def test_ours_is_the_scorecards_numbers(search):
    ours = next(r for r in search if r.hypothesis.name == "ours")
    c = gl.friction_comparison(P)
    assert ours.summary["with_friction"]["y_p"]["harmonics"] == pytest.approx(c.with_.harmonic_amplitudes("y_p").tolist(), rel=1e-12)
    assert ours.values["Y peak, with / without"] == pytest.approx(c.ratio("y_p"), rel=1e-12)
    assert ours.control == 1.0


def test_every_hypothesis_has_its_frictionless_control(search):
    by_name = {r.hypothesis.name: r for r in search}
    # changes that act only through friction leave the frictionless model alone ...
    for name in ("Eq. 14 as printed", "no load sharing", "one pair only", "rpm in V_s", "pitch radius in the arms"):
        assert by_name[name].control == pytest.approx(1.0, rel=1e-12)
    # ... one that does not is exposed: the per-pair sum stiffens double contact before friction enters
    assert by_name["Eq. 8 per pair"].control > 1.5
    assert by_name["Eq. 12 as printed"].control != pytest.approx(1.0, rel=1e-3)


def test_no_hypothesis_doubles_the_y_peak_with_friction(search):
    stable = [r for r in search if r.stable]
    assert len(stable) >= len(gl.HYPOTHESES) - 1
    assert max(r.values["Y peak, with / without"] for r in stable) < gl.FRICTION_PEAK_FACTOR


def test_arms_in_mm_have_no_steady_state(search):
    r = next(r for r in search if r.hypothesis.name == "arms in mm")
    assert not r.stable and math.isinf(r.score) and "instability" in r.note


def test_a_pair_is_found_by_its_name_and_a_bad_name_says_what_is_valid():
    pair = rc._named("one pair only + gear plotted")
    assert pair.changes == {"friction_load_sharing": "single-pair"} and pair.quantity == "gear acceleration"
    with pytest.raises(ValueError, match="'velocity plotted \\+ gear plotted' is unknown"):
        rc._named("velocity plotted + gear plotted")  # two quantities cannot be plotted at once


def test_the_stored_best_is_the_searchs_winner(search):
    assert search[0].hypothesis.name == gl.BEST_RECONSTRUCTION
    assert [r.score for r in search] == sorted(r.score for r in search)


def test_the_best_reconstruction_agrees_with_a_time_integration(search):
    """Its numbers from the exact steady state, checked against solve_ivp from equilibrium. The run's
    FFT lines carry the aliases of the jumps of the acceleration (first order in the sampling step):
    512 samples per mesh period keep them below 1 %."""
    best = search[0]
    assert best.method == "periodic"
    runs = [gl.simulate(best.params.replace(mu0=m), t_end=0.04, method="LSODA", rtol=1e-9, samples_per_period=512)
            for m in (0.0, best.params.mu0)]
    summary = gl.response_summary(*runs, best.hypothesis.quantity)
    for case in ("without_friction", "with_friction"):
        for dof in ("y_p", "x_p"):
            np.testing.assert_allclose(summary[case][dof]["harmonics"], best.summary[case][dof]["harmonics"],
                                       rtol=0.01, atol=1e-6 * max(best.summary[case]["y_p"]["harmonics"]))


def test_the_quantities_read_what_they_say():
    ss = gl.periodic_steady_state(P)
    vel = gl.response_summary(ss, ss, "velocity")["with_friction"]["y_p"]
    acc = ss.harmonic_amplitudes("y_p")
    w = 2 * math.pi * ss.time_base.gmf_hz * np.arange(1, 4)
    np.testing.assert_allclose(vel["harmonics"], acc / w, rtol=1e-12)
    rel = gl.response_summary(ss, ss, "relative acceleration")["with_friction"]["y_p"]
    np.testing.assert_allclose(rel["harmonics"], 2 * np.abs(ss.harmonics[2, :3] - ss.harmonics[3, :3]), rtol=1e-12)
    with pytest.raises(ValueError, match="quantity='jerk' is invalid"):
        gl.response_summary(ss, ss, "jerk")
