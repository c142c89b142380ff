"""The four live plots against impact speed (or another input: dashboard/xaxis.py), fed by
ColumnDataSources updated in place."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from bokeh.models import (
    ColumnDataSource,
    CustomAction,
    CustomJSTickFormatter,
    FixedTicker,
    HoverTool,
    HSpan,
    Label,
    Line,
    LinearAxis,
    MultiLine,
    Node,
    NoOverlap,
    Range1d,
    Scatter,
    Span,
    VArea,
    VStrip,
)
from bokeh.plotting import figure

from model import ImpactCurves, ImpactModel, ImpactResult
from model.penetration import WARNING_DEPTH
from model.solution import CAR_STOPPED, CONTACT, NO_CONTACT, ON_GROUND, OUTSIDE_MODEL
from model.uncertainty import Bands

from .describe import curve_description, figure_labels
from .layers import Layers
from .sources import replace_data
from .steps import INPUT_STEPS, SPEED_STEP, decimals
from .style import (
    CURRENT,
    FONT,
    INSIDE_CAR,
    MARKER,
    PIN_DASHES,
    REGION_COLOURS,
    SHADE,
    add_legend,
    row_legend,
    show_drawn_items,
    style_figure,
)
from .units import MS_PER_S, speed_in
from .xaxis import SPEED_AXIS, STATURE_AXIS, X_AXES, x_in, x_title, x_unit, x_values

WRAP_MODES = {"distance": "WAD (m)", "ratio": "WAD / height"}
HEAD_TEST_ZONES = (1.0, 1.5, 1.7, 2.1)
"""Wrap-around distances [m] bounding the child and adult head-test zones of
pedestrian-protection test protocols (WAD 1000, 1500, 1700 and 2100 mm)."""


@dataclass(frozen=True)
class PlotSpec:
    key: str
    title: str
    y_label: str
    unit: str
    digits: int
    words: str | None = None
    """What the plot shows in words (its description, the data table's header), when its
    title, kept short for a narrow plot, gives only symbols; else the title's part after
    its colon."""
    scale: float = 1.0
    """The plotted value per model value: the model's output [SI] times `scale` is in
    `unit` (t_hc in ms, as the readout gives it)."""


PLOTS = (
    # titles short enough for a plot 300 px wide (two beside the readout at 1366 × 768)
    PlotSpec("C_h", "Where: head contact C_h", "C_h (m)", "m", 3),
    PlotSpec("t_hc", "When: head contact t_hc", "t_hc (ms)", "ms", 1, scale=MS_PER_S),
    PlotSpec("V_t_ratio", "How hard: V_t / V_ci", "V_t / V_ci", "", 2, "Head / car speed"),
    PlotSpec("wrap", "Wrap-around distance", "WAD (m)", "m", 3),
)
KEYS = tuple(spec.key for spec in PLOTS)
SCALES = {spec.key: spec.scale for spec in PLOTS}
"""The plotted value per model value, per plot (PlotSpec.scale)."""
LEGEND_PLOT = "V_t_ratio"
"""The plot whose key names the current curve, the grey bands and the hatching."""
REGION_LEGEND_PLOT = "C_h"
"""The plot whose key names the struck regions' shades (where the head strikes)."""
SPREAD_LEGEND_PLOT = "t_hc"
"""The plot whose key names the Monte Carlo bands. The key is shared out among three plots so
that each plot's band above its frame holds few entries and, wrapped, takes few lines."""
KEYBOARD_TOOLS = "pan,wheel_zoom,box_zoom,reset,zoom_in,zoom_out"
"""The tools of a plot: pan and the zooms by pointer, and zoom in, zoom out and reset as
buttons the keyboard presses too (docs/accessibility.md)."""
TOOLBAR_SAVE = "toolbar-save"
"""Name of each plot's toolbar button that saves it (dashboard/exports.py FigureExport)."""
PIN_KEY = "pin-key"
"""Name of each plot's legend of the pins, which only a saved image shows."""
SAVED_KEY = "saved-key"
"""Name of each plot's legend of the entries the other plots' keys name for it (the current
curve, the grey bands, the hatching, the struck regions, the Monte Carlo bands), which only
a saved image shows: a plot saved alone names every line it draws."""


def wrap_values(curves: ImpactCurves | ImpactResult, mode: str):
    """The wrap-around column in the chosen mode: distance [m] or ratio to height [1]."""
    return curves.wrap_distance if mode == "distance" else curves.wrap_ratio


def curve_columns(curves: ImpactCurves, unit: str, mode: str) -> dict:
    """Columns of a curve source: the x values (`x_values`: speed in the display unit, or
    the swept input's values) in the column named "speed", and one column per plot."""
    return {"speed": x_values(curves, unit), **plotted_values(curves, mode)}


def plotted_values(values: ImpactCurves | ImpactResult, mode: str) -> dict:
    """Each plot's value (or array) of `values` in the plot's unit (PlotSpec.scale)."""
    outputs = {
        "C_h": values.C_h,
        "t_hc": values.t_hc,
        "V_t_ratio": values.V_t_ratio,
        "wrap": wrap_values(values, mode),
    }
    return {key: np.multiply(outputs[key], SCALES[key]) for key in KEYS}


SPREADS = (
    (0.05, 0.95, 0.15, "/", "5–95 % of sampled"),
    (0.25, 0.75, 0.3, None, "25–75 % of sampled"),
)
"""The Monte Carlo bands drawn: (low level, high level, fill alpha, hatch pattern, legend
label); the outer band is hatched, so the two differ by more than their shade."""


def spread_column(key: str, level: float) -> str:
    return f"{key}_{round(level * 100):02d}"


def spread_columns(bands: Bands | None, unit: str, mode: str) -> dict:
    """Columns of the Monte Carlo band source: the x (the bands' input: speed in the display
    unit, another input in its own) and, per plot, the SPREADS quantile curves; all empty
    when there are no bands."""
    levels = sorted({level for low, high, *_ in SPREADS for level in (low, high)})
    if bands is None:
        return {"speed": [], **{spread_column(k, q): [] for k in KEYS for q in levels}}
    # each plot shows the output of its own name, but the wrap plot (by mode)
    outputs = {key: key for key in KEYS} | {
        "wrap": "wrap_distance" if mode == "distance" else "wrap_ratio"
    }
    return {
        "speed": x_in(bands.over, bands.values, unit),
        **{
            spread_column(key, level): bands.quantile(output, level) * SCALES[key]
            for key, output in outputs.items()
            for level in levels
        },
    }


def no_contact_bands(curves: ImpactCurves, unit: str) -> dict:
    """Intervals of x without a valid head contact, as vstrip edges in the x unit."""
    return x_bands(curves, unit, ~curves.head_contact)


def penetration_bands(curves: ImpactCurves, unit: str) -> dict:
    """Intervals of x where the body passes more than WARNING_DEPTH into the car before
    the head strikes (the model's limit), as vstrip edges in the x unit."""
    return x_bands(curves, unit, curves.body_penetration > WARNING_DEPTH)


def x_bands(curves: ImpactCurves, unit: str, bad: np.ndarray) -> dict:
    """The runs of x where `bad` holds, as vstrip edges in the x unit."""
    x = x_values(curves, unit)
    if not bad.any():
        return {"x0": [], "x1": []}
    edges = np.diff(np.concatenate([[0], bad.astype(int), [0]]))
    starts, stops = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0] - 1
    step = np.median(np.diff(x)) / 2 if x.size > 1 else 0.5
    return {"x0": x[starts] - step, "x1": x[stops] + step}


