"""The tooth-stiffness models of the literature side by side: what their two disputed choices do.

Every model of :data:`gearlib.model.tooth_stiffness.STIFFNESS_MODELS` is evaluated on one gear pair:
the healthy single-pair stiffness along the path of contact, its maximum in single contact against
ISO 6336-1's c' b, the healthy mesh stiffness's time average against ISO's c_gamma_alpha b, the share of
the fillet foundation at the pitch point, and the stiffness a root crack removes at given fractions of
each model's own deepest crack (:func:`~gearlib.model.tooth_stiffness.max_crack_depth`), along the path
and in the mesh stiffness while the cracked tooth passes.

Two pairs are named here: the book's (Table 1 with the 10 mm steel tooth of
:class:`~gearlib.model.tooth_stiffness.ToothProperties`) and the pair of Wu, Zuo & Parey (2008): 19/48
teeth, module 3.2 mm, 20 deg, face width 16 mm, E = 206.8 GPa, nu = 0.3, a 45 deg root crack. Tian
(2004) and Wu et al. (2008) use this pair; its other inputs (speed, masses) play no part here.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from ..model.geometry import gear_geometry
from ..model.iso6336 import ISO6336Stiffness, iso6336_stiffness
from ..model.mesh import period_average
from ..model.parameters import GearParameters
from ..model.system import Model, as_parameters
from ..model.tooth_stiffness import (
    STIFFNESS_MODELS, Crack, StiffnessModel, ToothProperties, max_crack_depth, pair_stiffness, pe_mesh_stiffness,
    tooth_compliances,
)

__all__ = ["CRACK_FRACTIONS", "PairCase", "book_pair", "wu2008_pair", "StiffnessModelResult",
           "StiffnessModelComparison", "stiffness_model_comparison"]

#: Crack depths compared, as fractions of each model's deepest crack (tip on the centreline).
CRACK_FRACTIONS = (0.0, 0.25, 0.5, 0.75, 1.0)


@dataclass(frozen=True)
class PairCase:
    """A gear pair of the comparison: its parameters, its tooth data and where they come from."""

    label: str
    params: GearParameters
    tooth: ToothProperties
    source: str


def book_pair() -> PairCase:
    """Table 1 with this book's tooth (10 mm steel face, ISO 53 rack: :class:`ToothProperties`)."""
    return PairCase("this book (Table 1, 58/47)", GearParameters(), ToothProperties(),
                    "Hamad et al. (2021), Table 1; tooth data: this book's assumptions")


def wu2008_pair() -> PairCase:
    """The pair of Wu, Zuo & Parey (2008): 19/48 teeth, module 3.2 mm, addendum 1 module, 16 mm face.

    Zero profile shift and the ISO 53 rack's dedendum (1.25 m) are this book's reading; E and nu are
    those of :class:`ToothProperties` (Wu's values)."""
    m = 3.2e-3
    p = GearParameters(z_p=19, z_g=48, r_p=19 * m / 2, r_g=48 * m / 2, h_a=m)
    return PairCase("Wu et al. 2008 (19/48, m 3.2 mm)", p, ToothProperties(face_width=16e-3),
                    "Wu, Zuo & Parey (2008): z = 19/48, m = 3.2 mm, b = 16 mm, 20 deg, E = 206.8 GPa, nu = 0.3")


@dataclass(frozen=True)
class StiffnessModelResult:
    """One stiffness model on one pair. Stiffnesses in N/m, depths in m.

    Attributes
    ----------
    model : the preset.
    tooth : its tooth properties.
    full_depth : the model's deepest crack (tip on the centreline), m.
    healthy_pair : healthy pair stiffness at the comparison's ``rho_p``, N/m.
    cracked_pair : pair stiffness with the cracked pinion tooth, shape (n_fractions, n_rho), N/m
        (row 0 is healthy when the first fraction is 0).
    mesh : mesh stiffness K_m at the comparison's ``t``, shape (n_fractions, n_t), N/m.
    max_single_pair : maximum healthy pair stiffness in single contact, N/m (ISO's c' b is its peer).
    mean_mesh : time average of the healthy mesh stiffness, N/m (ISO's c_gamma_alpha b is its peer).
    fillet_share_at_pitch : the fillet foundation's share (pinion + gear) of the pair's compliance at the
        pitch point.
    """

    model: StiffnessModel
    tooth: ToothProperties
    full_depth: float
    healthy_pair: NDArray[np.float64]
    cracked_pair: NDArray[np.float64]
    mesh: NDArray[np.float64]
    max_single_pair: float
    mean_mesh: float
    fillet_share_at_pitch: float

    @property
    def loss(self) -> NDArray[np.float64]:
        """Share of the healthy pair stiffness the crack removes, 1 - k_cracked / k_healthy, (n_fractions, n_rho)."""
        return 1.0 - self.cracked_pair / self.healthy_pair

    @property
    def loss_range(self) -> NDArray[np.float64]:
        """Smallest and largest ``loss`` along the path of contact, shape (n_fractions, 2)."""
        return np.stack([self.loss.min(axis=1), self.loss.max(axis=1)], axis=1)


