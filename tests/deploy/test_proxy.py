"""The class deployment (deploy/): `deploy/serve-class.sh` with two panel processes behind
nginx, driven by headless Chromium through the proxy.

Ports: nginx on 8180, the processes on 5201 and 5202. Skipped, with one line, where nginx is
not installed.
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import time
import urllib.request
from pathlib import Path

import pytest
from playwright.sync_api import expect

from benchmarks.classroom import Deployment

ROOT = Path(__file__).resolve().parents[2]
PORT = 8180
BACKEND_PORT = 5201
PROCS = 2
URL = f"http://127.0.0.1:{PORT}/app"
BANNER = "#pedimpact-connection-lost"
NGINX = shutil.which("nginx") or ("/usr/sbin/nginx" if os.path.exists("/usr/sbin/nginx") else None)

pytestmark = [
    pytest.mark.slow,
    pytest.mark.xdist_group("fixed-ports"),  # one pytest-xdist worker runs them, in turn
    pytest.mark.skipif(
        NGINX is None, reason="nginx is not installed (Debian: apt-get install nginx)"
    ),
]


def listening(port: int) -> bool:
    with socket.socket() as sock:
        return sock.connect_ex(("127.0.0.1", port)) == 0


def log_dir() -> Path:
    path = ROOT / ".pytest_cache"
    path.mkdir(exist_ok=True)
    return path


@pytest.fixture
def launcher():
    launcher = Deployment(PROCS, PORT, BACKEND_PORT, log_dir() / "serve-class.log")
    yield launcher
    launcher.stop()


def open_page(browser):
    """A new browser context (its own cookies) with the dashboard loaded through the proxy;
    (page, X-Upstream of the page, X-Upstream of its websocket's handshake)."""
    context = browser.new_context(viewport={"width": 1366, "height": 768})
    page = context.new_page()
    handshakes: list[dict] = []
    cdp = context.new_cdp_session(page)
    cdp.send("Network.enable")
    cdp.on(
        "Network.webSocketHandshakeResponseReceived",
        lambda event: handshakes.append(event["response"]["headers"]),
    )
    response = page.goto(URL)
    # a served page's document is made from what its websocket pulls: it is connected
    page.wait_for_function("() => window.Bokeh && Bokeh.documents.length > 0", timeout=60_000)
    deadline = time.monotonic() + 10
    while not handshakes and time.monotonic() < deadline:
        page.wait_for_timeout(100)
    websocket = {k.lower(): v for k, v in handshakes[0].items()} if handshakes else {}
    return page, response.headers["x-upstream"], websocket.get("x-upstream")


def test_page_and_its_websocket_reach_the_process_that_holds_its_session(launcher, browser):
    """The page's response and its websocket's handshake name the same process; stopping that
    process takes the page's connection (the page says so), stopping the other does not."""
    page, page_upstream, websocket_upstream = open_page(browser)
    assert page_upstream in {f"127.0.0.1:{BACKEND_PORT + i}" for i in range(PROCS)}
    assert websocket_upstream == page_upstream
    (other,) = {f"127.0.0.1:{BACKEND_PORT + i}" for i in range(PROCS)} - {page_upstream}
    os.kill(launcher.backend_pid(other), signal.SIGKILL)
    readout = page.locator(".readout table").first
    before = readout.inner_text()
    page.locator(".noUi-handle").first.press("ArrowRight")  # the impact speed, one step
    expect(readout).not_to_have_text(before, timeout=30_000)  # answered: still connected
    assert page.locator(BANNER).count() == 0, "the page lost a connection it did not hold"
    os.kill(launcher.backend_pid(page_upstream), signal.SIGKILL)
    page.locator(BANNER).wait_for(timeout=10_000)
    page.context.close()


def test_browsers_from_one_address_spread_over_the_processes(launcher, browser):
    """16 browser contexts from 127.0.0.1 reach both processes, and each stays on its own.

    The hash ring gives each process about half of the keys (measured 48 % / 52 % over 3000
    cookie-less requests), so all 16 on one process has probability about
    0.48**16 + 0.52**16 = 4e-5: a failure here means routing by address, not bad luck.
    """
    reached = []
    for _ in range(16):
        context = browser.new_context()
        page = context.new_page()
        first = page.goto(URL, wait_until="commit").headers["x-upstream"]
        cookies = {cookie["name"] for cookie in context.cookies()}
        assert "pedimpact_route" in cookies
        again = context.request.head(f"http://127.0.0.1:{PORT}/static/js/bokeh.min.js")
        assert again.headers["x-upstream"] == first, "a browser moved to another process"
        reached.append(first)
        context.close()
    assert set(reached) == {f"127.0.0.1:{BACKEND_PORT + i}" for i in range(PROCS)}, reached


def test_a_dead_backend_shows_the_message_and_a_reload_lands_on_a_live_process(launcher, browser):
    """Killing the process of one page: that page says "Connection lost: reload the page.",
    a page on the other process does not, and the reload gets a working page from the live
    process."""
    pages = [open_page(browser)]
    while len({upstream for _, upstream, _ in pages}) < PROCS and len(pages) < 12:
        pages.append(open_page(browser))
    by_upstream = {upstream: page for page, upstream, _ in pages}
    assert len(by_upstream) == PROCS, "12 pages all reached one process"
    dead, live = sorted(by_upstream)
    os.kill(launcher.backend_pid(dead), signal.SIGKILL)
    lost = by_upstream[dead]
    lost.locator(BANNER).wait_for(timeout=10_000)
    assert lost.locator(BANNER).inner_text().startswith("Connection lost: reload the page.")
    assert by_upstream[live].locator(BANNER).count() == 0
    with lost.expect_navigation() as navigation:
        lost.locator(BANNER).get_by_role("button", name="Reload").click()
    # nginx tried the dead process first, if the cookie's key maps to it, then the live one
    assert navigation.value.headers["x-upstream"].split(", ")[-1] == live
    lost.wait_for_function("() => window.Bokeh && Bokeh.documents.length > 0", timeout=60_000)
    assert lost.locator(BANNER).count() == 0
    for page in by_upstream.values():
        page.context.close()


def test_sigterm_of_the_launcher_leaves_no_process_behind():
    launcher = Deployment(PROCS, PORT, BACKEND_PORT, log_dir() / "serve-class-stop.log")
    urllib.request.urlopen(URL, timeout=60).read()  # a session open when it is stopped
    children = launcher.children()
    assert len(children) == PROCS + 1, children  # the panel processes and nginx
    assert launcher.stop() == 128 + signal.SIGTERM
    still_running = [pid for pid in children if Path(f"/proc/{pid}").exists()]
    assert still_running == []
    assert [port for port in (PORT, BACKEND_PORT, BACKEND_PORT + 1) if listening(port)] == []
    leftover = subprocess.run(["pgrep", "-f", "pedimpact-class"], capture_output=True, text=True)
    assert leftover.stdout == "", "an nginx of the launcher is still running"
    assert "serving the dashboard at" in launcher.log.read_text()
