"""The reconstruction tab: the impact speed consistent with where the head struck the car
(model/reconstruct.py), for the car and pedestrian of the side bar."""

from __future__ import annotations

import html
import math
import re
from dataclasses import dataclass, replace

import numpy as np
import panel as pn
import param
from bokeh.models import ColumnDataSource, HStrip, Line, Range1d, VArea, VBar, VSpan, VStrip
from bokeh.plotting import figure

from model import ImpactModel
from model.equations import PAPER_BRAKING
from model.profile import REGIONS
from model.reconstruct import (
    DEFAULT_TOLERANCE,
    PEDESTRIAN_INPUTS,
    SPEED_RANGE,
    Measured,
    Reconstruction,
    gather_evidence,
    reconstruct_from,
    speed_density,
    speed_grid,
)
from model.solution import OUTPUT_UNITS
from model.uncertainty import (
    LEVELS,
    InputDistributions,
    Uniform,
    nan_quantiles,
    sample_output_steps,
)

from .describe import figure_labels
from .fields import SEED, NumberField, NumberRule
from .jobs import Job
from .page import phone_stack_css
from .plots import KEYBOARD_TOOLS
from .style import CURRENT, MARKER, NORMAL, OKABE_ITO, Look, add_legend, apply_look, style_figure
from .units import speed_from, speed_in

AXIS_LABELS = {"wrap_distance": "WAD", "C_h": "C_h"}
"""Short names of the measured outputs, for the evidence plot."""
STEP_ROWS = 20_000
"""Rows (sample × speed) per step of the Monte Carlo."""
UNKNOWN_BRAKING = (0.0, PAPER_BRAKING)
"""Braking drawn uniformly from this range [m/s²] when it is unknown: none to 0.8 g."""
NOT_KNOWN = "not known"
ANSWER_STYLE = "font-size: 22px; font-weight: bold; margin: 4px 0"
PEDESTRIAN = {"Unknown adult": "unknown", "Side bar's pedestrian": "known"}
BRAKING = {"Side bar's braking": "known", f"Unknown: 0–{PAPER_BRAKING:g} m/s²": "unknown"}
"""The choices of what else is known, each named by what it is about (read alone, as a
screen reader's list of buttons reads it, "As in the side bar" had named two of them)."""
WAD = NumberRule("WAD", "m", ImpactModel.param.bonnet_height.bounds[0], 5.0)
"""A measured wrap-around distance [m]: at least the lowest bonnet edge the model takes (the
head strikes behind the edge), and less than 5 m, more than any car's front offers."""
C_H = NumberRule("C_h", "m", 0.0, 3.0)
"""A measured head contact distance [m]: behind the bonnet edge, and within the 3 m of
bonnet, windscreen and roof that a car has there."""
TOLERANCE = NumberRule("Tolerance", "m", 0.001, 1.0, optional=False)
"""The ± of the measured distances [m]."""
SLIDER_STEP = 0.5
"""Step of the searched-speeds slider [m/s], in every unit the same speeds."""
OUT_OF_DATE = {"opacity": "0.4"}
"""How an answer and plots that do not match the fields (or are being replaced) look."""
INVALID = object()
"""A field's value in `ReconstructionTab.settings` while its text is ignored."""
SPEEDS_IN_TEXT = re.compile(r"(\d+(?:\.\d+)?)(?:( to |–)(\d+(?:\.\d+)?))? m/s(?!²)")
"""A speed, or a range of speeds, in m/s in a sentence of model/reconstruct.py."""


@dataclass(frozen=True)
class Outcome:
    """A finished reconstruction with what its plots need: the searched speeds [m/s], the
    posterior density per speed cell [1/(m/s)], the 5/25/50/75/95 % curves of the plotted
    output and the evidence band on it (value ± tolerance, or None), and the tab's
    `settings` it was computed for."""

    result: Reconstruction
    speeds: np.ndarray
    density: np.ndarray
    output: str
    curves: np.ndarray
    evidence_band: tuple[float, float] | None
    settings: dict


