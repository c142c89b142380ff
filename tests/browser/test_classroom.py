"""The classroom features in the browser: frame stepping, loop, playback speed and the Space
key of the side view, the exports for slides."""

from __future__ import annotations

import io
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pytest
from PIL import Image

from dashboard.animation import FRAME_SIZE, FRAMES
from dashboard.animation_file import file_frames
from dashboard.playback import PLAY_SECONDS, PLAY_SPEEDS
from model import ImpactModel

JS_STATE = "() => window.__pedimpactModel('frames').__pedimpact || {}"
JS_FRAME_SHOWN = """
() => {
  const frames = window.__pedimpactModel('frames').data
  const head = window.__pedimpactModel('head').data
  const i = frames.head_x.indexOf(head.x[0])
  return {i, slider: window.__pedimpactModel('frame-slider').value}
}
"""


def click(page, name: str) -> None:
    page.page.get_by_role("button", name=name, exact=True).click()


def frame_shown(page) -> dict:
    return page.page.evaluate(JS_FRAME_SHOWN)


def test_frame_steps_move_the_figure_slider_and_clock_without_messages(dashboard):
    page = dashboard.open()
    last = ImpactModel().trajectory(frames=121).time.size - 1
    assert frame_shown(page) == {"i": last, "slider": last}
    sent_before = len(page.sent)
    click(page, "◀ 1")
    click(page, "◀ 1")
    assert frame_shown(page) == {"i": last - 2, "slider": last - 2}
    click(page, "1 ▶")
    assert frame_shown(page) == {"i": last - 1, "slider": last - 1}
    click(page, "1 ▶")
    click(page, "1 ▶")  # no step past the head contact
    assert frame_shown(page) == {"i": last, "slider": last}
    clock = page.source("clock")["text"][0]
    assert clock.startswith("t = 199 of 199 ms")
    texts = [text for _, text in page.sent[sent_before:] if text]
    assert all("ButtonClick" in text or "button_click" in text for text in texts), texts


def test_space_toggles_play_and_pause_unless_a_field_has_focus(dashboard):
    page = dashboard.open()
    page.page.evaluate("() => document.activeElement && document.activeElement.blur()")
    page.page.keyboard.press("Space")
    page.page.wait_for_function("() => window.__pedimpactModel('frames').__pedimpact.playing")
    page.page.keyboard.press("Space")
    state = page.page.evaluate(JS_STATE)
    assert state["playing"] is False
    shown = frame_shown(page)
    assert shown["slider"] == shown["i"] == state["index"], "paused where it was shown"
    # after a click Play keeps the focus: Space pauses, it does not press Play again
    click(page, "▶ Play")
    page.page.keyboard.press("Space")
    assert page.page.evaluate(JS_STATE)["playing"] is False
    # a focused slider takes the key itself: no playback
    page.slider_handle("Car mass (kg)").focus()
    page.page.keyboard.press("Space")
    page.settle()  # playback would have started on the key itself, in the browser
    assert page.page.evaluate(JS_STATE)["playing"] is False
    assert page.page.evaluate("() => window.scrollY") == 0, "Space does not scroll the page"
    assert page.console_errors == []


def test_loop_restarts_and_speed_sets_the_clock_factor(dashboard):
    page = dashboard.open()
    path = ImpactModel().trajectory(frames=121)
    slowness = PLAY_SECONDS / path.time[-1]
    speed = page.page.locator("select[name=playback-speed]")
    for rate in (0.25, 2.0):
        assert rate in PLAY_SPEEDS
        speed.select_option(label=f"{rate:g}×")
        clock = page.source("clock")["text"][0]
        assert f"{round(slowness / rate):.0f}× slower" in clock
    click(page, "⟳ Loop")
    sent_before = len(page.sent)
    click(page, "▶ Play")
    last = path.time.size - 1
    # the head contact is reached, then the playback goes on from the start
    page.page.wait_for_function(
        "(last) => window.__pedimpactModel('frames').__pedimpact.index === last", arg=last
    )
    page.page.wait_for_function(
        "() => { const s = window.__pedimpactModel('frames').__pedimpact;"
        " return s.playing && s.index < 30 }"
    )
    click(page, "❚❚ Pause")
    assert page.page.evaluate(JS_STATE)["playing"] is False
    texts = [text for _, text in page.sent[sent_before:] if text]
    assert all("ButtonClick" in text or "button_click" in text for text in texts), texts


@pytest.mark.parametrize("size", [(1366, 768), (1920, 1080)])
def test_screenshot_of_the_animation_controls(shared_page, size):
    shared_page("", size).page.screenshot(path=f"/work/shots/classroom/controls-{size[0]}.png")


JS_SIZE = """
(name) => {
  const model = window.__pedimpactModel(name)
  const view = Bokeh.index.find_one(model)
  return [view.bbox.width, view.bbox.height]
}
"""


def download(page, click) -> tuple[str, bytes]:
    with page.page.expect_download() as event:
        click()
    saved = event.value
    return saved.suggested_filename, Path(saved.path()).read_bytes()


