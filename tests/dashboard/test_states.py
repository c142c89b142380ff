"""A model-based test of the dashboard, without a browser: a hypothesis state machine whose
rules are what a user can do through the widgets, with the invariants below checked after
every step against the library's own outputs for the model's inputs.

Run: ``python -m pytest tests/dashboard/test_states.py -q``. PEDIMPACT_STATE_STEPS sets the
number of steps (default a few hundred; ten times more with PEDIMPACT_HYPOTHESIS=long);
PEDIMPACT_STATES_SKIP=name1,name2 skips the named invariants (see INVARIANTS) and user
actions (see USES), to look past a known failure for others; PEDIMPACT_STATES_SHRINK=0
reports a failure unshrunk.
"""

from __future__ import annotations

import hashlib
import html
import logging
import math
import os
import re
import time
from decimal import Decimal
from urllib.parse import parse_qsl

import numpy as np
import panel as pn
from bokeh.models import Legend, Slider
from hypothesis import Phase, settings
from hypothesis import strategies as st
from hypothesis.stateful import (
    RuleBasedStateMachine,
    invariant,
    rule,
    run_state_machine_as_test,
)

from dashboard.board import COLLISION_TAB, DATA_TAB, MAX_PINS, RECONSTRUCT_TAB, Dashboard
from dashboard.car_shape import SECANT
from dashboard.controls import DEFAULT_PRESET
from dashboard.data_table import NO_VALUE
from dashboard.describe import speed_text
from dashboard.layers import has_rows
from dashboard.plots import PLOTS, SCALES
from dashboard.scenarios import SCENARIOS
from dashboard.variability import HIDDEN_STATUS
from dashboard.xaxis import BAND_POINTS, X_POINTS
from model import ImpactModel
from model.presets import CAR_INPUTS
from model.uncertainty import BAND_SPEEDS, InputDistributions, bands


# --- the page's URL: all of its knowledge is in these two adapters ---------------------------
def board_from(query: str) -> Dashboard:
    """A new session opened with this URL query string, its deferred parts filled (in the
    server's order: the dashboard from its link, the page, then the parts sent after the
    first view)."""
    board = Dashboard(link=query)
    board.page()
    board.deferred.fill_all()
    return board


def query_of(board: Dashboard) -> str:
    """The URL query string the session shows now."""
    return board.address.value


# --- the test's own reference values ---------------------------------------------------------
TO_UNIT = {"m/s": 1.0, "km/h": 3.6, "mph": 1.0 / 0.44704}
"""Speed in the unit per m/s (1 km/h = 1/3.6 m/s, 1 mph = 0.44704 m/s exactly)."""
URL_SPEED_DECIMALS = 4
"""Decimals of a URL's impact speed [m/s]: 1e-4 m/s is below every unit's shown 0.01."""
BODY_FIELDS = {  # model input: (orientation it is used in, Pedestrian field)
    "pedestrian_mass": ("side", "mass"),
    "head_radius": ("side", "head_radius"),
    "half_width": ("side", "cg_offset"),
    "half_depth": ("front", "cg_offset"),
}
BONNET = {"bonnet_height": "bonnet_height", "bonnet_angle": "nominal_angle"}
"""Bonnet sliders a profile overrides, and the profile attribute they show."""
READOUT = (  # label start, result field, kind; first match wins
    ("body inside the car", "body_penetration", "m"),
    ("V<sub>ph</sub>", "V_ph", "speed"),
    ("V<sub>pv</sub>", "V_pv", "speed"),
    ("ω", "omega", "rad/s"),
    ("V<sub>r</sub>", "V_r", "speed"),
    ("θ", "theta_deg", "°"),
    ("t<sub>hc</sub>", "t_hc", "ms"),
    ("C<sub>h</sub>", "C_h", "m"),
    ("WAD", "wrap", "wrap"),
    ("V<sub>t</sub> /", "V_t_ratio", ""),
    ("V<sub>t</sub>", "V_t", "speed"),
)
ROW = re.compile(
    r'<tr[^>]*><th scope="row"[^>]*>(.*?)</th>'
    r'<td[^>]* class="num">(.*?)</td><td[^>]*>(.*?)</td></tr>'
)
TITLE = re.compile(r"At impact speed (\S+) (.+?)</caption>")
EVIDENCE_VALUES = {  # box: what a user may type there
    "wrap_distance": ["", "1.8", "2.3", "0", "-1", "100", "1e20", "abc"],
    "C_h": ["", "0.8", "1.2", "-10", "100", "1e20", "1,2"],
    "tolerance": ["0.05", "0.2", "0", "-0.1", "1e20", ""],
    "seed": ["0", "7", "3.5", "-1", "1e20", "x"],
}


def decimals(number) -> int:
    """Decimals a number needs, written shortest (1100.0 → 0, 0.005 → 3)."""
    exponent = Decimal(str(number)).normalize().as_tuple().exponent
    return max(0, -exponent)


def shown_decimals(widget) -> tuple[int, bool]:
    """(decimals, whether they go when zero) of what a slider shows, from its format
    (numeral, as '0[.]00': '[.]' drops the point and zeros of a whole number; or printf)."""
    fmt = widget.format if widget.format is not None else DEFAULT_SLIDER_FORMAT
    if not isinstance(fmt, str):  # a TickFormatter carries its format string
        fmt = fmt.format
    printf = re.search(r"%[^a-z]*\.(\d+)f", fmt)
    if printf:
        return int(printf.group(1)), False
    fraction = re.search(r"(\[?)\.\]?([0\[\]]*)", fmt)
    if not fraction:
        return 0, False
    return fraction.group(2).count("0"), bool(fraction.group(1))


DEFAULT_SLIDER_FORMAT = Slider().format
"""What a Bokeh slider shows when its widget sets no format."""


def close(shown: float, value: float, step: float) -> bool:
    """Whether a widget at `step` precision shows `value`."""
    return abs(shown - value) <= step / 2 + 1e-9


def nan_equal(actual, expected) -> bool:
    a = np.asarray(actual, dtype=float)
    b = np.asarray(expected, dtype=float)
    return a.shape == b.shape and bool(np.allclose(a, b, rtol=1e-9, atol=1e-12, equal_nan=True))


