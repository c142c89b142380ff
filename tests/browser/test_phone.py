"""In the browser, on phones (390 × 844 and 320 × 640, touch): one column without sideways
scroll, the side bar a drawer, the side view, each plot and Play inside the window, the
readout a table with header cells, the figures named and described, the descriptions
following a slider dragged by touch, and the frame scrubber dragged by touch."""

import pytest

from dashboard.describe import speed_text
from dashboard.plots import PLOTS
from dashboard.readout import ROWS

from .conftest import Page

PHONES = {"390x844": {"width": 390, "height": 844}, "320x640": {"width": 320, "height": 640}}
FIGURES = ("animation", *(f"plot-{spec.key}" for spec in PLOTS))

JS_VIEWS = """() => {
  // the element of each named model's view: figures, Play, the frame slider
  const found = {}
  const walk = (view) => {
    if (!view || !view.model) return
    if (view.model.name) found[view.model.name] = view.el
    for (const child of view.child_views || []) walk(child)
  }
  for (const view of Object.values(Bokeh.index)) walk(view)
  window.__pedimpactViews = found
}"""
JS_BOX = """(name) => {
  const el = window.__pedimpactViews[name]
  el.scrollIntoView({block: 'nearest', inline: 'nearest'})
  return el.getBoundingClientRect().toJSON()
}"""
JS_ATTRIBUTE = "([name, key]) => window.__pedimpactViews[name].getAttribute(key)"


def open_phone(browser, server, viewport: dict) -> Page:
    context = browser.new_context(
        viewport=viewport, has_touch=True, is_mobile=True, device_scale_factor=2
    )
    context.set_default_timeout(120_000)  # waits long enough for a loaded machine
    page = Page(context.new_page(), server).open()
    page.page.evaluate(JS_VIEWS)
    return page


@pytest.fixture(params=list(PHONES), ids=list(PHONES))
def phone(request, browser, server):
    viewport = PHONES[request.param]
    page = open_phone(browser, server, viewport)
    yield page, viewport
    page.page.context.close()


@pytest.fixture(scope="module", params=list(PHONES), ids=list(PHONES))
def phone_for_tabs(request, browser, server):
    """One page per phone for the tab tests, which only show a tab and read it."""
    viewport = PHONES[request.param]
    page = open_phone(browser, server, viewport)
    yield page, viewport
    page.page.context.close()


def touch_drag(page, start: tuple[float, float], end: tuple[float, float], steps: int = 8):
    """A finger put down at `start`, moved to `end` and lifted (Chromium's touch events, as
    a phone sends them)."""
    cdp = page.context.new_cdp_session(page)

    def send(kind, x, y):
        points = [] if kind == "touchEnd" else [{"x": x, "y": y}]
        cdp.send("Input.dispatchTouchEvent", {"type": kind, "touchPoints": points})

    send("touchStart", *start)
    for step in range(1, steps + 1):
        x = start[0] + (end[0] - start[0]) * step / steps
        y = start[1] + (end[1] - start[1]) * step / steps
        send("touchMove", x, y)
    send("touchEnd", *end)
    cdp.detach()


def centre(box: dict) -> tuple[float, float]:
    return box["x"] + box["width"] / 2, box["y"] + box["height"] / 2


def test_one_column_without_sideways_scroll_the_plots_and_play_inside_the_window(phone):
    page, viewport = phone
    width, height = viewport["width"], viewport["height"]
    widths = page.page.evaluate(
        "() => [document.documentElement.scrollWidth, document.getElementById('main').scrollWidth,"
        " document.getElementById('main').clientWidth]"
    )
    assert widths[0] <= width and widths[1] <= widths[2]
    # the side bar folded away at first, a drawer over the page once opened
    assert not page.page.locator("#sidebar").evaluate("(bar) => bar.classList.contains('show')")
    boxes = {name: page.page.evaluate(JS_BOX, name) for name in (*FIGURES, "play")}
    for name, box in boxes.items():
        assert box["x"] >= 0 and box["x"] + box["width"] <= width + 0.5, name
        assert box["y"] >= 0 and box["y"] + box["height"] <= height + 1, name
    for name in FIGURES:  # full width: one column, each figure as wide as the main area
        assert boxes[name]["width"] >= 0.85 * widths[2], name
    tops = [boxes[name]["y"] + page.page.evaluate(
        "(name) => document.getElementById('main').scrollTop", name
    ) for name in FIGURES]  # fmt: skip
    assert tops == sorted(tops)
    page.page.locator("#sidebar-toggle").tap()
    page.page.wait_for_function(
        "() => document.getElementById('sidebar').classList.contains('show')"
    )
    page.settle_motion()  # the drawer's opening transition
    drawer = page.page.locator("#sidebar").bounding_box()
    assert drawer["x"] >= 0 and drawer["x"] + drawer["width"] <= width + 0.5
    assert page.page.evaluate("() => document.documentElement.scrollWidth") <= width


