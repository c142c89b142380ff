"""Browser fixtures: `panel serve` on 127.0.0.1 and a free port, headless Chromium."""

from __future__ import annotations

import contextlib
import os
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
VIEWPORT = {"width": 1366, "height": 768}
SERVER_LOG = (
    ROOT / ".pytest_cache" / f"panel-serve-{os.environ.get('PYTEST_XDIST_WORKER', 'main')}.log"
).resolve()
"""The output of the `server` fixture's `panel serve`: one per pytest-xdist worker, each of
which serves its own."""


def pytest_collection_modifyitems(items):
    for item in items:
        if "tests/browser" in str(item.fspath):
            item.add_marker(pytest.mark.slow)


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def static_file(url: str) -> str:
    """The address of BokehJS on the server of the page at `url`."""
    return url.rsplit("/", 1)[0] + "/static/js/bokeh.min.js"


@contextlib.contextmanager
def served(command: list[str], cwd: Path, log: Path, url: str, env: dict | None = None):
    """Runs a server command in `cwd` (with `env`, if given), its output in `log`, until its
    page at `url` answers; stops it on leaving."""
    log.parent.mkdir(parents=True, exist_ok=True)
    with open(log, "w") as output:
        process = subprocess.Popen(
            command, cwd=cwd, env=env, stdout=output, stderr=subprocess.STDOUT
        )
        deadline = time.monotonic() + 60
        while True:
            try:
                # a file of the server's, not the page: a page fetched by a client that runs
                # no script is a session no browser connects to (dashboard/page.py)
                urllib.request.urlopen(static_file(url), timeout=30).read()
                break
            except OSError:
                if process.poll() is not None or time.monotonic() > deadline:
                    process.kill()
                    pytest.fail(f"panel serve did not start; see {log}")
                time.sleep(0.3)  # polling the server until it answers
        try:
            yield process
        finally:
            process.terminate()
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.kill()


def wait_for_log(
    text: str, log: Path = SERVER_LOG, offset: int = 0, count: int = 1, timeout: float = 60.0
) -> str:
    """Until a server's `log` holds `text` `count` times past `offset` bytes; returns what it
    holds past there. The log is polled: the server writes it when it will."""
    deadline = time.monotonic() + timeout
    while True:
        with open(log, "rb") as output:
            output.seek(offset)
            logged = output.read().decode(errors="replace")
        if logged.count(text) >= count:
            return logged
        if time.monotonic() > deadline:
            pytest.fail(f"the server's log never said {text!r} {count} times:\n{logged[-2000:]}")
        time.sleep(0.05)


@pytest.fixture(scope="session")
def server():
    """The dashboard served as a user serves it (with its guard, dashboard/serve_guard.py);
    stopped after the tests."""
    port = free_port()
    command = [
        sys.executable, "-m", "panel", "serve", "dashboard/app.py",
        "--address", "127.0.0.1", "--port", str(port),
        "--allow-websocket-origin", f"127.0.0.1:{port}",
        "--auth-module", "dashboard/serve_guard.py",
    ]  # fmt: skip
    url = f"http://127.0.0.1:{port}/app"
    with served(command, ROOT, SERVER_LOG, url):
        yield url