# --- run-wide counts and captured log records ------------------------------------------------
STATS = {
    "steps": 0,
    "actions": 0,
    "sessions": 0,
    "states": set(),
    "errors": set(),
    "links": {},
    "bands_against_x": 0,
}
"""What the run did; bands_against_x counts the checks of bands drawn against another input."""
SAVE_LINKS = os.environ.get("PEDIMPACT_STATES_SAVE")
"""A file to write the links of the states reached to, one per line, in the order first
reached (tests/browser/state_links.txt is such a file, replayed in the browser)."""


class Captured(logging.Handler):
    """Every record at ERROR or above, from any logger it is attached to."""

    def __init__(self):
        super().__init__(logging.ERROR)
        self.records: list[logging.LogRecord] = []

    def emit(self, record):
        if record not in self.records:
            self.records.append(record)


CAPTURED = Captured()
LOGGERS = ("", "bokeh", "panel", "pedimpact", "tornado", "param")

SKIP = {name for name in os.environ.get("PEDIMPACT_STATES_SKIP", "").split(",") if name}
INVARIANTS = {
    "errors": "no exception and nothing logged at ERROR",
    "widgets": "every widget shows the model's value, in the display unit",
    "body_sizes": "the body-size sliders show the model's values, or follow height as ticked",
    "precision": "no slider shows fewer decimals than its step has",
    "precision_extra": "no slider shows more decimals than its step has",
    "readout": "the readout shows the library's result in the display unit",
    "readout_wrap": "... and its wrap-around row follows the wrap switch",
    "plots": "the four plots show the library's curves, marker and pins",
    "x_axis": "the plotted x column is the chosen input's slider grid, the marker at its value",
    "described": "every figure is named by its title and its description says the marker",
    "announced": "the live region says the library's head strike at the speed shown",
    "data_table": "the Data table, when shown, holds the library's values at its speeds",
    "bands": "the Monte Carlo bands are drawn against the plots' x-axis, in the display unit and "
    "mode, or not at all",
    "bands_current": "... and they are the library's bands for the inputs shown (never stale "
    "after a change of x-axis or of a slider)",
    "animation": "the animation frames are the library's trajectory",
    "wheels": "the drawn wheels are the modelled car's, under its surface and on the ground",
    "evidence": "the evidence boxes hold what the reconstruction uses, or it says why not",
    "url_rounding": "URL values are written at their widget's step",
    "drawn": "every source that holds rows is drawn: no renderer made only when first needed "
    "(dashboard/layers.py) is missing, and each key entry's renderer is in its figure",
    "url": "the URL opened in a new session gives the same inputs, unit, mode and car shape",
    "url_car": "... and, with a car profile, the same car inputs (mass, wheels...)",
    "url_widgets": "... and its widgets show the same",
    "url_preset": "... and the same car preset",
    "url_options": "... and the same band options",
    "reset": "after Reset all every input and switch is at its default",
    "reset_options": "... and so is every band option",
}


def state_key(board: Dashboard) -> str:
    inputs = board.model.inputs()
    inputs["profile"] = None if inputs["profile"] is None else inputs["profile"].name
    text = repr((sorted(inputs.items()), board.speed_unit, board.wrap_mode))
    return hashlib.sha1(text.encode()).hexdigest()


class Page:
    """Handles on the widgets of one session's page."""

    def __init__(self, board: Dashboard):
        controls = board.controls
        sidebar = [found for part in board.template.sidebar for found in [part]]
        groups = [w for part in sidebar for w in part.select(pn.widgets.RadioButtonGroup)]

        def group(values):
            return next(w for w in groups if set(w.values) == set(values))

        self.unit = group(TO_UNIT)
        self.wrap = group(["distance", "ratio"])
        self.who = group(["any", "height"])
        self.sliders = dict(controls.sliders)
        self.body = dict(controls.body.sliders)
        self.speed = controls.speed.widget
        self.follow = controls.body.follow
        self.choices = {
            "dive": controls.dive,
            "orientation": controls.orientation,
            "impact_assumption": controls.assumption,
            "contact": controls.car_shape.contact,
        }
        self.shape = controls.car_shape.select
        self.preset = controls.preset
        self.bands = board.variability.switch
        self.band_samples = next(
            w for part in sidebar for w in part.select(pn.widgets.Select) if w.label == "Samples"
        )
        self.band_seed = board.variability.seed_field.box
        self.cards = [card for part in sidebar for card in part.select(pn.Card)]
        tab = board.tabs[1]
        self.evidence = {name: field.box for name, field in board.reconstruction.fields.items()}
        self.recon_samples = next(w for w in tab.select(pn.widgets.Select) if w.label == "Samples")
        self.recon_choices = [
            w for w in tab.select(pn.widgets.RadioButtonGroup) if w is not self.who
        ]
        self.tabs = board.tabs
        self.tornado_output = next(
            w for w in board.tabs[2].select(pn.widgets.Select) if w.name == "Output ranked"
        )
        self.x_axis = next(
            w
            for part in sidebar
            for w in part.select(pn.widgets.Select)
            if w.name == "Plots against"
        )
        self.frame = board.side_view.player.slider
        self.scenarios = board.scenarios

    def float_sliders(self) -> dict:
        return {**self.sliders, **self.body, "impact_speed": self.speed}

    def snapshot(self) -> dict:
        """What the side bar shows: (value, disabled) by widget, floats at step precision."""
        shown = {}
        for name, widget in self.float_sliders().items():
            shown[name] = (round(widget.value / widget.step) * widget.step, widget.disabled)
        for name, widget in self.choices.items():
            shown[name] = (widget.value, widget.disabled)
        shown["follow"] = (self.follow.value, self.follow.disabled)
        shown["speed_label"] = (self.speed.label, False)
        shown["unit"] = (self.unit.value, False)
        shown["wrap"] = (self.wrap.value, False)
        shown["shape"] = (self.shape.value, False)
        shown["bands"] = (self.bands.value, False)
        shown["x_axis"] = (self.x_axis.value, False)
        return shown


EXPECTED: dict = {}
"""The library's outputs by inputs, kept for the run: the states repeat (presets, defaults)."""


