"""Monte Carlo bands on the plots, without a browser: the sources hold what model.uncertainty
computes for the side bar's inputs."""

import numpy as np
import pytest

from dashboard.board import COLLISION_TAB, DRIVERS_TAB
from dashboard.units import MS_PER_S
from dashboard.variability import HIDDEN_STATUS, Variability
from dashboard.xaxis import SPEED_AXIS, band_grid, x_in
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


def drawn_against(board, axis: str, inputs: dict, **options):
    """Whether the plotted bands are the library's against `axis` for `inputs` (500 samples)."""
    expected = bands(inputs, band_grid(axis), n=500, over=axis, outputs=["C_h", "t_hc"], **options)
    return (
        np.allclose(spread(board, "speed"), x_in(axis, expected.values, board.speed_unit))
        and np.allclose(spread(board, "C_h_05"), expected.quantile("C_h", 0.05), equal_nan=True)
        and np.allclose(
            spread(board, "t_hc_75"),
            expected.quantile("t_hc", 0.75) * MS_PER_S,
            equal_nan=True,
        )
    )


@pytest.mark.parametrize("axis", ["pedestrian_height", "car_mass", "bonnet_angle"])
def test_bands_are_sampled_against_the_chosen_x_axis_at_the_speed_set(board, axis):
    board.variability.param.update(show=True, samples=500)
    board.x_axis = axis
    model = board.model
    assert board.variability.bands.over == axis
    assert drawn_against(board, axis, model.inputs())
    assert board.plots.spread_legend.visible
    model.impact_speed = 6.0  # against another input the bands are at the speed set
    assert drawn_against(board, axis, model.inputs())
    board.speed_unit = "km/h"  # the input's own unit on the x-axis: the bands stay
    assert drawn_against(board, axis, model.inputs())
    board.x_axis = "impact_speed"
    assert drawn_against(board, "impact_speed", model.curve_inputs())


def test_bands_against_height_sample_people_of_each_height(board):
    board.variability.param.update(show=True, samples=500, who="height")
    board.x_axis = "pedestrian_height"
    status = board.variability.status.object
    assert "pedestrians of each height" in status and "tall" not in status
    assert "across the pedestrian heights" in status
    board.x_axis = "bonnet_height"  # the swept input is held: only the angle's tolerance
    status = board.variability.status.object
    assert "angle ± 1.5°" in status and "bonnet edge ±" not in status


def test_bands_on_a_profile_against_what_it_sets_are_against_speed(board):
    board.variability.param.update(show=True, samples=500)
    board.x_axis = "bonnet_angle"
    board.controls.car_shape.shape = board.controls.car_shape.param.shape.objects[1]
    assert board.plots.axis == "impact_speed" == board.variability.bands.over
    assert drawn_against(board, "impact_speed", board.model.curve_inputs())


class Submitted:
    """Counts the band jobs a session starts (each samples the bands once)."""

    def __init__(self, board, monkeypatch):
        self.count = 0
        start = board.variability.job.start

        def counted(*args, **kwargs):
            self.count += 1
            start(*args, **kwargs)

        monkeypatch.setattr(board.variability.job, "start", counted)


def test_nothing_is_sampled_while_the_bands_are_off(board, monkeypatch):
    jobs = Submitted(board, monkeypatch)
    for axis in ("pedestrian_height", "car_mass", "impact_speed"):
        board.x_axis = axis
        board.model.car_mass = board.model.car_mass + 10.0
        board.model.impact_speed = board.model.impact_speed + 0.5
    board.wrap_mode = "ratio"
    assert jobs.count == 0 and board.variability.bands is None


def test_bands_are_sampled_once_per_change_of_what_they_show(board, monkeypatch):
    board.variability.samples = 500
    jobs = Submitted(board, monkeypatch)
    board.variability.show = True
    assert jobs.count == 1
    board.model.impact_speed = 7.0  # the bands against speed cover every speed already
    board.speed_unit, board.wrap_mode = "mph", "ratio"  # the same bands, drawn anew
    assert jobs.count == 1
    board.x_axis = "car_mass"
    assert jobs.count == 2
    board.model.impact_speed = 8.0  # against the car mass the bands are at one speed
    assert jobs.count == 3
    board.wrap_mode = "distance"
    board.x_axis = "car_mass"
    assert jobs.count == 3
    board.variability.show = False
    board.model.car_mass = 1500.0
    board.x_axis = "pedestrian_height"
    assert jobs.count == 3


def test_a_change_the_running_bands_do_not_depend_on_leaves_their_job_running(session, wait_until):
    """On a server: a redraw asked while the bands are being sampled (a unit or wrap switch
    redraws everything) does not start them again; a change of x-axis does."""
    model, drawn = ImpactModel(), []
    variability = session.locked(lambda: Variability(model, drawn.append))
    started = []
    start = variability.job.start
    variability.job.start = lambda *args, **kwargs: (started.append(1), start(*args, **kwargs))
    session.connect()

    def turn_on_and_redraw():
        variability.param.update(show=True, samples=2000)
        variability.update(SPEED_AXIS)  # as the board's refresh after a unit switch
        return variability.job.running

    assert session.locked(turn_on_and_redraw) and len(started) == 1
    wait_until(lambda: variability.bands is not None, 120)
    session.locked(lambda: variability.update(SPEED_AXIS))
    assert len(started) == 1 and drawn[-1] is variability.bands
    session.locked(lambda: variability.update("car_mass"))
    assert len(started) == 2 and variability.bands is None
    wait_until(lambda: variability.bands is not None, 120)
    assert variability.bands.over == "car_mass"


def test_bands_wait_while_their_tab_is_left_and_come_when_it_is_opened(board, monkeypatch):
    """Bands are drawn on the Collision tab only: on another tab a change of the inputs drops
    them (never stale) and samples none, and opening the tab again samples them once."""
    board.variability.samples = 500
    jobs = Submitted(board, monkeypatch)
    board.variability.show = True
    assert jobs.count == 1 and board.variability.bands is not None
    board.tabs.active = DRIVERS_TAB
    assert jobs.count == 1 and board.variability.bands is not None  # still the inputs'
    board.x_axis = "car_mass"
    board.model.car_mass = 1500.0
    board.model.impact_speed = 8.0
    assert jobs.count == 1 and board.variability.bands is None
    assert len(spread(board, "speed")) == 0
    assert board.variability.status.object == HIDDEN_STATUS
    board.tabs.active = COLLISION_TAB
    assert jobs.count == 2
    assert drawn_against(board, "car_mass", board.model.inputs())
