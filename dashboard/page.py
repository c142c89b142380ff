"""A session's page, sent in two steps so that its first plot shows sooner.

The browser's request for the page is answered at once with the template, its sidebar and main
still empty. The session's Dashboard is built meanwhile on a worker thread, while the browser
loads and starts BokehJS, and is then put into the template, all before the browser asks for
the page's document: that request waits for the document lock this step holds. Built within
the request, the dashboard kept the browser waiting for the HTML and then the server idle
while the browser started (docs/performance.md sets the page against one built that way).

When a class opens the page at once, the process builds the pages one at a time, each sent as
soon as it is in, and fills no page's deferred parts (dashboard/deferred.py) while another
page's first view is pending (built, put in, or sent but not yet shown by its browser): pages
built side by side shared the core and were all ready late, near the last of them; and
deferred parts filled as soon as the last page was put in had kept the last students' pulls of
their documents and first updates waiting behind everyone's deferred parts. The deferred parts
of all the process's pages then come one part at a time, first shown first, with the event
loop left to the sessions' messages between two parts (`FillQueue`): one chain of parts per
page had the loop run one part of every page between two reads of the sockets, and a
student's first slider move, which takes the server a few such turns, waited behind all the
pages' parts.

This relies on one Panel internal, `pn.state._connected` (docs/architecture.md). Without it, or
with PEDIMPACT_NO_INTERNALS=1 (dashboard/internals.py), the dashboard is built within the
request, as a plain Panel app builds its page.
"""

from __future__ import annotations

import asyncio
import base64
import contextlib
import functools
import time
from collections import deque
from collections.abc import Collection, MutableMapping
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import parse_qsl

import panel as pn
from bokeh.models import CustomJS, TextInput
from panel.io.state import set_curdoc  # makes the document current inside a coroutine

from model.shipped import ASSETS

from .design import PAGE_DESIGN
from .internals import allowed, log, not_installed

PHONE_WIDTH = 760
"""The widest window [CSS px] laid out in one column, its side bar folded away at first (a
phone, or a window zoomed past 175 %)."""


def on_phone(css: str) -> str:
    """CSS rules that apply only in a window at most PHONE_WIDTH wide."""
    return f"@media (max-width: {PHONE_WIDTH}px) {{\n{css}\n}}\n"


def off_phone(css: str) -> str:
    """CSS rules that apply only in a window wider than PHONE_WIDTH (on_phone's others)."""
    return f"@media (min-width: {PHONE_WIDTH + 1}px) {{\n{css}\n}}\n"


def phone_stack_css(item_height: str | None = None) -> str:
    """A Panel Row's or GridBox's stylesheet that, on a phone, puts its items one under
    another, each the window's width (whatever width it has elsewhere) and, if given,
    `item_height` (CSS) tall, the layout as tall as they are."""
    height = f" height: {item_height} !important;" if item_height else ""
    return on_phone(
        ":host { display: flex !important; flex-direction: column !important;"
        " flex-wrap: nowrap !important; flex: none !important; height: auto !important;"
        " max-height: none !important; min-width: 0 !important; }"
        " :host > * { width: auto !important; min-width: 0 !important; max-width: 100% !important;"
        " max-height: none !important;"
        " align-self: stretch !important; flex: 0 0 auto !important; grid-row: auto !important;"
        f" grid-column: auto !important;{height} }}"
    )


def phone_height_css(height: str) -> str:
    """A component's stylesheet that, on a phone, makes it `height` (CSS) tall in the page's
    one column, whatever its parent's height."""
    return on_phone(f":host {{ height: {height} !important; flex: none !important; }}")


