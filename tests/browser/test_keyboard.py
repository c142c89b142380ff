"""In the browser, with the keyboard alone: Tab and Shift+Tab walk every control once, in the
page's order, each named as the browser's accessibility tree names it and with a focus ring
of 3:1 contrast or more; nothing holds the focus; the "?" help icons show and speak their text;
the About box takes the focus, keeps it and gives it back (docs/accessibility.md)."""

from __future__ import annotations

import pytest

from dashboard.car_shape import UPLOAD_LABEL
from dashboard.plots import PLOTS
from model import ImpactModel

from .conftest import Page
from .test_accessibility import open_reconstruct

CG_RATIO = ImpactModel.param.cg_ratio.label
"""The first control inside the Advanced card, folded at first."""
MAX_PRESSES = 200
"""More Tab presses than the page has stops: a walk that has not come round by then is held."""

JS_DEEP_FOCUS = """(() => {
  let el = document.activeElement
  while (el && el.shadowRoot && el.shadowRoot.activeElement) el = el.shadowRoot.activeElement
  return el === document.body || el === document.documentElement ? null : el
})()"""
JS_STOP = """(el) => {
  // where the focused element is, its box, whether it is shown, and its focus ring's width and
  // contrast against what it is drawn on (the nearest painted background behind it)
  const up = (node) => node.parentElement || (node.getRootNode() && node.getRootNode().host)
  let host = el
  while (host.getRootNode() !== document) host = host.getRootNode().host
  const area = host.closest('#header') ? 'header' : host.closest('#sidebar') ? 'sidebar'
    : host.closest('#main') ? 'main' : host.closest('#pn-Modal') ? 'about' : 'other'
  const rgb = (colour) => (colour.match(/[\\d.]+/g) || []).map(Number)
  const luminance = ([r, g, b]) => {
    const lin = (c) => { c /= 255; return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4 }
    return 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b)
  }
  const style = getComputedStyle(el)
  let behind = parseFloat(style.outlineOffset) < 0 ? el : up(el)
  let backdrop = [255, 255, 255]
  for (; behind != null && behind.nodeType === 1; behind = up(behind)) {
    const colour = rgb(getComputedStyle(behind).backgroundColor)
    if (colour.length === 3 || colour[3] > 0.5) { backdrop = colour.slice(0, 3); break }
  }
  const ring = rgb(style.outlineColor).slice(0, 3)
  const [hi, lo] = [luminance(ring), luminance(backdrop)].sort((a, b) => b - a)
  const box = el.getBoundingClientRect()
  return {
    area, box: [box.x, box.y, box.width, box.height],
    shown: el.checkVisibility({checkOpacity: true, checkVisibilityCSS: true})
      && box.width > 0 && box.height > 0 && box.bottom > 0 && box.top < innerHeight
      && box.right > 0 && box.left < innerWidth,
    ring: style.outlineStyle === 'none' ? 0 : parseFloat(style.outlineWidth),
    contrast: (hi + 0.05) / (lo + 0.05),
    expanded: el.getAttribute('aria-expanded'), selected: el.getAttribute('aria-selected'),
    popup: el.getAttribute('aria-haspopup'), checked: el.getAttribute('aria-checked'),
    pressed: el.getAttribute('aria-pressed'),
  }
}"""