def reconstruction_steps(evidence, settings, distributions, speed_range):
    """A step generator (see dashboard/jobs.py) returning the Outcome: `settings` as
    `ReconstructionTab.settings` (their "inputs", "samples" and "seed" are sampled)."""
    speeds = speed_grid(speed_range)
    outputs = yield from sample_output_steps(
        settings["inputs"],
        speeds,
        settings["samples"],
        settings["seed"],
        distributions,
        rows=STEP_ROWS,
    )
    measured = [item for item in evidence if isinstance(item, Measured)]
    output = measured[0].output if measured else "wrap_distance"
    band = None
    if measured:
        band = (
            measured[0].value - measured[0].tolerance,
            measured[0].value + measured[0].tolerance,
        )
    return Outcome(
        result=reconstruct_from(outputs, speeds, evidence),
        speeds=speeds,
        density=speed_density(outputs, speeds, evidence),
        output=output,
        curves=nan_quantiles(outputs[output]),
        evidence_band=band,
        settings=settings,
    )


def speed_text(value: float, unit: str) -> str:
    return f"{speed_in(value, unit):.1f} {unit}"


def speeds_in_text(sentence: str, unit: str) -> str:
    """`sentence` (of model/reconstruct.py, speeds in m/s) with its speeds in `unit`."""
    if unit == "m/s":
        return sentence

    def convert(match: re.Match) -> str:
        low, between, high = match.groups()
        shown = f"{speed_in(float(low), unit):.3g}"
        if between:
            shown += f"{between}{speed_in(float(high), unit):.3g}"
        return f"{shown} {unit}"

    return SPEEDS_IN_TEXT.sub(convert, sentence)


def result_html(outcome: Outcome, unit: str) -> str:
    """The answer in words and large numbers, speeds in `unit`."""
    r = outcome.result
    evidence = html.escape("; ".join(r.evidence))
    if math.isnan(r.speed_median):
        answer = f"<div style='{ANSWER_STYLE}'>No impact speed fits this evidence.</div>"
    else:
        answer = (
            f"<div style='{ANSWER_STYLE}'>Impact speed {speed_text(r.speed_median, unit)} "
            f"<span style='font-size: 17px; font-weight: normal'>(median); {r.level:.0%} interval "
            f"{speed_in(r.speed_low, unit):.1f}–{speed_text(r.speed_high, unit)}</span></div>"
        )
    low, high = r.speed_range
    note = (
        f"Evidence: {evidence}. Consistent: {r.consistent_fraction:.1%} of {r.samples:,} "
        f"sampled pedestrians and cars; speeds {speed_text(low, unit)} to "
        f"{speed_text(high, unit)} searched, each equally likely beforehand."
    )
    return f"{answer}<div style='font-size: 14px'>{note}</div>"


def describe_setting(key: str, value, unit: str) -> str:
    """One setting of the form (a key of `ReconstructionTab.settings` but "inputs") in words."""
    if key in ("wrap_distance", "C_h"):
        label = AXIS_LABELS[key]
        return f"no {label}" if value is None else f"{label} {value:g} m"
    if key == "tolerance":
        return f"tolerance ± {value:g} m"
    if key == "region":
        return "region struck not known" if value == NOT_KNOWN else f"head on the {value}"
    if key == "pedestrian":
        return "an unknown adult" if value == "unknown" else "the side bar's pedestrian"
    if key == "braking":
        return "the side bar's braking" if value == "known" else "unknown braking"
    if key == "samples":
        return f"{value:,} samples"
    if key == "seed":
        return f"seed {value}"
    low, high = value  # speed_range
    return f"speeds {speed_in(low, unit):.1f}–{speed_text(high, unit)}"


