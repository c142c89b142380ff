"""End-to-end: a page closed while its bands are computing gives the shared workers back."""

from .conftest import SERVER_LOG, VIEWPORT, Page, wait_for_log

PROFILE = "?car=Small+hatchback&contact=surface"
BANDS_ROW = "Bands: spread of real pedestrians"
PROGRESS = "progress.bands-progress"
STOPPED = "a background computation of a closed page stopped"
"""What the server's log says when a closed page's computation stops (dashboard/jobs.py)."""


def start_bands(page: Page, samples: str | None = None) -> None:
    if samples is not None:
        page.page.get_by_text("Band options", exact=True).click()
        page.page.locator("#sidebar").get_by_label("Samples", exact=True).select_option(
            label=samples
        )
    page.page.get_by_text(BANDS_ROW).click()


def test_closed_pages_computing_bands_leave_the_workers_to_another_page(browser, server):
    """Two pages computing 10,000-sample bands on a car profile keep both shared workers
    busy; once they are closed, each computation stops (the server's log says so) and
    another page's bands come (before, the closed pages' ran to their end, for a minute or
    more). How soon is the benchmarks' to measure; tests/dashboard/test_jobs.py checks that a
    gone page's job stops within a step."""
    before = SERVER_LOG.stat().st_size
    closed = []
    for _ in range(2):
        context = browser.new_context(viewport=VIEWPORT)
        page = Page(context.new_page(), server).open(PROFILE)
        start_bands(page, samples="10000")
        closed.append((context, page))
    for context, page in closed:
        bar = page.page.locator(PROGRESS).element_handle(timeout=30_000)
        page.page.wait_for_function("bar => bar.value > 0", arg=bar, timeout=120_000)
        share = page.page.locator(PROGRESS).evaluate("element => element.value") / 100
        assert 0 < share < 1, "the bands of the page to close were not computing"
        context.close()
    wait_for_log(STOPPED, offset=before, count=len(closed), timeout=120)
    context = browser.new_context(viewport=VIEWPORT)
    other = Page(context.new_page(), server).open()
    start_bands(other)
    other.wait_for_rows("spread", "speed", timeout=300_000)
    assert not other.console_errors
    context.close()