class Page:
    """A loaded dashboard page, with what the tests record and read from it."""

    def __init__(self, page, base_url: str):
        self.page = page
        self.base_url = base_url
        self.console_errors: list[str] = []
        self.console_warnings: list[str] = []
        self.foreign_requests: list[str] = []
        self.sent: list[tuple[float, str]] = []
        """(time, text) of each WebSocket frame the page sends (binary frames as "")."""
        page.on("console", self._console)
        page.on("pageerror", lambda error: self.console_errors.append(str(error)))
        page.on("request", self._request)
        page.on("websocket", lambda ws: ws.on("framesent", self._frame_sent))

    def _console(self, message) -> None:
        if message.type == "error":
            self.console_errors.append(message.text)
        elif message.type == "warning":
            self.console_warnings.append(message.text)

    def _frame_sent(self, payload) -> None:
        self.sent.append((time.monotonic(), payload if isinstance(payload, str) else ""))

    def _request(self, request) -> None:
        own = self.base_url.split("/app")[0]
        ws_own = own.replace("http://", "ws://")
        if not request.url.startswith((own, ws_own, "data:", "blob:")):
            self.foreign_requests.append(request.url)

    def open(self, query: str = "") -> Page:
        self.page.goto(self.base_url + query)
        self.page.wait_for_function("() => window.Bokeh && Bokeh.documents.length > 0")
        self.wait_for_source("curve")
        # the parts sent after the first view (dashboard/deferred.py), one at a time: a test
        # starts once the browser has built them all (the What-drives-it tab comes last), so
        # that building them neither slows what it measures nor resizes the page under it
        self.page.wait_for_function(
            "() => window.__pedimpactModel('reconstruct-plots')"
            " && window.__pedimpactModel('tornado-figure')"
        )
        self.settle()
        return self

    def settle(self) -> None:
        """Until the browser has built the views of everything it has received and painted
        them: BokehJS says its document is idle, then two animation frames go by."""
        self.page.wait_for_function("() => Bokeh.documents.every((doc) => doc.is_idle)")
        self.page.evaluate(
            "() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))"
        )

    def settle_motion(self) -> None:
        """Until the page's CSS transitions (the sidebar's fold, the phone's drawer) have
        ended and the page is settled after them: settled first, so that a transition just
        asked for has begun, then none running (shadow roots included) and no Bootstrap
        collapse under way, then settled again."""
        self.settle()
        self.page.wait_for_function(JS_MOTION_ENDED)
        self.settle()

    def source(self, name: str) -> dict:
        """A ColumnDataSource's data as the browser holds it (NaN as None)."""
        return self.page.evaluate(JS_SOURCE, name)

    def wait_for_source(self, name: str, timeout: float = 10_000) -> None:
        self._install()
        self.page.wait_for_function(
            "(name) => { const d = window.__pedimpactSource(name); return d && d.length > 0 }",
            arg=name,
            timeout=timeout,
        )

    def wait_for_rows(self, name: str, column: str, timeout: float = 30_000) -> None:
        """Until `column` of source `name` holds rows (a source may have its columns, empty,
        from the start)."""
        self._install()
        self.page.wait_for_function(
            "([name, column]) => (window.__pedimpactColumn(name, column) || []).length > 0",
            arg=[name, column],
            timeout=timeout,
        )

    def _install(self) -> None:
        self.page.evaluate(JS_INSTALL)

    def wait_for_change(self, name: str, column: str, before, timeout: float = 10_000) -> None:
        """Wait until `column` of source `name` differs from `before` in the browser."""
        self._install()
        self.page.wait_for_function(
            "([name, column, before]) => JSON.stringify(window.__pedimpactColumn(name, column))"
            " !== JSON.stringify(before)",
            arg=[name, column, before],
            timeout=timeout,
        )

    def slider_value(self, label: str) -> float:
        """The value a slider shows in its title."""
        group = self.page.locator(".bk-input-group", has_text=label).first
        return float(group.locator(".bk-slider-value").first.inner_text().replace(",", ""))

    def slider_handle(self, label: str):
        group = self.page.locator(".bk-input-group", has_text=label).first
        return group.locator(".noUi-handle").first

    def press(self, label: str, key: str) -> None:
        """`key` on the slider's handle, once it is on the page: a key pressed on a handle
        still hidden (a folded sidebar the server has not yet unfolded) goes nowhere."""
        handle = self.slider_handle(label)
        handle.wait_for(state="visible")
        handle.focus()
        handle.press(key)

    def readout(self) -> str:
        return self.page.locator(".readout").first.inner_text()


JS_MOTION_ENDED = """() => !document.querySelector('.collapsing') && document.getAnimations()
    .every((motion) => !(motion instanceof CSSTransition) || motion.playState !== 'running')"""
"""No CSS transition running on the page and no Bootstrap collapse (the sidebar) under way."""

JS_INSTALL = """
() => {
  if (window.__pedimpactSource) return
  const find = (name) => {
    for (const doc of Bokeh.documents)
      for (const model of doc._all_models.values())
        if (model.name === name) return model
    return null
  }
  const plain = (v) => {
    if (v == null) return v
    if (ArrayBuffer.isView(v) || Array.isArray(v)) return Array.from(v, plain)
    if (typeof v === 'number' && Number.isNaN(v)) return null
    return v
  }
  window.__pedimpactModel = find
  window.__pedimpactColumn = (name, column) => {
    const m = find(name); if (!m) return null
    return plain(m.data[column])
  }
  window.__pedimpactSource = (name) => {
    const m = find(name); if (!m) return null
    return Object.keys(m.data).length ? Object.keys(m.data) : null
  }
}
"""
JS_SOURCE = """
(name) => {
  const out = {}
  const m = window.__pedimpactModel(name)
  for (const key of Object.keys(m.data)) out[key] = window.__pedimpactColumn(name, key)
  return out
}
"""


@pytest.fixture
def dashboard(browser, server):
    context = browser.new_context(viewport=VIEWPORT, device_scale_factor=1, accept_downloads=True)
    page = Page(context.new_page(), server)
    yield page
    context.close()


@pytest.fixture(scope="session")
def shared_page(browser, server):
    """shared_page(query, size): the page at `query` in a window of `size` (width, height),
    opened once per run, for the tests that only read it: they move no slider, press no
    button but a tab's or a download's, and change nothing another test reads. A test that
    acts on the page takes `dashboard` (a page of its own)."""
    opened: dict[tuple[str, tuple[int, int]], Page] = {}

    def shared(query: str = "", size: tuple[int, int] = (VIEWPORT["width"], VIEWPORT["height"])):
        if (query, size) not in opened:
            context = browser.new_context(viewport={"width": size[0], "height": size[1]})
            opened[query, size] = Page(context.new_page(), server).open(query)
        return opened[query, size]

    yield shared
    for page in opened.values():
        page.page.context.close()
