"""Your own gear pair: the model's inputs from a pair's design data.

:class:`~gearlib.model.parameters.GearParameters` holds the paper's Table 1 by default. A designer knows
other things -- tooth numbers, module, pressure angle, face width, material, speed and torque -- and
:func:`gear_pair_from_design` derives every geometric and inertial input from them:

* pitch radii r = z m / 2 and the addendum h_a = (addendum coefficient) m (zero profile shift);
* masses of solid discs of the pitch radius and the face width, m = rho pi r^2 b (the paper's "solid
  discs"; the model's inertias follow as m r^2 / 2);
* the gear's torque from the lossless static balance, T_g = T_p z_g / z_p;
* the stiffness per tooth pair k_pair that gives the model's rectangular mesh stiffness (Fig. 2, a
  constant per pair) the mean mesh stiffness of the chosen reference: ISO 6336-1's
  c_gamma_alpha b (``stiffness="iso6336"``, default) or the time average of the potential-energy mesh
  (``stiffness="potential-energy"``, :mod:`gearlib.model.tooth_stiffness`). The model's mean is
  eps k_pair (eps the contact ratio), so k_pair = mean / eps.

What the design data do not give stays an assumption, with the book's default and its source, listed
in :attr:`GearDesign.assumptions`: the bearings' stiffness and damping, the mesh damping ratio, the
motor law's gain and the friction coefficient. Pass your own as keyword arguments.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from .geometry import gear_geometry
from .parameters import GearParameters, check_plausible as _plausible
from .tooth_stiffness import ToothProperties

__all__ = ["Material", "STEEL", "GearDesign", "gear_pair_from_design", "paper_parameters", "ASSUMED_INPUTS",
           "STIFFNESS_REFERENCES"]


@dataclass(frozen=True)
class Material:
    """A gear material, SI units.

    Attributes
    ----------
    youngs_modulus : float
        E, Pa, valid [1e9, 1e12] (a value in GPa, such as 206.8, is a unit slip and is refused).
    poisson_ratio : float
        nu, valid [0, 0.5).
    density : float
        rho, kg/m^3, valid [500, 25000] (a value in g/cm^3, such as 7.85, is refused).
    """

    youngs_modulus: float
    poisson_ratio: float
    density: float

    def __post_init__(self) -> None:
        _plausible("youngs_modulus", self.youngs_modulus, 1e9, 1e12, "Pa", "206.8e9 for steel, not 206.8 (GPa)")
        if not (isinstance(self.poisson_ratio, (int, float)) and 0.0 <= self.poisson_ratio < 0.5):
            raise ValueError(f"poisson_ratio={self.poisson_ratio!r} is out of range: valid range is [0, 0.5)")
        _plausible("density", self.density, 500.0, 25000.0, "kg/m^3", "7850 for steel, not 7.85 (g/cm^3)")


#: Steel: E and nu of Tian (2004) and Wu et al. (2008), the density of the paper's discs (7850 kg/m^3).
STEEL = Material(youngs_modulus=2.068e11, poisson_ratio=0.3, density=7850.0)

#: How k_pair is derived.
STIFFNESS_REFERENCES = ("iso6336", "potential-energy")

#: Inputs the design data do not give: field -> where the default comes from.
ASSUMED_INPUTS: dict[str, str] = {
    "k_bx": "bearing stiffness off the line of action, identified for the paper's pair (gearlib.studies."
            "identification): not your pair's; typical rolling bearings are of order 1e8 N/m",
    "k_by": "bearing stiffness along the line of action, identified for the paper's pair: not your pair's",
    "zeta_bearing": "bearing damping ratio 0.05, the book's assumption",
    "zeta_mesh": "mesh damping ratio 0.1, top of the usual 0.05-0.1 (the paper: 'high damping ratios')",
    "k_fb": "motor law gain of the paper's Eq. (19), 10 N m s/rad",
}


@dataclass(frozen=True)
class GearDesign:
    """A pair built from its design data.

    Attributes
    ----------
    params : the model's inputs.
    tooth : the tooth of the potential-energy model (face width and material of the design).
    module : m, m.
    face_width : b, m.
    stiffness : which reference set ``params.k_pair`` (one of :data:`STIFFNESS_REFERENCES`).
    mean_mesh_stiffness : that reference's mean mesh stiffness, N/m (= eps ``params.k_pair``).
    assumptions : field -> where its value comes from, for every input the design data do not give
        (your own values, passed as keywords, are listed as "given").
    """

    params: GearParameters
    tooth: ToothProperties
    module: float
    face_width: float
    stiffness: str
    mean_mesh_stiffness: float
    assumptions: dict[str, str]


def gear_pair_from_design(
    z_p: int, z_g: int, module: float, face_width: float, *, pinion_rpm: float, pinion_torque: float,
    mu0: float, pressure_angle_deg: float = 20.0, addendum_coefficient: float = 1.0,
    material: Material = STEEL, stiffness: str = "iso6336", **assumed: object,
) -> GearDesign:
    """The model of a spur pair from its design data (see the module docstring).

    Parameters
    ----------
    z_p, z_g : int
        Teeth of the pinion (the driving wheel) and of the gear.
    module : float
        m, m, valid [1e-4, 0.1] (3.2 mm is 3.2e-3).
    face_width : float
        b, m, valid [1e-3, 1] (16 mm is 16e-3).
    pinion_rpm : float
        Pinion speed, rev/min, valid (0, 1e5).
    pinion_torque : float
        Torque on the pinion, N m, valid (0, 1e6].
    mu0 : float
        Coulomb friction coefficient, required (0 for none; 0.03-0.2 is usual for lubricated steel).
    pressure_angle_deg : float
        alpha, degrees.
    addendum_coefficient : float
        h_a / m (1 for a standard rack).
    material : Material
        Both wheels' material (default :data:`STEEL`).
    stiffness : {"iso6336", "potential-energy"}
        Which mean mesh stiffness k_pair reproduces.
    **assumed
        Any other field of :class:`GearParameters` (bearings, damping, friction variants): your value
        replaces the book's default.

    Returns
    -------
    GearDesign

    Raises
    ------
    ValueError
        A value outside its range (the message names the unit expected), a field set twice, or a pair
        the model cannot take (contact ratio outside (1, 2), interference).

    Examples
    --------
    The 19/48 pair of Wu, Zuo & Parey (2008), module 3.2 mm, 16 mm face width:

    >>> d = gear_pair_from_design(19, 48, 3.2e-3, 16e-3, pinion_rpm=1500,
    ...                           pinion_torque=100, mu0=0.1)
    >>> round(d.params.r_p * 1e3, 1), round(d.params.T_g, 1)
    (30.4, 252.6)
    >>> sorted(d.assumptions)[:3]
    ['k_bx', 'k_by', 'k_fb']
    """
    if stiffness not in STIFFNESS_REFERENCES:
        raise ValueError(f"stiffness={stiffness!r} is invalid: one of {', '.join(map(repr, STIFFNESS_REFERENCES))}")
    for name in ("z_p", "z_g"):
        value = {"z_p": z_p, "z_g": z_g}[name]
        if isinstance(value, bool) or not isinstance(value, int) or not 5 <= value < 1000:
            raise ValueError(f"{name}={value!r} is invalid: an integer number of teeth in [5, 1000)")
    _plausible("module", module, 1e-4, 0.1, "m", "3.2e-3 for 3.2 mm")
    _plausible("face_width", face_width, 1e-3, 1.0, "m", "16e-3 for 16 mm")
    _plausible("pinion_rpm", pinion_rpm, 1e-6, 1e5, "rev/min", "1500 rpm")
    _plausible("pinion_torque", pinion_torque, 1e-6, 1e6, "N m", "100 for 100 N m, not 1e5 (N mm)")
    derived = {"z_p", "z_g", "r_p", "r_g", "m_p", "m_g", "n_p_rpm", "alpha_deg", "h_a", "T_p", "T_g", "k_pair", "mu0"}
    names = {f.name for f in fields(GearParameters)}
    clash = sorted(set(assumed) & derived)
    if clash:
        raise ValueError(f"{clash[0]}={assumed[clash[0]]!r}: that input is derived from the design data; "
                         "change the design argument instead")
    unknown = sorted(set(assumed) - names)
    if unknown:
        raise ValueError(f"unknown parameter {unknown[0]!r}: valid names are {', '.join(sorted(names - derived))}")
    r_p, r_g = z_p * module / 2.0, z_g * module / 2.0

    def disc(r: float) -> float:
        return material.density * math.pi * r**2 * face_width

    base = GearParameters(
        z_p=z_p, z_g=z_g, r_p=r_p, r_g=r_g, m_p=disc(r_p), m_g=disc(r_g), n_p_rpm=float(pinion_rpm),
        alpha_deg=float(pressure_angle_deg), h_a=addendum_coefficient * module, T_p=float(pinion_torque),
        T_g=float(pinion_torque) * z_g / z_p, mu0=mu0, **assumed,  # type: ignore[arg-type]
    )
    tooth = ToothProperties(face_width=face_width, youngs_modulus=material.youngs_modulus,
                            poisson_ratio=material.poisson_ratio)
    if stiffness == "iso6336":
        from .iso6336 import iso6336_stiffness

        mean = iso6336_stiffness(base, tooth).mesh_stiffness
    else:
        from .mesh import period_average
        from .tooth_stiffness import pe_mesh_stiffness

        mean = period_average(lambda t: pe_mesh_stiffness(t, base, tooth), base, gauss_points=16)
    params = base.replace(k_pair=mean / gear_geometry(base).contact_ratio)
    notes = {k: ("given" if k in assumed else v) for k, v in ASSUMED_INPUTS.items()}
    return GearDesign(params=params, tooth=tooth, module=float(module), face_width=float(face_width),
                      stiffness=stiffness, mean_mesh_stiffness=float(mean), assumptions=notes)


def paper_parameters() -> GearParameters:
    """The paper's case: Table 1 of Hamad, Brethee & Ibrahim (2021) with the book's assumptions where it
    gives none (the defaults of :class:`GearParameters`).

    Examples
    --------
    >>> p = paper_parameters()
    >>> p.z_p, p.z_g, p.is_paper_case
    (58, 47, True)
    """
    return GearParameters()
