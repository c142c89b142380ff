"""Browser-side benchmarks: slider-to-redraw latency, drag update rate, animation frame rate,
and cold start, each measured in headless Chromium against a page served by `panel serve`.

Latency is timed in the page: from the keydown event to the first animation frame at which
every watched ColumnDataSource (found by name) holds new data, i.e. the frame that paints it.
"""

from __future__ import annotations

import contextlib
import os
import socket
import statistics
import subprocess
import sys
import time
import urllib.parse
import urllib.request
from pathlib import Path

from benchmarks.chromium import LAUNCH_ARGS, find_chromium

ROOT = Path(__file__).resolve().parent.parent
LOGS = Path(__file__).resolve().parent / "logs"
"""The benchmark servers' logs (a folder of the benchmarks' own, made when a run starts)."""
LOGS.mkdir(exist_ok=True)
VIEWPORT = {"width": 1366, "height": 768}

JS_SIGNATURE = """
  const serial = new WeakMap(); let next = 0
  const id = (o) => { if (!serial.has(o)) serial.set(o, next++); return serial.get(o) }
  const find = (name) => {
    const found = []
    for (const doc of Bokeh.documents)
      for (const m of doc._all_models.values()) if (m.name === name && m.data) found.push([doc, m])
    return found
  }
  const size = () => Bokeh.documents.reduce((n, doc) => n + doc._all_models.size, 0)
  const sources = {}, sizes = {}
  const signature = (name) => {
    const now = size()  // models added or removed (a page that re-creates its figures)
    if (sizes[name] !== now || sources[name].some(([d, m]) => d._all_models.get(m.id) !== m)) {
      sources[name] = find(name)
      sizes[name] = now
    }
    return sources[name].map(([, m]) => m.id + ':' + id(m.data)).join(',')
  }
"""
"""JavaScript: signature(name) changes whenever the data of the sources named `name` are
replaced (a new object), or such sources come or go: the test of an update having arrived. The
sources are searched for again only when the documents' models have changed, so that the check
at every frame costs the page next to nothing."""
JS_WATCH = (
    """
(names) => {"""
    + JS_SIGNATURE
    + """  const w = window.__bench = {results: [], pending: null, changes: 0, names}
  w.snapshot = () => Object.fromEntries(names.map((n) => [n, signature(n)]))
  w.last = w.snapshot()
  document.addEventListener('keydown', () => {
    w.pending = {t0: performance.now(), before: w.snapshot()}
  }, true)
  const tick = () => {
    const now = w.snapshot()
    if (names.some((n) => now[n] !== w.last[n])) { w.changes += 1; w.last = now }
    const p = w.pending
    if (p && names.every((n) => now[n] !== p.before[n])) {
      w.results.push(performance.now() - p.t0); w.pending = null
    }
    requestAnimationFrame(tick)
  }
  requestAnimationFrame(tick)
}
"""
)


JS_READY = (
    "(name) => window.Bokeh && Bokeh.documents.some((d) => [...d._all_models.values()]"
    ".some((m) => m.name === name && m.data && Object.keys(m.data).length))"
)
"""JavaScript: whether the page's source named `name` holds data (the page has loaded)."""


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


@contextlib.contextmanager
def served(app: str, *extra: str, env: dict[str, str] | None = None, port: int | None = None):
    """`panel serve app` on 127.0.0.1 and `port` (a free one if None), with `env` added to
    the environment; yields (url, process, started_at)."""
    port = port or free_port()
    name = Path(app).stem
    command = [
        sys.executable, "-m", "panel", "serve", app, "--address", "127.0.0.1",
        "--port", str(port), "--allow-websocket-origin", f"127.0.0.1:{port}",
        "--auth-module", "dashboard/serve_guard.py", *extra,
    ]  # fmt: skip
    setting = [f"{key}-{value}" for key, value in (env or {}).items()]
    log = open(LOGS / f"bench-{'-'.join([name, *setting])}.log", "w")  # noqa: SIM115
    started = time.monotonic()
    process = subprocess.Popen(
        command,
        cwd=ROOT,
        env={**os.environ, **env} if env else None,
        stdout=log,
        stderr=subprocess.STDOUT,
    )
    url = f"http://127.0.0.1:{port}/{name}"
    try:
        yield url, process, started
    finally:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
        log.close()


def wait_for_http(url: str, process, timeout: float = 60) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"server for {url} exited")
        try:
            urllib.request.urlopen(url, timeout=30).read()  # a first page can take seconds
            return
        except OSError:
            time.sleep(0.1)
    raise RuntimeError(f"{url} did not answer")


def wait_for_port(url: str, process, timeout: float = 60) -> None:
    """Until the server of `url` accepts connections, without requesting a page (a request
    would build a session and so warm the server before the timed first visit)."""
    parts = urllib.parse.urlsplit(url)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"server for {url} exited")
        try:
            socket.create_connection((parts.hostname, parts.port), timeout=1).close()
            return
        except OSError:
            time.sleep(0.02)
    raise RuntimeError(f"{url} did not listen")


@contextlib.contextmanager
def chromium():
    from playwright.sync_api import sync_playwright

    path = find_chromium()
    if path is None:
        raise SystemExit("no Chromium: run `python -m benchmarks.chromium --ensure`")
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=path, headless=True, args=LAUNCH_ARGS)
        try:
            yield browser
        finally:
            browser.close()


