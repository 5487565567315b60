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


def test_no_reading_doubles_the_y_peak_through_friction(search):
    """Applied to both runs alike, no reading (nor pair) doubles Y; the friction-run-only readings that
    do are code changes: their friction run's code at mu0 = 0 gives the same ratio (the code control)."""
    stable = [r for r in search if r.stable]
    assert len(stable) >= len(gl.HYPOTHESES) - 1
    both = [r for r in stable if all(x.run == "both" for x in r.hypothesis.readings)]
    assert max(r.values["Y peak, with / without"] for r in both) < gl.FRICTION_PEAK_FACTOR
    doubling = [r for r in stable if r.values["Y peak, with / without"] >= gl.FRICTION_PEAK_FACTOR]
    assert doubling  # the run-specific readings find the paper's ratio ...
    for r in doubling:  # ... and none of them needs friction for it
        assert r.code_control == pytest.approx(r.values["Y peak, with / without"], rel=0.05)


def test_a_reading_in_one_run_leaves_the_other_run_as_derived(search):
    by_name = {r.hypothesis.name: r for r in search}
    ours, both, only = (by_name[n] for n in ("ours", "Eq. 8 per pair", "Eq. 8 per pair (friction run only)"))
    assert only.params_without == P.replace(mu0=0.0)
    assert only.params == P.replace(mesh_force_form="per-pair-sum")
    assert only.summary["without_friction"] == ours.summary["without_friction"]
    assert only.summary["with_friction"] == both.summary["with_friction"]
    assert only.control == 1.0 and both.control > 1.5
    # the frictionless-run-only reading: the other way round
    rev = by_name["Eq. 8 per pair (frictionless run only)"]
    assert rev.summary["with_friction"] == ours.summary["with_friction"]
    assert rev.summary["without_friction"] == both.summary["without_friction"]
    # a reading that changes friction terms only has no run variants (they would repeat it, or 'ours')
    assert "one pair only (friction run only)" not in gl.HYPOTHESES
    assert "velocity plotted (friction run only)" not in gl.HYPOTHESES  # its ratios would carry a unit


def test_a_plotted_quantity_in_one_run_reads_that_run_only(search):
    by_name = {r.hypothesis.name: r for r in search}
    ours, rel = by_name["ours"], by_name["relative motion plotted (friction run only)"]
    ss = gl.periodic_steady_state(P)
    expected = 2 * np.abs(ss.harmonics[2, :3] - ss.harmonics[3, :3])
    np.testing.assert_allclose(rel.summary["with_friction"]["y_p"]["harmonics"], expected, rtol=1e-12)
    assert rel.summary["without_friction"] == ours.summary["without_friction"]
    # its code control reads the relative motion at mu0 = 0 against the pinion's: the reading, not friction
    ss0 = gl.periodic_steady_state(P.replace(mu0=0.0))
    rel0 = np.max(np.abs(ss0.acceleration[2] - ss0.acceleration[3]))
    assert rel.code_control == pytest.approx(rel0 / ss0.peak_of("y_p"), rel=1e-9)


def test_the_hypotheses_parameters_by_value():
    """Each reading's changes, checked against numbers worked out by hand."""
    h = gl.HYPOTHESES
    assert h["pitch radius in the arms"].parameters(P).friction_arm_scale == pytest.approx(1.0641777724759123,
                                                                                        rel=1e-15)  # 1/cos 20 deg
    assert h["rpm in V_s"].parameters(P).sliding_pinion_speed_scale == pytest.approx(9.549296585513721, rel=1e-15)
    assert h["arms in mm"].parameters(P).friction_arm_scale == 1000.0
    full = h["Eq. 8 per pair, full C_m (friction run only)"]
    assert full.parameters(P, "without_friction") == P
    assert (full.parameters(P).mesh_force_form, full.parameters(P).per_pair_damping) == ("per-pair-sum", "mesh")
    with pytest.raises(ValueError, match="case='both' is invalid"):
        full.parameters(P, "both")


def test_the_score_is_the_rms_of_the_scored_log_errors_only():
    """Normalisation by value: one scored number off by 10**0.8 gives 0.8 / sqrt(len(SCORED)); a held-out
    number off by any factor leaves the score alone and shows in the held-out score."""
    assert len(gl.SCORED) + len(gl.HELD_OUT) == len(gl.FINGERPRINT) and not set(gl.SCORED) & set(gl.HELD_OUT)
    errors = {k: 0.0 for k in gl.FINGERPRINT}
    errors["Y 1xGMF, with / without"] = 0.8
    errors[gl.HELD_OUT[0]] = 5.0
    r = rc.Reconstruction(gl.HYPOTHESES["ours"], P, True, "periodic", None, {}, errors, 1.0)
    assert r.score == pytest.approx(0.8 / math.sqrt(len(gl.SCORED)), rel=1e-15)
    assert r.friction_score == pytest.approx(0.8 / math.sqrt(len([k for k in gl.SCORED if k not in rc._FRICTIONLESS])))
    assert r.frictionless_score == 0.0
    assert r.held_out_score == pytest.approx(5.0 / math.sqrt(len(gl.HELD_OUT)), rel=1e-15)
    assert "Y 1xGMF, with / without" not in r.matched and gl.HELD_OUT[0] not in r.held_out_matched
    assert len(r.matched) == len(gl.SCORED) - 1 and len(r.held_out_matched) == len(gl.HELD_OUT) - 1


