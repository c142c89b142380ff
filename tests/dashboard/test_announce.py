"""The live region says a result once the inputs have been still, not at every value a drag
passes (dashboard/announce.py), and says the library's result (dashboard/describe.py)."""

from __future__ import annotations

import panel as pn
import pytest

from dashboard.announce import QUIET_MS, Announcer
from dashboard.describe import result_announcement
from model import ImpactModel


class ServedDocument:
    """A session's document as far as the announcer uses it: callbacks queued, run when told."""

    session_context = object()

    def __init__(self):
        self.next_ticks, self.timeouts = [], []

    def add_next_tick_callback(self, callback):
        self.next_ticks.append(callback)

    def add_timeout_callback(self, callback, delay_ms):
        self.timeouts.append((callback, delay_ms))

    def run(self) -> list[int]:
        """Runs what is queued, next ticks first, as the server's loop would; the delays."""
        while self.next_ticks:
            self.next_ticks.pop(0)()
        delays = [delay for _, delay in self.timeouts]
        for callback, _ in self.timeouts:
            callback()
        self.timeouts.clear()
        return delays


@pytest.fixture
def served(monkeypatch):
    document = ServedDocument()
    monkeypatch.setattr(type(pn.state), "curdoc", property(lambda _state: document))
    return document


def said_texts(announcer: Announcer) -> list[str]:
    texts = []
    announcer.region.on_change("text", lambda _attr, _old, new: texts.append(new))
    return texts


def test_a_drag_is_said_once_after_it_stops_and_only_its_last_value(served):
    announcer = Announcer()
    announcer.say("first")  # the page's first text: at once (never announced)
    assert announcer.region.text == "first"
    texts = said_texts(announcer)
    for value in ("10.1", "10.2", "10.3"):  # a drag's values, faster than QUIET_MS apart
        announcer.say(value)
    assert texts == [] and announcer.region.text == "first", "nothing said during the drag"
    assert served.run() == [QUIET_MS] * 3
    assert texts == ["10.3"], texts
    announcer.say("10.4")  # one step later: said on its own
    served.run()
    assert texts == ["10.3", "10.4"]


def test_without_a_server_the_text_is_set_at_once(monkeypatch):
    monkeypatch.setattr(type(pn.state), "curdoc", property(lambda _state: None))
    announcer = Announcer()
    for value in ("a", "b"):
        announcer.say(value)
        assert announcer.region.text == value
    region = announcer.region
    assert region.html_attributes == {"role": "status", "aria-live": "polite"}


@pytest.mark.parametrize("unit, factor", [("m/s", 1.0), ("km/h", 3.6), ("mph", 3600 / 1609.344)])
def test_the_announcement_says_the_librarys_head_strike_in_the_unit_shown(unit, factor):
    result = ImpactModel(impact_speed=12.5).solve()
    said = result_announcement(result, unit)
    assert said.startswith(f"At {round(12.5 * factor, 1):g} {unit}: ")
    assert f"{result.C_h:.2f} m behind the bonnet edge" in said
    assert f"{result.t_hc * 1000:.0f} ms after impact" in said
    assert f"at {result.V_t * factor:.2f} {unit}." in said


def test_without_head_contact_it_says_so():
    result = ImpactModel(impact_speed=10.0, bonnet_height=1.3).solve()
    assert result_announcement(result, "m/s") == "At 10 m/s: no head contact."
