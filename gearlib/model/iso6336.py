"""ISO 6336-1 (method B) single stiffness of a tooth pair: the independent reference of the
potential-energy stiffness (:mod:`gearlib.model.tooth_stiffness`).

c'_th = 1 / q', q' = C1 + C2/z_n1 + C3/z_n2 + C4 x1 + C5 x1/z_n1 + C6 x2 + C7 x2/z_n2 + C8 x1^2 + C9 x2^2
(mm um / N), c' = c'_th C_M C_R C_B cos(beta), C_M = 0.8 and C_R = 1 for solid discs,
C_B = [1 + 0.5 (1.2 - h_fP/m)] [1 - 0.02 (20 deg - alpha_Pn)] (ISO 6336-1:2006, method B;
coefficients as implemented and checked against ISO/TR 6336-30 in G. Reboucas' Drivetrain code).
ISO's subscript 1 is the wheel with fewer teeth (here the paper's driven gear, z = 47). The mesh
stiffness, ISO's mean over the mesh of the stiffness along the line of action, is
c_gamma_alpha = c' (0.75 eps_alpha + 0.25) (ISO 6336-1:2006, method B, for eps_alpha >= 1.2).

C_M = 0.8 is ISO's calibration from the theoretical stiffness to measured ones, not a tolerance:
the comparison with a potential-energy model is with c'_th (before C_M) as much as with c'.

References
----------
ISO 6336-1:2006 Calculation of load capacity of spur and helical gears - Part 1.
"""

from __future__ import annotations

from dataclasses import dataclass

from .geometry import gear_geometry
from .parameters import GearParameters, takes_model
from .tooth_stiffness import ToothProperties

__all__ = ["ISO6336Stiffness", "iso6336_stiffness", "iso6336_single_pair_stiffness"]

#: ISO 6336-1 method B, C1..C9 of q' (mm um / N).
_ISO_C = (0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182)
#: Young's modulus of steel behind ISO's c' (N/mm^2 -> Pa), the reference of its material scaling.
_ISO_E_STEEL = 2.06e11


@dataclass(frozen=True)
class ISO6336Stiffness:
    """ISO 6336-1 (method B) single stiffness of a tooth pair of solid spur gears.

    Attributes
    ----------
    q_prime : float
        Minimum flexibility of a tooth pair q', mm um / N (steel/steel).
    c_th : float
        Theoretical single stiffness c'_th = 1 / q', N / (mm um) (steel/steel).
    c_M, c_R, c_B : float
        Correction factor (0.8, theory to measurement, solid discs), gear-blank factor (1, solid
        discs), basic-rack factor [1 + 0.5 (1.2 - h_fP/m)] [1 - 0.02 (20 - alpha_Pn)].
    c_prime : float
        Single stiffness c' = c'_th C_M C_R C_B cos(beta), beta = 0, N / (mm um) (steel/steel).
    material_factor : float
        E / E_steel with E_steel = 206 GPa, applied to both per-pair stiffnesses below.
    face_width : float
        b, m.
    contact_ratio : float
        eps_alpha of the pair (:attr:`gearlib.model.geometry.Geometry.contact_ratio`).
    """

    q_prime: float
    c_th: float
    c_M: float
    c_R: float
    c_B: float
    c_prime: float
    material_factor: float
    face_width: float
    contact_ratio: float

    @property
    def c_gamma(self) -> float:
        """Mesh stiffness c_gamma_alpha = c' (0.75 eps_alpha + 0.25), N / (mm um) (steel/steel)."""
        return self.c_prime * (0.75 * self.contact_ratio + 0.25)

    @property
    def mesh_stiffness(self) -> float:
        """c_gamma_alpha b, N/m: ISO's mean mesh stiffness of the pair."""
        return self.c_gamma * self._per_unit

    @property
    def single_pair(self) -> float:
        """c' b, N/m: ISO's maximum stiffness of one tooth pair."""
        return self.c_prime * self._per_unit

    @property
    def theoretical_single_pair(self) -> float:
        """c'_th b, N/m: without ISO's theory-to-measurement correction C_M and rack factor C_B."""
        return self.c_th * self._per_unit

    @property
    def _per_unit(self) -> float:
        # 1 N/(mm um) is 1e9 N/m per metre of face width.
        return 1e9 * self.face_width * self.material_factor


@takes_model
def iso6336_stiffness(p: GearParameters, tooth: ToothProperties = ToothProperties()) -> ISO6336Stiffness:
    """ISO 6336-1 method B single stiffness of the pair (spur gears, zero profile shift).

    z_n = z for spur gears, and ISO's wheel 1 is the one with fewer teeth (the paper's driven gear
    here). The per-pair values scale ISO's steel/steel stiffness by E / 206 GPa. ISO's c' holds for
    a line load F_t K_A / b >= 100 N/mm and is reduced in proportion below it; that reduction needs the
    load and is not applied here.

    Examples
    --------
    >>> from gearlib import GearParameters, iso6336_stiffness
    >>> iso = iso6336_stiffness(GearParameters())
    >>> round(iso.c_prime, 2), round(iso.c_gamma, 2)  # N / (mm um)
    (14.19, 22.5)
    """
    z1, z2 = sorted((p.z_p, p.z_g))
    c1, c2, c3 = _ISO_C[:3]  # the profile-shift terms C4..C9 vanish for x1 = x2 = 0
    q_prime = c1 + c2 / z1 + c3 / z2
    c_th = 1.0 / q_prime
    c_m, c_r = 0.8, 1.0
    c_b = (1.0 + 0.5 * (1.2 - tooth.dedendum_coefficient)) * (1.0 - 0.02 * (20.0 - p.alpha_deg))
    return ISO6336Stiffness(
        q_prime=q_prime,
        c_th=c_th,
        c_M=c_m,
        c_R=c_r,
        c_B=c_b,
        c_prime=c_th * c_m * c_r * c_b,
        material_factor=tooth.youngs_modulus / _ISO_E_STEEL,
        face_width=tooth.face_width,
        contact_ratio=gear_geometry(p).contact_ratio,
    )


@takes_model
def iso6336_single_pair_stiffness(p: GearParameters, tooth: ToothProperties = ToothProperties()) -> float:
    """ISO 6336-1 single stiffness of one tooth pair, c' b, N/m (see :func:`iso6336_stiffness`)."""
    return iso6336_stiffness(p, tooth).single_pair
