"""How deep the body passes into the car before the head strikes: the model's own limit.

The single-segment model tests only the head against the car. The rest of the body's
centreline, the segment from the feet to the head centre, can pass into the car first.
`body_penetration` measures how deep it goes: the largest depth of any point of that
segment inside the car at any time from the primary impact to the head contact, the depth
of a point being its distance to the nearest point of the car's boundary (normal to the
car's surface).

The car is the solid below the secant line behind P0 (bounded in front by the face below
P0), or below a car profile with the vertical rays down from its two ends (as
`ProfileSurface`), and above the ground, pitched by the dive's Δα about P0. Its boundary
is a set of straight pieces: segments, two rays and the ground line. The body's pose at
rotation θ = ωt is that of the closed form (docs/model.md, free flight): the c.g. at
(X_G, Y_G) and the point at distance s from it along the body at
(X_G + s sinθ, Y_G + s cosθ), s from −(h + d_b) (the feet) to d_c (the head centre).

At one θ the body is a straight segment, and the distance of its point s to one straight
piece of the boundary is a convex function of s (the distance to a convex set), linear
where the nearest point lies inside the piece. The depth is the least of them, so along
the body it is largest at an end of the body or where two of them are equal: where the
body crosses the bisector of two pieces' lines (a linear equation in s) or, at a reflex
corner of the car (the base of a windscreen), the parabola between a line and the corner
(a quadratic). These few candidates give the deepest point along the body exactly.

Over time, on the secant line, `_line_search` finds the deepest pose by a branch and bound
on cells of θ, every row in lock-step, proven to within CERTAIN. On a profile the depth is
taken on a grid of TIME_STEPS poses (`_coarse`), for the rows whose grid maximum could be
inside the car. On every car tried the body is deepest at an end of the flight: it starts
touching the car's front at the primary impact and leaves it, then goes ever deeper until
the head strikes. Where the grid's best poses all lie at the ends, and the exact depth is
no deeper END_STEP of travel into the flight than at each end, the depth is that at the end
(`_at_the_ends`, exact along the body against the whole boundary). The other rows are
refined by a golden-section search in θ about the best poses, which uses the NEAREST pieces
of the boundary to the grid's deepest point and, where the car turns back on itself, its
nearest REFLEX corners, within the ball about that point in which no other piece can be
nearer; at the θ found, the deepest point along the body is taken against the whole
boundary (`_deepest_whole`), and its depth recomputed there. Both routes take the depth to
be unimodal over the grid cells either side of a best pose: not proven, but checked against
the integrated flight and against a dense sweep of poses (tests/model/test_penetration.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .collision import Collision
from .equations import G
from .profile_contact import ProfileSurface

WARNING_DEPTH = 0.02
"""Body penetration [m] above which the results carry a warning."""
HIP_JOINT = 0.530
"""Height of the hip joint over stature (Winter, Biomechanics and Motor Control of Human
Movement, 4th ed., 2009, fig. 4.1, after Drillis & Contini 1966)."""
HIP_BAND = 0.08
"""Half-height of the band of the body called the hip, about HIP_JOINT, over stature."""
BODY_PARTS = ("legs", "hip", "torso")
"""Parts of the body's centreline named in the warning, from the feet up: legs below the
hip band, hip within it, torso above it (up to the head centre)."""
TIME_STEPS, REFINE_TIME_STEPS = 12, 24
"""Poses of the grid in θ on a profile, from the primary impact to the head contact: of the
grid that finds the rows deepest at an end of the flight, and of the finer one the other
rows' golden-section search starts from."""
LINE_POSES = 10
"""Poses of the evenly spaced grid in θ on the secant line."""
END_POSES, END_RATIO = 4, 0.1
"""Poses the secant line's grid adds towards the head contact θ_hc, where the body is
usually deepest: at θ_hc − Δθ END_RATIO^j, j = 1 … END_POSES (Δθ the grid's spacing)."""
CERTAIN = 1e-9
"""On the secant line, the depth found is proven within this [m] of the largest."""
BISECTIONS = 60
"""Most halvings of a cell of θ in the secant line's search (by then far below a ulp of
θ: none is left before, in practice)."""
OPEN_CELLS = 32
"""Most cells of θ one row keeps halving at once on the secant line, those of the highest
bounds: where the depth is nearly the deepest over a stretch of θ, the bounds drop every
cell only once they are very narrow, so many that the search would run out of memory."""
BODY_STEPS, REFINE_BODY_STEPS = 8, 14
"""Points along the body of the two grids on a profile (on the secant line the grid takes
the deepest point along the body exactly)."""
CHUNK = 2**17
"""Numbers per array the profile's grid (`_coarse`) works on at once: arrays of a few MB
cost twice as much per number as arrays that stay in the processor's caches."""
BODY_INTERVALS = 16
"""Intervals along the body of the exact search against a profile's whole boundary."""
END_STEP = CERTAIN
"""On a profile, the body moves at most this far [m] between each end of the flight and
the pose `_at_the_ends` compares it with."""
GOLDEN_STEPS = 30
"""Golden-section steps in θ about the best grid pose on a profile: the bracket shrinks
by 0.618 each."""
PROFILE_STARTS = 3
"""On a profile, how many of the grid's best poses are refined (the deepest kept)."""
NEAREST, REFLEX = 4, 1
"""Pieces of a profile's boundary, and reflex corners, the refinement works with."""
TOUCH = 1e-9
"""Depths below this [m] are taken as 0: the head centre itself is on the car at the head
contact, and rounding puts it a few ulp inside."""
_FAR = 50.0
"""Length [m] of the pieces standing for the rays and the ground: far beyond any body."""
_INV_PHI = (math.sqrt(5.0) - 1.0) / 2.0
_POSE_KEYS = ("cg_offset", "h", "feet", "head", "pitch", "bonnet_height")
"""The coefficients of `flight_rows` the body's pose at θ = 0 depends on."""
_FIRST_LAST = (slice(0, PROFILE_STARTS), slice(-PROFILE_STARTS, None))
"""The grid's first and last PROFILE_STARTS poses (`_at_the_ends`)."""
_FROM_THE_ENDS = tuple(
    (
        slice(first, first + step * PROFILE_STARTS, step),
        slice(first, first + step * (PROFILE_STARTS + 1), step),
    )
    for first, step in ((0, 1), (-1, -1))
)
"""The grid's first and last PROFILE_STARTS poses from each end inwards, and the same with
one more pose (`_at_the_ends`)."""