PHONE_COLUMN_CSS = on_phone(
    ":host { height: auto !important; max-height: none !important; min-width: 0 !important;"
    " flex: none !important; }"
)
"""In a phone's one column, a layout as tall as what it holds (the page scrolls), not the
window's height shared among its parts, and no wider than the window."""
PHONE_WRAP_CSS = on_phone(":host { flex-wrap: wrap !important; }")
"""On a phone, a row's items on as many lines as they need."""
PAGE_CSS = """
body { font-family: 'DejaVu Sans', 'Liberation Sans', Arial, sans-serif; }
#header-items { margin-left: auto; flex-shrink: 0; }
#header { --pi-focus: #FFFFFF; }
:focus-visible { outline: 3px solid var(--pi-focus, #1A1A1A) !important; outline-offset: 2px; }
#header .app-header { min-width: 0; flex: 1 1 0; }
#header .app-header .title {
  display: block; white-space: nowrap; overflow: hidden; text-overflow: ellipsis; margin: 0;
}
""" + on_phone("""
#header { flex-wrap: wrap; }
#header .app-header .title { flex: 1 1 0; min-width: 0; }
#header-items { flex-basis: 100%; justify-content: flex-end; }
#content { position: relative; }
#sidebar.show, #sidebar.collapsing {
  position: absolute; top: 0; bottom: 0; left: 0; z-index: 1040;
  width: 100vw; max-width: 100vw !important; background: var(--bs-body-bg);
}
#main { overflow-y: auto; }
""")
"""The page's own CSS, outside the components (whose stylesheet is assets/dashboard.css,
dashboard/design.py): the font, the header's controls at its right end, the focus ring
(white on the header's blue) and, in a window narrower than PHONE_WIDTH, the side bar a
drawer over the main area."""
FOLD_ON_PHONE_JS = f"""
document.addEventListener('DOMContentLoaded', () => {{
  const bar = document.getElementById('sidebar'), toggle = document.getElementById('sidebar-toggle')
  if (bar && toggle && window.matchMedia('(max-width: {PHONE_WIDTH}px)').matches) {{
    bar.classList.remove('show')
    toggle.setAttribute('aria-expanded', 'false')
  }}
}})
"""
"""Folds the side bar away before the page shows in a narrow window: the ☰ opens it."""


def js_files() -> dict[str, str]:
    """`pn.extension(js_files=...)` entry of FOLD_ON_PHONE_JS (a data URL)."""
    encoded = base64.b64encode(FOLD_ON_PHONE_JS.encode()).decode()
    return {"pedimpact-phone-fold": f"data:text/javascript;base64,{encoded}"}


ABOUT_HTML = (ASSETS / "about.html").read_text(encoding="utf-8")
"""The About panel: the model in words and equations, plain HTML (rendered offline)."""

PRESENTING_KEY = "present"
"""The link's key of presenting mode (`?present=true`; dashboard/links.py reads the others)."""


def presenting_link(query: str) -> bool:
    """Whether a page's link asks for presenting mode, read before the dashboard is built so
    that the page's sidebar is folded from its first view (dashboard/links.py checks the key
    with the others and says if its value cannot be used)."""
    return (PRESENTING_KEY, "true") in parse_qsl(query.lstrip("?"))


def page_script(model, attribute: str, code: str) -> pn.pane.Bokeh:
    """A hidden Bokeh widget `model` in a pane, the JavaScript `code` run in the browser
    whenever its `attribute` changes (`cb_obj` is the widget). Bokeh's `js_on_change`, not
    Panel's `jscallback`: one Panel jscallback in a process has Panel look through every
    Bokeh model of a layout each time its contents change, for links to set up (a sixth of
    a new session's build)."""
    model.js_on_change(attribute, CustomJS(code=code))
    return pn.pane.Bokeh(model)


class AccessibleTemplate(pn.template.BootstrapTemplate):
    """Panel's Bootstrap template with the landmarks of dashboard/page.html: one `main`, one
    `h1` (the title), the sidebar a region named "Controls", the About box a named dialog.
    Its template file is set as Panel's own templates set theirs, by the class's `_template`
    (docs/architecture.md); without internals the page keeps Panel's own."""

    _template = Path(__file__).with_name("page.html")


