"""The dashboard's entry point: ``panel serve dashboard/app.py`` (or ``make serve``).

Each browser session runs this file and so gets its own Dashboard and ImpactModel.
"""

import panel as pn

from dashboard.session import Dashboard

pn.extension(design="bootstrap", notifications=False)


def create_app():
    """A fresh page with its own model, for one session."""
    return Dashboard().page()


if pn.state.served:
    create_app().servable()
