"""Property tests over the whole input bounds: never an unexplained exception or NaN."""

import json
import math

import numpy as np
import param
from hypothesis import given, settings
from hypothesis import strategies as st

from model import ImpactModel
from model.batch import SCALAR_INPUTS, solve_batch
from model.export import to_json_value
from model.impact_model import Quantity
from model.profile_io import shipped_profiles
from model.simulate import simulate_flight
from model.solution import CONTACT, OUTSIDE_MODEL, PER_SPEED, STATUSES, Status


def _strategy(parameter):
    if isinstance(parameter, Quantity):
        low, high = parameter.bounds
        value = st.floats(low, high, allow_nan=False)
        return st.none() | value if parameter.allow_None else value
    if isinstance(parameter, param.Selector):
        return st.sampled_from(parameter.objects)
    if isinstance(parameter, param.ClassSelector):  # the car profile
        return st.sampled_from([None, *shipped_profiles().values()])
    return st.booleans()


INPUTS = st.fixed_dictionaries(
    {
        name: _strategy(parameter)
        for name, parameter in ImpactModel.param.objects().items()
        if name != "name"
    }
)


def assert_explained(result):
    """head_contact never comes with a non-finite output; every NaN output comes with a
    status other than contact and a sentence in `warnings`."""
    values = [getattr(result, name) for name in PER_SPEED]
    assert result.status in STATUSES
    if result.head_contact:
        assert all(math.isfinite(v) for v in values), result
        assert result.status == CONTACT
        assert result.wrap_distance >= 0, "the head lands on the car, above the ground"
        if result.region == "secant":
            assert result.C_h >= 0, "on the secant line the car starts at the bonnet edge"
    else:
        assert result.warnings, "no head contact must say why"
        assert result.status != CONTACT
        assert math.isnan(result.C_h)
    if any(math.isnan(v) for v in values):
        assert not result.head_contact and result.warnings


def assert_curves_explained(curves):
    """assert_explained for every speed of a curves result."""
    values = np.array([getattr(curves, name) for name in PER_SPEED])
    assert np.array_equal(curves.head_contact, curves.status == CONTACT)
    assert np.isfinite(values[:, curves.head_contact]).all()
    assert np.all(curves.wrap_distance[curves.head_contact] >= 0)
    assert np.all(curves.C_h[curves.region == "secant"] >= 0)
    if np.isnan(values).any():
        assert not curves.head_contact[np.isnan(values).any(axis=0)].any() and curves.warnings


@settings(max_examples=500)
@given(INPUTS)
def test_solve_always_explains_itself(inputs):
    result = ImpactModel(**inputs).solve()
    assert_explained(result)
    if result.status != OUTSIDE_MODEL:
        assert math.isfinite(result.V_ph) and math.isfinite(result.omega)


@settings(max_examples=150)
@given(INPUTS, st.lists(st.floats(0.1, 60.0), min_size=1, max_size=40))
def test_curves_agree_with_solve(inputs, speeds):
    model = ImpactModel(**inputs)
    curves = model.curves(speeds)
    assert curves.impact_speed.shape == (len(speeds),)
    for index in range(0, len(speeds), 7):
        single = model.solve(speeds[index])
        assert single.status == curves.status[index]
        for name in PER_SPEED:
            expected, got = getattr(single, name), getattr(curves, name)[index]
            assert (math.isnan(expected) and math.isnan(got)) or math.isclose(
                got, expected, rel_tol=1e-12, abs_tol=1e-12
            )
    assert_curves_explained(curves)


@settings(max_examples=200)
@given(INPUTS)
def test_first_contact_matches_the_integrated_flight(inputs):
    """Over the whole input space, the closed-form first root (or the profile contact) is
    where the integrated flight first meets the line (or the profile)."""
    model = ImpactModel(**inputs)
    result = model.solve()
    if result.status == OUTSIDE_MODEL:
        return
    flight = simulate_flight(model.collision(), model.impact_speed, surface=model.surface())
    if result.status == "head_in_front":
        assert flight.contact
        front = 0.0  # P0, the front of the secant line; a profile's, pitched by the dive:
        if model.profile is not None:
            pitch = model.collision().alpha - math.radians(model.profile.nominal_angle)
            front = model.profile.placed(pitch)[:, 0].min()
        assert flight.head_x < front + 1e-6, "the head comes down ahead of the car's front"
    elif result.head_contact:
        assert flight.contact and not flight.car_stopped
        assert np.isclose(result.theta, flight.theta, rtol=1e-7)
        assert np.isclose(result.C_h, flight.head_x, rtol=1e-6, atol=1e-9)
    elif result.status == "car_stopped":
        assert flight.car_stopped, "the flight meets the car no sooner than it stops"
    elif result.status == "head_on_ground":  # before the car stops and before any contact
        assert flight.ground_time < flight.stop_time
    else:
        assert not flight.contact


@settings(max_examples=60)
@given(st.lists(INPUTS, min_size=1, max_size=20))
def test_batch_always_explains_itself(rows):
    """The batch over the full bounds: head_contact only with finite outputs, every NaN
    output with a status other than contact."""
    shared = {name: rows[0][name] for name in SCALAR_INPUTS}
    columns = {
        name: np.array([row[name] for row in rows], dtype=float)
        for name in rows[0]
        if name not in SCALAR_INPUTS and all(row[name] is not None for row in rows)
    }
    batch = solve_batch(**columns, **shared)
    values = np.array([batch[name] for name in PER_SPEED])
    assert set(batch["status"]) <= set(STATUSES)
    assert np.array_equal(batch["head_contact"], batch["status"] == CONTACT)
    assert np.isfinite(values[:, batch["head_contact"]]).all()
    assert not batch["head_contact"][np.isnan(values).any(axis=0)].any()


def test_a_status_is_its_name_to_strings_json_and_arrays():
    result = ImpactModel().solve()
    curves = ImpactModel().curves([5.0, 10.0])
    assert isinstance(result.status, Status) and result.status is Status.CONTACT
    assert result.status == "contact" and f"{result.status}" == "contact"
    assert json.loads(json.dumps(to_json_value(result.to_dict())))["status"] == "contact"
    assert curves.status.tolist() == ["contact", "contact"]
    assert [Status(name) for name in curves.status] == [CONTACT, CONTACT]
