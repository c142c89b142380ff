"""The car the side view draws (dashboard/car_drawing.py): wheels under the car's surface and
above the ground, the schematic car following the secant line to the head contact."""

import itertools
import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dashboard.animation import profile_points
from dashboard.car_drawing import (
    MIN_WHEEL_SHARE,
    WHEEL_CLEARANCE,
    WHEEL_RADIUS,
    profile_car,
    secant_car,
)
from model import ImpactModel
from model.presets import car_presets, preset_inputs, preset_profile
from model.profile_io import shipped_profiles

PRESETS = sorted(car_presets())


def circle(x, y, radius, count=2000):
    angle = np.linspace(0.0, 2 * np.pi, count, endpoint=False)
    return x + radius * np.cos(angle), y + radius * np.sin(angle)


def surface_height(line: np.ndarray, x):
    """The height of an x-monotone surface `line` (n, 2) over `x` [m]; NaN outside it."""
    return np.interp(x, line[:, 0], line[:, 1], left=np.nan, right=np.nan)


def distance_to_polyline(line: np.ndarray, point) -> float:
    """Brute force: the distance from `point` to `line` sampled every 0.1 mm."""
    pieces = [
        np.linspace(a, b, max(2, int(np.hypot(*(b - a)) / 1e-4)))
        for a, b in itertools.pairwise(line)
    ]
    return float(np.hypot(*(np.vstack(pieces) - point).T).min())


def assert_under(wheels, line: np.ndarray, gap: float = 0.0):
    """No point of any wheel is above the surface `line`, beyond its ends or below ground."""
    for x, y, radius in wheels:
        px, py = circle(x, y, radius)
        assert py.min() >= -1e-12
        below = surface_height(line, px) - py
        assert not np.isnan(below).any(), "a wheel reaches beyond the car"
        assert below.min() >= gap * (1 - 1e-6) - 1e-12


@settings(max_examples=300)
@given(
    st.sampled_from(PRESETS),
    st.floats(0.2, 1.6),
    st.floats(0.0, 60.0),
    st.floats(0.0, 12.0),
    st.floats(0.0, 4.0),
)
def test_no_wheel_of_the_schematic_car_rises_above_its_secant_line_or_sinks_below_ground(
    preset, bonnet_height, bonnet_angle, braking, contact_x
):
    inputs = preset_inputs(preset) | {
        "bonnet_height": bonnet_height,
        "bonnet_angle": bonnet_angle,
        "braking": braking,
    }
    model = ImpactModel(**inputs)
    c = model.collision()  # after the dive
    car = secant_car(c.bonnet_height, c.tan_alpha, contact_x, model.wheelbase, model.overhang)
    # the secant line itself, from the bonnet edge (the wrap-around line's corner) back to
    # the windscreen base, is an independent bound on the part of a wheel under it
    screen_x = max(1.3, contact_x)
    for x, y, radius in car.wheels:
        px, py = circle(x, y, radius)
        under = (px >= 0) & (px <= screen_x)
        secant = c.bonnet_height + px[under] * c.tan_alpha
        assert np.all(py[under] <= secant - WHEEL_CLEARANCE * (1 - 1e-6))
        assert px.min() > 0.0  # behind the wrap-around line up from the ground at x = 0
        assert radius >= MIN_WHEEL_SHARE * WHEEL_RADIUS
    assert_under(car.wheels, car.top[2:], WHEEL_CLEARANCE)  # from the bonnet edge back
    axles = [model.overhang, model.overhang + model.wheelbase]
    drawn_or_noted = sorted([x for x, _, _ in car.wheels] + [x for x, text in car.notes
                                                             if "left out" in text])  # fmt: skip
    assert drawn_or_noted == pytest.approx(axles)


@settings(max_examples=60)
@given(st.sampled_from(PRESETS), st.floats(0.0, 12.0))
def test_no_wheel_of_a_shipped_profile_rises_above_the_dived_profile(preset, braking):
    profile = shipped_profiles()[preset_profile(preset)]
    model = ImpactModel(**preset_inputs(preset) | {"profile": profile, "braking": braking})
    points = profile_points(model.collision(), model.surface())
    car = profile_car(points, profile.wheels)
    assert_under(car.wheels, points[profile.p0_index :], WHEEL_CLEARANCE)
    assert len(car.wheels) == 2  # the shipped cars' wheels all fit


