"""A script for the page head that makes BokehJS skip rewriting a stylesheet with the text it
already holds.

BokehJS (3.9) rewrites the `<style>` of every renderer's DOM element at each paint (its
position, `RendererView.update_position`) and then reads the element's computed style for
CSS-variable theming (`VisualProperties._get_css_value`). Replacing a stylesheet's text,
even with the same text, makes the browser rebuild its style rules before that read. With
Panel's Bootstrap design every component's shadow root held Bootstrap's stylesheet, so each
rebuild cost 1.5-3 ms on this page instead of ~0.1 ms, and a redraw during a slider drag
forced ~44 of them (60-100 ms). The text is the same for all but a few renderers at a time,
so skipping the identical rewrites changes nothing on the page and leaves ~9 rebuilds a
redraw; dashboard/design.py has since made each rebuild cheaper too. (Upstream:
bokeh/bokeh#15286, on the cost of the computed-style reads.)

The script runs after bokeh.min.js and before the document renders (it is one of the page's
`js_files`), and does nothing if BokehJS does not have the method it wraps.
"""

from __future__ import annotations

import base64

SAME_STYLESHEET_SKIP_JS = """\
(function () {
  try {
    const proto = Bokeh.require("core/dom").InlineStyleSheet.prototype
    if (proto.__pedimpact_skip_same_css || typeof proto._update !== "function") return
    const update = proto._update
    proto._update = function (css) {
      if (this.el.textContent !== css) update.call(this, css)
    }
    proto.__pedimpact_skip_same_css = true
  } catch (error) {
    console.warn("pedimpact: stylesheet rewrite skip not installed", error)
  }
})()
"""


def js_files() -> dict[str, str]:
    """`pn.extension(js_files=...)` entries: the script above as a data URL (no file to
    serve, so no static route is needed)."""
    encoded = base64.b64encode(SAME_STYLESHEET_SKIP_JS.encode()).decode()
    return {"pedimpact-skip-same-css": f"data:text/javascript;base64,{encoded}"}
