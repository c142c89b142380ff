"""In the browser, at every size a class uses (1366 × 768, 1920 × 1080, 125 % and 150 % zoom
of 1366 × 768, presenting mode, a phone), with pins, bands and a car profile: every entry of
the plots' keys is whole with its swatch, inside its figure and the page, off the frames and
off the other entries; and the figures' titles fit their figures.

Browser zoom z is a viewport of 1366/z × 768/z CSS pixels drawn at z device pixels each
(tests/browser/test_presenting.py says why)."""

from __future__ import annotations

from itertools import combinations
from xml.etree import ElementTree

import pytest

from dashboard.plots import SPREADS

from .conftest import Page
from .test_classroom import download
from .test_presenting import overlap

STATE = "?scenario=saturation&car=Small+hatchback&bands=true&bands_samples=500"
"""Two pins, the Monte Carlo bands and a car profile (regions struck, hatched speeds)."""
SIZES = {
    "1366x768": ((1366, 768), 1, ""),
    "1920x1080": ((1920, 1080), 1, ""),
    "zoom-125": ((1093, 614), 1.25, ""),
    "zoom-150": ((911, 512), 1.5, ""),
    "presenting": ((1366, 768), 1, "&present=true"),
    "phone": ((390, 844), 2, ""),
}
PLOTS = ("plot-C_h", "plot-t_hc", "plot-V_t_ratio", "plot-wrap")
DRIVERS = ("tornado-figure", "statures-figure")
JS_LAYOUT = """(names) => {
  // per figure: its box, its frame's (the data area), its title's drawn extent, the entries
  // of its visible legends, its left axes' titles against the frame's height (page pixels)
  const ctx = document.createElement('canvas').getContext('2d')
  const px = (size) => typeof size === 'string' ? size : size.value
  const width = (text, style, size, font) => {
    ctx.font = `${style} ${px(size)} ${font}`
    return ctx.measureText(text).width
  }
  const found = {}
  for (const model of Bokeh.documents[0]._all_models.values()) {
    if (model.type !== 'Figure' || !names.includes(model.name)) continue
    const view = Bokeh.index.find_one(model)
    const fig = view.el.getBoundingClientRect(), f = view.frame.bbox
    const frame = {left: fig.left + f.left, right: fig.left + f.right,
                   top: fig.top + f.top, bottom: fig.top + f.bottom}
    const t = model.title
    const w = width(t.text, t.text_font_style, t.text_font_size, t.text_font)
    const [start, end] = {left: [frame.left, frame.left + w],
                          right: [frame.right - w, frame.right],
                          center: [(frame.left + frame.right - w) / 2,
                                   (frame.left + frame.right + w) / 2]}[t.align]
    const entries = []
    for (const legend of [...model.above, ...model.below, ...model.right]) {
      if (legend.type !== 'Legend' || !legend.visible) continue
      const legend_view = view.renderer_views.get(legend)
      if (legend_view.el.getClientRects().length === 0) continue  // left out by the page's CSS
      for (const entry of legend_view.entries) {
        if (!entry.item.visible) continue
        const swatch = entry.glyph.canvas.getBoundingClientRect()
        entries.push({label: entry.label, box: entry.el.getBoundingClientRect().toJSON(),
                      swatch: swatch.width * swatch.height,
                      text: [entry.label_el.clientWidth, entry.label_el.scrollWidth]})
      }
    }
    const axes = model.left.filter((axis) => axis.axis_label).map((axis) => ({
      label: axis.axis_label, room: f.height,
      length: width(axis.axis_label, axis.axis_label_text_font_style,
                    axis.axis_label_text_font_size, axis.axis_label_text_font)}))
    found[model.name] = {figure: fig.toJSON(), frame, entries, axes,
                         title: {text: t.text, start, end}}
  }
  return {found, width: innerWidth}
}"""
JS_REGIONS = """() => {
  // the struck regions' names the C_h plot shades (the source its key's entries come from)
  const fig = window.__pedimpactModel('plot-C_h')
  const legend = fig.above.find((item) => item.type === 'Legend')
  return [...new Set(legend.items[0].renderers[0].data_source.data.label)]
}"""
JS_BANDS_KEYED = """() => {
  // the bands' entries laid out in the t_hc plot's key (they come with the bands, later)
  const fig = window.__pedimpactModel('plot-t_hc')
  const view = Bokeh.index.find_one(fig)
  const legend = fig.above.find((item) => item.type === 'Legend')
  return legend.visible && view.renderer_views.get(legend).entries
    .every((entry) => entry.el.getBoundingClientRect().width > 0)
}"""


def open_at(browser, server, size: str, query: str = ""):
    (width, height), scale, extra = SIZES[size]
    context = browser.new_context(
        viewport={"width": width, "height": height}, device_scale_factor=scale
    )
    if extra and not query:  # the size's own key is the query's first
        extra = "?" + extra.removeprefix("&")
    page = Page(context.new_page(), server).open(query + extra)
    return context, page


def inside(box: dict, outer: dict) -> bool:
    return (
        box["left"] >= outer["left"] - 0.5
        and box["right"] <= outer["right"] + 0.5
        and box["top"] >= outer["top"] - 0.5
        and box["bottom"] <= outer["bottom"] + 0.5
    )


