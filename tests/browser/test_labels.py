"""Tick boxes tick when their text is clicked, and are named by it."""


def test_clicking_a_tick_boxs_text_ticks_it(dashboard):
    page = dashboard.open()
    box = page.page.get_by_role("checkbox", name="Apply the braking dive")
    assert box.is_checked()
    page.page.get_by_text("Apply the braking dive", exact=True).click()
    page.page.wait_for_function("() => location.search.includes('dive=false')")
    assert not box.is_checked()
    assert dashboard.console_errors == []
