"""The dashboard without a browser: widgets drive the model, sources and readouts follow."""

import csv
import io
import re

import numpy as np
import pytest
from bokeh.models import HoverTool
from hypothesis import given
from hypothesis import strategies as st

from dashboard.animation import FRAMES, SEGMENT_POINTS
from dashboard.board import PIN_LABEL_CHARS, Dashboard, pin_label
from dashboard.units import MS_PER_S
from model import ImpactModel
from model.presets import preset_inputs


def curve(board, key):
    return np.asarray(board.plots.curve.data[key], dtype=float)


def test_initial_sources_show_the_default_model(board):
    expected = ImpactModel().curves()
    assert curve(board, "C_h") == pytest.approx(expected.C_h, rel=1e-12)
    assert curve(board, "t_hc") == pytest.approx(expected.t_hc * MS_PER_S, rel=1e-12)  # ms
    assert curve(board, "speed") == pytest.approx(expected.impact_speed)
    assert board.plots.marker.data["C_h"] == pytest.approx([ImpactModel().solve().C_h])
    assert "0.798" in board.readout.object and "m/s" in board.readout.object
    assert not board.alert.visible


def test_slider_changes_every_plot_and_the_readout(board):
    board.controls.sliders["car_mass"].value = 1500.0
    expected = ImpactModel(car_mass=1500.0)
    curves, result = expected.curves(), expected.solve()
    for key, values in (
        ("C_h", curves.C_h),
        ("t_hc", curves.t_hc * MS_PER_S),
        ("wrap", curves.wrap_distance),
    ):
        assert curve(board, key) == pytest.approx(values, rel=1e-12)
    assert curve(board, "V_t_ratio") == pytest.approx(curves.V_t_ratio, rel=1e-12)
    assert f"{result.C_h:.3f}" in board.readout.object
    frames = board.side_view.frames.data
    assert len(frames["head_x"]) == FRAMES
    assert frames["head_x"][-1] == pytest.approx(result.C_h, rel=1e-12)
    assert board.side_view.head.data["x"] == pytest.approx([result.C_h], rel=1e-12)
    assert len(board.side_view.poses.data["x"]) == FRAMES * SEGMENT_POINTS


def test_speed_slider_moves_the_marker_without_recomputing_curves(board):
    before = board.plots.curve.data
    board.controls.speed.widget.value = 15.0
    assert board.model.impact_speed == 15.0
    assert board.plots.curve.data is before
    assert board.plots.marker.data["speed"] == [15.0]
    assert board.plots.marker.data["C_h"] == pytest.approx([ImpactModel().solve(15.0).C_h])
    assert board.plots.spans[0].location == 15.0


def test_units_switch_changes_axis_marker_slider_and_readout(board):
    board.speed_unit = "km/h"
    assert curve(board, "speed")[0] == pytest.approx(2.0 * 3.6)
    assert board.plots.figures["C_h"].xaxis[0].axis_label == "Impact speed (km/h)"
    assert board.controls.speed.widget.value == pytest.approx(36.0)
    assert board.controls.speed.widget.label == "Impact speed (km/h)"
    assert "km/h" in board.readout.object and "36.0" in board.readout.object
    board.controls.speed.widget.value = 54.0
    assert board.model.impact_speed == pytest.approx(15.0)
    board.speed_unit = "mph"
    assert board.controls.speed.widget.value == pytest.approx(15.0 * 2.236936, abs=0.006)


def test_outside_the_model_warns_shades_and_recovers(board):
    board.controls.sliders["pedestrian_height"].value = 1.1
    assert board.alert.visible
    assert "outside this model" in board.alert.object
    assert np.isnan(curve(board, "C_h")).all()
    bands = board.plots.bands.data
    assert bands["x0"][0] <= 2.0 and bands["x1"][-1] >= 25.0
    assert "—" in board.readout.object
    board.controls.sliders["pedestrian_height"].value = 1.67
    assert not board.alert.visible
    assert np.isfinite(curve(board, "C_h")).all()
    assert len(board.plots.bands.data["x0"]) == 0


def test_no_contact_band_covers_exactly_the_speeds_without_contact(board):
    board.model.param.update(bonnet_angle=6.0, bonnet_height=0.65)
    curves = ImpactModel(bonnet_angle=6.0, bonnet_height=0.65).curves()
    first_bad = curves.impact_speed[~curves.head_contact][0]
    bands = board.plots.bands.data
    assert len(bands["x0"]) == 1
    assert curves.impact_speed[curves.head_contact][-1] < bands["x0"][0] < first_bad
    board.model.impact_speed = 20.0
    assert "No head contact" in board.alert.object


