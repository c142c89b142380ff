"""On a car profile the plots' hatching of body penetration arrives from the worker, and
only for the curves it was found for."""

import numpy as np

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