class Keyboard:
    """Key presses on a page and what each leaves focused, named by the browser's own
    accessibility tree (Chromium's DevTools protocol), through the shadow roots BokehJS and
    Panel draw in."""

    def __init__(self, page: Page):
        self.page = page.page
        self.cdp = self.page.context.new_cdp_session(self.page)
        self.cdp.send("Accessibility.enable")

    def focused(self) -> dict | None:
        """The focused element's role, name, description, area of the page, box and focus
        ring (None when the document itself or the browser has the focus)."""
        found = self.cdp.send("Runtime.evaluate", {"expression": JS_DEEP_FOCUS})["result"]
        if "objectId" not in found:
            return None
        node = self.cdp.send(
            "Accessibility.getPartialAXTree",
            {"objectId": found["objectId"], "fetchRelatives": False},
        )["nodes"][0]
        stop = self.cdp.send(
            "Runtime.callFunctionOn",
            {"objectId": found["objectId"], "functionDeclaration": JS_STOP, "arguments": [
                {"objectId": found["objectId"]}], "returnByValue": True},
        )["result"]["value"]  # fmt: skip
        self.cdp.send("Runtime.releaseObject", {"objectId": found["objectId"]})
        value = lambda key: (node.get(key) or {}).get("value") or ""  # noqa: E731
        return {
            "role": value("role"),
            "name": value("name").strip(),
            "description": " ".join(value("description").split()),
            **stop,
        }

    def press(self, key: str) -> dict | None:
        self.page.keyboard.press(key)
        return self.focused()

    def walk(self, key: str = "Tab") -> list[dict]:
        """The stops `key` goes through, from the one after the focus until it comes back to
        where it started (one round); fails if it never does (a trap)."""
        start = self.focused()
        stops = []
        for _ in range(MAX_PRESSES):
            stop = self.press(key)
            if stop is not None and start is not None and same(stop, start):
                return stops
            if start is None and stop is not None and stops and same(stop, stops[0]):
                return stops
            if stop is not None:
                stops.append(stop)
        pytest.fail(f"{key} never came round in {MAX_PRESSES} presses: {names(stops)[-20:]}")

    def to(self, name: str, key: str = "Tab") -> dict:
        """Presses `key` until the control named `name` has the focus."""
        for _ in range(MAX_PRESSES):
            stop = self.press(key)
            if stop is not None and stop["name"] == name:
                return stop
        pytest.fail(f"{key} never reached {name!r}")


def same(a: dict, b: dict) -> bool:
    return (a["role"], a["name"], a["box"]) == (b["role"], b["name"], b["box"])


def names(stops: list[dict]) -> list[str]:
    return [stop["name"] for stop in stops]


TOOLS = ("Pan", "Box Zoom", "Wheel Zoom", "More tools")
"""The plots' tool buttons that each plot's toolbar shows (the others, such as Reset on a
plot whose legend leaves its toolbar less room, are in the menu of its "More tools")."""
PLOT_TOOLS = tuple(f"{tool} ({spec.title})" for spec in PLOTS for tool in TOOLS)
"""Each of them named after its plot too, in the plots' order."""
SAME_ACTION: set[str] = set()
"""Names that two stops may share because they do the same thing (none on this page)."""
ORDER = (
    # the header
    ("header", "Show or hide the controls"),
    ("header", "Presenting"),
    ("header", "A+"),
    # the side bar, top to bottom: selects, card headers, sliders, switches, buttons
    ("sidebar", "Help: Scenarios for a lecture"),
    ("sidebar", "Scenarios for a lecture"),
    ("sidebar", "Car preset"),
    ("sidebar", "Car shape"),
    ("sidebar", "Car profile: head contact, your own car"),
    ("sidebar", "Impact speed (m/s)"),
    ("sidebar", "Help: Impact speed (m/s)"),
    ("sidebar", "Car mass (kg)"),
    ("sidebar", "Bonnet edge height (m)"),
    ("sidebar", "Bonnet angle (deg)"),
    ("sidebar", "Pedestrian height (m)"),
    ("sidebar", "side"),
    ("sidebar", "front"),
    ("sidebar", "Help: Impact on the pedestrian's"),
    ("sidebar", "Braking (m/s²)"),
    ("sidebar", "Apply the braking dive"),
    ("sidebar", "Help: Apply the braking dive"),
    ("sidebar", "Advanced"),
    ("sidebar", "m/s"),
    ("sidebar", "km/h"),
    ("sidebar", "mph"),
    ("sidebar", "Plots against"),
    ("sidebar", "Bands: spread of real pedestrians"),
    ("sidebar", "Band options"),
    ("sidebar", "Pin curves"),
    ("sidebar", "Clear pins"),
    ("sidebar", "Reset all"),
    ("sidebar", "⬇ Curves as CSV"),
    ("sidebar", "Save a figure for slides"),
    ("sidebar", "⬇ PNG"),
    ("sidebar", "⬇ SVG"),
    ("sidebar", "⬇ Animation for slides (GIF)"),
    ("sidebar", "About the model"),
    # the main area: the tab headers, then the open tab's side view and plots' toolbars
    ("main", "Collision: speed → head strike"),
    ("main", "Reconstruct: head strike → speed"),
    ("main", "What drives it"),
    ("main", "Data table"),
    ("main", "▶ Play"),
    ("main", "❚❚ Pause"),
    ("main", "◀ 1"),
    ("main", "1 ▶"),
    ("main", "⟳ Loop"),
    ("main", "Playback speed"),
    ("main", "Frame"),
    *[("main", tool) for tool in PLOT_TOOLS],
)
"""Controls of every kind the page has, in the order Tab must reach them (a subsequence of
the whole walk: the walk's other stops are checked for a name, a ring and a place too)."""
FOLDED = (CG_RATIO, UPLOAD_LABEL, "Any adult", "Wrap-around distance (m), blank if unknown")
"""Controls in a folded card or a hidden tab, which Tab must not reach."""


