"""The first head contact: the smallest θ > 0 with F(θ) = N(θ) − g(1 − μ_c tanα) θ²/(2ω²) = 0.

Eq 6 gives the impact speed V(θ) that makes θ a root, so one sweep of θ answers every
speed at once: F(θ; V) < 0 exactly where V(θ) > V (or N(θ) ≤ 0), hence the FIRST root for a
speed V lies in the first grid interval where V(θ) exceeds V, found by a binary search on
the running maximum of V(θ). Later roots (the head passing back out through the line) are
never used. A vectorised, bracketed Newton step then refines each root to machine precision.
Speeds above the largest V(θ) within one revolution give no contact (NaN). `speed_sweep`
says how the same search works when braking outpulls gravity along the line.
"""

from __future__ import annotations

import numpy as np

from . import equations as eq
from .collision import Collision

SCAN_POINTS = 4096
"""Grid points of the θ sweep over one revolution (spacing ≈ 1.5 mrad)."""
MAX_ANGLE = 2.0 * np.pi
"""Contact is looked for within one revolution of the body."""
_REFINE_STEPS = 60
_GRID = np.linspace(0.0, MAX_ANGLE, SCAN_POINTS)
_GRID_SIN_COS = (np.sin(_GRID), np.cos(_GRID))


def _numerator(collision: Collision, theta, sin_cos=None):
    c = collision
    return eq.contact_numerator(
        theta, c.h, c.lift_arm, c.half_width, c.head_arm, c.tan_alpha, sin_cos
    )


def speed_sweep(collision: Collision):
    """θ grid over one revolution, and the signed contact key u(θ) [m/s] such that the head
    is at or below the line at θ, F(θ; V) < 0, exactly when u(θ) > u(V).

    With g' = g(1 − μ_c tanα) > 0 (the usual case) u is V(θ) of eqs 5–6 and u(V) = V: a
    slower car gives a longer fall, and u = ∞ where N(θ) ≤ 0 (the rotation alone has put the
    head below the line). With g' < 0 (braking outpulls gravity along the line) only the
    rotation can bring the head down, and only fast enough: u = −V(θ) where N(θ) < 0, −∞
    elsewhere, and u(V) = −V. With g' = 0, F = N.
    """
    c = collision
    theta = _GRID
    numerator = _numerator(c, theta, _GRID_SIN_COS)
    g_line = c.line_gravity
    if g_line == 0:
        return theta, np.where(numerator < 0, np.inf, -np.inf)
    falls = numerator * g_line > 0
    time = eq.head_contact_time(np.where(falls, numerator, np.nan), c.braking, c.tan_alpha)
    speed = eq.impact_speed_from_angle(theta, time, c.impact_gyration, c.h, *c.masses)
    if g_line > 0:
        key = np.where(falls, speed, np.inf)
        key[0] = 0.0
    else:
        key = np.where(falls, -speed, -np.inf)
    return theta, key


def _speed_key(collision: Collision, speeds):
    """u(V) of `speed_sweep` for the given speeds."""
    return speeds if collision.line_gravity > 0 else -speeds


def first_contact_angle(collision: Collision, speeds) -> np.ndarray:
    """θ at first head contact for each impact speed [rad]; NaN where there is none within
    one revolution. Assumes `collision.in_domain` (callers check it)."""
    c = collision
    speeds = np.asarray(speeds, dtype=float)
    theta_grid, key = speed_sweep(c)
    upper = np.searchsorted(np.maximum.accumulate(key), _speed_key(c, speeds), side="right")
    found = (upper > 0) & (upper < theta_grid.size)
    theta = np.full(speeds.shape, np.nan)
    if not found.any():
        return theta
    index = upper[found]
    theta[found] = _refine(c, speeds[found], theta_grid[index - 1], theta_grid[index])
    return theta


def _refine(c: Collision, speeds, low, high):
    """Bracketed Newton on F(θ; V) with F(low) > 0 ≥ F(high); bisects when a step leaves
    the bracket. Vectorised over speeds."""
    curvature = c.line_gravity / (2.0 * (c.omega_per_speed * speeds) ** 2)
    theta = 0.5 * (low + high)
    for _ in range(_REFINE_STEPS):
        sin_cos = (np.sin(theta), np.cos(theta))
        residual = _numerator(c, theta, sin_cos) - curvature * theta**2
        positive = residual > 0
        low = np.where(positive, theta, low)
        high = np.where(positive, high, theta)
        slope = (
            eq.contact_numerator_slope(theta, c.h, c.lift_arm, c.head_arm, c.tan_alpha, sin_cos)
            - 2.0 * curvature * theta
        )
        with np.errstate(divide="ignore", invalid="ignore"):
            step = theta - residual / slope
        inside = (step >= low) & (step <= high)
        new_theta = np.where(inside, step, 0.5 * (low + high))
        if np.all(np.abs(new_theta - theta) <= 1e-15 * np.abs(theta)):
            return new_theta
        theta = new_theta
    return theta
