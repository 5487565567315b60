"""How might the paper's computation have differed? The friction-effect study.

The paper reports friction more than doubling the pinion's Y amplitude and raising 3 x GMF in Y from
24 to 937. Our model (equal load sharing, derived signs) gives almost no change in Y. Each plausible
difference is a documented field of :class:`~gearlib.parameters.GearParameters`; this module runs
them all with and without friction and reports which of the paper's numbers move.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .geometry import gear_geometry
from .paper import FRICTION_PEAK_FACTOR, PAPER
from .parameters import GearParameters
from .periodic import periodic_steady_state

__all__ = ["VARIANTS", "VariantResult", "friction_variant_study", "steady_response"]

#: name -> (description, parameter changes)
VARIANTS: dict[str, tuple[str, dict[str, Any]]] = {
    "derived": ("our model: equal load sharing, derived signs, equivalent-mass damping", {}),
    "printed-sign": ("gear friction torque with Eq. (14)'s sign", {"friction_torque_sign": "as-printed"}),
    "printed-damping": ("mesh damping of Eq. (12), 2 zeta sqrt(K_m (I_p + I_g))", {"damping_form": "as-printed"}),
    "printed-both": ("both printed forms", {"friction_torque_sign": "as-printed", "damping_form": "as-printed"}),
    "full-load": ("no load sharing: every pair's friction sees the whole N", {"friction_load_sharing": "full-load"}),
    "single-pair": ("second pair left out: only pair 0 carries friction", {"friction_load_sharing": "single-pair"}),
    "k_fb=1": ("speed-feedback gain 1 N m s/rad instead of 10", {"k_fb": 1.0}),
    "k_fb=100": ("speed-feedback gain 100 N m s/rad", {"k_fb": 100.0}),
    "tanh": ("regularised sign, tanh(V_s / 0.05 m/s)", {"friction_sign_width": 0.05}),
    "actual-velocity": ("sign of V_s from the vibrating angular velocities (nonlinear)",
                        {"sliding_velocity_source": "actual"}),
}


@dataclass(frozen=True)
class VariantResult:
    """Steady-state pinion accelerations (m/s^2) of one variant, without and with friction.

    Attributes
    ----------
    name, description : the variant.
    without, with_ : dict with ``y_peak``, ``x_peak``, ``y`` (1-3 x GMF), ``x`` (1-3 x GMF).
    y_peak_ratio : Y peak with / without friction (the paper: more than 2).
    reproduces_pattern : Y peak at least doubled, Y 3 x GMF grown at least tenfold and X at GMF within a
        factor of 3 of the paper's 357 -- the paper's friction effect in three numbers.
    method : "periodic" (exact steady state) or "time integration" (nonlinear variants).
    """

    name: str
    description: str
    without: dict[str, Any]
    with_: dict[str, Any]
    y_peak_ratio: float
    reproduces_pattern: bool
    method: str


def steady_response(p: GearParameters, *, t_end: float = 0.04) -> tuple[dict[str, Any], str]:
    """Pinion Y/X peak and 1-3 x GMF amplitudes in steady state (m/s^2) for any variant.

    Linear variants use the exact periodic solver; the regularised sign and the actual sliding
    velocity need time integration (LSODA, from equilibrium, last 20 mesh periods of ``t_end``).
    """
    if p.friction_is_piecewise_affine:
        ss = periodic_steady_state(p)
        return {
            "y_peak": ss.peak_of("y_p"), "x_peak": ss.peak_of("x_p"),
            "y": ss.harmonic_amplitudes("y_p").tolist(), "x": ss.harmonic_amplitudes("x_p").tolist(),
        }, "periodic"
    from .simulation import simulate
    from .spectra import harmonic_amplitudes

    per = 64
    run = simulate(p, t_end=t_end, method="LSODA", rtol=1e-7, samples_per_period=per)
    w = run.steady_window(20)
    g = gear_geometry(p)
    y, x = run.acceleration[run.dof("y_p")][w], run.acceleration[run.dof("x_p")][w]
    dt = g.mesh_period / per
    return {
        "y_peak": float(np.abs(y).max()), "x_peak": float(np.abs(x).max()),
        "y": harmonic_amplitudes(y, dt, g.gmf_hz).tolist(), "x": harmonic_amplitudes(x, dt, g.gmf_hz).tolist(),
    }, "time integration"


def friction_variant_study(
    p: GearParameters | None = None, names: tuple[str, ...] | None = None
) -> list[VariantResult]:
    """Run each variant (default: all of :data:`VARIANTS`) with mu0 = 0 and with ``p.mu0``."""
    p = GearParameters() if p is None else p
    names = tuple(VARIANTS) if names is None else names
    out = []
    for name in names:
        if name not in VARIANTS:
            raise ValueError(f"unknown variant {name!r}: valid names are {', '.join(VARIANTS)}")
        desc, changes = VARIANTS[name]
        q = p.replace(**changes)
        with_, method = steady_response(q)
        without, _ = steady_response(q.replace(mu0=0.0))
        ratio = with_["y_peak"] / without["y_peak"]
        x_paper = PAPER["with_friction"]["x_p"]["harmonics"][0]
        pattern = (
            ratio >= FRICTION_PEAK_FACTOR
            and with_["y"][2] >= 10.0 * without["y"][2]
            and x_paper / 3.0 <= with_["x"][0] <= 3.0 * x_paper
        )
        out.append(VariantResult(name, desc, without, with_, ratio, bool(pattern), method))
    return out