def check_names_differ(stops: list[dict]) -> None:
    """No two stops share a name unless they do the same thing: a screen reader's list of
    controls tells each apart by its name alone (WCAG 2.4.6, 4.1.2)."""
    twice = {name for name in names(stops) if names(stops).count(name) > 1}
    assert twice <= SAME_ACTION, f"named alike, told apart only by place: {twice}"


def check_stops(stops: list[dict]) -> None:
    """Each stop shown, named, in a known area, and drawn with a focus ring at least 2 px
    wide whose contrast against what is behind it is at least 3:1 (WCAG 2.4.7, 1.4.11)."""
    for stop in stops:
        label = f"{stop['role']} {stop['name']!r}"
        assert stop["shown"], f"{label} has the focus but is not on screen: {stop['box']}"
        assert stop["name"], f"a {stop['role']} at {stop['box']} has no accessible name"
        assert stop["area"] != "other", f"{label} is outside the page's landmarks"
        assert stop["ring"] >= 2, f"{label}: no focus ring ({stop['ring']} px)"
        assert stop["contrast"] >= 3, f"{label}: focus ring contrast {stop['contrast']:.2f}:1"


@pytest.fixture
def dashboard(dashboard):
    dashboard.page.set_default_timeout(120_000)
    return dashboard


def test_tab_and_shift_tab_walk_every_control_once_in_order_with_a_ring(dashboard):
    page = dashboard.open()
    keys = Keyboard(page)
    stops = keys.walk("Tab")  # comes round to the top: no control holds the focus
    check_stops(stops)
    walked = [(stop["area"], stop["name"]) for stop in stops]
    areas = [area for area, _ in walked]
    assert areas == sorted(areas, key=["header", "sidebar", "main"].index), walked
    positions = []
    for control in ORDER:
        found = [i for i, stop in enumerate(walked) if stop == control]
        assert len(found) == 1, f"{control} reached {len(found)} times: {walked}"
        positions.append(found[0])
    assert positions == sorted(positions), [walked[i] for i in positions]
    check_names_differ(stops)
    assert not set(FOLDED) & set(names(stops)), "folded or hidden controls are not reached"
    help_icons = [stop for stop in stops if stop["name"].startswith("Help: ")]
    assert len(help_icons) >= 10 and all(stop["role"] == "button" for stop in help_icons)

    back = keys.walk("Shift+Tab")  # the same stops the other way round, to the first
    assert [(s["role"], s["name"]) for s in back] == [(s["role"], s["name"]) for s in stops[:0:-1]]


CARDS = {
    "Car profile: head contact, your own car": ("centre", UPLOAD_LABEL, "Impact speed (m/s)"),
    "Advanced": (CG_RATIO, "Primary impact assumption", "m/s"),
    "Band options": ("Any adult", "Samples", "Pin curves"),
}
"""Each card: its first control, one more inside it, and the control after the card."""


def test_each_card_opens_from_the_keyboard_and_tab_goes_in_and_on_out(dashboard):
    page = dashboard.open()
    keys = Keyboard(page)
    for card, (first, inside, after) in CARDS.items():
        assert keys.to(card)["expanded"] == "false"
        keys.press("Enter")
        page.page.wait_for_function(
            f"() => {JS_DEEP_FOCUS}.getAttribute('aria-expanded') === 'true'"
        )
        stops = [keys.press("Tab")]
        while stops[-1]["name"] != after and len(stops) < MAX_PRESSES:
            stops.append(keys.press("Tab"))
        check_stops(stops)
        assert stops[0]["name"] == first, f"Tab goes from {card!r} into its content"
        assert inside in names(stops) and stops[-1]["name"] == after, "and on out of it"