@dataclass(frozen=True)
class Penetration:
    """The deepest point of the body inside the car, per speed (or batch row).

    depth [m]: 0 where the body stays outside, NaN where there is no head contact;
    time [s] after the primary impact and height [m] above the feet along the body of the
    deepest point (NaN where the depth is 0 or NaN).
    """

    depth: np.ndarray
    time: np.ndarray
    height: np.ndarray


def flight_rows(c: Collision, speeds) -> dict[str, np.ndarray]:
    """Coefficients of the body's flight and of the car for each speed (or batch row)."""
    speeds = np.asarray(speeds, float)
    omega = c.omega_per_speed * speeds
    values = {
        "omega": omega,
        "h": c.h,
        "cg_offset": c.cg_offset,
        "lift_arm": c.lift_arm,
        "pull": 0.5 * c.braking / omega**2,
        "fall": 0.5 * G / omega**2,
        "feet": -(c.h + c.bonnet_height),
        "head": c.head_arm,
        "alpha": c.alpha,
        "pitch": c.pitch,
        "bonnet_height": c.bonnet_height,
    }
    return {name: np.broadcast_to(value, speeds.shape) for name, value in values.items()}


def _take(rows: dict, chosen) -> dict:
    return {name: value[chosen] for name, value in rows.items()}


def _column(rows: dict) -> dict:
    """The rows' coefficients as a column, to broadcast against (rows, poses) arrays."""
    return {name: value[:, None] for name, value in rows.items()}


def body_point(rows: dict, theta, s):
    """(X, Y) [m], car frame after the dive, of the point at distance s [m] from the c.g.
    along the body (towards the head) at rotation θ [rad]."""
    x = -rows["cg_offset"] + rows["h"] * theta - rows["pull"] * theta**2 + s * np.sin(theta)
    y = rows["h"] + rows["lift_arm"] * theta - rows["fall"] * theta**2 + s * np.cos(theta)
    return x, y


def _undived(rows: dict, x, y):
    """(x, y) of the car frame after the dive turned by −Δα into the car's own frame."""
    cos, sin = np.cos(rows["pitch"]), np.sin(rows["pitch"])
    return x * cos + y * sin, y * cos - x * sin


def car_depth(rows: dict, surface: ProfileSurface | None, x, y):
    """Depth [m] of points (x, y) (car frame after the dive) inside the car: the distance
    to the car's boundary inside it, negative outside (on the secant line, outside, not the
    distance). `rows` from `flight_rows`, shaped to broadcast with x and y."""
    ground = y + rows["bonnet_height"]
    px, py = _undived(rows, x, y)
    if surface is None:
        nominal = rows["alpha"] - rows["pitch"]
        line = px * np.sin(nominal) - py * np.cos(nominal)
        return np.minimum(np.minimum(px, line), ground)
    v = surface.profile.relative_points()
    start_x, start_y = v[:-1, 0], v[:-1, 1]
    step_x, step_y = np.diff(v[:, 0]), np.diff(v[:, 1])
    rel_x, rel_y = px[..., None] - start_x, py[..., None] - start_y
    # inside: below the upper envelope, the highest segment over x (vertical ones aside)
    upright = step_x == 0
    with np.errstate(divide="ignore", invalid="ignore"):
        slope = np.where(upright, 0.0, step_y / step_x)
    covers = ~upright & (rel_x * (rel_x - step_x) <= 0)
    inside = np.any(covers & (rel_y < rel_x * slope), axis=-1) & (ground > 0)
    fraction = np.clip((rel_x * step_x + rel_y * step_y) / (step_x**2 + step_y**2), 0.0, 1.0)
    gap_x, gap_y = rel_x - fraction * step_x, rel_y - fraction * step_y
    distance = np.sqrt((gap_x * gap_x + gap_y * gap_y).min(-1))
    distance = np.minimum(distance, np.abs(ground))
    for end_x, end_y in (v[0], v[-1]):  # the rays straight down from the two ends
        distance = np.minimum(distance, np.hypot(px - end_x, np.maximum(py - end_y, 0.0)))
    return np.where(inside, distance, -distance)


def _pieces(rows: dict, surface: ProfileSurface | None):
    """The boundary's straight pieces in the car's own frame (before the dive), as start
    points and steps (rows, pieces, 2) [m], each traversed with the car on its right: the
    ray up the front to the outline's first point, the outline (the secant line out to
    _FAR behind P0, or the profile), the ray down from its last point and the ground back to
    the front; and the reflex corners (corners, 2) [m], where the car's inside meets two
    pieces at more than 180°."""
    n = rows["pitch"].shape[0]
    if surface is None:
        nominal = rows["alpha"] - rows["pitch"]
        far = _FAR * np.stack([np.cos(nominal), np.sin(nominal)], -1)
        outline = np.stack([np.zeros((n, 2)), far], 1)
    else:
        outline = np.broadcast_to(
            surface.profile.relative_points(), (n, *surface.profile.points.shape)
        )
    sin, cos = np.sin(rows["pitch"])[:, None], np.cos(rows["pitch"])[:, None]
    ends = outline[:, [0, -1]]
    # the ground Y = −d_b of the dived car, in its own frame: x sinΔα + y cosΔα = −d_b
    feet = np.stack(
        [ends[..., 0], -(rows["bonnet_height"][:, None] + sin * ends[..., 0]) / cos], -1
    )
    starts = np.concatenate([feet[:, :1], outline[:, :-1], outline[:, -1:], feet[:, 1:]], 1)
    steps = np.concatenate(
        [
            outline[:, :1] - feet[:, :1],
            np.diff(outline, axis=1),
            feet[:, 1:] - outline[:, -1:],
            feet[:, :1] - feet[:, 1:],
        ],
        1,
    )
    if surface is None:
        return starts, steps, np.empty((0, 2))
    turning = steps[0, :-2]  # the pieces that end at an outline point, and the next ones
    following = steps[0, 1:-1]
    turn = turning[:, 0] * following[:, 1] - turning[:, 1] * following[:, 0]
    return starts, steps, outline[0][turn > 0]  # a left turn with the car on the right


