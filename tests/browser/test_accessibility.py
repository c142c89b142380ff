"""In the browser: axe-core finds no serious or critical WCAG violation in any main state of the
page; the keyboard plays, pauses and steps the side view (tests/browser/test_keyboard.py walks
the whole page); a browser asking for reduced motion never sees the animation play by itself
(docs/accessibility.md)."""

import itertools

import pytest
from axe_playwright_python.sync_playwright import Axe

from dashboard.board import SIDE_VIEW_NAME
from dashboard.plots import PLOTS
from model import ImpactModel

from .conftest import VIEWPORT, Page

BLOCKING = ("serious", "critical")
"""The impacts of axe-core's findings that fail a test; the others are printed."""
AXE = Axe()

JS_FOCUSED = """() => {
  // the focused element, through the shadow roots Bokeh and Panel draw in
  let el = document.activeElement
  while (el && el.shadowRoot && el.shadowRoot.activeElement) el = el.shadowRoot.activeElement
  if (el == null || el === document.body) return null
  let host = el
  while (host.getRootNode() !== document) host = host.getRootNode().host
  const area = host.closest('#header') ? 'header' : host.closest('#sidebar') ? 'sidebar'
    : host.closest('#main') ? 'main' : host.closest('#pn-Modal') ? 'about' : 'other'
  const style = getComputedStyle(el)
  return {
    name: (el.getAttribute('aria-label') || el.textContent || '').trim(),
    role: el.getAttribute('role') || el.tagName.toLowerCase(),
    area, ring: style.outlineStyle === 'none' ? 0 : parseFloat(style.outlineWidth),
    expanded: el.getAttribute('aria-expanded'),
  }
}"""
JS_PLAYBACK = """() => {
  for (const m of Bokeh.documents[0]._all_models.values())
    if (m.name === 'frames') {
      const state = m.__pedimpact || {}
      return {playing: !!state.playing, index: state.index ?? null, painted: state.painted ?? 0}
    }
  return null
}"""


@pytest.fixture
def dashboard(dashboard):
    """The conftest's page, with waits long enough for a loaded machine (axe-core takes
    seconds on this page)."""
    dashboard.page.set_default_timeout(120_000)
    return dashboard


def run_axe(page: Page, state: str) -> None:
    """axe-core on the whole page: fails on a serious or critical violation, prints the
    others (moderate, minor) with the elements they were found on."""
    page.settle()
    results = AXE.run(page.page)
    found = results.response["violations"]
    for violation in found:
        if violation["impact"] not in BLOCKING:
            targets = [node["target"][-1] for node in violation["nodes"][:3]]
            print(f"{state}: {violation['impact']} {violation['id']} ×{len(violation['nodes'])}")
            print(f"    {violation['help']}; e.g. {targets}")
    blocking = [
        f"{v['impact']} {v['id']}: {v['help']}\n    on {node['target'][-1]}: {node['html'][:200]}"
        for v in found
        if v["impact"] in BLOCKING
        for node in v["nodes"]
    ]
    assert not blocking, f"{state}:\n" + "\n".join(blocking)


def open_reconstruct(page: Page) -> None:
    page.page.get_by_text("Reconstruct: head strike → speed", exact=True).click()
    box = page.page.locator(".bk-input-group", has_text="Wrap-around distance (m)")
    box.locator("input").fill("1.45")
    box.locator("input").press("Enter")
    page.page.get_by_role("button", name="Reconstruct impact speed").click()
    page.wait_for_rows("density", "speed", timeout=60_000)


def open_about(page: Page) -> None:
    page.page.get_by_role("button", name="About the model").click()
    page.page.locator("#pn-Modal").wait_for(state="visible")


def open_drivers(page: Page) -> None:
    page.page.get_by_text("What drives it", exact=True).click()
    page.wait_for_rows("tornado", "label", timeout=60_000)


STATES = {
    "default": ("", None),
    "presenting": ("?present=true", None),
    "car-profile": ("?car=Small+hatchback&impact_speed=12", None),
    "bands": ("?bands=true", lambda page: page.wait_for_rows("spread", "speed", 120_000)),
    "reconstruct-answer": ("", open_reconstruct),
    "about": ("", open_about),
    "what-drives-it": ("", open_drivers),
}


