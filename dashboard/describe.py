"""The figures in words, for screen readers: what each plot shows and where its curve goes,
and what the side view shows at head contact. Put on each figure's element as its accessible
name and description (`figure_labels`); they follow the data on every update.
"""

from __future__ import annotations

import math

import numpy as np

from model.profile import NO_REGION, SECANT_REGION

from .units import speed_in


def number(value: float, digits: int) -> str:
    return f"{value:.{digits}f}"


def speed_text(value: float) -> str:
    """A speed as read aloud: at most one decimal, none when it is whole (10, 7.2)."""
    return f"{round(float(value), 1):g}"


def with_unit(text: str, unit: str) -> str:
    return f"{text} {unit}" if unit else text


def point(speed: float, value: float, digits: int, x_unit: str, y_unit: str) -> str:
    """'0.80 m at 10 m/s'."""
    return f"{with_unit(number(value, digits), y_unit)} at {speed_text(speed)} {x_unit}"


def curve_description(
    quantity: str,
    speeds,
    values,
    x_unit: str,
    y_unit: str,
    digits: int,
    marker: tuple[float, float],
    x_name: str = "impact speed",
) -> str:
    """A plot of `values` against `speeds` in one sentence: its name, the speeds it spans,
    the course of its curve (from its first value, through its highest or lowest point when
    that lies inside, to its last, each with `digits` decimals) and the marked (speed, value).

    E.g. 'Head contact distance C_h against impact speed, 2–25 m/s: rises from 0.38 m at
    2 m/s to 0.80 m at 10 m/s, then falls to 0.75 m at 25 m/s; marker at 10 m/s, 0.798 m.'
    Speeds without a value (no head contact) are said as the span that has values.
    """
    speeds, values = np.asarray(speeds, dtype=float), np.asarray(values, dtype=float)
    head = f"{quantity} against {x_name}"
    if speeds.size:
        head += f", {speed_text(speeds[0])}–{speed_text(speeds[-1])} {x_unit}"
    marked_speed, marked_value = marker
    if math.isfinite(marked_value):
        marked = f"marker at {speed_text(marked_speed)} {x_unit}, "
        marked += with_unit(number(marked_value, digits + 1), y_unit)
    else:
        marked = f"marker at {speed_text(marked_speed)} {x_unit}, no value there"
    finite = np.isfinite(values)
    if not finite.any():
        return f"{head}: no value at any speed; {marked}."
    s, v = speeds[finite], values[finite]
    span = ""
    if not finite.all():
        span = f"values only from {speed_text(s[0])} to {speed_text(s[-1])} {x_unit}; "
    top, bottom = int(np.argmax(v)), int(np.argmin(v))
    say = lambda i: point(s[i], v[i], digits, x_unit, y_unit)  # noqa: E731
    last = v.size - 1
    if 0 < top < last and number(v[top], digits) != number(max(v[0], v[-1]), digits):
        course = f"rises from {say(0)} to {say(top)}, then falls to {say(last)}"
    elif 0 < bottom < last and number(v[bottom], digits) != number(min(v[0], v[-1]), digits):
        course = f"falls from {say(0)} to {say(bottom)}, then rises to {say(last)}"
    elif number(v[0], digits) == number(v[-1], digits):
        course = f"stays at {with_unit(number(v[0], digits), y_unit)}"
    else:
        course = f"{'rises' if v[-1] > v[0] else 'falls'} from {say(0)} to {say(last)}"
    return f"{head}: {span}{course}; {marked}."


def side_view_description(result, unit: str, stature: float, car: str) -> str:
    """The side view at head contact in one sentence: the speed (in the display `unit`), the
    pedestrian and the car, and where, when and how hard the head strikes (or that it does
    not), the struck region named on a car profile."""
    head = (
        f"Side view in the car's frame at impact speed "
        f"{speed_text(speed_in(result.impact_speed, unit))} {unit}: "
        f"a pedestrian {stature:.2f} m tall struck by the {car}"
    )
    if not math.isfinite(result.C_h):
        return f"{head}; no head contact for these inputs."
    where = "" if result.region in (SECANT_REGION, NO_REGION) else f" on the {result.region}"
    return (
        f"{head}; the head strikes the car{where} {result.t_hc * 1e3:.0f} ms after impact, "
        f"{result.C_h:.2f} m behind the bonnet edge (wrap-around distance "
        f"{result.wrap_distance:.2f} m), at {speed_in(result.V_t, unit):.2f} {unit}."
    )


def result_announcement(result, unit: str) -> str:
    """The head strike's result in a few words, for a live region (dashboard/announce.py):
    the impact speed (in the display `unit`), then where, when and how fast the head strikes.

    E.g. 'At 10.5 m/s: the head strikes 0.81 m behind the bonnet edge, 193 ms after impact,
    at 6.07 m/s.'
    """
    head = f"At {speed_text(speed_in(result.impact_speed, unit))} {unit}"
    if not math.isfinite(result.C_h):
        return f"{head}: no head contact."
    return (
        f"{head}: the head strikes {result.C_h:.2f} m behind the bonnet edge, "
        f"{result.t_hc * 1e3:.0f} ms after impact, at {speed_in(result.V_t, unit):.2f} {unit}."
    )


def figure_labels(name: str, description: str = "") -> dict[str, str]:
    """The HTML attributes that give a figure's element its accessible name and description
    (a Bokeh UIElement's `html_attributes`): a figure, named by its title (a name that stays
    while the title changes, for a figure whose title follows the data), described if
    `description` is given. Its tool buttons are named after it too (dashboard/access_fixes.js)."""
    labels = {"role": "figure", "aria-label": name}
    return labels | {"aria-description": description} if description else labels
