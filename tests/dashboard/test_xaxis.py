"""The four plots against another input than speed (no browser): the curves, marker, shading,
pins, bands, CSV and link follow the x-axis chosen."""

import csv
import io

import numpy as np
import pytest

from dashboard.board import Dashboard
from dashboard.units import MS_PER_S
from dashboard.xaxis import X_AXES, X_POINTS
from model import ImpactModel
from model.profile_io import shipped_profiles

OTHER_AXES = [name for name in X_AXES if name != "impact_speed"]
EVERY = 24
"""Plotted points checked against solve(): every 24th of the 241 (and the last)."""


def solved(inputs: dict, axis: str, x: float):
    return ImpactModel(**{**inputs, axis: x}).solve()


def assert_curve_is_solve(data: dict, xs, inputs: dict, axis: str, label=""):
    """Each checked point of a plotted curve is solve() at its x, the other inputs held."""
    for i in [*range(0, len(xs), EVERY), len(xs) - 1]:
        result = solved(inputs, axis, float(xs[i]))
        for key, value in (
            ("C_h", result.C_h),
            ("t_hc", result.t_hc * MS_PER_S),
            ("V_t_ratio", result.V_t_ratio),
            ("wrap", result.wrap_distance),
        ):
            shown = data[key][i]
            assert np.isclose(shown, value, rtol=1e-9, equal_nan=True), (label, axis, i, key)


def test_the_plotted_curve_is_the_inputs_solved_at_each_x(board):
    board.model.param.update(impact_speed=12.5, braking=2.0)
    for axis in OTHER_AXES:  # one page for all (a page takes seconds to build)
        board.x_axis = axis
        check_against(board, axis)


def check_against(board, axis: str) -> None:
    data = board.plots.curve.data
    low, high = ImpactModel.param[axis].get_soft_bounds()  # the slider's ends
    assert np.allclose(data["speed"], np.linspace(low, high, X_POINTS))
    assert_curve_is_solve(data, data["speed"], board.model.inputs(), axis)
    value = getattr(board.model, axis)
    assert board.plots.marker.data["speed"] == [value]
    assert all(span.location == value for span in board.plots.spans)
    now = board.model.solve()
    assert np.isclose(board.plots.marker.data["t_hc"][0], now.t_hc * MS_PER_S, equal_nan=True)
    label = ImpactModel.param[axis].label  # 'Pedestrian height (m)': its unit with it
    assert {fig.xaxis[0].axis_label for fig in board.plots.figures.values()} == {label}
    assert (board.plots.x_range.start, board.plots.x_range.end) == (low, high)


def test_no_contact_shading_covers_the_xs_without_head_contact(board):
    board.model.impact_speed = 20.0
    board.x_axis = "bonnet_height"  # high bonnet edges: outside the model
    xs = np.asarray(board.plots.curve.data["speed"])
    contact = np.array([solved(board.model.inputs(), "bonnet_height", x).head_contact for x in xs])
    assert not contact.all() and contact.any()
    strips = board.plots.bands.data
    inside = np.zeros(xs.size, bool)
    for x0, x1 in zip(strips["x0"], strips["x1"], strict=True):
        inside |= (xs >= x0) & (xs <= x1)
    assert (inside == ~contact).all()


def test_the_curves_follow_the_speed_against_another_input(board):
    board.x_axis = "car_mass"
    board.model.impact_speed = 7.0
    data = board.plots.curve.data
    assert_curve_is_solve(data, data["speed"], board.model.inputs(), "car_mass")
    assert "7.0 m/s" in board.x_note.object


def test_a_pin_is_swept_at_its_own_inputs(board):
    board.model.param.update(impact_speed=8.0, car_mass=1500.0)
    board.pin()
    pinned = board.model.inputs()
    board.model.param.update(impact_speed=15.0, car_mass=900.0)
    board.x_axis = "pedestrian_height"
    pins = board.plots.pins.data
    assert len(pins["xs"]) == 1
    rows = {key: pins[key][0] for key in ("C_h", "t_hc", "V_t_ratio", "wrap")}
    assert_curve_is_solve(rows, pins["xs"][0], pinned, "pedestrian_height", "pin")
    board.x_axis = "impact_speed"  # and against speed, the pin's curves as pinned
    assert np.allclose(board.plots.pins.data["xs"][0], ImpactModel(**pinned).curves().impact_speed)


