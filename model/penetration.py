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
on cells of θ, every row in lock-step, proven to within CERTAIN. On a profile,
`_profile_search` takes the depth exactly along the body (`_deepest_whole`) at PROFILE_POSES
poses; each grid pose at least as deep as its neighbours brackets a maximum over the cells
either side of it, and a bracket that could hold a deeper point than the grid's deepest (a
point of the body moves no faster than `_travel`) is searched: where it is at an end of the
flight and the depth falls inwards from that end, the end is the deepest (on every car tried
the body is deepest at an end of the flight: it starts touching the car's front at the
primary impact, leaves it, then goes ever deeper until the head strikes); elsewhere by a
golden-section search of the exact depth. Both take the depth unimodal within two cells of
the grid: not proven, but checked against the integrated flight and against a dense sweep
of poses (tests/model/test_penetration.py).
"""

from __future__ import annotations

import functools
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
PROFILE_POSES = 12
"""Poses of the evenly spaced grid in θ on a profile, from the primary impact to the head
contact, at which the depth is taken exactly along the body."""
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
WHOLE_POSES = 1024
"""Most poses `_deepest_whole` works on at once: larger arrays leave the processor's caches
and cost more per number."""
BODY_INTERVALS = 16
"""Intervals along the body of the exact search against a profile's whole boundary."""
END_STEP = CERTAIN
"""On a profile, how far [m] the body moves between an end of the flight and the pose the
end's bracket is probed at (`_profile_search`)."""
GOLDEN_STEPS = 34
"""Golden-section steps in θ over each bracket of a profile's grid: the bracket shrinks by
0.618 each, to under 1e-7 of its width."""
NEAREST, REFLEX = 4, 1
"""Pieces of a profile's boundary, and reflex corners, the exact search along the body
(`_deepest_whole`) first tries on each interval."""
TOUCH = 1e-9
"""Depths below this [m] are taken as 0: the head centre itself is on the car at the head
contact, and rounding puts it a few ulp inside."""
_FAR = 50.0
"""Length [m] of the pieces standing for the rays and the ground: far beyond any body."""
_INV_PHI = (math.sqrt(5.0) - 1.0) / 2.0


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
    the front; and the reflex corners (corners, 6) [m], where the car's inside meets two
    pieces at more than 180°: each corner's point and the steps of the two pieces it joins."""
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
        return starts, steps, np.empty((0, 6))
    turning = steps[0, :-2]  # the pieces that end at an outline point, and the next ones
    following = steps[0, 1:-1]
    turn = turning[:, 0] * following[:, 1] - turning[:, 1] * following[:, 0]
    reflex = turn > 0  # a left turn with the car on the right
    return starts, steps, np.concatenate([outline[0], turning, following], -1)[reflex]


