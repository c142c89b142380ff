"""The statures table: rows equal solve() at the same inputs; the line equals numpy's."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from model import ImpactModel
from model.statures import PROTOCOL_SPEED, ROW_OUTPUTS, STATURES, line_fit, statures_table

from .test_properties import INPUTS


@settings(max_examples=30)
@given(INPUTS, st.floats(0.1, 60.0))
def test_rows_equal_solve_at_the_same_inputs(inputs, speed):
    table = statures_table(inputs, speed)
    assert [row["stature"] for row in table.rows] == [name for name, _, _ in STATURES]
    for row, (_, height, mass) in zip(table.rows, STATURES, strict=True):
        single = ImpactModel(
            **{**inputs, "pedestrian_height": height, "pedestrian_mass": mass}
        ).solve(speed)
        assert (row["pedestrian_height"], row["pedestrian_mass"]) == (height, mass)
        assert row["region"] == single.region and row["head_contact"] == single.head_contact
        for name in ROW_OUTPUTS:
            want = getattr(single, name)
            assert (math.isnan(row[name]) and math.isnan(want)) or math.isclose(
                row[name], want, rel_tol=1e-9
            ), name
    with_contact = [row for row in table.rows if row["head_contact"]]
    assert len(table.warnings) == 4 - len(with_contact) + (len(with_contact) < 2)


def test_the_line_is_numpys_least_squares_fit():
    table = statures_table({**ImpactModel().inputs(), "bonnet_height": 0.5})
    assert all(row["head_contact"] for row in table.rows)  # the child too, on a low car
    wad = [row["wrap_distance"] for row in table.rows]
    t_hc = [row["t_hc"] for row in table.rows]
    slope, intercept = np.polyfit(wad, t_hc, 1)
    assert (table.fit.slope, table.fit.intercept) == pytest.approx((slope, intercept), rel=1e-9)
    assert table.fit.r2 == pytest.approx(np.corrcoef(wad, t_hc)[0, 1] ** 2, rel=1e-9)


@settings(max_examples=50)
@given(st.lists(st.tuples(st.floats(-10, 10), st.floats(-10, 10)), min_size=2, max_size=8))
def test_line_fit_matches_polyfit(points):
    x, y = np.array(points).T
    fit = line_fit(x, y)
    if np.ptp(x) < 1e-3:
        return  # a nearly vertical set: polyfit is ill-conditioned there
    slope, intercept = np.polyfit(x, y, 1)
    assert fit.slope == pytest.approx(slope, rel=1e-6, abs=1e-9)
    assert fit.intercept == pytest.approx(intercept, rel=1e-6, abs=1e-9)
    assert 0.0 <= fit.r2 <= 1.0 + 1e-12


def test_a_stature_without_head_contact_is_null_and_left_out_with_a_warning():
    table = statures_table(ImpactModel().inputs())  # the child's c.g. is below the bonnet edge
    child = table.rows[0]
    assert child["head_contact"] is False and math.isnan(child["t_hc"])
    assert table.warnings[0].startswith("No head contact for the 6-year-old child")
    adults = table.rows[1:]
    expected = line_fit([r["wrap_distance"] for r in adults], [r["t_hc"] for r in adults])
    assert table.fit == expected


def test_line_fit_without_two_distinct_points_is_nan():
    for x, y in (([], []), ([1.0], [2.0]), ([1.0, 1.0], [2.0, 3.0])):
        fit = line_fit(x, y)
        assert math.isnan(fit.slope) and math.isnan(fit.intercept) and math.isnan(fit.r2)


def test_the_default_speed_is_40_kmh_and_the_note_says_what_the_figures_are():
    table = statures_table(ImpactModel().inputs())
    assert table.impact_speed == PROTOCOL_SPEED == pytest.approx(40 / 3.6)
    assert "single-segment" in table.note and "not a human-body model" in table.note


def test_a_bad_speed_is_one_line():
    with pytest.raises(ValueError, match="impact_speed"):
        statures_table(ImpactModel().inputs(), 100.0)


def test_the_csv_holds_the_rows_and_the_fit():
    import csv
    import io

    from model.export import statures_to_csv

    inputs = ImpactModel(car_mass=1500).inputs()
    table = statures_table(inputs)
    text = statures_to_csv(table, inputs)
    comments = [line for line in text.splitlines() if line.startswith("#")]
    assert "car_mass=1500 kg" in comments[1] and "pedestrian_height" not in comments[1]
    assert any(line.startswith("# note: These are the single-segment") for line in comments)
    rows = list(csv.DictReader(line for line in text.splitlines() if not line.startswith("#")))
    assert [r["stature"] for r in rows] == [r["stature"] for r in table.rows]
    assert rows[0]["t_hc [s]"] == "" and not table.rows[0]["head_contact"]
    assert float(rows[2]["t_hc [s]"]) == pytest.approx(table.rows[2]["t_hc"], rel=1e-9)
    assert f"r2 = {table.fit.r2:.10g}" in text
    assert io.StringIO(text).readline().startswith("# pedimpact")


@pytest.mark.parametrize("car", ["saloon_1980s", "large_saloon", "small_hatchback", None])
def test_the_note_holds_on_the_saloons_the_model_strikes_later_and_nearer(car):
    """MODEL_NOTE says this model's head strike comes later and nearer the front than the
    full-scale tests it cites (over 141 ms, WAD about 2.2 m): true for the 50th percentile
    male on every saloon-like front shipped."""
    from model.profile_io import load_profile

    inputs = ImpactModel(profile=car and load_profile(car)).inputs()
    male = statures_table(inputs).rows[2]
    assert male["t_hc"] > 0.141 and male["wrap_distance"] < 2.2


def test_the_note_says_how_far_the_figures_lie_from_the_tests():
    """The note gives the 50th percentile male's own figures (solved here one at a time,
    not through the table's batch) and their distance from the tests' 135-141 ms and
    2.2 m; without his head contact, or at another speed than the tests', it says nothing
    more than MODEL_NOTE."""
    from model.statures import MODEL_NOTE, PROTOCOL_SPEED

    male = ImpactModel(pedestrian_height=1.753, pedestrian_mass=78.2).solve(PROTOCOL_SPEED)
    note = statures_table(ImpactModel().inputs()).note
    later = f"{1000 * (male.t_hc - 0.141):.0f}-{1000 * (male.t_hc - 0.135):.0f} ms later"
    assert note.startswith(MODEL_NOTE)
    assert f"head contact at {1000 * male.t_hc:.0f} ms" in note and later in note
    assert f"{2.2 - male.wrap_distance:.2f} m shorter" in note
    high_front = ImpactModel(bonnet_height=1.6).inputs()  # above his c.g.: no contact
    assert statures_table(high_front).note == MODEL_NOTE
    # the tests were at 40 km/h: struck at another speed the figures are not set beside them
    assert statures_table(ImpactModel().inputs(), impact_speed=8.0).note == MODEL_NOTE
