"""body_penetration: against the brute force on the integrated flight, hand-checked cases,
the warning and its properties."""

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from model.batch import solve_batch
from model.impact_model import ImpactModel
from model.penetration import (
    BODY_PARTS,
    HIP_BAND,
    HIP_JOINT,
    WARNING_DEPTH,
    _best_candidate,
    _pieces,
    _travel,
    _undived,
    body_part,
    body_penetration,
    body_point,
    car_depth,
    flight_rows,
    pose_depth,
)
from model.presets import car_presets, preset_inputs, preset_profile
from model.profile_io import load_profile
from model.simulate import flight_penetration, simulate_flight
from model.solution import CONTACT, with_penetration

AGREEMENT = 1e-6
"""Closed form against brute force [m]."""


def preset_model(preset: str, with_profile: bool, **inputs) -> ImpactModel:
    profile = load_profile(preset_profile(preset)) if with_profile else None
    return ImpactModel(**preset_inputs(preset), profile=profile, **inputs)


def assert_agrees(model: ImpactModel, speeds) -> int:
    """Closed form and brute force agree at every speed with head contact; returns how
    many speeds had the body inside the car."""
    curves = model.curves(speeds)
    collision, surface = model.collision(), model.surface()
    inside = 0
    for speed, depth, status in zip(speeds, curves.body_penetration, curves.status, strict=True):
        if status != CONTACT:
            assert math.isnan(depth)
            continue
        brute = flight_penetration(collision, speed, surface)
        assert abs(brute.depth - depth) <= AGREEMENT, (speed, depth, brute.depth)
        inside += depth > 0
    return inside


def agrees_up_to_the_flights_contact(model: ImpactModel, speed: float) -> float:
    """body_penetration up to the integrated flight's head contact, whatever the speed's
    status, against the brute force; returns the depth [m]."""
    collision, surface = model.collision(), model.surface()
    flight = simulate_flight(collision, speed, surface=surface)
    theta = np.array([flight.theta])
    depth = body_penetration(collision, np.array([speed]), theta, surface).depth[0]
    brute = flight_penetration(collision, speed, surface)
    assert abs(depth - brute.depth) <= AGREEMENT, (depth, brute.depth)
    return depth


FAST_CASES = list(itertools.product((False, True), ("side", "front"), (0.0, 7.85)))


@pytest.mark.parametrize(("with_profile", "orientation", "braking"), FAST_CASES)
def test_default_car_agrees_with_the_integrated_flight(with_profile, orientation, braking):
    model = preset_model(
        "1980s saloon (paper)", with_profile, orientation=orientation, braking=braking
    )
    assert assert_agrees(model, np.array([3.0, 4.0, 12.0])) >= 1


SWEEP_CASES = list(itertools.product(car_presets(), (False, True), ("side", "front"), (0.0, 7.85)))


@pytest.mark.slow
@pytest.mark.parametrize(("preset", "with_profile", "orientation", "braking"), SWEEP_CASES)
def test_every_preset_and_profile_agrees_with_the_integrated_flight(
    preset, with_profile, orientation, braking
):
    model = preset_model(preset, with_profile, orientation=orientation, braking=braking)
    assert_agrees(model, np.array([2.0, 3.0, 5.0, 8.0, 12.0, 18.0, 25.0]))


def kink_depth(result, alpha):
    """Hand lower bound at head contact on the secant line, without the dive: the head
    centre is on the line at (C_h, C_h tanα); the body below it runs at θ from vertical,
    steeper than the line when θ + α < 90°, so the point u below the head is
    u cos(θ + α) under the line and C_h − u sinθ behind the front face; both are equal at
    u = C_h / (cos(θ + α) + sinθ)."""
    steep = math.cos(result.theta + alpha)
    u = result.C_h / (steep + math.sin(result.theta))
    return u, u * steep


