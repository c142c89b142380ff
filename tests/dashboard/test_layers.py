"""Renderers made when their data first come (dashboard/layers.py), and the rows a legend
entry counts as drawn (dashboard/style.py)."""

import math

import pytest
from bokeh.models import ColumnDataSource, GlyphRenderer, Legend, Line, Scatter
from bokeh.plotting import figure
from hypothesis import given
from hypothesis import strategies as st

from dashboard.board import Dashboard
from dashboard.layers import Layers
from dashboard.plots import INSIDE_LABEL, LEGEND_PLOT
from dashboard.style import PRESENTING, _finite, finite_rows
from model.profile_io import shipped_profiles

NUMBERS = st.sampled_from([0.0, 1.5, -2.0, math.nan, math.inf, -math.inf])


@given(st.lists(NUMBERS, max_size=6))
def test_finite_rows_of_numbers_match_each_rows_own_check(column):
    assert finite_rows(column).tolist() == [_finite(value) for value in column]


@given(st.lists(st.lists(NUMBERS, max_size=4), max_size=5))
def test_finite_rows_of_lists_match_each_rows_own_check(column):
    """Multi-line columns: lists of one length (a 2-D array) or ragged (row by row)."""
    assert finite_rows(column).tolist() == [_finite(value) for value in column]


def test_a_later_renderer_comes_with_its_data_in_its_place_and_its_key_entry():
    fig = figure()
    layers = Layers(fig)
    first = ColumnDataSource({"x": [1.0], "y": [2.0]})
    empty = ColumnDataSource({"x": [], "y": []})
    last = ColumnDataSource({"x": [1.0], "y": [3.0]})
    below = layers.glyph("below", first, lambda: Scatter(x="x", y="y"))
    assert layers.glyph("middle", empty, lambda: Line(x="x", y="y"), later=True) is None
    above = layers.glyph("above", last, lambda: Scatter(x="x", y="y", size=8))
    legend = layers.key(Legend(), [("first", "below"), ("middle", "middle"), ("last", "above")])
    assert fig.renderers == [below, above]
    assert [item.label.value for item in legend.items] == ["first", "last"]
    kept = list(legend.items)
    layers.show_look(PRESENTING)
    assert layers.make_filled() == []  # still no rows
    empty.data = {"x": [0.0, 1.0], "y": [0.0, 1.0]}
    (middle,) = layers.make_filled()
    assert fig.renderers == [below, middle, above]
    assert isinstance(middle, GlyphRenderer) and middle.data_source is empty
    assert [item.label.value for item in legend.items] == ["first", "middle", "last"]
    assert legend.items[0] is kept[0] and legend.items[2] is kept[1]  # the entries kept
    assert middle.glyph.line_width == pytest.approx(PRESENTING.stroke)  # the figure's look
    assert layers.make_filled() == [] and layers["middle"] is middle


def drawn_sources(fig) -> set[str]:
    return {renderer.data_source.name for renderer in fig.renderers}


def test_the_default_first_view_leaves_out_what_it_does_not_draw(board):
    plots, view = board.plots, board.side_view
    for fig in plots.figures.values():
        assert not {"pins", "spread", "regions", "extent"} & drawn_sources(fig)
        for source in (plots.bands, plots.inside):  # drawn as soon as they hold rows
            assert (source.name in drawn_sources(fig)) == (len(source.data["x0"]) > 0)
    side = drawn_sources(view.figure)
    assert not {"pinned-bodies", "pinned-heads", "car-regions"} & side
    for source in (view.deepest, view.car_note):
        assert (source.name in side) == (len(source.data["x"]) > 0)


def test_pins_bands_and_a_profile_bring_their_renderers_and_keys_as_they_come(board):
    board.pin()
    for fig in board.plots.figures.values():
        assert "pins" in drawn_sources(fig)
    assert {"pinned-bodies", "pinned-heads"} <= drawn_sources(board.side_view.figure)
    board.variability.show = True  # outside a server the bands come at once
    for fig in board.plots.figures.values():
        assert "spread" in drawn_sources(fig)
    assert board.plots.spread_legend.visible
    assert all(item.visible for item in board.plots.spread_legend.items)
    board.model.param.update(profile=shipped_profiles()["suv"])
    for fig in board.plots.figures.values():
        assert "regions" in drawn_sources(fig)
    assert "car-regions" in drawn_sources(board.side_view.figure)
    inside = len(board.plots.inside.data["x0"]) > 0
    labels = [str(item.label) for item in board.plots.legends[LEGEND_PLOT].items]
    assert any(INSIDE_LABEL in label for label in labels) == inside
    # the regions' strips, made under the bands, are the paler ones
    (strips,) = [
        r for r in board.plots.figures["C_h"].renderers if r.data_source is board.plots.regions
    ]
    assert strips.glyph.fill_alpha == pytest.approx(0.15)


def test_the_deepest_point_comes_with_its_key_entries(board):
    board.model.param.update(impact_speed=3.0)  # the body inside the car (secant line)
    view = board.side_view
    assert "deepest" in drawn_sources(view.figure)
    for legend in (view.legend, view.phone_legend):
        assert [item for item in legend.items if item.renderers[0].data_source is view.deepest]


@pytest.mark.parametrize(
    "link, sources",
    [("scenario=suv", {"pins"}), ("car=suv", {"regions"}), ("bands=true", {"spread"})],
)
def test_a_link_that_needs_them_at_once_has_them_in_its_first_view(link, sources):
    board = Dashboard(link=link)
    board.page()
    for fig in board.plots.figures.values():
        assert sources <= drawn_sources(fig), link
    if link.startswith("scenario"):
        assert {"pinned-bodies", "pinned-heads"} <= drawn_sources(board.side_view.figure)
