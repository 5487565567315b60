"""Tooth-pair stiffness from the potential energy of the teeth, healthy or with a root crack.

The paper uses one constant stiffness per tooth pair, ``k_pair = 1e7 N/m``, and gives neither face
width nor material. This module computes what the tooth geometry of Table 1 implies instead, with
the potential-energy (PE) method, for a pair whose pinion tooth may carry a root crack. The
ISO 6336-1 (method B) single stiffness, its independent reference, is :mod:`gearlib.model.iso6336`.

Model
-----
Each tooth is a non-uniform cantilever on the gear body, loaded at its contact point by the normal
force F along the line of action; the pair compliance is the series sum (Yang & Lin 1987; Tian 2004;
Wu, Zuo & Parey 2008)

    1/k = 1/k_h + sum over pinion and gear tooth of (1/k_b + 1/k_s + 1/k_a + 1/k_f).

* Bending, shear and axial compression 1/k_b, 1/k_s, 1/k_a: strain energy of the cantilever,
  U = F^2 / (2 k), with F_b = F cos(alpha_1) (normal to the tooth centreline), F_a = F sin(alpha_1)
  (along it), the moment M(y) = F_b (y_c - y) - F_a h_c, and a rectangular section of thickness t(y)
  and width b (Yang & Lin 1987; Tian 2004, Eqs. for k_b, k_s, k_a; the 1.2 shear factor is Tian's):

      1/k_b = int M^2 / (E I F^2) dy,  1/k_s = int 1.2 cos^2(alpha_1) / (G A) dy,
      1/k_a = int sin^2(alpha_1) / (E A) dy,   I = b t^3 / 12,  A = b t,  G = E / (2 (1 + nu)).

  alpha_1 is the angle between the force and the normal to the tooth centreline at the contact
  point: alpha_1 = rho / r_b - alpha_2, rho the tooth's arm along the line of action (rho_p for the
  pinion, rho_g = N1N2 - rho_p for the gear) and alpha_2 = pi / (2 z) + inv(alpha) the half tooth
  angle on the base circle (zero profile shift).
* Root circle above the base circle. With a 20 deg pressure angle and dedendum 1.25 m this holds for
  z > 41, i.e. for both wheels of Table 1 (z = 58 and 47), so Tian's tooth clamped at the base circle
  does not fit. The cantilever is clamped at the root circle instead (the case of a root circle
  larger than the base circle, distinguished from the smaller one by Liang, Zuo & Pandey 2014): the
  involute is integrated from the contact point down to the section where it meets the root circle.
  The trochoidal fillet between the involute and the root circle is not modelled as part of the
  cantilever (the refined model of Ma et al. 2015 adds it). For z <= 41 (root circle below the base
  circle) the involute is integrated down to the base circle and continued by a straight flank of
  the base-circle half thickness down to the root circle (the straight-line root of the z <= 41
  models, e.g. Chen & Shao 2011); the module accepts both cases, the paper's gears need the first.
* Fillet foundation 1/k_f: the analytical formula of Sainsot, Velex & Duverger (2004),
  1/k_f = cos^2(alpha_1) / (E b) [L* (u_f/S_f)^2 + M* (u_f/S_f) + P* (1 + Q* tan^2(alpha_1))],
  L*, M*, P*, Q* fitted polynomials in theta_f and h_fi = r_f / r_int. theta_f is the half angle of
  the tooth where its fillet meets the root circle; for a tooth cut by the basic rack (zero shift,
  dedendum h_fP, tip radius rho_fP) the rack's tip land ends there, which gives
  theta_f = [pi/2 + 2 (h_fP - rho_fP) tan(alpha) / m + 2 rho_fP / (m cos(alpha))] / z (as used with
  Sainsot's formula by Chaari, Fakhfakh & Haddar 2009 and Ma et al. 2015). S_f = 2 r_f theta_f is the
  tooth's arc thickness there and u_f the distance along the centreline from the load line's
  intersection (r_b / cos(alpha_1) from the centre) down to the chord through those two points,
  r_f cos(theta_f).
* Hertzian contact: k_h = pi E b / (4 (1 - nu^2)), constant along the path (Yang & Lin 1987).

Model variants
--------------
The literature disagrees on two of these choices, and both are large (the book's chapter "A cracked
tooth" shows by how much). :class:`ToothProperties` has a switch for each, handled only here:

* ``clamp``: the cantilever clamped at the root circle (above: this book's default) or at the base
  circle, as Tian (2004) and Wu, Zuo & Parey (2008) clamp it whatever the root radius. With the base
  clamp the involute is integrated from the contact point to the base circle (alpha = alpha_2), nothing
  below it, and the crack starts on the base circle, where the half thickness is r_b sin(alpha_2).
  When the root circle lies above the base circle (both wheels of Table 1) that integral runs through
  the gear body below the root circle: Tian's beam is then longer than the tooth.
* ``fillet_foundation``: Sainsot's gear-body term in the series sum, or not (Tian 2004 and Wu et al.
  2008 have none).

:data:`STIFFNESS_MODELS` names the four combinations, three of them published models.
A crack whose path passes the tooth's centreline (Mohammed, Rantatalo & Aidanpaa 2013) is not
modelled: the depth stays within :func:`max_crack_depth`.

Every term is proportional to the face width b (all compliances carry 1/(E b)), so k scales with b:
``k(b) = k(b0) b / b0``; to match the paper's k_pair, scale b.

Crack
-----
A straight crack through the whole face width starts at the root of one pinion tooth (where the
modelled flank meets the root circle) and runs into the tooth at angle ``angle_deg`` to the tooth
centreline, to depth q (Tian 2004; Wu, Zuo & Parey 2008; the uniform-depth case of Chen & Shao
2011). Its tip lies h_q = h_root - q sin(angle) from the centreline. Every section whose half
thickness h exceeds h_q loses the cracked part: thickness h + h_q instead of 2 h, in both I and A of
the bending and shear integrals (Wu et al. 2008; Chen & Shao 2011, uniform crack). The model holds
while the tip stays on the cracked side of the centreline, h_q >= 0, i.e. q <= h_root / sin(angle)
(Chen & Shao 2011; beyond it Mohammed, Rantatalo & Aidanpaa 2013 use a different path). As in those
models, the crack leaves the Hertzian and axial-compression terms unchanged, and the fillet-foundation
term (a property of the gear body under the tooth, not of the cantilever's sections) is kept at its
healthy value.

Inputs not in the paper
-----------------------
Face width, Young's modulus, Poisson's ratio, the basic rack's dedendum and tip radius, and the bore
radius are not given by Hamad, Brethee & Ibrahim (2021). :class:`ToothProperties` holds them with
documented defaults; they are this book's assumptions. (The paper's masses, read as solid steel discs of the pitch radius,
7850 kg/m^3, imply a face width of about 22.5 mm for both wheels; the default below does not use it.)

References
----------
Yang D.C.H., Lin J.Y. (1987) Hertzian damping, tooth friction and bending elasticity in gear impact
dynamics. J. Mech. Trans. Autom. Des. 109(2), 189-196.
Tian X. (2004) Dynamic simulation for system response of gearbox including localized gear faults.
MSc thesis, University of Alberta.
Sainsot P., Velex P., Duverger O. (2004) Contribution of gear body to tooth deflections - a new
bidimensional analytical formula. J. Mech. Des. 126(4), 748-752. doi:10.1115/1.1758252.
Wu S., Zuo M.J., Parey A. (2008) Simulation of spur gear dynamics and estimation of fault growth.
J. Sound Vib. 317(3-5), 608-624.
Chen Z., Shao Y. (2011) Analytical mesh stiffness calculation of cracked spur gear pairs. Mech.
Mach. Theory 46(6), 840-853.
Chaari F., Fakhfakh T., Haddar M. (2009) Analytical modelling of spur gear tooth crack and influence
on gearmesh stiffness. Eur. J. Mech. A/Solids 28(3), 461-468.
Liang X., Zuo M.J., Pandey M. (2014) Analytical evaluation of time-varying mesh stiffness for
planetary gear system. Mech. Mach. Theory 76, 20-38.
Mohammed O.D., Rantatalo M., Aidanpaa J.-O. (2013) Improving mesh stiffness calculation of cracked
gears for the purpose of vibration-based fault analysis. Eng. Fail. Anal. 34, 235-251.
Ma H., Pang X., Feng R., Song R., Wen B. (2015) Improved time-varying mesh stiffness model of cracked
spur gears. Eng. Fail. Anal. 55, 271-287.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .geometry import gear_geometry
from .mesh import N_PAIRS, contact_positions
from .parameters import GearParameters, check_plausible, takes_model

__all__ = [
    "ToothProperties",
    "StiffnessModel",
    "STIFFNESS_MODELS",
    "CLAMPS",
    "Crack",
    "ToothGeometry",
    "PairToothGeometry",
    "ToothCompliances",
    "tooth_geometry",
    "max_crack_depth",
    "pair_stiffnesses",
    "cracked_pairs",
    "tooth_compliances",
    "pair_stiffness",
    "pe_mesh_stiffness",
]

#: Gauss-Legendre nodes per integration interval; the integrands are smooth on each interval (the
#: crack's kink is an interval end), so 24 nodes resolve them to round-off.
_N_GAUSS = 24
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(_N_GAUSS)

#: Sainsot, Velex & Duverger (2004), Table 1: X* = A/theta_f^2 + B h_fi^2 + C h_fi/theta_f + D/theta_f
#: + E h_fi + F for X* = L*, M*, P*, Q* (rows), columns A..F.
_SAINSOT = np.array(
    [
        [-5.574e-5, -1.9986e-3, -2.3015e-4, 4.7702e-3, 0.0271, 6.8045],
        [60.111e-5, 28.100e-3, -83.431e-4, -9.9256e-3, 0.1624, 0.9086],
        [-50.952e-5, 185.50e-3, 0.0538e-4, 53.300e-3, 0.2895, 0.9236],
        [-6.2042e-5, 9.0889e-3, -4.0964e-4, 7.8297e-3, -0.1472, 0.6904],
    ]
)



def _check(name: str, value: object, lo: float, hi: float, *, closed_lo: bool = False, closed_hi: bool = False) -> None:
    """Raise ValueError naming the field, its value and the valid range unless lo < value < hi."""
    lo_b, hi_b = "[" if closed_lo else "(", "]" if closed_hi else ")"
    text = f"{lo_b}{lo:g}, {hi:g}{hi_b}"
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name}={value!r} is invalid: must be a real number in {text}")
    v = float(value)
    ok = math.isfinite(v) and (v >= lo if closed_lo else v > lo) and (v <= hi if closed_hi else v < hi)
    if not ok:
        raise ValueError(f"{name}={value!r} is out of range: valid range is {text}")


@dataclass(frozen=True)
class ToothProperties:
    """Tooth data the paper does not give (this book's assumptions), SI units.

    Attributes
    ----------
    face_width : float
        Face width b, m, valid [1e-4, 1] (16 mm is 16e-3). Default 10 mm: a round number, *not* the paper's (which gives none). Every
        stiffness term of this module is proportional to b, so a caller can scale the results to any
        face width, e.g. to reproduce the paper's ``k_pair``.
    youngs_modulus : float
        E, Pa, valid [1e9, 1e12] (a value in GPa is refused). Default 2.068e11 (steel, the value of Tian 2004 and Wu et al. 2008).
    poisson_ratio : float
        nu, valid [0, 0.5). Default 0.3 (steel).
    dedendum_coefficient : float
        Dedendum of the basic rack over the module, h_fP / m: the root radius is r - h_fP. Default
        1.25 (ISO 53 profile A).
    root_fillet_coefficient : float
        Tip radius of the basic rack over the module, rho_fP / m, which sets the tooth's width where
        its fillet meets the root circle (Sainsot's theta_f). Default 0.38 (ISO 53 profile A); it must
        leave the rack a tip land, checked with the pair's pressure angle by :func:`tooth_geometry`.
    bore_ratio : float
        Bore (rim inner) radius over root radius, r_int / r_f, valid [1/7, 1/1.4]: the range of
        h_fi = r_f / r_int in [1.4, 7] over which Sainsot et al. (2004) fitted their fillet-foundation
        formula. Default 0.5 (a shaft bore of half the root radius; the paper's wheels are "solid
        discs" on shafts of unstated size).
    clamp : {"root", "base"}
        Where the cantilever is clamped. ``"root"`` (default, this book): at the root circle -- the
        involute down to the root circle when it lies above the base circle, else the involute to the
        base circle and a straight flank below it (Liang, Zuo & Pandey 2014). ``"base"``: at the base
        circle, whatever the root radius, as Tian (2004) and Wu, Zuo & Parey (2008) do; the crack then
        starts on the base circle.
    fillet_foundation : bool
        Whether the fillet-foundation compliance of Sainsot, Velex & Duverger (2004) is in the series
        sum (default True). Tian (2004) and Wu et al. (2008) have no such term.

    The named combinations of ``clamp`` and ``fillet_foundation`` that reproduce published models
    are :data:`STIFFNESS_MODELS`; :meth:`from_model` builds one, :attr:`model_name` names one.
    """

    face_width: float = 10.0e-3
    youngs_modulus: float = 2.068e11
    poisson_ratio: float = 0.3
    dedendum_coefficient: float = 1.25
    root_fillet_coefficient: float = 0.38
    bore_ratio: float = 0.5
    clamp: str = "root"
    fillet_foundation: bool = True

    def __post_init__(self) -> None:
        if self.clamp not in CLAMPS:
            raise ValueError(f"clamp={self.clamp!r} is invalid: one of {', '.join(map(repr, CLAMPS))}")
        if not isinstance(self.fillet_foundation, bool):
            raise ValueError(f"fillet_foundation={self.fillet_foundation!r} is invalid: True or False")
        check_plausible("face_width", self.face_width, 1e-4, 1.0, "m", "16e-3 for 16 mm")
        check_plausible("youngs_modulus", self.youngs_modulus, 1e9, 1e12, "Pa", "206.8e9 for steel, not 206.8 (GPa)")
        _check("poisson_ratio", self.poisson_ratio, 0.0, 0.5, closed_lo=True)
        _check("dedendum_coefficient", self.dedendum_coefficient, 0.0, math.inf)
        _check("root_fillet_coefficient", self.root_fillet_coefficient, 0.0, math.inf, closed_lo=True)
        _check("bore_ratio", self.bore_ratio, 1.0 / 7.0, 1.0 / 1.4, closed_lo=True, closed_hi=True)

    @property
    def shear_modulus(self) -> float:
        """G = E / (2 (1 + nu)), Pa."""
        return self.youngs_modulus / (2.0 * (1.0 + self.poisson_ratio))

    @classmethod
    def from_model(cls, name: str, **fields: object) -> "ToothProperties":
        """The tooth of the named stiffness model (a key of :data:`STIFFNESS_MODELS`); ``fields``
        set the other properties (face width, material, rack, bore).

        Examples
        --------
        >>> ToothProperties.from_model("tian2004", face_width=16e-3).clamp
        'base'
        """
        if name not in STIFFNESS_MODELS:
            raise ValueError(f"name={name!r} is invalid: one of {', '.join(map(repr, STIFFNESS_MODELS))}")
        clash = sorted({"clamp", "fillet_foundation"} & set(fields))
        if clash:
            raise ValueError(f"{clash[0]}={fields[clash[0]]!r} is invalid here: the model {name!r} sets it "
                             "(build ToothProperties(...) directly for another combination)")
        m = STIFFNESS_MODELS[name]
        return cls(clamp=m.clamp, fillet_foundation=m.fillet_foundation, **fields)  # type: ignore[arg-type]

    @property
    def model_name(self) -> str:
        """The key of :data:`STIFFNESS_MODELS` whose switches this tooth has."""
        return next(k for k, m in STIFFNESS_MODELS.items()
                    if (m.clamp, m.fillet_foundation) == (self.clamp, self.fillet_foundation))


#: Where the cantilever of :class:`ToothProperties` can be clamped.
CLAMPS = ("root", "base")


@dataclass(frozen=True)
class StiffnessModel:
    """A published combination of the tooth-stiffness terms (a preset of :class:`ToothProperties`).

    Attributes
    ----------
    name : key in :data:`STIFFNESS_MODELS`.
    label : who uses it, for tables and legends.
    clamp, fillet_foundation : the switches of :class:`ToothProperties` it sets.
    source : what it follows, with its references.
    """

    name: str
    label: str
    clamp: str
    fillet_foundation: bool
    source: str

    @property
    def switches(self) -> str:
        """The two choices in words, e.g. ``"base clamp, no fillet"``."""
        return f"{self.clamp} clamp, {'fillet' if self.fillet_foundation else 'no fillet'}"


#: The stiffness models side by side in the book: every combination of the two switches, three of them
#: published. Every preset shares the Hertzian term (Yang & Lin 1987) and Tian's (2004) bending, shear
#: and axial energies; they differ in where the cantilever ends and in the gear body's share.
STIFFNESS_MODELS: dict[str, StiffnessModel] = {
    m.name: m for m in (
        StiffnessModel(
            "book", "this book", "root", True,
            "Tian (2004) energies integrated down to the root circle (Liang, Zuo & Pandey 2014: root circle "
            "above the base circle), fillet foundation of Sainsot, Velex & Duverger (2004), Hertz after "
            "Yang & Lin (1987); crack from the root (Chen & Shao 2011, uniform depth)."),
        StiffnessModel(
            "tian2004", "Tian 2004, Wu et al. 2008", "base", False,
            "Tian (2004) and Wu, Zuo & Parey (2008): Hertz, bending, shear and axial compression of the "
            "involute cantilever clamped at the base circle; no gear-body term; crack from the base circle."),
        StiffnessModel(
            "sainsot2004", "Tian + Sainsot et al. 2004", "base", True,
            "Tian's cantilever clamped at the base circle in series with the fillet foundation of Sainsot, "
            "Velex & Duverger (2004): the later potential-energy models add Sainsot's term to Tian's "
            "energies (e.g. Chen & Shao 2011; where each clamps its tooth is that paper's choice)."),
        StiffnessModel(
            "root_no_fillet", "no fillet (not published)", "root", False,
            "This book's cantilever without the gear body: not a published model, it isolates the share of "
            "the fillet foundation."),
    )
}


@dataclass(frozen=True)
class Crack:
    """A straight root crack through the whole face width of one pinion tooth (Chen & Shao 2011).

    Attributes
    ----------
    depth : float
        Crack depth q along its path, m, >= 0; 0 is a healthy tooth. The upper limit depends on the
        gear (the tip must not pass the tooth centreline): see :func:`max_crack_depth`; it is checked
        when the crack is used.
    angle_deg : float
        Angle between the crack path and the tooth centreline, degrees, valid (0, 90]. Default 45
        (the angle of Wu, Zuo & Parey 2008).
    """

    depth: float = 0.0
    angle_deg: float = 45.0

    def __post_init__(self) -> None:
        _check("depth", self.depth, 0.0, math.inf, closed_lo=True)
        _check("angle_deg", self.angle_deg, 0.0, 90.0, closed_hi=True)


@dataclass(frozen=True)
class ToothGeometry:
    """The modelled tooth of one wheel. Lengths in m, angles in rad.

    Attributes
    ----------
    z : number of teeth.
    module : 2 r / z (per wheel: Table 1's rounded radii give slightly different modules).
    base_radius, root_radius, tip_radius : r_b, r_f = r - h_fP, r_a.
    alpha_2 : half tooth angle on the base circle, pi / (2 z) + inv(alpha) (zero profile shift).
    root_above_base : True when r_f > r_b (z > 41 for 20 deg and h_fP = 1.25 m).
    clamp : where the cantilever is clamped, ``"root"`` or ``"base"`` (:attr:`ToothProperties.clamp`).
    straight_flank : True when a straight flank of the base-circle half thickness continues the
        involute from the base circle down to the root circle (root clamp, root below base circle).
    root_half_thickness : half thickness of the modelled tooth at its clamped section (the root
        circle, or the base circle for the base clamp), m: the crack starts there.
    root_height : height of that section above the wheel centre, m.
    theta_f : half angle of the tooth where its fillet meets the root circle (Sainsot's theta_f).
    involute_start : integration variable alpha (Tian 2004) at the lower end of the involute: where it
        meets the root circle for the root clamp with the root above the base circle, else alpha_2
        (the base circle).
    """

    z: int
    module: float
    base_radius: float
    root_radius: float
    tip_radius: float
    alpha_2: float
    root_above_base: bool
    clamp: str
    straight_flank: bool
    root_half_thickness: float
    root_height: float
    theta_f: float
    involute_start: float


@dataclass(frozen=True)
class PairToothGeometry:
    """Tooth geometry of the pinion and the gear."""

    pinion: ToothGeometry
    gear: ToothGeometry


def _tooth(z: int, r: float, r_b: float, r_a: float, alpha: float, tooth: ToothProperties) -> ToothGeometry:
    module = 2.0 * r / z
    r_f = r - tooth.dedendum_coefficient * module
    if r_f <= 0.0:
        raise ValueError(
            f"dedendum_coefficient={tooth.dedendum_coefficient!r} puts the root circle of the {z}-tooth wheel at "
            f"r_f = {r_f * 1e3:.4g} mm: the root radius must be positive"
        )
    alpha_2 = math.pi / (2.0 * z) + math.tan(alpha) - alpha
    if tooth.clamp == "root" and r_f > r_b:
        # The involute point at radius r has roll angle sqrt((r/r_b)^2 - 1) = alpha_2 - alpha (Tian's variable).
        start = alpha_2 - math.sqrt((r_f / r_b) ** 2 - 1.0)
        h_root = r_b * (math.sin(start) + (alpha_2 - start) * math.cos(start))
        height = math.sqrt(r_f**2 - h_root**2)
    else:
        # Clamped at the base circle (Tian's tooth, or the base circle above a lower root circle).
        start = alpha_2
        h_root = r_b * math.sin(alpha_2)
        height = math.sqrt(r_f**2 - h_root**2) if tooth.clamp == "root" else r_b * math.cos(alpha_2)
    rho, h_f = tooth.root_fillet_coefficient, tooth.dedendum_coefficient
    theta_f = (math.pi / 2.0 + 2.0 * (h_f - rho) * math.tan(alpha) + 2.0 * rho / math.cos(alpha)) / z
    return ToothGeometry(
        z=z,
        module=module,
        base_radius=r_b,
        root_radius=r_f,
        tip_radius=r_a,
        alpha_2=alpha_2,
        root_above_base=r_f > r_b,
        clamp=tooth.clamp,
        straight_flank=tooth.clamp == "root" and r_f <= r_b,
        root_half_thickness=h_root,
        root_height=height,
        theta_f=theta_f,
        involute_start=start,
    )


@takes_model
@lru_cache(maxsize=256)
def tooth_geometry(p: GearParameters, tooth: ToothProperties = ToothProperties()) -> PairToothGeometry:
    """Tooth geometry of both wheels (cached: both inputs are immutable).

    Raises
    ------
    ValueError
        If ``tooth.dedendum_coefficient`` leaves no clearance for the mating tip (h_fP <= h_a) or puts
        the root circle above the lowest contact point of a wheel.
    """
    g = gear_geometry(p)
    alpha = math.radians(p.alpha_deg)
    # The rack's tip radius must fit between its flank and tip line: tip land half width >= 0.
    tan_a = math.tan(alpha)
    rho_max = (math.pi / 4.0 - tooth.dedendum_coefficient * tan_a) / (1.0 / math.cos(alpha) - tan_a)
    if tooth.root_fillet_coefficient > rho_max:
        raise ValueError(
            f"root_fillet_coefficient={tooth.root_fillet_coefficient!r} is out of range: valid range is "
            f"[0, {rho_max:.4g}] for dedendum_coefficient={tooth.dedendum_coefficient!r} and alpha_deg={p.alpha_deg!r} "
            "(the basic rack needs a tip land)"
        )
    pinion = _tooth(p.z_p, p.r_p, g.r_bp, g.r_ap, alpha, tooth)
    gear = _tooth(p.z_g, p.r_g, g.r_bg, g.r_ag, alpha, tooth)
    for w in (pinion, gear):
        dedendum = tooth.dedendum_coefficient * w.module
        if dedendum <= p.h_a:
            raise ValueError(
                f"dedendum_coefficient={tooth.dedendum_coefficient!r} gives a dedendum of {dedendum * 1e3:.4g} mm on the "
                f"{w.z}-tooth wheel, not more than the addendum h_a={p.h_a * 1e3:.4g} mm of its mate: valid range is "
                f"({p.h_a / w.module:.4g}, inf) for no tip/root interference"
            )
    # Lowest contact points: the pinion's at A (rho_p = AC), the gear's at B (rho_g = FB).
    for w, arm in ((pinion, g.ac), (gear, g.fb)):
        r_low = math.hypot(w.base_radius, arm)
        if r_low <= w.root_radius:
            raise ValueError(
                f"dedendum_coefficient={tooth.dedendum_coefficient!r}: the root circle of the {w.z}-tooth wheel "
                f"(r_f = {w.root_radius * 1e3:.4g} mm) lies above its lowest contact point (r = {r_low * 1e3:.4g} mm)"
            )
    return PairToothGeometry(pinion=pinion, gear=gear)


@takes_model
def max_crack_depth(p: GearParameters, tooth: ToothProperties = ToothProperties(), angle_deg: float = 45.0) -> float:
    """Deepest crack the model allows on the pinion tooth, m: tip on the centreline, h_root / sin(angle)."""
    _check("angle_deg", angle_deg, 0.0, 90.0, closed_hi=True)
    return tooth_geometry(p, tooth).pinion.root_half_thickness / math.sin(math.radians(angle_deg))


@dataclass(frozen=True)
class ToothCompliances:
    """Compliances of one tooth pair along the path of contact, m/N, arrays shaped like ``rho_p``.

    Attributes
    ----------
    hertz : Hertzian contact, 1/k_h (Yang & Lin 1987).
    bending_p, shear_p, axial_p, fillet_p : pinion tooth's bending, shear, axial compression (Tian
        2004) and fillet foundation (Sainsot et al. 2004); the crack acts on bending_p and shear_p.
    bending_g, shear_g, axial_g, fillet_g : the same for the gear tooth.
    """

    hertz: NDArray[np.float64]
    bending_p: NDArray[np.float64]
    shear_p: NDArray[np.float64]
    axial_p: NDArray[np.float64]
    fillet_p: NDArray[np.float64]
    bending_g: NDArray[np.float64]
    shear_g: NDArray[np.float64]
    axial_g: NDArray[np.float64]
    fillet_g: NDArray[np.float64]

    @property
    def pinion(self) -> NDArray[np.float64]:
        """Total compliance of the pinion tooth, m/N."""
        return self.bending_p + self.shear_p + self.axial_p + self.fillet_p

    @property
    def gear(self) -> NDArray[np.float64]:
        """Total compliance of the gear tooth, m/N."""
        return self.bending_g + self.shear_g + self.axial_g + self.fillet_g

    @property
    def total(self) -> NDArray[np.float64]:
        """Compliance of the pair, 1/k, m/N."""
        return self.hertz + self.pinion + self.gear


def _gauss(a: NDArray[np.float64], b: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Gauss-Legendre nodes and weights on [a, b] for each element of a, b (shape (n, _N_GAUSS))."""
    half = 0.5 * (b - a)[:, None]
    return 0.5 * (a + b)[:, None] + half * _GAUSS_X, half * _GAUSS_W


def _cantilever(
    w: ToothGeometry, alpha_1: NDArray[np.float64], h_q: float, tooth: ToothProperties
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Bending, shear and axial compliances (m/N) of tooth ``w`` loaded at angles ``alpha_1`` (1-D).

    ``h_q`` is the crack tip's distance from the centreline (m); in bending and shear, sections
    thicker than it lose the cracked side, t = h + min(h, h_q). A healthy tooth has h_q = inf, t = 2 h.
    """
    r_b, a2 = w.base_radius, w.alpha_2
    # The contact point in Tian's variable alpha = -alpha_1; its height and half thickness.
    y_c = r_b * (np.cos(alpha_1) + (alpha_1 + a2) * np.sin(alpha_1))
    h_c = r_b * ((alpha_1 + a2) * np.cos(alpha_1) - np.sin(alpha_1))
    cos1, sin1 = np.cos(alpha_1)[:, None], np.sin(alpha_1)[:, None]

    def sections(split: NDArray[np.float64]) -> list[tuple[NDArray[np.float64], ...]]:
        """(height y, half thickness h, weight dy) of the quadrature sections, contact point to root.

        The involute is integrated in two pieces, split at ``split`` (where the crack begins to thin
        the sections: a kink of the integrand), then the straight flank below the base circle if any.
        """
        out = []
        for a, b in ((lo, split), (split, hi)):
            x, wt = _gauss(a, b)
            phi = a2 - x  # roll angle of the section's involute point
            y = r_b * (np.cos(x) - phi * np.sin(x))
            h = r_b * (np.sin(x) + phi * np.cos(x))
            out.append((y, h, wt * r_b * phi * np.cos(x)))  # dy = -r_b phi cos(x) dx, reversed limits
        if w.straight_flank:
            # Straight flank of the base-circle half thickness from the base circle down to the root.
            y, wt = _gauss(np.full_like(lo, w.root_height), np.full_like(lo, r_b * math.cos(a2)))
            out.append((y, np.full_like(y, r_b * math.sin(a2)), wt))  # exact: M^2 is quadratic in y
        return out

    def integrals(pieces: list[tuple[NDArray[np.float64], ...]], h_q: float) -> tuple[NDArray[np.float64], ...]:
        """int 12 (M/F)^2 / t^3 dy, int dy / t (t = h + min(h, h_q)) and int dy / (2 h)."""
        moment_term, area_term, healthy_area_term = (np.zeros_like(alpha_1) for _ in range(3))
        for y, h, dy in pieces:
            t = h + np.minimum(h, h_q)
            moment = cos1 * (y_c[:, None] - y) - sin1 * h_c[:, None]  # M / F
            moment_term += np.sum(12.0 * moment**2 / t**3 * dy, axis=1)
            area_term += np.sum(dy / t, axis=1)
            healthy_area_term += np.sum(dy / (2.0 * h), axis=1)
        return moment_term, area_term, healthy_area_term

    lo = -alpha_1
    hi = np.full_like(lo, w.involute_start)
    moment_term, area_term, axial_term = integrals(sections(hi), math.inf)
    if math.isfinite(h_q):
        # The crack models thin the sections in bending and shear only; axial compression keeps the
        # healthy sections (and, computed on the healthy nodes, exactly the healthy value).
        moment_term, area_term, _ = integrals(sections(np.clip(_involute_alpha_at(w, h_q), lo, hi)), h_q)
    eb = tooth.youngs_modulus * tooth.face_width
    bending = moment_term / eb
    shear = 1.2 * np.cos(alpha_1) ** 2 * area_term / (tooth.shear_modulus * tooth.face_width)
    axial = np.sin(alpha_1) ** 2 * axial_term / eb
    return bending, shear, axial


def _involute_alpha_at(w: ToothGeometry, h_q: float) -> float:
    """Tian's alpha of the involute section whose half thickness is h_q (the crack's reach).

    On the modelled involute (alpha <= min(0, involute_start)) the half thickness r_b (sin(alpha) +
    (alpha_2 - alpha) cos(alpha)) grows monotonically towards the root, so bisection is safe. Returns
    the lower end of the involute when no involute section is thicker than h_q (healthy tooth).
    """
    r_b, a2 = w.base_radius, w.alpha_2
    top = min(w.involute_start, 0.0)  # half thickness peaks at alpha = 0 (tangent parallel to centreline)

    def half(x: float) -> float:
        return r_b * (math.sin(x) + (a2 - x) * math.cos(x))

    if h_q >= half(top):
        return w.involute_start
    lo = -math.pi / 2.0  # far above any tip: the involute's half thickness is negative there
    hi = top
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if half(mid) > h_q:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def _fillet(w: ToothGeometry, alpha_1: NDArray[np.float64], tooth: ToothProperties) -> NDArray[np.float64]:
    """Fillet-foundation compliance, m/N (Sainsot, Velex & Duverger 2004); zero if the model has none."""
    if not tooth.fillet_foundation:
        return np.zeros_like(alpha_1)
    h_fi = 1.0 / tooth.bore_ratio
    th = w.theta_f
    terms = np.array([1.0 / th**2, h_fi**2, h_fi / th, 1.0 / th, h_fi, 1.0])
    l_s, m_s, p_s, q_s = _SAINSOT @ terms
    u_f = w.base_radius / np.cos(alpha_1) - w.root_radius * math.cos(th)
    ratio = u_f / (2.0 * w.root_radius * th)
    return (
        np.cos(alpha_1) ** 2
        / (tooth.youngs_modulus * tooth.face_width)
        * (l_s * ratio**2 + m_s * ratio + p_s * (1.0 + q_s * np.tan(alpha_1) ** 2))
    )


def _crack_tip(w: ToothGeometry, crack: Crack | None) -> float:
    """Distance of the crack tip from the centreline, m (inf for a healthy tooth: no section thinned)."""
    if crack is None or crack.depth == 0.0:
        return math.inf
    limit = w.root_half_thickness / math.sin(math.radians(crack.angle_deg))
    if crack.depth > limit:
        raise ValueError(
            f"depth={crack.depth!r} m is out of range: valid range is [0, {limit:.6g}] m for this pinion at "
            f"angle_deg={crack.angle_deg!r} (crack tip at most on the tooth centreline: h_root / sin(angle) with "
            f"h_root = {w.root_half_thickness * 1e3:.4g} mm; Chen & Shao 2011)"
        )
    return w.root_half_thickness - crack.depth * math.sin(math.radians(crack.angle_deg))


def _arms(rho_p: ArrayLike, p: GearParameters) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Validated pinion arms (as an array) and the gear's, N1N2 - rho_p."""
    g = gear_geometry(p)
    rho = np.asarray(rho_p, dtype=float)
    lo, hi = g.ac, g.ac + g.path_length
    tol = 1e-9 * g.path_length
    bad = ~np.isfinite(rho) | (rho < lo - tol) | (rho > hi + tol)
    if np.any(bad):
        raise ValueError(
            f"rho_p={float(rho[bad].ravel()[0])!r} m is outside the path of contact: valid range is "
            f"[{lo:.6g}, {hi:.6g}] m (AC to AC + AB, gearlib.model.geometry)"
        )
    return rho, g.n1n2 - rho


@takes_model
def tooth_compliances(
    rho_p: ArrayLike, p: GearParameters, tooth: ToothProperties = ToothProperties(), crack: Crack | None = None
) -> ToothCompliances:
    """Per-term compliances of one tooth pair, m/N.

    Parameters
    ----------
    rho_p : array_like
        Pinion arm of the contact point, distance from N1 along the line of action, m; within the
        path of contact [AC, AC + AB] (:func:`gearlib.model.mesh.contact_positions` gives it in time).
    p : GearParameters
        Gear pair (Table 1 geometry).
    tooth : ToothProperties
        Face width, material, dedendum, bore (not in the paper).
    crack : Crack, optional
        Root crack of the pinion tooth of this pair; None or zero depth for a healthy pair.

    Returns
    -------
    ToothCompliances
        Arrays shaped like ``rho_p``; every term is proportional to 1 / face_width.

    Raises
    ------
    ValueError
        A position outside the path of contact, or a crack deeper than :func:`max_crack_depth`.
    """
    rho, rho_g = _arms(rho_p, p)
    geo = tooth_geometry(p, tooth)
    h_q = _crack_tip(geo.pinion, crack)
    shape = rho.shape
    flat_p, flat_g = rho.ravel(), rho_g.ravel()
    a1_p = flat_p / geo.pinion.base_radius - geo.pinion.alpha_2
    a1_g = flat_g / geo.gear.base_radius - geo.gear.alpha_2
    b_p, s_p, a_p = _cantilever(geo.pinion, a1_p, h_q, tooth)
    b_g, s_g, a_g = _cantilever(geo.gear, a1_g, math.inf, tooth)
    hertz = 4.0 * (1.0 - tooth.poisson_ratio**2) / (math.pi * tooth.youngs_modulus * tooth.face_width)

    def shaped(x: NDArray[np.float64]) -> NDArray[np.float64]:
        return x.reshape(shape)

    return ToothCompliances(
        hertz=np.full(shape, hertz),
        bending_p=shaped(b_p),
        shear_p=shaped(s_p),
        axial_p=shaped(a_p),
        fillet_p=shaped(_fillet(geo.pinion, a1_p, tooth)),
        bending_g=shaped(b_g),
        shear_g=shaped(s_g),
        axial_g=shaped(a_g),
        fillet_g=shaped(_fillet(geo.gear, a1_g, tooth)),
    )


@takes_model
def pair_stiffness(
    rho_p: ArrayLike, p: GearParameters, tooth: ToothProperties = ToothProperties(), crack: Crack | None = None
) -> NDArray[np.float64]:
    """Stiffness of one tooth pair along the line of action, N/m: 1 / (sum of its compliances).

    See :func:`tooth_compliances` for the arguments; the crack, if any, is on this pair's pinion tooth.

    Examples
    --------
    At the pitch point, healthy and with a 1 mm root crack on the pinion tooth:

    >>> from gearlib import Crack, GearParameters, gear_geometry
    >>> p = GearParameters()
    >>> rho = gear_geometry(p).pitch_arm_p
    >>> healthy = float(pair_stiffness(rho, p))
    >>> cracked = float(pair_stiffness(rho, p, crack=Crack(1e-3)))
    >>> round(healthy / 1e8, 3), round(cracked / 1e8, 3)
    (1.487, 1.4)
    """
    return 1.0 / tooth_compliances(rho_p, p, tooth, crack).total


@takes_model
def cracked_pairs(t: ArrayLike, p: GearParameters) -> NDArray[np.bool_]:
    """Which tracked pair carries the cracked pinion tooth at time ``t`` (s), shape ``(2, *t.shape)``.

    The cracked tooth is the one that enters contact at A at t = 0 (and every z_p mesh periods
    after): the pair entering in mesh period k carries pinion tooth k mod z_p.
    """
    t = np.asarray(t, dtype=float)
    g = gear_geometry(p)
    # Same division as contact_positions' np.mod, so that the period count and the arm agree.
    period = np.floor_divide(g.r_bp * g.omega_p * t, g.base_pitch)
    i = np.arange(N_PAIRS).reshape((N_PAIRS,) + (1,) * t.ndim)
    return np.mod(period - i, p.z_p) == 0  # pair i entered i mesh periods before the current one


@takes_model
def pair_stiffnesses(
    t: ArrayLike, p: GearParameters, tooth: ToothProperties = ToothProperties(), crack: Crack | None = None,
    cracked: ArrayLike | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """PE stiffness of each tracked tooth pair at time ``t`` (s), N/m, and which pairs are in contact.

    Both arrays have shape ``(2, *t.shape)``; a pair out of contact has stiffness 0. The pairs follow the
    nominal rotation of :func:`gearlib.model.mesh.contact_positions`. ``cracked`` (booleans broadcastable to
    that shape) marks the pairs whose pinion tooth carries ``crack``; by default
    :func:`cracked_pairs` (pinion tooth 0 is cracked).
    """
    t = np.asarray(t, dtype=float)
    rho, in_contact = contact_positions(t, p)
    if crack is None or crack.depth == 0.0:
        with_crack = np.zeros_like(in_contact)
    else:
        with_crack = in_contact & np.broadcast_to(cracked_pairs(t, p) if cracked is None else cracked, in_contact.shape)
    healthy = in_contact & ~with_crack
    k_pair = np.zeros_like(rho)
    if np.any(healthy):
        k_pair[healthy] = pair_stiffness(rho[healthy], p, tooth)
    if np.any(with_crack):
        k_pair[with_crack] = pair_stiffness(rho[with_crack], p, tooth, crack)
    return k_pair, in_contact


@takes_model
def pe_mesh_stiffness(
    t: ArrayLike, p: GearParameters, tooth: ToothProperties = ToothProperties(), crack: Crack | None = None
) -> NDArray[np.float64]:
    """Mesh stiffness K_m(t), N/m: the PE pair stiffness summed over the pairs in contact
    (:func:`pair_stiffnesses`). Without a crack K_m is mesh-periodic."""
    return pair_stiffnesses(t, p, tooth, crack)[0].sum(axis=0)
