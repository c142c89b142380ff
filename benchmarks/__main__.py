"""Run the benchmarks and write benchmarks/results.md: ``python -m benchmarks``."""

from __future__ import annotations

import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np

from benchmarks.baseline import first_contact_loop
from model import ImpactModel
from model.batch import solve_batch
from model.solution import solve_curves, solve_point

RESULTS = Path(__file__).with_name("results.md")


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


def main() -> None:
    rows = model_benchmarks()
    lines = [
        "# Benchmark results",
        "",
        f"Machine: {machine()}. Written by `make bench` on {time.strftime('%Y-%m-%d')}.",
        "",
        "Baselines, measured in the same run: for curves and solve, the same calls with a plain",
        "Python loop over speeds, each a θ scan plus one scipy `brentq` (benchmarks/baseline.py);",
        "for the batch, a Python loop of `ImpactModel(**row).solve()` (timed on 300 rows and",
        "scaled). Times are medians.",
        "",
        "| what | pedimpact | baseline loop | speed-up | target |",
        "|---|---|---|---|---|",
    ]
    for what, ours, base, target in rows:
        ratio = base / ours
        lines.append(f"| {what} | {ms(ours)} | {ms(base)} | {ratio:.1f}× | {target} |")
    text = "\n".join(lines) + "\n"
    RESULTS.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
