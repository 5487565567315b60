"""Input parameters of the spur-gear model (the paper's Table 1 plus the inputs it omits).

One immutable object, :class:`GearParameters`, is the only input every solver needs. All values are
SI (m, kg, s, N, rad) except the two fields whose names carry their unit (``n_p_rpm``, ``alpha_deg``).
Every field is validated when the object is built: a bad value raises :class:`ValueError` naming the
field, the value and the valid range.

Sources of the defaults
-----------------------
Table 1 of Hamad, Brethee & Ibrahim (2021): ``z_p, z_g, r_p, r_g, m_p, m_g, n_p_rpm, alpha_deg, h_a,
T_p, T_g`` and, from the text, ``k_pair`` ("10^7 N/m" per tooth pair), ``mu0 = 0.1`` and the motor
law of Eq. (19), ``k_fb = 10 N m s/rad``.

Not given by the paper (assumptions, each shown in the book with its effect):

* ``k_bx = 3.6e7 N/m, k_by = 7.1e7 N/m`` -- bearing stiffness off and along the line of action,
  identified from the paper's two reported frequencies (1st mode 921.5 Hz; "fifth mode" 1255 Hz read
  as the 5th entry of a state-space eigenvalue list, i.e. the 3rd mode) by
  :func:`gearlib.studies.identification.fit_bearing_stiffness`, rounded to two digits. Read as the 5th mode
  proper, no bearing stiffness fits (see :mod:`gearlib.studies.identification`). Typical literature values
  are of order 1e8 N/m (e.g. Mohammed & Rantatalo 2016, the paper's ref. [14]).
* ``zeta_mesh`` -- mesh damping ratio 0.1: the paper says only that "high damping ratios" were used;
  0.1 is the top of the usual 0.05-0.1 range.
* ``zeta_bearing`` -- bearing damping ratio 0.05.
* ``damping_form`` -- ``"equivalent-mass"``: C_m = 2 zeta sqrt(K_m m_e), dimensionally a
  translational damping. ``"as-printed"`` is Eq. (12), C_m = 2 zeta sqrt(K_m (I_p + I_g)).
* ``friction_torque_sign`` -- ``"dissipative"``: the gear's friction torque sign that makes friction
  power on the nominal motion non-positive (derived in :mod:`gearlib.model.friction`).  ``"as-printed"`` is
  the sign of Eq. (14), which lets friction feed power in during part of each mesh cycle.

Friction-model variants, for testing how the paper's computation may have differed (defaults are the
paper's model as read in MODEL-NOTES: equal load sharing, exact sign, nominal sliding velocity):

* ``friction_load_sharing`` -- ``"equal"`` (N_i = N / n), ``"full-load"`` (each pair in contact
  carries the whole N in its friction: no load sharing), ``"single-pair"`` (only the pair that entered
  last, i = 0, carries friction, with the whole N: the second pair left out).
* ``friction_sign_width`` -- 0 for mu = mu0 sgn(V_s); a positive width w (m/s) regularises it to
  mu = mu0 tanh(V_s / w).
* ``sliding_velocity_source`` -- ``"nominal"`` (V_s from the nominal speeds: the model stays linear
  time-periodic) or ``"actual"`` (V_s from the vibrating angular velocities: truly nonlinear; only
  :func:`gearlib.solvers.simulation.simulate` handles it).
* ``mesh_force_form`` -- ``"shared"``: one mesh force N = K_m delta + C_m d(delta)/dt for all pairs
  together (the tooth pairs share it). ``"per-pair-sum"``: Eq. (8) read literally -- every pair in
  contact carries N_i = K_m delta + C_m d(delta)/dt with the *mesh* stiffness K_m, and the equations
  get their sum: the stiffness is n^2 k_pair (4 k_pair in double contact).
* ``per_pair_damping`` -- with ``"per-pair-sum"`` only, how each pair's share of the summed damping is
  formed from ``zeta_mesh``: ``"pair"`` (the default) gives every pair in contact the damping of its own
  stiffness, 2 zeta sqrt(k_pair m_e), so the sum is n 2 zeta sqrt(k_pair m_e), the damping of the summed
  stiffness n^2 k_pair; ``"mesh"`` gives every pair the whole C_m of Eq. (12) at the mesh stiffness
  K_m = n k_pair, so the sum is n 2 zeta sqrt(n k_pair m_e), sqrt(n) times more. Eq. (8) read literally
  allows both.
* ``sliding_pinion_speed_scale`` -- 1 for V_s = rho_p omega_p - rho_g omega_g; another value multiplies
  omega_p in V_s only (60 / (2 pi) if the pinion's speed were used in rpm): friction then switches
  sign where that V_s vanishes, off the pitch point, or never.
* ``friction_arm_scale`` -- 1 for the friction torque arms of the geometry; another value scales both
  arms, as a hypothesis of how the paper's code may have differed (arms in mm instead of m: 1000)
  and as the second axis of the friction-stability map (:mod:`gearlib.studies.forensics`).
* ``friction_direction`` -- ``"off-line"``: the friction force acts across the line of action, along x,
  as derived. ``"along-line"``: it acts along the line of action, in the y equations, with the sign it
  has in x (the torques unchanged) -- a slip a script could make, tested in
  :mod:`gearlib.studies.reconstruction`.
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, fields, replace
from typing import Any, Literal, TypeVar

from .involute import contact_path

__all__ = ["GearParameters", "PARAMETER_NAMES", "TABLE_1_FIELDS", "FRICTION_ONLY_FIELDS", "parse_assignment",
           "parameters_of", "takes_model"]

#: The fields that make a pair the paper's: Table 1, its load, and the paper's stiffness per tooth pair.
TABLE_1_FIELDS = ("z_p", "z_g", "r_p", "r_g", "m_p", "m_g", "n_p_rpm", "alpha_deg", "h_a", "T_p", "T_g", "k_pair")

DampingForm = Literal["equivalent-mass", "as-printed"]
FrictionTorqueSign = Literal["dissipative", "as-printed"]


def _positive(lo: float = 0.0, hi: float = math.inf, *, closed_lo: bool = False) -> dict[str, Any]:
    return {"lo": lo, "hi": hi, "closed_lo": closed_lo}


@dataclass(frozen=True)
class GearParameters:
    """Inputs of the 6-DOF spur-gear model, SI units.

    Attributes
    ----------
    z_p, z_g : int
        Number of teeth of the pinion (driving wheel) and the gear (driven wheel).
    r_p, r_g : float
        Pitch radii, m.
    m_p, m_g : float
        Masses, kg. Inertias follow from the "solid disc" assumption, I = m r^2 / 2.
    n_p_rpm : float
        Nominal pinion speed, rev/min.
    alpha_deg : float
        Pressure angle, degrees.
    h_a : float
        Addendum (same on both wheels), m.
    T_p : float
        Nominal motor torque on the pinion, N m (T_p0 of the motor law, Eq. 19).
    T_g : float
        Load torque on the gear, N m.
    k_fb : float
        Speed-feedback gain of the motor law T_p(t) = T_p + k_fb (omega_p - dtheta_p/dt), N m s/rad.
    k_pair : float
        Mesh stiffness of one tooth pair, N/m.
    zeta_mesh : float
        Mesh damping ratio, dimensionless.
    damping_form : {"equivalent-mass", "as-printed"}
        How the mesh damping coefficient is formed from ``zeta_mesh``.
    k_bx, k_by : float
        Bearing stiffness off (x) and along (y) the line of action, N/m, same for both wheels.
    zeta_bearing : float
        Bearing damping ratio; c = 2 zeta_bearing sqrt(k_b m) per wheel and direction.
    mu0 : float
        Coulomb friction coefficient, dimensionless; mu = mu0 sgn(V_s).
    friction_torque_sign : {"dissipative", "as-printed"}
        Sign of the gear's friction torque (see module docstring).
    friction_load_sharing : {"equal", "full-load", "single-pair"}
        How the mesh force is shared among the pairs' friction forces (see module docstring).
    friction_sign_width : float
        Width of the tanh regularisation of sgn(V_s), m/s; 0 means the exact sign.
    sliding_velocity_source : {"nominal", "actual"}
        Angular velocities the sliding velocity is computed from.
    friction_arm_scale : float
        Factor on both friction torque arms (1: the geometry's), dimensionless.
    mesh_force_form : {"shared", "per-pair-sum"}
        How the tooth pairs' forces enter (see module docstring).
    per_pair_damping : {"pair", "mesh"}
        With ``mesh_force_form="per-pair-sum"``, whether each pair's damping comes from its own
        stiffness or from the mesh stiffness (see module docstring); must stay ``"pair"`` otherwise.
    sliding_pinion_speed_scale : float
        Factor on omega_p in the sliding velocity (1: the kinematics), dimensionless.
    friction_direction : {"off-line", "along-line"}
        Whether the friction force acts across (x) or along (y) the line of action (see module docstring).
    """

    z_p: int = 58
    z_g: int = 47
    r_p: float = 40.1e-3
    r_g: float = 32.5e-3
    m_p: float = 0.9
    m_g: float = 0.58
    n_p_rpm: float = 1485.0
    alpha_deg: float = 20.0
    h_a: float = 1.4e-3
    T_p: float = 36.0
    T_g: float = 29.2
    k_fb: float = 10.0
    k_pair: float = 1.0e7
    zeta_mesh: float = 0.1
    damping_form: DampingForm = "equivalent-mass"
    k_bx: float = 3.6e7
    k_by: float = 7.1e7
    zeta_bearing: float = 0.05
    mu0: float = 0.1
    friction_torque_sign: FrictionTorqueSign = field(default="dissipative")
    friction_load_sharing: Literal["equal", "full-load", "single-pair"] = "equal"
    friction_sign_width: float = 0.0
    sliding_velocity_source: Literal["nominal", "actual"] = "nominal"
    friction_arm_scale: float = 1.0
    mesh_force_form: Literal["shared", "per-pair-sum"] = "shared"
    per_pair_damping: Literal["pair", "mesh"] = "pair"
    sliding_pinion_speed_scale: float = 1.0
    friction_direction: Literal["off-line", "along-line"] = "off-line"

    def __post_init__(self) -> None:
        for f in fields(self):
            spec = _SPECS[f.name]
            value = getattr(self, f.name)
            if "choices" in spec:
                if not isinstance(value, str) or value not in spec["choices"]:
                    raise ValueError(
                        f"{f.name}={value!r} is invalid: valid values are "
                        + ", ".join(repr(c) for c in spec["choices"])
                    )
                continue
            _check_number(f.name, value, spec)
        if self.per_pair_damping != "pair" and self.mesh_force_form != "per-pair-sum":
            raise ValueError(f"per_pair_damping={self.per_pair_damping!r} applies only with "
                             "mesh_force_form='per-pair-sum' (the shared mesh force has one damping); "
                             "valid with 'shared': 'pair'")
        self._check_geometry()

    def _check_geometry(self) -> None:
        module_p, module_g = 2 * self.r_p / self.z_p, 2 * self.r_g / self.z_g
        if abs(module_g / module_p - 1.0) > 0.01:
            raise ValueError(
                f"r_g={self.r_g!r} with z_g={self.z_g!r} gives module {module_g * 1e3:.4f} mm but the pinion's "
                f"is {module_p * 1e3:.4f} mm: meshing wheels need equal modules (valid: within 1 %)"
            )
        start_arm, end_arm, eps = contact_path(self.z_p, self.r_p, self.r_g, self.alpha_deg, self.h_a)
        if start_arm <= 0.0 or end_arm <= 0.0:
            raise ValueError(
                f"h_a={self.h_a!r}: the tip circles reach beyond the base-circle tangent points N1N2 "
                "(involute interference); reduce h_a (addendum) or change the radii"
            )
        if not 1.0 < eps < 2.0:
            raise ValueError(
                f"contact ratio {eps:.4f} from (z_p, z_g, r_p, r_g, alpha_deg, h_a) is outside the valid "
                "range (1, 2) of this two-pair equal-load-sharing model; change h_a (addendum) or the radii"
            )

    # --- convenience -------------------------------------------------------------------------
    @property
    def friction_is_piecewise_affine(self) -> bool:
        """True when the friction factors are affine in time between switching instants.

        That holds for the exact sign on the nominal sliding velocity; the linear time-periodic
        solvers (:mod:`gearlib.solvers.periodic`) and the fast paths of :mod:`gearlib.solvers.simulation` need it.
        """
        return self.friction_sign_width == 0.0 and self.sliding_velocity_source == "nominal"

    @property
    def is_paper_case(self) -> bool:
        """True when the pair and its operating point are Table 1's (:data:`TABLE_1_FIELDS` at their
        defaults): only then do the paper's reported numbers belong beside this model's (the figures
        draw them only then). The book's assumptions (bearings, damping) and the friction variants may
        differ."""
        return all(getattr(self, name) == _DEFAULTS[name] for name in TABLE_1_FIELDS)

    def replace(self, **changes: Any) -> "GearParameters":
        """Return a copy with some fields changed (validated like the original)."""
        return replace(self, **changes)

    def as_dict(self) -> dict[str, Any]:
        """Field name -> value, in declaration order (the CLI's and the JSON's names)."""
        return asdict(self)


def check_plausible(name: str, value: object, lo: float, hi: float, unit: str, hint: str) -> None:
    """Raise ValueError unless ``value`` is a number in [lo, hi] ``unit``: the plausibility range of a
    physical input, whose message names the unit expected and an example (``hint``), so that a unit
    slip (mm for m, GPa for Pa) is caught where it is made."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(float(value)):
        raise ValueError(f"{name}={value!r} is invalid: a number in {unit}, valid range [{lo:g}, {hi:g}] {unit}")
    if not lo <= float(value) <= hi:
        raise ValueError(f"{name}={value!r} is out of range: valid range is [{lo:g}, {hi:g}] {unit} "
                         f"(SI units: {hint})")