def test_slow_impact_clearly_passes_through_the_bonnet():
    model = ImpactModel(impact_speed=3.0)
    result = model.solve()
    u, bound = kink_depth(result, math.radians(model.bonnet_angle))
    assert result.status == CONTACT
    assert u < model.pedestrian().head_arm + model.pedestrian().cg_height  # on the body
    assert bound > 0.1
    assert result.body_penetration >= bound - 1e-12
    assert result.body_penetration > WARNING_DEPTH
    assert any("passes up to" in warning for warning in result.warnings)


def test_fast_impact_clearly_stays_outside():
    """At 20 m/s the body has turned past the line's normal by the head strike (θ + α >
    90°), and earlier it is still ahead of the car: nothing of it is inside."""
    model = ImpactModel(impact_speed=20.0)
    result = model.solve()
    assert result.theta + math.radians(model.bonnet_angle) > math.pi / 2
    assert result.body_penetration == 0.0
    assert not any("passes up to" in warning for warning in result.warnings)
    assert flight_penetration(model.collision(), 20.0).depth == 0.0


def test_car_depth_by_hand():
    model = ImpactModel(bonnet_height=0.75, bonnet_angle=0.0)
    rows = flight_rows(model.collision(), np.array([10.0]))
    # below the flat bonnet 0.1 m, 0.5 m behind P0: the bonnet is the nearest surface
    assert car_depth(rows, None, np.array([0.5]), np.array([-0.1]))[0] == pytest.approx(0.1)
    # 0.05 m behind the front face, 0.3 m below P0
    assert car_depth(rows, None, np.array([0.05]), np.array([-0.3]))[0] == pytest.approx(0.05)
    # just above the ground, well inside
    assert car_depth(rows, None, np.array([1.0]), np.array([-0.74]))[0] == pytest.approx(0.01)
    assert car_depth(rows, None, np.array([-0.2]), np.array([-0.3]))[0] < 0  # ahead of it
    assert car_depth(rows, None, np.array([0.5]), np.array([0.2]))[0] < 0  # above it


def test_profile_depth_by_hand():
    """The saloon's profile: a point 5 cm straight below the middle of a bonnet segment is
    about 5 cm cos(slope) deep; a point above the profile is outside."""
    profile = load_profile("saloon_1980s")
    model = ImpactModel(profile=profile)
    rows = flight_rows(model.collision(), np.array([10.0]))
    points = profile.relative_points()
    k = profile.segments.index("bonnet") + 1
    (ax, ay), (bx, by) = points[k], points[k + 1]
    mid_x, mid_y = (ax + bx) / 2, (ay + by) / 2
    slope = math.atan2(by - ay, bx - ax)
    inside = car_depth(rows, model.surface(), np.array([mid_x]), np.array([mid_y - 0.05]))
    assert inside[0] == pytest.approx(0.05 * math.cos(slope), rel=1e-9)
    outside = car_depth(rows, model.surface(), np.array([mid_x]), np.array([mid_y + 0.05]))
    assert outside[0] < 0


def test_body_parts_by_height_along_the_body():
    stature = 1.8
    heights = np.array([0.1, HIP_JOINT - HIP_BAND - 0.01, HIP_JOINT, HIP_JOINT + HIP_BAND + 0.01])
    names = body_part(heights * stature, stature)
    assert list(names) == ["legs", "legs", "hip", "torso"]
    assert set(BODY_PARTS) == {"legs", "hip", "torso"}


def test_warning_names_the_part_the_time_and_the_depth():
    curves = ImpactModel().curves()
    deep = curves.body_penetration > WARNING_DEPTH
    assert deep.any() and not deep.all()
    assert set(curves.status[deep]) == {CONTACT}, "the status stays contact"
    (sentence,) = [w for w in curves.warnings if "into the car" in w]
    worst = int(np.nanargmax(curves.body_penetration))
    assert f"{curves.body_penetration[worst]:.2f} m" in sentence
    low, high = curves.impact_speed[deep].min(), curves.impact_speed[deep].max()
    assert f"from {low:.3g} to {high:.3g} m/s" in sentence
    assert any(f"The {part} passes" in sentence for part in BODY_PARTS)
    assert " ms after the primary impact" in sentence


