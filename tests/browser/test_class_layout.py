"""In the browser, the sizes a class reads: the four plots' data areas at 1366 × 768 in both
modes with no scroll, legends beside the frames (never over a curve or the side view's
clock), the zone labels apart, the pins' key in a saved plot (by the side bar's export and
by the plot's own toolbar), the presenting look on the other tabs' plots."""

from __future__ import annotations

import io
from itertools import pairwise
from xml.etree import ElementTree

import pytest
from PIL import Image

from dashboard.plots import PLOTS as PLOT_SPECS
from dashboard.plots import SAVED_KEY
from dashboard.style import look_for

from .conftest import VIEWPORT
from .test_classroom import JS_SIZE, download
from .test_presenting import JS_BOXES, open_at, shared_at

JS_FRAMES = """() => {
  // each figure's data area (Bokeh's frame) and where its legends are placed
  const found = {}
  for (const model of Bokeh.documents[0]._all_models.values()) {
    if (model.type !== 'Figure' || !(model.name === 'animation' || model.name.startsWith('plot-')))
      continue
    const view = Bokeh.index.find_one(model)
    const place = (item) => ['center', 'above', 'below', 'left', 'right']
      .find((side) => model[side].includes(item))
    const legends = [...model.center, ...model.above, ...model.below, ...model.right]
      .filter((item) => item.type === 'Legend' && item.visible)
      // shown in this window: the side view has a key for a phone and one for wider windows
      .filter((item) => view.renderer_views.get(item).el.getClientRects().length > 0).map(place)
    found[model.name] = {frame: [view.frame.bbox.width, view.frame.bbox.height], legends}
  }
  return found
}"""
JS_FIGURE_SIZES = """(names) => {
  const px = (size) => parseFloat(typeof size === 'string' ? size : size.value)
  const found = {}
  for (const model of Bokeh.documents[0]._all_models.values())
    if (model.type === 'Figure' && names.includes(model.name))
      found[model.name] = {title: px(model.title.text_font_size),
        tick: Math.min(...[...model.left, ...model.below]
          .filter((axis) => axis.major_label_text_font_size != null)
          .map((axis) => px(axis.major_label_text_font_size)))}
  return found
}"""
JS_ZONE_LABELS = r"""async () => {
  // the wrap plot drawn as SVG: the y of each zone label it shows, and their font size
  const fig = Array.from(Bokeh.documents[0]._all_models.values())
    .find((model) => model.name === 'plot-wrap')
  const svg = await Bokeh.index.find_one(fig).export('svg').to_blob().then((b) => b.text())
  const doc = new DOMParser().parseFromString(svg, 'image/svg+xml')
  const labels = Array.from(doc.querySelectorAll('text'))
    .filter((text) => /^WAD \d+$/.test(text.textContent))
    .map((text) => ({text: text.textContent, y: parseFloat(text.getAttribute('y'))}))
    .filter((label, i, all) => all.findIndex((other) => other.text === label.text) === i)
  const axis = fig.right.find((axis) => axis.name === 'zone-axis')
  return {labels, size: parseFloat(axis.major_label_text_font_size)}
}"""
PLOTS = ("plot-C_h", "plot-t_hc", "plot-V_t_ratio", "plot-wrap")


def no_scroll(page) -> dict:
    layout = page.page.evaluate(JS_BOXES)
    width, height, inner_width, inner_height = layout["page"]
    assert (width, height) == (inner_width, inner_height), "the page scrolls"
    scroll_width, client_width, scroll_height, client_height = layout["main"]
    assert scroll_height <= client_height and scroll_width <= client_width, layout["main"]
    for name, box in layout["boxes"].items():
        assert box["bottom"] <= inner_height and box["right"] <= inner_width, (name, box)
    return layout


@pytest.mark.parametrize(
    ("query", "lowest", "highest"), [("", 100, 135), ("?present=true", 80, 100)]
)
def test_the_plots_data_areas_at_1366_by_768_with_no_scroll(shared_page, query, lowest, highest):
    """Before: 51 px (normal) and 53 px (presenting). The plot with the legend band above
    its frame is the lowest; the others reach `highest`. (At a desk the V_t plot's key takes
    two lines of its 206 px frame, which its one row overran: 105 px left, not 115.)"""
    page = shared_at(shared_page, (VIEWPORT["width"], VIEWPORT["height"]), query)
    no_scroll(page)
    frames = page.page.evaluate(JS_FRAMES)
    heights = [frames[name]["frame"][1] for name in PLOTS]
    assert min(heights) >= lowest and sorted(heights)[1] >= highest, frames
    assert min(frames[name]["frame"][0] for name in PLOTS) >= 110, frames
    if not query:
        assert page.page.evaluate(JS_BOXES)["sidebar"] > 300, "measured with the sidebar open"
    assert page.console_errors == []


