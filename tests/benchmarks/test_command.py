"""`python -m benchmarks`'s command line: help and a mistyped name answer at once, in one
line, and leave docs/performance.md as it was (the whole run takes long and rewrites it)."""

import subprocess
import sys
from pathlib import Path

from benchmarks.__main__ import RESULTS, SECTIONS

ROOT = Path(__file__).resolve().parents[2]


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "benchmarks", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_help_names_every_benchmark_and_runs_none():
    before = RESULTS.read_bytes()
    for flag in ("--help", "-h"):
        done = run(flag)
        assert done.returncode == 0, done.stderr
        assert all(name in done.stdout for name in SECTIONS)
    assert RESULTS.read_bytes() == before


def test_a_mistyped_name_is_said_in_one_line_and_runs_nothing():
    before = RESULTS.read_bytes()
    done = run("modle")
    assert done.returncode != 0 and done.stdout == ""
    assert done.stderr.strip().count("\n") == 0
    assert "'modle'" in done.stderr and all(name in done.stderr for name in SECTIONS)
    assert RESULTS.read_bytes() == before