class ReconstructionTab(param.Parameterized):
    """Evidence inputs, the Reconstruct button, the answer and two plots. The typed numbers
    are `fields` (dashboard/fields.py); an answer that no longer matches the fields and the
    side bar, or is being replaced, is dimmed and says so."""

    region = param.Selector(default=NOT_KNOWN, objects=[NOT_KNOWN, *REGIONS])
    pedestrian = param.Selector(default="unknown", objects=list(PEDESTRIAN.values()))
    braking = param.Selector(default="known", objects=list(BRAKING.values()))
    samples = param.Selector(default=2000, objects=[500, 2000, 10000])
    speed_range = param.Range(default=SPEED_RANGE, bounds=SPEED_RANGE, doc="Searched [m/s]")

    def __init__(self, model: ImpactModel, **params):
        super().__init__(**params)
        self.model = model
        self.unit = "m/s"
        self.outcome: Outcome | None = None
        self._running: dict | None = None  # the settings of the run computing
        self.job = Job("reconstruct")
        number = {"sizing_mode": "stretch_width", "on_change": self._mark}
        self.fields = {
            "wrap_distance": NumberField(
                WAD, "Wrap-around distance (m), blank if unknown", **number
            ),
            "C_h": NumberField(C_H, "Head contact distance C_h (m), blank if unknown", **number),
            "tolerance": NumberField(
                TOLERANCE, "Measurement tolerance ± (m)", f"{DEFAULT_TOLERANCE:g}", **number
            ),
            "seed": NumberField(SEED, "Seed", "0", on_change=self._mark, width=110),
        }
        self.speeds = pn.widgets.RangeSlider(format="0.0", sizing_mode="stretch_width")
        self._show_speed_range()
        self.speeds.param.watch(self._speeds_moved, "value")
        self.status = pn.pane.HTML("", sizing_mode="stretch_width", name="reconstruct-status")
        self.answer = pn.pane.HTML("", sizing_mode="stretch_width", name="reconstruct-answer")
        self.param.watch(
            lambda *_: self._mark(), ["region", "pedestrian", "braking", "samples", "speed_range"]
        )
        self.message = pn.pane.Alert(
            alert_type="warning", visible=False, sizing_mode="stretch_width",
            name="reconstruct-warnings",
        )  # fmt: skip
        self.button = pn.widgets.Button(
            label="Reconstruct impact speed", color="primary", sizing_mode="stretch_width"
        )
        self.button.on_click(self.run)
        self.curve = ColumnDataSource(
            {"speed": [], "q05": [], "q25": [], "q50": [], "q75": [], "q95": []}, name="evidence"
        )
        self.density = ColumnDataSource({"speed": [], "width": [], "density": []}, name="density")
        self.strips = ColumnDataSource({"x0": [], "x1": []}, name="interval")
        self.median = ColumnDataSource({"x": []}, name="median-speed")
        self.evidence_band = ColumnDataSource({"y0": [], "y1": []}, name="evidence-band")
        self.evidence_figure = self.density_figure = None  # made for the first answer
        self.look = NORMAL  # the page's look (dashboard/style.py), put on the plots once made
        self.titles: dict = {}  # figure → its title while the answer shown is current
        self.plots = pn.Row(  # on a phone, one under the other, each the collision plots' height
            sizing_mode="stretch_both", min_height=260, visible=False, name="reconstruct-plots",
            stylesheets=[phone_stack_css("var(--pi-plot-height)")],
        )  # fmt: skip

    def _place_plots(self) -> None:
        """Put the two plots on the tab, once they hold the first answer: an empty plot's data
        ranges cannot be set (BokehJS warns in the console)."""
        self.plots.param.update(
            objects=[
                pn.pane.Bokeh(self.evidence_figure, sizing_mode="stretch_both"),
                pn.pane.Bokeh(self.density_figure, sizing_mode="stretch_both"),
            ],
            visible=True,
        )

    # --- the settings ----------------------------------------------------------------------
    def settings(self) -> dict:
        """What an answer depends on: each field's value (INVALID while its text is ignored),
        the choices of the form, the speeds searched [m/s] and the side bar's inputs."""
        values = {key: f.value if f.valid else INVALID for key, f in self.fields.items()}
        return {
            **values,
            "region": self.region,
            "pedestrian": self.pedestrian,
            "braking": self.braking,
            "samples": self.samples,
            "speed_range": tuple(self.speed_range),
            "inputs": self.model.curve_inputs(),
        }

    def distributions(self) -> InputDistributions:
        """Default distributions; the side bar's pedestrian and braking known if chosen."""
        distributions = InputDistributions()
        if self.pedestrian == "known":
            distributions = distributions.fixing(PEDESTRIAN_INPUTS)
        if self.braking == "unknown":
            distributions = replace(distributions, braking=Uniform(*UNKNOWN_BRAKING))
        return distributions

    def _show_speed_range(self) -> None:
        """The searched-speeds slider in the display unit, on the same speeds in each."""
        low, high = (speed_in(v, self.unit) for v in SPEED_RANGE)
        self.speeds.param.update(
            label=f"Speeds searched ({self.unit})",
            start=low,
            end=high,
            step=speed_in(SLIDER_STEP, self.unit),
            value=tuple(speed_in(v, self.unit) for v in self.speed_range),
        )

    def _speeds_moved(self, event) -> None:
        low, high = (min(max(speed_from(v, self.unit), SPEED_RANGE[0]), SPEED_RANGE[1])
                     for v in event.new)  # fmt: skip
        if max(abs(low - self.speed_range[0]), abs(high - self.speed_range[1])) > 1e-9:
            self.speed_range = (low, high)  # not on a mere change of unit

    # --- running ---------------------------------------------------------------------------
    def run(self, *_events) -> None:
        """Reconstruct from the evidence given; a one-line message for bad or no evidence,
        and nothing computed while a field's text is ignored."""
        settings = self.settings()
        ignored = [f.error for f in self.fields.values() if not f.valid]
        low, high = settings["speed_range"]
        if not low < high:
            ignored.append(f"the speeds searched are one speed ({speed_text(low, self.unit)})")
        if ignored:
            self._fail(html.escape(f"Nothing computed: {'; '.join(ignored)}."))
            return
        tolerance = settings["tolerance"]
        try:
            evidence = gather_evidence(
                settings["wrap_distance"],
                settings["C_h"],
                tolerance,
                tolerance,
                None if self.region == NOT_KNOWN else self.region,
                nominal_inputs=settings["inputs"],
            )
        except ValueError as error:
            self._fail(html.escape(str(error)))
            return
        self.message.visible = False
        self._running = settings
        steps = reconstruction_steps(evidence, settings, self.distributions(), (low, high))
        self.job.start(steps, self._finished, self._fail)
        self._mark()

    def _fail(self, message: str) -> None:
        """Say what is wrong (speeds in the display unit); the last answer (if any) stays."""
        message = speeds_in_text(message, self.unit)
        self.message.param.update(object=f"⚠ {message[:1].upper()}{message[1:]}", visible=True)
        self._mark()

    def _finished(self, outcome: Outcome) -> None:
        self.outcome = outcome
        self.show(self.unit)

    def inputs_changed(self) -> None:
        """The side bar moved: mark a shown answer as out of date (its plots stay)."""
        self._mark()

    # --- showing ---------------------------------------------------------------------------
    def out_of_date(self) -> str:
        """Why the answer shown does not match the fields and side bar, or "" if it does."""
        if self.outcome is None:
            return ""
        then, now = self.outcome.settings, self.settings()
        changed = [key for key in then if then[key] != now[key]]
        if not changed:
            return ""
        fields = [describe_setting(key, then[key], self.unit) for key in changed if key != "inputs"]
        if not fields:
            return "The side bar's inputs have changed since this answer: press Reconstruct again."
        moved = "the fields and the side bar's inputs" if "inputs" in changed else "the fields"
        return (
            f"This answer is for {', '.join(fields)}; {moved} have changed since: press "
            "Reconstruct again."
        )

    def _mark(self) -> None:
        """Say whether the answer shown is current, being replaced or out of date; dim it
        and its plots (titles marked) unless current."""
        stale = self.out_of_date()
        if self.job.running:
            status = f"Sampling {self._running['samples']:,} pedestrians and cars…"
            if self.outcome is not None:
                status += " The answer below is the previous one."
            label = "computing…"
        else:
            status = f"⚠ {html.escape(stale, quote=False)}" if stale else ""
            label = "out of date" if stale else ""
        self.status.object = f"<b>{status}</b>" if status else ""
        dim = OUT_OF_DATE if label and self.outcome is not None else {}
        self.answer.styles = self.plots.styles = dim
        for fig, title in self.titles.items():
            fig.title.text = f"{title} ({label})" if label else title

    def show(self, unit: str) -> None:
        """Show the last outcome, speeds in `unit` (the form's speeds too)."""
        self.unit = unit
        self._show_speed_range()
        outcome = self.outcome
        if outcome is None:
            self._mark()
            return
        r = outcome.result
        first = self.evidence_figure is None  # the plots are made for the first answer
        if first:
            self.evidence_figure = self._evidence_figure()
            self.density_figure = self._density_figure()
            self.show_look(self.look)
        self.answer.object = result_html(outcome, unit)
        self.message.param.update(
            object="<br>".join(html.escape(speeds_in_text(w, unit)) for w in r.warnings),
            visible=bool(r.warnings),
        )
        speeds = speed_in(outcome.speeds, unit)
        quantiles = outcome.curves
        self.curve.data = {
            "speed": speeds,
            **{f"q{round(q * 100):02d}": quantiles[i] for i, q in enumerate(LEVELS)},
        }
        self.density.data = {
            "speed": (speeds[:-1] + speeds[1:]) / 2,
            "width": np.diff(speeds),
            "density": outcome.density / speed_in(1.0, unit),
        }
        top = float(np.max(self.density.data["density"], initial=0.0))
        self.density_figure.y_range.end = 1.05 * top if top > 0 else 1.0
        found = not math.isnan(r.speed_median)
        self.strips.data = (
            {"x0": [speed_in(r.speed_low, unit)], "x1": [speed_in(r.speed_high, unit)]}
            if found
            else {"x0": [], "x1": []}
        )
        self.median.data = {"x": [speed_in(r.speed_median, unit)] if found else []}
        band = outcome.evidence_band
        self.evidence_band.data = (
            {"y0": [band[0]], "y1": [band[1]]} if band else {"y0": [], "y1": []}
        )
        label = AXIS_LABELS[outcome.output]
        self.titles[self.evidence_figure] = f"Sampled {label}"
        self.evidence_figure.yaxis.axis_label = f"{label} ({OUTPUT_UNITS[outcome.output]})"
        for fig in (self.evidence_figure, self.density_figure):
            fig.xaxis.axis_label = f"Impact speed ({unit})"
        self.density_figure.yaxis.axis_label = f"probability per {unit}"
        self._mark()
        if first:
            self._place_plots()

    def _interval_layers(self, fig) -> list:
        strip = fig.add_glyph(
            self.strips,
            VStrip(x0="x0", x1="x1", fill_color=MARKER, fill_alpha=0.12, line_alpha=0),
        )
        median = fig.add_glyph(self.median, VSpan(x="x", line_color=MARKER, line_width=3))
        return [("speed: 90 % interval", strip), ("speed: median", median)]

    def show_look(self, look: Look) -> None:
        """Put the page's look on the tab's two plots, now or, before the first answer,
        when they are made."""
        self.look = look
        for fig in (self.evidence_figure, self.density_figure):
            if fig is not None:
                apply_look(fig, look)

    def _figure(self, title: str, name: str, label: str, **options):
        """A plot of the tab titled `title` (marked when out of date), named `label` for a
        screen reader and its tool buttons."""
        fig = figure(
            title=title, height=260, sizing_mode="stretch_both", tools=f"{KEYBOARD_TOOLS},save",
            toolbar_location="right", name=name, html_attributes=figure_labels(label),
            **options,
        )  # fmt: skip
        self.titles[fig] = title
        return fig

    @staticmethod
    def _legend(fig, items: list) -> None:
        """The legend below the plot, two items a row: it covers no band or curve."""
        add_legend(fig, items, place="below").update(orientation="horizontal", ncols=2)

    def _evidence_figure(self):
        fig = self._figure("Sampled WAD", "reconstruct-evidence", "Sampled evidence")
        items = self._interval_layers(fig)
        evidence = fig.add_glyph(
            self.evidence_band,
            HStrip(y0="y0", y1="y1", fill_color=OKABE_ITO["orange"], fill_alpha=0.45, line_alpha=0),
        )
        outer = fig.add_glyph(
            self.curve, VArea(x="speed", y1="q05", y2="q95", fill_color=CURRENT, fill_alpha=0.15)
        )
        inner = fig.add_glyph(
            self.curve, VArea(x="speed", y1="q25", y2="q75", fill_color=CURRENT, fill_alpha=0.3)
        )
        median = fig.add_glyph(
            self.curve, Line(x="speed", y="q50", line_width=3, line_color=CURRENT)
        )
        style_figure(fig)
        self._legend(
            fig,
            [
                ("median of sampled", median),
                ("25–75 % of sampled", inner),
                ("5–95 % of sampled", outer),
                ("measured ± tolerance", evidence),
                *items,
            ],
        )
        return fig

    def _density_figure(self):
        fig = self._figure(
            "Likely speeds", "reconstruct-density", "Likely speeds", y_range=Range1d(0, 1)
        )
        items = self._interval_layers(fig)
        bars = fig.add_glyph(
            self.density,
            VBar(
                x="speed", width="width", top="density", fill_color=CURRENT, line_color=CURRENT,
                fill_alpha=0.7,
            ),
        )  # fmt: skip
        style_figure(fig)
        self._legend(fig, [("posterior", bars), *items])
        return fig

    def panel(self) -> pn.Row:
        """The tab's content: the evidence form on the left, the answer and plots right."""
        number = {"sizing_mode": "stretch_width"}
        fields = self.fields
        form = pn.Column(
            pn.pane.HTML("<b>Evidence from the scene</b>", margin=(0, 10)),
            fields["wrap_distance"].panel(),
            fields["C_h"].panel(),
            fields["tolerance"].panel(),
            pn.widgets.Select.from_param(
                self.param.region, label="Region struck (needs a car profile)", **number
            ),
            pn.pane.HTML("<b>What else is known</b>", margin=(8, 10, 0, 10)),
            pn.pane.HTML("Pedestrian", margin=(4, 10, 0, 10)),
            pn.widgets.RadioButtonGroup.from_param(
                self.param.pedestrian, options=PEDESTRIAN, label="", color="primary",
                variant="outline",
            ),
            pn.pane.HTML("Braking", margin=(4, 10, 0, 10)),
            pn.widgets.RadioButtonGroup.from_param(
                self.param.braking, options=BRAKING, label="", color="primary", variant="outline"
            ),
            self.speeds,
            pn.Row(
                pn.widgets.Select.from_param(self.param.samples, label="Samples", width=110),
                fields["seed"].panel(),
            ),
            self.button,
            self.job.progress,
            width=330,
            scroll=True,  # in large type the form is taller than the tab: it scrolls on its own
        )  # fmt: skip
        intro = pn.pane.HTML(
            "Works backwards: which impact speeds make this car, with pedestrians drawn "
            "from the stated spread, put the head where it was found? Uses the car of the "
            "side bar (its shape, mass, bonnet and dive).",
            css_classes=["note"],
            sizing_mode="stretch_width",
        )
        right = pn.Column(
            intro, self.status, self.answer, self.message, self.plots, sizing_mode="stretch_both"
        )
        # the answer under the form in a narrow window (least width: the form's, not both);
        # on a phone the form, the answer and each plot the window's width
        return pn.Row(
            form, right, sizing_mode="stretch_both", min_width=form.width,
            styles={"flex-wrap": "wrap"}, stylesheets=[phone_stack_css()],
        )  # fmt: skip
