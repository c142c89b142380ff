"""dashboard/sources.py: a source is re-sent only when its data change."""

import numpy as np
from bokeh.document import Document
from bokeh.models import ColumnDataSource

from dashboard.board import Dashboard
from dashboard.sources import replace_data, same_column


def test_columns_compare_by_value_with_nan_equal_to_nan():
    assert same_column([1.0, np.nan], np.array([1.0, np.nan]))
    assert not same_column([1.0, 2.0], [1.0, 2.5])
    assert not same_column([1.0], [1.0, 1.0])
    assert same_column([[1.0, 2.0], [3.0]], [[1.0, 2.0], [3.0]])  # ragged: a multi-line's
    assert not same_column([[1.0, 2.0], [3.0]], [[1.0, 2.0], [4.0]])
    assert same_column(["t = 1 ms"], ["t = 1 ms"]) and not same_column(["a"], ["b"])
    assert same_column([None, 1.0], [None, 1.0]) and not same_column([None, 1.0], [None, 2.0])


def test_equal_data_are_not_sent_and_changed_data_are():
    source = ColumnDataSource({"x": np.array([1.0, np.nan]), "label": ["a", "b"]})
    doc = Document()
    doc.add_root(source)
    events = []
    doc.on_change(events.append)
    replace_data(source, {"x": [1.0, np.nan], "label": ["a", "b"]})
    assert events == []
    replace_data(source, {"x": [1.0, 2.0], "label": ["a", "b"]})
    assert len(events) == 1 and list(source.data["x"]) == [1.0, 2.0]
    replace_data(source, {"x": [1.0, 2.0]})  # a column less
    assert len(events) == 2 and "label" not in source.data


def test_a_car_mass_step_resends_only_what_it_changes():
    board = Dashboard()
    doc = Document()
    board.page().server_doc(doc)
    changed = []
    doc.on_change(lambda event: changed.append(getattr(event, "model", None)))
    board.model.car_mass += 10
    names = {model.name for model in changed if model is not None}
    assert {"curve", "marker", "frames", "body"} <= names
    assert not names & {"pins", "zones", "car", "wheels"}, names
