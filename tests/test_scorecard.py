import numpy as np
import pytest

from gearlib import GearParameters
from gearlib.model.friction import friction_factors
from gearlib.model.geometry import gear_geometry
from gearlib.solvers.modal import modal_analysis
from gearlib.solvers.periodic import periodic_steady_state
from gearlib.studies.scorecard import (
    BASES, FIGURE_VERDICTS, FIGURES, PAPER, figure_verdicts, fitted_modes, score_rows, structurally_zero_dofs, verdict,
)
from gearlib.solvers.simulation import simulate
from gearlib.studies.variants import VARIANTS, friction_variant_study

# Regression pins: a change that silently moves a number across a verdict boundary fails here.
EXPECTED_VERDICTS = {
    "contact ratio": "reproduced",
    "gear speed (rpm)": "reproduced",
    "1st mode (Hz)": "reproduced",
    "5th mode (Hz)": "not reproduced",
    "5th state-space eigenvalue (Hz)": "reproduced",
    "Y amplitude without friction": "qualitative",
    "Y amplitude ratio, with / without friction (paper: more than 2)": "not reproduced",
    "X amplitude without friction": "reproduced",
    "X amplitude with friction": "not reproduced",
    "Y 1xGMF without friction": "qualitative",
    "Y 1xGMF with friction": "not reproduced",
    "X 1xGMF without friction": "reproduced",
    "X 1xGMF with friction": "not reproduced",
    "Y 2xGMF without friction": "qualitative",
    "Y 2xGMF with friction": "not reproduced",
    "X 2xGMF without friction": "reproduced",
    "X 2xGMF with friction": "not reproduced",
    "Y 3xGMF without friction": "not reproduced",
    "Y 3xGMF with friction": "not reproduced",
    "X 3xGMF without friction": "reproduced",
    "X 3xGMF with friction": "qualitative",
}


@pytest.fixture(scope="module")
def rows():
    return score_rows()


def test_every_reported_number_has_a_row(rows):
    assert [r.quantity for r in rows] == list(EXPECTED_VERDICTS)


def test_verdicts_are_pinned(rows):
    assert {r.quantity: r.verdict for r in rows} == EXPECTED_VERDICTS
    assert all(r.reason for r in rows)


def test_rows_come_from_the_model(rows):
    # The numbers move with the parameters: nothing is stored.
    other = {r.quantity: r.ours for r in score_rows(GearParameters(zeta_mesh=0.05))}
    ours = {r.quantity: r.ours for r in rows}
    assert other["Y amplitude without friction"] != ours["Y amplitude without friction"]
    ss = periodic_steady_state(GearParameters(mu0=0.0))
    assert ours["Y 1xGMF without friction"] == pytest.approx(ss.harmonic_amplitudes("y_p")[0])


def test_verdict_rules():
    assert verdict(100.0, 109.0) == "reproduced"
    assert verdict(100.0, 250.0) == "qualitative"
    assert verdict(100.0, 400.0) == "not reproduced"
    assert verdict(100.0, 150.0, allow_qualitative=False) == "not reproduced"
    assert verdict(0.0, 0.0) == "reproduced" and verdict(0.0, 1.0) == "not reproduced"
    # the friction effect must go the paper's way
    assert verdict(527.0, 500.0, paper_base=326.0, ours_base=510.0) == "not reproduced"
    assert verdict(527.0, 500.0, paper_base=326.0, ours_base=300.0) == "reproduced"
    # "more than 2": any value from 2 up is reproduced, less is judged as before
    assert verdict(2.0, 2.9, lower_bound=True) == verdict(2.0, 2.0, lower_bound=True) == "reproduced"
    assert verdict(2.0, 1.5, lower_bound=True) == "qualitative" and verdict(2.0, 2.9) == "qualitative"


