"""The reconstruction tab: the impact speed consistent with where the head struck the car
(model/reconstruct.py), for the car and pedestrian of the side bar."""

from __future__ import annotations

import html
import math
from dataclasses import dataclass, replace

import numpy as np
import panel as pn
import param
from bokeh.models import ColumnDataSource, HStrip, Line, Range1d, Span, VArea, VBar, VStrip
from bokeh.plotting import figure

from model import ImpactModel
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

from .jobs import Job
from .style import CURRENT, MARKER, OKABE_ITO, add_legend, style_figure
from .units import speed_in

AXIS_LABELS = {"wrap_distance": "WAD", "C_h": "C_h"}
"""Short names of the measured outputs, for the evidence plot."""
STEP_ROWS = 20_000
"""Rows (sample × speed) per step of the Monte Carlo."""
UNKNOWN_BRAKING = (0.0, 7.85)
"""Braking drawn uniformly from this range [m/s²] when it is unknown: none to 0.8 g."""
NOT_KNOWN = "not known"
ANSWER_STYLE = "font-size: 22px; font-weight: bold; margin: 4px 0"
PEDESTRIAN = {"Unknown adult": "unknown", "As in the side bar": "known"}
BRAKING = {"As in the side bar": "known", "Unknown: 0–7.85 m/s²": "unknown"}


@dataclass(frozen=True)
class Outcome:
    """A finished reconstruction with what its plots need: the searched speeds [m/s], the
    posterior density per speed cell [1/(m/s)], the 5/25/50/75/95 % curves of the plotted
    output and the evidence band on it (value ± tolerance, or None)."""

    result: Reconstruction
    speeds: np.ndarray
    density: np.ndarray
    output: str
    curves: np.ndarray
    evidence_band: tuple[float, float] | None
    inputs: dict


def reconstruction_steps(evidence, inputs, distributions, n, seed, speed_range):
    """A step generator (see dashboard/jobs.py) returning the Outcome."""
    speeds = speed_grid(speed_range)
    outputs = yield from sample_output_steps(inputs, speeds, n, seed, distributions, rows=STEP_ROWS)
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
        inputs=inputs,
    )


def speed_text(value: float, unit: str) -> str:
    return f"{speed_in(value, unit):.1f} {unit}"


def result_html(outcome: Outcome, unit: str, stale: bool) -> str:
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
    if stale:
        note += " <b>The side bar's inputs have changed since: press Reconstruct again.</b>"
    return f"{answer}<div style='font-size: 14px'>{note}</div>"


