"""The "What drives it" tab: a tornado chart of the ranked sensitivity of one output
(model/sensitivity.py) and the test-protocol statures table with its line of head contact
time against wrap-around distance (model/statures.py), for the side bar's inputs.

Both follow the side bar while the tab is shown (and wait while it is not). On the secant
line the ranking is computed at once; on a car profile it runs on the worker with a
progress bar, like the bands (dashboard/jobs.py).
"""

from __future__ import annotations

import functools
import html
import io
import math

import numpy as np
import panel as pn
import param
from bokeh.models import (
    ColumnDataSource,
    CustomJSTickFormatter,
    FactorRange,
    HoverTool,
    Range1d,
    SaveTool,
    Span,
)
from bokeh.plotting import figure

from model import ImpactModel
from model.export import sensitivity_to_csv, statures_to_csv
from model.impact_model import INPUT_UNITS
from model.sensitivity import (
    RELATIVE_SPAN,
    SENSITIVITY_OUTPUTS,
    Sensitivity,
    sensitivity,
    sensitivity_steps,
)
from model.solution import OUTPUT_DESCRIPTIONS, OUTPUT_UNITS
from model.statures import (
    MEASURED_GAP,
    MODEL_CLAIM,
    PROTOCOL_SPEED,
    StaturesTable,
    statures_table,
)

from .data_table import scroll_box
from .describe import figure_labels
from .jobs import Job
from .page import (
    PHONE_COLUMN_CSS,
    PHONE_WIDTH,
    off_phone,
    on_phone,
    phone_height_css,
    phone_stack_css,
)
from .reconstruction import OUT_OF_DATE
from .style import OKABE_ITO, Look, add_legend, apply_look, label_glyph, style_figure
from .units import DEFAULT_UNIT, SPEED_UNITS, speed_in


def shown_unit(unit: str, speed_unit: str) -> str:
    """The unit a quantity in `unit` is shown in: a speed in the display unit."""
    return speed_unit if unit == "m/s" else unit


def shown_value(value, unit: str, speed_unit: str):
    """A value (or array) in `unit` as shown: a speed [m/s] in the display unit."""
    return speed_in(value, speed_unit) if unit == "m/s" else value


def output_choices(speed_unit: str = DEFAULT_UNIT) -> dict:
    """The outputs a tornado can be drawn for, labelled with their unit as shown (speeds in
    the display unit) and meaning."""
    return {
        f"{name} ({shown_unit(OUTPUT_UNITS[name], speed_unit)}): {OUTPUT_DESCRIPTIONS[name]}": name
        for name in SENSITIVITY_OUTPUTS
    }


DEFAULT_OUTPUT = "C_h"
SPAN = f"{RELATIVE_SPAN:.0%}".replace("%", " %")
"""The span of every input, as the tab writes it: '10 %'."""
STATURE_INPUTS = ("pedestrian_height", "pedestrian_mass", "impact_speed")
"""Inputs the statures table sets itself: it does not follow them."""
SHORT_NAMES = {
    "6-year-old child": "child 6 y",
    "5th percentile female": "female 5th",
    "50th percentile male": "male 50th",
    "95th percentile male": "male 95th",
}
"""Point labels of the statures plot."""
SAVED_NAMES = {
    "tornado-figure": "pedimpact_what-drives-it_ranking",
    "statures-figure": "pedimpact_what-drives-it_statures",
}
"""The name of the PNG each figure's toolbar Save gives (without it BokehJS asks for one)."""
LOW_COLOUR, HIGH_COLOUR = OKABE_ITO["sky"], OKABE_ITO["vermillion"]
UP_TO_DATE = {"opacity": "1"}
"""The tornado's look once recomputed (an empty dict would leave the dimming in the page)."""
TABLE_CSS = """
table.statures { border-collapse: collapse; font-size: 14px; width: 100%; }
table.statures th, table.statures td { padding: 1px 4px; text-align: right; white-space: nowrap; }
table.statures th:first-child, table.statures td:first-child { text-align: left; }
table.statures tr.none td { color: #666; }
"""


