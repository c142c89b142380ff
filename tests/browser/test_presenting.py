"""In the browser: presenting mode fills a 1366 × 768 window in large type with no page scroll;
at a desk no text is under 14 px; at 125 % and 150 % browser zoom nothing goes off the side;
the labels inside the side view and the wrap-around plot stay inside them.

Browser zoom is emulated by a smaller viewport in CSS pixels (1366/1.25 × 768/1.25, and so
on), which is what zoom does to the page's layout; Playwright's device_scale_factor is not
zoom (it keeps the CSS viewport and only renders more device pixels).
"""

import pytest

from dashboard.animation import LABEL_X, STRIP_SIZES
from dashboard.style import look_for

from .conftest import VIEWPORT
from .test_plots_states import JS_TEXT_WIDTH

JS_TEXT_SIZES = """() => {
  // every element holding text of its own, in the page and in every shadow root
  const found = []
  const visit = (root) => {
    for (const el of root.querySelectorAll('*')) {
      if (el.shadowRoot) visit(el.shadowRoot)
      const text = Array.from(el.childNodes).filter((n) => n.nodeType === 3)
        .map((n) => n.textContent.trim()).join('')
      if (!text) continue
      const box = el.getBoundingClientRect()
      const style = getComputedStyle(el)
      if (box.width === 0 || box.height === 0 || style.visibility === 'hidden') continue
      if (el.closest('#pn-Modal')) continue  // the About box, closed
      found.push({text: text.slice(0, 40), tag: el.tagName.toLowerCase(),
                  size: parseFloat(style.fontSize), icon: el.matches('.bk-tool-overflow')})
    }
  }
  visit(document)
  return found
}"""
JS_FIGURE_FONTS = """() => {
  // the font sizes set on the Bokeh models of the collision tab's figures
  const px = (size) => parseFloat(typeof size === 'string' ? size : size.value)
  const sizes = {tick: [], axis: [], title: [], legend: [], label: []}
  for (const model of Bokeh.documents[0]._all_models.values()) {
    if (model.type !== 'Figure' || !(model.name === 'animation' || model.name.startsWith('plot-')))
      continue
    sizes.title.push(px(model.title.text_font_size))
    for (const axis of [...model.left, ...model.right, ...model.below]) {
      if (axis.major_label_text_font_size == null) continue  // a legend below (the pins' key)
      sizes.tick.push(px(axis.major_label_text_font_size))
      sizes.axis.push(px(axis.axis_label_text_font_size))
    }
    for (const item of [...model.center, ...model.right, ...model.below]) {
      if (item.type === 'Legend') sizes.legend.push(px(item.label_text_font_size))
      if (item.type === 'Label') sizes.label.push(px(item.text_font_size))
    }
    for (const renderer of model.renderers)
      if (renderer.glyph && renderer.glyph.type === 'Text')
        sizes.label.push(px(renderer.glyph.text_font_size))
  }
  return sizes
}"""
JS_BOXES = """() => {
  const boxes = {}
  const walk = (view) => {
    const name = view.model && view.model.name
    if (name && view.el && (name.startsWith('plot-') || ['animation', 'play'].includes(name)))
      boxes[name] = view.el.getBoundingClientRect().toJSON()
    if (view.model && String(view.model.text).includes('readout-title'))
      boxes.readout = view.el.getBoundingClientRect().toJSON()
    for (const child of view.child_views || []) walk(child)
  }
  for (const root of Object.values(Bokeh.index)) walk(root)
  const main = document.getElementById('main'), sidebar = document.getElementById('sidebar')
  return {boxes, page: [document.documentElement.scrollWidth, document.documentElement.scrollHeight,
                        innerWidth, innerHeight],
          main: [main.scrollWidth, main.clientWidth, main.scrollHeight, main.clientHeight],
          sidebar: sidebar.getBoundingClientRect().width}
}"""


