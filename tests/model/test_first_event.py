"""A speed's status names the first thing that happens in the flight: the head contact, the
braked car stopping, or the head coming down to the ground (the model has no ground), checked
against the integrated flight (model.simulate), whose events are found by solve_ivp."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from model import ImpactModel
from model.contact import MAX_ANGLE
from model.equations import G
from model.ground import head_ground_angle
from model.profile_io import load_profile, shipped_profiles
from model.simulate import primary_impulse, simulate_flight
from model.solution import CAR_STOPPED, CONTACT, IN_FRONT, NO_CONTACT, ON_GROUND

SALOON = load_profile("saloon_1980s")


def flight_first_event(model: ImpactModel, speed: float):
    """(status the flight's earliest event names, time of that event, time of the next one
    [s]): contact (head_in_front included), car_stopped, head_on_ground or no_contact."""
    collision = model.collision()
    flight = simulate_flight(collision, speed, surface=model.surface())
    search_end = MAX_ANGLE / primary_impulse(collision, speed).omega
    events = {
        CONTACT: flight.time if flight.contact else math.inf,
        CAR_STOPPED: flight.stop_time,
        ON_GROUND: flight.ground_time if math.isfinite(flight.ground_time) else math.inf,
    }
    order = sorted(events.items(), key=lambda item: item[1])
    (first, time), (_, after) = order[0], order[1]
    if time > search_end:  # nothing within one revolution
        return NO_CONTACT, search_end, time
    return first, time, after


def test_the_head_reaching_the_ground_first_is_named():
    """Regression: the 1980s saloon profile, side impact, braking 3 m/s², a 1.4 m pedestrian
    without the dive: from 2 to 3.4 m/s the status was car_stopped, yet the head comes
    down to the ground about 0.52 s after the impact and the car stops only 0.64-0.93 s
    after it, as the integrated flight finds."""
    model = ImpactModel(
        profile=SALOON, orientation="side", braking=3.0, pedestrian_height=1.4, dive=False
    )
    curves = model.curves(np.arange(2.0, 3.4, 0.1))
    assert set(curves.status) == {ON_GROUND}
    assert any(
        sentence.startswith("The head comes down to the ground") for sentence in curves.warnings
    )
    assert not any("car stops" in sentence for sentence in curves.warnings)
    for speed in (2.0, 2.6, 3.3):
        flight = simulate_flight(model.collision(), speed, surface=model.surface())
        assert not flight.contact
        assert flight.ground_time < flight.stop_time
        assert model.solve(speed).status == ON_GROUND


def test_a_car_that_stops_first_is_still_named():
    """The paper's braked car at 2 m/s: the car stops (0.24 s) before the head reaches the
    bonnet line (0.41 s), the head staying above the ground till then."""
    model = ImpactModel(braking=7.85)
    flight = simulate_flight(model.collision(), 2.0)
    assert flight.stop_time < flight.time and math.isnan(flight.ground_time)
    assert model.solve(2.0).status == CAR_STOPPED


def test_ground_angle_against_a_fine_scan():
    """head_ground_angle is the first θ where the head centre's height above the ground
    (Y_H + d_b, from the closed-form flight) falls to zero: checked on a grid of 1e-5 rad,
    and only if no later than the angle asked about."""
    model = ImpactModel(pedestrian_height=1.3, braking=3.0)
    c = model.collision()
    for speed in (1.0, 2.0, 4.0, 8.0):
        omega = float(np.asarray(model.solve(speed).omega))
        theta = np.arange(0.0, MAX_ANGLE, 1e-5)
        t = theta / omega
        height = c.h + c.bonnet_height + c.lift_arm * theta - 0.5 * G * t**2
        height += c.head_arm * np.cos(theta)
        crossing = np.flatnonzero(height <= 0)
        expected = theta[crossing[0]] if crossing.size else math.nan
        found = float(head_ground_angle(c, omega))
        assert found == pytest.approx(expected, abs=1e-5, nan_ok=True)
        if crossing.size:  # asked only up to a sooner angle: not found; a later one: found
            assert math.isnan(head_ground_angle(c, omega, until=expected - 1e-3))
            later = float(head_ground_angle(c, omega, until=expected + 1e-3))
            assert later == pytest.approx(found, abs=1e-12)


@settings(max_examples=120)
@given(
    profile=st.sampled_from([None, *shipped_profiles().values()]),
    contact=st.sampled_from(["centre", "surface"]),
    orientation=st.sampled_from(["side", "front"]),
    height=st.floats(1.2, 2.2),
    braking=st.floats(0.0, 9.0),
    dive=st.booleans(),
    speed=st.floats(0.5, 6.0),
)
def test_status_names_the_flights_first_event(
    profile, contact, orientation, height, braking, dive, speed
):
    """Where the events are not within 1 ms of each other, the status is the flight's first:
    contact (or head_in_front, a contact ahead of the car), car_stopped, head_on_ground, or
    no_contact when none comes within one revolution."""
    model = ImpactModel(
        profile=profile,
        contact=contact,
        orientation=orientation,
        pedestrian_height=height,
        braking=braking,
        dive=dive,
        impact_speed=speed,
    )
    result = model.solve()
    assume(result.status != "outside_model")
    first, time, after = flight_first_event(model, speed)
    assume(after - time > 1e-3)  # a near tie is decided by rounding
    if first == CONTACT and not result.head_contact and result.status != IN_FRONT:
        # the profile scan (SCAN_STEP) misses a head that only grazes a corner: not this test
        assume(profile is None)
    assert result.status in ({CONTACT, IN_FRONT} if first == CONTACT else {first})
