"""Monte Carlo input distributions and bands (model/uncertainty.py)."""

import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from model import ImpactModel
from model import uncertainty as mc
from model.anthropometry import BODY_MASS_INDEX
from model.profile_io import shipped_profiles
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
        (lambda: bands(values=[5.0, -1.0], n=10), r"from 0\.1 to 60 m/s, not -1"),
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
    smooth = (result.values >= 3.0) & (result.contact_fraction > 0.9)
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
    nominal = {"profile": shipped_profiles()["saloon_1980s"]}
    samples = sample_inputs(nominal, n=100, seed=0)
    assert np.ndim(samples["bonnet_height"]) == 0 and np.ndim(samples["bonnet_angle"]) == 0
    assert samples["pedestrian_height"].shape == (100,)
    applied = InputDistributions().applying_to(samples)
    assert "bonnet_height" not in applied.sampled() and "cg_ratio" in applied.sampled()
    outputs = sample_outputs(nominal, [5.0, 10.0], n=100, seed=0)
    assert outputs["region"].shape == (100, 2) and outputs["status"].shape == (100, 2)


# --- bands against another input (the axis `over`) ----------------------------------------


def brute_quantiles(columns: list[np.ndarray]) -> np.ndarray:
    """numpy's NaN-ignoring quantiles of each column of outputs (one array per axis value)."""
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # an all-NaN column
        return np.nanquantile(np.column_stack(columns), mc.LEVELS, axis=0)


def rows_of(samples: dict, n: int) -> list[dict]:
    """The n input sets of `sample_inputs`, one dict of plain values each."""
    return [{k: float(v[i]) if np.ndim(v) else v for k, v in samples.items()} for i in range(n)]


def test_bands_over_car_mass_equal_a_loop_of_sweeps_of_each_sample():
    """Brute force: each sampled input set swept over the car masses by `ImpactModel.sweep`,
    numpy's quantiles per mass (nothing drawn depends on the car's mass, so the samples are
    `sample_inputs`' own)."""
    nominal, grid, n = {"impact_speed": 9.0}, np.array([700.0, 1100.0, 1600.0, 2400.0]), 40
    result = bands(nominal, grid, n=n, seed=3, over="car_mass")
    rows = rows_of(sample_inputs(nominal, n=n, seed=3), n)
    swept = [ImpactModel(**row).sweep("car_mass", grid) for row in rows]
    assert result.over == "car_mass" and np.array_equal(result.values, grid)
    for name in mc.BAND_OUTPUTS:
        expected = brute_quantiles(list(np.array([getattr(s, name) for s in swept]).T))
        assert np.allclose(result.quantiles[name], expected, rtol=1e-9, equal_nan=True), name
    contact = np.array([s.head_contact for s in swept])
    assert np.array_equal(result.contact_fraction, contact.mean(axis=0))
    nominal_sweep = ImpactModel(**nominal).sweep("car_mass", grid)
    assert np.array_equal(result.nominal["C_h"], nominal_sweep.C_h, equal_nan=True)


@pytest.mark.parametrize("car", [None, "saloon_1980s"])
def test_bands_over_stature_equal_a_loop_of_solves_at_each_stature(car):
    """Brute force: at each stature, the samples drawn around that stature (which is held,
    the body's sizes and mass following it), each solved by `ImpactModel.solve()`."""
    profile = None if car is None else shipped_profiles()[car]
    nominal = {"impact_speed": 11.0, "profile": profile}
    grid, n = np.array([1.1, 1.5, 1.8, 2.0]), 12 if car else 30
    result = bands(nominal, grid, n=n, seed=5, over="pedestrian_height")
    known = InputDistributions().fixing(["pedestrian_height"])
    columns = {name: [] for name in mc.BAND_OUTPUTS}
    for stature in grid:
        samples = sample_inputs({**nominal, "pedestrian_height": stature}, known, n, seed=5)
        solved = [ImpactModel(**row).solve() for row in rows_of(samples, n)]
        for name in columns:
            columns[name].append(np.array([getattr(r, name) for r in solved], float))
    for name, values in columns.items():
        expected = brute_quantiles(values)
        assert np.allclose(result.quantiles[name], expected, rtol=1e-9, equal_nan=True), name
    assert np.isfinite(result.quantiles["t_hc"]).any()


