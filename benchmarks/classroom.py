"""A class through the proxy: the deployment of deploy/ (nginx in front of one `panel serve`
process per core, started by deploy/serve-class.sh) on loopback, driven by many students.

The students are Bokeh-protocol clients (benchmarks/protocol_client.py) arriving evenly over
a span of time, each stepping the car-mass slider every few seconds once its page works, plus
a few real pages in headless Chromium that time slider-to-redraw in the page (the probe of
benchmarks/load.py). Each student's process is the one nginx names in the page's X-Upstream.
Then one backend is killed: its students must see the connection close (its browser pages
show the page's message), a reload must land on a live process, the other students must go
on being answered, and new students must reach the live processes only.
"""

from __future__ import annotations

import asyncio
import contextlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from benchmarks.arrival import arrive, close, student, summary
from benchmarks.browser import LOGS, ROOT
from benchmarks.chromium import LAUNCH_ARGS, find_chromium
from benchmarks.load import JS_PROBE, SLIDER, VIEWPORT, WATCHED, cpu_seconds, rss_mb

PORT = 8091
BACKEND_PORT = 5121
"""nginx's port and the first panel process's (the others follow)."""
STEP_EVERY = 3.0
"""Seconds between two slider steps of a student."""
STEP_TIMEOUT = 60.0
BANNER = "#pedimpact-connection-lost"
"""The page's connection-lost message (dashboard/connection_lost.js)."""
NEW_AFTER_KILL = 6
"""Students arriving after the kill, all to be served by the live processes."""


class Deployment:
    """deploy/serve-class.sh with `procs` processes, nginx on `port` and the processes from
    `backend_port` on, as an operator starts it, its output in `log` (for the benchmarks and
    tests/deploy alike); RuntimeError if it does not start."""

    def __init__(
        self,
        procs: int,
        port: int = PORT,
        backend_port: int = BACKEND_PORT,
        log: Path | None = None,
    ):
        self.procs, self.backend_port = procs, backend_port
        self.url = f"http://127.0.0.1:{port}/app"
        self.log = log or LOGS / f"bench-class-{port}.log"
        env = {
            **os.environ,
            "PROCS": str(procs),
            "PORT": str(port),
            "BACKEND_PORT": str(backend_port),
            "PANEL": str(Path(sys.executable).with_name("panel")),
            "PYTHONPATH": str(ROOT),
        }
        with open(self.log, "w") as output:
            self.process = subprocess.Popen(
                [str(ROOT / "deploy" / "serve-class.sh")],
                cwd=ROOT,
                env=env,
                stdout=output,
                stderr=subprocess.STDOUT,
            )
        deadline = time.monotonic() + 120
        while "serving the dashboard at" not in self.log.read_text():
            if self.process.poll() is not None or time.monotonic() > deadline:
                self.stop()
                raise RuntimeError(f"deploy/serve-class.sh did not start:\n{self.log.read_text()}")
            time.sleep(0.3)
        self.pids = {self.upstream(i): self.backend_pid(self.upstream(i)) for i in range(procs)}
        """pid of each panel process, by its upstream address ("127.0.0.1:port")."""

    def upstream(self, index: int) -> str:
        return f"127.0.0.1:{self.backend_port + index}"

    def children(self) -> dict[int, str]:
        """pid -> command line of every process the launcher started (its children)."""
        out = subprocess.run(
            ["ps", "-ww", "--ppid", str(self.process.pid), "-o", "pid=,args="],
            capture_output=True,
            text=True,
        ).stdout
        return {int(line.split(None, 1)[0]): line.split(None, 1)[1] for line in out.splitlines()}

    def backend_pid(self, upstream: str) -> int:
        """The pid of the panel process listening on `upstream` ("127.0.0.1:port")."""
        port = upstream.rsplit(":", 1)[1]
        (pid,) = [
            pid
            for pid, args in self.children().items()
            if "panel" in args and f"--port {port} " in args
        ]
        return pid

    def stop(self) -> int:
        """SIGTERM, as an operator or systemd stops it; its exit status."""
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
        try:
            return self.process.wait(timeout=40)
        except subprocess.TimeoutExpired:
            self.process.kill()
            raise


async def keep_stepping(session, stop: asyncio.Event, latencies: list, errors: list) -> None:
    """Step the student's slider every STEP_EVERY seconds until `stop` or its connection is
    lost; its latencies [ms] to `latencies`, its failed steps to `errors`."""
    direction = 1
    while not stop.is_set() and not session.lost.is_set():
        direction = -direction
        try:
            latencies.append(await session.step(direction, STEP_TIMEOUT))
        except Exception as error:  # counted, not raised: the benchmark reports errors
            if not session.lost.is_set():
                errors.append(f"step: {type(error).__name__}: {error}")
        with contextlib.suppress(asyncio.TimeoutError):
            await asyncio.wait_for(stop.wait(), STEP_EVERY)


async def open_probe(browser, url: str, errors: list[str]):
    """A real page through the proxy with the in-page timer installed; (page, its
    process) or None."""
    context = await browser.new_context(viewport=VIEWPORT, device_scale_factor=1)
    page = await context.new_page()
    try:
        response = await page.goto(url, timeout=120_000)
        await page.wait_for_function(
            "() => window.Bokeh && Bokeh.documents.some((d) => [...d._all_models.values()]"
            ".some((m) => m.name === 'curve' && m.data && Object.keys(m.data).length))",
            timeout=120_000,
        )
        await page.evaluate(JS_PROBE, WATCHED)
        group = page.locator(".bk-input-group", has_text=SLIDER).first
        await group.locator(".noUi-handle").first.focus()
        return page, response.headers["x-upstream"].split(", ")[-1]
    except Exception as error:  # counted, not raised
        errors.append(f"opening a page: {type(error).__name__}: {error}")
        await context.close()
        return None