def _distances(point, starts, steps, corners):
    """Distance [m] of points (..., 2) to each piece (..., pieces) and corner, and whether
    each nearest point lies inside its piece (not at an end) on the car's side, or, for a
    corner, on the car's side of both pieces it joins (the side of a reflex corner whose
    points can have it nearest; outside, a point as near an end of a piece as the corner is
    no nearer to it). (In components: numpy sums over an axis of two slowly.)"""
    x, y = point[..., None, 0], point[..., None, 1]
    step_x, step_y = steps[..., 0], steps[..., 1]
    rel_x, rel_y = x - starts[..., 0], y - starts[..., 1]
    # in place where it can be: these are the largest arrays of the search on a profile
    raw = rel_x * step_x
    raw += rel_y * step_y
    raw *= 1.0 / (step_x * step_x + step_y * step_y)
    side = rel_x * step_y  # > 0: the car's side
    side -= rel_y * step_x
    inside = (raw > 0) & (raw < 1) & (side > 0)
    fraction = np.minimum(np.maximum(raw, 0.0, out=raw), 1.0, out=raw)
    rel_x -= fraction * step_x  # the gap to the nearest point of the piece
    rel_y -= fraction * step_y
    rel_x *= rel_x
    rel_y *= rel_y
    rel_x += rel_y
    to_piece = np.sqrt(rel_x, out=rel_x)
    if corners.shape[-2] == 0:
        return to_piece, inside
    rel_x, rel_y = x - corners[..., 0], y - corners[..., 1]
    to_corner = np.sqrt(rel_x * rel_x + rel_y * rel_y)
    within = (rel_x * corners[..., 3] - rel_y * corners[..., 2] > 0) & (
        rel_x * corners[..., 5] - rel_y * corners[..., 4] > 0
    )
    distance = np.concatenate([to_piece, to_corner], -1)
    inside = np.concatenate([inside, within], -1)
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
            w = a[..., None, :] - corners[..., :2]  # (..., corners, 2)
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
    if theta.size > WHOLE_POSES:  # in parts whose arrays stay in the processor's caches
        parts = np.array_split(np.arange(theta.size), -(-theta.size // WHOLE_POSES))
        found = [_deepest_whole(_take(rows, part), surface, theta[part]) for part in parts]
        return tuple(np.concatenate(column) for column in zip(*found, strict=True))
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


def _crossing_at(offsets, slopes, i, j, low, high):
    """Where the lines i and j of offsets + slopes s cross, clipped to [low, high]; parallel
    lines give an end (no crossing, nor an overflow warning)."""
    with np.errstate(all="ignore"):
        cross = (offsets[j] - offsets[i]) / (slopes[i] - slopes[j])
    return np.fmax(np.fmin(cross, high), low)


def _largest(value, candidates):
    """(s, value(s)) of the largest value(s) over the candidates s, the first of equals.
    (One candidate at a time: numpy works on a stack of broadcast arrays slowly.)"""
    best_s, best = candidates[0], value(candidates[0])
    for s in candidates[1:]:
        found = value(s)
        better = found > best
        best, best_s = np.where(better, found, best), np.where(better, s, best_s)
    return best_s, best


def _line_best(offsets, slopes, low, high):
    """(s, value) of the largest over s in [low, high] of the least of the three lines
    offsets + slopes s (lines first): a piecewise linear, concave function, largest at an
    end or where two lines cross."""
    (a0, a1, a2), (b0, b1, b2) = offsets, slopes
    low, high = np.broadcast_arrays(low, high, a0)[:2]
    crossings = [
        _crossing_at(offsets, slopes, i, j, low, high) for i, j in ((0, 1), (0, 2), (1, 2))
    ]
    return _largest(
        lambda s: np.minimum(np.minimum(a0 + b0 * s, a1 + b1 * s), a2 + b2 * s),
        [low, high, *crossings],
    )


def _deepest_along_line(rows: dict, theta):
    """`_deepest_along` on the secant line: the car is convex there, so the depth inside it
    is the least of three functions linear in s (`_line_terms`) and its largest along the
    body is at an end of it or where two of them are equal."""
    low, high = np.broadcast_arrays(rows["feet"], rows["head"], theta)[:2]
    return _line_best(*_line_terms(rows, theta), low, high)


def _cell_bound(start, stop, low, high, bend, functions=(0, 1, 2)):
    """Upper bound [m] on the depth on the secant line over the poses θ in a cell [a, b],
    from the three functions' terms at a and at b (`_line_terms`, (2, 3, cells) each), or
    from those of `functions` only (a looser bound: the least of fewer).

    For each point s, each function f_i(θ, s) is smooth in θ with |∂²f_i/∂θ²| ≤ `bend`, so
    over the cell it is at most the larger of its two end values plus bend (b − a)² / 8
    (included in `bend` here), and the depth at most the least over i of those: the largest
    over s of a least of convex functions (each the larger of two lines), at an end or where
    lines of two different functions cross.
    """
    k = len(functions)
    offsets, slopes = (
        [*a[list(functions)], *b[list(functions)]] for a, b in zip(start, stop, strict=True)
    )
    pairs = [(i, j) for i in range(2 * k) for j in range(i + 1, 2 * k) if i % k != j % k]
    crossings = [_crossing_at(offsets, slopes, i, j, low, high) for i, j in pairs]

    def value(s):
        at = [
            np.maximum(offsets[i] + slopes[i] * s, offsets[i + k] + slopes[i + k] * s)
            for i in range(k)
        ]
        return functools.reduce(np.minimum, at)

    return _largest(value, [low, high, *crossings])[1] + bend


def _keep(cells: dict, chosen) -> dict:
    """The cells `chosen` (a mask or indices along the last axis of each array)."""
    return {name: part[..., chosen] for name, part in cells.items()}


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
    speed = _speed(rows, theta, np.s_[:, None])
    # the cells, each row's between neighbouring poses, that the Lipschitz bound leaves: the
    # θ, depth, c.g. speed and terms (`_line_terms`) at their two ends, cells along the last
    # axis
    travel = np.maximum(speed[:, :-1], speed[:, 1:]) + reach[:, None]
    mean = 0.5 * (value[:, :-1] + value[:, 1:])
    floor = np.maximum(best, 0.0)[:, None] + CERTAIN
    row, low = np.nonzero(mean + 0.5 * travel * np.diff(theta, axis=1) > floor)
    ends = {"theta": theta, "value": value, "speed": speed, "terms": np.stack(terms)}
    cells = {"row": row}
    for name, part in ends.items():
        cells["low_" + name], cells["high_" + name] = part[..., row, low], part[..., row, low + 1]
    for _ in range(BISECTIONS):
        row, width = cells["row"], cells["high_theta"] - cells["low_theta"]
        travel = np.maximum(cells["low_speed"], cells["high_speed"]) + reach[row]
        mean = 0.5 * (cells["low_value"] + cells["high_value"])
        cells = _keep(cells, mean + 0.5 * travel * width > np.maximum(best, 0.0)[row] + CERTAIN)
        row, width = cells["row"], cells["high_theta"] - cells["low_theta"]
        floor = np.maximum(best, 0.0)[row] + CERTAIN
        terms = (cells["low_terms"], cells["high_terms"], rows["feet"][row], rows["head"][row])
        curving = bend[row] * width**2 / 8.0
        # first against the front face and the secant line only: most cells end there
        bound = _cell_bound(*terms, curving, (0, 1))
        closer = bound > floor
        bound[closer] = _cell_bound(*(part[..., closer] for part in terms), curving[closer])
        open_ = bound > floor
        if not open_.any():
            break
        if np.bincount(row[open_]).max() > OPEN_CELLS:  # a maximum flat over a stretch of θ
            order = np.lexsort((-bound, row))
            rank = np.empty(row.size, int)
            rank[order] = np.arange(row.size) - np.searchsorted(row[order], row[order])
            open_ &= rank < OPEN_CELLS
        cells = _keep(cells, open_)
        row = cells["row"]
        middle = 0.5 * (cells["low_theta"] + cells["high_theta"])
        near = _take(rows, row)
        middle_terms = _line_terms(near, middle)
        middle_s, middle_value = _line_best(*middle_terms, near["feet"], near["head"])
        deeper = best.copy()
        np.maximum.at(deeper, row, middle_value)
        won = (middle_value > best[row]) & (middle_value == deeper[row])
        at_theta[row[won]], at_s[row[won]] = middle[won], middle_s[won]
        best = deeper
        at_middle = {
            "theta": middle,
            "value": middle_value,
            "speed": _speed(rows, middle, row),
            "terms": np.stack(middle_terms),
        }
        split = {"row": np.concatenate([row, row])}
        for name, part in at_middle.items():
            split["low_" + name] = np.concatenate([cells["low_" + name], part], -1)
            split["high_" + name] = np.concatenate([part, cells["high_" + name]], -1)
        cells = split
    inside = best > TOUCH
    return np.where(inside, best, 0.0), at_theta, at_s


def _travel(rows: dict, end):
    """Bound on how fast [m/rad] any point of the body moves as θ runs over [0, end]."""
    return (
        np.abs(rows["h"])
        + np.abs(rows["lift_arm"])
        + 2.0 * (rows["pull"] + rows["fall"]) * end
        + np.maximum(-rows["feet"], rows["head"])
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
    [0, end] on a profile, per row.

    The depth along the body is taken exactly (`_deepest_whole`) at PROFILE_POSES evenly
    spaced poses. Within a cell of the grid the depth is at most the mean of its ends' plus
    `_travel` × half the width (a point of the body moves no faster, and the depth changes
    no faster). Each grid pose at least as deep as its neighbours brackets a maximum over
    the cells either side of it; where their bound exceeds the deepest pose found (and 0)
    by more than CERTAIN, a golden-section search of the exact depth over that bracket
    finds its maximum (taking the depth unimodal within two cells of the grid). A row whose
    every cell is bounded by 0 stays outside the car.
    """
    n = end.size
    theta = end[:, None] * np.linspace(0.0, 1.0, PROFILE_POSES)
    each = np.repeat(np.arange(n), PROFILE_POSES)
    along, value = (
        part.reshape(n, PROFILE_POSES)
        for part in _deepest_whole(_take(rows, each), surface, theta.ravel())
    )
    index = np.arange(n)
    pick = value.argmax(1)
    deepest, at_theta, at_s = value[index, pick], theta[index, pick], along[index, pick]
    # each pose's bracket: the cells either side, bounded by the larger of their bounds
    speed = _speed(rows, theta, np.s_[:, None]) + np.maximum(-rows["feet"], rows["head"])[:, None]
    slack = 0.5 * np.maximum(speed[:, :-1], speed[:, 1:]) * (end / (PROFILE_POSES - 1))[:, None]
    cell = 0.5 * (value[:, :-1] + value[:, 1:]) + slack
    outside = np.full((n, 1), -np.inf)
    cell = np.concatenate([outside, cell, outside], 1)
    bound = np.maximum(cell[:, :-1], cell[:, 1:])
    ahead = np.concatenate([outside, value[:, :-1]], 1)
    behind = np.concatenate([value[:, 1:], outside], 1)
    floor = np.maximum(deepest, 0.0)[:, None] + CERTAIN
    row, pose = np.nonzero((value >= ahead) & (value >= behind) & (bound > floor))
    # a bracket at an end of the flight whose depth falls inwards from it: largest there
    at_an_end = (pose == 0) | (pose == PROFILE_POSES - 1)
    if at_an_end.any():
        ends, end_pose = row[at_an_end], pose[at_an_end]
        step = END_STEP / speed[ends, end_pose]
        probe = theta[ends, end_pose] + np.where(end_pose == 0, step, -step)
        falls = _deepest_whole(_take(rows, ends), surface, probe)[1] <= value[ends, end_pose]
        row = np.concatenate([row[~at_an_end], ends[~falls]])
        pose = np.concatenate([pose[~at_an_end], end_pose[~falls]])
    if row.size:
        near = _take(rows, row)
        low = theta[row, np.maximum(pose - 1, 0)]
        high = theta[row, np.minimum(pose + 1, PROFILE_POSES - 1)]
        found_theta, found = _golden_max(
            lambda t: _deepest_whole(near, surface, t)[1], low, high, GOLDEN_STEPS
        )
        deeper = deepest.copy()
        np.maximum.at(deeper, row, found)
        won = (found > deepest[row]) & (found == deeper[row])
        if won.any():
            at_theta[row[won]] = found_theta[won]
            at_s[row[won]] = _deepest_whole(_take(near, won), surface, found_theta[won])[0]
        deepest = deeper
    inside = deepest > TOUCH
    return np.where(inside, deepest, 0.0), at_theta, at_s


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
