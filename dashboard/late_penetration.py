"""The body's penetration over the speeds, found after the plots on a car profile.

On a profile `body_penetration` over every speed costs many times the rest of the curves
(docs/performance.md), too much for a slider's step. There the curves come without it (NaN)
and their plots at once, unhatched; a worker (dashboard/jobs.py) finds it, with a progress
bar, and hands it back to be drawn. Curves of newer inputs drop the job, and a result is
taken only for the very curves it was found for: the plots never hatch speeds of other
inputs. On the secant line it is cheap and comes with the curves. What cannot wait for it
(a download of the curves, a pin) has it found at once (`finish_now`).
"""

from __future__ import annotations

import logging
from collections.abc import Callable

import numpy as np

from model import ImpactCurves, ImpactModel
from model.penetration import Penetration, body_penetration, penetration_steps
from model.solution import with_penetration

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
        self._model: ImpactModel | None = None
        """The model of those curves' inputs."""

    def start(self, model: ImpactModel, curves: ImpactCurves) -> None:
        """Find the penetration of `curves` (of `model`'s inputs, without it) and call
        `draw` with them completed; drops any search for earlier curves."""
        self.curves, self._model = curves, model
        steps = penetration_steps(model.collision(), curves.impact_speed, *self._search(curves))
        self.job.start(steps, lambda found: self._found(curves, found), self._failed)

    def finish_now(self) -> None:
        """Find the penetration of the curves being searched, in this thread, and draw them
        completed (for what cannot wait for the worker: a download, a pin); nothing when no
        search is pending."""
        if self.curves is None:
            return
        curves = self.curves
        self.job.cancel()
        found = body_penetration(
            self._model.collision(), curves.impact_speed, *self._search(curves)
        )
        self._found(curves, found)

    def cancel(self) -> None:
        """No search: the curves shown have their penetration (or are not by speed)."""
        self.curves = None
        self.job.cancel()

    def _search(self, curves: ImpactCurves) -> tuple:
        """The head-contact angles (NaN without contact) and the surface to search."""
        return np.where(curves.head_contact, curves.theta, np.nan), self._model.surface()

    def _found(self, curves: ImpactCurves, found: Penetration) -> None:
        if curves is not self.curves:  # found for curves no longer shown
            return
        self.curves = None
        model = self._model
        self.draw(with_penetration(model.collision(), curves, found, model.surface()))

    def _failed(self, message: str) -> None:
        self.curves = None
        log.warning("pedimpact: body penetration not found: %s", message)
