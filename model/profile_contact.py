"""The first head contact with a real car profile, found numerically (the paper: "the
actual profile ... requires numerical solution").

The flight is that of the closed form, written in the body angle θ = ωt (car frame, origin
at P0):  X_H = −b_w + hθ − ½ μ_c g (θ/ω)² + d_c sinθ,  Y_H = h + bθ − ½ g (θ/ω)² + d_c cosθ.
The braking dive pitches the profile rigidly about P0 by Δα = α − α_nominal; instead of
moving the profile, the head is turned by −Δα into the profile's own frame. The car is solid
below its profile, so the head touches it when its centre comes within r of that solid,
i.e. when Y_H falls to the upper envelope f_r(X_H) of the profile offset by r (r = 0 for
the head centre, h_w for the head's surface). G(θ) = Y_H − f_r(X_H) is scanned in steps of
SCAN_STEP, then the first sign change is refined by a bracketed Illinois iteration.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .collision import Collision
from .contact import MAX_ANGLE
from .equations import G
from .profile import GROUND_TOLERANCE, NO_REGION, CarProfile, rotate

CONTACT_MODES = ("centre", "surface")
"""centre: the head centre meets the profile (as eqs 5–11 on the secant line); surface:
the head's surface, a circle of radius h_w about its centre, meets it."""
SCAN_STEP = 0.02
"""θ step of the scan [rad]: a contact that dips less than about 1 mm into the profile
within one step can be missed."""
FRONT_STEP = 1e-9
"""A contact this close behind the front end of the profile [m], with nothing of the car
just ahead of it, is on the front face (found by the scan bisecting onto the front end)."""
_REFINE_STEPS = 80
_TOLERANCE = 1e-13


_SCAN_BLOCK = 10
"""Grid columns per block of `first_sign_change`."""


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
    for start in range(0, grid.size, _SCAN_BLOCK):
        if active.size == 0:
            break
        block = grid[start : start + _SCAN_BLOCK]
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


