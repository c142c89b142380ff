"""Monte Carlo input distributions and bands (model/uncertainty.py)."""

import numpy as np
import pytest

from model import ImpactModel
from model import uncertainty as mc
from model.anthropometry import BODY_MASS_INDEX
from model.uncertainty import (
    BODY_MASS_INDEX_BOUNDS,
    DISTRIBUTED,
    InputDistributions,
    Normal,
    Relative,
    Tolerance,
    Uniform,
    bands,
    nan_quantiles,
    sample_inputs,
    sample_outputs,
)

WIDE = InputDistributions(
    pedestrian_height=Normal(1.70, 1.0),
    body_mass_index=Normal(25.0, 30.0),
    cg_ratio=Normal(0.57, 0.5),
    gyration_ratio=Uniform(0.12, 0.4),
    half_width=Relative(2.0),
    half_depth=Relative(2.0),
    head_radius=Relative(2.0),
    bonnet_height=Tolerance(1.0),
    bonnet_angle=Tolerance(50.0),
    braking=Normal(6.0, 20.0),
)

ZERO_SPREAD = InputDistributions(
    pedestrian_height=Normal(1.67, 0.0),
    body_mass_index=Normal(BODY_MASS_INDEX, 0.0),
    cg_ratio=Normal(0.57, 0.0),
    gyration_ratio=Normal(0.227, 0.0),
    half_width=Relative(0.0),
    half_depth=Relative(0.0),
    head_radius=Relative(0.0),
    bonnet_height=Tolerance(0.0),
    bonnet_angle=Tolerance(0.0),
    braking=Tolerance(0.0),
)


def arrays(samples):
    return {name: value for name, value in samples.items() if np.ndim(value)}


def test_same_seed_same_samples_other_seed_other_samples():
    first, again = sample_inputs(n=500, seed=7), sample_inputs(n=500, seed=7)
    other = sample_inputs(n=500, seed=8)
    assert arrays(first).keys() == arrays(again).keys()
    for name, values in arrays(first).items():
        assert np.array_equal(values, again[name])
        assert not np.array_equal(values, other[name])


def test_each_input_has_its_own_stream():
    """Changing the braking distribution leaves every other input's draws unchanged."""
    plain = sample_inputs(n=300, seed=3)
    braked = sample_inputs(
        n=300, seed=3, distributions=InputDistributions(braking=Uniform(0.0, 7.85))
    )
    assert np.ndim(plain["braking"]) == 0 and braked["braking"].shape == (300,)
    for name, values in arrays(plain).items():
        assert np.array_equal(values, braked[name]), name


def test_default_samples_look_like_adults():
    samples = sample_inputs(n=20_000, seed=1)
    stature = samples["pedestrian_height"]
    assert stature.mean() == pytest.approx(1.70, abs=0.005)
    assert stature.std() == pytest.approx(0.09, abs=0.005)
    bmi = samples["pedestrian_mass"] / stature**2
    assert np.median(bmi) == pytest.approx(25.0, abs=0.2)
    assert np.ndim(samples["car_mass"]) == 0  # the car's mass is known
    assert np.abs(samples["bonnet_height"] - 0.75).max() <= 0.02
    assert np.abs(samples["bonnet_angle"] - 10.0).max() <= 1.5
    # sizes follow the drawn stature: half width / stature centred on the reference ratio
    assert np.median(samples["half_width"] / stature) == pytest.approx(0.17 / 1.67, rel=0.01)


@pytest.mark.parametrize("nominal", [{}, {"bonnet_height": 0.21, "bonnet_angle": 59.0}])
def test_wide_distributions_stay_within_the_model_bounds(nominal):
    samples = sample_inputs(nominal, WIDE, n=5000, seed=2)
    for name, values in arrays(samples).items():
        low, high = ImpactModel.param[name].bounds
        assert values.min() >= low and values.max() <= high, name
        assert values.std() > 0, name
    bmi = samples["pedestrian_mass"] / samples["pedestrian_height"] ** 2
    assert bmi.min() >= BODY_MASS_INDEX_BOUNDS[0] - 1e-9
    assert bmi.max() <= BODY_MASS_INDEX_BOUNDS[1] + 1e-9


def test_fixing_keeps_the_nominal_value():
    distributions = InputDistributions().fixing(["pedestrian_height", "pedestrian_mass"])
    samples = sample_inputs({"pedestrian_height": 1.85, "pedestrian_mass": 90}, distributions, 50)
    assert samples["pedestrian_height"] == 1.85 and samples["pedestrian_mass"] == 90
    assert samples["half_width"].mean() == pytest.approx(0.17 * 1.85 / 1.67, rel=0.05)
    assert set(distributions.sampled()) == set(DISTRIBUTED) - {
        "pedestrian_height",
        "body_mass_index",
        "braking",
    }
    assert InputDistributions.fixed().sampled() == []


