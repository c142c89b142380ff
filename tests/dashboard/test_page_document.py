"""The page's Bokeh document as the server builds it for a new session."""

import asyncio
import base64
import time
import types

import panel as pn
from bokeh.core.validation import check_integrity
from bokeh.document import Document

from dashboard import page as page_module
from dashboard.board import RECONSTRUCT_TAB, Dashboard
from dashboard.deferred import Deferred
from dashboard.design import LeanBootstrap
from dashboard.page import (
    CONNECT_WAIT_S,
    FIRST_VIEW_WAIT_S,
    IDLE_WAIT_MS,
    PART_GAP_MS,
    FillQueue,
    PendingView,
    SessionPage,
    connected_sessions,
    first_views_pending,
)


def served(dashboard: Dashboard) -> Document:
    """The document of one session, built as dashboard/app.py has the server build it."""
    page = dashboard.page()
    doc = Document()
    with doc.models.freeze():
        page.server_doc(doc)
    return doc


def names(doc: Document) -> set[str]:
    return {model.name for model in doc.models if model.name}


def test_the_whole_page_passes_bokeh_validation():
    """The server skips Bokeh's check of every session's document (dashboard/app.py), so the
    whole page, the reconstruction tab included, is checked here instead."""
    dashboard = Dashboard()
    doc = served(dashboard)
    dashboard.deferred.fill_all()
    dashboard.reconstruction.fields["wrap_distance"].box.value = "1.45"
    dashboard.reconstruction.samples = 500
    dashboard.reconstruction.run()  # its plots join the page with the first answer
    assert {"reconstruct-plots", "reconstruct-density", "reconstruct-evidence"} <= names(doc)
    issues = check_integrity(doc.models)
    assert not issues.error and not issues.warning, issues


def card(dashboard: Dashboard, title: str) -> pn.Card:
    cards = [c for c in dashboard.template.sidebar[0].select(pn.Card) if c.title == title]
    assert len(cards) == 1, title
    return cards[0]


def test_reconstruction_tab_and_collapsed_cards_are_sent_after_the_first_view():
    """dashboard/deferred.py: each part is filled when opened or at the page's onload,
    whichever comes first, and nothing is built twice."""
    dashboard = Dashboard()
    doc = served(dashboard)
    first_view = len(doc.models)
    assert "reconstruct-plots" not in names(doc)
    advanced, bands = card(dashboard, "Advanced"), card(dashboard, "Band options")
    assert advanced.objects == [] and bands.objects == []
    dashboard.tabs.active = (
        RECONSTRUCT_TAB  # the user opens the tab before the page has told it loaded
    )
    assert "reconstruct-plots" in names(doc)
    advanced.collapsed = False  # and the Advanced card
    assert dashboard.controls.sliders["wheelbase"] in advanced.select(pn.widgets.FloatSlider)
    assert bands.objects == []
    opened = [list(part.objects) for part in (dashboard.tabs[1], advanced)]
    dashboard.deferred.fill_all()  # then the page's onload comes
    assert [list(part.objects) for part in (dashboard.tabs[1], advanced)] == opened
    assert [type(w).__name__ for w in bands.select(pn.widgets.Widget)] == [
        "RadioButtonGroup",
        "Select",
        "TextInput",
    ]
    assert card(dashboard, "Car profile: head contact, your own car").objects
    assert len(doc.models) > 1.1 * first_view
    assert "reconstruct-density" not in names(doc)  # the tab's plots wait for its first answer


def test_components_carry_bootstraps_reboot_not_the_whole_of_bootstrap():
    """dashboard/design.py: the 220 KB stylesheet stays at the page level; each component
    gets only the reboot, one stylesheet shared by all."""
    assert LeanBootstrap.reboot is not None, "bootstrap.min.css changed shape: see design.py"
    encoded = LeanBootstrap.reboot.removeprefix("data:text/css;base64,").split("#")[0]
    reboot = base64.b64decode(encoded).decode()
    assert "box-sizing:border-box" in reboot and "th{text-align:inherit" in reboot
    assert ".btn{" not in reboot and len(reboot) < 10_000
    with pn.config.set(design=LeanBootstrap):  # as dashboard/app.py sets it
        doc = served(Dashboard())
    sheets = [
        sheet
        for model in doc.models
        for sheet in getattr(model, "stylesheets", None) or []
        if not isinstance(sheet, str)
    ]
    assert not [sheet.url for sheet in sheets if sheet.url.endswith("bootstrap.min.css")]
    reboots = [sheet for sheet in sheets if sheet.url == LeanBootstrap.reboot]
    assert len(reboots) > 50 and len({id(sheet) for sheet in reboots}) == 1