def _distances(point, starts, steps, corners):
    """Distance [m] of points (..., 2) to each piece (..., pieces) and corner, and whether
    each nearest point lies inside its piece (not at an end). (In components: numpy sums
    over an axis of two slowly.)"""
    x, y = point[..., None, 0], point[..., None, 1]
    step_x, step_y = steps[..., 0], steps[..., 1]
    rel_x, rel_y = x - starts[..., 0], y - starts[..., 1]
    raw = (rel_x * step_x + rel_y * step_y) / (step_x * step_x + step_y * step_y)
    fraction = np.clip(raw, 0.0, 1.0)
    to_piece = np.hypot(rel_x - fraction * step_x, rel_y - fraction * step_y)
    side = rel_x * step_y - rel_y * step_x  # > 0: the car's side
    inside = (raw > 0) & (raw < 1) & (side > 0)
    if corners.shape[-2] == 0:
        return to_piece, inside
    to_corner = np.hypot(x - corners[..., 0], y - corners[..., 1])
    distance = np.concatenate([to_piece, to_corner], -1)
    inside = np.concatenate([inside, np.ones(to_corner.shape, bool)], -1)
    return distance, inside


def _signed_depth(point, starts, steps, corners):
    """Depth [m] of points (..., 2) inside the car bounded by these pieces and corners (own
    frame), negative outside: the distance to the nearest, inside when the nearest point is
    within a piece on the car's side or a reflex corner (convex corners face outwards)."""
    return _signed(*_distances(point, starts, steps, corners))


def _signed(distance, inside):
    """`_signed_depth` from the distances to each piece and corner and their inside flags."""
    nearest = distance.min(-1)
    tied = distance <= nearest[..., None] * (1.0 + 1e-12) + 1e-15
    return np.where(np.any(tied & inside, -1), nearest, -nearest)


def _candidates(a, u, starts, steps, corners, low, high):
    """The points s [m] along the body (a + s u, unit u; own frame) where its depth can be
    largest: the ends `low`, `high`, and where two of the pieces' lines, or a line and a
    corner, or two corners, are at the same distance; clipped to [low, high]."""
    length = np.hypot(steps[..., 0], steps[..., 1])
    normal = np.stack([steps[..., 1], -steps[..., 0]], -1) / length[..., None]
    rel = a[..., None, :] - starts
    alpha = (rel * normal).sum(-1)  # signed distance to each line, α + β s
    beta = (u[..., None, :] * normal).sum(-1)
    i, j = np.triu_indices(alpha.shape[-1], 1)
    span = np.maximum(np.abs(low), np.abs(high))[..., None]
    found = [_crossing(alpha[..., j] - alpha[..., i], beta[..., i] - beta[..., j], span)]
    with np.errstate(divide="ignore", invalid="ignore"):
        if corners.shape[-2]:
            w = a[..., None, :] - corners  # (..., corners, 2)
            uw = (u[..., None, :] * w).sum(-1)
            ww = (w**2).sum(-1)
            al, be = alpha[..., :, None], beta[..., :, None]
            quad, half, const = 1.0 - be**2, uw[..., None, :] - al * be, ww[..., None, :] - al**2
            root = np.sqrt(half**2 - quad * const)
            found += [
                ((-half + root) / quad).reshape(*alpha.shape[:-1], -1),
                ((-half - root) / quad).reshape(*alpha.shape[:-1], -1),
            ]
            k, m = np.triu_indices(corners.shape[-2], 1)
            found.append(_crossing(ww[..., m] - ww[..., k], 2.0 * (uw[..., k] - uw[..., m]), span))
    s = np.concatenate([low[..., None], high[..., None], *found], -1)
    s = np.where(np.isfinite(s), s, low[..., None])
    return np.clip(s, low[..., None], high[..., None])


def _crossing(numerator, denominator, span):
    """numerator / denominator where it lies within ±span [m], NaN elsewhere (beyond the
    body's ends, to which the candidates are clipped anyway): never an overflow, as when
    the body's direction is turned by a subnormal dive angle and two nearly parallel lines
    differ by a subnormal slope."""
    numerator, denominator, span = np.broadcast_arrays(numerator, denominator, span)
    out = np.full(numerator.shape, np.nan)
    np.divide(numerator, denominator, out=out, where=np.abs(numerator) < np.abs(denominator) * span)
    return out


def _deepest_along(rows: dict, theta, starts, steps, corners, ball=None):
    """(s [m], depth [m]) of the deepest point along the body at θ [rad] (rows, poses),
    against these pieces and corners (rows, 1, k, 2); within `ball` (centre (rows, 1, 2),
    radius (rows, 1)) of the car's own frame when given (depth −∞ where the body misses it)."""
    x0, y0 = body_point(rows, theta, 0.0)
    a = np.stack(_undived(rows, x0, y0), -1)
    turned = theta + rows["pitch"]  # the body direction (sinθ, cosθ) turned by −Δα
    u = np.stack([np.sin(turned), np.cos(turned)], -1)
    low, high = np.broadcast_arrays(rows["feet"], rows["head"], theta)[:2]
    if ball is not None:
        centre, radius = ball
        middle = ((centre - a) * u).sum(-1)
        off2 = ((centre - a) ** 2).sum(-1) - middle**2
        half = np.sqrt(np.maximum(radius**2 - off2, 0.0))
        missed = off2 >= radius**2
        low, high = np.maximum(low, middle - half), np.minimum(high, middle + half)
        missed |= low > high
        high = np.maximum(low, high)
    s, depth = _best_candidate(a, u, starts, steps, corners, low, high)
    if ball is not None:
        depth = np.where(missed, -np.inf, depth)
    return s, depth


