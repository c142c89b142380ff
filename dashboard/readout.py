"""The readout at the current speed: every output with its unit, as an HTML table."""

from __future__ import annotations

import html
import math

from model import OUTPUT_DESCRIPTIONS, ImpactResult
from model.profile import NO_REGION, SECANT_REGION

from .units import MS_PER_S, speed_in

# (label, output name, kind, digits): kind "speed" follows the display unit; the body's
# penetration first, where the warning box over the readout's foot never hides it
ROWS = (
    ("body inside the car, deepest", "body_penetration", "m", 2),
    ("V<sub>ph</sub> c.g. forward speed", "V_ph", "speed", 2),
    ("V<sub>pv</sub> c.g. upward speed", "V_pv", "speed", 2),
    ("ω rotation rate", "omega", "rad/s", 2),
    ("V<sub>r</sub> car closing on c.g.", "V_r", "speed", 2),
    ("θ body angle at contact", "theta_deg", "°", 1),
    ("t<sub>hc</sub> time to head contact", "t_hc", "ms", 0),
    ("C<sub>h</sub> head contact distance", "C_h", "m", 3),
    ("WAD wrap-around distance", "wrap_distance", "m", 2),
    ("WAD / height, wrap-around ratio", "wrap_ratio", "", 2),
    ("V<sub>t</sub> head impact speed", "V_t", "speed", 2),
    ("V<sub>t</sub> / V<sub>ci</sub>", "V_t_ratio", "", 2),
)


def format_value(value: float, kind: str, digits: int, unit: str) -> tuple[str, str]:
    """(number, unit) as shown; an em dash where there is no value."""
    if kind == "speed":
        value, kind = speed_in(value, unit), unit
    elif kind == "ms":
        value = value * MS_PER_S
    if value is None or math.isnan(value):
        return "—", kind
    return f"{value:.{digits}f}", kind


READOUT_HEADER = (
    '<thead role="rowgroup" class="visually-hidden"><tr role="row">'
    '<th scope="col" role="columnheader">Output</th>'
    '<th scope="col" role="columnheader">Value</th>'
    '<th scope="col" role="columnheader">Unit</th></tr></thead>'
)
"""The readout's column headers: read by screen readers, not shown (each row says what it
holds)."""
WRAP_ROWS = {"distance": "wrap_distance", "ratio": "wrap_ratio"}
"""The wrap-around row the readout shows in each mode of the wrap-around plot."""


def readout_html(result: ImpactResult, unit: str, wrap_mode: str = "distance") -> str:
    """The readout table for one result, speeds in `unit`, the wrap-around as the plot
    shows it (`wrap_mode`: distance or ratio)."""
    speed, _ = format_value(result.impact_speed, "speed", 1, unit)
    hidden = {name for mode, name in WRAP_ROWS.items() if mode != wrap_mode}
    rows = [
        f'<tr role="row" title="{html.escape(OUTPUT_DESCRIPTIONS[name])}">'
        f'<th scope="row" role="rowheader">{label}</th>'
        f'<td role="cell" class="num">{number}</td><td role="cell">{html.escape(u)}</td></tr>'
        for label, name, kind, digits in ROWS
        if name not in hidden
        for number, u in [format_value(getattr(result, name), kind, digits, unit)]
    ]
    after_dive = (
        f"bonnet edge {result.bonnet_height:.3f} m, angle {result.bonnet_angle:.1f}°, "
        f"c.g. {result.h:.3f} m above it"
    )
    if result.region not in (SECANT_REGION, NO_REGION):
        struck = f"strikes the <b>{html.escape(result.region)}</b>"
        secant = f"secant WAD {result.secant_wrap_distance:.2f} m"
        after_dive = f"{struck}; {html.escape(secant)}<br>{html.escape(after_dive)}"
    else:
        after_dive = html.escape(after_dive)
    # the roles say what the stylesheet's grid layout of the rows would hide from some
    # browsers' accessibility trees: a table, its caption, column headers and row headers
    return (
        f'<div class="readout"><table role="table">'
        f'<caption class="readout-title">At impact speed {speed} {html.escape(unit)}</caption>'
        f'{READOUT_HEADER}<tbody role="rowgroup">{"".join(rows)}</tbody></table>'
        f'<div class="readout-note">{after_dive}</div></div>'
    )


def warnings_html(result: ImpactResult) -> str:
    return "<br>".join(html.escape(sentence) for sentence in result.warnings)