@pytest.mark.parametrize(
    ("choice", "figure"),
    [("side-view", "animation"), ("where-C_h", "plot-C_h"), ("wrap-around-WAD", "plot-wrap")],
)
def test_figures_save_as_png_at_twice_their_pixels_and_as_svg(shared_page, choice, figure):
    page = shared_page("?braking=7.85")  # each test picks its figure before saving it
    page.page.wait_for_function(
        "() => window.__pedimpactModel('export-choice').tags[0] !== 'default'"
    )
    width, height = page.page.evaluate(JS_SIZE, figure)
    page.page.evaluate(
        "(value) => { window.__pedimpactModel('export-choice').value = value }", choice
    )
    buttons = page.page.locator(".bk-btn", has_text="⬇ PNG")
    name, png = download(page, lambda: buttons.first.click())
    assert name == f"pedimpact_{choice}_braking=7.85.png"
    image = Image.open(io.BytesIO(png))
    assert image.size == (round(2 * width), round(2 * height))
    assert len(np.unique(np.asarray(image.convert("L")))) > 10, "a drawn figure, not a blank one"
    name, svg = download(page, lambda: page.page.locator(".bk-btn", has_text="⬇ SVG").first.click())
    assert name == f"pedimpact_{choice}_braking=7.85.svg"
    root = ElementTree.fromstring(svg)
    assert root.tag.endswith("svg")
    assert float(root.get("width")) == pytest.approx(width)
    assert len(list(root.iter())) > 50, "the figure's shapes, as vectors"
    assert page.console_errors == []
    assert page.page.evaluate("() => window.devicePixelRatio") == 1, "restored after the save"


def test_the_animation_saves_as_a_gif_with_its_inputs(dashboard):
    page = dashboard.open("?orientation=front")
    name, gif = download(page, lambda: page.page.get_by_text("Animation for slides").click())
    assert name == "pedimpact_animation_orientation=front.gif"
    image = Image.open(io.BytesIO(gif))
    path = ImpactModel(orientation="front").trajectory(frames=FRAMES)
    assert image.n_frames == 1 + len(file_frames(path))
    assert image.size == (2 * FRAME_SIZE[0], 2 * FRAME_SIZE[1])
    durations = []
    for i in range(image.n_frames):
        image.seek(i)
        durations.append(image.info["duration"])
    assert sum(durations[1:-1]) == pytest.approx(1000 * PLAY_SECONDS, abs=60), "as the page plays"


JS_PIN_KEY = """
() => {
  // the pins' key in the side bar: each entry's box, swatch colour and text
  const out = []
  const walk = (root) => {
    for (const el of root.querySelectorAll('*')) {
      if (el.shadowRoot) walk(el.shadowRoot)
      const line = el.tagName === 'svg' && el.querySelector('line[stroke-dasharray]')
      if (line) {  // the swatch: the pin's line as the plots draw it, colour and dashes
        const entry = el.parentElement
        out.push({text: entry.textContent.trim(), colour: line.getAttribute('stroke'),
                  box: entry.getBoundingClientRect().toJSON()})
      }
    }
  }
  walk(document)
  const sidebar = document.querySelector('#sidebar').getBoundingClientRect().toJSON()
  return {entries: out, sidebar}
}
"""


@pytest.mark.parametrize("size", [(1366, 768), (1920, 1080)])
def test_a_scenario_from_its_link_pins_and_keys_its_states(browser, server, size):
    from .conftest import Page

    context = browser.new_context(viewport={"width": size[0], "height": size[1]})
    page = Page(context.new_page(), server).open("?scenario=saturation")
    page.page.wait_for_function("() => window.__pedimpactColumn('pins', 'label').length === 2")
    assert page.source("pins")["label"] == ["1: 15 m/s", "2: 25 m/s"]
    heads = page.source("pinned-heads")
    for pinned, speed in zip(heads["x"], (15.0, 25.0), strict=True):
        assert pinned == pytest.approx(ImpactModel(impact_speed=speed).solve().C_h)
    assert page.page.locator(".alert", has_text="strike position alone says little").is_visible()
    key = page.page.evaluate(JS_PIN_KEY)
    assert [entry["text"] for entry in key["entries"]] == ["1: 15 m/s", "2: 25 m/s"]
    colours = page.source("pins")["colour"]
    for entry, colour in zip(key["entries"], colours, strict=True):
        assert entry["colour"].lower() == colour.lower()
        box, bar = entry["box"], key["sidebar"]
        assert bar["left"] <= box["left"] and box["right"] <= bar["right"], "inside the side bar"
    # no legend shown holds a pin: the key is off the plots, never over a curve (each
    # plot's pins' key, hidden, is shown only in a saved image)
    keyed = page.page.evaluate(
        "() => Bokeh.documents[0]._all_models.values().toArray().filter((m) => m.type === "
        "'Legend' && m.visible).flatMap((l) => l.items.flatMap((i) => i.renderers.map((r) => "
        "r.data_source.name)))"
    )
    assert "curve" in keyed and "pins" not in keyed
    page.page.locator("#sidebar").evaluate(
        "(bar) => bar.querySelector('.bk-Column, div').scrollIntoView()"
    )
    page.page.screenshot(path=f"/work/shots/classroom/scenario-{size[0]}.png")
    page.page.get_by_role("button", name="✕").first.click()
    page.page.wait_for_function("() => window.__pedimpactColumn('pins', 'label').length === 1")
    assert page.source("pinned-heads")["text"] == ["2"]
    assert page.console_errors == []
    context.close()