PHONE_TICK_JS = f"""
const phone = window.matchMedia('(max-width: {PHONE_WIDTH}px)').matches
return phone ? tick.replace(/ +e = /, '\\ne = ') : tick
"""
"""The tornado's tick labels, "Pedestrian height   e = 2.8", on two lines on a phone (the input,
then its elasticity): on one line they took all but 30 px of a 390 px wide plot."""

DRIVERS_TAB_CSS = off_phone(":host { container: drivers / size; overflow-y: auto; }")
"""The tab's box, whose size DRIVERS_CSS queries, scrolled when its parts stand one under the
other (on a phone the page's one column scrolls instead)."""
WIDE_TAB = "(min-width: 900px) and (min-height: 600px)"
"""A tab with room for its two parts side by side (a container query on DRIVERS_TAB_CSS's
box)."""
DRIVERS_CSS = (
    """
:host {
  display: grid !important; grid-template-columns: minmax(0, 1fr); align-content: start;
  height: auto !important; gap: 10px;
}
.pi-tornado { height: 36em !important; }
.pi-statures { height: auto !important; }
@container drivers WIDE_TAB {
  :host {
    grid-template-columns: repeat(2, minmax(0, 1fr)); grid-template-rows: minmax(0, 1fr);
    height: 100% !important; gap: 0 10px;
  }
  .pi-tornado, .pi-statures { height: auto !important; min-height: 0; }
}
"""
).replace("WIDE_TAB", WIDE_TAB)
"""The tab's two parts side by side in a tab wide and tall enough for both (WIDE_TAB), else the
statures under the tornado, the tornado as tall as its eleven rows of labels need: at
125 % zoom side by side squeezed the tornado's frame to 18 px."""


def stacked(css: str) -> str:
    """CSS rules that apply only when the tab's parts stand one under the other off a phone
    (the tab not WIDE_TAB): each part as tall as what it holds, as on a phone."""
    return f"@container drivers not ({WIDE_TAB}) {{ {css} }}"


STACKED_TEXT_CSS = stacked(
    ":host, :host > div { height: auto !important; max-height: none !important; flex: none; }"
)
"""Under the tornado, an HTML pane as tall as its text."""
STACKED_PLOT_CSS = stacked(
    ":host { height: max(var(--pi-plot-height), 260px) !important; max-height: none !important;"
    " flex: none !important; }"
)
"""Under the tornado, the statures plot its own height."""
TEXT_HEIGHT_CSS = ":host, :host > div { height: auto !important; flex: none; }"
"""An HTML pane as tall as its text (a pane's height is on its box and on the box's content)."""
PHONE_TEXT_CSS = on_phone(TEXT_HEIGHT_CSS)
"""On a phone, an HTML pane as tall as its text, which takes more lines there."""
BARS_NOTE = (
    f"Bars: the output's change as each input moves {SPAN} below (light) and above "
    "(dark) its value, the others held; e: the local elasticity d ln y / d ln x. "
    "Inputs that cannot act here are left out; a row without head contact at one "
    "end comes last."
)
"""What the tornado's bars show, under it."""


def status_html(message: str) -> str:
    """The tornado's status, `message`, over an unseen copy of BARS_NOTE: the box is as tall
    as the note whatever it says (a shorter message moves no plot), at any text size."""
    return (
        "<div style='display: grid'>"
        f"<div style='grid-area: 1 / 1'>{message}</div>"
        f"<div style='grid-area: 1 / 1; visibility: hidden' aria-hidden='true'>{BARS_NOTE}</div>"
        "</div>"
    )


def input_label(name: str) -> str:
    """The input's label as the side bar shows it, without its unit: 'Pedestrian height'."""
    return ImpactModel.param[name].label.rsplit(" (", 1)[0]


