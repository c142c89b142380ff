"""The control panel: widgets built from the model's params, so bounds, units and docs live
in one place (model/impact_model.py)."""

from __future__ import annotations

import panel as pn

from model import ImpactModel
from model.anthropometry import BODY_SIZES, auto_body_size
from model.presets import car_presets, preset_inputs, preset_profile
from model.profile_io import shipped_profiles

from .car_shape import CarShape
from .deferred import Deferred
from .internals import allowed
from .steps import INPUT_STEPS, SPEED_STEP, round_to_step, slider_format
from .tickbox import TickBox
from .units import speed_from, speed_in

DEFAULT_PRESET = "1980s saloon (paper)"
SLIDERS = (
    "car_mass",
    "bonnet_height",
    "bonnet_angle",
    "pedestrian_height",
    "braking",
    "cg_ratio",
    "gyration_ratio",
    "wheelbase",
    "front_axle_share",
    "overhang",
    "car_cg_height",
    "bounce_frequency",
)
"""The inputs with a slider of their own (the speed and the body sizes have theirs)."""


PRESET_HELP = (
    "Sets the car's mass, bonnet and dive values to a representative car of its class; the "
    "note below says what it stands for. Any slider can then be moved on its own."
)


def help_text(name: str) -> str:
    """A control's short help: the doc of the model input it sets (model/impact_model.py)."""
    return ImpactModel.param[name].doc


def with_help(widget, name: str) -> pn.Row:
    """A slider with a "?" beside it that shows the input's help (Panel's sliders have no
    `description` of their own)."""
    return pn.Row(
        widget,
        pn.widgets.TooltipIcon(value=help_text(name), margin=(18, 0, 0, 0)),
        sizing_mode="stretch_width",
    )


class LiveSlider(pn.widgets.FloatSlider):
    """A FloatSlider whose moves reach the model at once. Panel normally holds the first
    change of a widget for 50 ms (`_debounce`) before handling it; changes that arrive
    while one is still pending are merged into it either way, so a fast drag never queues
    stale values, and without the hold each step costs 50 ms less. Panel's hold stays
    without internals (dashboard/internals.py)."""

    if allowed("debounce"):
        _debounce = 0


def on_step(model: ImpactModel, name: str, value: float) -> float:
    """A slider's value as the model takes it: to the slider's step, within the input's
    bounds (a browser may send 0.30000000000000004 for the end of a slider at 0.3)."""
    low, high = model.param[name].bounds
    return min(max(round_to_step(value, INPUT_STEPS[name]), low), high)


def slider(model: ImpactModel, name: str) -> pn.widgets.FloatSlider:
    """A slider bound both ways to one model param, with the param's label and range."""
    parameter, step = model.param[name], INPUT_STEPS[name]
    start, end = parameter.get_soft_bounds()
    widget = LiveSlider(
        label=parameter.label,
        start=start,
        end=end,
        step=step,
        format=slider_format(step),
        value=getattr(model, name),
        sizing_mode="stretch_width",
    )
    widget.param.watch(lambda event: setattr(model, name, on_step(model, name, event.new)), "value")
    model.param.watch(lambda event: setattr(widget, "value", event.new), name)
    return widget


class SpeedSlider:
    """The impact-speed slider, shown in the display unit, bound to model.impact_speed [m/s].

    The slider holds the model's speed converted exactly, shown to its step; only a move of
    the slider itself sets the model's speed."""

    def __init__(self, model: ImpactModel, unit: str):
        self.model = model
        self.unit = unit
        self.widget = LiveSlider(
            step=SPEED_STEP, format=slider_format(SPEED_STEP), sizing_mode="stretch_width"
        )
        self._syncing = False
        self.set_unit(unit)
        self.widget.param.watch(self._from_widget, "value")
        model.param.watch(self._from_model, "impact_speed")

    def set_unit(self, unit: str) -> None:
        self.unit = unit
        low, high = self.model.param.impact_speed.get_soft_bounds()
        self._show(
            label=f"Impact speed ({unit})",
            start=round_to_step(float(speed_in(low, unit)), SPEED_STEP),
            end=round_to_step(float(speed_in(high, unit)), SPEED_STEP),
            value=float(speed_in(self.model.impact_speed, unit)),
        )

    def _show(self, **values) -> None:
        self._syncing = True
        try:
            self.widget.param.update(**values)
        finally:
            self._syncing = False

    def _from_widget(self, event) -> None:
        if not self._syncing:
            self.model.impact_speed = float(speed_from(event.new, self.unit))

    def _from_model(self, event) -> None:
        self._show(value=float(speed_in(event.new, self.unit)))


