"""One browser session of the dashboard: its own ImpactModel, figures and sources.

Every input change schedules one refresh; changes that arrive while a refresh is pending
are coalesced into it. The refresh recomputes the curves (only when an input other than the
speed changed), the readout and the animation frames, and updates every ColumnDataSource in
place inside one `pn.io.hold()`, so the browser receives one batched message.
"""

from __future__ import annotations

import html
import io
from dataclasses import dataclass
from pathlib import Path

import panel as pn
import param
from bokeh.models import TextInput, Toggle

from model import ImpactCurves, ImpactModel
from model.export import curves_to_csv, sweep_to_csv
from model.impact_model import INPUT_UNITS
from model.presets import preset_inputs
from model.profile import CarProfile
from model.sweep import Sweep

from .animation import FRAMES, SIDE_CONTAINER, SideView
from .animation_file import animation_caption, animation_gif
from .announce import Announcer
from .car_shape import SECANT
from .controls import DEFAULT_PRESET, Controls
from .data_table import DataTable
from .deferred import Deferred
from .describe import figure_labels, result_announcement, side_view_description
from .drivers import DEFAULT_OUTPUT, DRIVERS_TAB_CSS, DriversTab
from .exports import FigureExport, file_name
from .late_penetration import LatePenetration, found_later
from .links import (
    BAND_OPTIONS,
    BONNET_INPUTS,
    DEFAULT_WRAP,
    LinkState,
    read_link,
    speed_on_grid,
    write_link,
)
from .page import PHONE_COLUMN_CSS, on_phone, page_script, page_template
from .plots import WRAP_MODES, CurvePlots, zones_hold
from .readout import readout_html, warnings_html
from .reconstruction import ReconstructionTab
from .scenarios import SCENARIOS, Scenario, Setting
from .style import PIN_COLOURS, PIN_DASHES, TEXT_STEPS, Look, look_for
from .tickbox import TickBox
from .units import DEFAULT_UNIT, SPEED_UNITS, speed_in
from .variability import SETTLE_MS, Variability
from .xaxis import SPEED_AXIS, X_AXES, axis_curves, plotted_axis, x_value

ADDRESS_BAR_JS = (Path(__file__).parent / "address_bar.js").read_text(encoding="utf-8")
TAB_CSS = (
    ".bk-header .bk-headers-wrapper { flex-wrap: wrap; }"
    " .bk-header .bk-tab { padding: 1px 10px; font-size: var(--pi-text); line-height: 1.3; }"
)
"""Compact tab headers (they take height from the plots at 1366 × 768), on two lines when
the three do not fit (a browser zoomed to 150 %)."""
COLLISION_CSS = (
    """
:host {
  display: grid !important; grid-template-columns: minmax(0, 1fr); align-content: start;
  grid-template-areas: "side" "readout" "plots"; gap: 0 COLUMN_GAPpx;
}
.pi-side {
  grid-area: side; height: max(var(--pi-side-height), 40vh) !important;
  container: SIDE_CONTAINER / inline-size;
}
.pi-readout {
  grid-area: readout; width: auto !important; height: auto !important; min-height: 27em;
}
.pi-plots { grid-area: plots; }
@container collision (min-width: WIDE_TAB) {
  :host {
    grid-template-columns: minmax(0, 1fr) var(--pi-readout-width);
    height: 100% !important; min-height: 0 !important;
    grid-template-rows: minmax(var(--pi-side-height), 1fr)
                        minmax(calc(2 * var(--pi-plot-height)), 2fr);
    grid-template-areas: "side readout" "plots readout";
  }
  .pi-side, .pi-plots { height: auto !important; min-height: 0 !important; }
  .pi-readout { height: 100% !important; min-height: 0; }
}
"""
).replace("SIDE_CONTAINER", SIDE_CONTAINER)
"""The collision tab's grid: the side view over the four plots and the readout in a column
at their right, the plots getting what the side view's smallest height leaves; in a tab
narrower than WIDE_TAB (a zoomed browser, a phone) the three under one another, the readout
at least 27 em tall (its panes measure no height of their own there, so without it the row
was 0 px). Sized by the look's CSS properties (dashboard/style.py, Look.layout_css), and
WIDE_TAB by the look (`for_look`)."""
COLUMN_GAP = 10
"""Pixels between the readout's column and the side view and plots."""
COLLISION_CONTAINER = {"container-type": "inline-size", "container-name": "collision"}
"""The collision tab's box, whose width COLLISION_CSS queries."""
PLOTS_CSS = """
:host {
  display: grid !important; grid-template-columns: minmax(0, 1fr);
  grid-template-rows: repeat(4, var(--pi-plot-height));
}
@container collision (min-width: WIDE_TAB) {
  :host {
    grid-template-columns: repeat(2, minmax(0, 1fr));
    grid-template-rows: repeat(2, minmax(var(--pi-plot-height), 1fr));
  }
}
"""
"""The four plots: two a row beside the readout, one a row in a narrow tab (COLLISION_CSS),
each at least the look's plot height."""


