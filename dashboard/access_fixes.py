"""Accessible names the page's widgets lack in BokehJS 3.9 and Panel 1.9, so that a screen
reader announces each control by its visible label (WCAG 2.1 success criteria 4.1.2 "Name,
Role, Value" and 2.5.3 "Label in Name"), and the tabs' keyboard order (2.4.3 "Focus Order"):
dashboard/access_fixes.js; docs/accessibility.md.

1. Slider names. BokehJS draws a slider's title in a `div` beside the noUiSlider handle that
   takes the keyboard (role "slider"), which then has a value but no name: the handle gets
   the slider's title (such as "Impact speed (m/s)") as its `aria-label`, again whenever the
   title changes (the speed unit).
2. Card names. Panel's Card draws its header as a `button` holding the title pane, whose text
   is inside the pane's own shadow root, out of the button's reach for naming: the button
   gets the card's title as its `aria-label`, and `aria-expanded` says whether it is open
   (installed once the page's scripts have loaded: Panel's bundle comes after this one).
3. Tab order. BokehJS's Tabs appends its row of tab headers after the tab's content (its CSS
   grid draws the headers above): the keyboard reached the headers only after every control
   of the open tab. The headers are moved before the content; the grid places them as before.
4. Figure focus ring. A figure's canvas takes the keyboard (for its tools) with BokehJS's 1 px
   dotted light-blue ring, hard to see (WCAG 2.4.7 "Focus Visible"): it gets the controls'
   3 px dark ring, drawn inside its edge (its `stylesheets` gain one rule).
5. Escape on the About box. Bootstrap closes its dialog on Escape only while the focus is
   inside it, and its focus trap passes the focus through the document itself on every other
   Tab: a page-wide Escape closes the box through Bootstrap's public `Modal.hide`.
Loaded as one of the page's `js_files` while internals are allowed (dashboard/internals.py);
a wrap whose method is missing is not installed, with a warning in the console and, once the
page has loaded, in the server's log. tests/browser/test_accessibility.py runs axe-core on the
page.
"""

from __future__ import annotations

from pathlib import Path

ACCESS_FIXES_JS = Path(__file__).with_suffix(".js").read_text(encoding="utf-8")
