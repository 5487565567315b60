"""How far the detection study's answer reaches: several settings from one solve, and the sensitivity table."""

import numpy as np
import pytest

import gearlib as gl
from gearlib.studies.detection_sensitivity import Assumption, DetectionSensitivity, SensitivityRow

P = gl.GearParameters()
SMALL = gl.DetectionSettings(n_realisations=40)
DEPTHS = np.linspace(0.5e-3, 1.98e-3, 6)
MU = (0.0, 0.3)


def _same(a, b):
    np.testing.assert_array_equal(a, b)


def test_studies_of_one_solve_are_each_settings_own_study():
    # every evaluation-only field changed at once, and each one alone
    variants = [SMALL, gl.DetectionSettings(**{**SMALL.__dict__, "noise_model": "per-channel"}),
                gl.DetectionSettings(**{**SMALL.__dict__, "baseline": "same-gear", "baseline_records": 12}),
                gl.DetectionSettings(**{**SMALL.__dict__, "false_alarm": 0.01, "low_shaft_orders": 0,
                                        "snr_db": 10.0, "noise_model": "sensor-floor"})]
    together = gl.detection_studies(P, DEPTHS, MU, settings=variants, signals=("y_p", "x_p"))
    assert len(together) == len(variants)
    for s, st in zip(variants, together):
        alone = gl.detection_study(P, DEPTHS, MU, settings=s, signals=("y_p", "x_p"))
        assert st.settings == s
        for name in ("healthy", "cracked", "validation", "thresholds", "noise_sigma"):
            _same(getattr(st, name), getattr(alone, name))
    # and the variants really differ (a shared evaluation would pass the loop above for the first only)
    assert not np.array_equal(together[0].thresholds, together[3].thresholds)
    assert not np.array_equal(together[0].healthy, together[2].healthy)


def test_studies_of_one_solve_must_share_the_solve():
    other = gl.DetectionSettings(n_realisations=30, n_revolutions=6)
    with pytest.raises(ValueError, match="n_revolutions"):
        gl.detection_studies(P, DEPTHS, MU, settings=[SMALL, other])
    with pytest.raises(ValueError, match="settings"):
        gl.detection_studies(P, DEPTHS, MU, settings=[])


@pytest.fixture(scope="module")
def sensitivity():
    rows = (Assumption("the book's settings", "as above"),
            Assumption("ISO grade", "4", (("grade", 4),)),
            Assumption("load", "double", load=2.0),
            Assumption("noise model", "sensor floor", (("noise_model", "sensor-floor"),)),
            Assumption("load", "double, sensor floor", (("noise_model", "sensor-floor"),), load=2.0),
            Assumption("tooth stiffness", "Tian", stiffness_model="tian2004"),
            Assumption("false alarms", "1 %", (("false_alarm", 0.01),)))
    return gl.detection_sensitivity(P, DEPTHS, MU, assumptions=rows, settings=SMALL)


def test_each_row_is_the_study_of_its_assumption(sensitivity):
    for n in (1, 2, 5, 6):  # other solve, other load, other teeth, same solve other thresholds
        a = sensitivity.rows[n].assumption
        q = P.replace(T_p=a.load * P.T_p, T_g=a.load * P.T_g)
        tooth = None if a.stiffness_model == "book" else gl.ToothProperties.from_model(a.stiffness_model)
        st = gl.detection_study(q, DEPTHS, MU, settings=a.applied(SMALL), signals=("y_p", "x_p"), tooth=tooth)
        want = np.array([[st.a90_95(s, i) for i in range(len(MU))] for s in ("y_p", "x_p")])
        _same(sensitivity.rows[n].a90_95, want)
        rate = st.false_alarm_check("y_p", None, 1)[0]
        assert sensitivity.rows[n].false_alarm[0, 1] == rate