def _check_number(name: str, value: Any, spec: dict[str, Any]) -> None:
    kind = spec["type"]
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name}={value!r} is invalid: must be a {kind.__name__}, {_range_text(spec)}")
    if kind is int and (not float(value).is_integer()):
        raise ValueError(f"{name}={value!r} is invalid: must be an integer, {_range_text(spec)}")
    v = float(value)
    lo, hi, closed_lo = spec["lo"], spec["hi"], spec["closed_lo"]
    ok = math.isfinite(v) and (v >= lo if closed_lo else v > lo) and v < hi
    if not ok:
        raise ValueError(f"{name}={value!r} is out of range: valid range is {_range_text(spec)}")


def _range_text(spec: dict[str, Any]) -> str:
    lo_bracket = "[" if spec["closed_lo"] else "("
    hi = "inf" if math.isinf(spec["hi"]) else f"{spec['hi']:g}"
    unit = f" {spec['unit']}" if spec.get("unit") else ""
    return f"{lo_bracket}{spec['lo']:g}, {hi}){unit}"


# Valid ranges. Upper bounds only where physics or the model's assumptions require one.
_SPECS: dict[str, dict[str, Any]] = {
    "z_p": {"type": int, **_positive(5, 1000, closed_lo=True)},
    "z_g": {"type": int, **_positive(5, 1000, closed_lo=True)},
    "r_p": {"type": float, "unit": "m", **_positive(0.0, 10.0)},
    "r_g": {"type": float, "unit": "m", **_positive(0.0, 10.0)},
    "m_p": {"type": float, "unit": "kg", **_positive()},
    "m_g": {"type": float, "unit": "kg", **_positive()},
    "n_p_rpm": {"type": float, "unit": "rev/min", **_positive(0.0, 1.0e5)},
    "alpha_deg": {"type": float, "unit": "deg", **_positive(5.0, 45.0, closed_lo=True)},
    "h_a": {"type": float, "unit": "m", **_positive()},
    "T_p": {"type": float, "unit": "N m", **_positive(0.0, 1.0e6)},
    "T_g": {"type": float, "unit": "N m", **_positive(0.0, 1.0e6)},
    "k_fb": {"type": float, "unit": "N m s/rad", **_positive(0.0, closed_lo=True)},
    "k_pair": {"type": float, "unit": "N/m", **_positive()},
    "zeta_mesh": {"type": float, **_positive(0.0, 1.0, closed_lo=True)},
    "damping_form": {"choices": ("equivalent-mass", "as-printed")},
    "k_bx": {"type": float, "unit": "N/m", **_positive()},
    "k_by": {"type": float, "unit": "N/m", **_positive()},
    "zeta_bearing": {"type": float, **_positive(0.0, 1.0, closed_lo=True)},
    "mu0": {"type": float, **_positive(0.0, 1.0, closed_lo=True)},
    "friction_torque_sign": {"choices": ("dissipative", "as-printed")},
    "friction_load_sharing": {"choices": ("equal", "full-load", "single-pair")},
    "friction_sign_width": {"type": float, "unit": "m/s", **_positive(0.0, 100.0, closed_lo=True)},
    "sliding_velocity_source": {"choices": ("nominal", "actual")},
    "friction_arm_scale": {"type": float, **_positive(0.0, 1.0e4, closed_lo=True)},
    "mesh_force_form": {"choices": ("shared", "per-pair-sum")},
    "per_pair_damping": {"choices": ("pair", "mesh")},
    "sliding_pinion_speed_scale": {"type": float, **_positive(0.0, 1.0e3)},
    "friction_direction": {"choices": ("off-line", "along-line")},
}

