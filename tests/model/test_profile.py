"""Car profiles: the numerical head contact against the closed form, the integrated flight
and hand-computed geometry; validation of profiles."""

import itertools
import math

import numpy as np
import pytest

from model import DEFAULT_SPEEDS, ImpactModel
from model.profile import CarProfile, ProfileError, infer_segments
from model.profile_io import shipped_profiles
from model.simulate import profile_gap, simulate_flight
from model.solution import PER_SPEED

SECANT_CASES = list(
    itertools.product(("side", "front"), (0.0, 7.85), ("paper", "frictionless", "sticking"))
)


@pytest.mark.parametrize(("orientation", "braking", "assumption"), SECANT_CASES)
def test_a_secant_profile_reproduces_eqs_5_to_11(orientation, braking, assumption):
    inputs = {"orientation": orientation, "braking": braking, "impact_assumption": assumption}
    closed = ImpactModel(**inputs).curves()
    line = CarProfile.from_secant(0.75, 10.0, length=3.0)
    numeric = ImpactModel(profile=line, **inputs).curves()
    assert np.array_equal(closed.status, numeric.status)
    assert closed.head_contact.sum() > 0.8 * DEFAULT_SPEEDS.size
    assert np.all(closed.C_h[closed.head_contact] > 0), "the line starts at P0"
    for name in PER_SPEED:
        a, b = getattr(closed, name), getattr(numeric, name)
        scale = np.maximum(np.abs(a), 1.0)
        assert np.all(np.isnan(a) == np.isnan(b)), name
        assert np.nanmax(np.abs(a - b) / scale) <= 1e-6, name
    assert set(numeric.region[numeric.head_contact]) == {"bonnet"}
    assert set(closed.region[closed.head_contact]) == {"secant"}


PROFILE_CASES = list(itertools.product(shipped_profiles(), ("centre", "surface"), (0.0, 7.85)))


@pytest.mark.parametrize(("name", "contact", "braking"), PROFILE_CASES)
def test_profile_contact_matches_the_integrated_flight(name, contact, braking):
    """The envelope scan against solve_ivp with a brute-force distance event."""
    model = ImpactModel(profile=shipped_profiles()[name], contact=contact, braking=braking)
    collision, surface = model.collision(), model.surface()
    for speed in (3.0, 6.0, 10.0, 14.0, 20.0):
        result = model.solve(speed)
        flight = simulate_flight(collision, speed, surface=surface)
        if result.status == "car_stopped":
            assert flight.car_stopped
            continue
        assert result.head_contact == flight.contact, speed
        if result.head_contact:
            assert result.theta == pytest.approx(flight.theta, rel=1e-8)
            assert result.t_hc == pytest.approx(flight.time, rel=1e-8)
            assert result.C_h == pytest.approx(flight.head_x, rel=1e-7, abs=1e-9)
            assert result.V_rv == pytest.approx(flight.downward, rel=1e-7)


def test_surface_contact_is_a_head_radius_from_the_profile_and_earlier():
    profile = shipped_profiles()["small_hatchback"]
    centre = ImpactModel(profile=profile, contact="centre")
    surface = ImpactModel(profile=profile, contact="surface")
    points = profile.relative_points()
    radius = surface.pedestrian().head_radius
    for speed in (5.0, 9.0, 13.0):
        a, b = centre.solve(speed), surface.solve(speed)
        assert b.theta < a.theta
        trajectory = surface.trajectory(speed, frames=2)
        x, y = trajectory.head_x[-1], trajectory.head_y[-1]
        assert profile_gap(points, x, y, radius) == pytest.approx(0.0, abs=1e-9)
        assert b.wrap_distance < a.wrap_distance + radius


def test_a_head_coming_down_just_ahead_of_the_bumper_lands_on_it():
    """The property test's failing example. The c.g. is 2 mm above the bonnet edge and the
    speed 0.5 m/s: the body barely turns and the head falls almost straight down, its centre
    80 mm ahead of the bumper face (x = −0.08 m), less than a head radius (95 mm). Its
    surface lands on the bumper's sloping top, 0.48–0.62 m high; its centre comes down in
    front of the car. The integrated flight agrees only if its gap, like the envelope, counts
    the car as solid below the bumper: it used to cross the 15 mm overlap with the bumper
    within one step and fall on to t = 21 s, 2 km below the ground."""
    inputs = dict(
        profile=shipped_profiles()["large_saloon"],
        pedestrian_height=1.59375,
        car_mass=300.0,
        braking=0.0,
        dive=False,
        impact_speed=0.5,
        contact="surface",
        cg_ratio=0.453125,
        gyration_ratio=0.25,
    )
    model = ImpactModel(**inputs)
    c, surface = model.collision(), model.surface()
    radius, face = c.head_radius, -0.08
    assert c.h == pytest.approx(0.453125 * 1.59375 - 0.72)  # 2.2 mm
    result = model.solve()
    assert result.status == "contact" and result.region == "bumper"
    assert face - radius < result.C_h < face  # ahead of the face by less than a head radius
    segment, point = surface.contact_point(c, result.theta, 0.5)
    assert segment == 1  # the bumper's top, (−0.08, 0.48) to (−0.03, 0.62) above the ground
    assert 0.48 < point[1] + 0.72 < 0.62 and face < point[0] < -0.03
    trajectory = model.trajectory(frames=2)
    head = trajectory.head_x[-1], trajectory.head_y[-1]
    assert math.dist(head, point) == pytest.approx(radius, abs=1e-9)
    flight = simulate_flight(c, 0.5, surface=surface)
    assert flight.contact and flight.theta == pytest.approx(result.theta, rel=1e-8)
    assert flight.head_x == pytest.approx(result.C_h, rel=1e-7)
    # the head centre alone has nothing to land on: it comes down in front of the car, to
    # the ground first
    centre = ImpactModel(**{**inputs, "contact": "centre"})
    assert centre.solve().status == "head_on_ground"
    flight = simulate_flight(centre.collision(), 0.5, surface=centre.surface())
    assert flight.ground_time < flight.time
    flight = simulate_flight(centre.collision(), 0.5, surface=centre.surface())
    assert flight.contact and flight.head_x < face + 1e-6