@pytest.mark.parametrize(
    ("make", "says"),
    [
        (lambda: Normal(1.7, -0.1), "sd must be"),
        (lambda: Normal(float("nan"), 0.1), "mean must be finite"),
        (lambda: Uniform(2.0, 1.0), "low ≤ high"),
        (lambda: Tolerance(float("nan")), "plus_minus must be"),
        (lambda: Relative(float("inf")), "sd must be"),
        (lambda: sample_inputs(n=0), "whole number > 0"),
        (lambda: sample_inputs(n=2.5), "whole number > 0"),
        (lambda: sample_inputs({"car_mass": -5}, n=10), "car_mass"),
        (lambda: sample_inputs({"no_such_input": 1}, n=10), "unknown model input"),
        (
            lambda: sample_inputs(distributions=InputDistributions(braking=Uniform(0, 20)), n=9),
            "braking: range 0 to 20 goes outside the model's bounds 0 to 12",
        ),
        (lambda: bands(speeds=[5.0, -1.0], n=10), r"from 0\.1 to 60 m/s, not -1"),
    ],
)
def test_bad_distributions_and_inputs_raise_a_clear_value_error(make, says):
    with pytest.raises(ValueError, match=says):
        make()


@pytest.mark.parametrize("nominal", [{}, {"orientation": "front", "braking": 7.85}])
@pytest.mark.parametrize("distributions", [ZERO_SPREAD, InputDistributions.fixed()])
def test_zero_spread_reproduces_the_nominal_curve(nominal, distributions):
    """The limit case: with no spread every band collapses onto the nominal curve."""
    speeds = np.linspace(1.0, 30.0, 59)
    result = bands(nominal, speeds, n=20, seed=0, distributions=distributions)
    curves = ImpactModel(**nominal).curves(speeds)
    for name in mc.BAND_OUTPUTS:
        expected = getattr(curves, name)
        assert np.array_equal(result.nominal[name], expected, equal_nan=True)
        for row in result.quantiles[name]:
            assert row == pytest.approx(expected, rel=1e-9, nan_ok=True), name
    assert np.array_equal(result.contact_fraction, curves.head_contact.astype(float))


def test_bands_are_ordered_and_contain_the_nominal_curve():
    result = bands(n=2000, seed=4)
    smooth = (result.speeds >= 3.0) & (result.contact_fraction > 0.9)
    assert smooth.sum() > 30
    for name in mc.BAND_OUTPUTS:
        q = result.quantiles[name][:, smooth]
        assert np.all(np.diff(q, axis=0) >= 0), name
        assert np.all(q[0] < q[-1]), name  # a real spread
        nominal = result.nominal[name][smooth]
        assert np.all(result.quantile(name, 0.05)[smooth] <= nominal), name
        assert np.all(nominal <= result.quantile(name, 0.95)[smooth]), name
    assert np.all((result.contact_fraction >= 0) & (result.contact_fraction <= 1))


def test_bands_are_reproducible_by_seed():
    first, again = bands(n=300, seed=11), bands(n=300, seed=11)
    other = bands(n=300, seed=12)
    assert np.array_equal(first.quantiles["C_h"], again.quantiles["C_h"], equal_nan=True)
    assert not np.array_equal(first.quantiles["C_h"], other.quantiles["C_h"], equal_nan=True)


def test_quantiles_are_over_the_samples_with_head_contact():
    """Where some samples have no contact, the bands describe those that do."""
    speeds = np.array([5.0, 25.0])
    nominal = {"bonnet_angle": 6.0, "bonnet_height": 0.65}
    sampled = sample_outputs(nominal, speeds, n=400, seed=5)
    result = bands(nominal, speeds, n=400, seed=5)
    contact = sampled["head_contact"][:, 1]
    assert 0 < contact.mean() < 1
    assert result.contact_fraction[1] == contact.mean()
    assert result.quantile("C_h", 0.5)[1] == np.median(sampled["C_h"][contact, 1])


def test_chunked_evaluation_equals_one_batch():
    speeds = np.linspace(2.0, 25.0, 7)
    whole = sample_outputs(None, speeds, n=50, seed=9)
    steps = mc.sample_output_steps(None, speeds, n=50, seed=9, rows=20)  # 2 samples a chunk
    progress = []
    while True:
        try:
            progress.append(next(steps))
        except StopIteration as stop:
            chunked = stop.value
            break
    assert progress == [k * 2 / 50 for k in range(1, 26)]
    assert whole.keys() == chunked.keys() and {"C_h", "status"} <= whole.keys()
    for name, values in whole.items():
        numeric = values.dtype.kind == "f"
        assert np.array_equal(values, chunked[name], equal_nan=numeric), name


def test_nan_quantiles_match_numpy():
    values = np.random.default_rng(0).normal(size=(301, 6))
    values[values > 1.0] = np.nan
    values[:, 5] = np.nan
    got = nan_quantiles(values)
    with pytest.warns(RuntimeWarning):  # numpy warns about the all-NaN column
        expected = np.nanquantile(values, mc.LEVELS, axis=0)
    assert np.allclose(got, expected, equal_nan=True, rtol=1e-12)


def test_a_car_profile_sets_the_bonnet_so_its_tolerance_is_dropped():
    from model.profile_io import shipped_profiles

    nominal = {"profile": shipped_profiles()["saloon_1980s"]}
    samples = sample_inputs(nominal, n=100, seed=0)
    assert np.ndim(samples["bonnet_height"]) == 0 and np.ndim(samples["bonnet_angle"]) == 0
    assert samples["pedestrian_height"].shape == (100,)
    applied = InputDistributions().applying_to(samples)
    assert "bonnet_height" not in applied.sampled() and "cg_ratio" in applied.sampled()
    outputs = sample_outputs(nominal, [5.0, 10.0], n=100, seed=0)
    assert outputs["region"].shape == (100, 2) and outputs["status"].shape == (100, 2)
