"""The plain way to solve the model: one bracketed root find per speed, in a Python loop.

It is what the benchmarks compare the library's vectorised θ sweep against.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from model import equations as eq
from model.collision import Collision
from model.contact import MAX_ANGLE, SCAN_POINTS


def first_contact_loop(c: Collision, speeds) -> np.ndarray:
    """θ of first head contact per speed: scan F(θ) on a grid, then brentq in the first
    interval where it changes sign."""
    grid = np.linspace(0.0, MAX_ANGLE, SCAN_POINTS)
    numerator = eq.contact_numerator(grid, c.h, c.lift_arm, c.half_width, c.head_arm, c.tan_alpha)
    g_line = eq.effective_gravity(c.braking, c.tan_alpha)
    out = []
    for speed in speeds:
        curvature = g_line / (2.0 * (c.omega_per_speed * speed) ** 2)
        residual = numerator - curvature * grid**2
        below = np.nonzero(residual < 0)[0]
        if below.size == 0:
            out.append(np.nan)
            continue
        j = below[0]

        def f(theta, curvature=curvature):
            n = eq.contact_numerator(theta, c.h, c.lift_arm, c.half_width, c.head_arm, c.tan_alpha)
            return n - curvature * theta**2

        out.append(brentq(f, grid[j - 1], grid[j], xtol=1e-15, rtol=1e-15))
    return np.array(out)