TABS = {
    "Reconstruct: head strike → speed": (
        ("textbox", "Wrap-around distance (m), blank if unknown"),
        ("button", "Unknown adult"),
        ("button", "Side bar's pedestrian"),
        ("button", "Side bar's braking"),
        ("button", "Reconstruct impact speed"),
    ),
    "What drives it": (
        ("combobox", "Output ranked"),
        ("button", "⬇ Statures as CSV"),
        ("region", "The test-protocol statures table"),
    ),
    "Data table": (("region", "The four curves"),),
}
"""Each tab but the first: controls of its own that Tab must reach once it is chosen."""


def test_each_tab_is_chosen_from_the_keyboard_and_only_its_controls_are_walked(dashboard):
    page = dashboard.open()
    keys = Keyboard(page)
    for tab, controls in TABS.items():
        keys.to(tab)
        keys.press("Enter")
        page.page.wait_for_function(
            f"() => {JS_DEEP_FOCUS}.getAttribute('aria-selected') === 'true'"
        )
        for role, name in controls:  # the tab's content may come from the server
            page.page.get_by_role(role, name=name, exact=True).wait_for()
        stops = keys.walk()
        check_stops(stops)
        check_names_differ(stops)
        reached = names(stops)
        assert all(name in reached for _, name in controls), (tab, reached)
        hidden = {"▶ Play", *(n for other in TABS.values() if other != controls for _, n in other)}
        assert not hidden & set(reached), (
            f"a hidden tab's control is reached: {hidden & set(reached)}"
        )
        tabs = [stop for stop in stops if stop["role"] == "tab"]  # the others
        assert len(tabs) == 3 and all(stop["selected"] == "false" for stop in tabs), tabs
    keys.to("Collision: speed → head strike")
    assert keys.press("ArrowRight")["name"] == "Reconstruct: head strike → speed"
    assert keys.press("ArrowLeft")["name"] == "Collision: speed → head strike"
    keys.press("Enter")  # and back to the first tab
    assert "▶ Play" in names(keys.walk())


JS_TOOLTIP = """() => [...document.querySelectorAll('.bk-Tooltip')]
  .filter((tip) => tip.checkVisibility()).map((tip) => tip.shadowRoot.textContent)"""


def test_help_icons_show_their_text_on_focus_and_hide_it_on_escape(dashboard):
    page = dashboard.open()
    keys = Keyboard(page)
    text = ImpactModel.param.braking.doc
    icon = keys.to("Help: Braking (m/s²)")
    assert icon["role"] == "button" and icon["expanded"] == "true"
    shown = page.page.evaluate(JS_TOOLTIP)
    assert len(shown) == 1 and text.split()[0] in shown[0], shown
    described = page.page.get_by_role("button", name="Help: Braking (m/s²)")
    assert described.get_attribute("aria-describedby")
    assert icon["description"] == " ".join(text.split()), "a screen reader reads the text"
    keys.press("Escape")
    assert keys.focused()["expanded"] == "false" and page.page.evaluate(JS_TOOLTIP) == []
    keys.press("Enter")  # and back
    assert keys.focused()["expanded"] == "true"
    keys.press("Space")  # hides it, and does not play the side view (the page's Space)
    assert keys.focused()["expanded"] == "false"
    assert not page.page.evaluate("() => window.__pedimpactModel('frames').__pedimpact?.playing")
    keys.press("Tab")  # leaving the icon hides its text
    assert page.page.evaluate(JS_TOOLTIP) == []
    # a select's own help: the select keeps its title alone as its name
    keys.to("Help: Plots against")
    assert keys.press("Tab")["name"] == "Plots against"
    assert not page.console_errors


def open_about(page: Page, keys: Keyboard) -> None:
    """Opens the About box from the keyboard, until Bootstrap has drawn it at rest."""
    keys.to("About the model")
    page.page.evaluate(
        "() => { window.__aboutShown = false; document.addEventListener('shown.bs.modal',"
        " () => { window.__aboutShown = true }, {once: true}) }"
    )
    keys.press("Enter")  # it opens once the server has heard the key
    page.page.wait_for_function("() => window.__aboutShown")
    # Bootstrap sends 'shown' from a timer at the end of the slide-in; on a busy machine the
    # browser may not have drawn the slide's end by then (CI saw the Close button at y = -21)
    page.page.wait_for_function(
        "() => getComputedStyle(document.querySelector('#pn-Modal .modal-dialog')).transform"
        " === 'none'"
    )


