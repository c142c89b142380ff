"""The body's penetration over the speeds, found after the plots on a car profile.

On a profile `body_penetration` over every speed costs many times the rest of the curves
(docs/performance.md), too much for a slider's step. There the curves come without it (NaN)
and their plots at once, unhatched; a worker (dashboard/jobs.py) finds it, with a progress
bar, and hands it back to be drawn. Curves of newer inputs drop the job, and a result is
taken only for the very curves it was found for: the plots never hatch speeds of other
inputs. On the secant line it is cheap and comes with the curves.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import replace

import numpy as np

from model import ImpactCurves, ImpactModel
from model.penetration import penetration_steps

from .jobs import Job

log = logging.getLogger("pedimpact")


def found_later(model: ImpactModel) -> bool:
    """Whether this model's curves leave `body_penetration` to `LatePenetration`."""
    return model.profile is not None


class LatePenetration:
    """Finds `body_penetration` of the curves shown, on the worker; `job.progress` shows it."""

    def __init__(self, draw: Callable[[ImpactCurves], None]):
        self.draw = draw
        self.job = Job("penetration")
        self.curves: ImpactCurves | None = None
        """The curves whose penetration is being found (None: none is)."""

    def start(self, model: ImpactModel, curves: ImpactCurves) -> None:
        """Find the penetration of `curves` (of `model`'s inputs, without it) and call
        `draw` with them completed; drops any search for earlier curves."""
        self.curves = curves
        theta = np.where(curves.head_contact, curves.theta, np.nan)
        steps = penetration_steps(model.collision(), curves.impact_speed, theta, model.surface())
        self.job.start(steps, lambda depth: self._found(curves, depth), self._failed)

    def cancel(self) -> None:
        """No search: the curves shown have their penetration (or are not by speed)."""
        self.curves = None
        self.job.cancel()

    def _found(self, curves: ImpactCurves, depth: np.ndarray) -> None:
        if curves is not self.curves:  # found for curves no longer shown
            return
        self.curves = None
        self.draw(replace(curves, body_penetration=depth))

    def _failed(self, message: str) -> None:
        self.curves = None
        log.warning("pedimpact: body penetration not found: %s", message)
