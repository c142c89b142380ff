"""The figures' descriptions say what the curves hold: their extremes, their ends and the
marker, checked against the model's curves and its solution at one speed."""

import re

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from dashboard.describe import curve_description, side_view_description, speed_text
from dashboard.plots import PLOTS
from model import ImpactModel
from model.profile_io import shipped_profiles

NUMBER = r"(-?\d+(?:\.\d+)?)"


def points(text: str) -> list[tuple[float, float]]:
    """Every '<value> <unit> at <speed> m/s' of a description, as (speed, value)."""
    found = re.findall(NUMBER + r"(?: [^ ,;]+)? at " + NUMBER + " m/s", text)
    return [(float(speed), float(value)) for value, speed in found]


def describe(curves, key: str, marker_speed: float, marker_value: float) -> str:
    spec = next(spec for spec in PLOTS if spec.key == key)
    values = curves.wrap_distance if key == "wrap" else getattr(curves, key)
    return curve_description(
        spec.title, curves.impact_speed, values, "m/s", spec.unit, 2, (marker_speed, marker_value)
    )


def test_the_head_contact_distance_is_said_to_rise_to_its_maximum_then_fall():
    model = ImpactModel()
    curves = model.curves()
    at_speed = model.solve()  # the model's own solution at 10 m/s, not read from the curve
    text = describe(curves, "C_h", model.impact_speed, at_speed.C_h)
    assert "2–25 m/s" in text and "rises from" in text and "then falls" in text
    (start, v0), (top, v_top), (end, v_end) = points(text)
    best = int(np.nanargmax(curves.C_h))
    assert top == round(curves.impact_speed[best], 1)
    assert v_top == round(float(np.nanmax(curves.C_h)), 2)
    assert (start, end) == (2.0, 25.0)
    assert v0 == round(float(curves.C_h[0]), 2) and v_end == round(float(curves.C_h[-1]), 2)
    assert text.endswith(f"marker at 10 m/s, {at_speed.C_h:.3f} m.")


def test_a_falling_curve_is_said_to_fall_from_its_first_to_its_last_value():
    curves = ImpactModel().curves()
    text = describe(curves, "t_hc", 10.0, float("nan"))
    assert "falls from" in text and "rises" not in text
    (_, first), (_, last) = points(text)
    assert first == round(float(curves.t_hc[0]), 2) > last == round(float(curves.t_hc[-1]), 2)
    assert text.endswith("marker at 10 m/s, no value there.")


def test_speeds_without_head_contact_are_said_as_the_span_with_values():
    model = ImpactModel(bonnet_angle=6.0, bonnet_height=0.65)
    curves = model.curves()
    contact = curves.impact_speed[np.isfinite(curves.C_h)]
    assert 0 < contact.size < curves.impact_speed.size  # the setting has a gap
    text = describe(curves, "C_h", 20.0, float("nan"))
    span = f"values only from {speed_text(contact[0])} to {speed_text(contact[-1])} m/s"
    assert span in text


def test_a_curve_without_any_value_says_so():
    curves = ImpactModel(pedestrian_height=0.9).curves()
    assert not np.isfinite(curves.C_h).any()
    assert "no value at any speed" in describe(curves, "C_h", 10.0, float("nan"))


@given(
    st.lists(st.floats(-50, 50, allow_nan=False), min_size=3, max_size=40),
    st.sampled_from([0, 1, 2, 3]),
)
def test_the_said_extreme_is_the_highest_or_lowest_value(values, digits):
    speeds = np.linspace(2.0, 25.0, len(values))
    text = curve_description("y", speeds, values, "m/s", "m", digits, (10.0, values[0]))
    said = [value for _, value in points(text)]
    shown = lambda value: float(f"{value:.{digits}f}")  # noqa: E731
    if "stays at" in text:
        assert shown(min(values)) == shown(values[0]) == shown(values[-1])
        return
    assert said[0] == shown(values[0]) and said[-1] == shown(values[-1])
    if "rises from" in text and "then falls" in text:
        assert said[1] == shown(max(values))
    elif "falls from" in text and "then rises" in text:
        assert said[1] == shown(min(values))
    for value in said:
        assert shown(min(values)) <= value <= shown(max(values))


def test_the_side_view_says_where_when_and_how_hard_the_head_strikes():
    model = ImpactModel()
    result = model.trajectory(frames=5).result
    text = side_view_description(result, "km/h", model.pedestrian_height, "1980s saloon")
    solved = model.solve()  # the solution, not the flight's result
    assert "at impact speed 36 km/h" in text
    assert f"{solved.C_h:.2f} m behind" in text and f"{solved.t_hc * 1e3:.0f} ms" in text
    assert f"at {solved.V_t * 3.6:.2f} km/h." in text
    profile = next(iter(shipped_profiles().values()))
    on_profile = ImpactModel(profile=profile).solve()
    text = side_view_description(on_profile, "m/s", 1.75, profile.name)
    assert f"on the {on_profile.region}" in text
    outside = ImpactModel(pedestrian_height=0.9).solve()
    assert side_view_description(outside, "m/s", 0.9, "car").endswith(
        "no head contact for these inputs."
    )
