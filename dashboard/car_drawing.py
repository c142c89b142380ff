"""The car the side view draws: its outline and its wheels, in display coordinates (x rearward
from the bonnet edge, y above the ground) [m]. Pure geometry, no Bokeh.

On the paper's secant line the car is a schematic one whose bonnet top is the secant line, up
to the head contact point at least, with wheels where the dive car's front overhang and
wheelbase put them. On a car profile it is the profile, with the wheels the profile gives (a
profile that gives none has none). A wheel is drawn only where it fits under the car's outline
(model/wheels.py): smaller if it must, down to MIN_WHEEL_SHARE of its radius, else not at all;
`DrawnCar.notes` say so, for the side view's legend.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from model.wheels import Wheels, room

WHEEL_RADIUS = 0.30
"""Radius of the schematic car's wheels on the secant line [m]."""
WHEEL_CLEARANCE = 0.04
"""Least gap between a drawn wheel and the car's outline [m]: about half the width of the
thickest line drawn along the outline (the struck region, the wrap-around distance)."""
MIN_WHEEL_SHARE = 0.5
"""A wheel is drawn down to this share of its radius to fit under the outline; one that
fits only smaller is left out."""
BONNET_LENGTH = 1.3
"""The schematic car's windscreen base, behind the bonnet edge, when the head strikes short
of it [m]; a head contact further back moves the windscreen base back to it."""
SCHEMATIC_ROOF, SCHEMATIC_TAIL = 1.42, 0.95
"""The schematic car's lowest roof and the top of its tail [m]."""
TAIL_ROOM = 0.35
"""Least distance from the rear axle to the schematic car's tail [m]."""


@dataclass(frozen=True)
class DrawnCar:
    """outline: the closed polygon of the car's body (n, 2); top: its surface from the front
    to the rear (m, 2), which the wheels stay under; wheels: (x, y, radius) of each drawn
    wheel; notes: (axle x, one line) for each wheel drawn smaller or left out. [m]"""

    outline: np.ndarray
    top: np.ndarray
    wheels: tuple[tuple[float, float, float], ...]
    notes: tuple[tuple[float, str], ...] = ()

    def sources(self) -> dict[str, dict]:
        """The side view's `car`, `wheels` and `car_note` columns (a note is marked at its
        axle, on the ground)."""
        return {
            "car": {"x": self.outline[:, 0].tolist(), "y": self.outline[:, 1].tolist()},
            "wheels": {
                name: [wheel[k] for wheel in self.wheels]
                for k, name in enumerate(("x", "y", "radius"))
            },
            "car_note": {
                "x": [x for x, _ in self.notes],
                "y": [0.0] * len(self.notes),
                "text": [text for _, text in self.notes],
            },
        }


def secant_top(
    bonnet_height: float, tan_alpha: float, contact_x: float, rear_axle: float
) -> np.ndarray:
    """The schematic car's surface from the front to the rear [m]: a bumper under the bonnet
    edge, the bonnet on the secant line (height d_b, slope tan α) back to the windscreen base
    at max(BONNET_LENGTH, `contact_x`), the windscreen, the roof, and the tail, at least
    TAIL_ROOM behind the `rear_axle` x."""
    d_b = bonnet_height
    screen_x = max(BONNET_LENGTH, contact_x)
    screen_y = d_b + screen_x * tan_alpha
    roof_y = max(SCHEMATIC_ROOF, screen_y + 0.25)
    tail_x = max(screen_x + 2.6, rear_axle + WHEEL_RADIUS + TAIL_ROOM)
    sill = min(0.22, 0.29 * d_b)  # under the bumper, which is under the bonnet edge
    return np.array([
        (0.06, sill), (-0.03, 0.56 * d_b), (0.0, d_b), (screen_x, screen_y),
        (screen_x + 0.8, roof_y), (tail_x - 0.6, roof_y), (tail_x, SCHEMATIC_TAIL),
        (tail_x + 0.1, sill),
    ])  # fmt: skip


def secant_car(
    bonnet_height: float, tan_alpha: float, contact_x: float, wheelbase: float, overhang: float
) -> DrawnCar:
    """The schematic car on the secant line (`secant_top`), its wheels on the ground at the
    front axle (`overhang` behind the bonnet edge) and `wheelbase` behind it [m]."""
    top = secant_top(bonnet_height, tan_alpha, contact_x, overhang + wheelbase)
    outline = np.vstack([top, top[:1]])
    wanted = Wheels(((overhang, WHEEL_RADIUS), (overhang + wheelbase, WHEEL_RADIUS)), WHEEL_RADIUS)
    return DrawnCar(outline, top, *fitted_wheels(top, wanted))


def profile_car(points: np.ndarray, wheels: Wheels | None) -> DrawnCar:
    """A car profile whose (dived) `points` (n, 2) [m] are in display coordinates, closed down
    to sill height, with the profile's `wheels` (None: none)."""
    x, y = points[:, 0], points[:, 1]
    closing = [(x[-1], 0.30), (x[0], min(y[0], 0.22))]
    outline = np.vstack([points, closing])
    if wheels is None:
        return DrawnCar(outline, points, ())
    return DrawnCar(outline, points, *fitted_wheels(points, wheels))


def fitted_wheels(top: np.ndarray, wanted: Wheels) -> tuple[tuple, tuple]:
    """The `wanted` wheels that fit under `top` (each at its own x and lowest point, as
    large as `room` allows up to its radius, at least MIN_WHEEL_SHARE of it), as
    (x, y, radius) [m], and the notes (x, line) on those drawn smaller or left out."""
    names = ("front wheel", "rear wheel") if len(wanted.centres) == 2 else ("wheel",)
    drawn, notes = [], []
    for name, (x, bottom) in zip(names, wanted.bottoms, strict=True):
        radius = room(top, x, bottom, wanted.radius, WHEEL_CLEARANCE)
        if radius < MIN_WHEEL_SHARE * wanted.radius:
            notes.append((float(x), f"{name} left out: no room"))
            continue
        drawn.append((float(x), float(bottom + radius), float(radius)))
        if radius < wanted.radius:
            notes.append((float(x), f"{name} smaller (r {radius:.2f} m), to fit"))
    return tuple(drawn), tuple(notes)
