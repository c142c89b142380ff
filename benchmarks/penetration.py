"""What `body_penetration` costs: `curves()` with it against the same evaluation without it
(`model.solution.evaluate(..., penetration=False)`), on the secant line and on car profiles,
and `sweep()` against the same batch without it (`solve_batch(False, ...)`), timed in turn in
the same run (``python -m benchmarks penetration``). The sweep is the drivers benchmark's
(SWEEP_VALUES at SWEEP_SPEED); that one reports the median wall time, this one the median CPU
time of this process, which on a shared machine leaves out the time other processes take."""

from __future__ import annotations

import statistics
import time

import numpy as np

from model import ImpactModel
from model.batch import solve_batch
from model.impact_model import DEFAULT_SPEEDS
from model.profile_io import load_profile
from model.solution import evaluate

CARS = (None, "saloon_1980s", "suv")
"""The secant line, the default profile and the profile the body enters most."""
REPEATS = 21
SWEEP_VALUES = np.linspace(1.2, 2.0, 500)
"""The swept pedestrian heights [m]: 500 values (the sweep's target: at most 5 ms on the
secant line). The drivers benchmark times the same sweep."""
SWEEP_SPEED = 11.1
"""Impact speed [m/s] of the sweeps timed here and in the drivers benchmark."""


def _interleaved(first, second, repeats: int = REPEATS) -> tuple[float, float]:
    """Median CPU times [s] of this process for two calls, timed alternately: on a shared
    machine the wall time mostly measures the other processes."""
    first(), second()
    times = ([], [])
    for _ in range(repeats):
        for function, samples in zip((first, second), times, strict=True):
            start = time.process_time()
            function()
            samples.append(time.process_time() - start)
    return statistics.median(times[0]), statistics.median(times[1])


def penetration_benchmarks() -> list[str]:
    """Markdown lines: per car, `curves()` (default speeds) with and without the depth; then
    `sweep()` (SWEPT) with and without it, on the secant line and the default profile."""
    lines = [
        "## Body penetration",
        "",
        f"`curves()` over its {DEFAULT_SPEEDS.size} default speeds, which computes",
        "`body_penetration`, against the same evaluation without it; CPU-time medians of "
        f"{REPEATS}, the two timed in turn; and `sweep()` against the same batch without it. "
        "Targets on the secant line: `curves()` at most 2 ms, `sweep()` at most 5 ms.",
        "",
        "| what | without | with `body_penetration` | ratio |",
        "|---|---|---|---|",
    ]
    for car in CARS:
        model = ImpactModel(profile=car and load_profile(car))
        collision, surface = model.collision(), model.surface()
        with_it, without = _interleaved(
            lambda m=model: m.curves(),
            lambda c=collision, s=surface: evaluate(
                c, DEFAULT_SPEEDS, surface=s, penetration=False
            ),
        )
        name = "secant line" if car is None else f"`{car}` profile"
        lines.append(
            f"| `curves()`, {name} | {without * 1e3:.2f} ms | {with_it * 1e3:.2f} ms | "
            f"{with_it / without:.1f}× |"
        )
    name, values = "pedestrian_height", SWEEP_VALUES
    for car in CARS[:2]:
        model = ImpactModel(impact_speed=SWEEP_SPEED, profile=car and load_profile(car))
        held = model.inputs()
        with_it, without = _interleaved(
            lambda m=model: m.sweep(name, values),
            lambda i=held: solve_batch(False, **{**i, name: values}),
        )
        where = "secant line" if car is None else f"`{car}` profile"
        lines.append(
            f"| `sweep()` over {values.size} values of {name}, {where} | {without * 1e3:.2f} ms | "
            f"{with_it * 1e3:.2f} ms | {with_it / without:.1f}× |"
        )
    return [*lines, ""]
