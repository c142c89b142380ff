"""The plots and the side view keep their shape in every state: outside the model, without
head contact, and back (no browser: the figures' sources, annotations and legends)."""

from types import SimpleNamespace

import numpy as np
import pytest
from bokeh.core.property.vectorization import Field
from bokeh.models import GlyphRenderer, HSpan

from dashboard.plots import INSIDE_LABEL, KEYS, LEGEND_PLOT, NO_CONTACT_NOTE, empty_note
from dashboard.units import MS_PER_S
from model import ImpactModel
from model.profile_io import shipped_profiles
from model.solution import CAR_STOPPED, NO_CONTACT, ON_GROUND, OUTSIDE_MODEL

OUTSIDE = [{"pedestrian_height": 0.9}, {"bonnet_height": 1.6}]
"""Settings with the bonnet edge above the pedestrian's c.g. (h <= 0): no speed has contact."""
NO_CONTACT_AT_SPEED = {"bonnet_angle": 6.0, "bonnet_height": 0.65, "impact_speed": 20.0}
"""Head contact at low speeds only: none at the current speed."""


def y_values(fig) -> np.ndarray:
    """Every finite y coordinate the figure's renderers hold, drawn or not: what BokehJS fits
    the figure's y range to (it cannot set one from nothing)."""
    found = []
    for renderer in fig.renderers:
        if not isinstance(renderer, GlyphRenderer):
            continue
        glyph, data = renderer.glyph, renderer.data_source.data
        names = ("y",) if isinstance(glyph, HSpan) else ("y", "ys", "y1", "y2")
        for name in names:
            if name in glyph.properties() and isinstance(field := getattr(glyph, name), str):
                for value in data.get(field, []):
                    found.extend(np.ravel(np.asarray(value, dtype=float)))
    found = np.asarray(found, dtype=float)
    return found[np.isfinite(found)]


def shown_labels(legend) -> set[str]:
    """The labels a legend shows: its visible items' fixed labels, and the values of the label
    column of its visible items labelled from a column."""
    labels = set()
    for item in legend.items:
        if not item.visible:
            continue
        label = item.label
        if isinstance(label, Field):
            labels.update(item.renderers[0].data_source.data[label.field])
        else:
            labels.add(label.value)
    return labels


def legend_of(board):
    return board.plots.legends[LEGEND_PLOT]


@pytest.mark.parametrize("inputs", OUTSIDE)
def test_an_empty_plot_keeps_axes_on_the_last_good_ranges_and_says_why(board, inputs):
    board.controls.sliders["car_mass"].value = 1500.0  # the last curves with head contact
    reference = ImpactModel(car_mass=1500.0).curves()
    board.model.param.update(**inputs)
    assert board.result.status == OUTSIDE_MODEL and board.alert.visible
    for key, fig in board.plots.figures.items():
        assert np.isnan(np.asarray(board.plots.curve.data[key], dtype=float)).all()
        y = y_values(fig)
        assert y.size >= 2 and y.min() < y.max(), key
        expected = {"C_h": reference.C_h, "t_hc": reference.t_hc * MS_PER_S}.get(key)
        if expected is not None:  # the y range of the last good curves
            assert (y.min(), y.max()) == pytest.approx((expected.min(), expected.max()))
        note = board.plots.notes[key]
        assert note.visible and "outside the model" in note.text
    assert not any(span.visible for span in board.plots.spans), "no value: no speed marker"
    board.controls.reset()
    assert not any(note.visible for note in board.plots.notes.values())
    assert all(span.visible for span in board.plots.spans)


def test_a_page_opened_outside_the_model_takes_the_default_inputs_ranges():
    from dashboard.board import Dashboard

    board = Dashboard(ImpactModel(pedestrian_height=0.9))
    default = ImpactModel().curves()
    y = y_values(board.plots.figures["V_t_ratio"])
    assert (y.min(), y.max()) == pytest.approx((default.V_t_ratio.min(), default.V_t_ratio.max()))


