"""The hit/miss PoD model (gearlib.studies.pod) against an independent optimiser, a numerical Hessian,
its own definition of a90, and the coverage of its a90/95 bound in simulation."""

import math

import numpy as np
import pytest
from scipy.optimize import approx_fprime, minimize

from gearlib.studies.pod import Z_95, fit_pod

A = np.linspace(0.4, 2.2, 8) * 1e-3
TRUE_B0, TRUE_B1 = 20.0, 3.0  # logit PoD = b0 + b1 ln a: a50 = exp(-20/3) = 1.27 mm


def _pod(a, b0=TRUE_B0, b1=TRUE_B1):
    return 1.0 / (1.0 + np.exp(-(b0 + b1 * np.log(a))))


def _nll(beta, a, k, n):
    eta = beta[0] + beta[1] * np.log(a)
    return float(np.sum(n * np.logaddexp(0.0, eta) - k * eta))


def _data(seed, trials=20):
    rng = np.random.default_rng(seed)
    n = np.full(A.size, trials)
    return rng.binomial(n, _pod(A)), n


def test_the_fit_is_the_maximum_likelihood_of_an_independent_optimiser():
    k, n = _data(1)
    c = fit_pod(A, k, n)
    ref = minimize(_nll, x0=[0.0, 1.0], args=(A, k, n), method="Nelder-Mead",
                   options={"xatol": 1e-10, "fatol": 1e-12, "maxiter": 20000})
    assert c.converged
    np.testing.assert_allclose([c.intercept, c.slope], ref.x, rtol=1e-5)


def test_the_covariance_is_the_inverse_hessian_and_a90_its_definition():
    k, n = _data(2)
    c = fit_pod(A, k, n)
    beta = np.array([c.intercept, c.slope])
    h = 1e-3  # central second differences of the log-likelihood
    e = np.eye(2) * h
    hess = np.array([[(_nll(beta + e[i] + e[j], A, k, n) - _nll(beta + e[i] - e[j], A, k, n)
                       - _nll(beta - e[i] + e[j], A, k, n) + _nll(beta - e[i] - e[j], A, k, n)) / (4 * h * h)
                      for j in range(2)] for i in range(2)])
    np.testing.assert_allclose(c.covariance, np.linalg.inv(hess), rtol=1e-3)
    assert float(c.pod(c.a90)) == pytest.approx(0.9, abs=1e-12)
    # the delta-method bound, with the gradient taken numerically
    def ln_a90(b):
        return (math.log(9.0) - b[0]) / b[1]
    g = approx_fprime(beta, ln_a90, 1e-7)
    assert c.a90_95 == pytest.approx(math.exp(ln_a90(beta) + Z_95 * math.sqrt(g @ c.covariance @ g)), rel=1e-5)
    lo, hi = c.band(c.a90)
    assert lo < 0.9 < hi


def test_a90_95_covers_the_true_a90_about_95_percent_of_the_time():
    true_a90 = math.exp((math.log(9.0) - TRUE_B0) / TRUE_B1)
    covered, fitted = 0, 0
    for seed in range(400):
        c = fit_pod(A, *_data(100 + seed, trials=30))
        if c.converged:
            fitted += 1
            covered += true_a90 <= c.a90_95
    assert fitted >= 390
    assert 0.90 <= covered / fitted <= 0.99


def test_separated_data_have_no_a90_and_bad_input_is_named():
    c = fit_pod(A, [0, 0, 0, 0, 20, 20, 20, 20], [20] * 8)
    assert not c.converged and math.isnan(c.a90) and math.isnan(c.a90_95)
    flat = fit_pod(A, [1] * 8, [20] * 8, floor=0.05)  # no trend with depth: a90 beyond any depth
    assert not (flat.a90 < 1.0)
    with pytest.raises(ValueError, match="depths="):
        fit_pod([0.0, 1e-3], [1, 2], [5, 5])
    with pytest.raises(ValueError, match="0 <= hits <= trials"):
        fit_pod([1e-3, 2e-3], [6, 2], [5, 5])
    with pytest.raises(ValueError, match="one length >= 2"):
        fit_pod([1e-3], [1], [5])


def test_a_false_call_floor_is_fitted_where_the_detector_has_one():
    # thresholds at a false-alarm rate f also "find" a share f of cracks too small to matter: data from
    # PoD = f + (1 - f) logistic(...) fitted without the floor put a90 too deep; with it, near the truth
    f = 0.06
    rng = np.random.default_rng(5)
    a = np.linspace(0.2, 2.2, 14) * 1e-3
    n = np.full(a.size, 200)
    true = f + (1 - f) * _pod(a)
    k = rng.binomial(n, true)
    c = fit_pod(a, k, n, floor=f)
    plain = fit_pod(a, k, n)
    true_a90 = math.exp((math.log((0.9 - f) / 0.1) - TRUE_B0) / TRUE_B1)
    assert float(c.pod(c.a90)) == pytest.approx(0.9, abs=1e-12)
    assert abs(math.log(c.a90 / true_a90)) < abs(math.log(plain.a90 / true_a90))
    assert c.a90 <= true_a90 <= c.a90_95 or abs(c.a90 / true_a90 - 1) < 0.05
    ref = minimize(lambda b: -float(np.sum(k * np.log(f + (1 - f) * _pod(a, *b))
                                           + (n - k) * np.log(1 - f - (1 - f) * _pod(a, *b)))),
                   x0=[c.intercept * 0.9, c.slope * 0.9], method="Nelder-Mead",
                   options={"xatol": 1e-10, "fatol": 1e-12, "maxiter": 20000})
    np.testing.assert_allclose([c.intercept, c.slope], ref.x, rtol=1e-5)
    with pytest.raises(ValueError, match="floor=0.95 is invalid"):
        fit_pod(a, k, n, floor=0.95)
