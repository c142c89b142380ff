"""Wheels under a car's outline (model/wheels.py) and a profile's own wheels in its JSON."""

import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from model.presets import car_presets
from model.profile import CarProfile, ProfileError
from model.profile_io import profile_to_json, read_profile, shipped_profiles
from model.wheels import Wheels, room

from .cli_runs import refused_in_one_line


def circle(x, y, radius, count=3600):
    """`count` points on a circle [m]."""
    angle = np.linspace(0.0, 2 * np.pi, count, endpoint=False)
    return np.stack([x + radius * np.cos(angle), y + radius * np.sin(angle)], axis=1)


def outside(outline, points):
    """Whether any of `points` above the ground lies outside the region under the x-monotone
    `outline`: ahead of its front, behind its rear, or above it (brute force)."""
    up = points[points[:, 1] >= 0.0]
    x, y = up[:, 0], up[:, 1]
    beyond = (x < outline[0, 0]) | (x > outline[-1, 0])
    above = y > np.interp(x, outline[:, 0], outline[:, 1])
    return bool(np.any(beyond | above))


@st.composite
def outlines(draw):
    """An x-monotone outline, 2 to 8 points, 0.05 to 2 m high, up to 5 m long."""
    steps = draw(st.lists(st.floats(0.1, 1.5), min_size=1, max_size=7))
    heights = draw(st.lists(st.floats(0.05, 2.0), min_size=len(steps) + 1,
                            max_size=len(steps) + 1))  # fmt: skip
    return np.stack([np.concatenate([[0.0], np.cumsum(steps)]), heights], axis=1)


@given(outlines(), st.floats(0.0, 1.0), st.floats(0.05, 0.6), st.floats(0.0, 0.06))
def test_the_room_for_a_wheel_is_the_largest_that_stays_under_the_outline(
    outline, where, largest, clearance
):
    x = outline[-1, 0] * where
    radius = room(outline, x, 0.0, largest, clearance)
    assert 0.0 <= radius <= largest
    if radius > 0:  # the wheel, grown by the clearance, lies under the outline
        assert not outside(outline, circle(x, radius, radius + clearance * (1 - 1e-9)))
    if radius < largest:  # a wheel 1 mm larger would not
        bigger = min(radius + 1e-3, largest)
        assert outside(outline, circle(x, bigger, bigger + clearance))


def test_a_wheel_standing_higher_has_its_room_above_that():
    flat = np.array([[0.0, 1.0], [4.0, 1.0]])
    assert room(flat, 2.0, 0.0, 0.6, 0.0) == pytest.approx(0.5, abs=1e-12)
    assert room(flat, 2.0, 0.2, 0.6, 0.0) == pytest.approx(0.4, abs=1e-12)
    assert room(flat, 2.0, 0.0, 0.6, 0.1) == pytest.approx(0.45, abs=1e-12)
    assert room(flat, 0.3, 0.0, 0.6, 0.0) == pytest.approx(0.3, abs=1e-12)  # the front edge
    assert room(flat, 5.0, 0.0, 0.6, 0.0) == 0.0  # behind the car


@pytest.mark.parametrize("name", sorted(car_presets()))
def test_each_shipped_profile_has_its_presets_wheels_standing_on_the_ground(name):
    preset = car_presets()[name]
    wheels = shipped_profiles()[preset["profile"]].wheels
    front, rear = wheels.centres
    assert front[0] == pytest.approx(preset["overhang"], abs=1e-12)
    assert rear[0] - front[0] == pytest.approx(preset["wheelbase"], abs=1e-12)
    assert front[1] == rear[1] == wheels.radius


@pytest.mark.parametrize("name", sorted(shipped_profiles()))
def test_a_profile_with_wheels_reads_back_from_its_json(name):
    original = shipped_profiles()[name]
    copy = read_profile(profile_to_json(original).encode(), f"{name}.json")
    assert copy.wheels == original.wheels
    assert np.array_equal(copy.points, original.points)


