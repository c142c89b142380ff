"""The page's design: Panel's Bootstrap look, without Bootstrap's 220 KB stylesheet inside
every component.

Panel's Bootstrap design puts bootstrap.min.css into the shadow root of every component
(81 on this page). The browser parses it once per root and matches its rules at every
restyle (what leaving it out saves is measured in docs/performance.md). Inside
a component our widgets are drawn by Panel's own stylesheets and its Bootstrap theme; what
they take from Bootstrap itself is its reboot (box sizing, headings, paragraphs, tables). So
each component gets just that part of the same file, as one small stylesheet shared by all
of them. The page itself (template, header, sidebar) still loads the whole of Bootstrap.

Each component also gets the project's own stylesheet (assets/dashboard.css), shared the same
way: CSS of the page cannot reach inside a component's shadow root, a component's own
stylesheets do. Its sizes are CSS custom properties (dashboard/style.py, Look.css), which
reach every shadow root below the component that sets them.
"""

from __future__ import annotations

import base64
from pathlib import Path

import panel as pn
from panel.io.resources import CSS_URLS
from panel.theme import Bootstrap

from model.shipped import ASSETS

from .internals import allowed, not_installed

BOOTSTRAP_URL = CSS_URLS["bootstrap5"]
BOOTSTRAP_FILE = Path(pn.__file__).parent / "dist/bundled/bootstrap5/css/bootstrap.min.css"
REBOOT_START, REBOOT_END = "*,::after,::before{box-sizing:border-box}", ".lead{"
"""Where Bootstrap 5's reboot begins and what follows it in bootstrap.min.css."""
PROJECT_CSS = ASSETS / "dashboard.css"


def css_url(css: str, name: str) -> str:
    """A stylesheet as a data URL. It ends in '#<name>.css' (a fragment, ignored by the
    browser) because Panel shares only stylesheets whose name ends in .css."""
    return f"data:text/css;base64,{base64.b64encode(css.encode()).decode()}#{name}.css"


def reboot_url(bootstrap_css: str) -> str | None:
    """Bootstrap's reboot from the text of bootstrap.min.css, as a data URL; None if the file
    does not have the expected shape."""
    start, end = bootstrap_css.find(REBOOT_START), bootstrap_css.find(REBOOT_END)
    if not 0 <= start < end:
        return None
    return css_url(bootstrap_css[start:end], "reboot")


def lean_reboot() -> str | None:
    """The reboot's data URL from Panel's bundled bootstrap.min.css, or None (said in the
    server's log) if the file cannot be read or has not the expected shape."""
    try:
        url = reboot_url(BOOTSTRAP_FILE.read_text(encoding="utf-8"))
    except OSError as error:
        not_installed("the lean Bootstrap design", f"{BOOTSTRAP_FILE.name}: {error.strerror}")
        return None
    if url is None:
        not_installed("the lean Bootstrap design", "no Bootstrap reboot in bootstrap.min.css")
    elif not callable(getattr(Bootstrap, "_get_modifiers", None)):
        not_installed("the lean Bootstrap design", "Panel's Design has no _get_modifiers")
        return None
    return url


PROJECT_STYLE = PROJECT_CSS.read_text(encoding="utf-8")
"""The project's stylesheet, put in every component; as text in the `stylesheets` of the
side view's own Bokeh widgets (dashboard/animation.py), which Panel's design does not reach."""


class LeanBootstrap(Bootstrap):
    """Bootstrap with the reboot, not the whole of Bootstrap, in each component, and the
    project's stylesheet after Panel's own. It overrides Panel's (private)
    `Design._get_modifiers`, passing its arguments through; without the reboot (not found,
    or internals off) each component keeps the whole of Bootstrap
    (tests/dashboard/test_page_document.py checks the reboot is used)."""

    reboot = lean_reboot() if allowed("lean_design") else None
    project = css_url(PROJECT_STYLE, "pedimpact")

    @classmethod
    def _get_modifiers(cls, *args, **kwargs):
        modifiers, child_modifiers = super()._get_modifiers(*args, **kwargs)
        if "stylesheets" in modifiers:
            sheets = modifiers["stylesheets"]
            if cls.reboot is not None:
                sheets = [cls.reboot if sheet == BOOTSTRAP_URL else sheet for sheet in sheets]
            modifiers["stylesheets"] = [*sheets, cls.project]
        return modifiers, child_modifiers


PAGE_DESIGN = LeanBootstrap if allowed("lean_design") else Bootstrap
"""The design of the page and of every component: Panel's Bootstrap, lean if it can be, with
the project's stylesheet in every component; Panel's own without internals."""
