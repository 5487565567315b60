"""Geometry and kinematics derived from :class:`~gearlib.model.parameters.GearParameters`.

Conventions (also used by :mod:`gearlib.model.mesh` and :mod:`gearlib.model.friction`):

* The line of action runs from N1 (tangent point on the pinion's base circle) to N2 (on the gear's).
  The pinion's friction arm rho_p is the distance from N1 to a contact point, the gear's arm
  rho_g = N1N2 - rho_p the distance from N2.
* Contact starts at A, where the gear's tip circle cuts the line of action (rho_p = AC, Eq. 1) and ends
  at B, where the pinion's tip circle cuts it (rho_g = FB, Eq. 2). The pitch point P lies at
  rho_p = r_bp tan(alpha) = r_p sin(alpha).
* Speed ratio. Table 1's pitch radii are rounded (2 r / z differs between the wheels in the 4th digit).
  We take the gear speed from the radii, omega_g = omega_p r_bp / r_bg, the one rule under which the
  nominal rotation leaves the mesh deflection unchanged *and* sliding vanishes exactly at the pitch
  point. It gives 1832.3 rpm where Table 1 prints 1832.6 rpm (= 1485 z_p / z_g).
* Inertias: solid discs of the pitch radius, I = m r^2 / 2 ("solid discs" in the paper).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

from .involute import contact_path
from ..paper import PRINTED_CONTACT_RATIO
from .parameters import GearParameters, takes_model

__all__ = ["Geometry", "TimeBase", "gear_geometry", "contact_path_of", "contact_ratio_of", "valid_addendum_range",
           "PRINTED_CONTACT_RATIO"]


@takes_model
def contact_path_of(p: GearParameters) -> tuple[float, float, float]:
    """Arms at the ends of the path of contact and the contact ratio of ``p`` (:func:`gearlib.model.involute.contact_path`).

    Returns
    -------
    (AC, FB, contact_ratio) : tuple of float
        AC = rho_p at the start of contact (m, Eq. 1), FB = rho_g at the end of contact (m, Eq. 2),
        contact ratio = path length / base pitch (dimensionless).
    """
    return contact_path(p.z_p, p.r_p, p.r_g, p.alpha_deg, p.h_a)


@takes_model
def valid_addendum_range(p: GearParameters) -> tuple[float, float]:
    """The addenda h_a (m) for which the model holds with ``p``'s other dimensions: the open interval
    where 1 < contact ratio < 2 and the tip circles stay inside the tangent points N1N2.

    The contact ratio grows with h_a (from 0 at h_a = 0), so each end is one root (Brent's method).
    """
    from scipy.optimize import brentq

    alpha = math.radians(p.alpha_deg)
    n1n2 = (p.r_p + p.r_g) * math.sin(alpha)
    # Interference: the tip radius r + h_a reaches sqrt(N1N2^2 + r_b^2) on one of the wheels.
    h_interference = min(math.hypot(n1n2, r * math.cos(alpha)) - r for r in (p.r_p, p.r_g))
    eps = lambda h: contact_path(p.z_p, p.r_p, p.r_g, p.alpha_deg, h)[2]  # noqa: E731
    lo = brentq(lambda h: eps(h) - 1.0, 0.0, h_interference, xtol=1e-12)
    hi = brentq(lambda h: eps(h) - 2.0, lo, h_interference, xtol=1e-12) if eps(h_interference) > 2.0 else h_interference
    return lo, hi


@takes_model
def contact_ratio_of(p: GearParameters) -> float:
    """Contact ratio from the geometry (path of contact / base pitch)."""
    return contact_path_of(p)[2]


@dataclass(frozen=True)
class TimeBase:
    """The clocks of a parameter set: what a result needs to put its samples and lines on an axis.

    Attributes
    ----------
    mesh_period : T = 1 / GMF, s.
    gmf_hz : gear-mesh frequency z_p n_p / 60, Hz.
    pinion_shaft_hz, gear_shaft_hz : shaft rotation frequencies, Hz.
    revolution_period : one pinion revolution, z_p T, s.
    z_p : mesh periods per pinion revolution (shaft order of the GMF).
    """

    mesh_period: float
    gmf_hz: float
    pinion_shaft_hz: float
    gear_shaft_hz: float
    revolution_period: float
    z_p: int


@dataclass(frozen=True)
class Geometry:
    """Derived geometry and kinematics. Lengths in m, angles in rad, speeds in rad/s, frequencies in Hz.

    Attributes
    ----------
    r_bp, r_bg : base radii r cos(alpha).
    r_ap, r_ag : tip radii r + h_a.
    base_pitch : p_b = 2 pi r_bp / z_p (Eq. 3, DF = CF).
    n1n2 : length N1N2 = (r_p + r_g) sin(alpha) between the base-circle tangent points.
    ac : pinion arm at the start of contact (Eq. 1).
    fb : gear arm at the end of contact (Eq. 2).
    path_length : length AB of the path of contact.
    pitch_arm_p : pinion arm at the pitch point, r_p sin(alpha).
    contact_ratio : AB / p_b, derived (the model uses this one).
    contact_ratio_printed : the value printed in Table 1 (:data:`gearlib.paper.PRINTED_CONTACT_RATIO`; for comparison only).
    omega_p, omega_g : nominal angular speeds.
    n_g_rpm : nominal gear speed, rev/min.
    pinion_shaft_hz, gear_shaft_hz : shaft rotation frequencies.
    gmf_hz : gear-mesh frequency z_p n_p / 60.
    mesh_period : 1 / GMF, s.
    I_p, I_g : polar inertias of solid discs, kg m^2.
    equivalent_mass : m_e = I_p I_g / (I_p r_bg^2 + I_g r_bp^2), kg (mass of the torsional mesh mode).
    z_p : pinion teeth (mesh periods per pinion revolution).
    """

    r_bp: float
    r_bg: float
    r_ap: float
    r_ag: float
    base_pitch: float
    n1n2: float
    ac: float
    fb: float
    path_length: float
    pitch_arm_p: float
    contact_ratio: float
    contact_ratio_printed: float
    omega_p: float
    omega_g: float
    n_g_rpm: float
    pinion_shaft_hz: float
    gear_shaft_hz: float
    gmf_hz: float
    mesh_period: float
    I_p: float
    I_g: float
    equivalent_mass: float
    z_p: int

    @property
    def time_base(self) -> TimeBase:
        """The mesh period, GMF and shaft frequencies (:class:`TimeBase`)."""
        return TimeBase(mesh_period=self.mesh_period, gmf_hz=self.gmf_hz, pinion_shaft_hz=self.pinion_shaft_hz,
                        gear_shaft_hz=self.gear_shaft_hz, revolution_period=self.z_p * self.mesh_period,
                        z_p=self.z_p)


@takes_model
@lru_cache(maxsize=256)
def gear_geometry(p: GearParameters) -> Geometry:
    """Compute the :class:`Geometry` of a parameter set (cached: parameters are immutable).

    Examples
    --------
    >>> from gearlib import GearParameters, gear_geometry
    >>> g = gear_geometry(GearParameters())
    >>> round(g.contact_ratio, 4), round(g.base_pitch * 1e3, 3)
    (1.7814, 4.082)
    """
    alpha = math.radians(p.alpha_deg)
    r_bp, r_bg = p.r_p * math.cos(alpha), p.r_g * math.cos(alpha)
    ac, fb, eps = contact_path_of(p)
    n1n2 = (p.r_p + p.r_g) * math.sin(alpha)
    base_pitch = 2.0 * math.pi * r_bp / p.z_p
    omega_p = 2.0 * math.pi * p.n_p_rpm / 60.0
    omega_g = omega_p * r_bp / r_bg
    pinion_shaft_hz = p.n_p_rpm / 60.0
    gmf = p.z_p * pinion_shaft_hz
    I_p, I_g = 0.5 * p.m_p * p.r_p**2, 0.5 * p.m_g * p.r_g**2
    return Geometry(
        r_bp=r_bp,
        r_bg=r_bg,
        r_ap=p.r_p + p.h_a,
        r_ag=p.r_g + p.h_a,
        base_pitch=base_pitch,
        n1n2=n1n2,
        ac=ac,
        fb=fb,
        path_length=n1n2 - ac - fb,
        pitch_arm_p=p.r_p * math.sin(alpha),
        contact_ratio=eps,
        contact_ratio_printed=PRINTED_CONTACT_RATIO,
        omega_p=omega_p,
        omega_g=omega_g,
        n_g_rpm=omega_g * 60.0 / (2.0 * math.pi),
        pinion_shaft_hz=pinion_shaft_hz,
        gear_shaft_hz=omega_g / (2.0 * math.pi),
        gmf_hz=gmf,
        mesh_period=1.0 / gmf,
        I_p=I_p,
        I_g=I_g,
        equivalent_mass=I_p * I_g / (I_p * r_bg**2 + I_g * r_bp**2),
        z_p=p.z_p,
    )