def _best_candidate(a, u, starts, steps, corners, low, high):
    """(s, depth) of the deepest of `_candidates` on the body a + s u, s in [low, high],
    against these pieces and corners (the candidates' axis next to the pieces' axis)."""
    s = _candidates(a, u, starts, steps, corners, low, high)
    points = a[..., None, :] + s[..., None] * u[..., None, :]
    depth = _signed_depth(
        points, starts[..., None, :, :], steps[..., None, :, :], corners[..., None, :, :]
    )
    best = depth.argmax(-1)[..., None]
    return np.take_along_axis(s, best, -1)[..., 0], np.take_along_axis(depth, best, -1)[..., 0]


def _deepest_whole(rows: dict, surface: ProfileSurface, theta):
    """(s [m], depth [m]) of the deepest point along the body at θ [rad] (rows,) against
    the whole boundary of a profile, exactly where the body is inside the car (where it is
    outside, a depth ≤ 0 at one of the points the body is cut at).

    The body is cut into BODY_INTERVALS equal intervals. The distance to a piece or a
    corner is convex along the body and changes by at most 1 per metre along it, so on an
    interval the nearest distance is at most the least over pieces and corners of the
    larger of its two end values, the depth at most the mean of its end values plus half
    the interval (U the lesser of the two), and the distance to any one piece or corner at
    least the mean of its end values less half the interval. Only intervals whose U exceeds
    the depth already found at the ends of the intervals (and 0) can hold a deeper point;
    in those, the pieces and corners whose lower bound reaches U are the only ones that can
    be nearest: the NEAREST lowest pieces and REFLEX lowest corners when the next ones are
    above U (proven per interval, else all of them), and `_candidates` among those give the
    deepest point of the interval exactly.
    """
    starts, steps, corners = _pieces(rows, surface)
    a = np.stack(_undived(rows, *body_point(rows, theta, 0.0)), -1)
    turned = theta + rows["pitch"]  # the body direction (sinθ, cosθ) turned by −Δα
    u = np.stack([np.sin(turned), np.cos(turned)], -1)
    ends = rows["feet"][:, None] + np.outer(
        rows["head"] - rows["feet"], np.linspace(0.0, 1.0, BODY_INTERVALS + 1)
    )
    distance, inside = _distances(
        a[:, None, :] + ends[..., None] * u[:, None, :], starts[:, None], steps[:, None], corners
    )
    at_ends = _signed(distance, inside)
    best = at_ends.argmax(-1)
    row_index = np.arange(theta.shape[0])
    s, depth = ends[row_index, best], at_ends[row_index, best]
    half = 0.5 * (ends[:, 1] - ends[:, 0])[:, None]
    # the signed depth changes by at most 1 per metre too: at most its ends' mean + half
    upper = np.minimum(
        np.maximum(distance[:, :-1], distance[:, 1:]).min(-1),
        0.5 * (at_ends[:, :-1] + at_ends[:, 1:]) + half,
    )
    lower = 0.5 * (distance[:, :-1] + distance[:, 1:]) - half[..., None]
    row, interval = np.nonzero(upper > np.maximum(depth, 0.0)[:, None])
    if row.size == 0:
        return s, depth
    bound, lower = upper[row, interval], lower[row, interval]
    pieces = starts.shape[1]
    near_piece, proven = _lowest(lower[:, :pieces], NEAREST, bound)
    near_corner, corner_proven = _lowest(lower[:, pieces:], REFLEX, bound)
    proven &= corner_proven
    found_s, found = np.empty(row.size), np.empty(row.size)
    for chosen in (proven, ~proven):  # the proven intervals with their few, the rest with all
        if not chosen.any():
            continue
        which = row[chosen]
        if chosen is proven:
            local_starts = starts[which[:, None], near_piece[chosen]]
            local_steps = steps[which[:, None], near_piece[chosen]]
            local_corners = corners[near_corner[chosen]]
        else:
            local_starts, local_steps = starts[which], steps[which]
            local_corners = np.broadcast_to(corners, (which.size, *corners.shape))
        found_s[chosen], found[chosen] = _best_candidate(
            a[which],
            u[which],
            local_starts,
            local_steps,
            local_corners,
            ends[which, interval[chosen]],
            ends[which, interval[chosen] + 1],
        )
    deepest = depth.copy()
    np.maximum.at(deepest, row, found)
    better = found > depth[row]
    winner = better & (found == deepest[row])
    s[row[winner]] = found_s[winner]
    return s, deepest


def _lowest(lower, count, bound):
    """Indices of the `count` lowest of `lower` (items, elements) per item, and whether
    every other element's lower bound is above `bound` (items,)."""
    if lower.shape[-1] <= count:
        return np.broadcast_to(np.arange(lower.shape[-1]), lower.shape), np.ones(len(lower), bool)
    order = np.argsort(lower, axis=-1)
    rest = np.take_along_axis(lower, order[:, count : count + 1], -1)[:, 0]
    return order[:, :count], rest > bound


