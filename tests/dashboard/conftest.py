"""Shared fixtures of the dashboard tests (no browser)."""

import pytest

from dashboard.session import Dashboard


@pytest.fixture
def board():
    """A session's dashboard with its page built, as the server builds it."""
    dashboard = Dashboard()
    dashboard.page()
    return dashboard