PAGE_TEMPLATE = AccessibleTemplate if allowed("template") else pn.template.BootstrapTemplate


BUILDER = ThreadPoolExecutor(max_workers=1, thread_name_prefix="pedimpact-page")
"""Builds new sessions' dashboards one at a time, off the server's event loop, which keeps
serving files and the other sessions' updates meanwhile."""

BUILD_FAILED = (
    "The dashboard could not be built (the server's log says why). Reload the page to try again."
)
LIVE_SESSIONS: set[str] = set()
"""Ids of the sessions of this server process whose page is still held."""


@dataclass
class PendingView:
    """When a session's page was asked for and when it was sent (time.monotonic(), s): put
    in, the browser free to ask for its document; None before."""

    asked: float
    sent: float | None = None


FIRST_VIEW_PENDING: dict[str, PendingView] = {}
"""The sessions of this server process whose browser has not yet shown its page's first
view, by id."""
FIRST_VIEW_WAIT_S = 60.0
"""Longest time [s] a page's first view holds back the other pages' deferred parts: a browser
that never says it has shown the page (gone, or its scripts failed) holds them no longer."""
CONNECT_WAIT_S = 10.0
"""Longest time [s] after its page was sent that a session no browser has connected to holds
back the other pages' deferred parts: a client that fetches the page's HTML and runs none of
its scripts (a link preview, a crawler, a health check, a test's wait for the server) never
connects, and the server frees its session only after its unused-session lifetime."""
IDLE_WAIT_MS = 250
"""How long a page's deferred parts wait, each time, for the other pages' first views."""
PART_GAP_MS = 20
"""Least time [ms] the server's event loop is left to the sessions' messages after a deferred
part: as long as the part took, and at least this."""


def connected_sessions(doc) -> set[str]:
    """Ids of the sessions of `doc`'s server process that a browser is connected to (Bokeh's
    public ServerContext.sessions); none for a document outside a server."""
    context = getattr(doc, "session_context", None)
    if context is None or context.server_context is None:
        return set()
    return {session.id for session in context.server_context.sessions if session.connection_count}


def first_views_pending(connected: Collection[str] = ()) -> bool:
    """Whether a page of this process still waits for its first view, its deferred parts and
    every other page's held back meanwhile: for FIRST_VIEW_WAIT_S at most, and for
    CONNECT_WAIT_S after it was sent unless its id is in `connected`."""
    now = time.monotonic()
    for session, view in list(FIRST_VIEW_PENDING.items()):
        unconnected = view.sent is not None and session not in connected
        if now - view.asked > FIRST_VIEW_WAIT_S or (
            unconnected and now - view.sent > CONNECT_WAIT_S
        ):
            FIRST_VIEW_PENDING.pop(session, None)
    return bool(FIRST_VIEW_PENDING)


class FillQueue:
    """The pages of this server process whose deferred parts are still to be sent, first
    shown first, filled one part at a time for the whole process, each followed by a pause
    as long as it took (PART_GAP_MS at least): in the pause the event loop reads and answers
    every session's messages, each of which takes it a few turns (a message waiting only for
    the loop's next turn between two parts was answered after several parts). Parts of the
    front page are filled until none is left, while no page waits for its first view
    (`first_views_pending`)."""

    def __init__(self):
        self.pages: deque[SessionPage] = deque()
        self.scheduled: SessionPage | None = None
        """The page whose document holds the one fill callback of the process, or None."""

    def add(self, page: SessionPage) -> None:
        self.pages.append(page)
        if self.scheduled is None:
            self._schedule(0)

    def remove(self, page: SessionPage) -> None:
        """Forget `page` (its session is closing); the chain goes on with the next page."""
        with contextlib.suppress(ValueError):
            self.pages.remove(page)
        if self.scheduled is page:
            self.scheduled = None
            self._schedule(0)

    def _schedule(self, wait_ms: int) -> None:
        """The next fill, on the front page's document (run with it locked): at once on the
        loop's next tick, or after `wait_ms`."""
        if not self.pages:
            return
        page = self.scheduled = self.pages[0]
        fill = functools.partial(self._fill, page)
        if wait_ms:
            page._doc.add_timeout_callback(fill, wait_ms)
        else:
            page._doc.add_next_tick_callback(fill)

    def _fill(self, page: SessionPage) -> None:
        if self.scheduled is not page:  # its session closed meanwhile; the chain went on
            return
        self.scheduled = None
        if first_views_pending(connected_sessions(page._doc)):
            self._schedule(IDLE_WAIT_MS)
            return
        began = time.perf_counter()
        if page.closed or page.dashboard is None or not page.dashboard.deferred.fill_next():
            self.remove(page)
        took_ms = round(1000 * (time.perf_counter() - began))
        self._schedule(max(PART_GAP_MS, took_ms))


