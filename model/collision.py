"""One collision set up for the equations: pedestrian, car, dive and impact assumption.

Its numeric fields may also be equal-length arrays: a batch of collisions, one per row.

`Collision` holds every quantity the equations use, in SI units, after the braking dive
(docs/model.md: d_b → d_b + Δd_b, h → h − Δd_b, α → α + Δα) and after the impact assumption
has chosen the radius of gyration and the lift arm b of eq 4.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from . import equations as eq
from .anthropometry import Pedestrian
from .dive import dive_angle, dive_drop

MAX_LINE_ANGLE = 75.0
"""Steepest secant line after the braking dive [deg]: towards 90° the line becomes a wall and
eqs 5–11 lose their meaning (a dive that steep is no real car's)."""

IMPACT_ASSUMPTIONS = ("paper", "frictionless", "sticking")
"""paper: eqs 1–4 as printed (V_pv = b_w ω); frictionless: a horizontal impulse only
(V_pv = 0); sticking: a consistent no-slip impulse (k² → k² + b_w² in eqs 1–3)."""


@dataclass(frozen=True)
class DiveCar:
    """The car's pitch properties (paper §7): wheelbase [m], front-axle share of static
    weight [0–1], overhang from front axle to P0 [m], c.g. height [m], bounce frequency [Hz]."""

    wheelbase: float = 2.50
    front_axle_share: float = 0.58
    overhang: float = 0.85
    cg_height: float = 0.52
    bounce_frequency: float = 1.35

    def pitch(self, braking):
        """(Δα [rad], Δd_b [m]) at a steady deceleration `braking` [m/s²] (arrays broadcast)."""
        d_alpha = dive_angle(
            braking, self.cg_height, self.wheelbase, self.front_axle_share, self.bounce_frequency
        )
        return d_alpha, dive_drop(d_alpha, self.wheelbase, self.front_axle_share, self.overhang)


DEFAULT_DIVE_CAR = DiveCar()
"""The dive car of the model's defaults (the ImpactModel inputs take their defaults from it)."""


@dataclass(frozen=True)
class Collision:
    """Everything eqs 1–11 need, SI units, after the dive.

    h: c.g. height above P0; cg_offset b_w; head_arm d_c; gyration k of the body about
    its c.g.; alpha: secant angle [rad]; bonnet_height d_b; braking μ_c g [m/s²]; stature P_h;
    impact_assumption, one of IMPACT_ASSUMPTIONS; head_radius h_w (used by a car profile's
    surface contact); pitch: the dive's Δα [rad], already in alpha.
    """

    pedestrian_mass: float
    car_mass: float
    gyration: float
    h: float
    cg_offset: float
    head_arm: float
    alpha: float
    bonnet_height: float
    braking: float
    stature: float
    impact_assumption: str = "paper"
    head_radius: float = 0.0
    pitch: float = 0.0

    @property
    def impact_gyration(self) -> float:
        """The k of eqs 1–3 and 6: k, or √(k² + b_w²) for the sticking assumption [m]."""
        if self.impact_assumption == "sticking":
            return np.hypot(self.gyration, self.cg_offset)
        return self.gyration

    @property
    def lift_arm(self) -> float:
        """b of eq 4 and the flight: b_w, or 0 for the frictionless assumption [m]."""
        return 0.0 if self.impact_assumption == "frictionless" else self.cg_offset

    @cached_property
    def tan_alpha(self) -> float:
        return np.tan(self.alpha)

    @cached_property
    def line_gravity(self) -> float:
        """g' = g (1 − μ_c tanα) [m/s²], gravity less the braking pull along the line."""
        return eq.effective_gravity(self.braking, self.tan_alpha)

    @cached_property
    def omega_per_speed(self) -> float:
        """ω / V_ci = M_c h / D (eq 3) [rad/m]."""
        return eq.angular_velocity(1.0, self.impact_gyration, self.h, *self.masses)

    @property
    def masses(self) -> tuple[float, float]:
        """(M_c, M_p) [kg], in the order the equations take them."""
        return self.car_mass, self.pedestrian_mass

    @property
    def cg_above_edge(self):
        """The c.g. is above the bonnet edge after the dive, h > 0 (per row of a batch)."""
        return self.h > 0.0

    @property
    def edge_above_ground(self):
        """The dive leaves the bonnet edge above the ground, d_b > 0 (per row)."""
        return self.bonnet_height > 0.0

    @property
    def line_not_steep(self):
        """The dive leaves the secant line below MAX_LINE_ANGLE (per row)."""
        return self.alpha < np.radians(MAX_LINE_ANGLE)

    @property
    def in_domain(self):
        """The model needs the c.g. above the bonnet edge (h > 0), and the dived car with its
        bonnet edge above the ground and its line below MAX_LINE_ANGLE (per row)."""
        return self.cg_above_edge & self.edge_above_ground & self.line_not_steep

    @property
    def line_reachable(self) -> bool:
        """Gravity can bring the head onto the line only if g (1 − μ_c tanα) > 0; otherwise
        only the body's rotation can."""
        return self.line_gravity > 0.0


def build_collision(
    pedestrian: Pedestrian,
    car_mass: float,
    bonnet_height: float,
    bonnet_angle: float,
    braking: float = 0.0,
    dive_car: DiveCar | None = None,
    impact_assumption: str = "paper",
) -> Collision:
    """Set up a collision. bonnet_height d_b [m] and bonnet_angle α [rad] are static values;
    with a `dive_car` and braking > 0 [m/s²] the dive is applied to them."""
    if impact_assumption not in IMPACT_ASSUMPTIONS:
        raise ValueError(
            f"impact_assumption must be one of {', '.join(IMPACT_ASSUMPTIONS)}, "
            f"not {impact_assumption!r}"
        )
    d_alpha, d_drop = dive_car.pitch(braking) if dive_car is not None else (0.0, 0.0)
    bonnet_height = bonnet_height + d_drop
    return Collision(
        pedestrian_mass=pedestrian.mass,
        car_mass=car_mass,
        gyration=pedestrian.gyration,
        h=pedestrian.cg_height - bonnet_height,
        cg_offset=pedestrian.cg_offset,
        head_arm=pedestrian.head_arm,
        alpha=bonnet_angle + d_alpha,
        bonnet_height=bonnet_height,
        braking=braking,
        stature=pedestrian.stature,
        impact_assumption=impact_assumption,
        head_radius=pedestrian.head_radius,
        pitch=d_alpha,
    )