def title_fits(found: dict) -> bool:
    """The title, drawn from its alignment on the frame, lies across its figure's width."""
    title, figure = found["title"], found["figure"]
    return title["start"] >= figure["left"] - 0.5 and title["end"] <= figure["right"] + 0.5


@pytest.mark.parametrize("size", list(SIZES))
def test_every_key_entry_is_whole_inside_its_figure_and_off_the_data(browser, server, size):
    """Before: at 1366 × 768 the V_t plot's key, one row, lost its first entries past its
    figure's left edge and the bands' ran past the t_hc plot's right edge."""
    context, page = open_at(browser, server, size, STATE)
    try:
        page.page.wait_for_function(f"() => ({JS_REGIONS})().length > 0")
        page.wait_for_rows("pins", "label")
        page.page.wait_for_function(JS_BANDS_KEYED, timeout=120_000)
        page.settle()
        layout = page.page.evaluate(JS_LAYOUT, list(PLOTS))
        found = layout["found"]
        labels = {name: {entry["label"] for entry in found[name]["entries"]} for name in PLOTS}
        assert labels["plot-C_h"] == set(page.page.evaluate(JS_REGIONS)), labels
        assert labels["plot-t_hc"] == {label for *_, label in SPREADS}, labels
        assert "current" in labels["plot-V_t_ratio"], labels
        for name in PLOTS:
            assert_keyed_clear(found, name, layout["width"], size)
            assert title_fits(found[name]), (size, name, found[name]["title"])
        assert page.console_errors == []
    finally:
        context.close()


def assert_keyed_clear(found: dict, name: str, width: float, size: str) -> None:
    """Every entry of a figure's shown keys whole with its swatch, inside the figure and the
    page, off its frame and off the other entries."""
    page_box = {"left": 0, "right": width, "top": -1e9, "bottom": 1e9}
    entries = found[name]["entries"]
    for entry in entries:
        assert inside(entry["box"], found[name]["figure"]), (size, name, entry)
        assert inside(entry["box"], page_box), (size, name, entry)
        assert not overlap(entry["box"], found[name]["frame"]), (size, name, entry)
        assert entry["swatch"] > 0, (size, name, entry)
        client, scroll = entry["text"]
        assert scroll <= client + 1, ("label cut", size, name, entry)
    for a, b in combinations(entries, 2):
        assert not overlap(a["box"], b["box"]), (size, name, a, b)


@pytest.mark.parametrize("size", ["1366x768", "phone"])
def test_the_side_views_key_is_beside_its_frame_and_under_it_on_a_phone(browser, server, size):
    """Before: on a phone the key at the frame's right took a third of the figure's width;
    on a profile "windscreen (struck)" lay over "bonnet" and the body at head contact."""
    context, page = open_at(browser, server, size, STATE)
    try:
        page.wait_for_rows("pins", "label")
        page.wait_for_rows("car-regions", "label")
        page.settle()
        layout = page.page.evaluate(JS_LAYOUT, ["animation"])
        found = layout["found"]["animation"]
        shown = {entry["label"] for entry in found["entries"]}
        assert {"bonnet secant line", "head centre path"} <= shown, shown
        # the car's regions named in the key, not by labels on the car (the body lay on them)
        regions = set(page.source("car-regions")["label"])
        assert "windscreen (struck)" in regions and regions <= shown, (regions, shown)
        assert_keyed_clear(layout["found"], "animation", layout["width"], size)
        frame, figure = found["frame"], found["figure"]
        if size == "phone":
            assert all(e["box"]["top"] >= frame["bottom"] for e in found["entries"]), found
            assert frame["right"] - frame["left"] >= 0.75 * (figure["right"] - figure["left"])
        else:
            assert all(e["box"]["left"] >= frame["right"] for e in found["entries"]), found
        # a saved image holds the key this window shows, once, inside the image: the other
        # (left out by CSS) was drawn off the image
        page.page.evaluate("() => { window.__pedimpactModel('export-choice').value = 'side-view' }")
        button = page.page.locator(".bk-btn", has_text="⬇ SVG").first
        _, svg = download(page, lambda: button.evaluate("(b) => b.click()"))
        root = ElementTree.fromstring(svg)
        xs = {float(node.get("x")) for node in root.iter() if node.text == "bonnet secant line"}
        assert len(xs) == 1 and 0 <= min(xs) < float(root.get("width")), xs
        assert page.console_errors == []
    finally:
        context.close()


@pytest.mark.parametrize("size", ["1366x768", "presenting"])
def test_the_what_drives_it_titles_fit_their_figures(browser, server, size):
    """Before: at 1366 × 768 the tornado's title, 313 px from its frame's left, had 185 px
    before the figure's edge. (A zoomed browser: tests/browser/test_zoomed_layout.py.)"""
    context, page = open_at(browser, server, size)
    try:
        page.page.get_by_text("What drives it", exact=True).click()
        page.page.wait_for_function(
            "() => window.__pedimpactModel('tornado-figure').y_range.factors.length > 0",
            timeout=120_000,
        )
        page.settle()
        found = page.page.evaluate(JS_LAYOUT, list(DRIVERS))["found"]
        assert title_fits(found["tornado-figure"]), (size, found["tornado-figure"])
        assert title_fits(found["statures-figure"]), (size, found["statures-figure"])
        assert page.console_errors == []
    finally:
        context.close()
