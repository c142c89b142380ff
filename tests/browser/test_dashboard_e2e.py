"""End-to-end: the dashboard in headless Chromium, driven as a user drives it."""

import csv
import io
import re
from pathlib import Path

import numpy as np
import pytest
from playwright.sync_api import expect

from dashboard.plots import INSIDE_LABEL
from dashboard.units import MS_PER_S
from model import ImpactModel
from model.reconstruct import reconstruct
from model.uncertainty import bands

MAIN_SLIDERS = [
    ("Impact speed (m/s)", "impact_speed"),
    ("Car mass (kg)", "car_mass"),
    ("Bonnet edge height (m)", "bonnet_height"),
    ("Bonnet angle (deg)", "bonnet_angle"),
    ("Pedestrian height (m)", "pedestrian_height"),
    ("Braking (m/s²)", "braking"),
]


def as_float(values):
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def test_page_loads_offline_without_console_errors_or_warnings(dashboard):
    dashboard.open()
    assert dashboard.console_errors == []
    # e.g. BokehJS's "could not set initial ranges" for a plot without data
    assert dashboard.console_warnings == []
    assert dashboard.foreign_requests == [], "the page must make no request outside its server"
    for name in ("plot-C_h", "plot-t_hc", "plot-V_t_ratio", "plot-wrap", "animation"):
        assert dashboard.page.evaluate("(n) => window.__pedimpactModel(n) !== null", name)
    assert "At impact speed 10.0 m/s" in dashboard.readout()


@pytest.mark.parametrize(("label", "name"), MAIN_SLIDERS)
def test_keyboard_slider_move_updates_plots_readout_and_animation(dashboard, label, name):
    page = dashboard.open()
    marker_before = page.source("marker")["C_h"]
    frames_before = page.source("head")["x"]
    curve_before = page.source("curve")["C_h"]
    value_before = page.slider_value(label)
    page.press(label, "ArrowRight")
    page.wait_for_change("marker", "C_h", marker_before)
    page.wait_for_change("head", "x", frames_before)
    page.settle()
    value = page.slider_value(label)
    assert value > value_before
    model = ImpactModel(**{name: value})
    result = model.solve()
    marker = page.source("marker")
    assert marker["C_h"][0] == pytest.approx(result.C_h, rel=1e-9)
    assert marker["t_hc"][0] == pytest.approx(result.t_hc * MS_PER_S, rel=1e-9)
    assert marker["V_t_ratio"][0] == pytest.approx(result.V_t_ratio, rel=1e-9)
    assert marker["wrap"][0] == pytest.approx(result.wrap_distance, rel=1e-9)
    curve = page.source("curve")
    expected = model.curves()
    for key, values in (
        ("C_h", expected.C_h),
        ("t_hc", expected.t_hc * MS_PER_S),
        ("wrap", expected.wrap_distance),
    ):
        assert as_float(curve[key]) == pytest.approx(values, rel=1e-9, nan_ok=True)
    if name != "impact_speed":
        assert curve["C_h"] != curve_before
    assert page.source("head")["x"] != frames_before
    assert page.source("head")["x"][0] == pytest.approx(result.C_h, rel=1e-9)
    expect(page.page.locator(".readout").first).to_contain_text(f"{result.C_h:.3f}")
    assert page.console_errors == []


def test_animation_plays_in_the_browser_without_messages_to_the_server(dashboard):
    """Frames advance and the playback ends on the last one, with no message to the server
    meanwhile (its frame rate is measured by the benchmarks, docs/performance.md)."""
    page = dashboard.open()
    last = page.source("clock")["text"][0]
    page.page.get_by_role("button", name="▶ Play").click()
    page.wait_for_change("clock", "text", [last])  # playback shows frame 0
    first = page.source("clock")["text"]
    sent = len(page.sent)  # the click's message has gone
    page.wait_for_change("clock", "text", first)
    page.wait_for_change("head", "x", page.source("head")["x"])
    page.page.wait_for_function(
        "() => window.__pedimpactModel('frames').__pedimpact.playing === false"
    )
    assert page.sent[sent:] == [], "no message from the browser to the server during playback"
    painted = page.page.evaluate("() => window.__pedimpactModel('frames').__pedimpact.painted")
    assert painted > 2
    assert page.source("clock")["text"][0] == last and last.startswith("t = 199 of 199 ms")


def test_two_browser_contexts_are_independent(browser, server):
    from .conftest import VIEWPORT, Page

    contexts = [browser.new_context(viewport=VIEWPORT) for _ in range(2)]
    try:
        one, two = (Page(c.new_page(), server).open() for c in contexts)
        before = two.source("curve")["C_h"]
        marker = one.source("marker")["C_h"]
        one.press("Car mass (kg)", "End")
        one.wait_for_change("marker", "C_h", marker)
        # a step of its own in the other page: anything sent to it before comes first
        own = two.source("marker")["C_h"]
        two.press("Bonnet angle (deg)", "ArrowRight")
        two.wait_for_change("marker", "C_h", own)
        assert one.source("curve")["C_h"] != before
        expected = ImpactModel(bonnet_angle=10.5).curves().C_h
        assert as_float(two.source("curve")["C_h"]) == pytest.approx(expected, nan_ok=True)
        assert (
            "Car mass (kg): 1100"
            in two.page.locator(".bk-input-group", has_text="Car mass").first.inner_text()
        )
    finally:
        for context in contexts:
            context.close()