def test_the_readout_is_a_readable_table_with_header_cells(phone):
    page, viewport = phone
    table = page.page.locator(".readout table").first
    assert table.locator("th[scope=row]").count() == len(ROWS) - 1  # one of the two WAD rows
    assert table.locator("th[scope=col]").count() == 3
    tree = table.aria_snapshot()
    assert "- table" in tree and "- rowheader" in tree and "- columnheader" in tree
    assert "- caption" in tree or "At impact speed" in tree.split("\n")[0]
    for row in table.locator("tbody tr").all():
        box = row.bounding_box()
        assert box["x"] >= 0 and box["x"] + box["width"] <= viewport["width"] + 0.5
        assert box["height"] < 3 * 20  # a row on one or two lines, not a column one word wide
    size = table.evaluate("(el) => parseFloat(getComputedStyle(el).fontSize)")
    assert size >= 14


def test_the_figures_descriptions_follow_a_touch_drag_of_a_slider(phone):
    page, _ = phone
    for name, spec in zip(FIGURES[1:], PLOTS, strict=True):
        assert page.page.evaluate(JS_ATTRIBUTE, [name, "role"]) == "figure"
        assert page.page.evaluate(JS_ATTRIBUTE, [name, "aria-label"]) == spec.title
    before = page.page.evaluate(JS_ATTRIBUTE, ["plot-C_h", "aria-description"])
    assert "marker at 10 m/s" in before
    page.page.locator("#sidebar-toggle").tap()
    handle = page.slider_handle("Impact speed")
    handle.wait_for()
    page.settle_motion()  # the drawer's opening transition
    start = centre(handle.bounding_box())
    track = page.page.locator(".bk-input-group", has_text="Impact speed").first
    track_box = track.locator(".noUi-base").first.bounding_box()
    touch_drag(page.page, start, (track_box["x"] + 0.8 * track_box["width"], start[1]))
    page.page.wait_for_function(
        "([name, before]) => window.__pedimpactViews[name].getAttribute('aria-description')"
        " !== before",
        arg=["plot-C_h", before],
    )
    speed = page.slider_value("Impact speed")
    assert speed > 15
    page.settle()
    for name in FIGURES[1:]:
        text = page.page.evaluate(JS_ATTRIBUTE, [name, "aria-description"])
        assert f"marker at {speed_text(speed)} m/s" in text, name
    side = page.page.evaluate(JS_ATTRIBUTE, ["animation", "aria-description"])
    assert f"at impact speed {speed_text(speed)} m/s" in side


def test_a_touch_drag_scrubs_the_frames(phone):
    page, _ = phone
    slider = page.page.evaluate(JS_BOX, "frame-slider")
    last = page.page.evaluate("() => window.__pedimpactModel('frame-slider').value")
    box = page.page.evaluate(
        "() => window.__pedimpactViews['frame-slider'].shadowRoot"
        ".querySelector('.noUi-handle').getBoundingClientRect().toJSON()"
    )
    assert slider["x"] <= centre(box)[0] <= slider["x"] + slider["width"]
    start = centre(box)
    touch_drag(page.page, start, (slider["x"] + 0.3 * slider["width"], start[1]))
    page.page.wait_for_function(
        "(last) => window.__pedimpactModel('frame-slider').value < last", arg=last
    )
    frame = page.page.evaluate("() => window.__pedimpactModel('frame-slider').value")
    assert 0 < frame < 0.6 * last


TABS = (
    "Collision: speed → head strike",
    "Reconstruct: head strike → speed",
    "What drives it",
    "Data table",
)
TAB_FIGURES = {"What drives it": ("tornado-figure", "statures-figure")}
"""The figures of a tab other than the collision tab's (FIGURES), shown before any action."""
JS_WIDTHS = """() => {
  const main = document.getElementById('main')
  return {page: document.documentElement.scrollWidth, main: main.scrollWidth, box: main.clientWidth}
}"""
JS_SCROLL_BOXES = """() => {
  // each box that scrolls a wide table sideways inside itself: [scrolls, reached by Tab, name]
  const found = []
  const visit = (root) => {
    for (const el of root.querySelectorAll('*')) {
      if (el.classList.contains('data-table-scroll') && el.getClientRects().length)
        found.push([el.scrollWidth > el.clientWidth, el.tabIndex === 0,
                    el.getAttribute('aria-label')])
      if (el.shadowRoot) visit(el.shadowRoot)
    }
  }
  visit(document)
  return found
}"""


@pytest.mark.parametrize("tab", TABS)
def test_every_tab_is_one_column_without_sideways_scroll(phone_for_tabs, tab):
    page, viewport = phone_for_tabs
    width = viewport["width"]
    page.page.locator(".bk-tab", has_text=tab).first.tap()
    if tab == "What drives it":
        page.wait_for_rows("tornado", "label", timeout=60_000)
    page.settle()
    widths = page.page.evaluate(JS_WIDTHS)
    assert widths["page"] <= width and widths["main"] <= widths["box"], widths
    page.page.evaluate(JS_VIEWS)  # the tab's views, built once it is shown
    for name in TAB_FIGURES.get(tab, ()):
        box = page.page.evaluate(JS_BOX, name)
        assert box["x"] >= 0 and box["x"] + box["width"] <= width + 0.5, name
        assert box["width"] >= 0.85 * widths["box"], name
    for scrolls, reached, name in page.page.evaluate(JS_SCROLL_BOXES):
        # a table wider than the phone scrolls in its own box, which the keyboard can scroll
        assert reached and name, (scrolls, reached, name)
    if tab == "What drives it":
        assert any(scrolls for scrolls, _, _ in page.page.evaluate(JS_SCROLL_BOXES))