def test_deferred_parts_are_filled_one_at_a_time_and_none_twice():
    """dashboard/page.py fills a page's deferred parts one per tick after its first view:
    each `fill_next` puts in one part more, skips a part the user has opened meanwhile,
    and says when none is left."""
    dashboard = Dashboard()
    served(dashboard)
    advanced = card(dashboard, "Advanced")
    parts = [dashboard.tabs[1], dashboard.tabs[2], *dashboard.template.sidebar[0].select(pn.Card)]
    deferred = [part for part in parts if not part.objects]
    assert len(deferred) >= 4
    advanced.collapsed = False  # opened by the user before its turn
    opened = list(advanced.objects)
    left = sum(not part.objects for part in deferred)
    filled = []
    while dashboard.deferred.fill_next():
        filled.append(sum(bool(part.objects) for part in deferred))
    filled.append(sum(bool(part.objects) for part in deferred))
    assert filled == list(range(len(deferred) - left + 1, len(deferred) + 1))
    assert list(advanced.objects) == opened
    assert not dashboard.deferred.fill_next()


class Ticks:
    """A session document's scheduling, recorded: ('next',) or ('later', ms) per callback,
    the callbacks kept in `waiting` to be run by hand."""

    def __init__(self):
        self.asked: list[tuple] = []
        self.waiting: list = []

    def add_next_tick_callback(self, callback) -> None:
        self.asked.append(("next",))
        self.waiting.append(callback)

    def add_timeout_callback(self, callback, ms) -> None:
        self.asked.append(("later", ms))
        self.waiting.append(callback)


def stand_in(dashboard, doc) -> SessionPage:
    """A SessionPage of `dashboard` whose server session is stood in for by `doc`."""
    session = SessionPage.__new__(SessionPage)
    session.closed, session.dashboard, session._doc = False, dashboard, doc
    return session


def test_deferred_parts_wait_while_another_page_waits_for_its_first_view(monkeypatch):
    """dashboard/page.py: a page's deferred parts are held back while another page of the
    process has not been shown by its browser, and no longer than FIRST_VIEW_WAIT_S by a
    browser that never says so."""
    monkeypatch.setattr(page_module, "FIRST_VIEW_PENDING", {})  # this process's other pages
    dashboard = Dashboard()
    served(dashboard)
    parts = [dashboard.tabs[1], dashboard.tabs[2], *dashboard.template.sidebar[0].select(pn.Card)]
    queue, doc = FillQueue(), Ticks()
    empty = sum(not part.objects for part in parts)
    page_module.FIRST_VIEW_PENDING["another page"] = PendingView(asked=time.monotonic())
    assert first_views_pending()
    queue.add(stand_in(dashboard, doc))
    doc.waiting.pop()()
    assert doc.asked == [("next",), ("later", IDLE_WAIT_MS)]
    assert sum(not part.objects for part in parts) == empty
    page_module.FIRST_VIEW_PENDING["another page"].asked -= FIRST_VIEW_WAIT_S + 1
    doc.waiting.pop()()  # that browser never said it had shown its page
    assert doc.asked[-1][0] == "later" and doc.asked[-1][1] >= PART_GAP_MS  # the loop's pause
    assert sum(not part.objects for part in parts) == empty - 1
    assert not first_views_pending() and not page_module.FIRST_VIEW_PENDING


class LoopDocument:
    """A session document whose callbacks run on an asyncio event loop, as the server runs
    them: a next-tick callback on the loop's next turn."""

    def __init__(self, loop):
        self.loop = loop

    def add_next_tick_callback(self, callback) -> None:
        self.loop.call_soon(callback)

    def add_timeout_callback(self, callback, ms) -> None:
        self.loop.call_later(ms / 1000, callback)


def few_parts(count: int) -> types.SimpleNamespace:
    """A stand-in dashboard: `count` deferred parts, each one Markdown pane."""
    deferred, parts = Deferred(), [pn.Column() for _ in range(count)]
    for column in parts:
        deferred.part(column, lambda: [pn.pane.Markdown("part")], opened_by=(column, "name"))
    return types.SimpleNamespace(deferred=deferred, parts=parts)


def test_a_first_update_is_answered_before_the_other_pages_deferred_parts_end(monkeypatch):
    """Regression: each page's deferred parts were a chain of their own, one part per page
    at each turn of the server's event loop; a student's first slider move, which takes the
    server a few turns (its websocket frames read, the change applied, the answer written),
    was answered only after every page's parts (a class of 10: 13 s after its document, the
    last parts just before). Now the process fills one part at a time, first shown first,
    and leaves the loop to the messages between two parts: an update taking as many turns
    as a page has parts is answered after one part at most."""
    monkeypatch.setattr(page_module, "FIRST_VIEW_PENDING", {})
    loop = asyncio.new_event_loop()
    queue, pages = FillQueue(), [few_parts(4) for _ in range(3)]
    filled: list[int] = []  # the page of each part filled, in order
    for number, dashboard in enumerate(pages):
        for part in dashboard.parts:
            part.param.watch(lambda _e, n=number: filled.append(n), "objects")
    answered_after: list[int] = []

    async def first_update(turns: int) -> None:
        for _ in range(turns):
            await asyncio.sleep(0)  # one turn of the loop
        answered_after.append(len(filled))

    async def arrive() -> None:
        for dashboard in pages:
            queue.add(stand_in(dashboard, LoopDocument(loop)))
        await first_update(turns=4)
        while queue.pages:
            await asyncio.sleep(0)

    loop.run_until_complete(arrive())
    loop.close()
    assert filled == sorted(filled) == [0] * 4 + [1] * 4 + [2] * 4
    assert answered_after[0] <= 1
    assert queue.scheduled is None