def _valid_ranges_section() -> str:
    """The docstring's list of valid ranges, written from the checks themselves (one source)."""
    lines = ["", "    Notes", "    -----", "    Valid ranges, checked when the object is built (a bad value is a ValueError naming the field,",
             "    the range and the unit):", ""]
    for name, spec in _SPECS.items():
        text = ", ".join(repr(c) for c in spec["choices"]) if "choices" in spec else _range_text(spec)
        lines.append(f"    * ``{name}``: {text}")
    return "\n".join(lines) + "\n"


GearParameters.__doc__ = (GearParameters.__doc__ or "").rstrip() + "\n" + _valid_ranges_section()

PARAMETER_NAMES: tuple[str, ...] = tuple(f.name for f in fields(GearParameters))

#: The fields that act only through friction (with mu0 = 0 they change nothing): what the linear modal
#: analysis cannot see (gearlib.studies.scorecard) and what leaves a frictionless run as it is
#: (gearlib.studies.reconstruction).
FRICTION_ONLY_FIELDS: frozenset[str] = frozenset({
    "friction_torque_sign", "friction_load_sharing", "friction_sign_width", "sliding_velocity_source",
    "friction_arm_scale", "sliding_pinion_speed_scale", "friction_direction"})
_DEFAULTS: dict[str, Any] = {f.name: f.default for f in fields(GearParameters)}


