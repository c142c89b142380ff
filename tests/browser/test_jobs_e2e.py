"""End-to-end: a page closed while its bands are computing gives the shared workers back."""

import time

from .conftest import VIEWPORT, Page

PROFILE = "?car=Small+hatchback&contact=surface"
BANDS_ROW = "Bands: spread of real pedestrians"
PROGRESS = "progress.bands-progress"


def start_bands(page: Page, samples: str | None = None) -> None:
    if samples is not None:
        page.page.get_by_text("Band options").click()
        page.page.locator("#sidebar").get_by_label("Samples").select_option(label=samples)
    page.page.get_by_text(BANDS_ROW).click()


def test_closed_pages_computing_bands_leave_the_workers_to_another_page(browser, server):
    """Two pages computing 10,000-sample bands on a car profile keep both shared workers
    busy; once they are closed, another page's bands come long before the closed pages'
    bands would have ended (before, those ran to their end, for a minute or more)."""
    closed = []
    for _ in range(2):
        context = browser.new_context(viewport=VIEWPORT)
        page = Page(context.new_page(), server).open(PROFILE)
        start_bands(page, samples="10000")
        closed.append((context, page, time.monotonic()))
    remaining = []  # how much longer each closed page's bands would have run, at its pace
    for _, page, _ in closed:
        bar = page.page.locator(PROGRESS).element_handle(timeout=30_000)
        page.page.wait_for_function("bar => bar.value > 0", arg=bar, timeout=120_000)
    for context, page, started in closed:
        share = page.page.locator(PROGRESS).evaluate("element => element.value") / 100
        assert 0 < share < 1, "the bands of the page to close were not computing"
        remaining.append((time.monotonic() - started) * (1 - share) / share)
        context.close()
    context = browser.new_context(viewport=VIEWPORT)
    other = Page(context.new_page(), server).open()
    asked = time.monotonic()
    start_bands(other)
    other.wait_for_rows("spread", "speed", timeout=300_000)
    waited = time.monotonic() - asked
    assert not other.console_errors
    context.close()
    assert waited < min(remaining), (
        f"the open page's bands took {waited:.1f} s; the closed pages' would have needed "
        f"{min(remaining):.1f} s more"
    )