def tornado_columns(ranked: Sensitivity, speed_unit: str = DEFAULT_UNIT) -> dict:
    """Columns of the tornado's source, largest change at the top: the change of the output
    at each end of the input's span [output unit; a speed in `speed_unit`], the tick label
    (with the elasticity), and the hover texts with units."""
    output_unit = OUTPUT_UNITS[ranked.output]
    unit = shown_unit(output_unit, speed_unit)

    def out(value):
        return shown_value(value, output_unit, speed_unit)

    rows = ranked.rows[::-1]  # Bokeh's categorical axis runs bottom to top
    labels, low, high, ends, at, elasticity = [], [], [], [], [], []
    for row in rows:
        shown = "—" if math.isnan(row.elasticity) else f"{row.elasticity:.2g}"
        labels.append(f"{input_label(row.input)}   e = {shown}")
        low.append(out(row.output_at_low - ranked.value))
        high.append(out(row.output_at_high - ranked.value))
        input_unit = INPUT_UNITS[row.input]
        ends_at = [shown_value(v, input_unit, speed_unit) for v in (row.low_value, row.high_value)]
        ends.append(f"{ends_at[0]:.4g} → {ends_at[1]:.4g} {shown_unit(input_unit, speed_unit)}")
        at.append(f"{_number(out(row.output_at_low))} → {_number(out(row.output_at_high))} {unit}")
        elasticity.append(shown)
    return {
        "label": labels,
        "low": np.array(low, float),
        "high": np.array(high, float),
        "zero": np.zeros(len(rows)),
        "ends": ends,
        "at": at,
        "elasticity": elasticity,
    }


def _number(value: float) -> str:
    return "—" if math.isnan(value) else f"{value:.4g}"


def tornado_title(ranked: Sensitivity, speed_unit: str = DEFAULT_UNIT) -> str:
    output_unit = OUTPUT_UNITS[ranked.output]
    unit, value = (
        shown_unit(output_unit, speed_unit),
        shown_value(ranked.value, output_unit, speed_unit),
    )
    now = "no head contact" if math.isnan(value) else f"{value:.4g} {unit}"
    return f"{ranked.output} = {now} now, inputs ±{SPAN}"


def protocol_speed(speed_unit: str) -> str:
    """The test protocols' impact speed as shown: '40 km/h', '11.1 m/s'."""
    value = float(speed_in(PROTOCOL_SPEED, speed_unit))
    return f"{value:.0f} {speed_unit}" if speed_unit == "km/h" else f"{value:.1f} {speed_unit}"


