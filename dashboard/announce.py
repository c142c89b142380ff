"""A polite live region that says the head strike's result once the inputs stop moving, for
screen readers (WCAG 2.1 success criterion 4.1.3 "Status Messages"): a slider step is said
once, a drag once it ends, not at every value the drag passes (docs/accessibility.md)."""

from __future__ import annotations

import panel as pn
from bokeh.models import Div

QUIET_MS = 700
"""How long the inputs stay still before their result is said [ms]: longer than the gap
between two values of a slider dragged or a key held down."""
VISUALLY_HIDDEN = {
    "position": "absolute",
    "width": "1px",
    "height": "1px",
    "overflow": "hidden",
    "clip-path": "inset(50%)",
    "white-space": "nowrap",
}
"""Out of sight, in the accessibility tree: a screen reader reads it, the page does not show it
(the readout shows the same numbers)."""


class Announcer:
    """A live region (role "status", polite: said when the screen reader is idle) holding the
    last result said; `say` replaces it once the inputs have been still for QUIET_MS."""

    def __init__(self):
        self.region = Div(
            text="",
            html_attributes={"role": "status", "aria-live": "polite"},
            styles=VISUALLY_HIDDEN,
            name="announce",
        )
        self._latest = 0  # counts the texts asked for: only the last one is said

    def say(self, text: str) -> None:
        """Say `text` after QUIET_MS unless another comes first; at once while the page is
        built (the region's first text, which is not announced) or without a server."""
        self._latest += 1
        doc = pn.state.curdoc
        if not self.region.text or doc is None or doc.session_context is None:
            self.region.text = text
            return
        asked = self._latest

        def now() -> None:
            if asked == self._latest:
                self.region.text = text

        # add_next_tick_callback is the Document method safe from another thread
        doc.add_next_tick_callback(lambda: doc.add_timeout_callback(now, QUIET_MS))
