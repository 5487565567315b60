"""Coulomb sliding friction along the path of contact (the paper's Eqs. 4-11, corrected).

Sign conventions, derived from the geometry
-------------------------------------------
Take the line of action as the y axis, pointing from N1 to N2, and x perpendicular to it, pointing
from the pinion's centre towards N1. Each wheel's angle is positive in its own sense of rotation. The
surface velocities at a contact point, perpendicular to the line of action, are -rho_p omega_p
(pinion) and -rho_g omega_g (gear), so the pinion slides over the gear at -V_s with

    V_s = rho_p omega_p - rho_g omega_g                                  (Eq. 6)

negative in the approach (rho_p below the pitch arm), zero at the pitch point, positive in the recess.
Friction opposes the relative sliding: the force on the pinion is +mu N along x with
mu = mu0 sgn(V_s) (Eq. 7), and -mu N on the gear. The torque of that force is -rho_p mu N about the
pinion (in the pinion's sense) and +rho_g mu N about the gear (in the gear's sense). Friction power on
the nominal motion is then

    P_f = -mu N rho_p omega_p + mu N rho_g omega_g = -mu0 N |V_s| <= 0.

Eq. (14) as printed adds T_fg with the pinion's sign (-rho_g mu N), which gives
P_f = -mu N (rho_p omega_p + rho_g omega_g), positive for half of each cycle. The parameter
``friction_torque_sign`` selects the derived (``"dissipative"``) or the printed sign. The power is
computed from the derived equations of motion, not from these lines, by
:func:`gearlib.model.system.friction_power` (also ``gearlib.friction_power``); its tests check it against
-mu0 N |V_s| and never positive.

Equal load sharing: N_i = N / n for the n pairs in contact, so F_f = N sum(mu_i) / n,
T_fp = N sum(mu_i rho_p,i) / n and T_fg = N sum(mu_i rho_g,i) / n. The three load-normalised sums
(:class:`FrictionFactors`) are what the equations of motion need. The variants of
:class:`~gearlib.model.parameters.GearParameters` (load sharing, regularised sign, actual sliding
velocity, a scale on the arms) change these factors here and nowhere else.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .geometry import gear_geometry
from .mesh import contact_positions
from .parameters import GearParameters, takes_model

__all__ = [
    "FrictionFactors",
    "friction_arms",
    "sliding_velocity",
    "friction_coefficients",
    "friction_factors",
    "friction_force",
    "friction_torques",
    "gear_torque_sign",
]


@takes_model
def friction_arms(t: ArrayLike, p: GearParameters) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Friction arms rho_p,i and rho_g,i = N1N2 - rho_p,i of the two tooth pairs, m.

    Returns arrays of shape ``(2, *t.shape)``; use :func:`gearlib.model.mesh.contact_positions` for which pairs
    are in contact.
    """
    rho_p, _ = contact_positions(t, p)
    return rho_p, gear_geometry(p).n1n2 - rho_p


@takes_model
def sliding_velocity(
    t: ArrayLike, p: GearParameters, angular_velocities: tuple[ArrayLike, ArrayLike] | None = None
) -> NDArray[np.float64]:
    """Sliding velocity V_s,i = rho_p,i omega_p - rho_g,i omega_g of each pair, m/s.

    Parameters
    ----------
    t : array_like
        Time, s.
    p : GearParameters
    angular_velocities : (omega_p, omega_g), optional
        Actual angular velocities, rad/s; default the nominal ones (the paper's Eq. 6).

    The result has one row per pair, shape (2,) + t.shape; NaN for a pair that is not in contact (it has no sliding
    velocity).

    Examples
    --------
    Pair 0 enters at A (approach: negative), pair 1 is past the pitch point (recess: positive):

    >>> from gearlib import GearParameters, sliding_velocity
    >>> v = sliding_velocity([0.0], GearParameters())[:, 0]
    >>> [round(float(x), 3) for x in v]
    [-1.25, 0.168]
    """
    g = gear_geometry(p)
    w_p, w_g = (g.omega_p, g.omega_g) if angular_velocities is None else angular_velocities
    if p.sliding_pinion_speed_scale != 1.0:  # a hypothesis of how the paper may have computed V_s
        w_p = p.sliding_pinion_speed_scale * np.asarray(w_p)
    rho_p, rho_g = friction_arms(t, p)
    _, in_contact = contact_positions(t, p)
    return np.where(in_contact, rho_p * np.asarray(w_p) - rho_g * np.asarray(w_g), np.nan)


