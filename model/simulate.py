"""An independent route to the model's results, for checking the closed forms.

`primary_impulse` solves the impact as a linear system (momentum, angular momentum about
the c.g., the contact constraints of each impact assumption) instead of using eqs 1–4.
`simulate_flight` integrates the free flight numerically (scipy `solve_ivp`) in the car
frame, with a terminal event when the head centre meets the secant line (or, given a car
profile, when the head comes within its contact radius of the profile, by brute-force
distances in `profile_gap`), instead of using eqs 5–11 and the profile envelope. Unlike the
closed form it also follows the flight after a braked car stops.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

from .collision import Collision
from .equations import G
from .penetration import TOUCH
from .profile_contact import ProfileSurface


@dataclass(frozen=True)
class Impulse:
    """Velocities just after the primary impact, ground frame, car moving forwards.

    pedestrian_forward, pedestrian_up: c.g. velocity [m/s]; omega: rotation of the top of
    the body towards the car [rad/s]; car_speed [m/s]; impulse_x, impulse_y: impulse of the
    car on the pedestrian, forwards and upwards [N·s].
    """

    pedestrian_forward: float
    pedestrian_up: float
    omega: float
    car_speed: float
    impulse_x: float
    impulse_y: float


def primary_impulse(c: Collision, impact_speed: float) -> Impulse:
    """Solve the primary impact as 6 linear equations in (v_x, v_y, ω, V_c, J_x, J_y).

    The contact point P0 sits at r = (−b_w, −h) from the c.g. (x forwards, y up); the top of
    the body turning towards the car is a positive ω. All assumptions are plastic in x
    (P0's forward speed after impact equals the car's).
    """
    M_p, M_c, k, h, b_w = c.pedestrian_mass, c.car_mass, c.gyration, c.h, c.cg_offset
    torque_from_jy = -b_w
    vertical = [0.0, 1.0, -b_w, 0.0, 0.0, 0.0]  # no slip vertically: v_y = b_w ω
    if c.impact_assumption == "frictionless":
        vertical = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0]  # J_y = 0
    elif c.impact_assumption == "paper":
        torque_from_jy = 0.0  # eq 4 adds V_pv kinematically, with no moment
    rows = [
        [M_p, 0.0, 0.0, 0.0, -1.0, 0.0],  # M_p v_x = J_x
        [0.0, M_p, 0.0, 0.0, 0.0, -1.0],  # M_p v_y = J_y
        [0.0, 0.0, M_p * k**2, 0.0, -h, -torque_from_jy],  # I ω = h J_x − b_w J_y
        [0.0, 0.0, 0.0, M_c, 1.0, 0.0],  # M_c V_c + J_x = M_c V_ci
        [1.0, 0.0, h, -1.0, 0.0, 0.0],  # v_x + ω h = V_c (plastic at P0)
        vertical,
    ]
    rhs = [0.0, 0.0, 0.0, M_c * impact_speed, 0.0, 0.0]
    return Impulse(*np.linalg.solve(np.array(rows), np.array(rhs)))


@dataclass(frozen=True)
class Flight:
    """Head contact found by integrating the flight; NaN fields where there is none.

    time [s], theta [rad], head_x (= C_h), head_y: head centre in the car frame [m];
    rearward, downward: head velocity relative to the car at contact [m/s];
    car_stopped: the car had stopped before the contact (or before the end of the search);
    stop_time: when the braked car stops [s] (inf unbraked); ground_time: when the head
    (its centre, or its surface with a profile's surface contact) first comes down to the
    ground, before the contact or the end of the search [s], NaN if it does not.
    """

    contact: bool
    time: float
    theta: float
    head_x: float
    head_y: float
    rearward: float
    downward: float
    car_stopped: bool
    stop_time: float = math.inf
    ground_time: float = math.nan


def profile_gap(points, x: float, y: float, radius: float) -> float:
    """Signed distance of (x, y) from the solid below the polyline `points` (m), less
    `radius` [m]: the nearest point of every segment and of the rays straight down from the
    first and last points (the solid reaches down without end, as the envelope of
    ProfileSurface does), and below the surface when a ray straight up crosses the polyline
    an odd number of times."""
    nearest, crossings = math.inf, 0
    for end_x, end_y in (points[0], points[-1]):
        below = min(y, end_y)  # nearest point of the ray x = end_x, y ≤ end_y
        nearest = min(nearest, math.hypot(x - end_x, y - below))
    for (ax, ay), (bx, by) in itertools.pairwise(points):
        dx, dy = bx - ax, by - ay
        u = min(1.0, max(0.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
        nearest = min(nearest, math.hypot(x - ax - u * dx, y - ay - u * dy))
        if min(ax, bx) <= x < max(ax, bx) and ay + (x - ax) * dy / dx > y:
            crossings += 1
    return (-nearest if crossings % 2 else nearest) - radius


def simulate_flight(
    c: Collision,
    impact_speed: float,
    max_angle: float = 2 * np.pi,
    surface: ProfileSurface | None = None,
) -> Flight:
    """Integrate the flight from the primary impact until the head centre meets the secant
    line Y = X tanα (or the head meets the car profile of `surface`, pitched by the dive),
    within `max_angle` of body rotation. Car frame: origin P0, X rearward, Y up."""
    impulse = primary_impulse(c, impact_speed)
    omega, d_c, tan_a = impulse.omega, c.head_arm, c.tan_alpha
    with np.errstate(over="ignore"):  # a vanishing braking stops the car at t = inf
        stop_time = np.float64(impulse.car_speed) / c.braking if c.braking > 0 else np.inf

    def rates(t, y):
        pull = c.braking if t < stop_time else 0.0
        return [y[2], y[3], -pull, -G]

    def head(t, y):
        phi = omega * t
        return y[0] + d_c * np.sin(phi), y[1] + d_c * np.cos(phi)

    def above_line(t, y):
        x, y_head = head(t, y)
        return y_head - x * tan_a

    if surface is not None:
        # in the undived profile's own frame, as ProfileSurface: the head turned by −Δα
        pitch = float(surface.pitch(c))
        points = surface.profile.relative_points().tolist()
        radius, cos, sin = surface.radius(c), math.cos(pitch), math.sin(pitch)

        def above_line(t, y):
            x, y_head = head(t, y)
            return profile_gap(points, x * cos + y_head * sin, y_head * cos - x * sin, radius)

    above_line.terminal, above_line.direction = True, -1
    ground_radius = 0.0 if surface is None else float(surface.radius(c))

    def above_ground(t, y):
        return head(t, y)[1] + c.bonnet_height - ground_radius

    above_ground.terminal, above_ground.direction = False, -1
    ground_times = []
    end = max_angle / omega
    state = [
        -c.cg_offset,
        c.h,
        impulse.car_speed - impulse.pedestrian_forward,
        impulse.pedestrian_up,
    ]
    pieces = [(0.0, min(stop_time, end)), (min(stop_time, end), end)]
    for start, stop in pieces:
        if stop <= start:
            continue
        run = solve_ivp(
            rates,
            (start, stop),
            state,
            method="DOP853",
            rtol=1e-12,
            atol=1e-13,
            events=(above_line, above_ground),
            max_step=(end / 2000),
            dense_output=False,
        )
        ground_times += run.t_events[1].tolist()
        if run.t_events[0].size:
            t, y = run.t_events[0][0], run.y_events[0][0]
            phi = omega * t
            x, y_head = head(t, y)
            return Flight(
                contact=True,
                time=t,
                theta=phi,
                head_x=x,
                head_y=y_head,
                rearward=y[2] + d_c * omega * np.cos(phi),
                downward=-(y[3] - d_c * omega * np.sin(phi)),
                car_stopped=t >= stop_time,
                stop_time=float(stop_time),
                ground_time=min(ground_times, default=math.nan),
            )
        state = run.y[:, -1]
    nan = math.nan
    return Flight(
        False,
        *(nan,) * 6,
        car_stopped=end >= stop_time,
        stop_time=float(stop_time),
        ground_time=min(ground_times, default=nan),
    )


@dataclass(frozen=True)
class FlightPenetration:
    """The deepest point of the body inside the car before the head contact, by brute
    force on the integrated flight: depth [m] (0 outside, NaN without head contact), time
    [s] after the primary impact and height [m] above the feet along the body."""

    depth: float
    time: float
    height: float


def _car_depth_brute(c: Collision, surface: ProfileSurface | None, x: float, y: float):
    """Depth of (x, y) (car frame after the dive) inside the car, by `profile_gap` in the
    undived car's frame: the solid below the secant line (a long segment from P0) or the
    profile, above the ground; negative outside."""
    cos, sin = math.cos(c.pitch), math.sin(c.pitch)  # into the undived car's frame
    if surface is None:
        far, nominal = 50.0, c.alpha - c.pitch
        points = [(0.0, 0.0), (far * math.cos(nominal), far * math.sin(nominal))]
    else:
        points = surface.profile.relative_points().tolist()
    car = -profile_gap(points, x * cos + y * sin, y * cos - x * sin, 0.0)
    ground = y + c.bonnet_height
    return min(car, ground) if car > 0 and ground > 0 else -min(abs(car), abs(ground))


LOCAL_MAXIMA = 3
"""How many of the grid's deepest local maxima `flight_penetration` polishes, over time and
along the body."""


def _local_maxima(values) -> np.ndarray:
    """Indices of the local maxima of a sequence (ends included, plateaus once each), the
    largest first."""
    padded = np.concatenate([[-np.inf], values, [-np.inf]])
    peak = (values >= padded[:-2]) & (values > padded[2:])
    index = np.nonzero(peak)[0]
    return index[np.argsort(-values[index], kind="stable")]


def flight_penetration(
    c: Collision,
    impact_speed: float,
    surface: ProfileSurface | None = None,
    grid: tuple[int, int] = (80, 48),
) -> FlightPenetration:
    """How deep the body's centreline (feet to head centre) passes into the car between the
    primary impact and the head contact, both from `simulate_flight`: the depth by
    `profile_gap` on a grid of times × points along the body, the best along the body at
    each time polished by a bounded scalar search (scipy `minimize_scalar`) about each of
    the LOCAL_MAXIMA deepest local maxima of the grid along it, and the best over time by
    one about each of theirs over time."""
    flight = simulate_flight(c, impact_speed, surface=surface)
    if not flight.contact:
        return FlightPenetration(math.nan, math.nan, math.nan)
    impulse = primary_impulse(c, impact_speed)
    with np.errstate(over="ignore"):
        stop_time = np.float64(impulse.car_speed) / c.braking if c.braking > 0 else np.inf

    def rates(t, y):
        return [y[2], y[3], -(c.braking if t < stop_time else 0.0), -G]

    start = [
        -c.cg_offset,
        c.h,
        impulse.car_speed - impulse.pedestrian_forward,
        impulse.pedestrian_up,
    ]
    run = solve_ivp(
        rates, (0.0, flight.time), start, method="DOP853", rtol=1e-12, atol=1e-13, dense_output=True
    )
    feet, head = -(c.h + c.bonnet_height), c.head_arm

    def depth(t: float, s: float) -> float:
        cg_x, cg_y = run.sol(t)[:2]
        phi = impulse.omega * t
        return _car_depth_brute(c, surface, cg_x + s * math.sin(phi), cg_y + s * math.cos(phi))

    times = np.linspace(0.0, flight.time, grid[0])
    along = np.linspace(feet, head, grid[1])
    d_t, d_s = times[1] - times[0], along[1] - along[0]

    def deepest_along(t: float):
        """(−depth, s) of the deepest point along the body at t: the grid along it, then
        each of its LOCAL_MAXIMA best local maxima polished by a bounded scalar search."""
        values = np.array([depth(t, s) for s in along])
        found = [(-values.max(), along[values.argmax()])]
        for j in _local_maxima(values)[:LOCAL_MAXIMA]:
            bounds = (max(feet, along[j] - d_s), min(head, along[j] + d_s))
            best = minimize_scalar(
                lambda s: -depth(t, s), bounds=bounds, method="bounded", options={"xatol": 1e-11}
            )
            found.append((best.fun, best.x))
        return min(found)

    per_time = np.array([deepest_along(t)[0] for t in times])
    found = []
    for i in _local_maxima(-per_time)[:LOCAL_MAXIMA]:
        t_range = (max(0.0, times[i] - d_t), min(flight.time, times[i] + d_t))
        best = minimize_scalar(
            lambda t: deepest_along(t)[0],
            bounds=t_range,
            method="bounded",
            options={"xatol": 1e-12},
        )
        found += [(best.fun, best.x), *((deepest_along(t)[0], t) for t in t_range)]
    value, t = min(found)
    value, s = deepest_along(t)
    if -value <= TOUCH:
        return FlightPenetration(0.0, math.nan, math.nan)
    return FlightPenetration(-value, t, s - feet)