def region_bands(curves: ImpactCurves, unit: str) -> dict:
    """Intervals of x by struck region of a car profile (none on the secant line), as
    vstrip edges in the x unit with each region's colour and name."""
    speed = x_values(curves, unit)
    region = np.where(np.isin(curves.region, list(REGION_COLOURS)), curves.region, "")
    change = np.nonzero(region[1:] != region[:-1])[0] + 1
    starts, stops = np.concatenate([[0], change]), np.concatenate([change, [region.size]]) - 1
    keep = region[starts] != ""
    starts, stops = starts[keep], stops[keep]
    step = np.median(np.diff(speed)) / 2 if speed.size > 1 else 0.5
    names = region[starts].tolist()
    return {
        "x0": speed[starts] - step,
        "x1": speed[stops] + step,
        "colour": [REGION_COLOURS[name] for name in names],
        "label": names,  # in the "Where" plot's key: where the head strikes
    }


INSIDE_LABEL = f"body > {100 * WARNING_DEPTH:.0f} cm inside the car"
"""Legend entry of the `penetration_bands` strips."""


def inside_car_strip() -> VStrip:
    """Hatched strips in INSIDE_CAR over the speeds of `penetration_bands`."""
    return VStrip(
        x0="x0",
        x1="x1",
        fill_alpha=0,
        line_alpha=0,
        hatch_pattern="/",
        hatch_color=INSIDE_CAR,
        hatch_alpha=0.4,
        hatch_scale=14,
        hatch_weight=1.5,
    )