def test_a_profile_keeps_the_bonnet_axes_to_speed_and_its_pins_off_them(board):
    board.pin()  # on the secant line
    board.controls.car_shape.shape = shipped_profiles()["suv"].name
    board.pin()  # on the profile
    board.x_axis = "bonnet_angle"  # the profile sets it: the plots stay against speed
    assert board.plots.axis == "impact_speed"
    assert board.plots.figures["C_h"].xaxis[0].axis_label == "Impact speed (m/s)"
    assert "The car profile sets the bonnet angle" in board.x_note.object
    assert len(board.plots.pins.data["xs"]) == 2
    board.controls.car_shape.shape = board.controls.car_shape.param.shape.objects[0]
    assert board.plots.axis == "bonnet_angle"  # the secant line again: against the angle
    assert len(board.plots.pins.data["xs"]) == 1  # the profile's pin cannot be swept
    assert board.plots.pins.data["label"] == [board.pins[0].label]
    assert "Pin 2 not drawn" in board.x_note.object


def test_bands_follow_the_x_axis_and_the_note_says_they_are_at_the_speed_set(board):
    board.variability.samples = 500
    board.variability.show = True  # without a server, sampled at once
    board.x_axis = "braking"
    assert board.variability.bands.over == "braking"
    assert np.allclose(board.plots.spread.data["speed"], np.linspace(0.0, 10.0, 47))
    assert "Curves and bands at the impact speed set" in board.x_note.object
    board.x_axis = "impact_speed"
    assert board.variability.bands.over == "impact_speed"
    assert not board.x_note.visible


def test_the_curves_csv_follows_the_x_axis(board):
    board.x_axis = "pedestrian_height"
    lines = [line for line in board.csv().splitlines() if not line.startswith("#")]
    rows = list(csv.reader(io.StringIO("\n".join(lines))))
    assert rows[0][0] == "pedestrian_height [m]"
    heights = np.array([float(row[0]) for row in rows[1:]])
    assert np.allclose(heights, board.plots.curve.data["speed"])


@pytest.mark.parametrize("unit", ["km/h", "mph"])
def test_the_speed_axis_title_and_marker_follow_the_unit(board, unit):
    board.speed_unit = unit
    assert board.plots.figures["t_hc"].xaxis[0].axis_label == f"Impact speed ({unit})"
    board.x_axis = "car_mass"  # another input keeps its own unit
    assert board.plots.figures["t_hc"].xaxis[0].axis_label == "Car mass (kg)"
    hover = board.plots.hovers["t_hc"][0]
    assert hover.tooltips[0] == ("car mass", "@speed{0} kg")


def test_the_link_keeps_the_x_axis_and_the_tornado_output():
    board = Dashboard(link="x=car_mass&drives_output=t_hc")
    assert (board.x_axis, board.drivers.output) == ("car_mass", "t_hc")
    board.show_link()
    assert board.address.value == "x=car_mass&drives_output=t_hc"
    board.x_axis, board.drivers.output = "impact_speed", "C_h"  # the defaults: not written
    assert board.address.value == ""


@pytest.mark.parametrize(
    ("query", "key"), [("x=wheelbase", "x=wheelbase"), ("drives_output=nope", "drives_output")]
)
def test_a_bad_axis_or_output_in_the_link_is_said_in_one_line(query, key):
    board = Dashboard(link=query)
    assert (board.x_axis, board.drivers.output) == ("impact_speed", "C_h")
    assert board.link_note.visible
    said = board.link_note.object.split("<br>")[1]
    assert said.startswith(key) and "ignored: must be one of" in said


def test_reset_all_puts_the_x_axis_and_tornado_output_back(board):
    board.x_axis, board.drivers.output = "braking", "V_t"
    board.reset()
    assert (board.x_axis, board.drivers.output) == ("impact_speed", "C_h")


def test_the_head_test_zones_leave_wad_per_height_against_height(board):
    """Against the pedestrian's height, WAD / height has no level zone line (each x has its
    own height): none drawn, and the note says so; in distance mode they stay."""
    board.x_axis = "pedestrian_height"
    assert board.plots.zones.data["y"] == [1.0, 1.5, 1.7, 2.1]
    board.wrap_mode = "ratio"
    assert len(board.plots.zones.data["y"]) == 0
    assert "No head-test zones" in board.x_note.object
    board.x_axis = "car_mass"  # one height for the whole curve: the zones at WAD / height
    assert board.plots.zones.data["y"] == pytest.approx(
        [wad / board.model.pedestrian_height for wad in (1.0, 1.5, 1.7, 2.1)]
    )


def test_the_figures_descriptions_name_the_chosen_input_and_its_unit(board):
    """Regression: the plots' descriptions said 'against impact speed … m/s' whatever the
    x-axis was."""
    board.x_axis = "car_mass"
    low, high = ImpactModel.param["car_mass"].get_soft_bounds()
    for fig in board.plots.figures.values():
        text = fig.html_attributes["aria-description"]
        assert "against car mass" in text and "impact speed" not in text, text
        assert f"{low:g}–{high:g} kg" in text, text
        assert f"marker at {board.model.car_mass:g} kg" in text, text
