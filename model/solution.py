"""Outputs of the model over impact speeds: eqs 1–11 evaluated at the first head contact.

`evaluate` works on an array of speeds; `ImpactResult` (one speed) and `ImpactCurves`
(many) are what the public API returns. Where there is no head contact, or the setting is
outside the model, the head-contact outputs are NaN, `head_contact` is False, `status`
says why and `warnings` says it in words: a NaN is never returned unexplained.
"""

from __future__ import annotations

import enum
import math
from contextlib import nullcontext
from dataclasses import asdict, dataclass, field, fields, replace

import numpy as np

from . import equations as eq
from .collision import MAX_LINE_ANGLE, Collision
from .contact import MAX_ANGLE, first_contact_angle
from .ground import head_ground_angle
from .penetration import WARNING_DEPTH, Penetration, body_part, body_penetration
from .profile import NO_REGION, SECANT_REGION
from .profile_contact import ProfileSurface

OUTPUT_UNITS = {
    "impact_speed": "m/s",
    "theta": "rad",
    "theta_deg": "deg",
    "t_hc": "s",
    "C_h": "m",
    "wrap_distance": "m",
    "wrap_ratio": "1",
    "secant_wrap_distance": "m",
    "V_ph": "m/s",
    "V_pv": "m/s",
    "omega": "rad/s",
    "V_r": "m/s",
    "V_rh": "m/s",
    "V_rv": "m/s",
    "V_t": "m/s",
    "V_t_ratio": "1",
    "body_penetration": "m",
    "bonnet_height": "m",
    "bonnet_angle": "deg",
    "h": "m",
}
"""Unit of every numeric output."""

OUTPUT_DESCRIPTIONS = {
    "impact_speed": "car speed at primary impact V_ci",
    "theta": "body rotation from vertical at head contact θ",
    "theta_deg": "body rotation from vertical at head contact θ",
    "t_hc": "time from primary impact to head contact (eq 5)",
    "C_h": "horizontal distance from bonnet edge to head centre at contact (eq 7)",
    "wrap_distance": "wrap-around distance, ground to head contact (eq 8; along the "
    "surface for a car profile)",
    "wrap_ratio": "wrap-around distance / pedestrian height (eq 8)",
    "secant_wrap_distance": "wrap-around distance over the straight secant line to the "
    "contact point (eq 8)",
    "V_ph": "pedestrian c.g. horizontal speed after impact (eq 1)",
    "V_pv": "pedestrian c.g. upward speed after impact (eq 4)",
    "omega": "body angular velocity after impact (eq 3)",
    "V_r": "car closing speed on the pedestrian c.g. (eq 2)",
    "V_rh": "head speed relative to the car at contact, rearward (eq 9)",
    "V_rv": "head speed relative to the car at contact, downward (eq 10)",
    "V_t": "head impact speed relative to the car (eq 11)",
    "V_t_ratio": "head impact speed / car impact speed (eq 11)",
    "body_penetration": "deepest the body's centreline passes into the car before the head "
    "strikes (the model ignores that contact)",
    "bonnet_height": "bonnet leading-edge height after the braking dive",
    "bonnet_angle": "secant (bonnet) angle after the braking dive",
    "h": "height of the pedestrian c.g. above the bonnet edge, after the dive",
}

PER_SPEED = (
    "theta",
    "theta_deg",
    "t_hc",
    "C_h",
    "wrap_distance",
    "wrap_ratio",
    "secant_wrap_distance",
    "V_ph",
    "V_pv",
    "omega",
    "V_r",
    "V_rh",
    "V_rv",
    "V_t",
    "V_t_ratio",
    "body_penetration",
)
"""Numeric outputs that vary with impact speed, in the order they are reported."""