NO_CONTACT_NOTE = "No head contact for these inputs"
EMPTY_NOTES = {
    NO_CONTACT: NO_CONTACT_NOTE,
    CAR_STOPPED: "The car stops before the head reaches it",
    ON_GROUND: "The head reaches the ground before the car",
    OUTSIDE_MODEL: "Outside the model for these inputs",
}
"""Why a plot is empty, in short, when every speed has that status."""


def empty_note(curves: ImpactCurves) -> str:
    """Why the curves have no head contact at any speed, in a few words for the plots: the
    status all speeds share (bonnet edge above the c.g. named as such), else no contact."""
    if np.all(np.asarray(curves.h) <= 0):
        return "Bonnet edge above the c.g.: outside the model"
    statuses = set(curves.status.tolist()) - {CONTACT}
    if len(statuses) != 1:
        return NO_CONTACT_NOTE
    return EMPTY_NOTES.get(statuses.pop(), NO_CONTACT_NOTE)


def extent_columns(curves: ImpactCurves, reference: ImpactCurves, unit: str, mode: str) -> dict:
    """Two points spanning the x values of `curves` and, per plot, the lowest and highest
    value of `reference` (curves with head contact): the plots' y ranges fit them when the
    curves themselves hold no number, so that an empty plot keeps its axes."""
    low, high = x_values(curves, unit)[[0, -1]]
    values = curve_columns(reference, unit, mode)
    return {
        "speed": [float(low), float(high)],
        **{key: [float(np.nanmin(values[key])), float(np.nanmax(values[key]))] for key in KEYS},
    }


def zone_lines(mode: str, stature: float) -> dict:
    """The head-test zone boundaries on the wrap-around plot, in its mode, with their labels
    (shown on the plot's right axis, outside the data: dashboard/plots.py ZONE_LABEL_JS)."""
    scale = 1.0 if mode == "distance" else 1.0 / stature
    return {
        "y": [wad * scale for wad in HEAD_TEST_ZONES],
        "text": [f"WAD {wad * 1000:.0f}" for wad in HEAD_TEST_ZONES],
    }


def zones_hold(axis: str, mode: str) -> bool:
    """Whether the head-test zones are level lines on the wrap-around plot: not for WAD /
    height against the pedestrian's height, where each x has its own height."""
    return not (mode == "ratio" and axis == STATURE_AXIS)


ZONE_LABEL_JS = """
const ys = zones.data.y
let best = -1
for (let i = 0; i < ys.length; i++)
  if (best < 0 || Math.abs(ys[i] - tick) < Math.abs(ys[best] - tick)) best = i
return best < 0 ? '' : zones.data.text[best]
"""
"""Tick formatter of the zones' axis: each tick (a zone line) named by its zone."""


def plot_quantity(spec: PlotSpec, mode: str) -> tuple[str, str]:
    """What a plot shows, in words for its description, and its unit (the wrap-around plot's
    by its mode): 'Head contact distance C_h', 'm'."""
    if spec.key == "wrap" and mode == "ratio":
        return "Wrap-around ratio WAD / height", ""
    words = spec.words or spec.title.split(": ")[-1]
    return words[0].upper() + words[1:], spec.unit


def plot_description(
    spec: PlotSpec, columns: dict, marker: dict, unit: str, mode: str, axis: str = SPEED_AXIS
) -> str:
    """The description of one plot from its curve's and marker's columns (curve_columns and
    CurvePlots.show_marker; their "speed" column holds the x input `axis`), speeds in the
    display `unit`."""
    quantity, y_unit = plot_quantity(spec, mode)
    return curve_description(
        quantity,
        columns["speed"],
        columns[spec.key],
        x_unit(axis, unit),
        y_unit,
        max(spec.digits - 1, 2),
        (marker["speed"][0], marker[spec.key][0]),
        X_AXES[axis].lower(),
    )


