"""Shared test settings: hypothesis runs derandomized (stable in CI) unless
PEDIMPACT_HYPOTHESIS=long (``make test-long``), which runs ten times the examples with
fresh random draws."""

import os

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


def pytest_addoption(parser):
    parser.addoption(
        "--update-snapshots",
        action="store_true",
        help="rewrite the snapshot baselines in tests/snapshots instead of comparing with them",
    )