def test_one_part_is_scheduled_in_the_process_and_a_closed_page_hands_the_chain_on(
    monkeypatch,
):
    """dashboard/page.py `FillQueue`: however many pages have parts left, one fill callback
    is waiting in the process; a page whose session closes before its turn is skipped, and
    one closing while it holds the callback passes it to the next page."""
    monkeypatch.setattr(page_module, "FIRST_VIEW_PENDING", {})
    queue = FillQueue()
    pages = [stand_in(few_parts(2), Ticks()) for _ in range(3)]
    for page in pages:
        queue.add(page)
    assert [len(page._doc.waiting) for page in pages] == [1, 0, 0]
    pages[0]._doc.waiting.pop()()  # its first part
    assert [len(page._doc.waiting) for page in pages] == [1, 0, 0]
    pages[0].closed = True
    queue.remove(pages[0])  # as SessionPage.close does
    assert [len(page._doc.waiting) for page in pages] == [1, 1, 0]
    pages[0]._doc.waiting.pop()()  # the closed page's callback, if the server still runs it
    assert [len(page._doc.waiting) for page in pages] == [0, 1, 0]
    assert not any(part.objects for part in pages[1].dashboard.parts)
    for _ in range(2):
        pages[1]._doc.waiting.pop()()
    assert all(part.objects for part in pages[1].dashboard.parts)
    assert [len(page._doc.waiting) for page in pages] == [0, 0, 1]
    pages[2].closed = True
    pages[2]._doc.waiting.pop()()  # closed before its turn: dropped
    assert queue.scheduled is None and not queue.pages


class Sessions:
    """A server process's sessions as Bokeh's ServerContext lists them: id, connection count."""

    def __init__(self, **connections: int):
        self.sessions = [
            types.SimpleNamespace(id=name, connection_count=count)
            for name, count in connections.items()
        ]


def test_a_page_no_browser_connects_to_holds_the_others_back_briefly(monkeypatch):
    """A client that fetches a page and runs none of its scripts (a link preview, a health
    check) never connects: once its page is sent, it holds back the other pages' deferred
    parts for CONNECT_WAIT_S, not until the server frees its session (found in CI, where the
    tests' wait for a new server fetched the page and the first test's page then waited
    longer than its 30 s for its deferred parts)."""
    monkeypatch.setattr(page_module, "FIRST_VIEW_PENDING", {})
    now = time.monotonic()
    pending = page_module.FIRST_VIEW_PENDING
    pending["being built"] = PendingView(asked=now - 2 * CONNECT_WAIT_S)
    pending["connected"] = PendingView(
        asked=now - 2 * CONNECT_WAIT_S, sent=now - 1.5 * CONNECT_WAIT_S
    )
    pending["just sent"] = PendingView(asked=now - 1, sent=now - 0.5)
    pending["never connected"] = PendingView(
        asked=now - 2 * CONNECT_WAIT_S, sent=now - 1.5 * CONNECT_WAIT_S
    )
    doc = types.SimpleNamespace(
        session_context=types.SimpleNamespace(
            server_context=Sessions(connected=1, **{"never connected": 0, "just sent": 0})
        )
    )
    assert connected_sessions(doc) == {"connected"}
    assert first_views_pending(connected_sessions(doc))
    assert set(pending) == {"being built", "connected", "just sent"}
    del pending["being built"], pending["connected"]
    pending["just sent"].sent -= CONNECT_WAIT_S
    assert not first_views_pending(connected_sessions(doc))
    assert connected_sessions(types.SimpleNamespace(session_context=None)) == set()


def test_the_page_sets_up_no_panel_jscallback():
    """dashboard/page.py `page_script`: the page's scripts run on Bokeh's own js_on_change;
    a Panel jscallback of any component would have Panel look through every Bokeh model of a
    layout at each change of its contents."""
    from panel.links import Callback

    dashboard = Dashboard()
    served(dashboard)
    dashboard.deferred.fill_all()
    template = dashboard.template
    roots = [*template.header, *template.sidebar, *template.main]
    views = {view for root in roots for view in root.select(pn.viewable.Viewable)}
    assert len(views) > 100
    assert not [view for view in views if view in Callback.registry]
    assert dashboard.address.js_property_callbacks["change:value"]
