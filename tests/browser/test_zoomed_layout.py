"""In the browser, at 1366 × 768 with the browser at 100, 125 and 150 % zoom, at a desk and in
presenting mode: the side view holds the whole car and the pedestrian's whole flight, the
four plots' titles are whole and their texts apart, the What-drives-it tab keeps every plot's
frame usable with no label cut or on another, and the t_hc plot reads in the readout's unit.

Browser zoom z is a viewport of 1366/z × 768/z CSS pixels drawn at z device pixels each
(tests/browser/test_presenting.py says why)."""

from __future__ import annotations

from itertools import combinations

import pytest

from dashboard.drivers import SHORT_NAMES

from .test_keys import (
    DRIVERS,
    JS_LAYOUT,
    PLOTS,
    assert_keyed_clear,
    inside,
    open_at,
    title_fits,
)
from .test_presenting import overlap

ZOOMS = [
    ("1366x768", ""),
    ("zoom-125", ""),
    ("zoom-150", ""),
    ("presenting", ""),
    ("zoom-125", "?present=true"),
    ("zoom-150", "?present=true"),
]
"""(size in test_keys.SIZES, query): 1366 × 768 at each zoom, at a desk and presenting."""
USABLE = 150
"""The least width and height of a plot's frame [CSS px] a class can read."""
JS_SCENE = """() => {
  // the side view's ranges and frame, and what it must show: the car's outline and wheels,
  // the body's points and the head over the whole flight (the sources the player reads)
  const model = (name) => window.__pedimpactModel(name)
  const fig = model('animation'), view = Bokeh.index.find_one(fig)
  const column = (name, key) => Array.from(model(name).data[key])
  const wheels = model('wheels').data, radius = model('head').data.radius[0]
  return {
    x: [fig.x_range.start, fig.x_range.end], y: [fig.y_range.start, fig.y_range.end],
    frame: [view.frame.bbox.width, view.frame.bbox.height], figure: view.bbox.width,
    car: column('car', 'x'),
    wheels: Array.from(wheels.x, (x, i) => [x - wheels.radius[i], x + wheels.radius[i]]).flat(),
    body_x: column('poses', 'x'), body_y: column('poses', 'y'),
    head_x: column('frames', 'head_x').flatMap((x) => [x - radius, x + radius]),
    head_y: column('frames', 'head_y').map((y) => y + radius),
  }
}"""
JS_SVG_TEXTS = """async (name) => {
  // the figure drawn as SVG: the box of each upright text it draws (its labels, ticks and
  // titles), measured with the text's own font, and the image's size
  const fig = window.__pedimpactModel(name)
  const svg = await Bokeh.index.find_one(fig).export('svg').to_blob().then((b) => b.text())
  const doc = new DOMParser().parseFromString(svg, 'image/svg+xml')
  const ctx = document.createElement('canvas').getContext('2d')
  const boxes = new Map()
  for (const text of doc.querySelectorAll('text')) {
    const matrix = (text.getAttribute('transform') || '').match(/matrix\\(([^)]*)\\)/)
    const [a, b, , , dx, dy] = matrix ? matrix[1].split(',').map(Number) : [1, 0, 0, 1, 0, 0]
    if (a !== 1 || b !== 0 || !text.textContent.trim()) continue  // a rotated axis title
    const size = parseFloat(text.getAttribute('font-size'))
    const weight = text.getAttribute('font-weight') || ''
    ctx.font = `${weight} ${size}px ${text.getAttribute('font-family')}`
    const width = ctx.measureText(text.textContent).width
    const anchor = text.getAttribute('text-anchor')
    const x = parseFloat(text.getAttribute('x') || 0) + dx
    const y = parseFloat(text.getAttribute('y') || 0) + dy
    const left = anchor === 'middle' ? x - width / 2 : anchor === 'end' ? x - width : x
    const baseline = text.getAttribute('dominant-baseline')
    const top = baseline === 'hanging' ? y : baseline === 'middle' ? y - size / 2 : y - 0.8 * size
    boxes.set(`${text.textContent}@${x},${y}`, {text: text.textContent, left, right: left + width,
                                                top, bottom: top + size})
  }
  const root = doc.documentElement
  return {width: parseFloat(root.getAttribute('width')),
          height: parseFloat(root.getAttribute('height')), boxes: [...boxes.values()]}
}"""