def test_the_winner_is_a_code_change_and_its_held_out_numbers_are_reported(search):
    best = gl.best_reconstruction(search)
    assert [x.run for x in best.hypothesis.readings] == ["with friction", "with friction"]
    assert best.code_control == pytest.approx(best.values["Y peak, with / without"], rel=0.02)
    assert best.x_code_control == pytest.approx(1.0, rel=0.05)  # its X is the printed Eq. 17, not friction
    # the frictionless 3x GMF level belongs to the frictionless run, which is ours: not predicted
    assert "Y 3x / 1xGMF, without" not in best.held_out_matched
    assert len(search) > 100


def test_bearings_fitted_per_hypothesis_put_its_frictionless_modes_at_the_papers_frequencies():
    r = gl.reconstruct(P, "Eq. 8 per pair", fit_bearings=True)
    modes = gl.modal_analysis(r.params_without).frequencies_hz()
    fitted = [modes[m - 1] for m in gl.DEFAULT_FIT_MODES]
    np.testing.assert_allclose(fitted, gl.PAPER_FREQUENCIES_HZ, rtol=1e-6)
    assert (r.params.k_bx, r.params.k_by) == r.bearings == (r.params_without.k_bx, r.params_without.k_by)
    # a friction-run-only reading keeps the frictionless model, so its fit is ours
    only = gl.reconstruct(P, "Eq. 8 per pair (friction run only)", fit_bearings=True)
    assert only.bearings == gl.reconstruct(P, "ours", fit_bearings=True).bearings != r.bearings


def test_the_revolution_harmonics_are_read_at_the_mesh_orders():
    """A revolution steady state's k x GMF lines are its shaft orders k z_p: read off the revolution
    solver for the frictionless model, they equal the mesh-period solver's harmonics."""
    from gearlib.model.revolution_mesh import paper_revolution_mesh
    from gearlib.solvers.revolution import revolution_steady_state

    q = P.replace(mu0=0.0)
    rev = revolution_steady_state(paper_revolution_mesh(q), panels_per_period=64)
    per = gl.periodic_steady_state(q)
    np.testing.assert_allclose(np.abs(rc._mesh_harmonics(rev)[:, :3]), np.abs(per.harmonics[:, :3]),
                               rtol=1e-3, atol=1e-9 * np.abs(per.harmonics).max())


def test_arms_in_mm_have_no_steady_state(search):
    r = next(r for r in search if r.hypothesis.name == "arms in mm")
    assert not r.stable and math.isinf(r.score) and "instability" in r.note


def test_a_pair_is_found_by_its_name_and_a_bad_name_says_what_is_valid():
    pair = rc._named("one pair only + gear plotted (friction run only)")
    assert pair.parameters(P, "with_friction") == P.replace(friction_load_sharing="single-pair")
    assert pair.parameters(P, "without_friction") == P.replace(friction_load_sharing="single-pair")
    assert (pair.quantity_in("with_friction"), pair.quantity_in("without_friction")) == ("gear acceleration",
                                                                                         "acceleration")
    with pytest.raises(ValueError, match="'velocity plotted \\+ gear plotted' is unknown"):
        rc._named("velocity plotted + gear plotted")  # two quantities cannot be plotted at once
    with pytest.raises(ValueError, match="is unknown"):
        rc._named("Eq. 8 per pair + Eq. 8 per pair (friction run only)")  # the same reading twice
    # two readings in different runs may set the same field: each run has one value
    split = rc._named("Eq. 12 as printed (friction run only) + Eq. 8 per pair (frictionless run only)")
    assert split.parameters(P).damping_form == "as-printed" and split.parameters(P).mesh_force_form == "shared"