def test_every_figure_has_a_chapter():
    assert [f["figure"] for f in FIGURES] == ["2", "3a", "3b", "5", "6", "7", "8", "9", "10", "11"]
    assert all(f["paper_says"] and ("check" in f) != ("rows" in f) for f in FIGURES)


def test_bases_are_computed_from_how_each_row_is_obtained(rows):
    basis = {r.key: r.basis for r in rows}
    assert set(basis.values()) <= set(BASES)
    # the defaults' bearing stiffness is the identification fit of the 1st and the 3rd mode
    assert fitted_modes(GearParameters()) == (1, 3)
    assert basis["mode_1_hz"] == basis["eigenvalue_5_hz"] == "fitted" and basis["mode_5_hz"] == "independent"
    # set otherwise, nothing is fitted any more and the same rows become predictions
    other = {r.key: r.basis for r in score_rows(GearParameters(k_bx=5e7))}
    assert other["mode_1_hz"] == other["eigenvalue_5_hz"] == "independent"
    # X is not reached by any excitation without friction: a structural zero, not a prediction
    assert structurally_zero_dofs(GearParameters()) == ("x_p", "x_g")
    assert {k for k, b in basis.items() if b == "structural"} == {
        "x_peak_without", "x_1gmf_without", "x_2gmf_without", "x_3gmf_without"}
    assert {k for k, b in basis.items() if b == "geometry"} == {"contact_ratio", "gear_speed_rpm"}
    # every structural zero is an exact zero of the response
    assert all(r.ours == 0.0 for r in rows if r.basis == "structural")


def test_no_independent_prediction_is_reproduced(rows):
    # The scorecard's headline counts these only; pinned so that a change in it is seen.
    independent = [r for r in rows if r.basis == "independent"]
    assert len(independent) == 13
    assert sum(r.verdict == "reproduced" for r in independent) == 0


def test_figure_verdicts_are_computed(rows):
    verdicts = {f["figure"]: f["shape"] for f in figure_verdicts(GearParameters(), rows)}
    assert set(verdicts.values()) <= set(FIGURE_VERDICTS)
    assert verdicts == {"2": "matches", "3a": "matches", "3b": "matches", "5": "by construction",
                        "6": "by construction", "7": "qualitative", "8": "not reproduced", "9": "qualitative",
                        "10": "not reproduced", "11": "not reproduced"}
    # the shape checks can fail: with friction off there is no sign change at the pitch point
    no_friction = {f["figure"]: f["shape"] for f in figure_verdicts(GearParameters(mu0=0.0))}
    assert no_friction["3a"] == no_friction["3b"] == "not reproduced" and no_friction["2"] == "matches"


def test_load_sharing_variants(params):
    g = gear_geometry(params)
    t = np.array([0.3, 0.95]) * g.mesh_period  # double contact, then single contact in the recess
    eq = friction_factors(t, params)
    full = friction_factors(t, params.replace(friction_load_sharing="full-load"))
    single = friction_factors(t, params.replace(friction_load_sharing="single-pair"))
    np.testing.assert_allclose(full.arm_p, eq.arm_p * np.array([2, 1]))  # n = 2, then 1
    assert eq.mu[0] == 0.0 and single.mu[0] == pytest.approx(-params.mu0)  # pair 0 approaches
    assert single.mu[1] == pytest.approx(params.mu0)


def test_regularised_sign_tends_to_the_sign(params):
    g = gear_geometry(params)
    t = np.linspace(0.81, 0.99, 7) * g.mesh_period
    exact = friction_factors(t, params).mu
    narrow = friction_factors(t, params.replace(friction_sign_width=1e-6)).mu
    np.testing.assert_allclose(narrow, exact, atol=1e-6)
    wide = friction_factors(t, params.replace(friction_sign_width=1.0)).mu
    assert np.all(np.abs(wide) < np.abs(exact) + 1e-15)


