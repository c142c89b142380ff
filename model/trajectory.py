"""The flight from primary impact to head contact, sampled in time, for animation."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import equations as eq
from .anthropometry import Pedestrian
from .collision import Collision
from .solution import ImpactResult

NO_CONTACT_DURATION = 0.4
"""How long a flight without head contact is shown [s]."""


@dataclass(frozen=True)
class Trajectory:
    """Pose of the body at each time, car frame (origin at the bonnet edge P0, X rearward,
    Y up) [m, rad, s]; `result` is the model's result at this speed, `collision` the set-up
    it was computed for."""

    time: np.ndarray
    cg_x: np.ndarray
    cg_y: np.ndarray
    theta: np.ndarray
    head_x: np.ndarray
    head_y: np.ndarray
    result: ImpactResult
    pedestrian: Pedestrian
    collision: Collision


def flight_trajectory(
    c: Collision, pedestrian: Pedestrian, result: ImpactResult, frames: int
) -> Trajectory:
    """`frames` poses evenly spaced in time from impact to head contact (or over
    NO_CONTACT_DURATION without contact; a single standing pose outside the model)."""
    if np.isnan(result.omega):  # outside the model: no primary impact to follow
        time = np.zeros(1)
        rise = closing = omega = 0.0
    else:
        end = result.t_hc if result.head_contact else NO_CONTACT_DURATION
        time = np.linspace(0.0, end, frames)
        closing, rise, omega = result.V_r, result.V_pv, result.omega
    cg_x, cg_y = eq.flight_cg(time, closing, rise, c.h, c.cg_offset, c.braking)
    theta = omega * time
    head_x, head_y = eq.head_centre(cg_x, cg_y, theta, c.head_arm)
    return Trajectory(time, cg_x, cg_y, theta, head_x, head_y, result, pedestrian, c)
