"""In the browser: the plots keep their shape through out-of-model and no-contact states, and
the frame slider follows playback without a message to the server."""

import pytest

from .conftest import ROOT, VIEWPORT

SCREENSHOT = ROOT / ".pytest_cache" / "plots-outside-the-model.png"
"""The page in its last out-of-model state, to look at."""

JS_BOXES = """() => {
  const boxes = {}
  const walk = (view) => {
    const name = view.model && view.model.name
    if (name && name.startsWith('plot-') && view.el)
      boxes[name] = view.el.getBoundingClientRect().toJSON()
    for (const child of view.child_views || []) walk(child)
  }
  for (const root of Object.values(Bokeh.index)) walk(root)
  return boxes
}"""
JS_ANNOTATIONS = """(name) => {
  const plot = window.__pedimpactModel(name)
  const of = (type) => plot.center.filter((m) => m.type === type).map((m) => m.visible)
  const {start, end} = plot.y_range
  return {notes: of('Label'), spans: of('Span'), y: [start, end]}
}"""
JS_TEXT_WIDTH = """([text, size]) => {
  const context = document.createElement('canvas').getContext('2d')
  context.font = `${size} 'DejaVu Sans', 'Liberation Sans', Arial, sans-serif`
  return context.measureText(text).width
}"""


def bottom_row_inside_viewport(page) -> float:
    boxes = page.page.evaluate(JS_BOXES)
    assert len(boxes) == 4
    bottom = max(box["bottom"] for box in boxes.values())
    assert bottom <= VIEWPORT["height"], f"plots end at {bottom} px, below the screen"
    return bottom


def test_out_of_model_states_keep_axes_and_layout_without_console_warnings(dashboard):
    page = dashboard.open()
    bottom = bottom_row_inside_viewport(page)
    steps = [
        # (slider, key, the source column that changes, expected status in words)
        ("Pedestrian height (m)", "Home", "marker", "outside this model"),  # 0.9 m
        ("Pedestrian height (m)", "End", "marker", None),  # 2.2 m: contact again
        ("Impact speed (m/s)", "End", "marker", "No head contact"),  # 30 m/s
        ("Bonnet edge height (m)", "End", "car", "outside this model"),  # 1.6 m
    ]
    for label, key, source, warning in steps:
        column = "C_h" if source == "marker" else "y"
        before = page.source(source)[column]
        page.press(label, key)
        page.wait_for_change(source, column, before)
        page.settle()
        assert bottom_row_inside_viewport(page) == bottom, f"the plots moved after {label}"
        for sentence in ("outside this model", "No head contact"):
            # the warnings' paragraphs, not the plots' key, which names the grey bands
            # "no head contact" whenever they are drawn
            shown = page.page.locator("p", has_text=sentence)
            assert (shown.count() > 0 and shown.first.is_visible()) == (sentence == warning)
        marker = page.source("marker")["C_h"][0]
        for plot in ("plot-C_h", "plot-t_hc", "plot-V_t_ratio", "plot-wrap"):
            shown = page.page.evaluate(JS_ANNOTATIONS, plot)
            start, end = shown["y"]
            assert start is not None and end is not None and start < end, (label, plot)
            assert shown["spans"] == [marker is not None], "a speed line only with a value"
            empty = all(v is None for v in page.source("curve")[plot.removeprefix("plot-")])
            assert shown["notes"] == [empty], (label, plot)
    page.page.screenshot(path=str(SCREENSHOT))
    page.page.get_by_role("button", name="Reset all").click()
    page.wait_for_change("marker", "C_h", [None])
    page.settle()
    assert bottom_row_inside_viewport(page) == bottom
    assert page.console_errors == []
    assert page.console_warnings == [], "e.g. BokehJS's 'could not set initial ranges'"


JS_PLAYER = "window.__pedimpactModel('frames').__pedimpact"
"""The browser-side player's state (dashboard/playback.js): playing, index, painted."""
JS_PLAYING_PAST = f"(frame) => {JS_PLAYER}.playing && {JS_PLAYER}.index >= frame"
JS_STOPPED = f"() => {JS_PLAYER}.playing === false"


def test_frame_slider_follows_playback_without_messages_and_resets_on_new_frames(dashboard):
    page = dashboard.open()
    assert page.slider_value("Frame") == 120
    page.page.get_by_role("button", name="▶ Play").click()
    page.page.wait_for_function(JS_PLAYING_PAST, arg=8)
    sent = len(page.sent)  # the click's message has gone
    frame = page.slider_value("Frame")
    assert 0 < frame < 120, "the slider follows the playback"
    page.page.wait_for_function(JS_STOPPED)  # playback (2 s) ends
    page.settle()
    assert page.slider_value("Frame") == 120
    assert page.sent[sent:] == [], "no message from the browser to the server during playback"
    page.page.get_by_role("button", name="▶ Play").click()
    page.page.wait_for_function(JS_PLAYING_PAST, arg=8)
    page.page.get_by_role("button", name="❚❚ Pause").click()
    page.page.wait_for_function(JS_STOPPED)
    page.settle()
    paused = page.slider_value("Frame")
    clock = page.source("clock")["text"][0]
    page.settle()  # two more frames: a playback still running would have moved on
    assert 0 < paused < 120 and page.slider_value("Frame") == paused
    assert page.source("clock")["text"][0] == clock, "paused"
    marker = page.source("marker")["C_h"]
    page.press("Car mass (kg)", "ArrowRight")  # new frames, shown at their last frame
    page.wait_for_change("marker", "C_h", marker)
    page.settle()
    assert page.slider_value("Frame") == 120
    assert page.source("clock")["text"][0].startswith("t = ")
    head = page.source("head")["x"][0]
    assert head == pytest.approx(page.source("frames")["head_x"][-1])
    assert page.console_errors == []
