"""Property tests over the whole input bounds: never an unexplained exception or NaN."""

import math

import numpy as np
import param
from hypothesis import given, settings
from hypothesis import strategies as st

from model import ImpactModel
from model.impact import Quantity
from model.profile_io import shipped_profiles
from model.simulate import simulate_flight
from model.solution import PER_SPEED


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
    values = [getattr(result, name) for name in PER_SPEED]
    if result.head_contact:
        assert all(math.isfinite(v) for v in values), result
        assert result.status == "contact"
    else:
        assert result.warnings, "no head contact must say why"
        assert result.status in ("no_contact", "car_stopped", "outside_model")
        assert math.isnan(result.C_h)


@settings(max_examples=500)
@given(INPUTS)
def test_solve_always_explains_itself(inputs):
    result = ImpactModel(**inputs).solve()
    assert_explained(result)
    if result.status != "outside_model":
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
    if not curves.head_contact.all():
        assert curves.warnings


@settings(max_examples=200)
@given(INPUTS)
def test_first_contact_matches_the_integrated_flight(inputs):
    """Over the whole input space, the closed-form first root (or the profile contact) is
    where the integrated flight first meets the line (or the profile)."""
    model = ImpactModel(**inputs)
    result = model.solve()
    if result.status == "outside_model":
        return
    flight = simulate_flight(model.collision(), model.impact_speed, surface=model.surface())
    if result.head_contact:
        assert flight.contact and not flight.car_stopped
        assert np.isclose(result.theta, flight.theta, rtol=1e-7)
        assert np.isclose(result.C_h, flight.head_x, rtol=1e-6, atol=1e-9)
    elif result.status == "car_stopped":
        assert flight.car_stopped
    else:
        assert not flight.contact
