"""The first head contact: the smallest θ > 0 with F(θ) = N(θ) − g(1 − μ_c tanα) θ²/(2ω²) = 0.

Eq 6 gives the impact speed V(θ) that makes θ a root, so one sweep of θ answers every
speed at once: F(θ; V) < 0 exactly where V(θ) > V (or N(θ) ≤ 0), hence the FIRST root for a
speed V lies in the first grid interval where V(θ) exceeds V, found by a binary search on
the running maximum of V(θ). Later roots (the head passing back out through the line) are
never used. A vectorised, bracketed Halley iteration then refines each root to machine precision.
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
        theta, c.h, c.lift_arm, c.cg_offset, c.head_arm, c.tan_alpha, sin_cos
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
    weights = _residual_weights(c, speeds[found])
    theta[found] = _refine(weights, theta_grid[index - 1], theta_grid[index])
    return theta


def _residual_weights(c: Collision, speeds) -> np.ndarray:
    """F(θ; V) = N(θ) − g' θ² / (2ω²) (eq 5: the head's height above the line less its fall)
    as weights, one row per speed (or per row of a batch), of `_residual_basis`: F is linear
    in 1, θ, sin θ, cos θ and θ², so a scan of F is one matrix product."""
    speeds = np.asarray(speeds, dtype=float)
    tan_a, d_c, h = c.tan_alpha, c.head_arm, c.h
    columns = (
        h + c.cg_offset * tan_a,
        c.lift_arm - h * tan_a,
        -d_c * tan_a,
        d_c,
        -c.line_gravity / (2.0 * (c.omega_per_speed * speeds) ** 2),
    )
    weights = np.empty((speeds.size, len(columns)))
    for i, column in enumerate(columns):
        weights[:, i] = column
    return weights


def _residual_basis(theta) -> np.ndarray:
    """(5, len(theta)): 1, θ, sin θ, cos θ, θ² (see `_residual_weights`)."""
    return np.stack([np.ones_like(theta), theta, np.sin(theta), np.cos(theta), theta**2])


def _refine(weights, low, high, start=None):
    """Bracketed Halley iteration on F(θ) = weights · (1, θ, sin θ, cos θ, θ²), one root per
    row of `weights`, with F(low) > 0 ≥ F(high), from `start` (default: mid-bracket); a step
    that leaves the bracket bisects instead.

    A row is done when its step is a few ulp, or when it is below 1e-6 |θ| and a thousandth
    of the step before: Halley's error then cubes at each step, so the next one would not
    change θ. Converged rows drop out once they are half of those left."""
    w = np.ascontiguousarray(weights.T)
    t = 0.5 * (low + high) if start is None else start.copy()
    low, high = low.copy(), high.copy()
    theta, rows, last = np.empty_like(t), np.arange(t.size), np.full(t.size, np.inf)
    for _ in range(_REFINE_STEPS):
        sin_t, cos_t = np.sin(t), np.cos(t)
        residual = w[0] + (w[1] + w[4] * t) * t + w[2] * sin_t + w[3] * cos_t
        slope = w[1] + 2.0 * w[4] * t + w[2] * cos_t - w[3] * sin_t
        bend = 2.0 * w[4] - w[2] * sin_t - w[3] * cos_t
        positive = residual > 0
        low, high = np.where(positive, t, low), np.where(positive, high, t)
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = residual / slope
            step = t - newton / (1.0 - 0.5 * newton * bend / slope)
        new = np.where((step >= low) & (step <= high), step, 0.5 * (low + high))
        change, size = np.abs(new - t), np.abs(t)
        settled = (change <= 1e-6 * size) & (change <= 1e-3 * last)
        going = (change > 2e-15 * size) & (high - low > 2e-15 * size) & ~settled
        t, last = new, change
        remaining = np.count_nonzero(going)
        if remaining == 0:
            break
        if remaining <= t.size // 2:
            theta[rows] = t
            rows, t, last, w = rows[going], t[going], last[going], w[:, going]
            low, high = low[going], high[going]
    theta[rows] = t
    return theta


BATCH_STEP = 0.1
"""θ grid spacing [rad] of the batch scan (`first_contact_scan`)."""
_BATCH_GRID = np.arange(0.0, MAX_ANGLE + BATCH_STEP, BATCH_STEP)
_BATCH_BASIS = _residual_basis(_BATCH_GRID)
_BATCH_ROWS = 8192
"""Rows of F values computed at once: 8192 × 63 grid points stay within the CPU cache."""


def first_contact_scan(collision: Collision, speeds) -> np.ndarray:
    """θ at first head contact for a batch: row i of every array field of `collision` at
    speeds[i] [rad]; NaN where there is none within one revolution.

    F(θ) is evaluated on a grid of BATCH_STEP over one revolution (one matrix product per
    chunk of rows), then each row's first bracket is refined by `_refine`.
    A contact that grazes the line within less than BATCH_STEP of rotation can be missed;
    `first_contact_angle` (4096 points per revolution) is the reference.
    """
    weights = _residual_weights(collision, speeds)
    theta = np.full(len(weights), np.nan)
    for start in range(0, len(weights), _BATCH_ROWS):
        chunk = weights[start : start + _BATCH_ROWS]
        values = chunk @ _BATCH_BASIS
        first = (values <= 0).argmax(axis=1)  # 0 where F stays > 0 (F(0) > 0 in the domain)
        rows = np.arange(len(first))
        f_low, f_high = values[rows, first - 1], values[rows, first]
        found = np.nonzero((first > 0) & (f_high <= 0))[0]
        high = _BATCH_GRID[first[found]]
        guess = high - BATCH_STEP * f_high[found] / (f_high[found] - f_low[found])  # secant
        theta[start + found] = _refine(chunk[found], high - BATCH_STEP, high, guess)
    return theta
