"""The control panel: widgets built from the model's params, so bounds, units and docs live
in one place (model/impact.py)."""

from __future__ import annotations

import panel as pn

from model import ImpactModel
from model.anthropometry import (
    BODY_MASS_INDEX,
    REFERENCE_HALF_DEPTH,
    REFERENCE_HALF_WIDTH,
    REFERENCE_HEAD_RADIUS,
    scaled_length,
)
from model.presets import car_presets, preset_inputs, preset_profile
from model.profile_io import shipped_profiles

from .car_shape import CarShape
from .deferred import Deferred
from .units import speed_from, speed_in

DEFAULT_PRESET = "1980s saloon (paper)"
STEPS = {
    "car_mass": 10.0,
    "bonnet_height": 0.01,
    "bonnet_angle": 0.5,
    "pedestrian_height": 0.01,
    "braking": 0.05,
    "cg_ratio": 0.005,
    "gyration_ratio": 0.001,
    "wheelbase": 0.05,
    "front_axle_share": 0.01,
    "overhang": 0.01,
    "car_cg_height": 0.01,
    "bounce_frequency": 0.05,
}
BODY_SIZES = {
    # name: (reference value at 1.67 m, or the mass rule), step
    "pedestrian_mass": 1.0,
    "head_radius": 0.005,
    "half_width": 0.005,
    "half_depth": 0.005,
}


def auto_body_size(name: str, stature: float) -> float:
    """The value a body size takes when it follows height (the None of the model)."""
    if name == "pedestrian_mass":
        return BODY_MASS_INDEX * stature**2
    reference = {
        "head_radius": REFERENCE_HEAD_RADIUS,
        "half_width": REFERENCE_HALF_WIDTH,
        "half_depth": REFERENCE_HALF_DEPTH,
    }[name]
    return scaled_length(reference, stature)


class LiveSlider(pn.widgets.FloatSlider):
    """A FloatSlider whose moves reach the model at once. Panel normally holds the first
    change of a widget for 50 ms (`_debounce`) before handling it; changes that arrive
    while one is still pending are merged into it either way, so a fast drag never queues
    stale values, and without the hold each step costs 50 ms less."""

    _debounce = 0


def slider(model: ImpactModel, name: str) -> pn.widgets.FloatSlider:
    """A slider bound to one model param, with the param's label, bounds and doc."""
    parameter = model.param[name]
    return LiveSlider.from_param(
        parameter,
        step=STEPS[name],
        sizing_mode="stretch_width",
    )


class SpeedSlider:
    """The impact-speed slider, shown in the display unit, bound to model.impact_speed [m/s]."""

    def __init__(self, model: ImpactModel, unit: str):
        self.model = model
        self.unit = unit
        low, high = model.param.impact_speed.softbounds
        self.widget = LiveSlider(
            label=f"Impact speed ({unit})",
            start=low,
            end=high,
            step=0.1,
            value=model.impact_speed,
            sizing_mode="stretch_width",
        )
        self.widget.param.watch(self._from_widget, "value")
        model.param.watch(self._from_model, "impact_speed")

    def set_unit(self, unit: str) -> None:
        self.unit = unit
        low, high = self.model.param.impact_speed.softbounds
        self.widget.param.update(
            label=f"Impact speed ({unit})",
            start=round(float(speed_in(low, unit)), 1),
            end=round(float(speed_in(high, unit)), 1),
            value=round(float(speed_in(self.model.impact_speed, unit)), 2),
        )

    def _from_widget(self, event) -> None:
        speed = float(speed_from(event.new, self.unit))
        if abs(speed - self.model.impact_speed) > 1e-9:
            self.model.impact_speed = speed

    def _from_model(self, event) -> None:
        shown = round(float(speed_in(event.new, self.unit)), 2)
        if abs(shown - self.widget.value) > 0.005:
            self.widget.value = shown


