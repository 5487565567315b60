"""Manufacturing errors of a real gear pair, as a transmission-error excitation of the mesh.

No gear is perfect. A diagnostician looks for a crack against the vibration that every healthy gear
makes through its errors, so a detection study needs those errors in the model. Two kinds are kept,
each as a displacement e(t) along the line of action that the teeth in contact lack (the *static
transmission error*); it enters the mesh force as

    N = K_m (delta - e) + C_m d(delta)/dt,

the standard displacement excitation of lumped gear models (Ozguven & Houser 1988, "Mathematical
models used in gear dynamics -- a review", J. Sound Vib. 121(3), 383-411). The damping term of de/dt
is left out: for the eccentricities it is C_m omega / K_m < 1 % of the stiffness term, and for the pitch
errors, steps at the changes of contact, it would be an impulse that a rigid-step model cannot resolve.

* **Eccentricity** (once-per-revolution runout): a wheel whose centre of rotation is off its
  geometric centre by E meets the line of action early and late once per revolution,
  e(t) = E sin(omega t + phase).
* **Pitch errors**: tooth a of a wheel sits F(a) off its ideal place along the line of action (the
  cumulative pitch deviation; the single pitch deviations f(a) = F(a) - F(a - 1) sum to zero round
  the wheel). A pair in contact lacks the sum of its pinion tooth's and gear tooth's F; with equal
  load sharing the mesh lacks the mean over the pairs in contact (N = sum_i k (delta - e_i) = K_m
  (delta - mean e_i)). A crack changes the pairs' shares; the errors keep the equal shares (the
  difference is of the order of the crack's stiffness change times the error).

Sizes follow an accuracy grade of ISO 1328-1:1995 (grades 0 to 12, each sqrt(2) coarser than the one
before), its unrounded grade-5 formulas for the single pitch and total cumulative pitch tolerances,
with d the reference diameter and m the module in mm, results in micrometres:

    f_pt = 0.3 (m + 0.4 sqrt(d)) + 4,    F_p = 0.3 m + 1.25 sqrt(d) + 7,

and the radial runout tolerance of ISO 1328-2:1997, F_r = 0.8 F_p. A random healthy gear
(:func:`manufacturing_errors`) draws its single pitch deviations from a normal distribution with
3 sigma = f_pt (closed round the wheel), its eccentricity uniformly between 0 and F_r / 2 (the
runout is twice the eccentricity) and its phase uniformly. Transverse deviations are measured
on the reference circle; along the line of action they are cos(alpha) of that.

Timing. Mesh period j starts when pinion tooth j (mod z_p) and gear tooth j (mod z_g) enter contact
(pair 0); in double contact pair 1 is the teeth j - 1. With z_p = 58 and z_g = 47 (no common factor)
the same two teeth meet again only after z_p z_g = 2726 mesh periods: the *hunting period*, 47 pinion
and 58 gear revolutions, over which the excited response is periodic
(:func:`gearlib.solvers.error_response.error_steady_state`).

The gear's eccentricity turns with the gear's *teeth*, one tooth per mesh period: its angular speed is
omega_p z_p / z_g here. (Table 1's radii give a speed ratio 0.016 % off the teeth ratio; the model's
nominal rotation follows the radii, but a runout that drifted against the teeth it belongs to would
break the periodicity of the errors.)

Within a period the error is a sum of fixed shapes of the local time tau (:func:`error_basis`) with
amplitudes that change from period to period (:func:`error_amplitudes`): the two pairs' shares
(1 / n for each pair in contact) carrying the teeth's pitch errors, and cos / sin (omega tau) of each
wheel carrying its eccentricity. The solver propagates those shapes once per class of period; the
amplitudes enter as inputs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .geometry import gear_geometry
from .mesh import contact_positions
from .parameters import GearParameters, takes_model

__all__ = ["ErrorLoads", "error_loads", "IsoTolerances", "iso1328_tolerances", "ManufacturingErrors", "manufacturing_errors", "no_errors",
           "ERROR_BASIS_NAMES", "error_basis", "error_amplitudes", "static_transmission_error", "hunting_period",
           "GRADES"]

#: The accuracy grades of ISO 1328-1:1995.
GRADES = tuple(range(13))

#: The shapes of :func:`error_basis`, in order.
ERROR_BASIS_NAMES = ("pair 0 share", "pair 1 share", "cos(omega_p tau)", "sin(omega_p tau)",
                     "cos(omega_g tau)", "sin(omega_g tau)")


@dataclass(frozen=True)
class IsoTolerances:
    """Tolerances of one wheel at one ISO 1328 accuracy grade, m (unrounded formula values).

    Attributes
    ----------
    grade : the accuracy grade (0 finest, 12 coarsest).
    single_pitch : f_pt, the single pitch tolerance (+/-).
    cumulative_pitch : F_p, the total cumulative pitch tolerance.
    runout : F_r = 0.8 F_p, the radial runout tolerance (ISO 1328-2).
    """

    grade: int
    single_pitch: float
    cumulative_pitch: float
    runout: float


def _checked_grade(grade: object) -> int:
    if isinstance(grade, bool) or not isinstance(grade, (int, np.integer)) or int(grade) not in GRADES:
        raise ValueError(f"grade={grade!r} is invalid: an ISO 1328 accuracy grade, an integer from 0 to 12")
    return int(grade)


def iso1328_tolerances(diameter: float, module: float, grade: int) -> IsoTolerances:
    """ISO 1328-1:1995 single and cumulative pitch tolerances and ISO 1328-2:1997 runout of a wheel of
    reference ``diameter`` and ``module`` (m) at ``grade``, m (see the module docstring)."""
    grade = _checked_grade(grade)
    for name, v in (("diameter", diameter), ("module", module)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0.0):
            raise ValueError(f"{name}={v!r} is invalid: a positive length in m")
    d, m = 1e3 * diameter, 1e3 * module  # the formulas take mm and give micrometres
    step = math.sqrt(2.0) ** (grade - 5)
    f_pt = (0.3 * (m + 0.4 * math.sqrt(d)) + 4.0) * step
    F_p = (0.3 * m + 1.25 * math.sqrt(d) + 7.0) * step
    return IsoTolerances(grade, 1e-6 * f_pt, 1e-6 * F_p, 1e-6 * 0.8 * F_p)


@dataclass(frozen=True)
class ManufacturingErrors:
    """The errors of R gear pairs (realisations), each a healthy pair as made.

    Attributes
    ----------
    pinion_pitch : cumulative pitch deviation of each pinion tooth along the line of action, m,
        shape (R, z_p); tooth a enters contact in mesh periods a, a + z_p, ...
    gear_pitch : the same for the gear, shape (R, z_g).
    pinion_eccentricity, gear_eccentricity : E of each wheel, m, shape (R,).
    pinion_phase, gear_phase : the eccentricity's phase at t = 0, rad, shape (R,).
    """

    pinion_pitch: NDArray[np.float64]
    gear_pitch: NDArray[np.float64]
    pinion_eccentricity: NDArray[np.float64]
    gear_eccentricity: NDArray[np.float64]
    pinion_phase: NDArray[np.float64]
    gear_phase: NDArray[np.float64]

    def __post_init__(self) -> None:
        R = np.shape(self.pinion_pitch)[0] if np.ndim(self.pinion_pitch) == 2 else -1
        for name in ("pinion_pitch", "gear_pitch", "pinion_eccentricity", "gear_eccentricity",
                     "pinion_phase", "gear_phase"):
            v = np.asarray(getattr(self, name), dtype=float)
            want = 2 if name.endswith("pitch") else 1
            if v.ndim != want or v.shape[0] != R or not np.all(np.isfinite(v)):
                raise ValueError(f"{name} is invalid: finite values of shape (R{', teeth' if want == 2 else ''}) "
                                 f"with the same R for every field (got shape {v.shape})")
            object.__setattr__(self, name, v)

    @property
    def n_realisations(self) -> int:
        return int(self.pinion_pitch.shape[0])

    def scaled(self, factor: float) -> ManufacturingErrors:
        """All errors times ``factor`` (the response is linear in them)."""
        return ManufacturingErrors(factor * self.pinion_pitch, factor * self.gear_pitch,
                                   factor * self.pinion_eccentricity, factor * self.gear_eccentricity,
                                   self.pinion_phase, self.gear_phase)


@takes_model
def no_errors(p: GearParameters, n_realisations: int = 1) -> ManufacturingErrors:
    """A perfect gear pair (all errors zero)."""
    R = int(n_realisations)
    z = np.zeros(R)
    return ManufacturingErrors(np.zeros((R, p.z_p)), np.zeros((R, p.z_g)), z, z.copy(), z.copy(), z.copy())


@takes_model
def manufacturing_errors(p: GearParameters, grade: int, n_realisations: int = 1, seed: int = 0) -> ManufacturingErrors:
    """Random errors of ``n_realisations`` healthy gear pairs made to ISO 1328 ``grade`` (module docstring).

    ``seed`` fixes the draw (NumPy's default generator), so a study can be repeated exactly.

    Examples
    --------
    >>> from gearlib import GearParameters, manufacturing_errors
    >>> e = manufacturing_errors(GearParameters(), 6, 3, seed=1)
    >>> e.n_realisations, e.pinion_pitch.shape
    (3, (3, 58))
    """
    grade = _checked_grade(grade)
    if isinstance(n_realisations, bool) or not isinstance(n_realisations, (int, np.integer)) or n_realisations < 1:
        raise ValueError(f"n_realisations={n_realisations!r} is invalid: an integer >= 1")
    R = int(n_realisations)
    rng = np.random.default_rng(seed)
    cos_a = math.cos(math.radians(p.alpha_deg))
    out = {}
    for wheel, z, r in (("pinion", p.z_p, p.r_p), ("gear", p.z_g, p.r_g)):
        tol = iso1328_tolerances(2.0 * r, 2.0 * r / z, grade)
        f = rng.normal(0.0, tol.single_pitch / 3.0, size=(R, z))
        f -= f.mean(axis=1, keepdims=True)  # the single deviations close round the wheel
        out[f"{wheel}_pitch"] = cos_a * np.cumsum(f, axis=1)
        out[f"{wheel}_eccentricity"] = rng.uniform(0.0, 0.5 * tol.runout, size=R)
        out[f"{wheel}_phase"] = rng.uniform(0.0, 2.0 * math.pi, size=R)
    return ManufacturingErrors(**out)


@takes_model
def hunting_period(p: GearParameters) -> int:
    """Mesh periods after which the same pinion and gear teeth meet again: z_p z_g / gcd(z_p, z_g)."""
    return p.z_p * p.z_g // math.gcd(p.z_p, p.z_g)


def _wheel_speeds(p: GearParameters) -> tuple[float, float]:
    """Angular speeds of the errors of pinion and gear, rad/s: each turns one tooth per mesh period."""
    g = gear_geometry(p)
    return g.omega_p, g.omega_p * p.z_p / p.z_g


def _shares(tau: NDArray[np.float64], p: GearParameters) -> NDArray[np.float64]:
    """Equal load shares 1 / n of pairs 0 and 1 at local times tau, shape (2, n_tau)."""
    _, in_contact = contact_positions(tau, p)
    return in_contact / in_contact.sum(axis=0)


@takes_model
def error_basis(p: GearParameters, tau: ArrayLike) -> NDArray[np.float64]:
    """The shapes :data:`ERROR_BASIS_NAMES` at local times ``tau`` (s, in [0, T)), shape (6, n_tau)."""
    tau = np.atleast_1d(np.asarray(tau, dtype=float))
    w_p, w_g = _wheel_speeds(p)
    return np.concatenate((_shares(tau, p), [np.cos(w_p * tau), np.sin(w_p * tau), np.cos(w_g * tau),
                                             np.sin(w_g * tau)]))


@dataclass(frozen=True)
class ErrorLoads:
    """How each shape of :func:`error_basis` takes load off the mesh and off the pairs' friction, at
    local times tau; every field has shape (6, n_tau).

    A shape of unit amplitude removes ``stiffness`` (N per m) from the mesh force, and the friction
    loads that ride on that load change by ``mu``, ``arm_p`` and ``arm_g`` times it (the friction
    factors of :class:`gearlib.model.friction.FrictionFactors`, per newton of the load removed).

    With equal load sharing each pair carries its own load, N_i = k_i (delta - e_i): a pitch shape
    (pair i's own error) acts through that pair's stiffness k_i alone, and its friction through that
    pair's coefficient and arms alone, mu_i, mu_i rho_p,i, mu_i rho_g,i (times the arm scale). An
    eccentricity shape shifts both pairs alike: it acts through K_m with the mesh's factors. With
    another friction load sharing (the forensics hypotheses) every shape acts through K_m times its
    basis function and the mesh's factors.
    """

    stiffness: NDArray[np.float64]
    mu: NDArray[np.float64]
    arm_p: NDArray[np.float64]
    arm_g: NDArray[np.float64]


@takes_model
def error_loads(p: GearParameters, tau: ArrayLike, k_mesh: ArrayLike, mu: ArrayLike, arm_p: ArrayLike,
                arm_g: ArrayLike, pair_stiffness: ArrayLike | None = None) -> ErrorLoads:
    """The :class:`ErrorLoads` of the shapes at local times ``tau`` (s), given the mesh's stiffness
    ``k_mesh`` (N/m) and friction factors there; ``pair_stiffness``, shape (2, n_tau), the pairs' own
    stiffnesses (N/m) where they differ (a cracked tooth), else K_m shared equally by the pairs in
    contact."""
    from .friction import friction_arms, friction_coefficients

    tau = np.atleast_1d(np.asarray(tau, dtype=float))
    basis = error_basis(p, tau)
    K = np.broadcast_to(np.asarray(k_mesh, dtype=float), tau.shape)
    factors = [np.broadcast_to(np.asarray(v, dtype=float), tau.shape) for v in (mu, arm_p, arm_g)]
    stiffness = K[None, :] * basis
    mu_b, ap_b, ag_b = (np.repeat(v[None, :], basis.shape[0], axis=0) for v in factors)
    if p.friction_load_sharing == "equal":
        _, in_contact = contact_positions(tau, p)
        if pair_stiffness is None:
            k_i = np.where(in_contact, K[None, :] / in_contact.sum(axis=0)[None, :], 0.0)
        else:
            k_i = np.where(in_contact, np.asarray(pair_stiffness, dtype=float), 0.0)
            if k_i.shape != in_contact.shape:
                raise ValueError(f"pair_stiffness has shape {k_i.shape}: it must be {in_contact.shape} (pairs x times)")
        mu_i = friction_coefficients(tau, p)
        rho_p, rho_g = friction_arms(tau, p)
        s = p.friction_arm_scale
        stiffness[:2] = k_i
        mu_b[:2], ap_b[:2], ag_b[:2] = mu_i, mu_i * rho_p * s, mu_i * rho_g * s
    return ErrorLoads(stiffness, mu_b, ap_b, ag_b)


@takes_model
def error_amplitudes(p: GearParameters, errors: ManufacturingErrors, periods: ArrayLike) -> NDArray[np.float64]:
    """Amplitudes of the shapes of :func:`error_basis` in mesh ``periods`` j, shape (n_periods, 6, R): the
    error in period j is e(j T + tau) = sum_b amplitudes[j, b] basis[b](tau)."""
    j = np.asarray(periods, dtype=np.int64).ravel()
    T = gear_geometry(p).mesh_period
    w_p, w_g = _wheel_speeds(p)
    # pair 0 holds the teeth j, pair 1 the teeth j - 1
    pair0 = errors.pinion_pitch[:, j % p.z_p] + errors.gear_pitch[:, j % p.z_g]
    pair1 = errors.pinion_pitch[:, (j - 1) % p.z_p] + errors.gear_pitch[:, (j - 1) % p.z_g]
    out = [pair0, pair1]
    for E, phase, w in ((errors.pinion_eccentricity, errors.pinion_phase, w_p),
                        (errors.gear_eccentricity, errors.gear_phase, w_g)):
        # sin and cos of w T j + phase by the angle sum: the periods' and the gears' terms apart
        # (R + n_periods evaluations, not R n_periods)
        sj, cj = np.sin(w * T * j)[None, :], np.cos(w * T * j)[None, :]
        sp, cp = (E * np.sin(phase))[:, None], (E * np.cos(phase))[:, None]
        out += [cp * sj + sp * cj, cp * cj - sp * sj]
    return np.ascontiguousarray(np.stack(out, axis=0).transpose(2, 0, 1))


@takes_model
def static_transmission_error(t: ArrayLike, p: GearParameters, errors: ManufacturingErrors) -> NDArray[np.float64]:
    """The error e(t) the mesh lacks at times ``t`` (s), m, shape (R, n_t), from its definition: the mean
    of the pairs' pitch errors over the pairs in contact, plus both eccentricities."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    g = gear_geometry(p)
    j = np.floor(t / g.mesh_period).astype(np.int64)
    _, in_contact = contact_positions(t, p)
    e = np.zeros((errors.n_realisations, t.size))
    for i in range(2):  # pair i holds the teeth j - i
        teeth = j - i
        pitch = errors.pinion_pitch[:, teeth % p.z_p] + errors.gear_pitch[:, teeth % p.z_g]
        e += pitch * in_contact[i][None, :]
    e /= in_contact.sum(axis=0)[None, :]
    w_p, w_g = _wheel_speeds(p)
    e += errors.pinion_eccentricity[:, None] * np.sin(w_p * t[None, :] + errors.pinion_phase[:, None])
    e += errors.gear_eccentricity[:, None] * np.sin(w_g * t[None, :] + errors.gear_phase[:, None])
    return e
