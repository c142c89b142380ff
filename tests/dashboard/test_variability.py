"""Monte Carlo bands on the plots and the reconstruction tab, without a browser: the sources
hold what model.uncertainty and model.reconstruct compute for the side bar's inputs."""

import math
from dataclasses import replace

import numpy as np
import pytest

from model import ImpactModel
from model.reconstruct import reconstruct
from model.uncertainty import BAND_SPEEDS, InputDistributions, Uniform, bands


def spread(board, column):
    return np.asarray(board.plots.spread.data[column], dtype=float)


def test_bands_are_off_by_default_and_show_the_model_quantiles_when_on(board):
    assert len(board.plots.spread.data["speed"]) == 0
    assert not board.plots.spread_legend.visible
    board.variability.show = True
    expected = bands(ImpactModel().inputs(), n=2000, seed=0, outputs=("C_h", "wrap_distance"))
    assert spread(board, "speed") == pytest.approx(BAND_SPEEDS)
    for level in (0.05, 0.25, 0.75, 0.95):
        column = f"{round(level * 100):02d}"
        got = spread(board, f"C_h_{column}")
        assert np.allclose(got, expected.quantile("C_h", level), equal_nan=True)
        got = spread(board, f"wrap_{column}")
        assert np.allclose(got, expected.quantile("wrap_distance", level), equal_nan=True)
    assert board.plots.spread_legend.visible
    assert "2,000 sampled adults" in board.variability.status.object
    assert not board.variability.job.running


def test_bands_follow_the_inputs_the_unit_and_the_wrap_mode(board):
    board.variability.show = True
    board.controls.sliders["car_mass"].value = 1500.0
    expected = bands(ImpactModel(car_mass=1500.0).inputs(), n=2000, seed=0, outputs=["V_t_ratio"])
    got = spread(board, "V_t_ratio_95")
    assert np.allclose(got, expected.quantile("V_t_ratio", 0.95), equal_nan=True)
    board.speed_unit = "km/h"
    assert spread(board, "speed") == pytest.approx(BAND_SPEEDS * 3.6)
    board.wrap_mode = "ratio"
    ratio = bands(ImpactModel(car_mass=1500.0).inputs(), n=2000, seed=0, outputs=["wrap_ratio"])
    assert np.allclose(spread(board, "wrap_05"), ratio.quantile("wrap_ratio", 0.05), equal_nan=True)


def test_this_height_keeps_the_stature_and_the_seed_changes_the_draws(board):
    board.controls.sliders["pedestrian_height"].value = 1.5
    board.variability.param.update(show=True, who="height", samples=500)
    fixed = InputDistributions().fixing(["pedestrian_height"])
    expected = bands(ImpactModel(pedestrian_height=1.5).inputs(), n=500, distributions=fixed)
    assert np.isfinite(spread(board, "C_h_25")).all()
    assert np.allclose(spread(board, "C_h_25"), expected.quantile("C_h", 0.25))
    assert "1.50 m tall" in board.variability.status.object
    before = spread(board, "C_h_25")
    board.variability.seed = 3
    assert not np.allclose(spread(board, "C_h_25"), before)


def test_switching_bands_off_clears_them_and_reset_turns_them_off(board):
    board.variability.show = True
    board.variability.show = False
    assert len(board.plots.spread.data["speed"]) == 0 and board.variability.status.object == ""
    board.variability.show = True
    board.reset()
    assert not board.variability.show and len(board.plots.spread.data["speed"]) == 0


def test_reconstruction_tab_matches_the_python_api(board):
    tab = board.reconstruction
    assert not tab.plots.visible and tab.plots.objects == []  # no empty plots before an answer
    tab.param.update(wrap_distance=1.45, samples=500, seed=2)
    tab.run()
    assert tab.plots.visible and [p.object for p in tab.plots] == [
        tab.evidence_figure,
        tab.density_figure,
    ]
    expected = reconstruct(1.45, nominal_inputs=ImpactModel().inputs(), n=500, seed=2)
    result = tab.outcome.result
    assert result.speed_median == pytest.approx(expected.speed_median, rel=1e-12)
    assert result.speed_low == pytest.approx(expected.speed_low, rel=1e-12)
    assert f"Impact speed {expected.speed_median:.1f} m/s" in tab.answer.object
    assert f"{expected.consistent_fraction:.1%}" in tab.answer.object
    density = np.asarray(tab.density.data["density"]) * np.asarray(tab.density.data["width"])
    assert density.sum() == pytest.approx(1.0)
    assert tab.strips.data["x0"] == pytest.approx([expected.speed_low])
    band = tab.evidence_band.data
    assert [band["y0"][0], band["y1"][0]] == pytest.approx([1.4, 1.5])
    board.speed_unit = "km/h"
    assert f"{expected.speed_median * 3.6:.1f} km/h" in tab.answer.object
    assert "changed since" not in tab.answer.object
    board.controls.sliders["car_mass"].value = 1500.0
    assert "changed since" in tab.answer.object


def test_reconstruction_tab_with_unknown_braking_and_a_known_pedestrian(board):
    tab = board.reconstruction
    tab.param.update(C_h=0.75, pedestrian="known", braking="unknown", samples=500)
    tab.run()
    known = ["pedestrian_height", "pedestrian_mass", "cg_ratio", "gyration_ratio"]
    known += ["half_width", "half_depth", "head_radius"]
    distributions = replace(InputDistributions().fixing(known), braking=Uniform(0.0, 7.85))
    expected = reconstruct(
        C_h=0.75, nominal_inputs=ImpactModel().inputs(), distributions=distributions, n=500
    )
    assert tab.outcome.result.speed_median == pytest.approx(expected.speed_median, rel=1e-12)


def test_impossible_or_missing_evidence_is_said_plainly(board):
    tab = board.reconstruction
    tab.run()
    assert tab.message.visible and "at least one piece of evidence" in tab.message.object
    assert tab.outcome is None
    tab.param.update(wrap_distance=4.0, samples=500)
    tab.run()
    assert math.isnan(tab.outcome.result.speed_median)
    assert "No impact speed fits" in tab.answer.object and "m/s (median)" not in tab.answer.object
    assert tab.message.visible and "No sampled pedestrian" in tab.message.object
    tab.param.update(wrap_distance=None, region="windscreen")
    tab.run()  # the secant line has no regions: the last answer stays, the reason is shown
    assert "needs a car profile" in tab.message.object and tab.outcome is not None


def test_region_alone_is_evidence_on_a_car_profile(board):
    board.controls.car_shape.shape = "Small hatchback"
    tab = board.reconstruction
    tab.param.update(region="windscreen", samples=500)
    tab.run()
    expected = reconstruct(
        region="windscreen", nominal_inputs=board.model.curve_inputs(), n=500, seed=0
    )
    assert tab.outcome.result.speed_median == pytest.approx(expected.speed_median, rel=1e-12)
    assert tab.evidence_band.data == {"y0": [], "y1": []}  # nothing measured to draw