@pytest.mark.parametrize("state", list(STATES))
def test_no_serious_or_critical_axe_violation(dashboard, state):
    query, action = STATES[state]
    page = dashboard.open(query)
    if state == "car-profile":
        page.wait_for_rows("car-regions", "label")  # the struck regions are drawn
    if action is not None:
        action(page)
    run_axe(page, state)


JS_LANDMARKS = """() => {
  const sidebar = document.getElementById('sidebar')
  const headings = []
  const visit = (root) => {
    for (const el of root.querySelectorAll('*')) {
      if (/^H[1-6]$/.test(el.tagName) && el.getClientRects().length) headings.push(el.tagName)
      if (el.shadowRoot) visit(el.shadowRoot)
    }
  }
  visit(document)
  return {main: document.querySelectorAll('main, [role=main]').length,
          h1: document.querySelectorAll('h1').length, headings,
          sidebar: [sidebar.getAttribute('role'), sidebar.getAttribute('aria-label')],
          lists: sidebar.querySelectorAll('ul, ol').length}
}"""


def test_one_main_one_h1_headings_in_order_and_a_named_controls_region(dashboard):
    page = dashboard.open()
    found = page.page.evaluate(JS_LANDMARKS)
    assert (found["main"], found["h1"], found["lists"]) == (1, 1, 0), found
    assert found["sidebar"] == ["region", "Controls"]
    levels = [int(tag[1]) for tag in found["headings"]]
    assert levels[0] == 1 and all(b - a <= 1 for a, b in itertools.pairwise(levels)), levels


def focus_by_tab(page: Page, name: str, presses: int = 90) -> dict:
    for _ in range(presses):
        page.page.keyboard.press("Tab")
        stop = page.page.evaluate(JS_FOCUSED)
        if stop is not None and stop["name"] == name:
            return stop
    pytest.fail(f"Tab never reached {name!r}")


def test_the_keyboard_plays_pauses_and_steps_the_side_view(dashboard):
    page = dashboard.open()
    focus_by_tab(page, "◀ 1")
    page.page.keyboard.press("Enter")  # one frame back from the last, 120
    assert page.page.evaluate(JS_PLAYBACK)["index"] == 119
    focus_by_tab(page, "1 ▶", presses=3)
    page.page.keyboard.press("Enter")
    assert page.page.evaluate(JS_PLAYBACK)["index"] == 120
    focus_by_tab(page, "Frame", presses=5)
    page.page.keyboard.press("ArrowLeft")
    page.page.keyboard.press("ArrowLeft")
    page.page.wait_for_function(f"() => ({JS_PLAYBACK})().index === 118")
    page.page.keyboard.press("Home")
    page.page.wait_for_function(f"() => ({JS_PLAYBACK})().index === 0")
    page.page.evaluate("() => document.activeElement.blur()")  # Space as from anywhere
    page.page.keyboard.press("Space")
    page.page.wait_for_function(f"() => ({JS_PLAYBACK})().playing")
    page.page.keyboard.press("Space")
    page.page.wait_for_function(f"() => !({JS_PLAYBACK})().playing")
    assert not page.console_errors


def test_the_animation_never_plays_by_itself_under_reduced_motion(browser, server):
    context = browser.new_context(viewport=VIEWPORT, reduced_motion="reduce")
    context.set_default_timeout(120_000)
    try:
        page = Page(context.new_page(), server).open("?present=true")
        assert page.page.evaluate("() => matchMedia('(prefers-reduced-motion: reduce)').matches")
        page.page.get_by_role("button", name="Presenting").click()  # back to the desk look
        page.slider_handle("Impact speed (m/s)").wait_for(state="visible")  # the sidebar back
        page.settle_motion()
        before = page.source("frames")["head_x"]
        page.press("Impact speed (m/s)", "ArrowRight")  # new frames from the server
        page.wait_for_change("frames", "head_x", before, timeout=120_000)
        page.settle()
        state = page.page.evaluate(JS_PLAYBACK)
        assert not state["playing"] and state["painted"] == 0, state
        assert page.page.evaluate(JS_PLAYBACK)["index"] in (None, 120)
    finally:
        context.close()


