"""The "Data table" tab: the four curves at whole speeds of the display unit, each value the
model's own solution at that speed, drawn while the tab is shown and following the inputs."""

import re

import numpy as np
import pytest

from dashboard.board import DATA_TAB
from dashboard.data_table import NO_VALUE, data_table_html, row_speeds
from dashboard.units import MS_PER_S
from model import DEFAULT_SPEEDS, ImpactModel

LOW, HIGH = DEFAULT_SPEEDS[0], DEFAULT_SPEEDS[-1]


def table_rows(text: str) -> list[list[str]]:
    """The cells of each body row: the speed (its row header), then the four values."""
    body = text.split("<tbody>")[1]
    return [re.findall(r"<t[hd][^>]*>([^<]*)</t[hd]>", row) for row in body.split("</tr>")[:-1]]


@pytest.mark.parametrize(
    ("unit", "shown"),
    [
        ("m/s", list(range(2, 26))),
        ("km/h", list(range(10, 91, 5))),
        ("mph", list(range(6, 55, 2))),
    ],
)
def test_the_rows_are_every_whole_step_of_the_display_unit_over_the_plots_speeds(unit, shown):
    speeds = row_speeds(LOW, HIGH, unit)
    factor = {"m/s": 1.0, "km/h": 3.6, "mph": 3600 / 1609.344}[unit]
    np.testing.assert_allclose(speeds * factor, shown)
    assert speeds.min() >= LOW and speeds.max() <= HIGH


def test_every_value_is_the_models_solution_at_the_rows_speed():
    model = ImpactModel(bonnet_angle=6.0, bonnet_height=0.65)  # head contact at low speeds only
    speeds = row_speeds(LOW, HIGH, "km/h")
    text = data_table_html(model.curves(speeds), "km/h", "distance")
    rows = table_rows(text)
    assert len(rows) == speeds.size
    seen_gap = False
    for speed, (shown_speed, c_h, t_hc, ratio, wad) in zip(speeds, rows, strict=True):
        point = model.solve(speed)  # one speed solved alone, not read from the curves
        assert float(shown_speed) == pytest.approx(speed * 3.6)
        if np.isfinite(point.C_h):
            assert float(c_h) == pytest.approx(point.C_h, abs=5e-4)
            assert float(t_hc) == pytest.approx(point.t_hc * MS_PER_S, abs=0.05)  # in ms
            assert float(ratio) == pytest.approx(point.V_t_ratio, abs=5e-3)
            assert float(wad) == pytest.approx(point.wrap_distance, abs=5e-4)
        else:
            seen_gap = True
            assert c_h == t_hc == ratio == wad == NO_VALUE
    assert seen_gap


def test_every_column_is_headed_with_its_unit():
    text = data_table_html(ImpactModel().curves([2.0, 3.0]), "mph", "ratio")
    heads = re.findall(r'<th scope="col">([^<]*)</th>', text)
    assert heads[0] == "Impact speed (mph)"
    assert heads[1].endswith("(m)") and heads[2].endswith("(ms)")  # as the readout and the plot
    assert heads[3].endswith("(ratio)") and heads[4].startswith("Wrap-around ratio")
    assert "<caption>" in text


def test_the_table_is_drawn_when_its_tab_is_shown_and_follows_the_inputs(board):
    assert board.data_table.pane.object == ""  # not drawn while hidden
    board.tabs.active = DATA_TAB
    before = board.data_table.pane.object
    assert len(table_rows(before)) == 24
    board.controls.sliders["car_mass"].value = 1500.0
    board.refresh()
    after = board.data_table.pane.object
    assert after != before
    first = table_rows(after)[8]  # 10 m/s
    expected = board.model.solve(10.0)
    assert first[0] == "10" and float(first[1]) == pytest.approx(expected.C_h, abs=5e-4)
    board.speed_unit = "km/h"
    assert "Impact speed (km/h)" in board.data_table.pane.object
