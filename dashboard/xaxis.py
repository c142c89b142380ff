"""The four plots' x-axis: impact speed (the curves of `ImpactModel.curves`) or one other
input swept across its slider's range at the current impact speed (`ImpactModel.sweep`).

A car profile sets the bonnet's height and angle itself: with a profile the plots cannot
run over them, and are drawn against impact speed instead, with a note saying so.
"""

from __future__ import annotations

import numpy as np

from model import ImpactCurves, ImpactModel
from model.impact_model import INPUT_UNITS
from model.sweep import PROFILE_SET, Sweep, sweep
from model.uncertainty import BAND_SPEEDS

from .steps import slider_range
from .units import speed_in

SPEED_AXIS = "impact_speed"
STATURE_AXIS = "pedestrian_height"
AXIS_INPUTS = (
    SPEED_AXIS,
    STATURE_AXIS,
    "car_mass",
    "bonnet_height",
    "bonnet_angle",
    "braking",
)
X_AXES = {name: ImpactModel.param[name].label.rsplit(" (", 1)[0] for name in AXIS_INPUTS}
"""The inputs the plots can be drawn against, with their axis titles (the inputs' labels
without their units)."""
X_POINTS = 241
"""Values of a swept input across its slider's range: a smooth curve, a sweep of ~1 ms."""
BAND_POINTS = BAND_SPEEDS.size
"""Values of a swept input the Monte Carlo bands are sampled at: as many as the speeds of
the bands against speed (coarser than the curve: each value costs a batch of samples)."""


def plotted_axis(axis: str, inputs: dict) -> str:
    """The input the plots run over for the chosen `axis`: impact speed in its stead when
    a car profile in `inputs` sets that input."""
    return SPEED_AXIS if inputs.get("profile") is not None and axis in PROFILE_SET else axis


def axis_grid(axis: str) -> np.ndarray:
    """The values [input unit] a swept input is drawn at: X_POINTS across its slider."""
    return np.linspace(*slider_range(axis), X_POINTS)


def band_grid(axis: str) -> np.ndarray:
    """The values [input unit] the bands against `axis` are sampled at: BAND_SPEEDS against
    impact speed, else BAND_POINTS across the input's slider."""
    if axis == SPEED_AXIS:
        return BAND_SPEEDS
    return np.linspace(*slider_range(axis), BAND_POINTS)


def axis_curves(inputs: dict, axis: str) -> ImpactCurves:
    """The curves to plot for `inputs` (every ImpactModel input) against `axis`: over the
    speeds of `curves()`, or a `Sweep` of `axis` over `axis_grid` at the inputs' impact
    speed. ValueError when a car profile sets `axis` (see `plotted_axis`)."""
    if axis == SPEED_AXIS:
        return ImpactModel(**inputs).curves()
    return sweep(inputs, axis, axis_grid(axis))


def x_values(curves: ImpactCurves, unit: str) -> np.ndarray:
    """The x column of `curves` as plotted: impact speed in the display unit, or the values
    of the swept input (its own unit)."""
    if isinstance(curves, Sweep):
        return curves.values
    return x_in(SPEED_AXIS, curves.impact_speed, unit)


def x_in(axis: str, values, unit: str) -> np.ndarray:
    """Values of the `axis` input as plotted: impact speeds [m/s] in the display unit, any
    other input in its own unit."""
    return speed_in(values, unit) if axis == SPEED_AXIS else np.asarray(values, float)


def x_value(inputs: dict, axis: str, unit: str) -> float:
    """The current value of the `axis` input as plotted (the marker's x)."""
    return float(x_in(axis, float(inputs[axis]), unit))


def x_unit(axis: str, unit: str) -> str:
    """The unit of the x-axis: the display unit for speed, else the input's unit."""
    return unit if axis == SPEED_AXIS else INPUT_UNITS[axis]


def x_title(axis: str, unit: str) -> str:
    """The x-axis title with its unit: 'Pedestrian height (m)', 'Impact speed (km/h)'."""
    return f"{X_AXES[axis]} ({x_unit(axis, unit)})"
