"""When the head first comes down to the ground: an event the single-segment model does not
describe (its body falls through the ground), one of those that decide a speed's status.

In the body angle θ = ωt (car frame, origin at P0, as model.profile_contact) the head centre
is at Y_H = h + bθ − ½ g (θ/ω)² + d_c cosθ; the ground lies at Y = −d_b (the dived bonnet
edge's height). The head meets the ground when Y_H + d_b − r falls to 0, r being the
contact radius (0 for the head centre, h_w for the head's surface). The first sign change
is found on a grid of SCAN_STEP within one revolution, then bisected.
"""

from __future__ import annotations

import numpy as np

from .collision import Collision
from .contact import MAX_ANGLE
from .equations import G
from .profile_contact import SCAN_STEP

_BISECTIONS = 60
"""Halvings of the bracketing interval: SCAN_STEP / 2⁶⁰ is far below rounding."""


def head_ground_angle(c: Collision, omega, radius=0.0) -> np.ndarray:
    """θ [rad] at which the head first comes within `radius` [m] of the ground, within one
    revolution (MAX_ANGLE); NaN where it stays above it. `omega` [rad/s] is eq 3's ω, one
    per speed (arrays broadcast with a batch's rows)."""
    omega = np.asarray(omega, float)
    rows = np.broadcast_arrays(omega, c.h, c.bonnet_height, c.lift_arm, c.head_arm, radius)
    omega, h, d_b, b, d_c, r = (np.ravel(value)[:, None] for value in rows)

    def height(theta):
        return h + d_b - r + b * theta - 0.5 * G * (theta / omega) ** 2 + d_c * np.cos(theta)

    grid = np.arange(0.0, MAX_ANGLE + SCAN_STEP, SCAN_STEP)
    below = height(grid[None, :]) <= 0
    found = below.any(axis=1)
    first = below.argmax(axis=1)
    high = grid[first]
    low = grid[np.maximum(first - 1, 0)]
    for _ in range(_BISECTIONS):
        middle = 0.5 * (low + high)
        down = height(middle[:, None])[:, 0] <= 0
        high, low = np.where(down, middle, high), np.where(down, low, middle)
    return np.where(found & (high <= MAX_ANGLE), high, np.nan).reshape(rows[0].shape)
