"""A sweep over any input equals solve() at each of its values."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from model import ImpactModel
from model.profile_io import load_profile
from model.solution import PER_SPEED
from model.sweep import PROFILE_SET, SWEEPABLE

from .test_properties import INPUTS


@st.composite
def sweeps(draw):
    """Inputs over the full bounds, a numeric input the inputs allow sweeping, and 1–6 of
    its values within its bounds."""
    inputs = draw(INPUTS)
    names = [n for n in SWEEPABLE if inputs["profile"] is None or n not in PROFILE_SET]
    name = draw(st.sampled_from(names))
    low, high = ImpactModel.param[name].bounds
    values = draw(st.lists(st.floats(low, high), min_size=1, max_size=6))
    return inputs, name, values


def assert_same(got, want, label):
    assert (math.isnan(got) and math.isnan(want)) or math.isclose(
        got, want, rel_tol=1e-9, abs_tol=1e-12
    ), (label, got, want)


@settings(max_examples=60)
@given(sweeps())
def test_sweep_equals_solve_at_each_value(case):
    inputs, name, values = case
    swept = ImpactModel(**inputs).sweep(name, values)
    assert swept.over == name and list(swept.values) == values
    for i, value in enumerate(values):
        single = ImpactModel(**{**inputs, name: value}).solve()
        assert swept.status[i] == single.status and swept.region[i] == single.region
        assert swept.head_contact[i] == single.head_contact
        for output in ("impact_speed", *PER_SPEED, "bonnet_height", "bonnet_angle", "h"):
            assert_same(getattr(swept, output)[i], getattr(single, output), (output, i))


def test_sweep_has_the_output_names_of_curves():
    model = ImpactModel()
    curve_names = set(model.curves([10.0]).to_dict())
    assert curve_names <= set(model.sweep("car_mass", [900.0, 1500.0]).to_dict())


def test_sweep_over_impact_speed_is_the_curves():
    model = ImpactModel(braking=7.85)
    speeds = np.linspace(2, 25, 40)
    swept, curves = model.sweep("impact_speed", speeds), model.curves(speeds)
    assert swept.C_h == pytest.approx(curves.C_h, rel=1e-9, nan_ok=True)


def test_sweep_explains_every_value_without_head_contact():
    swept = ImpactModel().sweep("pedestrian_height", [1.0, 1.05, 1.7])
    assert list(swept.head_contact) == [False, False, True]
    assert len(swept.warnings) == 1
    assert "2 of 3 values of pedestrian_height (1 to 1.05 m" in swept.warnings[0]
    assert "outside this model" in swept.warnings[0]


@pytest.mark.parametrize(
    ("name", "values", "says"),
    [
        ("height", [1.7], "cannot sweep 'height': choose a numeric input"),
        ("orientation", ["side"], "cannot sweep 'orientation'"),
        ("x" * 500, [1.0], "cannot sweep 'xxxxxxxx"),
        ("car_mass", [], "must be a non-empty one-dimensional list (kg)"),
        ("car_mass", [[1000.0, 1200.0]], "non-empty one-dimensional"),
        ("car_mass", ["heavy"], "values of car_mass must be numbers in kg"),
        ("car_mass", [1000.0, math.nan], "finite numbers from 300 to 5000 kg, not nan"),
        ("bonnet_angle", [10.0, 95.0], "from 0 to 60 deg, not 95"),
        ("braking", [math.inf], "not inf"),
    ],
)
def test_bad_sweeps_say_what_is_wrong_in_one_line(name, values, says):
    with pytest.raises(ValueError) as error:
        ImpactModel().sweep(name, values)
    message = str(error.value)
    assert says in message and "\n" not in message and len(message) < 400


def test_no_sweep_over_what_a_profile_sets():
    model = ImpactModel(profile=load_profile("suv"))
    with pytest.raises(ValueError, match="cannot sweep bonnet_height with a car profile"):
        model.sweep("bonnet_height", [0.7, 0.8])


@settings(max_examples=60)
@given(sweeps())
def test_each_warning_gives_solves_reason_at_the_first_value_of_its_status(case):
    """The reasons are found without building a model at each value (the sweep's speed-up):
    they are still solve()'s words at the first value of each status."""
    inputs, name, values = case
    swept = ImpactModel(**inputs).sweep(name, values)
    kinds = list(dict.fromkeys(s for s in swept.status if s != "contact"))
    assert len(swept.warnings) == len(kinds)
    for kind, sentence in zip(kinds, swept.warnings, strict=True):
        first = values[list(swept.status).index(kind)]
        why = ImpactModel(**{**inputs, name: first}).solve().warnings
        assert sentence.endswith(f": {why[0]}" if why else ")."), (kind, sentence, why)
