"""Run the benchmarks and write benchmarks/results.md: ``python -m benchmarks``."""

from __future__ import annotations

import os
import platform
import statistics
import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from benchmarks.baseline import first_contact_loop
from model import ImpactModel, solution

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
    """(what, ours [s], baseline [s], target) rows. The baseline runs the same public calls
    with the per-speed root-finding loop in place of the θ sweep."""
    model = ImpactModel()
    speeds = np.linspace(2.0, 25.0, 500)

    def curves():
        return model.curves(speeds)

    def solve():
        return model.solve(10.0)

    ours = {
        "curves": median_time(curves, repeats=300),
        "solve": median_time(solve, repeats=1000),
    }
    sweep_result = curves().C_h
    with plain_root_finding():
        assert np.allclose(curves().C_h, sweep_result, rtol=1e-10, equal_nan=True)
        base = {
            "curves": median_time(curves, repeats=15, warmup=1),
            "solve": median_time(solve, repeats=1000),
        }
    return [
        ("`curves()` over 500 speeds", ours["curves"], base["curves"], "≤ 2 ms, ≥ 20× the loop"),
        ("`solve()` at one speed", ours["solve"], base["solve"], "≤ 0.5 ms"),
    ]


@contextmanager
def plain_root_finding():
    """Swap the model's first-contact solver for the baseline loop."""
    original = solution.first_contact_angle
    solution.first_contact_angle = first_contact_loop
    try:
        yield
    finally:
        solution.first_contact_angle = original


def main() -> None:
    rows = model_benchmarks()
    lines = [
        "# Benchmark results",
        "",
        f"Machine: {machine()}. Written by `make bench` on {time.strftime('%Y-%m-%d')}.",
        "",
        "Baseline: a plain Python loop over speeds, each a θ scan plus one scipy `brentq`",
        "(benchmarks/baseline.py), measured in the same run. Times are medians.",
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