def within(values, low: float, high: float) -> bool:
    return min(values) >= low - 1e-9 and max(values) <= high + 1e-9


@pytest.mark.parametrize(("size", "query"), ZOOMS)
def test_the_side_view_holds_the_whole_car_and_flight(browser, server, size, query):
    """Before: at 150 % zoom the key's column at the frame's right left a frame 267 px wide
    whose x-range (-1.3 to 3.7 m) cut the car's rear at 4.1 m; presenting at 125 %, 3.98 m."""
    context, page = open_at(browser, server, size, query)
    try:
        scene = page.page.evaluate(JS_SCENE)
        (x0, x1), (y0, y1) = scene["x"], scene["y"]
        assert within(scene["car"] + scene["wheels"], x0, x1), (size, query, scene["x"])
        assert within(scene["body_x"] + scene["head_x"], x0, x1), (size, query, scene["x"])
        assert within(scene["body_y"] + scene["head_y"], y0, y1), (size, query, scene["y"])
        width, height = scene["frame"]
        assert width >= 2 * USABLE and height >= 0.75 * USABLE, (size, query, scene)
        layout = page.page.evaluate(JS_LAYOUT, ["animation"])
        assert_keyed_clear(layout["found"], "animation", layout["width"], size)
        assert layout["found"]["animation"]["entries"], "the key is shown"
        assert page.console_errors == []
    finally:
        context.close()


@pytest.mark.parametrize(("size", "query"), ZOOMS)
def test_the_drivers_tab_keeps_every_frame_usable_and_its_labels_whole(
    browser, server, size, query
):
    """Before: at 125 % zoom the tab's two columns squeezed the tornado's frame to 18 px
    beside its inputs' names and the statures plot to 80 px high; presenting at 1366 × 768
    the note under the tornado, in a box 72 px high, lost its last line, and the statures
    plot's "male 95th" ran past its frame."""
    context, page = open_at(browser, server, size, query)
    try:
        page.page.get_by_text("What drives it", exact=True).click()
        page.page.wait_for_function(
            "() => window.__pedimpactModel('tornado-figure').y_range.factors.length > 0"
            " && window.__pedimpactModel('statures-points').data.x.length > 0",
            timeout=120_000,
        )
        page.settle()
        found = page.page.evaluate(JS_LAYOUT, list(DRIVERS))["found"]
        for name in DRIVERS:
            frame = found[name]["frame"]
            width, height = frame["right"] - frame["left"], frame["bottom"] - frame["top"]
            assert width >= USABLE and height >= USABLE, (size, query, name, width, height)
            assert title_fits(found[name]), (size, query, name, found[name]["title"])
            for axis in found[name]["axes"]:  # an upright title along the frame's height
                assert axis["length"] <= axis["room"], (size, query, name, axis)
            boxes = assert_texts_whole_and_apart(page, name, (size, query))
            if name == "statures-figure":  # the points' labels inside the frame
                figure = found[name]["figure"]
                x, y = figure["left"], figure["top"]  # the boxes are in the figure's pixels
                frame = {"left": frame["left"] - x, "right": frame["right"] - x,
                         "top": frame["top"] - y, "bottom": frame["bottom"] - y}  # fmt: skip
                labels = [box for box in boxes if box["text"] in SHORT_NAMES.values()]
                assert len(labels) >= 3, boxes
                for label in labels:
                    assert inside(label, frame), ("off the frame", size, query, label, frame)
        note = page.page.get_by_text("Bars: the output's change", exact=False).first
        boxes = note.evaluate(JS_TEXT_BOXES)
        assert len(boxes) >= 3, boxes
        for box in boxes:
            assert box["scroll"] <= box["client"] + 1, ("cut", size, query, box)
        assert page.console_errors == []
    finally:
        context.close()


