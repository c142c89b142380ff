"""Colours and text sizes shared by every figure: Okabe-Ito (colour-blind safe), large type
for projection in a lecture hall."""

import numpy as np
from bokeh.core.properties import value
from bokeh.models import DataRange1d, Legend, LegendItem, Line, Patch, Text, VArea

OKABE_ITO = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky": "#56B4E9",
    "green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
}
CURRENT = OKABE_ITO["blue"]
MARKER = OKABE_ITO["vermillion"]
PIN_COLOURS = [OKABE_ITO[name] for name in ("orange", "green", "purple", "sky", "black")]
SHADE = "#999999"
REGION_COLOURS = {
    "bumper": "#999999",
    "bonnet": OKABE_ITO["green"],
    "windscreen": OKABE_ITO["sky"],
    "roof": OKABE_ITO["yellow"],
}
"""Colour of each struck region of a car profile, in the side view and the plots' bands."""
CAR_FILL = "#D9E6F2"
FONT = "'DejaVu Sans', 'Liberation Sans', Arial, sans-serif"
LABEL_SIZE = "15px"
TICK_SIZE = "13px"
TITLE_SIZE = "16px"


def label_glyph(x="x", y="y", **style) -> Text:
    """A Text glyph in the figures' font, its text from the source's `text` column."""
    return Text(x=x, y=y, text="text", text_font=value(FONT), **style)


def add_legend(fig, items: list[tuple[str | dict, object]], place: str = "center"):
    """A compact, half-transparent legend: in the top right corner of the frame ("center"),
    or beside it ("below", "right", …), where it covers no data."""
    legend = Legend(
        items=[LegendItem(label=label, renderers=[renderer]) for label, renderer in items],
        location="top_right",
        label_text_font_size="12px",
        background_fill_alpha=0.8,
        padding=4,
        spacing=0,
        glyph_height=14,
    )
    fig.add_layout(legend, place)
    return legend


COORDINATES = ("x", "y", "xs", "ys", "x0", "x1", "y0", "y1", "y2")
"""Names of the glyph properties that place a glyph (its data columns, when fields)."""
JOINED = (Line, Patch, VArea)
"""Glyphs drawn between rows: they need two rows to show anything."""


def _finite(value) -> bool:
    """A coordinate that can be drawn: a finite number, or a list holding one."""
    values = np.asarray(value, dtype=float).ravel()
    return bool(np.isfinite(values).any()) if values.size != 1 else bool(np.isfinite(values[0]))


def drawn_rows(renderer) -> int:
    """How many rows of a glyph renderer's source it draws: 0 when hidden, else the rows
    whose coordinates (the fields of its glyph) are all finite."""
    if not renderer.visible:
        return 0
    glyph, data = renderer.glyph, renderer.data_source.data
    columns = [
        data[spec]
        for name in COORDINATES
        if name in glyph.properties() and isinstance(spec := getattr(glyph, name), str)
    ]
    return sum(all(_finite(v) for v in row) for row in zip(*columns, strict=True))


def show_drawn_items(legend) -> None:
    """Show a legend's entries only for what the plot draws (each its swatch): an entry whose
    renderers are hidden or have nothing to draw is hidden."""
    for item in legend.items:
        item.visible = all(
            drawn_rows(r) >= (2 if isinstance(r.glyph, JOINED) else 1) for r in item.renderers
        )


def style_figure(fig) -> None:
    """Large, offline-safe type and a quiet grid on a Bokeh figure. Its auto-fitted ranges are not
    sent back to the server: each update of the curves had made the browser send the new
    start and end of three of them, three more messages per slider step."""
    fig.title.text_font_size = TITLE_SIZE
    fig.title.text_font = FONT
    for axis in (*fig.xaxis, *fig.yaxis):
        axis.axis_label_text_font_size = LABEL_SIZE
        axis.axis_label_text_font = FONT
        axis.axis_label_text_font_style = "normal"
        axis.major_label_text_font_size = TICK_SIZE
        axis.major_label_text_font = FONT
    fig.grid.grid_line_alpha = 0.4
    for fitted in (fig.x_range, fig.y_range):
        if isinstance(fitted, DataRange1d):
            fitted.syncable = False  # fitted to the data by the browser; nothing here reads it
    fig.toolbar.logo = None
    fig.outline_line_color = None
    fig.background_fill_color = "#FFFFFF"
    fig.border_fill_color = "#FFFFFF"
