"""On a car profile the plots' hatching of body penetration arrives from the worker, and
only for the curves it was found for."""

import numpy as np
import pytest

from dashboard.late_penetration import LatePenetration
from dashboard.plots import INSIDE_LABEL, penetration_bands
from model.profile_io import shipped_profiles


def hold_jobs(board, monkeypatch) -> list:
    """The board's penetration searches, kept (steps, finished) instead of run."""
    held = []
    job = board.late_penetration.job
    monkeypatch.setattr(
        job, "start", lambda steps, finished, failed: held.append((steps, finished))
    )
    return held


def keyed_inside(board) -> bool:
    """Whether a plot's key shows the hatching's entry."""
    items = [item for legend in board.plots.legends.values() for item in legend.items]
    return any(item.visible and INSIDE_LABEL in str(item.label) for item in items)


def run(steps):
    while True:
        try:
            next(steps)
        except StopIteration as stop:
            return stop.value


def test_a_profile_hatches_once_the_worker_has_found_it(board, monkeypatch):
    held = hold_jobs(board, monkeypatch)
    board.model.param.update(profile=shipped_profiles()["suv"])
    assert board.plots.inside.data["x0"] == [], "no hatching before it is found"
    assert not keyed_inside(board)
    assert np.isnan(board.curves.body_penetration).all()
    steps, finished = held[-1]
    finished(run(steps))
    expected = board.model.curves()  # the same inputs, penetration found with the curves
    np.testing.assert_allclose(board.curves.body_penetration, expected.body_penetration)
    assert dict(board.plots.inside.data) == penetration_bands(expected, board.speed_unit)
    assert board.plots.inside.data["x0"], "the SUV's body enters it at some speeds"
    assert keyed_inside(board), "the hatching's key entry comes with it"


def test_a_result_for_earlier_inputs_is_never_drawn(board, monkeypatch):
    held = hold_jobs(board, monkeypatch)
    board.model.param.update(profile=shipped_profiles()["suv"])
    old_steps, old_finished = held[-1]
    board.model.param.update(pedestrian_height=1.2)  # newer curves before it arrives
    assert len(held) == 2
    old_finished(run(old_steps))
    assert board.plots.inside.data["x0"] == [], "the SUV's first hatching is not this one's"
    assert np.isnan(board.curves.body_penetration).all()
    board.model.param.update(profile=None)  # the secant line: found with the curves
    assert board.late_penetration.curves is None
    old_finished(run(old_steps))
    assert np.isfinite(board.curves.body_penetration[board.curves.head_contact]).all()
    assert dict(board.plots.inside.data) == penetration_bands(board.curves, board.speed_unit)


def test_outside_a_server_it_is_found_at_once(board):
    board.model.param.update(profile=shipped_profiles()["suv"])
    assert np.isfinite(board.curves.body_penetration[board.curves.head_contact]).all()
    assert isinstance(board.late_penetration, LatePenetration)
    assert board.late_penetration.curves is None


def test_release_drops_a_pending_search(board, monkeypatch):
    hold_jobs(board, monkeypatch)
    board.model.param.update(profile=shipped_profiles()["suv"])
    assert board.late_penetration.curves is board.curves, "a search is pending"
    board.release()
    assert board.late_penetration.curves is None
    assert not board.late_penetration.job.running


def csv_rows(text: str) -> tuple[list[str], list[dict]]:
    """The '#' lines and the rows (column name → cell) of a curves CSV."""
    import csv
    import io

    comments = [line for line in text.splitlines() if line.startswith("#")]
    body = "\n".join(line for line in text.splitlines() if not line.startswith("#"))
    return comments, list(csv.DictReader(io.StringIO(body)))


def test_the_found_curves_carry_the_penetration_warning(board, monkeypatch):
    """Regression: the late search replaced only the depths, so the curves' warning of the
    speeds where the body enters the car (in the CSV's header) never came."""
    held = hold_jobs(board, monkeypatch)
    board.model.param.update(profile=shipped_profiles()["suv"])
    assert not any("into the car" in w for w in board.curves.warnings)
    steps, finished = held[-1]
    finished(run(steps))
    expected = board.model.curves()
    assert board.curves.warnings == expected.warnings
    assert any("into the car" in w for w in board.curves.warnings)


def test_a_download_during_the_search_waits_for_the_penetration(board, monkeypatch):
    """Regression: the curves' CSV taken while the worker searched had empty
    body_penetration cells at every speed and no warning of it."""
    hold_jobs(board, monkeypatch)
    board.model.param.update(profile=shipped_profiles()["suv"])
    assert board.late_penetration.curves is board.curves, "a search is pending"
    comments, rows = csv_rows(board.csv())
    expected = board.model.curves()
    depth = [row["body_penetration [m]"] for row in rows]
    for cell, value, contact in zip(
        depth, expected.body_penetration, expected.head_contact, strict=True
    ):
        assert (cell != "") == contact
        if contact:
            assert float(cell) == pytest.approx(value, rel=1e-9)  # 10 digits
    assert any("into the car" in line for line in comments)
    assert board.late_penetration.curves is None, "found now, the search is over"
    assert dict(board.plots.inside.data) == penetration_bands(expected, board.speed_unit)


def test_a_pin_during_the_search_keeps_the_penetration(board, monkeypatch):
    """Regression: a pin taken while the worker searched kept NaN depths for good."""
    held = hold_jobs(board, monkeypatch)
    board.model.param.update(profile=shipped_profiles()["suv"])
    board.pin()
    expected = board.model.curves()
    (pin,) = board.pins
    np.testing.assert_array_equal(pin.curves.body_penetration, expected.body_penetration)
    assert pin.curves.warnings == expected.warnings
    assert board.curves is pin.curves
    steps, finished = held[-1]
    finished(run(steps))  # the worker's late answer changes nothing more
    assert board.curves is pin.curves


def test_nothing_is_found_now_without_a_pending_search(board, monkeypatch):
    hold_jobs(board, monkeypatch)
    shown = board.curves  # the secant line: found with the curves
    board.late_penetration.finish_now()
    assert board.curves is shown
    assert np.isfinite(shown.body_penetration[shown.head_contact]).all()
