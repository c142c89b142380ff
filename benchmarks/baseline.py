"""The plain way to solve the model: one bracketed root find per speed, in a Python loop.

It is what the benchmarks compare the library's vectorised θ sweep against; for a car
profile, one integrated flight per speed against the vectorised envelope scan.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from model import equations as eq
from model.collision import Collision
from model.contact import MAX_ANGLE, SCAN_POINTS
from model.profile_contact import ProfileSurface
from model.simulate import profile_gap, simulate_flight


def first_contact_loop(c: Collision, speeds) -> np.ndarray:
    """θ of first head contact per speed: scan F(θ) on a grid, then brentq in the first
    interval where it changes sign."""
    grid = np.linspace(0.0, MAX_ANGLE, SCAN_POINTS)
    numerator = eq.contact_numerator(grid, c.h, c.lift_arm, c.cg_offset, c.head_arm, c.tan_alpha)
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
            n = eq.contact_numerator(theta, c.h, c.lift_arm, c.cg_offset, c.head_arm, c.tan_alpha)
            return n - curvature * theta**2

        out.append(brentq(f, grid[j - 1], grid[j], xtol=1e-15, rtol=1e-15))
    return np.array(out)


class FlightLoopSurface(ProfileSurface):
    """A car profile whose first head contact is found the plain way: for each speed in a
    Python loop, integrate the flight with scipy `solve_ivp` and the brute-force distance
    event of model.simulate (`simulate_flight(..., surface=...)`). Every other output is
    computed as the library does, so `solve_curves` gives the same curves."""

    def first_contact(self, c: Collision, speeds) -> tuple[np.ndarray, np.ndarray]:
        speeds = np.asarray(speeds, float)
        theta = np.full(speeds.shape, np.nan)
        pitch = c.alpha - np.radians(self.profile.nominal_angle)
        points = self.profile.placed(pitch).tolist()
        start = (-c.cg_offset, c.h + c.head_arm)  # head centre at θ = 0
        inside = profile_gap(points, *start, self.radius(c)) <= 0
        for i, speed in enumerate(speeds):
            if not inside:
                flight = simulate_flight(c, float(speed), surface=self)
                theta[i] = flight.theta if flight.contact else np.nan
        return theta, np.full(speeds.shape, inside)


def sample_rows(samples: dict, count: int) -> list[dict]:
    """The first `count` input sets of `model.uncertainty.sample_inputs` as ImpactModel
    keyword arguments, one dict per set."""
    return [
        {k: (float(v[i]) if np.ndim(v) else v) for k, v in samples.items()} for i in range(count)
    ]
