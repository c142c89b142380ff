"""Exports for slides: each plot and the side view as PNG (at twice the screen's pixels) or
SVG, saved by the browser at once (dashboard/figure_export.js), and the animation as an
animated GIF made on the server (dashboard/animation_file.py); every file named after what
it shows and the inputs of the page's link."""

from __future__ import annotations

import re
from pathlib import Path

from bokeh.layouts import row
from bokeh.models import Button, CustomJS, Select

from .design import PROJECT_STYLE
from .plots import PIN_KEY, SAVED_KEY, TOOLBAR_SAVE

EXPORT_JS = Path(__file__).with_name("figure_export.js").read_text(encoding="utf-8")
"""The browser's save of one figure (dashboard/figure_export.js)."""
MAX_INPUT_CHARS = 80
"""Longest part of a file name that names the inputs [characters]."""
FIGURES = {
    "side-view": "Side view",
    "where-C_h": "Where: C_h",
    "when-t_hc": "When: t_hc",
    "how-hard-V_t": "How hard: V_t / V_ci",
    "wrap-around-WAD": "Wrap-around WAD",
}
"""What each saved figure is called in its file's name, and in the menu."""


def inputs_in_name(link: str) -> str:
    """The inputs of a page's link (its query string) as a part of a file name: characters
    other than letters, digits, '.', '=' and '-' become '_', at most MAX_INPUT_CHARS;
    'default' for the default inputs."""
    text = re.sub(r"[^A-Za-z0-9.=-]+", "_", link.replace("%2F", "/")).strip("_")
    return text[:MAX_INPUT_CHARS] or "default"


def file_name(what: str, link: str, extension: str) -> str:
    """'pedimpact_side-view_braking=7.85.png': what the file shows, then its inputs."""
    return f"pedimpact_{what}_{inputs_in_name(link)}.{extension}"


class FigureExport:
    """A menu of the figures and two buttons, PNG and SVG: the browser saves the chosen
    figure at once, with nothing sent to the server. `figures`: the Bokeh figure of each
    FIGURES name. A figure's own toolbar button TOOLBAR_SAVE saves that figure as the PNG
    button does, under the same name: Bokeh's own save tool drew the plot's own key only."""

    def __init__(self, figures: dict):
        self.choice = Select(
            title="Save a figure for slides",
            options=[(name, label) for name, label in FIGURES.items()],
            value=next(iter(FIGURES)),
            tags=["default"],
            syncable=False,
            sizing_mode="stretch_width",
            name="export-choice",
            stylesheets=[PROJECT_STYLE],  # Bokeh's own widget: the project's focus ring
        )
        self.buttons = {}
        for extension in ("png", "svg"):
            button = Button(
                label=f"⬇ {extension.upper()}",
                width=70,
                name=f"export-{extension}",
                stylesheets=[PROJECT_STYLE],
            )
            button.js_on_event("button_click", self._saving(figures, extension))
            self.buttons[extension] = button
        for name, fig in figures.items():
            for tool in fig.toolbar.tools:
                if tool.name == TOOLBAR_SAVE:
                    tool.callback = self._saving({name: fig}, "png", name)
        self.layout = row(
            self.choice, *self.buttons.values(), sizing_mode="stretch_width", align="end"
        )

    def _saving(self, figures: dict, extension: str, chosen: str | None = None) -> CustomJS:
        """The browser's save (EXPORT_JS) of one of `figures` as `extension`: the figure
        named `chosen`, or the menu's choice."""
        args = {
            "figures": figures,
            "choice": self.choice,
            "chosen": chosen,
            "format": extension,
            "saved_keys": [PIN_KEY, SAVED_KEY],
        }
        return CustomJS(args=args, code=EXPORT_JS)

    def name_inputs(self, link: str) -> None:
        """Name the files after the inputs of this link."""
        self.choice.tags = [inputs_in_name(link)]
