"""Numbers as people type them: plain decimal digits only.

Python's ``float`` and ``int`` take more than a plain number: ``float("1_0")`` is 10,
``float(" nan ")`` and ``float("inf")`` are numbers, and ``int("٥")`` (an Arabic-Indic five) is
5. Every place that reads a number from text (the command line, the dashboard's text boxes, its
links, profile files) takes it through this module, so that each refuses the same texts.
"""

from __future__ import annotations

import re

PLAIN_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?", re.ASCII)
"""A plain decimal number: optional sign, digits 0-9 with at most one point, optional
exponent; no ``_``, white space, ``nan``, ``inf`` or ``0x``."""
WHOLE_NUMBER = re.compile(r"[+-]?\d+", re.ASCII)
"""A whole number as typed: digits 0-9 with an optional sign (no point or exponent); a
negative one is a whole number, which the caller refuses by its bounds ("must be 0 or
more"), not as no number at all."""


def plain_float(text: str) -> float:
    """The value of `text` if it is a PLAIN_NUMBER (it may overflow to ±inf); ValueError
    otherwise."""
    if not PLAIN_NUMBER.fullmatch(text):
        raise ValueError(f"not a plain number: {text[:40]!r}")
    return float(text)


def plain_int(text: str) -> int:
    """The value of `text` if it is a WHOLE_NUMBER; ValueError otherwise."""
    if not WHOLE_NUMBER.fullmatch(text):
        raise ValueError(f"not a whole number: {text[:40]!r}")
    return int(text)


def spells_non_finite(text: str) -> bool:
    """Whether `text` is what ``float`` reads as nan or ±inf ("nan", "-inf", "Infinity" …),
    which is refused as a number that is not finite rather than as no number at all."""
    return text.strip().lower().lstrip("+-") in ("nan", "inf", "infinity")


def typed_float(text: str) -> float:
    """A number as typed in a box or on the command line: a PLAIN_NUMBER with white space
    around it, or nan or inf spelled out, which it returns as such for the caller to refuse
    as not finite; ValueError for any other text ("1_0" included)."""
    text = text.strip()
    return float(text) if spells_non_finite(text) else plain_float(text)