@pytest.mark.parametrize("distributions", [ZERO_SPREAD, InputDistributions.fixed()])
@pytest.mark.parametrize(
    ("over", "grid"),
    [
        ("pedestrian_height", np.linspace(1.0, 2.1, 12)),
        ("car_mass", np.linspace(600.0, 3000.0, 9)),
        ("bonnet_angle", np.linspace(0.0, 40.0, 9)),
        ("braking", np.linspace(0.0, 9.0, 7)),
    ],
)
def test_zero_spread_collapses_bands_over_any_input_onto_its_sweep(over, grid, distributions):
    """The limit case: with no spread every band over any input is the nominal sweep."""
    nominal = {"impact_speed": 10.0, "braking": 3.0, "dive": True}
    result = bands(nominal, grid, n=15, seed=0, distributions=distributions, over=over)
    swept = ImpactModel(**nominal).sweep(over, grid)
    for name in mc.BAND_OUTPUTS:
        expected = getattr(swept, name)
        assert np.array_equal(result.nominal[name], expected, equal_nan=True)
        for row in result.quantiles[name]:
            assert row == pytest.approx(expected, rel=1e-9, nan_ok=True), (over, name)
    assert np.array_equal(result.contact_fraction, swept.head_contact.astype(float))


SALOON = shipped_profiles()["saloon_1980s"]
AXES = ("pedestrian_height", "car_mass", "bonnet_height", "bonnet_angle", "braking", "cg_ratio")


@settings(max_examples=25, deadline=None)
@given(
    over=st.sampled_from(AXES),
    shares=st.lists(st.floats(0.0, 1.0), min_size=1, max_size=3),
    seed=st.integers(0, 50),
    speed=st.floats(3.0, 20.0),
)
def test_the_band_at_each_value_is_the_speed_band_of_that_value_held(over, shares, seed, speed):
    """Speed is one case of the axis: the band over `over` at value x is the band against
    speed, at the nominal speed, of the inputs with `over` = x and known."""
    low, high = ImpactModel.param[over].get_soft_bounds()
    grid = np.array([low + share * (high - low) for share in shares])
    nominal = {"impact_speed": speed}
    result = bands(nominal, grid, n=25, seed=seed, over=over)
    known = InputDistributions().fixing([over])
    for j, value in enumerate(grid):
        held = bands({**nominal, over: value}, [speed], n=25, seed=seed, distributions=known)
        assert held.over == "impact_speed"
        for name in mc.BAND_OUTPUTS:
            got, expected = result.quantiles[name][:, j], held.quantiles[name][:, 0]
            assert got == pytest.approx(expected, rel=1e-12, nan_ok=True), (over, value, name)
        assert result.contact_fraction[j] == held.contact_fraction[0]


def test_chunked_evaluation_over_another_input_equals_one_batch():
    grid = np.linspace(1.2, 2.0, 5)
    whole = sample_outputs(None, grid, n=30, seed=2, over="pedestrian_height")
    steps = mc.sample_output_steps(None, grid, n=30, seed=2, rows=10, over="pedestrian_height")
    chunked = mc.run_steps(steps)
    assert whole["C_h"].shape == (30, 5)
    for name, values in whole.items():
        assert np.array_equal(values, chunked[name], equal_nan=values.dtype.kind == "f"), name


def test_sizes_follow_a_swept_stature_and_the_swept_input_is_held():
    samples = mc.axis_samples({}, "pedestrian_height", [1.2, 1.9], n=200, seed=1)
    assert samples["pedestrian_height"].shape == (1, 2)
    assert samples["half_width"].shape == (200, 2) and samples["cg_ratio"].shape == (200, 1)
    ratio = samples["half_width"] / samples["pedestrian_height"]  # the same draw at each
    assert np.allclose(ratio[:, 0], ratio[:, 1], rtol=1e-12)
    bmi = samples["pedestrian_mass"] / samples["pedestrian_height"] ** 2
    assert np.allclose(bmi[:, 0], bmi[:, 1], rtol=1e-12)


@pytest.mark.parametrize(
    ("make", "says"),
    [
        (lambda: bands(over="pedestrian_height", n=5), "give the values of 'pedestrian_height'"),
        (lambda: bands(values=[1.0], over="no_such", n=5), "cannot sweep 'no_such'"),
        (lambda: bands(values=[9.0], over="car_mass", n=5), "from 300 to 5000 kg, not 9"),
        (
            lambda: bands({"profile": SALOON}, [0.7], over="bonnet_height", n=5),
            "cannot sweep bonnet_height with a car profile",
        ),
    ],
)
def test_a_bad_axis_or_value_raises_one_clear_line(make, says):
    with pytest.raises(ValueError, match=says):
        make()