def test_the_wheels_move_with_the_origin_to_below_the_bonnet_edge():
    profile = CarProfile(
        [(0.0, 0.3), (0.3, 0.7), (1.3, 0.85), (1.8, 1.2), (3.6, 1.3)],
        wheels=Wheels(((1.1, 0.3), (3.0, 0.3)), 0.3),
    )
    assert np.allclose(profile.wheels.centres, [(0.8, 0.3), (2.7, 0.3)], rtol=0, atol=1e-12)
    assert "wheel_centres" not in CarProfile([(0, 0.7), (1, 0.8)]).to_dict()


CAR = {"points": [[-0.05, 0.3], [0, 0.7], [0.9, 0.85], [1.4, 1.15], [1.7, 1.3], [3.5, 1.35]]}
BAD_WHEELS = [
    ({"wheel_radius": 0.3}, 'both "wheel_centres" and "wheel_radius"'),
    ({"wheel_centres": [[0.8, 0.3]]}, 'both "wheel_centres" and "wheel_radius"'),
    ({"wheel_centres": [[0.8, 0.3]], "wheel_radius": 0.05}, "radius is 0.05 m; give 0.15 to 0.6"),
    ({"wheel_centres": [[0.8, 0.3]], "wheel_radius": "big"}, '"wheel_radius" is not a number'),
    ({"wheel_centres": [[0.8, 0.3]], "wheel_radius": True}, '"wheel_radius" is not a number'),
    ({"wheel_centres": 0.8, "wheel_radius": 0.3}, '"wheel_centres" must be a list'),
    ({"wheel_centres": [[0.8]], "wheel_radius": 0.3}, "wheel centre 1 is not an"),
    ({"wheel_centres": [[0.8, "low"]], "wheel_radius": 0.3}, "wheel centre 1, y is not a"),
    ({"wheel_centres": [], "wheel_radius": 0.3}, "give 1 or 2 wheel centres"),
    ({"wheel_centres": [[0.8, 0.3]] * 3, "wheel_radius": 0.3}, "give 1 or 2 wheel centres"),
    ({"wheel_centres": [[0.8, 0.1]], "wheel_radius": 0.3}, "wheel 1 reaches 0.2 m below"),
    ({"wheel_centres": [[0.8, 0.3], [1.0, 0.3]], "wheel_radius": 0.3}, "wheels overlap"),
    ({"wheel_centres": [[2.8, 0.3], [0.8, 0.3]], "wheel_radius": 0.3}, "front to rear"),
    ({"wheel_centres": [[0.8, 0.6]], "wheel_radius": 0.3}, "wheel 1 (centre x = 0.8 m) sticks"),
    ({"wheel_centres": [[0.8, 0.3], [3.4, 0.3]], "wheel_radius": 0.3}, "wheel 2 (centre x = 3.4"),
]


@pytest.mark.parametrize(("fields", "message"), BAD_WHEELS)
def test_bad_wheel_fields_are_refused_in_one_line(fields, message):
    with pytest.raises(ProfileError) as error:
        read_profile(json.dumps(CAR | fields).encode(), "car.json")
    assert message in str(error.value) and "\n" not in str(error.value)


def test_a_nan_wheel_radius_is_refused():
    text = json.dumps(CAR | {"wheel_centres": [[0.8, 0.3]]})[:-1] + ', "wheel_radius": NaN}'
    with pytest.raises(ProfileError, match='"wheel_radius" is not a finite number'):
        read_profile(text.encode(), "car.json")


def test_good_wheel_fields_are_taken():
    fields = {"wheel_centres": [[0.8, 0.3], [2.9, 0.3]], "wheel_radius": 0.3}
    profile = read_profile(json.dumps(CAR | fields).encode(), "car.json")
    assert profile.wheels == Wheels(((0.8, 0.3), (2.9, 0.3)), 0.3)


def test_the_cli_refuses_a_profile_with_bad_wheels_in_one_line(tmp_path):
    path = tmp_path / "car.json"
    path.write_text(json.dumps(CAR | {"wheel_centres": [[0.8, 0.6]], "wheel_radius": 0.3}))
    assert "wheel 1 (centre x = 0.8 m) sticks" in refused_in_one_line(
        "solve", "--profile", str(path)
    )
