"""The dashboard's entry point: ``panel serve dashboard/app.py`` (or ``make serve``).

Each browser session runs this file and so gets its own Dashboard and ImpactModel.
"""

import panel as pn

from dashboard.browser_fixes import js_files
from dashboard.session import session_page

pn.extension(design="bootstrap", notifications=False, js_files=js_files())

if pn.state.served:
    session_page().servable()