JS_TEXT_BOXES = """(text) => {
  // a text's element and the boxes around it up to its pane's (the shadow root's host): the
  // height of what each holds against its own
  const boxes = []
  for (let el = text; el != null; el = el.parentElement ?? el.getRootNode().host) {
    boxes.push({tag: el.tagName, scroll: el.scrollHeight, client: el.clientHeight})
    if (el.getRootNode() !== text.getRootNode()) break  // the pane's own box
  }
  return boxes
}"""


def assert_texts_whole_and_apart(page, name: str, case) -> list[dict]:
    """Every upright text the figure draws (titles, tick labels, labels) inside its image and
    off the others; their boxes."""
    drawn = page.page.evaluate(JS_SVG_TEXTS, name)
    image = {"left": 0, "right": drawn["width"], "top": 0, "bottom": drawn["height"]}
    assert len(drawn["boxes"]) >= 4, drawn
    for box in drawn["boxes"]:
        assert inside(box, image), ("cut", case, name, box)
    for a, b in combinations(drawn["boxes"], 2):
        assert not overlap(a, b), ("on another", case, name, a, b)
    return drawn["boxes"]


@pytest.mark.parametrize(("size", "query"), ZOOMS)
def test_the_plots_titles_are_whole_and_their_texts_apart(browser, server, size, query):
    """Before: presenting at 150 % zoom, the four plots, two a row beside the readout's
    column, were 240 px wide and cut every title ("Where: head con"); the wrap plot's x-axis
    title, wider than its 36 px frame, ran off its figure."""
    context, page = open_at(browser, server, size, query)
    try:
        found = page.page.evaluate(JS_LAYOUT, list(PLOTS))["found"]
        for name in PLOTS:
            assert title_fits(found[name]), (size, query, name, found[name])
            boxes = assert_texts_whole_and_apart(page, name, (size, query))
            title = found[name]["title"]["text"]
            assert [box["text"] for box in boxes].count(title) == 1, (size, query, name, boxes)
        assert page.console_errors == []
    finally:
        context.close()


JS_GROUND = """() => {
  // the side view's frame and the ground's height in it (figure pixels)
  const view = Bokeh.index.find_one(window.__pedimpactModel('animation'))
  const {left, right, top, bottom} = view.frame.bbox
  return {frame: {left, right, top, bottom}, ground: view.frame.y_scale.compute(0)}
}"""


@pytest.mark.parametrize(
    ("size", "query"),
    [
        *ZOOMS,
        ("zoom-150", "?car=Small+hatchback&present=true&text=1"),
        ("zoom-125", "?present=true&text=3"),
    ],
)
def test_the_contact_label_lies_under_the_ground_inside_the_frame(browser, server, size, query):
    """Before: presenting at 150 % zoom the strip under the ground was 0.5 m, 21 px, at the
    frame's scale, and the 18 px label ran past the frame's foot onto the x-axis ticks; at a
    desk at 150 % it ended 1.5 px above them. The strip is now STRIP_SIZES label sizes at any
    scale."""
    context, page = open_at(browser, server, size, query)
    try:
        text = page.source("contact")["text"][0]
        scene = page.page.evaluate(JS_GROUND)
        boxes = page.page.evaluate(JS_SVG_TEXTS, "animation")["boxes"]
        (label,) = [box for box in boxes if box["text"] == text]
        frame = scene["frame"]
        assert inside(label, frame), (size, query, label, frame)
        assert label["bottom"] <= frame["bottom"] - 2, ("on the ticks", size, query, label, frame)
        for box in boxes:  # the tick labels, the clock (the key the page leaves out is off it)
            assert box is label or not overlap(label, box), (size, query, label, box)
        # under the ground, where nothing else is drawn: off the car, its wheels and the body
        assert label["top"] >= scene["ground"] + 1, (size, query, label, scene)
        assert page.console_errors == []
    finally:
        context.close()