def test_the_solid_reaches_down_from_the_front_of_the_profile():
    """profile_gap, as the envelope: beside the bumper face and below its foot the gap is
    the distance from the face, not from the foot."""
    points = shipped_profiles()["large_saloon"].relative_points()  # face x = −0.08, foot −0.5
    assert profile_gap(points, -0.16, -0.8, 0.0) == pytest.approx(0.08)
    assert profile_gap(points, -0.16, -0.8, 0.1) == pytest.approx(-0.02)


STEP = CarProfile(
    [(0.0, 0.75), (0.6, 0.75), (1.6, 1.75), (2.6, 1.75)], ("bonnet", "windscreen", "roof")
)
"""A flat bonnet 0.6 m long, a 45° windscreen 1 m high, a flat roof: geometry by hand."""


def test_wrap_distance_along_a_hand_made_profile():
    model = ImpactModel(profile=STEP)
    curves = model.curves(np.linspace(3.0, 25.0, 45))
    hit = curves.head_contact
    assert {"bonnet", "windscreen"} <= set(curves.region[hit])
    for i in np.nonzero(hit)[0]:
        c_h = curves.C_h[i]  # centre contact: the head centre is on the profile
        if curves.region[i] == "bonnet":
            expected = 0.75 + c_h
        elif curves.region[i] == "windscreen":
            expected = 0.75 + 0.6 + (c_h - 0.6) * math.sqrt(2.0)
        else:
            expected = 0.75 + 0.6 + math.sqrt(2.0) + (c_h - 1.6)
        assert curves.wrap_distance[i] == pytest.approx(expected, abs=1e-9)
        rise = np.interp(c_h, STEP.points[:, 0], STEP.points[:, 1]) - 0.75
        assert curves.secant_wrap_distance[i] == pytest.approx(0.75 + math.hypot(c_h, rise))
    # on the flat bonnet the closed form with α = 0 gives the same contact
    flat = ImpactModel(bonnet_angle=0.0).curves(curves.impact_speed)
    on_bonnet = curves.region == "bonnet"
    assert np.allclose(curves.theta[on_bonnet], flat.theta[on_bonnet], rtol=1e-9)


def test_the_head_passes_over_a_low_shallow_car():
    """The α = 6°, d_b = 0.65 m case of the model's limits (docs/model.md): no contact above
    about 17.4 m/s."""
    line = CarProfile.from_secant(0.65, 6.0)
    result = ImpactModel(profile=line, impact_speed=20.0).solve()
    assert result.status == "no_contact" and result.region == "none"
    assert math.isnan(result.wrap_distance)
    assert line.name in result.warnings[0]
    assert (
        not ImpactModel(bonnet_height=0.65, bonnet_angle=6.0, impact_speed=20.0)
        .solve()
        .head_contact
    )


def test_a_head_that_starts_inside_the_profile_is_outside_the_model():
    bull_bar = CarProfile(
        [(-0.3, 0.0), (-0.3, 2.2), (-0.25, 2.2), (0.0, 0.75), (1.0, 0.9)],
        ("bumper", "bumper", "bumper", "bonnet"),
    )
    result = ImpactModel(profile=bull_bar).solve()
    assert result.status == "outside_model" and not result.head_contact
    assert "inside the car's profile" in result.warnings[-1]


def test_the_dive_pitches_the_profile_about_the_bonnet_edge():
    profile = shipped_profiles()["saloon_1980s"]
    braked = ImpactModel(profile=profile, braking=7.85)
    d_alpha, d_drop = braked.car().pitch(7.85)
    result = braked.solve(8.0)
    assert result.bonnet_height == pytest.approx(profile.bonnet_height + d_drop)
    assert result.bonnet_angle == pytest.approx(profile.nominal_angle + math.degrees(d_alpha))
    undived = ImpactModel(profile=profile, braking=7.85, dive=False).solve(8.0)
    assert result.theta != pytest.approx(undived.theta, rel=1e-6)
    assert braked.surface().pitch(braked.collision()) == pytest.approx(d_alpha, abs=1e-12)
    still = ImpactModel(profile=profile, braking=7.85, dive=False)
    assert still.surface().pitch(still.collision()) == 0.0