@dataclass(frozen=True, eq=False)
class ProfileSurface:
    """A car profile as the model meets it: `contact` is one of CONTACT_MODES."""

    profile: CarProfile
    contact: str = "centre"

    def __post_init__(self):
        if self.contact not in CONTACT_MODES:
            raise ValueError(f"contact must be one of {', '.join(CONTACT_MODES)}")

    @cached_property
    def _vertices(self) -> np.ndarray:
        return self.profile.relative_points()

    @cached_property
    def _pieces(self):
        """Per non-vertical segment: start, end, unit upward normal, slope."""
        v = self._vertices
        a, b = v[:-1], v[1:]
        step = b - a
        keep = step[:, 0] != 0.0
        a, b, step = a[keep], b[keep], step[keep]
        unit = step / np.hypot(*step.T)[:, None]
        normal = np.stack([-unit[:, 1], unit[:, 0]], axis=1) * np.sign(unit[:, :1])
        return a, b, normal, step[:, 1] / step[:, 0]

    def pitch(self, c: Collision):
        """Δα = α − α_nominal [rad]: how far the dive turns the profile about P0 (per row of a
        batch); the one place the contact, the integrated flight and the side view take it."""
        return c.alpha - np.radians(self.profile.nominal_angle)

    def above_ground(self, c: Collision):
        """The dived profile stays above the ground: no point lower than GROUND_TOLERANCE
        below it, as for the profile itself (per row of a batch)."""
        pitch = np.asarray(self.pitch(c), float)[..., None]
        x, y = self._vertices.T
        lowest = (x * np.sin(pitch) + y * np.cos(pitch)).min(axis=-1)
        return c.bonnet_height + lowest >= -GROUND_TOLERANCE

    def in_front(self, c: Collision, theta, speeds) -> np.ndarray:
        """Where the head (at its first contact θ [rad]) has come down in front of the car:
        it meets the car's front face, below the profile's front end, rather than the top
        of the profile. Element-wise; False where θ is NaN."""
        theta = np.asarray(theta, float)
        found = ~np.isnan(theta)
        ahead = np.zeros(theta.shape, bool)
        if not found.any():
            return ahead
        rows = {name: value[found] for name, value in self._rows(c, speeds).items()}
        head = self.head_in_profile_frame(rows, theta[found])
        before = self.envelope(head[:, 0] - FRONT_STEP, rows["radius"])
        ahead[found] = np.isneginf(before)
        return ahead

    def radius(self, c: Collision):
        """r of the contact: 0 (head centre) or the head radius h_w [m]."""
        return c.head_radius if self.contact == "surface" else 0.0

    def envelope(self, x, radius):
        """f_r(x): the top of the profile offset by `radius` [m] at x [m] (P0 frame, before
        the dive), −∞ where the offset profile does not reach; arrays broadcast."""
        x = np.asarray(x, float)[..., None]
        r = np.asarray(radius, float)[..., None]
        a, b, normal, slope = self._pieces
        start_x, end_x = a[:, 0] + r * normal[:, 0], b[:, 0] + r * normal[:, 0]
        start_y = a[:, 1] + r * normal[:, 1]
        inside = (x >= np.minimum(start_x, end_x)) & (x <= np.maximum(start_x, end_x))
        top = np.where(inside, start_y + (x - start_x) * slope, -np.inf).max(axis=-1)
        if np.any(radius > 0):
            v = self._vertices
            with np.errstate(invalid="ignore"):
                cap = v[:, 1] + np.sqrt(r**2 - (x - v[:, 0]) ** 2)
            top = np.maximum(top, np.where(np.isnan(cap), -np.inf, cap).max(axis=-1))
        return top

    def _rows(self, c: Collision, speeds) -> dict[str, np.ndarray]:
        """Coefficients of the head path for each speed (or batch row), full length."""
        omega = c.omega_per_speed * speeds
        values = {
            "h": c.h,
            "cg_offset": c.cg_offset,
            "lift_arm": c.lift_arm,
            "head_arm": c.head_arm,
            "pull": 0.5 * c.braking / omega**2,
            "fall": 0.5 * G / omega**2,
            "pitch": self.pitch(c),
            "radius": self.radius(c),
        }
        return {name: np.broadcast_to(value, speeds.shape) for name, value in values.items()}

    def head_in_profile_frame(self, rows: dict, theta) -> np.ndarray:
        """Head centre (…, 2) at θ in the undived profile's frame, origin P0 [m]."""
        r = rows
        x = -r["cg_offset"] + r["h"] * theta - r["pull"] * theta**2 + r["head_arm"] * np.sin(theta)
        y = r["h"] + r["lift_arm"] * theta - r["fall"] * theta**2 + r["head_arm"] * np.cos(theta)
        return rotate(np.stack([x, y], axis=-1), -r["pitch"])

    def _gap(self, rows: dict, theta):
        """G(θ) = Y − f_r(X), head centre above the offset profile [m] (+∞ off the car)."""
        head = self.head_in_profile_frame(rows, theta)
        return head[..., 1] - self.envelope(head[..., 0], rows["radius"])

    def first_contact(self, c: Collision, speeds) -> tuple[np.ndarray, np.ndarray]:
        """(θ at first head contact [rad], NaN where none within one revolution; mask of
        rows whose head starts inside the profile). Element-wise over speeds and rows."""
        speeds = np.asarray(speeds, float)
        rows = self._rows(c, speeds)
        previous = self._gap(rows, np.zeros(speeds.shape))
        starts_inside = previous <= 0
        grid = np.arange(SCAN_STEP, MAX_ANGLE + SCAN_STEP / 2, SCAN_STEP)
        low, high, gap_low, gap_high = first_sign_change(
            self._gap, rows, grid, previous, np.nonzero(~starts_inside)[0]
        )
        theta = np.full(speeds.shape, np.nan)
        done = np.nonzero(~np.isnan(high))[0]
        if done.size:
            theta[done] = self._refine(
                {name: value[done] for name, value in rows.items()},
                low[done],
                high[done],
                gap_low[done],
                gap_high[done],
            )
        return theta, starts_inside

    def _refine(self, rows, low, high, gap_low, gap_high):
        """Illinois iteration on G with G(low) > 0 ≥ G(high), vectorised; bisection where a
        bracket end is off the car (G = +∞) or the step leaves the bracket."""
        theta = high.copy()
        active = np.arange(low.size)
        side = np.zeros(low.size)
        for _ in range(_REFINE_STEPS):
            lo, hi, g_lo, g_hi = low[active], high[active], gap_low[active], gap_high[active]
            with np.errstate(invalid="ignore", divide="ignore"):
                guess = hi - g_hi * (hi - lo) / (g_hi - g_lo)
            bisect = ~np.isfinite(guess) | (guess <= lo) | (guess >= hi)
            guess = np.where(bisect, 0.5 * (lo + hi), guess)
            gap = self._gap({name: value[active] for name, value in rows.items()}, guess)
            below = gap <= 0
            # Illinois: halve the kept end's value when the same end is kept twice
            s = side[active]
            keep_low = below & (s == -1)
            keep_high = ~below & (s == 1)
            g_lo = np.where(keep_low, 0.5 * g_lo, g_lo)
            g_hi = np.where(keep_high, 0.5 * g_hi, g_hi)
            lo, g_lo = np.where(below, lo, guess), np.where(below, g_lo, gap)
            hi, g_hi = np.where(below, guess, hi), np.where(below, gap, g_hi)
            side[active] = np.where(below, -1, 1)
            low[active], high[active], gap_low[active], gap_high[active] = lo, hi, g_lo, g_hi
            theta[active] = hi
            converged = (hi - lo <= _TOLERANCE * np.maximum(hi, 1.0)) | (gap == 0)
            active = active[~converged]
            if active.size == 0:
                break
        return theta

    def locate(self, c: Collision, theta, speeds) -> dict[str, np.ndarray]:
        """Where the head touches the car at θ [rad]: `region` (a name from REGIONS, or
        'none' where θ is NaN), `wrap_distance` along the dived surface from the ground and
        `secant_wrap_distance` (ground to P0, then straight to the contact point) [m]."""
        theta = np.asarray(theta, float)
        found = ~np.isnan(theta)
        region = np.full(theta.shape, NO_REGION, dtype="U10")
        wrap, secant = np.full(theta.shape, np.nan), np.full(theta.shape, np.nan)
        if not found.any():
            return {"region": region, "wrap_distance": wrap, "secant_wrap_distance": secant}
        rows = {name: value[found] for name, value in self._rows(c, speeds).items()}
        segment, fraction, point = self._nearest(self.head_in_profile_frame(rows, theta[found]))
        first = rotate(self._vertices[0], rows["pitch"])  # first point after the dive
        bonnet_height = np.broadcast_to(c.bonnet_height, theta.shape)[found]
        along = self.profile.surface_distance(segment, fraction) - self.profile.points[0, 1]
        region[found] = self.profile.region_of(segment)
        wrap[found] = bonnet_height + first[..., 1] + along
        secant[found] = bonnet_height + np.hypot(point[:, 0], point[:, 1])
        return {"region": region, "wrap_distance": wrap, "secant_wrap_distance": secant}

    def contact_point(self, c: Collision, theta: float, speed: float) -> tuple[int, np.ndarray]:
        """(segment index, point (x, y) relative to P0 after the dive [m]) where the head
        touches the profile at θ [rad] and impact speed [m/s] (a single collision)."""
        rows = {name: value[0] for name, value in self._rows(c, np.array([speed])).items()}
        segment, _, point = self._nearest(self.head_in_profile_frame(rows, np.array([theta])))
        return int(segment[0]), rotate(point[0], rows["pitch"])

    def _nearest(self, points):
        """Nearest point of the profile to each point (m, 2): (segment, fraction, point)."""
        v = self._vertices
        a, step = v[:-1], np.diff(v, axis=0)
        rel = points[:, None, :] - a
        fraction = np.clip((rel * step).sum(-1) / (step**2).sum(-1), 0.0, 1.0)
        foot = a + fraction[..., None] * step
        distance = np.hypot(*(points[:, None, :] - foot).transpose(2, 0, 1))
        segment = distance.argmin(axis=1)
        rows = np.arange(len(points))
        return segment, fraction[rows, segment], foot[rows, segment]