def test_the_plots_grow_with_a_1920_by_1080_window(shared_page):
    frames = shared_at(shared_page, (1920, 1080)).page.evaluate(JS_FRAMES)
    assert min(frames[name]["frame"][1] for name in PLOTS) >= 200, frames
    assert frames["animation"]["frame"][1] >= 240, frames


@pytest.mark.parametrize(
    ("size", "query"),
    [((1366, 768), ""), ((1366, 768), "?present=true"), ((911, 512), ""), ((1093, 614), "")],
)
def test_no_legend_lies_in_a_data_area(shared_page, size, query):
    """The legends of the four plots and the side view sit in a band beside the frame, so
    that none covers a curve or the side view's clock (at 150 % zoom it did): the side
    view's at the frame's right, or under it in a side view too narrow for both (150 %
    zoom, dashboard/animation.py KEY_BESIDE_WIDTH)."""
    frames = shared_at(shared_page, size, query).page.evaluate(JS_FRAMES)
    assert frames["plot-V_t_ratio"]["legends"] == ["above"], frames
    side = "below" if size == (911, 512) else "right"
    assert frames["animation"]["legends"] == [side], frames
    assert all("center" not in found["legends"] for found in frames.values()), frames


def test_zone_labels_that_would_touch_are_left_out(shared_page):
    """In presenting mode's short wrap plot WAD 1500 and WAD 1700 touched: the labels drawn
    are at least a line apart."""
    page = shared_at(shared_page, (VIEWPORT["width"], VIEWPORT["height"]), "?present=true")
    found = page.page.evaluate(JS_ZONE_LABELS)
    ys = sorted(label["y"] for label in found["labels"])
    assert len(ys) >= 2, found
    assert all(b - a >= found["size"] for a, b in pairwise(ys)), found
    assert {"WAD 1000", "WAD 2100"} <= {label["text"] for label in found["labels"]}, found


def test_a_saved_plot_carries_the_pins_key(dashboard):
    page = dashboard.open()
    page.page.get_by_role("button", name="Pin curves", exact=True).click()
    page.wait_for_rows("pins", "label")
    label = page.source("pins")["label"][0]
    page.page.evaluate("() => { window.__pedimpactModel('export-choice').value = 'where-C_h' }")
    _, svg = download(page, lambda: page.page.locator(".bk-btn", has_text="⬇ SVG").first.click())
    texts = [node.text for node in ElementTree.fromstring(svg).iter() if node.text]
    assert label in texts, (label, texts)
    keys = page.page.evaluate(
        """() => Array.from(Bokeh.documents[0]._all_models.values())
             .filter((m) => m.name === 'pin-key').map((m) => m.visible)"""
    )
    assert keys and not any(keys), "hidden again on the page"
    assert page.console_errors == []


def test_presenting_mode_puts_its_look_on_the_other_tabs_plots(browser, server):
    context, page = open_at(
        browser, server, (VIEWPORT["width"], VIEWPORT["height"]), "?present=true"
    )
    try:
        look = look_for(True, 0)
        page.page.get_by_text("What drives it", exact=True).click()
        page.page.get_by_text("Reconstruct: head strike → speed", exact=True).click()
        box = page.page.locator(".bk-input-group", has_text="Wrap-around distance (m)")
        box.locator("input").fill("1.45")
        box.locator("input").press("Enter")
        page.page.get_by_role("button", name="Reconstruct impact speed").click()
        page.wait_for_rows("density", "speed", timeout=120_000)
        names = ["reconstruct-evidence", "reconstruct-density", "tornado-figure"]
        sizes = page.page.evaluate(JS_FIGURE_SIZES, names)
        assert set(sizes) == set(names), sizes
        for found in sizes.values():
            assert found == {"title": look.title, "tick": look.tick}, sizes
    finally:
        context.close()


JS_SHOWN_ENTRIES = """(names) => {
  // the labels of the entries the page shows in the keys above these plots' frames
  const labels = []
  for (const name of names) {
    const fig = window.__pedimpactModel(name)
    const view = Bokeh.index.find_one(fig)
    for (const legend of fig.above.filter((item) => item.type === 'Legend' && item.visible))
      for (const entry of view.renderer_views.get(legend).entries)
        if (entry.item.visible) labels.push(entry.label)
  }
  return labels
}"""


