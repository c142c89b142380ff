"""The Monte Carlo bands on the four plots: how far real pedestrians (and a car measured to a
tolerance) spread around the curve of the chosen inputs (model/uncertainty.py), against the
plots' x-axis (dashboard/xaxis.py): over impact speeds, or over another input held at each
of its values at the impact speed set."""

from __future__ import annotations

from collections.abc import Callable

import panel as pn
import param

from model import ImpactModel
from model.uncertainty import BAND_OUTPUTS, Bands, InputDistributions, band_steps

from .deferred import Deferred
from .fields import SEED, NumberField
from .jobs import Job
from .tickbox import TickBox
from .xaxis import SPEED_AXIS, STATURE_AXIS, X_AXES, band_grid

OUTPUTS = (*BAND_OUTPUTS, "wrap_ratio")
"""Outputs banded: the four plots' (the wrap plot in both of its modes)."""
STEP_ROWS = 10_000
"""Rows (sample × x value) per step: a step takes ~10 ms on the secant line, ~0.3 s on a profile."""
SETTLE_MS = 250
"""After an input change, wait this long for the next one before sampling (slider drags)."""
BANDS_LABEL = "Bands: spread of real pedestrians"
"""The tick box that shows the bands."""
WHO = {"Any adult": "any", "This height": "height"}


def band_distributions(who: str, model: ImpactModel) -> InputDistributions:
    """Default distributions (an unknown adult); 'height' keeps the side bar's stature (and
    mass, if set) and draws the rest of the body around it."""
    distributions = InputDistributions()
    if who == "height":
        known = ["pedestrian_height"] + (["pedestrian_mass"] if model.pedestrian_mass else [])
        distributions = distributions.fixing(known)
    return distributions


def describe(bands: Bands, who: str, inputs: dict) -> str:
    """One sentence saying what the shading shows: who was sampled (against pedestrian
    height, people of each height), the car's tolerances that apply, and across what."""
    default = InputDistributions()
    height, bmi = default.pedestrian_height, default.body_mass_index
    body = f"BMI {bmi.mean:g} ± {bmi.sd:g} kg/m², body proportions varied"
    if bands.over == STATURE_AXIS:
        people = f"pedestrians of each height ({body}"
    elif who == "any":
        people = f"adults (height {height.mean:.2f} ± {height.sd:.2f} m, {body}"
    else:
        people = f"pedestrians {inputs['pedestrian_height']:.2f} m tall ({body}"
    tolerances = {
        "bonnet_height": f"bonnet edge ± {default.bonnet_height.plus_minus:g} m",
        "bonnet_angle": f"angle ± {default.bonnet_angle.plus_minus:g}°",
    }
    car = ""
    if inputs.get("profile") is None:  # a profile sets the bonnet; a swept input is held
        car = "".join(f"; {text}" for name, text in tolerances.items() if name != bands.over)
    low, high = bands.contact_fraction.min(), bands.contact_fraction.max()
    share = f"{low:.0%}" if f"{low:.0%}" == f"{high:.0%}" else f"{low:.0%} to {high:.0%}"
    across = "the speeds" if bands.over == SPEED_AXIS else f"the {X_AXES[bands.over].lower()}s"
    return (
        f"Shading: 5–95 % and 25–75 % of {bands.samples:,} sampled {people}{car}; seed "
        f"{bands.seed}). Head contact in {share} of them across {across}; the bands "
        "describe those."
    )


HIDDEN_STATUS = "Bands are sampled again when the Collision tab is open."
"""What the bands' note says when the inputs changed while their plots' tab was not open."""