def open_at(browser, server, size: tuple[int, int], query: str = ""):
    from .conftest import Page

    context = browser.new_context(viewport={"width": size[0], "height": size[1]})
    page = Page(context.new_page(), server).open(query)
    page.settle_motion()  # the sidebar's fold and the layout
    return context, page


def shared_at(shared_page, size: tuple[int, int], query: str = ""):
    """open_at's page for the tests that only read it, opened once per module
    (conftest.py's shared_page)."""
    page = shared_page(query, size)
    page.settle_motion()  # the sidebar's fold and the layout
    return page


@pytest.fixture
def presenting(shared_page):
    return shared_at(shared_page, (VIEWPORT["width"], VIEWPORT["height"]), "?present=true")


def overlap(a: dict, b: dict) -> bool:
    return (
        a["left"] < b["right"] - 1
        and b["left"] < a["right"] - 1
        and (a["top"] < b["bottom"] - 1 and b["top"] < a["bottom"] - 1)
    )


def test_presenting_mode_fills_1366_by_768_with_no_page_scroll(presenting):
    layout = presenting.page.evaluate(JS_BOXES)
    width, height, inner_width, inner_height = layout["page"]
    assert (width, height) == (inner_width, inner_height), "the page scrolls"
    scroll_width, client_width, scroll_height, client_height = layout["main"]
    assert scroll_height <= client_height and scroll_width <= client_width, layout["main"]
    assert layout["sidebar"] == 0, "the sidebar is folded away"
    for name, box in layout["boxes"].items():
        assert box["left"] >= 0 and box["right"] <= inner_width, (name, box)
        assert box["top"] >= 0 and box["bottom"] <= inner_height, (name, box)
    assert len(layout["boxes"]) == 7
    names = list(layout["boxes"])
    for i, first in enumerate(names):
        for second in names[i + 1 :]:
            if {first, second} != {"readout", "play"}:
                assert not overlap(layout["boxes"][first], layout["boxes"][second]), (first, second)
    assert presenting.console_errors == []


def test_presenting_mode_text_is_18_px_or_more_in_the_page_and_on_the_figures(presenting):
    small = [
        found
        for found in presenting.page.evaluate(JS_TEXT_SIZES)
        if found["size"] < (0.8 * 18 if found["tag"] in ("sub", "sup") else 18)
    ]
    assert small == [], small
    sizes = presenting.page.evaluate(JS_FIGURE_FONTS)
    assert min(sizes["tick"]) >= 16 and min(sizes["axis"]) >= 18, sizes
    assert min(sizes["title"]) >= 18 and min(sizes["legend"]) >= 18, sizes
    assert min(sizes["label"]) >= 18, sizes
    assert len(sizes["title"]) == 5


def test_at_a_desk_no_text_is_under_14_px(shared_page):
    page = shared_page()
    small = [
        found
        for found in page.page.evaluate(JS_TEXT_SIZES)
        if found["size"] < (0.8 * 14 if found["tag"] in ("sub", "sup") else 14)
    ]
    assert small == [], small
    sizes = page.page.evaluate(JS_FIGURE_FONTS)
    assert min(min(values) for values in sizes.values()) >= 14, sizes


def test_the_header_toggle_folds_the_sidebar_and_one_click_brings_it_back(dashboard):
    page = dashboard.open()
    assert page.page.evaluate(JS_BOXES)["sidebar"] > 300
    page.page.get_by_role("button", name="Presenting").click()
    page.page.wait_for_function("() => location.search.includes('present=true')")
    page.settle_motion()
    assert page.page.evaluate(JS_BOXES)["sidebar"] == 0
    tick = page.page.evaluate(JS_FIGURE_FONTS)["tick"]
    assert min(tick) == look_for(True, 0).tick
    page.page.locator("#sidebar-toggle").click()
    page.settle_motion()
    assert page.page.evaluate(JS_BOXES)["sidebar"] > 300
    page.page.get_by_role("button", name="A+").click()
    page.page.wait_for_function("() => location.search.includes('text=1')")
    assert min(page.page.evaluate(JS_FIGURE_FONTS)["tick"]) == look_for(True, 1).tick
    assert dashboard.console_errors == []


