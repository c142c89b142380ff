"""The page's link: a session's state in its URL's query string, read and written here.

Reading never trusts the query: each key is checked on its own (a number is a plain decimal
within the widget's range, a choice one of the widget's options) and every rejected key
becomes one plain sentence for the page, so a link with garbage still opens a working page.
The valid keys are applied together, whatever their order. Writing gives the canonical link
of the state: only what differs from the defaults (or from the chosen car preset), each
number rounded to its widget's step, so the address bar never shows `10.147808000000001`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from urllib.parse import parse_qsl, urlencode

from model import ImpactModel
from model.impact_model import INPUT_UNITS, Quantity
from model.numbers import plain_float
from model.presets import car_presets, preset_inputs
from model.profile_io import shipped_profiles
from model.sensitivity import SENSITIVITY_OUTPUTS

from .drivers import DEFAULT_OUTPUT
from .page import PRESENTING_KEY
from .plots import WRAP_MODES
from .scenarios import SCENARIOS
from .steps import INPUT_STEPS, SPEED_STEP, decimals, round_to_step, slider_range
from .style import TEXT_STEPS
from .units import DEFAULT_UNIT, SPEED_UNITS, speed_from, speed_in
from .variability import Variability
from .xaxis import SPEED_AXIS, X_AXES

MAX_KEYS = 60
"""More keys than this and the link is not read at all (there are fewer than 40 settings)."""
MAX_VALUE_CHARS = 40
"""A longer value is refused unread: no setting needs more (the longest car name is 28)."""
SHOWN_CHARS = 24
"""How much of a rejected value the page repeats."""
SPEED_DECIMALS = 3
"""The impact speed is kept in m/s in the link, to 1 mm/s: enough for a step of 0.1 in any
display unit to come back as the same step."""
DEFAULT_WRAP = next(iter(WRAP_MODES))
"""The wrap-around plot's mode when a page opens."""
BONNET_INPUTS = ("bonnet_height", "bonnet_angle")
"""Inputs a car profile sets itself."""
BAND_OPTIONS = ("show", "who", "samples", "seed")
"""The bands' settings (dashboard/variability.py) a link carries."""


@dataclass
class LinkState:
    """A page's state as its link holds it: read from a query string (with `rejected`, one
    sentence for each key not used), or taken from a page to write its link."""

    inputs: dict = field(default_factory=dict)
    """Model inputs by name [SI units, degrees]; read from a link, only those it gives."""
    preset: str | None = None
    car: str | None = None
    scenario: str | None = None
    """A comparison of dashboard/scenarios.py: its pins and inputs, before the rest."""
    display: dict = field(default_factory=dict)
    """`speed_unit`, `wrap_mode`, `presenting`, `text_step` and `x_axis` of the Dashboard
    (the last three may be left out when writing: not presenting, the smallest text, the
    plots against impact speed)."""
    tornado: str | None = None
    """The output of the What-drives-it tab's tornado (dashboard/drivers.py)."""
    bands: dict = field(default_factory=dict)
    """`show`, `who`, `samples`, `seed` of the bands."""
    rejected: list[str] = field(default_factory=list)


def _shown(key: str, value: str) -> str:
    value = value if len(value) <= SHOWN_CHARS else value[:SHOWN_CHARS] + "…"
    return f"{key}={value}"


def _number(text: str, low: float, high: float, unit: str) -> float:
    """The number in `text` between `low` and `high`; ValueError with the reason."""
    try:
        value = plain_float(text)
    except ValueError:
        raise ValueError("not a number") from None
    if not math.isfinite(value):
        raise ValueError("not a finite number")
    if not low <= value <= high:
        unit = "" if unit == "1" else f" {unit}"
        raise ValueError(f"must be between {low:g} and {high:g}{unit}")
    return value


def _choice(text: str, options) -> str:
    """The option `text` names, in its own spelling: a link typed by hand may differ in case
    (``car=suv`` for "SUV"), so a choice is matched without regard to case."""
    names = [str(option) for option in options]
    if text in names:
        return text
    same = [name for name in names if name.casefold() == text.casefold()]
    if len(same) != 1:
        raise ValueError("must be one of " + ", ".join(names))
    return same[0]


def _boolean(text: str) -> bool:
    if text not in ("true", "false"):
        raise ValueError("must be true or false")
    return text == "true"


def _whole(text: str, low: int) -> int:
    if not (text.isascii() and text.isdigit() and len(text) <= 10):
        raise ValueError("must be a whole number")
    if int(text) < low:
        raise ValueError(f"must be at least {low}")
    return int(text)


def read_link(query: str, car_names) -> LinkState:
    """The settings of a query string (with or without its leading '?'), each checked on its
    own; `car_names` are the car shapes a link may choose (the secant line first, then the
    shipped profiles: an uploaded car cannot come from a link)."""
    car_names = list(car_names)
    link = LinkState()
    try:
        pairs = parse_qsl(query.lstrip("?"), keep_blank_values=True, max_num_fields=MAX_KEYS)
    except ValueError:
        link.rejected.append(f"The link has more than {MAX_KEYS} settings: none were used.")
        return link
    seen = set()
    for key, value in pairs:
        try:
            if key in seen:
                raise ValueError(f"{key} is given twice")
            seen.add(key)
            if len(value) > MAX_VALUE_CHARS:
                raise ValueError("too long")
            _read_pair(link, key, value, car_names)
        except ValueError as reason:
            link.rejected.append(f"{_shown(key, value)} ignored: {reason}")
    if link.car is not None and link.car != car_names[0]:
        for name in BONNET_INPUTS:
            value = link.inputs.pop(name, None)
            if value is not None:
                link.rejected.append(
                    f"{name}={value:g} ignored: the car profile sets the bonnet itself"
                )
    return link