def _line_terms(rows: dict, theta):
    """Offsets and slopes (3, ...) in s [m] of the three linear functions of the point s
    along the body at θ [rad] whose least is its depth inside the car on the secant line:
    the front face below P0, pitched with the car (X cosΔα + Y sinΔα), the secant line
    (X sinα − Y cosα) and the ground (Y + d_b)."""
    x0, y0 = body_point(rows, theta, 0.0)
    sin_t, cos_t = np.sin(theta), np.cos(theta)
    sin_a, cos_a = np.sin(rows["alpha"]), np.cos(rows["alpha"])
    cos_p, sin_p = np.cos(rows["pitch"]), np.sin(rows["pitch"])
    offsets = (x0 * cos_p + y0 * sin_p, x0 * sin_a - y0 * cos_a, y0 + rows["bonnet_height"])
    slopes = (sin_t * cos_p + cos_t * sin_p, sin_t * sin_a - cos_t * cos_a, cos_t)
    return np.stack(np.broadcast_arrays(*offsets)), np.stack(np.broadcast_arrays(*slopes))


def _crossings(offsets, slopes, low, high, pairs=None):
    """The ends `low`, `high` and the points s where two of the lines offsets + slopes s
    (lines first) cross, each pair of `pairs` (index arrays; every pair when None), clipped
    to [low, high]; (2 + pairs, ...). Parallel lines give an end (no crossing, nor an
    overflow warning)."""
    i, j = np.triu_indices(offsets.shape[0], 1) if pairs is None else pairs
    with np.errstate(all="ignore"):
        cross = (offsets[j] - offsets[i]) / (slopes[i] - slopes[j])
    low, high = np.broadcast_arrays(low, high, cross[0])[:2]
    return np.concatenate([low[None], high[None], np.fmax(np.fmin(cross, high), low)])


_OTHERS = tuple(
    np.array(pair)
    for pair in zip(
        *((i, j) for i in range(6) for j in range(i + 1, 6) if i % 3 != j % 3), strict=True
    )
)
"""Pairs of the six lines of `_cell_bound` (three functions at two poses) that belong to
different functions."""


def _line_best(offsets, slopes, low, high):
    """(s, value) of the largest over s in [low, high] of the least of the lines
    offsets + slopes s (lines first): a piecewise linear, concave function, largest at an
    end or where two lines cross."""
    s = _crossings(offsets, slopes, low, high)
    values = (offsets[:, None] + slopes[:, None] * s).min(0)
    pick = values.argmax(0)[None]
    return np.take_along_axis(s, pick, 0)[0], np.take_along_axis(values, pick, 0)[0]


def _deepest_along_line(rows: dict, theta):
    """`_deepest_along` on the secant line: the car is convex there, so the depth inside it
    is the least of three functions linear in s (`_line_terms`) and its largest along the
    body is at an end of it or where two of them are equal."""
    low, high = np.broadcast_arrays(rows["feet"], rows["head"], theta)[:2]
    return _line_best(*_line_terms(rows, theta), low, high)


def _cell_bound(start, stop, low, high, bend):
    """Upper bound [m] on the depth on the secant line over the poses θ in a cell [a, b],
    from the three functions' terms at a and at b (`_line_terms`, (3, cells) each).

    For each point s, each function f_i(θ, s) is smooth in θ with |∂²f_i/∂θ²| ≤ `bend`, so
    over the cell it is at most the larger of its two end values plus bend (b − a)² / 8
    (included in `bend` here), and the depth at most the least over i of those: the largest
    over s of a least of three convex functions (each the larger of two lines), at an end
    or where lines of two different functions cross.
    """
    offsets, slopes = (np.concatenate([a, b]) for a, b in zip(start, stop, strict=True))
    s = _crossings(offsets, slopes, low, high, _OTHERS)
    at = [
        np.maximum(offsets[i] + slopes[i] * s, offsets[i + 3] + slopes[i + 3] * s) for i in range(3)
    ]
    return np.minimum(np.minimum(at[0], at[1]), at[2]).max(0) + bend


def _speed(rows: dict, theta, row):
    """Speed [m/rad] of the c.g. at θ [rad] in rows `row`: |d(X_G, Y_G)/dθ|, convex in θ."""
    return np.hypot(
        rows["h"][row] - 2.0 * rows["pull"][row] * theta,
        rows["lift_arm"][row] - 2.0 * rows["fall"][row] * theta,
    )