async def probe_steps(probes: list, stop: asyncio.Event, errors: list[str]) -> None:
    """A keyboard step on each probe page in turn, every STEP_EVERY seconds, until `stop`."""
    i = 0
    while not stop.is_set():
        for page, _ in probes:
            try:
                done = await page.evaluate("() => window.__bench.results.length")
                await page.keyboard.press("ArrowRight" if i % 2 == 0 else "ArrowLeft")
                await page.wait_for_function(
                    f"() => window.__bench.results.length > {done}",
                    timeout=1000 * STEP_TIMEOUT,
                    polling=50,
                )
            except Exception as error:  # counted, not raised
                errors.append(f"probe step: {type(error).__name__}: {error}")
        i += 1
        with contextlib.suppress(asyncio.TimeoutError):
            await asyncio.wait_for(stop.wait(), STEP_EVERY)


async def run_class(deployment: Deployment, students: int, over: float, pages: int) -> dict:
    """The class: arrival, use, the kill and after; what was measured."""
    from playwright.async_api import async_playwright

    url, errors = deployment.url, []
    stop = asyncio.Event()
    logs: list[dict] = []
    steppers = []

    async def arrive(delay: float) -> dict:
        result = await student(url, WATCHED, SLIDER, delay)
        if "session" in result:
            log = {"latencies": [], "session": result["session"]}
            logs.append(log)
            steppers.append(
                asyncio.ensure_future(keep_stepping(log["session"], stop, log["latencies"], errors))
            )
        return result

    async with async_playwright() as playwright:
        browser = await playwright.chromium.launch(
            executable_path=find_chromium(), headless=True, args=LAUNCH_ARGS
        )
        cpu0 = {u: cpu_seconds(pid) for u, pid in deployment.pids.items()}
        began = time.monotonic()
        arriving = asyncio.gather(*(arrive(over * i / students) for i in range(students)))
        probes = []
        for _ in range(pages):  # during the arrival, one after the other
            opened = await open_probe(browser, url, errors)
            if opened is not None:
                probes.append(opened)
        arrived = await arriving
        probing = asyncio.Event()
        prober = asyncio.ensure_future(probe_steps(probes, probing, errors))
        await asyncio.sleep(4 * STEP_EVERY)  # everyone stepping
        probing.set()
        await prober
        used_s = time.monotonic() - began
        per_process = {
            u: {
                "sessions": sum(r.get("upstream") == u for r in arrived)
                + sum(p[1] == u for p in probes),
                "rss_mb": rss_mb(pid),
                "cpu": (cpu_seconds(pid) - cpu0[u]) / used_s,
            }
            for u, pid in deployment.pids.items()
        }
        latencies = [x for p, _ in probes for x in await p.evaluate("() => window.__bench.results")]
        client_latencies = [x for log in logs for x in log["latencies"]]
        before_kill = len(errors)
        # the failure: one backend killed, the others' students must not notice
        dead = deployment.upstream(0)
        at_kill = [len(log["latencies"]) for log in logs]
        killed_at = time.monotonic()
        os.kill(deployment.pids[dead], signal.SIGKILL)
        await asyncio.sleep(10)
        on_dead = [log["session"] for log in logs if log["session"].upstream == dead]
        on_live = [log for log in logs if log["session"].upstream != dead]
        banners = {True: 0, False: 0}  # on a page of the dead process, of a live one
        for page, upstream in probes:
            banners[upstream == dead] += await page.locator(BANNER).count()
        reload = None
        dead_pages = [page for page, upstream in probes if upstream == dead]
        if dead_pages:
            response = await dead_pages[0].reload(timeout=120_000)
            reload = response.headers["x-upstream"].split(", ")[-1]
        after = await asyncio.gather(
            *(student(url, WATCHED, SLIDER, 0.5 * i) for i in range(NEW_AFTER_KILL))
        )
        stop.set()
        await asyncio.gather(*steppers)
        for log in logs:
            log["session"].close()
        for result in after:
            if "session" in result:
                result["session"].close()
        await browser.close()
    return {
        "students": students,
        "over": over,
        "pages": len(probes),
        "arrival": summary(arrived),
        "per_process": per_process,
        "errors": errors[:before_kill],
        "errors_after_kill": errors[before_kill:],
        "latencies": latencies,
        "client_latencies": client_latencies,
        "dead": dead,
        "on_dead": len(on_dead),
        "lost": sum(session.lost.is_set() for session in on_dead),
        "lost_within": max(
            (s.lost_at - killed_at for s in on_dead if s.lost_at), default=float("nan")
        ),
        "live": len(on_live),
        "live_lost": sum(log["session"].lost.is_set() for log in on_live),
        "live_answered": sum(
            len(log["latencies"]) > n
            for log, n in zip(logs, at_kill, strict=True)
            if log["session"].upstream != dead
        ),
        "banners": banners,
        "dead_pages": len(dead_pages),
        "reload": reload,
        "after": [r.get("upstream") or r.get("error") for r in after],
    }


def class_test(students: int, over: float, pages: int, procs: int | None = None) -> dict:
    """Start the deployment with one process per core (or `procs`), run the class, stop."""
    deployment = Deployment(procs or os.cpu_count() or 1)
    try:
        return asyncio.run(run_class(deployment, students, over, pages))
    finally:
        deployment.stop()


def run_arrival(deployment: Deployment, students: int, over: float) -> dict:
    """`students` arriving evenly over `over` seconds through the proxy, each until its
    page works (benchmarks/arrival.py); their times."""

    async def run():
        results = await arrive(deployment.url, WATCHED, SLIDER, students, over)
        close(results)
        return summary(results)

    return asyncio.run(run())