def test_infer_segments_names_a_shipped_profile_like_its_file():
    for profile in shipped_profiles().values():
        assert infer_segments(profile.points) == profile.segments, profile.name


def test_shipped_profiles_have_notes_and_usable_geometry():
    profiles = shipped_profiles()
    assert set(profiles) == {
        "saloon_1980s",
        "small_hatchback",
        "large_saloon",
        "suv",
        "one_box_van",
    }
    for profile in profiles.values():
        assert "representative" in profile.note.lower()
        assert profile.bonnet_edge[0] == 0.0
        assert {"bonnet", "windscreen", "roof"} <= set(profile.segments)


@pytest.mark.parametrize(
    ("points", "segments", "message"),
    [
        ([(0, 0.7)], None, "2 to 500 points"),
        ([(0, 0.7 + i * 1e-3) for i in range(501)], None, "2 to 500 points"),
        ([(0, 0.7), (1, float("nan"))], None, "point 2 is not a finite number"),
        ([(0, 700), (1000, 800)], None, "not millimetres"),
        ([(0, 0.7), (1, -0.2)], None, "below the ground"),
        ([(0, 0.7), (1, 0.8)], ("hood",), "unknown segment name 'hood'"),
        ([(0, 0.7), (1, 0.8)], ("bonnet", "roof"), "needs 1 segment names"),
        ([(0, 0.2), (0, 0.7)], ("bumper",), "no bonnet leading edge"),
        ([(0, 0.7), (1, 0.8), (1.1, 0.5)], ("bonnet", "bumper"), "must all come before"),
        ([(0, 0.7), (1, 0.8), (1, 0.8)], None, "the same"),
        ([(0, 0.7), (1, 1.0), (1, 0.5), (0.5, 1.2)], None, "crosses itself"),
        ([[0, "a"], [1, 0.8]], None, "must be numbers"),
        ([(0, 0.7, 1), (1, 0.8, 1)], None, "two columns"),
    ],
)
def test_invalid_profiles_say_why(points, segments, message):
    with pytest.raises(ProfileError, match=message):
        CarProfile(points, segments)


def test_the_origin_moves_below_the_bonnet_edge():
    profile = CarProfile([(4.9, 0.3), (5.0, 0.75), (6.0, 0.9)], ("bumper", "bonnet"))
    assert profile.bonnet_edge.tolist() == [0.0, 0.75]
    assert profile.arc_length[1] == pytest.approx(0.3 + math.hypot(0.1, 0.45))


GRID_SPEEDS = np.array([0.1, 0.3, 0.8, 1.5, 3.0, 6.0, 12.0, 25.0, 60.0])


@pytest.mark.parametrize(
    ("height", "bonnet_height", "angle", "braking"),
    list(itertools.product((0.9, 1.1, 1.67, 2.2), (0.2, 0.6, 1.0), (0.0, 10.0, 35.0), (0.0, 7.85))),
)
def test_the_secant_profile_route_agrees_with_the_closed_form(
    height, bonnet_height, angle, braking
):
    """Status and outputs of the closed form and of CarProfile.from_secant with the profile
    contact agree over a grid, the head coming down in front of the bonnet edge included.
    They may differ only where the head crosses the line's extension ahead of the car and
    then reaches the car's front only after the braked car has stopped, or never: the closed
    form says head_in_front, the profile route car_stopped, no_contact or head_on_ground
    (the head passes the car's front face down to the ground), all without outputs."""
    inputs = {"pedestrian_height": height, "braking": braking}
    closed = ImpactModel(bonnet_height=bonnet_height, bonnet_angle=angle, **inputs)
    line = CarProfile.from_secant(bonnet_height, angle, length=4.0)
    numeric = ImpactModel(profile=line, **inputs)
    a, b = closed.curves(GRID_SPEEDS), numeric.curves(GRID_SPEEDS)
    differ = a.status != b.status
    pairs = set(zip(a.status[differ], b.status[differ], strict=True))
    assert pairs <= {
        ("head_in_front", "car_stopped"),
        ("head_in_front", "no_contact"),
        ("head_in_front", "head_on_ground"),
    }
    for name in PER_SPEED:
        x, y = getattr(a, name), getattr(b, name)
        assert np.array_equal(np.isnan(x), np.isnan(y)), name
        assert np.allclose(x, y, rtol=1e-6, atol=1e-6, equal_nan=True), name
    in_front = a.status == "head_in_front"
    for speed in GRID_SPEEDS[in_front & ~differ]:
        flight = simulate_flight(closed.collision(), speed)
        assert flight.contact and flight.head_x < 0