@dataclass(frozen=True)
class StiffnessModelComparison:
    """The stiffness models side by side on one pair.

    Attributes
    ----------
    case : the pair.
    iso : ISO 6336-1 stiffness of the pair (method B) with the case's tooth.
    angle_deg : crack angle to the tooth centreline.
    crack_fractions : crack depths as fractions of each model's ``full_depth``.
    rho_p : pinion arms along the path of contact, m (from A to B).
    t : times of ``mesh``, s: from a quarter mesh period before the cracked tooth enters at A (t = 0) to
        a quarter period after it has left (eps mesh periods), in mesh periods ``t / T``.
    results : one :class:`StiffnessModelResult` per model, in the order asked for.
    """

    case: PairCase
    iso: ISO6336Stiffness
    angle_deg: float
    crack_fractions: tuple[float, ...]
    rho_p: NDArray[np.float64]
    t: NDArray[np.float64]
    results: tuple[StiffnessModelResult, ...]

    def result(self, name: str) -> StiffnessModelResult:
        """The result of the model ``name`` (ValueError naming the models compared)."""
        for r in self.results:
            if r.model.name == name:
                return r
        raise ValueError(f"name={name!r} is invalid: one of {', '.join(r.model.name for r in self.results)}")


def _checked(models: Sequence[str], fractions: Sequence[float]) -> tuple[tuple[str, ...], tuple[float, ...]]:
    names = tuple(models)
    if not names or any(n not in STIFFNESS_MODELS for n in names):
        raise ValueError(f"models={models!r} is invalid: names from {', '.join(STIFFNESS_MODELS)}")
    fr = tuple(float(f) for f in fractions)
    if not fr or any(not 0.0 <= f <= 1.0 for f in fr):
        raise ValueError(f"crack_fractions={fractions!r} is invalid: fractions of the deepest crack in [0, 1]")
    return names, fr


def stiffness_model_comparison(
    case: PairCase | Model | None = None, models: Sequence[str] = tuple(STIFFNESS_MODELS), *,
    crack_fractions: Sequence[float] = CRACK_FRACTIONS, angle_deg: float = 45.0, n_points: int = 401,
    n_times: int = 600,
) -> StiffnessModelComparison:
    """Every model of ``models`` on ``case`` (default :func:`book_pair`; parameters or a built model take
    the book's tooth), healthy and with a root crack at ``crack_fractions`` of each model's deepest.

    ``n_points`` positions along the path of contact, ``n_times`` instants of the mesh stiffness.

    Examples
    --------
    >>> from gearlib import stiffness_model_comparison, wu2008_pair
    >>> c = stiffness_model_comparison(wu2008_pair(), ["book", "tian2004"],
    ...                                crack_fractions=(0.0, 1.0))
    >>> # the largest single-pair stiffness over ISO's c'b
    >>> [round(r.max_single_pair / c.iso.single_pair, 2) for r in c.results]
    [1.1, 3.18]
    """
    if case is None:
        case = book_pair()
    elif not isinstance(case, PairCase):
        case = PairCase("given parameters", as_parameters(case), ToothProperties(), "the caller's")
    names, fractions = _checked(models, crack_fractions)
    if not isinstance(n_points, int) or n_points < 3 or not isinstance(n_times, int) or n_times < 3:
        raise ValueError(f"n_points={n_points!r}, n_times={n_times!r} are invalid: integers >= 3")
    p = case.params
    g = gear_geometry(p)
    rho = np.linspace(g.ac, g.ac + g.path_length, n_points)
    single = (rho >= g.ac + g.path_length - g.base_pitch) & (rho <= g.ac + g.base_pitch)
    if not np.any(single):  # contact ratio near 2: keep the pitch point
        single = np.abs(rho - g.pitch_arm_p) == np.min(np.abs(rho - g.pitch_arm_p))
    T = g.mesh_period
    t = np.linspace(-0.25 * T, (g.contact_ratio + 0.25) * T, n_times)
    results = []
    for name in names:
        tooth = replace(case.tooth, clamp=STIFFNESS_MODELS[name].clamp,
                        fillet_foundation=STIFFNESS_MODELS[name].fillet_foundation)
        full = max_crack_depth(p, tooth, angle_deg)
        cracks = [None if f == 0.0 else Crack(depth=f * full, angle_deg=angle_deg) for f in fractions]
        healthy = pair_stiffness(rho, p, tooth)
        cracked = np.array([pair_stiffness(rho, p, tooth, c) for c in cracks])
        mesh = np.array([pe_mesh_stiffness(t, p, tooth, c) for c in cracks])
        pitch = tooth_compliances(np.array([g.pitch_arm_p]), p, tooth)
        results.append(StiffnessModelResult(
            model=STIFFNESS_MODELS[name], tooth=tooth, full_depth=full, healthy_pair=healthy,
            cracked_pair=cracked, mesh=mesh, max_single_pair=float(healthy[single].max()),
            mean_mesh=period_average(lambda s: pe_mesh_stiffness(s, p, tooth), p, gauss_points=16),
            fillet_share_at_pitch=float(((pitch.fillet_p + pitch.fillet_g) / pitch.total)[0]),
        ))
    return StiffnessModelComparison(case=case, iso=iso6336_stiffness(p, case.tooth), angle_deg=float(angle_deg),
                                    crack_fractions=fractions, rho_p=rho, t=t, results=tuple(results))