class CurvePlots:
    """Four figures sharing one x-axis (impact speed, or the input `axis` names): the current
    curve (solid), pinned curves (dashed), the current value of the x input (marker and
    vertical line), and grey bands where there is no head contact or the setting is outside
    the model. A plot without any value keeps its axes (on the ranges of the last curves with
    head contact) and says why in its centre."""

    def __init__(self, height: int = 130):
        empty = {name: [] for name in ("speed", *KEYS)}
        self.curve = ColumnDataSource(data=dict(empty), name="curve")
        self.marker = ColumnDataSource(data=dict(empty), name="marker")
        self.bands = ColumnDataSource(data={"x0": [], "x1": []}, name="bands")
        self.inside = ColumnDataSource(data={"x0": [], "x1": []}, name="inside-car")
        self.regions = ColumnDataSource(
            data={"x0": [], "x1": [], "colour": [], "label": []}, name="regions"
        )
        self.zones = ColumnDataSource(data={"y": [], "text": []}, name="zones")
        self.zone_ticks = FixedTicker(ticks=[])
        self.pins = ColumnDataSource(
            data={"xs": [], "label": [], "colour": [], "dash": [], **{k: [] for k in KEYS}},
            name="pins",
        )
        self.spread = ColumnDataSource(data=spread_columns(None, "m/s", "distance"), name="spread")
        self.extent = ColumnDataSource(data=dict(empty), name="extent")
        self.min_height = height
        self.x_range = Range1d(2.0, 25.0)
        self.figures = {}
        self.hovers = {}
        self.spans = []
        self.notes = {}
        self.legends = {}  # the keys above the frames, by plot
        self.saved_keys = {}  # the keys of the entries other plots name, by plot (SAVED_KEY)
        self.layers: dict[str, Layers] = {}  # each figure's renderers, by plot
        self._bands_shown = False  # the Monte Carlo bands drawn: the regions' strips paler
        self._reference = None  # the last curves with head contact
        self.axis = SPEED_AXIS  # the input the curves run over (dashboard/xaxis.py)
        self._columns = None  # the current curve's columns, for the descriptions
        for spec in PLOTS:
            self.figures[spec.key] = self._figure(spec, height)

    def _figure(self, spec: PlotSpec, height: int):
        fig = figure(
            title=spec.title,
            height=height,
            min_height=height,
            sizing_mode="stretch_both",
            x_range=self.x_range,
            # zoom in and out are buttons: the keyboard zooms with them (in the "⋯" menu of a
            # toolbar too short for them), Reset takes the plot back
            tools=KEYBOARD_TOOLS,
            toolbar_location="right",
            output_backend="canvas",
            name=f"plot-{spec.key}",
        )
        # the toolbar's save: the side bar's PNG export of this plot, with every key its
        # lines need (dashboard/exports.py gives it its action)
        fig.add_tools(CustomAction(icon="save", description="Save", name=TOOLBAR_SAVE))
        layers = self.layers[spec.key] = Layers(fig)
        layers.glyph("regions", self.regions, self._region_strip, later=True)
        layers.glyph(
            "strips",
            self.bands,
            lambda: VStrip(x0="x0", x1="x1", fill_color=SHADE, fill_alpha=0.3, line_alpha=0),
            later=True,
        )
        layers.glyph("inside", self.inside, inside_car_strip, later=True)
        if spec.key == "wrap":
            fig.y_range.range_padding = 0.1
            layers.glyph(
                "zones", self.zones, lambda: HSpan(y="y", line_color="#4D4D4D", line_dash="dotdash")
            )
            # the zones named beside the frame, level with their lines: never on a curve
            zone_axis = LinearAxis(
                ticker=self.zone_ticks,
                formatter=CustomJSTickFormatter(args={"zones": self.zones}, code=ZONE_LABEL_JS),
                major_label_text_color="#4D4D4D",
                # a zone's name that would touch its neighbour's is left out (a short plot)
                major_label_policy=NoOverlap(min_distance=2),
                axis_line_color=None,
                major_tick_line_color="#4D4D4D",
                minor_tick_line_color=None,
                name="zone-axis",
            )
            fig.add_layout(zone_axis, "right")
        for low, high, alpha, hatch, _ in SPREADS:
            layers.glyph(
                f"spread {low}",
                self.spread,
                lambda low=low, high=high, alpha=alpha, hatch=hatch: VArea(
                    x="speed",
                    y1=spread_column(spec.key, low),
                    y2=spread_column(spec.key, high),
                    fill_color=CURRENT,
                    fill_alpha=alpha,
                    hatch_pattern=hatch,
                    hatch_color=CURRENT,
                    hatch_alpha=0.35,
                ),
                later=True,
            )
        layers.glyph(
            "pins",
            self.pins,
            lambda: MultiLine(
                xs="xs", ys=spec.key, line_color="colour", line_dash="dash", line_width=2.5
            ),
            later=True,
        )
        line = layers.glyph(
            "current",
            self.curve,
            lambda: Line(x="speed", y=spec.key, line_width=3.5, line_color=CURRENT),
        )
        layers.glyph(
            "marker",
            self.marker,
            lambda: Scatter(x="speed", y=spec.key, size=13, fill_color=MARKER, line_color="white"),
        )
        # never drawn; its two points hold the y range up when nothing else has a number
        layers.glyph(
            "extent", self.extent, lambda: Scatter(x="speed", y=spec.key), later=True, visible=False
        )
        span = Span(dimension="height", line_color=MARKER, line_dash="dotted", line_width=2)
        fig.add_layout(span)
        self.spans.append(span)
        centre = Node(target="frame", symbol="center")
        note = self.notes[spec.key] = Label(
            name=f"note-{spec.key}",
            x=centre,
            y=centre,
            anchor="center",
            text="",
            visible=False,
            text_font=FONT,
            text_color="#333333",
            background_fill_color="white",
            background_fill_alpha=0.85,
            padding=4,
        )
        fig.add_layout(note)
        hover = HoverTool(renderers=[line], mode="vline")
        fig.add_tools(hover)
        self.hovers[spec.key] = (hover, spec)
        fig.left[0].axis_label = spec.y_label
        fig.xaxis.axis_label = "Impact speed (m/s)"
        style_figure(fig)
        # the key above the frames, where it covers no curve, each entry on one plot; the
        # pins' key is a list in the side bar (board.py)
        entries = {
            LEGEND_PLOT: [
                ("current", "current"),
                ("no head contact", "strips"),
                (INSIDE_LABEL, "inside"),
            ],
            REGION_LEGEND_PLOT: [({"field": "label"}, "regions")],
            SPREAD_LEGEND_PLOT: [(label, f"spread {low}") for low, _, _, _, label in SPREADS],
        }
        if spec.key in entries:
            self.legends[spec.key] = layers.key(row_legend(fig, [], "above"), entries[spec.key])
        # the entries the page shows once, in the other plots' keys: in a saved image only
        others = [item for key, group in entries.items() if key != spec.key for item in group]
        saved_key = self.saved_keys[spec.key] = layers.key(row_legend(fig, [], "below"), others)
        saved_key.update(visible=False, name=SAVED_KEY)
        # the pins' key (a list in the side bar on the page), shown in a saved image only
        # (dashboard/figure_export.js): each pin's swatch, number and label under the plot
        pin_key = layers.key(add_legend(fig, [], "below"), [({"field": "label"}, "pins")])
        pin_key.update(visible=False, name=PIN_KEY)
        if spec.key == SPREAD_LEGEND_PLOT:
            self.spread_legend = self.legends[spec.key]
        return fig

    def _region_alpha(self) -> float:
        """The struck regions' strips' opacity: paler under the Monte Carlo bands, to read
        them."""
        return 0.15 if self._bands_shown else 0.3

    def _region_strip(self) -> VStrip:
        return VStrip(
            x0="x0", x1="x1", fill_color="colour", fill_alpha=self._region_alpha(), line_alpha=0
        )

    def show_penetration(self, curves: ImpactCurves, unit: str) -> None:
        """Hatch the speeds where the body passes into the car (none where `curves` leave
        `body_penetration` NaN), and key them only where drawn."""
        replace_data(self.inside, penetration_bands(curves, unit))
        self._show_legend_items()

    def show(
        self,
        curves: ImpactCurves,
        result: ImpactResult,
        unit: str,
        mode: str,
        stature: float,
        axis: str = SPEED_AXIS,
        at: float | None = None,
    ) -> None:
        """Put a new curve, bands and marker on every plot (call inside pn.io.hold);
        `stature` [m] places the head-test zones in ratio mode; the curves run over `axis`
        (dashboard/xaxis.py), the marker at x = `at` (default: the result's speed)."""
        self.axis = axis
        columns = self._columns = curve_columns(curves, unit, mode)
        replace_data(self.curve, columns)
        replace_data(self.bands, no_contact_bands(curves, unit))
        self.show_penetration(curves, unit)
        replace_data(self.regions, region_bands(curves, unit))
        if curves.head_contact.any():
            self._reference = curves
        elif self._reference is None:  # opened outside the model: the default inputs' ranges
            self._reference = ImpactModel().curves()
        empty = [key for key in KEYS if not np.isfinite(columns[key]).any()]
        # the extent only when a plot has no number: else it adds nothing to the y ranges,
        # and its renderers are not made (dashboard/layers.py)
        extent = extent_columns(curves, self._reference, unit, mode)
        replace_data(self.extent, extent if empty else {name: [] for name in extent})
        note = empty_note(curves)
        for key, label in self.notes.items():
            label.update(text=note, visible=key in empty)
        self.show_marker(result, unit, mode, at)
        low, high = x_values(curves, unit)[[0, -1]]
        zones = zone_lines(mode, stature)
        if not zones_hold(axis, mode):
            zones = {"y": [], "text": []}
        replace_data(self.zones, zones)
        self.zone_ticks.ticks = zones["y"]
        # Reset goes back to these x values, not to the first curves' (another x-axis)
        self.x_range.update(
            start=float(low), end=float(high), reset_start=float(low), reset_end=float(high)
        )
        self._label(unit, mode)
        self._show_legend_items()

    def show_marker(
        self, result: ImpactResult, unit: str, mode: str, at: float | None = None
    ) -> None:
        """Mark the current inputs, at x = `at` (default: the result's speed in the display
        unit), on every plot that has a value there (none without head contact)."""
        speed = float(speed_in(result.impact_speed, unit)) if at is None else at
        data = {
            "speed": [speed],
            **{key: [float(value)] for key, value in plotted_values(result, mode).items()},
        }
        replace_data(self.marker, data)
        for key, span in zip(KEYS, self.spans, strict=True):
            span.update(location=speed, visible=bool(np.isfinite(data[key][0])))
        if self._columns is not None:
            self.describe(data, unit, mode)

    def describe(self, marker: dict, unit: str, mode: str) -> None:
        """Give every figure's element its accessible name (its title) and a description of
        its curve and marker (dashboard/describe.py)."""
        for spec in PLOTS:
            text = plot_description(spec, self._columns, marker, unit, mode, self.axis)
            self.figures[spec.key].html_attributes = figure_labels(spec.title, text)

    def show_spread(self, bands: Bands | None, unit: str, mode: str) -> None:
        """Draw the Monte Carlo bands (model.uncertainty.bands, with wrap_distance and
        wrap_ratio), or none."""
        replace_data(self.spread, spread_columns(bands, unit, mode))
        self._bands_shown = bands is not None
        for layers in self.layers.values():
            if layers["regions"] is not None:
                layers["regions"].glyph.fill_alpha = self._region_alpha()
        self._show_legend_items()

    def show_pins(self, pins: list, unit: str, mode: str) -> None:
        """pins: (label, colour, ImpactCurves) triples, each drawn in its colour's dash
        pattern (PIN_DASHES)."""
        columns = [curve_columns(curves, unit, mode) for _, _, curves in pins]
        data = {
            "xs": [c["speed"] for c in columns],
            "label": [label for label, _, _ in pins],
            "colour": [colour for _, colour, _ in pins],
            "dash": [PIN_DASHES[colour] for _, colour, _ in pins],
            **{key: [c[key] for c in columns] for key in KEYS},
        }
        replace_data(self.pins, data)
        self._show_legend_items()

    def _show_legend_items(self) -> None:
        for layers in self.layers.values():  # the renderers whose data have just come
            layers.make_filled()
        for legend in self.saved_keys.values():
            show_drawn_items(legend)
        for legend in self.legends.values():
            show_drawn_items(legend)
            # a legend showing no entry is hidden itself, and shown again with its first:
            # BokehJS takes a legend whose entries are all hidden out of the layout and puts
            # it back only when the legend itself changes, not when an entry is shown again
            # (the bands' key, shown with the bands, had stayed unseen)
            legend.visible = any(item.visible for item in legend.items)

    def _label(self, unit: str, mode: str) -> None:
        x_name, x_shown = X_AXES[self.axis].lower(), x_unit(self.axis, unit)
        x_digits = decimals(SPEED_STEP if self.axis == SPEED_AXIS else INPUT_STEPS[self.axis])
        x_format = f"@speed{{0.{'0' * x_digits}}}" if x_digits else "@speed{0}"
        for key, fig in self.figures.items():
            fig.xaxis.axis_label = x_title(self.axis, unit)
            hover, spec = self.hovers[key]
            y_unit = spec.unit
            if key == "wrap":
                fig.left[0].axis_label = WRAP_MODES[mode]
                y_unit = "m" if mode == "distance" else ""
            value = f"@{key}{{0.{'0' * spec.digits}}}" + (f" {y_unit}" if y_unit else "")
            hover.tooltips = [(x_name, f"{x_format} {x_shown}"), (spec.y_label, value)]
