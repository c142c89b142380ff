"""Load and leak: many real browser sessions (Playwright contexts in one headless Chromium)
against one `panel serve` process.

Each session makes keyboard steps on the car-mass slider; latency is timed in the page as in
benchmarks/browser.py. Server memory is its resident set size from /proc. The leak test
opens and closes rounds of sessions with session cleanup configured and checks that live
sessions return to zero and memory settles.
"""

from __future__ import annotations

import asyncio
import re
import time
from pathlib import Path

from benchmarks.browser import JS_WATCH, VIEWPORT, served, wait_for_http
from tests.browser.chromium import LAUNCH_ARGS, find_chromium

CLEANUP = ["--check-unused-sessions", "500", "--unused-session-lifetime", "1000"]
READY = (
    "() => window.Bokeh && Bokeh.documents.some((d) => [...d._all_models.values()]"
    ".some((m) => m.name === 'curve' && m.data && Object.keys(m.data).length))"
)


def rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise RuntimeError("no VmRSS")


def live_sessions(log: Path) -> int | None:
    """The live-session count the dashboard last logged when a session closed."""
    found = re.findall(r"(\d+) live sessions", log.read_text(errors="replace"))
    return int(found[-1]) if found else None


async def open_session(browser, url: str, errors: list):
    """A loaded dashboard page in its own browser context (None if it failed)."""
    context = await browser.new_context(viewport=VIEWPORT)
    page = await context.new_page()
    page.on("pageerror", lambda error: errors.append(str(error)))
    try:
        await page.goto(url, timeout=180_000)
        await page.wait_for_function(READY, timeout=180_000)
        await page.evaluate(JS_WATCH, ["curve", "marker", "body"])
        return page
    except Exception as error:  # counted, not raised: the load test reports errors
        errors.append(f"{type(error).__name__}: {error}")
        await context.close()
        return None


async def use_session(page, changes: int, errors: list) -> list[float]:
    """`changes` keyboard steps on the car-mass slider; in-page latencies [ms]."""
    try:
        group = page.locator(".bk-input-group", has_text="Car mass (kg)").first
        handle = group.locator(".noUi-handle").first
        await handle.focus()
        for i in range(changes):
            count = await page.evaluate("() => window.__bench.results.length")
            await handle.press("ArrowRight" if i % 2 == 0 else "ArrowLeft")
            await page.wait_for_function(
                f"() => window.__bench.results.length > {count}", timeout=30_000
            )
        return await page.evaluate("() => window.__bench.results")
    except Exception as error:  # counted, not raised: the load test reports errors
        errors.append(f"{type(error).__name__}: {error}")
        return []
    finally:
        await page.context.close()


async def _run(url: str, pid: int, log: Path, sessions: int, changes: int, rounds: int):
    from playwright.async_api import async_playwright

    async with async_playwright() as playwright:
        browser = await playwright.chromium.launch(
            executable_path=find_chromium(), headless=True, args=LAUNCH_ARGS
        )
        idle = rss_mb(pid)
        errors: list[str] = []
        peak = idle
        latencies: list[float] = []
        round_memory = []
        for number in range(rounds):
            pages = await asyncio.gather(
                *(open_session(browser, url, errors) for _ in range(sessions))
            )
            pages = [page for page in pages if page is not None]
            open_mb = rss_mb(pid)
            sampler = asyncio.create_task(_sample_peak(pid))
            began = time.monotonic()
            results = await asyncio.gather(*(use_session(p, changes, errors) for p in pages))
            sampler.cancel()
            peak = max(peak, sampler_result(sampler))
            if number == 0:
                latencies = [x for r in results for x in r]
                duration = time.monotonic() - began
                first_open_mb = open_mb
            deadline = time.monotonic() + 30
            while time.monotonic() < deadline and live_sessions(log) not in (0,):
                await asyncio.sleep(0.5)
            await asyncio.sleep(1.0)
            round_memory.append(rss_mb(pid))
        await browser.close()
    return {
        "errors": errors,
        "latencies": latencies,
        "duration": duration,
        "idle_mb": idle,
        "open_mb": first_open_mb,
        "peak_mb": peak,
        "round_mb": round_memory,
        "live_after": live_sessions(log),
    }


_PEAKS: dict[int, float] = {}


async def _sample_peak(pid: int) -> None:
    task = asyncio.current_task()
    _PEAKS[id(task)] = 0.0
    while True:
        _PEAKS[id(task)] = max(_PEAKS[id(task)], rss_mb(pid))
        await asyncio.sleep(0.2)


def sampler_result(task) -> float:
    return _PEAKS.pop(id(task), 0.0)


def load_test(sessions: int = 50, changes: int = 20, rounds: int = 3) -> dict:
    """Run `rounds` rounds of `sessions` concurrent sessions; the first round is the load
    measurement, all rounds together the leak test."""
    with served("dashboard/app.py", *CLEANUP, "--log-level", "info") as (url, process, _):
        wait_for_http(url, process)
        log = Path(__file__).resolve().parent.parent / ".pytest_cache" / "bench-app.log"
        return asyncio.run(_run(url, process.pid, log, sessions, changes, rounds))