@takes_model
def friction_coefficients(
    t: ArrayLike, p: GearParameters, angular_velocities: tuple[ArrayLike, ArrayLike] | None = None
) -> NDArray[np.float64]:
    """Signed friction coefficients mu_i = mu0 sgn(V_s,i); zero for a pair out of contact.

    With ``p.friction_sign_width = w > 0`` the sign is regularised: mu_i = mu0 tanh(V_s,i / w).
    """
    vs = np.nan_to_num(sliding_velocity(t, p, angular_velocities), nan=0.0)
    w = p.friction_sign_width
    sign = np.sign(vs) if w == 0.0 else np.tanh(vs / w)
    _, in_contact = contact_positions(t, p)
    return np.where(in_contact, p.mu0 * sign, 0.0)


@dataclass(frozen=True)
class FrictionFactors:
    """Friction per unit mesh force (equal load sharing), arrays over time.

    Attributes
    ----------
    mu : F_f / N = sum(mu_i) / n, dimensionless.
    arm_p : T_fp / N = sum(mu_i rho_p,i) / n, m.
    arm_g : T_fg / N = sum(mu_i rho_g,i) / n, m.
    """

    mu: NDArray[np.float64]
    arm_p: NDArray[np.float64]
    arm_g: NDArray[np.float64]


@takes_model
def friction_factors(
    t: ArrayLike, p: GearParameters, angular_velocities: tuple[ArrayLike, ArrayLike] | None = None,
    shares: ArrayLike | None = None,
) -> FrictionFactors:
    """Load-normalised friction force and torque arms at time ``t`` (s).

    The share of the mesh force each pair's friction sees follows ``p.friction_load_sharing``:
    1/n (equal load sharing, the paper's model), 1 (no load sharing), or 1 for pair 0 only.
    ``shares``, shape ``(2, *t.shape)``, gives the shares N_i / N directly instead, e.g. in proportion to
    the pairs' stiffnesses when they differ (:mod:`gearlib.cracked_mesh`); each column must sum to 1
    over the pairs in contact.
    """
    rho_p, rho_g = friction_arms(t, p)
    _, in_contact = contact_positions(t, p)
    mu_i = friction_coefficients(t, p, angular_velocities)
    if shares is not None:
        share = np.asarray(shares, dtype=float)
        if share.shape != in_contact.shape:
            raise ValueError(f"shares has shape {share.shape}: it must be {in_contact.shape} (pairs x times)")
        total = np.where(in_contact, share, 0.0).sum(axis=0)
        if not np.allclose(total, 1.0, rtol=1e-9, atol=1e-12):
            raise ValueError("shares must add up to 1 over the pairs in contact at every time")
    elif p.friction_load_sharing == "equal":
        share = np.broadcast_to(1.0 / in_contact.sum(axis=0), in_contact.shape)
    elif p.friction_load_sharing == "full-load":
        share = np.ones(in_contact.shape)
    else:  # "single-pair"
        share = np.zeros(in_contact.shape)
        share[0] = 1.0
    weighted = mu_i * share
    arms = weighted * p.friction_arm_scale
    return FrictionFactors(
        mu=weighted.sum(axis=0),
        arm_p=(arms * rho_p).sum(axis=0),
        arm_g=(arms * rho_g).sum(axis=0),
    )


@takes_model
def friction_force(t: ArrayLike, mesh_force: ArrayLike, p: GearParameters) -> NDArray[np.float64]:
    """Total friction force F_f = sum(mu_i N_i) on the pinion, along x, N (Eq. 9 summed over pairs)."""
    return friction_factors(t, p).mu * np.asarray(mesh_force, dtype=float)


@takes_model
def friction_torques(
    t: ArrayLike, mesh_force: ArrayLike, p: GearParameters
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Friction torques T_fp = sum(mu_i N_i rho_p,i) and T_fg = sum(mu_i N_i rho_g,i), N m (Eqs. 10-11).

    These are magnitudes with the sign of mu; how each acts on its wheel is set by the equations of
    motion (the pinion's is subtracted, the gear's added with :func:`gear_torque_sign`).
    """
    f = friction_factors(t, p)
    n = np.asarray(mesh_force, dtype=float)
    return f.arm_p * n, f.arm_g * n


@takes_model
def gear_torque_sign(p: GearParameters) -> float:
    """+1 for the derived, dissipative sign of T_fg in the gear's equation, -1 for the printed Eq. (14)."""
    return 1.0 if p.friction_torque_sign == "dissipative" else -1.0
