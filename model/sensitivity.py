"""Which input matters most here: one output's change as each input moves across a span.

At the given inputs, `sensitivity` moves each input that can act on the model, one at a
time, to RELATIVE_SPAN below and above its current value (cut at the input's bounds) and
ranks the inputs by the change of the output, |y(high) − y(low)|, largest first. It also
gives each input's local elasticity, the relative change of the output per relative change
of the input,

    e = d ln y / d ln x ≈ (x / y) · (y(x + δ) − y(x − δ)) / (2δ),   δ = ELASTICITY_STEP · x,

a central difference (one-sided where x ± δ would leave the input's bounds). The spans are
justified in docs/drivers.md ("Ranked sensitivity"). All the inputs' points go through one
vectorised batch (model/batch.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .anthropometry import pedestrian_from_stature
from .batch import solve_batch
from .impact_model import ImpactModel
from .solution import PER_SPEED
from .sweep import PROFILE_SET, SWEEPABLE
from .uncertainty import run_steps

RELATIVE_SPAN = 0.10
"""Each input moves ±10 % of its current value (docs/drivers.md, "Ranked sensitivity")."""
ELASTICITY_STEP = 1e-3
"""Relative step δ / x of the central difference for the elasticity."""
SENSITIVITY_OUTPUTS = (*PER_SPEED, "bonnet_height", "bonnet_angle", "h")
"""The numeric outputs a sensitivity can be asked for."""
DIVE_INPUTS = ("wheelbase", "front_axle_share", "overhang", "car_cg_height", "bounce_frequency")
"""Inputs that act only through the braking dive."""
BREADTH_INPUT = {"side": "half_width", "front": "half_depth"}
"""The body breadth b_w that acts in each orientation."""


@dataclass(frozen=True)
class SensitivityRow:
    """One input moved across its span: its current `value`, the span's ends `low_value`
    and `high_value` (the input's unit), the output there, and the local elasticity (NaN
    where the output or its change is undefined, e.g. without head contact)."""

    input: str
    value: float
    low_value: float
    high_value: float
    output_at_low: float
    output_at_high: float
    elasticity: float

    @property
    def change(self) -> float:
        """output_at_high − output_at_low (the output's unit)."""
        return self.output_at_high - self.output_at_low


@dataclass(frozen=True)
class Sensitivity:
    """The ranked sensitivity of `output` (unit OUTPUT_UNITS[output]), whose value at the
    current inputs is `value`: `rows`, largest |change| first (NaN changes last)."""

    output: str
    value: float
    rows: tuple[SensitivityRow, ...]

    def to_dict(self) -> dict:
        """{'output', 'rows': [{'input', 'low_value', 'high_value', 'output_at_low',
        'output_at_high', 'elasticity'}, ...]}, rows in rank order."""
        keys = ("input", "low_value", "high_value", "output_at_low", "output_at_high")
        return {
            "output": self.output,
            "rows": [
                {**{key: getattr(row, key) for key in keys}, "elasticity": row.elasticity}
                for row in self.rows
            ],
        }


def acting_inputs(inputs: dict) -> list[str]:
    """The numeric inputs that can change an output at these settings: not the bonnet
    height and angle with a car profile (it sets them), not the breadth of the other
    orientation, not the dive car's inputs when no dive applies (no braking, or dive off)."""
    model = ImpactModel(**inputs)
    idle = set(BREADTH_INPUT.values()) - {BREADTH_INPUT[model.orientation]}
    if model.profile is not None:
        idle |= set(PROFILE_SET)
    if model.dive_car() is None:
        idle |= set(DIVE_INPUTS)
    return [name for name in SWEEPABLE if name not in idle]


def current_value(model: ImpactModel, name: str) -> float:
    """The value input `name` has in the model: as set, or, for a size left to scale with
    stature (None), the value the scaling gives."""
    value = getattr(model, name)
    if value is not None:
        return float(value)
    pedestrian = model.pedestrian()
    scaled = {
        "pedestrian_mass": pedestrian.mass,
        "head_radius": pedestrian.head_radius,
        BREADTH_INPUT[model.orientation]: pedestrian.cg_offset,
    }
    return float(scaled[name])


def _check_output(output: str) -> None:
    if output not in SENSITIVITY_OUTPUTS:
        raise ValueError(
            f"no output {str(output)[:60]!r}: choose one of {', '.join(SENSITIVITY_OUTPUTS)}"
        )


def sensitivity(
    inputs: dict,
    output: str,
    span: float = RELATIVE_SPAN,
    step: float = ELASTICITY_STEP,
) -> Sensitivity:
    """Rank the acting inputs (`acting_inputs`) by how much `output` changes as each moves
    from (1 − span)·x to (1 + span)·x, cut at its bounds, the others held at `inputs`
    (every ImpactModel input, as `ImpactModel.inputs()` gives them), in one vectorised
    batch; ValueError for an unknown output or a span or step outside (0, 1).

    Returns a `Sensitivity` whose rows are sorted by |output_at_high − output_at_low|,
    largest first; each row's elasticity is d ln y / d ln x by a central difference of
    relative step `step` (module docstring). An input at zero has no relative span: its
    row shows no change and elasticity 0.
    """
    return run_steps(sensitivity_steps(inputs, output, span, step))


def sensitivity_steps(
    inputs: dict,
    output: str,
    span: float = RELATIVE_SPAN,
    step: float = ELASTICITY_STEP,
):
    """`sensitivity` as a step generator (dashboard/jobs.py): it yields 1.0 once its batch is
    done and returns the Sensitivity. The checks are made at the call, before any step."""
    _check_output(output)
    for what, value in (("span", span), ("step", step)):
        if not (isinstance(value, int | float) and 0 < value < 1):
            raise ValueError(f"the relative {what} must be a number between 0 and 1, not {value!r}")
    model = ImpactModel(**inputs)
    inputs = model.inputs()
    names = acting_inputs(inputs)
    return _steps(model, inputs, names, output, span, step)


def _steps(model, inputs, names, output, span, step):
    """Every input's four points (span's ends, difference points) in one batch."""
    nominal = float(getattr(model.solve(), output))
    x = np.array([current_value(model, name) for name in names])
    bounds = np.array([ImpactModel.param[name].bounds for name in names])
    factors = np.array([1 - span, 1 + span, 1 - step, 1 + step])
    points = np.clip(x[:, None] * factors, bounds[:, :1], bounds[:, 1:])  # (input, point)
    columns = {**inputs, **_columns(model, names, points)}
    values = solve_batch(output == "body_penetration", **columns)[output]
    values = values.reshape(points.shape)
    yield 1.0
    with np.errstate(all="ignore"):  # y = 0 or NaN: the elasticity is undefined (NaN)
        slope = (values[:, 3] - values[:, 2]) / (points[:, 3] - points[:, 2])
        elasticity = slope * x / nominal if nominal != 0 else np.full(x.shape, math.nan)
    elasticity[x == 0] = 0.0  # x · dy/dx / y at x = 0
    rows = [
        SensitivityRow(
            input=name,
            value=float(x[i]),
            low_value=float(points[i, 0]),
            high_value=float(points[i, 1]),
            output_at_low=float(values[i, 0]),
            output_at_high=float(values[i, 1]),
            elasticity=float(elasticity[i]),
        )
        for i, name in enumerate(names)
    ]
    rows.sort(key=lambda row: -abs(row.change) if math.isfinite(row.change) else math.inf)
    return Sensitivity(output=output, value=nominal, rows=tuple(rows))


def _columns(model: ImpactModel, names: list[str], points: np.ndarray) -> dict:
    """Batch columns, one row per (input, point): input i takes its points in its own rows
    and its current value elsewhere. A size left to scale with stature (None) is given, row
    by row, the value the scaling gives at that row's stature, as the model would."""
    group = np.repeat(np.arange(len(names)), points.shape[1])  # the input of each row
    columns = {}
    for i, name in enumerate(names):
        columns[name] = np.where(group == i, points.ravel(), current_value(model, name))
    scaled = pedestrian_from_stature(columns["pedestrian_height"], orientation=model.orientation)
    for name, value in (
        ("pedestrian_mass", scaled.mass),
        ("head_radius", scaled.head_radius),
        (BREADTH_INPUT[model.orientation], scaled.cg_offset),
    ):
        if getattr(model, name) is None:  # follows the stature, except in its own rows
            columns[name] = np.where(group == names.index(name), columns[name], value)
    return columns
