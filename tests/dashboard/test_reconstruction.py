"""The reconstruction tab without a browser: its widgets are driven as a user drives them,
and the answer is checked against model.reconstruct, called directly."""

import math
import re
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from dashboard.fields import SEED
from dashboard.reconstruction import C_H, TOLERANCE, WAD, ReconstructionTab, speeds_in_text
from dashboard.units import SPEED_UNITS
from model import ImpactModel
from model.reconstruct import SPEED_RANGE, reconstruct
from model.uncertainty import InputDistributions, Uniform

DIMMED = "opacity"


def type_in(tab, **texts) -> None:
    """Type each text into the tab's box of that name (as a change: Enter or leaving it)."""
    for name, text in texts.items():
        tab.fields[name].box.value = text


@pytest.fixture
def tab():
    """The tab alone, for the side bar's default inputs."""
    return ReconstructionTab(ImpactModel())


def answered(board_or_tab, **texts):
    """The tab after typing `texts` (500 samples) and pressing Reconstruct."""
    tab = getattr(board_or_tab, "reconstruction", board_or_tab)
    tab.samples = 500
    type_in(tab, **texts)
    tab.run()
    return tab


def test_reconstruction_tab_matches_the_python_api(board):
    tab = board.reconstruction
    assert not tab.plots.visible and tab.plots.objects == []  # no empty plots before an answer
    tab = answered(board, wrap_distance="1.45", seed="2")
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
    assert tab.median.data["x"] == pytest.approx([expected.speed_median])
    band = tab.evidence_band.data
    assert [band["y0"][0], band["y1"][0]] == pytest.approx([1.4, 1.5])
    assert tab.status.object == "" and not tab.plots.styles  # current: not marked
    board.speed_unit = "km/h"
    assert f"{expected.speed_median * 3.6:.1f} km/h" in tab.answer.object
    assert tab.status.object == ""  # the same answer, in other units
    board.controls.sliders["car_mass"].value = 1500.0
    assert "The side bar's inputs have changed since this answer" in tab.status.object
    assert DIMMED in tab.plots.styles and DIMMED in tab.answer.styles


def test_reconstruction_tab_with_unknown_braking_and_a_known_pedestrian(board):
    tab = board.reconstruction
    tab.param.update(pedestrian="known", braking="unknown")
    tab = answered(board, C_h="0.75")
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
    tab = answered(board, wrap_distance="4")
    assert math.isnan(tab.outcome.result.speed_median)
    assert "No impact speed fits" in tab.answer.object and "m/s (median)" not in tab.answer.object
    assert tab.message.visible and "No sampled pedestrian" in tab.message.object
    type_in(tab, wrap_distance="")
    tab.region = "windscreen"
    tab.run()  # the secant line has no regions: the last answer stays, the reason is shown
    assert "needs a car profile" in tab.message.object and tab.outcome is not None
    assert "This answer is for WAD 4 m, region struck not known" in tab.status.object


def test_region_alone_is_evidence_on_a_car_profile(board):
    board.controls.car_shape.shape = "Small hatchback"
    tab = board.reconstruction
    tab.region = "windscreen"
    tab = answered(board)
    expected = reconstruct(
        region="windscreen", nominal_inputs=board.model.curve_inputs(), n=500, seed=0
    )
    assert tab.outcome.result.speed_median == pytest.approx(expected.speed_median, rel=1e-12)
    assert tab.evidence_band.data == {"y0": [], "y1": []}  # nothing measured to draw