def _line_search(rows: dict, end):
    """(depth [m], θ [rad], s [m]) of the deepest point of the body inside the car over
    θ in [0, end] on the secant line, per row, proven to within CERTAIN: a branch and bound
    on cells of θ, all rows in lock-step.

    The depth is first taken (exactly along the body) at LINE_POSES poses and at END_POSES
    more crowded towards the head contact. A cell of θ is dropped when a bound on its depth
    is no more than the deepest found (or 0) plus CERTAIN: the Lipschitz bound (a point of
    the body moves at most `_travel` per radian and the depth changes by at most as much,
    so within a cell the depth is at most the mean of its ends' plus travel × half the
    width) and the bound of `_cell_bound`. The cells left are halved, their middles
    evaluated, and so on, at most BISECTIONS times. The proof holds unless a row has more
    than OPEN_CELLS cells left at once (a depth nearly the deepest over a stretch of θ):
    then only those of the highest bounds are halved, and the deepest is found as by a
    search, not proven.
    """
    column = _column(rows)
    fraction = np.sort(
        np.concatenate(
            [
                np.linspace(0.0, 1.0, LINE_POSES),
                1.0 - END_RATIO ** np.arange(1, END_POSES + 1) / (LINE_POSES - 1),
            ]
        )
    )
    theta = end[:, None] * fraction
    terms = _line_terms(column, theta)
    along, value = _line_best(*terms, column["feet"], column["head"])
    index = np.arange(end.size)
    pick = value.argmax(1)
    best, at_theta, at_s = value[index, pick], theta[index, pick], along[index, pick]
    reach = np.maximum(-rows["feet"], rows["head"])
    bend = 2.0 * np.hypot(rows["pull"], rows["fall"]) + reach
    # the cells: each row's, between neighbouring poses
    row = np.repeat(index, fraction.size - 1)
    low, high = theta[:, :-1].ravel(), theta[:, 1:].ravel()
    low_value, high_value = value[:, :-1].ravel(), value[:, 1:].ravel()
    low_terms = [part[:, :, :-1].reshape(3, -1) for part in terms]
    high_terms = [part[:, :, 1:].reshape(3, -1) for part in terms]
    for _ in range(BISECTIONS):
        width = high - low
        floor = np.maximum(best, 0.0)[row] + CERTAIN
        travel = np.maximum(_speed(rows, low, row), _speed(rows, high, row)) + reach[row]
        open_ = 0.5 * (low_value + high_value + travel * width) > floor
        bound = np.full(row.size, -np.inf)
        bound[open_] = _cell_bound(
            [part[:, open_] for part in low_terms],
            [part[:, open_] for part in high_terms],
            rows["feet"][row[open_]],
            rows["head"][row[open_]],
            bend[row[open_]] * width[open_] ** 2 / 8.0,
        )
        open_ = bound > floor
        if not open_.any():
            break
        if np.bincount(row[open_]).max() > OPEN_CELLS:  # a maximum flat over a stretch of θ
            order = np.lexsort((-bound, row))
            rank = np.empty(row.size, int)
            rank[order] = np.arange(row.size) - np.searchsorted(row[order], row[order])
            open_ &= rank < OPEN_CELLS
        row, low, high = row[open_], low[open_], high[open_]
        low_value, high_value = low_value[open_], high_value[open_]
        low_terms = [part[:, open_] for part in low_terms]
        high_terms = [part[:, open_] for part in high_terms]
        middle = 0.5 * (low + high)
        near = _take(rows, row)
        middle_terms = _line_terms(near, middle)
        middle_s, middle_value = _line_best(*middle_terms, near["feet"], near["head"])
        deeper = best.copy()
        np.maximum.at(deeper, row, middle_value)
        won = (middle_value > best[row]) & (middle_value == deeper[row])
        at_theta[row[won]], at_s[row[won]] = middle[won], middle_s[won]
        best = deeper
        row = np.concatenate([row, row])
        low, high = np.concatenate([low, middle]), np.concatenate([middle, high])
        low_value = np.concatenate([low_value, middle_value])
        high_value = np.concatenate([middle_value, high_value])
        low_terms = [
            np.concatenate([a, m], 1) for a, m in zip(low_terms, middle_terms, strict=True)
        ]
        high_terms = [
            np.concatenate([m, b], 1) for m, b in zip(middle_terms, high_terms, strict=True)
        ]
    inside = best > TOUCH
    return np.where(inside, best, 0.0), at_theta, at_s


