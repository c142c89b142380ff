"""Run the benchmarks and write docs/performance.md: ``python -m benchmarks`` (all), or
``python -m benchmarks NAME`` with NAME one of model, penetration, drivers, browser, internals,
load, arrival, build, class, which rewrites only its section; ``--help`` prints this.
``--students N`` sets the class size of `arrival` and `class` (smaller on a loaded machine;
the scale used is written with the figures). ``--port P`` serves `arrival`'s pages from port P
on (the bare page, ours, the proxy, then one port per process) instead of ARRIVAL_PORTS, for a
machine where those are taken. ``--profile FILE`` saves the cProfile statistics of one more
session's build by `build` to FILE. ``--steps N`` and ``--rounds N`` set the slider steps and
rounds of `internals`."""

from __future__ import annotations

import os
import platform
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from benchmarks.baseline import FlightLoopSurface, first_contact_loop, sample_rows
from benchmarks.penetration import SWEEP_SPEED, SWEEP_VALUES
from dashboard.internals import SWITCH
from model import ImpactModel
from model.batch import solve_batch
from model.profile_io import load_profile
from model.reconstruct import reconstruct, speed_grid
from model.sensitivity import acting_inputs, current_value, sensitivity
from model.solution import solve_curves, solve_point
from model.statures import PROTOCOL_SPEED, STATURES, statures_table
from model.uncertainty import BAND_SPEEDS, bands, sample_inputs, sample_outputs

RESULTS = Path(__file__).resolve().parent.parent / "docs" / "performance.md"


def median_time(function, repeats: int, warmup: int = 3) -> float:
    """Median wall time of one call [s]."""
    for _ in range(warmup):
        function()
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        samples.append(time.perf_counter() - start)
    return statistics.median(samples)


def ms(seconds: float) -> str:
    return f"{seconds * 1e3:.3f} ms"


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return (
        f"{cpu}, {os.cpu_count()} cores; Python {platform.python_version()}, "
        f"numpy {np.__version__}; {platform.system()} {platform.release()}"
    )


def model_benchmarks() -> list[tuple[str, float, float, str]]:
    """(what, ours [s], baseline [s], target) rows. The baselines do the same work with the
    per-speed root-finding loop in place of the θ sweep."""
    model = ImpactModel()
    speeds = np.linspace(2.0, 25.0, 500)
    assert np.allclose(
        model.curves(speeds).C_h,
        solve_curves(model.collision(), speeds, first_contact_loop).C_h,
        rtol=1e-10,
        equal_nan=True,
    ), "the baseline must compute the same thing"
    curves = median_time(lambda: model.curves(speeds), repeats=300)
    curves_loop = median_time(
        lambda: solve_curves(model.collision(), speeds, first_contact_loop), repeats=15, warmup=1
    )
    solve = median_time(lambda: model.solve(10.0), repeats=1000)
    solve_loop = median_time(
        lambda: solve_point(model.collision(), 10.0, first_contact_loop), repeats=1000
    )
    batch, batch_loop = batch_benchmark()
    return [
        ("`curves()` over 500 speeds", curves, curves_loop, "≤ 2 ms, ≥ 20× the loop"),
        ("`solve()` at one speed", solve, solve_loop, "≤ 0.5 ms"),
        (f"`solve_batch()`, {BATCH:,} parameter sets", batch, batch_loop, "≥ 1,000,000 sets/s"),
        *profile_benchmarks(),
        *monte_carlo_benchmarks(),
    ]


PROFILE = "saloon_1980s"
LOOP_SPEEDS = 20
"""Speeds of the integrated-flight baseline (every 25th of the 500), scaled to 500."""