JS_SETTLED = """() => {
  const n = Bokeh.documents.reduce((sum, doc) => sum + doc._all_models.size, 0)
  const s = window.__settled ??= {n: -1, since: performance.now()}
  if (n !== s.n) { s.n = n; s.since = performance.now() }
  return performance.now() - s.since > 500
}"""
"""JavaScript: whether the page's models have not changed for 0.5 s (what a page sends after
its first view, dashboard/deferred.py, has arrived and been built)."""


DEFERRED = "reconstruct-plots"
"""A model of the parts of our page sent once its first view has loaded (dashboard/deferred.py):
a measurement on our page starts after they have come, as a user's first move would. (In a slow
hour they could take more than the half second `settle` waits for.)"""
JS_HAS_MODEL = (
    "(name) => window.Bokeh && Bokeh.documents.some((d) => [...d._all_models.values()]"
    ".some((m) => m.name === name))"
)


def open_page(browser, url: str, ready: str, loaded: str | None = None):
    """A new page at `url`, once its source `ready` holds data, its model `loaded` (if any)
    has come, and its models have settled."""
    page = browser.new_context(viewport=VIEWPORT, device_scale_factor=1).new_page()
    page.goto(url)
    settle(page, ready, loaded)
    return page


def settle(page, ready: str, loaded: str | None = None) -> None:
    page.wait_for_function(JS_READY, arg=ready, timeout=30_000)
    if loaded is not None:
        page.wait_for_function(JS_HAS_MODEL, arg=loaded, timeout=30_000)
    page.wait_for_function(JS_SETTLED, polling=100, timeout=30_000)


def slider_latency(page, label: str, watched: list[str], steps: int) -> list[float]:
    """Latencies [ms] of `steps` keyboard steps on the slider titled `label`."""
    page.evaluate(JS_WATCH, watched)
    handle = page.locator(".bk-input-group", has_text=label).first.locator(".noUi-handle").first
    handle.focus()
    for i in range(steps):
        count = page.evaluate("() => window.__bench.results.length")
        handle.press("ArrowRight" if (i // 10) % 2 == 0 else "ArrowLeft")
        page.wait_for_function(f"() => window.__bench.results.length > {count}", timeout=10_000)
        page.wait_for_timeout(40)
    return page.evaluate("() => window.__bench.results")


def drag_rate(page, label: str, watched: list[str], seconds: float = 2.0) -> float:
    """Distinct redraws per second while the slider handle is dragged with the mouse."""
    page.evaluate(JS_WATCH, watched)
    handle = page.locator(".bk-input-group", has_text=label).first.locator(".noUi-handle").first
    box = handle.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    moves = int(seconds * 50)
    start = page.evaluate("() => window.__bench.changes")
    began = time.monotonic()
    for i in range(moves):
        page.mouse.move(x + (i % 40 - 20) * 2.0, y)
        page.wait_for_timeout(1000 * seconds / moves)
    elapsed = time.monotonic() - began
    page.mouse.up()
    return (page.evaluate("() => window.__bench.changes") - start) / elapsed


def summary(samples: list[float]) -> dict:
    ordered = sorted(samples)
    p95 = ordered[min(len(ordered) - 1, round(0.95 * (len(ordered) - 1)))]
    return {"median": statistics.median(samples), "p95": p95, "n": len(samples)}


def dashboard_latency(browser, url: str, steps: int) -> dict:
    """Per slider: latency summary on our dashboard."""
    cases = {
        "Impact speed (m/s)": ["marker", "body"],
        "Car mass (kg)": ["curve", "marker", "body"],
        "Bonnet angle (deg)": ["curve", "marker", "body"],
    }
    out = {}
    for label, watched in cases.items():
        page = open_page(browser, url, "curve", DEFERRED)
        out[label] = summary(slider_latency(page, label, watched, steps))
        page.context.close()
    return out


def animation_rate(browser, url: str) -> dict:
    """Frames painted per second while the animation plays, and messages sent meanwhile."""
    page = open_page(browser, url, "curve", DEFERRED)
    sent = []
    page.on("websocket", lambda ws: ws.on("framesent", lambda _: sent.append(time.monotonic())))
    page.reload()
    settle(page, "curve", DEFERRED)
    page.get_by_role("button", name="▶ Play").click()
    clicked = time.monotonic()
    page.wait_for_timeout(2300)
    painted = page.evaluate(
        "() => { for (const d of Bokeh.documents) for (const m of d._all_models.values())"
        " if (m.name === 'frames') return m.__pedimpact.painted }"
    )
    during = [t for t in sent if clicked + 0.05 < t < clicked + 1.95]
    page.context.close()
    return {"fps": painted / 2.0, "messages": len(during)}


def cold_start(browser, app: str, ready: str = "curve", env: dict | None = None) -> float:
    """Seconds from launching `panel serve` (with `env`) to the first rendered plot in the
    browser: the frame after the source named `ready` holds data."""
    with served(app, env=env) as (url, process, started):
        page = browser.new_context(viewport=VIEWPORT).new_page()
        wait_for_port(url, process)  # as a user would: open the page once the server listens
        page.goto(url, timeout=60_000)
        page.wait_for_function(JS_READY, arg=ready, timeout=60_000)
        page.evaluate("() => new Promise((r) => requestAnimationFrame(() => r()))")
        elapsed = time.monotonic() - started
        page.context.close()
    return elapsed
