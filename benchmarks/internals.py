"""What each framework internal gains (``python -m benchmarks internals``): the page served with
all of them, with none, and with each one off in turn (dashboard/internals.py's switch), each
measured in headless Chromium the same way, in turns, so that every set-up sees the same
machine; figures are set against the all-on page of the same round.

For each set-up: slider-to-redraw on the car-mass slider (benchmarks/browser.py's keyboard
steps), the first view (navigation start to the frame after the first plot holds data, on a
server that has already built one page), the bytes the first load brought (HTTP bodies and
the websocket's messages, until the page's deferred parts have come), and a two-second mouse
drag of the same slider: redraws a second and websocket messages each way.
"""

from __future__ import annotations

import contextlib
import statistics

from benchmarks import browser as b
from dashboard.internals import NAMES, SWITCH

ALL_ON, NONE = "all on", f"all off ({SWITCH}=1)"
SETUPS = {ALL_ON: {}, NONE: {SWITCH: "1"}, **{name: {SWITCH: name} for name in NAMES}}
"""Set-up name: the server's environment."""
SLIDER, WATCHED = "Car mass (kg)", ["curve", "marker", "body"]
PORTS = range(5126, 5130)
"""Ports lent to the servers in turn (a free one when these are taken)."""


def first_load(chrome, url: str) -> tuple:
    """A new page at `url` once its deferred parts have come, its first view [s] and the bytes
    its load brought; and the lists that then collect its websocket messages ([sent],
    [received])."""
    page = chrome.new_context(viewport=b.VIEWPORT, device_scale_factor=1).new_page()
    requests, sent, received = [], [], []

    def websocket(ws):
        ws.on("framesent", lambda payload: sent.append(size(payload)))
        ws.on("framereceived", lambda payload: received.append(size(payload)))

    page.on("requestfinished", requests.append)
    page.on("websocket", websocket)
    page.goto(url, timeout=60_000)
    page.wait_for_function(b.JS_READY, arg="curve", timeout=60_000)
    first_view = page.evaluate(
        "() => new Promise((r) => requestAnimationFrame(() => r(performance.now())))"
    )
    b.settle(page, "curve", b.DEFERRED)
    loaded = sum(r.sizes()["responseBodySize"] for r in requests if r.url.startswith("http"))
    return page, first_view / 1e3, loaded + sum(received), sent, received


def size(payload) -> int:
    return len(payload.encode()) if isinstance(payload, str) else len(payload)


def measure(chrome, url: str, steps: int) -> dict:
    """One set-up's figures on a fresh page of the server at `url`."""
    page, first_view, loaded, sent, received = first_load(chrome, url)
    latency = b.summary(b.slider_latency(page, SLIDER, WATCHED, steps))
    before = len(sent), len(received)
    rate = b.drag_rate(page, SLIDER, WATCHED)
    page.context.close()
    return {
        "median": latency["median"],
        "p95": latency["p95"],
        "first_view": first_view,
        "bytes": loaded,
        "drag": rate,
        "sent": len(sent) - before[0],
        "received": len(received) - before[1],
    }


def internals_benchmarks(steps: int, rounds: int) -> list[str]:
    """Markdown lines: each set-up's figures, medians over `rounds`, and their ratios to the
    all-on page's of the same round. The set-ups are served a few at a time, one per port
    of PORTS, each group with the all-on page beside it, measured in turns."""
    others = [name for name in SETUPS if name != ALL_ON]
    per_group = len(PORTS) - 1
    runs = {name: [] for name in SETUPS}  # (figures, the all-on page's of the same round)
    with b.chromium() as chrome:
        for group in (others[k : k + per_group] for k in range(0, len(others), per_group)):
            with contextlib.ExitStack() as stack:
                urls = {}
                for name, port in zip([ALL_ON, *group], PORTS, strict=False):
                    served = b.served("dashboard/app.py", env=SETUPS[name], port=port)
                    url, process, _ = stack.enter_context(served)
                    urls[name] = url
                    b.wait_for_http(url, process, timeout=120)  # one page built: imports done
                for _ in range(rounds):
                    base = measured(chrome, urls[ALL_ON], steps, ALL_ON)
                    runs[ALL_ON].append((base, base))
                    for name in group:
                        runs[name].append((measured(chrome, urls[name], steps, name), base))
    return table(runs, steps, rounds)


def measured(chrome, url: str, steps: int, name: str) -> dict:
    """`measure`, its figures also printed at once (a run cut short keeps what it measured)."""
    figures = measure(chrome, url, steps)
    print(f"internals: {name}: {figures}", flush=True)
    return figures


def ratio(runs: list[tuple[dict, dict]], key: str) -> float:
    """Median over the rounds of a set-up's `key` over the all-on page's in the same round."""
    return statistics.median(run[key] / base[key] for run, base in runs)


def table(runs: dict, steps: int, rounds: int) -> list[str]:
    lines = [
        "## Framework internals, each one off",
        "",
        "The page served with all its framework internals, with none, and with each one",
        f"turned off in turn by `{SWITCH}=<name>` (docs/architecture.md lists them),",
        "measured in turns in one headless Chromium (benchmarks/internals.py): slider to",
        f"redraw over {steps} keyboard steps of the car-mass slider; the first view, from",
        "navigation start to the frame after the first plot holds data; the bytes of the",
        "first load (HTTP bodies and websocket messages until the deferred parts are in); a",
        "2 s mouse drag of the same slider: redraws/s and websocket messages sent and",
        f"received. Served {len(PORTS)} at a time, each group with the all-on page beside it;",
        f"medians of {rounds} rounds (the all-on page's over every group's); in brackets, the",
        "ratio to the all-on page of the same round (median of the rounds' ratios). A ratio",
        "above 1 for times and bytes, below 1 for redraws/s, is what the internal gains.",
        "",
        "| internals | slider to redraw, median | p95 | first view | first load | "
        "drag | messages per drag (sent, received) |",
        "|---|---|---|---|---|---|---|",
    ]
    for name, pairs in runs.items():

        def mid(key, pairs=pairs):
            return statistics.median(run[key] for run, _ in pairs)

        def times(key, pairs=pairs):
            return f"({ratio(pairs, key):.2f}×)"

        label = name if name in (ALL_ON, NONE) else f"`{name}` off"
        lines.append(
            f"| {label} | {mid('median'):.0f} ms {times('median')} | "
            f"{mid('p95'):.0f} ms {times('p95')} | {mid('first_view'):.2f} s "
            f"{times('first_view')} | {mid('bytes') / 1e3:.0f} kB {times('bytes')} | "
            f"{mid('drag'):.1f} redraws/s {times('drag')} | "
            f"{mid('sent'):.0f}, {mid('received'):.0f} |"
        )
    lines += [
        "",
        "On a shared machine a ratio within about ±15 % of 1 is noise: a gain is shown by",
        "a ratio that stays off 1 in every round and in repeated runs.",
        "",
    ]
    return lines