def wide_tab(look: Look) -> float:
    """The narrowest collision tab [px] that holds the readout's column beside two plots of
    the look's smallest plot width: in presenting mode at 150 % zoom of 1366 × 768 the 860 px
    of the desk's look left each plot 240 px, and cut their titles."""
    return look.readout_width + COLUMN_GAP + 2 * look.plot_width


def for_look(css: str, look: Look) -> str:
    """COLLISION_CSS or PLOTS_CSS for a look: its WIDE_TAB and COLUMN_GAP filled in."""
    return css.replace("WIDE_TAB", f"{wide_tab(look):.0f}px").replace("COLUMN_GAP", str(COLUMN_GAP))


PHONE_HIDDEN_TABS_CSS = on_phone('[style*="visibility: hidden"] { display: none !important; }')
"""On a phone, the tabs not shown out of the layout (Panel only makes them invisible), so that
their width cannot widen the page's one column."""
ALERT_OVER_READOUT = {
    "position": "absolute",
    "left": "0",
    "right": "0",
    "bottom": "0",
    "z-index": "1",
    "max-height": "60%",
    "overflow-y": "auto",
}
"""CSS of the warning box: at the bottom of the readout's column, over it (Dashboard.main)."""
FOLD_SIDEBAR_JS = """
const bar = document.getElementById('sidebar'), toggle = document.getElementById('sidebar-toggle')
if (bar && toggle && bar.classList.contains('show') === cb_obj.active) toggle.click()
"""
"""Presenting mode folds the template's sidebar away, and back, with the template's own
toggle (the header's ☰, which also brings it back in one click)."""
RESET_HELP = (
    "Every input, switch and option back to its default. Presenting mode and the text size "
    "stay as they are: they set the view, not the inputs."
)
"""The help of Reset all: a lecturer who resets mid-lecture keeps presenting."""
COLLISION_TAB, RECONSTRUCT_TAB, DRIVERS_TAB, DATA_TAB = range(4)
"""The indices of the page's tabs, in their order."""
SIDE_VIEW_NAME = "Side view of the collision"
INPUT_NAMES = [name for name in ImpactModel.param if name != "name"]
MAX_PINS = len(PIN_COLOURS)


PIN_LABEL_CHARS = 32
"""Longest label of a pin, its number included: a key a class reads at a glance."""


def short_name(car: str) -> str:
    """A car's name without its note in brackets: 'SUV (high front)' → 'SUV'."""
    return car.split(" (")[0]


def difference_parts(model: ImpactModel, preset: str) -> list[str]:
    """What differs from the default inputs, in words: the car preset by its short name (not
    each input it set), then each other input that differs from the preset's, e.g.
    ['SUV profile', 'braking 7.85 m/s²']."""
    baseline = {name: model.param[name].default for name in INPUT_NAMES} | preset_inputs(preset)
    car = short_name(preset) if preset != DEFAULT_PRESET else None
    parts = []
    for name in INPUT_NAMES:
        value = getattr(model, name)
        if name == "impact_speed" or value == baseline[name]:
            continue
        if model.profile is not None and name in BONNET_INPUTS:
            continue  # the profile sets the bonnet itself
        if isinstance(value, CarProfile):
            if value.name == preset:
                car = f"{short_name(preset)} profile"
            else:
                parts.append(f"{short_name(value.name)} profile")
        elif isinstance(value, bool):
            parts.append(("" if value else "no ") + name.replace("_", " "))
        elif isinstance(value, str):
            parts.append(value)
        else:
            parts.append(f"{name.replace('_', ' ')} {value:g} {INPUT_UNITS[name]}")
    return ([car] if car else []) + parts


def pin_label(number: int, parts: list[str]) -> str:
    """The label of pin `number`: '1: braking 7.85 m/s²', at most PIN_LABEL_CHARS long; the
    parts that do not fit are counted ('3: SUV profile +1 more'), a first part too long is
    cut with an ellipsis."""
    head = f"{number}: "
    whole = head + (", ".join(parts) or "default inputs")
    if len(whole) <= PIN_LABEL_CHARS:
        return whole
    for kept in range(len(parts) - 1, 0, -1):
        text = head + ", ".join(parts[:kept]) + f" +{len(parts) - kept} more"
        if len(text) <= PIN_LABEL_CHARS:
            return text
    more = f" +{len(parts) - 1} more" if len(parts) > 1 else ""
    return (head + parts[0])[: PIN_LABEL_CHARS - len(more) - 1] + "…" + more