@pytest.mark.parametrize("zoom", [1.25, 1.5])
def test_a_zoomed_browser_has_no_sideways_scroll_and_keeps_play_readout_and_plots_in(
    browser, server, zoom
):
    size = (round(VIEWPORT["width"] / zoom), round(VIEWPORT["height"] / zoom))
    context, page = open_at(browser, server, size)
    try:
        layout = page.page.evaluate(JS_BOXES)
        width, _, inner_width, _ = layout["page"]
        assert width <= inner_width, "the page scrolls sideways"
        scroll_width, client_width, _, _ = layout["main"]
        assert scroll_width <= client_width, "the main area scrolls sideways"
        boxes = layout["boxes"]
        assert len(boxes) == 7
        for name, box in boxes.items():
            assert box["left"] >= 0 and box["right"] <= inner_width, (name, box)
        names = list(boxes)
        for i, first in enumerate(names):
            for second in names[i + 1 :]:
                if {first, second} != {"readout", "play"}:
                    assert not overlap(boxes[first], boxes[second]), (first, second, zoom)
        assert page.console_errors == []
    finally:
        context.close()


JS_SIDE_VIEW = """() => {
  const fig = window.__pedimpactModel('animation')
  const view = Bokeh.index.find_one(fig)
  const {x_range, y_range} = fig
  return {x: [x_range.start, x_range.end], y: [y_range.start, y_range.end],
          frame: [view.frame.bbox.width, view.frame.bbox.height]}
}"""


@pytest.mark.parametrize("size", [(1093, 614), (911, 512), (1366, 768), (1920, 1080)])
def test_the_side_view_keeps_one_scale_and_its_contact_label_inside(browser, server, size):
    context, page = open_at(
        browser, server, size, "?pedestrian_height=2.2&bonnet_angle=20&impact_speed=25"
    )
    try:
        view = page.page.evaluate(JS_SIDE_VIEW)
        (x0, x1), (y0, y1), (width, height) = view["x"], view["y"], view["frame"]
        assert width / (x1 - x0) == pytest.approx(height / (y1 - y0), rel=0.01), view
        text = page.source("contact")["text"][0]
        label = page.page.evaluate(JS_TEXT_WIDTH, [text, f"{look_for(False, 0).label}px"])
        px_per_m = width / (x1 - x0)
        assert x0 <= LABEL_X and LABEL_X + label / px_per_m <= x1, (text, view)
        # the strip below the ground holds the label's line: nothing else is drawn there
        assert (0 - y0) * px_per_m >= STRIP_SIZES * look_for(False, 0).label - 0.5, view
    finally:
        context.close()


def test_the_side_view_grows_with_the_window(shared_page):
    frames = []
    for size in ((1366, 768), (1920, 1080)):
        page = shared_at(shared_page, size)
        frames.append(page.page.evaluate(JS_SIDE_VIEW)["frame"])
    (small_w, small_h), (large_w, large_h) = frames
    assert large_w > 1.3 * small_w and large_h > 1.2 * small_h, frames


def test_the_wrap_plots_zone_labels_are_outside_its_data(shared_page):
    page = shared_page()
    axis = page.page.evaluate(
        """() => {
          const fig = window.__pedimpactModel('plot-wrap')
          const zones = fig.right.find((axis) => axis.name === 'zone-axis')
          return {ticks: Array.from(zones.ticker.ticks), y: [fig.y_range.start, fig.y_range.end]}
        }"""
    )
    zones = page.source("zones")
    assert axis["ticks"] == pytest.approx(zones["y"])
    low, high = axis["y"]
    assert all(low <= tick <= high for tick in axis["ticks"]), axis