def test_no_warning_below_the_threshold():
    result = ImpactModel(impact_speed=12.0).solve()
    assert 0.0 <= result.body_penetration <= WARNING_DEPTH
    assert not any("into the car" in w for w in result.warnings)


def test_batch_gives_it_and_can_leave_it_out():
    speeds = np.array([3.0, 12.0])
    batch = solve_batch(impact_speed=speeds)
    curves = ImpactModel().curves(speeds)
    np.testing.assert_allclose(batch["body_penetration"], curves.body_penetration, atol=1e-9)
    assert "body_penetration" not in solve_batch(False, impact_speed=speeds)


def test_no_head_contact_gives_nan():
    result = ImpactModel(braking=7.85, impact_speed=2.0).solve()
    assert result.status != CONTACT and math.isnan(result.body_penetration)


MODELS = st.builds(
    dict,
    pedestrian_height=st.floats(1.0, 2.1),
    orientation=st.sampled_from(["side", "front"]),
    bonnet_height=st.floats(0.4, 0.9),
    bonnet_angle=st.floats(0.0, 30.0),
    braking=st.sampled_from([0.0, 7.85]),
    impact_speed=st.floats(2.0, 25.0),
)


@settings(max_examples=40)
@given(MODELS)
def test_depth_is_non_negative_and_at_least_the_hand_bound(inputs):
    model = ImpactModel(dive=False, **inputs)
    result = model.solve()
    if result.status != CONTACT:
        assert math.isnan(result.body_penetration)
        return
    assert result.body_penetration >= 0.0
    pedestrian = model.pedestrian()
    alpha = math.radians(model.bonnet_angle)
    if result.theta + alpha < math.pi / 2:
        u, bound = kink_depth(result, alpha)
        above_ground = result.C_h * math.tan(alpha) - u * math.cos(result.theta)
        if u <= pedestrian.head_arm + pedestrian.cg_height and above_ground > -model.bonnet_height:
            assert result.body_penetration >= min(bound, above_ground + model.bonnet_height) - 1e-9


@settings(max_examples=20)
@given(MODELS, st.floats(1.0, 3.0))
def test_a_car_lowered_out_of_the_way_is_never_entered(inputs, drop):
    """Depth at any point is below its height under the car's top: a car whose top is
    `drop` m below the lowest the body goes is never entered (car_depth < 0 there)."""
    model = ImpactModel(dive=False, **inputs)
    rows = flight_rows(model.collision(), np.array([inputs["impact_speed"]]))
    x = np.linspace(-1.0, 3.0, 50)
    alpha = math.radians(model.bonnet_angle)
    y = x * math.tan(alpha) + drop  # points above the bonnet line and the front face
    assert np.all(car_depth(rows, None, x, y) < 0)


@pytest.mark.parametrize("car", [None, "suv", "one_box_van"])
def test_pose_depth_is_the_densely_sampled_depth_where_inside(car):
    """Per frame, the exact deepest point along the body against a dense sampling of it:
    never below it, and within the sampling's spacing of it where the body is inside."""
    model = ImpactModel(impact_speed=5.0, profile=car and load_profile(car))
    result, collision = model.solve(), model.collision()
    theta = np.linspace(0.0, result.theta, 25)
    exact = pose_depth(collision, 5.0, theta, model.surface())
    rows = {k: v[:, None] for k, v in flight_rows(collision, np.full(theta.size, 5.0)).items()}
    along = np.linspace(rows["feet"][0, 0], rows["head"][0, 0], 20001)
    x, y = body_point(rows, theta[:, None], along[None, :])
    sampled = car_depth(rows, model.surface(), x, y).max(axis=1)
    inside = sampled > 0
    assert inside.any()
    spacing = along[1] - along[0]
    assert np.all(exact[inside] >= sampled[inside] - 1e-12)
    assert np.all(exact[inside] <= sampled[inside] + spacing)
    assert np.max(exact) <= result.body_penetration + 1e-9, "the frames sample the flight"