class Status(enum.StrEnum):
    """Status of each speed (a `str`: compares equal to its value, e.g. ``"contact"``)."""

    CONTACT = "contact"
    """Head contact."""
    NO_CONTACT = "no_contact"
    """No head contact within one revolution."""
    CAR_STOPPED = "car_stopped"
    """The car stopped before the head reached it."""
    OUTSIDE_MODEL = "outside_model"
    """The setting is outside the model."""
    IN_FRONT = "head_in_front"
    """The head comes down in front of the car (ahead of the bonnet edge on the secant line,
    onto the front face below a profile's front end)."""
    ON_GROUND = "head_on_ground"
    """The head comes down to the ground before it reaches the car (and before the car
    stops)."""


CONTACT, NO_CONTACT, CAR_STOPPED, OUTSIDE_MODEL, IN_FRONT, ON_GROUND = STATUSES = tuple(Status)
"""The statuses, in the order of `Status`."""
_STATUS_NAMES = np.array(STATUSES, dtype="U16")


def evaluate(
    c: Collision,
    speeds: np.ndarray,
    first_contact=first_contact_angle,
    surface: ProfileSurface | None = None,
    penetration: bool = True,
):
    """All per-speed outputs as arrays (numeric ones, and `region`), and each speed's status.

    Element-wise: `c` is one collision evaluated at many speeds (first_contact_angle), or a
    batch of collisions, one per speed (first_contact_scan). With a `surface` (a car
    profile) the first contact is found numerically on it instead of on the secant line.
    `body_penetration` (model.penetration) is left out unless `penetration`; when it is
    computed, `out["penetration"]` holds the deepest point's time and place too.
    Returns (outputs, status).
    """
    names = PER_SPEED if penetration else tuple(n for n in PER_SPEED if n != "body_penetration")
    inside = np.broadcast_to(in_model(c, surface), speeds.shape)
    if not inside.any():
        nan = np.full(speeds.shape, np.nan)
        out = {name: nan for name in names} | {"region": np.full(speeds.shape, NO_REGION)}
        if penetration:
            out["penetration"] = Penetration(nan, nan, nan)
        return out, np.full(speeds.shape, OUTSIDE_MODEL, "U16")
    with nullcontext() if inside.all() else np.errstate(all="ignore"):
        out, status = _evaluate(c, speeds, first_contact, surface, names)
    if not inside.all():  # a batch with some rows outside the model: blanked
        outside = np.nonzero(~inside)[0]
        for name in names:
            out[name][outside] = np.nan
        out["region"][outside] = NO_REGION
        status[outside] = OUTSIDE_MODEL
    if penetration:
        found = np.where(status == CONTACT, out["theta"], np.nan)
        out["penetration"] = body_penetration(c, speeds, found, surface)
        out["body_penetration"] = out["penetration"].depth
    return out, status


def in_model(c: Collision, surface: ProfileSurface | None = None):
    """Whether the collision (each row of a batch) lies inside the model: `Collision.in_domain`
    and, with a car profile, the dived profile above the ground."""
    inside = c.in_domain
    return inside if surface is None else inside & surface.above_ground(c)


