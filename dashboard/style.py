"""Colours and text sizes shared by every figure: Okabe-Ito (colour-blind safe), large type
for projection in a lecture hall; the page's two looks (normal and presenting) in one place."""

import weakref
from dataclasses import dataclass, replace

import numpy as np
from bokeh.core.properties import value
from bokeh.models import (
    AllLabels,
    Axis,
    DataRange1d,
    GlyphRenderer,
    Label,
    Legend,
    LegendItem,
    Line,
    NoOverlap,
    Patch,
    Span,
    Text,
    VArea,
)

from .design import PROJECT_STYLE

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
PIN_DASHES = {
    "#A66F00": [8, 4],  # Okabe-Ito orange, darkened to 4.2:1 on white
    OKABE_ITO["green"]: [2, 3],  # 3.4:1
    OKABE_ITO["purple"]: [10, 3, 2, 3],  # 3.1:1
    "#7A6E00": [4, 2],  # Okabe-Ito yellow, darkened to 5.2:1
    OKABE_ITO["black"]: [14, 3, 2, 3, 2, 3],
}
"""The pins' colours, each with its own dash pattern [px on, px off, ...]: a pin is told by its
line style as well as its colour, and every pin's line has at least 3:1 contrast on the
plots' white (WCAG 1.4.1 and 1.4.11)."""
PIN_COLOURS = list(PIN_DASHES)
SHADE = "#999999"
REGION_COLOURS = {
    "bumper": "#999999",
    "bonnet": OKABE_ITO["green"],
    "windscreen": OKABE_ITO["sky"],
    "roof": OKABE_ITO["yellow"],
}
"""Colour of each struck region of a car profile, in the side view and the plots' bands."""
INSIDE_CAR = OKABE_ITO["vermillion"]
"""The body in the frames where it is inside the car, and the speeds where it goes deeper
than model.penetration.WARNING_DEPTH."""
CAR_FILL = "#D9E6F2"
FONT = "'DejaVu Sans', 'Liberation Sans', Arial, sans-serif"


@dataclass(frozen=True)
class Look:
    """Sizes of the page's text [px] and its strokes: HTML text (readout, labels of the
    controls, notes), the figures' tick labels, axis titles, titles, legends and the labels
    inside the plots, and `stroke`, the factor on every line width and marker size."""

    text: float
    tick: float
    axis: float
    title: float
    legend: float
    label: float
    stroke: float
    readout_width: float
    """Width of the column of the readout and the animation's buttons [px]."""
    y_ticks: int
    """How many ticks the figures' y axes aim at: fewer in large type."""
    side_height: int
    """Smallest height of the side view [px], its strip below the ground still taller than
    the contact label's line: the plots get the rest of the window."""
    plot_height: int
    """Smallest height of each of the four plots [px], title and axis included: at 1366 ×
    768 the side view and the four plots fill the window with no scroll."""
    plot_width: float
    """Smallest width of each of the four plots [px] when two stand side by side at the
    readout's left, its title whole beside its y axis (dashboard/board.py `wide_tab`)."""

    def scaled(self, factor: float) -> "Look":
        """The same look with all text, the readout's column and the plots' smallest width
        `factor` times larger."""
        sizes = ("text", "tick", "axis", "title", "legend", "label", "readout_width", "plot_width")
        return replace(self, **{name: round(getattr(self, name) * factor) for name in sizes})

    def css(self) -> dict[str, str]:
        """The CSS custom properties the stylesheets size the page's text by (assets/
        dashboard.css); set on a component, they reach into every shadow root inside it."""
        return {"--pi-text": f"{self.text}px", "--pi-title": f"{self.title}px"}

    def layout_css(self) -> dict[str, str]:
        """The CSS custom properties the collision tab's grid is sized by (COLLISION_CSS in
        dashboard/board.py)."""
        return {
            "--pi-side-height": f"{self.side_height}px",
            "--pi-plot-height": f"{self.plot_height}px",
            "--pi-readout-width": f"{round(self.readout_width)}px",
        }


