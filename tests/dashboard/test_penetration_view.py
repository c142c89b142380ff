"""The body inside the car, in the page: the side view's colour and deepest point, the
plots' hatched speeds and the readout's row."""

import re

import numpy as np

from dashboard.animation import frame_data
from dashboard.plots import penetration_bands
from dashboard.readout import readout_html
from dashboard.style import CURRENT, INSIDE_CAR
from model import ImpactModel
from model.penetration import WARNING_DEPTH, car_depth, flight_rows
from model.profile_io import shipped_profiles


def test_the_side_view_marks_the_body_inside_the_car(board):
    board.model.param.update(impact_speed=3.0)
    view, result = board.side_view, board.result
    assert result.body_penetration > WARNING_DEPTH
    colours = view.frames.data["body_colour"]
    assert colours[0] == CURRENT, "outside the car at the primary impact"
    assert colours[-1] == INSIDE_CAR, "inside it when the head strikes"
    assert set(view.body.data["colour"]) == {INSIDE_CAR}, "the last frame is shown"
    (x,), (y,) = view.deepest.data["x"], view.deepest.data["y"]
    (text,) = view.deepest.data["text"]
    assert f"{result.body_penetration:.2f} m" in text
    # its words are in the side view's two keys, not drawn in the scene over the car
    for legend in (view.legend, view.phone_legend):
        (item,) = [item for item in legend.items if item.renderers[0].data_source is view.deepest]
        assert item.label.field == "text"
    drawn = [r for r in view.figure.renderers if r.data_source is view.deepest]
    assert [type(r.glyph).__name__ for r in drawn] == ["Scatter"], "a marker, no words"
    # the marked point is that deep inside the car (display y is above the ground)
    collision = board.model.collision()
    rows = flight_rows(collision, np.array([3.0]))
    depth = car_depth(rows, None, np.array([x]), np.array([y - collision.bonnet_height]))
    assert abs(depth[0] - result.body_penetration) < 1e-9


def test_a_body_outside_the_car_is_drawn_as_always(board):
    board.model.param.update(impact_speed=20.0)
    view = board.side_view
    assert set(view.frames.data["body_colour"]) == {CURRENT}
    assert view.deepest.data["x"] == []
    shown = frame_data(view.frames.data, view.poses.data, 0)
    assert set(shown["body"]["colour"]) == {CURRENT}


def test_the_plots_hatch_the_speeds_where_the_body_is_inside():
    curves = ImpactModel().curves()
    bands = penetration_bands(curves, "m/s")
    deep = curves.impact_speed[curves.body_penetration > WARNING_DEPTH]
    assert len(bands["x0"]) == 1
    assert bands["x0"][0] < deep.min() <= deep.max() < bands["x1"][0]
    fast = ImpactModel(bonnet_height=0.5, bonnet_angle=5.0).curves(np.linspace(15, 25, 21))
    assert penetration_bands(fast, "m/s") == {"x0": [], "x1": []}


def test_the_readout_shows_the_depth_with_its_unit():
    result = ImpactModel(impact_speed=3.0).solve()
    html = readout_html(result, "m/s")
    assert "body inside the car" in html
    assert re.search(rf">{result.body_penetration:.2f}</td><td[^>]*>m</td>", html), html


def test_the_side_view_marks_it_on_a_profile(board):
    board.model.param.update(profile=shipped_profiles()["suv"], impact_speed=6.0)
    assert board.result.body_penetration > WARNING_DEPTH
    assert INSIDE_CAR in board.side_view.frames.data["body_colour"]
    assert len(board.side_view.deepest.data["x"]) == 1
