"""Shared test settings: hypothesis runs derandomized (stable in CI) unless
PEDIMPACT_HYPOTHESIS=long (``make test-long``), which runs ten times the examples with
fresh random draws."""

import os

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "pedimpact", derandomize=True, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.register_profile(
    "long",
    derandomize=False,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
    max_examples=1000,
)
settings.load_profile(os.environ.get("PEDIMPACT_HYPOTHESIS", "pedimpact"))


STARTED_FIRST = ("tests/dashboard/test_states.py",)
"""Tests of minutes, started before the rest: `make test` spreads the tests without a browser
over pytest-xdist's workers, and a long test started last would keep one working alone."""


def pytest_collection_modifyitems(items):
    items.sort(key=lambda item: not item.nodeid.startswith(STARTED_FIRST))  # stable


def pytest_addoption(parser):
    parser.addoption(
        "--update-snapshots",
        action="store_true",
        help="rewrite the snapshot baselines in tests/snapshots instead of comparing with them",
    )


@pytest.fixture(scope="session")
def browser():
    """One headless Chromium for the whole run (tests/browser and tests/deploy): Playwright's
    sync API cannot run twice at once in one process."""
    from playwright.sync_api import sync_playwright

    from benchmarks.chromium import LAUNCH_ARGS, find_chromium

    path = find_chromium()
    if path is None:
        pytest.fail(
            "no Chromium for the browser tests: run `python -m benchmarks.chromium --ensure`"
        )
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=path, headless=True, args=LAUNCH_ARGS)
        yield browser
        browser.close()
