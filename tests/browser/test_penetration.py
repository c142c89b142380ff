"""The side view marks the body inside the car, frame by frame, in the browser."""

from dashboard.style import CURRENT, INSIDE_CAR


def test_the_side_view_marks_the_body_inside_the_car(dashboard):
    dashboard.open("?impact_speed=3")
    dashboard.wait_for_rows("deepest", "x")
    assert set(dashboard.page.evaluate("() => window.__pedimpactColumn('body', 'colour')")) == {
        INSIDE_CAR
    }, "the last frame, at the head strike: the torso is inside the bonnet"
    assert len(dashboard.page.evaluate("() => window.__pedimpactColumn('deepest', 'x')")) == 1
    text = dashboard.page.evaluate("() => window.__pedimpactColumn('deepest', 'text')")[0]
    assert text.endswith("m inside the car")
    shown = dashboard.page.get_by_text(text, exact=True)  # in the side view's key
    assert shown.evaluate_all("(els) => els.some((el) => el.checkVisibility())"), text
    assert len(dashboard.page.evaluate("() => window.__pedimpactColumn('inside-car', 'x0')")) == 1
    before = dashboard.page.evaluate("() => window.__pedimpactColumn('body', 'colour')")
    dashboard.press("Frame", "Home")  # the primary impact: the body is still ahead of the car
    dashboard.wait_for_change("body", "colour", before)
    colours = dashboard.page.evaluate("() => window.__pedimpactColumn('body', 'colour')")
    assert set(colours) == {CURRENT}
    assert dashboard.console_errors == []