class BodySizes:
    """Mass and body sizes that follow height (model value None) unless unticked. The
    widgets follow the model: a size set there (from a link, say) unticks the box."""

    def __init__(self, model: ImpactModel):
        self.model = model
        self.follow = TickBox("Mass and body sizes follow height", value=True)
        self.sliders = {}
        for name in BODY_SIZES:
            parameter = model.param[name]
            step = INPUT_STEPS[name]
            self.sliders[name] = pn.widgets.FloatSlider(
                label=parameter.label,
                start=parameter.get_soft_bounds()[0],
                end=parameter.get_soft_bounds()[1],
                step=step,
                format=slider_format(step),
                disabled=True,
                sizing_mode="stretch_width",
            )
            self.sliders[name].param.watch(self._from_slider, "value")
        self._syncing = False
        self._show_model_values()
        self.follow.param.watch(self._follow_changed, "value")
        model.param.watch(self._show_model_values, ["pedestrian_height", *BODY_SIZES])

    def _show_model_values(self, *_events) -> None:
        """Tick, enable and set the widgets as the model stands."""
        explicit = any(getattr(self.model, name) is not None for name in BODY_SIZES)
        self._syncing = True
        try:
            self.follow.value = not explicit
            for name, widget in self.sliders.items():
                value = getattr(self.model, name)
                auto = auto_body_size(name, self.model.pedestrian_height)
                widget.param.update(value=auto if value is None else value, disabled=not explicit)
        finally:
            self._syncing = False

    def _follow_changed(self, event) -> None:
        if self._syncing:
            return
        if event.new:
            self.model.param.update(dict.fromkeys(BODY_SIZES))
        else:  # the sizes as shown, to the sliders' steps
            self.model.param.update(
                {
                    name: on_step(self.model, name, widget.value)
                    for name, widget in self.sliders.items()
                }
            )

    def _from_slider(self, event) -> None:
        if not self._syncing and not self.follow.value:
            name = next(n for n, w in self.sliders.items() if w is event.obj)
            setattr(self.model, name, on_step(self.model, name, event.new))


class Controls:
    """Every widget of the side bar, built from and bound to one ImpactModel."""

    def __init__(self, model: ImpactModel, unit: str):
        self.model = model
        self.speed = SpeedSlider(model, unit)
        self.sliders = {name: slider(model, name) for name in SLIDERS}
        self.dive = TickBox.from_param(model.param.dive, "Apply the braking dive")
        self.orientation = pn.widgets.RadioButtonGroup.from_param(
            model.param.orientation, color="primary", variant="outline"
        )
        self.assumption = pn.widgets.Select.from_param(
            model.param.impact_assumption,
            label="Primary impact assumption",
            description=model.param.impact_assumption.doc,
        )
        self.body = BodySizes(model)
        self.preset = pn.widgets.Select(
            label="Car preset",
            options=list(car_presets()),
            value=DEFAULT_PRESET,
            description=PRESET_HELP,
        )
        self.preset_note = pn.pane.HTML(
            car_presets()[DEFAULT_PRESET]["note"], css_classes=["note"], margin=(0, 10)
        )
        self.preset.param.watch(self._preset_changed, "value")
        self.car_shape = CarShape(model)
        self.car_shape.bind_bonnet_sliders(
            [self.sliders["bonnet_height"], self.sliders["bonnet_angle"]]
        )
        self.car_shape.param.watch(self._shape_changed, "shape")

    def _shape_changed(self, event) -> None:
        """A shipped profile brings its class's preset (mass, dive car), and so its wheels."""
        for name in car_presets():
            if shipped_profiles()[preset_profile(name)].name == event.new:
                self.preset.value = name

    def _preset_changed(self, event) -> None:
        self.model.param.update(preset_inputs(event.new))
        self.car_shape.choose(shipped_profiles()[preset_profile(event.new)].name)
        self.preset_note.object = car_presets()[event.new]["note"]

    def reset(self) -> None:
        """Every input back to its default."""
        defaults = {
            name: parameter.default
            for name, parameter in self.model.param.objects().items()
            if name != "name"
        }
        self.model.param.update(defaults)
        self.car_shape.reset()
        self.preset.value = DEFAULT_PRESET

    def panel(
        self, unit_switch, wrap_switch, x_axis, bands, buttons, deferred: Deferred
    ) -> pn.Column:
        """The side bar's inputs, then the display switches, the plots' x-axis (a widget
        and its note), the bands and the `buttons`."""

        def help_of(name: str) -> pn.Row:
            return with_help(self.sliders[name], name)

        advanced = deferred.card(
            lambda: [
                pn.pane.HTML("<b>Pedestrian</b>", margin=(0, 10)),
                help_of("cg_ratio"),
                help_of("gyration_ratio"),
                self.body.follow,
                *(with_help(w, name) for name, w in self.body.sliders.items()),
                pn.pane.HTML("<b>Dive car</b>", margin=(0, 10)),
                help_of("wheelbase"),
                help_of("front_axle_share"),
                help_of("overhang"),
                help_of("car_cg_height"),
                help_of("bounce_frequency"),
                self.assumption,
            ],
            title="Advanced",
            sizing_mode="stretch_width",
        )
        profile = deferred.card(
            lambda: [self.car_shape.panel()],
            title="Car profile: head contact, your own car",
            sizing_mode="stretch_width",
        )
        return pn.Column(
            self.preset,
            self.preset_note,
            self.car_shape.select,
            profile,
            with_help(self.speed.widget, "impact_speed"),
            help_of("car_mass"),
            help_of("bonnet_height"),
            help_of("bonnet_angle"),
            help_of("pedestrian_height"),
            pn.Row(
                pn.pane.HTML("Impact on the pedestrian's", margin=(8, 10)),
                self.orientation,
                pn.widgets.TooltipIcon(value=help_text("orientation"), margin=(12, 0, 0, 0)),
            ),
            help_of("braking"),
            pn.Row(self.dive, pn.widgets.TooltipIcon(value=help_text("dive"))),
            advanced,
            pn.Row(pn.pane.HTML("Speed unit", margin=(8, 10)), unit_switch),
            pn.Row(pn.pane.HTML("Wrap-around", margin=(8, 10)), wrap_switch),
            *x_axis,
            bands,
            *buttons,
            sizing_mode="stretch_width",
        )
