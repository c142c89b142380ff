"""Number boxes whose text is parsed here, never coerced.

Panel's FloatInput and IntInput are browser number inputs: the browser drops the characters
it does not expect ("3.5" reaches an IntInput as 35, "1e20" as 120) and a value outside the
bounds is replaced without a word. A `NumberField` is a plain text box instead: its text is
either a valid value (or blank, where blank is allowed) or it is ignored, and one line beside
the box says why. Every number box of the page is one, read by `NumberRule.parse` through
model/numbers.py (no "1_0" for 10, as Python's float would take)."""

from __future__ import annotations

import html
import math
from collections.abc import Callable
from dataclasses import dataclass

import panel as pn

from model.numbers import plain_int, typed_float

from .style import MARKER

SHOWN_CHARACTERS = 24
"""Longest text repeated in a note (a pasted paragraph is cut short)."""


@dataclass(frozen=True)
class NumberRule:
    """What a box accepts: a number from `low` to `high` [`unit`] (a whole number ≥ `low`
    if `whole`, `high` None for no upper bound); blank only if `optional`."""

    label: str
    unit: str
    low: float
    high: float | None
    whole: bool = False
    optional: bool = True

    def parse(self, text: str) -> float | int | None:
        """The value of `text` (None for blank); ValueError with one plain line if it is
        not a valid value."""
        typed = text.strip()
        if not typed:
            if self.optional:
                return None
            raise ValueError(f"{self.label} is needed: {self.expected()}")
        shown = typed if len(typed) <= SHOWN_CHARACTERS else typed[:SHOWN_CHARACTERS] + "…"
        number = typed.replace("−", "-")  # a typographic minus counts as one
        if self.whole:
            try:
                value = plain_int(number)
            except ValueError:
                raise ValueError(f"{self.label} {shown} ignored: {self.expected()}") from None
        else:
            try:
                value = typed_float(number)
            except ValueError:
                raise ValueError(f"{self.label} “{shown}” ignored: not a number") from None
            if not math.isfinite(value):
                raise ValueError(f"{self.label} {shown} ignored: {self.expected()}")
        if value < self.low or (self.high is not None and value > self.high):
            raise ValueError(f"{self.label} {shown} ignored: {self.expected()}")
        return value

    def expected(self) -> str:
        unit = f" {self.unit}" if self.unit else ""
        if self.whole:
            return f"must be a whole number, {self.low:g} or more"
        return f"must be between {self.low:g} and {self.high:g}{unit}"


SEED = NumberRule("Seed", "", 0, None, whole=True, optional=False)
"""A random seed: any whole number from 0 (numpy's SeedSequence takes any)."""


class NumberField:
    """A text box (`box`) for one number of `rule`, and the note beside it (`note`) saying
    why its text is ignored. `value` is the last valid value (None if blank or none yet),
    `error` the note's line ("" when the text is valid); `on_change()` follows each edit."""

    def __init__(
        self,
        rule: NumberRule,
        label: str,
        text: str = "",
        on_change: Callable[[], None] | None = None,
        **layout,
    ):
        self.rule, self.on_change = rule, on_change
        self.box = pn.widgets.TextInput(label=label, value=text, **layout)
        self.note = pn.pane.HTML(
            "", visible=False, margin=(0, 10), styles={"color": MARKER, "font-size": "13px"}
        )
        self.value, self.error = None, ""
        self._parse(text)
        self.box.param.watch(self._edited, "value")

    @property
    def valid(self) -> bool:
        return not self.error

    def _parse(self, text: str) -> None:
        try:
            self.value, self.error = self.rule.parse(text), ""
        except ValueError as error:
            self.error = str(error)
        self.note.param.update(
            object=html.escape(self.error, quote=False), visible=bool(self.error)
        )

    def _edited(self, event) -> None:
        self._parse(event.new)
        if self.on_change is not None:
            self.on_change()

    def panel(self) -> pn.Column:
        return pn.Column(self.box, self.note, margin=0, sizing_mode=self.box.sizing_mode)