def test_the_about_box_takes_keeps_and_gives_back_the_focus(dashboard):
    page = dashboard.open()
    keys = Keyboard(page)
    open_about(page, keys)
    first = keys.focused()
    assert (first["area"], first["role"], first["name"]) == ("about", "button", "Close")
    check_stops([first])
    inside = [first, *keys.walk("Tab")]  # round the box, never out of it
    assert {stop["area"] for stop in inside} == {"about"}, inside
    assert [(s["role"], s["name"]) for s in keys.walk("Shift+Tab")] == [
        (s["role"], s["name"]) for s in inside[:0:-1]
    ]
    for _ in range(3):  # a Tab from anywhere in the box stays in it
        assert keys.press("Tab")["area"] == "about"
    keys.press("Escape")
    page.page.locator("#pn-Modal").wait_for(state="hidden")
    back = keys.focused()
    assert (back["area"], back["name"]) == ("sidebar", "About the model"), back
    check_stops([back])
    assert keys.press("Tab")["area"] == "main", "and Tab goes on from there into the page"

    open_about(page, keys)  # the Close button closes it too, and gives the focus back
    keys.press("Enter")
    page.page.locator("#pn-Modal").wait_for(state="hidden")
    assert keys.focused()["name"] == "About the model"
    assert not page.console_errors


def test_the_about_box_scrolls_from_the_keyboard(dashboard):
    page = dashboard.open()
    keys = Keyboard(page)
    open_about(page, keys)
    box = page.page.locator("#pn-Modal")
    before = box.evaluate("(el) => el.scrollTop")
    keys.press("PageDown")
    page.page.wait_for_function(f"() => document.getElementById('pn-Modal').scrollTop > {before}")
    assert keys.focused()["area"] == "about"


JS_X_RANGE = """() => {
  const range = window.__pedimpactModel('plot-C_h').x_range
  return [range.start, range.end]
}"""
JS_X_MOVED = f"""(before) => {{
  const now = ({JS_X_RANGE})()
  return now[0] !== before[0] || now[1] !== before[1]
}}"""
JS_MENUS_OPEN = """() => {
  // the toolbars' menus in the page, through the shadow roots they are drawn in
  let open = 0
  const visit = (root) => {
    for (const el of root.querySelectorAll('*')) {
      if (el.getAttribute('role') === 'menu' && el.isConnected) open++
      if (el.shadowRoot) visit(el.shadowRoot)
    }
  }
  visit(document)
  return open
}"""


def menu_items(keys: Keyboard, first: dict) -> list[dict]:
    """The items of an open menu, from `first`, by the right arrow until it comes round."""
    items = [first]
    for _ in range(MAX_PRESSES):
        item = keys.press("ArrowRight")
        if same(item, first):
            return items
        items.append(item)
    pytest.fail(f"the arrow keys never came round the menu: {names(items)}")


def test_more_tools_is_a_menu_button_that_escape_and_tab_close(dashboard):
    page = dashboard.open()
    keys = Keyboard(page)
    plot, after = PLOTS[0].title, PLOTS[1].title
    more = keys.to(f"More tools ({plot})")
    assert (more["role"], more["popup"], more["expanded"]) == ("button", "menu", "false")
    first = keys.press("Enter")  # opens the menu, the focus on its first item
    assert first["role"] == "menuitem" and first["name"] == f"Zoom In ({plot})", first
    items = menu_items(keys, first)
    check_stops(items)  # each item on screen, named, with a ring of 3:1
    assert {f"Zoom Out ({plot})", f"Save ({plot})"} <= set(names(items)), names(items)
    hover = next(item for item in items if item["name"] == f"Hover ({plot})")
    assert (hover["role"], hover["checked"]) == ("menuitemcheckbox", "true")
    assert keys.press("ArrowLeft")["name"] == items[-1]["name"], "and round the other way"
    assert keys.press("Home")["name"] == first["name"]
    assert keys.press("End")["name"] == items[-1]["name"]
    assert keys.focused()["area"] == "main" and page.page.evaluate(JS_MENUS_OPEN) == 1

    back = keys.press("Escape")  # closes it and gives the focus back
    assert (back["name"], back["expanded"]) == (more["name"], "false"), back
    assert page.page.evaluate(JS_MENUS_OPEN) == 0
    assert keys.press("Space")["name"] == first["name"], "Space opens it too"
    assert not page.page.evaluate("() => window.__pedimpactModel('frames').__pedimpact?.playing")
    assert keys.press("ArrowRight")["name"] == items[1]["name"]
    onward = keys.press("Tab")  # closes it, and Tab goes on from "More tools"
    assert onward["name"] == f"Pan ({after})", onward
    assert page.page.evaluate(JS_MENUS_OPEN) == 0
    back = keys.press("Shift+Tab")
    assert (back["name"], back["expanded"]) == (more["name"], "false"), back
    assert keys.press("ArrowUp")["name"] == items[-1]["name"], "the up arrow opens it at its end"
    assert keys.press("Shift+Tab")["name"] != more["name"] and not page.page.evaluate(JS_MENUS_OPEN)
    assert not page.console_errors


