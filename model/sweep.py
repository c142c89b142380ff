"""Outputs against any numeric input: one input swept, the others held, at one impact speed.

`sweep` evaluates every value in one vectorised batch (model/batch.py) and returns a
`Sweep`, whose outputs carry the names of `ImpactCurves` (model/solution.py); the car front
after the dive (`bonnet_height`, `bonnet_angle`, `h`) is an array here, since the swept
input may move it.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from .batch import batch_collision, solve_batch
from .impact_model import INPUT_UNITS, ImpactModel
from .profile_contact import ProfileSurface
from .solution import CONTACT, PER_SPEED, ImpactCurves, explain

SWEEPABLE = tuple(INPUT_UNITS)
"""The inputs a sweep can run over: every numeric input of ImpactModel."""
PROFILE_SET = ("bonnet_height", "bonnet_angle")
"""Inputs a car profile sets itself: no sweep over them with a profile."""


@dataclass(frozen=True, kw_only=True)
class Sweep(ImpactCurves):
    """Outputs over the values of one input (`over`, values in `values`, unit
    INPUT_UNITS[over]), the outputs of ImpactCurves, as arrays aligned with
    `values`; `head_contact` masks the valid head-contact values and `warnings` says in words
    why the others have none."""

    over: str
    values: np.ndarray

    def to_dict(self) -> dict:
        """Dict of the swept input and values, then the outputs; arrays stay numpy arrays."""
        outputs = {f.name: getattr(self, f.name) for f in fields(ImpactCurves)}
        return {"over": self.over, "values": self.values, **outputs}


def check_sweep(name: str, values, profile=None) -> np.ndarray:
    """The values of input `name` as a one-dimensional float array; ValueError (one line)
    for a name that is not a numeric input, one a car `profile` sets, or any value that is
    not a finite number within the input's bounds."""
    if name not in SWEEPABLE:
        raise ValueError(
            f"cannot sweep {str(name)[:60]!r}: choose a numeric input ({', '.join(SWEEPABLE)})"
        )
    if profile is not None and name in PROFILE_SET:
        raise ValueError(f"cannot sweep {name} with a car profile, which sets it")
    unit = INPUT_UNITS[name]
    try:
        values = np.atleast_1d(np.asarray(values, dtype=float))
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"values of {name} must be numbers in {unit}") from None
    if values.ndim != 1 or values.size == 0:
        raise ValueError(f"values of {name} must be a non-empty one-dimensional list ({unit})")
    low, high = ImpactModel.param[name].bounds
    bad = ~(np.isfinite(values) & (values >= low) & (values <= high))
    if bad.any():
        raise ValueError(
            f"values of {name} must be finite numbers from {low:g} to {high:g} {unit}, "
            f"not {values[bad][0]:g}"
        )
    return values


def sweep(inputs: dict, name: str, values) -> Sweep:
    """Every output over the given values of input `name`, the other `inputs` (every
    ImpactModel input, as `ImpactModel.inputs()` gives them) held, at their impact speed.

    Each value gives the same outputs as ``ImpactModel(**{**inputs, name: value}).solve()``.
    Raises ValueError (`check_sweep`) for a bad name or value.
    """
    values = check_sweep(name, values, inputs.get("profile"))
    rows = solve_batch(**{**inputs, name: values})
    warnings = _warnings(inputs, name, values, rows["status"])
    return Sweep(
        over=name,
        values=values,
        **{key: rows[key] for key in ("impact_speed", *PER_SPEED)},
        head_contact=rows["head_contact"],
        status=rows["status"],
        region=rows["region"],
        bonnet_height=rows["bonnet_height"],
        bonnet_angle=rows["bonnet_angle"],
        h=rows["h"],
        warnings=warnings,
    )


def _warnings(inputs: dict, name: str, values: np.ndarray, status: np.ndarray) -> list[str]:
    """One sentence per status other than head contact: at how many values, over which
    span, and why (the words of `solve()` at the first such value: `explain` of that one
    collision, without building a model)."""
    sentences = []
    unit = INPUT_UNITS[name]
    profile, speed = inputs.get("profile"), np.array([inputs["impact_speed"]], float)
    surface = None if profile is None else ProfileSurface(profile, inputs.get("contact", "centre"))
    for kind in dict.fromkeys(status[status != CONTACT]):  # in order of first appearance
        where = status == kind
        first = float(values[where][0])
        low, high = values[where].min(), values[where].max()
        span = f"{low:.4g} {unit}" if low == high else f"{low:.4g} to {high:.4g} {unit}"
        collision = batch_collision({**inputs, name: first}, None)
        why = explain(collision, speed, np.array([kind]), surface)
        reason = f" At {name} = {first:.4g} {unit}: {why[0]}" if why else ""
        sentences.append(
            f"No head-contact outputs at {int(where.sum())} of {values.size} values of "
            f"{name} ({span}; status {kind}).{reason}"
        )
    return sentences
