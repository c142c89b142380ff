"""The page's looks (dashboard/style.py): the text floors of each mode at every text step, and
the sizes put on the Bokeh models, so that the save tool's images carry them."""

import pytest
from bokeh.document import Document
from bokeh.models import Axis, GlyphRenderer, Label, Legend, NoOverlap, Span, Text

from dashboard.animation import SideView
from dashboard.board import FOLD_SIDEBAR_JS, Dashboard
from dashboard.links import read_link, write_link
from dashboard.page import presenting_link
from dashboard.plots import CurvePlots
from dashboard.style import (
    NORMAL,
    PRESENTING,
    TEXT_STEPS,
    apply_look,
    figure_parts,
    look_for,
    of_type,
)

STEPS = range(len(TEXT_STEPS))


def px(size: str) -> float:
    assert size.endswith("px"), size
    return float(size.removesuffix("px"))


@pytest.mark.parametrize("step", STEPS)
def test_no_text_under_the_floor_of_each_mode(step):
    normal, presenting = look_for(False, step), look_for(True, step)
    for size in ("text", "tick", "axis", "title", "legend", "label"):
        assert getattr(normal, size) >= 14, size
        assert getattr(presenting, size) >= 18 or (size == "tick" and presenting.tick >= 16)
    assert presenting.axis >= 18 and presenting.stroke > normal.stroke


def test_larger_steps_give_larger_text():
    texts = [look_for(True, step).text for step in STEPS]
    assert texts == sorted(texts) and len(set(texts)) == len(texts)


def figures():
    plots, side = CurvePlots(), SideView()
    return [*plots.figures.values(), side.figure]


def test_a_figures_parts_are_what_a_walk_over_its_models_finds():
    """`figure_parts` reads the figure's own lists; Bokeh's walk over every model a figure
    refers to must find no axis, legend, label, span or renderer more, on every figure of the
    page, its deferred tabs' included."""
    board = Dashboard()
    board.page()
    board.deferred.fill_all()
    drivers = (board.drivers.tornado_figure, board.drivers.statures_figure)
    tab = board.reconstruction  # its plots are made for its first answer
    reconstruction = (tab._evidence_figure(), tab._density_figure())
    page = [*board.plots.figures.values(), board.side_view.figure, *drivers, *reconstruction]
    assert len(page) >= 8
    for fig in page:
        walked = fig.references()
        for kind in (Axis, Legend, Label, Span, GlyphRenderer):
            assert set(of_type(figure_parts(fig), kind)) == set(of_type(walked, kind)), kind


def strokes(fig) -> list:
    return [
        (glyph, name, getattr(glyph, name))
        for glyph in (r.glyph for r in fig.select(type=GlyphRenderer))
        for name in ("line_width", "size")
        if isinstance(getattr(glyph, name, None), (int, float))
    ]


@pytest.mark.parametrize("look", [NORMAL, PRESENTING, PRESENTING.scaled(TEXT_STEPS[-1])])
def test_a_look_sets_every_font_of_the_figures(look):
    for fig in figures():
        apply_look(fig, look)
        assert px(fig.title.text_font_size) == look.title
        for axis in fig.select(type=Axis):
            assert px(axis.major_label_text_font_size) == look.tick
            assert px(axis.axis_label_text_font_size) == look.axis
        for legend in fig.select(type=Legend):
            assert px(legend.label_text_font_size) == look.legend
        for renderer in fig.select(type=GlyphRenderer):
            if isinstance(renderer.glyph, Text):
                assert px(renderer.glyph.text_font_size) == look.label


def test_strokes_scale_from_their_own_width_and_do_not_compound():
    for fig in figures():
        made = strokes(fig)
        for _ in range(3):
            apply_look(fig, PRESENTING)
        for glyph, name, width in made:
            assert getattr(glyph, name) == pytest.approx(width * PRESENTING.stroke)
        apply_look(fig, NORMAL)
        for glyph, name, width in made:
            assert getattr(glyph, name) == pytest.approx(width)


@pytest.mark.parametrize(
    ("query", "presenting"),
    [("present=true", True), ("unit=mph&present=true", True), ("present=false", False),
     ("present=yes", False), ("", False), ("present=true&present=false", True)],
)  # fmt: skip
def test_the_sidebar_is_folded_from_the_start_only_when_the_link_asks(query, presenting):
    assert presenting_link(query) is presenting


