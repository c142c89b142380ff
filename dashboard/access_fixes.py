"""Accessible names and keyboard use the page's widgets lack in BokehJS 3.9 and Panel 1.9, so
that a screen reader announces each control by its visible label (WCAG 2.1 success criteria
4.1.2 "Name, Role, Value" and 2.5.3 "Label in Name"), the keyboard reaches and works every
control in the page's order (2.1.1 "Keyboard", 2.4.3 "Focus Order", 2.1.2 "No Keyboard
Trap") and the focus is seen (2.4.7 "Focus Visible"): dashboard/access_fixes.js;
docs/accessibility.md.

1. Slider names. BokehJS draws a slider's title in a `div` beside the noUiSlider handle that
   takes the keyboard (role "slider"), which then has a value but no name: the handle gets
   the slider's title (such as "Impact speed (m/s)") as its `aria-label`, again whenever the
   title changes (the speed unit).
2. Card names. Panel's Card draws its header as a `button` holding the title pane, whose text
   is inside the pane's own shadow root, out of the button's reach for naming: the button
   gets the card's title as its `aria-label`, and `aria-expanded` says whether it is open
   (installed once the page's scripts have loaded: Panel's bundle comes after this one).
3. Tabs. BokehJS's Tabs appends its row of tab headers after the tab's content (its CSS
   grid draws the headers above): the keyboard reached the headers only after every control
   of the open tab. The headers are moved before the content; the grid places them as before.
   The headers are divs that only a click chose: they become a tab list whose tabs Enter or
   Space chooses and the arrow keys move along, each with `aria-selected`. The hidden tabs
   are `inert`: Panel hides them with `visibility: hidden`, which its HTML pane undoes for
   its own element when it redraws, so that a scroll box of a hidden tab was a Tab stop.
4. Figure canvases. BokehJS makes each figure's canvas a Tab stop for the keys of editing
   and selection tools, which the page's figures do not have: the stop did nothing and had
   no name but the text drawn in it. It is taken out of the Tab order (its tools stay).
5. The About box, a modal dialog. Bootstrap's focus trap cannot see into the shadow roots its
   content is drawn in, and passed the focus through the document on every other Tab: the
   focus moves to the box's first control (its Close button) once it is shown, Tab and
   Shift+Tab go round the box's own controls, Escape closes it wherever the focus is (through
   Bootstrap's public `Modal.hide`), and the focus goes back to the control that had it
   before, the About button, as soon as the box starts to close.
6. Help icons. Panel's TooltipIcon and a Bokeh input's `description` draw a "?" that shows
   its help on hover only: it becomes a button that Tab reaches, named "Help: " and the
   label of the control it helps with, described (`aria-describedby`) by a hidden copy of its
   text, that shows the tooltip while it has the focus (Enter or Space show and hide it,
   Escape hides it) and says so in `aria-expanded`; an input whose label holds the icon keeps
   its title alone as its name.
7. Tool buttons. The plots' tool buttons are divs that Tab reaches and Enter presses: they
   are announced as buttons (`role`, and `aria-pressed` for the ones that stay on; BokehJS's
   click-only buttons are on-off buttons too, and get none), and Space presses them too (not
   the page's Space, which plays the side view). Each is named after its tool and its plot,
   "Pan (Where: head contact C_h)", the plot by its figure's accessible name
   (dashboard/describe.py `figure_labels`): by the tool alone, the four plots' buttons had
   the same four names.
8. The toolbar's "⋯", which Enter opens into a menu of the tools that do not fit, is a menu
   button named "More tools" and its plot, with `aria-haspopup` and `aria-expanded`: Enter,
   Space or the down arrow open the menu with the focus on its first item (the up arrow on
   its last), the arrow keys, Home and End move along it, Escape closes it and gives the
   focus back to "More tools", and Tab does too before going on from there (BokehJS left the
   menu open and Tab went on into the next plot; its Escape left the focus on the page's
   body). The menu is a `menu` of `menuitem`s (`menuitemcheckbox`, with `aria-checked`, for
   the tools that stay on) while the tools are in it; it stays open when an item is pressed,
   as it does for the mouse, so that Zoom In can be pressed again. Its items get the
   controls' 3 px dark focus ring (BokehJS's is 1 px, 2.8:1 on white) through the context
   menu's public `extra_styles`.
9. Choices of buttons (the speed unit's m/s, km/h, mph; the Reconstruct tab's choices) are
   told apart by colour alone in BokehJS: each button says whether it is pressed.
Loaded as one of the page's `js_files` while internals are allowed (dashboard/internals.py);
a wrap whose method is missing is not installed, with a warning in the console and, once the
page has loaded, in the server's log. tests/browser/test_accessibility.py runs axe-core on the
page, tests/browser/test_keyboard.py walks it with the keyboard.
"""

from __future__ import annotations

from pathlib import Path

ACCESS_FIXES_JS = Path(__file__).with_suffix(".js").read_text(encoding="utf-8")
