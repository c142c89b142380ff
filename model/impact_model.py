"""`ImpactModel`: every input of the model as a documented `param`, and its results.

The class only composes the pure functions: anthropometry → dive → Collision → eqs 1–11.
Bounds, defaults, units and docs live here once; the CLI and the dashboard are built from
them.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np
import param
from param.parameterized import Undefined

from .anthropometry import (
    CG_RATIO,
    GYRATION_RATIO,
    ORIENTATIONS,
    REFERENCE_HALF_DEPTH,
    REFERENCE_HALF_WIDTH,
    REFERENCE_HEAD_RADIUS,
    REFERENCE_MASS,
    REFERENCE_STATURE,
    Pedestrian,
    pedestrian_from_stature,
)
from .collision import (
    DEFAULT_DIVE_CAR,
    IMPACT_ASSUMPTIONS,
    Collision,
    DiveCar,
    build_collision,
)
from .equations import PAPER_BRAKING
from .profile import CarProfile, ProfileError
from .profile_contact import CONTACT_MODES, ProfileSurface
from .solution import ImpactCurves, ImpactResult, solve_curves, solve_point
from .trajectory import Trajectory, flight_trajectory

INPUT_UNITS: dict[str, str] = {}
"""Unit of every numeric input, by name."""

DEFAULT_SPEEDS = np.linspace(2.0, 25.0, 461)
"""Impact speeds of `curves()` when none are given: 2–25 m/s in steps of 0.05 m/s."""


class Quantity(param.Number):
    """A param.Number that carries its unit (shown in its label and doc too)."""

    __slots__ = ["unit"]
    _slot_defaults: ClassVar[dict] = dict(param.Number._slot_defaults, unit=None)

    def __init__(self, default=Undefined, *, unit=Undefined, **params):
        super().__init__(default, **params)
        self.unit = unit


def _number(default, bounds, unit, label, doc, allow_None=False, softbounds=None):
    """A Quantity labelled "Label (unit)" with the unit at the end of its doc."""
    return Quantity(
        default,
        unit=unit,
        bounds=bounds,
        softbounds=softbounds,
        allow_None=allow_None,
        label=f"{label} ({unit})",
        doc=f"{doc} [{unit}]",
    )


class ProfileSelector(param.ClassSelector):
    """The `profile` input: a CarProfile (or None) that `check_profile` accepts."""

    def _validate(self, val):
        super()._validate(val)
        if val is not None:
            check_profile(val)


def check_profile(profile: CarProfile) -> CarProfile:
    """The profile, if the model takes it: its bonnet-edge height d_b [m] and nominal angle α
    [deg] within the bounds of the `bonnet_height` and `bonnet_angle` inputs, which it stands
    in for. Else ProfileError naming the bound. The one rule for ImpactModel, the batch and
    the profile readers."""
    for name, value, what in (
        ("bonnet_height", profile.bonnet_height, "bonnet leading-edge height"),
        ("bonnet_angle", profile.nominal_angle, "bonnet (secant) angle"),
    ):
        parameter = ImpactModel.param[name]
        low, high = parameter.bounds
        if not low <= value <= high:
            raise ProfileError(
                f"the profile's {what} is {value:.3g} {parameter.unit}; the model takes "
                f"{low:g} to {high:g} {parameter.unit}"
            )
    return profile


class ImpactModel(param.Parameterized):
    """The single-segment rigid-body pedestrian-car impact model (docs/model.md).

    Example: ``ImpactModel(impact_speed=10, orientation="front").solve().C_h``.
    """

    pedestrian_height = _number(
        REFERENCE_STATURE, (0.9, 2.2), "m", "Pedestrian height", "Stature P_h of the pedestrian"
    )
    pedestrian_mass = _number(
        None,
        (10.0, 200.0),
        "kg",
        "Pedestrian mass",
        "Pedestrian mass M_p; unset (None) scales it with height at a fixed body-mass index "
        f"({REFERENCE_MASS:g} kg at {REFERENCE_STATURE:g} m)",
        allow_None=True,
        softbounds=(20.0, 120.0),
    )
    orientation = param.Selector(
        default="side",
        objects=list(ORIENTATIONS),
        doc="Which side of the body is struck: 'side', or 'front' (front or back)",
    )
    car_mass = _number(1100.0, (300.0, 5000.0), "kg", "Car mass", "Car mass M_c")
    bonnet_height = _number(
        0.75, (0.2, 1.6), "m", "Bonnet edge height", "Height d_b of the bonnet leading edge P0"
    )
    bonnet_angle = _number(
        10.0,
        (0.0, 60.0),
        "deg",
        "Bonnet angle",
        "Angle α of the secant line from the bonnet edge to the head contact",
        softbounds=(0.0, 40.0),
    )
    braking = _number(
        0.0,
        (0.0, 12.0),
        "m/s²",
        "Braking",
        "Car deceleration μ_c g during the flight; 0 = unbraked, "
        f"{PAPER_BRAKING:g} = the paper's braked car",
        softbounds=(0.0, 10.0),
    )
    dive = param.Boolean(
        default=True, doc="Apply the braking dive (bonnet edge drops, bonnet angle rises)"
    )
    impact_speed = _number(
        10.0,
        (0.1, 60.0),
        "m/s",
        "Impact speed",
        "Car speed V_ci at primary impact",
        softbounds=(1.0, 30.0),
    )
    profile = ProfileSelector(
        default=None,
        class_=CarProfile,
        allow_None=True,
        doc="The car's side profile (model.profile.CarProfile); None = the paper's secant "
        "line from bonnet_height at bonnet_angle. A profile sets d_b and α itself, within "
        "their bounds (check_profile).",
    )
    contact = param.Selector(
        default="centre",
        objects=list(CONTACT_MODES),
        doc="With a profile: the head 'centre' meets it (as eqs 5-11), or the head's "
        "'surface' (radius head_radius)",
    )
    impact_assumption = param.Selector(
        default="paper",
        objects=list(IMPACT_ASSUMPTIONS),
        doc="Primary impact: 'paper' (eqs 1-4 as printed, V_pv = b_w ω), 'frictionless' "
        "(V_pv = 0) or 'sticking' (consistent no-slip impulse)",
    )
    cg_ratio = _number(
        CG_RATIO, (0.45, 0.7), "1", "C.g. height / stature", "Pedestrian c.g. height over stature"
    )
    gyration_ratio = _number(
        GYRATION_RATIO,
        (0.12, 0.4),
        "1",
        "Radius of gyration / stature",
        "k / P_h about the transverse axis (front impact); a side impact uses it / 0.935",
    )
    head_radius = _number(
        None,
        (0.03, 0.2),
        "m",
        "Head radius",
        f"h_w, top of head to head centre; unset (None) scales {REFERENCE_HEAD_RADIUS} m at "
        f"{REFERENCE_STATURE:g} m",
        allow_None=True,
    )
    half_width = _number(
        None,
        (0.03, 0.4),
        "m",
        "Half width",
        f"b_w for a side impact (half hip breadth); unset (None) scales {REFERENCE_HALF_WIDTH} m "
        f"at {REFERENCE_STATURE:g} m",
        allow_None=True,
    )
    half_depth = _number(
        None,
        (0.03, 0.3),
        "m",
        "Half depth",
        f"b_w for a front impact (half body depth); unset (None) scales {REFERENCE_HALF_DEPTH} m "
        f"at {REFERENCE_STATURE:g} m",
        allow_None=True,
    )
    wheelbase = _number(
        DEFAULT_DIVE_CAR.wheelbase, (1.5, 4.5), "m", "Wheelbase", "Dive car: wheelbase WB"
    )
    front_axle_share = _number(
        DEFAULT_DIVE_CAR.front_axle_share,
        (0.3, 0.8),
        "1",
        "Front-axle share",
        "Dive car: share F.A. of static weight on the front axle",
    )
    overhang = _number(
        DEFAULT_DIVE_CAR.overhang,
        (0.1, 2.0),
        "m",
        "Front overhang",
        "Dive car: front axle to bonnet edge O_h, horizontally",
    )
    car_cg_height = _number(
        DEFAULT_DIVE_CAR.cg_height,
        (0.2, 1.5),
        "m",
        "Car c.g. height",
        "Dive car: height h_c of the car's c.g.",
    )
    bounce_frequency = _number(
        DEFAULT_DIVE_CAR.bounce_frequency,
        (0.5, 4.0),
        "Hz",
        "Bounce frequency",
        "Dive car: suspension bounce frequency f_b",
    )

    def inputs(self) -> dict:
        """Every input by name, as set now."""
        return {name: getattr(self, name) for name in self.param if name != "name"}

    def curve_inputs(self) -> dict:
        """Every input but the impact speed: what the curves against speed depend on."""
        return {name: value for name, value in self.inputs().items() if name != "impact_speed"}

    def pedestrian(self) -> Pedestrian:
        """The pedestrian's body quantities for the current inputs."""
        return pedestrian_from_stature(
            self.pedestrian_height,
            orientation=self.orientation,
            mass=self.pedestrian_mass,
            cg_ratio=self.cg_ratio,
            gyration_ratio=self.gyration_ratio,
            head_radius=self.head_radius,
            half_width=self.half_width,
            half_depth=self.half_depth,
        )

    def car(self) -> DiveCar:
        """The car's pitch properties (wheelbase, axle load, overhang, c.g., bounce)."""
        return DiveCar(
            wheelbase=self.wheelbase,
            front_axle_share=self.front_axle_share,
            overhang=self.overhang,
            cg_height=self.car_cg_height,
            bounce_frequency=self.bounce_frequency,
        )

    def dive_car(self) -> DiveCar | None:
        """The car whose dive applies, or None when the dive is off or there is no braking."""
        return self.car() if self.dive and self.braking > 0 else None

    def surface(self) -> ProfileSurface | None:
        """The car profile as the head meets it, or None for the paper's secant line."""
        return None if self.profile is None else ProfileSurface(self.profile, self.contact)

    def car_front(self) -> tuple[float, float]:
        """(d_b [m], α [deg]) before the dive: the inputs, or those of the profile."""
        if self.profile is None:
            return self.bonnet_height, self.bonnet_angle
        return self.profile.bonnet_height, self.profile.nominal_angle

    def collision(self) -> Collision:
        """The collision set up for the equations (after the dive)."""
        bonnet_height, bonnet_angle = self.car_front()
        return build_collision(
            self.pedestrian(),
            car_mass=self.car_mass,
            bonnet_height=bonnet_height,
            bonnet_angle=math.radians(bonnet_angle),
            braking=self.braking,
            dive_car=self.dive_car(),
            impact_assumption=self.impact_assumption,
        )

    def solve(self, speed: float | None = None) -> ImpactResult:
        """Outputs at one impact speed [m/s] (default: the `impact_speed` input); ValueError
        for a speed outside the `impact_speed` bounds."""
        speed = self.impact_speed if speed is None else float(check_speeds(speed)[0])
        return solve_point(self.collision(), speed, surface=self.surface())

    def curves(self, speeds=None, penetration: bool = True) -> ImpactCurves:
        """Outputs over many impact speeds [m/s] (default: 2–25 m/s); ValueError for any
        speed outside the `impact_speed` bounds. Unless `penetration`, `body_penetration`
        (the costliest output on a car profile) is left NaN, to be found later by
        `model.penetration.penetration_steps`."""
        speeds = DEFAULT_SPEEDS if speeds is None else check_speeds(speeds)
        return solve_curves(
            self.collision(), speeds, surface=self.surface(), penetration=penetration
        )

    def sweep(self, name: str, values):
        """Every output (the names of `curves()`) over the given values of the numeric input
        `name`, the other inputs held, at the `impact_speed` input: a `model.sweep.Sweep`.
        ValueError (one line) for a name that is not a numeric input, one the car profile
        sets, or a value outside the input's bounds."""
        from .sweep import sweep  # here, not at the top: model.sweep builds on this module

        return sweep(self.inputs(), name, values)

    def sensitivity(self, output: str):
        """The inputs ranked by how much `output` changes as each moves ±10 % about its
        current value, with local elasticities: a `model.sensitivity.Sensitivity`."""
        from .sensitivity import sensitivity  # here, not at the top: it builds on this module

        return sensitivity(self.inputs(), output)

    def trajectory(self, speed: float | None = None, frames: int = 90) -> Trajectory:
        """The flight sampled at `frames` times from impact to head contact [m, s, rad]."""
        collision = self.collision()
        speed = self.impact_speed if speed is None else float(check_speeds(speed)[0])
        result = solve_point(collision, speed, surface=self.surface())
        return flight_trajectory(collision, self.pedestrian(), result, frames)


def check_speeds(speeds) -> np.ndarray:
    """Impact speeds [m/s] as a one-dimensional float array; ValueError (one line) unless
    every one is a finite number within the bounds of the `impact_speed` input."""
    low, high = ImpactModel.param.impact_speed.bounds
    try:
        speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    except (TypeError, ValueError, OverflowError):
        raise ValueError("impact speeds must be numbers in m/s") from None
    if speeds.ndim != 1 or speeds.size == 0:
        raise ValueError("speeds must be a non-empty one-dimensional list of numbers (m/s)")
    bad = ~(np.isfinite(speeds) & (speeds >= low) & (speeds <= high))
    if bad.any():
        raise ValueError(
            f"impact speeds must be finite numbers from {low:g} to {high:g} m/s, "
            f"not {speeds[bad][0]:g}"
        )
    return speeds


INPUT_UNITS.update(
    {name: p.unit for name, p in ImpactModel.param.objects().items() if isinstance(p, Quantity)}
)
