"""The four plots' curves as one HTML table, for screen readers and for reading numbers off:
over the plots' speeds, a row every whole step of the display unit, each value solved at that
very speed."""

from __future__ import annotations

import html
import math

import numpy as np
import panel as pn

from model import DEFAULT_SPEEDS, ImpactCurves, ImpactModel

from .page import PHONE_COLUMN_CSS
from .plots import PLOTS, plot_quantity, plotted_values
from .units import speed_from, speed_in

ROW_STEPS = {"m/s": 1.0, "km/h": 5.0, "mph": 2.0}
"""Speed between the table's rows, in each display unit."""
NO_VALUE = "—"


def row_speeds(low: float, high: float, unit: str) -> np.ndarray:
    """The table's speeds [m/s]: the whole multiples of the unit's ROW_STEPS from `low` to
    `high` [m/s], counted in the display `unit`."""
    step = ROW_STEPS[unit]
    first = math.ceil(speed_in(low, unit) / step - 1e-9)
    last = math.floor(speed_in(high, unit) / step + 1e-9)
    return speed_from(step * np.arange(first, last + 1), unit)


def cell(value: float, digits: int) -> str:
    return f"{value:.{digits}f}" if math.isfinite(value) else NO_VALUE


def data_table_html(curves: ImpactCurves, unit: str, mode: str) -> str:
    """The table of `curves` (solved at row_speeds), speeds in `unit`, the wrap-around in
    `mode` (distance or ratio), every column headed with its unit."""
    heads = [f"Impact speed ({html.escape(unit)})"]
    columns = plotted_values(curves, mode)  # in the plots' units (t_hc in ms)
    for spec in PLOTS:
        quantity, y_unit = plot_quantity(spec, mode)
        heads.append(html.escape(f"{quantity} ({y_unit or 'ratio'})"))
    header = "".join(f'<th scope="col">{head}</th>' for head in heads)
    speeds = speed_in(curves.impact_speed, unit)
    rows = [
        f'<tr><th scope="row">{speed:g}</th>'
        + "".join(
            f'<td class="num">{cell(columns[spec.key][i], spec.digits)}</td>' for spec in PLOTS
        )
        + "</tr>"
        for i, speed in enumerate(np.round(speeds, 2))
    ]
    caption = (
        f"The four curves every {ROW_STEPS[unit]:g} {html.escape(unit)} of impact speed, "
        f"for the current inputs ({NO_VALUE}: no head contact at that speed)"
    )
    return (
        f'{scroll_box("The four curves")}<table class="data-table"><caption>{caption}</caption>'
        f"<thead><tr>{header}</tr></thead><tbody>{''.join(rows)}</tbody></table></div>"
    )


def scroll_box(name: str) -> str:
    """The opening tag of a box that scrolls a wide table sideways inside itself, in a window
    narrower than the table (a phone), not the page (WCAG 1.4.10): a named region that the
    keyboard reaches, so that its arrow keys scroll it (WCAG 2.1.1)."""
    label = html.escape(name)
    return f'<div class="data-table-scroll" tabindex="0" role="region" aria-label="{label}">'


class DataTable:
    """The "Data table" tab: its table, redrawn only while the tab is shown (`show`)."""

    def __init__(self, model: ImpactModel):
        self.model = model
        self.pane = pn.pane.HTML("", sizing_mode="stretch_width", name="data-table")
        self.panel = pn.Column(
            self.pane, sizing_mode="stretch_both", scroll=True, stylesheets=[PHONE_COLUMN_CSS]
        )
        self._drawn = None  # the (inputs, unit, mode) of the table shown

    def show(self, unit: str, mode: str) -> None:
        """Draw the table for the model's current inputs, unless it shows them already."""
        state = (self.model.curve_inputs(), unit, mode)
        if state == self._drawn:
            return
        curves = self.model.curves(row_speeds(DEFAULT_SPEEDS[0], DEFAULT_SPEEDS[-1], unit))
        self.pane.object = data_table_html(curves, unit, mode)
        self._drawn = state
