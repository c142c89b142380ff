"""When the head first comes down to the ground: an event the single-segment model does not
describe (its body falls through the ground), one of those that decide a speed's status.

In the body angle θ = ωt (car frame, origin at P0, as model.profile_contact) the head centre
is at Y_H = h + bθ − ½ g (θ/ω)² + d_c cosθ; the ground lies at Y = −d_b (the dived bonnet
edge's height). The head meets the ground when F(θ) = Y_H + d_b − r falls to 0, r being the
contact radius (0 for the head centre, h_w for the head's surface). With C = h + d_b − r and
K = g / (2ω²), F lies between the parabolas C ± d_c + bθ − Kθ²: its first root is no sooner
than the lower one's root and no later than the upper one's. Only that bracket, and only up
to the angle asked about, is scanned in steps of SCAN_STEP; the first sign change is bisected.
"""

from __future__ import annotations

import numpy as np

from .collision import Collision
from .contact import MAX_ANGLE
from .equations import G
from .profile_contact import SCAN_STEP

_BISECTIONS = 40
"""Halvings of the bracketing step: SCAN_STEP / 2⁴⁰ is about 2e-14 rad."""


def _parabola_root(constant, slope, curvature):
    """The positive root of constant + slope θ − curvature θ² (curvature > 0), 0 where the
    constant is not positive."""
    root = (slope + np.sqrt(slope**2 + 4 * curvature * np.maximum(constant, 0))) / (2 * curvature)
    return np.where(constant > 0, root, 0.0)


def _height(coefficients, theta):
    """F(θ) = C + bθ − Kθ² + d_c cosθ [m], the coefficients as columns (one row each)."""
    constant, slope, curvature, arm = coefficients
    return constant + slope * theta - curvature * theta**2 + arm * np.cos(theta)


def head_ground_angle(c: Collision, omega, radius=0.0, until=MAX_ANGLE) -> np.ndarray:
    """θ [rad] at which the head first comes within `radius` [m] of the ground, if that is
    no later than `until` [rad] (at most MAX_ANGLE, one revolution); NaN where it is later.
    `omega` [rad/s] is eq 3's ω, one per speed; every argument broadcasts with a batch's
    rows."""
    rows = np.broadcast_arrays(
        np.asarray(omega, float), c.h, c.bonnet_height, c.lift_arm, c.head_arm, radius, until
    )
    shape = rows[0].shape
    omega, h, d_b, b, d_c, r, until = (np.ravel(value).astype(float) for value in rows)
    constant, curvature = h + d_b - r, 0.5 * G / omega**2
    low = _parabola_root(constant - d_c, b, curvature)  # F > 0 before it
    high = np.minimum(np.minimum(_parabola_root(constant + d_c, b, curvature), until), MAX_ANGLE)
    angle = np.full(low.shape, np.nan)
    scan = np.nonzero(low <= high)[0]
    if scan.size == 0:
        return angle.reshape(shape)

    coefficients = tuple(value[scan, None] for value in (constant, b, curvature, d_c))
    steps = np.arange(int(np.ceil((high[scan] - low[scan]).max() / SCAN_STEP)) + 2) * SCAN_STEP
    grid = np.minimum(low[scan, None] + steps, high[scan, None])  # ends on `high`
    below = _height(coefficients, grid) <= 0
    found = below.any(axis=1)
    scan, grid, first = scan[found], grid[found], below[found].argmax(axis=1)
    coefficients = tuple(value[found] for value in coefficients)
    upper = grid[np.arange(scan.size), first, None]
    lower = grid[np.arange(scan.size), np.maximum(first - 1, 0), None]
    for _ in range(_BISECTIONS):
        middle = 0.5 * (lower + upper)
        down = _height(coefficients, middle) <= 0
        upper, lower = np.where(down, middle, upper), np.where(down, lower, middle)
    angle[scan] = upper[:, 0]
    return angle.reshape(shape)