def test_a_profile_of_fewer_pieces_than_the_local_search_takes_agrees_with_the_flight():
    """Regression: a two-point outline (one piece behind P0, fewer than the NEAREST pieces
    the search keeps) raised IndexError in solve()."""
    from model.profile import CarProfile

    model, speeds = ImpactModel(profile=CarProfile([(0.0, 0.7), (1.0, 0.8)])), [2.0, 4.0, 10.0]
    assert (model.curves(speeds).status == CONTACT).all()  # so every speed is compared
    assert_agrees(model, speeds)


def test_the_steps_give_the_curves_own_depths_and_curves_can_leave_it_out():
    from model.penetration import penetration_steps

    model = ImpactModel(profile=load_profile("suv"))
    speeds = np.linspace(2.0, 25.0, 13)
    full, without = model.curves(speeds), model.curves(speeds, penetration=False)
    assert np.isnan(without.body_penetration).all()
    assert not any("into the car" in w for w in without.warnings)
    np.testing.assert_array_equal(without.theta, full.theta)
    theta = np.where(without.head_contact, without.theta, np.nan)
    steps = penetration_steps(model.collision(), speeds, theta, model.surface(), chunks=3)
    shares = []
    while True:
        try:
            shares.append(next(steps))
        except StopIteration as stop:
            found = stop.value
            break
    assert shares == [1 / 3, 2 / 3, 1.0]
    np.testing.assert_array_equal(found.depth, full.body_penetration)
    completed = with_penetration(model.collision(), without, found, model.surface())
    np.testing.assert_array_equal(completed.body_penetration, full.body_penetration)
    assert completed.warnings == full.warnings
    assert any("into the car" in w for w in completed.warnings)


@pytest.mark.parametrize("car", [None, "suv", "saloon_1980s"])
def test_a_subnormal_dive_overflows_nothing_and_changes_nothing(car):
    """Regression: braking 1e-310 m/s² dives the car by a subnormal angle, which turned the
    upright body at θ = 0 so that the two vertical rays' lines differed by a subnormal slope
    along it, and their crossing overflowed (RuntimeWarning in the page's first frame). The
    depths are those of the car that does not dive at all."""
    import warnings

    profile = car and load_profile(car)
    theta = np.linspace(0.0, 0.5, 6)
    still = ImpactModel(profile=profile, braking=0.0, impact_speed=5.0, dive=False)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        model = ImpactModel(profile=profile, braking=1e-310, impact_speed=5.0)
        assert 0.0 < abs(model.collision().pitch) < 1e-300
        depth = pose_depth(model.collision(), 5.0, theta, model.surface())
        curves = model.curves(np.array([3.0, 5.0, 12.0]))
        if car is not None:  # the candidates against every piece, as the frames took them
            rows = flight_rows(model.collision(), np.full(theta.size, 5.0))
            starts, steps, corners = _pieces(rows, model.surface())
            every = np.broadcast_to(corners, (theta.size, *corners.shape))
            a = np.stack(_undived(rows, *body_point(rows, theta, 0.0)), -1)
            turned = theta + rows["pitch"]
            u = np.stack([np.sin(turned), np.cos(turned)], -1)
            along = _best_candidate(a, u, starts, steps, every, rows["feet"], rows["head"])[1]
            inside = along > 0
            np.testing.assert_allclose(along[inside], depth[inside], atol=1e-12)
    expected = pose_depth(still.collision(), 5.0, theta, still.surface())
    np.testing.assert_allclose(depth, expected, atol=1e-12)
    flat = still.curves(np.array([3.0, 5.0, 12.0]))
    np.testing.assert_allclose(curves.body_penetration, flat.body_penetration, atol=1e-9)


