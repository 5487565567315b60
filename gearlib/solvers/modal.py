"""Linear modal analysis of the mean system (the paper's Section 3.1).

The mean system replaces the mesh stiffness wave by its average eps k_pair (and the mesh damping by
the matching value) and leaves friction out, as the paper does. Its state-space eigenvalues give the
natural frequencies and damping ratios. The reduced state (see :mod:`gearlib.model.equations`) has no
rigid-body zero root; with the motor law of Eq. (19) the rigid-body rotation is a real, strongly
damped root (a speed mode), not a vibration mode, and is reported separately.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..model.equations import DOF_NAMES
from ..model.parameters import GearParameters
from ..model.system import Model, as_system

__all__ = [
    "Mode", "ModalAnalysis", "FrequencyResponse", "RESONANCE_TOLERANCE", "modal_analysis", "frequency_response",
    "excited_states",
]


@dataclass(frozen=True)
class Mode:
    """One vibration mode of the mean system.

    Attributes
    ----------
    frequency_hz : undamped natural frequency |lambda| / 2 pi, Hz.
    damped_frequency_hz : Im(lambda) / 2 pi, Hz.
    damping_ratio : -Re(lambda) / |lambda|.
    dominant_dof : DOF holding the largest share of the mode's kinetic energy.
    energy_share : kinetic-energy fraction of each DOF, in :data:`DOF_NAMES` order.
    shape : complex velocity shape of the six DOFs (rad/s, m/s), normalised to unit max modulus.
    eigenvalue : lambda, 1/s.
    """

    frequency_hz: float
    damped_frequency_hz: float
    damping_ratio: float
    dominant_dof: str
    energy_share: tuple[float, ...]
    shape: NDArray[np.complex128]
    eigenvalue: complex


@dataclass(frozen=True)
class ModalAnalysis:
    """Modes of the mean system.

    Attributes
    ----------
    params : parameters.
    modes : vibration modes (complex pairs), sorted by frequency.
    real_roots : real eigenvalues, 1/s. With k_fb > 0 one of them is the rigid-body speed mode,
        decaying as exp(lambda t) under the motor's speed feedback; others (if any) are overdamped.
    mesh_stiffness : the mean mesh stiffness used, N/m.
    note : one line on how the rigid-body rotation is treated.
    """

    params: GearParameters
    modes: tuple[Mode, ...]
    real_roots: tuple[float, ...]
    mesh_stiffness: float
    note: str

    def frequencies_hz(self) -> NDArray[np.float64]:
        return np.array([m.frequency_hz for m in self.modes])


def modal_analysis(model: Model) -> ModalAnalysis:
    """Eigen-analysis of the mean (average-stiffness, friction-free) system of a model (or parameters).

    Examples
    --------
    >>> from gearlib import GearParameters, modal_analysis
    >>> f = modal_analysis(GearParameters()).frequencies_hz()
    >>> [round(x) for x in f]
    [923, 1007, 1254, 1539, 2173]
    """
    sys_ = as_system(model)
    p = sys_.params
    coeffs = sys_.mean_coefficients()
    A = sys_.state_matrix(coeffs, reduced=True)
    lam, vec = np.linalg.eig(A)
    masses = np.diag(sys_.mass_matrix())  # kinetic energy T = v^H M v / 2, M diagonal (tested)
    scale = max(np.abs(lam).max(), 1.0)
    modes, reals = [], []
    for i in range(lam.size):
        li = lam[i]
        if abs(li.imag) <= 1e-9 * scale:
            reals.append(float(li.real))
            continue
        if li.imag < 0:
            continue
        v = vec[sys_.n_positions():, i]
        energy = masses * np.abs(v) ** 2
        share = energy / energy.sum()
        shape = v / v[np.argmax(np.abs(v))]
        modes.append(
            Mode(
                frequency_hz=abs(li) / (2 * math.pi),
                damped_frequency_hz=li.imag / (2 * math.pi),
                damping_ratio=-li.real / abs(li),
                dominant_dof=DOF_NAMES[int(np.argmax(share))],
                energy_share=tuple(float(x) for x in share),
                shape=shape,
                eigenvalue=complex(li),
            )
        )
    modes.sort(key=lambda m: m.frequency_hz)
    note = (
        "rigid-body rotation removed by the coordinate s = r_bp phi_p - r_bg phi_g; "
        + ("the motor law leaves a real speed root" if p.k_fb > 0 else "k_fb = 0 leaves a free speed root (0)")
    )
    return ModalAnalysis(p, tuple(modes), tuple(sorted(reals)), float(coeffs.K_m), note)


#: Relative distance |i omega - lambda| / |lambda| below which a frequency counts as sitting on an
#: undamped natural frequency (the computed eigenvalues of an undamped system carry round-off of
#: about 1e-13 relative; closer than this the response is not determined by the data).
RESONANCE_TOLERANCE = 1e-9


@dataclass(frozen=True)
class FrequencyResponse:
    """Response of the mean system to a harmonic unit mesh force (per N of mesh excitation).

    Attributes
    ----------
    frequency_hz : excitation frequencies, Hz.
    displacement, velocity, acceleration : complex, shape (6, n_f), in rad|m, rad/s|m/s and
        rad/s^2|m/s^2 per N, in :data:`DOF_NAMES` order. States the mesh force cannot reach (the x
        motions of the friction-free mean system) respond with exactly zero.
    """

    params: GearParameters
    frequency_hz: NDArray[np.float64]
    displacement: NDArray[np.complex128]
    velocity: NDArray[np.complex128]
    acceleration: NDArray[np.complex128]


def excited_states(A: NDArray[np.float64], B: NDArray[np.float64]) -> NDArray[np.intp]:
    """Indices of the states that an input B reaches through z' = A z + B u (structurally).

    A state is reached if B drives it or a reached state does (A[j, i] != 0). The derivation leaves
    exact zeros where no physics couples two states, so this is exact, not a tolerance: without
    friction the x motions are not reached by the mesh force.
    """
    reached = B != 0
    while True:
        grown = reached | np.any(A[:, reached] != 0, axis=1)
        if np.array_equal(grown, reached):
            return np.flatnonzero(reached)
        reached = grown


def frequency_response(model: Model, frequency_hz: ArrayLike) -> FrequencyResponse:
    """Frequency response functions for the paper's Figs. 5 (velocity) and 6 (acceleration).

    The excitation is a harmonic force acting along the line of action between the teeth (the
    equivalent of a mesh-stiffness or transmission-error excitation K_m e(t)). The response is
    (i omega I - A)^-1 B on the states the force reaches (:func:`excited_states`); the others stay 0.

    Raises
    ------
    ValueError
        If a frequency is not positive and finite, or lies on an undamped natural frequency of a mode
        the force excites (within :data:`RESONANCE_TOLERANCE`): the response is unbounded there.
    """
    f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    if f.ndim != 1 or not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise ValueError("frequency_hz must be positive finite frequencies (Hz)")
    sys_ = as_system(model)
    p = sys_.params
    A_all = sys_.state_matrix(sys_.mean_coefficients(), reduced=True)
    B_all = sys_.mesh_excitation()
    idx = excited_states(A_all, B_all)
    A, B = A_all[np.ix_(idx, idx)], B_all[idx]
    w = 2 * math.pi * f
    _check_off_resonance(np.linalg.eigvals(A), w)
    eye = np.eye(idx.size)
    Z_reached = np.linalg.solve(1j * w[:, None, None] * eye[None] - A[None], np.broadcast_to(B, (f.size, idx.size))[..., None])
    Z = np.zeros((f.size, A_all.shape[0]), dtype=complex)
    Z[:, idx] = Z_reached[..., 0]
    vel = Z[:, sys_.n_positions():].T
    return FrequencyResponse(p, f, vel / (1j * w), vel, vel * (1j * w))


def _check_off_resonance(eigenvalues: NDArray[np.complex128], w: NDArray[np.float64]) -> None:
    scale = np.maximum(np.abs(eigenvalues), 1.0)
    gap = np.abs(1j * w[:, None] - eigenvalues[None, :]) / scale[None, :]
    hit = np.argwhere(gap <= RESONANCE_TOLERANCE)
    if hit.size:
        i, k = hit[0]
        lam = eigenvalues[k]
        raise ValueError(
            f"frequency_hz={w[i] / (2 * math.pi):.6g} is an undamped natural frequency of the mean system "
            f"(eigenvalue {lam.real:.3g}{lam.imag:+.6g}j 1/s, damping ratio 0): the response is unbounded there; "
            "choose frequencies off the natural frequencies or set zeta_mesh or zeta_bearing > 0"
        )
