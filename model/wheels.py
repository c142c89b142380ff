"""A car's wheels as circles under its outline, and how large a wheel the outline has room for.

The car occupies the region between the ground and its outline (a polyline from the front to
the rear, closed by verticals down to the ground at both ends and by the ground itself). A
wheel is a circle standing at `bottom` (its lowest point, 0 on the ground) at distance `x`
behind the bonnet edge. It fits when the circle lies in that region, at least `clearance`
from every edge but the ground: then no point of it is above the outline, ahead of the car's
front or behind its rear.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

WHEEL_RADII = (0.15, 0.6)
"""Smallest and largest wheel radius a profile may give [m] (road cars: about 0.27–0.45)."""
MAX_WHEELS = 2
"""Wheels a side profile may give: the front and the rear one."""
_BISECTIONS = 60
"""Halvings of the radius interval in `room`: far below a micrometre."""


@dataclass(frozen=True)
class Wheels:
    """The (x, y) centres [m] of a car's wheels, front to rear, in the frame of the outline
    they belong to, and their common radius [m]."""

    centres: tuple[tuple[float, float], ...]
    radius: float

    @property
    def bottoms(self) -> list[tuple[float, float]]:
        """(x, lowest point's height) of each wheel [m]."""
        return [(x, y - self.radius) for x, y in self.centres]


def region_edges(outline: np.ndarray) -> np.ndarray:
    """The edges (m, 2, 2) [m] of the car's region under `outline` (n, 2), all but the ground:
    the vertical from the ground up to its first point, its segments, the vertical down to the
    ground from its last point."""
    first, last = outline[0], outline[-1]
    path = np.vstack([[first[0], 0.0], outline, [last[0], 0.0]])
    return np.stack([path[:-1], path[1:]], axis=1)


def distance_to_edges(edges: np.ndarray, point) -> float:
    """The shortest distance from `point` (x, y) to any of the `edges` (m, 2, 2) [m]."""
    start, step = edges[:, 0], edges[:, 1] - edges[:, 0]
    length2 = np.einsum("ij,ij->i", step, step)
    offset = np.asarray(point, float) - start
    along = np.clip(np.einsum("ij,ij->i", offset, step) / np.where(length2 > 0, length2, 1), 0, 1)
    return float(np.hypot(*(offset - along[:, None] * step).T).min())


def is_inside(edges: np.ndarray, point) -> bool:
    """Whether `point` lies inside the region the `edges` and the ground close (even-odd rule,
    a ray cast upwards: the ground edge is never above a point over it)."""
    x, y = point
    a, b = edges[:, 0], edges[:, 1]
    spans = (a[:, 0] <= x) != (b[:, 0] <= x)  # the edge spans x (half-open: vertices once)
    with np.errstate(divide="ignore", invalid="ignore"):
        height = a[:, 1] + (x - a[:, 0]) * (b[:, 1] - a[:, 1]) / (b[:, 0] - a[:, 0])
    return bool(np.count_nonzero(spans & (height > y)) % 2 == 1)


def fits(edges: np.ndarray, x: float, bottom: float, radius: float, clearance: float) -> bool:
    """Whether a wheel of `radius` standing at (`x`, `bottom`) lies in the region, at least
    `clearance` [m] from every edge but the ground."""
    centre = (x, bottom + radius)
    return is_inside(edges, centre) and distance_to_edges(edges, centre) >= radius + clearance


def room(outline: np.ndarray, x: float, bottom: float, largest: float, clearance: float) -> float:
    """The largest radius up to `largest` [m] of a wheel standing at (`x`, `bottom`) that
    fits under `outline` (n, 2) [m]; 0 where none does.

    The centre rises with the radius, by as much: its distance to the edges grows no faster
    than the radius (a distance is 1-Lipschitz), so a wheel that does not fit does not fit
    larger either, and bisection finds the bound.
    """
    edges = region_edges(np.asarray(outline, float))
    if fits(edges, x, bottom, largest, clearance):
        return float(largest)
    if not fits(edges, x, bottom, 0.0, clearance):
        return 0.0
    low, high = 0.0, float(largest)
    for _ in range(_BISECTIONS):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if fits(edges, x, bottom, middle, clearance) else (low, middle)
    return low


def wheel_problem(outline: np.ndarray, wheels: Wheels, ground_tolerance: float) -> str | None:
    """Why these `wheels` cannot belong to `outline` (n, 2) [m], in one line, or None: too
    many, a radius outside WHEEL_RADIUS, a wheel below the ground, not front to rear,
    overlapping, or not under the outline."""
    low, high = WHEEL_RADII
    if not low <= wheels.radius <= high:
        return f"the wheel radius is {wheels.radius:g} m; give {low:g} to {high:g} m"
    count = len(wheels.centres)
    if not 1 <= count <= MAX_WHEELS:
        return f"give 1 or {MAX_WHEELS} wheel centres (front, rear), not {count}"
    for number, (_, bottom) in enumerate(wheels.bottoms, start=1):
        if bottom < -ground_tolerance:
            return (
                f"wheel {number} reaches {-bottom:.3g} m below the ground (its centre is too low)"
            )
    xs = [x for x, _ in wheels.centres]
    if count == MAX_WHEELS and xs[1] - xs[0] < 2 * wheels.radius:
        return "the wheels overlap or are not front to rear (the rear centre has the larger x)"
    edges = region_edges(np.asarray(outline, float))
    for number, (x, bottom) in enumerate(wheels.bottoms, start=1):
        if not fits(edges, x, bottom, wheels.radius, 0.0):
            return f"wheel {number} (centre x = {x:g} m) sticks out of the outline"
    return None
