"""The side view's player: Play, Pause, a frame back or forward, Loop, the playback speed and
the frame slider, all run in the browser by dashboard/playback.js, and the Space key that
toggles Play and Pause (dashboard/space_key.js).

The player copies frame i of the server's `frames` and `poses` sources into the side view's
display sources (dashboard/animation.py); the frame slider, Loop and the speed are not synced,
so nothing is sent to the server while the animation plays, is paused or is scrubbed.
"""

from __future__ import annotations

import base64
from pathlib import Path

from bokeh.layouts import column, row
from bokeh.models import Button, ColumnDataSource, CustomJS, Select, Slider, Toggle

from .design import PROJECT_STYLE
from .page import PHONE_WRAP_CSS

PLAY_SECONDS = 2.0
"""Seconds a flight plays over at 1× (slow motion), whatever its own duration."""
PLAY_SPEEDS = (0.25, 0.5, 1.0, 2.0)
"""Playback speeds offered, as multiples of a playback over PLAY_SECONDS."""
SPEED_LABEL_CSS = (
    "label { position: absolute; width: 1px; height: 1px; overflow: hidden;"
    " clip-path: inset(50%); white-space: nowrap; }"
)
"""The playback speed's label, kept for screen readers but not drawn: a visible one would
make the playback's controls taller, and the plots below lower, at 1366 × 768."""
PLAY_JS = Path(__file__).with_name("playback.js").read_text(encoding="utf-8")
"""The playback code of the Play, Pause and frame slider callbacks (dashboard/playback.js)."""
SPACE_KEY_JS = Path(__file__).with_name("space_key.js").read_text(encoding="utf-8")
"""Space toggles Play and Pause (dashboard/space_key.js), a page script."""


def js_files() -> dict[str, str]:
    """`pn.extension(js_files=...)` entry of the Space key's script (a data URL)."""
    encoded = base64.b64encode(SPACE_KEY_JS.encode()).decode()
    return {"pedimpact-space-key": f"data:text/javascript;base64,{encoded}"}


class Player:
    """The player's widgets (`controls`, a Bokeh column) over the side view's sources: the
    frames to play (`frames`, `poses`) and those showing one frame (`shown`: body, head,
    cg, trace, clock)."""

    def __init__(
        self, frames: ColumnDataSource, poses: ColumnDataSource, shown: dict, last_frame: int
    ):
        self._args = {"frames": frames, "poses": poses, **shown}
        self.slider = Slider(
            start=0,
            end=last_frame,
            value=last_frame,
            step=1,
            title="Frame",
            sizing_mode="stretch_width",
            name="frame-slider",
            syncable=False,  # moved by the playback in the browser; the server never reads it
        )
        self.play = Button(label="▶ Play", button_type="primary", name="play")
        self.pause = Button(label="❚❚ Pause", name="pause")
        self.back = Button(label="◀ 1", name="frame-back")
        self.forward = Button(label="1 ▶", name="frame-forward")
        # browser-only settings of the playback: the server never reads them
        self.loop = Toggle(label="⟳ Loop", name="loop", syncable=False, align="end")
        self.speed = Select(
            options=[(f"{speed:g}", f"{speed:g}×") for speed in PLAY_SPEEDS],
            value="1",
            title="Playback speed",  # its accessible name, its label hidden (SPEED_LABEL_CSS)
            width=72,
            name="playback-speed",
            syncable=False,
            align="end",
        )
        for widget, mode in ((self.play, "play"), (self.pause, "pause")):
            widget.js_on_event("button_click", self._callback(mode))
        for widget, step in ((self.back, -1), (self.forward, 1)):
            widget.js_on_event("button_click", self._callback("step", step))
        self.slider.js_on_change("value", self._callback("scrub"))
        self.speed.js_on_change("value", self._callback("speed"))
        frames.js_on_change("data", self._callback("frames"))
        # Bokeh's own widgets, outside Panel's design: the project's stylesheet gives them its
        # colours (Play's contrast) and focus ring
        for widget in (self.play, self.pause, self.back, self.forward, self.loop, self.slider):
            widget.stylesheets = [PROJECT_STYLE]
        self.speed.stylesheets = [PROJECT_STYLE, SPEED_LABEL_CSS]
        # the loop and speed beside the slider: the column is no taller than with the slider
        # alone, and the plots below keep their height at 1366 × 768
        self.controls = column(
            row(self.play, self.pause, self.back, self.forward, stylesheets=[PHONE_WRAP_CSS]),
            row(self.loop, self.speed, self.slider, sizing_mode="stretch_width"),
            sizing_mode="stretch_width",
        )

    def _callback(self, mode: str, step: int = 0) -> CustomJS:
        args = {
            **self._args,
            "slider": self.slider,
            "loop": self.loop,
            "speed": self.speed,
            "mode": mode,
            "step": step,
            "duration_ms": PLAY_SECONDS * 1000,
        }
        return CustomJS(args=args, code=PLAY_JS)

    def at_last(self, last: int) -> None:
        """The slider over new frames 0 … `last`, at the last (head contact)."""
        self.slider.update(end=last if last > 0 else 1, value=last)
