"""The benchmark pages (benchmarks/pages/) still build against the dashboard's code: a
benchmark run is long, and a page that breaks would only show there."""

import runpy
from pathlib import Path

import pytest

PAGES = sorted((Path(__file__).resolve().parents[2] / "benchmarks" / "pages").glob("*.py"))


@pytest.mark.parametrize("path", PAGES, ids=[p.stem for p in PAGES])
def test_benchmark_page_builds(path):
    runpy.run_path(str(path))  # raises if the page no longer builds
