"""The page with and without its framework internals (dashboard/internals.py): each fix keeps
the page right, the page works with none of them, and a missing one is said in the server's
log rather than leaving a blank page."""

from __future__ import annotations

import os
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from dashboard.internals import NAMES, SWITCH
from dashboard.style import CURRENT

from .conftest import ROOT, VIEWPORT, Page, free_port, served, wait_for_log

JS_FIXES_INSTALLED = """() => [
  Bokeh.require("core/dom").InlineStyleSheet.prototype._update,
  Bokeh.require("models/renderers/glyph_renderer").GlyphRendererView.prototype.update_position,
  Bokeh.require("models/annotations/legend").LegendView.prototype._render_items,
  Bokeh.require("models/widgets/file_input").FileInputView.prototype.load_files,
].map((method) => method.__pedimpact_fixed === true || method.__pedimpact_limited === true)"""
JS_LEGEND = """((name) => {
  const plot = window.__pedimpactModel(name)
  const panels = [...plot.center, ...plot.above, ...plot.right, ...plot.below, ...plot.left]
  return panels.find((m) => m.type === "Legend" && m.visible)  // the key sits above the frame
})"""
JS_SWATCH = f"""([plot, label]) => {{
  const view = Bokeh.index.find_one({JS_LEGEND}(plot))
  const canvas = view.entries.find((entry) => entry.label === label).glyph.canvas
  const pixels = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data
  let most = [0, 0, 0, 0]  // the most opaque pixel: the swatch's line or fill
  for (let i = 0; i < pixels.length; i += 4)
    if (pixels[i + 3] > most[3]) most = Array.from(pixels.slice(i, i + 4))
  return most
}}"""
REGION = ["plot-C_h", "bonnet"]
"""A legend item of the car profile's regions, whose strips turn paler under the bands: its
plot and label."""


def rgb(colour: str) -> list[int]:
    return [int(colour[i : i + 2], 16) for i in (1, 3, 5)]


@pytest.fixture(scope="module")
def servers(tmp_path_factory):
    """Servers of the page in other set-ups, each with its log: `servers("no internals")`,
    `servers("no _connected")`, `servers("no <name>")` for each of dashboard/internals.py's
    NAMES. The first use starts them all, one per core at a time: each start is seconds of
    imports, which the cores then share instead of taking in turn (more at once, on a loaded
    machine, could each miss the 60 s a start is given)."""
    started, stack = {}, []
    setups = {
        "no internals": ("dashboard/app.py", {SWITCH: "1"}),
        "no _connected": ("tests/browser/app_without_connected.py", {}),
        **{f"no {name}": ("dashboard/app.py", {SWITCH: name}) for name in NAMES},
    }

    def start(setup: str, log: Path) -> None:
        app, env = setups[setup]
        port = free_port()
        command = [
            sys.executable, "-m", "panel", "serve", app,
            "--address", "127.0.0.1", "--port", str(port),
            "--allow-websocket-origin", f"127.0.0.1:{port}",
            "--auth-module", "dashboard/serve_guard.py",
        ]  # fmt: skip
        name = app.rsplit("/", 1)[1].removesuffix(".py")
        url = f"http://127.0.0.1:{port}/{name}"
        server = served(command, ROOT, log, url, env={**os.environ, **env})
        stack.append(server)
        server.__enter__()
        started[setup] = url, log

    def server(setup: str):
        if not started:
            logs = [tmp_path_factory.mktemp("served") / "panel-serve.log" for _ in setups]
            with ThreadPoolExecutor(os.cpu_count() or 1) as pool:
                list(pool.map(start, setups, logs))  # raises a start's failure
        return started[setup]

    yield server
    for server in reversed(stack):
        server.__exit__(None, None, None)


def open_page(browser, url: str, init_script: str | None = None) -> Page:
    context = browser.new_context(viewport=VIEWPORT)
    if init_script:
        context.add_init_script(init_script)
    return Page(context.new_page(), url).open()


def moves_and_redraws(page: Page) -> None:
    """A slider step reaches the model and comes back as new curves and marker."""
    curve, marker = page.source("curve")["C_h"], page.source("marker")["C_h"]
    page.press("Car mass (kg)", "ArrowRight")
    page.wait_for_change("marker", "C_h", marker)
    page.wait_for_change("curve", "C_h", curve)


def test_legend_swatches_follow_a_glyphs_look(dashboard):
    """The legend rebuild skip (browser_fixes.js, fix 3) skips rebuilding the items, not
    painting their swatches: when the bands come, the profile's region strips turn paler
    (dashboard/plots.py halves their fill_alpha) and so do their legend swatches."""
    page = dashboard.open("?car=Small+hatchback")
    assert page.page.evaluate(JS_FIXES_INSTALLED)[2], "the legend rebuild skip is installed"
    assert page.page.evaluate(JS_SWATCH, ["plot-V_t_ratio", "current"])[:3] == rgb(CURRENT)
    alpha = page.page.evaluate(JS_SWATCH, REGION)[3]
    page.page.get_by_text("Bands: spread of real pedestrians", exact=True).click()
    page.wait_for_rows("spread", "speed", timeout=120_000)
    page.page.wait_for_function(
        f"([entry, alpha]) => ({JS_SWATCH})(entry)[3] < 0.75 * alpha", arg=[REGION, alpha]
    )
    assert page.page.evaluate(JS_SWATCH, REGION)[3] == pytest.approx(alpha / 2, abs=2)
    assert dashboard.console_errors == []


def test_the_page_works_without_any_internal(browser, servers):
    url, log = servers("no internals")
    page = open_page(browser, url)
    try:
        assert page.page.evaluate(JS_FIXES_INSTALLED) == [False] * 4
        moves_and_redraws(page)
        assert page.page.evaluate(JS_SWATCH, ["plot-V_t_ratio", "current"])[:3] == rgb(CURRENT)
        page.page.wait_for_function("() => location.search.includes('car_mass=')")
        assert page.console_errors == [] and page.console_warnings == []
    finally:
        page.page.context.close()
    assert "not installed" not in log.read_text()  # nothing was tried
    assert "could not be built" not in log.read_text()


@pytest.mark.parametrize("name", list(NAMES))
def test_the_page_works_with_each_internal_off_alone(browser, servers, name):
    """`PEDIMPACT_NO_INTERNALS=<name>` turns that one off and no other: the page loads without
    a console error, a slider step redraws, the address bar follows."""
    url, log = servers(f"no {name}")
    page = open_page(browser, url)
    try:
        installed = page.page.evaluate(JS_FIXES_INSTALLED)
        assert installed[:3] == [name != "browser_fixes"] * 3
        assert installed[3] is (name != "upload_check")
        moves_and_redraws(page)
        page.page.wait_for_function("() => location.search.includes('car_mass=')")
        assert page.console_errors == []
    finally:
        page.page.context.close()
    assert "not installed" not in log.read_text()
    assert "could not be built" not in log.read_text()


def test_a_panel_without_connected_gets_the_page_built_within_the_request(browser, servers):
    url, log = servers("no _connected")
    page = open_page(browser, url)
    try:
        moves_and_redraws(page)
        assert page.console_errors == []
    finally:
        page.page.context.close()
    wait_for_log("pedimpact: the two-step page not installed", log)


def test_the_server_log_names_a_browser_fix_the_browser_could_not_install(browser, servers):
    url, log = servers("no _connected")
    page = open_page(browser, url, "window.__pedimpactMissing = ['probe fix']")
    try:
        moves_and_redraws(page)
    finally:
        page.page.context.close()
    wait_for_log("pedimpact: probe fix not installed", log)