DEFERRED = FillQueue()
"""The one queue of deferred parts of this server process."""


def page_template(
    presenting: bool = False,
) -> tuple[AccessibleTemplate, pn.Column, pn.Column]:
    """The page's template with its About box, and its sidebar and main, both empty, as are
    the header's controls (`template.header[0]`); the sidebar folded away when `presenting`."""
    sidebar = pn.Column(sizing_mode="stretch_width")
    main = pn.Column(sizing_mode="stretch_both")
    template = PAGE_TEMPLATE(
        header=[pn.Row(margin=0)],
        collapsed_sidebar=presenting,
        design=PAGE_DESIGN,
        title="pedimpact: where, when and how hard the pedestrian's head strikes the car",
        sidebar=[sidebar],
        main=[main],
        modal=[pn.pane.HTML(ABOUT_HTML, sizing_mode="stretch_width")],
        sidebar_width=370,
        header_background="#0072B2",
        busy_indicator=None,
        raw_css=[PAGE_CSS],
        meta_viewport="width=device-width, initial-scale=1",
    )
    return template, sidebar, main


def new_dashboard(link: str):
    """A Dashboard with its own model, in the state of the page's link (on the builder thread,
    which also takes the ~0.1 s of importing the dashboard's modules off the first request)."""
    from .board import Dashboard

    return Dashboard(link=link)


def connected_marks() -> MutableMapping | None:
    """Panel's (private) `pn.state._connected`, the documents whose changes it applies at
    once rather than on a later tick; None if this Panel has no such map."""
    marks = getattr(pn.state, "_connected", None)
    return marks if isinstance(marks, MutableMapping) else None


@contextlib.contextmanager
def applied_at_once(doc, marks: MutableMapping):
    """Before the page has loaded, Panel defers each change of a shown component to a later
    callback, which could come after the browser's request for the document and is then
    lost. Marked connected, Panel applies the changes at once; the document the browser
    receives holds them all."""
    marks[doc] = True
    try:
        yield
    finally:
        marks.pop(doc, None)


_PAGE_GATE: list[asyncio.Lock] = []


def one_page_at_a_time() -> asyncio.Lock:
    """The process's lock on building a page and putting it in: a page is built whole
    before the next is started. Sharing the core, pages built side by side would all be
    ready late, near the last of them; one at a time, the first students get theirs first."""
    if not _PAGE_GATE:
        _PAGE_GATE.append(asyncio.Lock())  # made on the server's event loop, its first use
    return _PAGE_GATE[0]


FIXES_REPORT_JS = "cb_obj.value = (window.__pedimpactMissing || []).join('; ').slice(0, 300)"
"""Run in the browser once the page has loaded: the browser fixes it could not install
(dashboard/browser_fixes.js lists them), sent back for the server's log."""