def test_the_stored_best_is_the_searchs_winner(search):
    best = gl.best_reconstruction(search)
    assert best.hypothesis.name == gl.BEST_RECONSTRUCTION
    assert [r.score for r in search] == sorted(r.score for r in search)
    # a better score bought with an X that is there without friction does not count
    # a score as good bought with an X that is there without friction does not count: Eq. 17 as printed in
    # both runs scores the same (X without friction is no fingerprint number) and is passed over
    as_good = [r for r in search if r.score <= best.score and r is not best]
    assert as_good and all(not r.x_from_friction and r.x_control > 0.9 for r in as_good)
    with pytest.raises(ValueError, match="X needs friction"):
        gl.best_reconstruction([r for r in search if not r.x_from_friction])


def test_the_best_reconstruction_agrees_with_a_time_integration(search):
    """Its numbers from the exact steady states, checked against solve_ivp from equilibrium, each run
    with its own parameters and reading. The run's FFT lines carry the aliases of the jumps of the
    acceleration (first order in the sampling step): 512 samples per mesh period keep them below 1 %."""
    best = gl.best_reconstruction(search)
    assert best.method == "periodic"
    runs = [gl.simulate(q, t_end=0.04, method="LSODA", rtol=1e-9, samples_per_period=512)
            for q in (best.params_without, best.params)]
    h = best.hypothesis
    summary = gl.response_summary(*runs, h.quantity_in("with_friction"),
                                  quantity_without=h.quantity_in("without_friction"))
    for case in ("without_friction", "with_friction"):
        for dof in ("y_p", "x_p"):
            np.testing.assert_allclose(summary[case][dof]["harmonics"], best.summary[case][dof]["harmonics"],
                                       rtol=0.01, atol=1e-6 * max(best.summary[case]["y_p"]["harmonics"]))
            assert summary[case][dof]["peak"] == pytest.approx(best.summary[case][dof]["peak"], rel=0.02)
    assert gl.fingerprint(summary)["Y peak, with / without"] == pytest.approx(best.values["Y peak, with / without"],
                                                                            rel=0.02)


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


def test_eq17_as_printed_satisfies_the_printed_equation():
    """X of Eq. (17) as printed: m_p x'' + c_xp y_p' + k_xp y_p - F_f = 0 at every sample, read from the
    steady state's own y_p and friction force (not from our X)."""
    s = gl.periodic_steady_state(P, samples_per_period=2048)
    samples, coefficients = gl.printed_x_acceleration(s)
    c = gl.model_constants(P)
    n_pos = gl.gear_system(P).n_positions()
    y, v = s.state[:, 1], s.state[:, n_pos + 2]  # reduced positions s, y_p, ...; velocities phi_p', phi_g', y_p'
    residual = c["m_p"] * samples + c["c_xp"] * v + c["k_xp"] * y - s.friction_force
    assert np.max(np.abs(residual)) < 1e-9 * np.max(np.abs(s.friction_force))
    # the exact Fourier coefficients are those of the samples (an FFT of the period, up to aliasing)
    fft = np.fft.rfft(samples) / samples.size
    assert np.abs(fft[1:4]) == pytest.approx(np.abs(coefficients[:3]), rel=3e-3)
    # and a time integration read the same way gives the same lines (its FFT of the last 20 periods)
    run = gl.simulate(P, t_end=0.04, method="LSODA", rtol=1e-9, samples_per_period=512)
    from_run = gl.response_summary(run, run, "Eq. 17 as printed")["with_friction"]["x_p"]["harmonics"]
    np.testing.assert_allclose(from_run, 2 * np.abs(coefficients[:3]), rtol=0.01)
    # its X does not need friction: without friction X is the y bearing force over the mass
    s0 = gl.periodic_steady_state(P.replace(mu0=0.0))
    x0, _ = gl.printed_x_acceleration(s0)
    assert np.max(np.abs(x0)) > 100.0 and np.max(np.abs(s0.acceleration[gl.DOF_NAMES.index("x_p")])) == 0.0


def test_the_x_control_exposes_an_x_that_does_not_need_friction(search):
    by_name = {r.hypothesis.name: r for r in search}
    assert by_name["ours"].x_control == 0.0
    assert by_name["Eq. 17 as printed"].x_control > 0.9
    assert by_name["Eq. 17 as printed"].control == pytest.approx(1.0, rel=1e-12)  # Y is ours


def test_friction_along_the_line_of_action_leaves_x_unexcited(search):
    r = next(r for r in search if r.hypothesis.name == "friction along the line of action")
    assert r.stable and r.control == pytest.approx(1.0, rel=1e-12)
    assert r.summary["with_friction"]["x_p"]["peak"] == 0.0 and math.isinf(r.score)
    # and Y moves more than ours does (the friction force acts on the mesh directly), still far from 2
    ours = next(q for q in search if q.hypothesis.name == "ours")
    y3 = "Y 3xGMF, with / without"
    assert abs(r.values[y3] - 1.0) > 5 * abs(ours.values[y3] - 1.0)
    assert r.values["Y peak, with / without"] < 1.1