def _read_pair(link: LinkState, key: str, value: str, car_names: list[str]) -> None:
    if key == "impact_speed":
        link.inputs[key] = _number(value, *slider_range(key), "m/s")
    elif key in INPUT_STEPS:
        number = _number(value, *slider_range(key), INPUT_UNITS[key])
        link.inputs[key] = round_to_step(number, INPUT_STEPS[key])
    elif key in ("orientation", "contact", "impact_assumption"):
        link.inputs[key] = _choice(value, ImpactModel.param[key].objects)
    elif key == "dive":
        link.inputs[key] = _boolean(value)
    elif key == "preset":
        link.preset = _choice(value, list(car_presets()))
    elif key == "scenario":
        link.scenario = _choice(value, list(SCENARIOS))
    elif key == "car":
        if value.startswith("Uploaded"):
            raise ValueError("an uploaded car cannot come from a link; upload its file again")
        shipped = {key: profile.name for key, profile in shipped_profiles().items()}
        name = shipped.get(value.casefold())  # the command line's name, e.g. car=suv
        link.car = name if name in car_names else _choice(value, car_names)
    elif key == "unit":
        link.display["speed_unit"] = _choice(value, list(SPEED_UNITS))
    elif key == "wrap":
        link.display["wrap_mode"] = _choice(value, list(WRAP_MODES))
    elif key == PRESENTING_KEY:
        link.display["presenting"] = _boolean(value)
    elif key == "text":
        steps = [str(step) for step in range(len(TEXT_STEPS))]
        link.display["text_step"] = int(_choice(value, steps))
    elif key == "x":
        link.display["x_axis"] = _choice(value, list(X_AXES))
    elif key == "drives_output":
        link.tornado = _choice(value, list(SENSITIVITY_OUTPUTS))
    elif key == "bands":
        link.bands["show"] = _boolean(value)
    elif key == "bands_who":
        link.bands["who"] = _choice(value, Variability.param.who.objects)
    elif key == "bands_samples":
        options = Variability.param.samples.objects
        link.bands["samples"] = int(_choice(value, [str(option) for option in options]))
    elif key == "bands_seed":
        link.bands["seed"] = _whole(value, Variability.param.seed.bounds[0])
    else:
        raise ValueError("not a setting of this page")


def speed_on_grid(speed: float, unit: str) -> float:
    """A link's speed [m/s], put back on the slider's grid in `unit` when it was written from
    a point of that grid (the link keeps it to 1 mm/s); else as it is."""
    on_grid = speed_from(round_to_step(speed_in(speed, unit), SPEED_STEP), unit)
    return on_grid if abs(on_grid - speed) <= 0.6 * 10**-SPEED_DECIMALS else speed


def format_number(value: float, places: int) -> str:
    """`value` to `places` decimals, without trailing zeros: 10.0 → '10'."""
    text = f"{value:.{places}f}"
    return text.rstrip("0").rstrip(".") if "." in text else text


def _text(value) -> str:
    return ("true" if value else "false") if isinstance(value, bool) else str(value)


def write_link(state: LinkState, default_preset: str, default_car: str) -> str:
    """The canonical query string of a state (no leading '?'): what differs from the
    defaults, the inputs from those of the chosen preset's car; numbers to their slider's
    step; the bonnet inputs left out when a car profile sets them."""
    baseline = {
        name: parameter.default
        for name, parameter in ImpactModel.param.objects().items()
        if name != "name"
    }
    baseline.update(preset_inputs(state.preset))
    pairs = [] if state.scenario is None else [("scenario", state.scenario)]
    if state.preset != default_preset:
        pairs.append(("preset", state.preset))
    if state.car != default_car:
        pairs.append(("car", state.car))
    profile_chosen = state.inputs.get("profile") is not None
    for name, value in state.inputs.items():
        if name == "profile" or value is None or (profile_chosen and name in BONNET_INPUTS):
            continue
        default = baseline[name]
        if isinstance(ImpactModel.param[name], Quantity):
            places = SPEED_DECIMALS if name == "impact_speed" else decimals(INPUT_STEPS[name])
            text = format_number(value, places)
            if default is not None and text == format_number(default, places):
                continue
        elif value == default:
            continue
        else:
            text = _text(value)
        pairs.append((name, text))
    if state.display["speed_unit"] != DEFAULT_UNIT:
        pairs.append(("unit", state.display["speed_unit"]))
    if state.display["wrap_mode"] != DEFAULT_WRAP:
        pairs.append(("wrap", state.display["wrap_mode"]))
    if state.display.get("presenting", False):
        pairs.append((PRESENTING_KEY, "true"))
    if state.display.get("text_step", 0):
        pairs.append(("text", str(state.display["text_step"])))
    if state.display.get("x_axis", SPEED_AXIS) != SPEED_AXIS:
        pairs.append(("x", state.display["x_axis"]))
    if state.tornado not in (None, DEFAULT_OUTPUT):
        pairs.append(("drives_output", state.tornado))
    for name in BAND_OPTIONS:
        value = state.bands[name]
        if value != Variability.param[name].default:
            pairs.append(("bands" if name == "show" else f"bands_{name}", _text(value)))
    return urlencode(pairs, safe="/()")