def _evaluate(c: Collision, speeds, first_contact, surface, names):
    """evaluate() for collisions taken as inside the model (`in_model`)."""
    k, h, b_w, b, d_c = c.impact_gyration, c.h, c.cg_offset, c.lift_arm, c.head_arm
    V_ph = eq.pedestrian_horizontal_velocity(speeds, k, h, *c.masses)
    omega = eq.angular_velocity(speeds, k, h, *c.masses)
    out = {
        "V_ph": V_ph,
        "V_pv": eq.vertical_velocity(omega, b),
        "omega": omega,
        "V_r": eq.closing_speed(speeds, k, h, *c.masses),
    }
    if surface is None:
        theta = first_contact(c, speeds)
        t_hc = eq.head_contact_time(
            eq.contact_numerator(theta, h, b, b_w, d_c, c.tan_alpha), c.braking, c.tan_alpha
        )
        starts_inside = np.zeros(speeds.shape, bool)
    else:
        theta, starts_inside = surface.first_contact(c, speeds)
        t_hc = theta / omega  # θ = ωt; on the secant line this is eq 5
    code = np.isnan(theta).astype(np.intp)  # index into STATUSES: contact or no contact
    horizon = np.where(code == 0, t_hc, MAX_ANGLE / omega)  # [s]: contact, or the search's end
    _first_event(c, speeds, omega, V_ph, horizon, surface, code)
    C_h = eq.head_contact_distance(theta, t_hc, h, b_w, d_c, c.braking)
    in_front = C_h < 0 if surface is None else surface.in_front(c, theta, speeds)
    code[(code == 0) & in_front] = STATUSES.index(IN_FRONT)
    code[starts_inside] = STATUSES.index(OUTSIDE_MODEL)
    lost = code != 0
    theta, t_hc = np.where(lost, np.nan, theta), np.where(lost, np.nan, t_hc)
    C_h = np.where(lost, np.nan, C_h)
    V_rh = eq.head_velocity_rearward(omega, theta, t_hc, h, d_c, c.braking)
    V_rv = eq.head_velocity_downward(omega, theta, t_hc, b, d_c)
    V_t = eq.head_impact_speed(V_rh, V_rv)
    if surface is None:
        wrap = eq.wrap_around_distance(C_h, c.bonnet_height, c.alpha)
        where = {
            "region": np.where(lost, NO_REGION, SECANT_REGION),
            "wrap_distance": wrap,
            "secant_wrap_distance": wrap,
        }
    else:
        where = surface.locate(c, theta, speeds)
    out |= where | {
        "theta": theta,
        "theta_deg": np.degrees(theta),
        "t_hc": t_hc,
        "C_h": C_h,
        "wrap_ratio": where["wrap_distance"] / c.stature,
        "V_rh": V_rh,
        "V_rv": V_rv,
        "V_t": V_t,
        "V_t_ratio": V_t / speeds,
    }
    out["body_penetration"] = np.full(speeds.shape, np.nan)  # filled in by evaluate()
    return {name: out[name] for name in (*names, "region")}, _STATUS_NAMES[code]


def _first_event(c: Collision, speeds, omega, V_ph, horizon, surface, code) -> None:
    """Set `code` (index into STATUSES) where an event comes before the head contact (or, without
    one, before the end of the search at `horizon` [s]): the braked car stopping (the
    closed form assumes it still braking) or the head reaching the ground (the model has no
    ground), whichever is first."""
    with np.errstate(over="ignore", divide="ignore"):  # no braking never stops the car
        stop_time = eq.car_speed_after_impact(speeds, V_ph, *c.masses) / c.braking
    radius = 0.0 if surface is None else surface.radius(c)
    ground = head_ground_angle(c, omega, radius, until=omega * horizon)  # NaN: later
    ground_time = np.nan_to_num(ground / omega, nan=np.inf)
    first = np.minimum(stop_time, ground_time)
    early = first <= horizon
    code[early & (stop_time <= ground_time)] = STATUSES.index(CAR_STOPPED)
    code[early & (ground_time < stop_time)] = STATUSES.index(ON_GROUND)


def _speed_span(speeds: np.ndarray, mask: np.ndarray) -> str:
    chosen = speeds[mask]
    low, high = chosen.min(), chosen.max()
    return f"at {low:.3g} m/s" if low == high else f"from {low:.3g} to {high:.3g} m/s"


def _outside_sentences(c: Collision, surface: ProfileSurface | None) -> list[str]:
    """Why a single collision lies outside the model, one sentence per reason."""
    dive = f"The braking dive pitches the car {math.degrees(c.pitch):.3g}° nose-down, which"
    sentences = []
    if not c.cg_above_edge:
        sentences.append(
            f"Bonnet edge above the pedestrian's centre of gravity (h = {c.h:.3f} m): outside "
            "this model, which needs the c.g. above the bonnet edge."
        )
    if not c.edge_above_ground:
        sentences.append(
            f"{dive} puts the bonnet edge at {c.bonnet_height:.3f} m, below the ground: outside "
            "this model, which needs the dived car above the ground."
        )
    elif surface is not None and not surface.above_ground(c):
        sentences.append(
            f"{dive} puts the front of the car's profile ({surface.profile.name}) below the "
            "ground: outside this model, which needs the dived car above the ground."
        )
    if not c.line_not_steep:
        sentences.append(
            f"{dive} tilts the bonnet line to {math.degrees(c.alpha):.3g}°: outside this model, "
            f"which needs it below {MAX_LINE_ANGLE:g}°."
        )
    return sentences


