"""The sliders' steps, one place for all: the widgets are built with them, values are shown
to their decimals, and the page's link writes numbers to them."""

from __future__ import annotations

from model import ImpactModel

SPEED_STEP = 0.1
"""The impact-speed slider's step, in the display unit."""

INPUT_STEPS = {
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
    "pedestrian_mass": 1.0,
    "head_radius": 0.005,
    "half_width": 0.005,
    "half_depth": 0.005,
}
"""The slider step of every numeric input but the speed, in the input's unit."""


def decimals(step: float) -> int:
    """Decimal places that show a value on a grid of `step` (0.005 → 3, 10 → 0)."""
    text = f"{step:.10f}".rstrip("0")
    return len(text.split(".")[1]) if "." in text else 0


def slider_range(name: str) -> tuple[float, float]:
    """(start, end) of the input's slider: its soft bounds where it has them [input unit]."""
    return ImpactModel.param[name].get_soft_bounds()


def slider_format(step: float) -> str:
    """The slider's number format: as many decimals as its step has, always shown."""
    places = decimals(step)
    return "0." + "0" * places if places else "0"


def round_to_step(value: float, step: float) -> float:
    """`value` to the decimals of `step`: what the slider shows of it."""
    return round(value, decimals(step))
