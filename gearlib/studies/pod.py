"""Probability of detection from hit/miss data, as MIL-HDBK-1823A reports it: a90 and a90/95.

A study finds each cracked gear (hit) or not (miss) at each crack depth a. The hit/miss model of
MIL-HDBK-1823A (2009, ch. 5 and appendix G) is a generalised linear model with the logit link on the
logarithm of the size,

    logit PoD(a) = ln(PoD / (1 - PoD)) = b0 + b1 ln a ,

fitted by maximum likelihood. A detector with thresholds set at a false-alarm rate f also "finds" a
share f of cracks too small to matter (the handbook's false calls): with ``floor = f`` the model is
PoD(a) = f + (1 - f) / (1 + exp(-(b0 + b1 ln a))), without which the logit line, unable to level off
at f, would be pulled down at small depths and put a90 too deep. a90 is the depth found with probability 0.9, ln a90 = (logit((0.9 - f) / (1 - f)) - b0) / b1,
and a90/95 its upper 95 % confidence bound: the depth at which, with 95 % confidence, at least 90 % of
cracks are found. The bound here is the delta method's (the handbook's alternative to the
likelihood-ratio bound): ln a90 is a function of (b0, b1), whose covariance is the inverse of the
Fisher information at the fit, and

    a90/95 = exp(ln a90 + z_0.95 sqrt(grad^T Cov grad)),  z_0.95 = 1.645 (one-sided).

The fit is Fisher scoring on the log-likelihood (iteratively reweighted least squares: Newton's method
for the logit link without a floor), started from the least-squares line through the empirical logits.
Where the hits are separated by depth (all misses below some depth, all hits above), the maximum
likelihood does not exist: the fit says so (``converged`` False) and a90, a90/95 are NaN rather than an
arbitrary number.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["PodCurve", "fit_pod", "Z_95"]

#: One-sided 95 % standard normal quantile.
Z_95 = 1.6448536269514722


@dataclass(frozen=True)
class PodCurve:
    """A hit/miss PoD curve (see the module docstring). Depths in m.

    Attributes
    ----------
    depths, hits, trials : the data, shape (n_d,) each.
    intercept, slope : b0 and b1 of the linear predictor b0 + b1 ln a (b1 per unit of ln a).
    floor : the false-call rate f the curve levels off at for small cracks (0: the plain logit model).
    covariance : 2 x 2 covariance of (b0, b1), the inverse Fisher information at the fit.
    converged : False where the maximum-likelihood fit does not exist (separated data) or a90 is not
        defined (a slope that is not positive).
    a90 : the depth found with probability 0.9, m (NaN if not converged; inf where the fitted curve is
        so flat that it reaches 0.9 only beyond any physical depth).
    a90_95 : its upper one-sided 95 % confidence bound, m (NaN if not converged).
    """

    depths: NDArray[np.float64]
    hits: NDArray[np.float64]
    trials: NDArray[np.float64]
    intercept: float
    slope: float
    floor: float
    covariance: NDArray[np.float64]
    converged: bool
    a90: float
    a90_95: float

    def pod(self, depth: ArrayLike) -> NDArray[np.float64]:
        """The fitted probability of detection at ``depth`` (m)."""
        eta = self.intercept + self.slope * np.log(np.asarray(depth, dtype=float))
        with np.errstate(over="ignore"):  # exp(-eta) = inf is the logistic's limit 0, exactly
            return self.floor + (1.0 - self.floor) / (1.0 + np.exp(-eta))

    def band(self, depth: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Pointwise 95 % two-sided confidence band of the PoD at ``depth`` (m), delta method on the
        linear predictor: (lower, upper)."""
        x = np.log(np.asarray(depth, dtype=float))
        eta = self.intercept + self.slope * x
        var = self.covariance[0, 0] + 2.0 * x * self.covariance[0, 1] + x * x * self.covariance[1, 1]
        half = 1.959963984540054 * np.sqrt(np.maximum(var, 0.0))
        f = self.floor
        with np.errstate(over="ignore"):  # as in pod
            return f + (1.0 - f) / (1.0 + np.exp(-(eta - half))), f + (1.0 - f) / (1.0 + np.exp(-(eta + half)))


def _model(eta: NDArray[np.float64], floor: float) -> tuple[NDArray[np.float64], ...]:
    """PoD p, the score factor q = (dp / d eta) / (p (1 - p)) and the information weight per trial
    q dp / d eta, in forms that stay finite where the logistic saturates (1 - p = (1 - f)(1 - s))."""
    with np.errstate(over="ignore"):  # far below the curve exp(-eta) = inf, and s = 0 exactly
        s = 1.0 / (1.0 + np.exp(-eta))
    p = floor + (1.0 - floor) * s
    q = np.ones_like(s) if floor == 0.0 else s / p
    return p, q, (1.0 - floor) * s * (1.0 - s) * q