class Variability(param.Parameterized):
    """Whether and how the bands are drawn; recomputes them when the inputs change."""

    show = param.Boolean(default=False, doc="Show the spread of real pedestrians")
    who = param.Selector(default="any", objects=list(WHO.values()), doc="Pedestrians sampled")
    samples = param.Selector(default=2000, objects=[500, 2000, 10000], doc="Samples")
    seed = param.Integer(default=0, bounds=(0, None), doc="Random seed")

    def __init__(self, model: ImpactModel, draw: Callable[[Bands | None], None], **params):
        super().__init__(**params)
        self.model, self.draw = model, draw
        self.job = Job("bands")
        self.seed_field = NumberField(
            SEED, "Seed (same seed, same bands)", str(self.seed), self._seed_typed
        )
        self.switch = TickBox.from_param(self.param.show, BANDS_LABEL)
        self.status = pn.pane.HTML("", css_classes=["note"], margin=(0, 10), name="bands-status")
        self.bands: Bands | None = None
        self.axis = SPEED_AXIS
        """The input the plots run over, which the bands are sampled against."""
        self._key = None  # what the bands shown were computed for
        self._sampling = None  # what the last job started samples the bands for
        self.on_view = True
        """Whether the plots the bands are drawn on are shown (their tab open): bands are
        sampled only then."""
        self.param.watch(lambda *_: self.update(), ["show", "who", "samples", "seed"])
        self.param.watch(self.show_seed, "seed")

    def update(self, axis: str | None = None, delay_ms: int = 0) -> None:
        """Bands for the model's current inputs against `axis` (the plots' x-axis; default:
        the last one given): kept if they are for these already, else dropped at once (stale
        bands would mislead) and sampled anew after `delay_ms`, unless the job running
        samples them already. Nothing is sampled while the bands are off."""
        self.axis = self.axis if axis is None else axis
        if not self.show:
            self.job.cancel()
            if self.bands is not None or self.status.object:  # else nothing shown to clear
                self._set(None, None, "")
            return
        # against speed the bands cover every speed; against another input they are at one
        inputs = self.model.curve_inputs() if self.axis == SPEED_AXIS else self.model.inputs()
        key = (self.axis, inputs, self.who, self.samples, self.seed)
        if key == self._key:
            self.draw(self.bands)
            return
        if self.job.running and key == self._sampling:
            return  # the job running samples these bands already: left to finish
        if not self.on_view:  # dropped (they would be stale) and sampled when shown again
            self.job.cancel()
            self._set(None, None, HIDDEN_STATUS)
            return
        self._sampling = key
        self._set(None, None, f"Sampling {self.samples:,} pedestrians and cars…")
        steps = band_steps(
            inputs,
            band_grid(self.axis),
            self.samples,
            self.seed,
            band_distributions(self.who, self.model),
            OUTPUTS,
            rows=STEP_ROWS,
            over=self.axis,
        )
        self.job.start(
            steps,
            lambda bands: self._set(bands, key, describe(bands, self.who, inputs)),
            lambda message: self._set(None, None, f"⚠ No bands: {message}"),
            delay_ms,
        )

    def plots_shown(self, shown: bool) -> None:
        """The plots shown or hidden (their tab opened or left): bands follow the inputs
        only while shown; on a hidden tab each sampling would take the server's time for
        nothing. Moving between two other tabs changes nothing."""
        if shown != self.on_view:
            self.on_view = shown
            self.update()

    def show_seed(self, *_events) -> None:
        """The seed box shows the seed in use (after a link or a reset), unless it already
        holds that seed as typed."""
        if not (self.seed_field.valid and self.seed_field.value == self.seed):
            self.seed_field.box.value = str(self.seed)

    def _seed_typed(self) -> None:
        """A valid seed typed: bands for it; otherwise the box's note says it is ignored."""
        if self.seed_field.valid:
            self.seed = self.seed_field.value

    def _set(self, bands: Bands | None, key, status: str) -> None:
        self.bands, self._key = bands, key
        self.status.object = status
        self.draw(bands)

    def _options(self) -> list:
        who = pn.widgets.RadioButtonGroup.from_param(
            self.param.who, options=WHO, label="", color="primary", variant="outline"
        )
        return [
            pn.Row(pn.pane.HTML("Sample", margin=(8, 10)), who),
            pn.widgets.Select.from_param(self.param.samples, label="Samples"),
            self.seed_field.panel(),
        ]

    def panel(self, deferred: Deferred) -> pn.Column:
        """The switch, progress, what the shading shows, and the sampling options."""
        options = deferred.card(self._options, title="Band options", sizing_mode="stretch_width")
        return pn.Column(
            self.switch,
            self.job.progress,
            self.status,
            options,
            sizing_mode="stretch_width",
        )