NORMAL = Look(
    text=15,
    tick=14,
    axis=15,
    title=16,
    legend=14,
    label=14,
    stroke=1.0,
    readout_width=350,
    y_ticks=4,
    side_height=216,
    plot_height=220,
    plot_width=250,
)
"""The page at a desk: no text under 14 px."""
PRESENTING = Look(
    text=18,
    tick=17,
    axis=19,
    title=18,
    legend=18,
    label=18,
    stroke=1.5,
    readout_width=380,
    y_ticks=3,
    side_height=262,
    plot_height=193,
    plot_width=330,  # "Where: head contact C_h" in 18 px bold is 253 px
)
"""The page projected in a lecture hall: no text under 18 px, ticks 16 px or more."""
TEXT_STEPS = (1.0, 1.15, 1.3, 1.5)
"""The factors of the A−/A+ text-size control, on either look (none below 1: no smaller
text than the looks' floors)."""


def look_for(presenting: bool, text_step: int) -> Look:
    """The look of the page in a mode, its text scaled by TEXT_STEPS[text_step]."""
    return (PRESENTING if presenting else NORMAL).scaled(TEXT_STEPS[text_step])


_BASE_STROKES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
"""Each glyph's own line width or marker size, as made: the looks scale it."""


def figure_parts(fig) -> list:
    """The models of a figure that the looks style: its renderers, and the axes, legends,
    labels and spans laid out in and around its frame. Read from the figure's own lists:
    `fig.references()`, a walk over every model the figure refers to, found the same ones
    (tests/dashboard/test_look.py) at many times the cost, once per figure and look."""
    return [*fig.renderers, *fig.left, *fig.right, *fig.above, *fig.below, *fig.center]


def apply_look(fig, look: Look, models: list | None = None) -> None:
    """Put a look's sizes on a figure's Bokeh models (so that its saved images carry them):
    title, axis titles and tick labels, legends, the labels inside it and, times
    `look.stroke`, the line widths and marker sizes its glyphs were made with. `models` are
    the figure's parts (`figure_parts`) when the caller has them."""
    models = figure_parts(fig) if models is None else models
    fig.title.text_font_size = f"{look.title}px"
    for axis in of_type(models, Axis):
        axis.axis_label_text_font_size = f"{look.axis}px"
        axis.major_label_text_font_size = f"{look.tick}px"
    for axis in fig.left:
        if "desired_num_ticks" in axis.ticker.properties():  # not a categorical axis
            axis.ticker.desired_num_ticks = look.y_ticks
    for legend in of_type(models, Legend):
        legend.update(label_text_font_size=f"{look.legend}px", glyph_height=round(look.legend))
    for label in of_type(models, Label):
        label.text_font_size = f"{look.label}px"
    strokes = [renderer.glyph for renderer in of_type(models, GlyphRenderer)]
    for glyph in [*strokes, *of_type(models, Span)]:
        if isinstance(glyph, Text):
            glyph.text_font_size = f"{look.label}px"
            continue
        for name in ("line_width", "size"):
            own = getattr(glyph, name, None)
            if not isinstance(own, (int, float)):  # a field, or no such property
                continue
            base = _BASE_STROKES.setdefault(glyph, {}).setdefault(name, own)
            setattr(glyph, name, base * look.stroke)


def of_type(models, kind) -> list:
    """The models of a Bokeh type among `models` (as `fig.select(type=kind)`, without its
    walk over the figure's models)."""
    return [model for model in models if isinstance(model, kind)]


def label_glyph(x="x", y="y", **style) -> Text:
    """A Text glyph in the figures' font, its text from the source's `text` column."""
    return Text(x=x, y=y, text="text", text_font=value(FONT), **style)


def add_legend(fig, items: list[tuple[str | dict, object]], place: str = "center"):
    """A compact, half-transparent legend: in the top right corner of the frame ("center"),
    or beside it ("below", "right", …), where it covers no data."""
    legend = Legend(
        items=[LegendItem(label=label, renderers=[renderer]) for label, renderer in items],
        location="top_right",
        label_text_font_size=f"{NORMAL.legend}px",
        background_fill_alpha=0.8,
        padding=4,
        spacing=0,
        glyph_height=round(NORMAL.legend),
    )
    if place != "center":  # a band of its own beside the frame: no more of it than the entries
        legend.update(margin=0, padding=2, background_fill_alpha=0, border_line_alpha=0)
    fig.add_layout(legend, place)
    return legend