def test_a_flat_bonnet_whose_depth_barely_changes_over_the_flight_agrees_with_it():
    """Regression (found by hypothesis): on a flat bonnet at 2 m/s the body stays nearly
    as deep over a stretch of the flight; the secant line's search kept halving every cell
    of that stretch, ran out of memory and was killed."""
    model = ImpactModel(
        pedestrian_height=2.0, bonnet_height=0.5, bonnet_angle=0.0, braking=0.0, dive=False
    )
    assert assert_agrees(model, np.array([2.0, 2.5])) == 2


@settings(max_examples=30)
@given(MODELS)
def test_the_secant_lines_search_finds_the_deepest_of_a_dense_sweep_of_poses(inputs):
    """The search over θ against the exact depth along the body (`pose_depth`) at 20,001
    poses: never below their deepest, and above it by no more than a body point can move
    in half their spacing (the depth changes no faster)."""
    model = ImpactModel(**inputs)
    result = model.solve()
    if result.status != CONTACT:
        return
    collision, speed = model.collision(), inputs["impact_speed"]
    theta = np.linspace(0.0, result.theta, 20001)
    dense = max(pose_depth(collision, speed, theta).max(), 0.0)
    travel = _travel(flight_rows(collision, np.array([speed])), np.array([result.theta]))[0]
    assert result.body_penetration >= dense - 1e-9
    assert result.body_penetration <= dense + travel * (theta[1] - theta[0]) / 2 + 1e-9


@st.composite
def car_profiles(draw):
    """A car profile: one bumper point ahead of and below the bonnet leading edge P0, then
    1 to 6 points rearwards, rising or falling at up to 40° or flat (a random bonnet,
    windscreen and roof); the model's bonnet angles rule out some (`model_on`)."""
    from model.profile import CarProfile

    p0 = draw(st.floats(0.5, 1.1))
    front = (draw(st.floats(-0.2, 0.0)), draw(st.floats(0.1, p0 - 0.05)))
    steps = draw(st.lists(st.floats(0.1, 1.2), min_size=1, max_size=6))
    slope = st.floats(-0.3, 0.84) | st.just(0.0)  # flat bonnets too, of several pieces
    slopes = draw(st.lists(slope, min_size=len(steps), max_size=len(steps)))
    heights = np.maximum(p0 + np.cumsum(np.multiply(slopes, steps)), 0.05)
    rear = np.stack([np.cumsum(steps), heights], 1)
    points = np.concatenate([[front, (0.0, p0)], rear])
    return CarProfile(points, ("bumper",) + ("bonnet",) * len(steps))


def model_on(profile, **inputs) -> ImpactModel:
    """The model on this profile, the example rejected when the model does not take it."""
    from hypothesis import assume

    from model.profile import ProfileError

    try:
        return ImpactModel(profile=profile, **inputs)
    except ProfileError:
        assume(False)


PROFILE_MODELS = st.builds(
    dict,
    pedestrian_height=st.floats(1.0, 2.1),
    orientation=st.sampled_from(["side", "front"]),
    braking=st.sampled_from([0.0, 7.85]),
)


@settings(max_examples=12)
@given(car_profiles(), PROFILE_MODELS, st.lists(st.floats(2.0, 25.0), min_size=2, max_size=2))
def test_random_profiles_agree_with_the_integrated_flight(profile, inputs, speeds):
    """The search on a profile (the rows deepest at an end of the flight and the rest) against
    the brute force on the integrated flight, on random cars, bodies and speeds."""
    assert_agrees(model_on(profile, **inputs), np.array(speeds))


SHIPPED = ("saloon_1980s", "small_hatchback", "large_saloon", "suv", "one_box_van")


