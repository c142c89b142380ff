"""The What-drives-it tab in the browser: it follows a slider, its CSVs download, and its
figures' toolbars save them under their names."""

import csv
import io
from pathlib import Path

import pytest

from dashboard.drivers import SAVED_NAMES
from model import ImpactModel
from model.sensitivity import sensitivity
from model.statures import statures_table

from .test_classroom import download as saved
from .test_dashboard_e2e import as_float


def rows_of(text: str) -> list[dict]:
    return list(
        csv.DictReader(io.StringIO("\n".join(x for x in text.splitlines() if x[:1] != "#")))
    )


def download(page, label: str) -> str:
    with page.page.expect_download() as done:
        page.page.get_by_text(label).click()
    return Path(done.value.path()).read_text(encoding="utf-8")


def test_the_tab_follows_a_slider_and_its_csvs_download(dashboard):
    page = dashboard.open()
    page.page.get_by_text("What drives it", exact=True).click()
    page.wait_for_rows("tornado", "label")
    ranked = sensitivity(ImpactModel().inputs(), "C_h")
    shown = page.source("tornado")
    assert shown["label"][-1].startswith("Pedestrian height")  # the largest at the top
    expected = [row.output_at_high - ranked.value for row in ranked.rows[::-1]]
    assert as_float(shown["high"]) == pytest.approx(expected, rel=1e-9)
    assert page.page.get_by_text("not a human-body model's").count() == 1

    page.press("Car mass (kg)", "ArrowRight")  # 1100 → 1110 kg
    page.wait_for_change("tornado", "high", shown["high"])
    moved = sensitivity(ImpactModel(car_mass=1110.0).inputs(), "C_h")
    expected = [row.output_at_high - moved.value for row in moved.rows[::-1]]
    assert as_float(page.source("tornado")["high"]) == pytest.approx(expected, rel=1e-9)

    ranking = rows_of(download(page, "Ranking as CSV"))
    assert [r["input"] for r in ranking] == [row.input for row in moved.rows]
    assert float(ranking[0]["output_at_high [m]"]) == pytest.approx(
        moved.rows[0].output_at_high, rel=1e-9
    )
    text = download(page, "Statures as CSV")
    assert "car_mass=1110 kg" in text.splitlines()[1]
    table = statures_table(ImpactModel(car_mass=1110.0).inputs())
    statures = rows_of(text)
    assert float(statures[2]["t_hc [s]"]) == pytest.approx(table.rows[2]["t_hc"], rel=1e-9)
    assert not page.console_errors and not page.console_warnings


@pytest.mark.parametrize(
    ("figure", "accessible_name"),
    [
        ("tornado-figure", "Inputs ranked by their effect"),
        ("statures-figure", "Test-protocol statures: t_hc against WAD"),
    ],
)
def test_the_toolbars_save_names_its_file_without_asking(dashboard, figure, accessible_name):
    """Before: Bokeh's save tool, given no file name, asked for one."""
    page = dashboard.open()
    page.page.get_by_text("What drives it", exact=True).click()
    page.page.wait_for_function(
        "() => window.__pedimpactModel('tornado-figure').y_range.factors.length > 0"
    )
    page.settle()
    save = page.page.get_by_role("button", name=f"Save ({accessible_name})", exact=True)
    name, png = saved(page, save.click)
    assert name == f"{SAVED_NAMES[figure]}.png" and png.startswith(b"\x89PNG"), name
    assert page.console_errors == []