# --- typed numbers ----------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("name", "text", "said"),
    [
        ("wrap_distance", "-1", "WAD -1 ignored: must be between 0.2 and 5 m"),
        ("wrap_distance", "100", "WAD 100 ignored: must be between 0.2 and 5 m"),
        ("wrap_distance", "nan", "WAD nan ignored: must be between 0.2 and 5 m"),
        ("C_h", "−10", "C_h −10 ignored: must be between 0 and 3 m"),
        ("C_h", "20", "C_h 20 ignored: must be between 0 and 3 m"),
        ("C_h", "0,8", "C_h “0,8” ignored: not a number"),
        ("C_h", "1_0", "C_h “1_0” ignored: not a number"),  # Python's float takes it as 10
        ("wrap_distance", "0_5", "WAD “0_5” ignored: not a number"),
        ("tolerance", "0.0_5", "Tolerance “0.0_5” ignored: not a number"),
        ("tolerance", "", "Tolerance is needed: must be between 0.001 and 1 m"),
        ("seed", "3.5", "Seed 3.5 ignored: must be a whole number, 0 or more"),
        ("seed", "1e20", "Seed 1e20 ignored: must be a whole number, 0 or more"),
        ("seed", "1_0", "Seed 1_0 ignored: must be a whole number, 0 or more"),
        ("seed", "٥", "Seed ٥ ignored: must be a whole number, 0 or more"),  # int() takes it
    ],
)
def test_a_number_not_valid_is_said_beside_its_box_and_nothing_runs_on_it(board, name, text, said):
    tab = answered(board, C_h="0.8")
    before = tab.outcome
    type_in(tab, **{name: text})
    field = tab.fields[name]
    assert field.note.visible and field.note.object == said
    assert "fields have changed" in tab.status.object
    assert DIMMED in tab.plots.styles and DIMMED in tab.answer.styles
    assert all(title.text.endswith("(out of date)") for title in tab_titles(tab))
    tab.run()
    assert tab.outcome is before  # nothing computed for a value the box does not hold
    assert f"Nothing computed: {said}." in tab.message.object
    type_in(tab, C_h="0.8", tolerance="0.05", seed="0", wrap_distance="")
    assert not field.note.visible and tab.status.object == "" and not tab.plots.styles
    assert not any("out of date" in title.text for title in tab_titles(tab))


def tab_titles(tab):
    return [tab.evidence_figure.title, tab.density_figure.title]


def test_the_out_of_date_note_names_what_the_answer_was_for(tab):
    tab = answered(tab, C_h="0.8")
    type_in(tab, C_h="0.9", seed="4")
    tab.braking = "unknown"
    note = tab.status.object
    assert "This answer is for C_h 0.8 m, seed 0, the side bar's braking" in note
    assert "the fields have changed" in note and "side bar" not in note.split(";")[1]


@given(st.floats(allow_nan=False, allow_infinity=False, width=64))
def test_a_typed_number_is_kept_exactly_when_in_range_and_refused_otherwise(number):
    for rule in (WAD, C_H, TOLERANCE):
        inside = rule.low <= number <= rule.high
        if inside:
            assert rule.parse(repr(number)) == number  # the text re-parsed: no coercion
        else:
            with pytest.raises(ValueError, match="ignored"):
                rule.parse(repr(number))


@given(st.integers(min_value=-(10**30), max_value=10**30))
def test_a_seed_is_any_whole_number_from_zero_written_in_digits(number):
    if number >= 0:
        assert SEED.parse(str(number)) == number
        for written in (f"{number}.0", f"{number:e}"):
            with pytest.raises(ValueError, match="whole number"):
                SEED.parse(written)
    else:
        with pytest.raises(ValueError, match="0 or more"):
            SEED.parse(str(number))


# --- units, legend, computing ------------------------------------------------------------------
NUMBER = r"\d+(?:\.\d+)?"