class ReconstructionTab(param.Parameterized):
    """Evidence inputs, the Reconstruct button, the answer and two plots."""

    wrap_distance = param.Number(default=None, allow_None=True, bounds=(0.01, 10.0))
    C_h = param.Number(default=None, allow_None=True, bounds=(-5.0, 10.0))
    tolerance = param.Number(default=DEFAULT_TOLERANCE, bounds=(0.001, 1.0))
    region = param.Selector(default=NOT_KNOWN, objects=[NOT_KNOWN, *REGIONS])
    pedestrian = param.Selector(default="unknown", objects=list(PEDESTRIAN.values()))
    braking = param.Selector(default="known", objects=list(BRAKING.values()))
    samples = param.Selector(default=2000, objects=[500, 2000, 10000])
    seed = param.Integer(default=0, bounds=(0, None))
    speed_range = param.Range(default=SPEED_RANGE, bounds=SPEED_RANGE)

    def __init__(self, model: ImpactModel, **params):
        super().__init__(**params)
        self.model = model
        self.unit = "m/s"
        self.outcome: Outcome | None = None
        self.job = Job("reconstruct")
        self.answer = pn.pane.HTML("", sizing_mode="stretch_width", name="reconstruct-answer")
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
        self.evidence_band = ColumnDataSource({"y0": [], "y1": []}, name="evidence-band")
        self.medians: list[Span] = []
        self.evidence_figure = self.density_figure = None  # made for the first answer
        self.plots = pn.Row(
            sizing_mode="stretch_both", min_height=260, visible=False, name="reconstruct-plots"
        )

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

    # --- running ---------------------------------------------------------------------------
    def distributions(self) -> InputDistributions:
        """Default distributions; the side bar's pedestrian and braking known if chosen."""
        distributions = InputDistributions()
        if self.pedestrian == "known":
            distributions = distributions.fixing(PEDESTRIAN_INPUTS)
        if self.braking == "unknown":
            distributions = replace(distributions, braking=Uniform(*UNKNOWN_BRAKING))
        return distributions

    def run(self, *_events) -> None:
        """Reconstruct from the evidence given; a one-line message for bad or no evidence."""
        inputs = self.model.curve_inputs()
        try:
            evidence = gather_evidence(
                self.wrap_distance,
                self.C_h,
                self.tolerance,
                self.tolerance,
                None if self.region == NOT_KNOWN else self.region,
                nominal_inputs=inputs,
            )
        except ValueError as error:
            self._fail(html.escape(str(error)))
            return
        self.message.visible = False
        self.answer.object = f"Sampling {self.samples:,} pedestrians and cars…"
        steps = reconstruction_steps(
            evidence, inputs, self.distributions(), self.samples, self.seed, self.speed_range
        )
        self.job.start(steps, self._finished, self._fail)

    def _fail(self, message: str) -> None:
        """Say what is wrong; the last answer (if any) stays."""
        if self.outcome is not None:
            self.show(self.unit)
        else:
            self.answer.object = ""
        self.message.param.update(object=f"⚠ {message[:1].upper()}{message[1:]}", visible=True)

    def _finished(self, outcome: Outcome) -> None:
        self.outcome = outcome
        self.show(self.unit)

    def inputs_changed(self) -> None:
        """The side bar moved: mark a shown answer as out of date (its plots stay)."""
        if self.outcome is not None:
            self.answer.object = self._answer()

    def _answer(self) -> str:
        stale = self.outcome.inputs != self.model.curve_inputs()
        return result_html(self.outcome, self.unit, stale)

    # --- showing ---------------------------------------------------------------------------
    def show(self, unit: str) -> None:
        """Show the last outcome, speeds in `unit`."""
        self.unit = unit
        outcome = self.outcome
        if outcome is None:
            return
        r = outcome.result
        first = self.evidence_figure is None  # the plots are made for the first answer
        if first:
            self.evidence_figure = self._evidence_figure()
            self.density_figure = self._density_figure()
        self.answer.object = self._answer()
        self.message.param.update(
            object="<br>".join(html.escape(w) for w in r.warnings), visible=bool(r.warnings)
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
        self.density_figure.y_range.end = 1.45 * top if top > 0 else 1.0  # room for the legend
        found = not math.isnan(r.speed_median)
        self.strips.data = (
            {"x0": [speed_in(r.speed_low, unit)], "x1": [speed_in(r.speed_high, unit)]}
            if found
            else {"x0": [], "x1": []}
        )
        band = outcome.evidence_band
        self.evidence_band.data = (
            {"y0": [band[0]], "y1": [band[1]]} if band else {"y0": [], "y1": []}
        )
        for span in self.medians:
            span.update(location=speed_in(r.speed_median, unit) if found else None)
        label = AXIS_LABELS[outcome.output]
        self.evidence_figure.title.text = f"Sampled {label}"
        self.evidence_figure.yaxis.axis_label = f"{label} ({OUTPUT_UNITS[outcome.output]})"
        for fig in (self.evidence_figure, self.density_figure):
            fig.xaxis.axis_label = f"Impact speed ({unit})"
        self.density_figure.yaxis.axis_label = f"probability per {unit}"
        if first:
            self._place_plots()

    def _interval_layers(self, fig) -> list:
        strip = fig.add_glyph(
            self.strips,
            VStrip(x0="x0", x1="x1", fill_color=MARKER, fill_alpha=0.12, line_alpha=0),
        )
        median = Span(dimension="height", line_color=MARKER, line_width=3, location=None)
        fig.add_layout(median)
        self.medians.append(median)
        return [("90 % interval of the speed", strip)]

    def _evidence_figure(self):
        fig = figure(
            title="Sampled WAD",
            height=260, sizing_mode="stretch_both", tools="pan,wheel_zoom,box_zoom,reset,save",
            toolbar_location="right", name="reconstruct-evidence",
        )  # fmt: skip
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
        fig.xaxis.axis_label = "Impact speed (m/s)"
        add_legend(
            fig,
            [
                ("median of sampled", median),
                ("25–75 %", inner),
                ("5–95 %", outer),
                ("measured ± tolerance", evidence),
                *items,
            ],
        ).location = "bottom_right"
        return fig

    def _density_figure(self):
        fig = figure(
            title="Likely impact speeds", y_range=Range1d(0, 1),
            height=260, sizing_mode="stretch_both", tools="pan,wheel_zoom,box_zoom,reset,save",
            toolbar_location="right", name="reconstruct-density",
        )  # fmt: skip
        items = self._interval_layers(fig)
        bars = fig.add_glyph(
            self.density,
            VBar(
                x="speed", width="width", top="density", fill_color=CURRENT, line_color=CURRENT,
                fill_alpha=0.7,
            ),
        )  # fmt: skip
        style_figure(fig)
        fig.xaxis.axis_label = "Impact speed (m/s)"
        fig.yaxis.axis_label = "probability per m/s"
        add_legend(fig, [("posterior", bars), *items])
        return fig

    def panel(self) -> pn.Row:
        """The tab's content: the evidence form on the left, the answer and plots right."""
        number = {"sizing_mode": "stretch_width"}
        form = pn.Column(
            pn.pane.HTML("<b>Evidence from the scene</b>", margin=(0, 10)),
            pn.widgets.FloatInput.from_param(
                self.param.wrap_distance, label="Wrap-around distance (m), blank if unknown",
                step=0.01, **number,
            ),
            pn.widgets.FloatInput.from_param(
                self.param.C_h, label="Head contact distance C_h (m), blank if unknown",
                step=0.01, **number,
            ),
            pn.widgets.FloatInput.from_param(
                self.param.tolerance, label="Measurement tolerance ± (m)", step=0.01, **number
            ),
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
            pn.widgets.RangeSlider.from_param(
                self.param.speed_range, label="Speeds searched (m/s)", step=0.5, **number
            ),
            pn.Row(
                pn.widgets.Select.from_param(self.param.samples, label="Samples", width=110),
                pn.widgets.IntInput.from_param(self.param.seed, label="Seed", width=110),
            ),
            self.button,
            self.job.progress,
            width=330,
        )  # fmt: skip
        intro = pn.pane.HTML(
            "Works backwards: which impact speeds make this car, with pedestrians drawn "
            "from the stated spread, put the head where it was found? Uses the car of the "
            "side bar (its shape, mass, bonnet and dive).",
            css_classes=["note"],
            sizing_mode="stretch_width",
        )
        right = pn.Column(intro, self.answer, self.message, self.plots, sizing_mode="stretch_both")
        return pn.Row(form, right, sizing_mode="stretch_both")