def _penetration_sentences(
    c: Collision, speeds: np.ndarray, t_hc: np.ndarray, penetration: Penetration
) -> list[str]:
    """Where the body passes more than WARNING_DEPTH into the car before the head strikes:
    at which speeds, and the deepest point's part of the body, time and depth."""
    deep = penetration.depth > WARNING_DEPTH  # NaN (no head contact) compares False
    if not deep.any():
        return []
    worst = int(np.nanargmax(penetration.depth))
    part = body_part(penetration.height[worst], np.broadcast_to(c.stature, speeds.shape)[worst])
    return [
        f"The {part} passes up to {penetration.depth[worst]:.2f} m into the car before the "
        f"head strikes {_speed_span(speeds, deep)} (deepest at {speeds[worst]:.3g} m/s, "
        f"{1000 * penetration.time[worst]:.0f} ms after the primary impact; head strike at "
        f"{1000 * t_hc[worst]:.0f} ms): the single-segment model ignores this contact, so "
        "the real head strike would come later and further back."
    ]


def explain(
    c: Collision,
    speeds: np.ndarray,
    status: np.ndarray,
    surface: ProfileSurface | None = None,
    penetration: Penetration | None = None,
    t_hc: np.ndarray | None = None,
) -> list[str]:
    """Plain-language sentences for every status other than contact, and for a body that
    passes into the car (`penetration`, with the head-contact times `t_hc` [s])."""
    if not in_model(c, surface):
        return _outside_sentences(c, surface)
    sentences = []
    if penetration is not None:
        sentences += _penetration_sentences(c, speeds, t_hc, penetration)
    no_contact = status == NO_CONTACT
    if no_contact.any():
        span = _speed_span(speeds, no_contact)
        if surface is not None:
            sentences.append(
                f"No head contact {span}: the head passes over or in front of the car's "
                f"profile ({surface.profile.name}) without touching it within one revolution."
            )
        elif not c.line_reachable:
            sentences.append(
                f"No head contact {span}: braking at {c.braking:.3g} m/s² pulls the pedestrian "
                "forwards faster than gravity brings the head down onto a bonnet line at "
                f"{math.degrees(c.alpha):.3g}°, and the body's rotation does not bring it there."
            )
        else:
            sentences.append(
                f"No head contact {span}: the body rotates over the car before the head reaches "
                "the bonnet line."
            )
    stopped = status == CAR_STOPPED
    if stopped.any():
        sentences.append(
            f"The car stops before the head reaches it {_speed_span(speeds, stopped)}: outside "
            "this model, which assumes the car is still braking at head contact."
        )
    on_ground = status == ON_GROUND
    if on_ground.any():
        sentences.append(
            f"The head comes down to the ground before it reaches the car "
            f"{_speed_span(speeds, on_ground)}: the body falls clear of the car, onto the "
            "ground, which this model does not describe."
        )
    in_front = status == IN_FRONT
    if in_front.any():
        car = (
            "ahead of the bonnet edge (C_h < 0)"
            if surface is None
            else f"onto the front of the car's profile ({surface.profile.name}), below its front"
        )
        sentences.append(
            f"The head comes down in front of the car {_speed_span(speeds, in_front)}, {car}: "
            "it strikes no part of the car this model describes."
        )
    if np.any(status == OUTSIDE_MODEL):
        sentences.append(
            "The pedestrian's head starts inside the car's profile: outside this model, which "
            "needs the head above the car at the primary impact."
        )
    return sentences