def test_outside_the_model_warns_plots_nothing_and_recovers(dashboard):
    page = dashboard.open()
    marker = page.source("marker")["C_h"]
    page.press("Pedestrian height (m)", "Home")  # 0.9 m: bonnet edge above the c.g.
    page.wait_for_change("marker", "C_h", marker)
    expect(page.page.get_by_text("outside this model")).to_be_visible()
    assert all(v is None for v in page.source("curve")["C_h"]), "no wrong numbers plotted"
    bands = page.source("bands")
    assert bands["x0"][0] <= 2.0 and bands["x1"][0] >= 25.0
    nothing = page.source("curve")["C_h"]
    page.press("Pedestrian height (m)", "End")  # 2.2 m: back inside the model
    page.wait_for_change("marker", "C_h", [None])
    page.wait_for_change("curve", "C_h", nothing)
    expected = ImpactModel(pedestrian_height=2.2)
    curve = as_float(page.source("curve")["C_h"])
    assert curve == pytest.approx(expected.curves().C_h, rel=1e-9, nan_ok=True)
    assert np.isfinite(curve).sum() > 100
    assert page.source("marker")["C_h"][0] == pytest.approx(expected.solve().C_h, rel=1e-9)
    expect(page.page.get_by_text("outside this model")).to_have_count(0)


def test_url_query_restores_the_state(dashboard):
    page = dashboard.open("?car_mass=1600.0&orientation=front&braking=7.85&unit=km%2Fh")
    model = ImpactModel(car_mass=1600.0, orientation="front", braking=7.85)
    curve = page.source("curve")
    assert as_float(curve["C_h"]) == pytest.approx(model.curves().C_h, rel=1e-9, nan_ok=True)
    assert curve["speed"][0] == pytest.approx(2.0 * 3.6)
    assert "km/h" in page.readout()
    page.page.wait_for_function("() => location.search.includes('car_mass=1600')")
    assert "car_mass=1600.0" not in page.page.url  # the canonical link: to the slider's step
    assert page.console_errors == []
    assert page.foreign_requests == [], "the page must make no request outside its server"


JS_FIXES_INSTALLED = """() => [
  Bokeh.require("core/dom").InlineStyleSheet.prototype._update,
  Bokeh.require("models/renderers/glyph_renderer").GlyphRendererView.prototype.update_position,
  Bokeh.require("models/annotations/legend").LegendView.prototype._render_items,
].map((method) => method.__pedimpact_fixed === true)"""
JS_LEGEND_ITEMS = """() => {
  const plot = window.__pedimpactModel("plot-V_t_ratio")
  const panels = [...plot.center, ...plot.above, ...plot.right, ...plot.below, ...plot.left]
  const view = Bokeh.index.find_one(panels.find((m) => m.type === "Legend" && m.visible))
  return view.entries.map(({el, label_el}) => {
    const seen = el.dataset.seen === "1"
    el.dataset.seen = "1"
    return [label_el.textContent, seen]
  })
}"""


def test_browser_fixes_keep_the_legend_and_the_address_bar_right(dashboard):
    """dashboard/browser_fixes.js: all three fixes are installed; a slider step leaves the
    legend's items in place but a new entry (the grey band's) rebuilds them; steps replace the
    URL once they rest (dashboard/address_bar.js) instead of adding a history entry each."""
    page = dashboard.open()
    assert page.page.evaluate(JS_FIXES_INSTALLED) == [True] * 3
    # the default car: no grey band, the hatched speeds where the body enters the bonnet
    assert page.page.evaluate(JS_LEGEND_ITEMS) == [["current", False], [INSIDE_LABEL, False]]
    history = page.page.evaluate("() => history.length")
    for _ in range(3):
        marker = page.source("marker")["C_h"]
        page.press("Car mass (kg)", "ArrowRight")
        page.wait_for_change("marker", "C_h", marker)
    page.page.wait_for_function("() => location.search.includes('car_mass=1130')")
    assert page.page.evaluate("() => history.length") == history
    assert page.page.evaluate(JS_LEGEND_ITEMS) == [["current", True], [INSIDE_LABEL, True]]
    page.press("Bonnet angle (deg)", "Home")  # a flat bonnet: no head contact at some speeds
    page.page.wait_for_function(
        f"() => ({JS_LEGEND_ITEMS})().some(([label]) => label === 'no head contact')"
    )
    labels = [label for label, _ in page.page.evaluate(JS_LEGEND_ITEMS)]
    assert labels[:2] == ["current", "no head contact"]
    assert dashboard.console_errors == []