def test_double_load_is_two_grades_finer_when_the_noise_follows_the_load(sensitivity):
    """The response is affine in the torque and the errors together, every indicator is blind to a
    common scale, and two ISO grades halve every tolerance: at double load, with the noise set against
    the gear's own vibration (which doubles with it), the records are twice those of grade 4 at the
    paper's load. Under a fixed sensor floor the noise does not double, and the two differ."""
    by = {(r.assumption.name, r.assumption.value): r.a90_95 for r in sensitivity.rows}
    grade4, double = by["ISO grade", "4"], by["load", "double"]
    assert np.isfinite(grade4[0]).all()
    np.testing.assert_allclose(double, grade4, rtol=1e-9)
    assert np.all(double[0] < by["the book's settings", "as above"][0])
    floor, double_floor = by["noise model", "sensor floor"], by["load", "double, sensor floor"]
    assert np.all(double_floor[0] < floor[0] - 0.1e-3)  # the crack's signature outgrows a fixed floor


def test_the_comparisons_of_a_sensitivity_table():
    a = Assumption("x", "1")
    rows = (SensitivityRow(a, np.array([[1.0e-3, 1.1e-3], [np.nan, 0.9e-3]]), np.zeros((2, 2))),
            SensitivityRow(a, np.array([[1.2e-3, 1.0e-3], [np.nan, np.nan]]), np.zeros((2, 2))),
            SensitivityRow(Assumption("y", "2"), np.array([[np.nan, 1.0e-3], [0.5e-3, 1.5e-3]]), np.zeros((2, 2))))
    sens = DetectionSensitivity(P, SMALL, DEPTHS, np.array([0.0, 0.1]), ("y_p", "x_p"), rows)
    _same(sens.a90_95("x_p", 0.1), [0.9e-3, np.nan, 1.5e-3])
    _same(sens.found("y_p", 0.0), [True, True, False])
    _same(sens.smaller("x_p", "y_p", 0.1), [True, False, False])
    _same(sens.smaller("x_p", "y_p", 0.0), [False, False, True])  # found beats none; none never smaller
    np.testing.assert_allclose(sens.span_over_mu0("y_p")[:2], [0.1e-3, 0.2e-3], rtol=1e-12)
    assert np.isnan(sens.span_over_mu0("y_p")[2])
    assert sens.labels([True, False, True]) == ["x: 1", "y: 2"]
    with pytest.raises(ValueError, match="mu0"):
        sens.a90_95("y_p", 0.2)
    with pytest.raises(ValueError, match="signal"):
        sens.a90_95("y_g", 0.1)
    with pytest.raises(ValueError, match="one boolean per row"):
        sens.labels([True])


def test_bad_assumptions_name_what_is_valid():
    with pytest.raises(ValueError, match="settings field 'grad'"):
        Assumption("ISO grade", "8", (("grad", 8),))
    with pytest.raises(ValueError, match="load"):
        Assumption("load", "none", load=0.0)
    with pytest.raises(ValueError, match="stiffness_model"):
        Assumption("teeth", "?", stiffness_model="nope")
    with pytest.raises(ValueError, match="grade"):
        Assumption("ISO grade", "13", (("grade", 13),)).applied(SMALL)
    with pytest.raises(ValueError, match="assumptions"):
        gl.detection_sensitivity(P, DEPTHS, MU, assumptions=())


def test_the_sensitivity_table_prints_every_row(sensitivity):
    from gearlib.figures import sensitivity_table

    lines = sensitivity_table(sensitivity).splitlines()
    assert len(lines) == 2 + len(sensitivity.rows)
    assert lines[0].count("|") == 2 + 2 * len(MU)
    first = sensitivity.rows[0].a90_95
    assert lines[2].startswith("| **the book's settings: as above** |")
    assert f"**{first[0, 0] * 1e3:.2f}**" in lines[2]
    assert "--" in lines[2]  # X finds nothing without friction
    with pytest.raises(ValueError, match="DetectionSensitivity"):
        sensitivity_table(object())