def test_periodic_solver_rejects_nonlinear_variants(params):
    for change in ({"friction_sign_width": 0.05}, {"sliding_velocity_source": "actual"}):
        with pytest.raises(ValueError, match="simulate"):
            periodic_steady_state(params.replace(**change))


def test_actual_sliding_velocity_stays_close_to_nominal(params):
    T = gear_geometry(params).mesh_period
    nominal = simulate(params, t_end=6 * T, method="LSODA", rtol=1e-8)
    actual = simulate(params.replace(sliding_velocity_source="actual"), t_end=6 * T, method="LSODA", rtol=1e-8)
    scale = np.abs(nominal.acceleration[2]).max()
    assert np.max(np.abs(actual.acceleration[2] - nominal.acceleration[2])) < 0.05 * scale


def test_no_linear_variant_reproduces_the_paper():
    linear = tuple(n for n, (_, ch) in VARIANTS.items()
                   if GearParameters(**ch).friction_is_piecewise_affine)
    study = friction_variant_study(names=linear)
    assert [r.name for r in study] == list(linear)
    assert not any(r.reproduces_pattern for r in study)
    derived = study[0]
    assert derived.without["x_peak"] == 0.0 and derived.with_["x_peak"] > 0.0
    assert abs(derived.y_peak_ratio - 1.0) < 0.05  # friction barely moves Y in our model
    assert PAPER["with_friction"]["y_p"]["harmonics"][2] / PAPER["without_friction"]["y_p"]["harmonics"][2] > 10
    with pytest.raises(ValueError, match="unknown variant"):
        friction_variant_study(names=("nope",))


def test_the_stored_fit_fact_is_the_fit():
    """fitted_modes takes "the defaults are the fit of DEFAULT_FIT_MODES" as a fact instead of
    refitting on every call; the real fit must give exactly that."""
    from gearlib.studies.identification import DEFAULT_FIT_MODES
    from gearlib.studies.scorecard import _NOT_IN_THE_FIT, _bearing_fit

    d = GearParameters()
    k_bx, k_by, modes = _bearing_fit(d)
    assert modes == DEFAULT_FIT_MODES == (1, 3)
    assert (float(f"{k_bx:.2g}"), float(f"{k_by:.2g}")) == (d.k_bx, d.k_by)
    # The fields the shortcut ignores do not change the mean system the fit works on.
    changed = d.replace(mu0=0.3, friction_torque_sign="as-printed", friction_load_sharing="full-load",
                        friction_sign_width=0.01, sliding_velocity_source="actual", friction_arm_scale=7.0,
                        sliding_pinion_speed_scale=2.0, friction_direction="along-line")
    assert set(_NOT_IN_THE_FIT) - {"k_bx", "k_by"} <= {
        n for n in d.as_dict() if getattr(changed, n) != getattr(d, n)}
    np.testing.assert_array_equal(modal_analysis(changed).frequencies_hz(), modal_analysis(d).frequencies_hz())
    assert fitted_modes(changed) == (1, 3)
    # A base the fit does see is refitted: the defaults' stiffness is not the fit of a lighter pinion.
    assert fitted_modes(d.replace(m_p=0.7)) == ()


def test_friction_figure_checks_quote_a_force_in_newtons_and_a_torque_in_newton_metres():
    from gearlib.model.mesh import static_mesh_load

    p = GearParameters()
    found = {f["figure"]: f["reason"] for f in figure_verdicts(p)}
    load = static_mesh_load(p)
    # single contact at the pitch point: F_f = +-mu0 N, T_fp = F_f rho_p(P) with rho_p(P) = r_bp tan(alpha)
    g = gear_geometry(p)
    assert f"{-p.mu0 * load:+.3g} N before, {p.mu0 * load:+.3g} N after" in found["3a"]
    torque = p.mu0 * load * g.r_bp * np.tan(np.radians(p.alpha_deg))
    assert f"{-torque:+.3g} N m before, {torque:+.3g} N m after" in found["3b"]
