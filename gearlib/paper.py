"""What the paper reports: the one place its printed numbers and its list of figures live.

Hamad, Brethee & Ibrahim (2021), *Frictional effects on the dynamic responses of a single-stage spur
gear system*, MINAR Int. J. Appl. Sci. Technol. 3(2), Table 1 and Sections 3.1-3.2. Table 1's inputs
(teeth, radii, masses, speed, torques) are the defaults of :class:`gearlib.GearParameters`; this module
holds what the paper reports as *results*, for comparison with ours. It imports nothing, so any module
(the geometry, the figures, the scorecard) can quote the paper without pulling in the solvers.
"""

from __future__ import annotations

from typing import Any

__all__ = ["PAPER", "PAPER_FIGURES", "PRINTED_CONTACT_RATIO", "PAPER_FREQUENCIES_HZ", "FRICTION_PEAK_FACTOR"]

#: Contact ratio printed in Table 1 (the model uses the one derived from Table 1's geometry).
PRINTED_CONTACT_RATIO = 1.7822

#: "The vibration amplitude in the Y direction increased to more than two times" with friction
#: (Section 3.2): a lower bound on the with/without ratio of the pinion's Y peak.
FRICTION_PEAK_FACTOR = 2.0

#: Values reported by the paper. Amplitudes carry no unit in the paper (their size suggests m/s^2).
PAPER: dict[str, Any] = {
    "contact_ratio": PRINTED_CONTACT_RATIO,
    "gear_speed_rpm": 1832.6,
    "mode_1_hz": 921.5,
    "mode_5_hz": 1255.0,
    "without_friction": {
        "y_p": {"peak": 819.0, "harmonics": [326.0, 528.0, 24.0]},
        "x_p": {"peak": 0.0, "harmonics": [0.0, 0.0, 0.0]},
    },
    "with_friction": {
        # "more than two times" the frictionless Y amplitude: FRICTION_PEAK_FACTOR x 819 is a lower bound.
        "y_p": {"peak": FRICTION_PEAK_FACTOR * 819.0, "harmonics": [527.0, 1060.0, 937.0]},
        "x_p": {"peak": 490.0, "harmonics": [357.0, 171.0, 51.0]},
    },
}

#: The two natural frequencies the paper reports (1st mode, "fifth mode"), Hz.
PAPER_FREQUENCIES_HZ: tuple[float, float] = (PAPER["mode_1_hz"], PAPER["mode_5_hz"])

#: Every figure of the paper and what it shows (Figs. 1 and 4 are drawings of the model).
PAPER_FIGURES: dict[str, str] = {
    "2": "mesh stiffness over mesh periods",
    "3a": "friction force over a mesh period",
    "3b": "friction torque over a mesh period",
    "5": "velocity response to mesh excitation (linear)",
    "6": "acceleration response to mesh excitation (linear)",
    "7": "time response without friction, pinion Y and X",
    "8": "time response with friction, pinion Y and X",
    "9": "spectra without friction",
    "10": "spectra with friction",
    "11": "harmonic amplitudes with and without friction",
}
