"""Links in the browser: a link with garbage opens a working page that says what it did not
use, and the address bar then holds the checked link."""

from pathlib import Path

import pytest


@pytest.mark.parametrize(
    "query",
    ["?zzz=%C2%B2", "?car_mass=" + "9" * 5000, "?car_mass=abc&braking=7.85&unit=km/h"],
)
def test_a_bad_link_opens_a_working_page_that_says_what_it_ignored(dashboard, query):
    page = dashboard.open(query)
    note = page.page.get_by_text("Some settings of this link were not used")
    note.wait_for(state="visible", timeout=10_000)
    page.page.wait_for_function("() => !location.search.includes('zzz')")
    page.page.wait_for_function("() => !location.search.includes('999')")
    assert "car_mass" not in page.page.url  # the rejected key leaves the address bar
    if "braking" in query:
        page.page.wait_for_function("() => location.search.includes('braking=7.85')")
        assert "km/h" in page.readout()
        assert page.slider_value("Impact speed (km/h)") == pytest.approx(36.0)
    marker = page.source("marker")["C_h"]
    page.press("Car mass (kg)", "ArrowRight")  # the page still works
    page.wait_for_change("marker", "C_h", marker)
    assert page.console_errors == []


STATE_LINKS = [
    line.strip()
    for line in (Path(__file__).with_name("state_links.txt")).read_text().splitlines()
    if line.strip() and not line.startswith("#")
]


def test_the_states_the_state_machine_reached_log_no_console_warning(dashboard):
    """Each saved state opened in turn in one tab: the page renders it with no console error
    or warning (BokehJS warns, for instance, when a plot's ranges cannot be set)."""
    page = dashboard
    for link in STATE_LINKS:
        page.open(link)
        assert page.console_errors == [], link
        assert page.console_warnings == [], link
    assert page.foreign_requests == []