class SessionPage:
    """The page of one server session: `template` is what the server sends first; `fill`
    puts the session's Dashboard in; `close` releases it when the session ends.

    Without framework internals (dashboard/internals.py), or on a Panel without
    `pn.state._connected`, the dashboard is built within the page's request instead, as a
    plain Panel app builds its page: slower to first show, never a blank page."""

    def __init__(self):
        self.dashboard = None
        self.closed = False
        self._doc = pn.state.curdoc
        context = self._doc.session_context
        self._id = context.id
        # the query as sent, read here: Panel's own Location parses it and raises on values
        # such as '²', so the page has none (app.py serves it with location=False)
        self._query = (context.request.query or "") if context.request else ""
        self.template, self.sidebar, self.main = page_template(presenting_link(self._query))
        self.fixes_report = TextInput(visible=False, name="pedimpact-fixes-report")
        self.fixes_report.on_change("value", self._fixes_missing)
        self.template.header.append(page_script(self.fixes_report, "placeholder", FIXES_REPORT_JS))
        LIVE_SESSIONS.add(self._id)
        FIRST_VIEW_PENDING[self._id] = PendingView(asked=time.monotonic())
        pn.state.on_session_destroyed(self.close)
        pn.state.onload(self.loaded)
        self._marks = connected_marks() if allowed("two_step") else None
        if allowed("two_step") and self._marks is None:
            not_installed("the two-step page", "this Panel has no pn.state._connected")
        if self._marks is None:
            self._put_in(self._built())
        else:
            self._doc.add_next_tick_callback(self.fill)  # run with the document locked

    def _built(self):
        """A new Dashboard for the page's link, or None (said in the server's log)."""
        try:
            return new_dashboard(self._query)
        except Exception:
            log.exception("pedimpact: the dashboard of a new session could not be built")
            return None

    def _build(self):
        # this session's document as the current one, not whichever document Bokeh's global
        # (not per-thread) current-document stack holds for the event loop at the time
        with set_curdoc(self._doc):
            return self._built()

    def _put_in(self, dashboard) -> None:
        if dashboard is None:
            self.main.objects = [pn.pane.Alert(BUILD_FAILED, alert_type="danger")]
        else:
            with self._doc.models.freeze():  # one walk over the new models
                dashboard.put_in(self.template, self.sidebar, self.main)
        self.dashboard = dashboard
        if self._id in FIRST_VIEW_PENDING:
            FIRST_VIEW_PENDING[self._id].sent = time.monotonic()

    async def fill(self) -> None:
        async with one_page_at_a_time():
            dashboard = await asyncio.get_running_loop().run_in_executor(BUILDER, self._build)
            if self.closed:  # the browser left while the dashboard was being built
                if dashboard is not None:
                    dashboard.release()
                return
            with (
                set_curdoc(self._doc),
                pn.io.hold(self._doc),
                applied_at_once(self._doc, self._marks),
            ):
                self._put_in(dashboard)

    def loaded(self) -> None:
        """The browser has shown the page: send the parts left out of its first view (while
        no other page waits for its first view), and ask it which browser fixes it could not
        install."""
        FIRST_VIEW_PENDING.pop(self._id, None)
        self.fixes_report.placeholder = "report"
        if self.dashboard is not None:
            self.dashboard.show_link()
            DEFERRED.add(self)

    def _fixes_missing(self, _attribute, _old, new) -> None:
        names = " ".join(str(new).split())[:300]  # one line, whatever a browser sends
        if names:
            not_installed(names, "a browser reported its BokehJS lacks them")

    def close(self, session_context) -> None:
        self.closed = True
        FIRST_VIEW_PENDING.pop(self._id, None)
        DEFERRED.remove(self)
        if self._id in LIVE_SESSIONS:
            LIVE_SESSIONS.discard(self._id)
            if self.dashboard is not None:
                self.dashboard.release()
                self.dashboard = None
            log.info("pedimpact: session closed, %d live sessions", len(LIVE_SESSIONS))