def test_slider_steps_send_the_server_their_values_and_no_fitted_ranges(dashboard):
    """The plots fit their ranges in the browser; sending them back (dashboard/style.py) was
    three more messages per step, for the server to apply before the next step."""
    page = dashboard.open()
    before = len(page.sent)
    for _ in range(2):
        marker = page.source("marker")["C_h"]
        page.press("Car mass (kg)", "ArrowRight")
        page.wait_for_change("marker", "C_h", marker)
    page.settle()  # the plots have fitted their ranges to the new data
    changed = set(re.findall(r'"attr":"(\w+)"', "".join(text for _, text in page.sent[before:])))
    assert "value" in changed
    assert not changed & {"start", "end"}, changed


def test_csv_download_matches_the_model(dashboard):
    page = dashboard.open()
    marker = page.source("marker")["C_h"]
    page.press("Bonnet angle (deg)", "ArrowRight")
    page.wait_for_change("marker", "C_h", marker)
    with page.page.expect_download() as download:
        page.page.get_by_text("Curves as CSV").click()
    text = Path(download.value.path()).read_text(encoding="utf-8")
    lines = text.splitlines()
    assert "bonnet_angle=10.5 deg" in lines[1]
    rows = list(csv.DictReader(io.StringIO("\n".join(x for x in lines if not x.startswith("#")))))
    expected = ImpactModel(bonnet_angle=10.5).curves()
    assert [float(r["C_h [m]"]) for r in rows] == pytest.approx(expected.C_h, rel=1e-9)


def test_bands_switch_draws_the_sampled_bands_and_a_slider_move_redraws_them(dashboard):
    page = dashboard.open()
    page.page.get_by_text("Bands: spread of real pedestrians", exact=True).click()
    page.wait_for_rows("spread", "speed")
    expected = bands(ImpactModel().inputs(), n=2000, seed=0, outputs=["C_h"])
    spread = page.source("spread")
    assert as_float(spread["C_h_95"]) == pytest.approx(
        expected.quantile("C_h", 0.95), rel=1e-9, nan_ok=True
    )
    assert page.page.get_by_text("Shading: 5–95 % and 25–75 % of 2,000").count() == 1
    page.press("Car mass (kg)", "ArrowRight")
    page.wait_for_change("spread", "C_h_95", spread["C_h_95"], timeout=30_000)
    page.wait_for_rows("spread", "speed")
    moved = bands(ImpactModel(car_mass=1110.0).inputs(), n=2000, seed=0, outputs=["C_h"])
    assert as_float(page.source("spread")["C_h_95"]) == pytest.approx(
        moved.quantile("C_h", 0.95), rel=1e-9, nan_ok=True
    )
    assert not page.console_errors


def test_reconstruction_tab_answers_from_a_typed_wrap_distance(dashboard):
    page = dashboard.open()
    page.page.get_by_text("Reconstruct: head strike → speed", exact=True).click()
    box = page.page.locator(".bk-input-group", has_text="Wrap-around distance (m)").locator("input")
    box.fill("1.45")
    box.press("Enter")
    page.page.get_by_role("button", name="Reconstruct impact speed").click()
    page.wait_for_rows("density", "speed")
    expected = reconstruct(1.45, nominal_inputs=ImpactModel().inputs(), n=2000, seed=0)
    answer = page.page.get_by_text(re.compile(r"^Impact speed \d+\.\d m/s"))
    assert answer.inner_text().startswith(f"Impact speed {expected.speed_median:.1f} m/s")
    assert page.page.get_by_text("upper end of the interval is set by that range").count() == 1
    assert not page.console_errors
    assert not page.console_warnings  # the plots came with their data (dashboard/reconstruction.py)


def test_slow_bands_show_progress_and_the_page_keeps_answering(dashboard):
    """On a car profile 2,000 samples take seconds: a progress bar shows while a worker
    thread samples, and a slider moved meanwhile still redraws at once."""
    page = dashboard.open("?car=Small+hatchback&contact=surface")
    page.page.get_by_text("Bands: spread of real pedestrians", exact=True).click()
    progress = page.page.locator("progress.bands-progress")
    progress.wait_for(state="visible", timeout=10_000)
    marker = page.source("marker")["C_h"]
    page.press("Impact speed (m/s)", "ArrowRight")
    page.wait_for_change("marker", "C_h", marker, timeout=2_000)
    assert progress.is_visible(), "the bands were still being sampled"
    page.page.get_by_text("Shading: 5–95 %").wait_for(timeout=60_000)
    assert not progress.is_visible()
    # the job's callback sets the note, then draws the bands (dashboard/variability.py), in
    # messages of their own: the note can reach the browser first
    page.wait_for_rows("spread", "speed")
    assert len(page.source("spread")["speed"]) > 0
    assert not page.console_errors
