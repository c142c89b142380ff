"""Accessible names the page's widgets lack in BokehJS 3.9 and Panel 1.9
(dashboard/aria_names.js), so that a screen reader announces each control by its visible
label (WCAG 2.1 success criteria 4.1.2 "Name, Role, Value" and 2.5.3 "Label in Name";
docs/accessibility.md).

1. Slider names. BokehJS draws a slider's title in a `div` beside the noUiSlider handle that
   takes the keyboard (role "slider"), which then has a value but no name: the handle gets
   the slider's title (such as "Impact speed (m/s)") as its `aria-label`, again whenever the
   title changes (the speed unit).
2. Card names. Panel's Card draws its header as a `button` holding the title pane, whose text
   is inside the pane's own shadow root, out of the button's reach for naming: the button
   gets the card's title as its `aria-label`, and `aria-expanded` says whether it is open
   (installed once the page's scripts have loaded: Panel's bundle comes after this one).
Loaded as one of the page's `js_files` while internals are allowed (dashboard/internals.py);
a wrap whose method is missing is not installed, with a warning in the console and, once the
page has loaded, in the server's log. tests/browser/test_accessibility.py runs axe-core on the
page.
"""

from __future__ import annotations

from pathlib import Path

ARIA_NAMES_JS = Path(__file__).with_suffix(".js").read_text(encoding="utf-8")