@settings(max_examples=40)
@given(
    car_profiles() | st.sampled_from(SHIPPED).map(load_profile),
    PROFILE_MODELS,
    st.floats(2.0, 25.0),
)
def test_a_profiles_search_finds_the_deepest_of_a_dense_sweep_of_poses(profile, inputs, speed):
    """On a profile, the search over θ against the exact depth along the body (`pose_depth`)
    at 4,001 poses: never below their deepest where the body is inside, and above it by no
    more than a body point can move in half their spacing (on random cars and the shipped
    ones)."""
    model = model_on(profile, impact_speed=speed, **inputs)
    result = model.solve()
    if result.status != CONTACT:
        return
    collision, surface = model.collision(), model.surface()
    theta = np.linspace(0.0, result.theta, 4001)
    dense = max(pose_depth(collision, speed, theta, surface).max(), 0.0)
    travel = _travel(flight_rows(collision, np.array([speed])), np.array([result.theta]))[0]
    if dense <= 1e-9:
        assert result.body_penetration <= travel * (theta[1] - theta[0]) / 2 + 1e-9
        return
    assert result.body_penetration >= dense - 1e-9
    assert result.body_penetration <= dense + travel * (theta[1] - theta[0]) / 2 + 1e-9


@pytest.mark.parametrize("car", ["suv", "one_box_van", "saloon_1980s"])
def test_a_body_that_only_grazes_the_car_agrees_with_the_integrated_flight(car):
    """Either side of the fastest speed at which the body still enters the car (found by
    bisection on the curves), where the depth falls to nothing: a grazing body, and one
    that stays outside."""
    model = ImpactModel(profile=load_profile(car))
    speeds = np.linspace(2.0, 25.0, 93)
    depth = model.curves(speeds).body_penetration
    last = int(np.nonzero(depth > 0)[0].max())
    low, high = speeds[last], speeds[min(last + 1, speeds.size - 1)]
    for _ in range(30):
        middle = 0.5 * (low + high)
        low, high = (
            (middle, high) if model.curves([middle]).body_penetration[0] > 0 else (low, middle)
        )
    grazing = model.curves([low]).body_penetration[0]
    assert 0.0 < grazing < 1e-3
    assert assert_agrees(model, np.array([low, high + 1e-3])) == 1


def test_a_body_deepest_only_at_the_head_contact_agrees_with_the_integrated_flight():
    """Regression (found by hypothesis): a tall pedestrian at 2 m/s on the saloon's profile,
    whose grid starts only from the head contact, left no rows for the primary impact's own
    search, which raised IndexError on them."""
    model = ImpactModel(profile=load_profile("saloon_1980s"), pedestrian_height=2.0)
    assert assert_agrees(model, np.array([2.0])) == 1


def test_a_short_deepest_stretch_mid_flight_agrees_with_the_integrated_flight():
    """Regression (found by the dense sweep of poses on random profiles): on a 12.5 cm
    bonnet a 1 m pedestrian at 2 m/s is deepest for a short stretch a quarter into the
    flight, between two poses of the coarse grid; the golden-section search started from
    that grid found 0.109 m of the 0.122 m (it starts from the finer grid now). The head
    reaches the ground (0.43 s) before the profile's rear end (1.45 s, 10 m below the
    ground), so the speed's status is head_on_ground: the search is checked up to that
    contact directly."""
    from model.profile import CarProfile

    profile = CarProfile(
        np.array([[-0.125, 0.125], [0.0, 0.5], [0.125, 0.5]]), ("bumper", "bonnet")
    )
    model = ImpactModel(profile=profile, pedestrian_height=1.0, braking=0.0)
    assert model.solve(2.0).status == "head_on_ground"
    assert agrees_up_to_the_flights_contact(model, 2.0) > 0.1


