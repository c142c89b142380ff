"""Updating a ColumnDataSource only when its data change.

Bokeh sends a source's data to the browser whenever `source.data` is assigned, equal or not,
and the browser then recomputes the source's glyphs and redraws them. A slider step used to
resend about ten unchanged sources (pins, zone lines, empty bands, the car...)."""

from __future__ import annotations

import numpy as np
from bokeh.models import ColumnDataSource


def same_column(before, after) -> bool:
    """Whether two columns surely hold the same values (float NaN equal to NaN); False when in
    doubt, which only costs a resend."""
    try:
        if len(before) != len(after):
            return False
        try:
            a, b = np.asarray(before), np.asarray(after)
        except ValueError:  # ragged, e.g. a multi-line's list of lists
            return all(same_column(x, y) for x, y in zip(before, after, strict=True))
        floats = a.dtype.kind in "fc" and b.dtype.kind in "fc"
        return a.shape == b.shape and bool(np.array_equal(a, b, equal_nan=floats))
    except (TypeError, ValueError):
        return False


def replace_data(source: ColumnDataSource, data: dict) -> None:
    """`source.data = data`, unless the source holds those columns already."""
    old = source.data
    if old.keys() != data.keys() or not all(same_column(old[k], data[k]) for k in data):
        source.data = data
