"""The dashboard's entry point: ``panel serve dashboard/app.py`` (or ``make serve``).

Each browser session runs this file and so gets its own page, Dashboard and ImpactModel
(dashboard/page.py).
"""

import os

# Bokeh checks every new session's document for mistakes, 0.1-0.4 s per page load; the
# tests check the page's document once instead (tests/dashboard/test_page_document.py).
os.environ.setdefault("BOKEH_VALIDATE_DOC", "false")

import panel as pn
from panel.io.location import Location

from dashboard import car_shape, page, playback
from dashboard.browser_fixes import js_files
from dashboard.design import PAGE_DESIGN
from dashboard.page import SessionPage

pn.extension(
    notifications=False,
    js_files={
        **js_files(),
        **car_shape.js_files(),
        **playback.js_files(),
        **page.js_files(),
    },
)
pn.config.design = PAGE_DESIGN  # every component is made with it (dashboard/design.py)

if __name__.startswith("bokeh_app"):  # run by the server (pn.state.served walks the stack)
    # one walk over the page's models for all the template's roots, not one per root
    with pn.state.curdoc.models.freeze():
        SessionPage().template.servable(location=Location())  # dashboard/page.py says why