def expected_of(board: Dashboard, cache: dict = EXPECTED) -> tuple:
    """(model, curves, result, trajectory) of the library for the board's inputs."""
    inputs = board.model.inputs()
    named = inputs | {"profile": None if inputs["profile"] is None else id(inputs["profile"])}
    key = repr(sorted(named.items()))
    if key not in cache:
        model = ImpactModel(**inputs)
        curve_key = repr(sorted((k, v) for k, v in named.items() if k != "impact_speed"))
        curves = cache.get(curve_key) or model.curves()
        cache[curve_key] = curves
        path = model.trajectory(frames=len(board.side_view.frames.data["head_x"]) or 1)
        cache[key] = (model, curves, path.result, path)
    return cache[key]


def scenario_pins(name: str) -> list:
    """The inputs of a scenario's pins (dashboard/scenarios.py), oldest first."""
    return [setting.model().inputs() for setting in SCENARIOS[name].pins]


SWEEPS: dict = {}
"""The library's sweeps by inputs and axis, kept for the run."""
PROFILE_SET = ("bonnet_height", "bonnet_angle")
"""Inputs a car profile sets: no curve over them with a profile (drawn against speed)."""


def plotted_axis(axis: str, inputs: dict) -> str:
    """The input the plots run over: the chosen one, or impact speed where a car profile
    sets it."""
    return "impact_speed" if inputs["profile"] is not None and axis in PROFILE_SET else axis


def axis_grid(axis: str) -> np.ndarray:
    """The values a plot against `axis` runs over: X_POINTS from the start to the end of the
    input's side-bar slider."""
    slider = ImpactModel.param[axis]
    return np.linspace(*slider.get_soft_bounds(), X_POINTS)


def curves_against(inputs: dict, axis: str, cache: dict = SWEEPS):
    """The library's curves for `inputs` against `axis`: `curves()` over speed, else
    `sweep(axis, grid)` at the inputs' own impact speed."""
    named = inputs | {"profile": None if inputs["profile"] is None else id(inputs["profile"])}
    key = (repr(sorted(named.items())), axis)
    if key not in cache:
        model = ImpactModel(**inputs)
        cache[key] = (
            model.curves() if axis == "impact_speed" else model.sweep(axis, axis_grid(axis))
        )
    return cache[key]


BANDS: dict = {}
"""The library's bands by what they are for, kept for the run."""


def library_bands(inputs: dict, axis: str, who: str, samples: int, seed: int, cache=BANDS):
    """The library's bands for `inputs` against `axis` (BAND_POINTS across its slider, or
    BAND_SPEEDS), for the side bar's band options: 'height' knows the stature (and a mass
    set)."""
    if axis == "impact_speed":  # over every speed: the speed set does not matter
        inputs = {**inputs, "impact_speed": ImpactModel.param.impact_speed.default}
    known = ["pedestrian_height"] + (["pedestrian_mass"] if inputs["pedestrian_mass"] else [])
    distributions = InputDistributions().fixing(known if who == "height" else [])
    named = inputs | {"profile": None if inputs["profile"] is None else id(inputs["profile"])}
    key = (repr(sorted(named.items())), axis, who, samples, seed)
    if key not in cache:
        if axis == "impact_speed":
            grid = BAND_SPEEDS
        else:  # BAND_POINTS across the input's side-bar slider
            grid = np.linspace(*ImpactModel.param[axis].get_soft_bounds(), BAND_POINTS)
        cache[key] = bands(
            inputs, grid, n=samples, seed=seed, distributions=distributions, over=axis
        )
    return cache[key]