class BodySizes:
    """Mass and body sizes that follow height (model value None) unless unticked."""

    def __init__(self, model: ImpactModel):
        self.model = model
        self.follow = pn.widgets.Checkbox(label="Mass and body sizes follow height", value=True)
        self.sliders = {}
        for name, step in BODY_SIZES.items():
            parameter = model.param[name]
            low, high = parameter.softbounds or parameter.bounds
            self.sliders[name] = pn.widgets.FloatSlider(
                label=parameter.label,
                start=low,
                end=high,
                step=step,
                value=auto_body_size(name, model.pedestrian_height),
                disabled=True,
                sizing_mode="stretch_width",
            )
            self.sliders[name].param.watch(self._from_slider, "value")
        self.follow.param.watch(self._follow_changed, "value")
        model.param.watch(self._height_changed, "pedestrian_height")
        self._syncing = False
        explicit = any(getattr(model, name) is not None for name in BODY_SIZES)
        if explicit:
            self.follow.value = False
            self._show_model_values()

    def _show_model_values(self) -> None:
        self._syncing = True
        for name, widget in self.sliders.items():
            value = getattr(self.model, name)
            widget.value = (
                auto_body_size(name, self.model.pedestrian_height) if value is None else value
            )
        self._syncing = False

    def _follow_changed(self, event) -> None:
        for widget in self.sliders.values():
            widget.disabled = event.new
        if event.new:
            self.model.param.update({name: None for name in BODY_SIZES})
            self._show_model_values()
        else:
            self.model.param.update({name: w.value for name, w in self.sliders.items()})

    def _height_changed(self, event) -> None:
        if self.follow.value:
            self._show_model_values()

    def _from_slider(self, event) -> None:
        if not self._syncing and not self.follow.value:
            name = next(n for n, w in self.sliders.items() if w is event.obj)
            setattr(self.model, name, event.new)

    def reset(self) -> None:
        self.follow.value = True
        self.model.param.update({name: None for name in BODY_SIZES})
        self._show_model_values()


class Controls:
    """Every widget of the side bar, built from and bound to one ImpactModel."""

    def __init__(self, model: ImpactModel, unit: str):
        self.model = model
        self.speed = SpeedSlider(model, unit)
        self.sliders = {
            name: slider(model, name)
            for name in (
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
        }
        self.dive = pn.widgets.Switch.from_param(model.param.dive, label="Braking dive")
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
            label="Car preset", options=list(car_presets()), value=DEFAULT_PRESET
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
        self.body.reset()
        self.car_shape.reset()
        self.preset.value = DEFAULT_PRESET

    def panel(self, unit_switch, wrap_switch, bands, buttons, deferred: Deferred) -> pn.Column:
        s = self.sliders
        advanced = deferred.card(
            lambda: [
                pn.pane.HTML("<b>Pedestrian</b>", margin=(0, 10)),
                s["cg_ratio"],
                s["gyration_ratio"],
                self.body.follow,
                *self.body.sliders.values(),
                pn.pane.HTML("<b>Dive car</b>", margin=(0, 10)),
                s["wheelbase"],
                s["front_axle_share"],
                s["overhang"],
                s["car_cg_height"],
                s["bounce_frequency"],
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
            self.speed.widget,
            s["car_mass"],
            s["bonnet_height"],
            s["bonnet_angle"],
            s["pedestrian_height"],
            pn.Row(pn.pane.HTML("Impact on the pedestrian's", margin=(8, 10)), self.orientation),
            s["braking"],
            pn.Row(self.dive, pn.pane.HTML("apply the braking dive", margin=(4, 4))),
            advanced,
            pn.Row(pn.pane.HTML("Speed unit", margin=(8, 10)), unit_switch),
            pn.Row(pn.pane.HTML("Wrap-around", margin=(8, 10)), wrap_switch),
            bands,
            *buttons,
            sizing_mode="stretch_width",
        )