@pytest.mark.parametrize("unit", ["km/h", "mph"])
def test_the_tab_follows_the_speed_unit_everywhere(board, unit):
    tab = answered(board, wrap_distance="1.45")  # fits up to 30 m/s: warns so, in m/s
    in_ms = tab.message.object
    assert "30 m/s" in in_ms
    board.speed_unit = unit
    factor = SPEED_UNITS[unit]
    shown = tab.message.object
    assert "m/s" not in shown.replace("m/s²", "") and unit in shown
    # the same sentences with each speed converted: re-parse both and compare
    assert re.sub(NUMBER, "#", shown.replace(unit, "m/s")) == re.sub(NUMBER, "#", in_ms)
    pairs = zip(re.findall(NUMBER, in_ms), re.findall(NUMBER, shown), strict=True)
    for was, now in pairs:
        if was != now:
            assert float(now) == pytest.approx(float(was) * factor, rel=5e-3)
    assert tab.speeds.label == f"Speeds searched ({unit})"
    assert (tab.speeds.start, tab.speeds.end) == pytest.approx(np.multiply(SPEED_RANGE, factor))
    assert tab.speeds.value == pytest.approx(np.multiply(SPEED_RANGE, factor))
    assert tab.speed_range == SPEED_RANGE and tab.status.object == ""  # unchanged, current
    assert f" {unit}" in tab.answer.object and "m/s" not in tab.answer.object
    for fig in (tab.evidence_figure, tab.density_figure):
        assert fig.xaxis[0].axis_label == f"Impact speed ({unit})"
    tab.speeds.value = (5 * factor, 20 * factor)
    assert tab.speed_range == pytest.approx((5.0, 20.0))
    assert f"speeds {1 * factor:.1f}–{30 * factor:.1f} {unit}" in tab.status.object
    tab.run()
    assert tab.outcome.result.speed_range == pytest.approx((5.0, 20.0))
    assert f"{20 * factor:.1f} {unit} searched" in tab.answer.object


def test_speeds_in_text_converts_speeds_and_leaves_accelerations():
    sentence = "from 1 to 30 m/s (30 m/s), braking 7.85 m/s², 2.5–4 m/s"
    assert speeds_in_text(sentence, "m/s") == sentence
    assert speeds_in_text(sentence, "km/h") == (
        "from 3.6 to 108 km/h (108 km/h), braking 7.85 m/s², 9–14.4 km/h"
    )


def test_both_medians_are_in_legends_placed_outside_the_data(tab):
    tab = answered(tab, wrap_distance="1.45")
    for fig in (tab.evidence_figure, tab.density_figure):
        assert not [item for item in fig.center if type(item).__name__ == "Legend"]
        (legend,) = [item for item in fig.below if type(item).__name__ == "Legend"]
        shown = {r.data_source.name for item in legend.items for r in item.renderers}
        assert {"median-speed", "interval"} <= shown


def test_while_a_new_run_computes_the_old_answer_is_marked(tab, session, wait_until):
    """On a server the run goes to a worker: until its answer comes, the old one is dimmed
    and labelled as being replaced."""
    tab.samples = 500
    type_in(tab, wrap_distance="1.45")
    session.locked(tab.run)
    wait_until(lambda: tab.outcome is not None and not tab.job.running)
    first = tab.outcome

    def rerun():
        type_in(tab, wrap_distance="1.6")
        tab.run()  # still on the loop: the worker's answer cannot have come yet
        return tab.status.object, dict(tab.plots.styles), [t.text for t in tab_titles(tab)]

    status, styles, titles = session.locked(rerun)
    assert "Sampling 500 pedestrians and cars…" in status and "previous" in status
    assert DIMMED in styles and all(title.endswith("(computing…)") for title in titles)
    wait_until(lambda: tab.outcome is not first and not tab.job.running)
    # read once the callback showing the answer has ended (it holds the document's lock)
    status, styles, titles = session.locked(
        lambda: (tab.status.object, tab.plots.styles, [t.text for t in tab_titles(tab)])
    )
    assert status == "" and not styles and titles == ["Sampled WAD", "Likely speeds"]
    expected = reconstruct(1.6, nominal_inputs=ImpactModel().inputs(), n=500)
    assert tab.outcome.result.speed_median == pytest.approx(expected.speed_median, rel=1e-12)