class DashboardStates(RuleBasedStateMachine):
    """One session, driven through its widgets."""

    def __init__(self):
        super().__init__()
        self.errors: list[str] = []
        CAPTURED.records.clear()  # each run of the machine starts a clean log
        self.actions: list[str] = []
        self.open(board_from(""))
        self.bound_sampling()

    def bound_sampling(self) -> None:
        """The test's bound on the Monte Carlo: the user picks the smallest sample sizes."""
        self.set("band samples", self.page.band_samples, 500)
        self.set("reconstruction samples", self.page.recon_samples, 500)

    def open(self, board: Dashboard) -> None:
        self.board, self.page = board, Page(board)
        # the library's curves of each pin, oldest first: a link pins only its scenario's
        self.pins: list = scenario_pins(board.scenario) if board.scenario else []
        self.typed: dict = {}  # evidence box: last value typed there
        STATS["sessions"] += 1

    # --- acting -------------------------------------------------------------------------------
    def act(self, what: str, action, *args) -> None:
        """Do one user action; an exception is recorded, as the server would log it."""
        self.actions.append(what)
        STATS["actions"] += 1
        try:
            action(*args)
        except Exception as error:  # the "errors" invariant reports it
            self.errors.append(f"{what}: {type(error).__name__}: {error}")
            STATS["errors"].add(f"{type(error).__name__}: {error}"[:120])
        STATS["states"].add(state_key(self.board))
        STATS["links"].setdefault(query_of(self.board), None)

    def set(self, what: str, widget, value) -> None:
        self.act(f"{what} = {value!r}", setattr, widget, "value", value)

    def type_into(self, what: str, widget, value) -> None:
        """Type into a text box: the browser sends the text as typed."""
        self.set(f"type into {what}", widget, value)

    @property
    def secant(self) -> bool:
        return self.board.model.profile is None

    # --- what a user does: one rule draws which (hypothesis's swarm testing, which turns
    # rules off per run, made a few runs of one rule repeated), a slider move most often ------
    @rule(data=st.data())
    def step(self, data):
        use = data.draw(st.sampled_from([u for u in USES if u not in SKIP]), label="use")
        STATS["steps"] += 1
        getattr(self, use)(data)

    def move_slider(self, data):
        sliders = {**self.page.sliders, "impact_speed": self.page.speed}
        if not self.page.follow.value:
            sliders |= self.page.body
        enabled = sorted(name for name, widget in sliders.items() if not widget.disabled)
        name = data.draw(st.sampled_from(enabled), label="slider")
        widget = sliders[name]
        start, end, step = widget.start, widget.end, widget.step
        value = data.draw(
            st.one_of(
                st.sampled_from([start, end]),
                st.integers(0, int((end - start) / step)).map(lambda i: start + i * step),
                st.floats(start, end),  # a drag lands between the steps
            ),
            label="value",
        )
        self.set(name, widget, value)

    def switch_unit(self, data):
        self.set("speed unit", self.page.unit, data.draw(st.sampled_from(sorted(TO_UNIT))))

    def switch_wrap(self, data):
        self.set("wrap-around", self.page.wrap, data.draw(st.sampled_from(["distance", "ratio"])))

    def choose(self, data):
        name = data.draw(st.sampled_from(sorted(self.page.choices)), label="choice")
        widget = self.page.choices[name]
        options = [True, False] if name == "dive" else list(widget.values)
        self.set(name, widget, data.draw(st.sampled_from(options), label="option"))

    def choose_car_shape(self, data):
        if self.board.variability.show:  # bands on a profile take seconds
            return
        options = list(self.page.shape.options)
        self.set("car shape", self.page.shape, data.draw(st.sampled_from(options), label="shape"))

    def choose_preset(self, data):
        if self.board.variability.show and not self.secant:
            return
        options = list(self.page.preset.options)
        self.set("preset", self.page.preset, data.draw(st.sampled_from(options), label="preset"))

    def tick_follow_height(self, data):
        self.set("body sizes follow height", self.page.follow, data.draw(st.booleans()))

    def open_card_or_tab(self, data):
        card = data.draw(st.sampled_from(self.page.cards), label="card")
        collapsed = data.draw(st.booleans(), label="collapsed")
        self.act(
            f"card {card.title!r} collapsed={collapsed}", setattr, card, "collapsed", collapsed
        )
        tab = data.draw(st.sampled_from([COLLISION_TAB, RECONSTRUCT_TAB, DATA_TAB]), label="tab")
        self.set("tab", self.page.tabs, tab)

    def band_options(self, data):
        if self.board.variability.show and not self.secant:
            return
        self.set("band sample", self.page.who, data.draw(st.sampled_from(["any", "height"])))
        self.set("band seed", self.page.band_seed, data.draw(st.sampled_from(["0", "1", "3"])))

    def type_evidence(self, data):
        box = data.draw(st.sampled_from(sorted(EVIDENCE_VALUES)), label="box")
        value = data.draw(st.sampled_from(EVIDENCE_VALUES[box]), label="typed")
        self.typed[box] = value
        self.type_into(box, self.page.evidence[box], value)

    def choose_what_is_known(self, data):
        widget = data.draw(st.sampled_from(self.page.recon_choices), label="known")
        self.set("reconstruction knows", widget, data.draw(st.sampled_from(list(widget.values))))

    def scrub_frames(self, data):
        share = data.draw(st.sampled_from([0.0, 0.5, 1.0]) | st.floats(0, 1), label="share")
        slider = self.page.frame  # the browser plays and scrubs; the server sees the value
        self.set("frame", slider, round(slider.start + share * (slider.end - slider.start)))

    # --- buttons, switches and links ----------------------------------------------------------
    def pin(self, _data):
        if len(self.pins) == MAX_PINS:
            self.pins.pop(0)
        self.pins.append(self.board.model.inputs())
        self.act("Pin curves", click, self.board.buttons["pin"])

    def choose_tornado_output(self, data):
        options = list(self.page.tornado_output.options.values())
        self.set("tornado output", self.page.tornado_output, data.draw(st.sampled_from(options)))

    def choose_x_axis(self, data):
        options = list(self.page.x_axis.options.values())
        self.set("plots against", self.page.x_axis, data.draw(st.sampled_from(options)))

    def bands_against_x_axis(self, data):
        """Bands on against another input than speed (the state where they are sampled at
        its values at the speed set), then a change of what they depend on."""
        if not self.secant:  # bands on a profile take seconds
            return
        options = [name for name in self.page.x_axis.options.values() if name != "impact_speed"]
        self.set("bands", self.page.bands, True)
        self.set("plots against", self.page.x_axis, data.draw(st.sampled_from(options)))
        self.move_slider(data)

    def choose_scenario(self, data):
        name = data.draw(st.sampled_from(list(SCENARIOS)), label="scenario")
        if name == self.board.scenario:  # chosen already: the menu does nothing
            return
        self.pins = scenario_pins(name)
        self.set("scenario", self.page.scenarios, name)

    def clear_pins(self, _data):
        self.pins.clear()
        self.act("Clear pins", click, self.board.buttons["clear"])

    def reset_all(self, _data):
        self.act("Reset all", click, self.board.buttons["reset"])
        self.check("reset", self.reset_defaults)
        self.check("reset_options", self.reset_band_options)
        self.bound_sampling()

    def bands_on_off(self, data):
        if not self.secant:  # bands on a profile take seconds
            return
        show = data.draw(st.booleans(), label="show")
        self.set("bands", self.page.bands, show)

    def reconstruct(self, _data):
        if not self.secant:  # a reconstruction on a profile takes seconds
            return
        self.act("Reconstruct impact speed", click, self.board.reconstruction.button)

    def open_link(self, _data):
        """Open the page's link in a new session, compare, and go on there."""
        query = query_of(self.board)
        restored = []
        self.act(f"open the link {query}", lambda: restored.append(board_from(query)))
        if not restored:
            return
        other = restored[0]
        self.check("url", self.same_state, other, "all")
        self.check("url_car", self.same_state, other, "car")
        self.check("url_widgets", self.same_widgets, other)
        self.check("url_preset", self.same_preset, other)
        self.check("url_options", self.same_band_options, other)
        self.open(other)

    # --- invariants ---------------------------------------------------------------------------
    def check(self, name: str, test, *args) -> None:
        if name not in SKIP:
            test(*args)

    def where(self) -> str:
        return "after: " + " → ".join(self.actions[-6:])

    @invariant()
    def holds(self):
        """Every invariant checked after each step, in the order of INVARIANTS."""
        self.check("errors", self.no_errors)
        self.check("widgets", self.widgets_match)
        self.check("body_sizes", self.body_sizes_match)
        self.check("precision", self.precision, "fewer")
        self.check("precision_extra", self.precision, "more")
        self.check("readout", self.readout_matches, "values")
        self.check("readout_wrap", self.readout_matches, "wrap")
        self.check("plots", self.plots_match)
        self.check("x_axis", self.x_axis_matches)
        self.check("described", self.figures_described)
        self.check("announced", self.result_announced)
        self.check("data_table", self.data_table_matches)
        self.check("bands", self.bands_match)
        self.check("bands_current", self.bands_current)
        self.check("animation", self.animation_matches)
        self.check("wheels", self.wheels_fit)
        self.check("evidence", self.evidence_matches)
        self.check("url_rounding", self.url_rounded)
        self.check("drawn", self.sources_drawn)

    # --- what the invariants check ------------------------------------------------------------
    def no_errors(self):
        logged = [f"{r.name}: {r.getMessage()}" for r in CAPTURED.records]
        assert not self.errors and not logged, (self.errors, logged)

    def widgets_match(self):
        board, page, model = self.board, self.page, self.board.model
        unit, where = board.speed_unit, self.where()
        profile = model.profile
        for name, widget in page.sliders.items():
            if profile is not None and name in BONNET:
                value = getattr(profile, BONNET[name])
                assert widget.disabled, f"{name} slider enabled with a profile, {where}"
            else:
                value = getattr(model, name)
                assert not widget.disabled, f"{name} slider disabled on the secant line, {where}"
            assert close(widget.value, value, widget.step), (name, widget.value, value, where)
        speed = page.speed
        assert close(speed.value, model.impact_speed * TO_UNIT[unit], 0.01), (
            "speed slider",
            speed.value,
            unit,
            model.impact_speed,
            where,
        )
        assert speed.label == f"Impact speed ({unit})", (speed.label, unit, where)
        low, high = model.param.impact_speed.softbounds
        assert close(speed.start, low * TO_UNIT[unit], 0.1), (speed.start, unit, where)
        assert close(speed.end, high * TO_UNIT[unit], 0.1), (speed.end, unit, where)
        for name, widget in page.choices.items():
            assert widget.value == getattr(model, name), (name, widget.value, where)
        assert page.unit.value == unit, ("unit switch", page.unit.value, unit, where)
        assert page.wrap.value == board.wrap_mode, ("wrap", page.wrap.value, board.wrap_mode)
        shape = page.shape.value
        assert shape == board.controls.car_shape.shape, (shape, where)
        if shape == SECANT:
            assert profile is None, f"profile {profile.name} used on {SECANT}, {where}"
        else:
            assert profile is not None and profile.name == shape, (shape, profile, where)
        variability = board.variability
        assert page.bands.value == variability.show, where
        assert page.who.value == variability.who, where
        assert page.band_samples.value == variability.samples, where
        seed = variability.seed_field
        assert not seed.valid or seed.value == variability.seed, where
        assert seed.valid or seed.error, where

    def body_sizes_match(self):
        page, model, where = self.page, self.board.model, self.where()
        follow = page.follow.value
        for name, widget in page.body.items():
            value = getattr(model, name)
            assert widget.disabled == follow, (name, widget.disabled, follow, where)
            if follow:
                assert value is None, f"{name} = {value} used while following height, {where}"
                orientation, field = BODY_FIELDS[name]
                auto = ImpactModel(**(model.inputs() | {"orientation": orientation}))
                value = getattr(auto.pedestrian(), field)
            assert value is not None, f"{name} follows height while unticked, {where}"
            assert close(widget.value, value, widget.step), (name, widget.value, value, where)

    def precision(self, which: str):
        bad = []
        for name, widget in self.page.float_sliders().items():
            shown, optional = shown_decimals(widget)
            need = decimals(widget.step)
            # a whole-number step shown with an optional point shows its values whole
            extra = shown > need and not (optional and need == 0)
            if (shown < need) if which == "fewer" else extra:
                fmt = widget.format or DEFAULT_SLIDER_FORMAT
                bad.append(f"{name} steps by {widget.step} but shows {fmt!r}")
        assert not bad, f"sliders showing {which} decimals than their step: {bad}"

    def readout_matches(self, part: str):
        board, unit, mode = self.board, self.board.speed_unit, self.board.wrap_mode
        _, _, result, _ = expected_of(board)
        text = board.readout.object
        title = TITLE.search(text)
        assert title, text
        assert html.unescape(title.group(2)) == unit, (title.group(2), unit, self.where())
        assert close(float(title.group(1)), result.impact_speed * TO_UNIT[unit], 0.1)
        rows = [(label, number, html.unescape(u)) for label, number, u in ROW.findall(text)]
        seen = set()
        for label, number, shown_unit in rows:
            start, field, kind = next(r for r in READOUT if label.startswith(r[0]))
            seen.add(start)
            if (kind == "wrap") != (part == "wrap"):
                continue
            if kind == "wrap":
                field = "wrap_distance" if mode == "distance" else "wrap_ratio"
                kind = "m" if mode == "distance" else ""
            value = getattr(result, field)
            if kind == "speed":
                value, kind = value * TO_UNIT[unit], unit
            elif kind == "ms":
                value = value * 1e3
            assert shown_unit == kind, (
                f"readout row {label!r} in {shown_unit!r}, not {kind!r} (wrap mode {mode}), "
                f"{self.where()}"
            )
            if math.isnan(value):
                assert number == "—", (label, number, self.where())
            else:
                assert number != "—", (label, value, self.where())
                step = 10.0 ** -decimals(number)
                assert close(float(number), value, step), (label, number, value, self.where())
        assert seen == {r[0] for r in READOUT}, (sorted(seen), self.where())

    def axis(self) -> str:
        """The input the plots run over: the x-axis chosen in the side bar, unless the car
        profile sets it."""
        return plotted_axis(self.page.x_axis.value, self.board.model.inputs())

    def figures_described(self):
        board, unit = self.board, self.board.speed_unit
        _, _, result, _ = expected_of(board)
        speed = speed_text(result.impact_speed * TO_UNIT[unit])
        axis = self.axis()  # the plots' marker sits at the x input's value, in its unit
        marked = (
            f"{speed} {unit}"
            if axis == "impact_speed"
            else f"{speed_text(getattr(board.model, axis))} {ImpactModel.param[axis].unit}"
        )
        for spec in PLOTS:
            labels = board.plots.figures[spec.key].html_attributes
            assert labels["aria-label"] == spec.title, (spec.key, self.where())
            assert f"; marker at {marked}, " in labels["aria-description"], (
                spec.key,
                labels["aria-description"],
                self.where(),
            )
        side = board.side_view.figure.html_attributes["aria-description"]
        assert f"at impact speed {speed} {unit}:" in side, (side, self.where())

    def result_announced(self):
        board, unit = self.board, self.board.speed_unit
        result = expected_of(board)[2]
        said = board.announcer.region.text  # at once: no server delays it here
        speed = speed_text(result.impact_speed * TO_UNIT[unit])
        strike = (
            f"{result.C_h:.2f} m behind the bonnet edge"
            if math.isfinite(result.C_h)
            else "no head contact"
        )
        assert said.startswith(f"At {speed} {unit}: ") and strike in said, (said, self.where())

    def data_table_matches(self):
        board = self.board
        if board.tabs.active != DATA_TAB:
            return
        text = board.data_table.pane.object
        model, unit = expected_of(board)[0], board.speed_unit
        assert f"Impact speed ({html.escape(unit)})" in text, (unit, self.where())
        body = text.split("<tbody>")[1]
        rows = [re.findall(r">([^<]*)</t[hd]>", row) for row in body.split("</tr>")[:-1]]
        for row in rows[:: max(len(rows) // 3, 1)]:  # a few rows, each solved alone
            point = model.solve(float(row[0]) / TO_UNIT[unit])
            shown = row[1]
            if math.isfinite(point.C_h):
                assert math.isclose(float(shown), point.C_h, abs_tol=2e-3), (row, self.where())
            else:
                assert shown == NO_VALUE, (row, self.where())

    def plots_match(self):
        board, unit, mode = self.board, self.board.speed_unit, self.board.wrap_mode
        inputs, axis = board.model.inputs(), self.axis()
        _, _, result, _ = expected_of(board)
        curves = curves_against(inputs, axis)
        plots, to_unit = board.plots, TO_UNIT[unit]
        wrap = "wrap_distance" if mode == "distance" else "wrap_ratio"

        def columns(c, x):
            return {
                "speed": x,
                # in the plots' units (t_hc in ms)
                **{key: getattr(c, key) * SCALES[key] for key in ("C_h", "t_hc", "V_t_ratio")},
                "wrap": getattr(c, wrap),
            }

        def x_of(c):
            return c.impact_speed * to_unit if axis == "impact_speed" else c.values

        at = result.impact_speed * to_unit if axis == "impact_speed" else inputs[axis]
        for key, values in columns(curves, x_of(curves)).items():
            assert nan_equal(plots.curve.data[key], values), (key, unit, mode, self.where())
        for key, values in columns(result, at).items():
            assert nan_equal(plots.marker.data[key], [values]), (key, unit, mode, self.where())
        low, high = x_of(curves)[[0, -1]]
        assert math.isclose(plots.x_range.start, low) and math.isclose(plots.x_range.end, high)
        title = (
            f"Impact speed ({unit})" if axis == "impact_speed" else ImpactModel.param[axis].label
        )
        for key, fig in plots.figures.items():
            assert fig.xaxis[0].axis_label == title, (key, fig.xaxis[0].axis_label, self.where())
        wrap_label = plots.figures["wrap"].yaxis[0].axis_label
        assert ("(m)" in wrap_label) == (mode == "distance"), (wrap_label, mode, self.where())
        no_contact = plots.bands.data
        xs = x_of(curves)
        inside = np.zeros(xs.size, dtype=bool)
        for x0, x1 in zip(no_contact["x0"], no_contact["x1"], strict=True):
            inside |= (xs >= x0) & (xs <= x1)
        assert (inside == ~curves.head_contact).all(), ("no-contact shading", self.where())
        # a pin whose car profile sets the axis is not drawn (the x note says so)
        drawn = [pin for pin in self.pins if plotted_axis(axis, pin) == axis]
        pins = plots.pins.data
        assert len(pins["xs"]) == len(drawn), (len(pins["xs"]), len(drawn), self.where())
        for i, pinned in enumerate(drawn):
            pin_curves = curves_against(pinned, axis)
            expected = columns(pin_curves, x_of(pin_curves))
            assert nan_equal(pins["xs"][i], expected["speed"]), ("pin", i, unit, self.where())
            for key in ("C_h", "t_hc", "V_t_ratio", "wrap"):
                assert nan_equal(pins[key][i], expected[key]), ("pin", i, key, self.where())
        hidden = len(self.pins) - len(drawn)
        note = board.x_note
        assert (hidden > 0) == ("not drawn" in note.object and note.visible), self.where()

    def x_axis_matches(self):
        """Against an input other than speed, the x column is X_POINTS from the start to the
        end of its slider and the marker and lines sit at the slider's value."""
        axis, plots = self.axis(), self.board.plots
        if axis == "impact_speed":
            slider = self.page.speed
            at = slider.value
        else:
            slider = self.page.sliders[axis]
            grid = np.linspace(slider.start, slider.end, X_POINTS)
            assert nan_equal(plots.curve.data["speed"], grid), (axis, self.where())
            at = slider.value
        assert close(plots.marker.data["speed"][0], at, slider.step), (axis, self.where())
        for span in plots.spans:
            assert close(span.location, at, slider.step), (axis, span.location, self.where())

    def bands_match(self):
        board, unit, mode = self.board, self.board.speed_unit, self.board.wrap_mode
        variability, spread = board.variability, board.plots.spread.data
        bands = variability.bands
        if not variability.show or bands is None:
            assert len(spread["speed"]) == 0, ("bands drawn while off or failed", self.where())
            if variability.show:  # failed, or the inputs changed while their tab was left
                status, hidden = variability.status.object, board.tabs.active != COLLISION_TAB
                assert status.startswith("⚠") or (hidden and status == HIDDEN_STATUS), status
            return
        axis = self.axis()
        assert bands.over == axis, (bands.over, axis, self.where())
        if axis == "impact_speed":
            grid = BAND_SPEEDS * TO_UNIT[unit]
        else:  # BAND_POINTS across the input's slider, in its own unit
            slider = self.page.sliders[axis]
            grid = np.linspace(slider.start, slider.end, BAND_POINTS)
        assert nan_equal(spread["speed"], grid), (axis, unit, self.where())
        wrap = "wrap_distance" if mode == "distance" else "wrap_ratio"
        for level in (0.05, 0.25, 0.75, 0.95):
            column = f"wrap_{round(level * 100):02d}"
            assert nan_equal(spread[column], bands.quantile(wrap, level)), (mode, self.where())
        assert bands.samples == variability.samples, self.where()

    def bands_current(self):
        """The drawn quantiles are the library's `bands` for the model's inputs against the
        plotted axis (at the impact speed set, off the speed axis), the band options set."""
        board, variability = self.board, self.board.variability
        if not variability.show or variability.bands is None:
            return
        axis, inputs = self.axis(), board.model.inputs()
        STATS["bands_against_x"] += axis != "impact_speed"
        expected = library_bands(
            inputs, axis, variability.who, variability.samples, variability.seed
        )
        spread = board.plots.spread.data
        for key in ("C_h", "t_hc", "V_t_ratio"):
            for level in (0.05, 0.95):
                drawn = spread[f"{key}_{round(level * 100):02d}"]
                wanted = expected.quantile(key, level) * SCALES[key]
                assert nan_equal(drawn, wanted), (axis, key, self.where())

    def animation_matches(self):
        _, _, _, path = expected_of(self.board)
        frames, slider = self.board.side_view.frames.data, self.page.frame
        d_b = path.collision.bonnet_height
        assert len(frames["time_text"]) == path.time.size, self.where()
        for column, values in (
            ("head_x", path.head_x),
            ("head_y", path.head_y + d_b),
            ("cg_x", path.cg_x),
            ("cg_y", path.cg_y + d_b),
        ):
            assert nan_equal(frames[column], values), (column, self.where())
        assert slider.start == 0 and slider.end == max(path.time.size - 1, 1), self.where()
        assert slider.start <= slider.value <= slider.end, (slider.value, self.where())
        # the ranges' corners hold the whole car and the whole flight, head and body, whatever
        # the window's aspect (the car's rear was cut at 150 % zoom)
        view = self.board.side_view
        (x0, x1), (y0, y1) = view.corners.data["x"], view.corners.data["y"]
        radius = path.pedestrian.head_radius
        wheels = view.wheels.data
        xs = [
            *view.car.data["x"],
            *np.add(wheels["x"], wheels["radius"]),
            *view.poses.data["x"],
            *(path.head_x - radius),
            *(path.head_x + radius),
        ]
        ys = [*view.poses.data["y"], *(path.head_y + d_b + radius)]
        assert x0 <= min(xs) and max(xs) <= x1, ((x0, x1), self.where())
        assert max(ys) <= y1 and y0 < 0, ((y0, y1), self.where())

    def wheels_fit(self):
        view, model = self.board.side_view, self.board.model
        car = np.stack([view.car.data["x"], view.car.data["y"]], axis=1)
        profile = model.profile
        if profile is None:  # the schematic car: its surface from the bonnet edge to the tail
            top, axles = car[2:-1], {model.overhang, model.overhang + model.wheelbase}
        else:
            top = car[profile.p0_index : len(profile.points)]
            axles = {x for x, _ in profile.wheels.centres} if profile.wheels else set()
        wheels = view.wheels.data
        assert set(wheels["x"]) <= axles, (wheels["x"], axles, self.where())
        angle = np.linspace(0, 2 * np.pi, 720, endpoint=False)
        for x, y, radius in zip(wheels["x"], wheels["y"], wheels["radius"], strict=True):
            px, py = x + radius * np.cos(angle), y + radius * np.sin(angle)
            assert py.min() >= -1e-9, (x, y, radius, self.where())
            surface = np.interp(px, top[:, 0], top[:, 1], left=np.nan, right=np.nan)
            assert np.all(py <= surface), (x, y, radius, self.where())

    def evidence_matches(self):
        tab = self.board.reconstruction
        for box, typed in self.typed.items():
            field = tab.fields[box]
            if field.valid:
                expected = None if not typed.strip() else float(typed)
                assert field.value == expected, (box, typed, field.value, self.where())
            else:  # refused: one line beside the box says why, and nothing uses the text
                assert field.error and field.error in field.note.object, (box, typed)
                assert "\n" not in field.error, field.error
        answer = tab.answer.object
        if "Impact speed" in answer:
            units = re.findall(r"\d (m/s|km/h|mph)", answer)
            assert set(units) == {self.board.speed_unit}, (units, self.where())

    def url_rounded(self):
        query = dict(parse_qsl(query_of(self.board).lstrip("?")))
        steps = {name: widget.step for name, widget in self.page.float_sliders().items()}
        for name, text in query.items():
            if name not in steps or text in ("None", ""):
                continue
            allowed = URL_SPEED_DECIMALS if name == "impact_speed" else decimals(steps[name])
            assert decimals(text) <= allowed, (
                f"URL writes {name}={text} (step {steps[name]}), {self.where()}"
            )

    def sources_drawn(self):
        board = self.board
        for layers in (*board.plots.layers.values(), board.side_view.layers):
            filled = [name for name, source in layers.unmade().items() if has_rows(source)]
            assert not filled, (filled, self.where())
            for legend in layers.fig.select(type=Legend):
                for item in legend.items:
                    assert item.renderers[0] in layers.fig.renderers, (item.label, self.where())

    def same_state(self, other: Dashboard, part: str):
        board, where = self.board, self.where()
        # a car profile brings its preset's car inputs: the link's own may be lost there
        car = set(CAR_INPUTS) if board.model.profile is not None else set()
        assert (other.speed_unit, other.wrap_mode) == (board.speed_unit, board.wrap_mode), where
        assert other.x_axis == board.x_axis, (board.x_axis, other.x_axis, where)
        assert other.drivers.output == board.drivers.output, where
        shape = board.controls.car_shape.shape
        uploaded = shape not in other.controls.car_shape.param.shape.objects
        mine, theirs = board.model.inputs(), other.model.inputs()
        for name, value in mine.items():
            if (name in car) != (part == "car"):
                continue
            if name == "profile":
                if not uploaded:
                    assert (value and value.name) == (theirs[name] and theirs[name].name), where
                continue
            if uploaded and name in BONNET:
                continue
            widget = self.page.float_sliders().get(name)
            step = None if widget is None else widget.step
            if name == "impact_speed":
                step = 0.01 / TO_UNIT[board.speed_unit]
            if step is None or value is None or theirs[name] is None:
                assert theirs[name] == value, (name, value, theirs[name], where)
            else:
                assert close(theirs[name], value, step), (name, value, theirs[name], where)

    def same_widgets(self, other: Dashboard):
        board, where = self.board, self.where()
        shape = board.controls.car_shape.shape
        uploaded = shape not in other.controls.car_shape.param.shape.objects
        shown, restored = self.page.snapshot(), Page(other).snapshot()
        if uploaded:
            for name in (*BONNET, "shape"):
                shown.pop(name), restored.pop(name)
        differ = {k: (v, restored[k]) for k, v in shown.items() if not same_shown(v, restored[k])}
        assert not differ, f"the link restores other widgets: {differ}, {where}"

    def same_preset(self, other: Dashboard):
        preset, theirs = self.page.preset.value, Page(other).preset.value
        assert preset == theirs, f"preset {preset!r} restored as {theirs!r}, {self.where()}"

    def same_band_options(self, other: Dashboard):
        mine = self.board.variability.param.values()
        theirs = other.variability.param.values()
        for name in ("who", "samples", "seed"):
            assert mine[name] == theirs[name], (name, mine[name], theirs[name], self.where())

    def reset_defaults(self):
        board, page = self.board, self.page
        defaults = ImpactModel().inputs()
        differ = {k: v for k, v in board.model.inputs().items() if v != defaults[k]}
        assert not differ, f"Reset all leaves {differ}"
        shown = {
            "unit": (board.speed_unit, page.unit.value),
            "wrap": (board.wrap_mode, page.wrap.value),
            "speed label": page.speed.label,
            "shape": page.shape.value,
            "preset": page.preset.value,
            "follow height": page.follow.value,
            "bands": page.bands.value,
            "x-axis": (board.x_axis, page.x_axis.value),
            "tornado": board.drivers.output,
        }
        defaults = {
            "unit": ("m/s", "m/s"),
            "wrap": ("distance", "distance"),
            "speed label": "Impact speed (m/s)",
            "shape": SECANT,
            "preset": DEFAULT_PRESET,
            "follow height": True,
            "bands": False,
            "x-axis": ("impact_speed", "impact_speed"),
            "tornado": "C_h",
        }
        differ = {k: v for k, v in shown.items() if v != defaults[k]}
        assert not differ, f"Reset all leaves {differ}, {self.where()}"

    def reset_band_options(self):
        variability = self.board.variability
        for name in ("who", "samples", "seed"):
            default = variability.param[name].default
            assert getattr(variability, name) == default, (name, getattr(variability, name))

    def teardown(self):
        self.board.release()


def same_shown(a: tuple, b: tuple) -> bool:
    (x, x_disabled), (y, y_disabled) = a, b
    if isinstance(x, float) and isinstance(y, float):
        return math.isclose(x, y, abs_tol=1e-9) and x_disabled == y_disabled
    return a == b


def click(button) -> None:
    """What a press of the button sends the server."""
    button.clicks += 1


NO_SHRINK = (Phase.explicit, Phase.reuse, Phase.generate)
USES = (
    *["move_slider"] * 8,
    "switch_unit",
    "switch_wrap",
    "choose",
    "choose",
    "choose_car_shape",
    "choose_preset",
    "tick_follow_height",
    "open_card_or_tab",
    "band_options",
    "type_evidence",
    "choose_what_is_known",
    "scrub_frames",
    "choose_x_axis",
    "choose_x_axis",
    "choose_tornado_output",
    "pin",
    "clear_pins",
    "choose_scenario",
    "reset_all",
    "bands_on_off",
    "bands_against_x_axis",
    "reconstruct",
    "open_link",
)
"""What the step rule picks from: a slider move eight times as often as each other. An
action named in PEDIMPACT_STATES_SKIP is never taken (to look past its known defect)."""
assert set(INVARIANTS) | set(USES) >= SKIP, f"unknown names to skip: {SKIP - set(INVARIANTS)}"
LONG = os.environ.get("PEDIMPACT_HYPOTHESIS") == "long"
STEPS_PER_SESSION = 25
TOTAL_STEPS = int(os.environ.get("PEDIMPACT_STATE_STEPS", 3000 if LONG else 300))
PHASES = tuple(Phase) if os.environ.get("PEDIMPACT_STATES_SHRINK", "1") != "0" else NO_SHRINK
"""PEDIMPACT_STATES_SHRINK=0 reports a failure as found, unshrunk (quicker to look past)."""


def test_dashboard_states(capsys, record_property):
    """Hundreds of derandomized user actions; every invariant holds after each."""
    for name in LOGGERS:
        logging.getLogger(name).addHandler(CAPTURED)
    CAPTURED.records.clear()
    started = time.perf_counter()
    try:
        run_state_machine_as_test(
            DashboardStates,
            settings=settings(
                max_examples=max(1, TOTAL_STEPS // STEPS_PER_SESSION),
                stateful_step_count=STEPS_PER_SESSION,
                phases=PHASES,
            ),
        )
    finally:
        for name in LOGGERS:
            logging.getLogger(name).removeHandler(CAPTURED)
        seconds = time.perf_counter() - started
        summary = (
            f"dashboard states: {STATS['steps']} steps ({STATS['actions']} widget actions), "
            f"{len(STATS['states'])} distinct states, {STATS['sessions']} sessions, "
            f"bands checked against another input than speed {STATS['bands_against_x']} times, "
            f"{seconds:.0f} s"
        )
        record_property("dashboard_states", summary)
        if SAVE_LINKS:
            with open(SAVE_LINKS, "w", encoding="utf-8") as links:
                links.writelines(f"?{link}\n" for link in STATS["links"])
        with capsys.disabled():
            print(f"\n{summary}")
            for error in sorted(STATS["errors"]):
                print(f"  raised: {error}")