ROW_LEGEND_CSS = """
:host { max-width: 100%; }
.bk-grid {
  display: flex; flex-wrap: wrap; justify-content: center; width: auto; column-gap: 0.7em;
}
"""
"""A legend's entries on as many lines as they need within its band's width (the frame's,
beside it), not one row wider than a narrow plot: BokehJS lays a legend out as a CSS grid of
`ncols` columns in its element (class `bk-grid`), here a wrapping row instead."""


def row_legend(fig, items: list[tuple[str | dict, object]], place: str) -> Legend:
    """A legend in a band beside the frame ("above", "below"), its entries side by side and
    wrapped onto further lines when the frame is too narrow for them in one
    (ROW_LEGEND_CSS): each entry stays whole, with its swatch, and the band as tall as its
    lines (BokehJS measures the legend's element)."""
    legend = add_legend(fig, items, place)
    legend.update(orientation="horizontal", stylesheets=[ROW_LEGEND_CSS])
    return legend


COORDINATES = ("x", "y", "xs", "ys", "x0", "x1", "y0", "y1", "y2")
"""Names of the glyph properties that place a glyph (its data columns, when fields)."""
JOINED = (Line, Patch, VArea)
"""Glyphs drawn between rows: they need two rows to show anything."""


def _finite(value) -> bool:
    """A coordinate that can be drawn: a finite number, or a list holding one."""
    values = np.asarray(value, dtype=float).ravel()
    return bool(np.isfinite(values).any()) if values.size != 1 else bool(np.isfinite(values[0]))


def finite_rows(column) -> np.ndarray:
    """Per row of a coordinate column, whether it can be drawn (`_finite`), in one array
    operation unless the rows are lists of different lengths (a multi-line's)."""
    try:
        values = np.asarray(column, dtype=float)
    except ValueError:  # ragged
        return np.array([_finite(value) for value in column], dtype=bool)
    if values.ndim <= 1:
        return np.isfinite(values.ravel())
    return np.isfinite(values.reshape(len(values), -1)).any(axis=1)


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
    if not columns:
        return 0
    return int(np.logical_and.reduce([finite_rows(column) for column in columns]).sum())


def show_drawn_items(legend) -> None:
    """Show a legend's entries only for what the plot draws (each its swatch): an entry whose
    renderers are hidden or have nothing to draw is hidden."""
    for item in legend.items:
        item.visible = all(
            drawn_rows(r) >= (2 if isinstance(r.glyph, JOINED) else 1) for r in item.renderers
        )


TICK_LABEL_GAP_PX = 3
"""Least gap [px] between two tick labels drawn on an axis."""


def style_figure(fig) -> None:
    """Large, offline-safe type (the NORMAL look) and a quiet grid on a Bokeh figure. Its
    auto-fitted ranges are not sent back to the server: each update of the curves had made
    the browser send the new start and end of three of them, three more messages per slider
    step."""
    fig.title.text_font = FONT
    models = figure_parts(fig)
    no_overlap = None  # one policy for the figure's axes: one model fewer to build and send
    for axis in of_type(models, Axis):
        axis.axis_label_text_font = FONT
        axis.axis_label_text_font_style = "normal"
        axis.major_label_text_font = FONT
        # a tick label that would touch the one before is left out, not drawn over it (car
        # mass's 1000-5000 kg ran together on the narrow wrap-around plot)
        if isinstance(axis.major_label_policy, AllLabels):  # not one the figure chose
            no_overlap = no_overlap or NoOverlap(min_distance=TICK_LABEL_GAP_PX)
            axis.major_label_policy = no_overlap
    apply_look(fig, NORMAL, models)
    fig.grid.grid_line_alpha = 0.4
    for fitted in (fig.x_range, fig.y_range):
        if isinstance(fitted, DataRange1d):
            fitted.syncable = False  # fitted to the data by the browser; nothing here reads it
    fig.toolbar.logo = None
    fig.toolbar.stylesheets = [PROJECT_STYLE]  # the project's focus ring on the tool buttons
    fig.outline_line_color = None
    fig.background_fill_color = "#FFFFFF"
    fig.border_fill_color = "#FFFFFF"
