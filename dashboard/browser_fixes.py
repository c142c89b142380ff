"""Fixes for BokehJS 3.9 and Panel 1.9 that the page loads (dashboard/browser_fixes.js). Each
skips work whose result is already on the page; together they raised the redraw rate of a
mouse drag from ~7 to ~9-10 a second on this page and cut the slider-to-redraw time.

1. Stylesheet rewrite skip. BokehJS rewrites the `<style>` of every renderer's element at each
   paint (`RendererView.update_position`), then reads computed styles for CSS-variable theming
   (`VisualProperties._get_css_value`). Replacing a stylesheet's text, even with the same text,
   makes the browser rebuild its style rules before that read: ~44 rebuilds a redraw here.
   (Upstream: bokeh/bokeh#15286, on the cost of the computed-style reads.)
2. Glyph renderer placement skip. Of those rewrites, the ones left were glyph renderers: their
   element follows the bounding box of their glyphs, so it moves whenever the data change
   (~15 rewrites a redraw). The element is empty (nothing but its stylesheets, no pointer
   events), so after its first placement it is left where it is.
3. Legend rebuild skip. A legend rebuilds the DOM of all its items, a new canvas for each,
   whenever anything its items reference changes, the data of the renderers included: on
   this page ~10 legends at every update. The items are rebuilt only when what they show
   changes (items, labels, visibility), or when the legend itself is rendered again.
The script runs after bokeh.min.js and before the document renders (it is one of the page's
`js_files`); a fix whose method is missing is not installed, with a warning in the console,
and the server's log says so once the page has loaded (dashboard/page.py asks). Not loaded
at all with PEDIMPACT_NO_INTERNALS=1 (dashboard/internals.py). tests/browser/test_dashboard_e2e.py
checks that all three are installed and keep the page right.
"""

from __future__ import annotations

import base64
from pathlib import Path

from .access_fixes import ACCESS_FIXES_JS
from .internals import allowed
from .links import MAX_VALUE_CHARS

BROWSER_FIXES_JS = Path(__file__).with_suffix(".js").read_text(encoding="utf-8")
LINK_GUARD_JS = (
    (Path(__file__).parent / "link_guard.js")
    .read_text(encoding="utf-8")
    .replace("__MAX_VALUE_CHARS__", str(MAX_VALUE_CHARS))
)
"""Takes a query Panel's parser would raise on out of the address bar before the page
renders (dashboard/link_guard.js)."""
CONNECTION_LOST_JS = (Path(__file__).parent / "connection_lost.js").read_text(encoding="utf-8")
"""Shows "Connection lost: reload the page." when the page's websocket closes
(dashboard/connection_lost.js)."""


def _data_url(script: str) -> str:
    return "data:text/javascript;base64," + base64.b64encode(script.encode()).decode()


def js_files() -> dict[str, str]:
    """`pn.extension(js_files=...)` entries: the page's scripts as data URLs (no file to
    serve, so no static route is needed); the fixes and the widgets' accessible names
    (dashboard/access_fixes.py) each only while the switch leaves it on
    (dashboard/internals.py: `browser_fixes`, `access_fixes`)."""
    files = {
        "pedimpact-link-guard": _data_url(LINK_GUARD_JS),
        "pedimpact-connection-lost": _data_url(CONNECTION_LOST_JS),
    }
    if allowed("browser_fixes"):
        files["pedimpact-browser-fixes"] = _data_url(BROWSER_FIXES_JS)
    if allowed("access_fixes"):
        files["pedimpact-access-fixes"] = _data_url(ACCESS_FIXES_JS)
    return files