@dataclass(frozen=True)
class Pin:
    """A pinned state: its curves (drawn dashed) and its pose at head contact (drawn faded
    in the side view), with its number, label and colour."""

    number: int
    label: str
    colour: str
    curves: ImpactCurves
    pose: dict
    inputs: dict
    """Every input when pinned: the pin's curves against another x-axis are swept from them."""


def scenario_caption(scenario: Scenario) -> str:
    """The caption of a scenario as the page shows it: its title, then what to notice."""
    return f"<b>{html.escape(scenario.title)}</b>: {html.escape(scenario.caption)}"


class Dashboard(param.Parameterized):
    """The page of one session. `layout` is what the server shows."""

    speed_unit = param.Selector(
        default=DEFAULT_UNIT, objects=list(SPEED_UNITS), doc="Speed unit shown"
    )
    wrap_mode = param.Selector(
        default=DEFAULT_WRAP, objects=list(WRAP_MODES), doc="Wrap-around plot: distance or ratio"
    )
    presenting = param.Boolean(
        default=False, doc="Presenting mode: large type and lines, the side bar folded away"
    )
    text_step = param.Integer(
        default=0, bounds=(0, len(TEXT_STEPS) - 1), doc="Text size: a step of TEXT_STEPS"
    )
    x_axis = param.Selector(
        default=SPEED_AXIS, objects=list(X_AXES), doc="The input the four plots run over"
    )

    def __init__(self, model: ImpactModel | None = None, link: str = "", **params):
        """A session's dashboard, in the state the query string `link` asks for (its keys that
        cannot be used are said in the side bar, `link_note`)."""
        super().__init__(**params)
        self.model = model or ImpactModel()
        self.plots = CurvePlots()
        self.side_view = SideView()
        self.figure_export = FigureExport(
            {
                "side-view": self.side_view.figure,
                "where-C_h": self.plots.figures["C_h"],
                "when-t_hc": self.plots.figures["t_hc"],
                "how-hard-V_t": self.plots.figures["V_t_ratio"],
                "wrap-around-WAD": self.plots.figures["wrap"],
            }
        )
        self.controls = Controls(self.model, self.speed_unit)
        self.variability = Variability(self.model, self._draw_bands)
        self.late_penetration = LatePenetration(self._draw_penetration)
        self.reconstruction = ReconstructionTab(self.model)
        self.drivers = DriversTab(self.model)
        self.data_table = DataTable(self.model)
        self.readout = pn.pane.HTML(sizing_mode="stretch_width", name="readout")
        self.announcer = Announcer()
        self.alert = pn.pane.Alert(
            alert_type="warning", visible=False, sizing_mode="stretch_width", name="warnings"
        )
        self.link_note = pn.pane.Alert(
            alert_type="info", visible=False, sizing_mode="stretch_width", name="link-note"
        )
        self.address = TextInput(value="", visible=False, name="link")
        """The state's link, for the browser's address bar (dashboard/address_bar.js)."""
        self.folded = Toggle(visible=False, name="sidebar-folded")
        """Whether the template's sidebar is folded away (FOLD_SIDEBAR_JS): presenting mode,
        as the page was built (`header`) and since."""
        self._address_shown = False
        self.pins: list[Pin] = []
        self._pins_made = 0  # the number of the last pin since the pins were cleared
        self._no_pins = pn.pane.HTML(
            "No pins: <i>Pin curves</i> keeps the current curves, dashed, to compare.",
            css_classes=["note"],
            margin=(0, 10),
        )
        self.pin_list = pn.Column(self._no_pins, sizing_mode="stretch_width", name="pin-list")
        """The pins' key: a swatch, the label and a remove button for each pin."""
        self.pinned_figures = TickBox("Pinned figures in the side view", value=True)
        self.pinned_figures.param.watch(self._show_pins, "value")
        self.scenario: str | None = None
        """The comparison shown (dashboard/scenarios.py), until the pins are cleared."""
        self.scenarios = pn.widgets.Select(
            label="Scenarios for a lecture",
            options={"Choose a comparison…": ""}
            | {scenario.title: name for name, scenario in SCENARIOS.items()},
            value="",
            description="Each sets the inputs and pins of a comparison from the paper's "
            "findings in one click, and says what to notice.",
            sizing_mode="stretch_width",
        )
        self.scenarios.param.watch(self._scenario_chosen, "value")
        self.caption = pn.pane.Alert(
            alert_type="info", visible=False, sizing_mode="stretch_width", name="caption"
        )
        self.deferred = Deferred()  # the parts sent after the first view (dashboard/deferred.py)
        self.x_note = pn.pane.HTML(
            "", css_classes=["note"], margin=(0, 10), visible=False, name="x-axis-note"
        )
        """Why the plots, their bands or pins are not all against the chosen x-axis."""
        self._pin_curves: dict = {}  # (pin number, axis) → the pin's curves, or None
        self.template = None
        self.curves = None
        self.result = None
        self._curve_inputs = None
        self._pending = False
        self.open_link(link)
        self._watchers = [
            self.model.param.watch(self._input_changed, INPUT_NAMES),
            self.param.watch(self._display_changed, ["speed_unit", "wrap_mode", "x_axis"]),
            self.variability.param.watch(self._write_link, list(BAND_OPTIONS)),
            self.param.watch(self._look_changed, ["presenting", "text_step"]),
            self.drivers.param.watch(self._write_link, "output"),
        ]
        self.refresh()

    # --- updating -------------------------------------------------------------------------
    def _input_changed(self, *_events) -> None:
        if self._pending:
            return
        self._pending = True
        if pn.state.curdoc is not None and pn.state.curdoc.session_context is not None:
            pn.state.execute(self.refresh, schedule=True)
        else:
            self.refresh()

    def _display_changed(self, *events) -> None:
        if any(event.name == "speed_unit" for event in events):
            self._show_unit()
        self._curve_inputs = None  # redraw the curves in the new unit or mode
        self.refresh()

    def _draw_bands(self, bands) -> None:
        self.plots.show_spread(bands, self.speed_unit, self.wrap_mode)
        self._show_x_note()

    def _draw_penetration(self, curves: ImpactCurves) -> None:
        """The curves shown, now with their `body_penetration` (dashboard/late_penetration.py)."""
        self.curves = curves
        # no pn.io.hold() here: in this worker's next-tick callback it kept the changes from
        # the browser (tests/browser/test_snapshots.py waits for this hatching)
        self.plots.show_penetration(curves, self.speed_unit)
        self._show_table()

    def _show_unit(self) -> None:
        self.controls.speed.set_unit(self.speed_unit)
        self.reconstruction.show(self.speed_unit)
        self.drivers.unit = self.speed_unit

    def refresh(self) -> None:
        """Recompute what the inputs changed and update every source in one batch."""
        self._pending = False
        model, unit, mode = self.model, self.speed_unit, self.wrap_mode
        inputs = model.inputs()
        axis = plotted_axis(self.x_axis, inputs)
        # against another input, the curves are at the current speed: they follow it too
        curve_inputs = (model.curve_inputs() if axis == SPEED_AXIS else inputs, axis)
        new_curves = curve_inputs != self._curve_inputs
        later = axis == SPEED_AXIS and found_later(model)
        if new_curves:
            if axis == SPEED_AXIS:
                self.curves = model.curves(penetration=not later)
            else:
                self.curves = axis_curves(inputs, axis)
        path = model.trajectory(frames=FRAMES)
        self.result = path.result
        at = x_value(inputs, axis, unit)
        with pn.io.hold():
            if new_curves:
                stature = model.pedestrian_height
                self.plots.show(self.curves, self.result, unit, mode, stature, axis, at)
                self.plots.show_pins(self._pin_triples(), unit, mode)
                self.variability.update(axis, delay_ms=SETTLE_MS)
                self.reconstruction.inputs_changed()
                self._curve_inputs = curve_inputs
                if later:  # hatched when the worker has found it
                    self.late_penetration.start(model, self.curves)
                else:
                    self.late_penetration.cancel()
                self._show_x_note()
            else:
                self.plots.show_marker(self.result, unit, mode, at)
            self.side_view.show(path, model.car(), model.surface())
            self._describe_side_view()
            self.readout.object = readout_html(self.result, unit, mode)
            self.announcer.say(result_announcement(self.result, unit))
            self.alert.object = warnings_html(self.result)
            self.alert.visible = bool(self.result.warnings)
            self.drivers.update()
            self._show_table()
        self._write_link()

    def _tab_opened(self, event) -> None:
        """A tab opened: the drivers and the bands follow the inputs only while on view."""
        self.drivers.show(event.new == DRIVERS_TAB)
        self.variability.plots_shown(event.new == COLLISION_TAB)
        self._show_table()

    def _show_table(self, *_events) -> None:
        if self.template is not None and self.tabs.active == DATA_TAB:
            self.data_table.show(self.speed_unit, self.wrap_mode)

    def _describe_side_view(self) -> None:
        model = self.model
        if model.profile is not None:
            car = f"car of the {short_name(model.profile.name)} profile"
        else:
            edge, angle = model.bonnet_height, model.bonnet_angle
            car = f"car with its bonnet edge {edge:g} m high at {angle:g}°"
        text = side_view_description(self.result, self.speed_unit, model.pedestrian_height, car)
        self.side_view.figure.html_attributes = figure_labels(SIDE_VIEW_NAME, text)

    # --- actions --------------------------------------------------------------------------
    def pin(self, *_events, label: str | None = None) -> None:
        """Keep the current curves as a dashed reference and the pose at head contact as a
        faded figure, numbered and labelled by what differs from the defaults (or `label`)."""
        if len(self.pins) == MAX_PINS:
            self.pins.pop(0)
        used = {pin.colour for pin in self.pins}
        colour = next(c for c in PIN_COLOURS if c not in used)
        self._pins_made += 1
        parts = [label] if label else difference_parts(self.model, self.controls.preset.value)
        label = pin_label(self._pins_made, parts)
        pose = self.side_view.contact_pose()
        self.late_penetration.finish_now()  # a pin keeps the curves with their penetration
        curves = self.model.curves() if self.plots.axis != SPEED_AXIS else self.curves
        inputs = self.model.inputs()
        self.pins.append(Pin(self._pins_made, label, colour, curves, pose, inputs))
        self._pin_curves[(self._pins_made, self.plots.axis)] = self.curves
        self._show_pins()

    def remove_pin(self, number: int) -> None:
        """Drop the pin of this number (the others keep theirs)."""
        self.pins = [pin for pin in self.pins if pin.number != number]
        self._pin_curves = {k: v for k, v in self._pin_curves.items() if k[0] != number}
        self._show_pins()

    def clear_pins(self, *_events) -> None:
        self.pins.clear()
        self._pin_curves.clear()
        self._pins_made = 0
        self._show_pins()
        self._leave_scenario()

    def open_scenario(self, name: str) -> None:
        """Show a comparison of dashboard/scenarios.py: everything reset, its pins pinned in
        turn, its current setting shown and its caption said."""
        scenario = SCENARIOS[name]
        self.reset()
        self.clear_pins()
        for setting in scenario.pins:
            self._apply(setting)
            self.refresh()  # the pin takes the curves and pose of these inputs
            self.pin(label=setting.label)
        self._apply(scenario.current)
        self.refresh()
        self.scenario = name
        self.scenarios.value = name
        self.caption.object = scenario_caption(scenario)
        self.caption.visible = True
        self._write_link()

    def _apply(self, setting: Setting) -> None:
        self.controls.preset.value = setting.preset
        self.model.param.update(setting.inputs)

    def _leave_scenario(self) -> None:
        self.scenario = None
        self.scenarios.value = ""
        self.caption.visible = False
        self._write_link()

    def _scenario_chosen(self, event) -> None:
        if event.new and event.new != self.scenario:
            self.open_scenario(event.new)

    def _show_pins(self, *_events) -> None:
        with pn.io.hold():
            self.plots.show_pins(self._pin_triples(), self.speed_unit, self.wrap_mode)
            self._show_x_note()
            self.side_view.show_pins(self.pins if self.pinned_figures.value else [])
            self.pin_list.objects = [self._pin_row(pin) for pin in self.pins] or [self._no_pins]

    def _pin_triples(self) -> list:
        """(label, colour, curves) of each pin drawable against the plots' x-axis: its curves
        against speed, or its inputs swept over the axis at its own impact speed; none for a
        pin whose car profile sets that input (the x note names it)."""
        axis = self.plots.axis
        numbers = {pin.number for pin in self.pins}  # a pin dropped, its curves with it
        self._pin_curves = {key: c for key, c in self._pin_curves.items() if key[0] in numbers}
        triples = []
        for pin in self.pins:
            key = (pin.number, axis)
            if key not in self._pin_curves:
                if axis == SPEED_AXIS:
                    self._pin_curves[key] = pin.curves
                elif plotted_axis(axis, pin.inputs) == axis:
                    self._pin_curves[key] = axis_curves(pin.inputs, axis)
                else:
                    self._pin_curves[key] = None
            if self._pin_curves[key] is not None:
                triples.append((pin.label, pin.colour, self._pin_curves[key]))
        return triples

    def _show_x_note(self) -> None:
        """Say what of the chosen x-axis the plots cannot show: the axis a car profile sets,
        pins a car profile keeps off it; and that curves (and bands) against another input
        are at the impact speed set."""
        chosen, axis = self.x_axis, self.plots.axis
        notes = []
        if axis != chosen:
            notes.append(
                f"The car profile sets the {X_AXES[chosen].lower()}: "
                "the plots are against impact speed."
            )
        if axis != SPEED_AXIS:
            unit = self.speed_unit
            speed = f"{float(speed_in(self.model.impact_speed, unit)):.1f} {unit}"
            curves = "Curves and bands" if self.variability.show else "Curves"
            notes.append(f"{curves} at the impact speed set ({speed}); each pin at its own.")
        if not zones_hold(axis, self.wrap_mode):
            notes.append("No head-test zones on WAD / height: each height has its own.")
        hidden = [
            str(p.number) for p in self.pins if self._pin_curves.get((p.number, axis), 0) is None
        ]
        if hidden:
            notes.append(
                f"Pin {', '.join(hidden)} not drawn: its car profile sets the "
                f"{X_AXES[axis].lower()}."
            )
        self.x_note.object = " ".join(html.escape(note) for note in notes)
        self.x_note.visible = bool(notes)

    def _pin_row(self, pin: Pin) -> pn.Row:
        dash = " ".join(str(length) for length in PIN_DASHES[pin.colour])
        swatch = (  # the pin's line as the plots draw it: its colour and its dash pattern
            f'<svg width="32" height="6" aria-hidden="true" style="margin-right: 8px; '
            f'vertical-align: middle"><line x1="0" y1="3" x2="32" y2="3" stroke="{pin.colour}" '
            f'stroke-width="3" stroke-dasharray="{dash}"/></svg>'
            f"{html.escape(pin.label)}"
        )
        remove = pn.widgets.Button(
            label="✕", width=40, description=f"Remove pin {pin.number}", margin=(2, 5)
        )
        remove.on_click(lambda _event: self.remove_pin(pin.number))
        return pn.Row(
            pn.pane.HTML(swatch, margin=(6, 10), sizing_mode="stretch_width"),
            remove,
            sizing_mode="stretch_width",
        )

    def reset(self, *_events) -> None:
        """Every input, switch and option back to its default; the view (presenting mode
        and the text size) stays as it is (RESET_HELP)."""
        with pn.io.hold():
            self.controls.reset()
            self.variability.param.update(
                {name: self.variability.param[name].default for name in BAND_OPTIONS}
            )
            self.variability.show_seed()
            self.param.update(speed_unit=DEFAULT_UNIT, wrap_mode=DEFAULT_WRAP, x_axis=SPEED_AXIS)
            self.drivers.output = DEFAULT_OUTPUT
            self.link_note.visible = False
            self._leave_scenario()

    def release(self, *_context) -> None:
        """Drop what the session holds once its browser is gone (on_session_destroyed)."""
        model_watcher, display_watcher, bands_watcher, look_watcher, output_watcher = self._watchers
        self.model.param.unwatch(model_watcher)
        self.param.unwatch(display_watcher)
        self.variability.param.unwatch(bands_watcher)
        self.param.unwatch(look_watcher)
        self.drivers.param.unwatch(output_watcher)
        self.variability.job.cancel()
        self.reconstruction.job.cancel()
        self.drivers.job.cancel()
        self.late_penetration.cancel()
        self.pins.clear()
        self.curves = self.result = self.template = None

    def csv(self) -> str:
        """The current curves as CSV, with units and inputs in the header: against impact
        speed, or the swept input's column first (the x-axis chosen); on a profile, with
        the body's penetration found now if the worker has not yet."""
        self.late_penetration.finish_now()
        if isinstance(self.curves, Sweep):
            return sweep_to_csv(self.curves, self.model.inputs())
        return curves_to_csv(self.curves, self.model.inputs())

    def animation_file(self) -> io.BytesIO:
        """The side view's animation for the current inputs as an animated GIF, its name
        (the download's filename) and its caption frame saying the inputs."""
        model = self.model
        path = model.trajectory(frames=FRAMES)
        parts = difference_parts(model, self.controls.preset.value)
        speed = f"{float(speed_in(model.impact_speed, self.speed_unit)):.1f} {self.speed_unit}"
        caption = animation_caption(", ".join(parts) or "default inputs", speed, path)
        self.buttons["animation"].filename = file_name("animation", self.link(), "gif")
        return io.BytesIO(animation_gif(path, model.car(), model.surface(), caption))

    # --- page -----------------------------------------------------------------------------
    # --- the page's link ----------------------------------------------------------------
    def open_link(self, query: str) -> None:
        """Put the page in the state a link's query string asks for: the preset first, then
        the car shape (which may bring its class's preset), then the link's own inputs, the
        display and the bands; each key that cannot be used is said in `link_note`."""
        link = read_link(query, self.controls.car_shape.param.shape.objects)
        if link.scenario is not None:
            self.open_scenario(link.scenario)
        if link.preset is not None:
            self.controls.preset.value = link.preset
        if link.car is not None:
            self.controls.car_shape.shape = link.car
        inputs = dict(link.inputs)
        if "impact_speed" in inputs:
            unit = link.display.get("speed_unit", self.speed_unit)
            inputs["impact_speed"] = speed_on_grid(inputs["impact_speed"], unit)
        self.model.param.update(inputs)
        self.param.update(link.display)
        self._curve_inputs = None  # a scenario's curves were drawn in the default display
        self._show_unit()
        self.variability.param.update(link.bands)
        if link.tornado is not None:
            self.drivers.output = link.tornado
        lines = ["Some settings of this link were not used:", *link.rejected]
        self.link_note.object = "<br>".join(html.escape(line) for line in lines)
        self.link_note.visible = bool(link.rejected)

    def link(self) -> str:
        """The query string of the page's state (no leading '?'): open it to get it back."""
        state = LinkState(
            inputs=self.model.inputs(),
            preset=self.controls.preset.value,
            car=self.controls.car_shape.shape,
            scenario=self.scenario,
            display={
                "speed_unit": self.speed_unit,
                "wrap_mode": self.wrap_mode,
                "presenting": self.presenting,
                "text_step": self.text_step,
                "x_axis": self.x_axis,
            },
            tornado=self.drivers.output,
            bands={name: getattr(self.variability, name) for name in BAND_OPTIONS},
        )
        return write_link(state, DEFAULT_PRESET, SECANT)

    def show_link(self) -> None:
        """From now on, keep the browser's address bar showing the state's link (once the
        page is shown: a change before would not reach the browser's script)."""
        self._address_shown = True
        self._write_link()

    def _write_link(self, *_events) -> None:
        if self._address_shown:
            link = self.link()
            self.address.value = link
            self.figure_export.name_inputs(link)

    def sidebar(self) -> pn.Column:
        unit_switch = pn.widgets.RadioButtonGroup.from_param(
            self.param.speed_unit, label="", color="primary", variant="outline"
        )
        wrap_switch = pn.widgets.RadioButtonGroup.from_param(
            self.param.wrap_mode, label="", color="primary", variant="outline"
        )
        pin = pn.widgets.Button(label="Pin curves", color="primary")
        pin.on_click(self.pin)
        clear = pn.widgets.Button(label="Clear pins")
        clear.on_click(self.clear_pins)
        reset = pn.widgets.Button(  # danger: 4.5:1 contrast, where warning's outline has 1.63:1
            label="Reset all", color="danger", variant="outline", description=RESET_HELP
        )
        reset.on_click(self.reset)
        download = pn.widgets.FileDownload(
            callback=lambda: io.StringIO(self.csv()),
            filename="pedimpact_curves.csv",
            label="⬇ Curves as CSV",
            color="success",
            variant="outline",
            sizing_mode="stretch_width",
        )
        animation = pn.widgets.FileDownload(
            callback=self.animation_file,
            filename="pedimpact_animation.gif",
            label="⬇ Animation for slides (GIF)",
            color="success",
            variant="outline",
            sizing_mode="stretch_width",
        )
        about = pn.widgets.Button(label="About the model", color="light")
        about.on_click(self.open_about)
        export = pn.pane.Bokeh(self.figure_export.layout, sizing_mode="stretch_width")
        buttons = [
            pn.Row(pin, clear, reset),
            self.pin_list,
            self.pinned_figures,
            download,
            export,
            animation,
            about,
        ]
        self.buttons = {
            "pin": pin,
            "clear": clear,
            "reset": reset,
            "download": download,
            "animation": animation,
        }
        bands = self.variability.panel(self.deferred)
        x_axis = pn.widgets.Select.from_param(
            self.param.x_axis,
            options={label: name for name, label in X_AXES.items()},
            name="Plots against",
            description="The input along the four plots' x-axis: impact speed, or another "
            "input across its slider's range at the impact speed set.",
            sizing_mode="stretch_width",
        )
        self.x_axis_select = x_axis
        controls = self.controls.panel(
            unit_switch,
            wrap_switch,
            [x_axis, self.x_note, self.late_penetration.job.progress],
            bands,
            buttons,
            self.deferred,
        )
        return pn.Column(
            self.link_note,
            self.scenarios,
            self.caption,
            controls,
            page_script(self.address, "value", ADDRESS_BAR_JS),
            sizing_mode="stretch_width",
        )

    def main(self) -> pn.Column:
        self.plot_grid = pn.Column(
            # each in a box of its own: Bokeh lines up the frames of figures in one column,
            # which gave every plot the widest axes of the four (the wrap plot's zone labels)
            *(
                pn.Column(
                    pn.pane.Bokeh(fig, sizing_mode="stretch_both"), sizing_mode="stretch_both"
                )
                for fig in self.plots.figures.values()
            ),
            sizing_mode="stretch_both",
            css_classes=["pi-plots"],
            stylesheets=[for_look(PLOTS_CSS, self.look())],
        )
        # The warning lies over the foot of the readout, never below it: shown only without
        # head contact at the current speed, it hides the head-contact rows, empty then, and
        # leaves the plots where they are.
        self.alert.styles = ALERT_OVER_READOUT
        self.readout_column = pn.Column(
            pn.pane.Bokeh(self.side_view.player.controls, sizing_mode="stretch_width"),
            self.readout,
            self.alert,
            pn.pane.Bokeh(self.announcer.region),
            styles={"position": "relative", "overflow-y": "auto"},
            css_classes=["pi-readout"],
        )
        side = pn.Column(  # a Bokeh pane keeps no class of its own
            pn.pane.Bokeh(self.side_view.figure, sizing_mode="stretch_both"),
            sizing_mode="stretch_both",
            css_classes=["pi-side"],
        )
        grid = self.collision_grid = pn.Column(
            side,
            self.readout_column,
            self.plot_grid,
            sizing_mode="stretch_both",
            stylesheets=[for_look(COLLISION_CSS, self.look())],
        )
        collision = pn.Column(grid, sizing_mode="stretch_both", styles=COLLISION_CONTAINER)
        reconstruct = pn.Column(sizing_mode="stretch_both", stylesheets=[PHONE_COLUMN_CSS])
        drivers = pn.Column(
            sizing_mode="stretch_both", stylesheets=[PHONE_COLUMN_CSS, DRIVERS_TAB_CSS]
        )
        self.tabs = pn.Tabs(
            ("Collision: speed → head strike", collision),
            ("Reconstruct: head strike → speed", reconstruct),
            ("What drives it", drivers),
            ("Data table", self.data_table.panel),
            sizing_mode="stretch_both",
            dynamic=False,  # True would fetch stylesheets from a CDN when a tab is first shown
            margin=(0, 5),
            stylesheets=[TAB_CSS, PHONE_COLUMN_CSS, PHONE_HIDDEN_TABS_CSS],
        )
        tab = (self.tabs, "active")
        self.deferred.part(reconstruct, lambda: [self.reconstruction.panel()], opened_by=tab)
        self.deferred.part(drivers, lambda: [self.drivers.panel()], opened_by=tab)
        self.tabs.param.watch(self._tab_opened, "active")
        return self.tabs

    def header(self) -> list:
        """The header's controls: presenting mode (which folds the side bar away) and the
        text size, A− and A+."""
        present = pn.widgets.Toggle.from_param(
            self.param.presenting, label="Presenting", color="light", width=130
        )
        smaller = pn.widgets.Button(label="A−", width=50, description="Smaller text")
        larger = pn.widgets.Button(label="A+", width=50, description="Larger text")
        smaller.on_click(lambda _: self._step_text(-1))
        larger.on_click(lambda _: self._step_text(+1))
        self.header_controls = {"present": present, "smaller": smaller, "larger": larger}
        self._show_text_buttons()
        self.folded.active = self.presenting  # the template folds its sidebar from the start
        return [present, smaller, larger, page_script(self.folded, "active", FOLD_SIDEBAR_JS)]

    def _step_text(self, step: int) -> None:
        low, high = self.param.text_step.bounds
        self.text_step = min(max(self.text_step + step, low), high)

    def _show_text_buttons(self) -> None:
        if hasattr(self, "header_controls"):
            low, high = self.param.text_step.bounds
            self.header_controls["smaller"].disabled = self.text_step == low
            self.header_controls["larger"].disabled = self.text_step == high

    def look(self):
        """The page's look (dashboard/style.py): its mode and text size."""
        return look_for(self.presenting, self.text_step)

    def _look_changed(self, *_events) -> None:
        self.folded.active = self.presenting
        with pn.io.hold():
            self.show_look()
        self._write_link()

    def show_look(self) -> None:
        """Put the look on the figures (their own fonts and strokes) and on the page (its
        text sizes and the collision tab's sizes, as CSS properties on the side bar and the
        main area)."""
        look = self.look()
        for layers in (*self.plots.layers.values(), self.side_view.layers):
            layers.show_look(look)  # on the renderers made later too
        self.drivers.show_look(look)
        self.reconstruction.show_look(look)
        if self.template is not None:
            for part in (self.sidebar_column, self.template.header[0]):
                part.styles = {**part.styles, **look.css()}
            self.tabs.styles = {**self.tabs.styles, **look.css(), **look.layout_css()}
            self.collision_grid.stylesheets = [for_look(COLLISION_CSS, look)]
            self.plot_grid.stylesheets = [for_look(PLOTS_CSS, look)]
        self._show_text_buttons()

    def open_about(self, *_events) -> None:
        if self.template is not None:
            self.template.open_modal()

    def page(self) -> pn.template.BootstrapTemplate:
        """The whole page at once (the server sends it in two steps: dashboard/page.py)."""
        template, sidebar, main = page_template(self.presenting)
        self.put_in(template, sidebar, main)
        self.show_link()
        return template

    def put_in(self, template, sidebar: pn.Column, main: pn.Column) -> None:
        """Fill the empty sidebar and main of the page's template (page_template)."""
        self.template = template
        self.sidebar_column = self.sidebar()
        tabs, header = self.main(), self.header()
        # styled and arranged before they are put in, so that each part's Bokeh models are
        # made once, in one walk, not made and then changed
        self.show_look()
        sidebar.objects = [self.sidebar_column]
        main.objects = [tabs]
        template.header[0].objects = header