def parse_assignment(text: str) -> tuple[str, Any]:
    """Parse ``NAME=VALUE`` (the CLI's ``--set``) into a field name and a typed value.

    Raises
    ------
    ValueError
        Unknown name, or a value that is not a number for a numeric field; the message names the
        parameter and its valid range.
    """
    if "=" not in text:
        raise ValueError(f"--set {text!r}: expected NAME=VALUE, NAME one of {', '.join(PARAMETER_NAMES)}")
    name, raw = (s.strip() for s in text.split("=", 1))
    if name not in _SPECS:
        raise ValueError(f"unknown parameter {name!r}: valid names are {', '.join(PARAMETER_NAMES)}")
    spec = _SPECS[name]
    if "choices" in spec:
        return name, raw
    try:
        number = float(raw)
    except ValueError:
        raise ValueError(
            f"{name}={raw!r} is not a number: valid range is {_range_text(spec)}"
        ) from None
    if spec["type"] is int and number.is_integer():
        return name, int(number)
    return name, number


def parameters_of(model: Any, name: str = "p") -> GearParameters:
    """The :class:`GearParameters` of ``model``: the parameters themselves, or those a built model carries
    (a :class:`~gearlib.model.system.GearSystem`, or any result with ``.params``). Anything else is a
    ``TypeError`` naming the argument ``name`` and what it accepts.

    Examples
    --------
    >>> from gearlib import GearParameters, gear_system, parameters_of
    >>> p = GearParameters(mu0=0.2)
    >>> parameters_of(gear_system(p)) == p
    True
    """
    if isinstance(model, GearParameters):
        return model
    params = getattr(model, "params", None)
    if isinstance(params, GearParameters):
        return params
    raise TypeError(f"{name} must be GearParameters or a GearSystem (gearlib.gear_system(p)), not "
                    f"{type(model).__name__}")


F = TypeVar("F", bound=Callable[..., Any])


def takes_model(fn: F | None = None, *, arg: str = "p") -> Any:
    """Let ``fn``'s argument ``arg`` (default ``p``) be given as :class:`GearParameters` or as a built
    :class:`~gearlib.model.system.GearSystem`: the one convention of every public function that needs
    the model. The function itself sees the parameters (their geometry is cached per parameter set:
    :func:`gearlib.model.geometry.gear_geometry`). ``None`` passes through, for functions whose
    argument defaults to the paper's case. Use as ``@takes_model`` or ``@takes_model(arg="base")``."""
    if fn is None:
        return lambda f: takes_model(f, arg=arg)
    index = list(inspect.signature(fn).parameters).index(arg)

    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        if len(args) > index:
            given = args[index]
            if given is not None and not isinstance(given, GearParameters):
                args = (*args[:index], parameters_of(given, arg), *args[index + 1:])
        elif kwargs.get(arg) is not None and not isinstance(kwargs[arg], GearParameters):
            kwargs[arg] = parameters_of(kwargs[arg], arg)
        return fn(*args, **kwargs)

    wrapper.takes_model = True  # type: ignore[attr-defined]
    return wrapper  # type: ignore[return-value]
