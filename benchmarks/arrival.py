"""A class arriving at once: many sessions opened together, each timed from its arrival to a
working page.

Each student is a Bokeh-protocol client (benchmarks/protocol_client.py): it loads the page,
opens the websocket, pulls the document and then moves the slider once. Two times are taken
from its arrival: the document received, and the slider's first update answered (a working
page). The same class arrives at the bare Bokeh page (benchmarks/pages/bokeh_floor.py: one
slider, five plots) in the same run, the baseline of the ratio.
"""

from __future__ import annotations

import asyncio
import collections
import itertools
import statistics
import time

from benchmarks.protocol_client import ProtocolSession

STEP_TIMEOUT = 600.0
"""Seconds a student waits for its page, and then for its first update: the benchmark
measures how long they take, even on a loaded machine."""
DASHBOARD = ("dashboard/app.py", ["curve", "marker", "body"], "Car mass (kg)")
FLOOR = ("benchmarks/pages/bokeh_floor.py", [f"s{i}" for i in range(5)], "Impact speed (m/s)")
"""(app, watched sources, slider title) of the two pages."""


async def student(url: str, watched: list[str], slider: str, delay: float) -> dict:
    """One student arriving after `delay` seconds: the times [s] from arrival to the document
    and to the first update, the process that served it, or the error."""
    await asyncio.sleep(delay)
    arrived = time.monotonic()
    try:
        session = await ProtocolSession.open(url, watched, slider, STEP_TIMEOUT)
        document = time.monotonic() - arrived
        await session.step(1, STEP_TIMEOUT)
    except Exception as error:  # counted, not raised: the benchmark reports errors
        return {"arrived": arrived, "error": f"{type(error).__name__}: {error}"}
    return {
        "arrived": arrived,
        "document": document,
        "working": time.monotonic() - arrived,
        "upstream": session.upstream,
        "session": session,
    }


async def arrive(url: str, watched: list[str], slider: str, students: int, over: float) -> list:
    """`students` students arriving evenly over `over` seconds (0: all at once)."""
    return await asyncio.gather(
        *(student(url, watched, slider, over * i / students) for i in range(students))
    )


def close(results: list[dict]) -> None:
    for result in results:
        if "session" in result:
            result["session"].close()


def summary(results: list[dict]) -> dict:
    """Times [s] over the students that reached a working page: first, median and last of
    each; and the errors."""
    done = [r for r in results if "working" in r]
    out = {"students": len(results), "errors": [r["error"] for r in results if "error" in r]}
    for key in ("document", "working"):
        times = sorted(r[key] for r in done) or [float("nan")]
        out[key] = {"first": times[0], "median": statistics.median(times), "last": times[-1]}
    return out


def at_once(url: str, page: tuple, students: int) -> dict:
    """`students` arriving together at `url` serving `page` (DASHBOARD or FLOOR)."""
    _, watched, slider = page

    async def run():
        results = await arrive(url, watched, slider, students, 0.0)
        close(results)
        return summary(results)

    return asyncio.run(run())


BUILD_PHASES = ("template", "dashboard", "put in", "document", "deferred parts")
FIRST_VIEW_COSTS = {
    "walks over the models (Document.models recompute, Bokeh panes' look-ups)": (
        "bokeh/model/util.py",
        "collect_models",
    ),
    "serializing the document": ("bokeh/document/document.py", "to_json"),
    "of both and of the models' making: Bokeh property defaults read": (
        "bokeh/core/property/descriptors.py",
        "_get_default",
    ),
}
"""Where a first view's build goes: (file ending, function) whose cumulative time in one
profiled build is reported as a share of the first view's."""


def build_cost(
    repeats: int = 3, profile: str | None = None
) -> tuple[dict[str, float], dict[str, float], float, dict]:
    """Server time of one session's page, in this process [s], median of `repeats`: each
    phase of dashboard/page.py's build (the empty template sent first, the Dashboard made on
    the builder thread, put into the template, the document serialized for the browser's
    pull, the deferred parts filled after the first view), the same phases' CPU time (which
    a loaded machine distorts less), the bare Bokeh page's, made and serialized; and where
    the first view goes: the shares of FIRST_VIEW_COSTS and of the physics (model/) in one
    more first view run under cProfile, and the number of Bokeh models, renderers and
    sources of that view and its models by type (name, count; most first). With `profile`,
    its statistics are saved to that file."""
    import cProfile
    import pstats

    import panel as pn
    from bokeh.application import Application
    from bokeh.application.handlers import ScriptHandler
    from bokeh.document import Document
    from bokeh.models import ColumnDataSource, GlyphRenderer
    from panel.io.state import set_curdoc

    import dashboard.app  # noqa: F401  the extension and design, as the server has them
    from benchmarks.browser import ROOT
    from dashboard.board import Dashboard
    from dashboard.page import applied_at_once, connected_marks, page_template

    def ours(deferred: bool = True, made: list | None = None) -> tuple[list[float], list[float]]:
        doc, marks = Document(), connected_marks()
        times, cpu = [time.perf_counter()], [time.process_time()]

        def phase_done() -> None:
            times.append(time.perf_counter())
            cpu.append(time.process_time())

        with set_curdoc(doc):
            with doc.models.freeze():
                template, sidebar, main = page_template()
                template.server_doc(doc)
            phase_done()
            board = Dashboard(link="")
            phase_done()
            with pn.io.hold(doc), applied_at_once(doc, marks), doc.models.freeze():
                board.put_in(template, sidebar, main)
            phase_done()
            doc.to_json()
            phase_done()
            if made is not None:
                made.extend(doc.models)
            if deferred:
                with doc.models.freeze():
                    board.deferred.fill_all()
                phase_done()
        board.release()
        return [b - a for a, b in itertools.pairwise(times)], [
            b - a for a, b in itertools.pairwise(cpu)
        ]

    floor = Application(ScriptHandler(filename=str(ROOT / FLOOR[0])))

    def bare() -> float:
        began, doc = time.perf_counter(), Document()
        floor.initialize_document(doc)
        doc.to_json()
        return time.perf_counter() - began

    ours(), bare()  # imports and first-use caches
    runs = [ours() for _ in range(repeats)]
    profiler, models = cProfile.Profile(), []
    profiler.runcall(ours, deferred=False, made=models)
    stats = pstats.Stats(profiler)
    if profile is not None:
        stats.dump_stats(profile)
    total = sum(row[2] for row in stats.stats.values())  # every function's own time
    where = {
        name: sum(
            row[3]
            for (file, _, function), row in stats.stats.items()
            if file.endswith(ending) and function == wanted
        )
        / total
        for name, (ending, wanted) in FIRST_VIEW_COSTS.items()
    }
    physics = str(ROOT / "model")
    where["the physics (model/)"] = (
        sum(  # the calls into model/ from outside it, NumPy's work within included
            timing[3]
            for (file, _, _), row in stats.stats.items()
            if file.startswith(physics)
            for (caller, _, _), timing in row[4].items()
            if not caller.startswith(physics)
        )
        / total
    )
    where["models"] = len(models)
    where["renderers"] = sum(isinstance(model, GlyphRenderer) for model in models)
    where["sources"] = sum(isinstance(model, ColumnDataSource) for model in models)
    where["types"] = collections.Counter(type(model).__name__ for model in models).most_common()

    def medians(which: int) -> dict[str, float]:
        return {
            name: statistics.median(run[which][i] for run in runs)
            for i, name in enumerate(BUILD_PHASES)
        }

    return medians(0), medians(1), statistics.median(bare() for _ in range(repeats)), where
