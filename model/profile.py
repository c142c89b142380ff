"""A car's side profile: a polyline with named segments (the paper: a real profile needs
a numerical solution).

Car frame of a profile: metres, origin on the ground below the bonnet leading edge P0,
X rearward, Y up. The polyline runs from the front (bumper) up over the bonnet, windscreen
and roof; segment i joins points i and i+1 and is named by one of REGIONS. P0 is the first
point of the first segment that is not `bumper`, and its height is the d_b of eqs 1–8.
Behind P0 the outline runs rearwards, x strictly increasing (a car's top neither folds
back nor overhangs); ahead of it the bumper may take any shape that does not cross the
rest.
The car is taken as solid below its profile (its upper envelope), so a head can strike it
from above or from the front but never from underneath.

Wrap-around distance is measured the way pedestrian-protection test protocols measure it:
from the ground straight up to the first point, then along the surface.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from .wheels import Wheels, wheel_problem

REGIONS = ("bumper", "bonnet", "windscreen", "roof")
"""Names of profile segments, front to rear."""
SECANT_REGION, NO_REGION = "secant", "none"
"""The `region` output of a contact on the paper's secant line, and where there is no
contact (the other values are REGIONS)."""
MIN_POINTS, MAX_POINTS = 2, 500
MAX_EXTENT = 12.0
"""No coordinate may be further than this from the origin [m] (larger looks like mm)."""
GROUND_TOLERANCE = 1e-3
"""How far below the ground (y < 0) a point may lie before it is an error [m]."""
FRONT_FACE_ANGLE, WINDSCREEN_ANGLE, ROOF_ANGLE = 50.0, 22.0, 18.0
"""Slopes [deg above horizontal] by which `infer_segments` names unlabelled segments."""


class ProfileError(ValueError):
    """A profile that cannot be used, with a one-line reason."""


def infer_segments(points: np.ndarray) -> tuple[str, ...]:
    """Names for the segments of an unlabelled polyline, from their slopes.

    Leading segments steeper than FRONT_FACE_ANGLE (or running forwards) are the bumper /
    front face; then bonnet until the first segment at least WINDSCREEN_ANGLE steep; then
    windscreen until the first segment flatter than ROOF_ANGLE; then roof.
    """
    step = np.diff(points, axis=0)
    slope = np.degrees(np.arctan2(step[:, 1], step[:, 0]))
    names, current = [], "bumper"
    for angle, dx in zip(slope, step[:, 0], strict=True):
        if current == "bumper" and dx > 0 and abs(angle) < FRONT_FACE_ANGLE:
            current = "bonnet"
        if current == "bonnet" and angle >= WINDSCREEN_ANGLE:
            current = "windscreen"
        elif current == "windscreen" and angle < ROOF_ANGLE:
            current = "roof"
        names.append(current)
    return tuple(names)


def _segments_cross(points: np.ndarray) -> tuple[int, int] | None:
    """The first pair of non-adjacent segments that touch or cross, or None."""
    a, b = points[:-1], points[1:]
    n = len(a)
    i, j = np.triu_indices(n, k=2)
    if i.size == 0:
        return None

    def orient(p, q, r):
        return np.sign((q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1])
                       - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0]))  # fmt: skip

    o1, o2 = orient(a[i], b[i], a[j]), orient(a[i], b[i], b[j])
    o3, o4 = orient(a[j], b[j], a[i]), orient(a[j], b[j], b[i])
    proper = (o1 * o2 < 0) & (o3 * o4 < 0)

    def on_segment(p, q, r):  # r collinear with p-q and within its box
        low, high = np.minimum(p, q), np.maximum(p, q)
        return np.all((r >= low - 1e-12) & (r <= high + 1e-12), axis=-1)

    touching = (
        ((o1 == 0) & on_segment(a[i], b[i], a[j]))
        | ((o2 == 0) & on_segment(a[i], b[i], b[j]))
        | ((o3 == 0) & on_segment(a[j], b[j], a[i]))
        | ((o4 == 0) & on_segment(a[j], b[j], b[i]))
    )
    bad = np.nonzero(proper | touching)[0]
    return (int(i[bad[0]]), int(j[bad[0]])) if bad.size else None


def _check_runs_rearwards(points: np.ndarray, p0_index: int) -> None:
    """ProfileError naming the first point behind P0 that is not further back (larger x)
    than the one before it: the outline folds back or overhangs there. Ahead of P0 the
    bumper may take any shape (`_segments_cross` keeps it from crossing the rest)."""
    behind = points[p0_index:]
    back = np.nonzero(np.diff(behind[:, 0]) <= 0)[0]
    if back.size:
        number = p0_index + int(back[0]) + 2  # the point, counted from 1
        x, y = points[number - 1]
        raise ProfileError(
            f"the outline folds back or overhangs at point {number} ({x:g}, {y:g} m): behind "
            "the bonnet edge each point must lie further back (larger x) than the one before"
        )


def _checked_points(points) -> np.ndarray:
    try:
        array = np.array(points, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise ProfileError("profile points must be numbers (x, y in metres)") from None
    if array.ndim != 2 or array.shape[1] != 2:
        raise ProfileError("a profile needs two columns, x and y in metres")
    count = len(array)
    if not MIN_POINTS <= count <= MAX_POINTS:
        raise ProfileError(
            f"a profile needs {MIN_POINTS} to {MAX_POINTS} points, this one has {count}"
        )
    if not np.all(np.isfinite(array)):
        row = int(np.nonzero(~np.all(np.isfinite(array), axis=1))[0][0]) + 1
        raise ProfileError(f"point {row} is not a finite number")
    if np.abs(array).max() > MAX_EXTENT:
        raise ProfileError(
            f"coordinates go beyond {MAX_EXTENT:g} m: give them in metres (not millimetres)"
        )
    if array[:, 1].min() < -GROUND_TOLERANCE:
        raise ProfileError("a point lies below the ground (y < 0): y is height above the ground")
    if np.any(np.all(np.diff(array, axis=0) == 0, axis=1)):
        raise ProfileError("two consecutive points are the same")
    return array


@dataclass(frozen=True, eq=False)
class CarProfile:
    """A car's side profile (see the module text for the frame and the rules).

    points: (n, 2) x, y [m]; segments: n − 1 names from REGIONS, or None to infer them from
    the slopes (`infer_segments`); wheels: model.wheels.Wheels in the same frame as the
    points, or None for a profile that gives none (then none are drawn). The x origin is
    moved to lie below P0 (the wheels move with it). Raises ProfileError for a profile that
    cannot be used.
    """

    points: np.ndarray
    segments: tuple[str, ...] | None = None
    name: str = "Custom profile"
    note: str = ""
    wheels: Wheels | None = None
    p0_index: int = field(init=False)

    def __post_init__(self):
        points = _checked_points(self.points)
        names = infer_segments(points) if self.segments is None else tuple(self.segments)
        if len(names) != len(points) - 1:
            raise ProfileError(
                f"a profile of {len(points)} points needs {len(points) - 1} segment names, "
                f"not {len(names)}"
            )
        unknown = sorted(set(names) - set(REGIONS))
        if unknown:
            raise ProfileError(f"unknown segment name {unknown[0]!r}: use {', '.join(REGIONS)}")
        front = [k for k, name in enumerate(names) if name != "bumper"]
        if not front:
            raise ProfileError("no bonnet leading edge: every segment is bumper / front face")
        if any(name == "bumper" for name in names[front[0] :]):
            raise ProfileError("bumper segments must all come before the bonnet leading edge")
        crossing = _segments_cross(points)
        if crossing is not None:
            i, j = crossing
            raise ProfileError(f"the profile crosses itself (segments {i + 1} and {j + 1})")
        _check_runs_rearwards(points, front[0])
        shift = float(points[front[0], 0])
        points = points - [shift, 0.0]
        points.setflags(write=False)
        object.__setattr__(self, "points", points)
        if self.wheels is not None:
            wheels = Wheels(
                tuple((float(x) - shift, float(y)) for x, y in self.wheels.centres),
                float(self.wheels.radius),
            )
            problem = wheel_problem(points, wheels, GROUND_TOLERANCE)
            if problem is not None:
                raise ProfileError(problem)
            object.__setattr__(self, "wheels", wheels)
        object.__setattr__(self, "segments", names)
        object.__setattr__(self, "p0_index", front[0])

    @classmethod
    def from_secant(cls, bonnet_height: float, bonnet_angle: float, length: float = 3.0):
        """The paper's straightened car: one bonnet segment from P0 at `bonnet_height` d_b
        [m], rising at `bonnet_angle` α [deg], `length` [m] long."""
        alpha = math.radians(bonnet_angle)
        end = (length * math.cos(alpha), bonnet_height + length * math.sin(alpha))
        return cls(
            [(0.0, bonnet_height), end],
            ("bonnet",),
            name=f"Secant line ({bonnet_angle:g}°)",
            note="The paper's straight line from the bonnet edge (eqs 5–11).",
        )

    def to_dict(self) -> dict:
        """name, note, points [[x, y], ...] [m] and segment names, and the wheel centres
        [[x, y], ...] and radius [m] if it gives them, for JSON."""
        document = {
            "name": self.name,
            "note": self.note,
            "points": self.points.tolist(),
            "segments": list(self.segments),
        }
        if self.wheels is not None:
            document["wheel_centres"] = [list(centre) for centre in self.wheels.centres]
            document["wheel_radius"] = self.wheels.radius
        return document

    @property
    def bonnet_edge(self) -> np.ndarray:
        """P0, the bonnet leading edge (x = 0, y = d_b) [m]."""
        return self.points[self.p0_index]

    @property
    def bonnet_height(self) -> float:
        """d_b, the height of P0 above the ground [m]."""
        return float(self.bonnet_edge[1])

    def secant_angle(self, point) -> float:
        """Angle of the secant line from P0 to `point` (x, y [m]) above horizontal [deg]."""
        dx, dy = np.asarray(point, float) - self.bonnet_edge
        return math.degrees(math.atan2(dy, dx))

    @property
    def nominal_angle(self) -> float:
        """The secant angle from P0 to the rear end of the bonnet (of the first segment after
        P0 when there is no bonnet) [deg]: the α this car stands for in eqs 5–11."""
        bonnet = [k for k, name in enumerate(self.segments) if name == "bonnet"]
        end = bonnet[-1] + 1 if bonnet else self.p0_index + 1
        return self.secant_angle(self.points[end])

    @cached_property
    def arc_length(self) -> np.ndarray:
        """Wrap-around distance of each point: ground to first point, then along the
        surface [m]."""
        steps = np.hypot(*np.diff(self.points, axis=0).T)
        return self.points[0, 1] + np.concatenate([[0.0], np.cumsum(steps)])

    def surface_distance(self, segment, fraction) -> np.ndarray:
        """Wrap-around distance to the point `fraction` (0–1) along `segment` [m]."""
        segment = np.asarray(segment)
        steps = np.diff(self.arc_length)
        return self.arc_length[segment] + np.asarray(fraction) * steps[segment]

    def region_of(self, segment) -> np.ndarray:
        """Region name of each given segment index."""
        return np.asarray(self.segments)[np.asarray(segment)]

    def relative_points(self) -> np.ndarray:
        """The points with P0 as origin (the car frame of eqs 5–11) [m]."""
        return self.points - self.bonnet_edge

    def placed(self, pitch: float = 0.0) -> np.ndarray:
        """The points relative to P0 after the braking dive's rigid nose-down pitch Δα
        [rad] about P0 (the drop Δd_b moves P0 itself, the origin) [m]."""
        return rotate(self.relative_points(), pitch)


def rotate(points: np.ndarray, angle) -> np.ndarray:
    """Points (…, 2) rotated anticlockwise by `angle` [rad] about the origin."""
    cos, sin = np.cos(angle), np.sin(angle)
    x, y = points[..., 0], points[..., 1]
    return np.stack([x * cos - y * sin, x * sin + y * cos], axis=-1)
