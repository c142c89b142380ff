"""Monte Carlo bands on the plots, without a browser: the sources hold what model.uncertainty
computes for the side bar's inputs."""

import numpy as np
import pytest

from model import ImpactModel
from model.uncertainty import BAND_SPEEDS, InputDistributions, bands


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


def test_a_seed_that_is_not_a_whole_number_is_ignored_and_said_beside_the_box(board):
    variability = board.variability
    variability.param.update(show=True, samples=500)
    field = variability.seed_field
    before = spread(board, "C_h_25")
    for text in ("3.5", "1e20", "-1", "seven"):
        field.box.value = text
        assert variability.seed == 0 and field.note.visible and text in field.note.object
        assert "ignored" in field.note.object and "seed 0)" in variability.status.object
        assert np.array_equal(spread(board, "C_h_25"), before, equal_nan=True)
    field.box.value = "35"  # what the browser's number box made of "3.5"
    assert variability.seed == 35 and not field.note.visible
    expected = bands(ImpactModel().inputs(), n=500, seed=35, outputs=["C_h"])
    assert np.allclose(spread(board, "C_h_25"), expected.quantile("C_h", 0.25), equal_nan=True)