def test_a_presenting_page_with_larger_text_comes_back_from_its_link():
    board = Dashboard(link="present=true&text=2")
    board.page()
    assert (board.presenting, board.text_step) == (True, 2)
    assert board.plots.figures["C_h"].xaxis[0].major_label_text_font_size == (
        f"{look_for(True, 2).tick}px"
    )
    assert {"present": "true", "text": "2"}.items() <= dict(
        pair.split("=") for pair in board.link().split("&")
    ).items()
    board.header_controls["smaller"].clicks += 1
    board.header_controls["present"].value = False
    assert (board.presenting, board.text_step) == (False, 1)
    assert board.sidebar_column.styles["--pi-text"] == f"{look_for(False, 1).text}px"
    assert board.link() == "text=1"
    board.release()


@pytest.mark.parametrize(
    ("query", "reason"),
    [("present=yes", "must be true or false"), ("text=9", "must be one of 0, 1, 2, 3"),
     ("text=-1", "must be one of")],
)  # fmt: skip
def test_a_bad_look_in_the_link_is_said_in_one_line(query, reason):
    link = read_link(query, ["Secant line (paper)"])
    assert len(link.rejected) == 1 and reason in link.rejected[0]
    assert link.display == {}


def test_the_default_look_is_left_out_of_the_link():
    state = read_link("present=false&text=0", ["Secant line (paper)"])
    state.display |= {"speed_unit": "m/s", "wrap_mode": "distance"}
    state.preset, state.car = "1980s saloon (paper)", "Secant line (paper)"
    state.bands = {"show": False, "who": "any", "samples": 2000, "seed": 0}
    assert write_link(state, "1980s saloon (paper)", "Secant line (paper)") == ""


def test_reset_all_keeps_the_view_and_its_help_says_so():
    board = Dashboard()
    board.sidebar()
    board.param.update(presenting=True, text_step=2)
    board.model.impact_speed = 15.0
    board.reset()
    assert board.model.impact_speed == board.model.param.impact_speed.default
    assert (board.presenting, board.text_step) == (True, 2)
    assert board.look() == look_for(True, 2)
    help_text = board.buttons["reset"].description
    assert "Presenting mode and the text size stay" in help_text, help_text


@pytest.mark.parametrize("query", ["", "present=true"])
def test_the_sidebar_fold_follows_presenting_mode_from_the_page_as_built(query):
    """The hidden toggle whose change folds the sidebar in the browser (FOLD_SIDEBAR_JS)
    holds presenting mode as the page is built from its link, so that leaving or entering
    the mode later is a change that runs the script."""
    board = Dashboard(link=query)
    board.page()
    assert board.folded.active is board.presenting is (query != "")
    board.presenting = not board.presenting
    assert board.folded.active is board.presenting
    scripts = board.folded.js_property_callbacks["change:active"]
    assert [script.code for script in scripts] == [FOLD_SIDEBAR_JS]


def test_tick_labels_that_would_touch_are_left_out_on_every_axis():
    """Against car mass (1000-5000 kg) the narrow wrap-around plot's tick labels ran together:
    on every axis of every figure of the page, a label that would come within
    TICK_LABEL_GAP_PX of the one before is left out (Bokeh's NoOverlap policy)."""
    dashboard = Dashboard()
    doc = Document()
    dashboard.page().server_doc(doc)
    dashboard.deferred.fill_all()
    axes = [model for model in doc.models if isinstance(model, Axis)]
    assert len(axes) >= 14  # the side view's, the four plots', reconstruction's, drivers'
    for axis in axes:
        assert isinstance(axis.major_label_policy, NoOverlap), axis
        assert axis.major_label_policy.min_distance >= 2


def test_the_drivers_figures_are_made_with_the_tab_and_carry_the_look_chosen_before():
    """The What-drives-it tab's figures are not in the page's first view (made when the tab
    is filled, dashboard/drivers.py); made after a change of look, they carry it, as the
    figures made before the change do: the same fonts as a figure of the same kind given
    that look by `apply_look`."""
    board = Dashboard()
    doc = Document()
    board.page().server_doc(doc)
    assert not board.drivers.figures_made()
    assert not [model for model in doc.models if model.name == "statures-figure"]
    board.header_controls["present"].value = True
    board.header_controls["larger"].clicks += 1
    look = board.look()
    assert look != NORMAL
    board.deferred.fill_all()
    made = board.drivers.figures_made()
    assert len(made) == 2 and [model for model in doc.models if model.name == "statures-figure"]
    for fig, fresh in zip(
        made, (board.drivers._tornado_figure(), board.drivers._statures_figure()), strict=True
    ):
        apply_look(fresh, look)
        assert font_sizes(fig) == font_sizes(fresh)
        assert px(fig.title.text_font_size) == look.title
    board.release()


def font_sizes(fig) -> list[str]:
    """Every font size of a figure's parts, in a fixed order."""
    return [
        getattr(model, name)
        for model in figure_parts(fig)
        for name in sorted(model.properties())
        if name.endswith("font_size") and isinstance(getattr(model, name), str)
    ]
