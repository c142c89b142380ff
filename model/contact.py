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


def _coefficients(c: Collision, speeds) -> dict[str, np.ndarray]:
    """The coefficients of F(θ; V) for each speed (or each row of a batch), full length."""
    values = {
        "h": c.h,
        "lift_arm": c.lift_arm,
        "half_width": c.half_width,
        "head_arm": c.head_arm,
        "tan_alpha": c.tan_alpha,
        "curvature": c.line_gravity / (2.0 * (c.omega_per_speed * speeds) ** 2),
    }
    return {name: np.broadcast_to(value, speeds.shape) for name, value in values.items()}


def _residual(r: dict, theta, sin_cos):
    """F(θ) = N(θ) − g' θ² / (2ω²) for the gathered coefficients `r`."""
    numerator = eq.contact_numerator(
        theta, r["h"], r["lift_arm"], r["half_width"], r["head_arm"], r["tan_alpha"], sin_cos
    )
    return numerator - r["curvature"] * theta**2


def _refine(c: Collision, speeds, low, high, start=None):
    """Bracketed Newton on F(θ; V) with F(low) > 0 ≥ F(high), vectorised over speeds, from
    `start` (default: mid-bracket); a step that leaves the bracket bisects instead;
    converged rows drop out."""
    coefficients = _coefficients(c, speeds)
    theta = 0.5 * (low + high) if start is None else start.copy()
    low, high = low.copy(), high.copy()
    active = np.arange(speeds.size)
    for _ in range(_REFINE_STEPS):
        r = {name: value[active] for name, value in coefficients.items()}
        t, lo, hi = theta[active], low[active], high[active]
        sin_cos = (np.sin(t), np.cos(t))
        residual = _residual(r, t, sin_cos)
        positive = residual > 0
        lo, hi = np.where(positive, t, lo), np.where(positive, hi, t)
        slope = (
            eq.contact_numerator_slope(
                t, r["h"], r["lift_arm"], r["head_arm"], r["tan_alpha"], sin_cos
            )
            - 2.0 * r["curvature"] * t
        )
        with np.errstate(divide="ignore", invalid="ignore"):
            step = t - residual / slope
        new = np.where((step >= lo) & (step <= hi), step, 0.5 * (lo + hi))
        theta[active], low[active], high[active] = new, lo, hi
        tolerance = 2e-15 * np.abs(t)  # a few ulp: Newton is quadratic, so this is converged
        active = active[(np.abs(new - t) > tolerance) & (hi - lo > tolerance)]
        if active.size == 0:
            break
    return theta


BATCH_STEP = 0.1
"""θ grid spacing [rad] of the batch scan (`first_contact_scan`)."""
_BATCH_BLOCK = 10


def _residual_weights(r: dict) -> np.ndarray:
    """F(θ; V) = N(θ) − g' θ² / (2ω²) (eq 5: the head's height above the line less its fall)
    as weights, one row per speed, of `_residual_basis`: F is linear in 1, θ, sin θ, cos θ
    and θ², so a block of the scan is one matrix product."""
    tan_a, d_c = r["tan_alpha"], r["head_arm"]
    return np.stack(
        [
            r["h"] + r["half_width"] * tan_a,
            r["lift_arm"] - r["h"] * tan_a,
            -d_c * tan_a,
            d_c,
            -r["curvature"],
        ],
        axis=1,
    )


def _residual_basis(theta) -> np.ndarray:
    """(5, len(theta)): 1, θ, sin θ, cos θ, θ² (see `_residual_weights`)."""
    return np.stack([np.ones_like(theta), theta, np.sin(theta), np.cos(theta), theta**2])


def first_contact_scan(collision: Collision, speeds) -> np.ndarray:
    """θ at first head contact for a batch: row i of every array field of `collision` at
    speeds[i] [rad]; NaN where there is none within one revolution.

    F(θ) is scanned on a grid of BATCH_STEP in blocks of columns, only for the rows still
    without a sign change, then each first bracket is refined by the bracketed Newton step.
    A contact that grazes the line within less than BATCH_STEP of rotation can be missed;
    `first_contact_angle` (4096 points per revolution) is the reference.
    """
    c = collision
    speeds = np.asarray(speeds, dtype=float)
    grid = np.arange(0.0, MAX_ANGLE + BATCH_STEP, BATCH_STEP)[1:]
    weights = _residual_weights(_coefficients(c, speeds))
    previous = weights[:, 0] + weights[:, 3]  # F(0) > 0
    low, high, f_low, f_high = first_sign_change(
        lambda r, block: r["weights"][:, 0] @ _residual_basis(block),
        {"weights": weights},
        grid,
        previous,
        np.arange(speeds.size),
    )
    theta = np.full(speeds.size, np.nan)
    done = np.nonzero(~np.isnan(high))[0]
    if done.size:
        f_low, f_high = f_low[done], f_high[done]
        guess = high[done] - BATCH_STEP * f_high / (f_high - f_low)  # secant
        theta[done] = _refine(c.take(done), speeds[done], low[done], high[done], guess)
    return theta


def first_sign_change(gap, rows: dict, grid, previous, active):
    """The first interval of the evenly spaced `grid` [rad] in which gap(rows, θ) falls to
    ≤ 0, for each of the `active` rows: scanned in blocks of columns, only for the rows still
    without one. gap(r, block) takes the rows' coefficients `r` gathered as columns;
    previous: the gap at the point before grid[0], for every row. Returns (low, high,
    gap_low, gap_high) per row, high NaN where there is no sign change."""
    step = grid[1] - grid[0]
    previous = previous.copy()
    low, high = np.zeros(previous.size), np.full(previous.size, np.nan)
    gap_low, gap_high = np.zeros(previous.size), np.zeros(previous.size)
    for start in range(0, grid.size, _BATCH_BLOCK):
        if active.size == 0:
            break
        block = grid[start : start + _BATCH_BLOCK]
        values = gap({name: value[active, None] for name, value in rows.items()}, block)
        crossed = values <= 0
        hit = crossed.any(axis=1)
        first = crossed[hit].argmax(axis=1)
        found = active[hit]
        high[found] = block[first]
        low[found] = block[first] - step
        gap_high[found] = values[hit, first]
        gap_low[found] = np.where(first > 0, values[hit, first - 1], previous[found])
        previous[active] = values[:, -1]
        active = active[~hit]
    return low, high, gap_low, gap_high