def test_the_presets_wheels_are_drawn_full_size_on_the_secant_line():
    for preset in PRESETS:
        model = ImpactModel(**preset_inputs(preset))
        c = model.collision()
        car = secant_car(c.bonnet_height, c.tan_alpha, 0.0, model.wheelbase, model.overhang)
        assert [r for _, _, r in car.wheels] == [WHEEL_RADIUS] * 2 and car.notes == ()


@settings(max_examples=60)
@given(st.floats(0.9, 2.2), st.floats(2.0, 25.0), st.floats(0.2, 1.6), st.floats(0.0, 40.0))
def test_the_schematic_car_follows_the_secant_line_to_the_contact_point(
    stature, speed, bonnet_height, bonnet_angle
):
    model = ImpactModel(
        pedestrian_height=stature,
        impact_speed=speed,
        bonnet_height=bonnet_height,
        bonnet_angle=bonnet_angle,
    )
    result, c = model.solve(), model.collision()
    if not result.head_contact:
        return
    car = secant_car(c.bonnet_height, c.tan_alpha, result.C_h, model.wheelbase, model.overhang)
    contact = np.array([result.C_h, c.bonnet_height + result.C_h * c.tan_alpha])
    assert distance_to_polyline(car.top, contact) < 1e-4
    bonnet = car.top[2:4]  # the bonnet edge to the windscreen base: the secant line
    assert bonnet[1, 0] >= result.C_h


def test_at_a_bonnet_edge_of_0_2_m_the_wheels_keep_out_of_the_bonnet_and_the_wrap_line(board):
    """Regression: the wheels stuck up through the bonnet and the wrap-around line crossed
    the front wheel."""
    board.model.bonnet_height = 0.2
    view = board.side_view
    wrap = np.stack([view.wrap.data["x"], view.wrap.data["y"]], axis=1)
    wheels = view.wheels.data
    assert len(wheels["x"]) == 2
    for x, y, radius in zip(wheels["x"], wheels["y"], wheels["radius"], strict=True):
        assert distance_to_polyline(wrap, np.array([x, y])) > radius
    assert view.car_note.data["text"] == ["front wheel smaller (r 0.15 m), to fit"]


def test_at_2_2_m_stature_the_secant_contact_lies_on_the_drawn_bonnet(board):
    """Regression: the contact was drawn behind the drawn windscreen base, inside the car."""
    board.model.pedestrian_height = 2.2
    view = board.side_view
    contact = np.array([view.contact.data["x"][0], view.contact.data["y"][0]])
    car = np.stack([view.car.data["x"], view.car.data["y"]], axis=1)
    assert contact[0] > 1.3  # behind the windscreen base drawn before
    assert distance_to_polyline(car, contact) < 1e-4


def test_an_uploaded_profile_without_wheels_has_none_and_one_with_them_has_its_own(board):
    """Regression: an uploaded 2.5 m car got the preset's wheels, the rear one behind it."""
    shape = board.controls.car_shape
    text = "x,y\n-0.05,0.3\n0,0.7\n0.9,0.85\n1.4,1.15\n1.7,1.3\n2.5,1.35\n"
    shape.upload.param.update(filename="short.csv", value=text.encode())
    assert board.model.profile.points[-1, 0] == 2.5
    assert board.side_view.wheels.data["x"] == []
    assert "no wheels drawn" in shape.message.object
    car = {
        "points": [[-0.05, 0.3], [0, 0.7], [0.9, 0.85], [1.4, 1.15], [1.7, 1.3], [2.5, 1.35]],
        "wheel_centres": [[0.7, 0.28], [2.1, 0.28]],
        "wheel_radius": 0.28,
    }
    shape.upload.param.update(filename="wheeled.json", value=json.dumps(car).encode())
    wheels = board.side_view.wheels.data
    assert wheels["x"] == [0.7, 2.1] and wheels["radius"] == [0.28, 0.28]
    assert "2 wheel(s) of 0.28 m radius" in shape.message.object