def zoom_in_then_reset(page: Page, keys: Keyboard, plot: str) -> tuple[list, list]:
    """From the keyboard alone: the plot's Zoom In (in its "More tools" menu), then its Reset;
    the x range after each."""
    keys.to(f"More tools ({plot})")
    before = page.page.evaluate(JS_X_RANGE)
    assert keys.press("Enter")["name"] == f"Zoom In ({plot})"
    keys.press("Enter")
    page.page.wait_for_function(JS_X_MOVED, arg=before)
    zoomed = page.page.evaluate(JS_X_RANGE)
    keys.press("Escape")
    keys.to(f"Reset ({plot})", "Shift+Tab")
    keys.press("Enter")
    page.page.wait_for_function(JS_X_MOVED, arg=zoomed)
    return zoomed, page.page.evaluate(JS_X_RANGE)


def test_the_keyboard_zooms_a_plot_in_and_reset_takes_it_back_on_any_x_axis(dashboard):
    page = dashboard.open()
    keys = Keyboard(page)
    plot = PLOTS[0].title
    for axis in ("Impact speed", "Pedestrian height"):
        if axis != "Impact speed":
            before = page.source("curve")["speed"]
            page.page.get_by_role("combobox", name="Plots against", exact=True).select_option(
                label=axis
            )
            page.wait_for_change("curve", "speed", before, timeout=60_000)
            page.settle()
        speeds = page.source("curve")["speed"]
        extent = [speeds[0], speeds[-1]]  # the curve's x values: the plots' whole x range
        assert page.page.evaluate(JS_X_RANGE) == pytest.approx(extent)
        zoomed, reset = zoom_in_then_reset(page, keys, plot)
        assert extent[0] < zoomed[0] < zoomed[1] < extent[1], (axis, zoomed, extent)
        middle = (extent[0] + extent[1]) / 2  # zoomed about the middle
        assert (zoomed[0] + zoomed[1]) / 2 == pytest.approx(middle), (axis, zoomed)
        assert reset == pytest.approx(extent), f"Reset against {axis}: {reset}, not {extent}"
    assert not page.console_errors


def test_a_choice_of_buttons_says_which_is_chosen(dashboard):
    page = dashboard.open()
    keys = Keyboard(page)
    assert keys.to("m/s")["pressed"] == "true" and keys.press("Tab")["pressed"] == "false"
    keys.to("Reconstruct: head strike → speed")
    keys.press("Enter")
    chosen = keys.to("Side bar's pedestrian")
    assert chosen["pressed"] == "false"
    keys.press("Enter")
    page.page.wait_for_function(f"() => {JS_DEEP_FOCUS}.getAttribute('aria-pressed') === 'true'")
    other = keys.press("Shift+Tab")
    assert (other["name"], other["pressed"]) == ("Unknown adult", "false"), other


def test_the_reconstruct_plots_tools_are_named_after_their_plot(dashboard):
    page = dashboard.open()
    open_reconstruct(page)  # an answer: the tab's two plots, with their toolbars
    keys = Keyboard(page)
    keys.to("Reconstruct: head strike → speed")
    stops = keys.walk()
    check_stops(stops)
    check_names_differ(stops)
    for plot in ("Sampled evidence", "Likely speeds"):
        assert f"Pan ({plot})" in names(stops) and f"More tools ({plot})" in names(stops), plot