@pytest.mark.parametrize(
    ("choice", "figure"), [("when-t_hc", "plot-t_hc"), ("where-C_h", "plot-C_h")]
)
def test_a_saved_plot_names_every_line_it_draws(dashboard, choice, figure):
    """The page names the current curve, the grey bands, the hatching, the struck regions
    and the Monte Carlo bands once, in the keys of three plots: a t_hc or C_h plot saved for
    a slide had no key for its lines. Its image carries every entry the other plots' keys
    show, and the page hides them again."""
    page = dashboard.open("?car=Small+hatchback&bands=true&bands_samples=500")
    page.wait_for_rows("spread", "speed", 120_000)
    page.wait_for_rows("car-regions", "label")
    page.settle()
    others = [name for name in PLOTS if name != figure]
    wanted = set(page.page.evaluate(JS_SHOWN_ENTRIES, others))
    assert "current" in wanted and len(wanted) >= 3, wanted
    page.page.evaluate(
        "(choice) => { window.__pedimpactModel('export-choice').value = choice }", choice
    )
    _, svg = download(page, lambda: page.page.locator(".bk-btn", has_text="⬇ SVG").first.click())
    texts = {node.text for node in ElementTree.fromstring(svg).iter() if node.text}
    assert wanted <= texts, (wanted - texts, texts)
    assert_saved_keys_hidden(page)
    assert page.console_errors == []


def assert_saved_keys_hidden(page):
    """The saved plots' keys (SAVED_KEY), shown only while a plot is exported, are hidden
    again on the page, one per plot."""
    page.settle()
    hidden = page.page.evaluate(
        """(name) => Array.from(Bokeh.documents[0]._all_models.values())
             .filter((m) => m.name === name).map((m) => m.visible)""",
        SAVED_KEY,
    )
    assert len(hidden) == len(PLOTS) and not any(hidden), "hidden again on the page"


JS_WATCH_SAVE = """(name) => {
  // from now on, the labels of the entries a figure's shown keys hold when it is exported
  const view = Bokeh.index.find_one(window.__pedimpactModel(name))
  const own = view.export.bind(view)
  window.__pedimpactSaved = null
  view.export = (...args) => {
    const labels = []
    for (const legend of [...view.model.above, ...view.model.below, ...view.model.right]) {
      if (legend.type !== 'Legend' || !legend.visible) continue
      for (const entry of view.renderer_views.get(legend).entries)
        if (entry.item.visible) labels.push(entry.label)
    }
    window.__pedimpactSaved = {labels, format: args[0]}
    return own(...args)
  }
}"""


@pytest.mark.parametrize(
    ("choice", "figure"), [("when-t_hc", "plot-t_hc"), ("where-C_h", "plot-C_h")]
)
def test_the_toolbars_save_gives_the_whole_key_and_names_its_file(dashboard, choice, figure):
    """Before: Bokeh's own save tool saved a plot with its own key only, so a t_hc or C_h
    image had no key for its lines (the keys are shared among the plots), and under the
    plot's key alone. It saves as the side bar's PNG export does, no prompt."""
    page = dashboard.open("?car=Small+hatchback&bands=true&bands_samples=500")
    page.wait_for_rows("spread", "speed", 120_000)
    page.wait_for_rows("car-regions", "label")
    page.page.wait_for_function(
        "() => window.__pedimpactModel('export-choice').tags[0] !== 'default'"
    )
    page.settle()
    wanted = set(page.page.evaluate(JS_SHOWN_ENTRIES, PLOTS))  # every key the page shows
    assert "current" in wanted and len(wanted) >= 4, wanted
    width, height = page.page.evaluate(JS_SIZE, figure)
    page.page.evaluate(JS_WATCH_SAVE, figure)
    title = next(spec.title for spec in PLOT_SPECS if f"plot-{spec.key}" == figure)
    save = page.page.get_by_role("button", name=f"Save ({title})", exact=True)
    if not save.is_visible():  # in the toolbar's "⋯" menu
        page.page.get_by_role("button", name=f"More tools ({title})", exact=True).click()
        save = page.page.get_by_role("menuitem", name=f"Save ({title})", exact=True)
    name, png = download(page, save.click)
    inputs = page.page.evaluate("() => window.__pedimpactModel('export-choice').tags[0]")
    assert name == f"pedimpact_{choice}_{inputs}.png", name
    saved = page.page.evaluate("() => window.__pedimpactSaved")
    assert saved["format"] == "png" and wanted <= set(saved["labels"]), (wanted, saved)
    assert Image.open(io.BytesIO(png)).size == (round(2 * width), round(2 * height))
    assert_saved_keys_hidden(page)
    assert page.console_errors == []