def statures_html(table: StaturesTable, speed_unit: str = DEFAULT_UNIT) -> str:
    """The statures table with units (t_hc in ms), the fit, warnings and the model's note;
    the impact speed in the display unit."""
    head = (
        "<tr><th>Stature</th><th title='height'>P<sub>h</sub> (m)</th>"
        "<th title='mass'>M<sub>p</sub> (kg)</th><th>t<sub>hc</sub> (ms)</th>"
        "<th>WAD (m)</th><th>Region</th></tr>"
    )
    rows = []
    for row in table.rows:
        contact = row["head_contact"]
        t_hc = f"{row['t_hc'] * 1e3:.1f}" if contact else "—"
        wad = f"{row['wrap_distance']:.3f}" if contact else "—"
        region = html.escape(row["region"]) if contact else "none"
        rows.append(
            f"<tr class='{'' if contact else 'none'}'>"
            f"<td title='{html.escape(row['stature'])}'>{SHORT_NAMES[row['stature']]}</td>"
            f"<td>{row['pedestrian_height']:.3f}</td><td>{row['pedestrian_mass']:.1f}</td>"
            f"<td>{t_hc}</td><td>{wad}</td><td>{region}</td></tr>"
        )
    speed = float(speed_in(table.impact_speed, speed_unit))
    places = 0 if speed_unit == "km/h" else 2
    caption = f"Struck at {speed:.{places}f} {speed_unit} by the side bar's car."
    fit = table.fit
    line = (
        "No line: fewer than two statures have head contact."
        if math.isnan(fit.slope)
        else f"Least-squares line: t<sub>hc</sub> = {fit.slope * 1e3:.1f} ms/m × WAD + "
        f"{fit.intercept * 1e3:.1f} ms, r² = {fit.r2:.3f}."
    )
    warnings = "".join(  # the first sentence; the reason on hovering it
        f"<div title='{html.escape(w)}'>⚠ {html.escape(w.split('. ')[0])}.</div>"
        for w in table.warnings
    )
    # what the figures are and how far from measured ones, always shown; the measured
    # figures and the reasons on opening it (the plot under it keeps its height)
    claim = html.escape(MODEL_CLAIM + table.comparison)
    gap = html.escape(MEASURED_GAP)
    return (
        f"<div style='font-size: 14px'>{caption}</div>"
        f"{scroll_box('The test-protocol statures table')}"
        f"<table class='statures'>{head}{''.join(rows)}</table></div>"
        f"<div style='font-size: 14px; margin-top: 2px'>{line}</div>"
        f"<div style='font-size: 14px'>{warnings}</div>"
        f"<div class='model-note' style='font-size: 14px; margin-top: 4px; padding: 3px 6px; "
        f"background: #FFF4D6; border-left: 4px solid {OKABE_ITO['orange']}'>"
        f"<details><summary>{claim}</summary>{gap}</details></div>"
    )


POINT_LABEL_GAP = (8, 2)
"""Pixels from a point of the statures plot to its label: beside it, and above or below it."""


def statures_columns(table: StaturesTable) -> tuple[dict, dict]:
    """(points, fit line) columns of the statures plot: t_hc [ms] against WAD [m] for the
    statures with head contact, and the fitted line across their WADs. Each point's label
    runs from it towards the middle of the WADs, so that it stays inside the frame (at the
    right of the rightmost point, "male 95th" ran past the frame), and lies on the side of
    the point away from the line (`align`, `dx`, `baseline`, `dy`)."""
    contact = [row for row in table.rows if row["head_contact"]]
    wad = np.array([row["wrap_distance"] for row in contact], float)
    t_hc = np.array([row["t_hc"] * 1e3 for row in contact], float)
    fit = table.fit
    fitted = math.isfinite(fit.slope)
    right = wad > (wad.min() + wad.max()) / 2 if wad.size else np.zeros(0, bool)
    above = t_hc > (fit.slope * wad + fit.intercept) * 1e3 if fitted else np.zeros(wad.size, bool)
    beside, over = POINT_LABEL_GAP
    points = {
        "x": wad,
        "y": t_hc,
        "text": [SHORT_NAMES[row["stature"]] for row in contact],
        "align": np.where(right, "right", "left").tolist(),
        "dx": np.where(right, -beside, beside).astype(float),
        "baseline": np.where(above, "bottom", "top").tolist(),
        "dy": np.where(above, -over, over).astype(float),
    }
    if not fitted:
        return points, {"x": [], "y": []}
    ends = np.array([wad.min() - 0.05, wad.max() + 0.05])
    return points, {"x": ends, "y": (fit.slope * ends + fit.intercept) * 1e3}


def padded(values, pad: float = 0.12, least: float = 1e-9) -> tuple[float, float]:
    """(start, end) around the finite `values`, `pad` of their span either side (at least
    `least`); (0, 1) when there is none."""
    finite = np.asarray(values, float)
    finite = finite[np.isfinite(finite)]
    if finite.size == 0:
        return 0.0, 1.0
    low, high = finite.min(), finite.max()
    margin = max((high - low) * pad, least)
    return float(low - margin), float(high + margin)


