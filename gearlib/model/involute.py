"""The path of contact of two involute spur gears from their basic dimensions (Eqs. 1-3).

Plain numbers in, plain numbers out, no other module of the package imported: both the parameter
validation (:mod:`gearlib.model.parameters`) and the derived geometry (:mod:`gearlib.model.geometry`) use it, so
it sits below both.
"""

from __future__ import annotations

import math

__all__ = ["contact_path"]


def contact_path(z_p: int, r_p: float, r_g: float, alpha_deg: float, h_a: float) -> tuple[float, float, float]:
    """Arms at the ends of the path of contact and the contact ratio.

    Parameters
    ----------
    z_p : pinion teeth; r_p, r_g : pitch radii, m; alpha_deg : pressure angle, degrees; h_a : addendum, m.

    Returns
    -------
    (AC, FB, contact_ratio) : tuple of float
        AC = rho_p at the start of contact (m, Eq. 1), FB = rho_g at the end of contact (m, Eq. 2),
        contact ratio = path length / base pitch (dimensionless, base pitch from Eq. 3).
    """
    alpha = math.radians(alpha_deg)
    r_bp, r_bg = r_p * math.cos(alpha), r_g * math.cos(alpha)
    r_ap, r_ag = r_p + h_a, r_g + h_a
    n1n2 = (r_p + r_g) * math.sin(alpha)
    ac = n1n2 - math.sqrt(r_ag**2 - r_bg**2)
    fb = n1n2 - math.sqrt(r_ap**2 - r_bp**2)
    base_pitch = 2.0 * math.pi * r_bp / z_p
    return ac, fb, (n1n2 - ac - fb) / base_pitch
