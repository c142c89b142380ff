"""What `body_penetration` costs: `curves()` with it against the same evaluation without it
(`model.solution.evaluate(..., penetration=False)`), on the secant line and on car profiles,
timed in turn in the same run (``python -m benchmarks penetration``)."""

from __future__ import annotations

import statistics
import time

from model import ImpactModel
from model.impact_model import DEFAULT_SPEEDS
from model.profile_io import load_profile
from model.solution import evaluate

CARS = (None, "saloon_1980s", "suv")
"""The secant line, the default profile and the profile the body enters most."""
REPEATS = 21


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
    """Markdown lines: per car, `curves()` (default speeds) with and without the depth."""
    lines = [
        "## Body penetration",
        "",
        f"`curves()` over its {DEFAULT_SPEEDS.size} default speeds, which computes",
        "`body_penetration`, against the same evaluation without it; CPU-time medians of "
        f"{REPEATS}, the two timed in turn. Target: at most about 2×.",
        "",
        "| car | without | with `body_penetration` | ratio |",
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
            f"| {name} | {without * 1e3:.2f} ms | {with_it * 1e3:.2f} ms | "
            f"{with_it / without:.1f}× |"
        )
    return [*lines, ""]