class DriversTab(param.Parameterized):
    """The tornado of one output and the statures table, for the model's current inputs."""

    output = param.Selector(
        default=DEFAULT_OUTPUT, objects=list(SENSITIVITY_OUTPUTS), doc="Output of the tornado"
    )
    unit = param.Selector(
        default=DEFAULT_UNIT, objects=list(SPEED_UNITS), doc="Speed unit shown (the side bar's)"
    )

    def __init__(self, model: ImpactModel, **params):
        super().__init__(**params)
        self.model = model
        self.shown = False
        self.job = Job("drivers")
        self.ranked: Sensitivity | None = None
        self.table: StaturesTable | None = None
        self._ranked_key = self._table_key = self._pending_key = None
        self.tornado = ColumnDataSource(
            {k: [] for k in ("label", "low", "high", "zero", "ends", "at", "elasticity")},
            name="tornado",
        )
        self.points = ColumnDataSource(
            {name: [] for name in ("x", "y", "text", "align", "dx", "baseline", "dy")},
            name="statures-points",
        )
        self.fit_line = ColumnDataSource({"x": [], "y": []}, name="statures-fit")
        self.status = pn.pane.HTML(  # as tall as the bars' note: its 72 px lost a line
            status_html(""), css_classes=["note"], margin=(0, 10), sizing_mode="stretch_width",
            name="drivers-status", stylesheets=[TEXT_HEIGHT_CSS],
        )  # fmt: skip
        self.statures = pn.pane.HTML(
            "", stylesheets=[TABLE_CSS, PHONE_TEXT_CSS, STACKED_TEXT_CSS],
            sizing_mode="stretch_width",
            name="statures-table",
        )  # fmt: skip
        self.look: Look | None = None
        """The page's look, put on the figures when they are made (`show_look`)."""
        self.param.watch(lambda *_: self.update(), "output")
        self.choose = None  # the output's Select, once the tab is built
        self.param.watch(self._unit_changed, "unit")

    # --- updating --------------------------------------------------------------------------
    def show(self, shown: bool) -> None:
        """The tab shown or hidden: it follows the inputs only while shown."""
        self.shown = shown
        if shown:
            self.update()
        else:
            self.job.cancel()
            self._pending_key = None

    def update(self) -> None:
        """Bring the tornado and the statures up to the model's inputs (if shown)."""
        if not self.shown:
            return
        self._update_statures()
        inputs = self.model.inputs()
        key = (inputs, self.output)
        if key in (self._ranked_key, self._pending_key):
            return
        if inputs["profile"] is None:
            self.job.cancel()
            self._pending_key = None
            self._show_ranked(sensitivity(inputs, self.output), key)
            return
        self._pending_key = key
        self.tornado_pane.styles = OUT_OF_DATE
        self.status.object = status_html(f"Ranking the inputs by their effect on {self.output}…")
        self.job.start(
            sensitivity_steps(inputs, self.output),
            lambda ranked: self._show_ranked(ranked, key),
            self._failed,
        )

    def _unit_changed(self, *_events) -> None:
        """Show what is computed in the new unit (nothing to recompute)."""
        if self.ranked is not None:
            self._show_ranked(self.ranked, self._ranked_key)
        if self.table is not None:
            self.statures.object = statures_html(self.table, self.unit)
        self.statures_figure.title.text = self._statures_title()
        if self.choose is not None:  # built with the tab (deferred)
            self.choose.options = output_choices(self.unit)

    def _show_ranked(self, ranked: Sensitivity, key) -> None:
        self.ranked, self._ranked_key, self._pending_key = ranked, key, None
        columns = tornado_columns(ranked, self.unit)
        fig = self.tornado_figure
        fig.y_range.factors = columns["label"]
        extent = max(
            [abs(v) for v in (*columns["low"], *columns["high"]) if math.isfinite(v)] or [1.0]
        )
        extent = extent if extent > 0 else 1.0
        fig.x_range.update(start=-1.15 * extent, end=1.15 * extent)
        self.tornado.data = columns
        unit = shown_unit(OUTPUT_UNITS[ranked.output], self.unit)
        fig.title.text = tornado_title(ranked, self.unit)
        fig.xaxis.axis_label = f"change of {ranked.output} ({unit})"  # the span is in the title
        self.tornado_pane.styles = UP_TO_DATE
        self.status.object = status_html(BARS_NOTE)

    def _failed(self, message: str) -> None:
        self._pending_key = None
        self.status.object = status_html(f"⚠ No ranking: {html.escape(message)}")

    def _update_statures(self) -> None:
        inputs = self.model.inputs()
        key = {k: v for k, v in inputs.items() if k not in STATURE_INPUTS}
        if key == self._table_key:
            return
        self.table, self._table_key = statures_table(inputs), key
        points, line = statures_columns(self.table)
        self.points.data, self.fit_line.data = points, line
        fig = self.statures_figure
        (x_start, x_end), (y_start, y_end) = (
            padded(points["x"], 0.3, 0.1),
            padded(points["y"], 0.2, 5.0),
        )
        fig.x_range.update(start=x_start, end=x_end)
        fig.y_range.update(start=y_start, end=y_end)
        self.statures.object = statures_html(self.table, self.unit)

    # --- downloads -------------------------------------------------------------------------
    def sensitivity_csv(self) -> str:
        """The ranked sensitivity for the current inputs and output, as CSV."""
        inputs = self.model.inputs()
        return sensitivity_to_csv(sensitivity(inputs, self.output), inputs)

    def statures_csv(self) -> str:
        """The statures table for the current car, as CSV."""
        inputs = self.model.inputs()
        return statures_to_csv(statures_table(inputs), inputs)

    # --- figures ---------------------------------------------------------------------------
    # made when first used (the tab's content, deferred, or a change they show): not in the
    # page's first view, whose build they would lengthen by a sixth of the Dashboard's
    @functools.cached_property
    def tornado_figure(self):
        return self._with_look(self._tornado_figure())

    @functools.cached_property
    def tornado_pane(self) -> pn.pane.Bokeh:
        return pn.pane.Bokeh(self.tornado_figure, sizing_mode="stretch_both")

    @functools.cached_property
    def statures_figure(self):
        return self._with_look(self._statures_figure())

    def figures_made(self) -> list:
        """The tab's figures made so far."""
        return [
            vars(self)[name] for name in ("tornado_figure", "statures_figure") if name in vars(self)
        ]

    def show_look(self, look: Look) -> None:
        """Put `look` on the figures made, and on those made later."""
        self.look = look
        for fig in self.figures_made():
            apply_look(fig, look)

    def _with_look(self, fig):
        if self.look is not None:
            apply_look(fig, self.look)
        return fig

    def _tornado_figure(self):
        fig = figure(
            y_range=FactorRange(factors=[]),
            x_range=Range1d(-1, 1),
            height=300,
            sizing_mode="stretch_both",
            tools=[SaveTool(filename=SAVED_NAMES["tornado-figure"])],  # named: no prompt
            toolbar_location="right",
            name="tornado-figure",
            html_attributes=figure_labels("Inputs ranked by their effect"),
            stylesheets=[phone_height_css("36em")],  # eleven rows of two-line labels
        )
        low = fig.hbar(
            y="label", left="zero", right="low", height=0.7, source=self.tornado,
            fill_color=LOW_COLOUR, line_color=None,
        )  # fmt: skip
        high = fig.hbar(
            y="label", left="zero", right="high", height=0.4, source=self.tornado,
            fill_color=HIGH_COLOUR, line_color=None,
        )  # fmt: skip
        fig.add_layout(Span(location=0, dimension="height", line_color="#444", line_width=1))
        fig.add_tools(
            HoverTool(
                renderers=[low, high],
                tooltips=[
                    (f"input, −{SPAN} → +{SPAN}", "@ends"),
                    ("output there", "@at"),
                    ("elasticity", "@elasticity"),
                ],
            )
        )
        add_legend(fig, [(f"input {SPAN} lower", low), (f"input {SPAN} higher", high)], "below")
        fig.legend.orientation = "horizontal"
        fig.ygrid.grid_line_color = None
        fig.yaxis.formatter = CustomJSTickFormatter(code=PHONE_TICK_JS)
        fig.xaxis.ticker.desired_num_ticks = 4  # the plot is narrow at 1366 × 768
        style_figure(fig)
        # the title ends at the frame's right, over the inputs' names: from the frame's left
        # (Bokeh's default) it ran past the figure, the frame being narrow beside them
        fig.title.align = "right"
        return fig

    def _statures_title(self) -> str:
        return f"t_hc against WAD at {protocol_speed(self.unit)}"

    def _statures_figure(self):
        fig = figure(
            title=self._statures_title(),
            x_range=Range1d(0, 1),
            y_range=Range1d(0, 1),
            height=260,
            sizing_mode="stretch_both",
            tools=[SaveTool(filename=SAVED_NAMES["statures-figure"])],
            toolbar_location="right",
            x_axis_label="WAD (m)",
            y_axis_label="t_hc (ms)",
            name="statures-figure",
            html_attributes=figure_labels("Test-protocol statures: t_hc against WAD"),
            stylesheets=[phone_height_css("var(--pi-plot-height)"), STACKED_PLOT_CSS],
        )
        line = fig.line("x", "y", source=self.fit_line, line_color=OKABE_ITO["blue"], line_width=2)
        dots = fig.scatter(
            "x", "y", source=self.points, size=11, fill_color=OKABE_ITO["vermillion"],
            line_color="white",
        )  # fmt: skip
        fig.add_glyph(
            self.points,
            label_glyph(
                text_font_size="13px",
                x_offset="dx",
                y_offset="dy",
                text_align="align",
                text_baseline="baseline",
            ),
        )
        add_legend(fig, [("stature", dots), ("least-squares line", line)])
        style_figure(fig)
        return fig

    def panel(self) -> pn.Column:
        """The tab's content: the tornado on the left, the statures on the right."""
        choose = self.choose = pn.widgets.Select.from_param(
            self.param.output, options=output_choices(self.unit), name="Output ranked", width=300
        )
        downloads = {
            "sensitivity": pn.widgets.FileDownload(
                callback=lambda: io.StringIO(self.sensitivity_csv()),
                filename="pedimpact_sensitivity.csv",
                label="⬇ Ranking as CSV",
                color="success",
                variant="outline",
            ),
            "statures": pn.widgets.FileDownload(
                callback=lambda: io.StringIO(self.statures_csv()),
                filename="pedimpact_statures.csv",
                label="⬇ Statures as CSV",
                color="success",
                variant="outline",
            ),
        }
        tornado = pn.Column(
            pn.Row(choose, downloads["sensitivity"], stylesheets=[phone_stack_css()]),
            self.job.progress,
            self.tornado_pane,
            self.status,
            sizing_mode="stretch_both",
            css_classes=["pi-tornado"],
            stylesheets=[PHONE_COLUMN_CSS],
        )
        statures = pn.Column(
            pn.FlexBox(pn.pane.HTML("<b>Test-protocol statures</b>", margin=(12, 10)),
                       downloads["statures"], flex_wrap="wrap", stylesheets=[STACKED_TEXT_CSS]),
            self.statures,
            pn.pane.Bokeh(self.statures_figure, sizing_mode="stretch_both", min_height=230),
            sizing_mode="stretch_both",
            max_width=620,
            css_classes=["pi-statures"],
            stylesheets=[PHONE_COLUMN_CSS],
        )  # fmt: skip
        # side by side, or the statures under the tornado when two columns do not fit
        return pn.Column(
            tornado,
            statures,
            sizing_mode="stretch_both",
            stylesheets=[DRIVERS_CSS, PHONE_COLUMN_CSS],
        )
