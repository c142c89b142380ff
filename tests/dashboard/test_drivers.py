"""The What-drives-it tab without a browser: it shows the library's figures, follows the
side bar only while shown, and its downloads are the library's CSVs."""

import csv
import html
import math

import numpy as np
import pytest
from bokeh.models import SaveTool

from dashboard.board import COLLISION_TAB, DRIVERS_TAB
from dashboard.drivers import (
    SAVED_NAMES,
    DriversTab,
    statures_columns,
    statures_html,
    tornado_columns,
)
from model import ImpactModel
from model.profile_io import load_profile
from model.sensitivity import sensitivity
from model.statures import statures_table


def test_the_tab_follows_the_side_bar_only_while_shown(board):
    tab = board.drivers
    assert len(tab.tornado.data["label"]) == 0  # hidden: nothing computed yet
    board.tabs.active = DRIVERS_TAB
    ranked = sensitivity(board.model.inputs(), "C_h")
    assert list(tab.tornado.data["label"]) == tornado_columns(ranked)["label"]
    board.model.car_mass = 1500.0
    moved = sensitivity(ImpactModel(car_mass=1500.0).inputs(), "C_h")
    assert tab.ranked == moved
    high = [row.output_at_high - moved.value for row in moved.rows[::-1]]
    assert np.allclose(tab.tornado.data["high"], high, rtol=1e-12)
    assert tab.table.fit == statures_table(ImpactModel(car_mass=1500.0).inputs()).fit
    board.tabs.active = COLLISION_TAB
    board.model.car_mass = 1600.0
    assert tab.ranked == moved  # hidden: left as it was ...
    board.tabs.active = DRIVERS_TAB
    assert tab.ranked == sensitivity(ImpactModel(car_mass=1600.0).inputs(), "C_h")  # ... till shown


def test_the_output_chosen_is_ranked(board):
    board.tabs.active = DRIVERS_TAB
    board.drivers.output = "V_t_ratio"
    assert board.drivers.ranked.output == "V_t_ratio"
    assert board.drivers.tornado_figure.title.text.startswith("V_t_ratio = ")


def test_on_a_profile_the_ranking_runs_as_a_job(board):
    """Outside a server a job runs at once: the tornado is the library's for the profile."""
    board.tabs.active = DRIVERS_TAB
    board.model.profile = load_profile("small_hatchback")
    expected = sensitivity(board.model.inputs(), "C_h")
    assert board.drivers.ranked == expected and not board.drivers.job.running
    assert board.drivers.tornado_pane.styles == {"opacity": "1"}


def test_the_statures_say_plainly_what_they_are():
    table = statures_table(ImpactModel().inputs())
    shown = html.unescape(statures_html(table))
    assert "single-segment rigid-body model's figures, not a human-body model's" in shown
    assert "135-141 ms" in shown and "2.2 m" in shown
    assert "No head contact for the 6-year-old child, left out of the fit." in shown
    assert "186.2" in shown  # the 50th percentile male's t_hc in ms


def test_the_downloads_are_the_library_csvs(board):
    board.tabs.active = DRIVERS_TAB
    board.model.braking = 7.85
    tab = board.drivers
    rows = list(csv.DictReader(x for x in tab.sensitivity_csv().splitlines() if x[:1] != "#"))
    expected = sensitivity(board.model.inputs(), "C_h")
    assert [r["input"] for r in rows] == [row.input for row in expected.rows]
    statures = list(csv.DictReader(x for x in tab.statures_csv().splitlines() if x[:1] != "#"))
    table = statures_table(board.model.inputs())
    for got, row in zip(statures, table.rows, strict=True):
        want = row["t_hc"]
        assert (got["t_hc [s]"] == "" and math.isnan(want)) or float(
            got["t_hc [s]"]
        ) == pytest.approx(want, rel=1e-9)


def test_a_tab_without_any_head_contact_says_so():
    tab = DriversTab(ImpactModel(bonnet_height=1.5, pedestrian_height=1.7))
    tab.show(True)
    assert math.isnan(tab.ranked.value)
    assert "no head contact" in tab.tornado_figure.title.text
    assert "fewer than two statures have head contact" in tab.statures.object
    assert len(tab.points.data["x"]) == 0 and len(tab.fit_line.data["x"]) == 0


KMH = 3.6
"""km/h per m/s."""


def test_the_tab_shows_speeds_in_the_side_bars_unit(board):
    board.tabs.active = DRIVERS_TAB
    board.drivers.output = "V_t"
    board.speed_unit = "km/h"
    tab = board.drivers
    expected = sensitivity(board.model.inputs(), "V_t")
    high = [(row.output_at_high - expected.value) * KMH for row in expected.rows[::-1]]
    assert np.allclose(tab.tornado.data["high"], high, rtol=1e-12)
    assert (
        tab.tornado_figure.title.text == f"V_t = {expected.value * KMH:.4g} km/h now, inputs ±10 %"
    )
    assert tab.tornado_figure.xaxis[0].axis_label.startswith("change of V_t (km/h)")
    speed_row = next(r for r in expected.rows if r.input == "impact_speed")
    ends = tab.tornado.data["ends"][expected.rows[::-1].index(speed_row)]
    assert ends == f"{speed_row.low_value * KMH:.4g} → {speed_row.high_value * KMH:.4g} km/h"
    assert tab.statures_figure.title.text == "t_hc against WAD at 40 km/h"
    assert "Struck at 40 km/h by" in tab.statures.object
    assert "V_t (km/h): " in next(iter(k for k, v in tab.choose.options.items() if v == "V_t"))
    board.speed_unit = "m/s"
    assert tab.statures_figure.title.text == "t_hc against WAD at 11.1 m/s"
    assert "Struck at 11.11 m/s by" in tab.statures.object
    assert tab.tornado_figure.title.text == f"V_t = {expected.value:.4g} m/s now, inputs ±10 %"
    board.drivers.output = "C_h"  # not a speed: the same in any unit
    metres = list(tab.tornado.data["high"])
    board.speed_unit = "mph"
    assert np.allclose(tab.tornado.data["high"], metres)


@pytest.mark.parametrize(
    "inputs", [{}, {"bonnet_angle": 20.0}, {"car_mass": 2500.0, "braking": 7.85}]
)
def test_each_stature_label_runs_towards_the_middle_on_the_side_away_from_the_line(inputs):
    """Before: every label ran right of its point, and the rightmost point's ("male 95th")
    past the frame in presenting mode."""
    points, _ = statures_columns(statures_table(ImpactModel(**inputs).inputs()))
    x, y = np.asarray(points["x"]), np.asarray(points["y"])
    assert x.size >= 3, points
    middle = (x.min() + x.max()) / 2
    dx = np.asarray(points["dx"])
    assert np.all((x - middle) * dx <= 0) and np.all(dx != 0), points  # towards the middle
    assert points["align"] == ["right" if d < 0 else "left" for d in dx], points
    slope, intercept = np.polyfit(x, y, 1)  # the least-squares line, found again
    above = y > slope * x + intercept
    assert points["baseline"] == ["bottom" if a else "top" for a in above], points
    assert np.all(np.sign(points["dy"]) == np.where(above, -1, 1)), points  # up, or down


def test_the_figures_toolbar_saves_name_their_files():
    """Before: the toolbar's Save asked for a file name (Bokeh's save tool without one)."""
    tab = DriversTab(ImpactModel())
    for fig in (tab.tornado_figure, tab.statures_figure):
        (save,) = [tool for tool in fig.toolbar.tools if isinstance(tool, SaveTool)]
        assert save.filename == SAVED_NAMES[fig.name] and save.filename.startswith("pedimpact_")