def _information(x: NDArray[np.float64], n: NDArray[np.float64], w: NDArray[np.float64]) -> NDArray[np.float64]:
    """Expected (Fisher) information of (b0, b1), from the weights per trial ``w``."""
    w = n * w
    return np.array([[w.sum(), (w * x).sum()], [(w * x).sum(), (w * x * x).sum()]])


def fit_pod(depths: ArrayLike, hits: ArrayLike, trials: ArrayLike, *, floor: float = 0.0,
            max_iterations: int = 200) -> PodCurve:
    """Fit the hit/miss PoD model to ``hits`` out of ``trials`` cracks at each of ``depths`` (m), with
    the false-call rate ``floor`` in [0, 0.9) (see the module docstring).

    Raises
    ------
    ValueError
        Depths that are not positive and finite, hits outside [0, trials], or fewer than two depths.

    Examples
    --------
    >>> import numpy as np
    >>> a = np.array([0.5, 1.0, 1.5, 2.0]) * 1e-3
    >>> c = fit_pod(a, hits=[2, 9, 16, 19], trials=[20, 20, 20, 20])
    >>> c.converged, round(c.a90 * 1e3, 2), c.a90_95 > c.a90
    (True, 1.86, True)
    """
    a = np.asarray(depths, dtype=float).ravel()
    k = np.asarray(hits, dtype=float).ravel()
    n = np.asarray(trials, dtype=float).ravel()
    if a.size < 2 or not (a.shape == k.shape == n.shape):
        raise ValueError(f"depths, hits and trials must be of one length >= 2, got {a.size}, {k.size}, {n.size}")
    if not np.all(np.isfinite(a)) or np.any(a <= 0.0):
        raise ValueError(f"depths={depths!r} is invalid: positive crack depths, m")
    if np.any(n < 1) or np.any(k < 0) or np.any(k > n):
        raise ValueError("hits and trials are invalid: 0 <= hits <= trials and trials >= 1 at every depth")
    if not (isinstance(floor, (int, float)) and 0.0 <= floor < 0.9):
        raise ValueError(f"floor={floor!r} is invalid: a false-call rate in [0, 0.9)")
    x = np.log(a)
    # start: least squares through the empirical logits of the share above the floor (half a hit added
    # so that 0 and n stay finite)
    above = np.clip((k / n - floor) / (1.0 - floor), 0.0, 1.0) * n
    emp = np.log((above + 0.5) / (n - above + 0.5))
    A = np.column_stack([np.ones_like(x), x])
    beta = np.linalg.lstsq(A * np.sqrt(n)[:, None], emp * np.sqrt(n), rcond=None)[0]
    converged = False
    for _ in range(max_iterations):
        p, q, w = _model(A @ beta, floor)
        info = _information(x, n, w)
        score = A.T @ ((k - n * p) * q)
        if not np.all(np.isfinite(info)) or np.linalg.cond(info) > 1e12:
            break
        step = np.linalg.solve(info, score)
        beta = beta + step
        if np.max(np.abs(step)) < 1e-10 * (1.0 + np.max(np.abs(beta))):
            converged = True
            break
    _, _, w = _model(A @ beta, floor)
    info = _information(x, n, w)
    fitted = converged and np.all(np.isfinite(info)) and np.linalg.cond(info) < 1e12 and beta[1] > 0.0
    cov = np.linalg.inv(info) if fitted else np.full((2, 2), np.nan)
    if fitted:
        b0, b1 = float(beta[0]), float(beta[1])
        target = math.log((0.9 - floor) / 0.1)  # logit((0.9 - f) / (1 - f))
        ln_a90 = (target - b0) / b1
        grad = np.array([-1.0 / b1, -(target - b0) / b1**2])
        se = math.sqrt(max(float(grad @ cov @ grad), 0.0))
        # a flat curve puts a90 beyond any depth: infinite rather than an overflow
        a90, a90_95 = (math.exp(v) if v < 700.0 else math.inf for v in (ln_a90, ln_a90 + Z_95 * se))
    else:
        a90 = a90_95 = math.nan
    return PodCurve(depths=a, hits=k, trials=n, intercept=float(beta[0]), slope=float(beta[1]), floor=float(floor),
                    covariance=cov,
                    converged=bool(fitted), a90=a90, a90_95=a90_95)