def test_pins_keep_curves_with_a_label_naming_the_difference(board):
    board.pin()
    board.controls.sliders["braking"].value = 7.85
    board.pin()
    pins = board.plots.pins.data
    assert pins["label"] == ["1: default inputs", "2: braking 7.85 m/s²"]
    assert np.asarray(pins["C_h"][0]) == pytest.approx(ImpactModel().curves().C_h)
    assert np.asarray(pins["C_h"][1], dtype=float) == pytest.approx(
        ImpactModel(braking=7.85).curves().C_h, nan_ok=True
    )
    assert pins["colour"][0] != pins["colour"][1]
    board.speed_unit = "km/h"
    assert board.plots.pins.data["xs"][0][0] == pytest.approx(7.2)
    board.clear_pins()
    assert board.plots.pins.data["label"] == []
    board.pin()
    assert board.plots.pins.data["label"] == ["1: braking 7.85 m/s²"], "numbers start again"


def test_a_preset_is_named_by_the_preset_and_a_pin_keeps_its_pose(board):
    board.controls.preset.value = "SUV (high front)"
    board.controls.sliders["braking"].value = 7.85
    board.pin()
    board.controls.car_shape.shape = "SUV (high front)"
    board.pin()
    assert [pin.label for pin in board.pins] == [
        "1: SUV, braking 7.85 m/s²",
        "2: SUV profile +1 more",
    ]
    # the faded figure of pin 1 is the library's flight of its inputs at head contact
    model = ImpactModel(**preset_inputs("SUV (high front)"), braking=7.85)
    path, result = model.trajectory(frames=FRAMES), model.solve()
    heads, bodies = board.side_view.pinned_heads.data, board.side_view.pinned_bodies.data
    assert heads["text"] == ["1", "2"]
    assert heads["x"][0] == pytest.approx(result.C_h, rel=1e-9)
    assert heads["y"][0] == pytest.approx(path.head_y[-1] + model.collision().bonnet_height)
    assert heads["radius"][0] == pytest.approx(model.pedestrian().head_radius)
    assert len(bodies["xs"]) == 2 * (SEGMENT_POINTS // 2), "5 segments a figure"
    assert set(bodies["colour"]) == {pin.colour for pin in board.pins}
    board.remove_pin(1)
    assert [pin.number for pin in board.pins] == [2]
    assert board.plots.pins.data["label"] == ["2: SUV profile +1 more"]
    assert board.side_view.pinned_heads.data["text"] == ["2"]
    assert len(board.pin_list.objects) == 1
    board.pinned_figures.value = False
    assert board.side_view.pinned_heads.data["text"] == []
    assert board.plots.pins.data["label"] == ["2: SUV profile +1 more"], "curves stay pinned"
    board.remove_pin(2)
    assert board.pin_list.objects == [board._no_pins], "says what pins are"


@given(
    number=st.integers(1, 999),
    parts=st.lists(st.text(min_size=1, max_size=60), max_size=6),
)
def test_pin_labels_are_short_and_numbered(number, parts):
    label = pin_label(number, parts)
    assert len(label) <= PIN_LABEL_CHARS
    assert label.startswith(f"{number}: ")
    whole = f"{number}: " + (", ".join(parts) or "default inputs")
    assert label == whole or len(whole) > PIN_LABEL_CHARS
    if label != whole and len(parts) > 1:
        assert label.endswith(" more")


def test_two_sessions_are_independent():
    first, second = Dashboard(), Dashboard()
    first.controls.sliders["car_mass"].value = 2000.0
    first.speed_unit = "mph"
    assert second.model.car_mass == 1100.0 and second.speed_unit == "m/s"
    assert curve(second, "C_h") == pytest.approx(ImpactModel().curves().C_h)


def test_query_string_round_trip():
    board = Dashboard(link="car_mass=1500.0&orientation=front&braking=7.85&unit=km%2Fh")
    board.show_link()
    assert board.model.car_mass == 1500.0
    assert board.model.orientation == "front"
    assert board.model.braking == 7.85
    assert board.speed_unit == "km/h"
    assert board.controls.speed.widget.label == "Impact speed (km/h)"
    board.model.bonnet_angle = 12.5
    assert "bonnet_angle=12.5" in board.address.value
    board.model.pedestrian_mass = 70.0
    board.model.pedestrian_mass = None  # back to "follows height"
    restored = Dashboard(link=board.address.value)
    assert restored.model.inputs() == board.model.inputs()


def test_csv_download_has_units_inputs_and_the_curves(board):
    board.controls.sliders["bonnet_angle"].value = 12.0
    text = board.csv()
    lines = text.splitlines()
    assert "bonnet_angle=12 deg" in lines[1]
    rows = list(csv.DictReader(io.StringIO("\n".join(x for x in lines if not x.startswith("#")))))
    expected = ImpactModel(bonnet_angle=12.0).curves()
    assert [float(r["C_h [m]"]) for r in rows] == pytest.approx(expected.C_h, rel=1e-9)
    assert "t_hc [s]" in rows[0]


def test_presets_and_reset(board):
    board.controls.preset.value = "SUV (high front)"
    assert board.model.car_mass == 2100 and board.model.bonnet_height == 0.90
    assert "SUV" in board.controls.preset_note.object
    board.controls.sliders["braking"].value = 5.0
    board.speed_unit = "mph"
    board.wrap_mode = "ratio"  # reset changes both switches at once: one event each
    board.variability.param.update(who="height", seed=3)
    board.reset()
    assert board.model.inputs() == ImpactModel().inputs()
    assert board.speed_unit == "m/s" and board.wrap_mode == "distance"
    assert board.controls.speed.widget.label == "Impact speed (m/s)"
    assert (board.variability.who, board.variability.seed) == ("any", 0)
    assert board.link() == ""
    assert curve(board, "C_h") == pytest.approx(ImpactModel().curves().C_h)


def test_body_sizes_follow_height_until_unticked(board):
    sizes = board.controls.body
    board.controls.sliders["pedestrian_height"].value = 1.80
    assert sizes.sliders["head_radius"].value == pytest.approx(0.10 * 1.80 / 1.67)
    assert board.model.head_radius is None
    sizes.follow.value = False
    sizes.sliders["half_width"].value = 0.2
    assert board.model.half_width == 0.2
    assert board.model.collision().cg_offset == 0.2
    sizes.follow.value = True
    assert board.model.half_width is None


def test_wrap_mode_switches_between_distance_and_ratio(board):
    board.wrap_mode = "ratio"
    assert curve(board, "wrap") == pytest.approx(ImpactModel().curves().wrap_ratio)
    assert board.plots.figures["wrap"].yaxis[0].axis_label == "WAD / height"


def test_release_stops_updates_and_drops_state(board):
    board.pin()
    board.release()
    assert board.pins == [] and board.curves is None
    before = board.plots.curve.data
    board.model.car_mass = 1500.0  # no longer watched
    assert board.plots.curve.data is before


def test_tick_boxes_drive_the_model_both_ways(board):
    dive = board.controls.dive
    dive.widget.value = []  # what a click on the box or its label sends
    assert board.model.dive is False
    board.model.dive = True
    assert dive.widget.value == ["Apply the braking dive"]
    board.controls.body.follow.widget.value = []
    assert board.model.head_radius is not None


@pytest.mark.parametrize("speed", [6.0, 10.0, 17.5])
def test_the_t_hc_plot_reads_the_readouts_milliseconds(board, speed):
    """The readout gave t_hc in ms and the plot in s: the plot's y at the marker, its axis
    and its hover are the readout's number in the readout's unit."""
    board.model.impact_speed = speed
    row = re.search(
        r"t<sub>hc</sub> time to head contact</th>"
        r'<td role="cell" class="num">([^<]*)</td><td role="cell">([^<]*)</td>',
        board.readout.object,
    )
    shown, unit = float(row.group(1)), row.group(2)
    marked = board.plots.marker.data["t_hc"][0]
    assert unit == "ms" and f"{marked:.0f}" == f"{shown:.0f}", (marked, shown)
    assert marked == pytest.approx(board.model.solve().t_hc * 1e3, rel=1e-12)  # s to ms
    fig = board.plots.figures["t_hc"]
    assert fig.yaxis[0].axis_label == "t_hc (ms)"
    hover = next(tool for tool in fig.tools if isinstance(tool, HoverTool))
    assert hover.tooltips[-1][1].endswith(" ms"), hover.tooltips


@pytest.mark.parametrize("scenario", ["saturation", None])
def test_a_link_with_a_scenario_draws_its_curves_in_the_links_wrap_mode(scenario):
    """Regression: a scenario's curves, drawn before the link's display was read, stayed
    wrap-around distances in a link asking for the ratio to height."""
    query = "impact_speed=7&wrap=ratio" + (f"&scenario={scenario}" if scenario else "")
    board = Dashboard(link=query)
    ratio = board.model.curves().wrap_distance / board.model.pedestrian_height
    assert board.wrap_mode == "ratio"
    np.testing.assert_allclose(board.plots.curve.data["wrap"], ratio)