@dataclass(frozen=True)
class ImpactResult:
    """The model's outputs at one impact speed (SI units; angles in rad, `theta_deg` and
    `bonnet_angle` in degrees). See OUTPUT_UNITS and OUTPUT_DESCRIPTIONS. `region` is where
    the head strikes: a profile's segment name (bonnet, windscreen, roof, bumper), 'secant'
    on the paper's straight line, 'none' without contact."""

    impact_speed: float
    theta: float
    theta_deg: float
    t_hc: float
    C_h: float
    wrap_distance: float
    wrap_ratio: float
    secant_wrap_distance: float
    V_ph: float
    V_pv: float
    omega: float
    V_r: float
    V_rh: float
    V_rv: float
    V_t: float
    V_t_ratio: float
    body_penetration: float
    head_contact: bool
    status: Status
    region: str
    bonnet_height: float
    bonnet_angle: float
    h: float
    warnings: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        """Plain dict of the outputs (NaN stays NaN; see `to_json_dict`)."""
        return asdict(self)


@dataclass(frozen=True)
class ImpactCurves:
    """The model's outputs over many impact speeds: the names of ImpactResult, as arrays
    aligned with `impact_speed`; `head_contact` is the mask of valid head-contact values."""

    impact_speed: np.ndarray
    theta: np.ndarray
    theta_deg: np.ndarray
    t_hc: np.ndarray
    C_h: np.ndarray
    wrap_distance: np.ndarray
    wrap_ratio: np.ndarray
    secant_wrap_distance: np.ndarray
    V_ph: np.ndarray
    V_pv: np.ndarray
    omega: np.ndarray
    V_r: np.ndarray
    V_rh: np.ndarray
    V_rv: np.ndarray
    V_t: np.ndarray
    V_t_ratio: np.ndarray
    body_penetration: np.ndarray
    head_contact: np.ndarray
    status: np.ndarray
    region: np.ndarray
    bonnet_height: float
    bonnet_angle: float
    h: float
    warnings: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        """Dict of the outputs; arrays stay numpy arrays."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


def solve_curves(
    c: Collision,
    speeds,
    first_contact=first_contact_angle,
    surface: ProfileSurface | None = None,
    penetration: bool = True,
) -> ImpactCurves:
    """Evaluate the collision over the given impact speeds [m/s] (on a car profile's
    `surface` when given, else on the secant line); the callers check the speeds
    (`model.impact_model.check_speeds`). Unless `penetration`, `body_penetration` is left
    NaN and its warning out (a caller that finds it later, `penetration_steps`)."""
    speeds = np.atleast_1d(np.asarray(speeds, dtype=float))
    out, status = evaluate(c, speeds, first_contact, surface, penetration)
    if penetration:
        penetration = out.pop("penetration")
    else:
        penetration, out["body_penetration"] = None, np.full(speeds.shape, np.nan)
    return ImpactCurves(
        impact_speed=speeds,
        **out,
        head_contact=status == CONTACT,
        status=status,
        bonnet_height=c.bonnet_height,
        bonnet_angle=math.degrees(c.alpha),
        h=c.h,
        warnings=explain(c, speeds, status, surface, penetration, out["t_hc"]),
    )


def with_penetration(
    c: Collision,
    curves: ImpactCurves,
    penetration: Penetration,
    surface: ProfileSurface | None = None,
) -> ImpactCurves:
    """Curves of `solve_curves(..., penetration=False)` completed with the `penetration`
    found later for their speeds (`penetration_steps`): its depths and its warning, the
    curves `solve_curves` gives with it."""
    warnings = explain(c, curves.impact_speed, curves.status, surface, penetration, curves.t_hc)
    return replace(curves, body_penetration=penetration.depth, warnings=warnings)


def solve_point(
    c: Collision,
    speed: float,
    first_contact=first_contact_angle,
    surface: ProfileSurface | None = None,
) -> ImpactResult:
    """Evaluate the collision at one impact speed [m/s]."""
    curves = solve_curves(c, [speed], first_contact, surface)
    values = {name: float(getattr(curves, name)[0]) for name in ("impact_speed", *PER_SPEED)}
    return ImpactResult(
        **values,
        head_contact=bool(curves.head_contact[0]),
        status=Status(curves.status[0]),
        region=str(curves.region[0]),
        bonnet_height=curves.bonnet_height,
        bonnet_angle=curves.bonnet_angle,
        h=curves.h,
        warnings=curves.warnings,
    )
