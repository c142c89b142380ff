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
4. Address bar update coalescing. Panel's location sync (the inputs in the page URL) pushed a
   new browser-history entry for every slider step, so Back walked through a whole drag
   (without restoring it). The URL is now replaced, once the inputs have rested for 300 ms.

The script runs after bokeh.min.js and before the document renders (it is one of the page's
`js_files`); a fix whose method is missing is not installed, with a warning in the console.
tests/browser/test_dashboard_e2e.py checks that all four are installed and keep the page right.
"""

from __future__ import annotations

import base64
from pathlib import Path

BROWSER_FIXES_JS = Path(__file__).with_suffix(".js").read_text(encoding="utf-8")


def js_files() -> dict[str, str]:
    """`pn.extension(js_files=...)` entries: the script as a data URL (no file to serve, so no
    static route is needed)."""
    encoded = base64.b64encode(BROWSER_FIXES_JS.encode()).decode()
    return {"pedimpact-browser-fixes": f"data:text/javascript;base64,{encoded}"}