def profile_benchmarks() -> list[tuple[str, float, float, str]]:
    """`curves()` on a shipped car profile, centre and surface contact, against a Python loop
    of integrated flights (solve_ivp with the brute-force event of model.simulate), timed on
    LOOP_SPEEDS speeds and scaled to 500."""
    speeds = np.linspace(2.0, 25.0, 500)
    few = speeds[:: speeds.size // LOOP_SPEEDS]
    rows = []
    for contact in ("centre", "surface"):
        model = ImpactModel(profile=load_profile(PROFILE), contact=contact)
        loop_surface = FlightLoopSurface(model.profile, contact)
        ours, theirs = model.curves(few), solve_curves(model.collision(), few, surface=loop_surface)
        assert np.array_equal(ours.status, theirs.status), "the baseline must agree"
        assert np.allclose(ours.theta, theirs.theta, rtol=1e-8, equal_nan=True), "… and here"
        curves = median_time(lambda model=model: model.curves(speeds), repeats=50)
        loop = median_time(
            lambda model=model, surface=loop_surface: solve_curves(
                model.collision(), few, surface=surface
            ),
            repeats=3,
            warmup=0,
        )
        rows.append(
            (
                f"`curves()` over 500 speeds, `{PROFILE}` profile, contact `{contact}`",
                curves,
                loop * speeds.size / few.size,
                "< 50 ms",
            )
        )
    return rows


MC_SAMPLES, LOOP_SAMPLES = 100_000, 300
BAND_SAMPLES, CURVE_LOOP_SAMPLES = 2_000, 200


def monte_carlo_benchmarks() -> list[tuple[str, float, float, str]]:
    """model.uncertainty and model.reconstruct at their sizes, against a Python loop over
    the same sampled input sets (`ImpactModel(**row).solve()` or `.curves(speeds)`), timed
    on a few hundred sets and scaled."""
    many = sample_inputs(n=MC_SAMPLES)
    rows = sample_rows(many, LOOP_SAMPLES)
    at_10 = sample_outputs(values=[10.0], n=MC_SAMPLES)
    looped = np.array([ImpactModel(**row).solve(10.0).C_h for row in rows])
    assert np.allclose(looped, at_10["C_h"][:LOOP_SAMPLES, 0], rtol=1e-10, equal_nan=True)
    one_speed = median_time(
        lambda: sample_outputs(values=[10.0], n=MC_SAMPLES), repeats=7, warmup=1
    )
    one_speed_loop = median_time(
        lambda: [ImpactModel(**row).solve(10.0) for row in rows], repeats=3, warmup=1
    )
    rows = sample_rows(sample_inputs(n=BAND_SAMPLES), CURVE_LOOP_SAMPLES)
    band = median_time(lambda: bands(n=BAND_SAMPLES), repeats=7, warmup=1)
    band_loop = median_time(
        lambda: [ImpactModel(**row).curves(BAND_SPEEDS) for row in rows], repeats=3, warmup=1
    )
    grid = speed_grid()
    rebuild = median_time(lambda: reconstruct(wrap_distance=1.5), repeats=5, warmup=1)
    rebuild_loop = median_time(
        lambda: [ImpactModel(**row).curves(grid) for row in rows], repeats=3, warmup=1
    )
    scale = BAND_SAMPLES / CURVE_LOOP_SAMPLES
    return [
        (
            f"`sample_outputs()`, {MC_SAMPLES:,} samples at one speed",
            one_speed,
            one_speed_loop * MC_SAMPLES / LOOP_SAMPLES,
            "—",
        ),
        (
            f"`bands()`, {BAND_SPEEDS.size} speeds × {BAND_SAMPLES:,} samples",
            band,
            band_loop * scale,
            "—",
        ),
        (
            f"`reconstruct(wrap_distance=1.5)`, {BAND_SAMPLES:,} samples × {grid.size} speeds",
            rebuild,
            rebuild_loop * scale,
            "—",
        ),
    ]


BATCH = 100_000


def batch_benchmark() -> tuple[float, float]:
    """(batch time, per-point loop time for the same number of sets) [s]."""
    rng = np.random.default_rng(2026)
    inputs = {
        "pedestrian_height": rng.normal(1.70, 0.09, BATCH).clip(1.4, 2.1),
        "car_mass": rng.uniform(800, 2000, BATCH),
        "bonnet_height": rng.uniform(0.65, 0.85, BATCH),
        "bonnet_angle": rng.uniform(6, 16, BATCH),
        "braking": rng.uniform(0, 8, BATCH),
        "impact_speed": rng.uniform(3, 25, BATCH),
    }
    batch = median_time(lambda: solve_batch(**inputs), repeats=9, warmup=1)
    sample = 300
    rows = [{k: float(v[i]) for k, v in inputs.items()} for i in range(sample)]
    loop = median_time(lambda: [ImpactModel(**row).solve() for row in rows], repeats=3, warmup=1)
    return batch, loop * BATCH / sample


SWEEP_LOOP = 25
"""Values of the sweep's baseline loop (every 20th of the 500), scaled to 500."""


def drivers_benchmarks() -> list[tuple[str, float, float, str]]:
    """(what, ours [s], baseline [s], target) rows for sweeps, the ranked sensitivity and the
    statures table, on the secant line and on PROFILE. The baseline is a Python loop of
    `ImpactModel(**row).solve()` over the same input sets (the sweep's timed on SWEEP_LOOP of
    its values and scaled)."""
    rows = []
    few = SWEEP_VALUES[:: SWEEP_VALUES.size // SWEEP_LOOP]
    for car in (None, PROFILE):
        where = "secant line" if car is None else f"`{car}` profile"
        inputs = ImpactModel(impact_speed=SWEEP_SPEED, profile=car and load_profile(car)).inputs()
        model = ImpactModel(**inputs)

        def loop(values, inputs=inputs):
            return [ImpactModel(**{**inputs, "pedestrian_height": v}).solve().t_hc for v in values]

        swept = model.sweep("pedestrian_height", few).t_hc
        assert np.allclose(swept, loop(few), rtol=1e-9, equal_nan=True), "the baseline agrees"
        baseline = median_time(lambda: loop(few), 3, warmup=1) * SWEEP_VALUES.size / few.size
        rows.append(
            (
                f"`sweep()` over 500 pedestrian heights, {where}",
                median_time(lambda m=model: m.sweep("pedestrian_height", SWEEP_VALUES), 30),
                baseline,
                "≤ 5 ms" if car is None else "—",
            )
        )
        swept = {**inputs, "pedestrian_height": SWEEP_VALUES}  # the sweep's batch, less its
        rows.append(  # body_penetration: what the sweep costs besides that search
            (
                f"the same sweep without `body_penetration` (`solve_batch(False, …)`), {where}",
                median_time(lambda s=swept: solve_batch(False, **s), 30),
                baseline,
                "—",
            )
        )
        ranked = sensitivity(inputs, "t_hc")
        points = [  # the same input sets the ranking evaluates: each input's 4 values
            {**inputs, row.input: value}
            for row in ranked.rows
            for value in (row.low_value, row.high_value, *(current_value(model, row.input),) * 2)
        ]
        assert len(points) == 4 * len(acting_inputs(inputs))
        rows.append(
            (
                f"`sensitivity(…, 't_hc')`, {len(ranked.rows)} inputs, {where}",
                median_time(lambda i=inputs: sensitivity(i, "t_hc"), 15),
                median_time(lambda p=points: [ImpactModel(**x).solve() for x in p], 3, warmup=1),
                "≤ 100 ms" if car is None else "—",
            )
        )
        rows.append(
            (
                f"`statures_table()`, 4 statures at 40 km/h, {where}",
                median_time(lambda i=inputs: statures_table(i), 15),
                median_time(
                    lambda i=inputs: [
                        ImpactModel(**{**i, "pedestrian_height": h, "pedestrian_mass": m}).solve(
                            PROTOCOL_SPEED
                        )
                        for _, h, m in STATURES
                    ],
                    3,
                    warmup=1,
                ),
                "—",
            )
        )
    return rows


def drivers_tab_update() -> float:
    """Median server time [s] of one update of the What-drives-it tab (shown) after a car
    mass change on the secant line: the ranking, the statures table and the sources."""
    from dashboard.drivers import DriversTab

    model = ImpactModel()
    tab = DriversTab(model)
    tab.show(True)
    masses = iter(np.tile([1100.0, 1110.0], 1000))

    def update():
        model.car_mass = next(masses)
        tab.update()

    return median_time(update, 30)


REPEATS = 3
"""Drags and cold starts per browser run (the median is reported): one of each is noisy."""


OURS, PANEL_FLOOR, BOKEH_FLOOR = (
    "pedimpact",
    "same page in Panel",
    "bare Bokeh floor (1 slider, 5 plots)",
)
RECREATE = "baseline: re-creates its figures"
BARE = f"pedimpact without internals ({SWITCH}=1)"
"""Our page with none of its framework internals (dashboard/internals.py): what they gain."""


BARE_ENV = {SWITCH: "1"}


def browser_benchmarks(steps: int) -> list[str]:
    """Markdown lines: slider-to-redraw latency, drag rate, animation, cold start, each on our
    page and on the floor pages (the same measure, in the same run)."""
    from benchmarks import browser as b

    floor_watch = [f"s{i}" for i in range(5)]
    ours_app, ours_watch = "dashboard/app.py", ["curve", "marker", "body"]
    floors = {
        # page: (app, ready source, slider, watched sources)
        BOKEH_FLOOR: ("benchmarks/pages/bokeh_floor.py", "s0", "Impact speed (m/s)", floor_watch),
        PANEL_FLOOR: ("benchmarks/pages/panel_floor.py", "s0", "Impact speed (m/s)", floor_watch),
        RECREATE: ("benchmarks/pages/recreate.py", "curve", "Car mass (kg)", ["curve"]),
    }
    pages, drags = {}, {OURS: []}
    with b.chromium() as chrome:
        for name, (app, ready, label, watched) in floors.items():
            with b.served(app) as (url, process, _):
                b.wait_for_http(url, process)
                page = b.open_page(chrome, url, ready)
                pages[name] = b.summary(b.slider_latency(page, label, watched, steps))
                page.context.close()
                if name != RECREATE:
                    drags[name] = [
                        drag(b, chrome, url, ready, label, watched) for _ in range(REPEATS)
                    ]
        with b.served(ours_app) as (url, process, _):
            b.wait_for_http(url, process)
            ours = b.dashboard_latency(chrome, url, steps)
            drags[OURS] = [
                drag(b, chrome, url, "curve", "Car mass (kg)", ours_watch, b.DEFERRED)
                for _ in range(REPEATS)
            ]
            animation = b.animation_rate(chrome, url)
        with b.served(ours_app, env=BARE_ENV) as (url, process, _):
            b.wait_for_http(url, process)
            bare = b.dashboard_latency(chrome, url, steps)
            drags[BARE] = [
                drag(b, chrome, url, "curve", "Car mass (kg)", ours_watch, b.DEFERRED)
                for _ in range(REPEATS)
            ]
        colds = {OURS: [], BARE: [], PANEL_FLOOR: [], BOKEH_FLOOR: []}
        for _ in range(REPEATS):  # interleaved, so that each page sees the same machine
            colds[OURS].append(b.cold_start(chrome, ours_app))
            colds[BARE].append(b.cold_start(chrome, ours_app, env=BARE_ENV))
            for name in (PANEL_FLOOR, BOKEH_FLOOR):
                colds[name].append(b.cold_start(chrome, floors[name][0], ready=floors[name][1]))
    floor = pages[BOKEH_FLOOR]["median"]
    lines = [
        "## Slider to redraw, in the browser",
        "",
        f"Headless Chromium, {steps} keyboard steps per slider; from the keydown to the first",
        "animation frame at which every plot's and the animation's sources hold the new data.",
        "",
        "| page and slider | median | p95 | median / bare-Bokeh floor |",
        "|---|---|---|---|",
    ]
    rows = {
        **{f"{OURS}: {k}": v for k, v in ours.items()},
        **{f"{BARE}: {k}": v for k, v in bare.items()},
        **pages,
    }
    for name, stats in rows.items():
        lines.append(
            f"| {name} | {stats['median']:.0f} ms | {stats['p95']:.0f} ms | "
            f"{stats['median'] / floor:.2f}× |"
        )
    lines += [
        "",
        "Targets: median ≤ 80 ms, p95 ≤ 120 ms on each pedimpact slider.",
        "",
        "Mouse drag (redraws/s while the slider is dragged, car mass on ours) and cold start",
        "(`panel serve` launched to the first rendered plot, all pages served the same",
        f"way, started in turn): medians of {REPEATS}, single runs in brackets.",
        "",
        "| page | mouse drag | cold start |",
        "|---|---|---|",
    ]
    for name in (OURS, BARE, PANEL_FLOOR, BOKEH_FLOOR):
        rates, starts = drags[name], colds[name]
        lines.append(
            f"| {name} | {statistics.median(rates):.1f} redraws/s ({listed(rates, '')}) | "
            f"{statistics.median(starts):.1f} s ({listed(starts, ' s')}) |"
        )
    lines += [
        "",
        "Targets on ours: drag ≥ 10 redraws/s, cold start ≤ 3 s.",
        "",
        f"- Animation: {animation['fps']:.0f} frames painted/s during playback (target ≥ 50), "
        f"{animation['messages']} messages from the browser to the server meanwhile (target 0).",
        "",
    ]
    return lines


def drag(b, chrome, url, ready: str, label: str, watched: list[str], loaded=None) -> float:
    """One mouse drag on a freshly opened page [redraws/s]."""
    page = b.open_page(chrome, url, ready, loaded)
    rate = b.drag_rate(page, label, watched)
    page.context.close()
    return rate


def listed(values: list[float], unit: str) -> str:
    return ", ".join(f"{v:.1f}{unit}" for v in values)


def load_benchmarks(sessions: int, changes: int) -> list[str]:
    """Markdown lines: latency, errors and server memory with `sessions` concurrent
    sessions, and the leak test (benchmarks/load.py)."""
    from benchmarks.browser import summary
    from benchmarks.load import OPENING, PAUSE, load_test

    result = load_test(sessions=sessions, changes=changes, rounds=3)
    probes = summary(result["latencies"]) if result["latencies"] else None
    clients = summary(result["client_latencies"]) if result["client_latencies"] else None
    opened = result["pages"] + result["clients"]
    per_session = (result["open_mb"] - result["idle_mb"]) / max(opened, 1)
    first, last = result["round_mb"][0], result["round_mb"][-1]
    lines = [
        "## Load: one `panel serve` process",
        "",
        f"{sessions} concurrent sessions on one server, on the same 2 cores as their clients:",
        f"{result['pages']} real pages in one headless Chromium (the probes) and the others",
        "Bokeh-protocol clients (benchmarks/protocol_client.py: they connect as the page's",
        f"JavaScript does and receive every update, but draw nothing), opened {OPENING} at a time",
        "and kept open. While every client steps the car-mass slider, each step waiting for its",
        f"update and then {PAUSE:g} s, the probes make {changes} steps each, one page after the",
        "other, timed in the page from the keydown to the first frame holding the new data.",
        "Three rounds of this; latencies over all three, sessions and memory of the first.",
        "",
        f"- Sessions open: {opened} of {sessions} ({result['pages']} pages, "
        f"{result['clients']} clients; the server had {result['server_live']} live), "
        f"opened in {result['open_s']:.0f} s",
        f"- Errors: {len(result['errors'])}"
        + (f" (first: {result['errors'][0][:120]})" if result["errors"] else ""),
        (
            f"- Slider to redraw under load, in the probe pages: median {probes['median']:.0f} ms, "
            f"p95 {probes['p95']:.0f} ms over {probes['n']} updates"
            if probes
            else "- Slider to redraw under load: no updates measured"
        ),
        (
            f"- Change to update, in the protocol clients: median {clients['median']:.0f} ms, "
            f"p95 {clients['p95']:.0f} ms over {clients['n']} updates; "
            f"{result['rate']:.0f} updates/s in all over {result['drive_s']:.0f} s, "
            f"server CPU {100 * result['server_cpu']:.0f} % of one core, whole machine "
            f"{100 * result['machine_busy']:.0f} % busy (clients and any other work included)"
            if clients
            else "- Change to update, in the protocol clients: no updates measured"
        ),
        f"- Server memory: {result['idle_mb']:.0f} MB idle, {result['open_mb']:.0f} MB with "
        f"{opened} sessions open: {per_session:.2f} MB per session; "
        f"peak {result['peak_mb']:.0f} MB",
        f"- Leak test, 3 rounds of {sessions} sessions opened, used and closed "
        "(`--check-unused-sessions 500 --unused-session-lifetime 1000`; sessions open per "
        f"round: {', '.join(map(str, result['round_open']))}): live sessions after: "
        f"{result['live_after']}; memory after each round, read once Panel's garbage "
        "collection 5 s after the last session has run: "
        + ", ".join(f"{mb:.0f} MB" for mb in result["round_mb"])
        + f" (round 3 is {100 * (last - first) / first:+.1f} % of round 1; target within 10 %)",
        "",
    ]
    return lines


def load_average() -> str:
    one, five, _ = os.getloadavg()
    return f"load average {one:.1f} (1 min), {five:.1f} (5 min) on {os.cpu_count()} cores"


def seconds(times: dict) -> str:
    first, median, last = times["first"], times["median"], times["last"]
    return f"first {first:.1f} s, median {median:.1f} s, last {last:.1f} s"


TWO_STEP_OFF = "ours, two-step page off"
ARRIVAL_PORTS = (5117, 5118, 8092, 5123)
"""Ports of the arrival benchmark: the bare Bokeh page, ours, the proxy, its first process."""


def arrival_benchmarks(
    students: int, proxy_students: int, proxy_over: float, ports=ARRIVAL_PORTS
) -> list[str]:
    """Markdown lines: a class arriving at once on one process, against the bare Bokeh page
    in the same run; then arriving through the proxy (benchmarks/arrival.py)."""
    from benchmarks.arrival import DASHBOARD, FLOOR, at_once
    from benchmarks.browser import served, wait_for_http
    from benchmarks.classroom import Deployment, run_arrival

    rows, loads = {}, []
    floor_port, our_port, proxy_port, backend_port = ports
    pages = (
        (BOKEH_FLOOR, FLOOR, floor_port, None),
        (OURS, DASHBOARD, our_port, None),
        (TWO_STEP_OFF, DASHBOARD, our_port, {SWITCH: "two_step"}),
    )
    for name, page, port, env in pages:
        with served(page[0], port=port, env=env) as (url, process, _):
            wait_for_http(url, process)  # one session first: the server's imports are done
            rows[name] = at_once(url, page, students)
            loads.append(load_average())
    floor, ours = rows[BOKEH_FLOOR]["working"]["last"], rows[OURS]["working"]["last"]
    two_step_off = rows[TWO_STEP_OFF]["working"]["last"]

    def first(name: str) -> float:
        return rows[name]["working"]["first"]

    deployment = Deployment(os.cpu_count() or 1, port=proxy_port, backend_port=backend_port)
    try:
        for index in range(deployment.procs):  # each process's imports done, as before a class
            wait_for_http(f"http://{deployment.upstream(index)}/app", deployment.process)
        proxied = run_arrival(deployment, proxy_students, proxy_over)
    finally:
        deployment.stop()
    lines = [
        "## A class arriving at once",
        "",
        f"Scale: {students} students open the page together on one `panel serve` process, each a",
        "Bokeh-protocol client (benchmarks/arrival.py): it loads the page, pulls the document,",
        "sends what a browser sends once it has drawn the first view (the page's address, the",
        "browser's settings, each plot's size, then `document_ready`) and moves a slider once.",
        "Timed from its arrival to the document received and to the slider's first update",
        "answered (a working page); the same class on the bare Bokeh page (one slider, five",
        "plots) and on ours with the two-step page turned off (`PEDIMPACT_NO_INTERNALS=two_step`:",
        "each dashboard built within its page's request) in the same run.",
        "",
        "| page | errors | document received | working page |",
        "|---|---|---|---|",
    ]
    for name, row in rows.items():
        lines.append(
            f"| {name} | {len(row['errors'])} | {seconds(row['document'])} | "
            f"{seconds(row['working'])} |"
        )
    lines += [
        "",
        f"- Last working page: {ours / floor:.2f}× the bare Bokeh page's (target ≤ 1.5×); "
        f"machine: {'; then '.join(loads)}.",
        f"- The two-step page: the first working page {first(OURS):.1f} s with it, "
        f"{first(TWO_STEP_OFF):.1f} s without (without it every page waits for the last "
        f"dashboard's build); the last {ours:.1f} s with it, {two_step_off:.1f} s without "
        f"({two_step_off / ours:.1f}×).",
        f"- Through the proxy (deploy/, {deployment.procs} processes, each having served one "
        f"page first): {proxy_students} students arriving evenly over {proxy_over:g} s, errors "
        f"{len(proxied['errors'])}; working page {seconds(proxied['working'])} after each "
        f"one's arrival (target: all within 10 s); {load_average()}.",
        "",
    ]
    return lines


MODEL_TYPES_SHOWN = 16
"""How many of the first view's model types the build section names, most first."""


def build_benchmarks(profile: str | None = None) -> list[str]:
    """Markdown lines: one session's server time, phase by phase, against the bare Bokeh
    page's (benchmarks/arrival.py `build_cost`); with `profile`, the cProfile statistics of
    one more build saved there and their top entries printed."""
    from benchmarks.arrival import build_cost

    phases, cpu, bare, where = build_cost(profile=profile)
    first_view = sum(t for name, t in phases.items() if name != "deferred parts")
    first_cpu = sum(t for name, t in cpu.items() if name != "deferred parts")
    lines = [
        "## One session's build",
        "",
        "Server time of one session's page in one process, median of 3, phase by phase as",
        "dashboard/page.py builds it, and its CPU time (less distorted by a loaded machine);",
        "the bare Bokeh page (one slider, five plots) made and serialized in the same run. A",
        "class arriving at once waits on the first view, once per student and process; the",
        "deferred parts come after every first view of the process.",
        "",
        "| phase | time | CPU time | share of the first view |",
        "|---|---|---|---|",
    ]
    for name, t in phases.items():
        share = "after the first view" if name == "deferred parts" else f"{t / first_view:.0%}"
        lines.append(f"| {name} | {t * 1e3:.0f} ms | {cpu[name] * 1e3:.0f} ms | {share} |")
    lines += [
        "",
        f"- First view (all but the deferred parts): {first_view * 1e3:.0f} ms "
        f"({first_cpu * 1e3:.0f} ms of CPU), {first_view / bare:.1f}× the bare Bokeh page's "
        f"{bare * 1e3:.0f} ms; {load_average()}.",
        f"- Where the first view goes (one more first view under cProfile, shares of its "
        f"time): its document holds {where['models']} Bokeh models, {where['renderers']} "
        f"renderers and {where['sources']} data sources; "
        + "; ".join(
            f"{name} {share:.0%}"
            for name, share in where.items()
            if name not in ("models", "renderers", "sources", "types")
        )
        + ". Each walk and the serialization read every property of every model, and Bokeh "
        "works out each default it reads anew (validated each time): the cost goes with the "
        "number of models, not with what the page computes.",
        "- The first view's models by type: "
        + ", ".join(f"{name} {count}" for name, count in where["types"][:MODEL_TYPES_SHOWN])
        + f", {sum(count for _, count in where['types'][MODEL_TYPES_SHOWN:])} of "
        f"{len(where['types']) - MODEL_TYPES_SHOWN} other types. A glyph renderer is four "
        "models (renderer, view, filter, glyph) and a data source three (source, selection, "
        "selection policy); the renderers that draw nothing in a first view (pins, Monte "
        "Carlo bands, a profile's regions and hatching) are made when their data first come "
        "(dashboard/layers.py).",
        "",
    ]
    if profile is not None:
        import pstats

        print(f"profile of one build saved to {profile}; its top entries:")
        pstats.Stats(profile).sort_stats("cumulative").print_stats(30)
    return lines


def class_benchmarks(students: int, over: float, pages: int) -> list[str]:
    """Markdown lines: a class through the proxy, and one backend killed
    (benchmarks/classroom.py)."""
    from benchmarks.browser import summary
    from benchmarks.classroom import STEP_EVERY, class_test

    r = class_test(students, over, pages)
    sessions = {u: p["sessions"] for u, p in r["per_process"].items()}
    even = sum(sessions.values()) / len(sessions)
    spread = max(abs(n - even) / even for n in sessions.values()) if even else float("nan")
    probes = summary(r["latencies"]) if r["latencies"] else None
    clients = summary(r["client_latencies"]) if r["client_latencies"] else None
    banners = r["banners"]
    lines = [
        "## A class through the proxy",
        "",
        f"The deployment of deploy/ on loopback (nginx, {len(sessions)} `panel serve`",
        f"processes, one per core), {students} students arriving evenly over {over:g} s",
        "(benchmarks/classroom.py): Bokeh-protocol clients, each stepping the car-mass slider",
        f"every {STEP_EVERY:g} s once its page works, and {r['pages']} real pages in headless",
        "Chromium timing slider-to-redraw (keydown to the frame holding the new data).",
        f"Scale: {students} students{' (the issue asks for 300)' if students < 300 else ''}; "
        f"{load_average()} at the end.",
        "",
        "| process | sessions | memory (RSS) | CPU, arrival and use |",
        "|---|---|---|---|",
    ]
    for upstream, p in r["per_process"].items():
        lines.append(
            f"| {upstream} | {p['sessions']} | {p['rss_mb']:.0f} MB | "
            f"{100 * p['cpu']:.0f} % of a core |"
        )
    lines += [
        "",
        f"- Spread: the fullest or emptiest process is {100 * spread:.0f} % off an even share "
        "(target within 20 %).",
        f"- Errors: {len(r['errors'])}"
        + (f" (first: {r['errors'][0][:120]})" if r["errors"] else "")
        + f"; working page {seconds(r['arrival']['working'])} after arrival.",
        (
            f"- Slider to redraw in the real pages: median {probes['median']:.0f} ms, "
            f"p95 {probes['p95']:.0f} ms over {probes['n']} steps"
            if probes
            else "- Slider to redraw in the real pages: no step measured"
        ),
        (
            f"- Change to update in the protocol clients: median {clients['median']:.0f} ms, "
            f"p95 {clients['p95']:.0f} ms over {clients['n']} steps"
            if clients
            else "- Change to update in the protocol clients: no step measured"
        ),
        f"- One process killed ({r['dead']}, SIGKILL): {r['lost']} of its {r['on_dead']} "
        f"students saw their connection closed (the last {r['lost_within']:.1f} s after); "
        f"the message shown on {banners[True]} of its {r['dead_pages']} real pages and on "
        f"{banners[False]} of the live processes' {r['pages'] - r['dead_pages']}; "
        f"a reload landed on {r['reload'] or 'no page to reload'}. On the live processes: "
        f"{r['live_lost']} of {r['live']} students lost their connection, "
        f"{r['live_answered']} were answered after the kill; errors after the kill "
        f"{len(r['errors_after_kill'])}. New students after the kill went to: "
        + ", ".join(sorted(set(map(str, r["after"]))))
        + f" ({len(r['after'])} students).",
        "",
    ]
    return lines


def flag(name: str, default: float) -> float:
    """The value of `--name VALUE` on the command line, or `default`."""
    if f"--{name}" in sys.argv:
        return type(default)(sys.argv[sys.argv.index(f"--{name}") + 1])
    return default


SECTIONS = (
    "model",
    "penetration",
    "drivers",
    "browser",
    "internals",
    "load",
    "arrival",
    "build",
    "class",
)
"""The benchmarks that `python -m benchmarks NAME` runs alone, each rewriting its own section."""


def main() -> None:
    if {"-h", "--help"} & set(sys.argv[1:]):
        print(__doc__)
        return
    what = sys.argv[1] if len(sys.argv) > 1 and not sys.argv[1].startswith("--") else "all"
    if what not in ("all", *SECTIONS):
        sys.exit(f"no benchmark {what!r}: the names are {', '.join(SECTIONS)} (or none, for all)")
    lines = [
        "# Performance",
        "",
        "Written by `make bench` (benchmarks/): the one place for measured figures, which "
        "other pages link to. Each figure is set against a baseline measured in the same run, "
        "since a shared machine's speed varies from day to day. "
        f"Machine: {machine()}. Run on {time.strftime('%Y-%m-%d')}.",
        "",
    ]
    if what in ("all", "model"):
        rows = model_benchmarks()
        lines += [
            "## Model",
            "",
            "Baselines, measured in the same run (benchmarks/baseline.py): for curves and",
            "solve, the same calls with a plain Python loop over speeds, each a θ scan plus one",
            "scipy `brentq`; for the batch, a Python loop of `ImpactModel(**row).solve()`",
            "(timed on 300 rows and scaled). With a car profile: the same `solve_curves` with",
            "the first contact found per speed in a Python loop by `solve_ivp` and the",
            "brute-force distance event of `model.simulate.simulate_flight` (timed on",
            f"{LOOP_SPEEDS} of the 500 speeds and scaled). Monte Carlo: a Python loop over the",
            "same sampled input sets, `ImpactModel(**row).solve(10)` for one speed (timed on",
            f"{LOOP_SAMPLES} sets) and `ImpactModel(**row).curves(speeds)` for bands and",
            f"reconstruction (timed on {CURVE_LOOP_SAMPLES} sets; quantiles not included), scaled.",
            "Times are medians.",
            "",
            "| what | pedimpact | baseline loop | speed-up | target |",
            "|---|---|---|---|---|",
        ]
        for name, ours, base, target in rows:
            lines.append(f"| {name} | {ms(ours)} | {ms(base)} | {base / ours:.1f}× | {target} |")
        lines.append("")
        print("\n".join(lines), flush=True)
    if what in ("all", "penetration"):
        from benchmarks.penetration import penetration_benchmarks

        lines += penetration_benchmarks()
        print("\n".join(lines), flush=True)
    if what in ("all", "drivers"):
        lines += [
            "## What drives it: sweeps, sensitivity, statures",
            "",
            "Baseline, measured in the same run: a Python loop of `ImpactModel(**row).solve()`",
            f"over the same input sets (for the sweep, timed on {SWEEP_LOOP} of the 500 values",
            "and scaled; for the sensitivity, each acting input at its span's two ends and its",
            f"two difference points). At {SWEEP_SPEED:g} m/s. Times are medians of the wall time",
            "(the penetration section times the same sweep in CPU time).",
            "",
            "| what | pedimpact | baseline loop | speed-up | target |",
            "|---|---|---|---|---|",
        ]
        for name, ours, base, target in drivers_benchmarks():
            lines.append(f"| {name} | {ms(ours)} | {ms(base)} | {base / ours:.1f}× | {target} |")
        lines += [
            "",
            "- The dashboard's What-drives-it tab, shown, on the secant line: "
            f"{ms(drivers_tab_update())} of server time per input change (the ranking of C_h, "
            "the statures table, the sources updated; target ≤ 100 ms).",
            "",
        ]
        print("\n".join(lines), flush=True)
    if what in ("all", "browser"):
        lines += browser_benchmarks(steps=50)
        print("\n".join(lines[-14:]), flush=True)
    if what in ("all", "internals"):
        from benchmarks.internals import internals_benchmarks

        section = internals_benchmarks(int(flag("steps", 20)), int(flag("rounds", 2)))
        lines += [*section[:-1], f"Machine: {load_average()} at the end of the run.", ""]
        print("\n".join(lines[-16:]), flush=True)
    if what in ("all", "load"):
        lines += load_benchmarks(sessions=50, changes=20)
    if what in ("all", "arrival"):
        students = int(flag("students", 30))  # on one process; twice as many through the proxy
        first = int(flag("port", 0))
        ports = tuple(range(first, first + 4)) if first else ARRIVAL_PORTS
        lines += arrival_benchmarks(students, 2 * students, 10.0, ports)
        print("\n".join(lines[-14:]), flush=True)
    if what in ("all", "build"):
        profile = sys.argv[sys.argv.index("--profile") + 1] if "--profile" in sys.argv else None
        lines += build_benchmarks(profile)
    if what in ("all", "class"):
        lines += class_benchmarks(int(flag("students", 300)), flag("over", 60.0), 3)
    text = "\n".join(lines) + "\n"
    if what == "all":
        RESULTS.write_text(text)
    else:  # only its section: keep the other figures
        section = lines[4:]  # from its "## " heading
        section[2:2] = [
            f"Measured by `python -m benchmarks {what}` on {time.strftime('%Y-%m-%d')}.",
            "",
        ]
        old = RESULTS.read_text() if RESULTS.exists() else "\n".join(lines[:4]) + "\n"
        RESULTS.write_text(replace_section(old, section))
    print(text)


def replace_section(text: str, section: list[str]) -> str:
    """Markdown `text` with its "## " section headed `section[0]` replaced by the lines of
    `section` (appended if it has none); everything else kept byte for byte."""
    old = text.split("\n")
    if section[-1] != "":
        section = [*section, ""]  # a blank line before the next heading
    if section[0] not in old:
        return text.rstrip("\n") + "\n\n" + "\n".join(section)
    start = old.index(section[0])
    stop = next((i for i in range(start + 1, len(old)) if old[i].startswith("## ")), len(old))
    return "\n".join([*old[:start], *section, *old[stop:]])


if __name__ == "__main__":
    main()