def test_without_contact_at_the_speed_the_marker_is_hidden_and_the_curves_stay(board):
    board.model.param.update(**NO_CONTACT_AT_SPEED)
    assert board.result.status == NO_CONTACT
    assert not any(span.visible for span in board.plots.spans)
    assert not any(note.visible for note in board.plots.notes.values()), "the curves have values"
    board.model.impact_speed = 5.0
    assert board.result.head_contact
    assert all(span.visible and span.location == 5.0 for span in board.plots.spans)


def test_short_notes_name_the_status_every_speed_shares():
    def curves(*statuses, h=0.2):
        return SimpleNamespace(h=h, status=np.array(statuses))

    assert empty_note(curves(OUTSIDE_MODEL, h=-0.1)).startswith("Bonnet edge above the c.g.")
    assert empty_note(curves(CAR_STOPPED, CAR_STOPPED)).startswith("The car stops")
    assert empty_note(curves(NO_CONTACT, CAR_STOPPED)) == NO_CONTACT_NOTE
    assert empty_note(curves(ON_GROUND, ON_GROUND)).startswith("The head reaches the ground")
    assert empty_note(curves("a_status_added_later")) == NO_CONTACT_NOTE


def inside_entry(board) -> set:
    """The legend entry of the hatched strips where the body is inside the car, if drawn."""
    return {INSIDE_LABEL} if len(board.plots.inside.data["x0"]) else set()


def test_the_legend_shows_only_what_is_drawn(board):
    legend = legend_of(board)
    assert inside_entry(board), "the default car: the body passes into it at low speeds"
    assert shown_labels(legend) == {"current", INSIDE_LABEL}, "no grey band: no entry"
    board.model.param.update(**NO_CONTACT_AT_SPEED)
    assert shown_labels(legend) == {"current", "no head contact"} | inside_entry(board)
    board.pin()  # the pins' key is the list in the side bar, not the plot's legend
    assert shown_labels(legend) == {"current", "no head contact"} | inside_entry(board)
    board.clear_pins()
    board.model.param.update(pedestrian_height=0.9)  # no curve left: only the grey band
    assert shown_labels(legend) == {"no head contact"}
    assert not any(item.visible for item in board.plots.spread_legend.items)


def test_every_shown_legend_entry_has_a_visible_renderer_with_data(board):
    """In every state, each entry a legend shows has its renderers visible and holding a
    number to draw (else it would show without a swatch)."""
    hatchback = {"profile": shipped_profiles()["small_hatchback"], "impact_speed": 12.0}
    for state in [{}, NO_CONTACT_AT_SPEED, *OUTSIDE, hatchback]:
        board.controls.reset()
        board.model.param.update(**state)
        legends = [
            *board.plots.legends.values(),
            board.side_view.legend,
            board.side_view.phone_legend,
        ]
        for legend in legends:
            for item in legend.items:
                if not item.visible:
                    continue
                for renderer in item.renderers:
                    assert renderer.visible
                    numbers = [  # each row's values, one or a line's list
                        np.asarray([x for row in column for x in np.ravel(row)], dtype=float)
                        for name, column in renderer.data_source.data.items()
                        if name not in ("label", "colour", "text")
                    ]
                    assert any(np.isfinite(c).any() for c in numbers), (state, item.label)


def test_the_side_view_legend_drops_the_wrap_path_without_contact_and_the_trace_standing(board):
    labels = lambda: shown_labels(board.side_view.legend)  # noqa: E731
    everything = {"bonnet secant line", "wrap-around distance", "head centre path"}
    assert labels() == everything
    board.model.param.update(**NO_CONTACT_AT_SPEED)
    assert labels() == everything - {"wrap-around distance"}
    board.model.param.update(pedestrian_height=0.9)  # standing: one frame, no path
    assert labels() == {"bonnet secant line"}


def test_no_plot_is_left_without_a_y_range_in_any_state(board):
    for state in [*OUTSIDE, NO_CONTACT_AT_SPEED, {"braking": 10.0, "impact_speed": 25.0}]:
        board.controls.reset()
        board.model.param.update(**state)
        for key in KEYS:
            assert y_values(board.plots.figures[key]).size >= 2, (state, key)