def test_a_body_that_goes_deeper_again_after_the_impact_agrees_with_the_integrated_flight():
    """Regression (found by the dense sweep of poses on random profiles): on a 12.5 cm
    bonnet behind a long sloping bumper the body starts 0.086 m inside, comes out a little
    and goes in again to 0.156 m a fifth into the flight; the coarse grid's three best
    poses all lay by the primary impact, which was taken as deepest (the grid now has to
    fall away from that end too). The head reaches the ground before the car, so the
    speed's status is head_on_ground: the search is checked up to the flight's contact."""
    from model.profile import CarProfile

    profile = CarProfile(
        np.array([[-0.1875, 0.25], [0.0, 0.5], [0.125, 0.5]]), ("bumper", "bonnet")
    )
    model = ImpactModel(profile=profile, pedestrian_height=1.0, braking=0.0)
    assert model.solve(2.0).status == "head_on_ground"
    assert agrees_up_to_the_flights_contact(model, 2.0) > 0.1


GRID_MISSES = [
    # deepest at the head contact (0.0288 m); the grid, 8 and 14 points along the body,
    # missed the kink there and took a mid-flight maximum of 0.0238 m
    ([(-0.08, 0.75), (0.0, 0.5), (0.62, 0.5), (1.24, 0.5)], 1.15, 7.85, 3.6),
    # 7.4 mm deep a fifth into the flight; every grid pose seemed outside: 0 m found
    ([(-0.065, 0.6), (0.0, 0.5), (0.48, 0.5), (1.2, 0.5), (1.9, 0.5), (2.2, 0.5)], 1.13, 0.0, 11.0),
    # a second maximum mid-flight just deeper than the grid's best: 0.1535 of 0.1545 m
    ([(-0.13, 0.15), (0.0, 0.78), (0.86, 1.49)], 1.9, 0.0, 17.0),
]


@pytest.mark.parametrize(("points", "stature", "braking", "speed"), GRID_MISSES)
def test_the_grid_misranking_poses_along_the_body_agrees_with_the_integrated_flight(
    points, stature, braking, speed
):
    """Regression (found by a long run of the dense sweep of poses on flat bonnets, front
    impacts): the grid over the flight sampled the body at a few points, which can miss
    the deepest point along it by far more than the depths compared, so the golden-section
    search started from the wrong poses, up to 5 mm short. The grid takes the depth exactly
    along the body now."""
    from model.profile import CarProfile

    profile = CarProfile(np.array(points), ("bumper",) + ("bonnet",) * (len(points) - 2))
    model = ImpactModel(
        profile=profile, pedestrian_height=stature, orientation="front", braking=braking
    )
    assert assert_agrees(model, np.array([speed])) == 1


def test_a_point_outside_as_near_a_reflex_corner_as_to_its_pieces_is_outside():
    """Regression (found by the property test against the integrated flight, run long): on
    a bonnet that rises by 0.4 nm behind 0.83 m (a reflex corner of nearly 180°), a point of
    the body above the car was as near that corner as to the end of a piece, and a corner
    counted as inside wherever it was nearest: the frames' depth was 0.054 m too deep at
    18 m/s, and the search on the exact grid took it. A corner counts only on the car's
    side of both pieces it joins."""
    from model.profile import CarProfile

    points = [(-0.126, 0.529), (0.0, 0.695), (0.83, 0.695), (1.23, 0.695 + 4e-10), (3.54, 0.695)]
    profile = CarProfile(np.array(points), ("bumper",) + ("bonnet",) * 3)
    model = ImpactModel(profile=profile, pedestrian_height=1.555, orientation="front", braking=7.85)
    speed, collision = 18.0, model.collision()
    theta = np.linspace(0.0, model.curves([speed]).theta[0], 41)
    exact = pose_depth(collision, speed, theta, model.surface())
    rows = {k: v[:, None] for k, v in flight_rows(collision, np.full(theta.size, speed)).items()}
    along = np.linspace(rows["feet"][0, 0], rows["head"][0, 0], 20001)
    sampled = car_depth(rows, model.surface(), *body_point(rows, theta[:, None], along)).max(1)
    assert np.all(exact <= sampled + (along[1] - along[0]))
    assert assert_agrees(model, np.array([speed])) == 1
