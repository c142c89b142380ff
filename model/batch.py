"""Many parameter sets at once: the basis of Monte Carlo bands and reconstruction.

`solve_batch` takes any ImpactModel inputs as arrays (or scalars, broadcast) and returns
every per-speed output for each row, vectorised with numpy; the text inputs
(`orientation`, `impact_assumption`, `contact`), `dive` and the car `profile` are one value
for the whole batch.
"""

from __future__ import annotations

import numpy as np

from .anthropometry import pedestrian_from_stature
from .collision import Collision, DiveCar, build_collision
from .contact import first_contact_scan
from .impact_model import ImpactModel, check_profile, check_speeds
from .profile_contact import ProfileSurface
from .solution import CONTACT, PER_SPEED, evaluate

SCALAR_INPUTS = ("orientation", "impact_assumption", "dive", "profile", "contact")
DEFAULT_INPUTS = ImpactModel().inputs()
"""Every input of a default ImpactModel: those a batch is not given (built once, not at each
batch, since building a model costs more than a small batch)."""


def batch_collision(inputs: dict, size: int | None) -> Collision:
    """A Collision whose fields are arrays of `size` rows, from ImpactModel inputs; with
    `size` None, one collision of scalars, as `ImpactModel.collision()` gives it."""
    values = {**DEFAULT_INPUTS, **inputs}
    for name in SCALAR_INPUTS:
        if np.ndim(values[name]) != 0:
            raise ValueError(f"{name} must be one value for the whole batch")

    def column(name):
        value = values[name]
        if value is None or size is None:
            return value if value is None else float(value)
        return np.broadcast_to(np.asarray(value, float), (size,))

    pedestrian = pedestrian_from_stature(
        column("pedestrian_height"),
        orientation=values["orientation"],
        mass=column("pedestrian_mass"),
        cg_ratio=column("cg_ratio"),
        gyration_ratio=column("gyration_ratio"),
        head_radius=column("head_radius"),
        half_width=column("half_width"),
        half_depth=column("half_depth"),
    )
    profile = values["profile"]
    if profile is not None:  # the profile sets the bonnet edge and angle
        check_profile(profile)
        values["bonnet_height"], values["bonnet_angle"] = (
            profile.bonnet_height,
            profile.nominal_angle,
        )
    braking = column("braking")
    dive = None
    if values["dive"]:
        dive = DiveCar(
            wheelbase=column("wheelbase"),
            front_axle_share=column("front_axle_share"),
            overhang=column("overhang"),
            cg_height=column("car_cg_height"),
            bounce_frequency=column("bounce_frequency"),
        )
    return build_collision(
        pedestrian,
        car_mass=column("car_mass"),
        bonnet_height=column("bonnet_height"),
        bonnet_angle=np.radians(column("bonnet_angle")),
        braking=braking,
        dive_car=dive,
        impact_assumption=values["impact_assumption"],
    )


def solve_batch(penetration: bool = True, **inputs) -> dict[str, np.ndarray]:
    """Outputs for each row of the given inputs (names as ImpactModel's; arrays broadcast
    together; `impact_speed` is the speed of each row [m/s]). Returns the per-speed outputs
    of ImpactResult as arrays plus `impact_speed`, `status`, `region`, `head_contact` and the
    car front after the dive (`bonnet_height` [m], `bonnet_angle` [deg], `h` [m]); without
    `body_penetration` unless `penetration` (its search costs more than the rest of the
    batch)."""
    arrays = {  # the inputs given as arrays: only these are broadcast to the batch's shape
        k: v for k, v in inputs.items() if k not in SCALAR_INPUTS and np.ndim(v) > 0
    }
    shape = np.broadcast_shapes(*(np.shape(v) for v in arrays.values()))
    size = int(np.prod(shape)) if shape else 1
    flat = inputs | {k: np.broadcast_to(v, shape).ravel() for k, v in arrays.items()}
    collision = batch_collision(flat, size)
    speed = flat.get("impact_speed", ImpactModel.param.impact_speed.default)
    speeds = np.broadcast_to(check_speeds(np.ravel(speed)), (size,)).copy()
    profile = flat.get("profile")
    surface = None if profile is None else ProfileSurface(profile, flat.get("contact", "centre"))
    out, status = evaluate(collision, speeds, first_contact_scan, surface, penetration)
    result = {name: out[name].reshape(shape) for name in PER_SPEED if name in out}
    result["impact_speed"] = speeds.reshape(shape)
    result["status"] = status.reshape(shape)
    result["region"] = out["region"].reshape(shape)
    result["head_contact"] = (status == CONTACT).reshape(shape)
    for name, value in (  # after the dive, as ImpactCurves gives them
        ("bonnet_height", collision.bonnet_height),
        ("bonnet_angle", np.degrees(collision.alpha)),
        ("h", collision.h),
    ):
        result[name] = np.broadcast_to(value, (size,)).reshape(shape)
    return result