def _coarse(rows: dict, surface, end, poses=TIME_STEPS, points=BODY_STEPS):
    """Depth on a profile on the grid of `poses` poses (rows, poses), over `points` points
    along the body, with the deepest point's s [m]; in parts of about CHUNK numbers per
    array (rows × poses × points × segments)."""
    theta = end[:, None] * np.linspace(0.0, 1.0, poses)
    fraction = np.linspace(0.0, 1.0, points)
    body = rows["feet"][:, None] + (rows["head"] - rows["feet"])[:, None] * fraction
    s, values = np.empty(theta.shape), np.empty(theta.shape)
    per_row = poses * points * len(surface.profile.points)
    for part in np.array_split(np.arange(end.size), max(1, end.size * per_row // CHUNK)):
        near = {k: v[part, None, None] for k, v in rows.items()}
        x, y = body_point(near, theta[part, :, None], body[part, None])
        depth = car_depth(near, surface, x, y)
        index = depth.argmax(-1)
        s[part] = np.take_along_axis(body[part, None, :], index[..., None], -1)[..., 0]
        values[part] = np.take_along_axis(depth, index[..., None], -1)[..., 0]
    return theta, s, values


def _travel(rows: dict, end):
    """Bound on how fast [m/rad] any point of the body moves as θ runs over [0, end]."""
    return (
        np.abs(rows["h"])
        + np.abs(rows["lift_arm"])
        + 2.0 * (rows["pull"] + rows["fall"]) * end
        + np.maximum(-rows["feet"], rows["head"])
    )


def _local(rows: dict, surface: ProfileSurface, theta, s, depth):
    """The NEAREST pieces and REFLEX corners of the boundary to the body's
    point s at θ (whose depth is `depth`), and the ball about it within which none of the
    others can be nearer: (starts, steps, corners, (centre, radius)), in the car's own
    frame, one row each."""
    starts, steps, corners = _pieces(rows, surface)
    point = np.stack(_undived(rows, *body_point(rows, theta, s)), -1)
    to_piece, _ = _distances(point, starts, steps, np.empty((0, 2)))
    order = np.argsort(to_piece, axis=-1)
    near = order[:, :NEAREST]
    if order.shape[-1] > NEAREST:
        rest = np.take_along_axis(to_piece, order[:, NEAREST : NEAREST + 1], -1)[:, 0]
    else:  # a boundary of NEAREST pieces or fewer: all are local, none other can be nearer
        rest = np.full(point.shape[0], np.inf)
    rows_index = np.arange(point.shape[0])[:, None]
    local_starts, local_steps = starts[rows_index, near], steps[rows_index, near]
    if corners.shape[0] > REFLEX:
        to_corner = np.hypot(*(point[:, None, :] - corners).transpose(2, 0, 1))
        corner_order = np.argsort(to_corner, axis=-1)
        rest = np.minimum(rest, to_corner[rows_index[:, 0], corner_order[:, REFLEX]])
        local_corners = corners[corner_order[:, :REFLEX]][:, None]
    else:
        local_corners = np.broadcast_to(corners, (point.shape[0], 1, *corners.shape))
    # a point within r of this one is within |depth| + r of its nearest piece, and at least
    # rest − r from every other piece: r = (rest − |depth|) / 2 keeps the nearest local
    radius = np.maximum(0.5 * (rest - np.abs(depth)), 0.0)
    return (
        local_starts[:, None],
        local_steps[:, None],
        local_corners,
        (point[:, None], radius[:, None]),
    )


def _golden_max(value, low, high, steps):
    """Maximiser and maximum of value(x) over [low, high], per row (arrays), by `steps`
    steps of a golden-section search, taking the bracket's ends too; value unimodal in each
    bracket."""
    a, b = low, high
    x1, x2 = b - _INV_PHI * (b - a), a + _INV_PHI * (b - a)
    f1, f2 = value(x1), value(x2)
    for _ in range(steps):
        right = f2 > f1  # the maximum lies in [x1, b]
        a, b = np.where(right, x1, a), np.where(right, b, x2)
        x1, x2 = (
            np.where(right, x2, b - _INV_PHI * (b - a)),
            np.where(right, a + _INV_PHI * (b - a), x1),
        )
        probe = value(np.where(right, x2, x1))
        f1, f2 = np.where(right, f2, probe), np.where(right, probe, f1)
    candidates = np.stack([np.where(f1 >= f2, x1, x2), low, high])
    values = np.stack([np.maximum(f1, f2), value(low), value(high)])
    pick = values.argmax(axis=0)
    columns = np.arange(low.size)
    return candidates[pick, columns], values[pick, columns]


def _refine(near: dict, surface, grid, grid_s, values, pick, d_theta, end):
    """(depth, θ, s) of the deepest point found on a profile by a golden-section search in θ
    over the grid cells either side of the pose `pick` of each row; depth 0 where it is
    outside."""
    rows_index = np.arange(pick.size)
    theta0, s0 = grid[rows_index, pick], grid_s[rows_index, pick]
    local = _local(near, surface, theta0, s0, values[rows_index, pick])
    column = _column(near)

    def deepest_at(theta):
        return _deepest_along(column, theta[:, None], *local)[1][:, 0]

    low = np.maximum(0.0, theta0 - d_theta)
    high = np.minimum(end, theta0 + d_theta)
    theta, _ = _golden_max(deepest_at, low, high, GOLDEN_STEPS)
    # the deepest point along the body at that θ, against every piece and corner
    s, _ = _deepest_whole(near, surface, theta)
    # the depth found, against the whole boundary
    value = car_depth(near, surface, *body_point(near, theta, s))
    return np.where(value > TOUCH, value, 0.0), theta, s


def body_penetration(
    c: Collision, speeds, theta_hc, surface: ProfileSurface | None = None
) -> Penetration:
    """The deepest point of the body's centreline inside the car between the primary impact
    and the head contact at θ_hc [rad], for each speed [m/s] (or batch row); see the
    module text. theta_hc: NaN where there is no head contact (the depth is then NaN)."""
    speeds, theta_hc = np.asarray(speeds, float), np.asarray(theta_hc, float)
    depth = np.full(speeds.shape, np.nan)
    time, height = np.full(speeds.shape, np.nan), np.full(speeds.shape, np.nan)
    contact = np.nonzero(np.isfinite(theta_hc))[0]
    if contact.size == 0:
        return Penetration(depth, time, height)
    rows = _take(flight_rows(c, speeds), contact)
    end = theta_hc[contact]
    if surface is None:
        deepest, at_theta, at_s = _line_search(rows, end)
    else:
        deepest, at_theta, at_s = _profile_search(rows, surface, end)
    at_theta, at_s = np.where(deepest > 0, at_theta, np.nan), np.where(deepest > 0, at_s, np.nan)
    depth[contact] = deepest
    time[contact] = at_theta / rows["omega"]
    height[contact] = at_s - rows["feet"]
    return Penetration(depth, time, height)


def _profile_search(rows: dict, surface: ProfileSurface, end):
    """(depth [m], θ [rad], s [m]) of the deepest point of the body inside the car over θ in
    [0, end] on a profile, per row, for the rows whose grid maximum (`_coarse`) could be
    inside the car: at an end of the flight where `_at_the_ends` finds the body deepest
    there, else PROFILE_STARTS of the best poses of a finer grid refined by `_refine` (the
    grid along the body can rank the poses wrongly, and the coarse one misses a short
    deepest stretch of the flight, found by the finer one's golden-section search)."""
    grid, grid_s, values = _coarse(rows, surface, end)
    top = values.max(-1)
    # within a grid cell a point of the body moves at most d_θ × travel, and the grid
    # along the body misses at most half a cell
    d_theta = end / (TIME_STEPS - 1)
    slack = d_theta * _travel(rows, end) + 0.5 * (rows["head"] - rows["feet"]) / (BODY_STEPS - 1)
    deepest = np.zeros(end.size)
    at_theta, at_s = np.full(end.size, np.nan), np.full(end.size, np.nan)
    row = np.nonzero(top > -slack)[0]
    if row.size == 0:
        return deepest, at_theta, at_s
    near = _take(rows, row)
    found, theta, s, at_an_end = _at_the_ends(near, surface, end[row], values[row])
    taken = row[at_an_end]
    deepest[taken], at_theta[taken], at_s[taken] = (part[at_an_end] for part in (found, theta, s))
    row = row[~at_an_end]
    if row.size == 0:
        return deepest, at_theta, at_s
    grid, grid_s, values = (np.empty((end.size, REFINE_TIME_STEPS)) for _ in range(3))
    grid[row], grid_s[row], values[row] = _coarse(
        _take(rows, row), surface, end[row], REFINE_TIME_STEPS, REFINE_BODY_STEPS
    )
    d_theta = end / (REFINE_TIME_STEPS - 1)
    order = np.argsort(-values[row], axis=-1)[:, :PROFILE_STARTS]
    each = np.repeat(row, PROFILE_STARTS)
    found, theta, s = (
        part.reshape(row.size, PROFILE_STARTS)
        for part in _refine(
            _take(rows, each),
            surface,
            grid[each],
            grid_s[each],
            values[each],
            order.ravel(),
            d_theta[each],
            end[each],
        )
    )
    index = np.arange(row.size)
    pick = found.argmax(-1)
    deepest[row] = found[index, pick]
    at_theta[row], at_s[row] = theta[index, pick], s[index, pick]
    return deepest, at_theta, at_s


def _at_the_ends(rows: dict, surface: ProfileSurface, end, values):
    """(depth [m], θ [rad], s [m], which) of the deepest point of the body at the two ends
    of the flight, the primary impact θ = 0 and the head contact θ = end, and which rows
    are taken to be deepest at one of them (the body is, on every car tried: it starts
    touching the car's front and leaves it, then enters it ever deeper until the head
    strikes).

    A row is taken when the grid's best PROFILE_STARTS poses (`_coarse`, `values`), those
    `_refine` would start from, all lie among its first or its last PROFILE_STARTS (none
    two or more cells in from an end without the one between, and the grid falling away
    from each end it starts from up to the pose after its furthest best one), and when
    the exact depth along the body (`_deepest_along`) is no deeper END_STEP of travel into
    the flight than at each end the grid starts from. With the depth unimodal over the grid
    cells either side of each of those poses (as `_refine`'s golden-section search takes
    it), it is then largest at that end, to within CERTAIN: across END_STEP of travel it
    changes by at most that. The depth at θ = 0, needed only where the grid starts from it,
    does not depend on the speed: it is found once per body and car.
    """
    starts = PROFILE_STARTS
    best = np.sort(values, axis=-1)[:, -starts][:, None]
    among = values >= best
    which = ~among[:, starts:-starts].any(-1)
    for part, wider in _FROM_THE_ENDS:
        span = among[:, part]
        # a pose two or more cells in from the end is known about only through the one
        # between: it must be a best pose too; and the grid falls away from that end up to
        # the pose after the furthest best one
        furthest = np.where(span.any(-1), starts - 1 - np.argmax(span[:, ::-1], -1), -1)
        falls = np.diff(values[:, wider], axis=-1) <= 0
        needed = np.arange(starts) <= furthest[:, None]
        which &= np.all(~span[:, 2:] | span[:, 1:-1], axis=-1) & np.all(falls | ~needed, -1)
    # each end where the grid starts from it
    checked = [np.nonzero(which & among[:, part].any(-1))[0] for part in _FIRST_LAST]
    s0 = np.full(end.size, np.nan)
    if checked[0].size:
        start = _take(rows, checked[0])
        pose = np.stack([start[name] for name in _POSE_KEYS], -1)
        _, first, inverse = np.unique(pose, axis=0, return_index=True, return_inverse=True)
        at_zero = _deepest_whole(_take(start, first), surface, np.zeros(first.size))[0]
        s0[checked[0]] = at_zero[inverse.ravel()]
    s1 = _deepest_whole(rows, surface, end)[0]
    index = np.concatenate(checked)
    if index.size:  # both ends in one stack of rows
        near = _take(rows, index)
        step = END_STEP / _travel(near, end[index])
        at = np.concatenate([np.zeros(checked[0].size), end[checked[1]]])
        s = np.concatenate([s0[checked[0]], s1[checked[1]]])
        inward = np.where(np.arange(index.size) < checked[0].size, step, -step)
        local = _local(near, surface, at, s, car_depth(near, surface, *body_point(near, at, s)))
        depth = _deepest_along(_column(near), np.stack([at, at + inward], -1), *local)[1]
        which[index[depth[:, 1] > depth[:, 0]]] = False
    at_ends = np.stack([np.zeros(end.size), end])
    along = np.stack([s0, s1])
    with np.errstate(invalid="ignore"):
        found = car_depth(rows, surface, *body_point(rows, at_ends, along))
    found[0, np.isnan(s0)] = -np.inf  # θ = 0, where the grid does not start from it
    pick = found.argmax(0)
    column = np.arange(end.size)
    deepest = found[pick, column]
    return (
        np.where(deepest > TOUCH, deepest, 0.0),
        at_ends[pick, column],
        along[pick, column],
        which,
    )


def penetration_steps(c: Collision, speeds, theta_hc, surface=None, chunks: int = 4):
    """`body_penetration` as a step generator (for a worker thread, dashboard/jobs.py): the
    speeds in `chunks` parts, yielding the share done (0–1) after each; returns the
    `Penetration`, the same as one call over every speed."""
    speeds, theta_hc = np.asarray(speeds, float), np.asarray(theta_hc, float)
    found = [np.full(speeds.shape, np.nan) for _ in range(3)]
    parts = np.array_split(np.arange(speeds.size), chunks)
    for done, part in enumerate(parts, 1):
        deepest = body_penetration(c, speeds[part], theta_hc[part], surface)
        for whole, value in zip(found, (deepest.depth, deepest.time, deepest.height), strict=True):
            whole[part] = value
        yield done / len(parts)
    return Penetration(*found)


def body_part(height, stature) -> np.ndarray:
    """Name from BODY_PARTS of the part of the body at `height` [m] above the feet along it,
    for a pedestrian of `stature` [m]."""
    share = np.asarray(height) / np.asarray(stature)
    index = (share >= HIP_JOINT - HIP_BAND).astype(int) + (share > HIP_JOINT + HIP_BAND)
    return np.asarray(BODY_PARTS)[index]


def pose_depth(c: Collision, speed: float, theta, surface: ProfileSurface | None = None):
    """How deep the body is inside the car in each pose θ [rad] of one flight at `speed`
    [m/s]: the depth [m] of its deepest point along the body, exactly where it is inside
    (≤ 0 when it is outside), against the whole boundary (for drawing each frame;
    `body_penetration` is the search over the whole flight)."""
    theta = np.atleast_1d(np.asarray(theta, float))
    rows = flight_rows(c, np.full(theta.shape, float(speed)))
    if surface is None:
        return _deepest_along_line(rows, theta)[1]
    return _deepest_whole(rows, surface, theta)[1]