def accessibility_tree(page: Page) -> dict:
    """The page's accessibility tree as Chromium gives it to a screen reader (its DevTools
    protocol), through every shadow root: node id → role, name, description, live setting,
    children (the nodes it ignores left out)."""
    cdp = page.page.context.new_cdp_session(page.page)
    try:
        found = cdp.send("Accessibility.getFullAXTree")["nodes"]
    finally:
        cdp.detach()
    value = lambda node, key: (node.get(key) or {}).get("value") or ""  # noqa: E731
    return {
        node["nodeId"]: {
            "role": value(node, "role"),
            "name": value(node, "name").strip(),
            "description": " ".join(value(node, "description").split()),
            "live": {p["name"]: p["value"].get("value") for p in node.get("properties", [])}.get(
                "live"
            ),
            "children": node.get("childIds", []),
        }
        for node in found
        if not node.get("ignored")
    }


def read_out(tree: dict, node_id: str) -> list[tuple[str, str]]:
    """(role, name) of a node and of everything under it, in reading order."""
    node = tree.get(node_id)
    if node is None:
        return []
    return [(node["role"], node["name"])] + [
        part for child in node["children"] for part in read_out(tree, child)
    ]


def spoken(tree: dict, node_id: str) -> str:
    return " ".join(name for role, name in read_out(tree, node_id) if role == "StaticText")


JS_STATUS = """(text) => {
  const visit = (root) => {
    for (const el of root.querySelectorAll('*')) {
      if (el.getAttribute('role') === 'status'
          && (el.shadowRoot || el).textContent.includes(text)) return true
      if (el.shadowRoot && visit(el.shadowRoot)) return true
    }
    return false
  }
  return visit(document)
}"""


def test_a_screen_reader_reads_the_figures_readout_and_result_after_a_step(dashboard):
    page = dashboard.open()
    figures = {spec.title for spec in PLOTS} | {SIDE_VIEW_NAME}

    def described(tree: dict) -> dict:
        return {
            node["name"]: node["description"]
            for node in tree.values()
            if node["role"] == "figure" and node["name"] in figures
        }

    before = described(accessibility_tree(page))
    assert set(before) == figures and all(before.values()), before
    page.press("Impact speed (m/s)", "ArrowRight")  # one step, from the keyboard
    speed = page.slider_value("Impact speed (m/s)")
    shown = f"{speed:g} m/s"
    page.page.wait_for_function(JS_STATUS, arg=f"At {shown}:", timeout=60_000)
    page.settle()
    tree = accessibility_tree(page)

    after = described(tree)  # each figure's description follows the data
    for spec in PLOTS:
        assert f"; marker at {shown}, " in after[spec.title], (spec.title, after[spec.title])
        assert after[spec.title] != before[spec.title]
    assert f"at impact speed {shown}:" in after[SIDE_VIEW_NAME], after[SIDE_VIEW_NAME]

    result = ImpactModel(impact_speed=speed).solve()  # the library, not the page
    statuses = [key for key, node in tree.items() if node["role"] == "status"]
    assert len(statuses) == 1 and tree[statuses[0]]["live"] == "polite", statuses
    said = spoken(tree, statuses[0])
    assert said.startswith(f"At {shown}: the head strikes {result.C_h:.2f} m behind"), said
    assert f"{result.t_hc * 1e3:.0f} ms after impact" in said, said

    tables = [key for key, node in tree.items() if node["role"] == "table"]
    readout = [key for key in tables if tree[key]["name"] == f"At impact speed {speed:.1f} m/s"]
    assert len(readout) == 1, [tree[key]["name"] for key in tables]
    parts = read_out(tree, readout[0])
    headers = [name for role, name in parts if role == "columnheader"]
    assert headers == ["Output", "Value", "Unit"], headers
    rows = [name for role, name in parts if role == "rowheader"]
    assert any("head contact distance" in row for row in rows), rows
    cells = [name for role, name in parts if role == "cell"]
    assert f"{result.C_h:.3f}" in cells, (result.C_h, cells)
    assert not page.console_errors
